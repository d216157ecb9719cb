//! The CLI's module graph has no import circles: `main.rs` parses and dispatches, each command
//! is a module, and commands share only main's helpers. The scan is the compiler's
//! (`compiler/tests/module_graph`).

#[path = "../../compiler/tests/module_graph/mod.rs"]
mod module_graph;

use std::path::Path;

#[test]
fn the_module_graph_has_no_circles() {
    let graph = module_graph::graph_of(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), "main.rs");
    for command in ["build", "check", "emit", "info", "merge", "variant_list", "bench", "stats", "lsp"] {
        assert!(graph.contains_key(command), "`{command}` is a module of its own: {:?}", graph.keys());
    }
    if let Some(circle) = module_graph::circle(&graph) {
        panic!("an import circle among the CLI's modules: {circle}");
    }
}
