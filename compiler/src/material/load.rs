//! Reading material files (refusing what must not be opened or is too large) and following
//! their `extends` chains.

use super::*;

/// Loads material files and their parents into one [`SourceMap`].
pub struct Loader<'s> {
    /// Where loaded files are placed; diagnostics point into it.
    pub sources: &'s mut SourceMap,
}

/// Where an `extends` name was found.
pub(super) enum Origin {
    File(PathBuf),
    Builtin(&'static str, &'static str),
}

impl<'s> Loader<'s> {
    /// A loader that adds the files it reads to `sources`.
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
        let parent = match &raw.material.get_ref().extends {
            None => None,
            Some(ext) => match self.load_parent(file, path, &name, ext, stack) {
                Ok(p) => Some(p),
                Err(e) => {
                    stack.pop();
                    return Err(e);
                }
            },
        };
        stack.pop();

        let mut m = parent.unwrap_or_else(|| Material {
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
            inherited_groups: Vec::new(),
            interchange: Default::default(),
            own_file: Span::NONE,
        });
        m.inherited_groups = m.groups();
        m.name = name.clone();
        m.path = path.to_path_buf();
        m.file = file;
        m.name_span = name_span;
        let text_len = self.sources.text(file).len();
        m.own_file = self.sources.span(file, 0..text_len);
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

    /// The material `ext` names (a file beside `path` or a built-in), loaded with the chain
    /// `stack` above it; a name that resolves to nothing is an error with the places looked.
    fn load_parent(
        &mut self,
        file: FileId,
        path: &Path,
        name: &str,
        ext: &toml::Spanned<String>,
        stack: &mut Vec<(String, Span)>,
    ) -> Result<Material, Vec<Diagnostic>> {
        let ext_span = span_of(self.sources, file, ext);
        let Some(origin) = self.resolve_extends(ext.get_ref(), path) else {
            let builtins = BUILTINS.iter().map(|(n, _)| format!("weft:{n}")).collect::<Vec<_>>().join(", ");
            let d = Diagnostic::error(
                Code::ExtendsNotFound,
                format!("material `{}` extends `{}`, which was not found", name, ext.get_ref()),
            )
            .at(ext_span, "no such material")
            .note(match ext.get_ref().strip_prefix("weft:") {
                Some(_) => format!("the built-in materials are {builtins}"),
                None => format!(
                    "looked for `{}.toml` beside this file and for a built-in `weft:NAME` ({builtins})",
                    ext.get_ref()
                ),
            });
            return Err(vec![extends_fix(d, ext.get_ref(), path)]);
        };
        if let Some(last) = stack.last_mut() {
            last.1 = ext_span;
        }
        match origin {
            // A parent shared by several materials is read once.
            Origin::File(p) => {
                let f = match self.sources.find(&p.display().to_string()) {
                    Some(f) => f,
                    None => read_source_into(self.sources, &p)?,
                };
                self.load_file(f, &p, stack)
            }
            Origin::Builtin(n, text) => {
                let name = format!("weft:{n}");
                let f = self.sources.find(&name).unwrap_or_else(|| self.sources.add(name.clone(), text));
                self.load_file(f, Path::new(&name), stack)
            }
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

/// The fix for an `extends` that names nothing: the built-in's `weft:` spelling for a bare
/// built-in name, else the closest sibling file or built-in.
fn extends_fix(d: Diagnostic, ext: &str, from: &Path) -> Diagnostic {
    if let Some((n, _)) = BUILTINS.iter().find(|(n, _)| *n == ext) {
        return d.note(format!(
            "help: write `extends = \"weft:{n}\"`: the built-in, which works wherever the file lies (there is no `{n}.toml` beside this one)"
        ));
    }
    // Compared without the `weft:` prefix, so `standrad` finds `weft:standard` too.
    let (bare, builtin_only) = match ext.strip_prefix("weft:") {
        Some(b) => (b, true),
        None => (ext, false),
    };
    let mut candidates: Vec<(String, String)> =
        BUILTINS.iter().map(|(n, _)| (n.to_string(), format!("weft:{n}"))).collect();
    if !builtin_only {
        let dir = from.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let siblings = std::fs::read_dir(dir).into_iter().flatten().flatten();
        for entry in siblings {
            let file = entry.file_name();
            let Some(stem) = file.to_str().and_then(|f| f.strip_suffix(".toml")) else { continue };
            if is_identifier(stem) && entry.path() != from {
                candidates.insert(0, (stem.to_string(), stem.to_string()));
            }
        }
    }
    match crate::diag::did_you_mean(bare, candidates.iter().map(|(k, _)| k.as_str())) {
        Some(k) => {
            let spelled = candidates.iter().find(|(c, _)| c == k).map(|(_, s)| s.as_str()).unwrap_or(k);
            d.note(format!("help: did you mean `extends = \"{spelled}\"`?"))
        }
        None => d,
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
    read_text_into(sources, path, "material file")
}

/// [`read_source_into`] for any source weft reads, `what` naming it in the diagnostics
/// (`material file`, `module file`).
pub fn read_text_into(sources: &mut SourceMap, path: &Path, what: &str) -> Result<FileId, Vec<Diagnostic>> {
    use std::io::Read;
    let name = path.display().to_string();
    let cannot =
        |e: std::io::Error| vec![Diagnostic::error(Code::FileUnreadable, format!("cannot read `{name}`: {e}"))];
    // Looked at before opening: opening a FIFO would wait for a writer forever.
    if let Some(kind) = file_kind(path) {
        return Err(vec![Diagnostic::error(Code::NotAFile, format!("`{name}` is {kind}, not a {what}"))]);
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
            format!("{what} is {size} bytes; the limit is {MAX_FILE_BYTES} bytes"),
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
            Err(vec![Diagnostic::error(Code::NotUtf8, format!("{what} is not UTF-8 text"))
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
        // serde's label lists the allowed keys already: add only a close one.
        if let Some((key, known)) = unknown_field(&msg) {
            d = crate::diag::help_if_close(d, key, known);
        }
        vec![d]
    })
}

/// The key and the allowed keys of serde's "unknown field `x`, expected one of `a`, `b`".
fn unknown_field(msg: &str) -> Option<(&str, Vec<&str>)> {
    let rest = msg.lines().next()?.strip_prefix("unknown field `")?;
    let (key, rest) = rest.split_once('`')?;
    let known = rest.split('`').skip(1).step_by(2).collect();
    Some((key, known))
}

pub(super) fn describe_toml_error(msg: &str) -> (Code, &'static str, String) {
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
