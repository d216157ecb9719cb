//! A weft material as a MaterialX document with an OpenPBR Surface (MaterialX 1.39's
//! `open_pbr_surface`): the closest OpenPBR inputs for its values, and a note for what
//! OpenPBR cannot carry (README, "Take your material elsewhere").
//!
//! Every material: `base_color` (RGB of `color`), `base_metalness` (`metallic`),
//! `specular_roughness` (1 - `smoothness`, both perceptual), `specular_ior` 1.5 (the
//! Standard's dielectric F0 of 0.04), emission as `emission_color` (normalised) times
//! `emission_luminance` (its peak), and `geometry_opacity` (`color`'s alpha) where the alpha
//! mode is not opaque. Satin's sheen is `fuzz`, its anisotropy
//! `specular_roughness_anisotropy`; laser's thin film `thin_film_*` (thickness in
//! micrometres, the middle of its range); gauze's view-dependent opacity its mean
//! (2 / (denier + 2)) and its anisotropy; fur's tips `fuzz`.

use crate::{MaterialInstance, Value};

/// One OpenPBR input: name, MaterialX type, value as MaterialX writes it.
pub type Input = (&'static str, &'static str, String);

/// The OpenPBR form of a material instance.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenPbr {
    /// The inputs set (the rest keep OpenPBR's defaults).
    pub inputs: Vec<Input>,
    /// What OpenPBR does not carry, one sentence each.
    pub warnings: Vec<String>,
}

fn float(x: f32) -> String {
    format!("{x}")
}

fn color3(c: [f32; 3]) -> String {
    format!("{}, {}, {}", c[0], c[1], c[2])
}

/// The OpenPBR inputs for instance `m`.
pub fn openpbr(m: &MaterialInstance) -> OpenPbr {
    let f = |name: &str| match m.get(name) {
        Ok(Value::F32(x)) => Some(x),
        _ => None,
    };
    let rgb = |name: &str| match m.get(name) {
        Ok(Value::Vec4([r, g, b, _]) | Value::Vec3([r, g, b])) => Some([r, g, b]),
        _ => None,
    };
    let feature = |name: &str| m.feature(name).ok().map(str::to_string);
    let family = |name: &str| m.name() == name || m.info.extends.iter().any(|e| e == name);
    let mut inputs: Vec<Input> = Vec::new();
    let mut warnings = Vec::new();
    inputs.push(("base_color", "color3", color3(rgb("color").unwrap_or([0.8; 3]))));
    inputs.push(("base_metalness", "float", float(f("metallic").unwrap_or(0.0))));
    inputs.push(("specular_roughness", "float", float(1.0 - f("smoothness").unwrap_or(0.5))));
    inputs.push(("specular_ior", "float", float(1.5)));
    if feature("emission").as_deref() == Some("on") {
        let e = rgb("emission_color").unwrap_or([0.0; 3]);
        let peak = e.iter().copied().fold(0.0f32, f32::max);
        if peak > 0.0 {
            inputs.push(("emission_color", "color3", color3(e.map(|c| c / peak))));
            inputs.push(("emission_luminance", "float", float(peak)));
        }
    }
    match feature("alpha_mode").as_deref() {
        Some("cutout") => {
            let alpha = match m.get("color") {
                Ok(Value::Vec4(c)) => c[3],
                _ => 1.0,
            };
            inputs.push(("geometry_opacity", "float", float(alpha)));
            warnings.push("cutout's alpha test is the renderer's: OpenPBR's opacity is fractional".into());
        }
        Some("fade" | "transparent") => {
            if let Ok(Value::Vec4(c)) = m.get("color") {
                inputs.push(("geometry_opacity", "float", float(c[3])));
            }
        }
        _ => {}
    }
    if family("satin") {
        if feature("sheen").as_deref() == Some("on") {
            inputs.push(("fuzz_weight", "float", float(1.0)));
            inputs.push(("fuzz_color", "color3", color3(rgb("sheen_color").unwrap_or([1.0; 3]))));
            inputs.push(("fuzz_roughness", "float", float(f("sheen_roughness").unwrap_or(0.5))));
        }
        inputs.push(("specular_roughness_anisotropy", "float", float(f("anisotropy").unwrap_or(0.0))));
        warnings.push(
            "satin's thread angle and its two thread lobes: OpenPBR has one anisotropic lobe along geometry_tangent"
                .into(),
        );
    } else if family("laser") {
        let (lo, hi) = (f("thickness_min").unwrap_or(100.0), f("thickness_max").unwrap_or(400.0));
        inputs.push(("thin_film_weight", "float", float(f("iridescence").unwrap_or(1.0))));
        inputs.push(("thin_film_thickness", "float", float((lo + hi) * 0.5 / 1000.0)));
        inputs.push(("thin_film_ior", "float", float(f("film_ior").unwrap_or(1.3))));
        warnings.push("laser's film thickness range is its middle, in micrometres".into());
        if feature("control").as_deref() != Some("thin_film") {
            warnings.push("laser's hue ring is written as OpenPBR's thin film at laser's film values".into());
        }
    } else if family("gauze") {
        let denier = f("denier").unwrap_or(1.5);
        inputs.push(("geometry_opacity", "float", float(2.0 / (denier + 2.0))));
        inputs.push(("specular_roughness_anisotropy", "float", float(f("anisotropy").unwrap_or(0.0).abs())));
        warnings.push("gauze's opacity grows toward grazing angles (sin(theta)^denier): OpenPBR's is its mean".into());
    } else if family("fur") {
        inputs.push(("fuzz_weight", "float", float(1.0)));
        inputs.push(("fuzz_color", "color3", color3(rgb("tip_color").unwrap_or([1.0; 3]))));
        warnings.push("fur's shells have no OpenPBR form: fuzz stands for the tips".into());
    } else if family("glitter") {
        warnings.push("glitter's flakes have no OpenPBR form: the base shows".into());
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
