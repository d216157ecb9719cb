//! Material files: TOML (serde, spans kept) -> a resolved [`Material`] with its `extends`
//! chain merged. Everything that can be checked without the DSL is checked here: types,
//! ranges, defaults inside ranges, feature values and constraints, render state.

mod interchange;
mod load;
mod merge;
pub(crate) mod schema;

pub use load::{file_kind, parse_raw, read_source_into, read_text_into, Loader};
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

// The model's enums are the contract's own (weft-interface), so the compiler and every
// engine read one definition: parameter types, colour spaces, fallbacks, texture
// dimensions, feature modes, blend factors and operations, cull modes.
pub use weft_interface::{BlendFactor, BlendOp, ColorSpace, Cull, Fallback, FeatureMode, ParamType, TextureDimension};

/// The value a parameter of type `t` has when its material gives none: white for a colour,
/// zero otherwise; one number per component.
pub(crate) fn default_value(t: ParamType) -> Vec<f64> {
    match t {
        ParamType::Color => vec![1.0; 4],
        t => vec![0.0; t.components()],
    }
}

#[derive(Clone, Debug)]
/// A material parameter: one member of the material's uniform block (std140, group 1, binding 0).
pub struct Param {
    /// Its name (`param.NAME` in the DSL).
    pub name: String,
    /// Its type.
    pub ty: ParamType,
    /// One number per component (bool: 0 or 1).
    pub default: Vec<f64>,
    /// Inclusive, per component.
    pub range: Option<[f64; 2]>,
    /// What a user interface shows (defaults to the name).
    pub label: String,
    /// Its description.
    pub doc: String,
    /// The panel group a user interface puts it in.
    pub group: String,
    /// The unit shown beside the value (`mm`, `deg`), if any.
    pub unit: Option<String>,
    /// Where the material file declares it.
    pub span: Span,
}

#[derive(Clone, Debug)]
/// A material texture: a texture and its sampler in group 1 ([`crate::Target`]-specific slots in the manifest).
pub struct Texture {
    /// Its name (`texture.NAME` in the DSL).
    pub name: String,
    /// 2D or cube.
    pub dim: TextureDimension,
    /// How its texels are encoded (sRGB colour or linear data).
    pub color: ColorSpace,
    /// What it samples when nothing is bound.
    pub fallback: Fallback,
    /// Binding this texture selects `feature = value`.
    pub feature: Option<(usize, usize)>,
    /// What a user interface shows (defaults to the name).
    pub label: String,
    /// Its description.
    pub doc: String,
    /// The panel group a user interface puts it in.
    pub group: String,
    /// Where the material file declares it.
    pub span: Span,
}

/// `feature = value`, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Condition {
    /// Index into [`Material::features`].
    pub feature: usize,
    /// Index into that feature's [`Feature::values`].
    pub value: usize,
    /// Where the condition is written.
    pub span: Span,
}

#[derive(Clone, Debug)]
/// A feature: a named choice among values, static (one variant per value) or dynamic.
pub struct Feature {
    /// Its name (`feature.NAME` in the DSL).
    pub name: String,
    /// Its values, in declaration order (`off`, `on` for a toggle).
    pub values: Vec<String>,
    /// Index of the default value.
    pub default: usize,
    /// Compiled into variants, or branched on at run time.
    pub mode: FeatureMode,
    /// Declared as `[false, true]`: values are `off`/`on` and `feature.NAME` is a bool.
    pub toggle: bool,
    /// What a user interface shows (defaults to the name).
    pub label: String,
    /// Its description.
    pub doc: String,
    /// The panel group a user interface puts it in.
    pub group: String,
    /// (value, condition): when this feature has `value`, `condition` must hold.
    pub requires: Vec<(usize, Condition)>,
    /// (value, condition): when this feature has `value`, `condition` must not hold.
    pub excludes: Vec<(usize, Condition)>,
    /// Render state applied by variants that have this value.
    pub state: Vec<(usize, StateOverride)>,
    /// Where the material file declares it.
    pub span: Span,
}

impl Feature {
    /// Index of the value named `value` (`true`/`false` also name a toggle's `on`/`off`).
    pub fn value_index(&self, value: &str) -> Option<usize> {
        let v = match (self.toggle, value) {
            (true, "true") => "on",
            (true, "false") => "off",
            _ => value,
        };
        self.values.iter().position(|x| x == v)
    }
}

/// Colour blending. `None` in [`RenderState::blend`] means opaque.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blend {
    /// Factor of the fragment's colour.
    pub src: BlendFactor,
    /// Factor of the colour already in the target.
    pub dst: BlendFactor,
    /// How the two are combined.
    pub op: BlendOp,
}

/// Fixed-function state of a pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderState {
    /// Unity-style queue: 2000 geometry, 2450 alpha test, 3000 transparent.
    pub queue: i32,
    /// Colour blending; `None` is opaque.
    pub blend: Option<Blend>,
    /// Whether the pass writes depth.
    pub depth_write: bool,
    /// Which faces are culled (counter-clockwise front faces in the WebGPU convention).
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
    /// Sets [`RenderState::queue`].
    pub queue: Option<i32>,
    /// Sets [`RenderState::blend`] (`Some(None)`: opaque).
    pub blend: Option<Option<Blend>>,
    /// Sets [`RenderState::depth_write`].
    pub depth_write: Option<bool>,
    /// Sets [`RenderState::cull`].
    pub cull: Option<Cull>,
}

impl StateOverride {
    /// Writes the fields this override sets into `state`.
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
/// One pass of a multi-pass material, drawn in declaration order.
pub struct Pass {
    /// Its name (in the manifest).
    pub name: String,
    /// Instances per draw. A pass with more than one is a shell pass: the vertex stage
    /// reads its layer in (0, 1] from the instance index.
    pub instances: u32,
    /// Render state this pass sets over the material's.
    pub state: StateOverride,
    /// Where the material file declares it.
    pub span: Span,
}

/// One `[code]` entry: DSL source and where byte 0 of it lies in the global span space.
#[derive(Clone, Debug)]
pub struct CodeChunk {
    /// The material that wrote it.
    pub material: String,
    /// The key under `[code]`, reported as the hook in diagnostics.
    pub hook: String,
    /// The DSL source.
    pub text: String,
    /// Global offset of byte 0 of `text` in the [`SourceMap`].
    pub base: u32,
}

/// A material with its `extends` chain merged: parents' items first, in declaration order.
#[derive(Clone, Debug)]
pub struct Material {
    /// Its name: a DSL identifier, unique in a library (it names the output folder).
    pub name: String,
    /// Its description.
    pub doc: String,
    /// The file it was loaded from (`weft:NAME` for a built-in).
    pub path: PathBuf,
    /// That file in the [`SourceMap`].
    pub file: FileId,
    /// This material, then its parents, nearest first.
    pub chain: Vec<String>,
    /// The files of `chain`, in the same order.
    pub files: Vec<FileId>,
    /// Parameters, parents' first.
    pub params: Vec<Param>,
    /// Textures, parents' first; texture i binds at 1 + 2i.
    pub textures: Vec<Texture>,
    /// Features, parents' first.
    pub features: Vec<Feature>,
    /// Render state of its passes before features and passes override it.
    pub state: RenderState,
    /// Passes in draw order; empty means one `forward` pass.
    pub passes: Vec<Pass>,
    /// `[variants] build` patterns (text, span); empty means "every variant".
    pub filter: Vec<(String, Span)>,
    /// Every `[code]` chunk of the chain, parents' first.
    pub code: Vec<CodeChunk>,
    /// Where its `name` is written.
    pub name_span: Span,
    /// The user-interface groups its parents' features, params and textures use.
    pub inherited_groups: Vec<String>,
    /// How it maps to glTF 2.0 and OpenPBR: its chain's `[[gltf]]` and `[[openpbr]]` rows.
    pub interchange: weft_interface::interchange::Interchange,
    /// The span of its own file's whole text (not its parents').
    pub own_file: Span,
}

impl Material {
    /// Whether `span` lies in the material's own file (not a parent's).
    pub fn own_span(&self, span: Span) -> bool {
        !span.is_none() && self.own_file.start <= span.start && span.end <= self.own_file.end
    }
}

impl Material {
    /// The non-empty groups of its features, params and textures, in order of first
    /// appearance.
    pub fn groups(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        let all = self.features.iter().map(|f| &f.group);
        for g in all.chain(self.params.iter().map(|p| &p.group)).chain(self.textures.iter().map(|t| &t.group)) {
            if !g.is_empty() && !out.contains(g) {
                out.push(g.clone());
            }
        }
        out
    }

    /// [`Material::groups`] in the order a user interface shows them: the groups this
    /// material introduces first (its own controls, where the user looks), then the ones it
    /// inherits (the Standard's).
    pub fn display_groups(&self) -> Vec<String> {
        let (inherited, own): (Vec<String>, Vec<String>) =
            self.groups().into_iter().partition(|g| self.inherited_groups.contains(g));
        own.into_iter().chain(inherited).collect()
    }

    /// Index of the feature named `name`.
    pub fn feature(&self, name: &str) -> Option<usize> {
        self.features.iter().position(|f| f.name == name)
    }
    /// Index of the parameter named `name`.
    pub fn param(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }
    /// Index of the texture named `name`.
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

    #[test]
    fn a_colour_default_may_be_written_as_srgb() {
        let param = |default: &str| {
            let text = format!("[material]\nname = \"a\"\n[params.tint]\ntype = \"color\"\ndefault = {default}\n");
            let mut sm = SourceMap::new();
            let f = sm.add("a.toml", text);
            let m = Loader::new(&mut sm).load_file(f, Path::new("a.toml"), &mut Vec::new()).expect("loads");
            m.params[0].default.clone()
        };
        // 0x80 = 128/255 sRGB is 0.2158605 linear; alpha is not encoded.
        let grey = param("\"#80808040\"");
        assert!(grey[..3].iter().all(|c| (c - 0.215_860_5).abs() < 1e-6), "{grey:?}");
        assert!((grey[3] - 64.0 / 255.0).abs() < 1e-6, "{grey:?}");
        assert_eq!(param("\"srgb(1, 0, 1)\""), vec![1.0, 0.0, 1.0, 1.0]);
        assert_eq!(param("[0.5, 0.25, 0.125]"), vec![0.5, 0.25, 0.125, 1.0], "numbers stay linear");
    }
}
