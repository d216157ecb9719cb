//! The compiler's module graph has no import circles: data flows one way through the stages
//! (docs/architecture.md). The scan is `module_graph` (shared with the runtime's and the
//! CLI's architecture tests).

mod module_graph;

use module_graph::{code_of, crate_references, defining_module, reexports};
use std::path::Path;

#[test]
fn the_module_graph_has_no_circles() {
    let graph = module_graph::graph_of(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), "lib.rs");
    assert!(graph.len() >= 15, "the scan found the stage modules: {:?}", graph.keys());
    assert!(graph["lower"].contains("ir") && graph["driver"].contains("check"), "the scan sees imports: {graph:?}");
    if let Some(circle) = module_graph::circle(&graph) {
        panic!("an import circle among the compiler's modules: {circle}");
    }
}

#[test]
fn the_scanner_finds_a_circle() {
    // The scan itself, on a made-up pair of modules that import each other.
    assert_eq!(crate_references("use crate::{abi::X, check};\nlet y = crate::ir::f();"), ["abi", "check", "ir"]);
    let lib = "pub use driver::{load, Options};\npub use emit::Target;";
    let r = reexports(lib);
    assert_eq!(defining_module("Options", &r), "driver");
    assert_eq!(defining_module("Target", &r), "emit");
    assert_eq!(code_of("use crate::a;\n// crate::b\n#[cfg(test)]\nmod t { use crate::c; }"), "use crate::a;");
    let mut graph = std::collections::BTreeMap::new();
    graph.insert("a".to_string(), ["b".to_string()].into());
    graph.insert("b".to_string(), ["a".to_string()].into());
    assert_eq!(module_graph::circle(&graph).as_deref(), Some("a -> b -> a"));
}
