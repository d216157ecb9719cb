//! How a material maps to glTF 2.0 and to OpenPBR: the rows a material file declares in
//! `[[gltf]]` and `[[openpbr]]` (its parents' first), as the manifest carries them, the
//! catalogue of glTF fields and OpenPBR inputs they may name, and the small expression
//! language of export-only rows. The compiler checks a declaration against these tables;
//! the runtime's glTF import and export and its MaterialX writer apply the rows, knowing no
//! material by name.
//!
//! A row's `field` is a glTF material's JSON path (`pbrMetallicRoughness.roughnessFactor`,
//! `extensions.KHR_materials_sheen.sheenColorFactor`, a texture-info object such as
//! `normalTexture`) or an OpenPBR input name (`fuzz_color`).

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A material's interchange declaration.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(deny_unknown_fields)]
pub struct Interchange {
    /// glTF 2.0 rows: import and export.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub gltf: Vec<Mapping>,
    /// OpenPBR Surface rows: export only.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub openpbr: Vec<Mapping>,
    /// Where the material's own file declares no row: the params and features it declares
    /// itself (not its parents') that no row reads, which an export names in one warning.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unmapped: Vec<String>,
}

impl Interchange {
    /// Whether it has no row.
    pub fn is_empty(&self) -> bool {
        self.gltf.is_empty() && self.openpbr.is_empty()
    }
}

/// One row of a declaration. A child's row replaces its parent's row for the same field
/// and direction; notes add up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Mapping {
    /// `field = param * scale + offset` on export, `param = (field - offset) / scale` on
    /// import (clamped into the param's range, with a warning; wrapped into it when
    /// `periodic`). A `vec4`/`color` param meets a 3-number field by its first three
    /// components (alpha 1 on import).
    Param {
        /// The glTF path or OpenPBR input.
        field: String,
        /// Also read on import (false: export only).
        import: bool,
        /// The offset.
        offset: f64,
        /// The weft parameter.
        param: String,
        /// An angle: imported values wrap into the param's range instead of clamping.
        periodic: bool,
        /// The scale (unit conversions folded in: degrees to radians, nanometres to
        /// micrometres).
        scale: f64,
        /// An HDR colour: on export `field` gets the colour divided by its peak and
        /// `strength` (a glTF path or OpenPBR input) the peak, where the peak passes 1; on
        /// import the colour is `field * strength`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        strength: Option<String>,
        /// Components of the param (`rgb`, `a`, `xy`): the field holds only these.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        swizzle: Option<String>,
        /// Conditions on static features (`feature=value`, `feature!=value`), all of
        /// which must hold for the row to apply (on import, after the feature rows).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        when: Vec<String>,
    },
    /// Export only: `field` = an [`Expr`] over the material's params.
    Expr {
        /// The expression's text.
        expr: String,
        /// The glTF path or OpenPBR input.
        field: String,
        /// As [`Mapping::Param`]'s.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        when: Vec<String>,
    },
    /// Export only: `field` is this JSON value.
    Constant {
        /// The glTF path or OpenPBR input.
        field: String,
        /// Its value.
        value: serde_json::Value,
        /// As [`Mapping::Param`]'s.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        when: Vec<String>,
    },
    /// A static feature. With `values` (weft value to glTF string): the field's string, both
    /// ways. Without: on import the feature takes `present` when the field is there (an
    /// object) or differs from glTF's default (a value); on export nothing is written
    /// but the object the other rows fill.
    Feature {
        /// The feature.
        feature: String,
        /// The glTF path.
        field: String,
        /// The value a present field selects.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        present: Option<String>,
        /// Weft value to glTF string (several may share one string: the first is read).
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        values: Vec<[String; 2]>,
    },
    /// Import only: a glTF texture-info object onto a texture slot (which selects its
    /// feature, as binding it does).
    Texture {
        /// How glTF's texels become the slot's.
        bake: Bake,
        /// The glTF texture-info path.
        field: String,
        /// Params set to these values when the texture is bound.
        #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
        set: BTreeMap<String, f64>,
        /// The slot.
        texture: String,
        /// A `vec4` param that gets the texture's `KHR_texture_transform` (xy scale, zw
        /// offset, Unity's `_ST`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        transform: Option<String>,
    },
    /// Export only: a sentence for what the form does not carry.
    Note {
        /// The sentence.
        text: String,
        /// As [`Mapping::Param`]'s.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        when: Vec<String>,
    },
}

impl Mapping {
    /// The glTF path or OpenPBR input the row writes or reads (none for a note).
    pub fn field(&self) -> Option<&str> {
        match self {
            Mapping::Param { field, .. }
            | Mapping::Expr { field, .. }
            | Mapping::Constant { field, .. }
            | Mapping::Feature { field, .. }
            | Mapping::Texture { field, .. } => Some(field),
            Mapping::Note { .. } => None,
        }
    }

    /// Its conditions.
    pub fn when(&self) -> &[String] {
        match self {
            Mapping::Param { when, .. }
            | Mapping::Expr { when, .. }
            | Mapping::Constant { when, .. }
            | Mapping::Note { when, .. } => when,
            Mapping::Feature { .. } | Mapping::Texture { .. } => &[],
        }
    }

    /// Whether the row is read on import.
    pub fn imports(&self) -> bool {
        match self {
            Mapping::Param { import, .. } => *import,
            Mapping::Feature { .. } | Mapping::Texture { .. } => true,
            _ => false,
        }
    }

    /// Whether the row is applied on export.
    pub fn exports(&self) -> bool {
        !matches!(self, Mapping::Texture { .. })
    }
}

/// How a glTF texture's texels become a weft texture's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "schema", derive(schemars::JsonSchema))]
#[serde(rename_all = "snake_case")]
pub enum Bake {
    /// As they are.
    None,
    /// glTF metallic-roughness (G roughness, B metallic) times the material's factors ->
    /// weft's metallic-gloss map (R metallic, A smoothness).
    MetallicRoughness,
    /// glTF occlusion (R) -> weft's occlusion map (G).
    Occlusion,
}

impl Bake {
    /// Every bake, with the material file's spelling.
    pub const VALUES: &'static [(&'static str, Bake)] =
        &[("none", Bake::None), ("metallic_roughness", Bake::MetallicRoughness), ("occlusion", Bake::Occlusion)];
}

/// What a glTF field or OpenPBR input holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FieldType {
    /// `n` numbers (1: a number).
    Numbers(usize),
    /// A string, one of these.
    Choice(&'static [&'static str]),
    /// A boolean.
    Bool,
    /// A texture-info object (`{"index": i, "texCoord": n, "extensions": ...}`).
    Texture,
    /// An extension object.
    Object,
}

/// One glTF material field or OpenPBR input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Field {
    /// Its path or name.
    pub path: &'static str,
    /// What it holds.
    pub ty: FieldType,
    /// Its default, per component (none for objects, strings and booleans).
    pub default: &'static [f64],
    /// The range the format allows, inclusive.
    pub range: [f64; 2],
    /// Its unit, where it has one (`radians`, `nm`, `um`).
    pub unit: Option<&'static str>,
}

const fn numbers(path: &'static str, default: &'static [f64], range: [f64; 2]) -> Field {
    Field { path, ty: FieldType::Numbers(default.len()), default, range, unit: None }
}

const fn object(path: &'static str, ty: FieldType) -> Field {
    Field { path, ty, default: &[], range: [0.0, 0.0], unit: None }
}

const UNIT: [f64; 2] = [0.0, 1.0];
const ANY: [f64; 2] = [f64::MIN, f64::MAX];
const POSITIVE: [f64; 2] = [0.0, f64::MAX];

/// The glTF 2.0 material fields a row may name: core metallic-roughness and the KHR
/// material extensions weft reads, with the specification's defaults and ranges.
pub const GLTF_FIELDS: &[Field] = &[
    numbers("pbrMetallicRoughness.baseColorFactor", &[1.0; 4], UNIT),
    numbers("pbrMetallicRoughness.metallicFactor", &[1.0], UNIT),
    numbers("pbrMetallicRoughness.roughnessFactor", &[1.0], UNIT),
    object("pbrMetallicRoughness.baseColorTexture", FieldType::Texture),
    object("pbrMetallicRoughness.metallicRoughnessTexture", FieldType::Texture),
    object("normalTexture", FieldType::Texture),
    numbers("normalTexture.scale", &[1.0], ANY),
    object("occlusionTexture", FieldType::Texture),
    numbers("occlusionTexture.strength", &[1.0], UNIT),
    object("emissiveTexture", FieldType::Texture),
    numbers("emissiveFactor", &[0.0; 3], UNIT),
    object("alphaMode", FieldType::Choice(&["OPAQUE", "MASK", "BLEND"])),
    numbers("alphaCutoff", &[0.5], POSITIVE),
    object("doubleSided", FieldType::Bool),
    object("extensions.KHR_materials_emissive_strength", FieldType::Object),
    numbers("extensions.KHR_materials_emissive_strength.emissiveStrength", &[1.0], POSITIVE),
    object("extensions.KHR_materials_sheen", FieldType::Object),
    numbers("extensions.KHR_materials_sheen.sheenColorFactor", &[0.0; 3], UNIT),
    object("extensions.KHR_materials_sheen.sheenColorTexture", FieldType::Texture),
    numbers("extensions.KHR_materials_sheen.sheenRoughnessFactor", &[0.0], UNIT),
    object("extensions.KHR_materials_sheen.sheenRoughnessTexture", FieldType::Texture),
    object("extensions.KHR_materials_anisotropy", FieldType::Object),
    numbers("extensions.KHR_materials_anisotropy.anisotropyStrength", &[0.0], UNIT),
    Field { unit: Some("radians"), ..numbers("extensions.KHR_materials_anisotropy.anisotropyRotation", &[0.0], ANY) },
    object("extensions.KHR_materials_anisotropy.anisotropyTexture", FieldType::Texture),
    object("extensions.KHR_materials_iridescence", FieldType::Object),
    numbers("extensions.KHR_materials_iridescence.iridescenceFactor", &[0.0], UNIT),
    object("extensions.KHR_materials_iridescence.iridescenceTexture", FieldType::Texture),
    numbers("extensions.KHR_materials_iridescence.iridescenceIor", &[1.3], [1.0, f64::MAX]),
    Field {
        unit: Some("nm"),
        ..numbers("extensions.KHR_materials_iridescence.iridescenceThicknessMinimum", &[100.0], POSITIVE)
    },
    Field {
        unit: Some("nm"),
        ..numbers("extensions.KHR_materials_iridescence.iridescenceThicknessMaximum", &[400.0], POSITIVE)
    },
    object("extensions.KHR_materials_iridescence.iridescenceThicknessTexture", FieldType::Texture),
];

/// The OpenPBR Surface inputs (MaterialX 1.39's `open_pbr_surface`) a row may name, with
/// their defaults and ranges. A colour is `Numbers(3)`.
pub const OPENPBR_INPUTS: &[Field] = &[
    numbers("base_weight", &[1.0], UNIT),
    numbers("base_color", &[0.8; 3], UNIT),
    numbers("base_metalness", &[0.0], UNIT),
    numbers("base_diffuse_roughness", &[0.0], UNIT),
    numbers("specular_weight", &[1.0], POSITIVE),
    numbers("specular_color", &[1.0; 3], UNIT),
    numbers("specular_roughness", &[0.3], UNIT),
    numbers("specular_ior", &[1.5], [1.0, f64::MAX]),
    numbers("specular_roughness_anisotropy", &[0.0], UNIT),
    numbers("transmission_weight", &[0.0], UNIT),
    numbers("coat_weight", &[0.0], UNIT),
    numbers("coat_color", &[1.0; 3], UNIT),
    numbers("coat_roughness", &[0.0], UNIT),
    numbers("fuzz_weight", &[0.0], UNIT),
    numbers("fuzz_color", &[1.0; 3], UNIT),
    numbers("fuzz_roughness", &[0.5], UNIT),
    Field { unit: Some("um"), ..numbers("thin_film_thickness", &[0.5], POSITIVE) },
    numbers("thin_film_weight", &[0.0], UNIT),
    numbers("thin_film_ior", &[1.4], [1.0, f64::MAX]),
    numbers("emission_luminance", &[0.0], POSITIVE),
    numbers("emission_color", &[1.0; 3], UNIT),
    numbers("geometry_opacity", &[1.0], UNIT),
    object("geometry_thin_walled", FieldType::Bool),
];

/// The catalogue as Markdown: one table of the glTF fields and one of the OpenPBR inputs a
/// row may name, with type, default, range and unit (`docs/manifest.md` and `weft show
/// interchange` print it).
pub fn catalogue_markdown() -> String {
    let mut out = String::new();
    for (title, table) in [("glTF 2.0 material fields", GLTF_FIELDS), ("OpenPBR Surface inputs", OPENPBR_INPUTS)] {
        out.push_str(&format!("#### {title}\n\n| field | holds | default | range | unit |\n|---|---|---|---|---|\n"));
        for f in table {
            let holds = match f.ty {
                FieldType::Numbers(1) => "a number".to_string(),
                FieldType::Numbers(n) => format!("{n} numbers"),
                FieldType::Choice(c) => {
                    format!("one of {}", c.iter().map(|x| format!("`{x}`")).collect::<Vec<_>>().join(", "))
                }
                FieldType::Bool => "a boolean".into(),
                FieldType::Texture => "a texture-info object".into(),
                FieldType::Object => "an extension object".into(),
            };
            // Unbounded ends print as `...`.
            let show = |x: f64| if x.abs() == f64::MAX { "...".to_string() } else { format!("{x}") };
            let default = match f.default {
                [] => String::new(),
                [x] => show(*x),
                v => format!("[{}]", v.iter().map(|x| show(*x)).collect::<Vec<_>>().join(", ")),
            };
            let range = match f.ty {
                FieldType::Numbers(_) => format!("[{}, {}]", show(f.range[0]), show(f.range[1])),
                _ => String::new(),
            };
            out.push_str(&format!("| `{}` | {holds} | {default} | {range} | {} |\n", f.path, f.unit.unwrap_or("")));
        }
        out.push('\n');
    }
    out
}

/// The glTF field or OpenPBR input `path` of `table`.
pub fn field(table: &[Field], path: &str) -> Option<Field> {
    table.iter().find(|f| f.path == path).copied()
}

/// The extension object (`extensions.KHR_x`) or texture-info object a glTF path lies in,
/// when it lies in one: the field is only read where that object is written.
pub fn gltf_container(path: &str) -> Option<&'static str> {
    GLTF_FIELDS
        .iter()
        .filter(|f| matches!(f.ty, FieldType::Object | FieldType::Texture) && f.path != path)
        .find(|f| path.strip_prefix(f.path).is_some_and(|rest| rest.starts_with('.')))
        .map(|f| f.path)
}

/// The extensions [`GLTF_FIELDS`] name, in order.
pub fn gltf_extensions() -> Vec<&'static str> {
    let mut out: Vec<&str> = Vec::new();
    for f in GLTF_FIELDS {
        if let Some(e) = f.path.strip_prefix("extensions.").and_then(|p| p.split('.').next()) {
            if !out.contains(&e) {
                out.push(e);
            }
        }
    }
    out
}

/// How many units of `to` one `from` is, for the units a param and a field may carry
/// (`degrees`/`radians`, `nm`/`um`/`mm`); `None` where they do not convert.
pub fn unit_scale(from: &str, to: &str) -> Option<f64> {
    const UNITS: &[(&str, f64)] =
        &[("radians", 1.0), ("degrees", std::f64::consts::PI / 180.0), ("nm", 1e-9), ("um", 1e-6), ("mm", 1e-3)];
    let angle = |u: &str| matches!(u, "radians" | "degrees");
    let of = |u: &str| UNITS.iter().find(|(n, _)| *n == u).map(|(_, s)| *s);
    if from == to {
        return Some(1.0);
    }
    if angle(from) != angle(to) {
        return None;
    }
    Some(of(from)? / of(to)?)
}

/// A parsed export expression: numbers, param names (with a swizzle: `color.a`,
/// `color.rgb`), `+ - * /`, unary minus, parentheses and the functions `min`, `max`,
/// `clamp`, `abs`, `mean` (of its arguments) and `vec` (its arguments' components, in
/// order). Values are 1 to 4 numbers; a single number meets a vector component-wise.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number.
    Number(f64),
    /// A param, with the components taken (`None`: all).
    Param(String, Option<String>),
    /// `-x`.
    Neg(Box<Expr>),
    /// `a op b`, op one of `+ - * /`.
    Binary(char, Box<Expr>, Box<Expr>),
    /// A function call.
    Call(String, Vec<Expr>),
}

/// An expression error: the byte offset in the text and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct ExprError {
    /// Byte offset into the expression's text.
    pub at: usize,
    /// The message.
    pub message: String,
}

const FUNCTIONS: &[(&str, usize, usize)] =
    &[("min", 2, 2), ("max", 2, 2), ("clamp", 3, 3), ("abs", 1, 1), ("mean", 1, 8), ("vec", 1, 4)];

/// The deepest an expression may nest (parentheses, calls, unary minus): the parser recurses.
pub const MAX_EXPR_DEPTH: usize = 32;

struct Parser<'a> {
    text: &'a str,
    at: usize,
    depth: usize,
}

impl Parser<'_> {
    fn skip(&mut self) {
        while self.text[self.at..].starts_with(' ') {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip();
        self.text[self.at..].chars().next()
    }

    fn error<T>(&self, message: impl Into<String>) -> Result<T, ExprError> {
        Err(ExprError { at: self.at, message: message.into() })
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.at += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> Result<Expr, ExprError> {
        let mut left = self.product()?;
        while let Some(op @ ('+' | '-')) = self.peek() {
            self.at += 1;
            left = Expr::Binary(op, Box::new(left), Box::new(self.product()?));
        }
        Ok(left)
    }

    fn product(&mut self) -> Result<Expr, ExprError> {
        let mut left = self.unary()?;
        while let Some(op @ ('*' | '/')) = self.peek() {
            self.at += 1;
            left = Expr::Binary(op, Box::new(left), Box::new(self.unary()?));
        }
        Ok(left)
    }

    fn unary(&mut self) -> Result<Expr, ExprError> {
        self.depth += 1;
        if self.depth > MAX_EXPR_DEPTH {
            return self.error(format!("the expression nests deeper than {MAX_EXPR_DEPTH} levels"));
        }
        let e = if self.eat('-') { Expr::Neg(Box::new(self.unary()?)) } else { self.atom()? };
        self.depth -= 1;
        Ok(e)
    }

    fn word(&mut self, ok: fn(char) -> bool) -> &str {
        let start = self.at;
        while self.text[self.at..].chars().next().is_some_and(ok) {
            self.at += 1;
        }
        &self.text[start..self.at]
    }

    fn atom(&mut self) -> Result<Expr, ExprError> {
        match self.peek() {
            Some('(') => {
                self.at += 1;
                let e = self.sum()?;
                if !self.eat(')') {
                    return self.error("expected `)`");
                }
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => {
                let start = self.at;
                let text = self.word(|c| c.is_ascii_digit() || c == '.').to_string();
                text.parse()
                    .map(Expr::Number)
                    .map_err(|_| ExprError { at: start, message: format!("`{text}` is not a number") })
            }
            Some(c) if c.is_ascii_alphabetic() || c == '_' => {
                let start = self.at;
                let name = self.word(|c| c.is_ascii_alphanumeric() || c == '_').to_string();
                if self.eat('(') {
                    return self.call(start, name);
                }
                let swizzle = if self.text[self.at..].starts_with('.') {
                    self.at += 1;
                    Some(self.word(|c| "xyzwrgba".contains(c)).to_string())
                } else {
                    None
                };
                if swizzle.as_deref().is_some_and(|s| s.is_empty() || s.len() > 4) {
                    return self.error("expected components after `.`: up to four of x y z w (or r g b a)");
                }
                Ok(Expr::Param(name, swizzle))
            }
            Some(c) => self.error(format!("expected a number, a param, a function or `(`, found `{c}`")),
            None => self.error("expected a number, a param, a function or `(`, found the end"),
        }
    }

    fn call(&mut self, start: usize, name: String) -> Result<Expr, ExprError> {
        let Some(&(_, lo, hi)) = FUNCTIONS.iter().find(|(n, ..)| *n == name) else {
            let known: Vec<&str> = FUNCTIONS.iter().map(|(n, ..)| *n).collect();
            return Err(ExprError {
                at: start,
                message: format!("unknown function `{name}`; expected {}", known.join(", ")),
            });
        };
        let mut args = vec![self.sum()?];
        while self.eat(',') {
            args.push(self.sum()?);
        }
        if !self.eat(')') {
            return self.error("expected `,` or `)`");
        }
        if !(lo..=hi).contains(&args.len()) {
            let want = if lo == hi { format!("{lo}") } else { format!("{lo} to {hi}") };
            return Err(ExprError {
                at: start,
                message: format!("`{name}` takes {want} arguments, found {}", args.len()),
            });
        }
        Ok(Expr::Call(name, args))
    }
}

/// The component a swizzle letter names: `x`/`r` 0, `y`/`g` 1, `z`/`b` 2, `w`/`a` 3.
pub fn component_index(c: char) -> Option<usize> {
    "xyzwrgba".find(c).map(|i| i % 4)
}

impl Expr {
    /// Parses `text`.
    pub fn parse(text: &str) -> Result<Expr, ExprError> {
        let mut p = Parser { text, at: 0, depth: 0 };
        let e = p.sum()?;
        match p.peek() {
            None => Ok(e),
            Some(c) => p.error(format!("expected an operator or the end, found `{c}`")),
        }
    }

    /// Every param it reads, in order.
    pub fn params(&self) -> Vec<&str> {
        match self {
            Expr::Number(_) => Vec::new(),
            Expr::Param(name, _) => vec![name.as_str()],
            Expr::Neg(e) => e.params(),
            Expr::Binary(_, a, b) => [a.params(), b.params()].concat(),
            Expr::Call(_, args) => args.iter().flat_map(Expr::params).collect(),
        }
    }

    /// Its value, with `param` giving each param's components (1 to 4 numbers). An error
    /// names a param `param` does not give, a swizzle past its components, or operands
    /// whose widths do not meet.
    pub fn eval(&self, param: &dyn Fn(&str) -> Option<Vec<f64>>) -> Result<Vec<f64>, String> {
        let pair = |a: Vec<f64>, b: Vec<f64>, f: &dyn Fn(f64, f64) -> f64| -> Result<Vec<f64>, String> {
            match (a.len(), b.len()) {
                (1, _) => Ok(b.iter().map(|y| f(a[0], *y)).collect()),
                (_, 1) => Ok(a.iter().map(|x| f(*x, b[0])).collect()),
                (n, m) if n == m => Ok(a.iter().zip(&b).map(|(x, y)| f(*x, *y)).collect()),
                (n, m) => Err(format!("{n} numbers meet {m}")),
            }
        };
        match self {
            Expr::Number(x) => Ok(vec![*x]),
            Expr::Param(name, swizzle) => {
                let v = param(name).ok_or_else(|| format!("no param `{name}`"))?;
                let Some(s) = swizzle else { return Ok(v) };
                s.chars()
                    .map(|c| {
                        component_index(c)
                            .and_then(|i| v.get(i))
                            .copied()
                            .ok_or_else(|| format!("`{name}` has no component `{c}`"))
                    })
                    .collect()
            }
            Expr::Neg(e) => Ok(e.eval(param)?.into_iter().map(|x| -x).collect()),
            Expr::Binary(op, a, b) => {
                let f: &dyn Fn(f64, f64) -> f64 = match op {
                    '+' => &|x, y| x + y,
                    '-' => &|x, y| x - y,
                    '*' => &|x, y| x * y,
                    _ => &|x, y| x / y,
                };
                pair(a.eval(param)?, b.eval(param)?, f)
            }
            Expr::Call(name, args) => {
                let v: Vec<Vec<f64>> = args.iter().map(|a| a.eval(param)).collect::<Result<_, _>>()?;
                match name.as_str() {
                    "min" => pair(v[0].clone(), v[1].clone(), &f64::min),
                    "max" => pair(v[0].clone(), v[1].clone(), &f64::max),
                    "clamp" => {
                        let lo = pair(v[0].clone(), v[1].clone(), &f64::max)?;
                        pair(lo, v[2].clone(), &f64::min)
                    }
                    "abs" => Ok(v[0].iter().map(|x| x.abs()).collect()),
                    "mean" => {
                        let n = v.len() as f64;
                        let sum = v.iter().skip(1).try_fold(v[0].clone(), |s, x| pair(s, x.clone(), &|a, b| a + b))?;
                        Ok(sum.into_iter().map(|x| x / n).collect())
                    }
                    _ => {
                        let all: Vec<f64> = v.concat();
                        if all.len() > 4 {
                            return Err(format!("`vec` of {} numbers; at most 4", all.len()));
                        }
                        Ok(all)
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str) -> Result<Vec<f64>, String> {
        let e = Expr::parse(text).map_err(|e| format!("{} at {}", e.message, e.at))?;
        e.eval(&|n| match n {
            "color" => Some(vec![0.5, 0.25, 1.0, 0.8]),
            "denier" => Some(vec![2.0]),
            _ => None,
        })
    }

    #[test]
    fn expressions_evaluate_as_written() {
        assert_eq!(eval("color.a * 2 / (denier + 2)"), Ok(vec![0.4]));
        assert_eq!(eval("vec(color.rgb, 1 - color.a)").map(|v| v.len()), Ok(4));
        assert_eq!(eval("mean(denier, 4) / 1000"), Ok(vec![0.003]));
        assert_eq!(eval("clamp(color * 2, 0, 1)"), Ok(vec![1.0, 0.5, 1.0, 1.0]));
        assert_eq!(eval("-abs(-denier)"), Ok(vec![-2.0]));
        assert!(eval("color.rgb + vec(1, 2)").is_err_and(|e| e.contains("3 numbers meet 2")));
        assert!(eval("velvet").is_err_and(|e| e.contains("no param `velvet`")));
        assert!(eval("sqrt(denier)").is_err_and(|e| e.contains("unknown function `sqrt`") && e.ends_with("at 0")));
        assert!(eval("denier +").is_err_and(|e| e.contains("found the end")));
        assert!(eval("min(denier)").is_err_and(|e| e.contains("takes 2 arguments, found 1")));
        let deep = format!("{}denier{}", "(".repeat(100_000), ")".repeat(100_000));
        assert!(eval(&deep).is_err_and(|e| e.contains("nests deeper than 32")));
        assert!(eval(&"-".repeat(100_000)).is_err_and(|e| e.contains("nests deeper")));
    }

    #[test]
    fn units_convert_and_containers_are_found() {
        assert!((unit_scale("degrees", "radians").unwrap() - std::f64::consts::PI / 180.0).abs() < 1e-15);
        assert!((unit_scale("nm", "um").unwrap() - 1e-3).abs() < 1e-15);
        assert_eq!(unit_scale("nm", "radians"), None);
        assert_eq!(gltf_container("normalTexture.scale"), Some("normalTexture"));
        assert_eq!(
            gltf_container("extensions.KHR_materials_sheen.sheenColorFactor"),
            Some("extensions.KHR_materials_sheen")
        );
        assert_eq!(gltf_container("pbrMetallicRoughness.metallicFactor"), None);
        assert!(gltf_extensions().contains(&"KHR_materials_iridescence"));
    }
}
