//! The reference part of `docs/manifest.md`, generated from the JSON Schema of these types,
//! whose descriptions are the types' doc comments: one section per type, a table of its
//! fields (JSON type, required or not, meaning) or of its values. The test command
//! regenerates it and fails on any difference, so the document cannot drift from the types.

use serde_json::Value;
use std::fmt::Write;

/// The Markdown of every type of the manifest, the root first, then the others by name.
pub fn reference_markdown() -> String {
    let schema = serde_json::to_value(crate::json_schema()).unwrap_or(Value::Null);
    let mut out = String::new();
    out.push_str("### Blend factors and operations in GL and D3D\n\n");
    out.push_str("| manifest (WebGPU) | GL, WebGL | D3D12 |\n|---|---|---|\n");
    for f in crate::BlendFactor::VALUES {
        let _ = writeln!(out, "| `{}` | `{}` | `{}` |", f.name(), f.gl(), f.d3d());
    }
    for o in crate::BlendOp::VALUES {
        let _ = writeln!(out, "| `{}` | `{}` | `{}` |", o.name(), o.gl(), o.d3d());
    }
    out.push('\n');
    out.push_str("### Interchange fields\n\nWhat a `[[gltf]]` or `[[openpbr]]` row's `field` may name ([`Mapping`](#mapping)).\n\n");
    out.push_str(&crate::interchange::catalogue_markdown());
    section(&mut out, "Manifest", &schema);
    if let Some(defs) = schema.get("$defs").and_then(Value::as_object) {
        for (name, def) in defs {
            section(&mut out, name, def);
        }
    }
    out
}

/// Every (type, field) of the schema with its description: a test checks each is in the
/// document and described.
pub fn fields() -> Vec<(String, String, String)> {
    let schema = serde_json::to_value(crate::json_schema()).unwrap_or(Value::Null);
    let mut out = Vec::new();
    let mut add = |name: &str, def: &Value| {
        for (field, prop) in def.get("properties").and_then(Value::as_object).into_iter().flatten() {
            out.push((name.to_string(), field.clone(), description(prop)));
        }
    };
    add("Manifest", &schema);
    for (name, def) in schema.get("$defs").and_then(Value::as_object).into_iter().flatten() {
        add(name, def);
    }
    out
}

/// A description as one Markdown line: rustdoc links become code, line breaks spaces.
fn description(v: &Value) -> String {
    let text = v.get("description").and_then(Value::as_str).unwrap_or("");
    text.replace("[`", "`").replace("`]", "`").replace('\n', " ").replace('|', "\\|")
}

fn section(out: &mut String, name: &str, def: &Value) {
    let _ = writeln!(out, "### `{name}`\n\n{}\n", description(def));
    if let Some(props) = def.get("properties").and_then(Value::as_object) {
        let required: Vec<&str> =
            def.get("required").and_then(Value::as_array).into_iter().flatten().filter_map(Value::as_str).collect();
        out.push_str("| field | type | meaning |\n|---|---|---|\n");
        for (field, prop) in props {
            let optional = if required.contains(&field.as_str()) { "" } else { ", optional" };
            let _ = writeln!(out, "| `{field}` | {}{optional} | {} |", type_of(prop), description(prop));
        }
        out.push('\n');
    } else if let Some(values) = def.get("oneOf").and_then(Value::as_array) {
        out.push_str("| value | meaning |\n|---|---|\n");
        for v in values {
            let value = v.get("const").map(|c| c.to_string()).unwrap_or_else(|| type_of(v));
            let _ = writeln!(out, "| `{value}` | {} |", description(v));
        }
        out.push('\n');
    } else if let Some(alternatives) = def.get("anyOf").and_then(Value::as_array) {
        out.push_str("| form | meaning |\n|---|---|\n");
        for v in alternatives {
            let _ = writeln!(out, "| {} | {} |", type_of(v), description(v));
        }
        out.push('\n');
    }
}

/// A JSON type as the table writes it: `integer`, `[Pass]`, `Blend` or null, ...
fn type_of(v: &Value) -> String {
    if let Some(r) = v.get("$ref").and_then(Value::as_str) {
        let name = r.rsplit('/').next().unwrap_or(r);
        return format!("[`{name}`](#{})", name.to_lowercase());
    }
    if let Some(c) = v.get("const") {
        return format!("`{c}`");
    }
    if let Some(alts) = v.get("anyOf").and_then(Value::as_array) {
        return alts.iter().map(type_of).collect::<Vec<_>>().join(" or ");
    }
    match v.get("type") {
        Some(Value::String(t)) if t == "array" => {
            let item = v.get("items").map(type_of).unwrap_or_default();
            match (v.get("minItems"), v.get("maxItems")) {
                (Some(a), Some(b)) if a == b => format!("{item} x {a}"),
                _ => format!("array of {item}"),
            }
        }
        Some(Value::String(t)) if t == "object" => match v.get("additionalProperties") {
            Some(Value::Bool(false)) | None => "object".into(),
            Some(p) => format!("map of {}", type_of(p)),
        },
        Some(Value::String(t)) => {
            let range = match (v.get("minimum"), v.get("maximum")) {
                (Some(min), None) if t == "integer" && min == 0 => " &ge; 0".to_string(),
                _ => String::new(),
            };
            format!("{t}{range}")
        }
        Some(Value::Array(ts)) => ts.iter().filter_map(Value::as_str).collect::<Vec<_>>().join(" or "),
        _ => "any".into(),
    }
}
