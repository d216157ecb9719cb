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

/// The Rust files under `dir`, recursively.
fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("read the source folder").flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The names interchange code must not know: each bundled material but the Standard
/// (first), and every param and feature such a material declares itself (read from
/// `materials/`).
fn bundled_names(root: &Path) -> (Vec<String>, Vec<String>) {
    let standard = std::fs::read_to_string(root.join("compiler/stdlib/standard.toml")).expect("the Standard");
    let standard: toml::Table = standard.parse().expect("the Standard is TOML");
    let inherited = |kind: &str, name: &str| standard.get(kind).and_then(|t| t.get(name)).is_some();
    let (mut materials, mut names) = (Vec::new(), Vec::new());
    for entry in std::fs::read_dir(root.join("materials")).expect("materials/").flatten() {
        let Ok(text) = std::fs::read_to_string(entry.path()) else { continue };
        let Ok(file) = text.parse::<toml::Table>() else { continue };
        let name = file["material"]["name"].as_str().expect("a name").to_string();
        if name == "standard" {
            continue;
        }
        materials.push(name);
        for kind in ["params", "features"] {
            for key in file.get(kind).and_then(|t| t.as_table()).into_iter().flat_map(|t| t.keys()) {
                if !inherited(kind, key) {
                    names.push(key.clone());
                }
            }
        }
    }
    // A name that is also an engine uniform's member (`model`: DrawUniforms.model) is the
    // engine's, not the material's.
    let manifest = std::fs::read_to_string(root.join("shaders-out/manifest.json")).expect("the golden manifest");
    let manifest: serde_json::Value = serde_json::from_str(&manifest).expect("manifest JSON");
    let engine: Vec<&str> = manifest["engine"]["structs"]
        .as_object()
        .into_iter()
        .flat_map(|s| s.values())
        .flat_map(|s| s["fields"].as_array().into_iter().flatten())
        .filter_map(|f| f["name"].as_str())
        .collect();
    assert!(engine.contains(&"model"), "the engine's members: {engine:?}");
    names.retain(|n| !engine.contains(&n.as_str()));
    names.sort();
    names.dedup();
    (materials, names)
}

/// Whether `word` occurs in `text` as a whole identifier.
fn names_word(text: &str, word: &str) -> bool {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    text.match_indices(word).any(|(at, _)| {
        let before = text[..at].chars().next_back().is_none_or(|c| !ident(c));
        let after = text[at + word.len()..].chars().next().is_none_or(|c| !ident(c));
        before && after
    })
}

/// Interchange is the material files' (issue 34): no Rust source of the runtime or the CLI
/// names a bundled material (a word anywhere, comments included) or has one of its own
/// params or features as a string (`"sheen_color"`, `"denier=..."`), but in its
/// `#[cfg(test)]` module.
#[test]
fn no_runtime_or_cli_source_names_a_bundled_material() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let (materials, names) = bundled_names(&root);
    for want in ["satin", "laser", "gauze", "glitter", "fur"] {
        assert!(materials.iter().any(|n| n == want), "the scan reads `{want}` from materials/: {materials:?}");
    }
    for want in ["sheen_color", "thickness_min", "denier", "tip_color", "thread_angle"] {
        assert!(names.iter().any(|n| n == want), "the scan reads `{want}` from materials/: {names:?}");
    }
    let mut files = Vec::new();
    rust_files(&root.join("runtime/src"), &mut files);
    rust_files(&root.join("cli/src"), &mut files);
    assert!(files.len() > 30, "the scan found the sources: {files:?}");
    let mut found = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("read a source");
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        for (i, line) in code.lines().enumerate() {
            let words = materials.iter().filter(|n| names_word(line, n));
            let quoted =
                names.iter().filter(|n| line.contains(&format!("\"{n}\"")) || line.contains(&format!("\"{n}=")));
            for name in words.chain(quoted) {
                found.push(format!("{}:{}: `{name}`: {}", file.display(), i + 1, line.trim()));
            }
        }
    }
    assert!(found.is_empty(), "interchange and tools must not know bundled materials by name:\n{}", found.join("\n"));
    // The scan sees a name where one is written.
    assert!(names_word("if v.family(\"satin\") {", "satin") && !names_word("satinwood", "satin"));
}
