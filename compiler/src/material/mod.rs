//! Material files: TOML (serde, spans kept) -> a resolved [`Material`] with its `extends`
//! chain merged. Everything that can be checked without the DSL is checked here: types,
//! ranges, defaults inside ranges, feature values and constraints, render state.

pub mod schema;

use crate::diag::{suggest, Code, Diagnostic, FileId, SourceMap, Span};
use schema::*;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// Largest material file accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 1 << 20;
/// Longest `extends` chain.
pub const MAX_EXTENDS_DEPTH: usize = 16;

/// The materials that ship inside the compiler, referenced as `extends = "weft:NAME"`.
pub const BUILTINS: &[(&str, &str)] = &[("standard", include_str!("../../stdlib/standard.toml"))];

/// The type of a material parameter. All live in the material's uniform block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamType {
    F32,
    Vec2,
    Vec3,
    Vec4,
    /// Linear RGBA colour, stored as a vec4.
    Color,
    I32,
    U32,
    /// Stored as a u32 (0 or 1) in the uniform block.
    Bool,
}

impl ParamType {
    pub const ALL: &'static [(&'static str, ParamType)] = &[
        ("f32", ParamType::F32),
        ("vec2", ParamType::Vec2),
        ("vec3", ParamType::Vec3),
        ("vec4", ParamType::Vec4),
        ("color", ParamType::Color),
        ("i32", ParamType::I32),
        ("u32", ParamType::U32),
        ("bool", ParamType::Bool),
    ];

    pub fn name(self) -> &'static str {
        ParamType::ALL.iter().find(|(_, t)| *t == self).map(|(n, _)| *n).unwrap_or("?")
    }

    /// Number of scalar components.
    pub fn components(self) -> usize {
        match self {
            ParamType::Vec2 => 2,
            ParamType::Vec3 => 3,
            ParamType::Vec4 | ParamType::Color => 4,
            _ => 1,
        }
    }

    fn default_value(self) -> Vec<f64> {
        match self {
            ParamType::Color => vec![1.0; 4],
            t => vec![0.0; t.components()],
        }
    }
}

#[derive(Clone, Debug)]
pub struct Param {
    pub name: String,
    pub ty: ParamType,
    /// One number per component (bool: 0 or 1).
    pub default: Vec<f64>,
    /// Inclusive, per component.
    pub range: Option<[f64; 2]>,
    pub label: String,
    pub doc: String,
    pub group: String,
    pub unit: Option<String>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorSpace {
    /// Colour data: the runtime uses an sRGB format, so samples come back linear.
    Srgb,
    /// Data (normals, masks, offsets): never sRGB-decoded.
    Linear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fallback {
    White,
    Black,
    Grey,
    /// (0.5, 0.5, 1.0, 1.0): a flat tangent-space normal.
    Normal,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureDim {
    D2,
    Cube,
}

#[derive(Clone, Debug)]
pub struct Texture {
    pub name: String,
    pub dim: TextureDim,
    pub color: ColorSpace,
    pub fallback: Fallback,
    /// Binding this texture selects `feature = value`.
    pub feature: Option<(usize, usize)>,
    pub label: String,
    pub doc: String,
    pub group: String,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeatureMode {
    /// One variant per value; code under a disabled value is never built.
    Static,
    /// One code path that branches at run time on a u32 in the uniform block.
    Dynamic,
}

/// `feature = value`, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Condition {
    pub feature: usize,
    pub value: usize,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Feature {
    pub name: String,
    pub values: Vec<String>,
    pub default: usize,
    pub mode: FeatureMode,
    /// Declared as `[false, true]`: values are `off`/`on` and `feature.NAME` is a bool.
    pub toggle: bool,
    pub label: String,
    pub doc: String,
    pub group: String,
    /// (value, condition): when this feature has `value`, `condition` must hold.
    pub requires: Vec<(usize, Condition)>,
    /// (value, condition): when this feature has `value`, `condition` must not hold.
    pub excludes: Vec<(usize, Condition)>,
    /// Render state applied by variants that have this value.
    pub state: Vec<(usize, StateOverride)>,
    pub span: Span,
}

impl Feature {
    pub fn value_index(&self, value: &str) -> Option<usize> {
        let v = match (self.toggle, value) {
            (true, "true") => "on",
            (true, "false") => "off",
            _ => value,
        };
        self.values.iter().position(|x| x == v)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    Zero,
    One,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendOp {
    Add,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

/// Colour blending. `None` in [`RenderState::blend`] means opaque.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blend {
    pub src: BlendFactor,
    pub dst: BlendFactor,
    pub op: BlendOp,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cull {
    Back,
    Front,
    None,
}

/// Fixed-function state of a pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderState {
    /// Unity-style queue: 2000 geometry, 2450 alpha test, 3000 transparent.
    pub queue: i32,
    pub blend: Option<Blend>,
    pub depth_write: bool,
    pub cull: Cull,
}

impl Default for RenderState {
    fn default() -> Self {
        RenderState { queue: 2000, blend: None, depth_write: true, cull: Cull::Back }
    }
}

/// Render state fields that a feature value or a pass sets; unset fields are inherited.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StateOverride {
    pub queue: Option<i32>,
    pub blend: Option<Option<Blend>>,
    pub depth_write: Option<bool>,
    pub cull: Option<Cull>,
}

impl StateOverride {
    pub fn apply(&self, state: &mut RenderState) {
        if let Some(q) = self.queue {
            state.queue = q;
        }
        if let Some(b) = self.blend {
            state.blend = b;
        }
        if let Some(d) = self.depth_write {
            state.depth_write = d;
        }
        if let Some(c) = self.cull {
            state.cull = c;
        }
    }
}

#[derive(Clone, Debug)]
pub struct Pass {
    pub name: String,
    /// Instances per draw. A pass with more than one is a shell pass: the vertex stage
    /// reads its layer in (0, 1] from the instance index.
    pub instances: u32,
    pub state: StateOverride,
    pub span: Span,
}

/// One `[code]` entry: DSL source and where byte 0 of it lies in the global span space.
#[derive(Clone, Debug)]
pub struct CodeChunk {
    /// The material that wrote it.
    pub material: String,
    /// The key under `[code]`, reported as the hook in diagnostics.
    pub hook: String,
    pub text: String,
    pub base: u32,
}

/// A material with its `extends` chain merged: parents' items first, in declaration order.
#[derive(Clone, Debug)]
pub struct Material {
    pub name: String,
    pub doc: String,
    pub path: PathBuf,
    pub file: FileId,
    /// This material, then its parents, nearest first.
    pub chain: Vec<String>,
    /// The files of `chain`, in the same order.
    pub files: Vec<FileId>,
    pub params: Vec<Param>,
    pub textures: Vec<Texture>,
    pub features: Vec<Feature>,
    pub state: RenderState,
    pub passes: Vec<Pass>,
    /// `[variants] build` patterns (text, span); empty means "every variant".
    pub filter: Vec<(String, Span)>,
    pub code: Vec<CodeChunk>,
    pub name_span: Span,
}

impl Material {
    pub fn feature(&self, name: &str) -> Option<usize> {
        self.features.iter().position(|f| f.name == name)
    }
    pub fn param(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }
    pub fn texture(&self, name: &str) -> Option<usize> {
        self.textures.iter().position(|t| t.name == name)
    }
}

/// Loads material files and their parents into one [`SourceMap`].
pub struct Loader<'s> {
    pub sources: &'s mut SourceMap,
}

/// Where an `extends` name was found.
enum Origin {
    File(PathBuf),
    Builtin(&'static str, &'static str),
}

impl<'s> Loader<'s> {
    pub fn new(sources: &'s mut SourceMap) -> Self {
        Loader { sources }
    }

    /// Reads and resolves the material at `path`.
    pub fn load_path(&mut self, path: &Path) -> Result<Material, Vec<Diagnostic>> {
        let file = match self.sources.find(&path.display().to_string()) {
            Some(f) => f,
            None => read_source_into(self.sources, path)?,
        };
        self.load_file(file, path, &mut Vec::new())
    }

    /// Resolves a material whose text is already in the source map.
    pub fn load_file(
        &mut self,
        file: FileId,
        path: &Path,
        stack: &mut Vec<(String, Span)>,
    ) -> Result<Material, Vec<Diagnostic>> {
        let raw = parse_raw(self.sources, file)?;
        let mut diags = Vec::new();
        let name = raw.material.get_ref().name.get_ref().clone();
        let name_span = span_of(self.sources, file, &raw.material.get_ref().name);
        if !is_identifier(&name) {
            diags.push(
                Diagnostic::error(Code::InvalidName, format!("material name `{name}` is not an identifier"))
                    .at(name_span, "expected ASCII letters, digits and `_` (at most 64), not starting with a digit"),
            );
        }
        // Identity is the file (or built-in), not the name: `standard` may extend `weft:standard`.
        let identity =
            std::fs::canonicalize(path).map(|p| p.display().to_string()).unwrap_or_else(|_| path.display().to_string());
        if let Some((_, first)) = stack.iter().find(|(n, _)| *n == identity) {
            let mut d = Diagnostic::error(Code::ExtendsCycle, format!("`extends` cycle through material `{name}`"))
                .at(name_span, "this material is reached again");
            if !first.is_none() {
                d = d.also(*first, "extended here");
            }
            return Err(vec![d.note(format!("the chain returns to `{}`", path.display()))]);
        }
        if stack.len() >= MAX_EXTENDS_DEPTH {
            return Err(vec![Diagnostic::error(Code::ExtendsTooDeep, "`extends` chain too deep")
                .at(name_span, format!("more than {MAX_EXTENDS_DEPTH} levels"))]);
        }
        stack.push((identity, name_span));

        // The parent first: our items are merged on top of it.
        let mut base = match &raw.material.get_ref().extends {
            None => None,
            Some(ext) => {
                let ext_span = span_of(self.sources, file, ext);
                match self.resolve_extends(ext.get_ref(), path) {
                    None => {
                        stack.pop();
                        return Err(vec![Diagnostic::error(
                            Code::ExtendsNotFound,
                            format!("material `{}` extends `{}`, which was not found", name, ext.get_ref()),
                        )
                        .at(ext_span, "no such material")
                        .note(format!(
                            "looked for `{}.toml` beside this file and for a built-in `weft:NAME` ({})",
                            ext.get_ref(),
                            BUILTINS.iter().map(|(n, _)| format!("weft:{n}")).collect::<Vec<_>>().join(", ")
                        ))]);
                    }
                    Some(origin) => {
                        if let Some(last) = stack.last_mut() {
                            last.1 = ext_span;
                        }
                        let parent = match origin {
                            // A parent shared by several materials is read once.
                            Origin::File(p) => match self.sources.find(&p.display().to_string()) {
                                Some(f) => self.load_file(f, &p, stack),
                                None => match read_source_into(self.sources, &p) {
                                    Ok(f) => self.load_file(f, &p, stack),
                                    Err(e) => Err(e),
                                },
                            },
                            Origin::Builtin(n, text) => {
                                let name = format!("weft:{n}");
                                let f =
                                    self.sources.find(&name).unwrap_or_else(|| self.sources.add(name.clone(), text));
                                self.load_file(f, Path::new(&name), stack)
                            }
                        };
                        match parent {
                            Ok(p) => Some(p),
                            Err(e) => {
                                stack.pop();
                                return Err(e);
                            }
                        }
                    }
                }
            }
        };
        stack.pop();

        let mut m = base.take().unwrap_or_else(|| Material {
            name: String::new(),
            doc: String::new(),
            path: PathBuf::new(),
            file,
            chain: Vec::new(),
            files: Vec::new(),
            params: Vec::new(),
            textures: Vec::new(),
            features: Vec::new(),
            state: RenderState::default(),
            passes: Vec::new(),
            filter: Vec::new(),
            code: Vec::new(),
            name_span,
        });
        m.name = name.clone();
        m.path = path.to_path_buf();
        m.file = file;
        m.name_span = name_span;
        // Built-ins appear in the chain as `weft:NAME`.
        let chain_name =
            if path.to_string_lossy().starts_with("weft:") { path.display().to_string() } else { name.clone() };
        m.chain.insert(0, chain_name);
        m.files.insert(0, file);
        let mut cx = Cx { sources: self.sources, file, diags: &mut diags };
        cx.merge(&mut m, &raw);
        if diags.is_empty() {
            Ok(m)
        } else {
            Err(diags)
        }
    }

    fn resolve_extends(&self, name: &str, from: &Path) -> Option<Origin> {
        if let Some(b) = name.strip_prefix("weft:") {
            return BUILTINS.iter().find(|(n, _)| *n == b).map(|(n, t)| Origin::Builtin(n, t));
        }
        if !is_identifier(name) {
            return None;
        }
        let dir = from.parent()?;
        let candidate = dir.join(format!("{name}.toml"));
        candidate.is_file().then_some(Origin::File(candidate))
    }
}

/// Why `path` cannot be read as a source file (`"a directory"`, `"a FIFO"`, `"a dangling
/// symbolic link"`, ...), or `None` for a regular file or a link to one. Looks without
/// opening, so a FIFO never blocks.
pub fn file_kind(path: &Path) -> Option<&'static str> {
    use std::io::ErrorKind;
    let link = std::fs::symlink_metadata(path).ok()?.file_type().is_symlink();
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(e) if link && e.kind() == ErrorKind::NotFound => return Some("a dangling symbolic link"),
        Err(e) if link && e.raw_os_error() == Some(40) => return Some("a symbolic link loop"),
        Err(_) if link => return Some("a symbolic link that cannot be followed"),
        Err(_) => return None,
    };
    let t = meta.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return Some("a FIFO");
        }
        if t.is_char_device() || t.is_block_device() {
            return Some("a device");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

/// Reads a material file into `sources`, refusing missing, non-regular, oversized and
/// non-UTF-8 files with a diagnostic. The last two point into the file (`FILE:1:1` for
/// the size, the line and column of the first bad byte for UTF-8).
pub fn read_source_into(sources: &mut SourceMap, path: &Path) -> Result<FileId, Vec<Diagnostic>> {
    use std::io::Read;
    let name = path.display().to_string();
    let cannot =
        |e: std::io::Error| vec![Diagnostic::error(Code::FileUnreadable, format!("cannot read `{name}`: {e}"))];
    // Looked at before opening: opening a FIFO would wait for a writer forever.
    if let Some(kind) = file_kind(path) {
        return Err(vec![Diagnostic::error(Code::NotAFile, format!("`{name}` is {kind}, not a material file"))]);
    }
    let file = std::fs::File::open(path).map_err(cannot)?;
    // Never read more than the limit (a file may grow, a device never ends).
    if !file.metadata().map_err(cannot)?.is_file() {
        return Err(vec![Diagnostic::error(Code::NotAFile, format!("`{name}` is not a regular file"))]);
    }
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES as u64 + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() > MAX_FILE_BYTES {
        let size = std::fs::metadata(path).map(|m| m.len()).unwrap_or(bytes.len() as u64);
        // Only the first line is kept, for the location.
        let first = String::from_utf8_lossy(&bytes[..bytes.len().min(200)]);
        let first = first.lines().next().unwrap_or("").to_string();
        let len = first.len();
        let f = sources.add(name.clone(), first);
        return Err(vec![Diagnostic::error(
            Code::FileTooLarge,
            format!("material file is {size} bytes; the limit is {MAX_FILE_BYTES} bytes"),
        )
        .at(sources.span(f, 0..len.min(1)), "refused before parsing")]);
    }
    match String::from_utf8(bytes) {
        Ok(text) => Ok(sources.add(name, text)),
        Err(e) => {
            let valid = e.utf8_error().valid_up_to();
            let bad = e.as_bytes()[valid];
            // The text up to the bad byte, control characters shown as U+FFFD (line and
            // column stay those of the file); nothing after it is printed.
            let prefix = String::from_utf8_lossy(&e.as_bytes()[..valid]);
            let mut text: String =
                prefix.chars().map(|c| if c.is_control() && !"\n\r\t".contains(c) { '\u{FFFD}' } else { c }).collect();
            let at = text.len();
            text.push('\u{FFFD}');
            let f = sources.add(name, text);
            Err(vec![Diagnostic::error(Code::NotUtf8, "material file is not UTF-8 text")
                .at(sources.span(f, at..at + '\u{FFFD}'.len_utf8()), format!("invalid byte 0x{bad:02X}"))])
        }
    }
}

/// TOML text -> the raw schema, with TOML and schema errors as diagnostics.
pub fn parse_raw(sources: &SourceMap, file: FileId) -> Result<RawMaterialFile, Vec<Diagnostic>> {
    let text = sources.text(file);
    if text.len() > MAX_FILE_BYTES {
        return Err(vec![Diagnostic::error(
            Code::FileTooLarge,
            format!("material file is {} bytes; the limit is {MAX_FILE_BYTES}", text.len()),
        )]);
    }
    toml::from_str::<RawMaterialFile>(text).map_err(|e| {
        let msg = e.message().trim().to_string();
        let (code, headline, label) = describe_toml_error(&msg);
        let mut d = Diagnostic::error(code, headline);
        d = match e.span() {
            Some(r) => d.at(sources.span(file, r), label),
            None => d.note(format!("in {}", sources.name(file))),
        };
        vec![d]
    })
}

fn describe_toml_error(msg: &str) -> (Code, &'static str, String) {
    let first = msg.lines().next().unwrap_or(msg).to_string();
    if first.starts_with("unknown field") {
        (Code::UnknownKey, "unknown key in material file", first)
    } else if first.starts_with("missing field") {
        (Code::MissingKey, "missing required key", first)
    } else if first.starts_with("invalid type") || first.starts_with("invalid value") {
        (Code::WrongTomlType, "wrong type of value", first)
    } else if first.starts_with("duplicate key") {
        (Code::DuplicateKey, "duplicate key", first)
    } else {
        (Code::TomlSyntax, "TOML syntax error", first)
    }
}

fn span_of<T>(sources: &SourceMap, file: FileId, s: &Spanned<T>) -> Span {
    sources.span(file, s.span())
}

pub fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
        && s.len() <= 64
}

struct Cx<'a> {
    sources: &'a SourceMap,
    file: FileId,
    diags: &'a mut Vec<Diagnostic>,
}

impl Cx<'_> {
    fn span<T>(&self, s: &Spanned<T>) -> Span {
        span_of(self.sources, self.file, s)
    }

    fn err(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    fn text(&self, s: &Option<Spanned<String>>) -> Option<String> {
        s.as_ref().map(|s| s.get_ref().clone())
    }

    fn name_ok(&mut self, key: &Spanned<String>, what: &str) -> bool {
        if is_identifier(key.get_ref()) {
            true
        } else {
            let sp = self.span(key);
            self.err(
                Diagnostic::error(Code::InvalidName, format!("{what} name `{}` is not an identifier", key.get_ref()))
                    .at(sp, "expected ASCII letters, digits and `_` (at most 64), not starting with a digit"),
            );
            false
        }
    }

    fn merge(&mut self, m: &mut Material, raw: &RawMaterialFile) {
        let mat = raw.material.get_ref();
        if let Some(doc) = &mat.doc {
            m.doc = doc.get_ref().clone();
        }
        let st = self.state_override(&mat.queue, &mat.blend, &mat.depth_write, &mat.cull);
        st.apply(&mut m.state);
        if let Some(passes) = &mat.passes {
            m.passes.clear();
            for p in passes {
                self.pass(m, p);
            }
        }
        for (key, p) in &raw.params {
            if self.name_ok(key, "parameter") {
                self.param(m, key, p);
            }
        }
        for (key, f) in &raw.features {
            if self.name_ok(key, "feature") {
                self.feature(m, key, f);
            }
        }
        // Constraints and state refer to features; resolve them after all are declared.
        for (key, f) in &raw.features {
            if let Some(idx) = m.feature(key.get_ref()) {
                self.feature_relations(m, idx, f);
            }
        }
        for (key, t) in &raw.textures {
            if self.name_ok(key, "texture") {
                self.texture(m, key, t);
            }
        }
        self.check_name_clashes(m, raw);
        match raw.variants.as_ref().and_then(|v| v.get_ref().build.as_ref()) {
            Some(build) => {
                m.filter = build.get_ref().iter().map(|s| (s.get_ref().clone(), self.span(s))).collect();
            }
            None => {
                // By default a material builds the space of the static features it declares
                // itself (inherited ones stay at their defaults); one that declares none keeps
                // its parent's filter.
                let own: Vec<&str> = raw
                    .features
                    .iter()
                    .filter(|(_, f)| f.get_ref().values.is_some())
                    .filter(|(k, _)| m.feature(k.get_ref()).is_some_and(|i| m.features[i].mode == FeatureMode::Static))
                    .map(|(k, _)| k.get_ref().as_str())
                    .collect();
                if !own.is_empty() {
                    m.filter = vec![(own.join(","), self.span(&raw.material))];
                }
            }
        }
        for (key, code) in &raw.code {
            if !self.name_ok(key, "code hook") {
                continue;
            }
            if let Some(base) = self.code_base(code) {
                m.code.push(CodeChunk {
                    material: m.name.clone(),
                    hook: key.get_ref().clone(),
                    text: code.get_ref().clone(),
                    base,
                });
            }
        }
    }

    fn check_name_clashes(&mut self, m: &Material, raw: &RawMaterialFile) {
        for (key, _) in &raw.textures {
            if m.param(key.get_ref()).is_some() {
                let sp = self.span(key);
                self.err(
                    Diagnostic::error(
                        Code::ParamTextureClash,
                        format!("`{}` is both a parameter and a texture", key.get_ref()),
                    )
                    .at(sp, "this texture name is already a parameter"),
                );
            }
        }
    }

    /// Where byte 0 of a `[code]` string lies: only literal strings map exactly.
    fn code_base(&mut self, code: &Spanned<String>) -> Option<u32> {
        let range = code.span();
        let raw = &self.sources.text(self.file)[range.clone()];
        let sp = self.span(code);
        let skip = if let Some(after) = raw.strip_prefix("'''") {
            3 + if after.starts_with("\r\n") {
                2
            } else if after.starts_with('\n') {
                1
            } else {
                0
            }
        } else if raw.starts_with('\'') {
            1
        } else {
            self.err(
                Diagnostic::error(Code::CodeNotLiteral, "code must be a literal string")
                    .at(sp, "a basic string (\"...\") has escapes, so positions in it cannot be mapped")
                    .note("help: write code between ''' and '''"),
            );
            return None;
        };
        Some(sp.start + skip as u32)
    }

    fn pass(&mut self, m: &mut Material, p: &Spanned<RawPass>) {
        let rp = p.get_ref();
        let name = rp.name.get_ref().clone();
        if !self.name_ok(&rp.name, "pass") {
            return;
        }
        if m.passes.iter().any(|q| q.name == name) {
            let sp = self.span(&rp.name);
            self.err(
                Diagnostic::error(Code::DuplicatePass, format!("duplicate pass `{name}`")).at(sp, "declared twice"),
            );
            return;
        }
        let instances = match &rp.instances {
            None => 1,
            Some(n) => {
                let v = *n.get_ref();
                if !(1..=256).contains(&v) {
                    let sp = self.span(n);
                    self.err(
                        Diagnostic::error(Code::InvalidRenderState, format!("pass instance count {v} is out of range"))
                            .at(sp, "expected 1..=256"),
                    );
                    1
                } else {
                    v as u32
                }
            }
        };
        let state = self.state_override(&rp.queue, &rp.blend, &rp.depth_write, &rp.cull);
        m.passes.push(Pass { name, instances, state, span: self.span(p) });
    }

    fn state_override(
        &mut self,
        queue: &Option<Spanned<toml::Value>>,
        blend: &Option<Spanned<toml::Value>>,
        depth_write: &Option<Spanned<bool>>,
        cull: &Option<Spanned<String>>,
    ) -> StateOverride {
        StateOverride {
            queue: queue.as_ref().and_then(|q| self.queue(q)),
            blend: blend.as_ref().and_then(|b| self.blend(b)),
            depth_write: depth_write.as_ref().map(|d| *d.get_ref()),
            cull: cull.as_ref().and_then(|c| {
                let v = match c.get_ref().as_str() {
                    "back" => Some(Cull::Back),
                    "front" => Some(Cull::Front),
                    "none" | "off" => Some(Cull::None),
                    _ => None,
                };
                if v.is_none() {
                    let sp = self.span(c);
                    self.err(
                        Diagnostic::error(Code::InvalidRenderState, format!("unknown cull mode `{}`", c.get_ref()))
                            .at(sp, "expected one of `back`, `front`, `none`"),
                    );
                }
                v
            }),
        }
    }

    fn queue(&mut self, q: &Spanned<toml::Value>) -> Option<i32> {
        let sp = self.span(q);
        let v = match q.get_ref() {
            toml::Value::String(s) => match s.as_str() {
                "background" => Some(1000),
                "geometry" => Some(2000),
                "alpha-test" => Some(2450),
                "transparent" => Some(3000),
                "overlay" => Some(4000),
                _ => None,
            },
            toml::Value::Integer(i) if (0..=5000).contains(i) => Some(*i as i32),
            _ => None,
        };
        if v.is_none() {
            self.err(Diagnostic::error(Code::InvalidRenderState, "invalid render queue").at(
                sp,
                "expected `background`, `geometry`, `alpha-test`, `transparent`, `overlay` or an integer 0..=5000",
            ));
        }
        v
    }

    fn blend(&mut self, b: &Spanned<toml::Value>) -> Option<Option<Blend>> {
        let sp = self.span(b);
        use BlendFactor::*;
        match b.get_ref() {
            toml::Value::String(s) => {
                let v = match s.as_str() {
                    "opaque" => Some(None),
                    "alpha" => Some(Some(Blend { src: SrcAlpha, dst: OneMinusSrcAlpha, op: BlendOp::Add })),
                    "premultiplied" => Some(Some(Blend { src: One, dst: OneMinusSrcAlpha, op: BlendOp::Add })),
                    "additive" => Some(Some(Blend { src: One, dst: One, op: BlendOp::Add })),
                    _ => None,
                };
                if v.is_none() {
                    self.err(
                        Diagnostic::error(Code::InvalidRenderState, format!("unknown blend mode `{s}`")).at(
                            sp,
                            "expected `opaque`, `alpha`, `premultiplied`, `additive` or a table { src, dst, op }",
                        ),
                    );
                }
                v
            }
            toml::Value::Table(t) => {
                let factor = |k: &str| -> Result<BlendFactor, String> {
                    let name = t.get(k).and_then(|v| v.as_str()).ok_or(format!("missing `{k}`"))?;
                    Ok(match name {
                        "zero" => Zero,
                        "one" => One,
                        "src-alpha" => SrcAlpha,
                        "one-minus-src-alpha" => OneMinusSrcAlpha,
                        "dst-alpha" => DstAlpha,
                        "one-minus-dst-alpha" => OneMinusDstAlpha,
                        "src-color" => SrcColor,
                        "one-minus-src-color" => OneMinusSrcColor,
                        "dst-color" => DstColor,
                        "one-minus-dst-color" => OneMinusDstColor,
                        other => return Err(format!("unknown blend factor `{other}`")),
                    })
                };
                let op = match t.get("op").and_then(|v| v.as_str()).unwrap_or("add") {
                    "add" => Ok(BlendOp::Add),
                    "subtract" => Ok(BlendOp::Subtract),
                    "reverse-subtract" => Ok(BlendOp::ReverseSubtract),
                    "min" => Ok(BlendOp::Min),
                    "max" => Ok(BlendOp::Max),
                    other => Err(format!("unknown blend op `{other}`")),
                };
                let unknown: Vec<&String> = t.keys().filter(|k| !["src", "dst", "op"].contains(&k.as_str())).collect();
                match (factor("src"), factor("dst"), op, unknown.first()) {
                    (Ok(src), Ok(dst), Ok(op), None) => Some(Some(Blend { src, dst, op })),
                    (a, b, c, u) => {
                        let why = [a.err(), b.err(), c.err(), u.map(|k| format!("unknown key `{k}`"))]
                            .into_iter()
                            .flatten()
                            .collect::<Vec<_>>()
                            .join("; ");
                        self.err(Diagnostic::error(Code::InvalidRenderState, "invalid blend table").at(sp, why).note(
                            "expected { src = FACTOR, dst = FACTOR, op = \"add\" }, factors like `src-alpha`, `one-minus-src-alpha`",
                        ));
                        None
                    }
                }
            }
            _ => {
                self.err(
                    Diagnostic::error(Code::InvalidRenderState, "invalid blend mode")
                        .at(sp, "expected a string or a table"),
                );
                None
            }
        }
    }

    fn param(&mut self, m: &mut Material, key: &Spanned<String>, p: &Spanned<RawParam>) {
        let name = key.get_ref().clone();
        let rp = p.get_ref();
        let key_span = self.span(key);
        let existing = m.param(&name);
        let ty = match (&rp.ty, existing) {
            (Some(t), ex) => {
                let found = ParamType::ALL.iter().find(|(n, _)| *n == t.get_ref()).map(|(_, t)| *t);
                let sp = self.span(t);
                match found {
                    None => {
                        let d = Diagnostic::error(
                            Code::UnknownParamType,
                            format!("unknown parameter type `{}`", t.get_ref()),
                        )
                        .at(sp, "not a parameter type");
                        let d = suggest(d, t.get_ref(), ParamType::ALL.iter().map(|(n, _)| *n), "type");
                        self.err(d);
                        return;
                    }
                    Some(ty) => {
                        if let Some(i) = ex {
                            if m.params[i].ty != ty {
                                self.err(
                                    Diagnostic::error(
                                        Code::ParamTypeChanged,
                                        format!(
                                            "parameter `{name}` is inherited as {} and cannot change type",
                                            m.params[i].ty.name()
                                        ),
                                    )
                                    .at(sp, format!("declared here as {}", ty.name()))
                                    .also(m.params[i].span, "inherited declaration"),
                                );
                                return;
                            }
                        }
                        ty
                    }
                }
            }
            (None, Some(i)) => m.params[i].ty,
            (None, None) => {
                self.err(
                    Diagnostic::error(Code::ParamWithoutType, format!("parameter `{name}` has no type"))
                        .at(key_span, "add `type = \"f32\"` (or vec2, vec3, vec4, color, i32, u32, bool)"),
                );
                return;
            }
        };
        let mut param = match existing {
            Some(i) => m.params[i].clone(),
            None => Param {
                name: name.clone(),
                ty,
                default: ty.default_value(),
                range: None,
                label: name.clone(),
                doc: String::new(),
                group: String::new(),
                unit: None,
                span: key_span,
            },
        };
        if let Some(r) = &rp.range {
            let sp = self.span(r);
            let nums: Vec<Option<f64>> = r.get_ref().iter().map(|v| number(v.get_ref())).collect();
            match nums.as_slice() {
                [Some(lo), Some(hi)] => {
                    if lo > hi {
                        self.err(
                            Diagnostic::error(Code::InvalidRange, format!("range of `{name}` is empty"))
                                .at(sp, format!("min {lo} is greater than max {hi}")),
                        );
                    } else if matches!(ty, ParamType::Bool) {
                        self.err(
                            Diagnostic::error(Code::InvalidRange, "a bool parameter has no range")
                                .at(sp, "remove this"),
                        );
                    } else {
                        param.range = Some([*lo, *hi]);
                    }
                }
                _ => self.err(
                    Diagnostic::error(Code::InvalidRange, format!("invalid range for `{name}`"))
                        .at(sp, "expected [min, max] with two numbers"),
                ),
            }
        }
        if let Some(d) = &rp.default {
            if let Some(v) = self.value_of(ty, d, &name) {
                param.default = v;
            }
        }
        if let Some(l) = self.text(&rp.label) {
            param.label = l;
        }
        if let Some(d) = self.text(&rp.doc) {
            param.doc = d;
        }
        if let Some(g) = self.text(&rp.group) {
            param.group = g;
        }
        if let Some(u) = self.text(&rp.unit) {
            param.unit = Some(u);
        }
        // Defaults must lie in their range, whether the default or the range changed.
        if let Some([lo, hi]) = param.range {
            if let Some(bad) = param.default.iter().find(|v| **v < lo || **v > hi) {
                let sp = rp.default.as_ref().map(|d| self.span(d)).unwrap_or(key_span);
                self.err(
                    Diagnostic::error(Code::DefaultOutOfRange, format!("default of `{name}` is outside its range"))
                        .at(sp, format!("{bad} is not in [{lo}, {hi}]")),
                );
            }
        }
        match existing {
            Some(i) => m.params[i] = param,
            None => m.params.push(param),
        }
    }

    /// A TOML value as the components of `ty`.
    fn value_of(&mut self, ty: ParamType, v: &Spanned<toml::Value>, name: &str) -> Option<Vec<f64>> {
        let sp = self.span(v);
        let n = ty.components();
        let out: Option<Vec<f64>> = match (ty, v.get_ref()) {
            (ParamType::Bool, toml::Value::Boolean(b)) => Some(vec![f64::from(u8::from(*b))]),
            (ParamType::Bool, _) => None,
            (ParamType::I32 | ParamType::U32, toml::Value::Integer(i)) => Some(vec![*i as f64]),
            (ParamType::I32 | ParamType::U32, _) => None,
            (_, val) if n == 1 => number(val).map(|x| vec![x]),
            (_, toml::Value::Array(a)) if a.len() == n || (ty == ParamType::Color && a.len() == 3) => {
                let mut c: Option<Vec<f64>> = a.iter().map(number).collect();
                if let Some(c) = c.as_mut() {
                    if ty == ParamType::Color && c.len() == 3 {
                        c.push(1.0);
                    }
                }
                c
            }
            _ => None,
        };
        let expected = match ty {
            ParamType::Bool => "`true` or `false`".to_string(),
            ParamType::I32 | ParamType::U32 => "an integer".to_string(),
            ParamType::F32 => "a number".to_string(),
            ParamType::Color => "an array of 3 or 4 numbers (linear RGB[A])".to_string(),
            _ => format!("an array of {n} numbers"),
        };
        let Some(out) = out else {
            self.err(
                Diagnostic::error(Code::WrongParamValue, format!("wrong type of value for `{name}` ({})", ty.name()))
                    .at(sp, format!("expected {expected}")),
            );
            return None;
        };
        let limit = match ty {
            ParamType::I32 => Some((i32::MIN as f64, i32::MAX as f64)),
            ParamType::U32 => Some((0.0, u32::MAX as f64)),
            _ => None,
        };
        if let Some((lo, hi)) = limit {
            if out[0] < lo || out[0] > hi {
                self.err(
                    Diagnostic::error(
                        Code::WrongParamValue,
                        format!("value of `{name}` does not fit in {}", ty.name()),
                    )
                    .at(sp, format!("{} is outside [{lo}, {hi}]", out[0])),
                );
                return None;
            }
        }
        if out.iter().any(|x| !x.is_finite() || x.abs() > f32::MAX as f64) {
            self.err(
                Diagnostic::error(Code::WrongParamValue, format!("value of `{name}` is not a finite f32"))
                    .at(sp, "here"),
            );
            return None;
        }
        Some(out)
    }

    fn feature(&mut self, m: &mut Material, key: &Spanned<String>, f: &Spanned<RawFeature>) {
        let name = key.get_ref().clone();
        let rf = f.get_ref();
        let key_span = self.span(key);
        let existing = m.feature(&name);
        let mut feat = match existing {
            Some(i) => m.features[i].clone(),
            None => Feature {
                name: name.clone(),
                values: Vec::new(),
                default: 0,
                mode: FeatureMode::Static,
                toggle: false,
                label: name.clone(),
                doc: String::new(),
                group: String::new(),
                requires: Vec::new(),
                excludes: Vec::new(),
                state: Vec::new(),
                span: key_span,
            },
        };
        if let Some(vals) = &rf.values {
            let sp = self.span(vals);
            if existing.is_some() {
                self.err(
                    Diagnostic::error(
                        Code::FeatureValuesInherited,
                        format!("feature `{name}` is inherited; its values cannot change"),
                    )
                    .at(sp, "remove `values` (a child may change default, mode, label and doc)")
                    .also(feat.span, "inherited declaration"),
                );
                return;
            }
            let list = vals.get_ref();
            let bools: Vec<Option<bool>> = list.iter().map(|v| v.get_ref().as_bool()).collect();
            if !list.is_empty() && bools.iter().all(Option::is_some) {
                if bools != [Some(false), Some(true)] {
                    self.err(
                        Diagnostic::error(
                            Code::InvalidFeatureValues,
                            "a toggle feature must be declared as `[false, true]`",
                        )
                        .at(sp, "here"),
                    );
                    return;
                }
                feat.toggle = true;
                feat.values = vec!["off".into(), "on".into()];
            } else {
                for v in list {
                    let vsp = self.span(v);
                    match v.get_ref().as_str() {
                        Some(s) if is_identifier(s) => {
                            if feat.values.iter().any(|x| x == s) {
                                self.err(
                                    Diagnostic::error(
                                        Code::InvalidFeatureValues,
                                        format!("duplicate value `{s}` in feature `{name}`"),
                                    )
                                    .at(vsp, "listed twice"),
                                );
                            } else {
                                feat.values.push(s.to_string());
                            }
                        }
                        _ => self.err(
                            Diagnostic::error(Code::InvalidFeatureValues, format!("invalid value in feature `{name}`"))
                                .at(vsp, "expected an identifier string, or `[false, true]` for a toggle"),
                        ),
                    }
                }
            }
            if feat.values.len() < 2 {
                self.err(
                    Diagnostic::error(
                        Code::InvalidFeatureValues,
                        format!("feature `{name}` needs at least two values"),
                    )
                    .at(sp, "here"),
                );
                return;
            }
            if feat.values.len() > 64 {
                self.err(
                    Diagnostic::error(Code::InvalidFeatureValues, format!("feature `{name}` has more than 64 values"))
                        .at(sp, "here"),
                );
                return;
            }
        } else if existing.is_none() {
            self.err(
                Diagnostic::error(Code::InvalidFeatureValues, format!("feature `{name}` has no values"))
                    .at(key_span, "add `values = [...]`"),
            );
            return;
        }
        if let Some(d) = &rf.default {
            let sp = self.span(d);
            let text = match d.get_ref() {
                toml::Value::Boolean(b) => Some(if *b { "on".to_string() } else { "off".to_string() }),
                toml::Value::String(s) => Some(s.clone()),
                _ => None,
            };
            match text.and_then(|t| feat.value_index(&t).map(|i| (t, i))) {
                Some((_, i)) => feat.default = i,
                None => {
                    let d = Diagnostic::error(
                        Code::FeatureDefaultUnknown,
                        format!("default of feature `{name}` is not one of its values"),
                    )
                    .at(sp, "not a declared value");
                    let d = suggest(
                        d,
                        &value_display(rf.default.as_ref().map(|s| s.get_ref())),
                        feat.values.iter().map(String::as_str),
                        "value",
                    );
                    self.err(d);
                }
            }
        }
        if let Some(mode) = &rf.mode {
            feat.mode = match mode.get_ref().as_str() {
                "static" => FeatureMode::Static,
                "dynamic" => FeatureMode::Dynamic,
                other => {
                    let sp = self.span(mode);
                    self.err(
                        Diagnostic::error(Code::UnknownFeatureMode, format!("unknown feature mode `{other}`"))
                            .at(sp, "expected `static` or `dynamic`"),
                    );
                    feat.mode
                }
            }
        }
        if let Some(l) = self.text(&rf.label) {
            feat.label = l;
        }
        if let Some(d) = self.text(&rf.doc) {
            feat.doc = d;
        }
        if let Some(g) = self.text(&rf.group) {
            feat.group = g;
        }
        match existing {
            Some(i) => m.features[i] = feat,
            None => m.features.push(feat),
        }
    }

    fn feature_relations(&mut self, m: &mut Material, idx: usize, f: &Spanned<RawFeature>) {
        let rf = f.get_ref();
        for (kind, table) in [("requires", &rf.requires), ("excludes", &rf.excludes)] {
            for (value, conds) in table {
                let Some(v) = self.own_value(m, idx, value) else {
                    continue;
                };
                for c in conds.get_ref() {
                    if let Some(cond) = self.condition(m, c) {
                        let list = if kind == "requires" {
                            &mut m.features[idx].requires
                        } else {
                            &mut m.features[idx].excludes
                        };
                        list.push((v, cond));
                    }
                }
            }
        }
        for (value, st) in &rf.state {
            let Some(v) = self.own_value(m, idx, value) else {
                continue;
            };
            let s = st.get_ref();
            let ov = self.state_override(&s.queue, &s.blend, &s.depth_write, &s.cull);
            m.features[idx].state.retain(|(x, _)| *x != v);
            m.features[idx].state.push((v, ov));
        }
    }

    fn own_value(&mut self, m: &Material, idx: usize, value: &Spanned<String>) -> Option<usize> {
        let f = &m.features[idx];
        let r = f.value_index(value.get_ref());
        if r.is_none() {
            let sp = self.span(value);
            let d = Diagnostic::error(
                Code::UnknownFeatureValue,
                format!("feature `{}` has no value `{}`", f.name, value.get_ref()),
            )
            .at(sp, "not a declared value");
            self.err(suggest(d, value.get_ref(), f.values.iter().map(String::as_str), "value"));
        }
        r
    }

    /// Parses `feature=value` (or a toggle's bare `feature`).
    fn condition(&mut self, m: &Material, c: &Spanned<String>) -> Option<Condition> {
        let sp = self.span(c);
        parse_condition(m, c.get_ref(), sp).map_err(|d| self.err(d)).ok()
    }

    fn texture(&mut self, m: &mut Material, key: &Spanned<String>, t: &Spanned<RawTexture>) {
        let name = key.get_ref().clone();
        let rt = t.get_ref();
        let key_span = self.span(key);
        let existing = m.texture(&name);
        let mut tex = match existing {
            Some(i) => m.textures[i].clone(),
            None => Texture {
                name: name.clone(),
                dim: TextureDim::D2,
                color: ColorSpace::Linear,
                fallback: Fallback::White,
                feature: None,
                label: name.clone(),
                doc: String::new(),
                group: String::new(),
                span: key_span,
            },
        };
        if let Some(d) = &rt.dimension {
            tex.dim = match d.get_ref().as_str() {
                "2d" => TextureDim::D2,
                "cube" => TextureDim::Cube,
                other => {
                    let sp = self.span(d);
                    self.err(
                        Diagnostic::error(Code::InvalidTexture, format!("unknown texture dimension `{other}`"))
                            .at(sp, "expected `2d` or `cube`"),
                    );
                    tex.dim
                }
            };
        }
        match &rt.color {
            Some(c) => {
                tex.color = match c.get_ref().as_str() {
                    "srgb" => ColorSpace::Srgb,
                    "linear" => ColorSpace::Linear,
                    other => {
                        let sp = self.span(c);
                        self.err(
                            Diagnostic::error(Code::InvalidTexture, format!("unknown colour space `{other}`"))
                                .at(sp, "expected `srgb` or `linear`"),
                        );
                        tex.color
                    }
                }
            }
            None if existing.is_none() => self.err(
                Diagnostic::error(
                    Code::TextureColourSpaceMissing,
                    format!("texture `{name}` does not say its colour space"),
                )
                .at(key_span, "add `color = \"srgb\"` for colours or `color = \"linear\"` for data"),
            ),
            None => {}
        }
        if let Some(f) = &rt.fallback {
            tex.fallback = match f.get_ref().as_str() {
                "white" => Fallback::White,
                "black" => Fallback::Black,
                "grey" | "gray" => Fallback::Grey,
                "normal" | "bump" => Fallback::Normal,
                other => {
                    let sp = self.span(f);
                    self.err(
                        Diagnostic::error(Code::InvalidTexture, format!("unknown texture fallback `{other}`"))
                            .at(sp, "expected `white`, `black`, `grey` or `normal`"),
                    );
                    tex.fallback
                }
            };
        }
        if let Some(f) = &rt.feature {
            let sp = self.span(f);
            let text = f.get_ref();
            match parse_condition(m, text, sp) {
                Ok(c) => tex.feature = Some((c.feature, c.value)),
                Err(d) => self.err(d),
            }
        }
        if let Some(l) = self.text(&rt.label) {
            tex.label = l;
        }
        if let Some(d) = self.text(&rt.doc) {
            tex.doc = d;
        }
        if let Some(g) = self.text(&rt.group) {
            tex.group = g;
        }
        match existing {
            Some(i) => m.textures[i] = tex,
            None => m.textures.push(tex),
        }
    }
}

fn value_display(v: Option<&toml::Value>) -> String {
    match v {
        Some(toml::Value::String(s)) => s.clone(),
        Some(other) => other.to_string(),
        None => String::new(),
    }
}

/// `feature=value`, or a bare toggle name meaning `name=on`.
pub fn parse_condition(m: &Material, text: &str, span: Span) -> Result<Condition, Diagnostic> {
    let (fname, vname) = match text.split_once('=') {
        Some((f, v)) => (f.trim(), Some(v.trim())),
        None => (text.trim(), None),
    };
    let Some(fi) = m.feature(fname) else {
        let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{fname}`"))
            .at(span, "no feature of this name");
        return Err(suggest(d, fname, m.features.iter().map(|f| f.name.as_str()), "feature"));
    };
    let f = &m.features[fi];
    let vname = match vname {
        Some(v) => v,
        None if f.toggle => "on",
        None => {
            return Err(Diagnostic::error(Code::FeatureNeedsValue, format!("`{fname}` needs a value"))
                .at(span, format!("write `{fname}=VALUE`; values: {}", f.values.join(", "))))
        }
    };
    match f.value_index(vname) {
        Some(v) => Ok(Condition { feature: fi, value: v, span }),
        None => {
            let d = Diagnostic::error(Code::UnknownFeatureValue, format!("feature `{fname}` has no value `{vname}`"))
                .at(span, "not a declared value");
            Err(suggest(d, vname, f.values.iter().map(String::as_str), "value"))
        }
    }
}

fn number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn spans_of_keys_and_code() {
        let text = "[material]\nname = \"a\"\n[params.denier]\ntype = \"f32\"\ndefault = 60.0\nrange = [1.0, 200.0]\n[code]\nsurface = '''\nfn f() {}\n'''\n";
        let mut sm = SourceMap::new();
        let f = sm.add("a.toml", text);
        let raw = parse_raw(&sm, f).unwrap();
        let (k, _) = raw.params.iter().next().unwrap();
        assert_eq!(&text[k.span()], "denier");
        let mut loader = Loader::new(&mut sm);
        let m = loader.load_file(f, Path::new("a.toml"), &mut Vec::new()).unwrap();
        let c = &m.code[0];
        let local = (c.base - sm.base(f)) as usize;
        assert_eq!(&text[local..local + 9], "fn f() {}");
    }
}
