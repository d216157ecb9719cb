//! A compiled material library (a `shaders-out/` directory or embedded bytes) and material
//! instances: parameters packed by the manifest's offsets, features, textures.

use crate::error::{hint, Error, Result};
use crate::manifest::{
    FeatureInfo, FeatureMode, Manifest, MaterialInfo, ParamDefault, ParamInfo, ParamType, VariantInfo, FORMAT_VERSION,
};
use crate::texture::{ColorSpace, Texture};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Where shader files come from.
enum Source {
    Dir(PathBuf),
    /// path -> bytes, e.g. from `include_bytes!` in a build.rs-generated table.
    Embedded(HashMap<String, &'static [u8]>),
}

/// The materials of one manifest, and the GPU objects made from them (created lazily,
/// cached, never recompiled).
pub struct Library {
    pub manifest: Manifest,
    source: Source,
    materials: Vec<Arc<MaterialInfo>>,
    pub(crate) cache: Mutex<crate::render::PipelineCache>,
    /// Set by [`Library::from_sources`]: compiles a variant at first use.
    #[cfg(feature = "compile")]
    on_demand: Option<Arc<crate::on_demand::OnDemand>>,
}

pub(crate) fn parse_manifest(text: &str, path: &str) -> Result<Manifest> {
    use weft_interface::ReadError;
    weft_interface::read_manifest(text).map_err(|e| match e {
        ReadError::Version { found } => {
            Error::FormatVersion { path: path.to_string(), found, expected: FORMAT_VERSION }
        }
        other => Error::Manifest { path: path.to_string(), message: other.to_string() },
    })
}

impl Library {
    /// Opens `DIR/manifest.json` as written by `weft build`.
    pub fn open(dir: impl AsRef<Path>) -> Result<Library> {
        let dir = dir.as_ref();
        let path = dir.join("manifest.json");
        let bytes = crate::files::read_bounded(&path, crate::files::MAX_LIBRARY_FILE_BYTES)?;
        let text = String::from_utf8(bytes)
            .map_err(|_| Error::Manifest { path: path.display().to_string(), message: "not UTF-8 text".into() })?;
        let manifest = parse_manifest(&text, &path.display().to_string())?;
        Ok(Self::new(manifest, Source::Dir(dir.to_path_buf())))
    }

    /// A library embedded in the binary: the manifest text and every file it names.
    pub fn embedded(manifest: &str, files: &[(&str, &'static [u8])]) -> Result<Library> {
        let manifest = parse_manifest(manifest, "<embedded>")?;
        let files = files.iter().map(|(p, b)| (p.to_string(), *b)).collect();
        Ok(Self::new(manifest, Source::Embedded(files)))
    }

    fn new(manifest: Manifest, source: Source) -> Library {
        let materials = manifest.materials.iter().cloned().map(Arc::new).collect();
        Library {
            manifest,
            source,
            materials,
            cache: Mutex::new(Default::default()),
            #[cfg(feature = "compile")]
            on_demand: None,
        }
    }

    /// A library compiled from material files (feature `compile`): each material's default
    /// filter first; a variant an instance selects later is compiled then, instead of being
    /// [`Error::VariantNotBuilt`]. A compile error is [`Error::Compile`] with the diagnostics.
    #[cfg(feature = "compile")]
    pub fn from_sources(files: &[impl AsRef<Path>]) -> Result<Library> {
        let files: Vec<std::path::PathBuf> = files.iter().map(|f| f.as_ref().to_path_buf()).collect();
        let (on_demand, dir) = crate::on_demand::OnDemand::build(&files)?;
        let mut lib = Library::open(&dir)?;
        lib.on_demand = Some(Arc::new(on_demand));
        Ok(lib)
    }

    pub fn material_names(&self) -> Vec<&str> {
        self.materials.iter().map(|m| m.name.as_str()).collect()
    }

    pub fn material(&self, name: &str) -> Result<&Arc<MaterialInfo>> {
        self.materials.iter().find(|m| m.name == name).ok_or_else(|| Error::UnknownMaterial {
            name: name.to_string(),
            hint: hint(name, self.materials.iter().map(|m| m.name.as_str())),
            known: self.material_names().join(", "),
        })
    }

    /// A new instance of `name` with every parameter, feature and texture at its default.
    pub fn instance(&self, name: &str) -> Result<MaterialInstance> {
        #[allow(unused_mut)]
        let mut m = MaterialInstance::new(self.material(name)?.clone())?;
        #[cfg(feature = "compile")]
        {
            m.on_demand = self.on_demand.clone();
        }
        Ok(m)
    }

    /// The bytes of a file the manifest names. Only plain relative paths inside the
    /// library are read.
    pub fn read_file(&self, rel: &str) -> Result<Vec<u8>> {
        use std::path::Component;
        let rel_path = Path::new(rel);
        if rel.is_empty() || rel_path.components().any(|c| !matches!(c, Component::Normal(_))) {
            return Err(Error::Manifest {
                path: "manifest.json".into(),
                message: format!("file path `{rel}` is not a plain relative path inside the library"),
            });
        }
        match &self.source {
            Source::Dir(d) => {
                let p = d.join(rel);
                crate::files::read_bounded(&p, crate::files::MAX_LIBRARY_FILE_BYTES).map_err(|e| match e {
                    Error::Io { source, .. } => {
                        Error::MissingShader { path: p.display().to_string(), message: source.to_string() }
                    }
                    other => other,
                })
            }
            Source::Embedded(map) => map
                .get(rel)
                .map(|b| b.to_vec())
                .ok_or_else(|| Error::MissingShader { path: rel.to_string(), message: "not embedded".into() }),
        }
    }

    /// The bytes of file `index` of `material`'s file table, checked against the SHA-256
    /// its content-addressed name records: a damaged or replaced file is an
    /// [`Error::Damaged`] naming it. Returns the path with the bytes.
    pub fn read_material_file(&self, material: &MaterialInfo, index: u32) -> Result<(String, Vec<u8>)> {
        let rel = material.path(index).ok_or_else(|| Error::Manifest {
            path: "manifest.json".into(),
            message: format!("material `{}` has no file {index}", material.name),
        })?;
        let expected = weft_interface::file_hash(&rel).ok_or_else(|| Error::Manifest {
            path: "manifest.json".into(),
            message: format!("file `{rel}` is not named by its SHA-256"),
        })?;
        let bytes = self.read_file(&rel)?;
        let found = crate::files::sha256_hex(&bytes);
        if !found.starts_with(expected) {
            return Err(Error::Damaged { path: rel.clone(), expected: expected.to_string(), found });
        }
        Ok((rel, bytes))
    }

    /// What has been drawn from this library so far: each (material, variant) a pipeline was
    /// requested for, with the passes, sorted. `weft build --variants-from` builds exactly
    /// these (docs/usage.md).
    pub fn usage(&self) -> weft_interface::Usage {
        let used = self.cache.lock().map(|c| c.used.clone()).unwrap_or_default();
        let mut variants: Vec<weft_interface::UsedVariant> = Vec::new();
        for (material, key, pass) in used {
            let pass_name = self
                .materials
                .iter()
                .find(|m| m.name == material)
                .and_then(|m| m.variant(&key).and_then(|v| m.passes_of(v).get(pass)).map(|p| p.name.clone()))
                .unwrap_or_else(|| pass.to_string());
            match variants.last_mut() {
                Some(last) if last.material == material && last.key == key => last.passes.push(pass_name),
                _ => variants.push(weft_interface::UsedVariant { material, key, passes: vec![pass_name] }),
            }
        }
        weft_interface::Usage {
            format: weft_interface::USAGE_FORMAT.into(),
            version: weft_interface::USAGE_VERSION,
            variants,
        }
    }

    /// Writes [`Library::usage`] as JSON to `path` (atomically).
    pub fn write_usage(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let text = serde_json::to_string_pretty(&self.usage())
            .map_err(|e| Error::Write { path: path.to_path_buf(), message: e.to_string() })?;
        crate::files::write_atomic(path, (text + "\n").as_bytes())
    }

    /// How many render pipelines this library has created so far.
    pub fn pipelines_created(&self) -> usize {
        self.cache.lock().map(|c| c.created).unwrap_or(0)
    }
}

/// A typed parameter value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    F32(f32),
    Vec2([f32; 2]),
    Vec3([f32; 3]),
    Vec4([f32; 4]),
    I32(i32),
    U32(u32),
    Bool(bool),
}

impl Value {
    fn describe(&self) -> String {
        match self {
            Value::F32(v) => format!("f32 {v}"),
            Value::Vec2(v) => format!("vec2 {v:?}"),
            Value::Vec3(v) => format!("vec3 {v:?}"),
            Value::Vec4(v) => format!("vec4 {v:?}"),
            Value::I32(v) => format!("i32 {v}"),
            Value::U32(v) => format!("u32 {v}"),
            Value::Bool(v) => format!("bool {v}"),
        }
    }

    fn components(&self) -> Vec<f64> {
        match *self {
            Value::F32(v) => vec![v as f64],
            Value::Vec2(v) => v.iter().map(|x| *x as f64).collect(),
            Value::Vec3(v) => v.iter().map(|x| *x as f64).collect(),
            Value::Vec4(v) => v.iter().map(|x| *x as f64).collect(),
            Value::I32(v) => vec![v as f64],
            Value::U32(v) => vec![v as f64],
            Value::Bool(v) => vec![f64::from(u8::from(v))],
        }
    }

    /// Parses text the CLI gets (`2.0`, `0.5,0.5,1`, `true`) as a value of `ty`.
    pub fn parse(ty: ParamType, text: &str) -> std::result::Result<Value, String> {
        let nums = || -> std::result::Result<Vec<f32>, String> {
            text.split(',')
                .map(|s| s.trim().parse::<f32>().map_err(|_| format!("`{text}` is not a number list")))
                .collect()
        };
        let n = |k: usize| -> std::result::Result<Vec<f32>, String> {
            let v = nums()?;
            if v.len() == k {
                Ok(v)
            } else {
                Err(format!("expected {k} comma-separated numbers, got {}", v.len()))
            }
        };
        Ok(match ty {
            ParamType::F32 => Value::F32(n(1)?[0]),
            ParamType::Vec2 => {
                let v = n(2)?;
                Value::Vec2([v[0], v[1]])
            }
            ParamType::Vec3 => {
                let v = n(3)?;
                Value::Vec3([v[0], v[1], v[2]])
            }
            ParamType::Vec4 => {
                let v = n(4)?;
                Value::Vec4([v[0], v[1], v[2], v[3]])
            }
            ParamType::Color => {
                let v = nums()?;
                match v.len() {
                    3 => Value::Vec4([v[0], v[1], v[2], 1.0]),
                    4 => Value::Vec4([v[0], v[1], v[2], v[3]]),
                    k => return Err(format!("a colour is 3 or 4 numbers, got {k}")),
                }
            }
            ParamType::I32 => Value::I32(text.trim().parse().map_err(|_| format!("`{text}` is not an i32"))?),
            ParamType::U32 => Value::U32(text.trim().parse().map_err(|_| format!("`{text}` is not a u32"))?),
            ParamType::Bool => Value::Bool(match text.trim() {
                "true" | "on" | "1" => true,
                "false" | "off" | "0" => false,
                _ => return Err(format!("`{text}` is not a bool (true/false/on/off)")),
            }),
        })
    }
}

impl From<f32> for Value {
    fn from(v: f32) -> Self {
        Value::F32(v)
    }
}
impl From<[f32; 2]> for Value {
    fn from(v: [f32; 2]) -> Self {
        Value::Vec2(v)
    }
}
impl From<[f32; 3]> for Value {
    fn from(v: [f32; 3]) -> Self {
        Value::Vec3(v)
    }
}
impl From<[f32; 4]> for Value {
    fn from(v: [f32; 4]) -> Self {
        Value::Vec4(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::I32(v)
    }
}
impl From<u32> for Value {
    fn from(v: u32) -> Self {
        Value::U32(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Bool(v)
    }
}

/// One material's state: the uniform block bytes, the feature values, bound textures.
#[derive(Clone)]
pub struct MaterialInstance {
    pub info: Arc<MaterialInfo>,
    block: Vec<u8>,
    /// Value index per feature, in declaration order.
    features: Vec<usize>,
    textures: Vec<Option<Texture>>,
    #[cfg(feature = "compile")]
    on_demand: Option<Arc<crate::on_demand::OnDemand>>,
}

impl MaterialInstance {
    fn new(info: Arc<MaterialInfo>) -> Result<MaterialInstance> {
        let size = info.uniform_block.as_ref().map_or(0, |b| b.size as usize);
        let features =
            info.features.iter().map(|f| f.values.iter().position(|v| *v == f.default).unwrap_or(0)).collect();
        let mut m = MaterialInstance {
            textures: vec![None; info.textures.len()],
            info,
            block: vec![0; size],
            features,
            #[cfg(feature = "compile")]
            on_demand: None,
        };
        for p in m.info.params.clone() {
            let v = default_value(&p).map_err(Error::Invalid)?;
            m.write(&p, v)?;
        }
        for (i, f) in m.info.features.clone().iter().enumerate() {
            m.write_dynamic(f, m.features[i])?;
        }
        Ok(m)
    }

    pub fn name(&self) -> &str {
        &self.info.name
    }

    fn param(&self, name: &str) -> Result<&ParamInfo> {
        self.info.params.iter().find(|p| p.name == name).ok_or_else(|| Error::UnknownParam {
            material: self.info.name.clone(),
            name: name.to_string(),
            hint: hint(name, self.info.params.iter().map(|p| p.name.as_str())),
        })
    }

    /// Sets a parameter; `Err` on an unknown name, a wrong type or a value out of range.
    pub fn set(&mut self, name: &str, value: impl Into<Value>) -> Result<()> {
        let value = value.into();
        let p = self.param(name)?.clone();
        let value = coerce(&p, value)?;
        // NaN and infinities are refused for every type, with or without a range.
        if let Some(c) = value.components().into_iter().find(|c| !c.is_finite()) {
            return Err(Error::NotFinite { name: name.into(), value: c });
        }
        if let Some([lo, hi]) = p.range {
            for c in value.components() {
                if c < lo || c > hi {
                    return Err(Error::OutOfRange { name: name.into(), value: c, min: lo, max: hi });
                }
            }
        }
        self.write(&p, value)
    }

    /// Sets a parameter from text (`--set NAME=VALUE`).
    pub fn set_text(&mut self, name: &str, text: &str) -> Result<()> {
        let ty = self.param(name)?.ty;
        let v = Value::parse(ty, text).map_err(|m| Error::WrongType {
            name: name.into(),
            expected: ty.to_string(),
            given: m,
        })?;
        self.set(name, v)
    }

    /// Reads a parameter back from the uniform block.
    pub fn get(&self, name: &str) -> Result<Value> {
        let p = self.param(name)?;
        let off = p.offset.ok_or_else(|| Error::Invalid(format!("parameter `{name}` has no offset")))? as usize;
        let f = |i: usize| f32::from_le_bytes(self.block[off + 4 * i..off + 4 * i + 4].try_into().unwrap_or([0; 4]));
        let u = u32::from_le_bytes(self.block[off..off + 4].try_into().unwrap_or([0; 4]));
        Ok(match p.ty {
            ParamType::F32 => Value::F32(f(0)),
            ParamType::Vec2 => Value::Vec2([f(0), f(1)]),
            ParamType::Vec3 => Value::Vec3([f(0), f(1), f(2)]),
            ParamType::Vec4 | ParamType::Color => Value::Vec4([f(0), f(1), f(2), f(3)]),
            ParamType::I32 => Value::I32(u as i32),
            ParamType::U32 => Value::U32(u),
            ParamType::Bool => Value::Bool(u != 0),
        })
    }

    fn write(&mut self, p: &ParamInfo, v: Value) -> Result<()> {
        let off = p.offset.ok_or_else(|| Error::Invalid(format!("parameter `{}` has no offset", p.name)))? as usize;
        let bytes: Vec<u8> = match v {
            Value::F32(x) => x.to_le_bytes().to_vec(),
            Value::Vec2(a) => bytemuck::cast_slice(&a).to_vec(),
            Value::Vec3(a) => bytemuck::cast_slice(&a).to_vec(),
            Value::Vec4(a) => bytemuck::cast_slice(&a).to_vec(),
            Value::I32(x) => x.to_le_bytes().to_vec(),
            Value::U32(x) => x.to_le_bytes().to_vec(),
            Value::Bool(b) => u32::from(b).to_le_bytes().to_vec(),
        };
        let end = off + bytes.len();
        if end > self.block.len() {
            return Err(Error::Invalid(format!("parameter `{}` lies outside the uniform block", p.name)));
        }
        self.block[off..end].copy_from_slice(&bytes);
        Ok(())
    }

    fn write_dynamic(&mut self, f: &FeatureInfo, value: usize) -> Result<()> {
        if let Some(off) = f.uniform_offset {
            let off = off as usize;
            if off + 4 > self.block.len() {
                return Err(Error::Invalid(format!("feature `{}` lies outside the uniform block", f.name)));
            }
            self.block[off..off + 4].copy_from_slice(&(value as u32).to_le_bytes());
        }
        Ok(())
    }

    /// Sets every parameter at once from a typed struct, e.g. the `Params` that
    /// `weft_compiler::Build` generates for this material (its layout is asserted against
    /// the manifest at compile time). Sizes must match and every value must be in range;
    /// on `Err` the instance is unchanged.
    pub fn set_params<T: bytemuck::Pod>(&mut self, params: &T) -> Result<()> {
        let bytes = bytemuck::bytes_of(params);
        if bytes.len() != self.block.len() {
            return Err(Error::Invalid(format!(
                "`{}` has a {}-byte uniform block, the struct given has {} bytes",
                self.info.name,
                self.block.len(),
                bytes.len()
            )));
        }
        let old = std::mem::replace(&mut self.block, bytes.to_vec());
        for p in &self.info.params {
            let value = self.get(&p.name)?;
            if let Some(c) = value.components().into_iter().find(|c| !c.is_finite()) {
                self.block = old;
                return Err(Error::NotFinite { name: p.name.clone(), value: c });
            }
            let Some([lo, hi]) = p.range else { continue };
            if let Some(c) = value.components().into_iter().find(|c| *c < lo || *c > hi) {
                self.block = old;
                return Err(Error::OutOfRange { name: p.name.clone(), value: c, min: lo, max: hi });
            }
        }
        // Dynamic feature values come from the instance, not the struct.
        for (i, f) in self.info.features.clone().iter().enumerate() {
            self.write_dynamic(f, self.features[i])?;
        }
        Ok(())
    }

    /// The uniform block as the shader reads it.
    pub fn block_bytes(&self) -> &[u8] {
        &self.block
    }

    fn feature_index(&self, name: &str) -> Result<usize> {
        self.info.features.iter().position(|f| f.name == name).ok_or_else(|| Error::UnknownFeature {
            material: self.info.name.clone(),
            name: name.to_string(),
            hint: hint(name, self.info.features.iter().map(|f| f.name.as_str())),
        })
    }

    /// Selects a feature value (toggles also take on/off/true/false). A static feature picks
    /// the variant: `Err` if that variant was not built, and the instance stays as it was.
    pub fn set_feature(&mut self, name: &str, value: &str) -> Result<()> {
        let fi = self.feature_index(name)?;
        let f = self.info.features[fi].clone();
        let v = match (f.toggle, value) {
            (true, "true") => "on",
            (true, "false") => "off",
            _ => value,
        };
        let vi = f.values.iter().position(|x| x == v).ok_or_else(|| Error::UnknownFeatureValue {
            feature: name.into(),
            value: value.into(),
            values: f.values.join(", "),
        })?;
        let old = self.features[fi];
        self.features[fi] = vi;
        if f.mode == FeatureMode::Static {
            if let Err(e) = self.ensure_built() {
                self.features[fi] = old;
                return Err(e);
            }
        } else {
            self.write_dynamic(&f, vi)?;
        }
        Ok(())
    }

    /// Sets several features at once and checks the resulting variant once, so a change
    /// that passes through variants that were not built (e.g. normal_map and detail together)
    /// still works. On `Err` nothing changes.
    pub fn set_features(&mut self, values: &[(&str, &str)]) -> Result<()> {
        let saved = (self.features.clone(), self.block.clone());
        let info = self.info.clone();
        for (name, value) in values {
            let fi = self.feature_index(name)?;
            let f = &info.features[fi];
            let v = match (f.toggle, *value) {
                (true, "true") => "on",
                (true, "false") => "off",
                _ => value,
            };
            let vi = match f.values.iter().position(|x| x == v) {
                Some(vi) => vi,
                None => {
                    (self.features, self.block) = saved;
                    return Err(Error::UnknownFeatureValue {
                        feature: name.to_string(),
                        value: value.to_string(),
                        values: f.values.join(", "),
                    });
                }
            };
            self.features[fi] = vi;
            if f.mode != FeatureMode::Static {
                self.write_dynamic(f, vi)?;
            }
        }
        if let Err(e) = self.ensure_built() {
            (self.features, self.block) = saved;
            return Err(e);
        }
        Ok(())
    }

    pub fn feature(&self, name: &str) -> Result<&str> {
        let fi = self.feature_index(name)?;
        Ok(&self.info.features[fi].values[self.features[fi]])
    }

    /// The canonical key of the current static feature values.
    pub fn variant_key(&self) -> String {
        weft_interface::key::text(
            self.info
                .features
                .iter()
                .zip(&self.features)
                .filter(|(f, _)| f.mode == FeatureMode::Static)
                .map(|(f, v)| (f.name.as_str(), f.values[*v].as_str())),
        )
    }

    /// Checks that the current features select a built variant; a library opened with
    /// [`Library::from_sources`] compiles it now when it was not.
    fn ensure_built(&mut self) -> Result<()> {
        match self.variant() {
            #[cfg(feature = "compile")]
            Err(Error::VariantNotBuilt { .. }) if self.on_demand.is_some() => {
                let key = self.variant_key();
                if let Some(od) = self.on_demand.clone() {
                    self.info = Arc::new(od.compile(&self.info.name, &key)?);
                }
                self.variant().map(|_| ())
            }
            r => r.map(|_| ()),
        }
    }

    /// The built variant for the current features.
    pub fn variant(&self) -> Result<&VariantInfo> {
        let key = self.variant_key();
        self.info
            .variants
            .iter()
            .find(|v| v.key == key)
            .ok_or(Error::VariantNotBuilt { material: self.info.name.clone(), key })
    }

    /// Binds a texture. It must be in the colour space the slot declares. Binding a
    /// feature-linked texture switches that feature on.
    pub fn set_texture(&mut self, name: &str, texture: Texture) -> Result<()> {
        let ti = self.info.textures.iter().position(|t| t.name == name).ok_or_else(|| Error::UnknownTexture {
            material: self.info.name.clone(),
            name: name.to_string(),
            hint: hint(name, self.info.textures.iter().map(|t| t.name.as_str())),
        })?;
        let declared = self.info.textures[ti].color;
        if texture.space != declared {
            return Err(Error::Invalid(format!(
                "texture `{name}` is declared {}, but the texture given was uploaded as {:?}",
                self.info.textures[ti].color, texture.space
            )));
        }
        if let Some(fr) = self.info.textures[ti].feature.clone() {
            self.set_feature(&fr.name, &fr.value)?;
        }
        self.textures[ti] = Some(texture);
        Ok(())
    }

    /// The colour space a texture slot declares.
    pub fn texture_space(&self, name: &str) -> Result<ColorSpace> {
        self.info.textures.iter().find(|t| t.name == name).map(|t| t.color).ok_or_else(|| Error::UnknownTexture {
            material: self.info.name.clone(),
            name: name.into(),
            hint: String::new(),
        })
    }

    pub(crate) fn bound_texture(&self, i: usize) -> Option<&Texture> {
        self.textures.get(i).and_then(|t| t.as_ref())
    }
}

fn default_value(p: &ParamInfo) -> std::result::Result<Value, String> {
    let bad = || format!("default of `{}` does not fit its type {}", p.name, p.ty);
    let arr = |n: usize| -> std::result::Result<Vec<f32>, String> {
        match &p.default {
            ParamDefault::Vector(a) if a.len() == n => Ok(a.iter().map(|x| *x as f32).collect()),
            _ => Err(bad()),
        }
    };
    Ok(match (p.ty, &p.default) {
        (ParamType::F32, ParamDefault::Float(f)) => Value::F32(*f as f32),
        (ParamType::F32, ParamDefault::Int(i)) => Value::F32(*i as f32),
        (ParamType::Vec2, _) => {
            let v = arr(2)?;
            Value::Vec2([v[0], v[1]])
        }
        (ParamType::Vec3, _) => {
            let v = arr(3)?;
            Value::Vec3([v[0], v[1], v[2]])
        }
        (ParamType::Vec4 | ParamType::Color, _) => {
            let v = arr(4)?;
            Value::Vec4([v[0], v[1], v[2], v[3]])
        }
        (ParamType::I32, ParamDefault::Int(i)) => Value::I32(i32::try_from(*i).map_err(|_| bad())?),
        (ParamType::U32, ParamDefault::Int(i)) => Value::U32(u32::try_from(*i).map_err(|_| bad())?),
        (ParamType::Bool, ParamDefault::Bool(b)) => Value::Bool(*b),
        _ => return Err(bad()),
    })
}

/// Accepts the value if it has the parameter's type (a colour also takes RGB; integers
/// take any integer value that fits).
fn coerce(p: &ParamInfo, v: Value) -> Result<Value> {
    use ParamType as T;
    let wrong = || Error::WrongType { name: p.name.clone(), expected: p.ty.to_string(), given: v.describe() };
    Ok(match (p.ty, v) {
        (T::F32, Value::F32(_))
        | (T::Vec2, Value::Vec2(_))
        | (T::Vec3, Value::Vec3(_))
        | (T::Vec4 | T::Color, Value::Vec4(_)) => v,
        (T::Color, Value::Vec3(c)) => Value::Vec4([c[0], c[1], c[2], 1.0]),
        (T::I32, Value::I32(_)) | (T::U32, Value::U32(_)) | (T::Bool, Value::Bool(_)) => v,
        (T::U32, Value::I32(i)) if i >= 0 => Value::U32(i as u32),
        (T::I32, Value::U32(u)) if u <= i32::MAX as u32 => Value::I32(u as i32),
        _ => return Err(wrong()),
    })
}
