//! Material text to every variant (up to 16) to every back end: no panic, no internal error,
//! and every emitted WGSL module parses and validates again in naga; with
//! `WEFT_FUZZ_TOOLS=1`, every variant also passes spirv-val and glslangValidator (GLSL 450,
//! ES 300, HLSL), at the cost of a few processes per input.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Err(finding) = weft_tests::fuzz_pipeline(text, 16) {
        panic!("{finding}");
    }
});
