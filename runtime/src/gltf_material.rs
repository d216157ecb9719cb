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

/// The extension weft writes beside a material's closest glTF form: the weft material's
/// name, its static features and every parameter, so a weft reader gets it back exactly.
pub const WEFT_EXTENSION: &str = "WEFT_materials_weft";

/// Extensions the mapping reads.
pub const MAPPED_EXTENSIONS: &[&str] = &[
    WEFT_EXTENSION,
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
    /// The closest weft material: `standard`, `satin` or `laser`.
    pub material: String,
    /// Parameter values, in the order they are set.
    pub params: Vec<(&'static str, Value)>,
    /// Static feature values.
    pub features: Vec<(&'static str, &'static str)>,
    /// Textures to bind.
    pub textures: Vec<TextureUse>,
    /// What the mapping dropped, one sentence each.
    pub warnings: Vec<String>,
    /// The file's [`WEFT_EXTENSION`] entry, when it has one: drawn instead of the mapping
    /// where the library has the material it names.
    pub exact: Option<ExactMaterial>,
}

/// A [`WEFT_EXTENSION`] entry: a weft material exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactMaterial {
    /// The weft material's name.
    pub material: String,
    /// Every static feature's value.
    pub features: Vec<(String, String)>,
    /// Every parameter, as text (`Value::parse`'s form).
    pub values: Vec<(String, String)>,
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
        material: "standard".into(),
        params: Vec::new(),
        features: Vec::new(),
        textures: Vec::new(),
        warnings: Vec::new(),
        exact: None,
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
    if let Some(entry) = ext(WEFT_EXTENSION) {
        m.exact = Some(exact(&r, entry)?);
    }
    if let Some(all) = json.get("extensions").and_then(Json::as_object) {
        for e in all.keys().filter(|e| !MAPPED_EXTENSIONS.contains(&e.as_str())) {
            m.warnings.push(format!("{e} dropped: weft does not map it"));
        }
    }
    Ok(m)
}

/// The [`WEFT_EXTENSION`] entry: `{"material": NAME, "features": {F: V}, "values": {P: x or [x, ...]}}`.
fn exact(r: &Reader, entry: &Json) -> std::result::Result<ExactMaterial, String> {
    let at = format!("{}.extensions.{WEFT_EXTENSION}", r.at);
    let name = entry.get("material").and_then(Json::as_str).ok_or(format!("{at}.material is not a string"))?;
    let mut out = ExactMaterial { material: name.to_string(), features: Vec::new(), values: Vec::new() };
    for (key, field) in [("features", true), ("values", false)] {
        let Some(map) = entry.get(key) else { continue };
        let map = map.as_object().ok_or(format!("{at}.{key} is not an object"))?;
        for (k, v) in map {
            let text = match v {
                Json::String(s) if field => s.clone(),
                Json::Bool(b) if !field => b.to_string(),
                Json::Number(n) if !field => n.to_string(),
                Json::Array(a) if !field && a.iter().all(Json::is_number) => {
                    a.iter().map(Json::to_string).collect::<Vec<_>>().join(",")
                }
                _ => {
                    return Err(format!(
                        "{at}.{key}.{k} is not a {}",
                        if field { "string" } else { "number or numbers" }
                    ))
                }
            };
            if field { &mut out.features } else { &mut out.values }.push((k.clone(), text));
        }
    }
    Ok(out)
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
    m.material = "satin".into();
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
    m.material = "laser".into();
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
    let mut default = map_one(0, &Json::Object(Default::default()), 0).map_err(|m| file.error(m))?;
    default.name = "the glTF default material".into();
    let mut warnings: Vec<String> =
        mapped.iter().flat_map(|m| m.warnings.iter().map(move |w| format!("`{}`: {w}", m.name))).collect();
    let mut parts = Vec::new();
    for (index, mesh) in crate::Mesh::gltf_parts(&file)? {
        let m = match index {
            Some(i) => mapped
                .get(i)
                .ok_or_else(|| file.error(format!("a primitive names material {i}, which the file lacks")))?,
            None => &default,
        };
        let mut inst = match m.exact.as_ref().map(|e| (e, lib.instance(&e.material))) {
            Some((e, Ok(inst))) => exact_instance(inst, e)?,
            Some((e, Err(_))) => {
                warnings.push(format!(
                    "`{}`: its {WEFT_EXTENSION} entry names `{}`, which the library lacks: drawn as its glTF form",
                    m.name, e.material
                ));
                mapped_instance(lib, m)?
            }
            None => mapped_instance(lib, m)?,
        };
        bind_textures(gpu, &file, m, &mut inst)?;
        parts.push((std::sync::Arc::new(mesh), inst));
    }
    Ok(GltfScene { parts, mapped, warnings })
}

/// The instance of `lib` that the mapping `m` describes.
fn mapped_instance(lib: &crate::Library, m: &MappedMaterial) -> Result<crate::MaterialInstance> {
    let mut inst = lib.instance(&m.material)?;
    inst.set_features(&m.features)?;
    for (name, value) in &m.params {
        inst.set(name, *value)?;
    }
    Ok(inst)
}

/// `inst` with the entry's features and values.
fn exact_instance(mut inst: crate::MaterialInstance, e: &ExactMaterial) -> Result<crate::MaterialInstance> {
    let pairs: Vec<(&str, &str)> = e.features.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    inst.set_features(&pairs)?;
    for (name, text) in &e.values {
        inst.set_text(name, text)?;
    }
    Ok(inst)
}

/// Binds the textures `m` maps, decoded and baked, to `inst`.
fn bind_textures(
    gpu: &crate::Gpu,
    file: &crate::mesh::GltfFile,
    m: &MappedMaterial,
    inst: &mut crate::MaterialInstance,
) -> Result<()> {
    // A material named by the exact entry may lack a slot the glTF fills: it is not bound.
    let info = inst.info.clone();
    for t in m.textures.iter().filter(|t| info.textures.iter().any(|x| x.name == t.slot)) {
        let pixels = texture_pixels(file, t).map_err(|e| file.error(format!("`{}`: {e}", m.name)))?;
        let space = if t.srgb { crate::ColorSpace::Srgb } else { crate::ColorSpace::Linear };
        let texture = crate::Texture::from_pixels(gpu, &pixels, space, t.slot)?;
        inst.set_texture(t.slot, texture)?;
    }
    Ok(())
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

/// A weft material's closest glTF form (core + KHR extensions), with the exact
/// [`WEFT_EXTENSION`] entry beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct ExportedMaterial {
    /// The glTF `materials` entry.
    pub json: Json,
    /// The extensions it uses, for the root's `extensionsUsed`.
    pub extensions: Vec<&'static str>,
    /// What a glTF reader without weft will not see, one sentence each.
    pub warnings: Vec<String>,
}

/// The glTF form of instance `m`: the inverse of [`map_materials`] for what it maps (the
/// Standard's factors, alpha mode and emission; satin's sheen and anisotropy; laser's thin
/// film), everything in the [`WEFT_EXTENSION`] entry, and a warning for each part of the
/// look that only the entry carries. Textures are not written.
pub fn export_material(m: &crate::MaterialInstance) -> Result<ExportedMaterial> {
    let v = InstanceValues(m);
    let mut out = ExportedMaterial { json: Json::Null, extensions: vec![WEFT_EXTENSION], warnings: Vec::new() };
    let mut ext = serde_json::Map::new();
    out.json = core_form(&v, &mut ext, &mut out);
    family_form(&v, &mut ext, &mut out);
    ext.insert(WEFT_EXTENSION.into(), weft_entry(m));
    out.json["extensions"] = Json::Object(ext);
    Ok(out)
}

/// The values of an instance as the export mappings read them (glTF here, OpenPBR in
/// [`crate::openpbr`]).
pub(crate) struct InstanceValues<'a>(pub(crate) &'a crate::MaterialInstance);

impl InstanceValues<'_> {
    /// An `f32` parameter.
    pub(crate) fn f(&self, name: &str) -> Option<f32> {
        match self.0.get(name) {
            Ok(Value::F32(x)) => Some(x),
            _ => None,
        }
    }

    /// A colour or vector parameter as RGBA (a `vec3` with alpha 1).
    pub(crate) fn rgba(&self, name: &str) -> Option<[f32; 4]> {
        match self.0.get(name) {
            Ok(Value::Vec4(x)) => Some(x),
            Ok(Value::Vec3([a, b, c])) => Some([a, b, c, 1.0]),
            _ => None,
        }
    }

    /// Whether static feature `name` has `value`.
    pub(crate) fn is(&self, name: &str, value: &str) -> bool {
        self.0.feature(name).ok() == Some(value)
    }

    /// Whether the material is `name` or extends it.
    pub(crate) fn family(&self, name: &str) -> bool {
        self.0.name() == name || self.0.info.extends.iter().any(|e| e == name)
    }
}

/// The core glTF material: base colour, metallic, roughness, emission and alpha mode.
fn core_form(v: &InstanceValues, ext: &mut serde_json::Map<String, Json>, out: &mut ExportedMaterial) -> Json {
    let color = v.rgba("color").unwrap_or([1.0; 4]);
    if color.iter().any(|c| !(0.0..=1.0).contains(c)) {
        out.warnings.push("color clamped into glTF's [0, 1]".to_string());
    }
    let mut json = serde_json::json!({
        "name": v.0.name(),
        "pbrMetallicRoughness": {
            "baseColorFactor": color.map(|c| c.clamp(0.0, 1.0)),
            "metallicFactor": v.f("metallic").unwrap_or(0.0),
            "roughnessFactor": 1.0 - v.f("smoothness").unwrap_or(0.5),
        },
    });
    if v.is("emission", "on") {
        let e = v.rgba("emission_color").unwrap_or([0.0; 4]);
        let peak = e[..3].iter().copied().fold(0.0f32, f32::max);
        let scale = if peak > 1.0 { peak } else { 1.0 };
        json["emissiveFactor"] = serde_json::json!([e[0] / scale, e[1] / scale, e[2] / scale]);
        if scale > 1.0 {
            ext.insert("KHR_materials_emissive_strength".into(), serde_json::json!({"emissiveStrength": scale}));
            out.extensions.push("KHR_materials_emissive_strength");
        }
    }
    if v.is("alpha_mode", "cutout") {
        json["alphaMode"] = "MASK".into();
        json["alphaCutoff"] = v.f("cutoff").unwrap_or(0.5).into();
    } else if v.is("alpha_mode", "fade") {
        json["alphaMode"] = "BLEND".into();
    } else if v.is("alpha_mode", "transparent") {
        json["alphaMode"] = "BLEND".into();
        out.warnings.push("transparent is BLEND in glTF: the reflections it keeps at alpha 0 are lost".into());
    }
    json
}

/// What the material's family adds to the core form: satin's sheen and anisotropy, laser's
/// thin film, gauze's mean opacity; or the note that its look has no glTF form.
fn family_form(v: &InstanceValues, ext: &mut serde_json::Map<String, Json>, out: &mut ExportedMaterial) {
    if v.family("satin") {
        if v.is("sheen", "on") {
            let c = v.rgba("sheen_color").unwrap_or([0.0; 4]);
            let rgb = [c[0], c[1], c[2]].map(|x| x.clamp(0.0, 1.0));
            let roughness = v.f("sheen_roughness").unwrap_or(0.5);
            let sheen = serde_json::json!({"sheenColorFactor": rgb, "sheenRoughnessFactor": roughness});
            ext.insert("KHR_materials_sheen".into(), sheen);
            out.extensions.push("KHR_materials_sheen");
        }
        if let Some(a) = v.f("anisotropy").filter(|a| *a > 0.0) {
            let rotation = v.f("thread_angle").unwrap_or(0.0).to_radians();
            let anisotropy = serde_json::json!({"anisotropyStrength": a, "anisotropyRotation": rotation});
            ext.insert("KHR_materials_anisotropy".into(), anisotropy);
            out.extensions.push("KHR_materials_anisotropy");
        }
        out.warnings.push("satin's warp and weft lobes are one anisotropic GGX lobe in glTF".into());
    } else if v.family("laser") {
        let film = serde_json::json!({
            "iridescenceFactor": v.f("iridescence").unwrap_or(1.0),
            "iridescenceIor": v.f("film_ior").unwrap_or(1.3),
            "iridescenceThicknessMinimum": v.f("thickness_min").unwrap_or(100.0),
            "iridescenceThicknessMaximum": v.f("thickness_max").unwrap_or(400.0),
        });
        ext.insert("KHR_materials_iridescence".into(), film);
        out.extensions.push("KHR_materials_iridescence");
        if !v.is("control", "thin_film") {
            out.warnings
                .push("laser's hue ring is written as glTF's thin film at laser's film values, not as the ring".into());
        }
    } else if v.family("glitter") {
        out.warnings.push("glitter's flakes have no glTF form: a glTF reader shows the base".into());
    } else if v.family("fur") {
        out.warnings.push("fur's shells have no glTF form: a glTF reader shows the base surface".into());
    } else if v.family("gauze") {
        // Its opacity sin(theta)^denier grows toward grazing angles: glTF's is a constant,
        // its mean over the hemisphere (the cosine-weighted mean is 2 / (denier + 2)).
        let opacity = 2.0 / (v.f("denier").unwrap_or(1.5) + 2.0);
        let alpha = v.rgba("color").map_or(1.0, |c| c[3].clamp(0.0, 1.0));
        out.json["pbrMetallicRoughness"]["baseColorFactor"][3] = (alpha * opacity).into();
        out.json["alphaMode"] = "BLEND".into();
        out.warnings
            .push("gauze's weave and its view-dependent sheerness: glTF has its mean opacity, 2 / (denier + 2)".into());
    }
}

/// The [`WEFT_EXTENSION`] entry of `m`: its name, static features and every parameter.
fn weft_entry(m: &crate::MaterialInstance) -> Json {
    let mut features = serde_json::Map::new();
    for f in &m.info.features {
        if let Ok(v) = m.feature(&f.name) {
            features.insert(f.name.clone(), v.into());
        }
    }
    let mut values = serde_json::Map::new();
    for p in &m.info.params {
        let v = match m.get(&p.name) {
            Ok(Value::F32(x)) => serde_json::json!(x),
            Ok(Value::Vec2(x)) => serde_json::json!(x),
            Ok(Value::Vec3(x)) => serde_json::json!(x),
            Ok(Value::Vec4(x)) => serde_json::json!(x),
            Ok(Value::I32(x)) => serde_json::json!(x),
            Ok(Value::U32(x)) => serde_json::json!(x),
            Ok(Value::Bool(x)) => serde_json::json!(x),
            Err(_) => continue,
        };
        values.insert(p.name.clone(), v);
    }
    serde_json::json!({"material": m.name(), "features": features, "values": values})
}

/// A binary glTF (`.glb`) of `mesh` drawn with `material`: positions, normals, tangents,
/// uv0 and 32-bit indices in one buffer, one node, one scene.
pub fn glb(mesh: &crate::Mesh, material: &ExportedMaterial) -> Vec<u8> {
    let n = mesh.vertices.len();
    let mut bin: Vec<u8> = Vec::new();
    let mut views = Vec::new();
    let mut section = |bin: &mut Vec<u8>, bytes: Vec<u8>, target: u32| {
        let offset = bin.len();
        bin.extend(&bytes);
        views.push(serde_json::json!({"buffer": 0, "byteOffset": offset, "byteLength": bytes.len(), "target": target}));
    };
    let floats = |f: &dyn Fn(&crate::mesh::Vertex) -> Vec<f32>| -> Vec<u8> {
        mesh.vertices.iter().flat_map(f).flat_map(f32::to_le_bytes).collect()
    };
    section(&mut bin, floats(&|v| v.position.to_vec()), 34962);
    section(&mut bin, floats(&|v| v.normal.to_vec()), 34962);
    section(&mut bin, floats(&|v| v.tangent.to_vec()), 34962);
    section(&mut bin, floats(&|v| v.uv0.to_vec()), 34962);
    section(&mut bin, mesh.indices.iter().flat_map(|i| i.to_le_bytes()).collect(), 34963);
    let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
    for v in &mesh.vertices {
        for k in 0..3 {
            lo[k] = lo[k].min(v.position[k]);
            hi[k] = hi[k].max(v.position[k]);
        }
    }
    let accessor = |view: usize, ty: &str, count: usize, ct: u32| serde_json::json!({"bufferView": view, "componentType": ct, "count": count, "type": ty});
    let mut position = accessor(0, "VEC3", n, 5126);
    position["min"] = serde_json::json!(lo);
    position["max"] = serde_json::json!(hi);
    let root = serde_json::json!({
        "asset": {"version": "2.0", "generator": concat!("weft ", env!("CARGO_PKG_VERSION"))},
        "extensionsUsed": material.extensions,
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TANGENT": 2, "TEXCOORD_0": 3},
            "indices": 4, "material": 0
        }]}],
        "materials": [material.json],
        "accessors": [
            position,
            accessor(1, "VEC3", n, 5126),
            accessor(2, "VEC4", n, 5126),
            accessor(3, "VEC2", n, 5126),
            accessor(4, "SCALAR", mesh.indices.len(), 5125)
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": bin.len()}]
    });
    let mut json = root.to_string().into_bytes();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    for word in [0x4654_6C67u32, 2, total as u32, json.len() as u32, 0x4E4F_534A] {
        out.extend(word.to_le_bytes());
    }
    out.extend(&json);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(0x004E_4942u32.to_le_bytes());
    out.extend(&bin);
    out
}
