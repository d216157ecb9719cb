//! The reflection manifest (`manifest.json`): everything a runtime or another engine needs
//! to use the outputs without parsing shaders. Its format is documented in
//! `docs/manifest.md`; [`FORMAT_VERSION`] changes whenever a field changes meaning.

use crate::abi::{self, BlockMember, TextureSlot, GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL};
use crate::check::typed::Program;
use crate::emit::{Output, Target};
use crate::ir::StructLayout;
use crate::material::{Blend, FeatureMode, Material, ParamType, RenderState};
use crate::variants::VariantKey;
use crate::CompiledMaterial;
use weft_interface as wi;

pub use weft_interface::FORMAT_VERSION;

pub mod json;

/// One written file.
#[derive(Clone, Debug)]
pub struct FileEntry {
    pub target: Target,
    /// For per-stage targets (GLSL).
    pub stage: Option<naga::ShaderStage>,
    /// Its name in the material's folder, content-addressed ([`output_name`]).
    pub name: String,
    /// GLSL resource names (see [`Output::glsl_names`]).
    pub glsl_names: wi::GlStageNames,
}

pub use crate::hash::sha256_hex;

/// The name of an output in its material's folder: content-addressed, `HASH.SUFFIX` with
/// the first [`wi::FILE_HASH_DIGITS`] hex digits of `sha256`, the hex SHA-256 of its bytes,
/// so identical text is one file.
pub fn output_name(out: &Output, sha256: &str) -> String {
    format!("{}.{}", &sha256[..wi::FILE_HASH_DIGITS.min(sha256.len())], out.suffix)
}

/// A material's file table: each name once, in first-use order.
#[derive(Default)]
pub(crate) struct FileTable {
    pub(crate) names: Vec<String>,
    index: std::collections::HashMap<String, u32>,
}

impl FileTable {
    /// The index of `name`, and whether it was new.
    pub(crate) fn index(&mut self, name: &str) -> (u32, bool) {
        if let Some(&i) = self.index.get(name) {
            return (i, false);
        }
        self.names.push(name.to_string());
        let i = (self.names.len() - 1) as u32;
        self.index.insert(name.to_string(), i);
        (i, true)
    }
}

/// Whether `bytes` are what the content-addressed path `rel` promises (its SHA-256 starts
/// with the hash in its name); false for a name that carries no hash.
pub fn matches_its_name(rel: &str, bytes: &[u8]) -> bool {
    wi::file_hash(rel).is_some_and(|hash| sha256_hex(bytes).starts_with(hash))
}

/// The index of `item` in `table`, appended if new (the manifest's shared tables).
pub(crate) fn intern<T: PartialEq>(table: &mut Vec<T>, item: T) -> u32 {
    let i = table.iter().position(|t| *t == item).unwrap_or_else(|| {
        table.push(item);
        table.len() - 1
    });
    i as u32
}

/// The doc comment (`///` lines) of every field of every struct in the prelude, by (struct,
/// field): what an engine struct's field means ships with the field in the manifest.
fn prelude_field_docs() -> std::collections::HashMap<(String, String), String> {
    let mut docs = std::collections::HashMap::new();
    let (mut current, mut pending): (Option<String>, Vec<&str>) = (None, Vec::new());
    for line in crate::check::PRELUDE.lines().map(str::trim) {
        if let Some(doc) = line.strip_prefix("///") {
            pending.push(doc.trim());
            continue;
        }
        if let Some(rest) = line.strip_prefix("struct ") {
            current = rest.split_whitespace().next().map(str::to_string);
        } else if line.starts_with('}') {
            current = None;
        } else if let (Some(s), Some((field, _))) = (&current, line.split_once(':')) {
            if !pending.is_empty() {
                docs.insert((s.clone(), field.trim().to_string()), pending.join(" "));
            }
        }
        pending.clear();
    }
    docs
}

fn layout(program: &Program, name: &str) -> Option<wi::StructLayout> {
    let l = abi::struct_layout(program, name)?;
    let id = program.struct_id(name);
    let docs = prelude_field_docs();
    let fields = l
        .members
        .iter()
        .enumerate()
        .map(|(i, (n, off, size))| {
            let ty = id
                .and_then(|id| program.structs[id].fields.get(i))
                .map(|(_, t)| program.ty_name(t))
                .unwrap_or_default();
            let doc = docs.get(&(name.to_string(), n.clone())).cloned().unwrap_or_default();
            wi::Field { doc, name: n.clone(), offset: *off, size: *size, ty }
        })
        .collect();
    Some(wi::StructLayout { fields, size: l.span })
}

/// The engine interface shared by all materials.
fn engine(program: &Program) -> wi::Engine {
    let attributes = abi::VERTEX_ATTRIBUTES
        .iter()
        .map(|(n, location, format, offset, doc)| wi::VertexAttribute {
            doc: doc.to_string(),
            format: *format,
            location: *location,
            name: n.to_string(),
            offset: *offset,
        })
        .collect();
    let nested: Vec<String> =
        program.structs.iter().filter(|s| s.name == "PointLight").map(|s| s.name.clone()).collect();
    let structs = ["FrameUniforms", "DrawUniforms"]
        .iter()
        .map(|s| s.to_string())
        .chain(nested)
        .map(|n| {
            let l = layout(program, &n);
            (n, l)
        })
        .collect();
    wi::Engine {
        color_output: wi::ColorOutput { encoding: wi::ColorEncoding::Linear, location: 0 },
        resources: engine_resources(),
        structs,
        vertex_layout: wi::VertexLayout { attributes, stride: wi::VERTEX_STRIDE, uv_origin: "top-left".into() },
    }
}

/// The engine's resources, each with its slot in every target: the frame uniforms, the
/// environment map and its sampler, the draw uniforms.
fn engine_resources() -> Vec<wi::EngineResource> {
    use wi::resource;
    use wi::BindingKind::*;
    let uniform = |name: &str, group: u32, struct_name: &str, doc: &str| wi::EngineResource {
        binding: abi::UNIFORM_BINDING,
        color: None,
        doc: doc.into(),
        gl: Some(group),
        group,
        hlsl: format!("register(b0, space{group})"),
        hlsl_direct: format!("register(b0, space{group})"),
        kind: Uniform,
        msl: format!("buffer({group})"),
        name: name.into(),
        sampler: None,
        struct_name: Some(struct_name.into()),
    };
    let env_binding = abi::ENVIRONMENT_BINDING;
    let env_sampler = abi::ENVIRONMENT_SAMPLER_BINDING;
    vec![
        uniform(resource::FRAME, GROUP_FRAME, "FrameUniforms", "camera, lights and ambient of the frame"),
        wi::EngineResource {
            binding: env_binding,
            color: Some(wi::ColorSpace::Linear),
            doc: "equirectangular linear HDR reflection map (rgba16float in weft-runtime), its mip chain \
                  prefiltered by roughness (see `FrameUniforms.environment_mips`); direction d maps to \
                  u = atan2(d.x, -d.z) / (2 pi) + 0.5, v = acos(d.y) / pi (v = 0 straight up)"
                .into(),
            gl: Some(wi::ENVIRONMENT_UNIT),
            group: GROUP_FRAME,
            hlsl: format!("register(t{env_binding}, space{GROUP_FRAME})"),
            hlsl_direct: format!("register(t{env_binding}, space{GROUP_FRAME})"),
            kind: Texture2d,
            msl: format!("texture({})", wi::ENVIRONMENT_UNIT),
            name: resource::ENVIRONMENT.into(),
            sampler: None,
            struct_name: None,
        },
        wi::EngineResource {
            binding: env_sampler,
            color: None,
            doc: "the environment map's sampler (GL: the state of unit 0)".into(),
            gl: None,
            group: GROUP_FRAME,
            hlsl: format!("nagaGroup{GROUP_FRAME}SamplerIndexArray[{}]", env_sampler / 2),
            hlsl_direct: format!("register(s{env_sampler}, space{GROUP_FRAME})"),
            kind: Sampler,
            msl: format!("sampler({})", wi::ENVIRONMENT_UNIT),
            name: resource::ENVIRONMENT_SAMPLER.into(),
            sampler: Some(wi::SamplerState::ENVIRONMENT),
            struct_name: None,
        },
        uniform(resource::DRAW, GROUP_DRAW, "DrawUniforms", "the object's transforms and the pass's shell count"),
    ]
}

/// The blend state an engine sets: colour as the material declares (factors `one` for
/// `min`/`max`, where they do not apply), alpha accumulated as "over".
fn blend(b: Option<Blend>) -> Option<wi::Blend> {
    b.map(|b| {
        let op = b.op;
        let (src, dst) = match op {
            wi::BlendOp::Min | wi::BlendOp::Max => (wi::BlendFactor::One, wi::BlendFactor::One),
            _ => (b.src, b.dst),
        };
        wi::Blend {
            alpha: wi::BlendComponent {
                dst: wi::BlendFactor::OneMinusSrcAlpha,
                op: wi::BlendOp::Add,
                src: wi::BlendFactor::One,
            },
            color: wi::BlendComponent { dst, op, src },
        }
    })
}

/// What the colour output's alpha means under `blend`.
fn color_alpha(blend: Option<&wi::Blend>) -> wi::ColorAlpha {
    match blend {
        None => wi::ColorAlpha::Opaque,
        Some(b) if b.color.src == wi::BlendFactor::SrcAlpha => wi::ColorAlpha::Straight,
        Some(_) => wi::ColorAlpha::Premultiplied,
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

/// One material's manifest entry. `files` maps each variant (by index) to its outputs'
/// names; the entry's tables (files, GL names, pass lists, resource sets) hold each
/// distinct one once.
pub fn material_entry(cm: &CompiledMaterial, files: &[Vec<FileEntry>]) -> wi::Material {
    let m = &cm.frontend.material;
    let block = abi::material_block_layout(m);
    let mut tables = VariantTables::default();
    let variants = cm.variants.iter().zip(files).map(|(v, fs)| tables.variant(m, v, fs)).collect();
    wi::Material {
        doc: m.doc.clone(),
        extends: m.chain[1..].to_vec(),
        features: feature_entries(m, block.as_ref()),
        files: tables.files.names,
        gl_names: tables.gl_names,
        groups: m.display_groups(),
        interchange: m.interchange.clone(),
        name: m.name.clone(),
        params: param_entries(m, block.as_ref()),
        passes: tables.passes,
        source: m.path.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default(),
        textures: texture_entries(m),
        uniform_block: block.as_ref().map(|l| uniform_block_entry(m, l)),
        uses: tables.uses,
        variants,
    }
}

/// The byte offset and size of uniform-block member `name`, if the block has it.
fn member_at(block: Option<&StructLayout>, name: &str) -> (Option<u32>, Option<u32>) {
    block
        .and_then(|l| l.members.iter().find(|(n, ..)| n == name))
        .map(|(_, o, s)| (Some(*o), Some(*s)))
        .unwrap_or((None, None))
}

fn param_entries(m: &Material, block: Option<&StructLayout>) -> Vec<wi::Param> {
    m.params
        .iter()
        .map(|prm| {
            let (offset, size) = member_at(block, &prm.name);
            let default = match prm.ty {
                ParamType::Bool => wi::ParamDefault::Bool(prm.default[0] != 0.0),
                ParamType::I32 | ParamType::U32 => wi::ParamDefault::Int(prm.default[0] as i64),
                ParamType::F32 => wi::ParamDefault::Float(prm.default[0]),
                _ => wi::ParamDefault::Vector(prm.default.clone()),
            };
            wi::Param {
                default,
                doc: prm.doc.clone(),
                group: prm.group.clone(),
                label: prm.label.clone(),
                name: prm.name.clone(),
                offset,
                range: prm.range,
                size,
                ty: prm.ty,
                unit: prm.unit.clone(),
            }
        })
        .collect()
}

fn texture_entries(m: &Material) -> Vec<wi::Texture> {
    m.textures
        .iter()
        .enumerate()
        .map(|(i, t)| wi::Texture {
            binding: TextureSlot::of(i).binding,
            color: t.color,
            dimension: t.dim,
            doc: t.doc.clone(),
            fallback: t.fallback,
            feature: t.feature.map(|(f, v)| wi::FeatureValue {
                name: m.features[f].name.clone(),
                value: m.features[f].values[v].clone(),
            }),
            group: GROUP_MATERIAL,
            label: t.label.clone(),
            name: t.name.clone(),
            sampler: wi::SamplerState::MATERIAL_TEXTURE,
            sampler_binding: TextureSlot::of(i).sampler_binding,
            ui_group: t.group.clone(),
            unit: TextureSlot::of(i).unit,
        })
        .collect()
}

fn feature_entries(m: &Material, block: Option<&StructLayout>) -> Vec<wi::Feature> {
    m.features
        .iter()
        .map(|f| {
            let rel = |list: &Vec<(usize, crate::material::Condition)>| -> Vec<wi::Relation> {
                list.iter()
                    .map(|(v, c)| wi::Relation {
                        feature: m.features[c.feature].name.clone(),
                        value: m.features[c.feature].values[c.value].clone(),
                        when: f.values[*v].clone(),
                    })
                    .collect()
            };
            wi::Feature {
                default: f.values[f.default].clone(),
                doc: f.doc.clone(),
                excludes: rel(&f.excludes),
                group: f.group.clone(),
                label: f.label.clone(),
                mode: f.mode,
                name: f.name.clone(),
                requires: rel(&f.requires),
                toggle: f.toggle,
                uniform_offset: if f.mode == FeatureMode::Dynamic {
                    member_at(block, &abi::feature_member(&f.name)).0
                } else {
                    None
                },
                values: f.values.clone(),
            }
        })
        .collect()
}

/// The tables a material's variants index into (files, GL names, pass lists, uses), built
/// as each variant is added.
#[derive(Default)]
struct VariantTables {
    files: FileTable,
    gl_names: Vec<wi::StageNames>,
    passes: Vec<Vec<wi::Pass>>,
    uses: Vec<wi::Uses>,
}

impl VariantTables {
    /// Variant `v` (its files `fs`) as indices into the tables.
    fn variant(&mut self, m: &Material, v: &crate::CompiledVariant, fs: &[FileEntry]) -> wi::Variant {
        let mut out = wi::VariantFiles::default();
        // The GL names, from the first GL target (naga names GLSL and GLSL ES alike;
        // tests/validators.rs checks every listed name against both).
        let mut names: Option<wi::StageNames> = None;
        for f in fs {
            let (index, _) = self.files.index(&f.name);
            let stage = usize::from(f.stage != Some(naga::ShaderStage::Vertex));
            out.set(f.target, stage, index);
            if matches!(f.target, Target::Glsl | Target::GlslEs) {
                let table = names.get_or_insert_with(Default::default);
                let stage_names = if stage == 0 { &mut table.vertex } else { &mut table.fragment };
                stage_names.blocks.extend(f.glsl_names.blocks.iter().map(|(k, v)| (k.clone(), v.clone())));
                stage_names.samplers.extend(f.glsl_names.samplers.iter().map(|(k, v)| (k.clone(), v.clone())));
            }
        }
        let uses = wi::Uses {
            draw: v.usage.draw,
            environment: v.usage.environment,
            environment_sampler: v.usage.environment,
            frame: v.usage.frame,
            material: v.usage.material_block,
            textures: v.usage.textures.iter().map(|&i| m.textures[i].name.clone()).collect(),
        };
        wi::Variant {
            files: out,
            gl_names: names.map(|n| intern(&mut self.gl_names, n)),
            key: v.key.display(m).to_string(),
            passes: intern(&mut self.passes, pass_entries(m, &v.key)),
            uses: intern(&mut self.uses, uses),
        }
    }
}

/// The passes of variant `key`, with their render state as the manifest gives it.
fn pass_entries(m: &Material, key: &crate::variants::VariantKey) -> Vec<wi::Pass> {
    variant_passes(m, key)
        .into_iter()
        .map(|(name, instances, s)| {
            let blend = blend(s.blend);
            let shells = instances > 1;
            wi::Pass {
                color_alpha: color_alpha(blend.as_ref()),
                blend,
                cull: s.cull,
                depth_compare: wi::CompareFunction::LessEqual,
                depth_write: s.depth_write,
                instances,
                name,
                queue: s.queue,
                shell_count: if shells { instances } else { 0 },
                shells,
            }
        })
        .collect()
}

/// The material block's fields, offsets and size.
fn uniform_block_entry(m: &Material, l: &StructLayout) -> wi::UniformBlock {
    let members = abi::material_block_members(m);
    wi::UniformBlock {
        binding: 0,
        fields: l
            .members
            .iter()
            .zip(&members)
            .map(|((n, o, s), (_, kind))| wi::Field {
                doc: String::new(),
                name: n.clone(),
                offset: *o,
                size: *s,
                ty: match kind {
                    BlockMember::Param(ParamType::F32) => "f32",
                    BlockMember::Param(ParamType::Vec2) => "vec2<f32>",
                    BlockMember::Param(ParamType::Vec3) => "vec3<f32>",
                    BlockMember::Param(ParamType::Vec4 | ParamType::Color) => "vec4<f32>",
                    BlockMember::Param(ParamType::I32) => "i32",
                    BlockMember::Param(ParamType::U32 | ParamType::Bool) | BlockMember::Feature => "u32",
                }
                .into(),
            })
            .collect(),
        group: GROUP_MATERIAL,
        size: l.span,
    }
}

/// The whole manifest, from the engine interface (any checked program: it comes from the
/// prelude) and one [`material_entry`] per material.
pub fn manifest(program: &Program, materials: Vec<wi::Material>, options: &crate::Options) -> wi::Manifest {
    let targets = &options.targets;
    wi::Manifest {
        build: Some(wi::BuildOptions {
            all_variants: options.all_variants,
            max_variants: options.max_variants,
            selected: options.selection.is_some(),
            optimize: options.optimize,
            // Set by the build, which knows every material's fingerprint.
            shard: None,
        }),
        compiler: format!("weft {}", crate::VERSION),
        conventions: targets.iter().map(|&t| (t.name().to_string(), crate::emit::conventions(t))).collect(),
        engine: engine(program),
        format_version: FORMAT_VERSION,
        materials,
        naga: "30.0".into(),
        targets: targets.to_vec(),
    }
}
