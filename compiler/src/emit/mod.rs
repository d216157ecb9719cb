//! Validation and the back ends. A [`ValidatedModule`] can only be made by [`validate`];
//! every back end takes one. Writer options are explicit so outputs do not depend on the
//! build profile, and bindings map the same way for every target:
//!
//! | resource | WGSL / SPIR-V | GLSL | HLSL | MSL |
//! |---|---|---|---|---|
//! | uniform block in group g | `@group(g) @binding(0)` | block binding g | `register(b0, space g)` | buffer g |
//! | texture at (g, b) | `@group(g) @binding(b)` | unit [`texture_unit`] | `register(t b, space g)` | `texture(`[`texture_unit`]`)` |
//! | sampler at (g, b) | `@group(g) @binding(b)` | combined with its texture | sampler heap (wgpu DX12 model) | `sampler(`[`texture_unit`]`)` |
//!
//! [`texture_unit`] is 0 for the environment map and 1 + i for material texture i.

mod fixups;
pub mod spirv_opt;
pub mod wgsl_rules;
use crate::abi::{self, ResourceKind, FS_ENTRY, VS_ENTRY};
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::ResourceBinding;
pub use spirv_opt::Optimize;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Output languages: the contract's own enum (weft-interface), so the compiler, the
/// manifest and every engine name targets with one definition.
pub use weft_interface::Target;

/// Shader stages, re-exported so users need not depend on naga.
pub use naga::ShaderStage as Stage;

/// One emitted file: a suffix for the variant's file stem, and its bytes.
#[derive(Clone, Debug)]
pub struct Output {
    /// The target this file is for.
    pub target: Target,
    /// Stage for per-stage targets (GLSL); `None` when both stages share the file.
    pub stage: Option<naga::ShaderStage>,
    /// `wgsl`, `spv`, `vert`, `es.frag`, `hlsl`, `metal`
    pub suffix: &'static str,
    /// The file's contents (text for every target but SPIR-V).
    pub bytes: Vec<u8>,
    /// GLSL only: resource name (as in the manifest) -> the name naga gave it in this
    /// file (uniform blocks and combined samplers), for engines that bind by name.
    pub glsl_names: weft_interface::GlStageNames,
}

/// A module that passed naga's validator with every check on. Only [`validate`] makes one.
pub struct ValidatedModule {
    module: naga::Module,
    info: ModuleInfo,
}

impl ValidatedModule {
    /// The validated module.
    pub fn module(&self) -> &naga::Module {
        &self.module
    }
    /// naga's analysis of it, which the back ends take.
    pub fn info(&self) -> &ModuleInfo {
        &self.info
    }
}

/// Why validation or a back end failed.
#[derive(Debug, thiserror::Error)]
pub enum EmitError {
    /// naga's validator refused the module.
    #[error("{message}")]
    Invalid {
        /// The validator's message chain, one line.
        message: String,
        /// Labelled IR spans (DSL source spans where lowering gave them).
        spans: Vec<(naga::Span, String)>,
        /// The function the problem is in, if any.
        function: Option<String>,
    },
    /// A naga back end refused a validated module (a bug in weft or naga).
    #[error("{target} back end: {message}")]
    Backend {
        /// The target's name.
        target: &'static str,
        /// naga's message.
        message: String,
    },
    /// A target's external program is missing or failed to run (a user-environment error).
    #[error("{message}")]
    Tool {
        /// What failed and how to fix it (the Debian package to install).
        message: String,
    },
    /// naga panicked.
    #[error("naga panicked in {stage}: {message}")]
    Panic {
        /// Validation or the back end that panicked.
        stage: String,
        /// The panic's message.
        message: String,
    },
}

fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut src = e.source();
    while let Some(c) = src {
        s.push_str(": ");
        s.push_str(&c.to_string());
        src = c.source();
    }
    s
}

/// Validates with `ValidationFlags::all()`; a panic inside naga becomes an error.
pub fn validate(module: naga::Module) -> Result<ValidatedModule, EmitError> {
    let result = catch_unwind(AssertUnwindSafe(|| {
        Validator::new(ValidationFlags::all(), Capabilities::default()).validate(&module).map_err(Box::new)
    }));
    match result {
        Ok(Ok(info)) => Ok(ValidatedModule { module, info }),
        Ok(Err(e)) => {
            let function = match e.as_inner() {
                naga::valid::ValidationError::Function { name, .. } => Some(name.clone()),
                naga::valid::ValidationError::EntryPoint { name, .. } => Some(name.clone()),
                _ => None,
            };
            Err(EmitError::Invalid {
                message: error_chain(e.as_inner()),
                spans: e.spans().cloned().collect(),
                function,
            })
        }
        Err(p) => Err(EmitError::Panic { stage: "validation".into(), message: panic_message(p) }),
    }
}

/// The texture unit (GLSL) or texture/sampler slot (MSL) of a texture or sampler binding
/// (`abi::texture_unit_of`).
pub fn texture_unit(rb: ResourceBinding) -> u8 {
    abi::texture_unit_of(rb) as u8
}

/// GLSL uniform-block binding points (the bind group index) and texture units.
fn glsl_binding_map(m: &naga::Module) -> naga::back::glsl::BindingMap {
    let mut map = naga::back::glsl::BindingMap::default();
    for (_, g) in m.global_variables.iter() {
        let Some(rb) = g.binding else { continue };
        let slot = match m.types[g.ty].inner {
            naga::TypeInner::Image { .. } | naga::TypeInner::Sampler { .. } => texture_unit(rb),
            _ => rb.group as u8,
        };
        map.insert(rb, slot);
    }
    map
}

fn hlsl_options(m: &naga::Module) -> naga::back::hlsl::Options {
    use naga::back::hlsl::{BindTarget, Options, SamplerIndexBufferKey, ShaderModel};
    let target = |space: u32, register: u32| BindTarget {
        space: space as u8,
        register,
        binding_array_size: None,
        dynamic_storage_buffer_offsets_index: None,
        restrict_indexing: false,
    };
    let mut opts = Options { shader_model: ShaderModel::V5_1, ..Options::default() };
    for (_, g) in m.global_variables.iter() {
        let Some(rb) = g.binding else { continue };
        let kind = match m.types[g.ty].inner {
            naga::TypeInner::Sampler { .. } => ResourceKind::Sampler,
            naga::TypeInner::Image { .. } => ResourceKind::Texture,
            _ => ResourceKind::Uniform,
        };
        let register = abi::hlsl_register(rb, kind);
        opts.binding_map.insert(rb, target(rb.group, register));
    }
    for group in 0..3u32 {
        opts.sampler_buffer_binding_map
            .insert(SamplerIndexBufferKey { group }, target(group, abi::HLSL_SAMPLER_INDEX_REGISTER));
    }
    opts
}

fn msl_options(m: &naga::Module) -> naga::back::msl::Options {
    use naga::back::msl::{BindSamplerTarget, BindTarget, EntryPointResources, Options};
    let mut resources = naga::back::msl::BindingMap::default();
    for (_, g) in m.global_variables.iter() {
        let Some(rb) = g.binding else { continue };
        let mut t = BindTarget::default();
        match m.types[g.ty].inner {
            naga::TypeInner::Image { .. } => t.texture = Some(texture_unit(rb)),
            naga::TypeInner::Sampler { .. } => t.sampler = Some(BindSamplerTarget::Resource(texture_unit(rb))),
            _ => t.buffer = Some(rb.group as u8),
        }
        resources.insert(rb, t);
    }
    let mut opts = Options { lang_version: (2, 1), fake_missing_bindings: false, ..Options::default() };
    for ep in [VS_ENTRY, FS_ENTRY] {
        opts.per_entry_point_map.insert(
            ep.to_string(),
            EntryPointResources { resources: resources.clone(), immediates_buffer: None, sizes_buffer: Some(30) },
        );
    }
    opts
}

/// What an engine must know to draw `target`'s output as weft-runtime draws the WGSL,
/// following from the writer options below (tested against the written text in
/// `tests/validators.rs`).
pub fn conventions(target: Target) -> weft_interface::TargetConventions {
    use weft_interface::TargetConventions;
    match target {
        Target::Glsl | Target::GlslEs => gl_conventions(),
        Target::Hlsl => TargetConventions {
            injected: hlsl_sampler_heaps(),
            ..webgpu_like(
                "naga's DX12 binding model (wgpu's): cbuffers at register(b0, spaceG) for group G, texture binding \
                 B at register(tB, spaceG); samplers are not bound directly but taken from a sampler heap through \
                 a per-group index array (see `injected`); sampler binding B of group G is entry B / 2 of that \
                 group's index array",
                "clip space as WebGPU's (+y up, depth 0..1), which is D3D's",
            )
        },
        Target::Msl => webgpu_like(
            "[[buffer(G)]] for the uniform block of group G; [[texture(U)]] and [[sampler(U)]] on unit U: 0 the \
             environment, 1 + i material texture i",
            "clip space as WebGPU's (+y up, depth 0..1), which is Metal's",
        ),
        Target::HlslDirect => TargetConventions {
            entry_points: entry_points("main", "main"),
            ..webgpu_like(
                "the listed bindings as direct registers: uniform block of group G at register(b0, spaceG), texture \
                 binding B at register(tB, spaceG), sampler binding B at register(sB, spaceG) (an ordinary D3D12 \
                 root signature, or D3D11 with the spaces flattened)",
                "cross-compiled from the SPIR-V by SPIRV-Cross: one file per stage, names of resources as \
                 SPIRV-Cross writes them; clip space as WebGPU's (+y up, depth 0..1)",
            )
        },
        Target::Wgsl => webgpu_like("@group(G) @binding(B) exactly as listed", ""),
        Target::SpirV => webgpu_like(
            "DescriptorSet G, Binding B exactly as the listed group and binding",
            "clip space is WebGPU's (+y up); Vulkan's is +y down, so draw with a negative viewport height \
             (VK_KHR_maintenance1, core in Vulkan 1.1), as wgpu does, or the image is upside down and the winding \
             reversed",
        ),
    }
}

/// The entry point names of a target's stages.
fn entry_points(vertex: &str, fragment: &str) -> weft_interface::EntryPoints {
    weft_interface::EntryPoints { fragment: fragment.into(), vertex: vertex.into() }
}

/// The conventions of a target that keeps WebGPU's clip space, winding and entry points.
fn webgpu_like(binding_model: &str, notes: &str) -> weft_interface::TargetConventions {
    weft_interface::TargetConventions {
        binding_model: binding_model.into(),
        clip_depth: weft_interface::DepthRange::ZeroToOne,
        clip_y_flipped: false,
        entry_points: entry_points(VS_ENTRY, FS_ENTRY),
        front_face: weft_interface::Winding::Ccw,
        injected: Vec::new(),
        notes: notes.into(),
        upside_down_on_screen: false,
    }
}

/// GLSL 4.50's and GLSL ES 3.00's conventions: GL clip space and the first-instance uniform.
fn gl_conventions() -> weft_interface::TargetConventions {
    use weft_interface::{DepthRange, InjectedResource, InjectedValue, Stages, TargetConventions, Winding};
    TargetConventions {
        binding_model: "uniform blocks at the binding point of their resource's `gl` (0 frame, 1 material, 2 \
                        draw), written as layout(binding) in GLSL 450 and bound by the block names of \
                        `gl_names` in GLSL ES; combined samplers on texture units: the environment's `gl` (0), \
                        each material texture's `unit` (1 + i)"
            .into(),
        clip_depth: DepthRange::MinusOneToOne,
        clip_y_flipped: true,
        entry_points: entry_points("main", "main"),
        // The y flip mirrors the image, and with it the winding of every triangle.
        front_face: Winding::Cw,
        injected: vec![InjectedResource {
            doc: "the first instance of the draw (0 for an ordinary draw): GL's gl_InstanceID does not include \
                  it, and the shell passes read the instance index. Drivers drop it from programs that do not \
                  read the instance index (most non-shell variants)"
                .into(),
            droppable: true,
            group: None,
            name: "naga_vs_first_instance".into(),
            slot: "uniform".into(),
            stage: Stages::Vertex,
            ty: "uint".into(),
            value: InjectedValue::FirstInstance,
        }],
        notes: "the vertex stage ends with gl_Position.yz = (-y, 2z - w): GL clip space, with y negated, so \
                declare clockwise front faces for the manifest's cull modes"
            .into(),
        upside_down_on_screen: true,
    }
}

/// The sampler heaps and index arrays naga's HLSL writer declares (wgpu's DX12 binding model).
fn hlsl_sampler_heaps() -> Vec<weft_interface::InjectedResource> {
    use weft_interface::InjectedValue;
    vec![
        sampler_heap(
            "nagaSamplerHeap",
            "SamplerState[2048]",
            "register(s0, space0)",
            InjectedValue::SamplerHeap,
            None,
            "every sampler the draw uses, at the indices the index arrays name",
        ),
        sampler_heap(
            "nagaComparisonSamplerHeap",
            "SamplerComparisonState[2048]",
            "register(s0, space1)",
            InjectedValue::ComparisonSamplerHeap,
            None,
            "declared, unused by weft's materials",
        ),
        sampler_heap(
            "nagaGroup0SamplerIndexArray",
            "StructuredBuffer<uint>",
            "register(t64, space0)",
            InjectedValue::SamplerIndexArray,
            Some(0),
            "heap indices of group 0's samplers (entry 1: the environment sampler)",
        ),
        sampler_heap(
            "nagaGroup1SamplerIndexArray",
            "StructuredBuffer<uint>",
            "register(t64, space1)",
            InjectedValue::SamplerIndexArray,
            Some(1),
            "heap indices of the material's samplers (entry 1 + i: the sampler of texture i)",
        ),
    ]
}

/// One resource of [`hlsl_sampler_heaps`], for both stages and never droppable.
fn sampler_heap(
    name: &str,
    ty: &str,
    slot: &str,
    value: weft_interface::InjectedValue,
    group: Option<u32>,
    doc: &str,
) -> weft_interface::InjectedResource {
    weft_interface::InjectedResource {
        doc: doc.into(),
        droppable: false,
        group,
        name: name.into(),
        slot: slot.into(),
        stage: weft_interface::Stages::Both,
        ty: ty.into(),
        value,
    }
}

/// `words` with every debug name (`OpName`, `OpMemberName`) for which `reserved` holds
/// suffixed `_weft`: SPIRV-Cross writes the names it finds, and its keyword list misses
/// some of glslang's HLSL keywords (`globallycoherent`, `Texture2D`, ...).
fn rename_debug_names(words: &[u32], reserved: impl Fn(&str) -> bool) -> Vec<u32> {
    const OP_NAME: u32 = 5;
    const OP_MEMBER_NAME: u32 = 6;
    const HEADER: usize = 5;
    let mut out = words[..HEADER.min(words.len())].to_vec();
    let mut at = HEADER;
    while at < words.len() {
        let (count, opcode) = ((words[at] >> 16) as usize, words[at] & 0xffff);
        let end = (at + count.max(1)).min(words.len());
        let fixed = match opcode {
            OP_NAME => 2,
            OP_MEMBER_NAME => 3,
            _ => 0,
        };
        if fixed > 0 && end > at + fixed {
            let bytes: Vec<u8> = words[at + fixed..end].iter().flat_map(|w| w.to_le_bytes()).collect();
            let name = bytes.split(|b| *b == 0).next().and_then(|n| std::str::from_utf8(n).ok()).unwrap_or("");
            if reserved(name) {
                let mut text = format!("{name}_weft").into_bytes();
                text.resize((text.len() / 4 + 1) * 4, 0);
                let literal: Vec<u32> =
                    text.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
                out.push((((fixed + literal.len()) as u32) << 16) | opcode);
                out.extend_from_slice(&words[at + 1..at + fixed]);
                out.extend(literal);
                at = end;
                continue;
            }
        }
        out.extend_from_slice(&words[at..end]);
        at = end;
    }
    out
}

/// HLSL of one stage of `spirv` by SPIRV-Cross (shader model 5.1, so register spaces are
/// kept). The SPIR-V goes through a private temporary file; the HLSL comes back on stdout.
fn spirv_cross_hlsl(spirv: &[u8], entry: &str, stage: &str) -> Result<Vec<u8>, EmitError> {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(0);
    let tool = |message: String| EmitError::Tool { message };
    let path =
        std::env::temp_dir().join(format!("weft-{}-{}.spv", std::process::id(), NEXT.fetch_add(1, Ordering::Relaxed)));
    std::fs::write(&path, spirv).map_err(|e| tool(format!("cannot write {}: {e}", path.display())))?;
    let run = std::process::Command::new("spirv-cross")
        .arg(&path)
        .args(["--hlsl", "--shader-model", "51", "--entry", entry, "--stage", stage])
        .output();
    let _ = std::fs::remove_file(&path);
    let out = run.map_err(|e| {
        tool(format!(
            "target hlsl-direct needs SPIRV-Cross: cannot run `spirv-cross` ({e}); install it (Debian/Ubuntu: \
             `apt-get install spirv-cross`) or leave hlsl-direct out of --targets"
        ))
    })?;
    if !out.status.success() {
        return Err(EmitError::Backend {
            target: "hlsl-direct",
            message: format!("spirv-cross failed: {}", String::from_utf8_lossy(&out.stderr).trim()),
        });
    }
    Ok(out.stdout)
}

/// Runs one back end on a validated module.
pub fn emit(vm: &ValidatedModule, target: Target) -> Result<Vec<Output>, EmitError> {
    let result = catch_unwind(AssertUnwindSafe(|| emit_inner(vm, target)));
    match result {
        Ok(r) => r,
        Err(p) => Err(EmitError::Panic { stage: format!("the {} back end", target.name()), message: panic_message(p) }),
    }
}

fn backend(target: Target, e: impl std::error::Error) -> EmitError {
    EmitError::Backend { target: target.name(), message: error_chain(&e) }
}

fn emit_inner(vm: &ValidatedModule, target: Target) -> Result<Vec<Output>, EmitError> {
    let (m, info) = (&vm.module, &vm.info);
    let one = |suffix, bytes| Ok(vec![Output { target, stage: None, suffix, bytes, glsl_names: Default::default() }]);
    match target {
        Target::Wgsl => {
            let s = naga::back::wgsl::write_string(m, info, naga::back::wgsl::WriterFlags::empty())
                .map_err(|e| backend(target, e))?;
            one("wgsl", s.into_bytes())
        }
        Target::SpirV => one("spv", spirv_words(vm, target, false)?.iter().flat_map(|w| w.to_le_bytes()).collect()),
        Target::Glsl | Target::GlslEs => glsl(vm, target),
        Target::Hlsl => {
            use naga::back::hlsl;
            let opts = hlsl_options(m);
            let mut s = String::new();
            let pipeline = hlsl::PipelineOptions::default();
            let mut w = hlsl::Writer::new(&mut s, &opts, &pipeline);
            w.write(m, info, None).map_err(|e| backend(target, e))?;
            one("hlsl", s.into_bytes())
        }
        Target::HlslDirect => hlsl_direct(vm, target),
        Target::Msl => {
            use naga::back::msl;
            let opts = msl_options(m);
            let pipeline = msl::PipelineOptions::default();
            let (s, _) = msl::write_string(m, info, &opts, &pipeline).map_err(|e| backend(target, e))?;
            one("metal", s.into_bytes())
        }
    }
}

/// The module as SPIR-V 1.0 words (naga's, with the sample-mask repair), with debug names
/// where `debug` (SPIRV-Cross keeps them as the HLSL's names).
fn spirv_words(vm: &ValidatedModule, target: Target, debug: bool) -> Result<Vec<u32>, EmitError> {
    use naga::back::spv;
    let mut flags = spv::WriterFlags::LABEL_VARYINGS | spv::WriterFlags::CLAMP_FRAG_DEPTH;
    if debug {
        flags |= spv::WriterFlags::DEBUG;
    }
    let opts = spv::Options { lang_version: (1, 0), flags, ..spv::Options::default() };
    fixups::spirv_sample_mask(spv::write_vec(&vm.module, &vm.info, &opts, None).map_err(|e| backend(target, e))?)
}

/// GLSL 4.50 or GLSL ES 3.00: one file per stage, with the GL names of its resources.
fn glsl(vm: &ValidatedModule, target: Target) -> Result<Vec<Output>, EmitError> {
    use naga::back::glsl;
    let (m, info) = (&vm.module, &vm.info);
    let version = if target == Target::Glsl { glsl::Version::Desktop(450) } else { glsl::Version::new_gles(300) };
    let opts = glsl::Options {
        version,
        writer_flags: glsl::WriterFlags::ADJUST_COORDINATE_SPACE,
        binding_map: glsl_binding_map(m),
        zero_initialize_workgroup_memory: false,
    };
    let mut out = Vec::new();
    for (stage, entry, suffix) in [
        (naga::ShaderStage::Vertex, VS_ENTRY, if target == Target::Glsl { "vert" } else { "es.vert" }),
        (naga::ShaderStage::Fragment, FS_ENTRY, if target == Target::Glsl { "frag" } else { "es.frag" }),
    ] {
        let pipeline = glsl::PipelineOptions { shader_stage: stage, entry_point: entry.to_string(), multiview: None };
        let mut s = String::new();
        let mut w = glsl::Writer::new(&mut s, m, info, &opts, &pipeline, naga::proc::BoundsCheckPolicies::default())
            .map_err(|e| backend(target, e))?;
        let info = w.write().map_err(|e| backend(target, e))?;
        let s = if stage == naga::ShaderStage::Fragment { fixups::glsl_sample_mask(s)? } else { s };
        // The resource's manifest name: the DSL's (the IR may have renamed it).
        let global_name = |h: naga::Handle<naga::GlobalVariable>| {
            crate::ir::dsl_name(m.global_variables[h].name.as_deref().unwrap_or_default()).to_string()
        };
        let glsl_names = weft_interface::GlStageNames {
            blocks: info.uniforms.iter().map(|(h, n)| (global_name(*h), n.clone())).collect(),
            samplers: info.texture_mapping.iter().map(|(n, t)| (global_name(t.texture), n.clone())).collect(),
        };
        out.push(Output { target, stage: Some(stage), suffix, bytes: s.into_bytes(), glsl_names });
    }
    Ok(out)
}

/// HLSL with direct sampler registers: the SPIR-V (with debug names, so the HLSL keeps the
/// resources' names) through SPIRV-Cross, one file per stage.
fn hlsl_direct(vm: &ValidatedModule, target: Target) -> Result<Vec<Output>, EmitError> {
    let words = rename_debug_names(&spirv_words(vm, target, true)?, crate::ir::is_hlsl_keyword);
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    let mut out = Vec::new();
    for (stage, entry, flag, suffix) in [
        (naga::ShaderStage::Vertex, VS_ENTRY, "vert", "vs.hlsl"),
        (naga::ShaderStage::Fragment, FS_ENTRY, "frag", "ps.hlsl"),
    ] {
        let text = spirv_cross_hlsl(&bytes, entry, flag)?;
        out.push(Output { target, stage: Some(stage), suffix, bytes: text, glsl_names: Default::default() });
    }
    Ok(out)
}
