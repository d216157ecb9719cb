//! `weft bench`: compile-side timings, every figure a ratio against a baseline measured in
//! the same run (nothing here is asserted; see BENCHMARKS.md).

use crate::Failure;
use std::path::PathBuf;
use std::time::{Duration, Instant};
use weft_compiler::diag::{Diagnostic, SourceMap};
use weft_compiler::{emit, lower, variants, Options, Target};

#[derive(clap::Args)]
pub struct BenchArgs {
    /// Material directory (default `materials`).
    pub dir: Option<PathBuf>,
    /// Repetitions of each measurement; the minimum is reported.
    #[arg(long, default_value_t = 5)]
    pub iterations: u32,
}

fn fail(msg: String) -> Failure {
    Failure { diags: vec![Diagnostic::error(msg)], sources: None }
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
    validate: Duration,
    backends: [Duration; 6],
    variants: usize,
    wgsl: Vec<String>,
    glsl_frag: Vec<(String, Vec<u8>)>,
}

fn stages(files: &[PathBuf], iterations: u32) -> Result<Stages, Failure> {
    let mut s = Stages::default();
    // Parse + check of every material in one compilation (shared files are parsed once).
    let (t, frontends) = best(iterations, || {
        let mut sources = SourceMap::new();
        files.iter().map(|f| weft_compiler::load(&mut sources, f)).collect::<Vec<_>>()
    });
    s.front = t;
    for fe in frontends {
        let fe = fe.map_err(|d| Failure { diags: d, sources: None })?;
        let keys = variants::selected(&fe.material, false, variants::DEFAULT_VARIANT_BUDGET)
            .map_err(|d| Failure { diags: d, sources: None })?;
        for key in keys {
            s.variants += 1;
            let (t, r) = best(iterations, || lower::lower(&fe.material, &fe.program, &key));
            let (module, _) = r.map_err(|d| Failure { diags: vec![d], sources: None })?;
            s.lower += t;
            let (t, vm) = best(iterations, || emit::validate(module.clone()));
            let vm = vm.map_err(|e| fail(e.to_string()))?;
            s.validate += t;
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
    let (t, r) =
        best(iterations, || pool.install(|| weft_compiler::build::build_files(files, &out, &Options::default())));
    r.map_err(|f| Failure { diags: f.diagnostics, sources: Some(f.sources) })?;
    Ok(t)
}

fn rayon_pool(threads: usize) -> Result<rayon::ThreadPool, Failure> {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| fail(e.to_string()))
}

pub fn run(args: BenchArgs) -> Result<(), Failure> {
    let dir = args.dir.unwrap_or_else(|| PathBuf::from("materials"));
    let files = weft_compiler::build::material_files(&dir).map_err(|d| Failure { diags: vec![d], sources: None })?;
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let n = args.iterations;
    println!("weft bench: {} materials in {}, best of {n}, {cores} cores", files.len(), dir.display());

    let one = whole_build(&files, 1, n)?;
    let all = whole_build(&files, cores, n)?;
    let s = stages(&files, n)?;
    let backends: Duration = s.backends.iter().sum();
    let compile = s.front + s.lower + s.validate + backends;
    let per_variant_front = (s.front + s.lower + s.validate) / s.variants.max(1) as u32;

    // Baseline A: what a WGSL-template approach pays per variant: parse + validate the WGSL.
    let (base_a, _) = best(n, || {
        for text in &s.wgsl {
            if let Ok(m) = naga::front::wgsl::parse_str(text) {
                let _ = naga::valid::Validator::new(
                    naga::valid::ValidationFlags::all(),
                    naga::valid::Capabilities::default(),
                )
                .validate(&m);
            }
        }
    });
    let base_a_per = base_a / s.wgsl.len().max(1) as u32;

    // Baseline B: glslangValidator compiling each GLSL fragment shader to SPIR-V.
    let tmp = tempfile::tempdir().map_err(|e| fail(e.to_string()))?;
    let mut glslang = Duration::ZERO;
    let mut glslang_ok = true;
    for (name, bytes) in &s.glsl_frag {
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
    let glslang_per = glslang / s.glsl_frag.len().max(1) as u32;
    let ours_per = compile / s.variants.max(1) as u32;

    let row = |what: &str, value: String, goal: &str| println!("| {what} | {value} | {goal} |");
    println!("\n| measure | value | goal |\n|---|---|---|");
    row("variants x targets", format!("{} x {}", s.variants, Target::ALL.len()), "");
    row("whole set, cold, 1 thread", format!("{:.1} ms", ms(one)), "< 1000 ms");
    row(&format!("whole set, cold, {cores} threads"), format!("{:.1} ms", ms(all)), "< 1000 ms");
    row("parse + check (all materials)", format!("{:.2} ms", ms(s.front)), "");
    row("lowering (all variants)", format!("{:.2} ms", ms(s.lower)), "");
    row("validation (all variants)", format!("{:.2} ms", ms(s.validate)), "");
    for (i, t) in Target::ALL.iter().enumerate() {
        row(&format!("back end {}", t.name()), format!("{:.2} ms", ms(s.backends[i])), "");
    }
    row("total compile / back ends only", format!("{:.2}", compile.as_secs_f64() / backends.as_secs_f64()), "<= 2.0");
    row(
        "front half per variant / naga WGSL parse+validate per variant (A)",
        format!(
            "{:.3} ({:.3} ms / {:.3} ms)",
            per_variant_front.as_secs_f64() / base_a_per.as_secs_f64(),
            ms(per_variant_front),
            ms(base_a_per)
        ),
        "<= 0.333",
    );
    row(
        "glslangValidator per fragment / our whole compile per variant (B)",
        format!(
            "{:.1}x ({:.2} ms / {:.3} ms){}",
            glslang_per.as_secs_f64() / ours_per.as_secs_f64(),
            ms(glslang_per),
            ms(ours_per),
            if glslang_ok { "" } else { " (glslang failed on some)" }
        ),
        ">= 30x",
    );

    Ok(())
}
