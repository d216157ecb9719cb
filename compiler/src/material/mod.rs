//! Material files: TOML (serde, spans kept) -> a resolved [`Material`] with its `extends`
//! chain merged. Everything that can be checked without the DSL is checked here: types,
//! ranges, defaults inside ranges, feature values and constraints, render state.

mod load;
mod merge;
pub mod schema;

pub use load::{file_kind, parse_raw, read_source_into, Loader};
pub use merge::{is_identifier, parse_condition};
use merge::{span_of, Cx};

use crate::diag::{suggest, Code, Diagnostic, FileId, SourceMap, Span};
use schema::*;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// Largest material file accepted, in bytes.
pub const MAX_FILE_BYTES: usize = 1 << 20;
/// Longest `extends` chain.
pub const MAX_EXTENDS_DEPTH: usize = 16;

/// The materials that ship inside the compiler, referenced as `extends = "weft:NAME"`.
pub const BUILTINS: &[(&str, &str)] = &[("standard", include_str!("../../stdlib/standard.toml"))];

/// The type of a material parameter. All live in the material's uniform block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamType {
    F32,
    Vec2,
    Vec3,
    Vec4,
    /// Linear RGBA colour, stored as a vec4.
    Color,
    I32,
    U32,
    /// Stored as a u32 (0 or 1) in the uniform block.
    Bool,
}

impl ParamType {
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

    pub fn name(self) -> &'static str {
        ParamType::ALL.iter().find(|(_, t)| *t == self).map(|(n, _)| *n).unwrap_or("?")
    }

    /// Number of scalar components.
    pub fn components(self) -> usize {
        match self {
            ParamType::Vec2 => 2,
            ParamType::Vec3 => 3,
            ParamType::Vec4 | ParamType::Color => 4,
            _ => 1,
        }
    }

    fn default_value(self) -> Vec<f64> {
        match self {
            ParamType::Color => vec![1.0; 4],
            t => vec![0.0; t.components()],
        }
    }
}

#[derive(Clone, Debug)]
pub struct Param {
    pub name: String,
    pub ty: ParamType,
    /// One number per component (bool: 0 or 1).
    pub default: Vec<f64>,
    /// Inclusive, per component.
    pub range: Option<[f64; 2]>,
    pub label: String,
    pub doc: String,
    pub group: String,
    pub unit: Option<String>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorSpace {
    /// Colour data: the runtime uses an sRGB format, so samples come back linear.
    Srgb,
    /// Data (normals, masks, offsets): never sRGB-decoded.
    Linear,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fallback {
    White,
    Black,
    Grey,
    /// (0.5, 0.5, 1.0, 1.0): a flat tangent-space normal.
    Normal,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureDim {
    D2,
    Cube,
}

#[derive(Clone, Debug)]
pub struct Texture {
    pub name: String,
    pub dim: TextureDim,
    pub color: ColorSpace,
    pub fallback: Fallback,
    /// Binding this texture selects `feature = value`.
    pub feature: Option<(usize, usize)>,
    pub label: String,
    pub doc: String,
    pub group: String,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeatureMode {
    /// One variant per value; code under a disabled value is never built.
    Static,
    /// One code path that branches at run time on a u32 in the uniform block.
    Dynamic,
}

/// `feature = value`, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Condition {
    pub feature: usize,
    pub value: usize,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Feature {
    pub name: String,
    pub values: Vec<String>,
    pub default: usize,
    pub mode: FeatureMode,
    /// Declared as `[false, true]`: values are `off`/`on` and `feature.NAME` is a bool.
    pub toggle: bool,
    pub label: String,
    pub doc: String,
    pub group: String,
    /// (value, condition): when this feature has `value`, `condition` must hold.
    pub requires: Vec<(usize, Condition)>,
    /// (value, condition): when this feature has `value`, `condition` must not hold.
    pub excludes: Vec<(usize, Condition)>,
    /// Render state applied by variants that have this value.
    pub state: Vec<(usize, StateOverride)>,
    pub span: Span,
}

impl Feature {
    pub fn value_index(&self, value: &str) -> Option<usize> {
        let v = match (self.toggle, value) {
            (true, "true") => "on",
            (true, "false") => "off",
            _ => value,
        };
        self.values.iter().position(|x| x == v)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    Zero,
    One,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendOp {
    Add,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

/// Colour blending. `None` in [`RenderState::blend`] means opaque.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blend {
    pub src: BlendFactor,
    pub dst: BlendFactor,
    pub op: BlendOp,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cull {
    Back,
    Front,
    None,
}

/// Fixed-function state of a pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderState {
    /// Unity-style queue: 2000 geometry, 2450 alpha test, 3000 transparent.
    pub queue: i32,
    pub blend: Option<Blend>,
    pub depth_write: bool,
    pub cull: Cull,
}

impl Default for RenderState {
    fn default() -> Self {
        RenderState { queue: 2000, blend: None, depth_write: true, cull: Cull::Back }
    }
}

/// Render state fields that a feature value or a pass sets; unset fields are inherited.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StateOverride {
    pub queue: Option<i32>,
    pub blend: Option<Option<Blend>>,
    pub depth_write: Option<bool>,
    pub cull: Option<Cull>,
}

impl StateOverride {
    pub fn apply(&self, state: &mut RenderState) {
        if let Some(q) = self.queue {
            state.queue = q;
        }
        if let Some(b) = self.blend {
            state.blend = b;
        }
        if let Some(d) = self.depth_write {
            state.depth_write = d;
        }
        if let Some(c) = self.cull {
            state.cull = c;
        }
    }
}

#[derive(Clone, Debug)]
pub struct Pass {
    pub name: String,
    /// Instances per draw. A pass with more than one is a shell pass: the vertex stage
    /// reads its layer in (0, 1] from the instance index.
    pub instances: u32,
    pub state: StateOverride,
    pub span: Span,
}

/// One `[code]` entry: DSL source and where byte 0 of it lies in the global span space.
#[derive(Clone, Debug)]
pub struct CodeChunk {
    /// The material that wrote it.
    pub material: String,
    /// The key under `[code]`, reported as the hook in diagnostics.
    pub hook: String,
    pub text: String,
    pub base: u32,
}

/// A material with its `extends` chain merged: parents' items first, in declaration order.
#[derive(Clone, Debug)]
pub struct Material {
    pub name: String,
    pub doc: String,
    pub path: PathBuf,
    pub file: FileId,
    /// This material, then its parents, nearest first.
    pub chain: Vec<String>,
    /// The files of `chain`, in the same order.
    pub files: Vec<FileId>,
    pub params: Vec<Param>,
    pub textures: Vec<Texture>,
    pub features: Vec<Feature>,
    pub state: RenderState,
    pub passes: Vec<Pass>,
    /// `[variants] build` patterns (text, span); empty means "every variant".
    pub filter: Vec<(String, Span)>,
    pub code: Vec<CodeChunk>,
    pub name_span: Span,
}

impl Material {
    pub fn feature(&self, name: &str) -> Option<usize> {
        self.features.iter().position(|f| f.name == name)
    }
    pub fn param(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }
    pub fn texture(&self, name: &str) -> Option<usize> {
        self.textures.iter().position(|t| t.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn spans_of_keys_and_code() {
        let text = "[material]\nname = \"a\"\n[params.denier]\ntype = \"f32\"\ndefault = 60.0\nrange = [1.0, 200.0]\n[code]\nsurface = '''\nfn f() {}\n'''\n";
        let mut sm = SourceMap::new();
        let f = sm.add("a.toml", text);
        let raw = parse_raw(&sm, f).unwrap();
        let (k, _) = raw.params.iter().next().unwrap();
        assert_eq!(&text[k.span()], "denier");
        let mut loader = Loader::new(&mut sm);
        let m = loader.load_file(f, Path::new("a.toml"), &mut Vec::new()).unwrap();
        let c = &m.code[0];
        let local = (c.base - sm.base(f)) as usize;
        assert_eq!(&text[local..local + 9], "fn f() {}");
    }
}
