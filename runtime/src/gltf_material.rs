//! glTF 2.0 materials as weft material instances and back, by the rows each material's
//! file declares (`[[gltf]]`, carried by the manifest: `weft_interface::interchange`).
//! [`map_materials`] reads a file's JSON and says, per glTF material, which of the
//! library's materials stands for it, with which values, features and textures, and what
//! was dropped; it neither touches a GPU nor reads a texture. [`load_gltf`] then builds the
//! drawable parts; [`export_material`] is the way back. No material is known here by name.
//!
//! - The material: the one whose rows read the most of what the glTF material says (its
//!   fields, extension and texture-info objects), then the one that reads the fewest
//!   extensions it lacks, then the shorter `extends` chain (so a core-only material is the
//!   Standard), then the one with fewer rows.
//! - Its rows, in order: feature rows (a glTF string, or a field's presence), texture rows
//!   (a texture-info object onto a slot, baked, selecting the slot's feature; its
//!   `KHR_texture_transform` onto the transform param), then param rows whose conditions
//!   hold, reading glTF's default where the field is absent. A value outside the param's
//!   range is clamped into it (an angle wraps), with a warning naming the value and limit.
//! - Anything the material does not read is a warning that names it. A value outside the
//!   range glTF allows, a texture index the file lacks or an extension the file requires
//!   and no row reads is an error.

use crate::interchange::{holds, numbers_of, set_path, value_like};
use crate::manifest::MaterialInfo;
use crate::{Result, Value};
use serde_json::Value as Json;
use weft_interface::interchange::{self as ic, FieldType, Mapping};

/// The extension weft writes beside a material's closest glTF form: the weft material's
/// name, its static features and every parameter, so a weft reader gets it back exactly.
pub const WEFT_EXTENSION: &str = "WEFT_materials_weft";

/// The extensions the mapping reads: weft's own, `KHR_texture_transform` and every
/// extension of `weft_interface::interchange::GLTF_FIELDS`.
pub fn mapped_extensions() -> Vec<&'static str> {
    let mut out = vec![WEFT_EXTENSION, "KHR_texture_transform"];
    out.extend(ic::gltf_extensions());
    out
}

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
    pub slot: String,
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
    /// The library's material that stands for it.
    pub material: String,
    /// Parameter values, in the order they are set.
    pub params: Vec<(String, Value)>,
    /// Static feature values.
    pub features: Vec<(String, String)>,
    /// Textures to bind.
    pub textures: Vec<TextureUse>,
    /// What the mapping dropped or changed, one sentence each.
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

/// The mapping of every material of the glTF JSON `root` onto `materials` (a library's,
/// [`crate::Library::materials`]): each picks among those with `[[gltf]]` rows.
pub fn map_materials(root: &Json, materials: &[&MaterialInfo]) -> std::result::Result<Vec<MappedMaterial>, String> {
    let known = mapped_extensions();
    for e in strings(root.get("extensionsRequired")) {
        if !known.contains(&e) {
            return Err(format!("the file requires `{e}`, which weft does not map (it maps {})", known.join(", ")));
        }
    }
    let candidates: Vec<&MaterialInfo> = materials.iter().copied().filter(|m| !m.interchange.gltf.is_empty()).collect();
    if candidates.is_empty() {
        return Err(
            "the library has no material with [[gltf]] rows to stand for a glTF material (the Standard has them)"
                .into(),
        );
    }
    let textures = root.get("textures").and_then(Json::as_array).map_or(0, Vec::len);
    let list = root.get("materials").and_then(Json::as_array).cloned().unwrap_or_default();
    list.iter().enumerate().map(|(i, m)| map_one(i, m, textures, &candidates)).collect()
}

fn strings(v: Option<&Json>) -> impl Iterator<Item = &str> {
    v.and_then(Json::as_array).into_iter().flatten().filter_map(Json::as_str)
}

/// Reads values at JSON paths of one material, checking them against the catalogue.
struct Reader<'a> {
    at: String,
    json: &'a Json,
    textures: usize,
}

impl Reader<'_> {
    fn get(&self, path: &str) -> Option<&Json> {
        path.split('.').try_fold(self.json, |v, k| v.get(k))
    }

    /// The numbers of `field`, or glTF's default where it is absent; an error where they
    /// are not numbers or lie outside glTF's range.
    fn numbers(&self, field: &ic::Field) -> std::result::Result<Vec<f64>, String> {
        let Some(v) = self.get(field.path) else { return Ok(field.default.to_vec()) };
        let n = numbers_of(field);
        let [lo, hi] = field.range;
        let values: Option<Vec<f64>> = match v {
            Json::Array(a) if n > 1 && a.len() == n => a.iter().map(Json::as_f64).collect(),
            v if n == 1 => v.as_f64().map(|x| vec![x]),
            _ => None,
        };
        let range = if hi == f64::MAX { format!("[{lo}, ...)") } else { format!("[{lo}, {hi}]") };
        match values {
            Some(x) if n == 1 && !(lo..=hi).contains(&x[0]) => {
                Err(format!("{}.{} = {} is outside {range}", self.at, field.path, x[0]))
            }
            Some(x) if x.iter().all(|c| (lo..=hi).contains(c)) => Ok(x),
            _ if n == 1 => Err(format!("{}.{} is not a number", self.at, field.path)),
            _ => Err(format!("{}.{} must be {n} numbers in {range}", self.at, field.path)),
        }
    }

    /// A texture reference's `textures` index, checked against the file.
    fn texture(&self, path: &str) -> std::result::Result<Option<usize>, String> {
        let Some(info) = self.get(path) else { return Ok(None) };
        let index = info.get("index").and_then(Json::as_u64).map(|i| i as usize);
        match index {
            Some(i) if i < self.textures => Ok(Some(i)),
            Some(i) => Err(format!("{}.{path}.index = {i}, but the file has {} textures", self.at, self.textures)),
            None => Err(format!("{}.{path} has no index", self.at)),
        }
    }

    /// Whether the glTF material says something at `field`: an object or string is there,
    /// or numbers differ from glTF's default.
    fn says(&self, field: &ic::Field) -> bool {
        match (self.get(field.path), field.ty) {
            (None, _) => false,
            (Some(v), FieldType::Numbers(_)) => {
                self.numbers(field).map_or(true, |x| x != field.default) && !v.is_null()
            }
            (Some(Json::Bool(b)), FieldType::Bool) => *b,
            (Some(_), _) => true,
        }
    }
}

/// The extensions `m`'s import rows read.
fn reads(m: &MaterialInfo) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for row in m.interchange.gltf.iter().filter(|r| r.imports()) {
        let fields = [row.field(), if let Mapping::Param { strength, .. } = row { strength.as_deref() } else { None }];
        for e in fields.into_iter().flatten().filter_map(|f| f.strip_prefix("extensions.")?.split('.').next()) {
            if !out.contains(&e) {
                out.push(e);
            }
        }
    }
    out
}

/// Whether `m`'s import rows read glTF field `path` (or a field inside it).
fn reads_field(m: &MaterialInfo, path: &str) -> bool {
    m.interchange.gltf.iter().filter(|r| r.imports()).any(|row| {
        let strength = if let Mapping::Param { strength, .. } = row { strength.as_deref() } else { None };
        [row.field(), strength].into_iter().flatten().any(|f| f == path || f.starts_with(&format!("{path}.")))
    })
}

/// The candidate that stands for the glTF material `r` reads, with extensions `present`:
/// the one that reads the most of what the material says (its fields, extension objects
/// and texture-info objects), then the one that reads the fewest extensions it lacks, then
/// the shorter `extends` chain, then fewer import rows.
fn pick<'a>(candidates: &[&'a MaterialInfo], r: &Reader, present: &[&str]) -> &'a MaterialInfo {
    let said: Vec<&str> = ic::GLTF_FIELDS.iter().filter(|f| r.says(f)).map(|f| f.path).collect();
    let rank = |m: &MaterialInfo| {
        let hit = said.iter().filter(|f| reads_field(m, f)).count();
        let missing = reads(m).iter().filter(|e| !present.contains(e)).count();
        let rows = m.interchange.gltf.iter().filter(|r| r.imports()).count();
        (std::cmp::Reverse(hit), missing, m.extends.len(), rows)
    };
    candidates.iter().copied().min_by_key(|m| rank(m)).unwrap_or(candidates[0])
}

fn map_one(
    index: usize,
    json: &Json,
    textures: usize,
    candidates: &[&MaterialInfo],
) -> std::result::Result<MappedMaterial, String> {
    let r = Reader { at: format!("materials[{index}]"), json, textures };
    let present: Vec<&str> = json
        .get("extensions")
        .and_then(Json::as_object)
        .map(|e| e.keys().map(String::as_str).collect())
        .unwrap_or_default();
    let target = pick(candidates, &r, &present);
    let name = json.get("name").and_then(Json::as_str).map_or(format!("material {index}"), str::to_string);
    let mut m = MappedMaterial {
        index,
        name,
        material: target.name.clone(),
        params: Vec::new(),
        features: Vec::new(),
        textures: Vec::new(),
        warnings: Vec::new(),
        exact: None,
    };
    import_rows(&r, target, &mut m)?;
    dropped(&r, target, &present, &mut m);
    if let Some(entry) = json.get("extensions").and_then(|e| e.get(WEFT_EXTENSION)) {
        m.exact = Some(exact(&r, entry)?);
    }
    Ok(m)
}

/// The catalogue entry of a row's glTF field (the compiler checked that it has one).
fn gltf_field(path: &str) -> std::result::Result<ic::Field, String> {
    ic::field(ic::GLTF_FIELDS, path)
        .ok_or_else(|| format!("`{path}` is not a glTF field this weft reads: rebuild the library"))
}

/// Applies `target`'s import rows: features, then textures, then params.
fn import_rows(r: &Reader, target: &MaterialInfo, m: &mut MappedMaterial) -> std::result::Result<(), String> {
    let rows: Vec<&Mapping> = target.interchange.gltf.iter().filter(|x| x.imports()).collect();
    for row in &rows {
        if let Mapping::Feature { feature, field, present, values } = row {
            let f = gltf_field(field)?;
            let toggle = target.features.iter().any(|x| &x.name == feature && x.toggle);
            let chosen = if values.is_empty() {
                match r.says(&f) {
                    true => present.clone(),
                    false => toggle.then(|| "off".to_string()),
                }
            } else {
                let FieldType::Choice(choices) = f.ty else { continue };
                let text = r.get(field).and_then(Json::as_str).unwrap_or(choices[0]);
                match values.iter().find(|[_, g]| g == text) {
                    Some([w, _]) => Some(w.clone()),
                    None if choices.contains(&text) => None,
                    None => {
                        let (last, rest) = choices.split_last().unwrap_or((&"", &[]));
                        return Err(format!("{}.{field} = `{text}`; expected {} or {last}", r.at, rest.join(", ")));
                    }
                }
            };
            if let Some(v) = chosen {
                m.features.push((feature.clone(), v));
            }
        }
    }
    for row in &rows {
        if let Mapping::Texture { bake, field, set, texture, transform } = row {
            let Some(t) = r.texture(field)? else { continue };
            let slot = target.textures.iter().find(|x| &x.name == texture);
            let bake = match bake {
                ic::Bake::None => Bake::None,
                ic::Bake::Occlusion => Bake::Occlusion,
                ic::Bake::MetallicRoughness => {
                    let factor = |p: &str| gltf_field(p).and_then(|f| r.numbers(&f)).map(|v| v[0] as f32);
                    Bake::MetallicRoughness {
                        metallic: factor("pbrMetallicRoughness.metallicFactor")?,
                        roughness: factor("pbrMetallicRoughness.roughnessFactor")?,
                    }
                }
            };
            let srgb = slot.is_some_and(|s| s.color == weft_interface::ColorSpace::Srgb);
            m.textures.push(TextureUse { slot: texture.clone(), texture: t, srgb, bake });
            if let Some(fv) = slot.and_then(|s| s.feature.as_ref()) {
                m.features.push((fv.name.clone(), fv.value.clone()));
            }
            for (p, x) in set {
                m.params.push((p.clone(), Value::F32(*x as f32)));
            }
            if let Some(param) = transform {
                texture_transform(r, field, param, m)?;
            }
        }
    }
    for row in &rows {
        if let Mapping::Param { field, offset, param, periodic, scale, strength, swizzle, when, .. } = row {
            let feature = |f: &str| {
                m.features
                    .iter()
                    .rev()
                    .find(|(n, _)| n == f)
                    .map(|(_, v)| v.as_str())
                    .or_else(|| target.features.iter().find(|x| x.name == f).map(|x| x.default.as_str()))
            };
            if !holds(when, feature) {
                continue;
            }
            let mut v = r.numbers(&gltf_field(field)?)?;
            if let Some(s) = strength {
                let k = r.numbers(&gltf_field(s)?)?[0];
                v.iter_mut().for_each(|x| *x *= k);
            }
            let v: Vec<f64> = v.iter().map(|x| (x - offset) / scale).collect();
            let value = imported(target, param, swizzle.as_deref(), v, *periodic, field, m)?;
            m.params.push((param.clone(), value));
        }
    }
    Ok(())
}

/// `v` (the field's numbers, converted) as a value of `param`: into the components a
/// swizzle names, wrapped (an angle) or clamped into the param's range with a warning.
fn imported(
    target: &MaterialInfo,
    param: &str,
    swizzle: Option<&str>,
    mut v: Vec<f64>,
    periodic: bool,
    field: &str,
    m: &mut MappedMaterial,
) -> std::result::Result<Value, String> {
    let p =
        target.params.iter().find(|p| p.name == param).ok_or(format!("`{}` has no param `{param}`", target.name))?;
    if let Some([lo, hi]) = p.range {
        for x in v.iter_mut() {
            let kept = if periodic && hi > lo { lo + (*x - lo).rem_euclid(hi - lo) } else { x.clamp(lo, hi) };
            if (kept - *x).abs() > 1e-9 && !periodic {
                m.warnings.push(format!(
                    "{field} {} clamped to {kept}: `{}`'s {param} spans [{lo}, {hi}]",
                    *x as f32, target.name
                ));
            }
            *x = kept;
        }
    }
    let current = m.params.iter().rev().find(|(n, _)| n == param).map(|(_, v)| *v);
    let like = match current {
        Some(v) => v,
        None => Value::default_of(p).map_err(|e| format!("{e:?}"))?,
    };
    let placed: Vec<f64> = match swizzle {
        None => v,
        Some(s) => {
            let mut all = like.components();
            for (c, x) in s.chars().zip(v) {
                if let Some(i) = ic::component_index(c) {
                    all[i] = x;
                }
            }
            all
        }
    };
    Ok(value_like(like, &placed))
}

/// The warnings for what the glTF material says and `target` does not read.
fn dropped(r: &Reader, target: &MaterialInfo, present: &[&str], m: &mut MappedMaterial) {
    let read = |path: &str| reads_field(target, path);
    let mut gone: Vec<&str> = Vec::new();
    for f in ic::GLTF_FIELDS.iter().filter(|f| r.says(f) && !read(f.path)) {
        if !gone.iter().any(|g| f.path.starts_with(&format!("{g}."))) {
            gone.push(f.path);
        }
    }
    for g in gone {
        let short = g.strip_prefix("extensions.").unwrap_or(g);
        m.warnings.push(format!("{short} dropped: `{}` does not map it", target.name));
    }
    let known = mapped_extensions();
    for e in present.iter().filter(|e| !known.contains(e)) {
        m.warnings.push(format!("{e} dropped: weft does not map it"));
    }
}

/// `KHR_texture_transform` of the texture-info at `texture` onto the vec4 `param` (Unity's
/// `_ST`: xy scale, zw offset); its rotation is dropped with a warning.
fn texture_transform(
    r: &Reader,
    texture: &str,
    param: &str,
    m: &mut MappedMaterial,
) -> std::result::Result<(), String> {
    let at = |k: &str| format!("{texture}.extensions.KHR_texture_transform.{k}");
    if r.get(&at("offset")).is_none() && r.get(&at("scale")).is_none() && r.get(&at("rotation")).is_none() {
        return Ok(());
    }
    let pair = |k: &str, default: [f32; 2]| -> std::result::Result<[f32; 2], String> {
        let Some(v) = r.get(&at(k)) else { return Ok(default) };
        let a =
            v.as_array().filter(|a| a.len() == 2).and_then(|a| Some([a[0].as_f64()? as f32, a[1].as_f64()? as f32]));
        a.ok_or_else(|| format!("{}.{} must be two numbers", r.at, at(k)))
    };
    let (scale, offset) = (pair("scale", [1.0, 1.0])?, pair("offset", [0.0, 0.0])?);
    m.params.push((param.to_string(), Value::Vec4([scale[0], scale[1], offset[0], offset[1]])));
    if r.get(&at("rotation")).and_then(Json::as_f64).is_some_and(|a| a != 0.0) {
        m.warnings.push(format!("KHR_texture_transform.rotation dropped: `{param}` tiles and offsets only"));
    }
    Ok(())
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

/// A glTF file's triangles grouped by material, each drawn with its mapped weft material.
pub struct GltfScene {
    /// One mesh per glTF material the file's primitives use, with its instance.
    pub parts: Vec<(std::sync::Arc<crate::Mesh>, crate::MaterialInstance)>,
    /// The mapping of every material of the file.
    pub mapped: Vec<MappedMaterial>,
    /// What the mapping dropped, each prefixed with the glTF material's name.
    pub warnings: Vec<String>,
}

/// Loads a glTF file's meshes and draws each with its own material, mapped onto one of
/// `lib`'s materials (which must be built, with the variants the mapping picks).
/// Textures are decoded (PNG, JPEG) and baked as the mapping says.
pub fn load_gltf(gpu: &crate::Gpu, lib: &crate::Library, path: &std::path::Path) -> Result<GltfScene> {
    let file = crate::mesh::GltfFile::read(path)?;
    let json = gltf_json(&file.bytes).map_err(|m| file.error(m))?;
    let infos: Vec<&MaterialInfo> = lib.materials().map(|m| &**m).collect();
    let mapped = map_materials(&json, &infos).map_err(|m| file.error(m))?;
    let mut default =
        map_materials(&serde_json::json!({"materials": [{}]}), &infos).map_err(|m| file.error(m))?.remove(0);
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
    let features: Vec<(&str, &str)> = m.features.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    inst.set_features(&features)?;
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
        let texture = crate::Texture::from_pixels(gpu, &pixels, space, &t.slot)?;
        inst.set_texture(&t.slot, texture)?;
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
    pub extensions: Vec<String>,
    /// What a glTF reader without weft will not see, one sentence each.
    pub warnings: Vec<String>,
}

/// The glTF form of instance `m`: its material's `[[gltf]]` rows applied (the inverse of
/// [`map_materials`] for what they map), everything in the [`WEFT_EXTENSION`] entry, and a
/// warning for each note that applies, each value clamped into glTF's range, and, where the
/// material's own file declares no rows, its own params and features (which only the entry
/// carries). Textures are not written.
pub fn export_material(m: &crate::MaterialInstance) -> Result<ExportedMaterial> {
    let (written, mut warnings) = crate::interchange::export(&m.info.interchange.gltf, m, ic::GLTF_FIELDS, "glTF");
    let mut json = serde_json::json!({"name": m.name()});
    for (field, value) in written {
        set_path(&mut json, &field, value);
    }
    set_path(&mut json, &format!("extensions.{WEFT_EXTENSION}"), weft_entry(m));
    if let Some(w) = crate::interchange::unmapped_warning(&m.info, "glTF") {
        warnings.push(w);
    }
    let extensions = json["extensions"].as_object().map(|e| e.keys().cloned().collect()).unwrap_or_default();
    Ok(ExportedMaterial { json, extensions, warnings })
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
