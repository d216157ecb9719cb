//! The machine-readable form of a [`Diagnostic`]: what `--message-format json` prints, one
//! object per line (in the spirit of rustc's JSON diagnostics). docs/diagnostics.md is the
//! reference; the field names are a contract and only grow.

use super::{Diagnostic, FileId, Severity, SourceMap, Span};
use serde::{Deserialize, Serialize};

/// A position in a file: 1-based line, and 1-based column counted in Unicode scalar values
/// (characters) from the start of the line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct JsonPosition {
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
}

/// One labelled span. Byte offsets are into the file named by `file` (UTF-8), `byte_end` and
/// `end` exclusive.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct JsonLabel {
    /// Whether this is the diagnostic's caret.
    pub primary: bool,
    /// What the label says at this place.
    pub message: String,
    /// The file's name as diagnostics print it (usually its path).
    pub file: String,
    /// First byte, inclusive.
    pub byte_start: usize,
    /// End byte, exclusive.
    pub byte_end: usize,
    /// Where it starts.
    pub start: JsonPosition,
    /// Where it ends (exclusive).
    pub end: JsonPosition,
}

/// One diagnostic. `file`, `byte_start`, `byte_end`, `start` and `end` repeat the primary
/// label's place (null for a diagnostic about no place in a file, such as an unreadable
/// directory).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct JsonDiagnostic {
    /// The stable code, `E0401`.
    pub code: String,
    /// `error`, `warning` or `internal` (a bug in weft or naga).
    pub severity: String,
    /// One line saying what is wrong.
    pub message: String,
    /// The primary label's file.
    pub file: Option<String>,
    /// The primary label's first byte.
    pub byte_start: Option<usize>,
    /// The primary label's end byte (exclusive).
    pub byte_end: Option<usize>,
    /// The primary label's start.
    pub start: Option<JsonPosition>,
    /// The primary label's end (exclusive).
    pub end: Option<JsonPosition>,
    /// Every label with a place, the primary one first.
    pub labels: Vec<JsonLabel>,
    /// Notes, in order (labels without a place become notes, as on a terminal).
    pub notes: Vec<String>,
    /// Suggested fixes (the notes that start with `help: ` on a terminal, without it).
    pub help: Vec<String>,
    /// The diagnostic exactly as the human format prints it.
    pub rendered: String,
}

impl SourceMap {
    fn position(&self, id: FileId, offset: usize) -> JsonPosition {
        let (line, column) = self.line_col_at(id, offset);
        JsonPosition { line, column }
    }

    fn json_label(&self, span: Span, message: &str, primary: bool) -> Option<JsonLabel> {
        let (file, range) = self.locate(span)?;
        Some(JsonLabel {
            primary,
            message: message.to_string(),
            file: self.name(file).to_string(),
            byte_start: range.start,
            byte_end: range.end,
            start: self.position(file, range.start),
            end: self.position(file, range.end),
        })
    }
}

impl Diagnostic {
    /// The machine-readable form, with positions resolved against `sources`.
    pub fn to_json(&self, sources: &SourceMap) -> JsonDiagnostic {
        let mut labels = Vec::new();
        let mut notes = Vec::new();
        for l in &self.labels {
            match sources.json_label(l.span, &l.message, l.primary) {
                Some(label) => labels.push(label),
                None if !l.message.is_empty() => notes.push(l.message.clone()),
                None => {}
            }
        }
        // The primary label first; otherwise the order of the human form.
        labels.sort_by_key(|l| !l.primary);
        let mut help = Vec::new();
        for n in &self.notes {
            match n.strip_prefix("help: ") {
                Some(h) => help.push(h.to_string()),
                None => notes.push(n.clone()),
            }
        }
        let main = labels.first();
        JsonDiagnostic {
            code: self.code.id().to_string(),
            severity: match self.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
                Severity::Internal => "internal",
            }
            .to_string(),
            message: self.message.clone(),
            file: main.map(|l| l.file.clone()),
            byte_start: main.map(|l| l.byte_start),
            byte_end: main.map(|l| l.byte_end),
            start: main.map(|l| l.start),
            end: main.map(|l| l.end),
            labels,
            notes,
            help,
            rendered: self.render(sources),
        }
    }

    /// [`Diagnostic::to_json`] as one line of JSON text (no newline).
    pub fn to_json_line(&self, sources: &SourceMap) -> String {
        // Serialising plain strings and numbers cannot fail.
        serde_json::to_string(&self.to_json(sources)).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::super::Code;
    use super::*;

    #[test]
    fn json_positions_are_one_based_characters_and_help_is_split_from_notes() {
        let mut sm = SourceMap::new();
        let _ = sm.add("other.toml", "padding\n");
        let f = sm.add("m.toml", "a = 1\n# é\nx = ñame\n");
        let start = "a = 1\n# é\nx = ".len();
        let d = Diagnostic::error(Code::UnknownName, "unknown name `ñame`")
            .at(sm.span(f, start..start + "ñame".len()), "not declared")
            .also(Span::NONE, "placeless label")
            .note("a note")
            .note("help: did you mean `name`?");
        let j = d.to_json(&sm);
        assert_eq!(j.code, "E0301");
        assert_eq!(j.severity, "error");
        assert_eq!(j.file.as_deref(), Some("m.toml"));
        assert_eq!((j.byte_start, j.byte_end), (Some(start), Some(start + 5)));
        assert_eq!(j.start, Some(JsonPosition { line: 3, column: 5 }));
        assert_eq!(j.end, Some(JsonPosition { line: 3, column: 9 }));
        assert_eq!(j.labels.len(), 1);
        assert_eq!(j.notes, ["placeless label", "a note"]);
        assert_eq!(j.help, ["did you mean `name`?"]);
        assert!(j.rendered.starts_with("error[E0301]: unknown name"), "{}", j.rendered);
        let line = d.to_json_line(&sm);
        assert!(!line.contains('\n'));
        let back: JsonDiagnostic = serde_json::from_str(&line).expect("round trip");
        assert_eq!(back, j);
    }
}
