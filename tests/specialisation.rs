//! Static features are resolved while building the IR: a variant with every feature off is
//! the same module as the plain Standard, and disabled code is never built.

use weft_compiler::diag::{render_all, SourceMap};
use weft_compiler::{compile_variant, load_str, variants, Frontend, Target};

const SPARKLE: &str = r#"
[material]
name = "sparkle_test"
extends = "weft:standard"

[textures.sparkle_map]
color = "linear"
fallback = "black"
feature = "sparkle"

[features.sparkle]
values = [false, true]

[features.tint]
values = ["none", "warm", "cool"]

[code]
surface = '''
fn sparkle_weight(uv: vec2<f32>) -> f32 {
    return sample(sparkle_map, uv * 40.0).r;
}

fn tint_color() -> vec3<f32> {
    if feature.tint == warm {
        return vec3<f32>(1.0, 0.9, 0.8);
    }
    return vec3<f32>(0.8, 0.9, 1.0);
}

fn surface(s: inout Surface) {
    if feature.sparkle {
        s.emission += vec3<f32>(sparkle_weight(s.uv));
    }
    if feature.tint != none {
        s.albedo *= tint_color();
    }
}
'''
"#;

fn frontend(name: &str, text: &str) -> Frontend {
    let mut sources = SourceMap::new();
    load_str(&mut sources, name, text).unwrap_or_else(|d| panic!("{}", render_all(&d, &sources)))
}

fn wgsl(fe: &Frontend, key: &str) -> String {
    let key = variants::parse_key(&fe.material, key).expect("valid key");
    let v = compile_variant(fe, &key, &[Target::Wgsl]).expect("compiles");
    String::from_utf8(v.outputs[0].bytes.clone()).expect("utf-8")
}

/// The default `surface` hook is empty; an overriding hook whose code is all disabled
/// lowers to the same empty function.
#[test]
fn all_features_off_is_the_plain_standard() {
    let standard = frontend("standard.toml", "[material]\nname = \"standard\"\nextends = \"weft:standard\"\n");
    let sparkle = frontend("sparkle_test.toml", SPARKLE);
    let plain = wgsl(&standard, "");
    let off = wgsl(&sparkle, "sparkle=off,tint=none");
    assert_eq!(plain, off, "the all-off variant must be the plain Standard module");
}

#[test]
fn disabled_branches_and_their_callees_are_not_built() {
    let fe = frontend("sparkle_test.toml", SPARKLE);
    let on = wgsl(&fe, "sparkle=on,tint=none");
    assert!(on.contains("fn sparkle_weight("), "enabled callee is emitted");
    assert!(on.contains("sparkle_map"), "enabled texture is bound");
    assert!(!on.contains("fn tint_color("), "callee of a disabled branch is not emitted");

    let warm = wgsl(&fe, "sparkle=off,tint=warm");
    assert!(warm.contains("fn tint_color("));
    assert!(!warm.contains("sparkle_map"), "texture of a disabled feature is not bound");
    // Inside tint_color the `feature.tint == warm` test folded away: no branch remains.
    let body = warm.split("fn tint_color(").nth(1).expect("tint_color body");
    let body = &body[..body.find("\n}\n").expect("end of function")];
    assert!(!body.contains("if "), "static condition was folded: {body}");
    assert!(body.contains("0.9f"));
}

#[test]
fn dynamic_features_branch_on_the_uniform_block() {
    let text = SPARKLE.replace(
        "[features.tint]\nvalues = [\"none\", \"warm\", \"cool\"]",
        "[features.tint]\nvalues = [\"none\", \"warm\", \"cool\"]\nmode = \"dynamic\"",
    );
    let fe = frontend("sparkle_test.toml", &text);
    // 64 Standard variants x 2 for sparkle: tint is not part of the key.
    assert_eq!(variants::enumerate(&fe.material, 1000).expect("space").len(), 128);
    let code = wgsl(&fe, "sparkle=off");
    assert!(code.contains("feature_tint: u32"), "the block carries the dynamic feature");
    assert!(code.contains("fn tint_color("), "dynamic code is built once");
}

/// The cost report sees specialisation: each enabled feature adds exactly its texture sample.
#[test]
fn each_enabled_map_adds_exactly_one_sample() {
    let fe = frontend("sparkle_test.toml", SPARKLE);
    let samples = |key: &str| {
        let key = variants::parse_key(&fe.material, key).expect("valid key");
        let v = compile_variant(&fe, &key, &[Target::SpirV]).expect("compiles");
        weft_compiler::stats::spirv_stats(&v.outputs[0].bytes).expect("SPIR-V").samples
    };
    let off = samples("sparkle=off,tint=none");
    assert_eq!(samples("sparkle=on,tint=none"), off + 1);
    assert_eq!(samples("sparkle=off,tint=warm"), off, "tint samples nothing");
    assert_eq!(samples("sparkle=on,normal_map=on"), off + 2);
}

/// The uber-shader of `weft stats --uber`: one module branching at run time over what the
/// static variants specialise, render-state features excepted.
#[test]
fn the_uber_shader_covers_every_static_variant_with_run_time_branches() {
    let fe = frontend("sparkle_test.toml", SPARKLE);
    let keys: Vec<_> = ["sparkle=off,tint=none", "sparkle=on,tint=warm", "sparkle=on,tint=cool,alpha_mode=fade"]
        .iter()
        .map(|k| variants::parse_key(&fe.material, k).expect("valid key"))
        .collect();
    let stats = |v: &weft_compiler::CompiledVariant| {
        let spv = v.outputs.iter().find(|o| o.target == Target::SpirV).expect("SPIR-V output");
        weft_compiler::stats::spirv_stats(&spv.bytes).expect("SPIR-V")
    };
    let most_samples = keys
        .iter()
        .map(|k| stats(&compile_variant(&fe, k, &[Target::SpirV]).expect("compiles")).samples)
        .max()
        .expect("keys");
    let uber = weft_compiler::compile_uber_shader(fe, &keys, &[Target::Wgsl, Target::SpirV]).expect("uber compiles");
    let code = String::from_utf8(uber.outputs[0].bytes.clone()).expect("utf-8");
    assert!(
        code.contains("feature_sparkle: u32") && code.contains("feature_tint: u32"),
        "varying features are dynamic"
    );
    assert!(!code.contains("feature_alpha_mode"), "alpha_mode sets blend state: it stays static");
    assert!(!code.contains("feature_normal_map"), "features that do not vary stay static");
    assert!(code.contains("fn sparkle_weight(") && code.contains("fn tint_color("));
    assert!(stats(&uber).samples >= most_samples, "the uber-shader samples every map any variant samples");
}

/// Many long feature names: the variant file names stay under the 255-byte limit of common
/// file systems, and stay distinct.
#[test]
fn long_variant_keys_get_short_distinct_file_names() {
    let mut text = String::from("[material]\nname = \"long_keys\"\nextends = \"weft:standard\"\n");
    for i in 0..6 {
        text.push_str(&format!("\n[features.a_rather_long_feature_name_number_{i}]\nvalues = [\"first_long_value\", \"second_long_value\"]\n"));
    }
    let fe = frontend("long_keys.toml", &text);
    let keys = variants::enumerate(&fe.material, 4096).expect("space");
    let stems: std::collections::BTreeSet<String> = keys.iter().map(|k| k.file_stem(&fe.material)).collect();
    assert_eq!(stems.len(), keys.len(), "file stems are distinct");
    for s in &stems {
        assert!(s.len() <= variants::MAX_STEM_BYTES, "{} bytes: {s}", s.len());
    }
    assert!(stems.iter().any(|s| s.contains('~')), "long stems are shortened with a hash");
}

/// `&&` / `||` with a static side: the dropped operand's callees and textures are not
/// built either (they once were: reachability and preparation walked both operands).
#[test]
fn a_statically_dropped_logic_operand_builds_nothing() {
    let text = SPARKLE.replace(
        "    if feature.sparkle {\n        s.emission += vec3<f32>(sparkle_weight(s.uv));\n    }",
        "    let glint = feature.sparkle && sparkle_weight(s.uv) > 0.5;\n    if glint {\n        s.alpha = 0.5;\n    }",
    );
    assert_ne!(text, SPARKLE, "the replacement applied");
    let fe = frontend("sparkle_test.toml", &text);
    let off = wgsl(&fe, "sparkle=off,tint=none");
    assert!(!off.contains("fn sparkle_weight("), "callee of the dropped operand is not emitted");
    assert!(!off.contains("sparkle_map"), "texture of the dropped operand is not bound");
    let on = wgsl(&fe, "sparkle=on,tint=none");
    assert!(on.contains("fn sparkle_weight(") && on.contains("sparkle_map"));
}

/// A taken arm that returns ends its block: the statements after it, and what only they
/// call, are not built (`if !feature.x { return ...; }` at the top of a function).
#[test]
fn code_after_a_folded_return_builds_nothing() {
    let text = SPARKLE.replace(
        "fn surface(s: inout Surface) {\n    if feature.sparkle {",
        "fn surface(s: inout Surface) {\n    if !feature.sparkle {\n        return;\n    }\n    s.alpha = sparkle_weight(s.uv);\n    if feature.sparkle {",
    );
    assert_ne!(text, SPARKLE, "the replacement applied");
    let fe = frontend("sparkle_test.toml", &text);
    let off = wgsl(&fe, "sparkle=off,tint=warm");
    assert!(!off.contains("fn sparkle_weight("), "callee after the folded return is not emitted");
    assert!(!off.contains("sparkle_map") && !off.contains("fn tint_color("), "nothing after the return is built");
    let on = wgsl(&fe, "sparkle=on,tint=warm");
    assert!(on.contains("fn sparkle_weight(") && on.contains("fn tint_color("));
}

/// Stage snapshots: the specialised program (`Specialized::dump`) of a few materials and
/// variants, checked in under `tests/snapshots/specialized/`, so that a change to the checker
/// or the static-feature fold shows in the stage that changed, before any back end.
/// `WEFT_BLESS=1 cargo test -p weft-tests --test specialisation` rewrites them after review.
#[test]
fn specialised_programs_match_their_snapshots() {
    let cases: &[(&str, Option<&str>, &str)] = &[
        ("sparkle_off", None, "sparkle=off,tint=none"),
        ("sparkle_on_warm", None, "sparkle=on,tint=warm"),
        ("laser_custom_sin_aniso_map", Some("../materials/laser.toml"), "control=custom,curve=sin,aniso_color=map"),
        ("fur_default", Some("../materials/fur.toml"), ""),
        ("gauze_default", Some("../materials/gauze.toml"), ""),
    ];
    let dir = std::path::Path::new("snapshots/specialized");
    let bless = std::env::var_os("WEFT_BLESS").is_some();
    let mut failures = Vec::new();
    for (name, file, key) in cases {
        let mut sources = SourceMap::new();
        let fe = match file {
            Some(f) => weft_compiler::load(&mut sources, std::path::Path::new(f)),
            None => load_str(&mut sources, "sparkle_test.toml", SPARKLE),
        }
        .unwrap_or_else(|d| panic!("{name}: {}", render_all(&d, &sources)));
        let key = variants::parse_key(&fe.material, key).unwrap_or_else(|e| panic!("{name}: {e}"));
        let spec =
            weft_compiler::internals::specialize::specialize(&fe.program, &fe.material, &key).expect("stage functions");
        let text = spec.dump(&fe.program, &fe.material);
        let path = dir.join(format!("{name}.txt"));
        if bless {
            std::fs::create_dir_all(dir).expect("snapshot dir");
            std::fs::write(&path, &text).expect("write snapshot");
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(expected) if expected == text => {}
            Ok(_) => failures.push(format!("{} changed; review, then bless with WEFT_BLESS=1", path.display())),
            Err(_) => failures.push(format!("{} is missing; bless with WEFT_BLESS=1", path.display())),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
