//! A compiled material library (a `shaders-out/` directory or embedded bytes) and material
//! instances: parameters packed by the manifest's offsets, features, textures.

use crate::error::{hint, Error, Result};
use crate::manifest::{parse_manifest, Manifest, MaterialInfo, ParamInfo, VariantInfo};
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
    pub(crate) cache: Mutex<crate::pipeline_cache::PipelineCache>,
    /// Set by [`Library::from_sources`]: compiles a variant at first use.
    #[cfg(feature = "compile")]
    on_demand: Option<Arc<crate::on_demand::OnDemand>>,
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

    /// Every material's manifest entry, in the manifest's order.
    pub fn materials(&self) -> impl Iterator<Item = &Arc<MaterialInfo>> {
        self.materials.iter()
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

    /// Of [`Library::pipelines_created`], those created while drawing because no
    /// [`crate::Renderer::prewarm`] had made them (each is a shader compile in a frame).
    pub fn pipelines_created_on_render_path(&self) -> usize {
        self.cache.lock().map(|c| c.created_on_render_path).unwrap_or(0)
    }
}

use weft_interface::params::State;
/// A typed parameter value (weft-interface's: the one implementation of the block's rules).
pub use weft_interface::params::Value;

/// One material's state: the uniform block bytes, the feature values, bound textures.
#[derive(Clone)]
pub struct MaterialInstance {
    pub info: Arc<MaterialInfo>,
    /// The uniform block's bytes and each feature's value index.
    state: State,
    textures: Vec<Option<Texture>>,
    #[cfg(feature = "compile")]
    on_demand: Option<Arc<crate::on_demand::OnDemand>>,
}

impl MaterialInstance {
    fn new(info: Arc<MaterialInfo>) -> Result<MaterialInstance> {
        Ok(MaterialInstance {
            textures: vec![None; info.textures.len()],
            state: State::new(&info)?,
            info,
            #[cfg(feature = "compile")]
            on_demand: None,
        })
    }

    pub fn name(&self) -> &str {
        &self.info.name
    }

    fn param(&self, name: &str) -> Result<&ParamInfo> {
        Ok(State::param(&self.info, name)?)
    }

    /// Sets a parameter; `Err` on an unknown name, a wrong type, a value that is not finite
    /// or out of range (weft-interface's rules).
    pub fn set(&mut self, name: &str, value: impl Into<Value>) -> Result<()> {
        Ok(self.state.set(&self.info, name, value.into())?)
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
        Ok(self.state.get(&self.info, name)?)
    }

    /// Sets every parameter at once from a typed struct, e.g. the `Params` that
    /// `weft_compiler::Build` generates for this material (its layout is asserted against
    /// the manifest at compile time). Sizes must match and every value must be in range;
    /// on `Err` the instance is unchanged.
    pub fn set_params<T: bytemuck::Pod>(&mut self, params: &T) -> Result<()> {
        Ok(self.state.set_block(&self.info, bytemuck::bytes_of(params))?)
    }

    /// The uniform block as the shader reads it.
    pub fn block_bytes(&self) -> &[u8] {
        self.state.block()
    }

    /// Selects a feature value (toggles also take on/off/true/false). A static feature picks
    /// the variant: `Err` if that variant was not built, and the instance stays as it was.
    pub fn set_feature(&mut self, name: &str, value: &str) -> Result<()> {
        self.set_features(&[(name, value)])
    }

    /// Sets several features at once and checks the resulting variant once, so a change
    /// that passes through variants that were not built (e.g. normal_map and detail together)
    /// still works. On `Err` nothing changes.
    pub fn set_features(&mut self, values: &[(&str, &str)]) -> Result<()> {
        let saved = self.state.clone();
        self.state.set_features(&self.info, values)?;
        if let Err(e) = self.ensure_built() {
            self.state = saved;
            return Err(e);
        }
        Ok(())
    }

    pub fn feature(&self, name: &str) -> Result<&str> {
        Ok(self.state.feature(&self.info, name)?)
    }

    /// The canonical key of the current static feature values.
    pub fn variant_key(&self) -> String {
        self.state.key(&self.info)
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
