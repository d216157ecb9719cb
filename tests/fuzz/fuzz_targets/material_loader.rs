//! TOML to a checked program: any text loads or is refused with diagnostics that render;
//! never an internal error, a panic or a hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use weft_compiler::diag::{render_all, Severity, SourceMap};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut sources = SourceMap::new();
    if let Err(diags) = weft_compiler::load_str(&mut sources, "fuzz.toml", text) {
        let rendered = render_all(&diags, &sources);
        assert!(!diags.iter().any(|d| d.severity == Severity::Internal), "internal error:\n{rendered}");
    }
});
