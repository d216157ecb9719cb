//! A crate's module graph read from its sources, for the architecture tests of the compiler,
//! the runtime and the CLI: every `crate::NAME` a module's code (not its tests or comments)
//! names, with the crate root's re-exports resolved to the module that defines them.
#![allow(dead_code)]

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The crate root's re-exports (lib.rs), by the module that defines them.
pub fn defining_module(name: &str, reexports: &BTreeMap<String, String>) -> String {
    reexports.get(name).cloned().unwrap_or_else(|| name.to_string())
}

/// `pub use MODULE::{A, B};` and `pub use MODULE::A;` in lib.rs.
pub fn reexports(lib: &str) -> BTreeMap<String, String> {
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
pub fn crate_references(code: &str) -> Vec<String> {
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
pub fn code_of(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines().filter(|l| !l.trim_start().starts_with("//")).collect::<Vec<_>>().join("\n")
}

pub fn walk(dir: &Path, files: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            walk(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
}

/// The graph of the crate whose sources are in `src` (root `root_file`, `lib.rs` or
/// `main.rs`): each top-level module and the modules it names.
pub fn graph_of(src: &Path, root_file: &str) -> BTreeMap<String, BTreeSet<String>> {
    let root = std::fs::read_to_string(src.join(root_file)).expect("the crate root");
    let reexports = reexports(&root);
    let mut files = Vec::new();
    walk(src, &mut files);
    let root_module = root_file.trim_end_matches(".rs");
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let rel = f.strip_prefix(src).expect("under src");
        let top =
            rel.components().next().expect("a file").as_os_str().to_string_lossy().trim_end_matches(".rs").to_string();
        if top == root_module {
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
    graph
}

/// An import circle of `graph`, printed whole (`a -> b -> a`), if it has one.
pub fn circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<String> {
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
    graph.keys().find_map(|m| visit(m, graph, &mut Vec::new(), &mut done)).map(|c| c.join(" -> "))
}
