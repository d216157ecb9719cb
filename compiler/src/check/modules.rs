//! Shading modules: `.weft` files of functions, structs and constants that a material's code,
//! or another module, imports.
//!
//! ```text
//! import weft::sheen;                    // qualified use: sheen::charlie_d(nh, alpha)
//! import weft::sheen::{charlie_d};       // the name itself: charlie_d(nh, alpha)
//! import lobes::{rim};                   // lobes.weft beside the importing file
//! import super::shared::lobes;           // ../shared/lobes.weft
//! ```
//!
//! `weft::NAME` is a module weft ships ([`BUILTIN_MODULES`], named `weft:NAME` in
//! diagnostics and by `weft show`); any other path is relative to the folder of the file that
//! imports it. This stage finds and parses every module a material reaches, once each, in an
//! order where a module comes after every module it imports, and reports missing modules and
//! cycles at the `import` that causes them. Names are resolved by the checker.

use crate::diag::{Code, Diagnostic, FileId, SourceMap, Span};
use crate::dsl::{self, ast};
use crate::material::{file_kind, read_text_into, Material};
use rustc_hash::FxHashMap as HashMap;
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;

/// The modules weft ships: `import weft::NAME`.
pub const BUILTIN_MODULES: &[(&str, &str)] = &[
    ("math", include_str!("../../stdlib/modules/math.weft")),
    ("color", include_str!("../../stdlib/modules/color.weft")),
    ("hash", include_str!("../../stdlib/modules/hash.weft")),
    ("ggx", include_str!("../../stdlib/modules/ggx.weft")),
    ("sheen", include_str!("../../stdlib/modules/sheen.weft")),
    ("thin_film", include_str!("../../stdlib/modules/thin_film.weft")),
    ("glint", include_str!("../../stdlib/modules/glint.weft")),
    ("strands", include_str!("../../stdlib/modules/strands.weft")),
    ("weave", include_str!("../../stdlib/modules/weave.weft")),
];

/// The `[code]` hook name that [`ast::Origin`]s of module items carry.
pub const MODULE_HOOK: &str = "module";

/// Longest chain of modules importing modules.
pub const MAX_IMPORT_DEPTH: usize = 16;

/// The text of shipped module `name` (without `weft:`), if weft ships one.
pub fn builtin_module(name: &str) -> Option<&'static str> {
    BUILTIN_MODULES.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// One module a material reaches.
pub(crate) struct Module {
    /// Its name in the source map and in diagnostics: `weft:sheen`, or the file's path.
    pub name: String,
    /// Its file in the source map.
    pub file: FileId,
    /// Its items, `import`s among them.
    pub items: Arc<Vec<ast::Item>>,
    /// Its imports, each with the index (in [`Modules::list`], always smaller than this
    /// module's own) of the module it names.
    pub imports: Vec<(ast::ImportDecl, usize)>,
    /// Its imports that named no readable module (reported already).
    pub failed: Vec<ast::ImportDecl>,
}

/// Every module a material reaches.
#[derive(Default)]
pub(crate) struct Modules {
    /// A module comes after every module it imports.
    pub list: Vec<Module>,
    /// The imports written in the material's `[code]` chunks: the declaration, the module
    /// it names, and the material (of the `extends` chain) whose chunk writes it.
    pub material: Vec<(ast::ImportDecl, usize, String)>,
    /// The material's imports that named no readable module (reported already).
    pub material_failed: Vec<ast::ImportDecl>,
}

/// Finds and parses the modules the parsed `chunks` of `material` import (one entry per
/// chunk of [`Material::code`], `None` for one that did not parse), and the modules those
/// import. Modules are read into `sources` and parsed through `cache`, once per source map.
pub(crate) fn resolve(
    material: &Material,
    chunks: &[Option<Arc<Vec<ast::Item>>>],
    sources: &mut SourceMap,
    cache: &mut dsl::ParseCache,
    diags: &mut Vec<Diagnostic>,
) -> Modules {
    let mut r = Resolver { sources, cache, diags, list: Vec::new(), done: HashMap::default(), stack: Vec::new() };
    let mut material_imports = Vec::new();
    let mut material_failed = Vec::new();
    for (chunk, items) in material.code.iter().zip(chunks) {
        let Some(items) = items else { continue };
        let at = Span::new(chunk.base, chunk.base + 1);
        let from = r.sources.locate(at).map(|(f, _)| r.sources.name(f).to_string()).unwrap_or_default();
        for item in items.iter() {
            if let ast::Item::Import(decl) = item {
                match r.import(decl, &from) {
                    Some(m) => material_imports.push((decl.clone(), m, chunk.material.clone())),
                    None => material_failed.push(decl.clone()),
                }
            }
        }
    }
    Modules { list: r.list, material: material_imports, material_failed }
}

/// Where a module's text comes from.
enum Source {
    Builtin(&'static str, &'static str),
    File(PathBuf),
}

struct Resolver<'a> {
    sources: &'a mut SourceMap,
    cache: &'a mut dsl::ParseCache,
    diags: &'a mut Vec<Diagnostic>,
    list: Vec<Module>,
    /// Modules read, by identity (`weft:NAME` or the canonical path), to their index.
    done: HashMap<String, usize>,
    /// The modules being resolved, outermost first: identity, name and the import that
    /// reached it.
    stack: Vec<(String, String, Span)>,
}

impl Resolver<'_> {
    /// The module `decl` (written in the file named `from`) names, read and resolved with
    /// everything it imports; `None` after reporting why it cannot be.
    fn import(&mut self, decl: &ast::ImportDecl, from: &str) -> Option<usize> {
        let (identity, source) = match locate(decl, from) {
            Ok(found) => found,
            Err(d) => {
                self.diags.push(d);
                return None;
            }
        };
        if let Some(&i) = self.done.get(&identity) {
            return Some(i);
        }
        if let Some(at) = self.stack.iter().position(|(id, ..)| *id == identity) {
            self.diags.push(self.cycle(decl, at));
            return None;
        }
        if self.stack.len() >= MAX_IMPORT_DEPTH {
            self.diags.push(
                Diagnostic::error(Code::ImportCycle, "modules import modules too deeply")
                    .at(decl.path_span(), format!("more than {MAX_IMPORT_DEPTH} levels of imports")),
            );
            return None;
        }
        let file = self.read(decl, &source)?;
        let name = self.sources.name(file).to_string();
        let text = self.sources.text(file).to_string();
        let origin = ast::Origin { material: name.clone(), hook: MODULE_HOOK.into() };
        let items = match self.cache.parse(&text, self.sources.base(file), &origin) {
            Ok(items) => items,
            Err(d) => {
                self.diags.push(toml_in_module(d, &text, self.sources, file));
                return None;
            }
        };
        self.stack.push((identity.clone(), name.clone(), decl.path_span()));
        let mut imports = Vec::new();
        let mut failed = Vec::new();
        for item in items.iter() {
            if let ast::Item::Import(inner) = item {
                match self.import(inner, &name) {
                    Some(m) => imports.push((inner.clone(), m)),
                    None => failed.push(inner.clone()),
                }
            }
        }
        self.stack.pop();
        self.list.push(Module { name, file, items, imports, failed });
        self.done.insert(identity, self.list.len() - 1);
        Some(self.list.len() - 1)
    }

    /// The module's file in the source map, read (once) if it is not there yet.
    fn read(&mut self, decl: &ast::ImportDecl, source: &Source) -> Option<FileId> {
        match source {
            Source::Builtin(name, text) => {
                let name = format!("weft:{name}");
                Some(self.sources.find(&name).unwrap_or_else(|| self.sources.add(name, *text)))
            }
            Source::File(path) => match self.sources.find(&path.display().to_string()) {
                Some(f) => Some(f),
                None => match read_text_into(self.sources, path, "module file") {
                    Ok(f) => Some(f),
                    Err(ds) => {
                        for mut d in ds {
                            if d.labels.is_empty() {
                                d = d.at(decl.path_span(), "imported here");
                            } else {
                                d = d.also(decl.path_span(), "imported here");
                            }
                            self.diags.push(d);
                        }
                        None
                    }
                },
            },
        }
    }

    /// The error for an import of the module `self.stack[at]`, which is being resolved.
    fn cycle(&self, decl: &ast::ImportDecl, at: usize) -> Diagnostic {
        let names: Vec<&str> = self.stack[at..].iter().map(|(_, n, _)| n.as_str()).collect();
        let mut d = Diagnostic::error(Code::ImportCycle, format!("import cycle through module `{}`", names[0]))
            .at(decl.path_span(), format!("imports `{}`, which imports this module", names[0]));
        for (_, name, span) in self.stack[at..].iter().rev() {
            if *span != Span::NONE {
                d = d.also(*span, format!("`{name}` imported here"));
            }
        }
        d.note(format!("the chain: {} -> {}", names.join(" -> "), names[0]))
    }
}

/// The identity and source of the module `decl` names, written in the file named `from`.
fn locate(decl: &ast::ImportDecl, from: &str) -> Result<(String, Source), Diagnostic> {
    let segments: Vec<&str> = decl.path.iter().map(|i| i.name.as_str()).collect();
    let shown = decl.path_text();
    if segments.first() == Some(&"weft") {
        let wanted = segments.get(1).copied().unwrap_or("");
        if let (2, Some((n, t))) = (segments.len(), BUILTIN_MODULES.iter().find(|(n, _)| *n == wanted)) {
            return Ok((format!("weft:{n}"), Source::Builtin(n, t)));
        }
        let list: Vec<String> = BUILTIN_MODULES.iter().map(|(n, _)| format!("weft::{n}")).collect();
        let d = Diagnostic::error(Code::ModuleNotFound, format!("weft ships no module `{shown}`"))
            .at(decl.path_span(), "no such module")
            .note(format!("the shipped modules are {}", list.join(", ")));
        return Err(match crate::diag::did_you_mean(wanted, BUILTIN_MODULES.iter().map(|(n, _)| *n)) {
            Some(k) => d.note(format!("help: did you mean `weft::{k}`?")),
            None => d,
        });
    }
    if from.starts_with("weft:") {
        return Err(Diagnostic::error(Code::ModuleNotFound, format!("a built-in file cannot import `{shown}`"))
            .at(decl.path_span(), "only `weft::` modules are reachable from here"));
    }
    let dir = Path::new(from).parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let mut path = dir.to_path_buf();
    let (last, folders) = segments.split_last().unwrap_or((&"", &[]));
    for s in folders {
        path.push(if *s == "super" { ".." } else { s });
    }
    let path = normalize(&path.join(format!("{last}.weft")));
    if *last == "super" || (file_kind(&path).is_none() && !path.is_file()) {
        return Err(not_found(decl, &path, last));
    }
    let identity = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone()).display().to_string();
    Ok((identity, Source::File(path)))
}

/// The error for a relative import that names no file, with the closest `.weft` file of
/// that folder (or the shipped module of that name).
fn not_found(decl: &ast::ImportDecl, path: &Path, last: &str) -> Diagnostic {
    let d = Diagnostic::error(Code::ModuleNotFound, format!("module `{}` not found", decl.path_text()))
        .at(decl.path_span(), format!("no file `{}`", path.display()));
    if builtin_module(last).is_some() && decl.path.len() == 1 {
        return d.note(format!("help: the module weft ships is `weft::{last}`"));
    }
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if dir.join(format!("{last}.toml")).is_file() {
        return d.note(format!(
            "`{last}.toml` is a material; a module is a `.weft` file of functions, structs and constants"
        ));
    }
    let stems: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.strip_suffix(".weft").map(str::to_string))
        .collect();
    match crate::diag::did_you_mean(last, stems.iter().map(String::as_str)) {
        Some(k) => d.note(format!("help: did you mean `{k}` ({k}.weft)?")),
        None => d,
    }
}

/// `a/b/../c` as `a/c`: module names in diagnostics stay short.
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.components().next_back(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

/// A module's syntax error, or, when the module is written like a material file (a TOML
/// table header), the error that says what a module may hold.
fn toml_in_module(d: Diagnostic, text: &str, sources: &SourceMap, file: FileId) -> Diagnostic {
    let header = text.lines().scan(0usize, |at, line| {
        let start = *at;
        *at += line.len() + 1;
        Some((start, line))
    });
    for (start, line) in header {
        let t = line.trim_start();
        if t.starts_with('[') && t.trim_end().ends_with(']') && !t.contains("[[") {
            let indent = line.len() - t.len();
            let span = sources.span(file, start + indent..start + line.trim_end().len());
            return Diagnostic::error(Code::ModuleContent, "a module is shading code, not a material file")
                .at(span, "a TOML table in a module")
                .note("params, textures, features and render state are declared by the material that imports the module; a module function takes what it needs as arguments");
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use crate::diag::{render_all, Code, SourceMap};
    use std::path::Path;

    /// Writes `files` (name, text) into a fresh folder and loads `m.toml` there.
    fn load(files: &[(&str, &str)]) -> (Result<crate::Frontend, Vec<crate::diag::Diagnostic>>, SourceMap) {
        let dir = tempfile::tempdir().expect("a temporary folder");
        for (name, text) in files {
            let path = dir.path().join(name);
            std::fs::create_dir_all(path.parent().expect("a folder")).expect("folder");
            std::fs::write(path, text).expect("written");
        }
        let mut sources = SourceMap::new();
        let fe = crate::load(&mut sources, &dir.path().join("m.toml"));
        (fe, sources)
    }

    fn material(code: &str) -> String {
        format!("[material]\nname = \"m\"\nextends = \"weft:standard\"\n\n[code]\nsurface = '''\n{code}\n'''\n")
    }

    fn wgsl(fe: &crate::Frontend) -> String {
        let key = crate::variants::default_key(&fe.material);
        let v = crate::compile_variant(fe, &key, &[crate::Target::Wgsl]).expect("the variant compiles");
        v.outputs.iter().map(|o| String::from_utf8_lossy(&o.bytes).to_string()).collect()
    }

    #[test]
    fn every_shipped_module_checks_clean() {
        let imports: String = super::BUILTIN_MODULES.iter().map(|(n, _)| format!("import weft::{n};\n")).collect();
        let (fe, sources) = load(&[("m.toml", &material(&format!("{imports}\nfn surface(s: inout Surface) {{}}")))]);
        if let Err(d) = fe {
            panic!("{}", render_all(&d, &sources));
        }
    }

    #[test]
    fn qualified_and_named_imports_reach_module_functions_and_keep_their_helpers_private() {
        let lobes = "import weft::math::{PI};\n\n/// twice\nfn helper(x: f32) -> f32 {\n    return 2.0 * x;\n}\n\nfn rim(nv: f32) -> f32 {\n    return helper(1.0 - nv) / PI;\n}\n";
        // The material has a `helper` of its own: the module's is another function.
        let code = "import lobes;\nimport weft::sheen::{charlie_d};\n\nfn helper(x: f32) -> f32 {\n    return x + 1.0;\n}\n\nfn surface(s: inout Surface) {\n    s.albedo *= lobes::rim(0.5) + charlie_d(0.5, 0.25) + helper(0.0);\n}";
        let (fe, sources) = load(&[("m.toml", &material(code)), ("lobes.weft", lobes)]);
        let fe = fe.unwrap_or_else(|d| panic!("{}", render_all(&d, &sources)));
        let names: Vec<&str> = fe.program.module_files.iter().map(|&f| sources.name(f)).collect();
        assert!(names.contains(&"weft:sheen") && names.iter().any(|n| n.ends_with("lobes.weft")), "{names:?}");
        let text = wgsl(&fe);
        assert!(text.contains("fn rim("), "{text}");
        assert!(text.contains("fn charlie_d("), "{text}");
        assert_eq!(text.matches("fn helper").count(), 2, "the module's helper and the material's: {text}");
        // Dead code stays dead: weft::sheen's other functions are not called.
        assert!(!text.contains("neubelt_visibility"), "{text}");
    }

    #[test]
    fn a_module_does_not_see_the_material_that_imports_it() {
        let lobes = "fn rim(nv: f32) -> f32 {\n    return surface_tangent_len(nv);\n}\n";
        let code = "import lobes::{rim};\n\nfn surface_tangent_len(x: f32) -> f32 {\n    return x;\n}\n\nfn surface(s: inout Surface) {\n    s.albedo *= rim(0.5);\n}";
        let (fe, _) = load(&[("m.toml", &material(code)), ("lobes.weft", lobes)]);
        let d = fe.err().expect("refused");
        assert_eq!(d.iter().map(|d| d.code).collect::<Vec<_>>(), [Code::UnknownFunction]);
    }

    #[test]
    fn a_child_overrides_a_name_its_parent_imports_with_the_same_signature() {
        let parent =
            material("import weft::math::{pow5};\n\nfn surface(s: inout Surface) {\n    s.albedo *= pow5(0.5);\n}")
                .replace("name = \"m\"", "name = \"parent\"");
        let child = "[material]\nname = \"m\"\nextends = \"parent\"\n\n[code]\nmine = '''\nfn pow5(x: f32) -> f32 {\n    return x * 7.0;\n}\n'''\n";
        let (fe, sources) = load(&[("m.toml", child), ("parent.toml", &parent)]);
        let fe = fe.unwrap_or_else(|d| panic!("{}", render_all(&d, &sources)));
        assert!(wgsl(&fe).contains("* 7f"), "the child's pow5 is called");
        let wrong = child.replace("fn pow5(x: f32) -> f32", "fn pow5(x: i32) -> f32").replace("x * 7.0", "7.0");
        let (fe, _) = load(&[("m.toml", &wrong), ("parent.toml", &parent)]);
        let d = fe.err().expect("refused");
        assert_eq!(d.iter().map(|d| d.code).collect::<Vec<_>>(), [Code::HookSignature]);
    }

    #[test]
    fn module_paths_resolve_relative_to_the_importing_file() {
        let inner = "import super::base::{one};\n\nfn two() -> f32 {\n    return one() * 2.0;\n}\n";
        let base = "fn one() -> f32 {\n    return 1.0;\n}\n";
        let code = "import lib::inner::{two};\n\nfn surface(s: inout Surface) {\n    s.alpha = two();\n}";
        let (fe, sources) = load(&[("m.toml", &material(code)), ("lib/inner.weft", inner), ("base.weft", base)]);
        let fe = fe.unwrap_or_else(|d| panic!("{}", render_all(&d, &sources)));
        let names: Vec<&str> =
            fe.program.module_files.iter().map(|&f| sources.name(f)).filter(|n| !n.starts_with("weft:")).collect();
        assert_eq!(names.len(), 2, "{names:?}");
        // `lib/../base.weft` is named `base.weft`, beside the material; callees come first.
        assert!(names[0].ends_with("base.weft") && !names[0].contains(".."), "{names:?}");
        assert!(Path::new(names[1]).ends_with("lib/inner.weft"), "{names:?}");
    }

    #[test]
    fn an_edited_module_changes_the_fingerprint_of_its_importers() {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let m = dir.path().join("m.toml");
        std::fs::write(
            &m,
            material("import lobes::{rim};\n\nfn surface(s: inout Surface) {\n    s.alpha = rim(0.5);\n}"),
        )
        .expect("written");
        let fingerprint = |rim: &str| {
            std::fs::write(
                dir.path().join("lobes.weft"),
                format!("fn rim(nv: f32) -> f32 {{\n    return {rim};\n}}\n"),
            )
            .expect("written");
            let mut sources = SourceMap::new();
            let fe = crate::load(&mut sources, &m).expect("loads");
            crate::fingerprint(&fe, &sources, &crate::Options::default())
        };
        let first = fingerprint("1.0 - nv");
        assert_eq!(first, fingerprint("1.0 - nv"), "the same files, the same fingerprint");
        assert_ne!(first, fingerprint("0.5 * nv"), "an edited module rebuilds its importers");
    }
}
