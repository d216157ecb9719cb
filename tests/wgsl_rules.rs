//! The campaign behind `emit::wgsl_rules`, the check every build runs instead of parsing its
//! WGSL again: on modules naga's validator accepts, the rules must refuse every module naga's
//! WGSL front end refuses (nothing the re-parse caught gets through), and should accept the
//! ones it accepts.
//!
//! Each case is WGSL whose suspect constant hides behind `let`s, so naga's front end reads it;
//! deleting the `let` names from the IR makes the WGSL writer write the expression inline,
//! where WGSL evaluates it as a constant. Both forms are validated, written, parsed again and
//! checked by the rules; the two checks must agree on each. The nesting cases build a chain
//! of operations the same way and look for the depth where naga's parser stops.

use naga::valid::{Capabilities, ValidationFlags, Validator};
use weft_compiler::emit::{self, wgsl_rules, Target};

/// (what, the body of `fn f(x: f32) -> vec4<f32>`): each ends in `return vec4<f32>(...)`.
const CASES: &[(&str, &str)] = &[
    ("f32 overflow", "let a = 1e30f; return vec4<f32>(a * a);"),
    ("f32 division by zero", "let a = 1f; let b = 0f; return vec4<f32>(a / b);"),
    ("NaN from sqrt", "let a = -1f; return vec4<f32>(sqrt(a));"),
    ("NaN from log", "let a = -1f; return vec4<f32>(log(a));"),
    ("exp overflow", "let a = 100f; return vec4<f32>(exp(a));"),
    ("pow overflow", "let a = 10f; let b = 40f; return vec4<f32>(pow(a, b));"),
    ("inverseSqrt of 0", "let a = 0f; return vec4<f32>(inverseSqrt(a));"),
    ("asin out of domain", "let a = 2f; return vec4<f32>(asin(a));"),
    ("clamp low above high", "let lo = 1f; let hi = 0f; return vec4<f32>(clamp(0.5f, lo, hi));"),
    ("vector clamp low above high", "let lo = vec2<f32>(0f, 1f); let hi = vec2<f32>(1f, 0f); return vec4<f32>(clamp(vec2<f32>(0.5f), lo, hi), 0f, 0f);"),
    ("vector overflow", "let a = vec2<f32>(1e30f, 1f); return vec4<f32>(a * a, 0f, 0f);"),
    ("i32 overflow", "let a = 2147483647i; let b = 1i; return vec4<f32>(f32(a + b));"),
    ("i32 multiply overflow", "let a = 65536i; return vec4<f32>(f32(a * a));"),
    ("i32 min / -1", "let a = -2147483647i - 1i; let b = -1i; return vec4<f32>(f32(a / b));"),
    ("u32 underflow", "let a = 0u; let b = 1u; return vec4<f32>(f32(a - b));"),
    ("integer division by zero", "let a = 1i; let b = 0i; return vec4<f32>(f32(a / b));"),
    ("integer remainder by zero", "let a = 7u; let b = 0u; return vec4<f32>(f32(a % b));"),
    ("shift past the bit width", "let a = 1u; let b = 40u; return vec4<f32>(f32(a << b));"),
    ("constant index past the end", "let a = array<f32, 2>(1f, 2f); let i = 5i; return vec4<f32>(a[i]);"),
    ("f32 to i32 out of range", "let a = 3e9f; return vec4<f32>(f32(i32(a)));"),
    ("select of constants", "let c = true; let a = 1e30f; return vec4<f32>(select(1f, a * a, c));"),
    ("fine: constant arithmetic", "let a = 2f; let b = 3f; return vec4<f32>(a * b + sqrt(a));"),
    ("fine: a run-time operand", "let a = 1e30f; return vec4<f32>(a * x);"),
    ("fine: integer arithmetic", "let a = 7i; let b = 2i; return vec4<f32>(f32(a / b), f32(a % b), f32(a << 2u), 1f);"),
    ("fine: clamp in order", "let lo = 0f; let hi = 1f; return vec4<f32>(clamp(2f, lo, hi));"),
];

fn validate(module: &naga::Module) -> Option<emit::ValidatedModule> {
    Validator::new(ValidationFlags::all(), Capabilities::default()).validate(module).ok()?;
    emit::validate(module.clone()).ok()
}

/// Both checks on `module`: (the rules refuse, naga's front end refuses the written WGSL).
fn verdicts(vm: &emit::ValidatedModule) -> (bool, bool) {
    let rules = match wgsl_rules::check(vm) {
        wgsl_rules::Verdict::Accepted => false,
        wgsl_rules::Verdict::Refused(_) => true,
        wgsl_rules::Verdict::NeedsFrontEnd => panic!("the rules must model these modules"),
    };
    let out = emit::emit(vm, Target::Wgsl).expect("the WGSL back end writes a validated module");
    let text = String::from_utf8(out[0].bytes.clone()).expect("WGSL is text");
    (rules, naga::front::wgsl::parse_str(&text).is_err())
}

/// `module` with every `let` name deleted, so the writer writes those expressions inline.
fn inlined(mut module: naga::Module) -> naga::Module {
    for (_, f) in module.functions.iter_mut() {
        f.named_expressions.clear();
    }
    module
}

#[test]
fn the_rules_refuse_what_the_wgsl_front_end_refuses() {
    let mut refused_by_front_end = 0;
    let mut report = Vec::new();
    for (what, body) in CASES {
        let source = format!("fn f(x: f32) -> vec4<f32> {{ {body} }}");
        let parsed = naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{what}: {}", e.message()));
        // As parsed (naga's writer keeps a `let` only for what it emits: a named literal is
        // written inline), and with every `let` inlined.
        for (form, module) in [("as parsed", parsed.clone()), ("inlined", inlined(parsed))] {
            let Some(vm) = validate(&module) else {
                // naga's validator refuses it already (it checks constant shift amounts, for one).
                report.push(format!("{what}, {form}: the validator refuses it"));
                continue;
            };
            let (rules, front_end) = verdicts(&vm);
            report.push(format!("{what}, {form}: rules refuse {rules}, front end refuses {front_end}"));
            assert!(
                rules || !front_end,
                "{what}, {form}: naga's WGSL front end refuses it and the rules let it through"
            );
            assert!(!rules || front_end, "{what}, {form}: the rules refuse what naga's WGSL front end accepts");
            refused_by_front_end += usize::from(front_end);
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(refused_by_front_end >= 15, "the campaign must hold cases the front end refuses: {report:#?}");
}

/// A chain of `depth` additions on a run-time value, written as one nested expression.
fn chain(depth: usize) -> emit::ValidatedModule {
    let mut body = String::from("let a0 = x;");
    for i in 1..=depth {
        body.push_str(&format!(" let a{i} = a{} + 1f;", i - 1));
    }
    let source = format!("fn f(x: f32) -> f32 {{ {body} return a{depth}; }}");
    let module = naga::front::wgsl::parse_str(&source).expect("the chain of lets parses");
    validate(&inlined(module)).expect("the inlined chain validates")
}

#[test]
fn the_rules_refuse_nesting_the_wgsl_front_end_refuses_and_little_more() {
    let mut first_refused = None;
    for depth in (150..=230).step_by(4) {
        let (rules, front_end) = verdicts(&chain(depth));
        assert!(rules || !front_end, "depth {depth}: naga's WGSL front end refuses it and the rules let it through");
        if front_end && first_refused.is_none() {
            first_refused = Some(depth);
        }
        if !rules {
            assert!(!front_end);
        }
    }
    let limit = first_refused.expect("naga's parser stops within the range");
    // Not much stricter than naga: a chain 16 levels short of its limit passes.
    let (rules, _) = verdicts(&chain(limit - 16));
    assert!(!rules, "the rules refuse a chain {} deep, which naga's front end parses up to {limit}", limit - 16);
}

#[test]
fn every_bundled_variant_passes_both() {
    let mut sources = weft_compiler::diag::SourceMap::new();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../materials");
    let files = weft_compiler::library::material_files(&dir).expect("materials/");
    let mut checked = 0;
    for f in files {
        let fe = weft_compiler::load(&mut sources, &f).expect("a bundled material loads");
        let keys =
            weft_compiler::variants::selected(&fe.material, false, weft_compiler::variants::DEFAULT_VARIANT_BUDGET)
                .expect("its variants");
        for key in keys {
            let v =
                weft_compiler::compile_variant_checked(&fe, &key, &[Target::Wgsl], weft_compiler::WgslCheck::Reparse);
            assert!(v.is_ok(), "{}: {:?}", fe.material.name, v.err());
            checked += 1;
        }
    }
    assert!(checked > 50);
}
