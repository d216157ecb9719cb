//! The reflection manifest (`manifest.json`): everything a runtime or another engine needs
//! to use the outputs without parsing shaders. Its format is documented in
//! `docs/manifest.md`; [`FORMAT_VERSION`] changes whenever a field changes meaning.

use crate::check::typed::Program;
use crate::emit::{Output, Target};
use crate::lower::{self, texture_binding, BlockMember, GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL};
use crate::material::{
    Blend, BlendFactor, BlendOp, ColorSpace, Cull, Fallback, FeatureMode, Material, ParamType, RenderState, TextureDim,
};
use crate::variants::VariantKey;
use crate::CompiledMaterial;
use serde_json::{json, Map, Value};
use sha2::{Digest, Sha256};

pub const FORMAT_VERSION: u32 = 1;

/// One written file.
#[derive(Clone, Debug)]
pub struct FileEntry {
    pub target: Target,
    /// For per-stage targets (GLSL).
    pub stage: Option<naga::ShaderStage>,
    /// Relative to the output directory.
    pub path: String,
    /// SHA-256 of the bytes.
    pub hash: String,
    /// GLSL resource names (see [`Output::glsl_names`]).
    pub glsl_names: Vec<(String, String)>,
}

pub fn sha256_hex(bytes: &[u8]) -> String {
    let d = Sha256::digest(bytes);
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// Where one variant's outputs live, relative to the output directory.
pub fn output_path(m: &Material, key: &VariantKey, out: &Output) -> String {
    format!("{}/{}.{}", m.name, key.file_stem(m), out.suffix)
}

fn layout_json(program: &Program, name: &str) -> Value {
    let Some(l) = lower::struct_layout(program, name) else {
        return Value::Null;
    };
    let id = program.struct_id(name);
    let fields: Vec<Value> = l
        .members
        .iter()
        .enumerate()
        .map(|(i, (n, off, size))| {
            let ty = id
                .and_then(|id| program.structs[id].fields.get(i))
                .map(|(_, t)| program.ty_name(t))
                .unwrap_or_default();
            json!({"name": n, "type": ty, "offset": off, "size": size})
        })
        .collect();
    json!({"size": l.span, "fields": fields})
}

/// The engine interface shared by all materials.
fn engine_json(program: &Program) -> Value {
    let attrs: Vec<Value> = lower::VERTEX_ATTRIBUTES
        .iter()
        .map(|(n, loc, fmt)| json!({"name": n, "location": loc, "format": fmt}))
        .collect();
    let nested: Vec<String> =
        program.structs.iter().filter(|s| s.name == "PointLight").map(|s| s.name.clone()).collect();
    let mut structs = Map::new();
    for n in ["FrameUniforms", "DrawUniforms"].iter().map(|s| s.to_string()).chain(nested) {
        structs.insert(n.clone(), layout_json(program, &n));
    }
    json!({
        "entry_points": {"vertex": lower::VS_ENTRY, "fragment": lower::FS_ENTRY},
        "vertex_attributes": attrs,
        "instance_index": "VertexInput.instance (shell layer = (instance + 1) / DrawUniforms.shell_count)",
        "bindings": [
            {"name": "frame", "group": GROUP_FRAME, "binding": 0, "kind": "uniform", "struct": "FrameUniforms"},
            {"name": "environment", "group": GROUP_FRAME, "binding": 1, "kind": "texture_2d", "color": "linear",
             "doc": "equirectangular HDR reflection map, mips prefiltered by roughness"},
            {"name": "environment_sampler", "group": GROUP_FRAME, "binding": 2, "kind": "sampler"},
            {"name": "draw", "group": GROUP_DRAW, "binding": 0, "kind": "uniform", "struct": "DrawUniforms"},
        ],
        "structs": structs,
    })
}

fn param_type(t: ParamType) -> &'static str {
    t.name()
}

fn factor(f: BlendFactor) -> &'static str {
    use BlendFactor::*;
    match f {
        Zero => "zero",
        One => "one",
        SrcAlpha => "src-alpha",
        OneMinusSrcAlpha => "one-minus-src-alpha",
        DstAlpha => "dst-alpha",
        OneMinusDstAlpha => "one-minus-dst-alpha",
        SrcColor => "src-color",
        OneMinusSrcColor => "one-minus-src-color",
        DstColor => "dst-color",
        OneMinusDstColor => "one-minus-dst-color",
    }
}

fn blend_json(b: Option<Blend>) -> Value {
    match b {
        None => Value::Null,
        Some(b) => {
            let op = match b.op {
                BlendOp::Add => "add",
                BlendOp::Subtract => "subtract",
                BlendOp::ReverseSubtract => "reverse-subtract",
                BlendOp::Min => "min",
                BlendOp::Max => "max",
            };
            json!({"src": factor(b.src), "dst": factor(b.dst), "op": op})
        }
    }
}

/// The passes of one variant with their final render state.
pub fn variant_passes(m: &Material, key: &VariantKey) -> Vec<(String, u32, RenderState)> {
    let mut base = m.state;
    for (fi, f) in m.features.iter().enumerate() {
        if let Some(v) = key.value(fi) {
            for (sv, ov) in &f.state {
                if *sv == v {
                    ov.apply(&mut base);
                }
            }
        }
    }
    if m.passes.is_empty() {
        return vec![("forward".into(), 1, base)];
    }
    m.passes
        .iter()
        .map(|p| {
            let mut s = base;
            p.state.apply(&mut s);
            (p.name.clone(), p.instances, s)
        })
        .collect()
}

fn cull(c: Cull) -> &'static str {
    match c {
        Cull::Back => "back",
        Cull::Front => "front",
        Cull::None => "none",
    }
}

/// Manifest entry of one material. `files` maps each variant (by index) to its outputs'
/// paths and hashes.
/// One material's manifest entry.
pub fn material_json(cm: &CompiledMaterial, files: &[Vec<FileEntry>]) -> Value {
    let m = &cm.frontend.material;
    let block = {
        let mut mb = crate::ir::ModuleBuilder::new();
        lower::material_block(&mut mb, m).ok().flatten().map(|(_, l)| l)
    };
    let members = lower::material_block_members(m);
    let offset_of = |name: &str| -> (Value, Value) {
        block
            .as_ref()
            .and_then(|l| l.members.iter().find(|(n, ..)| n == name))
            .map(|(_, o, s)| (json!(o), json!(s)))
            .unwrap_or((Value::Null, Value::Null))
    };
    let params: Vec<Value> = m
        .params
        .iter()
        .map(|prm| {
            let (offset, size) = offset_of(&prm.name);
            let default: Value = match prm.ty {
                ParamType::Bool => json!(prm.default[0] != 0.0),
                ParamType::I32 | ParamType::U32 => json!(prm.default[0] as i64),
                ParamType::F32 => json!(prm.default[0]),
                _ => json!(prm.default),
            };
            json!({
                "name": prm.name, "type": param_type(prm.ty), "default": default,
                "range": prm.range, "label": prm.label, "doc": prm.doc, "group": prm.group, "unit": prm.unit,
                "offset": offset, "size": size,
            })
        })
        .collect();
    let textures: Vec<Value> = m
        .textures
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let feature = t.feature.map(|(f, v)| json!({"name": m.features[f].name, "value": m.features[f].values[v]}));
            json!({
                "name": t.name,
                "dimension": match t.dim { TextureDim::D2 => "2d", TextureDim::Cube => "cube" },
                "color": match t.color { ColorSpace::Srgb => "srgb", ColorSpace::Linear => "linear" },
                "fallback": match t.fallback { Fallback::White => "white", Fallback::Black => "black", Fallback::Grey => "grey", Fallback::Normal => "normal" },
                "group": GROUP_MATERIAL, "binding": texture_binding(i), "sampler_binding": texture_binding(i) + 1,
                "unit": crate::emit::texture_unit(naga::ResourceBinding { group: GROUP_MATERIAL, binding: texture_binding(i) }),
                "feature": feature, "label": t.label, "doc": t.doc, "ui_group": t.group,
            })
        })
        .collect();
    let features: Vec<Value> = m
        .features
        .iter()
        .map(|f| {
            let rel = |list: &Vec<(usize, crate::material::Condition)>| -> Vec<Value> {
                list.iter()
                    .map(|(v, c)| json!({"when": f.values[*v], "feature": m.features[c.feature].name, "value": m.features[c.feature].values[c.value]}))
                    .collect()
            };
            let uniform = (f.mode == FeatureMode::Dynamic).then(|| offset_of(&format!("feature_{}", f.name)).0);
            json!({
                "name": f.name, "values": f.values, "default": f.values[f.default],
                "mode": match f.mode { FeatureMode::Static => "static", FeatureMode::Dynamic => "dynamic" },
                "toggle": f.toggle, "label": f.label, "doc": f.doc, "group": f.group,
                "requires": rel(&f.requires), "excludes": rel(&f.excludes), "uniform_offset": uniform,
            })
        })
        .collect();
    let variants: Vec<Value> = cm
        .variants
        .iter()
        .zip(files)
        .map(|(v, fs)| {
            let mut values = Map::new();
            for (fi, vi) in &v.key.values {
                values.insert(m.features[*fi].name.clone(), json!(m.features[*fi].values[*vi]));
            }
            let mut out = Map::new();
            let mut hashes = Map::new();
            for f in fs {
                hashes.insert(f.path.clone(), json!(f.hash));
                match f.stage {
                    None => {
                        out.insert(f.target.name().into(), json!(f.path));
                    }
                    Some(s) => {
                        let entry = out.entry(f.target.name().to_string()).or_insert_with(|| json!({"names": {}}));
                        let k = if s == naga::ShaderStage::Vertex { "vertex" } else { "fragment" };
                        entry[k] = json!(f.path);
                        let names: Map<String, Value> =
                            f.glsl_names.iter().map(|(a, b)| (a.clone(), json!(b))).collect();
                        entry["names"][k] = Value::Object(names);
                    }
                }
            }
            let passes: Vec<Value> = variant_passes(m, &v.key)
                .into_iter()
                .map(|(name, instances, s)| {
                    json!({
                        "name": name, "instances": instances, "shells": instances > 1, "queue": s.queue,
                        "blend": blend_json(s.blend), "depth_write": s.depth_write, "cull": cull(s.cull),
                    })
                })
                .collect();
            let used_textures: Vec<&str> = v.usage.textures.iter().map(|&i| m.textures[i].name.as_str()).collect();
            json!({
                "key": v.key.display(m).to_string(), "values": values, "module_hash": v.module_hash,
                "files": out, "hashes": hashes, "passes": passes,
                "uses": {"frame": v.usage.frame, "draw": v.usage.draw, "environment": v.usage.environment,
                         "material_block": v.usage.material_block, "textures": used_textures},
                "functions": v.usage.functions,
            })
        })
        .collect();
    let block_json = block.as_ref().map(|l| {
        let fields: Vec<Value> = l
            .members
            .iter()
            .zip(&members)
            .map(|((n, o, s), (_, kind))| {
                let ty = match kind {
                    BlockMember::Param(ParamType::F32) => "f32",
                    BlockMember::Param(ParamType::Vec2) => "vec2<f32>",
                    BlockMember::Param(ParamType::Vec3) => "vec3<f32>",
                    BlockMember::Param(ParamType::Vec4 | ParamType::Color) => "vec4<f32>",
                    BlockMember::Param(ParamType::I32) => "i32",
                    BlockMember::Param(ParamType::U32 | ParamType::Bool) | BlockMember::Feature => "u32",
                };
                json!({"name": n, "type": ty, "offset": o, "size": s})
            })
            .collect();
        json!({"group": GROUP_MATERIAL, "binding": 0, "size": l.span, "fields": fields})
    });
    json!({
        "name": m.name, "doc": m.doc, "extends": m.chain[1..], "source": m.path.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default(),
        "uniform_block": block_json, "params": params, "textures": textures, "features": features,
        "variants": variants,
    })
}

/// The whole manifest, from the engine interface (any checked program: it comes from the
/// prelude) and one [`material_json`] entry per material.
pub fn manifest(engine: &Program, materials: Vec<Value>, targets: &[Target]) -> Value {
    json!({
        "format_version": FORMAT_VERSION,
        "compiler": format!("weft {}", crate::VERSION),
        "naga": "30.0",
        "targets": targets.iter().map(|t| t.name()).collect::<Vec<_>>(),
        "engine": engine_json(engine),
        "materials": materials,
    })
}
