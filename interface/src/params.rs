//! The CPU side of a material's parameter block, the one implementation of its rules: a
//! value's coercion to a parameter's type, the finiteness and range checks, packing into
//! the block's bytes at the manifest's offsets (little-endian, as the GPU reads a uniform
//! buffer), dynamic feature indices, and feature changes that leave the state as it was when
//! any of them fails. weft-runtime's `MaterialInstance` holds one [`State`]; weft.js follows
//! the same rules, checked against the conformance vectors the runtime's tests write.

use crate::{did_you_mean, Feature, FeatureMode, Material, Param, ParamDefault, ParamType};

/// A typed parameter value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// `f32`.
    F32(f32),
    /// `vec2`.
    Vec2([f32; 2]),
    /// `vec3`; also an RGB `color` (alpha 1).
    Vec3([f32; 3]),
    /// `vec4`, or a linear RGBA `color`.
    Vec4([f32; 4]),
    /// `i32`.
    I32(i32),
    /// `u32`.
    U32(u32),
    /// `bool`.
    Bool(bool),
}

/// Why a value, a name or a feature change is refused (weft-runtime's `Error` has the same
/// variants; their fields are what the variant's text names).
#[derive(Clone, Debug, PartialEq)]
#[allow(missing_docs)]
pub enum ParamError {
    /// No parameter of this name; `hint` is " (did you mean `x`?)" or empty.
    UnknownParam { material: String, name: String, hint: String },
    /// The value does not have the parameter's type.
    WrongType { name: String, expected: String, given: String },
    /// A component lies outside the declared range.
    OutOfRange { name: String, value: f64, min: f64, max: f64 },
    /// A component is NaN or infinite.
    NotFinite { name: String, value: f64 },
    /// No feature of this name; `hint` as for parameters.
    UnknownFeature { material: String, name: String, hint: String },
    /// The feature has no such value; `values` lists its values, `hint` as for parameters.
    UnknownFeatureValue { feature: String, value: String, values: String, hint: String },
    /// The manifest contradicts itself (a default that does not fit, an offset outside the
    /// block).
    Invalid(String),
}

/// " (did you mean `x`?)" when a close name exists ([`did_you_mean`]), else empty.
pub fn hint<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> String {
    did_you_mean(name, known).map(|k| format!(" (did you mean `{k}`?)")).unwrap_or_default()
}

impl Value {
    /// How an error message shows it: `f32 1.5`, `vec3 [1.0, 0.0, 0.0]`.
    pub fn describe(&self) -> String {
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

    /// Its components as the range check sees them (a bool is 0 or 1).
    pub fn components(&self) -> Vec<f64> {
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

    /// Parses command-line text (`2.0`, `0.5,0.5,1`, `true`) as a value of `ty`. A colour
    /// is 3 or 4 linear numbers (RGB, RGBA), or sRGB as `#rrggbb[aa]` or `srgb(r, g, b[, a])`
    /// ([`crate::color`]), converted to linear.
    pub fn parse(ty: ParamType, text: &str) -> Result<Value, String> {
        if ty == ParamType::Color && crate::color::is_srgb_form(text) {
            return crate::color::parse_srgb(text).map(Value::Vec4);
        }
        let nums = || -> Result<Vec<f32>, String> {
            text.split(',')
                .map(|s| s.trim().parse::<f32>().map_err(|_| format!("`{text}` is not a number list")))
                .collect()
        };
        let n = |k: usize| -> Result<Vec<f32>, String> {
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
                    k => {
                        return Err(format!(
                            "a colour is 3 or 4 linear numbers, #rrggbb or srgb(r, g, b), got {k} numbers"
                        ))
                    }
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

    /// The value as `p` stores it: its own type, an RGB colour with alpha 1, an integer of
    /// the other signedness that fits.
    pub fn coerce(self, p: &Param) -> Result<Value, ParamError> {
        use ParamType as T;
        let wrong =
            || ParamError::WrongType { name: p.name.clone(), expected: p.ty.to_string(), given: self.describe() };
        Ok(match (p.ty, self) {
            (T::F32, Value::F32(_))
            | (T::Vec2, Value::Vec2(_))
            | (T::Vec3, Value::Vec3(_))
            | (T::Vec4 | T::Color, Value::Vec4(_)) => self,
            (T::Color, Value::Vec3(c)) => Value::Vec4([c[0], c[1], c[2], 1.0]),
            (T::I32, Value::I32(_)) | (T::U32, Value::U32(_)) | (T::Bool, Value::Bool(_)) => self,
            (T::U32, Value::I32(i)) if i >= 0 => Value::U32(i as u32),
            (T::I32, Value::U32(u)) if u <= i32::MAX as u32 => Value::I32(u as i32),
            _ => return Err(wrong()),
        })
    }

    /// Refuses NaN and infinities (for every type) and components outside `p`'s range.
    pub fn check(&self, p: &Param) -> Result<(), ParamError> {
        if let Some(c) = self.components().into_iter().find(|c| !c.is_finite()) {
            return Err(ParamError::NotFinite { name: p.name.clone(), value: c });
        }
        if let Some([lo, hi]) = p.range {
            if let Some(c) = self.components().into_iter().find(|c| *c < lo || *c > hi) {
                return Err(ParamError::OutOfRange { name: p.name.clone(), value: c, min: lo, max: hi });
            }
        }
        Ok(())
    }

    /// The bytes the uniform block holds for it (little-endian; a bool is a u32 0 or 1).
    pub fn bytes(&self) -> Vec<u8> {
        let floats = |a: &[f32]| a.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
        match *self {
            Value::F32(x) => x.to_le_bytes().to_vec(),
            Value::Vec2(a) => floats(&a),
            Value::Vec3(a) => floats(&a),
            Value::Vec4(a) => floats(&a),
            Value::I32(x) => x.to_le_bytes().to_vec(),
            Value::U32(x) => x.to_le_bytes().to_vec(),
            Value::Bool(b) => u32::from(b).to_le_bytes().to_vec(),
        }
    }

    /// `p`'s default as the manifest writes it.
    pub fn default_of(p: &Param) -> Result<Value, ParamError> {
        let bad = || ParamError::Invalid(format!("default of `{}` does not fit its type {}", p.name, p.ty));
        let arr = |n: usize| -> Result<Vec<f32>, ParamError> {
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
}

macro_rules! value_from {
    ($($t:ty => $v:ident),*) => {$(
        impl From<$t> for Value {
            fn from(v: $t) -> Self {
                Value::$v(v)
            }
        }
    )*};
}
value_from!(f32 => F32, [f32; 2] => Vec2, [f32; 3] => Vec3, [f32; 4] => Vec4, i32 => I32, u32 => U32, bool => Bool);

/// One material instance's values: the uniform block's bytes and each feature's value index.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    block: Vec<u8>,
    features: Vec<usize>,
}

impl State {
    /// Every parameter and feature at its default.
    pub fn new(m: &Material) -> Result<State, ParamError> {
        let size = m.uniform_block.as_ref().map_or(0, |b| b.size as usize);
        let features = m.features.iter().map(|f| f.values.iter().position(|v| *v == f.default).unwrap_or(0)).collect();
        let mut s = State { block: vec![0; size], features };
        for p in &m.params {
            s.write(p, Value::default_of(p)?)?;
        }
        for (i, f) in m.features.iter().enumerate() {
            s.write_dynamic(f, s.features[i])?;
        }
        Ok(s)
    }

    /// The uniform block as the shader reads it.
    pub fn block(&self) -> &[u8] {
        &self.block
    }

    /// The parameter `name` of `m`, with a did-you-mean.
    pub fn param<'m>(m: &'m Material, name: &str) -> Result<&'m Param, ParamError> {
        m.params.iter().find(|p| p.name == name).ok_or_else(|| ParamError::UnknownParam {
            material: m.name.clone(),
            name: name.to_string(),
            hint: hint(name, m.params.iter().map(|p| p.name.as_str())),
        })
    }

    /// The index of feature `name` of `m`, with a did-you-mean.
    pub fn feature_index(m: &Material, name: &str) -> Result<usize, ParamError> {
        m.features.iter().position(|f| f.name == name).ok_or_else(|| ParamError::UnknownFeature {
            material: m.name.clone(),
            name: name.to_string(),
            hint: hint(name, m.features.iter().map(|f| f.name.as_str())),
        })
    }

    /// Sets a parameter: coerced to its type, finite and in range, then written.
    pub fn set(&mut self, m: &Material, name: &str, value: Value) -> Result<(), ParamError> {
        let p = Self::param(m, name)?;
        let value = value.coerce(p)?;
        value.check(p)?;
        self.write(p, value)
    }

    /// Reads a parameter back from the block.
    pub fn get(&self, m: &Material, name: &str) -> Result<Value, ParamError> {
        let p = Self::param(m, name)?;
        let off = p.offset.ok_or_else(|| ParamError::Invalid(format!("parameter `{name}` has no offset")))? as usize;
        let word = |i: usize| -> [u8; 4] {
            self.block.get(off + 4 * i..off + 4 * i + 4).and_then(|b| b.try_into().ok()).unwrap_or([0; 4])
        };
        let f = |i: usize| f32::from_le_bytes(word(i));
        let u = u32::from_le_bytes(word(0));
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

    /// Replaces the whole block (a typed parameter struct's bytes): every parameter must be
    /// finite and in range; dynamic feature indices stay the instance's. On `Err` nothing
    /// changes.
    pub fn set_block(&mut self, m: &Material, bytes: &[u8]) -> Result<(), ParamError> {
        if bytes.len() != self.block.len() {
            return Err(ParamError::Invalid(format!(
                "`{}` has a {}-byte uniform block, the struct given has {} bytes",
                m.name,
                self.block.len(),
                bytes.len()
            )));
        }
        let mut next = State { block: bytes.to_vec(), features: self.features.clone() };
        for p in &m.params {
            next.get(m, &p.name)?.check(p)?;
        }
        for (i, f) in m.features.iter().enumerate() {
            next.write_dynamic(f, next.features[i])?;
        }
        *self = next;
        Ok(())
    }

    /// The value of feature `name`.
    pub fn feature<'m>(&self, m: &'m Material, name: &str) -> Result<&'m str, ParamError> {
        let fi = Self::feature_index(m, name)?;
        Ok(m.features[fi].values.get(self.features[fi]).map_or("", String::as_str))
    }

    /// Sets feature values (a toggle also takes `true`/`false`); a dynamic feature's index is
    /// written into the block. All or nothing: on `Err` nothing changes. Whether the static
    /// values select a built variant is the caller's to check ([`State::key`]).
    pub fn set_features(&mut self, m: &Material, values: &[(&str, &str)]) -> Result<(), ParamError> {
        let mut next = self.clone();
        for (name, value) in values {
            let fi = Self::feature_index(m, name)?;
            let f = &m.features[fi];
            let v = match (f.toggle, *value) {
                (true, "true") => "on",
                (true, "false") => "off",
                _ => value,
            };
            let vi = f.values.iter().position(|x| x == v).ok_or_else(|| ParamError::UnknownFeatureValue {
                feature: name.to_string(),
                value: value.to_string(),
                values: f.values.join(", "),
                hint: hint(value, f.values.iter().map(String::as_str)),
            })?;
            next.features[fi] = vi;
            if f.mode != FeatureMode::Static {
                next.write_dynamic(f, vi)?;
            }
        }
        *self = next;
        Ok(())
    }

    /// The canonical key of the current static feature values.
    pub fn key(&self, m: &Material) -> String {
        let statics: Vec<usize> = m
            .features
            .iter()
            .zip(&self.features)
            .filter(|(f, _)| f.mode == FeatureMode::Static)
            .map(|(_, v)| *v)
            .collect();
        m.key_text(&statics)
    }

    fn write(&mut self, p: &Param, v: Value) -> Result<(), ParamError> {
        let off =
            p.offset.ok_or_else(|| ParamError::Invalid(format!("parameter `{}` has no offset", p.name)))? as usize;
        let bytes = v.bytes();
        let end = off + bytes.len();
        let slot = self
            .block
            .get_mut(off..end)
            .ok_or_else(|| ParamError::Invalid(format!("parameter `{}` lies outside the uniform block", p.name)))?;
        slot.copy_from_slice(&bytes);
        Ok(())
    }

    fn write_dynamic(&mut self, f: &Feature, value: usize) -> Result<(), ParamError> {
        let Some(off) = f.uniform_offset else { return Ok(()) };
        let off = off as usize;
        let slot = self
            .block
            .get_mut(off..off + 4)
            .ok_or_else(|| ParamError::Invalid(format!("feature `{}` lies outside the uniform block", f.name)))?;
        slot.copy_from_slice(&(value as u32).to_le_bytes());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn material() -> Material {
        let text = r#"{"doc":"","extends":[],"features":[
            {"default":"off","doc":"","excludes":[],"group":"","label":"","mode":"dynamic","name":"glow","requires":[],"toggle":true,"uniform_offset":16,"values":["off","on"]},
            {"default":"a","doc":"","excludes":[],"group":"","label":"","mode":"static","name":"look","requires":[],"toggle":false,"uniform_offset":null,"values":["a","b"]}],
          "files":[],"groups":[],"name":"m",
          "params":[{"default":0.5,"doc":"","group":"","label":"","name":"gain","offset":0,"range":[0.0,1.0],"size":4,"type":"f32","unit":null},
                    {"default":[1.0,0.0,0.0,1.0],"doc":"","group":"","label":"","name":"tint","offset":0,"range":null,"size":16,"type":"color","unit":null}],
          "passes":[],"source":"","textures":[],
          "uniform_block":{"binding":0,"fields":[],"group":1,"size":32},"uses":[],"variants":[]}"#;
        let mut m: Material = serde_json::from_str(text).expect("a material");
        m.params[1].offset = Some(0);
        m.params[0].offset = Some(20);
        m
    }

    #[test]
    fn values_are_checked_and_packed_and_feature_changes_are_all_or_nothing() {
        let m = material();
        let mut s = State::new(&m).expect("defaults fit");
        assert_eq!(&s.block()[20..24], &0.5f32.to_le_bytes());
        s.set(&m, "tint", Value::Vec3([0.25, 0.5, 0.75])).expect("RGB takes alpha 1");
        assert_eq!(s.get(&m, "tint").expect("tint"), Value::Vec4([0.25, 0.5, 0.75, 1.0]));
        assert!(matches!(s.set(&m, "gain", Value::F32(2.0)), Err(ParamError::OutOfRange { .. })));
        assert!(matches!(s.set(&m, "gain", Value::F32(f32::NAN)), Err(ParamError::NotFinite { .. })));
        assert!(matches!(s.set(&m, "gain", Value::Bool(true)), Err(ParamError::WrongType { .. })));
        let e = s.set(&m, "gian", Value::F32(0.1)).expect_err("unknown");
        assert_eq!(
            e,
            ParamError::UnknownParam {
                material: "m".into(),
                name: "gian".into(),
                hint: " (did you mean `gain`?)".into()
            }
        );
        s.set_features(&m, &[("glow", "true"), ("look", "b")]).expect("valid");
        assert_eq!(&s.block()[16..20], &1u32.to_le_bytes());
        assert_eq!(s.key(&m), "look=b");
        let before = s.clone();
        assert!(s.set_features(&m, &[("glow", "off"), ("look", "c")]).is_err());
        assert_eq!(s, before, "a failed change leaves everything as it was");
    }
}
