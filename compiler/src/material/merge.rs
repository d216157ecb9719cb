//! Merging one file's description on top of its parent's, validating every key: names,
//! params and their ranges, textures, features with their constraints, passes and render
//! state.

use super::*;

pub(super) fn span_of<T>(sources: &SourceMap, file: FileId, s: &Spanned<T>) -> Span {
    sources.span(file, s.span())
}

/// Whether `s` is a name the DSL accepts: ASCII letters, digits and `_`, not starting with a digit.
pub fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
        && s.len() <= 64
}

/// The value of an enumeration a material file spells `text`: its manifest name (the one
/// text table, in weft-interface) or one of the material format's `aliases`.
fn spelled<T: Copy>(values: &[T], name: fn(T) -> &'static str, aliases: &[(&str, T)], text: &str) -> Option<T> {
    values
        .iter()
        .copied()
        .find(|v| name(*v) == text)
        .or_else(|| aliases.iter().find(|(a, _)| *a == text).map(|(_, v)| *v))
}

/// "`a`, `b` or `c`": the manifest names of `values`, for an error's label.
/// An enum's spellings in material files: what it is called in messages, its values and
/// their names, and accepted aliases.
#[derive(Clone, Copy)]
struct Spelling<'a, T: 'static> {
    what: &'a str,
    values: &'static [T],
    name: fn(T) -> &'static str,
    aliases: &'a [(&'a str, T)],
}

fn expected<T: Copy>(values: &[T], name: fn(T) -> &'static str) -> String {
    let names: Vec<String> = values.iter().map(|v| format!("`{}`", name(*v))).collect();
    match names.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// The merge of one file: where it is, and where its diagnostics go.
pub(super) struct Cx<'a> {
    pub(super) sources: &'a SourceMap,
    pub(super) file: FileId,
    pub(super) diags: &'a mut Vec<Diagnostic>,
}

impl Cx<'_> {
    pub(super) fn span<T>(&self, s: &Spanned<T>) -> Span {
        span_of(self.sources, self.file, s)
    }

    pub(super) fn err(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    fn text(&self, s: &Option<Spanned<String>>) -> Option<String> {
        s.as_ref().map(|s| s.get_ref().clone())
    }

    /// `raw` spelled as one of `names.values` (or an alias), else an error (`unknown WHAT`,
    /// listing them) and `current` kept.
    fn one_of<T: Copy>(&mut self, raw: &Spanned<String>, names: Spelling<T>, code: Code, current: T) -> T {
        self.spelling(raw, names, code).unwrap_or(current)
    }

    /// `raw` spelled as one of `names.values` (or an alias), else an error (`unknown WHAT`,
    /// listing them) and `None`.
    fn spelling<T: Copy>(&mut self, raw: &Spanned<String>, names: Spelling<T>, code: Code) -> Option<T> {
        if let Some(v) = spelled(names.values, names.name, names.aliases, raw.get_ref()) {
            return Some(v);
        }
        let sp = self.span(raw);
        self.err(
            Diagnostic::error(code, format!("unknown {} `{}`", names.what, raw.get_ref()))
                .at(sp, format!("expected {}", expected(names.values, names.name))),
        );
        None
    }

    /// The one rule for a declaration's UI text (params, textures, features alike): each of
    /// label, doc and group that is given replaces the inherited (or default) one.
    fn describe(&self, into: [&mut String; 3], from: [&Option<Spanned<String>>; 3]) {
        for (to, raw) in into.into_iter().zip(from) {
            if let Some(text) = self.text(raw) {
                *to = text;
            }
        }
    }

    fn name_ok(&mut self, key: &Spanned<String>, what: &str) -> bool {
        if is_identifier(key.get_ref()) {
            true
        } else {
            let sp = self.span(key);
            self.err(
                Diagnostic::error(Code::InvalidName, format!("{what} name `{}` is not an identifier", key.get_ref()))
                    .at(sp, "expected ASCII letters, digits and `_` (at most 64), not starting with a digit"),
            );
            false
        }
    }

    /// Merges `raw` (this file) on top of `m` (its parent's merge, or empty).
    pub(super) fn merge(&mut self, m: &mut Material, raw: &RawMaterialFile) {
        let inherited: Vec<String> =
            m.params.iter().map(|p| p.name.clone()).chain(m.features.iter().map(|f| f.name.clone())).collect();
        let mat = raw.material.get_ref();
        if let Some(doc) = &mat.doc {
            m.doc = doc.get_ref().clone();
        }
        let st = self.state_override(&mat.queue, &mat.blend, &mat.depth_write, &mat.cull);
        st.apply(&mut m.state);
        if let Some(passes) = &mat.passes {
            m.passes.clear();
            for p in passes {
                self.pass(m, p);
            }
        }
        for (key, p) in &raw.params {
            if self.name_ok(key, "parameter") {
                self.param(m, key, p);
            }
        }
        for (key, f) in &raw.features {
            if self.name_ok(key, "feature") {
                self.feature(m, key, f);
            }
        }
        // Constraints and state refer to features; resolve them after all are declared.
        for (key, f) in &raw.features {
            if let Some(idx) = m.feature(key.get_ref()) {
                self.feature_relations(m, idx, f);
            }
        }
        for (key, t) in &raw.textures {
            if self.name_ok(key, "texture") {
                self.texture(m, key, t);
            }
        }
        self.check_name_clashes(m, raw);
        self.interchange(m, raw, &inherited);
        match raw.variants.as_ref().and_then(|v| v.get_ref().build.as_ref()) {
            Some(build) => {
                m.filter = build.get_ref().iter().map(|s| (s.get_ref().clone(), self.span(s))).collect();
            }
            None => {
                // By default a material builds the space of the static features it declares
                // itself (inherited ones stay at their defaults); one that declares none keeps
                // its parent's filter.
                let own: Vec<&str> = raw
                    .features
                    .iter()
                    .filter(|(_, f)| f.get_ref().values.is_some())
                    .filter(|(k, _)| m.feature(k.get_ref()).is_some_and(|i| m.features[i].mode == FeatureMode::Static))
                    .map(|(k, _)| k.get_ref().as_str())
                    .collect();
                if !own.is_empty() {
                    m.filter = vec![(own.join(","), self.span(&raw.material))];
                }
            }
        }
        for (key, code) in &raw.code {
            if !self.name_ok(key, "code hook") {
                continue;
            }
            if let Some(base) = self.code_base(code) {
                m.code.push(CodeChunk {
                    material: m.name.clone(),
                    hook: key.get_ref().clone(),
                    text: code.get_ref().clone(),
                    base,
                });
            }
        }
    }

    fn check_name_clashes(&mut self, m: &Material, raw: &RawMaterialFile) {
        for (key, _) in &raw.textures {
            if m.param(key.get_ref()).is_some() {
                let sp = self.span(key);
                self.err(
                    Diagnostic::error(
                        Code::ParamTextureClash,
                        format!("`{}` is both a parameter and a texture", key.get_ref()),
                    )
                    .at(sp, "this texture name is already a parameter"),
                );
            }
        }
    }

    /// Where byte 0 of a `[code]` string lies: only literal strings map exactly.
    fn code_base(&mut self, code: &Spanned<String>) -> Option<u32> {
        let range = code.span();
        let raw = &self.sources.text(self.file)[range.clone()];
        let sp = self.span(code);
        let skip = if let Some(after) = raw.strip_prefix("'''") {
            3 + if after.starts_with("\r\n") {
                2
            } else if after.starts_with('\n') {
                1
            } else {
                0
            }
        } else if raw.starts_with('\'') {
            1
        } else {
            self.err(
                Diagnostic::error(Code::CodeNotLiteral, "code must be a literal string")
                    .at(sp, "a basic string (\"...\") has escapes, so positions in it cannot be mapped")
                    .note("help: write code between ''' and '''"),
            );
            return None;
        };
        Some(sp.start + skip as u32)
    }

    fn pass(&mut self, m: &mut Material, p: &Spanned<RawPass>) {
        let rp = p.get_ref();
        let name = rp.name.get_ref().clone();
        if !self.name_ok(&rp.name, "pass") {
            return;
        }
        if m.passes.iter().any(|q| q.name == name) {
            let sp = self.span(&rp.name);
            self.err(
                Diagnostic::error(Code::DuplicatePass, format!("duplicate pass `{name}`")).at(sp, "declared twice"),
            );
            return;
        }
        let instances = match &rp.instances {
            None => 1,
            Some(n) => {
                let v = *n.get_ref();
                if !(1..=256).contains(&v) {
                    let sp = self.span(n);
                    self.err(
                        Diagnostic::error(Code::InvalidRenderState, format!("pass instance count {v} is out of range"))
                            .at(sp, "expected 1..=256"),
                    );
                    1
                } else {
                    v as u32
                }
            }
        };
        let state = self.state_override(&rp.queue, &rp.blend, &rp.depth_write, &rp.cull);
        m.passes.push(Pass { name, instances, state, span: self.span(p) });
    }

    fn state_override(
        &mut self,
        queue: &Option<Spanned<toml::Value>>,
        blend: &Option<Spanned<toml::Value>>,
        depth_write: &Option<Spanned<bool>>,
        cull: &Option<Spanned<String>>,
    ) -> StateOverride {
        StateOverride {
            queue: queue.as_ref().and_then(|q| self.queue(q)),
            blend: blend.as_ref().and_then(|b| self.blend(b)),
            depth_write: depth_write.as_ref().map(|d| *d.get_ref()),
            cull: cull.as_ref().and_then(|c| {
                let names = Spelling {
                    what: "cull mode",
                    values: Cull::VALUES,
                    name: Cull::name,
                    aliases: &[("off", Cull::None)],
                };
                self.spelling(c, names, Code::InvalidRenderState)
            }),
        }
    }

    fn queue(&mut self, q: &Spanned<toml::Value>) -> Option<i32> {
        let sp = self.span(q);
        let v = match q.get_ref() {
            toml::Value::String(s) => match s.as_str() {
                "background" => Some(1000),
                "geometry" => Some(2000),
                "alpha-test" => Some(2450),
                "transparent" => Some(3000),
                "overlay" => Some(4000),
                _ => None,
            },
            toml::Value::Integer(i) if (0..=5000).contains(i) => Some(*i as i32),
            _ => None,
        };
        if v.is_none() {
            self.err(Diagnostic::error(Code::InvalidRenderState, "invalid render queue").at(
                sp,
                "expected `background`, `geometry`, `alpha-test`, `transparent`, `overlay` or an integer 0..=5000",
            ));
        }
        v
    }

    fn blend(&mut self, b: &Spanned<toml::Value>) -> Option<Option<Blend>> {
        let sp = self.span(b);
        use BlendFactor::{One, OneMinusSrcAlpha, SrcAlpha};
        match b.get_ref() {
            toml::Value::String(s) => {
                let v = match s.as_str() {
                    "opaque" => Some(None),
                    "alpha" => Some(Some(Blend { src: SrcAlpha, dst: OneMinusSrcAlpha, op: BlendOp::Add })),
                    "premultiplied" => Some(Some(Blend { src: One, dst: OneMinusSrcAlpha, op: BlendOp::Add })),
                    "additive" => Some(Some(Blend { src: One, dst: One, op: BlendOp::Add })),
                    _ => None,
                };
                if v.is_none() {
                    self.err(
                        Diagnostic::error(Code::InvalidRenderState, format!("unknown blend mode `{s}`")).at(
                            sp,
                            "expected `opaque`, `alpha`, `premultiplied`, `additive` or a table { src, dst, op }",
                        ),
                    );
                }
                v
            }
            toml::Value::Table(t) => {
                let factor = |k: &str| -> Result<BlendFactor, String> {
                    let name = t.get(k).and_then(|v| v.as_str()).ok_or(format!("missing `{k}`"))?;
                    // The manifest's (WebGPU's) names, and GL's `-color` spellings of the colour
                    // factors, which material authors coming from Unity and GL write.
                    let webgpu = match name {
                        "src-color" => "src",
                        "one-minus-src-color" => "one-minus-src",
                        "dst-color" => "dst",
                        "one-minus-dst-color" => "one-minus-dst",
                        other => other,
                    };
                    BlendFactor::from_name(webgpu).ok_or_else(|| {
                        let known = BlendFactor::VALUES.iter().map(|f| f.name());
                        match crate::diag::did_you_mean(name, known) {
                            Some(k) => format!("unknown blend factor `{name}` (did you mean `{k}`?)"),
                            None => format!("unknown blend factor `{name}`"),
                        }
                    })
                };
                let op = t.get("op").and_then(|v| v.as_str()).unwrap_or("add");
                let op = BlendOp::from_name(op).ok_or_else(|| format!("unknown blend op `{op}`"));
                let unknown: Vec<&String> = t.keys().filter(|k| !["src", "dst", "op"].contains(&k.as_str())).collect();
                match (factor("src"), factor("dst"), op, unknown.first()) {
                    (Ok(src), Ok(dst), Ok(op), None) => Some(Some(Blend { src, dst, op })),
                    (a, b, c, u) => {
                        let why = [a.err(), b.err(), c.err(), u.map(|k| format!("unknown key `{k}`"))]
                            .into_iter()
                            .flatten()
                            .collect::<Vec<_>>()
                            .join("; ");
                        self.err(Diagnostic::error(Code::InvalidRenderState, "invalid blend table").at(sp, why).note(
                            "expected { src = FACTOR, dst = FACTOR, op = \"add\" }, factors as WebGPU names them: `zero`, `one`, `src`, `one-minus-src`, `src-alpha`, `one-minus-src-alpha`, `dst`, `one-minus-dst`, `dst-alpha`, `one-minus-dst-alpha`",
                        ));
                        None
                    }
                }
            }
            _ => {
                self.err(
                    Diagnostic::error(Code::InvalidRenderState, "invalid blend mode")
                        .at(sp, "expected a string or a table"),
                );
                None
            }
        }
    }

    fn param(&mut self, m: &mut Material, key: &Spanned<String>, p: &Spanned<RawParam>) {
        let name = key.get_ref().clone();
        let rp = p.get_ref();
        let key_span = self.span(key);
        let existing = m.param(&name);
        let Some(ty) = self.param_type(m, &name, rp, existing, key_span) else { return };
        let mut param = match existing {
            Some(i) => m.params[i].clone(),
            None => Param {
                name: name.clone(),
                ty,
                default: super::default_value(ty),
                range: None,
                label: name.clone(),
                doc: String::new(),
                group: String::new(),
                unit: None,
                span: key_span,
            },
        };
        if let Some(r) = &rp.range {
            self.param_range(&mut param, r);
        }
        if let Some(d) = &rp.default {
            if let Some(v) = self.value_of(ty, d, &name) {
                param.default = v;
            }
        }
        self.describe([&mut param.label, &mut param.doc, &mut param.group], [&rp.label, &rp.doc, &rp.group]);
        if let Some(u) = self.text(&rp.unit) {
            param.unit = Some(u);
        }
        let default_span = rp.default.as_ref().map(|d| self.span(d)).unwrap_or(key_span);
        self.default_in_range(&param, default_span);
        match existing {
            Some(i) => m.params[i] = param,
            None => m.params.push(param),
        }
    }

    /// A param's `type`: a known one, the inherited one unchanged, or (neither declared nor
    /// inherited) an error.
    fn param_type(
        &mut self,
        m: &Material,
        name: &str,
        rp: &RawParam,
        existing: Option<usize>,
        key_span: Span,
    ) -> Option<ParamType> {
        let Some(t) = &rp.ty else {
            if existing.is_none() {
                self.err(
                    Diagnostic::error(Code::ParamWithoutType, format!("parameter `{name}` has no type"))
                        .at(key_span, "add `type = \"f32\"` (or vec2, vec3, vec4, color, i32, u32, bool)"),
                );
            }
            return existing.map(|i| m.params[i].ty);
        };
        let sp = self.span(t);
        let Some(ty) = ParamType::ALL.iter().find(|(n, _)| *n == t.get_ref()).map(|(_, t)| *t) else {
            let d = Diagnostic::error(Code::UnknownParamType, format!("unknown parameter type `{}`", t.get_ref()))
                .at(sp, "not a parameter type");
            self.err(suggest(d, t.get_ref(), ParamType::ALL.iter().map(|(n, _)| *n), "type"));
            return None;
        };
        match existing.map(|i| &m.params[i]) {
            Some(inherited) if inherited.ty != ty => {
                self.err(
                    Diagnostic::error(
                        Code::ParamTypeChanged,
                        format!("parameter `{name}` is inherited as {} and cannot change type", inherited.ty.name()),
                    )
                    .at(sp, format!("declared here as {}", ty.name()))
                    .also(inherited.span, "inherited declaration"),
                );
                None
            }
            _ => Some(ty),
        }
    }

    /// A param's `range`: two numbers, min at most max; a bool has none.
    fn param_range(&mut self, param: &mut Param, r: &Spanned<Vec<Spanned<toml::Value>>>) {
        let sp = self.span(r);
        let name = &param.name;
        let nums: Vec<Option<f64>> = r.get_ref().iter().map(|v| number(v.get_ref())).collect();
        let error = match nums.as_slice() {
            // TOML writes `nan` and `inf` as floats: a bound must be a finite number.
            [Some(lo), Some(hi)] if !lo.is_finite() || !hi.is_finite() => {
                let (i, bad) = if lo.is_finite() { (1, hi) } else { (0, lo) };
                let at = r.get_ref().get(i).map_or(sp, |v| self.span(v));
                Diagnostic::error(
                    Code::InvalidRange,
                    format!("range of `{name}` has a bound that is not a finite number"),
                )
                .at(at, format!("{bad} is not a finite number"))
                .note("help: give both bounds as finite numbers, `range = [min, max]`")
            }
            [Some(lo), Some(hi)] if lo > hi => {
                Diagnostic::error(Code::InvalidRange, format!("range of `{name}` is empty"))
                    .at(sp, format!("min {lo} is greater than max {hi}"))
            }
            [Some(_), Some(_)] if matches!(param.ty, ParamType::Bool) => {
                Diagnostic::error(Code::InvalidRange, "a bool parameter has no range").at(sp, "remove this")
            }
            [Some(lo), Some(hi)] => {
                param.range = Some([*lo, *hi]);
                return;
            }
            _ => Diagnostic::error(Code::InvalidRange, format!("invalid range for `{name}`"))
                .at(sp, "expected [min, max] with two numbers"),
        };
        self.err(error);
    }

    /// Defaults must lie in their range, whether the default or the range changed.
    fn default_in_range(&mut self, param: &Param, sp: Span) {
        let Some([lo, hi]) = param.range else { return };
        if let Some(bad) = param.default.iter().find(|v| **v < lo || **v > hi) {
            let nearest = bad.clamp(lo, hi);
            self.err(
                Diagnostic::error(Code::DefaultOutOfRange, format!("default of `{}` is outside its range", param.name))
                    .at(sp, format!("{bad} is not in [{lo}, {hi}]"))
                    .note(format!(
                        "help: the nearest value in range is {nearest}; or widen the range to `range = [{}, {}]`",
                        lo.min(*bad),
                        hi.max(*bad)
                    )),
            );
        }
    }

    /// A TOML value as the components of `ty`.
    fn value_of(&mut self, ty: ParamType, v: &Spanned<toml::Value>, name: &str) -> Option<Vec<f64>> {
        let sp = self.span(v);
        let n = ty.components();
        let out: Option<Vec<f64>> = match (ty, v.get_ref()) {
            (ParamType::Bool, toml::Value::Boolean(b)) => Some(vec![f64::from(u8::from(*b))]),
            (ParamType::Bool, _) => None,
            (ParamType::I32 | ParamType::U32, toml::Value::Integer(i)) => Some(vec![*i as f64]),
            (ParamType::I32 | ParamType::U32, _) => None,
            (_, val) if n == 1 => number(val).map(|x| vec![x]),
            (ParamType::Color, toml::Value::String(text)) => match weft_interface::color::parse_srgb(text) {
                Ok(c) => Some(c.iter().map(|x| f64::from(*x)).collect()),
                Err(e) => {
                    self.err(
                        Diagnostic::error(Code::WrongParamValue, format!("wrong colour for `{name}`"))
                            .at(sp, e)
                            .note("a colour is linear [r, g, b] or [r, g, b, a], or sRGB text: \"#cc3322\" or \"srgb(0.8, 0.2, 0.13)\""),
                    );
                    return None;
                }
            },
            (_, toml::Value::Array(a)) if a.len() == n || (ty == ParamType::Color && a.len() == 3) => {
                let mut c: Option<Vec<f64>> = a.iter().map(number).collect();
                if let Some(c) = c.as_mut() {
                    if ty == ParamType::Color && c.len() == 3 {
                        c.push(1.0);
                    }
                }
                c
            }
            _ => None,
        };
        let expected = match ty {
            ParamType::Bool => "`true` or `false`".to_string(),
            ParamType::I32 | ParamType::U32 => "an integer".to_string(),
            ParamType::F32 => "a number".to_string(),
            ParamType::Color => {
                "an array of 3 or 4 numbers (linear RGB[A]) or sRGB text (\"#cc3322\", \"srgb(0.8, 0.2, 0.13)\")"
                    .to_string()
            }
            _ => format!("an array of {n} numbers"),
        };
        let Some(out) = out else {
            self.err(
                Diagnostic::error(Code::WrongParamValue, format!("wrong type of value for `{name}` ({})", ty.name()))
                    .at(sp, format!("expected {expected}")),
            );
            return None;
        };
        let limit = match ty {
            ParamType::I32 => Some((i32::MIN as f64, i32::MAX as f64)),
            ParamType::U32 => Some((0.0, u32::MAX as f64)),
            _ => None,
        };
        if let Some((lo, hi)) = limit {
            if out[0] < lo || out[0] > hi {
                self.err(
                    Diagnostic::error(
                        Code::WrongParamValue,
                        format!("value of `{name}` does not fit in {}", ty.name()),
                    )
                    .at(sp, format!("{} is outside [{lo}, {hi}]", out[0])),
                );
                return None;
            }
        }
        if out.iter().any(|x| !x.is_finite() || x.abs() > f32::MAX as f64) {
            self.err(
                Diagnostic::error(Code::WrongParamValue, format!("value of `{name}` is not a finite f32"))
                    .at(sp, "here"),
            );
            return None;
        }
        Some(out)
    }

    fn feature(&mut self, m: &mut Material, key: &Spanned<String>, f: &Spanned<RawFeature>) {
        let name = key.get_ref().clone();
        let rf = f.get_ref();
        let key_span = self.span(key);
        let existing = m.feature(&name);
        let mut feat = match existing {
            Some(i) => m.features[i].clone(),
            None => Feature {
                name: name.clone(),
                values: Vec::new(),
                default: 0,
                mode: FeatureMode::Static,
                toggle: false,
                label: name.clone(),
                doc: String::new(),
                group: String::new(),
                requires: Vec::new(),
                excludes: Vec::new(),
                state: Vec::new(),
                span: key_span,
            },
        };
        if !self.feature_values(&mut feat, rf, existing.is_some(), key_span) {
            return;
        }
        if let Some(d) = &rf.default {
            self.feature_default(&mut feat, d);
        }
        if let Some(mode) = &rf.mode {
            self.feature_mode(&mut feat, mode);
        }
        self.describe([&mut feat.label, &mut feat.doc, &mut feat.group], [&rf.label, &rf.doc, &rf.group]);
        match existing {
            Some(i) => m.features[i] = feat,
            None => m.features.push(feat),
        }
    }

    /// A feature's `values`: a toggle's `[false, true]` or two to 64 identifiers, which an
    /// inherited feature may not change. False when the feature cannot be declared.
    fn feature_values(&mut self, feat: &mut Feature, rf: &RawFeature, inherited: bool, key_span: Span) -> bool {
        let name = feat.name.clone();
        let Some(vals) = &rf.values else {
            if !inherited {
                self.err(
                    Diagnostic::error(Code::InvalidFeatureValues, format!("feature `{name}` has no values"))
                        .at(key_span, "add `values = [...]`"),
                );
                return false;
            }
            return true;
        };
        let sp = self.span(vals);
        if inherited {
            self.err(
                Diagnostic::error(
                    Code::FeatureValuesInherited,
                    format!("feature `{name}` is inherited; its values cannot change"),
                )
                .at(sp, "remove `values` (a child may change default, mode, label and doc)")
                .also(feat.span, "inherited declaration"),
            );
            return false;
        }
        if !self.feature_value_list(feat, vals.get_ref(), sp) {
            return false;
        }
        let count = match feat.values.len() {
            n if n < 2 => "needs at least two values",
            n if n > 64 => "has more than 64 values",
            _ => return true,
        };
        self.err(Diagnostic::error(Code::InvalidFeatureValues, format!("feature `{name}` {count}")).at(sp, "here"));
        false
    }

    /// The listed values into `feat`: a toggle (`[false, true]`, named off and on) or
    /// identifiers, each once. False for a toggle declared otherwise.
    fn feature_value_list(&mut self, feat: &mut Feature, list: &[Spanned<toml::Value>], sp: Span) -> bool {
        let name = feat.name.clone();
        let bools: Vec<Option<bool>> = list.iter().map(|v| v.get_ref().as_bool()).collect();
        if !list.is_empty() && bools.iter().all(Option::is_some) {
            if bools != [Some(false), Some(true)] {
                self.err(
                    Diagnostic::error(
                        Code::InvalidFeatureValues,
                        "a toggle feature must be declared as `[false, true]`",
                    )
                    .at(sp, "here"),
                );
                return false;
            }
            feat.toggle = true;
            feat.values = vec!["off".into(), "on".into()];
            return true;
        }
        for v in list {
            let vsp = self.span(v);
            match v.get_ref().as_str() {
                Some(s) if is_identifier(s) && feat.values.iter().any(|x| x == s) => self.err(
                    Diagnostic::error(Code::InvalidFeatureValues, format!("duplicate value `{s}` in feature `{name}`"))
                        .at(vsp, "listed twice"),
                ),
                Some(s) if is_identifier(s) => feat.values.push(s.to_string()),
                _ => self.err(
                    Diagnostic::error(Code::InvalidFeatureValues, format!("invalid value in feature `{name}`"))
                        .at(vsp, "expected an identifier string, or `[false, true]` for a toggle"),
                ),
            }
        }
        true
    }

    /// A feature's `default`: one of its values (a toggle's as a bool).
    fn feature_default(&mut self, feat: &mut Feature, d: &Spanned<toml::Value>) {
        let name = feat.name.clone();
        let sp = self.span(d);
        let text = match d.get_ref() {
            toml::Value::Boolean(b) => Some(if *b { "on".to_string() } else { "off".to_string() }),
            toml::Value::String(s) => Some(s.clone()),
            _ => None,
        };
        match text.and_then(|t| feat.value_index(&t).map(|i| (t, i))) {
            Some((_, i)) => feat.default = i,
            None => {
                let error = Diagnostic::error(
                    Code::FeatureDefaultUnknown,
                    format!("default of feature `{name}` is not one of its values"),
                )
                .at(sp, "not a declared value");
                let given = value_display(Some(d.get_ref()));
                self.err(suggest(error, &given, feat.values.iter().map(String::as_str), "value"));
            }
        }
    }

    /// A feature's `mode`: static or dynamic.
    fn feature_mode(&mut self, feat: &mut Feature, mode: &Spanned<String>) {
        let names =
            Spelling { what: "feature mode", values: FeatureMode::VALUES, name: FeatureMode::name, aliases: &[] };
        feat.mode = self.one_of(mode, names, Code::UnknownFeatureMode, feat.mode);
    }

    fn feature_relations(&mut self, m: &mut Material, idx: usize, f: &Spanned<RawFeature>) {
        let rf = f.get_ref();
        for (kind, table) in [("requires", &rf.requires), ("excludes", &rf.excludes)] {
            for (value, conds) in table {
                let Some(v) = self.own_value(m, idx, value) else {
                    continue;
                };
                for c in conds.get_ref() {
                    if let Some(cond) = self.condition(m, c) {
                        let list = if kind == "requires" {
                            &mut m.features[idx].requires
                        } else {
                            &mut m.features[idx].excludes
                        };
                        list.push((v, cond));
                    }
                }
            }
        }
        for (value, st) in &rf.state {
            let Some(v) = self.own_value(m, idx, value) else {
                continue;
            };
            let s = st.get_ref();
            let ov = self.state_override(&s.queue, &s.blend, &s.depth_write, &s.cull);
            m.features[idx].state.retain(|(x, _)| *x != v);
            m.features[idx].state.push((v, ov));
        }
    }

    fn own_value(&mut self, m: &Material, idx: usize, value: &Spanned<String>) -> Option<usize> {
        let f = &m.features[idx];
        let r = f.value_index(value.get_ref());
        if r.is_none() {
            let sp = self.span(value);
            let d = Diagnostic::error(
                Code::UnknownFeatureValue,
                format!("feature `{}` has no value `{}`", f.name, value.get_ref()),
            )
            .at(sp, "not a declared value");
            self.err(suggest(d, value.get_ref(), f.values.iter().map(String::as_str), "value"));
        }
        r
    }

    /// Parses `feature=value` (or a toggle's bare `feature`).
    fn condition(&mut self, m: &Material, c: &Spanned<String>) -> Option<Condition> {
        let sp = self.span(c);
        parse_condition(m, c.get_ref(), sp).map_err(|d| self.err(d)).ok()
    }

    fn texture(&mut self, m: &mut Material, key: &Spanned<String>, t: &Spanned<RawTexture>) {
        let name = key.get_ref().clone();
        let rt = t.get_ref();
        let key_span = self.span(key);
        if weft_interface::resource::ALL.contains(&name.as_str()) {
            // The manifest names engine and material resources in one namespace (the GL name
            // tables, the resource lists of variants).
            self.err(
                Diagnostic::error(Code::InvalidTexture, format!("`{name}` is the name of an engine resource"))
                    .at(key_span, "choose another texture name")
                    .note(format!("engine resources: {}", weft_interface::resource::ALL.join(", "))),
            );
            return;
        }
        let existing = m.texture(&name);
        let mut tex = match existing {
            Some(i) => m.textures[i].clone(),
            None => Texture {
                name: name.clone(),
                dim: TextureDimension::D2,
                color: ColorSpace::Linear,
                fallback: Fallback::White,
                feature: None,
                label: name.clone(),
                doc: String::new(),
                group: String::new(),
                span: key_span,
            },
        };
        if let Some(d) = &rt.dimension {
            let names = Spelling {
                what: "texture dimension",
                values: TextureDimension::VALUES,
                name: TextureDimension::name,
                aliases: &[],
            };
            tex.dim = self.one_of(d, names, Code::InvalidTexture, tex.dim);
        }
        match &rt.color {
            Some(c) => {
                let names =
                    Spelling { what: "colour space", values: ColorSpace::VALUES, name: ColorSpace::name, aliases: &[] };
                tex.color = self.one_of(c, names, Code::InvalidTexture, tex.color);
            }
            None if existing.is_none() => self.err(
                Diagnostic::error(
                    Code::TextureColourSpaceMissing,
                    format!("texture `{name}` does not say its colour space"),
                )
                .at(key_span, "add `color = \"srgb\"` for colours or `color = \"linear\"` for data"),
            ),
            None => {}
        }
        if let Some(f) = &rt.fallback {
            let aliases = [("gray", Fallback::Grey), ("bump", Fallback::Normal)];
            let names = Spelling {
                what: "texture fallback",
                values: Fallback::VALUES,
                name: Fallback::name,
                aliases: &aliases,
            };
            tex.fallback = self.one_of(f, names, Code::InvalidTexture, tex.fallback);
        }
        if let Some(f) = &rt.feature {
            let sp = self.span(f);
            let text = f.get_ref();
            match parse_condition(m, text, sp) {
                Ok(c) => tex.feature = Some((c.feature, c.value)),
                Err(d) => self.err(d),
            }
        }
        self.describe([&mut tex.label, &mut tex.doc, &mut tex.group], [&rt.label, &rt.doc, &rt.group]);
        match existing {
            Some(i) => m.textures[i] = tex,
            None => m.textures.push(tex),
        }
    }
}

pub(super) fn value_display(v: Option<&toml::Value>) -> String {
    match v {
        Some(toml::Value::String(s)) => s.clone(),
        Some(other) => other.to_string(),
        None => String::new(),
    }
}

/// `feature=value`, or a bare toggle name meaning `name=on`.
pub fn parse_condition(m: &Material, text: &str, span: Span) -> Result<Condition, Diagnostic> {
    let (fname, vname) = match text.split_once('=') {
        Some((f, v)) => (f.trim(), Some(v.trim())),
        None => (text.trim(), None),
    };
    let Some(fi) = m.feature(fname) else {
        let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{fname}`"))
            .at(span, "no feature of this name");
        return Err(suggest(d, fname, m.features.iter().map(|f| f.name.as_str()), "feature"));
    };
    let f = &m.features[fi];
    let vname = match vname {
        Some(v) => v,
        None if f.toggle => "on",
        None => {
            return Err(Diagnostic::error(Code::FeatureNeedsValue, format!("`{fname}` needs a value"))
                .at(span, format!("write `{fname}=VALUE`; values: {}", f.values.join(", "))))
        }
    };
    match f.value_index(vname) {
        Some(v) => Ok(Condition { feature: fi, value: v, span }),
        None => {
            let d = Diagnostic::error(Code::UnknownFeatureValue, format!("feature `{fname}` has no value `{vname}`"))
                .at(span, "not a declared value");
            Err(suggest(d, vname, f.values.iter().map(String::as_str), "value"))
        }
    }
}

pub(super) fn number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}
