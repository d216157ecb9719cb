//! Conformance vectors: what weft-runtime (and weft-interface) do with given inputs, written
//! as data that the browser tests replay against weft.js (`web/test/conformance.json`, read
//! by `web/test/suite.js`), so a rule that drifts between the Rust and the JavaScript
//! consumer fails a named vector instead of moving a picture. The test regenerates the
//! vectors from the golden library and fails on any difference; `WEFT_BLESS=1` rewrites them.
//!
//! Vectors: for every material of `shaders-out`, parameter values (valid, out of range, not
//! finite, of the wrong type, misspelled) with the uniform-block bytes and the error kind and
//! hint they give; feature values (static and dynamic, unknown, misspelled, unbuilt
//! combinations and their rollback) with the variant key; the draw order of a set of draws;
//! the procedural sky's spherical harmonics.

mod common;

use serde_json::{json, Value as Json};
use weft_interface::{Param, ParamType};
use weft_runtime::{Library, MaterialInstance, Value};

/// A JSON value as the JavaScript side passes it, as the Rust value it stands for: numbers
/// by the parameter's type, arrays by length, `"NaN"` and `"Infinity"` for what JSON lacks.
fn rust_value(p: &Param, v: &Json) -> Option<Value> {
    let num = |v: &Json| -> Option<f32> {
        match v {
            Json::Number(n) => n.as_f64().map(|x| x as f32),
            Json::String(s) if s == "NaN" => Some(f32::NAN),
            Json::String(s) if s == "Infinity" => Some(f32::INFINITY),
            _ => None,
        }
    };
    Some(match v {
        Json::Bool(b) => Value::Bool(*b),
        Json::Number(n) if matches!(p.ty, ParamType::I32 | ParamType::U32 | ParamType::Bool) && n.is_i64() => {
            Value::I32(i32::try_from(n.as_i64()?).ok()?)
        }
        Json::Array(items) => {
            let c: Vec<f32> = items.iter().map(num).collect::<Option<_>>()?;
            match c.len() {
                2 => Value::Vec2([c[0], c[1]]),
                3 => Value::Vec3([c[0], c[1], c[2]]),
                4 => Value::Vec4([c[0], c[1], c[2], c[3]]),
                _ => return None,
            }
        }
        other => Value::F32(num(other)?),
    })
}

/// The Rust error's kind (its variant name, which weft.js's `WeftError.kind` mirrors) and
/// its did-you-mean hint, if any.
fn error_json(e: &weft_runtime::Error) -> Json {
    let debug = format!("{e:?}");
    let kind = debug.split([' ', '(', '{']).next().unwrap_or("").to_string();
    let text = e.to_string();
    let hint =
        text.find(" (did you mean `").map(|i| text[i..].split_once("?)").map_or("", |(h, _)| h).to_string() + "?)");
    json!({ "kind": kind, "hint": hint })
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Runs `steps` on a fresh instance of `material`; the record of what happened.
fn run(lib: &Library, name: &str, material: &str, steps: Vec<Json>) -> Option<Json> {
    let mut m: MaterialInstance = lib.instance(material).ok()?;
    let info = m.info.clone();
    let mut error = Json::Null;
    for step in &steps {
        let result = match step["op"].as_str()? {
            "set" => {
                let pname = step["name"].as_str()?;
                match info.params.iter().find(|p| p.name == pname) {
                    Some(p) => m.set(pname, rust_value(p, &step["value"])?),
                    // An unknown name: any value shows the error.
                    None => m.set(pname, 0.0f32),
                }
            }
            "set_feature" => m.set_feature(step["name"].as_str()?, step["value"].as_str()?),
            "set_features" => {
                let pairs: Vec<(&str, &str)> =
                    step["values"].as_array()?.iter().filter_map(|p| Some((p[0].as_str()?, p[1].as_str()?))).collect();
                m.set_features(&pairs)
            }
            _ => return None,
        };
        if let Err(e) = result {
            error = error_json(&e);
        }
    }
    Some(json!({
        "name": name,
        "material": material,
        "steps": steps,
        "error": error,
        "key": m.variant_key(),
        "block": hex(m.block_bytes()),
    }))
}

/// A value of `p`'s type inside its range (the middle), and a misspelling of its name.
fn valid_value(p: &Param) -> Json {
    let mid = p.range.map_or(0.5, |[lo, hi]| (lo + hi) / 2.0);
    match p.ty {
        ParamType::F32 => json!(mid),
        ParamType::Vec2 => json!([mid, mid]),
        ParamType::Vec3 => json!([mid, mid, mid]),
        ParamType::Vec4 | ParamType::Color => json!([mid, mid, mid, mid]),
        ParamType::I32 | ParamType::U32 => json!(mid.round() as i64),
        ParamType::Bool => json!(true),
    }
}

fn misspelled(name: &str) -> String {
    let mut c: Vec<char> = name.chars().collect();
    if c.len() >= 2 {
        c.swap(0, 1);
    }
    c.into_iter().collect()
}

fn set(name: &str, value: Json) -> Json {
    json!({ "op": "set", "name": name, "value": value })
}

fn feature(name: &str, value: &str) -> Json {
    json!({ "op": "set_feature", "name": name, "value": value })
}

fn vectors() -> Json {
    let lib = Library::open(common::root().join("shaders-out")).expect("the golden library opens");
    let mut cases = Vec::new();
    for info in lib.manifest.materials.clone() {
        let mat = info.name.as_str();
        cases.extend(run(&lib, &format!("{mat}: defaults"), mat, vec![]));
        for p in &info.params {
            let n = p.name.as_str();
            cases.extend(run(&lib, &format!("{mat}.{n}: a value in range"), mat, vec![set(n, valid_value(p))]));
            if let Some([_, hi]) = p.range {
                let above = match p.ty {
                    ParamType::F32 => json!(hi + 1.0),
                    ParamType::I32 | ParamType::U32 => json!(hi as i64 + 1),
                    _ => json!(vec![hi + 1.0; p.ty.components()]),
                };
                cases.extend(run(&lib, &format!("{mat}.{n}: above its range"), mat, vec![set(n, above)]));
            }
            let wrong = if p.ty == ParamType::Bool { json!(1.5) } else { json!(true) };
            cases.extend(run(&lib, &format!("{mat}.{n}: the wrong type"), mat, vec![set(n, wrong)]));
            if matches!(p.ty, ParamType::F32) {
                cases.extend(run(&lib, &format!("{mat}.{n}: NaN"), mat, vec![set(n, json!("NaN"))]));
            }
            if p.ty == ParamType::Color {
                cases.extend(run(
                    &lib,
                    &format!("{mat}.{n}: RGB takes alpha 1"),
                    mat,
                    vec![set(n, json!([0.25, 0.5, 0.75]))],
                ));
            }
            cases.extend(run(&lib, &format!("{mat}.{n}: misspelled"), mat, vec![set(&misspelled(n), json!(0.5))]));
        }
        for f in &info.features {
            for v in &f.values {
                cases.extend(run(&lib, &format!("{mat}: {}={v}", f.name), mat, vec![feature(&f.name, v)]));
            }
            cases.extend(run(
                &lib,
                &format!("{mat}: {} misspelled", f.name),
                mat,
                vec![feature(&misspelled(&f.name), "on")],
            ));
            cases.extend(run(&lib, &format!("{mat}: {} unknown value", f.name), mat, vec![feature(&f.name, "nope")]));
        }
        // Every pair of non-default static values at once: built or not, and on failure
        // nothing changes (the key and the block are recorded after the step).
        let statics: Vec<_> = info.static_features().collect();
        for (i, a) in statics.iter().enumerate() {
            for b in &statics[i + 1..] {
                let (va, vb) = (a.values.last().expect("values"), b.values.last().expect("values"));
                let step = json!({ "op": "set_features", "values": [[a.name, va], [b.name, vb]] });
                cases.extend(run(&lib, &format!("{mat}: {}={va} with {}={vb}", a.name, b.name), mat, vec![step]));
            }
        }
    }
    // The draw order of a fixed set of draws (queue, distance, object, pass).
    let keys: Vec<weft_interface::DrawKey> = [
        (3000, 1.0, 0, 1),
        (2000, 5.0, 1, 0),
        (3000, 4.0, 2, 0),
        (2000, 2.0, 3, 0),
        (2500, 9.0, 4, 0),
        (2450, 3.0, 5, 0),
        (3000, 4.0, 6, 0),
        (2000, 2.0, 0, 0),
        (2501, 1.0, 7, 0),
        (2000, 2.0, 3, 1),
    ]
    .into_iter()
    .map(|(queue, distance, object, pass)| weft_interface::DrawKey { queue, distance, object, pass })
    .collect();
    let mut order: Vec<usize> = (0..keys.len()).collect();
    order.sort_by(|&a, &b| weft_interface::draw_order(&keys[a], &keys[b]));
    let draws: Vec<Json> = keys.iter().map(|k| json!([k.queue, k.distance, k.object, k.pass])).collect();
    let sky = weft_runtime::EnvironmentMap::sky(512).expect("the sky").sh().coefficients;
    json!({
        "generated_by": "runtime/tests/conformance.rs (WEFT_BLESS=1 cargo test -p weft-runtime --test conformance)",
        "instances": cases,
        "draw_order": { "draws": draws, "order": order },
        "sky_sh": sky,
    })
}

/// The vectors as JSON with one instance vector per line (a diff shows the vectors that changed).
fn text(v: &Json) -> String {
    let line = |x: &Json| serde_json::to_string(x).expect("JSON");
    let instances: Vec<String> = v["instances"].as_array().into_iter().flatten().map(line).collect();
    format!(
        "{{\n\"generated_by\": {},\n\"draw_order\": {},\n\"sky_sh\": {},\n\"instances\": [\n{}\n]\n}}\n",
        line(&v["generated_by"]),
        line(&v["draw_order"]),
        line(&v["sky_sh"]),
        instances.join(",\n")
    )
}

/// Compares a generated file with the checked-in one; `WEFT_BLESS=1` rewrites it instead.
fn generated(rel: &str, fresh: &str) {
    let path = common::root().join(rel);
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(&path, fresh).expect("web/ is writable");
        return;
    }
    let checked_in = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("{} is missing; generate it with WEFT_BLESS=1", path.display()));
    assert!(
        checked_in == fresh,
        "{} differs from what weft-runtime does now; review, then WEFT_BLESS=1",
        path.display()
    );
}

#[test]
fn the_conformance_vectors_are_what_the_runtime_does() {
    let fresh = text(&vectors());
    generated("web/test/conformance.json", &fresh);
    let cases = serde_json::from_str::<Json>(&fresh).expect("JSON")["instances"].as_array().map_or(0, Vec::len);
    assert!(cases > 300, "{cases} vectors");
}

/// `web/weft-sky.js`: the procedural sky's diffuse ambient (L2 harmonics in Unity's packed
/// form) as weft-runtime computes it, shipped as data so weft.js does not re-derive it at
/// every page load. Checked like the vectors (`WEFT_BLESS=1` rewrites it).
#[test]
fn the_shipped_sky_harmonics_are_the_runtimes() {
    let sh = weft_runtime::EnvironmentMap::sky(512).expect("the sky").sh().coefficients;
    let values: Vec<String> = sh.iter().flatten().map(|v| format!("{v:?}")).collect();
    let fresh = format!(
        "// Generated by runtime/tests/conformance.rs from weft-runtime: do not edit (WEFT_BLESS=1 rewrites it).\n\
         /** The procedural sky's diffuse ambient: L2 spherical harmonics of its irradiance over pi,\n \
         * projected from a 512 x 256 grid, packed as Unity's SHAr, SHAg, SHAb, SHBr, SHBg, SHBb, SHC\n \
         * (`FrameUniforms.ambient_sh`, 28 floats). */\n\
         export const SKY_SH = Object.freeze([\n  {},\n]);\n",
        values.chunks(4).map(|c| c.join(", ")).collect::<Vec<_>>().join(",\n  ")
    );
    generated("web/weft-sky.js", &fresh);
}
