//! A weft material as a MaterialX document with an OpenPBR Surface (MaterialX 1.39's
//! `open_pbr_surface`): its material's `[[openpbr]]` rows applied to the instance's values
//! (the Standard's give base colour, metalness, roughness, IOR, emission and opacity; a
//! child's rows add its lobes), and a note for what OpenPBR cannot carry (README, "Take
//! your material elsewhere"). No material is known here by name.

use crate::MaterialInstance;
use serde_json::Value as Json;
use weft_interface::interchange::{self as ic, FieldType};

/// One OpenPBR input: name, MaterialX type, value as MaterialX writes it.
pub type Input = (String, &'static str, String);

/// The OpenPBR form of a material instance.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenPbr {
    /// The inputs set (the rest keep OpenPBR's defaults).
    pub inputs: Vec<Input>,
    /// What OpenPBR does not carry, one sentence each.
    pub warnings: Vec<String>,
}

/// The OpenPBR inputs for instance `m`, in row order (a field written twice keeps its
/// last value, in its first place).
pub fn openpbr(m: &MaterialInstance) -> OpenPbr {
    let (written, mut warnings) =
        crate::interchange::export(&m.info.interchange.openpbr, m, ic::OPENPBR_INPUTS, "OpenPBR");
    let mut inputs: Vec<Input> = Vec::new();
    for (field, value) in written {
        let ty = match ic::field(ic::OPENPBR_INPUTS, &field).map(|f| f.ty) {
            Some(FieldType::Numbers(3)) => "color3",
            Some(FieldType::Bool) => "boolean",
            _ => "float",
        };
        // Numbers as the f32 they were set as (`0.3`, not its f64 expansion).
        let show = |v: &Json| v.as_f64().map_or_else(|| v.to_string(), |x| format!("{}", x as f32));
        let text = match &value {
            Json::Array(a) => a.iter().map(show).collect::<Vec<_>>().join(", "),
            v => show(v),
        };
        match inputs.iter_mut().find(|(n, ..)| *n == field) {
            Some(slot) => *slot = (field, ty, text),
            None => inputs.push((field, ty, text)),
        }
    }
    if let Some(w) = crate::interchange::unmapped_warning(&m.info, "OpenPBR") {
        warnings.push(w);
    }
    OpenPbr { inputs, warnings }
}

/// A MaterialX 1.39 document: an `open_pbr_surface` named `NAME_surface` and a
/// `surfacematerial` named `NAME` using it, in linear Rec. 709, with the notes as a comment.
pub fn mtlx_document(name: &str, variant: &str, pbr: &OpenPbr) -> String {
    let ident: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    let ident = if ident.starts_with(|c: char| c.is_ascii_digit()) { format!("m_{ident}") } else { ident };
    let mut out = String::from("<?xml version=\"1.0\"?>\n<materialx version=\"1.39\" colorspace=\"lin_rec709\">\n");
    out.push_str(&format!(
        "  <!-- weft material `{name}` ({variant}), exported by weft {}.",
        env!("CARGO_PKG_VERSION")
    ));
    for w in &pbr.warnings {
        out.push_str(&format!("\n       Not carried: {}.", w.replace("--", "-")));
    }
    out.push_str(" -->\n");
    out.push_str(&format!("  <open_pbr_surface name=\"{ident}_surface\" type=\"surfaceshader\">\n"));
    for (input, ty, value) in &pbr.inputs {
        out.push_str(&format!("    <input name=\"{input}\" type=\"{ty}\" value=\"{value}\" />\n"));
    }
    out.push_str("  </open_pbr_surface>\n");
    out.push_str(&format!("  <surfacematerial name=\"{ident}\" type=\"material\">\n"));
    out.push_str(&format!(
        "    <input name=\"surfaceshader\" type=\"surfaceshader\" nodename=\"{ident}_surface\" />\n"
    ));
    out.push_str("  </surfacematerial>\n</materialx>\n");
    out
}
