//! The driver: loading and checking a material ([`load`], [`Frontend`]), compiling its
//! variants ([`compile_variant`], [`compile_material_streaming`]) with the [`Options`] a
//! build was given, and the [`fingerprint`] that decides what an incremental build reuses.
//! Every stage is called from here, in data-flow order; the crate root re-exports it.

use crate::diag::{Code, Diagnostic, SourceMap, Span};
use crate::dsl::ParseCache;
use crate::emit::Target;
use crate::material::Material;
use crate::variants::VariantKey;
use crate::{check, emit, hash, lower, material, specialize, variants};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
/// The compiler's version, recorded in manifests.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// What to compile.
#[derive(Clone, Debug)]
pub struct Options {
    /// The targets to write (default: [`Target::ALL`], the ones that need no external program).
    pub targets: Vec<Target>,
    /// Compile every allowed variant, not only the material's `[variants] build` filter.
    pub all_variants: bool,
    /// Refuse materials whose static feature space is larger than this.
    pub max_variants: u64,
    /// Reuse the outputs of a material whose [`fingerprint`] matches the one recorded in the
    /// output directory's manifest (after checking every file's SHA-256) instead of
    /// compiling it again.
    pub incremental: bool,
    /// Build exactly these variants (a usage list, a compile on demand) instead of each
    /// material's `[variants] build` filter; see [`variants::Selection`].
    pub selection: Option<variants::Selection>,
    /// Run spirv-opt's performance or size recipe on the SPIR-V output (then spirv-val).
    pub optimize: Option<emit::Optimize>,
    /// Build only this part of the variants (`weft build --shard I/N`; `weft merge` joins
    /// the parts).
    pub shard: Option<variants::Shard>,
    /// How a build makes sure no WGSL output is one a WGSL implementation refuses.
    pub wgsl_check: WgslCheck,
}

/// How a build keeps its promise that a WGSL output is never one a WGSL implementation
/// refuses when it creates the shader. Either way the build fails rather than ship one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum WgslCheck {
    /// WGSL's creation-time rules checked on the validated IR ([`emit::wgsl_rules`]): naga's
    /// constant evaluator replayed over every function, and the nesting bound. A module
    /// the rules do not model (none that weft's lowering makes) is parsed as text instead.
    #[default]
    Rules,
    /// The rules, and also every WGSL output parsed again with naga's front end, as a browser
    /// would read it (`weft build --reparse-wgsl`; the tests and fuzz targets always do):
    /// an output the rules pass and the front end refuses is an internal error.
    Reparse,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            targets: Target::ALL.to_vec(),
            all_variants: false,
            max_variants: variants::DEFAULT_VARIANT_BUDGET,
            incremental: true,
            selection: None,
            optimize: None,
            shard: None,
            wgsl_check: WgslCheck::Rules,
        }
    }
}

/// A material that loaded and type-checked: ready to lower any of its variants.
pub struct Frontend {
    /// The material, its `extends` chain merged.
    pub material: Material,
    /// Its checked program (an internal stage's type: see [`crate::internals`]).
    pub program: check::typed::Program,
    /// Functions specialised for one variant, reused by the others (see
    /// [`specialize::Cache`]); it belongs to `material` and `program` as they are.
    pub(crate) specialized: specialize::Cache,
}

impl Frontend {
    /// A frontend of a checked program (`program` checked from `material`).
    pub fn new(material: Material, program: check::typed::Program) -> Frontend {
        Frontend { material, program, specialized: specialize::Cache::default() }
    }

    /// What variant `key` computes once its static features are folded, as text: the input
    /// of lowering (`weft emit --target specialized`; the format is the stage snapshots' of
    /// tests/snapshots/specialized, not a stable interface).
    pub fn specialized_text(&self, key: &VariantKey) -> Result<String, Diagnostic> {
        let spec = specialize::specialize_with(&self.program, &self.material, key, &self.specialized)
            .map_err(|e| Diagnostic::internal(e.to_string()))?;
        Ok(spec.dump(&self.program, &self.material))
    }
}

/// One compiled variant.
pub struct CompiledVariant {
    /// Which variant.
    pub key: VariantKey,
    /// Its files, one or two per target (GLSL writes a file per stage).
    pub outputs: Vec<emit::Output>,
    /// The resources the variant's shaders use (what the manifest lists for it).
    pub usage: lower::Usage,
}

/// A material and every variant a build compiled of it.
pub struct CompiledMaterial {
    /// The loaded and checked material.
    pub frontend: Frontend,
    /// Its variants in canonical order.
    pub variants: Vec<CompiledVariant>,
    /// With [`Options::selection`]: the listed variants the material no longer has, one line each.
    pub skipped: Vec<String>,
}

/// Fingerprint of this compiler's own sources (see `build.rs`).
pub const COMPILER_FINGERPRINT: &str = env!("WEFT_COMPILER_FINGERPRINT");

/// SHA-256 over everything a material's outputs depend on: the compiler, the options that
/// change outputs, the material file's name, the text of every file in its `extends` chain and the
/// name and text of every module it imports (the built-in prelude, Standard library and `weft:`
/// modules are part of the compiler's fingerprint too). Equal fingerprints
/// mean byte-identical outputs.
pub fn fingerprint(fe: &Frontend, sources: &SourceMap, options: &Options) -> String {
    let mut h = hash::Fields::default();
    let mut field = |bytes: &[u8]| h.field(bytes);
    field(COMPILER_FINGERPRINT.as_bytes());
    let targets: Vec<&str> = options.targets.iter().map(|t| t.name()).collect();
    field(targets.join(",").as_bytes());
    field(&[u8::from(options.all_variants)]);
    if let Some(level) = options.optimize {
        field(format!("optimize={}", level.name()).as_bytes());
    }
    if let Some(shard) = options.shard {
        field(format!("shard={}/{}", shard.index, shard.count).as_bytes());
    }
    // A stricter check must look at every variant again, not reuse what a build without it made.
    if options.wgsl_check == WgslCheck::Reparse {
        field(b"reparse-wgsl");
    }
    if let Some(sel) = &options.selection {
        let keys = sel.keys.get(&fe.material.name).map(|k| k.join("\n")).unwrap_or_default();
        field(format!("selection\n{keys}").as_bytes());
    }
    field(fe.material.path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default().as_bytes());
    for &f in &fe.material.files {
        field(sources.text(f).as_bytes());
    }
    // Every module it imports, directly or not: an edited module rebuilds its importers.
    for &f in &fe.program.module_files {
        field(sources.name(f).as_bytes());
        field(sources.text(f).as_bytes());
    }
    h.finish()
}

/// Loads and checks the material at `path` (and its `extends` chain).
pub fn load(sources: &mut SourceMap, path: &Path) -> Result<Frontend, Vec<Diagnostic>> {
    load_with(sources, &mut ParseCache::default(), path)
}

/// [`load`] for one of several materials of `sources`: the code chunks they share (the
/// prelude, the built-in Standard library, common parents) are parsed once, into `cache`.
pub fn load_with(sources: &mut SourceMap, cache: &mut ParseCache, path: &Path) -> Result<Frontend, Vec<Diagnostic>> {
    let material = material::Loader::new(sources).load_path(path)?;
    let checked = check::check(&material, sources, cache)?;
    Ok(Frontend::new(material, checked.program))
}

/// Loads and checks a material from text (`name` is what diagnostics print).
pub fn load_str(sources: &mut SourceMap, name: &str, text: &str) -> Result<Frontend, Vec<Diagnostic>> {
    if text.len() > material::MAX_FILE_BYTES {
        return Err(vec![Diagnostic::error(
            Code::FileTooLarge,
            format!(
                "`{name}` is {} bytes; material files are limited to {} bytes",
                text.len(),
                material::MAX_FILE_BYTES
            ),
        )]);
    }
    let file = sources.add(name, text);
    let material = material::Loader::new(sources).load_file(file, Path::new(name), &mut Vec::new())?;
    let checked = check::check(&material, sources, &mut ParseCache::default())?;
    Ok(Frontend::new(material, checked.program))
}

/// Lowers, validates and emits one variant for `targets` (with [`WgslCheck::Rules`]).
/// Panics anywhere inside are caught and reported as internal errors naming material,
/// variant and target.
pub fn compile_variant(fe: &Frontend, key: &VariantKey, targets: &[Target]) -> Result<CompiledVariant, Diagnostic> {
    compile_variant_checked(fe, key, targets, WgslCheck::Rules)
}

/// [`compile_variant`] with the WGSL check of `wgsl_check` (when `targets` holds WGSL).
pub fn compile_variant_checked(
    fe: &Frontend,
    key: &VariantKey,
    targets: &[Target],
    wgsl_check: WgslCheck,
) -> Result<CompiledVariant, Diagnostic> {
    let m = &fe.material;
    let (module, usage) = guarded(m, key, "lowering", || lower_variant(fe, key))?;
    let vm = emit::validate(module).map_err(|e| validation_diagnostic(fe, key, e))?;
    let needs_text = if targets.contains(&Target::Wgsl) {
        match guarded(m, key, "checking WGSL's rules on", || Ok(emit::wgsl_rules::check(&vm)))? {
            emit::wgsl_rules::Verdict::Accepted => wgsl_check == WgslCheck::Reparse,
            emit::wgsl_rules::Verdict::NeedsFrontEnd => true,
            emit::wgsl_rules::Verdict::Refused(e) => return Err(wgsl_rule_diagnostic(fe, key, e)),
        }
    } else {
        false
    };
    // GLSL ES 3.00 has no sample mask: its module drops the fragments whose sample 0 the
    // mask clears, what the mask means at one sample.
    let es = if usage.sample_mask && targets.contains(&Target::GlslEs) {
        let lowering = lower::SampleMaskLowering::DiscardWhereSampleZeroIsClear;
        let (module, _) = guarded(m, key, "lowering", || lower_variant_with(fe, key, lowering))?;
        Some(emit::validate(module).map_err(|e| validation_diagnostic(fe, key, e))?)
    } else {
        None
    };
    let mut outputs = Vec::new();
    for &t in targets {
        let module = if t == Target::GlslEs { es.as_ref().unwrap_or(&vm) } else { &vm };
        let out = emit::emit(module, t).map_err(|e| backend_diagnostic(m, key, t, e))?;
        if t == Target::Wgsl && needs_text {
            let text = String::from_utf8_lossy(&out[0].bytes);
            if let Err(e) = naga::front::wgsl::parse_str(&text) {
                return Err(Diagnostic::internal(format!(
                    "internal compiler error: material `{}`, variant `{}`: the WGSL weft wrote does not parse: {}",
                    m.name,
                    key.display(m),
                    e.message()
                )));
            }
        }
        outputs.extend(out);
    }
    Ok(CompiledVariant { key: key.clone(), outputs, usage })
}

/// Specialises `key`'s variant of `fe` (sharing rewritten functions through
/// `fe.specialized`) and lowers it to a naga module, not yet validated. An error is internal:
/// the checker accepted the program.
pub fn lower_variant(fe: &Frontend, key: &VariantKey) -> Result<(naga::Module, crate::lower::Usage), Diagnostic> {
    lower_variant_with(fe, key, lower::SampleMaskLowering::Output)
}

/// [`lower_variant`] with `sample_mask` lowered as `mask_lowering` says.
pub fn lower_variant_with(
    fe: &Frontend,
    key: &VariantKey,
    mask_lowering: lower::SampleMaskLowering,
) -> Result<(naga::Module, crate::lower::Usage), Diagnostic> {
    let m = &fe.material;
    let internal = |e: String| {
        Diagnostic::internal(format!(
            "internal compiler error: material `{}`, variant `{}`: {e}",
            m.name,
            key.display(m)
        ))
    };
    let spec = specialize::specialize_with(&fe.program, m, key, &fe.specialized)
        .map_err(|e| internal(format!("specialisation: {e}")))?;
    lower::lower_with(m, &fe.program, &spec, mask_lowering).map_err(|e| internal(e.to_string()))
}

/// A variant WGSL refuses at shader creation, where naga's validator (and so every other
/// target) accepts it: a constant expression whose value WGSL cannot represent, or code
/// nested past what WGSL front ends parse.
fn wgsl_rule_diagnostic(fe: &Frontend, key: &VariantKey, e: emit::wgsl_rules::RuleError) -> Diagnostic {
    use emit::wgsl_rules::RuleKind;
    let m = &fe.material;
    let (code, what, label) = match e.kind {
        RuleKind::Constant => {
            (Code::ConstantEvaluation, "a constant expression WGSL cannot evaluate", "this constant expression")
        }
        RuleKind::Nesting => (Code::NestedTooDeep, "code nested deeper than WGSL parses", "the deepest expression"),
    };
    let d = Diagnostic::error(code, format!("variant `{}` of material `{}` has {what}", key.display(m), m.name));
    let span = Span::from_naga(e.span);
    let d = if span.is_none() { d } else { d.at(span, label) };
    d.note(e.message).note(match e.kind {
        RuleKind::Constant => {
            "WGSL evaluates every expression of constants when it creates the shader, and refuses it when \
                               one fails; the other targets would compute it at run time"
        }
        RuleKind::Nesting => "give an inner part of the expression a name with `let`",
    })
}

/// The dynamic "uber-shader" form of `fe` over `keys` (normally its selected static
/// variants): every static feature that varies across `keys` and sets no render state becomes
/// dynamic, so one module covers all of them and branches at run time on the uniform block.
/// Features that set render state (blend, depth, cull) stay static at their default.
/// Used to measure what static specialisation saves (`weft stats --uber`).
pub fn compile_uber_shader(
    mut fe: Frontend,
    keys: &[VariantKey],
    targets: &[Target],
) -> Result<CompiledVariant, Diagnostic> {
    // Features change mode below: what was specialised before no longer holds.
    fe.specialized = specialize::Cache::default();
    let m = &mut fe.material;
    for fi in variants::static_features(m) {
        let varies = keys.windows(2).any(|w| w[0].value(fi) != w[1].value(fi));
        if varies && m.features[fi].state.is_empty() {
            m.features[fi].mode = material::FeatureMode::Dynamic;
        }
    }
    let key = variants::default_key(&fe.material);
    compile_variant(&fe, &key, targets)
}

fn same_problem(a: &Diagnostic, b: &Diagnostic) -> bool {
    a.notes == b.notes
        && a.labels.iter().map(|l| l.span).eq(b.labels.iter().map(|l| l.span))
        && a.severity == b.severity
}

fn guarded<T>(
    m: &Material,
    key: &VariantKey,
    stage: &str,
    f: impl FnOnce() -> Result<T, Diagnostic>,
) -> Result<T, Diagnostic> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(Diagnostic::internal(format!(
                "internal compiler error while {stage} material `{}`, variant `{}`: {msg}",
                m.name,
                key.display(m)
            )))
        }
    }
}

fn validation_diagnostic(fe: &Frontend, key: &VariantKey, e: emit::EmitError) -> Diagnostic {
    let m = &fe.material;
    match e {
        emit::EmitError::Invalid { message, spans, function } => {
            // Entry points wrap the DSL stage functions.
            let dsl_name = match function.as_deref() {
                Some(lower::VS_ENTRY) => Some(check::VERTEX_MAIN),
                Some(lower::FS_ENTRY) => Some(check::FRAGMENT_MAIN),
                other => other,
            };
            let hook = dsl_name.and_then(|f| fe.program.function(f)).map(|i| &fe.program.functions[i]);
            let place = match (hook, function.as_deref()) {
                (Some(f), _) => {
                    format!(" in `{}` ([code] {} of material `{}`)", f.name, f.origin.hook, f.origin.material)
                }
                (None, Some(f)) => format!(" in `{f}`"),
                (None, None) => String::new(),
            };
            let mut d = Diagnostic::error(
                Code::NagaRejected,
                format!("naga rejected variant `{}` of material `{}`{place}", key.display(m), m.name),
            );
            let mut labelled = false;
            for (span, label) in spans {
                let s = Span::from_naga(span);
                if !s.is_none() {
                    d = if labelled { d.also(s, label) } else { d.at(s, label) };
                    labelled = true;
                }
            }
            if !labelled {
                if let Some(f) = hook {
                    d = d.at(f.span, "in this function");
                }
            }
            d.note(message)
        }
        other => Diagnostic::internal(format!(
            "internal compiler error: material `{}`, variant `{}`, naga validation: {other}",
            m.name,
            key.display(m)
        )),
    }
}

fn backend_diagnostic(m: &Material, key: &VariantKey, target: Target, e: emit::EmitError) -> Diagnostic {
    if let emit::EmitError::Tool { message } = e {
        return Diagnostic::error(Code::TargetToolFailed, message);
    }
    Diagnostic::internal(format!(
        "internal compiler error: material `{}`, variant `{}`, target {}: {e}",
        m.name,
        key.display(m),
        target.name()
    ))
}

/// `v` with its SPIR-V optimised as [`Options::optimize`] asks.
fn optimized(fe: &Frontend, mut v: CompiledVariant, options: &Options) -> Result<CompiledVariant, Diagnostic> {
    let Some(level) = options.optimize else { return Ok(v) };
    for o in v.outputs.iter_mut().filter(|o| o.target == Target::SpirV) {
        o.bytes = emit::spirv_opt::optimize(&o.bytes, level)
            .map_err(|e| backend_diagnostic(&fe.material, &v.key, Target::SpirV, e))?;
    }
    Ok(v)
}

/// Compiles the selected variants of a checked material, in parallel.
pub fn compile_material(fe: Frontend, options: &Options) -> Result<CompiledMaterial, Vec<Diagnostic>> {
    compile_material_streaming(fe, options, &|_| Ok(()), true)
}

/// The variants a build compiles for `fe` (its filter, `--all-variants`, a selection, a
/// shard), in canonical order, and the selection's keys that no longer exist.
pub fn variants_to_build(fe: &Frontend, options: &Options) -> Result<(Vec<VariantKey>, Vec<String>), Vec<Diagnostic>> {
    let (keys, skipped) = match &options.selection {
        Some(sel) => {
            let texts = sel.keys.get(&fe.material.name).map(Vec::as_slice).unwrap_or(&[]);
            variants::resolve(&fe.material, texts).map_err(|d| vec![d])?
        }
        None => (variants::selected(&fe.material, options.all_variants, options.max_variants)?, Vec::new()),
    };
    let keys: Vec<VariantKey> = match options.shard {
        Some(shard) => {
            keys.into_iter().enumerate().filter(|(i, _)| shard.has(&fe.material.name, *i)).map(|(_, k)| k).collect()
        }
        None => keys,
    };
    Ok((keys, skipped))
}

/// Variants compiled at a time by [`compile_material_streaming`]: enough to keep every core
/// busy, few enough that their outputs are a few MB.
pub const STREAM_CHUNK: usize = 64;

/// [`compile_material`] that hands each variant to `sink` as soon as it is compiled (a build
/// writes its files there) and, unless `keep_outputs`, then drops its outputs: memory holds
/// one chunk of [`STREAM_CHUNK`] variants' outputs, not the whole variant space. Every
/// variant is still compiled when some fail, so every problem is reported.
pub fn compile_material_streaming(
    fe: Frontend,
    options: &Options,
    sink: &(dyn Fn(&CompiledVariant) -> Result<(), Diagnostic> + Sync),
    keep_outputs: bool,
) -> Result<CompiledMaterial, Vec<Diagnostic>> {
    use rayon::prelude::*;
    let (keys, skipped) = variants_to_build(&fe, options)?;
    let mut variants = Vec::new();
    let mut diags: Vec<Diagnostic> = Vec::new();
    // The same problem in many variants is reported once, with a count.
    let mut repeats: Vec<usize> = Vec::new();
    for chunk in keys.chunks(STREAM_CHUNK) {
        let results: Vec<Result<CompiledVariant, Diagnostic>> = chunk
            .par_iter()
            .map(|k| {
                let mut v = compile_variant_checked(&fe, k, &options.targets, options.wgsl_check)
                    .and_then(|v| optimized(&fe, v, options))?;
                sink(&v)?;
                if !keep_outputs {
                    v.outputs = Vec::new();
                }
                Ok(v)
            })
            .collect();
        for r in results {
            match r {
                Ok(v) => variants.push(v),
                Err(d) => match diags.iter().position(|x| same_problem(x, &d)) {
                    Some(i) => repeats[i] += 1,
                    None => {
                        diags.push(d);
                        repeats.push(0);
                    }
                },
            }
        }
    }
    for (d, n) in diags.iter_mut().zip(repeats) {
        if n > 0 {
            d.notes.push(format!("the same error occurs in {n} more variant(s)"));
        }
    }
    if diags.is_empty() {
        Ok(CompiledMaterial { frontend: fe, variants, skipped })
    } else {
        Err(diags)
    }
}
