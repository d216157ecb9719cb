//! Material text to every variant (up to 16) to every back end: no panic, no internal error,
//! and every emitted WGSL module parses and validates again in naga.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Err(finding) = weft_tests::run_pipeline(text, 16) {
        panic!("{finding}");
    }
});
