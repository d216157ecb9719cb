//! Queries for editors, behind the language server `weft lsp`: analyse one material document
//! (its text as the editor holds it, parents from disk), then ask for diagnostics, hover,
//! completion, definitions and symbols at byte offsets of that text. Offsets and ranges here
//! are bytes of one file; positions inside the `'''` shading-code strings are positions in the
//! `.toml` file, as in every diagnostic.

use crate::check::typed::{EngineGlobal, Expr, ExprKind, Function, Program, Stmt, StmtPart, Ty};
use crate::check::{self, builtins};
use crate::diag::{Diagnostic, FileId, SourceMap, Span};
use crate::material::{self, FeatureMode, Material};
use crate::{Frontend, Options};
use std::ops::Range;
use std::path::Path;

/// One analysis of a material document.
pub struct Analysis {
    /// Every file read: the document, its parents, the built-in Standard and prelude.
    pub sources: SourceMap,
    /// The document.
    pub file: FileId,
    /// Problems in the document and its `extends` chain.
    pub diagnostics: Vec<Diagnostic>,
    /// The merged material, when its description loaded.
    pub material: Option<Material>,
    /// The checked program, as far as it checked (see [`check::check_partial`]).
    pub program: Option<Program>,
}

/// A byte range in one file of [`Analysis::sources`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    /// The file (one of [`Analysis::sources`]).
    pub file: FileId,
    /// Bytes of that file.
    pub range: Range<usize>,
}

/// What hovering shows: Markdown, and the range of the document it describes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hover {
    /// The text to show, Markdown.
    pub markdown: String,
    /// The bytes of the document it describes.
    pub range: Range<usize>,
}

/// What a completion item names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompletionKind {
    /// A `let`, `var`, argument or loop variable.
    Local,
    /// A material parameter (`param.NAME`).
    Param,
    /// A material texture (`texture.NAME`).
    Texture,
    /// A function of the program.
    Function,
    /// A builtin function.
    Builtin,
    /// A type or struct.
    Type,
    /// A feature (`feature.NAME`).
    Feature,
    /// A value of a feature.
    FeatureValue,
    /// A struct field or an engine uniform's member.
    Field,
    /// A keyword of the DSL.
    Keyword,
    /// A key or table of the material schema.
    Key,
}

/// One completion item.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Completion {
    /// What is inserted and shown.
    pub label: String,
    /// What it names.
    pub kind: CompletionKind,
    /// One line beside it: a type or signature.
    pub detail: String,
}

/// What an outline entry is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolKind {
    /// The material itself.
    Material,
    /// A parameter.
    Param,
    /// A texture.
    Texture,
    /// A feature.
    Feature,
    /// A pass.
    Pass,
    /// A DSL function.
    Function,
    /// A DSL struct.
    Struct,
}

/// One entry of the document outline; ranges are bytes of the document.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    /// Its name.
    pub name: String,
    /// One line beside it: a type or signature.
    pub detail: String,
    /// What it is.
    pub kind: SymbolKind,
    /// Bytes of the whole entry.
    pub range: Range<usize>,
    /// Bytes of its name (what an editor selects).
    pub selection: Range<usize>,
    /// Entries inside it (the members of a struct, the parameters of a material).
    pub children: Vec<Symbol>,
}

/// Analyses the material document `text`, whose path is `path` (parents in `extends` are
/// found beside it and read from disk). With `validate`, a document that checks is also
/// lowered and validated with naga for its default variants, so that every diagnostic
/// `weft check` gives appears.
pub fn analyze(path: &Path, text: &str, validate: bool) -> Analysis {
    if path.extension().is_some_and(|e| e == "weft") {
        return analyze_module(path, text);
    }
    let mut sources = SourceMap::new();
    let file = sources.add(path.display().to_string(), text);
    let mut analysis = Analysis { sources, file, diagnostics: Vec::new(), material: None, program: None };
    if text.len() > material::MAX_FILE_BYTES {
        analysis.diagnostics = material::parse_raw(&analysis.sources, file).err().unwrap_or_default();
        return analysis;
    }
    let material = match material::Loader::new(&mut analysis.sources).load_file(file, path, &mut Vec::new()) {
        Ok(m) => m,
        Err(d) => {
            analysis.diagnostics = d;
            return analysis;
        }
    };
    let (program, mut diags) =
        check::check_partial(&material, &mut analysis.sources, &mut crate::ParseCache::default());
    if validate && !diags.iter().any(Diagnostic::is_error) {
        let fe = Frontend::new(material.clone(), program.clone());
        if let Err(d) = crate::compile_material(fe, &Options { targets: Vec::new(), ..Options::default() }) {
            diags.extend(d);
        }
    }
    analysis.diagnostics = diags;
    analysis.material = Some(material);
    analysis.program = Some(program);
    analysis
}

/// Analyses the shading-module document `text` at `path` (a `.weft` file): checked as a
/// material beside it that imports it would check it (its own imports resolved from its
/// folder and `weft:`), with the document's text, not the file's. The diagnostics are
/// those that point into the module; hover, go-to-definition and completion see its
/// functions, structs and constants.
pub fn analyze_module(path: &Path, text: &str) -> Analysis {
    let mut sources = SourceMap::new();
    let file = sources.add(path.display().to_string(), text);
    let mut analysis = Analysis { sources, file, diagnostics: Vec::new(), material: None, program: None };
    let stem = path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
    if !material::is_identifier(&stem) {
        analysis.diagnostics.push(
            Diagnostic::error(
                crate::diag::Code::InvalidName,
                format!("`{stem}.weft` cannot be imported: its name is not an identifier"),
            )
            .at(analysis.sources.span(file, 0..0), "rename the file: ASCII letters, digits and `_`"),
        );
        return analysis;
    }
    let host_path = path.with_file_name(format!("{stem}.module-check.toml"));
    let host = format!(
        "[material]\nname = \"module_check\"\nextends = \"weft:standard\"\n\n[code]\nimports = '''\nimport {stem};\n'''\n"
    );
    let host_file = analysis.sources.add(host_path.display().to_string(), host);
    let material = match material::Loader::new(&mut analysis.sources).load_file(host_file, &host_path, &mut Vec::new())
    {
        Ok(m) => m,
        Err(d) => {
            analysis.diagnostics = d;
            return analysis;
        }
    };
    let (program, diags) = check::check_partial(&material, &mut analysis.sources, &mut crate::ParseCache::default());
    // What points into the module (or has no place); not the host's own lines.
    analysis.diagnostics = diags
        .into_iter()
        .filter(|d| {
            let primary = d.labels.iter().find(|l| l.primary).or(d.labels.first());
            primary.is_none_or(|l| analysis.sources.locate(l.span).map(|(f, _)| f) != Some(host_file))
        })
        .collect();
    analysis.material = Some(material);
    analysis.program = Some(program);
    analysis
}

/// The identifier around byte `offset` of `text` and its range.
pub fn word_at(text: &str, offset: usize) -> Option<(Range<usize>, &str)> {
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let bytes = text.as_bytes();
    let offset = offset.min(bytes.len());
    let mut start = offset;
    while start > 0 && is_word(bytes[start - 1]) {
        start -= 1;
    }
    let mut end = offset;
    while end < bytes.len() && is_word(bytes[end]) {
        end += 1;
    }
    (start < end && !bytes[start].is_ascii_digit()).then(|| (start..end, &text[start..end]))
}

/// Whether byte `offset` of a material file lies inside a `'''` shading-code string.
pub fn in_code(text: &str, offset: usize) -> bool {
    text.get(..offset.min(text.len())).is_some_and(|t| t.matches("'''").count() % 2 == 1)
}

/// Every expression of `stmts`, outermost first.
fn walk_stmts<'a>(stmts: &'a [Stmt], f: &mut dyn FnMut(&'a Expr)) {
    for s in stmts {
        s.for_each_part(|p| match p {
            StmtPart::Expr(e) => walk_expr(e, f),
            StmtPart::Block(b) => walk_stmts(b, f),
        });
    }
}

fn walk_expr<'a>(e: &'a Expr, f: &mut dyn FnMut(&'a Expr)) {
    f(e);
    e.for_each_child(|x| walk_expr(x, f));
}

fn contains(span: Span, g: u32) -> bool {
    !span.is_none() && span.start <= g && g <= span.end
}

fn numbers(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
    if parts.len() == 1 {
        parts[0].clone()
    } else {
        format!("[{}]", parts.join(", "))
    }
}

/// `fn name(a: T, inout b: U) -> R`.
pub fn signature(program: &Program, f: &Function) -> String {
    let params: Vec<String> = f
        .params
        .iter()
        .map(|p| format!("{}{}: {}", if p.inout { "inout " } else { "" }, p.name, program.ty_name(&p.ty)))
        .collect();
    let ret = if f.ret == Ty::Void { String::new() } else { format!(" -> {}", program.ty_name(&f.ret)) };
    format!("fn {}({}){ret}", f.name, params.join(", "))
}

/// The documented forms of a builtin, for hover and completion.
pub fn builtin_signature(name: &str) -> Option<&'static str> {
    builtins::signature(name).map(|s| s.shape)
}

const KEYWORDS: &[&str] = &[
    "fn", "let", "var", "const", "struct", "if", "else", "for", "in", "return", "break", "continue", "discard", "true",
    "false", "inout", "feature",
];

const TYPES: &[&str] = &[
    "f32",
    "i32",
    "u32",
    "bool",
    "vec2",
    "vec3",
    "vec4",
    "mat3x3",
    "mat4x4",
    "array",
    "vec2<f32>",
    "vec3<f32>",
    "vec4<f32>",
];

/// Keys of the material schema by table (the header's first part); `""` is the top level.
const SCHEMA: &[(&str, &[&str])] = &[
    ("", &["material", "params", "textures", "features", "variants", "code", "gltf", "openpbr"]),
    ("material", &["name", "extends", "doc", "queue", "blend", "depth_write", "cull", "passes"]),
    ("material.passes", &["name", "instances", "queue", "blend", "depth_write", "cull"]),
    ("params", &["type", "default", "range", "label", "doc", "group", "unit"]),
    ("textures", &["dimension", "color", "fallback", "feature", "label", "doc", "group"]),
    ("features", &["values", "default", "mode", "label", "doc", "group", "requires", "excludes", "state"]),
    ("variants", &["build"]),
    (
        "gltf",
        &[
            "field",
            "param",
            "expr",
            "value",
            "feature",
            "texture",
            "note",
            "scale",
            "offset",
            "strength",
            "when",
            "import",
            "values",
            "present",
            "bake",
            "transform",
            "set",
        ],
    ),
    (
        "openpbr",
        &[
            "field",
            "param",
            "expr",
            "value",
            "feature",
            "texture",
            "note",
            "scale",
            "offset",
            "strength",
            "when",
            "import",
            "values",
            "present",
            "bake",
            "transform",
            "set",
        ],
    ),
];

impl Analysis {
    fn global(&self, offset: usize) -> u32 {
        self.sources.base(self.file) + offset as u32
    }

    /// The place of a global span, if it has one.
    pub fn place(&self, span: Span) -> Option<Place> {
        let (file, range) = self.sources.locate(span)?;
        Some(Place { file, range })
    }

    /// The document range of a global span (None when it is in another file).
    fn local(&self, span: Span) -> Option<Range<usize>> {
        self.place(span).filter(|p| p.file == self.file).map(|p| p.range)
    }

    fn text(&self) -> &str {
        self.sources.text(self.file)
    }

    /// The function whose body holds global offset `g`, and the smallest expression there.
    fn expr_at(&self, g: u32) -> Option<(&Function, Option<&Expr>)> {
        let program = self.program.as_ref()?;
        let f = program.functions.iter().filter(|f| contains(f.span, g)).min_by_key(|f| f.span.end - f.span.start)?;
        let mut best: Option<&Expr> = None;
        walk_stmts(&f.body, &mut |e| {
            if contains(e.span, g) && best.is_none_or(|b| e.span.end - e.span.start <= b.span.end - b.span.start) {
                best = Some(e);
            }
        });
        Some((f, best))
    }

    /// The `///` lines right above the item at global span `item`, without their markers.
    fn doc_comment(&self, item: Span) -> Option<String> {
        let (file, range) = self.sources.locate(item)?;
        let text = self.sources.text(file);
        let above = &text[..text[..range.start].rfind('\n').unwrap_or(0)];
        let mut lines: Vec<&str> = above
            .lines()
            .rev()
            .map(str::trim)
            .take_while(|l| l.starts_with("///"))
            .map(|l| l.trim_start_matches('/').trim())
            .collect();
        lines.reverse();
        (!lines.is_empty()).then(|| lines.join("\n"))
    }

    /// The function named `name` in the program.
    fn function_named(&self, name: &str) -> Option<&Function> {
        let p = self.program.as_ref()?;
        p.function(name).map(|i| &p.functions[i])
    }

    /// Where an inherited definition of hook `name` is written (a parent's code chunk).
    fn inherited_fn(&self, name: &str, not_in: u32) -> Option<(Span, String, String)> {
        let m = self.material.as_ref()?;
        let needle = format!("fn {name}(");
        // A declaration starts its line (a mention in a comment or a string does not).
        let declared_at = |text: &str| {
            text.match_indices(&needle).map(|(i, _)| i).find(|&i| {
                let line_start = text[..i].rfind('\n').map_or(0, |n| n + 1);
                text[line_start..i].trim().is_empty()
            })
        };
        for chunk in &m.code {
            if let Some(i) = declared_at(&chunk.text) {
                let start = chunk.base + i as u32;
                if chunk.base <= not_in && not_in <= chunk.base + chunk.text.len() as u32 {
                    continue;
                }
                let line = chunk.text[i..].lines().next().unwrap_or("").trim_end_matches('{').trim().to_string();
                return Some((Span::new(start + 3, start + 3 + name.len() as u32), line, chunk.material.clone()));
            }
        }
        None
    }

    /// Hover at byte `offset` of the document.
    pub fn hover(&self, offset: usize) -> Option<Hover> {
        let g = self.global(offset);
        let m = self.material.as_ref()?;
        if let Some((f, e)) = self.expr_at(g) {
            let program = self.program.as_ref()?;
            if let Some(e) = e {
                let range = self.local(e.span)?;
                return Some(Hover { markdown: self.expr_hover(program, f, e, range.start), range });
            }
            return self.name_hover(program, f, g, offset);
        }
        // The material description: a param, texture or feature table.
        if let Some(i) = m.params.iter().position(|p| contains(p.span, g)) {
            return Some(Hover { markdown: self.param_doc(i), range: self.local(m.params[i].span)? });
        }
        if let Some(i) = m.textures.iter().position(|t| contains(t.span, g)) {
            return Some(Hover { markdown: self.texture_doc(i), range: self.local(m.textures[i].span)? });
        }
        if let Some(i) = m.features.iter().position(|f| contains(f.span, g)) {
            return Some(Hover { markdown: self.feature_doc(i), range: self.local(m.features[i].span)? });
        }
        None
    }

    /// The hover of expression `e` in function `f` (`at`: its start in the document).
    fn expr_hover(&self, program: &Program, f: &Function, e: &Expr, at: usize) -> String {
        let ty = program.ty_name(&e.ty);
        match &e.kind {
            ExprKind::Param(i) => self.param_doc(*i),
            ExprKind::Texture(i) => self.texture_doc(*i),
            ExprKind::FeatureIs { feature, .. } => self.feature_doc(*feature),
            ExprKind::Local(id) => local_hover(program, &f.locals[*id]),
            ExprKind::Arg(i) => {
                let p = &f.params[*i as usize];
                code(&format!("{}{}: {}", if p.inout { "inout " } else { "" }, p.name, program.ty_name(&p.ty)))
                    + &format!("\n\nparameter of `{}`", f.name)
            }
            ExprKind::Field(base, idx) => match &base.ty {
                Ty::Struct(s) => {
                    let def = &program.structs[*s];
                    let (name, fty) = &def.fields[*idx as usize];
                    code(&format!("{}.{name}: {}", def.name, program.ty_name(fty)))
                }
                _ => code(&ty),
            },
            ExprKind::Call(fi, _) => {
                let callee = &program.functions[*fi];
                let doc = self.doc_comment(callee.span).map(|d| format!("\n\n{d}")).unwrap_or_default();
                let place = if crate::check::names::from_module(&callee.origin) {
                    format!("\n\nfrom module `{}`", callee.origin.material)
                } else {
                    format!("\n\n[code] {} of `{}`", callee.origin.hook, callee.origin.material)
                };
                code(&signature(program, callee)) + &doc + &place
            }
            ExprKind::Builtin(_, args) => {
                let name = word_at(self.text(), at).map(|(_, w)| w).unwrap_or("builtin");
                let types: Vec<String> = args.iter().map(|a| program.ty_name(&a.ty)).collect();
                let general = builtin_signature(name).map(|s| format!("\n\nbuiltin `{name}{s}`")).unwrap_or_default();
                code(&format!("{name}({}) -> {ty}", types.join(", "))) + &general
            }
            ExprKind::Engine(g) => {
                code(&format!("{}: {ty}", format!("{g:?}").to_lowercase()))
                    + "\n\nprovided by the engine (docs/manifest.md)"
            }
            _ => code(&ty),
        }
    }

    /// The hover of a name in `f` that is no expression: a local's declaration, the
    /// function's own name (and the hook it overrides), a struct or a builtin.
    fn name_hover(&self, program: &Program, f: &Function, g: u32, offset: usize) -> Option<Hover> {
        if let Some(l) = f.locals.iter().find(|l| contains(l.span, g)) {
            return Some(Hover { markdown: local_hover(program, l), range: self.local(l.span)? });
        }
        let (range, word) = word_at(self.text(), offset)?;
        if word == f.name {
            let mut md = code(&signature(program, f));
            if let Some((_, line, parent)) = self.inherited_fn(&f.name, f.span.start) {
                md += &format!("\n\noverrides `{line}` of `{parent}`");
            }
            return Some(Hover { markdown: md, range });
        }
        if let Some(s) = program.struct_id(word) {
            let def = &program.structs[s];
            let fields: Vec<String> =
                def.fields.iter().map(|(n, t)| format!("    {n}: {},", program.ty_name(t))).collect();
            return Some(Hover {
                markdown: code(&format!("struct {} {{\n{}\n}}", def.name, fields.join("\n"))),
                range,
            });
        }
        builtin_signature(word).map(|sig| Hover { markdown: code(&format!("{word}{sig}")), range })
    }

    fn param_doc(&self, i: usize) -> String {
        let Some(m) = self.material.as_ref() else { return String::new() };
        let p = &m.params[i];
        let mut s = format!("```weft\nparam {}: {}\n```\n", p.name, p.ty.name());
        s += &format!("\ndefault `{}`", numbers(&p.default));
        if let Some([lo, hi]) = p.range {
            s += &format!(", range `[{lo}, {hi}]`");
        }
        if let Some(u) = &p.unit {
            s += &format!(", unit {u}");
        }
        for t in [&p.label, &p.doc] {
            if !t.is_empty() {
                s += &format!("\n\n{t}");
            }
        }
        s
    }

    fn texture_doc(&self, i: usize) -> String {
        let Some(m) = self.material.as_ref() else { return String::new() };
        let t = &m.textures[i];
        let mut s = format!(
            "```weft\ntexture {}: {}\n```\n\n{:?} colour space, fallback {:?}",
            t.name,
            if t.dim == material::TextureDimension::Cube { "texture_cube" } else { "texture_2d" },
            t.color,
            t.fallback
        )
        .to_lowercase();
        if let Some((f, v)) = t.feature {
            s += &format!("; bound when `{}={}`", m.features[f].name, m.features[f].values[v]);
        }
        for x in [&t.label, &t.doc] {
            if !x.is_empty() {
                s += &format!("\n\n{x}");
            }
        }
        s
    }

    fn feature_doc(&self, i: usize) -> String {
        let Some(m) = self.material.as_ref() else { return String::new() };
        let f = &m.features[i];
        let mode = if f.mode == FeatureMode::Static { "static" } else { "dynamic" };
        let mut s = format!(
            "```weft\nfeature {}: {}\n```\n\n{mode}; default `{}`",
            f.name,
            f.values.join(" | "),
            f.values[f.default]
        );
        for x in [&f.label, &f.doc] {
            if !x.is_empty() {
                s += &format!("\n\n{x}");
            }
        }
        s
    }

    /// Where the thing at byte `offset` of the document is defined: a param's, texture's or
    /// feature's table, a local's `let`, a function, a struct, an inherited hook, a parent
    /// material (from `extends`). The place may be in a parent file or a built-in
    /// (`weft:standard`, `weft:prelude`).
    pub fn definition(&self, offset: usize) -> Option<Place> {
        if let Some(p) = self.import_target(offset) {
            return Some(p);
        }
        let g = self.global(offset);
        let m = self.material.as_ref()?;
        let program = self.program.as_ref();
        if let Some((f, e)) = self.expr_at(g) {
            if let (Some(e), Some(program)) = (e, program) {
                let span = match &e.kind {
                    ExprKind::Param(i) => Some(m.params[*i].span),
                    ExprKind::Texture(i) => Some(m.textures[*i].span),
                    ExprKind::FeatureIs { feature, .. } => Some(m.features[*feature].span),
                    ExprKind::Local(id) => Some(f.locals[*id].span),
                    ExprKind::Call(fi, _) => Some(program.functions[*fi].name_span),
                    ExprKind::Field(base, _) => match &base.ty {
                        Ty::Struct(s) => Some(program.structs[*s].span),
                        _ => None,
                    },
                    ExprKind::Engine(_) => program.struct_id(&program.ty_name(&e.ty)).map(|s| program.structs[s].span),
                    _ => None,
                };
                if let Some(p) = span.and_then(|s| self.place(s)) {
                    return Some(p);
                }
            }
            let (_, word) = word_at(self.text(), offset)?;
            if word == f.name {
                return self.inherited_fn(word, f.span.start).and_then(|(s, _, _)| self.place(s));
            }
            if let Some(program) = program {
                if let Some(s) = program.struct_id(word) {
                    return self.place(program.structs[s].span);
                }
                if let Some(callee) = self.function_named(word) {
                    return self.place(callee.name_span);
                }
            }
            return None;
        }
        // `extends = "parent"`: the parent's file.
        let text = self.text();
        let line_start = text[..offset.min(text.len())].rfind('\n').map_or(0, |i| i + 1);
        let line = text[line_start..].lines().next().unwrap_or("");
        if line.trim_start().starts_with("extends") && m.files.len() > 1 {
            return Some(Place { file: m.files[1], range: 0..0 });
        }
        None
    }

    /// On an `import` line: the module a path segment names (its file), or the definition of
    /// a name in its braces (`import weft::sheen::{charlie_sheen};`).
    fn import_target(&self, offset: usize) -> Option<Place> {
        let text = self.text();
        let line_start = text[..offset.min(text.len())].rfind('\n').map_or(0, |i| i + 1);
        let line = text[line_start..].lines().next().unwrap_or("");
        let rest = line.trim_start().strip_prefix("import ")?;
        let (range, word) = word_at(text, offset)?;
        let path_text = rest.split(['{', ';']).next().unwrap_or("").trim().trim_end_matches("::");
        let segments: Vec<&str> = path_text.split("::").map(str::trim).collect();
        let file = self.module_file(&segments)?;
        let in_braces = line[..(range.start - line_start).min(line.len())].contains('{');
        if in_braces {
            let program = self.program.as_ref()?;
            let f = program.functions.iter().find(|f| {
                f.name == word && self.sources.locate(f.name_span).is_some_and(|(in_file, _)| in_file == file)
            });
            let s = program
                .structs
                .iter()
                .find(|s| s.name == word && self.sources.locate(s.span).is_some_and(|(in_file, _)| in_file == file));
            return f.map(|f| f.name_span).or(s.map(|s| s.span)).and_then(|sp| self.place(sp));
        }
        Some(Place { file, range: 0..0 })
    }

    /// The file of the module `segments` names from this document, when it was read.
    fn module_file(&self, segments: &[&str]) -> Option<FileId> {
        if segments.first() == Some(&"weft") {
            return self.sources.find(&format!("weft:{}", segments[1..].join("::")));
        }
        let doc = Path::new(self.sources.name(self.file));
        let mut dir = doc.parent()?.to_path_buf();
        let mut names = segments;
        while names.first() == Some(&"super") {
            dir = dir.parent()?.to_path_buf();
            names = &names[1..];
        }
        let (last, parents) = names.split_last()?;
        let path = parents.iter().fold(dir, |d, s| d.join(s)).join(format!("{last}.weft"));
        self.sources.find(&path.display().to_string())
    }

    /// The document outline: the material, then its own params, textures, features, passes,
    /// functions and structs (inherited ones live in their own files).
    pub fn symbols(&self) -> Vec<Symbol> {
        let Some(m) = self.material.as_ref() else { return Vec::new() };
        let mut children = Vec::new();
        let mut push = |name: &str, detail: String, kind: SymbolKind, span: Span, selection: Span| {
            if let (Some(range), Some(selection)) = (self.local(span), self.local(selection)) {
                children.push(Symbol { name: name.to_string(), detail, kind, range, selection, children: Vec::new() });
            }
        };
        for p in &m.params {
            push(&p.name, p.ty.name().to_string(), SymbolKind::Param, p.span, p.span);
        }
        for t in &m.textures {
            push(&t.name, "texture".into(), SymbolKind::Texture, t.span, t.span);
        }
        for f in &m.features {
            push(&f.name, f.values.join(" | "), SymbolKind::Feature, f.span, f.span);
        }
        for p in &m.passes {
            push(&p.name, format!("{} instance(s)", p.instances), SymbolKind::Pass, p.span, p.span);
        }
        if let Some(program) = &self.program {
            for f in &program.functions {
                push(&f.name, signature(program, f), SymbolKind::Function, f.span, f.name_span);
            }
            for s in &program.structs {
                push(&s.name, "struct".into(), SymbolKind::Struct, s.span, s.span);
            }
        }
        children.sort_by_key(|s| s.range.start);
        let whole = 0..self.text().len();
        let selection = self.local(m.name_span).unwrap_or(0..0);
        vec![Symbol {
            name: m.name.clone(),
            detail: m.chain.get(1).map(|p| format!("extends {p}")).unwrap_or_default(),
            kind: SymbolKind::Material,
            range: whole,
            selection,
            children,
        }]
    }
}

/// Completions at byte `offset` of `text` (the document as the editor holds it now), using
/// `known` (the latest analysis that loaded and checked, perhaps of an older text: while one
/// types, the current text rarely parses).
pub fn completions(known: &Analysis, text: &str, offset: usize) -> Vec<Completion> {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let Some(m) = known.material.as_ref() else { return Vec::new() };
    if !in_code(text, offset) {
        return schema_completions(before);
    }
    // The word being typed, and what stands before it.
    let word_start = before.rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).map_or(0, |i| i + 1);
    let lead = before[..word_start].trim_end_matches(' ');
    if let Some(features) = feature_completions(m, lead) {
        return features;
    }
    // The function around the cursor (by its `fn NAME(` text).
    let enclosing = before
        .rmatch_indices("fn ")
        .find_map(|(i, _)| word_at(before, i + 3).map(|(_, w)| w))
        .and_then(|name| known.function_named(name));
    // `a.b.` : fields of a struct, components of a vector.
    if let Some(chain) = lead.strip_suffix('.') {
        let Some(program) = known.program.as_ref() else { return Vec::new() };
        return member_completions(m, program, enclosing, chain);
    }
    let document = known.file;
    let in_document = |f: &Function| known.sources.locate(f.name_span).is_some_and(|(file, _)| file == document);
    name_completions(m, known.program.as_ref(), enclosing, &in_document)
}

/// The names the material's code imports by name (`import a::{x, y};`) and the qualifiers
/// of its whole-module imports (`import weft::sheen;` gives `sheen`), from its chain's code.
fn imported_names(m: &Material) -> (Vec<String>, Vec<String>) {
    let (mut named, mut qualifiers) = (Vec::new(), Vec::new());
    for line in m.code.iter().flat_map(|c| c.text.lines()) {
        let Some(rest) = line.trim().strip_prefix("import ") else { continue };
        let rest = rest.trim_end_matches(';').trim();
        match rest.split_once('{') {
            Some((_, names)) => named
                .extend(names.trim_end_matches('}').split(',').map(|n| n.trim().to_string()).filter(|n| !n.is_empty())),
            None => qualifiers.extend(rest.rsplit("::").next().map(|q| q.trim().to_string())),
        }
    }
    (named, qualifiers)
}

/// The qualifier a module function is reached by (`sheen` for `weft:sheen`, `lobes` for
/// `.../lobes.weft`).
fn module_qualifier(f: &Function) -> &str {
    let name = f.origin.material.rsplit(['/', '\\', ':']).next().unwrap_or("");
    name.strip_suffix(".weft").unwrap_or(name)
}

fn item(label: &str, kind: CompletionKind, detail: String) -> Completion {
    Completion { label: label.into(), kind, detail }
}

/// After `feature.`: the features; after `feature.F ==` (or `!=`): F's values.
fn feature_completions(m: &Material, lead: &str) -> Option<Vec<Completion>> {
    if lead.ends_with("feature.") {
        return Some(m.features.iter().map(|f| item(&f.name, CompletionKind::Feature, f.values.join(" | "))).collect());
    }
    let rest = lead.strip_suffix("==").or_else(|| lead.strip_suffix("!="))?.trim_end();
    let name_start = rest.rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).map_or(0, |i| i + 1);
    if !rest[..name_start].ends_with("feature.") {
        return None;
    }
    let f = &m.features[m.feature(&rest[name_start..])?];
    Some(f.values.iter().map(|v| item(v, CompletionKind::FeatureValue, f.name.clone())).collect())
}

/// After `a.b.`: the fields of the struct or the components of the vector the chain names
/// (a local or parameter of `enclosing`, an engine uniform, a material param).
fn member_completions(m: &Material, program: &Program, enclosing: Option<&Function>, chain: &str) -> Vec<Completion> {
    let chain_start = chain.rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.')).map_or(0, |i| i + 1);
    let mut parts = chain[chain_start..].split('.');
    let root = parts.next().unwrap_or("");
    let mut ty = enclosing.and_then(|f| {
        f.locals
            .iter()
            .rev()
            .find(|l| l.name == root)
            .map(|l| l.ty.clone())
            .or_else(|| f.params.iter().find(|p| p.name == root).map(|p| p.ty.clone()))
    });
    if ty.is_none() {
        ty = match root {
            _ if EngineGlobal::named(root).is_some() => EngineGlobal::named(root)
                .and_then(EngineGlobal::struct_name)
                .and_then(|s| program.struct_id(s))
                .map(Ty::Struct),
            _ => m.param(root).map(|i| Ty::of_param(m.params[i].ty)),
        };
    }
    for field in parts {
        ty = match ty {
            Some(Ty::Struct(s)) => program.structs[s].fields.iter().find(|(n, _)| n == field).map(|(_, t)| t.clone()),
            Some(Ty::Vector(_, s)) if field.len() == 1 => Some(Ty::Scalar(s)),
            Some(Ty::Vector(_, s)) => Some(Ty::Vector(field.len() as u8, s)),
            _ => None,
        };
    }
    match ty {
        Some(Ty::Struct(s)) => {
            program.structs[s].fields.iter().map(|(n, t)| item(n, CompletionKind::Field, program.ty_name(t))).collect()
        }
        Some(Ty::Vector(n, s)) => ["x", "y", "z", "w", "r", "g", "b", "a"]
            .iter()
            .enumerate()
            .filter(|(i, _)| i % 4 < n as usize)
            .map(|(_, c)| item(c, CompletionKind::Field, s.name().to_string()))
            .collect(),
        _ => Vec::new(),
    }
}

/// Every name the cursor may start: locals and parameters of `enclosing`, material params
/// and textures, functions, structs, builtins, types, keywords and the engine globals.
/// The names visible at the cursor: locals, params, textures, the chain's functions and
/// structs, what it imports from modules (by name, or qualified: `sheen::charlie_d`; a
/// module's helpers it does not import are not offered), and, in a module document, the
/// module's own functions; builtins, types, keywords and the engine's globals.
fn name_completions(
    m: &Material,
    program: Option<&Program>,
    enclosing: Option<&Function>,
    in_document: &dyn Fn(&Function) -> bool,
) -> Vec<Completion> {
    let mut out = Vec::new();
    if let (Some(f), Some(program)) = (enclosing, program) {
        for p in &f.params {
            out.push(item(&p.name, CompletionKind::Local, program.ty_name(&p.ty)));
        }
        for l in &f.locals {
            if !out.iter().any(|c: &Completion| c.label == l.name) {
                out.push(item(&l.name, CompletionKind::Local, program.ty_name(&l.ty)));
            }
        }
    }
    for p in &m.params {
        out.push(item(&p.name, CompletionKind::Param, format!("param {}", p.ty.name())));
    }
    for t in &m.textures {
        out.push(item(&t.name, CompletionKind::Texture, "texture".into()));
    }
    if let Some(program) = program {
        let (named, qualifiers) = imported_names(m);
        for f in &program.functions {
            let label = if f.origin.hook != check::modules::MODULE_HOOK || in_document(f) || named.contains(&f.name) {
                f.name.clone()
            } else if qualifiers.iter().any(|q| q == module_qualifier(f)) {
                format!("{}::{}", module_qualifier(f), f.name)
            } else {
                continue;
            };
            out.push(item(&label, CompletionKind::Function, signature(program, f)));
        }
        for s in program.structs.iter().filter(|s| !s.module || named.contains(&s.name)) {
            out.push(item(&s.name, CompletionKind::Type, "struct".into()));
        }
    }
    for b in builtins::names() {
        out.push(item(b, CompletionKind::Builtin, builtin_signature(b).map(|s| format!("{b}{s}")).unwrap_or_default()));
    }
    for t in TYPES {
        out.push(item(t, CompletionKind::Type, "type".into()));
    }
    for k in KEYWORDS {
        out.push(item(k, CompletionKind::Keyword, "keyword".into()));
    }
    for (g, d) in [("frame", "camera and lights"), ("draw", "object transform"), ("environment", "reflection map")] {
        out.push(item(g, CompletionKind::Local, format!("engine: {d}")));
    }
    out
}

/// DSL code as hover markdown.
fn code(s: &str) -> String {
    format!("```weft\n{s}\n```")
}

/// A local's hover: `let` or `var`, its name and type.
fn local_hover(program: &Program, l: &crate::check::typed::Local) -> String {
    code(&format!("{} {}: {}", if l.mutable { "var" } else { "let" }, l.name, program.ty_name(&l.ty)))
}

/// Keys of the material schema for the table the cursor is in, when the cursor starts a key.
fn schema_completions(before: &str) -> Vec<Completion> {
    let line = before.rsplit('\n').next().unwrap_or("");
    let header = before
        .lines()
        .rev()
        .skip(1)
        .find_map(|l| {
            let l = l.trim();
            l.strip_prefix('[')
                .map(|h| h.trim_start_matches('[').trim_end_matches(']').trim_end_matches(']').to_string())
        })
        .unwrap_or_default();
    let table = if line.trim_start().starts_with('[') {
        ""
    } else if header == "material.passes" {
        "material.passes"
    } else {
        header.split('.').next().unwrap_or("")
    };
    if line.contains('=') || (table == "code" && !line.trim_start().starts_with('[')) {
        return Vec::new();
    }
    SCHEMA
        .iter()
        .find(|(t, _)| *t == table)
        .map(|(_, keys)| {
            keys.iter()
                .map(|k| Completion {
                    label: k.to_string(),
                    kind: CompletionKind::Key,
                    detail: if table.is_empty() { "table".into() } else { format!("[{table}] key") },
                })
                .collect()
        })
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_and_code_strings_are_found_by_offset() {
        let text = "a = 1\nsurface = '''\nfn f() { let x_1 = 2; }\n'''\nb = 2\n";
        let at = text.find("x_1").expect("x_1") + 1;
        assert_eq!(word_at(text, at), Some((at - 1..at + 2, "x_1")));
        assert_eq!(word_at(text, text.find("2;").expect("2")), None, "numbers are no names");
        assert!(in_code(text, at));
        assert!(!in_code(text, text.find("b =").expect("b")));
        assert!(!in_code(text, 0));
    }

    /// The keys completion offers are the schema's, table by table: a bogus key in each table
    /// makes serde list the keys it accepts, which must be the completion table's.
    #[test]
    fn completion_keys_are_the_schema_keys() {
        let base = "[material]\nname = \"m\"\n";
        for (table, keys) in SCHEMA {
            let text = match *table {
                "" => format!("{base}zzz = 1\n")
                    .replace("[material]\nname = \"m\"\nzzz = 1\n", "zzz = 1\n[material]\nname = \"m\"\n"),
                "material" => format!("{base}zzz = 1\n"),
                "material.passes" => format!("{base}[[material.passes]]\nname = \"p\"\nzzz = 1\n"),
                "gltf" | "openpbr" => format!("{base}[[{table}]]\nzzz = 1\n"),
                t => format!("{base}[{t}{}]\nzzz = 1\n", if t == "variants" { "" } else { ".x" }),
            };
            let mut sources = SourceMap::new();
            let file = sources.add("m.toml", text.clone());
            let d = material::parse_raw(&sources, file).err().unwrap_or_default();
            let label = d.first().and_then(|d| d.labels.first()).map(|l| l.message.clone()).unwrap_or_default();
            // serde: "expected one of `a`, `b`", or "expected `a`" for a single key.
            let listed: Vec<&str> = label
                .split_once("expected one of ")
                .or_else(|| label.split_once("expected "))
                .map_or("", |(_, keys)| keys)
                .split(", ")
                .map(|k| k.trim_matches('`'))
                .filter(|k| !k.is_empty())
                .collect();
            let mut want: Vec<&str> = keys.to_vec();
            let mut got = listed.clone();
            want.sort_unstable();
            got.sort_unstable();
            assert_eq!(got, want, "table `{table}`:\n{text}\n{label}");
        }
    }

    /// A `.weft` module opened in the editor is analysed as an importer would check it:
    /// its errors are its own (not the host's), and its functions are known; in a material,
    /// an import path leads to the module and a name in its braces to the definition, and
    /// completion offers what the material imports (by name or qualified), not the
    /// module's other helpers.
    #[test]
    fn modules_are_analysed_and_imports_lead_to_them() {
        let dir = tempfile::tempdir().expect("temp dir");
        let module = "/// A rim.\nfn rim(nv: f32) -> f32 {\n    return helper(1.0 - nv);\n}\n\nfn helper(x: f32) -> f32 {\n    return x * x;\n}\n";
        std::fs::write(dir.path().join("lobes.weft"), module).expect("write");
        let a = analyze(&dir.path().join("lobes.weft"), module, true);
        assert!(a.diagnostics.is_empty(), "{:?}", a.diagnostics);
        assert!(a.program.as_ref().is_some_and(|p| p.functions.iter().any(|f| f.name == "helper")));
        let broken = module.replace("x * x", "x * y");
        let b = analyze(&dir.path().join("lobes.weft"), &broken, true);
        let d = b.diagnostics.first().expect("an error in the module");
        let place = d.labels.first().and_then(|l| b.sources.locate(l.span)).expect("located");
        assert_eq!(place.0, b.file, "the error is the module's: {d:?}");
        assert_eq!(&broken[place.1.clone()], "y");

        let text = "[material]\nname = \"m\"\nextends = \"weft:standard\"\n\n[code]\nsurface = '''\nimport lobes::{rim};\nimport weft::sheen;\n\nfn surface(s: inout Surface) {\n    s.albedo *= rim(0.5) + sheen::charlie_d(0.5, 0.2);\n}\n'''\n";
        let path = dir.path().join("m.toml");
        let a = analyze(&path, text, true);
        assert!(a.diagnostics.is_empty(), "{:?}", a.diagnostics);
        let on = |needle: &str, skip: usize| text.find(needle).expect("needle") + skip;
        let to_module = a.definition(on("lobes::{", 1)).expect("the path leads to the module");
        assert_eq!(a.sources.name(to_module.file), dir.path().join("lobes.weft").display().to_string());
        let to_fn = a.definition(on("{rim}", 2)).expect("a name leads to its definition");
        assert_eq!(&a.sources.text(to_fn.file)[to_fn.range.clone()], "rim");
        let to_builtin = a.definition(on("weft::sheen;", 7)).expect("a weft: module");
        assert_eq!(a.sources.name(to_builtin.file), "weft:sheen");
        let labels: Vec<String> = completions(&a, text, on("s.albedo", 0)).into_iter().map(|c| c.label).collect();
        assert!(labels.iter().any(|l| l == "rim") && labels.iter().any(|l| l == "sheen::charlie_d"), "{labels:?}");
        assert!(
            !labels.iter().any(|l| l == "helper" || l == "charlie_d"),
            "private helpers are not offered: {labels:?}"
        );
    }

    /// A function's selection and a call's definition are its name, even one that is a
    /// letter of `fn` (`f`) and is mentioned in a comment before it (found by text, these
    /// once pointed at the `f` of `fn`).
    #[test]
    fn a_function_name_is_found_by_its_span_not_by_text() {
        let text = "[material]\nname = \"m\"\nextends = \"weft:standard\"\n\n[code]\nsurface = '''\n// f doubles\nfn f(x: f32) -> f32 {\n    return 2.0 * x;\n}\n\nfn surface(s: inout Surface) {\n    s.alpha = f(0.25);\n}\n'''\n";
        let a = analyze(Path::new("m.toml"), text, true);
        assert!(a.diagnostics.is_empty(), "{:?}", a.diagnostics);
        let name = text.find("fn f(").expect("fn f") + 3;
        let symbols = a.symbols().into_iter().flat_map(|m| m.children).collect::<Vec<_>>();
        let symbol = symbols.iter().find(|s| s.name == "f").expect("a symbol for f");
        assert_eq!(symbol.selection, name..name + 1, "{symbol:?}");
        let d = a.definition(text.find("f(0.25)").expect("the call")).expect("a definition");
        assert_eq!(d.range, name..name + 1);
    }

    #[test]
    fn a_broken_document_still_yields_its_material_and_program() {
        let text = "[material]\nname = \"m\"\nextends = \"weft:standard\"\n\n[params.k]\ntype = \"f32\"\ndefault = 0.5\n\n[code]\nsurface = '''\nfn surface(s: inout Surface) {\n    s.alpha = k + nope;\n}\n'''\n";
        let a = analyze(Path::new("m.toml"), text, true);
        assert_eq!(a.diagnostics.len(), 1);
        assert_eq!(a.diagnostics[0].code, crate::diag::Code::UnknownName);
        assert!(a.program.is_some() && a.material.is_some());
        let h = a.hover(text.find("k + nope").expect("k")).expect("a hover on the param");
        assert!(h.markdown.contains("param k: f32"), "{}", h.markdown);
        let d = a.definition(text.find("k + nope").expect("k")).expect("a definition");
        assert_eq!(d.file, a.file);
        assert!(text[d.range.clone()].contains('k'), "{:?}", &text[d.range]);
    }

    /// After `frame.` and `draw.`: the fields of the engine's uniform structs.
    #[test]
    fn engine_globals_complete_their_fields() {
        let good = "[material]\nname = \"m\"\nextends = \"weft:standard\"\n\n[code]\nsurface = '''\nfn surface(s: inout Surface) {\n    s.alpha = 1.0;\n}\n'''\n";
        let known = analyze(Path::new("m.toml"), good, false);
        for (typed, field) in [("frame.", "time"), ("draw.", "model")] {
            let text = good.replace("s.alpha = 1.0;", &format!("s.alpha = {typed}"));
            let at = text.find(typed).expect("typed") + typed.len();
            let labels: Vec<String> = completions(&known, &text, at).into_iter().map(|c| c.label).collect();
            assert!(labels.iter().any(|l| l == field), "`{typed}`: {labels:?}");
        }
    }
}
