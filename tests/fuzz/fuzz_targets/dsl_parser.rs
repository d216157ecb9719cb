//! The DSL parser alone: any text parses or is refused with a diagnostic whose spans lie
//! inside the text; no panic, no stack overflow, no hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use weft_compiler::internals::dsl::{self, ast::Origin};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let origin = Origin { material: "fuzz".into(), hook: "surface".into() };
    let base = 1u32;
    if let Err(d) = dsl::parse(text, base, &origin) {
        for l in &d.labels {
            assert!(
                l.span.is_none() || (l.span.start >= base && l.span.end <= base + text.len() as u32),
                "label outside the text: {d:?}"
            );
        }
    }
});
