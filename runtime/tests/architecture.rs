//! The runtime's module graph has no import circles: the library (with its pipeline cache and
//! on-demand compiles) knows nothing of the renderer or the scene; the renderer, the scene and
//! prewarming use the library. The scan is the compiler's (`compiler/tests/module_graph`).

#[path = "../../compiler/tests/module_graph/mod.rs"]
mod module_graph;

use std::path::Path;

#[test]
fn the_module_graph_has_no_circles() {
    let graph = module_graph::graph_of(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), "lib.rs");
    assert!(graph.len() >= 12, "the scan found the modules: {:?}", graph.keys());
    assert!(graph["render"].contains("library") && graph["library"].contains("pipeline_cache"), "{graph:?}");
    if let Some(circle) = module_graph::circle(&graph) {
        panic!("an import circle among the runtime's modules: {circle}");
    }
}
