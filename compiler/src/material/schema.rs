//! The serde schema of a material file, exactly as written. Every value keeps its byte span
//! (`toml::Spanned`), so later stages can point at it. Unknown keys are refused by serde
//! (`deny_unknown_fields`), whose message lists the allowed ones.

use indexmap::IndexMap;
use serde::Deserialize;
use toml::Spanned;

pub type Map<T> = IndexMap<Spanned<String>, Spanned<T>>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterialFile {
    pub material: Spanned<RawMaterial>,
    #[serde(default)]
    pub params: Map<RawParam>,
    #[serde(default)]
    pub textures: Map<RawTexture>,
    #[serde(default)]
    pub features: Map<RawFeature>,
    #[serde(default)]
    pub variants: Option<Spanned<RawVariants>>,
    #[serde(default)]
    pub code: Map<String>,
    /// glTF 2.0 rows (`[[gltf]]`).
    #[serde(default)]
    pub gltf: Vec<Spanned<RawMapping>>,
    /// OpenPBR rows (`[[openpbr]]`).
    #[serde(default)]
    pub openpbr: Vec<Spanned<RawMapping>>,
}

/// One `[[gltf]]` or `[[openpbr]]` row, as written; its kind is the one of `param`,
/// `expr`, `value`, `feature`, `texture` and `note` it gives.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMapping {
    pub field: Option<Spanned<String>>,
    pub param: Option<Spanned<String>>,
    pub expr: Option<Spanned<String>>,
    pub value: Option<Spanned<toml::Value>>,
    pub feature: Option<Spanned<String>>,
    pub texture: Option<Spanned<String>>,
    pub note: Option<Spanned<String>>,
    pub scale: Option<Spanned<toml::Value>>,
    pub offset: Option<Spanned<toml::Value>>,
    pub strength: Option<Spanned<String>>,
    pub when: Option<Spanned<toml::Value>>,
    pub import: Option<Spanned<bool>>,
    pub values: Option<Spanned<IndexMap<String, Spanned<String>>>>,
    pub present: Option<Spanned<String>>,
    pub bake: Option<Spanned<String>>,
    pub transform: Option<Spanned<String>>,
    pub set: Option<Spanned<IndexMap<String, Spanned<toml::Value>>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMaterial {
    pub name: Spanned<String>,
    pub extends: Option<Spanned<String>>,
    pub doc: Option<Spanned<String>>,
    pub queue: Option<Spanned<toml::Value>>,
    pub blend: Option<Spanned<toml::Value>>,
    pub depth_write: Option<Spanned<bool>>,
    pub cull: Option<Spanned<String>>,
    pub passes: Option<Vec<Spanned<RawPass>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPass {
    pub name: Spanned<String>,
    /// Instances per draw; > 1 makes this a shell pass (the layer comes from the instance).
    pub instances: Option<Spanned<i64>>,
    pub queue: Option<Spanned<toml::Value>>,
    pub blend: Option<Spanned<toml::Value>>,
    pub depth_write: Option<Spanned<bool>>,
    pub cull: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawParam {
    #[serde(rename = "type")]
    pub ty: Option<Spanned<String>>,
    pub default: Option<Spanned<toml::Value>>,
    pub range: Option<Spanned<Vec<Spanned<toml::Value>>>>,
    pub label: Option<Spanned<String>>,
    pub doc: Option<Spanned<String>>,
    pub group: Option<Spanned<String>>,
    pub unit: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTexture {
    pub dimension: Option<Spanned<String>>,
    pub color: Option<Spanned<String>>,
    pub fallback: Option<Spanned<String>>,
    pub feature: Option<Spanned<String>>,
    pub label: Option<Spanned<String>>,
    pub doc: Option<Spanned<String>>,
    pub group: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFeature {
    pub values: Option<Spanned<Vec<Spanned<toml::Value>>>>,
    pub default: Option<Spanned<toml::Value>>,
    pub mode: Option<Spanned<String>>,
    pub label: Option<Spanned<String>>,
    pub doc: Option<Spanned<String>>,
    pub group: Option<Spanned<String>>,
    /// value -> conditions (`feature=value`) that must hold when this feature has that value.
    #[serde(default)]
    pub requires: IndexMap<Spanned<String>, Spanned<Vec<Spanned<String>>>>,
    /// value -> conditions that must not hold when this feature has that value.
    #[serde(default)]
    pub excludes: IndexMap<Spanned<String>, Spanned<Vec<Spanned<String>>>>,
    /// value -> render state that variants with this value use (e.g. Standard's alpha modes).
    #[serde(default)]
    pub state: IndexMap<Spanned<String>, Spanned<RawState>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawState {
    pub queue: Option<Spanned<toml::Value>>,
    pub blend: Option<Spanned<toml::Value>>,
    pub depth_write: Option<Spanned<bool>>,
    pub cull: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawVariants {
    /// Patterns of the variants `weft build` compiles by default (see `variants`).
    pub build: Option<Spanned<Vec<Spanned<String>>>>,
}
