//! Criterion benches of the compile side (see BENCHMARKS.md; `weft bench` prints the same
//! figures as one table with ratios). Run: `cargo bench -p weft-compiler`.
//!
//! Groups, each with its baseline in the same group so criterion's report compares them:
//! - `front_half`: our per-variant front half (lower + validate; parse + check is
//!   `parse_check`) against naga's WGSL front end parsing and validating the emitted WGSL
//!   of the same variant (what a WGSL-template approach pays per variant).
//! - `backends`: each back end on one validated module.
//! - `whole_set`: the bundled materials, cold, every variant and target, into a temp dir;
//!   and the incremental no-op rebuild.

use criterion::{criterion_group, criterion_main, Criterion};
use std::path::{Path, PathBuf};
use weft_compiler::diag::SourceMap;
use weft_compiler::internals::{lower, specialize};
use weft_compiler::{emit, variants, Options, Target};

fn materials() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../materials");
    weft_compiler::library::material_files(&dir).expect("bundled materials")
}

fn laser() -> weft_compiler::Frontend {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../materials/laser.toml");
    weft_compiler::load(&mut SourceMap::new(), &path).expect("laser loads")
}

fn parse_check(c: &mut Criterion) {
    let files = materials();
    c.bench_function("parse_check/all_materials", |b| {
        b.iter(|| {
            let (mut sources, mut parsed) = (SourceMap::new(), weft_compiler::ParseCache::default());
            files
                .iter()
                .map(|f| weft_compiler::load_with(&mut sources, &mut parsed, f).is_ok())
                .filter(|ok| *ok)
                .count()
        })
    });
}

fn front_half(c: &mut Criterion) {
    let fe = laser();
    let key = variants::default_key(&fe.material);
    let (module, _) = weft_compiler::lower_variant(&fe, &key).expect("lowers");
    let vm = emit::validate(module.clone()).expect("valid");
    let wgsl = String::from_utf8(emit::emit(&vm, Target::Wgsl).expect("wgsl")[0].bytes.clone()).expect("utf-8");
    let mut g = c.benchmark_group("front_half/laser_default");
    g.bench_function("weft_lower_validate", |b| {
        b.iter(|| {
            // A fresh specialisation each time, as the first variant of a build pays it.
            let spec = specialize::specialize(&fe.program, &fe.material, &key).expect("specialises");
            let (m, _) = lower::lower(&fe.material, &fe.program, &spec).expect("lowers");
            emit::validate(m).is_ok()
        })
    });
    g.bench_function("baseline_naga_wgsl_parse_validate", |b| {
        b.iter(|| {
            let m = naga::front::wgsl::parse_str(&wgsl).expect("parses");
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
                .validate(&m)
                .is_ok()
        })
    });
    g.finish();
    let mut g = c.benchmark_group("backends/laser_default");
    for t in Target::ALL {
        g.bench_function(t.name(), |b| b.iter(|| emit::emit(&vm, t).expect("emits").len()));
    }
    g.finish();
}

fn whole_set(c: &mut Criterion) {
    let files = materials();
    let mut g = c.benchmark_group("whole_set");
    g.sample_size(10);
    let tmp = tempfile::tempdir().expect("temp dir");
    let out = tmp.path().join("out");
    let cold = Options { incremental: false, ..Options::default() };
    g.bench_function("cold_all_targets", |b| {
        b.iter(|| weft_compiler::library::build_files(&files, &out, &cold).map(|s| s.files).unwrap_or(0))
    });
    weft_compiler::library::build_files(&files, &out, &Options::default()).expect("builds");
    g.bench_function("incremental_noop", |b| {
        b.iter(|| weft_compiler::library::build_files(&files, &out, &Options::default()).map(|s| s.reused).unwrap_or(0))
    });
    g.finish();
}

criterion_group!(benches, parse_check, front_half, whole_set);
criterion_main!(benches);
