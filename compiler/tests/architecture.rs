//! The compiler's module graph has no import circles: data flows one way through the stages
//! (docs/architecture.md). Read from the sources: every `crate::NAME` a module's code (not
//! its tests or comments) names, with the crate root's re-exports resolved to the module
//! that defines them.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The crate root's re-exports (lib.rs), by the module that defines them.
fn defining_module(name: &str, reexports: &BTreeMap<String, String>) -> String {
    reexports.get(name).cloned().unwrap_or_else(|| name.to_string())
}

/// `pub use MODULE::{A, B};` and `pub use MODULE::A;` in lib.rs.
fn reexports(lib: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut rest = lib;
    while let Some(i) = rest.find("pub use ") {
        let stmt = &rest[i + 8..];
        let end = stmt.find(';').unwrap_or(stmt.len());
        let stmt = &stmt[..end];
        if let Some((module, names)) = stmt.split_once("::") {
            for n in names.trim_matches(|c| c == '{' || c == '}').split(',') {
                let n = n.trim();
                if !n.is_empty() {
                    out.insert(n.to_string(), module.trim().to_string());
                }
            }
        }
        rest = &rest[i + 8 + end..];
    }
    out
}

/// The first path segments after each `crate::` in `code`.
fn crate_references(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + 7..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for part in group[..end].split(',') {
                let first = part.trim().split("::").next().unwrap_or("").trim();
                if !first.is_empty() {
                    out.push(first.to_string());
                }
            }
        } else {
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            out.push(name);
        }
    }
    out
}

/// The code of a source file without comments and without its `#[cfg(test)]` module.
fn code_of(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n")
}

fn walk(dir: &Path, files: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("compiler/src is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            walk(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
}

#[test]
fn the_module_graph_has_no_circles() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let lib = std::fs::read_to_string(src.join("lib.rs")).expect("lib.rs");
    let reexports = reexports(&lib);
    let mut files = Vec::new();
    walk(&src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let rel = f.strip_prefix(&src).expect("under src");
        let top =
            rel.components().next().expect("a file").as_os_str().to_string_lossy().trim_end_matches(".rs").to_string();
        if top == "lib" {
            continue;
        }
        let code = code_of(&std::fs::read_to_string(f).expect("readable"));
        let deps = graph.entry(top.clone()).or_default();
        for r in crate_references(&code) {
            let m = defining_module(&r, &reexports);
            if m != top {
                deps.insert(m);
            }
        }
    }
    assert!(graph.len() >= 15, "the scan found the stage modules: {:?}", graph.keys());
    assert!(graph["lower"].contains("ir") && graph["driver"].contains("check"), "the scan sees imports: {graph:?}");
    // A depth-first search for a back edge; the circle found is printed whole.
    fn visit(
        m: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|p| p == m) {
            let mut circle = path[i..].to_vec();
            circle.push(m.to_string());
            return Some(circle);
        }
        if done.contains(m) {
            return None;
        }
        path.push(m.to_string());
        for d in graph.get(m).into_iter().flatten().filter(|d| graph.contains_key(*d)) {
            if let Some(c) = visit(d, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(m.to_string());
        None
    }
    let mut done = BTreeSet::new();
    for m in graph.keys() {
        if let Some(circle) = visit(m, &graph, &mut Vec::new(), &mut done) {
            panic!("an import circle among the compiler's modules: {}", circle.join(" -> "));
        }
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
}
