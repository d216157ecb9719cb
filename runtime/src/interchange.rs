//! Applying a material's interchange rows (`weft_interface::interchange`, from its material
//! file through the manifest) to an instance, for glTF export ([`crate::gltf_material`])
//! and OpenPBR ([`crate::openpbr`]). Nothing here knows a material by name: what a
//! material's look becomes in another format is its file's declaration.

use crate::{MaterialInstance, Value};
use serde_json::Value as Json;
use weft_interface::interchange::{self as ic, Expr, FieldType, Mapping};

/// Whether every condition of `when` (`feature=value`, `feature!=value`) holds, with
/// `feature` giving a feature's current value.
pub(crate) fn holds<'a>(when: &[String], feature: impl Fn(&str) -> Option<&'a str>) -> bool {
    when.iter().all(|c| match c.split_once("!=") {
        Some((f, v)) => feature(f) != Some(v),
        None => c.split_once('=').is_some_and(|(f, v)| feature(f) == Some(v)),
    })
}

/// The components of `name` (a param), or those `swizzle` picks.
pub(crate) fn param_components(m: &MaterialInstance, name: &str, swizzle: Option<&str>) -> Option<Vec<f64>> {
    let all = m.get(name).ok()?.components();
    let Some(s) = swizzle else { return Some(all) };
    s.chars().map(|c| all.get(ic::component_index(c)?).copied()).collect()
}

/// One value an export writes: the field and its JSON (a number, numbers, a string).
pub(crate) type Written = (String, Json);

/// What exporting `m` through `rows` writes into a form whose fields are `table`, in row
/// order, with a sentence for each note that applies and each value clamped into the
/// form's range (`form` names the form in those sentences).
pub(crate) fn export(
    rows: &[Mapping],
    m: &MaterialInstance,
    table: &[ic::Field],
    form: &str,
) -> (Vec<Written>, Vec<String>) {
    let (mut out, mut warnings) = (Vec::new(), Vec::new());
    let feature = |f: &str| m.feature(f).ok();
    // What lies in a texture-info object is not written: textures are not exported.
    let in_texture = |r: &Mapping| {
        r.field()
            .and_then(ic::gltf_container)
            .is_some_and(|c| ic::field(table, c).is_some_and(|f| f.ty == FieldType::Texture))
    };
    for row in rows.iter().filter(|r| r.exports() && !in_texture(r) && holds(r.when(), feature)) {
        match row {
            Mapping::Param { field, offset, param, scale, strength, swizzle, .. } => {
                let Some(mut v) = param_components(m, param, swizzle.as_deref()) else { continue };
                let width = ic::field(table, field).map_or(v.len(), |f| numbers_of(&f));
                v.truncate(width);
                let mut v: Vec<f64> = v.iter().map(|x| x * scale + offset).collect();
                if let Some(s) = strength {
                    let floor = ic::field(table, s).map_or(1.0, |f| f.default.first().copied().unwrap_or(1.0));
                    let peak = v.iter().copied().fold(0.0f64, f64::max);
                    if peak > floor.max(0.0) {
                        v.iter_mut().for_each(|x| *x /= peak);
                        out.push((s.clone(), number_json(&[peak])));
                    }
                }
                out.push((field.clone(), clamped(field, v, table, param, form, &mut warnings)));
            }
            Mapping::Expr { expr, field, .. } => {
                let Ok(e) = Expr::parse(expr) else { continue };
                let Ok(v) = e.eval(&|p| m.get(p).ok().map(|v| v.components())) else { continue };
                let width = ic::field(table, field).map_or(v.len(), |f| numbers_of(&f));
                let v = v.into_iter().take(width).collect();
                out.push((field.clone(), clamped(field, v, table, expr, form, &mut warnings)));
            }
            Mapping::Constant { field, value, .. } => out.push((field.clone(), value.clone())),
            Mapping::Feature { feature: f, field, present, values } => {
                let Some(current) = feature(f) else { continue };
                if let Some([_, text]) = values.iter().find(|[w, _]| w == current) {
                    out.push((field.clone(), Json::String(text.clone())));
                } else if present.as_deref() == Some(current)
                    && ic::field(table, field).is_some_and(|x| x.ty == FieldType::Object)
                {
                    out.push((field.clone(), Json::Object(Default::default())));
                }
            }
            Mapping::Note { text, .. } => warnings.push(text.clone()),
            Mapping::Texture { .. } => {}
        }
    }
    (out, warnings)
}

/// How many numbers a field holds.
pub(crate) fn numbers_of(f: &ic::Field) -> usize {
    match f.ty {
        FieldType::Numbers(n) => n,
        _ => 1,
    }
}

/// One number as itself, several as an array, each as an `f32` (the precision of weft's
/// params) so that the JSON reads as the value was set.
pub(crate) fn number_json(v: &[f64]) -> Json {
    match v {
        [x] => serde_json::json!(*x as f32),
        v => Json::Array(v.iter().map(|x| serde_json::json!(*x as f32)).collect()),
    }
}

fn clamped(
    field: &str,
    v: Vec<f64>,
    table: &[ic::Field],
    source: &str,
    form: &str,
    warnings: &mut Vec<String>,
) -> Json {
    let Some([lo, hi]) = ic::field(table, field).map(|f| f.range) else { return number_json(&v) };
    if v.iter().any(|x| !(lo..=hi).contains(x)) {
        warnings.push(format!("{source} clamped into {form}'s [{lo}, {hi}] for {field}"));
    }
    number_json(&v.iter().map(|x| x.clamp(lo, hi)).collect::<Vec<_>>())
}

/// `value` written at the dotted `path` of `root`, creating objects on the way (an object
/// already there is merged into, not replaced).
pub(crate) fn set_path(root: &mut Json, path: &str, value: Json) {
    let mut at = root;
    let mut parts = path.split('.').peekable();
    while let Some(key) = parts.next() {
        if !at.is_object() {
            *at = Json::Object(Default::default());
        }
        let Json::Object(map) = at else { return };
        if parts.peek().is_none() {
            match (map.get_mut(key), value) {
                (Some(Json::Object(old)), Json::Object(new)) => old.extend(new),
                (_, value) => {
                    map.insert(key.to_string(), value);
                }
            }
            return;
        }
        at = map.entry(key.to_string()).or_insert_with(|| Json::Object(Default::default()));
    }
}

/// `v` (components) as a value of the param's type `like` (its current value): a 3-number
/// field meets a colour's RGB, its alpha kept.
pub(crate) fn value_like(like: Value, v: &[f64]) -> Value {
    let mut c = like.components();
    for (i, x) in v.iter().enumerate().take(c.len()) {
        c[i] = *x;
    }
    let f = |i: usize| c.get(i).copied().unwrap_or(0.0) as f32;
    match like {
        Value::F32(_) => Value::F32(f(0)),
        Value::Vec2(_) => Value::Vec2([f(0), f(1)]),
        Value::Vec3(_) => Value::Vec3([f(0), f(1), f(2)]),
        Value::Vec4(_) => Value::Vec4([f(0), f(1), f(2), f(3)]),
        other => other,
    }
}

/// The one warning for a material whose own file declares no rows: the own params and
/// features only the weft entry carries (none where it declares rows).
pub(crate) fn unmapped_warning(info: &crate::manifest::MaterialInfo, form: &str) -> Option<String> {
    let list = &info.interchange.unmapped;
    (!list.is_empty()).then(|| {
        let base = info.extends.first().map_or("its base".to_string(), |e| format!("`{e}`"));
        format!(
            "`{}` declares no {form} rows of its own: exported as {base}, without its {}",
            info.name,
            list.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
        )
    })
}
