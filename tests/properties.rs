//! Property tests: random valid materials (params with random types, defaults and ranges;
//! static or dynamic features; textures, one tied to a feature; a `surface` hook generated
//! from a typed grammar of the DSL) must compile: every variant validates in naga, its WGSL
//! parses and validates again, every SPIR-V module passes spirv-val, and the first variant of
//! each material passes glslangValidator as GLSL 450, GLSL ES 300 and HLSL. The generated
//! code also covers what targets refuse that naga accepts: helper functions that end in
//! `discard`, names up to the length limit, local arrays, and constant expressions of
//! builtins (valid ones must compile; NaN or infinite ones must be refused with a located
//! diagnostic, never an internal error or a build that succeeds).
//! Cases: `PROPTEST_CASES` (default 48 here); the same cases every run unless
//! `PROPTEST_RANDOM=1`.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use weft_tests::{run_pipeline, run_tool, validate_with_tools, Outcome};

/// f32 literal text, never a bare integer.
fn lit() -> impl Strategy<Value = String> {
    (-1000i32..1000).prop_map(|n| format!("{:.3}", n as f64 / 100.0))
}

/// An f32 expression. `sample`: whether texture samples may appear (uniform control flow).
fn float_expr(sample: bool) -> BoxedStrategy<String> {
    let leaf = prop_oneof![
        lit(),
        Just("p_f0".to_string()),
        Just("p_f1".to_string()),
        Just("s.alpha".to_string()),
        Just("s.smoothness".to_string()),
        Just("s.metallic".to_string()),
        Just("f32(p_u0)".to_string()),
        Just("s.uv.x".to_string()),
    ];
    let leaf =
        if sample { prop_oneof![4 => leaf, 1 => Just("sample(t0, s.uv).a".to_string())].boxed() } else { leaf.boxed() };
    leaf.prop_recursive(4, 24, 3, move |inner| {
        let v = vec3_expr_no_recursion(sample);
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} + {b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} * {b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} - {b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} / (abs({b}) + 1.0))")),
            inner.clone().prop_map(|a| format!("sin({a})")),
            inner.clone().prop_map(|a| format!("clamp({a}, 0.0, 1.0)")),
            (inner.clone(), inner.clone(), inner.clone()).prop_map(|(a, b, c)| format!("mix({a}, {b}, {c})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("max({a}, {b})")),
            v.clone().prop_map(|a| format!("dot({a}, {a})")),
            v.clone().prop_map(|a| format!("length({a})")),
            v.prop_map(|a| format!("{a}.y")),
            valid_constant(),
            // If-expressions evaluate in non-uniform control flow: no samples inside.
            (float_leaf_no_sample(), float_leaf_no_sample(), float_leaf_no_sample(), float_leaf_no_sample())
                .prop_map(|(c, d, a, b)| format!("(if {c} > {d} {{ {a} }} else {{ {b} }})")),
        ]
    })
    .boxed()
}

/// A constant expression of builtins whose value is finite (WGSL evaluates it when the
/// shader is created and must accept it).
fn valid_constant() -> BoxedStrategy<String> {
    let pos = (1i32..1000).prop_map(|n| format!("{:.2}", n as f64 / 100.0));
    let small = (-500i32..500).prop_map(|n| format!("{:.2}", n as f64 / 100.0));
    prop_oneof![
        pos.clone().prop_map(|a| format!("sqrt({a})")),
        pos.clone().prop_map(|a| format!("log({a})")),
        pos.clone().prop_map(|a| format!("inverse_sqrt({a})")),
        small.clone().prop_map(|a| format!("exp({a})")),
        (pos, small.clone()).prop_map(|(a, b)| format!("pow({a}, {b})")),
        small.prop_map(|a| format!("atan({a})")),
    ]
    .boxed()
}

/// A constant expression WGSL refuses (NaN or infinite): the checker must reject it.
fn invalid_constant() -> BoxedStrategy<String> {
    let pos = (1i32..1000).prop_map(|n| format!("{:.2}", n as f64 / 100.0));
    prop_oneof![
        pos.clone().prop_map(|a| format!("sqrt(-{a})")),
        pos.clone().prop_map(|a| format!("log(-{a})")),
        Just("log(0.0)".to_string()),
        (100i32..1000).prop_map(|a| format!("exp({a}.0)")),
        pos.clone().prop_map(|a| format!("acos(1.5 + {a})")),
        (2i32..9).prop_map(|a| format!("(3e38 * {a}.0)")),
        pos.prop_map(|a| format!("pow(2.0, 200.0 + {a})")),
    ]
    .boxed()
}

fn float_leaf_no_sample() -> BoxedStrategy<String> {
    prop_oneof![lit(), Just("p_f0".to_string()), Just("s.alpha".to_string()), Just("s.uv.y".to_string())].boxed()
}

/// A vec3 expression without nested recursion into floats (keeps trees small).
fn vec3_expr_no_recursion(sample: bool) -> BoxedStrategy<String> {
    let leaf = prop_oneof![
        Just("s.albedo".to_string()),
        Just("s.emission".to_string()),
        Just("s.normal".to_string()),
        Just("p_v0".to_string()),
        Just("p_c0.rgb".to_string()),
        lit().prop_map(|a| format!("vec3<f32>({a})")),
        (lit(), lit(), lit()).prop_map(|(a, b, c)| format!("vec3<f32>({a}, {b}, {c})")),
    ];
    if sample {
        prop_oneof![4 => leaf, 1 => Just("sample(t0, s.uv).rgb".to_string())].boxed()
    } else {
        leaf.boxed()
    }
}

fn vec3_expr(sample: bool) -> BoxedStrategy<String> {
    vec3_expr_no_recursion(sample)
        .prop_recursive(3, 16, 3, move |inner| {
            let f = float_leaf_no_sample();
            prop_oneof![
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} + {b})")),
                (inner.clone(), f.clone()).prop_map(|(a, b)| format!("({a} * {b})")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a} * {b})")),
                (inner.clone(), inner.clone(), f).prop_map(|(a, b, c)| format!("mix({a}, {b}, {c})")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("cross({a}, {b})")),
                inner.clone().prop_map(|a| format!("abs({a})")),
                inner.prop_map(|a| format!("clamp({a}, vec3<f32>(0.0), vec3<f32>(1.0))")),
            ]
        })
        .boxed()
}

/// One statement of the `surface` hook. `sample`: uniform control flow here.
fn stmt(sample: bool, depth: u32) -> BoxedStrategy<String> {
    let simple = prop_oneof![
        float_expr(sample).prop_map(|e| format!("s.alpha = clamp({e}, 0.0, 1.0);")),
        float_expr(sample).prop_map(|e| format!("s.smoothness = clamp({e}, 0.0, 1.0);")),
        vec3_expr(sample).prop_map(|e| format!("s.albedo = {e};")),
        vec3_expr(sample).prop_map(|e| format!("s.emission += {e} * 0.1;")),
        float_expr(sample).prop_map(|e| format!("{{ let t = {e}; s.metallic = clamp(t * 0.5, 0.0, 1.0); }}")),
        (1u32..6, float_expr(false))
            .prop_map(|(n, e)| format!("for i in 0..{n} {{ s.alpha = s.alpha * 0.9 + {e} * 0.01; }}")),
    ]
    .boxed();
    if depth == 0 {
        return simple;
    }
    prop_oneof![
        3 => simple,
        // Feature tests are uniform: samples allowed, and t1 (tied to f0=on) only here.
        1 => (prop::collection::vec(stmt(sample, depth - 1), 1..3), vec3_expr(sample)).prop_map(move |(body, v)| {
            let t1 = if sample { "sample(t1, s.uv).rgb" } else { "vec3<f32>(0.5)" };
            format!("if feature.f0 {{ s.albedo = {v} * {t1}; {} }}", body.join(" "))
        }),
        1 => (prop::sample::select(vec!["plain", "twill", "satin"]), prop::collection::vec(stmt(sample, depth - 1), 1..3))
            .prop_map(|(v, body)| format!("if feature.f1 == {v} {{ {} }}", body.join(" "))),
        // A test on a shaded value is not uniform: no samples inside.
        1 => (float_leaf_no_sample(), prop::collection::vec(stmt(false, depth - 1), 1..3))
            .prop_map(|(c, body)| format!("if {c} > 0.5 {{ {} }} else {{ s.alpha = 0.25; }}", body.join(" "))),
    ]
    .boxed()
}

fn range_and_default() -> impl Strategy<Value = (f64, f64, f64)> {
    // Each value is one correctly rounded rational, so `lo <= default <= hi` holds in f64.
    (-100i32..100, 1i32..200, 0i32..=100).prop_map(|(lo, width, t)| {
        let (l, h) = (lo as f64 / 10.0, (lo + width) as f64 / 10.0);
        (l, h, (lo * 100 + width * t) as f64 / 1000.0)
    })
}

fn unit() -> impl Strategy<Value = f64> {
    (0u32..=100).prop_map(|n| n as f64 / 100.0)
}

/// Helper functions placed before `surface`, and a statement that calls them: a value
/// function ending in `discard` on some path, a name of up to 128 characters, and a local
/// array filled and read back.
fn helpers() -> impl Strategy<Value = (String, String)> {
    (1usize..=127, 0usize..3, 1u32..5, lit()).prop_map(|(len, discard_kind, n, threshold)| {
        let name = format!("h{}", "x".repeat(len - 1));
        let body = match discard_kind {
            0 => format!("if a > {threshold} {{ discard; }}\n    return a;"),
            1 => format!("if a > {threshold} {{ return a; }} else {{ discard; }}"),
            _ => "discard;\n    return a;".to_string(),
        };
        let defs = format!(
            "fn {name}(a: f32) -> f32 {{\n    {body}\n}}\n\nfn table_sum(a: f32) -> f32 {{\n    var t: array<vec2<f32>, {n}>;\n    for i in 0..{n} {{ t[i] = vec2<f32>(a, f32(i)); }}\n    var sum = 0.0;\n    for i in 0..{n} {{ sum += t[i].x + t[i].y; }}\n    return sum;\n}}\n"
        );
        let call = format!(
            "if s.alpha < 0.001 {{ s.alpha = {name}(s.alpha); }}\n    s.metallic = clamp(table_sum(s.metallic) * 0.1, 0.0, 1.0);"
        );
        (defs, call)
    })
}

/// A whole material file.
fn material() -> impl Strategy<Value = String> {
    (material_with(Just(String::new()).boxed()), helpers()).prop_map(|(text, (defs, call))| {
        text.replacen(
            "fn surface(s: inout Surface) {\n",
            &format!("{defs}\nfn surface(s: inout Surface) {{\n    {call}\n"),
            1,
        )
    })
}

/// A material whose `surface` ends with `extra` (a statement).
fn material_with(extra: BoxedStrategy<String>) -> impl Strategy<Value = String> {
    (
        (range_and_default(), range_and_default()),
        (unit(), unit(), unit(), unit()),
        (unit(), unit(), unit(), 0u32..64),
        (any::<bool>(), any::<bool>(), 0usize..3),
        prop::collection::vec(stmt(true, 2), 1..6),
        extra,
    )
        .prop_map(|((f0, f1), (r, g, b, a), (x, y, z, u), (dyn0, dyn1, def1), mut body, extra)| {
            body.push(extra);
            let mode = |d: bool| if d { "dynamic" } else { "static" };
            format!(
                r#"[material]
name = "generated"
extends = "weft:standard"

[params.p_f0]
type = "f32"
range = [{:?}, {:?}]
default = {:?}

[params.p_f1]
type = "f32"
range = [{:?}, {:?}]
default = {:?}

[params.p_c0]
type = "color"
default = [{r:?}, {g:?}, {b:?}, {a:?}]

[params.p_v0]
type = "vec3"
default = [{x:?}, {y:?}, {z:?}]

[params.p_u0]
type = "u32"
default = {u}

[textures.t0]
color = "srgb"

[textures.t1]
color = "linear"
fallback = "black"
feature = "f0"

[features.f0]
values = [false, true]
mode = "{}"

[features.f1]
values = ["plain", "twill", "satin"]
default = "{}"
mode = "{}"

[code]
surface = '''
fn surface(s: inout Surface) {{
    {}
}}
'''
"#,
                f0.0,
                f0.1,
                f0.2,
                f1.0,
                f1.1,
                f1.2,
                mode(dyn0),
                ["plain", "twill", "satin"][def1],
                mode(dyn1),
                body.join("\n    ")
            )
        })
}

#[test]
fn random_valid_materials_compile_and_validate_everywhere() {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(48);
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    // The same materials on every run, so CI is repeatable; PROPTEST_RANDOM=1 explores new ones.
    let mut runner = if std::env::var_os("PROPTEST_RANDOM").is_some() {
        TestRunner::new(config)
    } else {
        TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
    };
    let tmp = tempfile::tempdir().expect("temp dir");
    let spv = tmp.path().join("m.spv");
    let spv_path = spv.to_string_lossy().to_string();
    let modules = std::cell::Cell::new(0usize);
    runner
        .run(&material(), |text| {
            prop_assert!(text.contains("fn table_sum") && text.contains("discard"), "the helpers are in:\n{text}");
            match run_pipeline(&text, 64) {
                Ok(Outcome::Compiled { variants }) => {
                    prop_assert!(!variants.is_empty(), "no variant built");
                    for (i, outputs) in variants.iter().enumerate() {
                        if i == 0 {
                            // Every target's own compiler on the first variant (the slow part).
                            if let Err(e) = validate_with_tools(outputs, tmp.path()) {
                                return Err(TestCaseError::fail(format!("{e}\n{text}")));
                            }
                        }
                        for o in outputs.iter().filter(|o| o.target == weft_compiler::Target::SpirV) {
                            std::fs::write(&spv, &o.bytes).expect("write");
                            if let Err(e) = run_tool("spirv-val", &["--target-env", "vulkan1.0", &spv_path]) {
                                return Err(TestCaseError::fail(format!("spirv-val: {e}\n{text}")));
                            }
                            modules.set(modules.get() + 1);
                        }
                    }
                }
                Ok(Outcome::Rejected) => {
                    let mut sources = weft_compiler::diag::SourceMap::new();
                    let why = match weft_compiler::load_str(&mut sources, "input.toml", &text)
                        .and_then(|fe| weft_compiler::compile_material(fe, &weft_compiler::Options::default()))
                    {
                        Err(d) => weft_compiler::diag::render_all(&d, &sources),
                        Ok(_) => "accepted on the second try".into(),
                    };
                    return Err(TestCaseError::fail(format!("a valid material was refused:\n{why}\n{text}")));
                }
                Err(finding) => return Err(TestCaseError::fail(format!("{finding}\n{text}"))),
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let modules = modules.get();
    eprintln!(
        "{cases} random materials: {modules} variants, each validated by naga twice and by spirv-val; \
         the first of each by glslangValidator (GLSL 450, ES 300, HLSL)"
    );
    assert!(modules >= cases as usize, "{modules} SPIR-V modules checked for {cases} materials");
}

/// Constant expressions WGSL refuses: every material holding one is rejected, with a
/// located diagnostic saying so; never an internal error, never a successful build.
#[test]
fn constants_wgsl_refuses_are_rejected_with_a_location() {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(48) / 2;
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    let mut runner = if std::env::var_os("PROPTEST_RANDOM").is_some() {
        TestRunner::new(config)
    } else {
        TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
    };
    let bad = invalid_constant().prop_map(|c| format!("s.alpha = clamp(s.alpha + {c}, 0.0, 1.0);")).boxed();
    runner
        .run(&material_with(bad), |text| {
            let mut sources = weft_compiler::diag::SourceMap::new();
            let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
            match weft_compiler::load_str(&mut sources, "input.toml", &text)
                .and_then(|fe| weft_compiler::compile_material(fe, &options))
            {
                Ok(_) => Err(TestCaseError::fail(format!("accepted a constant WGSL refuses:\n{text}"))),
                Err(d) => {
                    let rendered = weft_compiler::diag::render_all(&d, &sources);
                    prop_assert!(
                        d.iter().all(|d| d.severity != weft_compiler::diag::Severity::Internal),
                        "internal error:\n{rendered}"
                    );
                    prop_assert!(
                        rendered.contains("this constant expression") && rendered.contains("input.toml:"),
                        "not the located constant diagnostic:\n{rendered}\n{text}"
                    );
                    Ok(())
                }
            }
        })
        .unwrap_or_else(|e| panic!("{e}"));
}
