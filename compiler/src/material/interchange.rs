//! A material file's `[[gltf]]` and `[[openpbr]]` rows, checked against the material (its
//! params, features and textures, own and inherited) and against weft-interface's
//! catalogue of glTF fields and OpenPBR inputs, then merged on top of its parent's: a row
//! replaces the inherited rows of the same field, notes add up.

use super::merge::{number, Cx};
use super::*;
use weft_interface::interchange::{self as ic, Bake, Expr, FieldType, Mapping};

/// Which form a row list describes.
#[derive(Clone, Copy, PartialEq)]
enum Form {
    Gltf,
    OpenPbr,
}

impl Form {
    fn table(self) -> &'static [ic::Field] {
        match self {
            Form::Gltf => ic::GLTF_FIELDS,
            Form::OpenPbr => ic::OPENPBR_INPUTS,
        }
    }

    fn section(self) -> &'static str {
        match self {
            Form::Gltf => "[[gltf]]",
            Form::OpenPbr => "[[openpbr]]",
        }
    }

    fn what(self) -> &'static str {
        match self {
            Form::Gltf => "glTF material field",
            Form::OpenPbr => "OpenPBR input",
        }
    }
}

/// The params and features a row reads or writes.
fn reads(row: &Mapping) -> Vec<String> {
    match row {
        Mapping::Param { param, .. } => vec![param.clone()],
        Mapping::Expr { expr, .. } => {
            Expr::parse(expr).map(|e| e.params().into_iter().map(String::from).collect()).unwrap_or_default()
        }
        Mapping::Feature { feature, .. } => vec![feature.clone()],
        Mapping::Texture { set, transform, .. } => set.keys().cloned().chain(transform.clone()).collect(),
        Mapping::Constant { .. } | Mapping::Note { .. } => Vec::new(),
    }
}

/// The kinds a row may be, by the key that selects it.
const KINDS: &[&str] = &["param", "expr", "value", "feature", "texture", "note"];

impl Cx<'_> {
    /// Checks and merges the file's rows onto `m.interchange`.
    /// `inherited`: the params and features `m` had before this file's.
    pub(super) fn interchange(&mut self, m: &mut Material, raw: &RawMaterialFile, inherited: &[String]) {
        for (form, rows) in [(Form::Gltf, &raw.gltf), (Form::OpenPbr, &raw.openpbr)] {
            let mut own = Vec::new();
            for row in rows {
                if let Some(mapping) = self.mapping(m, form, row) {
                    own.push(mapping);
                }
            }
            let list = match form {
                Form::Gltf => &mut m.interchange.gltf,
                Form::OpenPbr => &mut m.interchange.openpbr,
            };
            list.retain(|old| old.field().is_none() || !own.iter().any(|new| new.field() == old.field()));
            list.extend(own);
        }
        if raw.gltf.is_empty() && raw.openpbr.is_empty() {
            let own = m.params.iter().map(|p| &p.name).chain(m.features.iter().map(|f| &f.name));
            let new: Vec<String> = own.filter(|n| !inherited.contains(n)).cloned().collect();
            m.interchange.unmapped.extend(new);
        }
        let rows = m.interchange.gltf.iter().chain(&m.interchange.openpbr);
        let read: Vec<String> = rows.flat_map(reads).collect();
        m.interchange.unmapped.retain(|n| !read.contains(n));
    }

    fn invalid(&mut self, at: Span, message: impl Into<String>, label: impl Into<String>) {
        self.err(Diagnostic::error(Code::InvalidInterchange, message).at(at, label));
    }

    fn mapping(&mut self, m: &Material, form: Form, row: &Spanned<RawMapping>) -> Option<Mapping> {
        let r = row.get_ref();
        let row_span = self.span(row);
        let given: Vec<&str> = [
            r.param.is_some(),
            r.expr.is_some(),
            r.value.is_some(),
            r.feature.is_some(),
            r.texture.is_some(),
            r.note.is_some(),
        ]
        .iter()
        .zip(KINDS)
        .filter(|(g, _)| **g)
        .map(|(_, k)| *k)
        .collect();
        let [kind] = given[..] else {
            let found = if given.is_empty() {
                "none of its kinds".to_string()
            } else {
                given.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(" and ")
            };
            self.invalid(
                row_span,
                format!("a {} row gives {found}", form.section()),
                format!("expected exactly one of {}", KINDS.join(", ")),
            );
            return None;
        };
        if form == Form::OpenPbr && matches!(kind, "feature" | "texture") {
            self.invalid(
                row_span,
                format!("an [[openpbr]] row cannot be a `{kind}` row"),
                "OpenPBR rows are export only: param, expr, value or note",
            );
            return None;
        }
        let when = self.conditions(m, &r.when)?;
        if kind == "note" {
            if let Some(f) = &r.field {
                let sp = self.span(f);
                self.invalid(sp, "a note has no `field`", "remove this key");
                return None;
            }
            let text = r.note.as_ref().map(|n| n.get_ref().clone()).unwrap_or_default();
            return Some(Mapping::Note { text, when });
        }
        let Some(field_raw) = &r.field else {
            self.invalid(
                row_span,
                format!("this `{kind}` row has no `field`"),
                format!("add `field = \"...\"`: the {} it maps", form.what()),
            );
            return None;
        };
        let field = self.field(form, field_raw)?;
        match kind {
            "param" => self.param_row(m, form, r, field, field_raw, when),
            "expr" => self.expr_row(m, r, field, field_raw, when),
            "value" => self.constant_row(r, field, field_raw, when),
            "feature" => self.feature_row(m, r, field, field_raw),
            _ => self.texture_row(m, r, field, field_raw),
        }
    }

    /// The catalogue entry `raw` names, else an error with did-you-mean.
    fn field(&mut self, form: Form, raw: &Spanned<String>) -> Option<ic::Field> {
        if let Some(f) = ic::field(form.table(), raw.get_ref()) {
            return Some(f);
        }
        let sp = self.span(raw);
        let d =
            Diagnostic::error(Code::UnknownInterchangeField, format!("unknown {} `{}`", form.what(), raw.get_ref()))
                .at(sp, format!("not a {} weft maps", form.what()));
        self.err(suggest(d, raw.get_ref(), form.table().iter().map(|f| f.path), form.what()));
        None
    }

    /// `when`: a condition string or a list of them, each `feature=value` or
    /// `feature!=value`; checked, and kept as written.
    fn conditions(&mut self, m: &Material, when: &Option<Spanned<toml::Value>>) -> Option<Vec<String>> {
        let Some(w) = when else { return Some(Vec::new()) };
        let sp = self.span(w);
        let texts: Vec<&str> = match w.get_ref() {
            toml::Value::String(s) => vec![s.as_str()],
            toml::Value::Array(a) if a.iter().all(|v| v.is_str()) => a.iter().filter_map(|v| v.as_str()).collect(),
            _ => {
                self.invalid(sp, "`when` is not a condition", "expected `\"feature=value\"` or a list of them");
                return None;
            }
        };
        let mut out = Vec::new();
        for text in texts {
            let positive = text.replacen("!=", "=", 1);
            match parse_condition(m, &positive, sp) {
                Ok(c) => {
                    let f = &m.features[c.feature];
                    let op = if text.contains("!=") { "!=" } else { "=" };
                    out.push(format!("{}{op}{}", f.name, f.values[c.value]));
                }
                Err(d) => {
                    self.err(d);
                    return None;
                }
            }
        }
        Some(out)
    }

    /// The param `raw` names (with an optional swizzle: `color.a`), its type's width after
    /// the swizzle, and the swizzle.
    fn param_ref<'m>(&mut self, m: &'m Material, raw: &Spanned<String>) -> Option<(&'m Param, usize, Option<String>)> {
        let sp = self.span(raw);
        let (name, swizzle) = match raw.get_ref().split_once('.') {
            Some((n, s)) => (n, Some(s.to_string())),
            None => (raw.get_ref().as_str(), None),
        };
        let Some(p) = m.params.iter().find(|p| p.name == name) else {
            let d = Diagnostic::error(Code::UnknownInterchangeName, format!("unknown param `{name}`"))
                .at(sp, "the material has no param of this name");
            self.err(suggest(d, name, m.params.iter().map(|p| p.name.as_str()), "param"));
            return None;
        };
        if !matches!(p.ty, ParamType::F32 | ParamType::Vec2 | ParamType::Vec3 | ParamType::Vec4 | ParamType::Color) {
            self.invalid(
                sp,
                format!("param `{name}` is a {}", p.ty.name()),
                "interchange maps f32, vector and colour params",
            );
            return None;
        }
        let width = p.ty.components();
        if let Some(s) = &swizzle {
            let ok =
                !s.is_empty() && s.len() <= 4 && s.chars().all(|c| ic::component_index(c).is_some_and(|i| i < width));
            if !ok {
                self.invalid(
                    sp,
                    format!("`{s}` is not a swizzle of `{name}`"),
                    format!("expected up to four of its {width} components (x y z w or r g b a)"),
                );
                return None;
            }
            return Some((p, s.len(), swizzle));
        }
        Some((p, width, None))
    }

    fn number_key(&mut self, v: &Option<Spanned<toml::Value>>, default: f64) -> Option<f64> {
        let Some(v) = v else { return Some(default) };
        match number(v.get_ref()) {
            Some(x) if x.is_finite() => Some(x),
            _ => {
                let sp = self.span(v);
                self.invalid(sp, "not a finite number", "expected a number");
                None
            }
        }
    }

    /// Whether a value of `width` numbers fits `field` (a colour's alpha may be left out).
    fn fits(&mut self, field: &ic::Field, width: usize, at: Span, what: &str) -> bool {
        let FieldType::Numbers(n) = field.ty else {
            self.invalid(at, format!("`{}` is not numbers", field.path), "map a param only onto a number or numbers");
            return false;
        };
        if n == width || (width == 4 && n == 3) {
            return true;
        }
        let count = |k: usize| if k == 1 { "1 number".to_string() } else { format!("{k} numbers") };
        self.invalid(
            at,
            format!("{what} has {} and `{}` {}", count(width), field.path, count(n)),
            "give it as many numbers (a swizzle: `color.rgb`)",
        );
        false
    }

    fn param_row(
        &mut self,
        m: &Material,
        form: Form,
        r: &RawMapping,
        field: ic::Field,
        field_raw: &Spanned<String>,
        when: Vec<String>,
    ) -> Option<Mapping> {
        let param_raw = r.param.as_ref()?;
        let (p, width, swizzle) = self.param_ref(m, param_raw)?;
        let sp = self.span(param_raw);
        if !self.fits(&field, width, sp, &format!("`{}`", param_raw.get_ref())) {
            return None;
        }
        let mut scale = self.number_key(&r.scale, 1.0)?;
        let offset = self.number_key(&r.offset, 0.0)?;
        if scale == 0.0 {
            let at = r.scale.as_ref().map_or(sp, |s| self.span(s));
            self.invalid(at, "`scale` is 0", "an import divides by it: give a non-zero scale");
            return None;
        }
        let mut periodic = false;
        if let (Some(from), Some(to)) = (p.unit.as_deref(), field.unit) {
            match ic::unit_scale(from, to) {
                Some(k) => scale *= k,
                None => {
                    let at = self.span(field_raw);
                    self.invalid(
                        at,
                        format!("`{}` is in {from} and `{}` in {to}", p.name, field.path),
                        "units that do not convert",
                    );
                    return None;
                }
            }
            periodic = to == "radians";
        }
        let strength = match &r.strength {
            Some(s) => {
                let f = self.field(form, s)?;
                let at = self.span(s);
                if !self.fits(&f, 1, at, "a strength") {
                    return None;
                }
                Some(f.path.to_string())
            }
            None => None,
        };
        let import = form == Form::Gltf && r.import.as_ref().is_none_or(|i| *i.get_ref());
        Some(Mapping::Param {
            field: field.path.into(),
            import,
            offset,
            param: p.name.clone(),
            periodic,
            scale,
            strength,
            swizzle,
            when,
        })
    }

    fn expr_row(
        &mut self,
        m: &Material,
        r: &RawMapping,
        field: ic::Field,
        _field_raw: &Spanned<String>,
        when: Vec<String>,
    ) -> Option<Mapping> {
        let raw = r.expr.as_ref()?;
        let sp = self.span(raw);
        // The text starts one byte into the TOML string (its opening quote).
        let at = |offset: usize| Span::new(sp.start + 1 + offset as u32, (sp.start + 2 + offset as u32).min(sp.end));
        let expr = match Expr::parse(raw.get_ref()) {
            Ok(e) => e,
            Err(e) => {
                self.invalid(at(e.at), "the expression does not parse", e.message);
                return None;
            }
        };
        for name in expr.params() {
            if !m.params.iter().any(|p| p.name == name) {
                let d = Diagnostic::error(Code::UnknownInterchangeName, format!("unknown param `{name}`"))
                    .at(sp, "the expression reads it");
                self.err(suggest(d, name, m.params.iter().map(|p| p.name.as_str()), "param"));
                return None;
            }
        }
        let defaults = |name: &str| m.params.iter().find(|p| p.name == name).map(|p| p.default.clone());
        match expr.eval(&defaults) {
            Ok(v) if self.fits(&field, v.len(), sp, "the expression") => {}
            Ok(_) => return None,
            Err(e) => {
                self.invalid(sp, "the expression does not evaluate", e);
                return None;
            }
        }
        Some(Mapping::Expr { expr: raw.get_ref().clone(), field: field.path.into(), when })
    }

    fn constant_row(
        &mut self,
        r: &RawMapping,
        field: ic::Field,
        _field_raw: &Spanned<String>,
        when: Vec<String>,
    ) -> Option<Mapping> {
        let raw = r.value.as_ref()?;
        let sp = self.span(raw);
        let v = raw.get_ref();
        let json = match (field.ty, v) {
            (FieldType::Choice(choices), toml::Value::String(s)) if choices.contains(&s.as_str()) => {
                serde_json::json!(s)
            }
            (FieldType::Bool, toml::Value::Boolean(b)) => serde_json::json!(b),
            (FieldType::Numbers(1), v) if number(v).is_some() => serde_json::json!(number(v)),
            (FieldType::Numbers(n), toml::Value::Array(a)) if a.len() == n && a.iter().all(|x| number(x).is_some()) => {
                serde_json::json!(a.iter().filter_map(number).collect::<Vec<_>>())
            }
            (ty, _) => {
                let want = match ty {
                    FieldType::Choice(c) => format!("one of {}", c.join(", ")),
                    FieldType::Bool => "true or false".into(),
                    FieldType::Numbers(1) => "a number".into(),
                    FieldType::Numbers(n) => format!("{n} numbers"),
                    FieldType::Texture | FieldType::Object => "nothing: an object is not a value".into(),
                };
                self.invalid(sp, format!("`{}` cannot be this value", field.path), format!("expected {want}"));
                return None;
            }
        };
        Some(Mapping::Constant { field: field.path.into(), value: json, when })
    }

    fn feature_row(
        &mut self,
        m: &Material,
        r: &RawMapping,
        field: ic::Field,
        field_raw: &Spanned<String>,
    ) -> Option<Mapping> {
        let raw = r.feature.as_ref()?;
        let sp = self.span(raw);
        let Some(fi) = m.feature(raw.get_ref()) else {
            let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{}`", raw.get_ref()))
                .at(sp, "no feature of this name");
            self.err(suggest(d, raw.get_ref(), m.features.iter().map(|f| f.name.as_str()), "feature"));
            return None;
        };
        let f = &m.features[fi];
        let value_of = |cx: &mut Self, v: &str, at: Span| -> Option<String> {
            if f.values.iter().any(|x| x == v) {
                return Some(v.to_string());
            }
            let d = Diagnostic::error(Code::UnknownFeatureValue, format!("feature `{}` has no value `{v}`", f.name))
                .at(at, "not a declared value");
            cx.err(suggest(d, v, f.values.iter().map(String::as_str), "value"));
            None
        };
        if let Some(values) = &r.values {
            let FieldType::Choice(choices) = field.ty else {
                let at = self.span(field_raw);
                self.invalid(
                    at,
                    format!("`{}` is not a string field", field.path),
                    "`values` maps a feature onto a glTF string (alphaMode)",
                );
                return None;
            };
            let mut out = Vec::new();
            for (k, v) in values.get_ref() {
                let at = self.span(v);
                let weft = value_of(self, k, at)?;
                if !choices.contains(&v.get_ref().as_str()) {
                    self.invalid(
                        at,
                        format!("`{}` is not a value of `{}`", v.get_ref(), field.path),
                        format!("expected {}", choices.join(", ")),
                    );
                    return None;
                }
                out.push([weft, v.get_ref().clone()]);
            }
            return Some(Mapping::Feature {
                feature: f.name.clone(),
                field: field.path.into(),
                present: None,
                values: out,
            });
        }
        let present = match &r.present {
            Some(p) => {
                let at = self.span(p);
                value_of(self, p.get_ref(), at)?
            }
            None if f.toggle => "on".into(),
            None => {
                self.invalid(
                    sp,
                    format!("`{}` is not a toggle", f.name),
                    format!(
                        "say which value a present field selects: `present = \"{}\"`",
                        f.values.last().map_or("", String::as_str)
                    ),
                );
                return None;
            }
        };
        Some(Mapping::Feature {
            feature: f.name.clone(),
            field: field.path.into(),
            present: Some(present),
            values: Vec::new(),
        })
    }

    fn texture_row(
        &mut self,
        m: &Material,
        r: &RawMapping,
        field: ic::Field,
        field_raw: &Spanned<String>,
    ) -> Option<Mapping> {
        let raw = r.texture.as_ref()?;
        let sp = self.span(raw);
        let Some(t) = m.textures.iter().find(|t| &t.name == raw.get_ref()) else {
            let d = Diagnostic::error(Code::UnknownInterchangeName, format!("unknown texture `{}`", raw.get_ref()))
                .at(sp, "the material has no texture of this name");
            self.err(suggest(d, raw.get_ref(), m.textures.iter().map(|t| t.name.as_str()), "texture"));
            return None;
        };
        if field.ty != FieldType::Texture {
            let at = self.span(field_raw);
            self.invalid(
                at,
                format!("`{}` is not a texture", field.path),
                "a texture row names a glTF texture-info object (`normalTexture`)",
            );
            return None;
        }
        let bake = match &r.bake {
            None => Bake::None,
            Some(b) => match Bake::VALUES.iter().find(|(n, _)| n == b.get_ref()) {
                Some((_, bake)) => *bake,
                None => {
                    let at = self.span(b);
                    let names: Vec<&str> = Bake::VALUES.iter().map(|(n, _)| *n).collect();
                    self.invalid(
                        at,
                        format!("unknown bake `{}`", b.get_ref()),
                        format!("expected {}", names.join(", ")),
                    );
                    return None;
                }
            },
        };
        let transform = match &r.transform {
            Some(name) => {
                let (p, width, swizzle) = self.param_ref(m, name)?;
                if width != 4 || swizzle.is_some() {
                    let at = self.span(name);
                    self.invalid(
                        at,
                        format!("`{}` is not a vec4", name.get_ref()),
                        "a transform param holds xy scale and zw offset",
                    );
                    return None;
                }
                Some(p.name.clone())
            }
            None => None,
        };
        let mut set = std::collections::BTreeMap::new();
        for (k, v) in r.set.iter().flat_map(|s| s.get_ref()) {
            let at = self.span(v);
            let Some(p) = m.params.iter().find(|p| &p.name == k).filter(|p| p.ty == ParamType::F32) else {
                self.invalid(
                    at,
                    format!("`{k}` is not an f32 param of the material"),
                    "`set` gives f32 params a value",
                );
                return None;
            };
            let x = number(v.get_ref()).filter(|x| p.range.is_none_or(|[lo, hi]| (lo..=hi).contains(x)));
            let Some(x) = x else {
                self.invalid(at, format!("`{k}` cannot be {}", v.get_ref()), "a number inside its range");
                return None;
            };
            set.insert(k.clone(), x);
        }
        Some(Mapping::Texture { bake, field: field.path.into(), set, texture: t.name.clone(), transform })
    }
}
