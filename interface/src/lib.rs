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
//! Field order follows the JSON text (keys sorted): every struct's fields are declared in
//! alphabetical order.
//!
//! With the `schema` feature every type also derives `schemars::JsonSchema`, and
//! `json_schema()` gives the JSON Schema of the manifest (checked in as
//! `docs/manifest.schema.json`).

#![warn(missing_docs)]

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The manifest format these types describe. Readers refuse any other version (the types
/// deny unknown fields, and [`read_manifest`] checks the number first so that an old
/// library gets "rebuild it" rather than a field error).
pub const FORMAT_VERSION: u32 = 4;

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
/// Binding of the uniform block in each of [`GROUP_FRAME`], [`GROUP_MATERIAL`] and
/// [`GROUP_DRAW`].
pub const UNIFORM_BINDING: u32 = 0;
/// Binding of the environment map in [`GROUP_FRAME`] (equirectangular, linear, mipmapped).
pub const ENVIRONMENT_BINDING: u32 = 1;
/// Binding of the environment map's sampler in [`GROUP_FRAME`].
pub const ENVIRONMENT_SAMPLER_BINDING: u32 = 2;
/// GL texture unit (and MSL texture and sampler slot) of the environment map.
pub const ENVIRONMENT_UNIT: u32 = 0;
/// Vertex entry point of every module except GLSL's (`main` there) and HLSL-direct's.
pub const VS_ENTRY: &str = "vs_main";
/// The UI group (`Param::group`) of the parameters that scale a material's shader-side
/// anti-aliasing (filtering a procedural pattern over the pixel footprint): each is 0 for
/// the unfiltered shading of the original model, and its default filters. An engine that
/// resolves the pattern itself (supersampling, a reference render) sets them to 0.
pub const ANTI_ALIASING_GROUP: &str = "Anti-aliasing";
/// Fragment entry point of every module except GLSL's (`main` there) and HLSL-direct's.
pub const FS_ENTRY: &str = "fs_main";
/// The draw-order threshold: passes are drawn by ascending queue; among equal queues, those
/// at or below this value front to back (opaque and cutout: Unity's `Geometry` 2000 and
/// `AlphaTest` 2450), those above it back to front (transparent: Unity's `Transparent` 3000).
pub const QUEUE_OPAQUE_MAX: i32 = 2500;
/// The uniform-block member holding dynamic feature `name`'s value index (a u32).
pub fn feature_member(name: &str) -> String {
    format!("feature_{name}")
}

/// The engine resources, by the one name the manifest uses for each everywhere
/// ([`Engine::resources`], [`Uses`], [`GlStageNames`]).
pub mod resource {
    /// The frame uniforms (`FrameUniforms`), group 0 binding 0.
    pub const FRAME: &str = "frame";
    /// The environment map, group 0 binding 1.
    pub const ENVIRONMENT: &str = "environment";
    /// The environment map's sampler, group 0 binding 2.
    pub const ENVIRONMENT_SAMPLER: &str = "environment_sampler";
    /// The material's uniform block (`MaterialParams`), group 1 binding 0.
    pub const MATERIAL: &str = "material";
    /// The draw uniforms (`DrawUniforms`), group 2 binding 0.
    pub const DRAW: &str = "draw";
    /// Every engine resource name: no material texture may take one of them.
    pub const ALL: [&str; 5] = [FRAME, ENVIRONMENT, ENVIRONMENT_SAMPLER, MATERIAL, DRAW];
}

/// Binding of texture `i` of a material in [`GROUP_MATERIAL`]; its sampler is the next one.
pub fn texture_binding(i: usize) -> u32 {
    1 + 2 * i as u32
}

/// GL texture unit of texture `i` of a material (unit 0 is the environment map).
pub fn texture_unit(i: usize) -> u32 {
    1 + i as u32
}

/// Vertex attributes the engine provides, in buffer order, by `VertexInput` field name:
/// (field, shader location, format, byte offset in the interleaved vertex, meaning).
pub const VERTEX_ATTRIBUTES: &[(&str, u32, VertexFormat, u32, &str)] = &[
    ("position", 0, VertexFormat::Float32x3, 0, "object space"),
    ("normal", 1, VertexFormat::Float32x3, 12, "object space, unit length"),
    (
        "tangent",
        2,
        VertexFormat::Float32x4,
        24,
        "object space: xyz unit length along +u (increasing uv0.x), w = +1 or -1 such that \
         w * cross(normal, tangent.xyz) points along +v (increasing uv0.y, down the image's rows); \
         MikkTSpace where a mesh has none",
    ),
    ("uv0", 3, VertexFormat::Float32x2, 40, "the texture coordinates every material texture is sampled with"),
    ("uv1", 4, VertexFormat::Float32x2, 48, "a second set (lightmaps, detail); uv0 where a mesh has one set"),
];

/// Bytes from one vertex to the next in the one interleaved vertex buffer.
pub const VERTEX_STRIDE: u32 = 56;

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
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The build options that produced the library.
    #[serde(default)]
    pub build: Option<BuildOptions>,
    /// `weft VERSION`.
    pub compiler: String,
    /// What an engine must do to draw each target's output the way weft-runtime draws the
    /// WGSL: clip space, front face, and every resource naga adds beyond the bindings
    /// listed here, entry points. One entry per target in [`Manifest::targets`], by its name.
    pub conventions: BTreeMap<String, TargetConventions>,
    /// What every material shares: engine resources, struct layouts and meanings, the
    /// vertex layout, the colour output.
    pub engine: Engine,
    /// [`FORMAT_VERSION`] of the writer: readers refuse any other.
    #[cfg_attr(feature = "schema", schemars(extend("const" = FORMAT_VERSION)))]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
pub struct TargetConventions {
    /// How resources are addressed in this target's text (the numbers are in
    /// [`Engine::resources`] and each texture's `unit`).
    pub binding_model: String,
    /// The depth range of clip space after the vertex stage.
    pub clip_depth: DepthRange,
    /// Whether the vertex stage negates clip-space y before writing it (naga's GL coordinate
    /// adjustment). The image in the framebuffer's memory is then the same as every other
    /// target's (first row = top of the picture), but see [`TargetConventions::upside_down_on_screen`].
    pub clip_y_flipped: bool,
    /// The entry point names in this target's files.
    pub entry_points: EntryPoints,
    /// The winding an engine must declare as front facing so that each pass's `cull` culls
    /// the faces weft-runtime culls (counter-clockwise front faces in WebGPU terms).
    pub front_face: Winding,
    /// Resources the back end adds that the material and engine resources do not list.
    pub injected: Vec<InjectedResource>,
    /// Anything else an engine must do (clip-space y direction, viewport).
    #[serde(default)]
    pub notes: String,
    /// Drawn straight into a window's default framebuffer (a WebGL canvas, a GL window, whose
    /// first row is the bottom), the picture is upside down: render to a texture and flip
    /// when presenting it, or flip the finished picture. True for the GL targets.
    pub upside_down_on_screen: bool,
}

/// What an engine puts into an injected resource.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum InjectedValue {
    /// The draw's first instance as a `uint` (0 for an ordinary draw): GL's `gl_InstanceID`
    /// does not include it, and the shell passes read the instance index.
    FirstInstance,
    /// The sampler heap: an array of sampler states holding every sampler the draw uses at
    /// the indices the sampler index arrays give.
    SamplerHeap,
    /// The comparison sampler heap (declared; weft's materials sample no depth textures, so
    /// any, or none, may be bound).
    ComparisonSamplerHeap,
    /// The sampler index array of group [`InjectedResource::group`]: entry B / 2 is the heap
    /// index of that group's sampler at binding B.
    SamplerIndexArray,
}

/// The shader stages that declare a resource.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum Stages {
    /// The vertex stage only.
    Vertex,
    /// The fragment stage only.
    Fragment,
    /// Both stages.
    Both,
}

/// A resource the back end adds to the shader.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct InjectedResource {
    /// What the engine must put there.
    pub doc: String,
    /// A driver may optimise it away when the program does not read it (a GL uniform
    /// location of -1): an engine must then skip setting it, not fail.
    pub droppable: bool,
    /// For a [`InjectedValue::SamplerIndexArray`]: the bind group whose samplers it indexes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<u32>,
    /// Its name in the shader text.
    pub name: String,
    /// Where it is bound: a GL uniform has `uniform` (set by name), an HLSL resource its
    /// register (`register(s0, space0)`).
    pub slot: String,
    /// The stages that declare it.
    pub stage: Stages,
    /// Its type in the shader text (`uint`, `SamplerState[2048]`, `StructuredBuffer<uint>`).
    #[serde(rename = "type")]
    pub ty: String,
    /// What the engine puts there.
    pub value: InjectedValue,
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

/// The engine interface shared by all materials.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Engine {
    /// What the fragment stage writes.
    pub color_output: ColorOutput,
    /// The resources outside the material's group, each under the one name the manifest
    /// uses for it everywhere ([`resource`]).
    pub resources: Vec<EngineResource>,
    /// std140 layouts of the engine's uniform structs, by name (`null` when a program
    /// lacks one), with what every field means.
    pub structs: BTreeMap<String, Option<StructLayout>>,
    /// The vertex buffer: one interleaved buffer of every attribute.
    pub vertex_layout: VertexLayout,
}

/// What location 0 of the fragment stage holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct ColorOutput {
    /// Always `linear`: scene-referred linear RGB, not tone mapped and not sRGB encoded.
    /// Values above 1 occur (highlights, glints): render to a float target (weft-runtime
    /// uses `rgba16float`) and tone map, or to an sRGB target, which encodes (and clips).
    pub encoding: ColorEncoding,
    /// The colour location.
    pub location: u32,
}

/// How colour values are encoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum ColorEncoding {
    /// Linear light.
    Linear,
}

/// One resource the engine provides.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct EngineResource {
    /// Binding number in its group (WGSL `@binding`, SPIR-V `Binding`).
    pub binding: u32,
    /// Colour space of a texture.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color: Option<ColorSpace>,
    /// What it holds.
    pub doc: String,
    /// GL: a uniform block's binding point (`layout(binding)` in GLSL 450; in GLSL ES,
    /// bind the blocks [`GlStageNames::blocks`] names to it), or a texture's unit (GLSL ES:
    /// set the sampler uniform [`GlStageNames::samplers`] names to it). A sampler has none:
    /// GL combines it with its texture.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gl: Option<u32>,
    /// Bind group (WGSL `@group`, SPIR-V `DescriptorSet`).
    pub group: u32,
    /// HLSL (naga's binding model): `register(b0, space0)`, or for a sampler its entry in
    /// the group's sampler index array (`nagaGroup0SamplerIndexArray[1]`).
    pub hlsl: String,
    /// HLSL-direct (SPIRV-Cross): the register, `register(s2, space0)` for a sampler.
    pub hlsl_direct: String,
    /// Resource kind.
    pub kind: BindingKind,
    /// MSL: `buffer(G)`, `texture(U)` or `sampler(U)`.
    pub msl: String,
    /// Its name ([`resource`]).
    pub name: String,
    /// For a sampler: the state it must have.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sampler: Option<SamplerState>,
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
    /// A 2D texture (`texture_2d<f32>`, filterable float).
    #[serde(rename = "texture_2d")]
    Texture2d,
    /// A filtering sampler.
    #[serde(rename = "sampler")]
    Sampler,
}

/// The state of a sampler, as WebGPU's `GPUSamplerDescriptor` names it. The textures it
/// samples carry their full mip chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct SamplerState {
    /// Wrapping across u.
    pub address_mode_u: AddressMode,
    /// Wrapping across v.
    pub address_mode_v: AddressMode,
    /// Magnification filter.
    pub mag_filter: FilterMode,
    /// Anisotropic filtering: 1 is none.
    pub max_anisotropy: u32,
    /// Minification filter.
    pub min_filter: FilterMode,
    /// Filter between mip levels.
    pub mipmap_filter: FilterMode,
}

/// Texture coordinate wrapping (GL: `GL_REPEAT`, `GL_CLAMP_TO_EDGE`, `GL_MIRRORED_REPEAT`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum AddressMode {
    /// Tile.
    Repeat,
    /// Clamp to the edge texel.
    ClampToEdge,
    /// Tile, mirrored every other time.
    MirrorRepeat,
}

/// Texel filtering (GL: `GL_NEAREST`, `GL_LINEAR`; as a mip filter `*_MIPMAP_NEAREST` or
/// `*_MIPMAP_LINEAR`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum FilterMode {
    /// The nearest texel (or mip level).
    Nearest,
    /// Linear interpolation.
    Linear,
}

impl SamplerState {
    /// Trilinear, repeating: every material texture.
    pub const MATERIAL_TEXTURE: SamplerState = SamplerState {
        address_mode_u: AddressMode::Repeat,
        address_mode_v: AddressMode::Repeat,
        mag_filter: FilterMode::Linear,
        max_anisotropy: 1,
        min_filter: FilterMode::Linear,
        mipmap_filter: FilterMode::Linear,
    };
    /// Trilinear, repeating across u (longitude) and clamped across v (the poles): the
    /// environment map.
    pub const ENVIRONMENT: SamplerState =
        SamplerState { address_mode_v: AddressMode::ClampToEdge, ..SamplerState::MATERIAL_TEXTURE };
}

/// The vertex buffer layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct VertexLayout {
    /// The attributes, in buffer order.
    pub attributes: Vec<VertexAttribute>,
    /// Bytes from one vertex to the next ([`VERTEX_STRIDE`]); one vertex per step (no
    /// per-instance data: shell passes read the instance index).
    pub stride: u32,
    /// Texture coordinates: (0, 0) is the first texel of the image's first row (its top
    /// left as stored, WebGPU's convention); v grows down the rows. GL engines upload images
    /// without flipping (`UNPACK_FLIP_Y_WEBGL` false, three.js `flipY = false`).
    pub uv_origin: String,
}

/// Entry point names of a target's files.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct EntryPoints {
    /// Fragment stage.
    pub fragment: String,
    /// Vertex stage.
    pub vertex: String,
}

/// A std140 struct layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
pub struct Field {
    /// What it means: unit, space, range, what the engine sets (engine structs; absent for
    /// padding and in the material block, whose params document themselves).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub doc: String,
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
#[serde(deny_unknown_fields)]
pub struct VertexAttribute {
    /// What it holds: space and convention.
    pub doc: String,
    /// Its format.
    pub format: VertexFormat,
    /// Shader location.
    pub location: u32,
    /// `VertexInput` field name.
    pub name: String,
    /// Byte offset in the vertex.
    pub offset: u32,
}

/// One material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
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
    /// The user-interface groups of its features, params and textures (their `group` and
    /// `ui_group`), in the order a panel shows them: the groups the material introduces
    /// first, then those it inherits (the Standard's `Main maps`, `Secondary maps`), each in
    /// order of first appearance. Items without a group go after these, in a panel's own
    /// `Features`, `Parameters` or `Textures` group.
    pub groups: Vec<String>,
    /// How it maps to glTF 2.0 and OpenPBR (its file's `[[gltf]]` and `[[openpbr]]` rows,
    /// its parents' first); absent when nothing in its chain declares any.
    #[serde(default, skip_serializing_if = "interchange::Interchange::is_empty")]
    pub interchange: interchange::Interchange,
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
pub struct Param {
    /// Default value.
    pub default: ParamDefault,
    /// What it does.
    #[serde(default)]
    pub doc: String,
    /// UI group. `Anti-aliasing` ([`ANTI_ALIASING_GROUP`]) holds the params that scale the
    /// material's shader-side anti-aliasing: at 0 it shades unfiltered (for a supersampled
    /// reference, or an engine that filters otherwise).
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
#[serde(deny_unknown_fields)]
pub struct FeatureValue {
    /// Feature name.
    pub name: String,
    /// One of its values.
    pub value: String,
}

/// One texture slot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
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
    /// The state of its sampler.
    pub sampler: SamplerState,
    /// GL texture unit ([`texture_unit`]), also its MSL texture and sampler index; HLSL:
    /// `register(tB, space1)` with B its `binding`, its sampler entry `sampler_binding / 2` of
    /// the material's sampler index array (HLSL-direct: `register(sS, space1)`, S its
    /// `sampler_binding`).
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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

/// The text form of variant keys, the one implementation of its grammar: `default`, or
/// `feature=value` pairs joined by `,` (canonical keys name every static feature in
/// declaration order; partial keys leave features at their defaults). Names and values are
/// identifiers (ASCII letters, digits, `_`), so the text needs no escaping; spaces around
/// parts are ignored when parsing.
pub mod key {
    use super::KeyError;

    /// The key of a material without static features.
    pub const DEFAULT: &str = "default";

    /// The text of `(feature, value)` pairs, in the order given.
    pub fn text<'a>(pairs: impl IntoIterator<Item = (&'a str, &'a str)>) -> String {
        let parts: Vec<String> = pairs.into_iter().map(|(f, v)| format!("{f}={v}")).collect();
        if parts.is_empty() {
            DEFAULT.into()
        } else {
            parts.join(",")
        }
    }

    /// The `(feature, value)` pairs of a key's text (none for `default` or empty text); a
    /// part that is not `word=word` is [`KeyError::NotPair`].
    pub fn parse(text: &str) -> Result<Vec<(&str, &str)>, KeyError> {
        let text = text.trim();
        if text.is_empty() || text == DEFAULT {
            return Ok(Vec::new());
        }
        let word = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_');
        text.split(',')
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .map(|part| match part.split_once('=') {
                Some((f, v)) if word(f.trim()) && word(v.trim()) => Ok((f.trim(), v.trim())),
                _ => Err(KeyError::NotPair(part.to_string())),
            })
            .collect()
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
        for (name, value) in key::parse(key)? {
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
        key::text(
            self.static_features()
                .zip(values)
                .map(|(f, &v)| (f.name.as_str(), f.values.get(v).map(String::as_str).unwrap_or(""))),
        )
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

/// The names naga gave each resource in a variant's GLSL and GLSL ES stages (the same in
/// both), for GL without explicit bindings. A linked program has one uniform block per
/// stage and resource (the frame's is `FrameUniforms_block_1Vertex` in the vertex stage and
/// `FrameUniforms_block_0Fragment` in the fragment stage): bind each to the resource's `gl`
/// binding point.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct StageNames {
    /// Fragment stage.
    pub fragment: GlStageNames,
    /// Vertex stage.
    pub vertex: GlStageNames,
}

/// One GL stage's resource names.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct GlStageNames {
    /// Uniform blocks: resource (`frame`, `material`, `draw`) to block name.
    #[serde(default)]
    pub blocks: BTreeMap<String, String>,
    /// Combined samplers: resource (`environment`, a material texture's name) to sampler
    /// uniform name. A driver drops a sampler the program does not read (its location is
    /// then -1), which an engine must tolerate.
    #[serde(default)]
    pub samplers: BTreeMap<String, String>,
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
    /// Source colour (WebGPU's `src`).
    Src,
    /// 1 - source colour.
    OneMinusSrc,
    /// Destination colour.
    Dst,
    /// 1 - destination colour.
    OneMinusDst,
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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

/// One pass of a variant: one draw of the mesh (instanced for shells) with this state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Pass {
    /// `null`: opaque (no blending).
    pub blend: Option<Blend>,
    /// What the colour output's alpha means for this pass (follows from `blend`).
    pub color_alpha: ColorAlpha,
    /// Face culling.
    pub cull: Cull,
    /// Depth test (the depth buffer is cleared to 1, the far plane).
    pub depth_compare: CompareFunction,
    /// Whether it writes depth.
    pub depth_write: bool,
    /// Instances drawn (shell layers; 1 for a plain pass).
    pub instances: u32,
    /// Name.
    pub name: String,
    /// Render queue (Unity's: 2000 geometry, 2450 alpha test, 3000 transparent); the draw
    /// order is [`QUEUE_OPAQUE_MAX`]'s.
    pub queue: i32,
    /// The value of `DrawUniforms.shell_count` for this pass's draw: 0 for a plain pass,
    /// the number of instances drawn for a shell pass (layer i is at (i + 1) / shell_count).
    /// An engine that draws fewer shells sets both to its count.
    pub shell_count: u32,
    /// Whether it is a shell pass (instanced layers).
    pub shells: bool,
}

/// What the fragment stage's alpha means for a pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "lowercase")]
pub enum ColorAlpha {
    /// No blending: alpha is written (the material's coverage) but nothing is composited.
    Opaque,
    /// Colour is not multiplied by alpha (the blend's colour source factor is `src-alpha`).
    Straight,
    /// Colour is already multiplied by alpha (or is added: the source factor is `one`).
    Premultiplied,
}

/// A depth comparison, as WebGPU's `GPUCompareFunction` (GL `GL_LEQUAL`, D3D
/// `D3D12_COMPARISON_FUNC_LESS_EQUAL`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "kebab-case")]
pub enum CompareFunction {
    /// Passes when the fragment's depth is at most the stored one (coplanar passes of one
    /// mesh, such as a base pass and its shells, all draw).
    LessEqual,
}

/// The resources a variant's module binds, by their names in [`Engine::resources`] and
/// [`Material::textures`]: a resource it does not bind need not be bound for its draws.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Uses {
    /// The draw uniforms.
    pub draw: bool,
    /// The environment map.
    pub environment: bool,
    /// The environment map's sampler.
    pub environment_sampler: bool,
    /// The frame uniforms.
    pub frame: bool,
    /// The material's uniform block.
    pub material: bool,
    /// The material's textures (each with its sampler), by name.
    pub textures: Vec<String>,
}

pub mod color;
pub mod interchange;
pub mod javascript;
pub mod params;
#[cfg(feature = "schema")]
pub mod reference;

/// The JSON Schema (draft 2020-12) of `manifest.json`, generated from these types.
#[cfg(feature = "schema")]
pub fn json_schema() -> schemars::Schema {
    schemars::schema_for!(Manifest)
}

/// The one text table of each of these enums: the manifest's spelling of every value (which
/// serde writes; a test checks the two agree), its `Display`, every value in order, and
/// the parser.
macro_rules! names {
    ($($ty:ident { $($v:ident => $n:literal),* $(,)? })*) => {$(
        impl $ty {
            /// Every value, in declaration order.
            pub const VALUES: &'static [$ty] = &[$($ty::$v),*];
            /// The manifest's spelling.
            pub fn name(self) -> &'static str {
                match self { $($ty::$v => $n),* }
            }
            /// The value spelled `s` ([`Self::name`]).
            pub fn from_name(s: &str) -> Option<$ty> {
                Self::VALUES.iter().copied().find(|v| v.name() == s)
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
    BlendFactor {
        Zero => "zero", One => "one", SrcAlpha => "src-alpha", OneMinusSrcAlpha => "one-minus-src-alpha",
        DstAlpha => "dst-alpha", OneMinusDstAlpha => "one-minus-dst-alpha", Src => "src", OneMinusSrc => "one-minus-src",
        Dst => "dst", OneMinusDst => "one-minus-dst",
    }
    BlendOp { Add => "add", Subtract => "subtract", ReverseSubtract => "reverse-subtract", Min => "min", Max => "max" }
    DepthRange { ZeroToOne => "0..1", MinusOneToOne => "-1..1" }
    Winding { Ccw => "ccw", Cw => "cw" }
    InjectedValue {
        FirstInstance => "first-instance", SamplerHeap => "sampler-heap",
        ComparisonSamplerHeap => "comparison-sampler-heap", SamplerIndexArray => "sampler-index-array",
    }
    Stages { Vertex => "vertex", Fragment => "fragment", Both => "both" }
    BindingKind { Uniform => "uniform", Texture2d => "texture_2d", Sampler => "sampler" }
    AddressMode { Repeat => "repeat", ClampToEdge => "clamp-to-edge", MirrorRepeat => "mirror-repeat" }
    FilterMode { Nearest => "nearest", Linear => "linear" }
    ColorEncoding { Linear => "linear" }
    ColorAlpha { Opaque => "opaque", Straight => "straight", Premultiplied => "premultiplied" }
    CompareFunction { LessEqual => "less-equal" }
    VertexFormat { Float32x2 => "float32x2", Float32x3 => "float32x3", Float32x4 => "float32x4" }
    SpirvOptimize { Performance => "performance", Size => "size" }
}

impl BlendFactor {
    /// The GL (and WebGL) constant of this factor.
    pub fn gl(self) -> &'static str {
        match self {
            BlendFactor::Zero => "GL_ZERO",
            BlendFactor::One => "GL_ONE",
            BlendFactor::SrcAlpha => "GL_SRC_ALPHA",
            BlendFactor::OneMinusSrcAlpha => "GL_ONE_MINUS_SRC_ALPHA",
            BlendFactor::DstAlpha => "GL_DST_ALPHA",
            BlendFactor::OneMinusDstAlpha => "GL_ONE_MINUS_DST_ALPHA",
            BlendFactor::Src => "GL_SRC_COLOR",
            BlendFactor::OneMinusSrc => "GL_ONE_MINUS_SRC_COLOR",
            BlendFactor::Dst => "GL_DST_COLOR",
            BlendFactor::OneMinusDst => "GL_ONE_MINUS_DST_COLOR",
        }
    }

    /// The D3D12 constant of this factor (D3D11's is `D3D11_BLEND_` with the same suffix).
    pub fn d3d(self) -> &'static str {
        match self {
            BlendFactor::Zero => "D3D12_BLEND_ZERO",
            BlendFactor::One => "D3D12_BLEND_ONE",
            BlendFactor::SrcAlpha => "D3D12_BLEND_SRC_ALPHA",
            BlendFactor::OneMinusSrcAlpha => "D3D12_BLEND_INV_SRC_ALPHA",
            BlendFactor::DstAlpha => "D3D12_BLEND_DEST_ALPHA",
            BlendFactor::OneMinusDstAlpha => "D3D12_BLEND_INV_DEST_ALPHA",
            BlendFactor::Src => "D3D12_BLEND_SRC_COLOR",
            BlendFactor::OneMinusSrc => "D3D12_BLEND_INV_SRC_COLOR",
            BlendFactor::Dst => "D3D12_BLEND_DEST_COLOR",
            BlendFactor::OneMinusDst => "D3D12_BLEND_INV_DEST_COLOR",
        }
    }
}

impl BlendOp {
    /// The GL (and WebGL) blend equation.
    pub fn gl(self) -> &'static str {
        match self {
            BlendOp::Add => "GL_FUNC_ADD",
            BlendOp::Subtract => "GL_FUNC_SUBTRACT",
            BlendOp::ReverseSubtract => "GL_FUNC_REVERSE_SUBTRACT",
            BlendOp::Min => "GL_MIN",
            BlendOp::Max => "GL_MAX",
        }
    }

    /// The D3D12 blend operation.
    pub fn d3d(self) -> &'static str {
        match self {
            BlendOp::Add => "D3D12_BLEND_OP_ADD",
            BlendOp::Subtract => "D3D12_BLEND_OP_SUBTRACT",
            BlendOp::ReverseSubtract => "D3D12_BLEND_OP_REV_SUBTRACT",
            BlendOp::Min => "D3D12_BLEND_OP_MIN",
            BlendOp::Max => "D3D12_BLEND_OP_MAX",
        }
    }
}

impl std::fmt::Display for ParamType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Why `manifest.json` could not be read ([`read_manifest`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReadError {
    /// Not JSON, or not a manifest of this format (the serde message, with line and column).
    Invalid(String),
    /// No `format_version`: not a weft manifest.
    NoVersion,
    /// A format this reader does not read: the library must be rebuilt with this weft.
    Version {
        /// The version the file has.
        found: i64,
    },
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Invalid(m) => f.write_str(m),
            ReadError::NoVersion => f.write_str("no `format_version`: not a weft manifest"),
            ReadError::Version { found } => write!(
                f,
                "format_version {found}; this reader reads version {FORMAT_VERSION} only (rebuild the library \
                 with this weft: `weft build`)"
            ),
        }
    }
}

impl std::error::Error for ReadError {}

/// Reads `manifest.json`'s text: the version first (so an old or newer library gets
/// [`ReadError::Version`], "rebuild it", not a field error), then the strict types (unknown
/// fields are refused). Every reader of manifests uses this.
pub fn read_manifest(text: &str) -> Result<Manifest, ReadError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| ReadError::Invalid(e.to_string()))?;
    match value.get("format_version") {
        None => return Err(ReadError::NoVersion),
        Some(v) if v.as_u64() == Some(u64::from(FORMAT_VERSION)) => {}
        Some(v) => return Err(ReadError::Version { found: v.as_i64().unwrap_or(-1) }),
    }
    // From the text, not the value: serde_json's messages then carry line and column.
    serde_json::from_str(text).map_err(|e| ReadError::Invalid(e.to_string()))
}

/// Picks the known name closest to `name`: the smallest edit distance (insertions,
/// deletions, substitutions and swaps of neighbours each count 1), at most a third of
/// `name`'s length (at least 1); ties go to the alphabetically first. The one "did you mean"
/// rule of the compiler, the runtime and (through the conformance vectors) weft.js.
pub fn did_you_mean<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = (name.chars().count() / 3).max(1);
    known
        .into_iter()
        .map(|k| (edit_distance(name, k), k))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, k)| (*d, *k))
        .map(|(_, k)| k)
}

/// Optimal string alignment distance: insertions, deletions, substitutions and swaps of
/// neighbours each cost 1 (`nosie` is one edit from `noise`).
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
}

/// Where one draw sorts ([`draw_order`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawKey {
    /// The pass's queue.
    pub queue: i32,
    /// Distance from the camera to the object's centre (world units).
    pub distance: f32,
    /// The object's index in the scene.
    pub object: usize,
    /// The pass's index in its variant's passes.
    pub pass: usize,
}

/// The order draws are made in: ascending queue; within a queue at or below
/// [`QUEUE_OPAQUE_MAX`] nearest first, above it farthest first; then by object and pass.
pub fn draw_order(a: &DrawKey, b: &DrawKey) -> std::cmp::Ordering {
    let by_distance = a.distance.partial_cmp(&b.distance).unwrap_or(std::cmp::Ordering::Equal);
    a.queue
        .cmp(&b.queue)
        .then(if a.queue > QUEUE_OPAQUE_MAX { by_distance.reverse() } else { by_distance })
        .then(a.object.cmp(&b.object))
        .then(a.pass.cmp(&b.pass))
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

    /// serde's spelling of every value of `T` is its entry in the text table.
    fn serde_is_the_table<T: Serialize + for<'de> Deserialize<'de> + PartialEq + std::fmt::Debug + Copy>(
        values: &[T],
        name: impl Fn(T) -> &'static str,
    ) {
        for &v in values {
            let text = serde_json::to_string(&v).expect("serialises");
            assert_eq!(text, format!("\"{}\"", name(v)), "{v:?}");
            assert_eq!(serde_json::from_str::<T>(&text).expect("reads back"), v);
        }
    }

    #[test]
    fn enums_use_the_manifest_spelling() {
        serde_is_the_table(Target::VALUES, Target::name);
        serde_is_the_table(ColorSpace::VALUES, ColorSpace::name);
        serde_is_the_table(Fallback::VALUES, Fallback::name);
        serde_is_the_table(TextureDimension::VALUES, TextureDimension::name);
        serde_is_the_table(FeatureMode::VALUES, FeatureMode::name);
        serde_is_the_table(Cull::VALUES, Cull::name);
        serde_is_the_table(BlendFactor::VALUES, BlendFactor::name);
        serde_is_the_table(BlendOp::VALUES, BlendOp::name);
        serde_is_the_table(DepthRange::VALUES, DepthRange::name);
        serde_is_the_table(Winding::VALUES, Winding::name);
        serde_is_the_table(InjectedValue::VALUES, InjectedValue::name);
        serde_is_the_table(Stages::VALUES, Stages::name);
        serde_is_the_table(BindingKind::VALUES, BindingKind::name);
        serde_is_the_table(AddressMode::VALUES, AddressMode::name);
        serde_is_the_table(FilterMode::VALUES, FilterMode::name);
        serde_is_the_table(ColorEncoding::VALUES, ColorEncoding::name);
        serde_is_the_table(ColorAlpha::VALUES, ColorAlpha::name);
        serde_is_the_table(CompareFunction::VALUES, CompareFunction::name);
        serde_is_the_table(VertexFormat::VALUES, VertexFormat::name);
        serde_is_the_table(SpirvOptimize::VALUES, SpirvOptimize::name);
        let types: Vec<ParamType> = ParamType::ALL.iter().map(|(_, t)| *t).collect();
        serde_is_the_table(&types, ParamType::name);
        // WebGPU's names for the colour factors (GPUBlendFactor), not GL's.
        for (f, webgpu) in [(BlendFactor::Src, "src"), (BlendFactor::OneMinusDst, "one-minus-dst")] {
            assert_eq!(f.name(), webgpu);
        }
        assert!(serde_json::from_str::<BlendFactor>("\"src-color\"").is_err());
        assert!(serde_json::from_str::<BlendFactor>("\"src_alpha\"").is_err());
        assert_eq!(BlendFactor::from_name("one-minus-src-alpha"), Some(BlendFactor::OneMinusSrcAlpha));
    }

    #[test]
    fn the_vertex_layout_is_packed_in_location_order() {
        let mut offset = 0;
        for (i, (_, location, format, at, _)) in VERTEX_ATTRIBUTES.iter().enumerate() {
            assert_eq!(*location as usize, i);
            assert_eq!(*at, offset);
            offset += 4 * format.components();
        }
        assert_eq!(offset, VERTEX_STRIDE);
    }

    #[test]
    fn manifests_of_another_version_are_refused_before_their_fields() {
        assert_eq!(read_manifest(r#"{"format_version": 2, "materials": "old"}"#), Err(ReadError::Version { found: 2 }));
        assert_eq!(read_manifest(r#"{"materials": []}"#), Err(ReadError::NoVersion));
        assert!(read_manifest(r#"{"format_version": 4"#).is_err());
        let e = read_manifest(r#"{"format_version": 4, "materials": []}"#).expect_err("incomplete");
        assert!(matches!(e, ReadError::Invalid(ref m) if m.contains("line 1")), "{e}");
        assert!(ReadError::Version { found: 1 }.to_string().contains("weft build"));
    }

    #[test]
    fn key_text_round_trips_and_refuses_what_is_not_a_pair() {
        assert_eq!(key::text([]), "default");
        assert_eq!(key::text([("control", "custom"), ("curve", "sin")]), "control=custom,curve=sin");
        assert_eq!(
            key::parse(" control = custom , curve=sin ").expect("a key"),
            [("control", "custom"), ("curve", "sin")]
        );
        assert_eq!(key::parse("default").expect("a key"), []);
        assert_eq!(key::parse("").expect("a key"), []);
        for bad in ["control", "control=", "=custom", "a=b=c", "con trol=x", "control=cus-tom"] {
            assert!(matches!(key::parse(bad), Err(KeyError::NotPair(_))), "{bad}");
        }
    }

    #[test]
    fn suggestions_allow_one_swap_and_small_typos() {
        assert_eq!(did_you_mean("nosie", ["noise", "normal"]), Some("noise"));
        assert_eq!(did_you_mean("stain", ["satin", "gauze"]), Some("satin"));
        assert_eq!(did_you_mean("velvet", ["satin", "gauze"]), None);
        assert_eq!(did_you_mean("ab", ["ac", "ab_"]), Some("ab_"));
    }

    #[test]
    fn transparent_draws_go_back_to_front_after_opaque_front_to_back() {
        let key = |queue, distance, object| DrawKey { queue, distance, object, pass: 0 };
        let mut draws = [key(3000, 1.0, 0), key(2000, 5.0, 1), key(3000, 4.0, 2), key(2000, 2.0, 3), key(2500, 9.0, 4)];
        draws.sort_by(draw_order);
        let objects: Vec<usize> = draws.iter().map(|d| d.object).collect();
        assert_eq!(objects, [3, 1, 4, 2, 0]);
    }
}
