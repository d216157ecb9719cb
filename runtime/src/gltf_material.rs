//! glTF 2.0 materials as weft material instances, by one documented mapping (README, "Bring
//! your glTF"). [`map_materials`] reads a file's JSON and says, per glTF material, which weft
//! material stands for it, with which values, features and textures, and what was dropped;
//! it neither touches a GPU nor reads a texture. [`load_gltf`] then builds the drawable parts.
//!
//! - Core metallic-roughness onto the Standard: base colour (linear RGBA) and its texture
//!   (sRGB), metallic, roughness (`smoothness = 1 - roughness`), the metallic-roughness
//!   texture (baked: weft's map holds metallic in R and smoothness in A, glTF's roughness in G
//!   and metallic in B), normal texture and scale, occlusion texture (baked: weft reads G,
//!   glTF R) and strength, emissive factor times `KHR_materials_emissive_strength` and its
//!   texture, alpha modes (OPAQUE, MASK at `alphaCutoff`, BLEND as `fade`), and
//!   `KHR_texture_transform` of the base colour texture (scale and offset; not rotation).
//! - `KHR_materials_sheen` onto satin's sheen, `KHR_materials_anisotropy` onto satin's
//!   anisotropic lobes, `KHR_materials_iridescence` onto laser's thin film.
//! - Anything else: the closest of those, with a warning that names what was dropped. An
//!   extension the file requires and weft does not map is an error, as is a factor outside
//!   the range glTF allows or a texture index the file does not have.

use crate::{Result, Value};
use serde_json::Value as Json;

/// Extensions the mapping reads.
pub const MAPPED_EXTENSIONS: &[&str] = &[
    "KHR_materials_emissive_strength",
    "KHR_texture_transform",
    "KHR_materials_sheen",
    "KHR_materials_anisotropy",
    "KHR_materials_iridescence",
];

/// How a glTF texture's texels become a weft texture's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bake {
    /// As they are.
    None,
    /// glTF metallic-roughness (G roughness, B metallic) times the factors -> weft's
    /// metallic-gloss map (R metallic, A smoothness).
    MetallicRoughness { metallic: f32, roughness: f32 },
    /// glTF occlusion (R) -> weft's occlusion map (G).
    Occlusion,
}

/// One texture a mapped material binds.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureUse {
    /// The weft texture slot.
    pub slot: &'static str,
    /// The glTF `textures` index.
    pub texture: usize,
    /// Whether the slot reads sRGB.
    pub srgb: bool,
    /// The texel conversion.
    pub bake: Bake,
}

/// What one glTF material becomes.
#[derive(Clone, Debug, PartialEq)]
pub struct MappedMaterial {
    /// The glTF `materials` index.
    pub index: usize,
    /// Its glTF name, or `material N`.
    pub name: String,
    /// The weft material: `standard`, `satin` or `laser`.
    pub material: &'static str,
    /// Parameter values, in the order they are set.
    pub params: Vec<(&'static str, Value)>,
    /// Static feature values.
    pub features: Vec<(&'static str, &'static str)>,
    /// Textures to bind.
    pub textures: Vec<TextureUse>,
    /// What the mapping dropped, one sentence each.
    pub warnings: Vec<String>,
}

/// The JSON of a `.gltf`, or of a `.glb`'s first chunk.
pub fn gltf_json(bytes: &[u8]) -> std::result::Result<Json, String> {
    let text = if bytes.starts_with(b"glTF") {
        let word = |at: usize| bytes.get(at..at + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize);
        let len = word(12).ok_or("a GLB shorter than its header")?;
        if word(16) != Some(0x4E4F_534A) {
            return Err("the GLB's first chunk is not JSON".into());
        }
        bytes.get(20..20 + len).ok_or("the GLB's JSON chunk runs past the file")?
    } else {
        bytes
    };
    serde_json::from_slice(text).map_err(|e| format!("not glTF JSON: {e}"))
}

/// The mapping of every material of the glTF JSON `root`.
pub fn map_materials(root: &Json) -> std::result::Result<Vec<MappedMaterial>, String> {
    let known = |e: &str| MAPPED_EXTENSIONS.contains(&e);
    for e in strings(root.get("extensionsRequired")) {
        if !known(e) {
            return Err(format!(
                "the file requires `{e}`, which weft does not map (it maps {})",
                MAPPED_EXTENSIONS.join(", ")
            ));
        }
    }
    let textures = root.get("textures").and_then(Json::as_array).map_or(0, Vec::len);
    let materials = root.get("materials").and_then(Json::as_array).cloned().unwrap_or_default();
    materials.iter().enumerate().map(|(i, m)| map_one(i, m, textures)).collect()
}

fn strings(v: Option<&Json>) -> impl Iterator<Item = &str> {
    v.and_then(Json::as_array).into_iter().flatten().filter_map(Json::as_str)
}

/// Reads numbers at JSON paths of one material, checking the ranges glTF gives them.
struct Reader<'a> {
    at: String,
    json: &'a Json,
    textures: usize,
}

impl Reader<'_> {
    fn get(&self, path: &[&str]) -> Option<&Json> {
        path.iter().try_fold(self.json, |v, k| v.get(*k))
    }

    fn number(&self, path: &[&str], default: f32, min: f32, max: f32) -> std::result::Result<f32, String> {
        let Some(v) = self.get(path) else { return Ok(default) };
        let x = v.as_f64().ok_or_else(|| format!("{}.{} is not a number", self.at, path.join(".")))? as f32;
        if !(min..=max).contains(&x) {
            return Err(format!("{}.{} = {x} is outside [{min}, {max}]", self.at, path.join(".")));
        }
        Ok(x)
    }

    fn numbers<const N: usize>(&self, path: &[&str], default: [f32; N]) -> std::result::Result<[f32; N], String> {
        let Some(v) = self.get(path) else { return Ok(default) };
        let bad = || format!("{}.{} must be {N} numbers in [0, 1]", self.at, path.join("."));
        let a = v.as_array().filter(|a| a.len() == N).ok_or_else(bad)?;
        let mut out = [0.0; N];
        for (o, x) in out.iter_mut().zip(a) {
            *o = x.as_f64().filter(|x| (0.0..=1.0).contains(x)).ok_or_else(bad)? as f32;
        }
        Ok(out)
    }

    /// A texture reference's `textures` index, checked against the file.
    fn texture(&self, path: &[&str]) -> std::result::Result<Option<usize>, String> {
        let Some(info) = self.get(path) else { return Ok(None) };
        let index = info.get("index").and_then(Json::as_u64).map(|i| i as usize);
        match index {
            Some(i) if i < self.textures => Ok(Some(i)),
            Some(i) => {
                Err(format!("{}.{}.index = {i}, but the file has {} textures", self.at, path.join("."), self.textures))
            }
            None => Err(format!("{}.{} has no index", self.at, path.join("."))),
        }
    }
}

fn map_one(index: usize, json: &Json, textures: usize) -> std::result::Result<MappedMaterial, String> {
    let r = Reader { at: format!("materials[{index}]"), json, textures };
    let ext = |name: &str| json.get("extensions").and_then(|e| e.get(name));
    let name = json.get("name").and_then(Json::as_str).map_or(format!("material {index}"), str::to_string);
    let mut m = MappedMaterial {
        index,
        name,
        material: "standard",
        params: Vec::new(),
        features: Vec::new(),
        textures: Vec::new(),
        warnings: Vec::new(),
    };
    core(&r, &mut m)?;
    if ext("KHR_materials_iridescence").is_some() {
        iridescence(&r, &mut m)?;
        for dropped in ["KHR_materials_sheen", "KHR_materials_anisotropy"].into_iter().filter(|e| ext(e).is_some()) {
            m.warnings.push(format!("{dropped} dropped: laser's thin film has no such lobe"));
        }
    } else if ext("KHR_materials_sheen").is_some() || ext("KHR_materials_anisotropy").is_some() {
        satin(&r, &mut m, ext("KHR_materials_sheen").is_some(), ext("KHR_materials_anisotropy").is_some())?;
    }
    if let Some(all) = json.get("extensions").and_then(Json::as_object) {
        for e in all.keys().filter(|e| !MAPPED_EXTENSIONS.contains(&e.as_str())) {
            m.warnings.push(format!("{e} dropped: weft does not map it"));
        }
    }
    Ok(m)
}

/// Core metallic-roughness, emission and alpha onto the Standard's parameters.
fn core(r: &Reader, m: &mut MappedMaterial) -> std::result::Result<(), String> {
    let pbr = "pbrMetallicRoughness";
    m.params.push(("color", Value::Vec4(r.numbers([pbr, "baseColorFactor"].as_slice(), [1.0; 4])?)));
    let metallic = r.number(&[pbr, "metallicFactor"], 1.0, 0.0, 1.0)?;
    let roughness = r.number(&[pbr, "roughnessFactor"], 1.0, 0.0, 1.0)?;
    m.params.push(("metallic", Value::F32(metallic)));
    m.params.push(("smoothness", Value::F32(1.0 - roughness)));
    if let Some(t) = r.texture(&[pbr, "baseColorTexture"])? {
        m.textures.push(TextureUse { slot: "albedo_map", texture: t, srgb: true, bake: Bake::None });
        transform(r, &[pbr, "baseColorTexture"], m)?;
    }
    if let Some(t) = r.texture(&[pbr, "metallicRoughnessTexture"])? {
        m.textures.push(TextureUse {
            slot: "metallic_gloss_map",
            texture: t,
            srgb: false,
            bake: Bake::MetallicRoughness { metallic, roughness },
        });
        m.features.push(("metallic_map", "on"));
        m.params.push(("gloss_map_scale", Value::F32(1.0)));
    }
    if let Some(t) = r.texture(&["normalTexture"])? {
        m.textures.push(TextureUse { slot: "normal_map", texture: t, srgb: false, bake: Bake::None });
        m.features.push(("normal_map", "on"));
        m.params.push(("normal_scale", Value::F32(r.number(&["normalTexture", "scale"], 1.0, -4.0, 4.0)?)));
    }
    if let Some(t) = r.texture(&["occlusionTexture"])? {
        m.textures.push(TextureUse { slot: "occlusion_map", texture: t, srgb: false, bake: Bake::Occlusion });
        m.params.push(("occlusion_strength", Value::F32(r.number(&["occlusionTexture", "strength"], 1.0, 0.0, 1.0)?)));
    }
    let emissive = r.numbers(&["emissiveFactor"], [0.0; 3])?;
    let strength =
        r.number(&["extensions", "KHR_materials_emissive_strength", "emissiveStrength"], 1.0, 0.0, f32::MAX)?;
    let emission_map = r.texture(&["emissiveTexture"])?;
    if emissive.iter().any(|c| *c > 0.0) || emission_map.is_some() {
        m.features.push(("emission", "on"));
        let [e0, e1, e2] = emissive.map(|c| c * strength);
        m.params.push(("emission_color", Value::Vec4([e0, e1, e2, 1.0])));
        if let Some(t) = emission_map {
            m.textures.push(TextureUse { slot: "emission_map", texture: t, srgb: true, bake: Bake::None });
        }
    }
    match r.json.get("alphaMode").and_then(Json::as_str).unwrap_or("OPAQUE") {
        "OPAQUE" => {}
        "MASK" => {
            m.features.push(("alpha_mode", "cutout"));
            m.params.push(("cutoff", Value::F32(r.number(&["alphaCutoff"], 0.5, 0.0, 1.0)?)));
        }
        "BLEND" => m.features.push(("alpha_mode", "fade")),
        other => return Err(format!("{}.alphaMode = `{other}`; expected OPAQUE, MASK or BLEND", r.at)),
    }
    if r.json.get("doubleSided").and_then(Json::as_bool) == Some(true) {
        m.warnings.push("doubleSided dropped: weft's materials cull back faces".into());
    }
    Ok(())
}

/// `KHR_texture_transform` of the base colour texture onto `main_tiling` (Unity's
/// `_MainTex_ST`: xy scale, zw offset).
fn transform(r: &Reader, texture: &[&str], m: &mut MappedMaterial) -> std::result::Result<(), String> {
    let ext = |k: &'static str| [texture, &["extensions", "KHR_texture_transform", k]].concat();
    if r.get(&ext("offset")).is_none() && r.get(&ext("scale")).is_none() && r.get(&ext("rotation")).is_none() {
        return Ok(());
    }
    let pair = |k: &'static str, default: [f32; 2]| -> std::result::Result<[f32; 2], String> {
        let Some(v) = r.get(&ext(k)) else { return Ok(default) };
        let a =
            v.as_array().filter(|a| a.len() == 2).and_then(|a| Some([a[0].as_f64()? as f32, a[1].as_f64()? as f32]));
        a.ok_or_else(|| format!("{}.{} must be two numbers", r.at, ext(k).join(".")))
    };
    let (scale, offset) = (pair("scale", [1.0, 1.0])?, pair("offset", [0.0, 0.0])?);
    m.params.push(("main_tiling", Value::Vec4([scale[0], scale[1], offset[0], offset[1]])));
    if r.get(&ext("rotation")).and_then(Json::as_f64).is_some_and(|a| a != 0.0) {
        m.warnings.push("KHR_texture_transform.rotation dropped: weft's main maps tile and offset only".into());
    }
    Ok(())
}

/// `KHR_materials_sheen` and `KHR_materials_anisotropy` onto satin.
fn satin(r: &Reader, m: &mut MappedMaterial, sheen: bool, anisotropy: bool) -> std::result::Result<(), String> {
    m.material = "satin";
    m.features.push(("sheen", if sheen { "on" } else { "off" }));
    if sheen {
        let s = ["extensions", "KHR_materials_sheen"];
        let color = r.numbers(&[&s[..], &["sheenColorFactor"]].concat(), [0.0; 3])?;
        m.params.push(("sheen_color", Value::Vec4([color[0], color[1], color[2], 1.0])));
        let roughness = r.number(&[&s[..], &["sheenRoughnessFactor"]].concat(), 0.0, 0.0, 1.0)?;
        let kept = roughness.clamp(0.3, 0.7);
        if kept != roughness {
            m.warnings
                .push(format!("sheenRoughnessFactor {roughness} clamped to {kept}: satin's sheen spans [0.3, 0.7]"));
        }
        m.params.push(("sheen_roughness", Value::F32(kept)));
        if r.get(&[&s[..], &["sheenColorTexture"]].concat()).is_some() {
            m.warnings.push("sheenColorTexture dropped: satin's sheen colour is a value".into());
        }
    }
    if anisotropy {
        let a = ["extensions", "KHR_materials_anisotropy"];
        let strength = r.number(&[&a[..], &["anisotropyStrength"]].concat(), 0.0, 0.0, 1.0)?;
        let kept = strength.min(0.95);
        if kept != strength {
            m.warnings
                .push(format!("anisotropyStrength {strength} clamped to {kept}: satin's anisotropy spans [0, 0.95]"));
        }
        m.params.push(("anisotropy", Value::F32(kept)));
        let rotation = r.number(&[&a[..], &["anisotropyRotation"]].concat(), 0.0, -1.0e6, 1.0e6)?;
        m.params.push(("thread_angle", Value::F32(rotation.to_degrees().rem_euclid(180.0))));
    } else {
        m.params.push(("anisotropy", Value::F32(0.0)));
    }
    Ok(())
}

/// `KHR_materials_iridescence` onto laser's thin film (IOR, thickness range, strength).
fn iridescence(r: &Reader, m: &mut MappedMaterial) -> std::result::Result<(), String> {
    m.material = "laser";
    m.features.push(("control", "thin_film"));
    let i = ["extensions", "KHR_materials_iridescence"];
    let at = |k: &'static str| [&i[..], &[k]].concat();
    m.params.push(("iridescence", Value::F32(r.number(&at("iridescenceFactor"), 0.0, 0.0, 1.0)?)));
    m.params.push(("film_ior", Value::F32(r.number(&at("iridescenceIor"), 1.3, 1.0, 2.5)?)));
    let lo = r.number(&at("iridescenceThicknessMinimum"), 100.0, 0.0, 2000.0)?;
    let hi = r.number(&at("iridescenceThicknessMaximum"), 400.0, 0.0, 2000.0)?;
    m.params.push(("thickness_min", Value::F32(lo)));
    m.params.push(("thickness_max", Value::F32(hi)));
    for k in ["iridescenceTexture", "iridescenceThicknessTexture"] {
        if r.get(&at(k)).is_some() {
            m.warnings.push(format!("{k} dropped: laser's film is uniform"));
        }
    }
    Ok(())
}

/// A glTF file's triangles grouped by material, each drawn with its mapped weft material.
pub struct GltfScene {
    /// One mesh per glTF material the file's primitives use, with its instance.
    pub parts: Vec<(std::sync::Arc<crate::Mesh>, crate::MaterialInstance)>,
    /// The mapping of every material of the file.
    pub mapped: Vec<MappedMaterial>,
    /// What the mapping dropped, each prefixed with the glTF material's name.
    pub warnings: Vec<String>,
}

/// Loads a glTF file's meshes and draws each with its own material, mapped onto `lib`'s
/// `standard`, `satin` or `laser` (which must be built, with the variants the mapping picks).
/// Textures are decoded (PNG, JPEG) and baked as the mapping says.
pub fn load_gltf(gpu: &crate::Gpu, lib: &crate::Library, path: &std::path::Path) -> Result<GltfScene> {
    let file = crate::mesh::GltfFile::read(path)?;
    let json = gltf_json(&file.bytes).map_err(|m| file.error(m))?;
    let mapped = map_materials(&json).map_err(|m| file.error(m))?;
    let default = map_one(usize::MAX, &Json::Object(Default::default()), 0).map_err(|m| file.error(m))?;
    let mut parts = Vec::new();
    for (index, mesh) in crate::Mesh::gltf_parts(&file)? {
        let m = match index {
            Some(i) => mapped
                .get(i)
                .ok_or_else(|| file.error(format!("a primitive names material {i}, which the file lacks")))?,
            None => &default,
        };
        let instance = instance(gpu, lib, &file, m)?;
        parts.push((std::sync::Arc::new(mesh), instance));
    }
    let warnings = mapped.iter().flat_map(|m| m.warnings.iter().map(move |w| format!("`{}`: {w}", m.name))).collect();
    Ok(GltfScene { parts, mapped, warnings })
}

/// The instance of `lib` that `m` describes, its textures uploaded.
fn instance(
    gpu: &crate::Gpu,
    lib: &crate::Library,
    file: &crate::mesh::GltfFile,
    m: &MappedMaterial,
) -> Result<crate::MaterialInstance> {
    let mut inst = lib.instance(m.material)?;
    inst.set_features(&m.features)?;
    for (name, value) in &m.params {
        inst.set(name, *value)?;
    }
    for t in &m.textures {
        let pixels = texture_pixels(file, t).map_err(|e| file.error(format!("`{}`: {e}", m.name)))?;
        let space = if t.srgb { crate::ColorSpace::Srgb } else { crate::ColorSpace::Linear };
        let texture = crate::Texture::from_pixels(gpu, &pixels, space, t.slot)?;
        inst.set_texture(t.slot, texture)?;
    }
    Ok(inst)
}

/// The texels of glTF texture `t.texture`, decoded and baked.
fn texture_pixels(file: &crate::mesh::GltfFile, t: &TextureUse) -> std::result::Result<crate::Pixels, String> {
    let texture = file.gltf.document.textures().nth(t.texture).ok_or(format!("no texture {}", t.texture))?;
    let bytes = file.image_bytes(texture.source().index())?;
    let decoded = image::ImageReader::new(std::io::Cursor::new(&bytes))
        .with_guessed_format()
        .map_err(|e| format!("texture {}: {e}", t.texture))?
        .decode()
        .map_err(|e| format!("texture {}: {e} (glTF images are PNG or JPEG)", t.texture))?;
    let side = crate::texture::MAX_TEXTURE_SIDE;
    if decoded.width() > side || decoded.height() > side {
        return Err(format!(
            "texture {}: {}x{} is larger than {side} on a side",
            t.texture,
            decoded.width(),
            decoded.height()
        ));
    }
    let mut rgba = decoded.to_rgba8();
    let unit = |b: u8| b as f32 / 255.0;
    let byte = |x: f32| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
    for p in rgba.pixels_mut() {
        let [r, g, b, a] = p.0;
        p.0 = match t.bake {
            Bake::None => [r, g, b, a],
            Bake::MetallicRoughness { metallic, roughness } => {
                [byte(unit(b) * metallic), 0, 0, byte(1.0 - unit(g) * roughness)]
            }
            Bake::Occlusion => [r, r, r, 255],
        };
    }
    let (width, height) = rgba.dimensions();
    Ok(crate::Pixels { width, height, rgba: rgba.into_raw() })
}
