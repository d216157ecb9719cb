//! Diagnostics: every error weft reports carries spans into the material files and is
//! rendered with codespan-reporting (file:line:column, a caret, what was expected).
//!
//! All spans in weft are [`Span`]s in one *global* byte space: each loaded source file gets
//! a base offset in a [`SourceMap`], so a span alone says which file it points into. This
//! lets spans travel through naga's arenas (whose `Span` has no file id) and come back.

mod codes;
mod json;

pub use codes::Code;
pub use json::{JsonDiagnostic, JsonLabel, JsonPosition};

use codespan_reporting::diagnostic as cs;
use codespan_reporting::files::{self, Files};
use codespan_reporting::term;
use std::ops::Range;

/// A byte range in the global source space of a [`SourceMap`]. `start == end == 0` is "no span".
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    /// First byte, inclusive.
    pub start: u32,
    /// End byte, exclusive.
    pub end: u32,
}

impl Span {
    /// No position ("no span").
    pub const NONE: Span = Span { start: 0, end: 0 };

    /// The bytes `start..end` of the global space.
    pub fn new(start: u32, end: u32) -> Self {
        Span { start, end }
    }

    /// Whether this is [`Span::NONE`].
    pub fn is_none(&self) -> bool {
        self.start == 0 && self.end == 0
    }

    /// The smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        if self.is_none() {
            return other;
        }
        if other.is_none() {
            return self;
        }
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// The same range as naga's span (for IR built from this source).
    pub fn to_naga(self) -> naga::Span {
        if self.is_none() {
            naga::Span::UNDEFINED
        } else {
            naga::Span::new(self.start, self.end)
        }
    }

    /// A naga span back in the global space (`UNDEFINED` becomes [`Span::NONE`]).
    pub fn from_naga(span: naga::Span) -> Span {
        match span.to_range() {
            Some(r) => Span::new(r.start as u32, r.end as u32),
            None => Span::NONE,
        }
    }
}

/// Identifies a file in a [`SourceMap`].
pub type FileId = usize;

struct SourceFile {
    name: String,
    text: String,
    base: u32,
    line_starts: Vec<usize>,
}

/// All source files of one compilation, each placed at its own base offset in a global
/// byte space (base offsets start at 1 so that offset 0 means "no position").
#[derive(Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
    next_base: u32,
}

impl SourceMap {
    /// An empty map; the first file starts at offset 1.
    pub fn new() -> Self {
        SourceMap { files: Vec::new(), next_base: 1 }
    }

    /// Adds a file; returns its id. `name` is what diagnostics print (usually the path).
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) -> FileId {
        let text = text.into();
        let base = self.next_base;
        // One byte of gap after each file so an end-of-file span stays inside it.
        self.next_base = base.saturating_add(text.len() as u32).saturating_add(1);
        let line_starts = files::line_starts(&text).collect();
        self.files.push(SourceFile { name: name.into(), text, base, line_starts });
        self.files.len() - 1
    }

    /// The file added under `name`, if any (files are loaded once per compilation).
    pub fn find(&self, name: &str) -> Option<FileId> {
        self.files.iter().position(|f| f.name == name)
    }

    /// The name diagnostics print for `id` (usually its path).
    pub fn name(&self, id: FileId) -> &str {
        &self.files[id].name
    }

    /// The full text of `id`.
    pub fn text(&self, id: FileId) -> &str {
        &self.files[id].text
    }

    /// The global span of `range` (bytes) in file `id`.
    pub fn span(&self, id: FileId, range: Range<usize>) -> Span {
        let base = self.files[id].base;
        Span::new(base + range.start as u32, base + range.end as u32)
    }

    /// The global offset of byte 0 of file `id`.
    pub fn base(&self, id: FileId) -> u32 {
        self.files[id].base
    }

    /// Which file a global span points into, and the local byte range.
    pub fn locate(&self, span: Span) -> Option<(FileId, Range<usize>)> {
        if span.is_none() {
            return None;
        }
        let idx = self.files.partition_point(|f| f.base <= span.start).checked_sub(1)?;
        let f = &self.files[idx];
        let start = (span.start - f.base) as usize;
        let end = ((span.end.max(span.start) - f.base) as usize).min(f.text.len());
        if start > f.text.len() {
            return None;
        }
        Some((idx, start..end))
    }

    /// 1-based line and column of a global offset.
    pub fn line_col(&self, span: Span) -> Option<(FileId, usize, usize)> {
        let (id, range) = self.locate(span)?;
        let (line, col) = self.line_col_at(id, range.start);
        Some((id, line, col))
    }

    /// 1-based line and column (in characters) of byte `offset` of file `id`, clamped to
    /// the file and to a character boundary.
    pub fn line_col_at(&self, id: FileId, offset: usize) -> (usize, usize) {
        let f = &self.files[id];
        let mut offset = offset.min(f.text.len());
        while !f.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = f.line_starts.partition_point(|&s| s <= offset) - 1;
        (line + 1, f.text[f.line_starts[line]..offset].chars().count() + 1)
    }
}

impl<'a> Files<'a> for SourceMap {
    type FileId = FileId;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: FileId) -> Result<&'a str, files::Error> {
        self.files.get(id).map(|f| f.name.as_str()).ok_or(files::Error::FileMissing)
    }

    fn source(&'a self, id: FileId) -> Result<&'a str, files::Error> {
        self.files.get(id).map(|f| f.text.as_str()).ok_or(files::Error::FileMissing)
    }

    fn line_index(&'a self, id: FileId, byte_index: usize) -> Result<usize, files::Error> {
        let f = self.files.get(id).ok_or(files::Error::FileMissing)?;
        Ok(f.line_starts.partition_point(|&s| s <= byte_index) - 1)
    }

    fn line_range(&'a self, id: FileId, line_index: usize) -> Result<Range<usize>, files::Error> {
        let f = self.files.get(id).ok_or(files::Error::FileMissing)?;
        let start = *f
            .line_starts
            .get(line_index)
            .ok_or(files::Error::LineTooLarge { given: line_index, max: f.line_starts.len() - 1 })?;
        let end = f.line_starts.get(line_index + 1).copied().unwrap_or(f.text.len());
        Ok(start..end)
    }
}

/// How bad a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// A problem in the input: the operation fails (exit code 1).
    Error,
    /// Suspicious input that still compiles.
    Warning,
    /// A bug in weft or naga, not in the input (exit code 2).
    Internal,
}

/// A labelled span in a diagnostic.
#[derive(Clone, Debug)]
pub struct Label {
    /// Where, in the global space of the [`SourceMap`].
    pub span: Span,
    /// What is wrong or expected at this place.
    pub message: String,
    /// The caret of the diagnostic (one per diagnostic), rather than a secondary place.
    pub primary: bool,
}

/// One problem, with where it is and what was expected.
#[derive(Clone, Debug)]
pub struct Diagnostic {
    /// Error, warning or internal.
    pub severity: Severity,
    /// The stable code tools match on ([`Code`]); the message may be reworded.
    pub code: Code,
    /// One line saying what is wrong.
    pub message: String,
    /// The places it concerns, primary first.
    pub labels: Vec<Label>,
    /// Notes in order; a note that starts with `help: ` suggests a fix.
    pub notes: Vec<String>,
}

impl Diagnostic {
    /// An error with its stable code; add places with [`Diagnostic::at`] and [`Diagnostic::also`].
    pub fn error(code: Code, message: impl Into<String>) -> Self {
        Diagnostic { severity: Severity::Error, code, message: message.into(), labels: Vec::new(), notes: Vec::new() }
    }

    /// A bug in weft or naga ([`Code::Internal`]).
    pub fn internal(message: impl Into<String>) -> Self {
        Diagnostic { severity: Severity::Internal, ..Diagnostic::error(Code::Internal, message) }
    }

    /// A warning with its stable code.
    pub fn warning(code: Code, message: impl Into<String>) -> Self {
        Diagnostic { severity: Severity::Warning, ..Diagnostic::error(code, message) }
    }

    /// Adds the primary label (the caret).
    pub fn at(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label { span, message: message.into(), primary: true });
        self
    }

    /// Adds a secondary label.
    pub fn also(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label { span, message: message.into(), primary: false });
        self
    }

    /// Adds a note (start it with `help: ` to suggest a fix).
    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// Whether it fails the operation (errors and internal errors).
    pub fn is_error(&self) -> bool {
        !matches!(self.severity, Severity::Warning)
    }

    /// Renders as plain text (no colour) against `sources`.
    pub fn render(&self, sources: &SourceMap) -> String {
        let diag = self.to_codespan(sources);
        let config = term::Config::default();
        term::emit_into_string(&config, sources, &diag)
            .unwrap_or_else(|_| format!("error[{}]: {}\n", self.code.id(), self.message))
    }

    fn to_codespan(&self, sources: &SourceMap) -> cs::Diagnostic<FileId> {
        let mut d = match self.severity {
            Severity::Error => cs::Diagnostic::error(),
            Severity::Warning => cs::Diagnostic::warning(),
            Severity::Internal => cs::Diagnostic::bug(),
        }
        .with_message(&self.message)
        .with_code(self.code.id());
        let mut notes = self.notes.clone();
        for l in &self.labels {
            match sources.locate(l.span) {
                Some((file, range)) => {
                    let label =
                        if l.primary { cs::Label::primary(file, range) } else { cs::Label::secondary(file, range) };
                    d.labels.push(label.with_message(&l.message));
                }
                None if !l.message.is_empty() => notes.push(l.message.clone()),
                None => {}
            }
        }
        d.with_notes(notes)
    }
}

/// Renders all diagnostics, one after another.
pub fn render_all(diags: &[Diagnostic], sources: &SourceMap) -> String {
    diags.iter().map(|d| d.render(sources)).collect()
}

pub use weft_interface::did_you_mean;

/// Appends a "did you mean" note when a close name exists (and nothing else).
pub fn help_if_close<'a>(diag: Diagnostic, name: &str, known: impl IntoIterator<Item = &'a str>) -> Diagnostic {
    match did_you_mean(name, known) {
        Some(k) => diag.note(did_you_mean_note(k)),
        None => diag,
    }
}

fn did_you_mean_note(k: &str) -> String {
    format!("help: did you mean `{k}`?")
}

/// Appends a "did you mean" note when a close name exists, else lists what is allowed.
pub fn suggest<'a>(
    diag: Diagnostic,
    name: &str,
    known: impl IntoIterator<Item = &'a str> + Clone,
    what: &str,
) -> Diagnostic {
    match did_you_mean(name, known.clone()) {
        Some(k) => diag.note(did_you_mean_note(k)),
        None => {
            let list: Vec<String> = known.into_iter().map(|k| format!("`{k}`")).collect();
            if list.is_empty() {
                diag.note(format!("no {what} is declared"))
            } else if list.len() <= 12 {
                diag.note(format!("known {what}s: {}", list.join(", ")))
            } else {
                diag
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_allow_one_swap_and_small_typos() {
        assert_eq!(did_you_mean("nosie", ["noise", "curve"]), Some("noise"));
        assert_eq!(did_you_mean("normalise", ["normalize", "length"]), Some("normalize"));
        assert_eq!(did_you_mean("xyz", ["noise", "curve"]), None);
    }

    #[test]
    fn spans_map_back_to_their_file_line_and_column() {
        let mut sm = SourceMap::new();
        let a = sm.add("a.toml", "one\ntwo\n");
        let b = sm.add("b.toml", "x = 1\n");
        let span = sm.span(b, 4..5);
        assert_eq!(sm.locate(span), Some((b, 4..5)));
        assert_eq!(sm.line_col(sm.span(a, 5..6)), Some((a, 2, 2)));
        assert!(sm.locate(Span::NONE).is_none());
    }
}
