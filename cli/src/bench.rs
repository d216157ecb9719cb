//! `weft bench`: compile-side timings, every figure a ratio against a baseline measured in
//! the same run (nothing here is asserted; see BENCHMARKS.md).

use crate::Failure;
use std::path::PathBuf;
use std::time::{Duration, Instant};
use weft_compiler::diag::{Code, Diagnostic, SourceMap};
use weft_compiler::internals::{lower, specialize};
use weft_compiler::{emit, variants, Options, Target};

#[derive(clap::Args)]
pub struct BenchArgs {
    /// Material directory (default `materials`).
    pub dir: Option<PathBuf>,
    /// Repetitions of each measurement; the minimum is reported.
    #[arg(long, default_value_t = 5)]
    pub iterations: u32,
    /// Instead: the full variant space (`--all-variants`), the whole build against naga's
    /// back ends alone on the same variants (the floor of a compile that writes every file),
    /// both on one thread, best of --iterations (at most 3).
    #[arg(long)]
    pub full_space: bool,
    /// Instead of the compile side: render each material's default variant on the sphere
    /// and time it (lavapipe without a GPU), plus shell passes instanced against separate draws.
    #[cfg(feature = "render")]
    #[arg(long)]
    pub render: bool,
    /// Instead: each material's first frame on a cold library (its pipelines compiled in the
    /// frame) and after `Renderer::prewarm`, against a steady frame of the same scene.
    #[cfg(feature = "render")]
    #[arg(long)]
    pub first_frame: bool,
    /// With --first-frame: load the driver's pipeline cache from DIR first and save it after
    /// (Vulkan), so a second run measures first frames with last run's pipelines.
    #[cfg(feature = "render")]
    #[arg(long, value_name = "DIR")]
    pub pipeline_cache: Option<PathBuf>,
    /// Instead: each material's stability in motion (a camera orbit and a light sweep at one
    /// sample, with the default anti-aliasing and 8x8 supersampled): ꟻLIP against the
    /// reference, temporal flicker, frame times. --size defaults to 128 here.
    #[cfg(feature = "render")]
    #[arg(long)]
    pub stability: bool,
    /// With --stability: frames in each sequence.
    #[cfg(feature = "render")]
    #[arg(long, default_value_t = 12)]
    pub frames: u32,
    /// Image size for --render and --first-frame (default 1024) and --stability (default 128).
    #[cfg(feature = "render")]
    #[arg(long)]
    pub size: Option<u32>,
}

fn fail(msg: String) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, msg)], sources: None }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1000.0
}

/// Minimum over `n` runs of `f`.
fn best<T>(n: u32, mut f: impl FnMut() -> T) -> (Duration, T) {
    let mut out = None;
    let mut min = Duration::MAX;
    for _ in 0..n.max(1) {
        let t = Instant::now();
        let v = f();
        min = min.min(t.elapsed());
        out = Some(v);
    }
    (min, out.expect("at least one run"))
}

#[derive(Default)]
struct Stages {
    front: Duration,
    lower: Duration,
    /// The specialisation stage alone (included in `lower`).
    specialize: Duration,
    validate: Duration,
    /// WGSL's creation-time rules on the validated modules (`emit::wgsl_rules`).
    wgsl_rules: Duration,
    backends: [Duration; 6],
    variants: usize,
    wgsl: Vec<String>,
    glsl_frag: Vec<(String, Vec<u8>)>,
}

fn stages(files: &[PathBuf], iterations: u32) -> Result<Stages, Failure> {
    let mut s = Stages::default();
    // Parse + check of every material in one compilation (shared files are parsed once).
    let (t, frontends) = best(iterations, || {
        let (mut sources, mut parsed) = (SourceMap::new(), weft_compiler::ParseCache::default());
        files.iter().map(|f| weft_compiler::load_with(&mut sources, &mut parsed, f)).collect::<Vec<_>>()
    });
    s.front = t;
    for fe in frontends {
        let fe = fe.map_err(|d| Failure { diags: d, sources: None })?;
        let keys = variants::selected(&fe.material, false, variants::DEFAULT_VARIANT_BUDGET)
            .map_err(|d| Failure { diags: d, sources: None })?;
        // Lowering as a build does it: every variant of the material in turn, sharing one
        // specialisation cache (a fresh one per iteration).
        let (t, _) = best(iterations, || {
            let cache = specialize::Cache::default();
            keys.iter()
                .map(|k| specialize::specialize_with(&fe.program, &fe.material, k, &cache).map(|s| s.order.len()))
                .collect::<Vec<_>>()
        });
        s.specialize += t;
        let (t, modules) = best(iterations, || {
            let cache = specialize::Cache::default();
            keys.iter()
                .map(|k| {
                    let spec = specialize::specialize_with(&fe.program, &fe.material, k, &cache)
                        .map_err(|e| Diagnostic::internal(e.to_string()))?;
                    lower::lower(&fe.material, &fe.program, &spec).map_err(|e| Diagnostic::internal(e.to_string()))
                })
                .collect::<Result<Vec<_>, _>>()
        });
        s.lower += t;
        let modules = modules.map_err(|d| Failure { diags: vec![d], sources: None })?;
        for (key, (module, _)) in keys.iter().zip(modules) {
            s.variants += 1;
            // Validation takes the module by value: the copies are made outside the timing.
            let mut copies = vec![module; iterations.max(1) as usize];
            let (t, vm) = best(iterations, || emit::validate(copies.pop().expect("one copy per iteration")));
            let vm = vm.map_err(|e| fail(e.to_string()))?;
            s.validate += t;
            let (t, verdict) = best(iterations, || emit::wgsl_rules::check(&vm));
            if !matches!(verdict, emit::wgsl_rules::Verdict::Accepted) {
                return Err(fail(format!("{}: WGSL rules: {verdict:?}", fe.material.name)));
            }
            s.wgsl_rules += t;
            for (i, target) in Target::ALL.iter().enumerate() {
                let (t, out) = best(iterations, || emit::emit(&vm, *target));
                let out = out.map_err(|e| fail(e.to_string()))?;
                s.backends[i] += t;
                match target {
                    Target::Wgsl => s.wgsl.push(String::from_utf8_lossy(&out[0].bytes).to_string()),
                    Target::Glsl => {
                        if let Some(o) = out.iter().find(|o| o.stage == Some(emit::Stage::Fragment)) {
                            s.glsl_frag.push((
                                format!("{}-{}", fe.material.name, key.file_stem(&fe.material)),
                                o.bytes.clone(),
                            ));
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    Ok(s)
}

fn whole_build(files: &[PathBuf], threads: usize, iterations: u32) -> Result<Duration, Failure> {
    let pool = rayon_pool(threads)?;
    let tmp = tempfile::tempdir().map_err(|e| fail(e.to_string()))?;
    let out = tmp.path().join("out");
    let cold = Options { incremental: false, ..Options::default() };
    let (t, r) = best(iterations, || pool.install(|| weft_compiler::library::build_files(files, &out, &cold)));
    r.map_err(|f| Failure { diags: f.diagnostics, sources: Some(f.sources) })?;
    Ok(t)
}

/// Incremental `weft build` on a copy of the set: nothing changed (a no-op), and one
/// material edited (only its variants compile). Returns (no-op, touched, touched material,
/// its variants compiled).
fn incremental_builds(files: &[PathBuf], iterations: u32) -> Result<(Duration, Duration, String, usize), Failure> {
    let tmp = tempfile::tempdir().map_err(|e| fail(e.to_string()))?;
    let dir = tmp.path().join("materials");
    std::fs::create_dir_all(&dir).map_err(|e| fail(e.to_string()))?;
    let mut copies = Vec::new();
    for f in files {
        let to = dir.join(f.file_name().ok_or_else(|| fail(format!("{} has no file name", f.display())))?);
        std::fs::copy(f, &to).map_err(|e| fail(format!("copy {}: {e}", f.display())))?;
        copies.push(to);
    }
    let out = tmp.path().join("out");
    let build = || {
        weft_compiler::library::build_files(&copies, &out, &Options::default())
            .map_err(|f| Failure { diags: f.diagnostics, sources: Some(f.sources) })
    };
    build()?;
    let (noop, r) = best(iterations, build);
    r?;
    // Edit one material: the smallest file that extends a material of the folder rather than
    // a built-in.
    let size = |p: &&PathBuf| std::fs::metadata(p).map_or(u64::MAX, |m| m.len());
    let extends = |p: &&PathBuf| {
        std::fs::read_to_string(p).is_ok_and(|t| t.contains("\nextends = \"") && !t.contains("\nextends = \"weft:"))
    };
    let victim = copies
        .iter()
        .filter(extends)
        .min_by_key(size)
        .or(copies.last())
        .cloned()
        .ok_or_else(|| fail("no materials".into()))?;
    let original = std::fs::read_to_string(&victim).map_err(|e| fail(e.to_string()))?;
    let mut edit = 0u32;
    let (touched, r) = best(iterations, || {
        edit += 1;
        std::fs::write(&victim, format!("{original}\n# edit {edit}\n")).map_err(|e| fail(e.to_string()))?;
        build()
    });
    let summary = r?;
    let name = victim.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
    Ok((noop, touched, name, summary.compiled_variants))
}

/// `weft bench --full-space`: every variant of every material, one thread, best of
/// `iterations` (at most 3: one build writes about 600 MB). The floor is naga's back ends on
/// the modules the build validated, with nothing else: no front end, no lowering, no WGSL
/// check, no hashing, no files.
fn full_space(files: &[PathBuf], iterations: u32) -> Result<(), Failure> {
    let n = iterations.clamp(1, 3);
    let pool = rayon_pool(1)?;
    let all = Options { incremental: false, all_variants: true, ..Options::default() };
    let (build, summary) = best(n, || {
        let tmp = tempfile::tempdir().map_err(|e| fail(e.to_string()))?;
        pool.install(|| weft_compiler::library::build_files(files, &tmp.path().join("out"), &all))
            .map_err(|f| Failure { diags: f.diagnostics, sources: Some(f.sources) })
    });
    let summary = summary?;
    let (mut sources, mut parsed) = (SourceMap::new(), weft_compiler::ParseCache::default());
    let mut modules = Vec::new();
    for f in files {
        let fe =
            weft_compiler::load_with(&mut sources, &mut parsed, f).map_err(|d| Failure { diags: d, sources: None })?;
        let keys = variants::selected(&fe.material, true, variants::DEFAULT_VARIANT_BUDGET)
            .map_err(|d| Failure { diags: d, sources: None })?;
        for key in keys {
            let (module, _) =
                weft_compiler::lower_variant(&fe, &key).map_err(|d| Failure { diags: vec![d], sources: None })?;
            modules.push(emit::validate(module).map_err(|e| fail(e.to_string()))?);
        }
    }
    let mut floor = [Duration::MAX; 6];
    let mut bytes = 0u64;
    for _ in 0..n {
        let mut run = [Duration::ZERO; 6];
        bytes = 0;
        for vm in &modules {
            for (i, target) in Target::ALL.iter().enumerate() {
                let t = Instant::now();
                let out = emit::emit(vm, *target).map_err(|e| fail(e.to_string()))?;
                run[i] += t.elapsed();
                bytes += out.iter().map(|o| o.bytes.len() as u64).sum::<u64>();
            }
        }
        for (f, r) in floor.iter_mut().zip(run) {
            *f = (*f).min(r);
        }
    }
    let floor_sum: Duration = floor.iter().sum();
    println!(
        "weft bench --full-space: {} variants x {} targets, 1 thread, best of {n}",
        modules.len(),
        Target::ALL.len()
    );
    println!("\n| measure | value |\n|---|---|");
    println!("| `weft build --all-variants` (front end, lowering, validation, WGSL rules, 6 back ends, hashing, {} files, {} bytes) | {:.2} s |", summary.files, summary.bytes, build.as_secs_f64());
    for (i, t) in Target::ALL.iter().enumerate() {
        println!("| naga back end {} alone | {:.2} s |", t.name(), floor[i].as_secs_f64());
    }
    println!("| naga back ends alone, all six ({} bytes of output) | {:.2} s |", bytes, floor_sum.as_secs_f64());
    println!("| build / back ends alone | {:.2} | <= 1.3 |", build.as_secs_f64() / floor_sum.as_secs_f64().max(1e-9));
    Ok(())
}

fn rayon_pool(threads: usize) -> Result<rayon::ThreadPool, Failure> {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| fail(e.to_string()))
}

pub fn run(args: BenchArgs) -> Result<(), Failure> {
    let dir = args.dir.unwrap_or_else(|| PathBuf::from("materials"));
    let files = weft_compiler::library::material_files(&dir).map_err(|d| Failure { diags: vec![d], sources: None })?;
    #[cfg(feature = "render")]
    if args.render {
        return crate::render_bench::run(&files, args.size.unwrap_or(1024), args.iterations);
    }
    #[cfg(feature = "render")]
    if args.first_frame {
        let size = args.size.unwrap_or(1024);
        return crate::render_bench::first_frame(&files, size, args.iterations, args.pipeline_cache.as_deref());
    }
    #[cfg(feature = "render")]
    if args.stability {
        return crate::stability::run(&files, args.size.unwrap_or(128), args.frames);
    }
    if args.full_space {
        return full_space(&files, args.iterations);
    }
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    println!("weft bench: {} materials in {}, best of {}, {cores} cores", files.len(), dir.display(), args.iterations);
    let measured = compile_side(&files, cores, args.iterations)?;
    print_compile_side(&measured);
    Ok(())
}

/// The compile side's figures, each with the baseline measured in the same run.
struct CompileSide {
    cores: usize,
    /// Whole cold builds on one thread and on `cores`.
    one: Duration,
    all: Duration,
    /// Incremental: a no-op rebuild, and one material (`victim`, `recompiled` variants) edited.
    noop: Duration,
    touched: Duration,
    victim: String,
    recompiled: usize,
    stages: Stages,
    /// Baseline A: naga's WGSL front end plus validation, per variant.
    naga_wgsl_per_variant: Duration,
    /// What `--reparse-wgsl` (and every test) spends re-parsing the WGSL, all variants.
    reparse: Duration,
    /// Baseline B: glslangValidator per GLSL fragment shader, and whether it accepted all.
    glslang_per_fragment: Duration,
    glslang_ok: bool,
}

fn compile_side(files: &[PathBuf], cores: usize, n: u32) -> Result<CompileSide, Failure> {
    let one = whole_build(files, 1, n)?;
    let all = whole_build(files, cores, n)?;
    let (noop, touched, victim, recompiled) = incremental_builds(files, n)?;
    let stages = stages(files, n)?;
    // Baseline A: what a WGSL-template approach pays per variant: parse + validate the WGSL.
    let (naga_wgsl, _) = best(n, || {
        for text in &stages.wgsl {
            if let Ok(m) = naga::front::wgsl::parse_str(text) {
                let _ = naga::valid::Validator::new(
                    naga::valid::ValidationFlags::all(),
                    naga::valid::Capabilities::default(),
                )
                .validate(&m);
            }
        }
    });
    let (reparse, _) = best(n, || {
        for text in &stages.wgsl {
            let _ = naga::front::wgsl::parse_str(text);
        }
    });
    let (glslang, glslang_ok) = glslang_fragments(&stages.glsl_frag)?;
    Ok(CompileSide {
        cores,
        one,
        all,
        noop,
        touched,
        victim,
        recompiled,
        naga_wgsl_per_variant: naga_wgsl / stages.wgsl.len().max(1) as u32,
        reparse,
        glslang_per_fragment: glslang / stages.glsl_frag.len().max(1) as u32,
        glslang_ok,
        stages,
    })
}

/// Baseline B: glslangValidator compiling each GLSL fragment shader to SPIR-V, in all, and
/// whether every one compiled.
fn glslang_fragments(fragments: &[(String, Vec<u8>)]) -> Result<(Duration, bool), Failure> {
    let tmp = tempfile::tempdir().map_err(|e| fail(e.to_string()))?;
    let mut glslang = Duration::ZERO;
    let mut glslang_ok = true;
    for (name, bytes) in fragments {
        let p = tmp.path().join(format!("{name}.frag"));
        std::fs::write(&p, bytes).map_err(|e| fail(e.to_string()))?;
        let (t, status) = best(1, || {
            std::process::Command::new("glslangValidator")
                .arg("-G")
                .arg(&p)
                .arg("-o")
                .arg(tmp.path().join("x.spv"))
                .output()
        });
        glslang_ok &= status.map(|o| o.status.success()).unwrap_or(false);
        glslang += t;
    }
    Ok((glslang, glslang_ok))
}

fn print_compile_side(m: &CompileSide) {
    let s = &m.stages;
    let backends: Duration = s.backends.iter().sum();
    let front_half = s.front + s.lower + s.validate + s.wgsl_rules;
    let compile = front_half + backends;
    let per_variant_front = front_half / s.variants.max(1) as u32;
    let ours_per = compile / s.variants.max(1) as u32;
    let (one, cores) = (m.one, m.cores);

    let row = |what: &str, value: String, goal: &str| println!("| {what} | {value} | {goal} |");
    println!("\n| measure | value | goal |\n|---|---|---|");
    row("variants x targets", format!("{} x {}", s.variants, Target::ALL.len()), "");
    row("whole set, cold, 1 thread", format!("{:.1} ms", ms(one)), "< 1000 ms");
    row(&format!("whole set, cold, {cores} threads"), format!("{:.1} ms", ms(m.all)), "< 1000 ms");
    row("incremental: nothing changed (no-op rebuild)", format!("{:.1} ms", ms(m.noop)), "");
    row(
        &format!("incremental: `{}` edited ({} variants recompiled)", m.victim, m.recompiled),
        format!("{:.1} ms", ms(m.touched)),
        "only its variants",
    );
    row("parse + check (all materials)", format!("{:.2} ms", ms(s.front)), "");
    row("lowering (all variants)", format!("{:.2} ms", ms(s.lower)), "");
    row("of which specialisation (all variants)", format!("{:.2} ms", ms(s.specialize)), "");
    row("validation (all variants)", format!("{:.2} ms", ms(s.validate)), "");
    row("WGSL creation-time rules (all variants)", format!("{:.2} ms", ms(s.wgsl_rules)), "");
    for (i, t) in Target::ALL.iter().enumerate() {
        row(&format!("back end {}", t.name()), format!("{:.2} ms", ms(s.backends[i])), "");
    }
    let share = |t: Duration| {
        format!("{:.2} ms / {:.1} ms = {:.1}%", ms(t), ms(one), 100.0 * t.as_secs_f64() / one.as_secs_f64())
    };
    row("WGSL creation-time rules in every build (all variants) / whole set, 1 thread", share(s.wgsl_rules), "<= 5%");
    row(
        "the text re-parse instead (`--reparse-wgsl`: naga's WGSL front end, all variants) / whole set",
        share(m.reparse),
        "",
    );
    row("total compile / back ends only", format!("{:.2}", compile.as_secs_f64() / backends.as_secs_f64()), "<= 2.0");
    row(
        "front half per variant / naga WGSL parse+validate per variant (A)",
        format!(
            "{:.3} ({:.3} ms / {:.3} ms)",
            per_variant_front.as_secs_f64() / m.naga_wgsl_per_variant.as_secs_f64(),
            ms(per_variant_front),
            ms(m.naga_wgsl_per_variant)
        ),
        "<= 0.30",
    );
    row(
        "glslangValidator per fragment / our whole compile per variant (B)",
        format!(
            "{:.1}x ({:.2} ms / {:.3} ms){}",
            m.glslang_per_fragment.as_secs_f64() / ours_per.as_secs_f64(),
            ms(m.glslang_per_fragment),
            ms(ours_per),
            if m.glslang_ok { "" } else { " (glslang failed on some)" }
        ),
        ">= 30x",
    );
}
