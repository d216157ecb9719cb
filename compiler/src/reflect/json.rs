//! The manifest's JSON layout: readable at the top, one line per repeated record.
//!
//! Objects and arrays are indented two spaces down to [`INLINE_DEPTH`]; anything deeper
//! (a variant, a parameter, a struct field, a pass list) is written on one line, and an
//! array of plain values (strings, numbers) is filled into lines of at most [`WIDTH`]
//! columns. So a diff of two libraries shows one changed line per changed variant, and the
//! full variant space stays small. Key order is the types' field order (sorted).

use serde_json::Value;

/// Containers nested deeper than this are written on one line.
pub const INLINE_DEPTH: usize = 4;
/// Line width for arrays of plain values.
pub const WIDTH: usize = 100;

/// `value` as manifest text, ending in a newline.
pub fn to_text(value: &Value) -> String {
    let mut out = String::new();
    write(value, 0, &mut out);
    out.push('\n');
    out
}

fn compact(value: &Value) -> String {
    // Serialising a `Value` cannot fail: its keys are strings.
    serde_json::to_string(value).unwrap_or_default()
}

fn indent(out: &mut String, depth: usize) {
    out.push('\n');
    out.extend(std::iter::repeat_n("  ", depth));
}

fn write(value: &Value, depth: usize, out: &mut String) {
    match value {
        Value::Object(map) if !map.is_empty() && depth < INLINE_DEPTH => {
            out.push('{');
            for (i, (k, v)) in map.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                indent(out, depth + 1);
                out.push_str(&compact(&Value::String(k.clone())));
                out.push_str(": ");
                write(v, depth + 1, out);
            }
            indent(out, depth);
            out.push('}');
        }
        Value::Array(items) if !items.is_empty() && depth < INLINE_DEPTH => {
            let plain = items.iter().all(|v| !v.is_array() && !v.is_object());
            let one_line = format!("[{}]", items.iter().map(compact).collect::<Vec<_>>().join(", "));
            if plain && depth * 2 + one_line.len() <= WIDTH {
                out.push_str(&one_line);
                return;
            }
            out.push('[');
            let mut column = usize::MAX;
            for (i, v) in items.iter().enumerate() {
                let text = if plain { compact(v) } else { String::new() };
                if plain && column != usize::MAX && column + text.len() + 2 <= WIDTH {
                    out.push_str(", ");
                    column += 2;
                } else {
                    if i > 0 {
                        out.push(',');
                    }
                    indent(out, depth + 1);
                    column = (depth + 1) * 2;
                }
                if plain {
                    out.push_str(&text);
                    column += text.len();
                } else {
                    write(v, depth + 1, out);
                }
            }
            indent(out, depth);
            out.push(']');
        }
        other => out.push_str(&compact(other)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_inlines_deep_records() {
        let v = serde_json::json!({
            "a": [1, 2, 3],
            "b": {"c": [{"d": {"e": [1, {"f": 2}]}}], "long": (0..60).map(|i| format!("s{i}")).collect::<Vec<_>>()},
            "empty": {}, "none": [], "s": "x\"y"
        });
        let text = to_text(&v);
        assert_eq!(serde_json::from_str::<Value>(&text).expect("parses"), v);
        // The record at depth 4 is on one line.
        assert!(text.contains(r#"{"e":[1,{"f":2}]}"#), "{text}");
        assert!(text.lines().all(|l| l.len() <= WIDTH || !l.trim_start().starts_with('"')), "{text}");
        assert!(text.contains("\"a\": [1, 2, 3]"), "{text}");
    }
}
