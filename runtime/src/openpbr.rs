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

use crate::gltf_material::InstanceValues;
use crate::MaterialInstance;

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
    let v = InstanceValues(m);
    let mut pbr = OpenPbr { inputs: Vec::new(), warnings: Vec::new() };
    core_inputs(&v, &mut pbr);
    family_inputs(&v, &mut pbr);
    pbr
}

fn rgb(v: &InstanceValues, name: &str) -> Option<[f32; 3]> {
    v.rgba(name).map(|[r, g, b, _]| [r, g, b])
}

/// Base, specular, emission and opacity: what every material has from the Standard.
fn core_inputs(v: &InstanceValues, pbr: &mut OpenPbr) {
    let inputs = &mut pbr.inputs;
    inputs.push(("base_color", "color3", color3(rgb(v, "color").unwrap_or([0.8; 3]))));
    inputs.push(("base_metalness", "float", float(v.f("metallic").unwrap_or(0.0))));
    inputs.push(("specular_roughness", "float", float(1.0 - v.f("smoothness").unwrap_or(0.5))));
    inputs.push(("specular_ior", "float", float(1.5)));
    if v.is("emission", "on") {
        let e = rgb(v, "emission_color").unwrap_or([0.0; 3]);
        let peak = e.iter().copied().fold(0.0f32, f32::max);
        if peak > 0.0 {
            inputs.push(("emission_color", "color3", color3(e.map(|c| c / peak))));
            inputs.push(("emission_luminance", "float", float(peak)));
        }
    }
    let alpha = v.rgba("color").map_or(1.0, |c| c[3]);
    if v.is("alpha_mode", "cutout") {
        inputs.push(("geometry_opacity", "float", float(alpha)));
        pbr.warnings.push("cutout's alpha test is the renderer's: OpenPBR's opacity is fractional".into());
    } else if v.is("alpha_mode", "fade") || v.is("alpha_mode", "transparent") {
        inputs.push(("geometry_opacity", "float", float(alpha)));
    }
}

/// What the material's family adds: satin's fuzz and anisotropy, laser's thin film, gauze's
/// mean opacity, fur's tips; or the note that its look has no OpenPBR form.
fn family_inputs(v: &InstanceValues, pbr: &mut OpenPbr) {
    let (inputs, warnings) = (&mut pbr.inputs, &mut pbr.warnings);
    if v.family("satin") {
        if v.is("sheen", "on") {
            inputs.push(("fuzz_weight", "float", float(1.0)));
            inputs.push(("fuzz_color", "color3", color3(rgb(v, "sheen_color").unwrap_or([1.0; 3]))));
            inputs.push(("fuzz_roughness", "float", float(v.f("sheen_roughness").unwrap_or(0.5))));
        }
        inputs.push(("specular_roughness_anisotropy", "float", float(v.f("anisotropy").unwrap_or(0.0))));
        warnings.push(
            "satin's thread angle and its two thread lobes: OpenPBR has one anisotropic lobe along geometry_tangent"
                .into(),
        );
    } else if v.family("laser") {
        let (lo, hi) = (v.f("thickness_min").unwrap_or(100.0), v.f("thickness_max").unwrap_or(400.0));
        inputs.push(("thin_film_weight", "float", float(v.f("iridescence").unwrap_or(1.0))));
        inputs.push(("thin_film_thickness", "float", float((lo + hi) * 0.5 / 1000.0)));
        inputs.push(("thin_film_ior", "float", float(v.f("film_ior").unwrap_or(1.3))));
        warnings.push("laser's film thickness range is its middle, in micrometres".into());
        if !v.is("control", "thin_film") {
            warnings.push("laser's hue ring is written as OpenPBR's thin film at laser's film values".into());
        }
    } else if v.family("gauze") {
        // Its view-dependent opacity's mean, times its colour's alpha (one opacity input).
        let denier = v.f("denier").unwrap_or(1.5);
        let alpha = v.rgba("color").map_or(1.0, |c| c[3]);
        inputs.retain(|(name, ..)| *name != "geometry_opacity");
        inputs.push(("geometry_opacity", "float", float(alpha * 2.0 / (denier + 2.0))));
        inputs.push(("specular_roughness_anisotropy", "float", float(v.f("anisotropy").unwrap_or(0.0).abs())));
        warnings.push("gauze's opacity grows toward grazing angles (sin(theta)^denier): OpenPBR's is its mean".into());
    } else if v.family("fur") {
        inputs.push(("fuzz_weight", "float", float(1.0)));
        inputs.push(("fuzz_color", "color3", color3(rgb(v, "tip_color").unwrap_or([1.0; 3]))));
        warnings.push("fur's shells have no OpenPBR form: fuzz stands for the tips".into());
    } else if v.family("glitter") {
        warnings.push("glitter's flakes have no OpenPBR form: the base shows".into());
    }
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
