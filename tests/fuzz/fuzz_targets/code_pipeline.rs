//! Structure-aware form of `pipeline`: the input is the shading code of a fixed, valid
//! material (params, textures, a toggle and a three-valued feature, extending the Standard),
//! so nearly every input reaches the checker, and the ones that check reach lowering,
//! validation and all six back ends. Same assertions as `pipeline` (and `WEFT_FUZZ_TOOLS=1`).
#![no_main]

use libfuzzer_sys::fuzz_target;

const HEADER: &str = r#"[material]
name = "fuzzed"
extends = "weft:standard"

[params.gloss]
type = "f32"
range = [0.0, 1.0]
default = 0.5

[params.tint]
type = "color"
default = [1.0, 0.5, 0.25, 1.0]

[params.count]
type = "u32"
default = 3

[textures.pattern]
color = "srgb"

[textures.mask]
color = "linear"
fallback = "black"
feature = "sparkle"

[features.sparkle]
values = [false, true]

[features.weave]
values = ["plain", "twill", "satin"]
mode = "dynamic"

[code]
surface = '''
"#;

fuzz_target!(|data: &[u8]| {
    let Ok(code) = std::str::from_utf8(data) else { return };
    if code.contains("'''") {
        return;
    }
    let text = format!("{HEADER}{code}\n'''\n");
    if let Err(finding) = weft_tests::fuzz_pipeline(&text, 8) {
        panic!("{finding}");
    }
});
