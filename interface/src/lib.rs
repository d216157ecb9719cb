//! weft-interface: the typed contract between weft's compiler and the engines that use its
//! outputs, as Filament's filabridge sits between matc and the engine. Serde types only (no
//! naga, no wgpu): the compiler fills [`Manifest`] and writes it as `manifest.json`; the
//! runtime (and any Rust engine) reads it back with the same types, so a renamed field or
//! value fails to compile instead of drifting. The format is documented in
//! `docs/manifest.md`; [`FORMAT_VERSION`] changes whenever a field changes meaning.
//!
//! The engine ABI lives here too: bind group numbers ([`GROUP_FRAME`], [`GROUP_MATERIAL`],
//! [`GROUP_DRAW`]), the texture/sampler binding rule ([`texture_binding`]), entry points
//! and vertex attributes ([`VERTEX_ATTRIBUTES`]).
//!
//! Field order follows the JSON text (keys sorted), so the manifest written from these
//! types is byte-identical to the one written before they existed.
//!
//! With the `schema` feature every type also derives `schemars::JsonSchema`, and
//! `json_schema()` gives the JSON Schema of the manifest (checked in as
//! `docs/manifest.schema.json`).

#![warn(missing_docs)]

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The manifest format these types describe.
pub const FORMAT_VERSION: u32 = 2;

/// Hex digits of SHA-256 in a shader file's name: files are content-addressed,
/// `MATERIAL/HASH.EXT`, where HASH is the first 16 hex digits (64 bits, as cargo names its
/// build outputs) of the SHA-256 of the file's bytes. Identical text is one file, however
/// many variants use it.
pub const FILE_HASH_DIGITS: usize = 16;

/// The SHA-256 prefix a content-addressed path promises (see [`FILE_HASH_DIGITS`]): the
/// lowercase hex digits its file name starts with, or `None` if the name has none.
pub fn file_hash(path: &str) -> Option<&str> {
    let name = path.rsplit('/').next()?;
    let hash = name.get(..FILE_HASH_DIGITS)?;
    let ext = &name[FILE_HASH_DIGITS..];
    (hash.bytes().all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b)) && ext.starts_with('.')).then_some(hash)
}

/// Bind group of the per-frame resources (camera, lights, environment).
pub const GROUP_FRAME: u32 = 0;
/// Bind group of the material: its uniform block at binding 0, then its textures.
pub const GROUP_MATERIAL: u32 = 1;
/// Bind group of the per-draw uniforms (model matrix, shell count).
pub const GROUP_DRAW: u32 = 2;
/// Vertex entry point of every module.
pub const VS_ENTRY: &str = "vs_main";
/// Fragment entry point of every module.
pub const FS_ENTRY: &str = "fs_main";

/// Binding of texture `i` of a material in [`GROUP_MATERIAL`]; its sampler is the next one.
pub fn texture_binding(i: usize) -> u32 {
    1 + 2 * i as u32
}

/// GL texture unit of texture `i` of a material (unit 0 is the environment map).
pub fn texture_unit(i: usize) -> u32 {
    1 + i as u32
}

/// Vertex attributes the engine provides, by `VertexInput` field name: (field, shader
/// location, format). Positions and normals in object space, tangents with the bitangent
/// sign in w, two uv sets.
pub const VERTEX_ATTRIBUTES: &[(&str, u32, VertexFormat)] = &[
    ("position", 0, VertexFormat::Float32x3),
    ("normal", 1, VertexFormat::Float32x3),
    ("tangent", 2, VertexFormat::Float32x4),
    ("uv0", 3, VertexFormat::Float32x2),
    ("uv1", 4, VertexFormat::Float32x2),
];

/// A compilation target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub enum Target {
    /// WGSL (WebGPU).
    #[serde(rename = "wgsl")]
    Wgsl,
    /// SPIR-V 1.0 for Vulkan.
    #[serde(rename = "spirv")]
    SpirV,
    /// GLSL 450 core, one file per stage.
    #[serde(rename = "glsl")]
    Glsl,
    /// GLSL ES 3.00 (WebGL2), one file per stage.
    #[serde(rename = "glsl-es")]
    GlslEs,
    /// HLSL shader model 5.1 (both entry points in one file).
    #[serde(rename = "hlsl")]
    Hlsl,
    /// Metal Shading Language 2.1.
    #[serde(rename = "msl")]
    Msl,
    /// HLSL shader model 5.1 with direct sampler registers, one file per stage
    /// (cross-compiled from the SPIR-V by SPIRV-Cross; built on request only).
    #[serde(rename = "hlsl-direct")]
    HlslDirect,
}

impl Target {
    /// The targets a build writes by default (every one that needs no external program).
    pub const ALL: [Target; 6] = [Target::Wgsl, Target::SpirV, Target::Glsl, Target::GlslEs, Target::Hlsl, Target::Msl];
    /// Every target, including those that need an external program.
    pub const EVERY: [Target; 7] =
        [Target::Wgsl, Target::SpirV, Target::Glsl, Target::GlslEs, Target::Hlsl, Target::Msl, Target::HlslDirect];

    /// The target named `s` (its [`Target::name`], or `spv` for SPIR-V).
    pub fn parse(s: &str) -> Option<Target> {
        Target::EVERY.into_iter().find(|t| t.name() == s || (s == "spv" && *t == Target::SpirV))
    }
}

/// The whole `manifest.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Manifest {
    /// The build options that produced the library (absent in manifests written before
    /// they were recorded).
    #[serde(default)]
    pub build: Option<BuildOptions>,
    /// `weft VERSION`.
    pub compiler: String,
    /// What an engine must do to draw each target's output the way weft-runtime draws the
    /// WGSL: clip space, front face, and every resource naga adds beyond the bindings
    /// listed here. One entry per target in [`Manifest::targets`] (absent in manifests
    /// written before it existed).
    #[serde(default)]
    pub conventions: BTreeMap<String, TargetConventions>,
    /// What every material shares: bindings, structs, entry points, vertex attributes.
    pub engine: Engine,
    /// [`FORMAT_VERSION`] of the writer.
    pub format_version: u32,
    /// One entry per material, in file-name order.
    pub materials: Vec<Material>,
    /// The naga version that wrote the shaders.
    pub naga: String,
    /// The targets every variant was compiled to.
    pub targets: Vec<Target>,
}

/// The options of the build that wrote a library (its targets are [`Manifest::targets`]).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct BuildOptions {
    /// Every allowed variant was built, not only each material's `[variants] build` filter.
    pub all_variants: bool,
    /// The variant budget: a material with more static variants was refused.
    pub max_variants: u64,
    /// Built from an explicit variant list (`weft build --variants-from`, a compile on
    /// demand) instead of the materials' filters (absent when false).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub selected: bool,
    /// The spirv-opt recipe the SPIR-V went through (absent: as naga wrote it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimize: Option<SpirvOptimize>,
    /// Set in a shard of a build split over machines (`weft build --shard I/N`); `weft merge`
    /// joins the N shards into the library one machine would have built (absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<Shard>,
}

/// Which part of a split build a library holds.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Shard {
    /// SHA-256 (hex) over every material's fingerprint without the shard: the sources, the
    /// compiler and the options. Shards of one build share it.
    pub build: String,
    /// N, the number of shards.
    pub count: u32,
    /// I, 1..=N.
    pub index: u32,
}

/// A spirv-opt recipe (`weft build --optimize`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum SpirvOptimize {
    /// `-O`.
    Performance,
    /// `-Os`.
    Size,
}

/// What an application drew: each (material, variant) it created pipelines for, with those
/// passes. weft-runtime records it (`Library::usage`); `weft build --variants-from FILE`
/// builds exactly these variants. The file format is documented in `docs/usage.md`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Usage {
    /// Always [`USAGE_FORMAT`].
    pub format: String,
    /// [`USAGE_VERSION`] of the writer.
    pub version: u32,
    /// Sorted by material, then key.
    pub variants: Vec<UsedVariant>,
}

/// The `format` of a usage list.
pub const USAGE_FORMAT: &str = "weft-usage";
/// The version of the usage-list format.
pub const USAGE_VERSION: u32 = 1;

/// One used variant.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct UsedVariant {
    /// The material's name.
    pub material: String,
    /// The variant's canonical key.
    pub key: String,
    /// The passes drawn (names, in draw order).
    #[serde(default)]
    pub passes: Vec<String>,
}

/// How a target's output expects to be drawn.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct TargetConventions {
    /// How resources are addressed in this target's text.
    pub binding_model: String,
    /// The depth range of clip space after the vertex stage.
    pub clip_depth: DepthRange,
    /// Whether the vertex stage negates clip-space y before writing it (naga's GL coordinate
    /// adjustment): the rasterised image is mirrored vertically against the other targets.
    pub clip_y_flipped: bool,
    /// The winding an engine must declare as front facing so that each pass's `cull` culls
    /// the faces weft-runtime culls (counter-clockwise front faces in WebGPU terms).
    pub front_face: Winding,
    /// Resources naga adds that the material and engine bindings do not list.
    pub injected: Vec<InjectedResource>,
    /// Anything else an engine must do (clip-space y direction, viewport).
    #[serde(default)]
    pub notes: String,
}

/// A clip-space depth range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub enum DepthRange {
    /// z/w in [0, 1] (WebGPU, Vulkan, D3D, Metal).
    #[serde(rename = "0..1")]
    ZeroToOne,
    /// z/w in [-1, 1] (OpenGL, WebGL).
    #[serde(rename = "-1..1")]
    MinusOneToOne,
}

/// A triangle winding in window space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum Winding {
    /// Counter-clockwise.
    Ccw,
    /// Clockwise.
    Cw,
}

/// A resource the back end adds to the shader.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct InjectedResource {
    /// What the engine must put there.
    pub meaning: String,
    /// Its name in the shader text.
    pub name: String,
    /// Where it is bound (`register(s0, space0)`, a GL uniform, ...).
    pub slot: String,
    /// The stage that declares it (`vertex`, `fragment` or `both`).
    pub stage: String,
}

/// The engine interface shared by all materials.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Engine {
    /// The bindings outside the material's group.
    pub bindings: Vec<EngineBinding>,
    /// Entry point names.
    pub entry_points: EntryPoints,
    /// How shell passes read the instance index.
    pub instance_index: String,
    /// std140 layouts of the engine's uniform structs, by name (`null` when a program
    /// lacks one).
    pub structs: BTreeMap<String, Option<StructLayout>>,
    /// The vertex buffer layout (one interleaved buffer).
    pub vertex_attributes: Vec<VertexAttribute>,
}

/// One binding the engine provides.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct EngineBinding {
    /// Binding number in its group.
    pub binding: u32,
    /// Colour space of a texture binding.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color: Option<ColorSpace>,
    /// What it holds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub doc: Option<String>,
    /// Bind group.
    pub group: u32,
    /// Resource kind.
    pub kind: BindingKind,
    /// Name.
    pub name: String,
    /// For a uniform: the struct it holds (see [`Engine::structs`]).
    #[serde(default, rename = "struct", skip_serializing_if = "Option::is_none")]
    pub struct_name: Option<String>,
}

/// A resource kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub enum BindingKind {
    /// A uniform buffer.
    #[serde(rename = "uniform")]
    Uniform,
    /// A 2D texture.
    #[serde(rename = "texture_2d")]
    Texture2d,
    /// A filtering sampler.
    #[serde(rename = "sampler")]
    Sampler,
}

/// Entry point names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct EntryPoints {
    /// Fragment stage.
    pub fragment: String,
    /// Vertex stage.
    pub vertex: String,
}

/// A std140 struct layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StructLayout {
    /// Members in declaration order.
    pub fields: Vec<Field>,
    /// Size in bytes (a multiple of 16).
    pub size: u32,
}

impl StructLayout {
    /// Byte offset of the member `name`.
    pub fn offset(&self, name: &str) -> Option<u32> {
        self.fields.iter().find(|f| f.name == name).map(|f| f.offset)
    }
}

/// One member of a struct or uniform block.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Field {
    /// Member name.
    pub name: String,
    /// Byte offset.
    pub offset: u32,
    /// Size in bytes.
    pub size: u32,
    /// WGSL type, e.g. `vec4<f32>`.
    #[serde(rename = "type")]
    pub ty: String,
}

/// A vertex attribute format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub enum VertexFormat {
    /// Two f32.
    #[serde(rename = "float32x2")]
    Float32x2,
    /// Three f32.
    #[serde(rename = "float32x3")]
    Float32x3,
    /// Four f32.
    #[serde(rename = "float32x4")]
    Float32x4,
}

impl VertexFormat {
    /// Number of f32 components.
    pub fn components(self) -> u32 {
        match self {
            VertexFormat::Float32x2 => 2,
            VertexFormat::Float32x3 => 3,
            VertexFormat::Float32x4 => 4,
        }
    }
}

/// One vertex attribute.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct VertexAttribute {
    /// Its format.
    pub format: VertexFormat,
    /// Shader location.
    pub location: u32,
    /// `VertexInput` field name.
    pub name: String,
}

/// One material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Material {
    /// What it is.
    #[serde(default)]
    pub doc: String,
    /// Its `extends` chain, nearest first (`weft:NAME` for built-ins).
    #[serde(default)]
    pub extends: Vec<String>,
    /// Static and dynamic features.
    pub features: Vec<Feature>,
    /// Every shader file of its variants, once each: file names in the material's folder
    /// (its `name`), content-addressed (see [`file_hash`]). [`VariantFiles`] holds indices
    /// into it; [`Material::path`] gives the path relative to the manifest.
    pub files: Vec<String>,
    /// The distinct GL resource-name tables; [`Variant::gl_names`] is an index into it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub gl_names: Vec<StageNames>,
    /// Its name (also the folder of its files).
    pub name: String,
    /// Parameters, in uniform-block order.
    pub params: Vec<Param>,
    /// The distinct pass lists of its variants; [`Variant::passes`] is an index into it.
    pub passes: Vec<Vec<Pass>>,
    /// The material file's name.
    #[serde(default)]
    pub source: String,
    /// Textures, in binding order.
    pub textures: Vec<Texture>,
    /// The material's uniform block (`null` when it has no parameters).
    pub uniform_block: Option<UniformBlock>,
    /// The distinct resource sets of its variants; [`Variant::uses`] is an index into it.
    pub uses: Vec<Uses>,
    /// The variants built.
    pub variants: Vec<Variant>,
}

/// The material's uniform block.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct UniformBlock {
    /// Binding in its group (0).
    pub binding: u32,
    /// Members: every param, then one u32 per dynamic feature (`feature_NAME`).
    pub fields: Vec<Field>,
    /// Bind group ([`GROUP_MATERIAL`]).
    pub group: u32,
    /// Size in bytes.
    pub size: u32,
}

/// A parameter type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum ParamType {
    /// One f32.
    F32,
    /// Two f32.
    Vec2,
    /// Three f32.
    Vec3,
    /// Four f32.
    Vec4,
    /// Linear RGBA, four f32.
    Color,
    /// One i32.
    I32,
    /// One u32.
    U32,
    /// A u32 holding 0 or 1.
    Bool,
}

impl ParamType {
    /// Every parameter type with the name the material file uses, in declaration order.
    pub const ALL: &'static [(&'static str, ParamType)] = &[
        ("f32", ParamType::F32),
        ("vec2", ParamType::Vec2),
        ("vec3", ParamType::Vec3),
        ("vec4", ParamType::Vec4),
        ("color", ParamType::Color),
        ("i32", ParamType::I32),
        ("u32", ParamType::U32),
        ("bool", ParamType::Bool),
    ];

    /// Number of scalar components.
    pub fn components(self) -> usize {
        match self {
            ParamType::Vec2 => 2,
            ParamType::Vec3 => 3,
            ParamType::Vec4 | ParamType::Color => 4,
            _ => 1,
        }
    }

    /// The name the material file uses (`f32`, `color`, ...): its entry in [`ParamType::ALL`].
    pub fn name(self) -> &'static str {
        ParamType::ALL.iter().find(|(_, t)| *t == self).map_or("?", |(n, _)| *n)
    }
}

/// A parameter's default value as the manifest writes it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(untagged)]
pub enum ParamDefault {
    /// A bool parameter.
    Bool(bool),
    /// An i32 or u32 parameter.
    Int(i64),
    /// An f32 parameter.
    Float(f64),
    /// A vector or colour, one number per component.
    Vector(Vec<f64>),
}

/// One parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Param {
    /// Default value.
    pub default: ParamDefault,
    /// What it does.
    #[serde(default)]
    pub doc: String,
    /// UI group.
    #[serde(default)]
    pub group: String,
    /// UI label.
    #[serde(default)]
    pub label: String,
    /// Name.
    pub name: String,
    /// Byte offset in the uniform block.
    pub offset: Option<u32>,
    /// Inclusive range, per component.
    pub range: Option<[f64; 2]>,
    /// Size in bytes in the uniform block.
    pub size: Option<u32>,
    /// Type.
    #[serde(rename = "type")]
    pub ty: ParamType,
    /// Unit of the value (`degrees`, `nm`, ...).
    pub unit: Option<String>,
}

/// Colour space of texel data.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum ColorSpace {
    /// sRGB-encoded: decode on sampling (an `*-srgb` texture format).
    Srgb,
    /// Linear data (normals, masks, HDR).
    Linear,
}

/// What an unbound texture slot samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum Fallback {
    /// (1, 1, 1, 1).
    White,
    /// (0, 0, 0, 1).
    Black,
    /// (0.5, 0.5, 0.5, 1).
    Grey,
    /// A flat tangent-space normal (0.5, 0.5, 1, 1).
    Normal,
}

/// A texture dimension.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub enum TextureDimension {
    /// 2D.
    #[serde(rename = "2d")]
    D2,
    /// Cube.
    #[serde(rename = "cube")]
    Cube,
}

/// `feature = value`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct FeatureValue {
    /// Feature name.
    pub name: String,
    /// One of its values.
    pub value: String,
}

/// One texture slot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Texture {
    /// Binding in [`GROUP_MATERIAL`] ([`texture_binding`]).
    pub binding: u32,
    /// Colour space: pick the texture format from it.
    pub color: ColorSpace,
    /// Dimension.
    pub dimension: TextureDimension,
    /// What it holds.
    #[serde(default)]
    pub doc: String,
    /// What an unbound slot samples.
    pub fallback: Fallback,
    /// Binding the texture selects this feature value (Unity-style).
    pub feature: Option<FeatureValue>,
    /// Bind group.
    pub group: u32,
    /// UI label.
    #[serde(default)]
    pub label: String,
    /// Name.
    pub name: String,
    /// Binding of its sampler.
    pub sampler_binding: u32,
    /// UI group.
    #[serde(default)]
    pub ui_group: String,
    /// GL texture unit ([`texture_unit`]).
    pub unit: u32,
}

/// Whether a feature is compiled into variants or branched on at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum FeatureMode {
    /// One variant per value.
    Static,
    /// A u32 in the uniform block holds the value index.
    Dynamic,
}

/// A constraint between feature values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Relation {
    /// The other feature.
    pub feature: String,
    /// Its value.
    pub value: String,
    /// When this feature has this value.
    pub when: String,
}

/// One feature.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Feature {
    /// Default value.
    pub default: String,
    /// What it does.
    #[serde(default)]
    pub doc: String,
    /// Value combinations that must not occur.
    #[serde(default)]
    pub excludes: Vec<Relation>,
    /// UI group.
    #[serde(default)]
    pub group: String,
    /// UI label.
    #[serde(default)]
    pub label: String,
    /// Static or dynamic.
    pub mode: FeatureMode,
    /// Name.
    pub name: String,
    /// Value combinations that must hold.
    #[serde(default)]
    pub requires: Vec<Relation>,
    /// Declared `[false, true]`: values `off`/`on`.
    #[serde(default)]
    pub toggle: bool,
    /// Byte offset of its u32 in the uniform block (dynamic features).
    pub uniform_offset: Option<u32>,
    /// Its values.
    pub values: Vec<String>,
}

/// One variant: a combination of static feature values. Everything a variant shares with
/// others (files, GL names, passes) is an index into its [`Material`]'s tables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Variant {
    /// Its files, by target: indices into [`Material::files`].
    pub files: VariantFiles,
    /// The names naga gave each resource in its GLSL and GLSL ES stages (uniform blocks and
    /// combined samplers, for GL without explicit bindings): an index into
    /// [`Material::gl_names`]; absent without GL targets.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gl_names: Option<u32>,
    /// Canonical key: `control=custom,curve=sin` (`default` with no static features).
    pub key: String,
    /// Its passes in draw order, render state final: an index into [`Material::passes`].
    pub passes: u32,
    /// The resources the module binds: an index into [`Material::uses`].
    pub uses: u32,
}

/// A variant's files, by target: indices into [`Material::files`]; a per-stage target
/// (GLSL, GLSL ES, HLSL-direct) has a `[vertex, fragment]` pair.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct VariantFiles {
    /// GLSL 450: `[vertex, fragment]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub glsl: Option<[u32; 2]>,
    /// GLSL ES 3.00: `[vertex, fragment]`.
    #[serde(default, rename = "glsl-es", skip_serializing_if = "Option::is_none")]
    pub glsl_es: Option<[u32; 2]>,
    /// HLSL.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hlsl: Option<u32>,
    /// HLSL with direct sampler registers: `[vertex, fragment]`.
    #[serde(default, rename = "hlsl-direct", skip_serializing_if = "Option::is_none")]
    pub hlsl_direct: Option<[u32; 2]>,
    /// MSL.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub msl: Option<u32>,
    /// SPIR-V.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spirv: Option<u32>,
    /// WGSL.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wgsl: Option<u32>,
}

impl VariantFiles {
    /// The file index of a single-file target (`None` for the per-stage targets).
    pub fn single(&self, target: Target) -> Option<u32> {
        match target {
            Target::Wgsl => self.wgsl,
            Target::SpirV => self.spirv,
            Target::Hlsl => self.hlsl,
            Target::Msl => self.msl,
            Target::Glsl | Target::GlslEs | Target::HlslDirect => None,
        }
    }

    /// The `[vertex, fragment]` files of a per-stage target (`None` for the single-file
    /// targets).
    pub fn stages(&self, target: Target) -> Option<[u32; 2]> {
        match target {
            Target::Glsl => self.glsl,
            Target::GlslEs => self.glsl_es,
            Target::HlslDirect => self.hlsl_direct,
            Target::Wgsl | Target::SpirV | Target::Hlsl | Target::Msl => None,
        }
    }

    /// Records file `index` for `target`; `stage` is 0 (vertex) or 1 (fragment) for the
    /// per-stage targets and ignored for the others.
    pub fn set(&mut self, target: Target, stage: usize, index: u32) {
        let pair = |slot: &mut Option<[u32; 2]>| slot.get_or_insert([0, 0])[stage.min(1)] = index;
        match target {
            Target::Wgsl => self.wgsl = Some(index),
            Target::SpirV => self.spirv = Some(index),
            Target::Hlsl => self.hlsl = Some(index),
            Target::Msl => self.msl = Some(index),
            Target::Glsl => pair(&mut self.glsl),
            Target::GlslEs => pair(&mut self.glsl_es),
            Target::HlslDirect => pair(&mut self.hlsl_direct),
        }
    }

    /// Every file index, in target order (vertex before fragment).
    pub fn all(&self) -> Vec<u32> {
        let mut v = Vec::new();
        v.extend(self.wgsl);
        v.extend(self.spirv);
        v.extend(self.glsl.iter().flatten());
        v.extend(self.glsl_es.iter().flatten());
        v.extend(self.hlsl);
        v.extend(self.msl);
        v.extend(self.hlsl_direct.iter().flatten());
        v
    }
}

/// Why a variant key does not fit a material ([`Material::key_values`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum KeyError {
    /// A part that is not `feature=value`.
    NotPair(String),
    /// No static feature of this name.
    UnknownFeature(String),
    /// The feature has no such value.
    UnknownValue {
        /// The feature.
        feature: String,
        /// The value given.
        value: String,
        /// Its values.
        values: Vec<String>,
    },
}

impl Material {
    /// The static features, in declaration order: the parts of a variant key.
    pub fn static_features(&self) -> impl Iterator<Item = &Feature> + Clone {
        self.features.iter().filter(|f| f.mode == FeatureMode::Static)
    }

    /// The value index of each static feature that `key` names: a canonical key, `default`,
    /// or a partial one (`control=custom`; unnamed features at their defaults). Comparing
    /// these orders variants canonically.
    pub fn key_values(&self, key: &str) -> Result<Vec<usize>, KeyError> {
        let statics: Vec<&Feature> = self.static_features().collect();
        let mut values: Vec<usize> =
            statics.iter().map(|f| f.values.iter().position(|v| *v == f.default).unwrap_or(0)).collect();
        let key = key.trim();
        if key.is_empty() || key == "default" {
            return Ok(values);
        }
        for part in key.split(',').map(str::trim) {
            let (name, value) = part.split_once('=').ok_or_else(|| KeyError::NotPair(part.to_string()))?;
            let (name, value) = (name.trim(), value.trim());
            let i = statics.iter().position(|f| f.name == name).ok_or_else(|| KeyError::UnknownFeature(name.into()))?;
            values[i] = statics[i].values.iter().position(|v| v == value).ok_or_else(|| KeyError::UnknownValue {
                feature: name.into(),
                value: value.into(),
                values: statics[i].values.clone(),
            })?;
        }
        Ok(values)
    }

    /// The canonical key of static feature value indices (`default` without static features).
    pub fn key_text(&self, values: &[usize]) -> String {
        let parts: Vec<String> = self
            .static_features()
            .zip(values)
            .map(|(f, &v)| format!("{}={}", f.name, f.values.get(v).map(String::as_str).unwrap_or("")))
            .collect();
        if parts.is_empty() {
            "default".into()
        } else {
            parts.join(",")
        }
    }
    /// The path, relative to the manifest, of file `index` of [`Material::files`].
    pub fn path(&self, index: u32) -> Option<String> {
        self.files.get(index as usize).map(|f| format!("{}/{f}", self.name))
    }

    /// The resources `variant` binds (none if its index is out of range).
    pub fn uses_of(&self, variant: &Variant) -> Uses {
        self.uses.get(variant.uses as usize).cloned().unwrap_or_default()
    }

    /// The passes of `variant`.
    pub fn passes_of(&self, variant: &Variant) -> &[Pass] {
        self.passes.get(variant.passes as usize).map(Vec::as_slice).unwrap_or(&[])
    }

    /// The GL names of `variant`'s GLSL and GLSL ES files (`None` without GL targets).
    pub fn names_of(&self, variant: &Variant) -> Option<&StageNames> {
        variant.gl_names.and_then(|i| self.gl_names.get(i as usize))
    }

    /// The variant with canonical key `key`.
    pub fn variant(&self, key: &str) -> Option<&Variant> {
        self.variants.iter().find(|v| v.key == key)
    }
}

/// GLSL names per stage.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct StageNames {
    /// Fragment stage.
    #[serde(default)]
    pub fragment: BTreeMap<String, String>,
    /// Vertex stage.
    #[serde(default)]
    pub vertex: BTreeMap<String, String>,
}

/// A blend factor.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum BlendFactor {
    /// 0.
    Zero,
    /// 1.
    One,
    /// Source alpha.
    SrcAlpha,
    /// 1 - source alpha.
    OneMinusSrcAlpha,
    /// Destination alpha.
    DstAlpha,
    /// 1 - destination alpha.
    OneMinusDstAlpha,
    /// Source colour.
    SrcColor,
    /// 1 - source colour.
    OneMinusSrcColor,
    /// Destination colour.
    DstColor,
    /// 1 - destination colour.
    OneMinusDstColor,
}

/// A blend operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum BlendOp {
    /// src + dst.
    Add,
    /// src - dst.
    Subtract,
    /// dst - src.
    ReverseSubtract,
    /// min(src, dst).
    Min,
    /// max(src, dst).
    Max,
}

/// Blending of a pass, per component as in WebGPU's `GPUBlendState`: result =
/// `op(src_factor * source, dst_factor * destination)`. With `min`/`max` both factors are
/// `one` (the factors do not apply).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Blend {
    /// Alpha: weft accumulates coverage as "over" (`one`, `one-minus-src-alpha`, `add`), so
    /// the image's alpha is the scene's opacity.
    pub alpha: BlendComponent,
    /// Colour (RGB).
    pub color: BlendComponent,
}

/// One component of [`Blend`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct BlendComponent {
    /// Destination factor.
    pub dst: BlendFactor,
    /// Operation.
    pub op: BlendOp,
    /// Source factor.
    pub src: BlendFactor,
}

/// Which faces are culled (counter-clockwise front faces, as in WebGPU and Vulkan).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum Cull {
    /// Back faces.
    Back,
    /// Front faces.
    Front,
    /// None.
    None,
}

/// One pass of a variant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Pass {
    /// `null`: opaque (no blending).
    pub blend: Option<Blend>,
    /// Face culling.
    pub cull: Cull,
    /// Whether it writes depth.
    pub depth_write: bool,
    /// Instances drawn (shell layers).
    pub instances: u32,
    /// Name.
    pub name: String,
    /// Render queue (Unity's: 2000 geometry, 3000 transparent).
    pub queue: i32,
    /// Whether it is a shell pass (instanced layers).
    pub shells: bool,
}

/// The resources a variant's module binds.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
pub struct Uses {
    /// The draw uniforms.
    pub draw: bool,
    /// The environment map.
    pub environment: bool,
    /// The frame uniforms.
    pub frame: bool,
    /// The material's uniform block.
    pub material_block: bool,
    /// The material's textures, by name.
    pub textures: Vec<String>,
}

/// The JSON Schema (draft 2020-12) of `manifest.json`, generated from these types.
#[cfg(feature = "schema")]
pub fn json_schema() -> schemars::Schema {
    schemars::schema_for!(Manifest)
}

/// The manifest's spelling of each value of these enums, also their `Display`.
macro_rules! names {
    ($($ty:ident { $($v:ident => $n:literal),* $(,)? })*) => {$(
        impl $ty {
            /// The manifest's spelling.
            pub fn name(self) -> &'static str {
                match self { $($ty::$v => $n),* }
            }
        }
        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    )*};
}

names! {
    Target {
        Wgsl => "wgsl", SpirV => "spirv", Glsl => "glsl", GlslEs => "glsl-es", Hlsl => "hlsl", Msl => "msl",
        HlslDirect => "hlsl-direct",
    }
    ColorSpace { Srgb => "srgb", Linear => "linear" }
    Fallback { White => "white", Black => "black", Grey => "grey", Normal => "normal" }
    TextureDimension { D2 => "2d", Cube => "cube" }
    FeatureMode { Static => "static", Dynamic => "dynamic" }
    Cull { Back => "back", Front => "front", None => "none" }
}

impl std::fmt::Display for ParamType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn content_addressed_names_give_their_hash() {
        let hash = "0123456789abcdef";
        assert_eq!(file_hash(&format!("gauze/{hash}.es.vert")), Some(hash));
        assert_eq!(file_hash(&format!("{hash}.wgsl")), Some(hash));
        // Too short, upper case, not hex, or no extension: no promise.
        assert_eq!(file_hash("gauze/0123.wgsl"), None);
        assert_eq!(file_hash(&format!("gauze/{}.wgsl", hash.to_uppercase())), None);
        assert_eq!(file_hash(&format!("gauze/{}x.wgsl", &hash[1..])), None);
        assert_eq!(file_hash(&format!("gauze/{hash}")), None);
        assert_eq!(file_hash(&format!("gauze/{hash}0.wgsl")), None);
        assert_eq!(file_hash("gauze/é.wgsl"), None);
    }

    #[test]
    fn enums_use_the_manifest_spelling() {
        let text = serde_json::to_string(&(
            Target::GlslEs,
            BlendFactor::OneMinusSrcAlpha,
            BlendOp::ReverseSubtract,
            TextureDimension::D2,
            ParamType::Color,
            Cull::None,
        ))
        .expect("serialises");
        assert_eq!(text, r#"["glsl-es","one-minus-src-alpha","reverse-subtract","2d","color","none"]"#);
        assert!(serde_json::from_str::<BlendFactor>("\"src_alpha\"").is_err());
        // Display is the manifest's spelling.
        for t in
            [Target::Wgsl, Target::SpirV, Target::Glsl, Target::GlslEs, Target::Hlsl, Target::Msl, Target::HlslDirect]
        {
            assert_eq!(serde_json::to_string(&t).expect("serialises"), format!("\"{t}\""));
        }
    }
}
