//! Libraries compiled from material sources on demand (feature `compile`): an editor or a
//! tool opens material files instead of a built library, and a variant that was not built is
//! compiled the first time an instance selects it, instead of being an `Err`.
//!
//! The library lives in a temporary directory. Its first build holds each material's
//! default filter; each variant asked for later is added to the build's variant list and the
//! directory rebuilt (incrementally: unchanged materials are reused). Shader files are
//! content-addressed, so the files of instances made before a rebuild stay valid.

use crate::error::{Error, Result};
use crate::manifest::MaterialInfo;
use std::path::PathBuf;
use std::sync::Mutex;
use weft_compiler::variants::Selection;

pub(crate) struct OnDemand {
    files: Vec<PathBuf>,
    dir: tempfile::TempDir,
    selection: Mutex<Selection>,
}

fn options(selection: Option<Selection>) -> weft_compiler::Options {
    weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], selection, ..Default::default() }
}

fn read_manifest(path: &std::path::Path) -> Result<crate::manifest::Manifest> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Io { path: path.to_path_buf(), source: e })?;
    crate::manifest::parse_manifest(&text, &path.display().to_string())
}

impl OnDemand {
    /// Builds `files` (their default filters) into a new temporary library.
    pub(crate) fn build(files: &[PathBuf]) -> Result<(OnDemand, PathBuf)> {
        let dir = tempfile::tempdir().map_err(|e| Error::Io { path: std::env::temp_dir(), source: e })?;
        let lib = dir.path().join("lib");
        weft_compiler::library::build_files(files, &lib, &options(None)).map_err(|f| Error::Compile(f.render()))?;
        let manifest = read_manifest(&lib.join("manifest.json"))?;
        let keys = manifest
            .materials
            .iter()
            .map(|m| (m.name.clone(), m.variants.iter().map(|v| v.key.clone()).collect()))
            .collect();
        Ok((OnDemand { files: files.to_vec(), dir, selection: Mutex::new(Selection { keys }) }, lib))
    }

    /// Adds `key` of `material` to the library and returns the material's new entry.
    pub(crate) fn compile(&self, material: &str, key: &str) -> Result<MaterialInfo> {
        let mut selection = self.selection.lock().map_err(|_| Error::Invalid("on-demand library poisoned".into()))?;
        let list = selection.keys.entry(material.to_string()).or_default();
        if !list.iter().any(|k| k == key) {
            list.push(key.to_string());
        }
        let lib = self.dir.path().join("lib");
        let summary = weft_compiler::library::build_files(&self.files, &lib, &options(Some(selection.clone())))
            .map_err(|f| Error::Compile(f.render()))?;
        if let Some(why) = summary.skipped.first() {
            if let Some(list) = selection.keys.get_mut(material) {
                list.retain(|k| k != key);
            }
            return Err(Error::Invalid(why.clone()));
        }
        read_manifest(&lib.join("manifest.json"))?.materials.into_iter().find(|m| m.name == material).ok_or_else(|| {
            Error::UnknownMaterial { name: material.to_string(), hint: String::new(), known: String::new() }
        })
    }
}
