//! The manifest written by `weft build` (format version 1, see `docs/manifest.md`).

use serde::Deserialize;
use std::collections::BTreeMap;

/// The manifest format this runtime reads.
pub const FORMAT_VERSION: u32 = 1;

#[derive(Clone, Debug, Deserialize)]
pub struct Manifest {
    pub format_version: u32,
    pub compiler: String,
    pub targets: Vec<String>,
    pub engine: Engine,
    pub materials: Vec<MaterialInfo>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct Engine {
    pub entry_points: EntryPoints,
    pub structs: BTreeMap<String, StructInfo>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct EntryPoints {
    pub vertex: String,
    pub fragment: String,
}

#[derive(Clone, Debug, Deserialize)]
pub struct StructInfo {
    pub size: u32,
    pub fields: Vec<FieldInfo>,
}

impl StructInfo {
    pub fn offset(&self, name: &str) -> Option<u32> {
        self.fields.iter().find(|f| f.name == name).map(|f| f.offset)
    }
}

#[derive(Clone, Debug, Deserialize)]
pub struct FieldInfo {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    pub size: u32,
}

#[derive(Clone, Debug, Deserialize)]
pub struct Block {
    pub group: u32,
    pub binding: u32,
    pub size: u32,
    pub fields: Vec<FieldInfo>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct MaterialInfo {
    pub name: String,
    #[serde(default)]
    pub doc: String,
    #[serde(default)]
    pub extends: Vec<String>,
    pub uniform_block: Option<Block>,
    pub params: Vec<ParamInfo>,
    pub textures: Vec<TextureInfo>,
    pub features: Vec<FeatureInfo>,
    pub variants: Vec<VariantInfo>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct ParamInfo {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub default: serde_json::Value,
    pub range: Option<[f64; 2]>,
    #[serde(default)]
    pub label: String,
    #[serde(default)]
    pub doc: String,
    #[serde(default)]
    pub group: String,
    pub unit: Option<String>,
    pub offset: Option<u32>,
    pub size: Option<u32>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct FeatureRef {
    pub name: String,
    pub value: String,
}

#[derive(Clone, Debug, Deserialize)]
pub struct TextureInfo {
    pub name: String,
    pub dimension: String,
    pub color: String,
    pub fallback: String,
    pub group: u32,
    pub binding: u32,
    pub sampler_binding: u32,
    pub feature: Option<FeatureRef>,
    #[serde(default)]
    pub label: String,
    #[serde(default)]
    pub doc: String,
}

#[derive(Clone, Debug, Deserialize)]
pub struct FeatureInfo {
    pub name: String,
    pub values: Vec<String>,
    pub default: String,
    pub mode: String,
    #[serde(default)]
    pub toggle: bool,
    #[serde(default)]
    pub label: String,
    #[serde(default)]
    pub doc: String,
    pub uniform_offset: Option<u32>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct BlendInfo {
    pub src: String,
    pub dst: String,
    pub op: String,
}

#[derive(Clone, Debug, Deserialize)]
pub struct PassInfo {
    pub name: String,
    pub instances: u32,
    pub shells: bool,
    pub queue: i32,
    pub blend: Option<BlendInfo>,
    pub depth_write: bool,
    pub cull: String,
}

#[derive(Clone, Debug, Deserialize)]
pub struct VariantInfo {
    pub key: String,
    pub values: BTreeMap<String, String>,
    pub module_hash: String,
    pub files: serde_json::Value,
    /// SHA-256 (hex) of every file of this variant, by path.
    #[serde(default)]
    pub hashes: BTreeMap<String, String>,
    pub passes: Vec<PassInfo>,
}

impl VariantInfo {
    /// The path of this variant's file for a single-file target (`wgsl`, `spirv`, ...).
    pub fn file(&self, target: &str) -> Option<&str> {
        self.files.get(target)?.as_str()
    }
}
