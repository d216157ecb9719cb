//! `weft stats`: per-variant shader cost from the SPIR-V, before and after `spirv-opt -O`,
//! and each material's all-default variant against the plain Standard.

use crate::Failure;
use std::path::{Path, PathBuf};
use weft_compiler::diag::{Code, Diagnostic, SourceMap};
use weft_compiler::stats::{spirv_stats, SpirvStats};
use weft_compiler::{variants, Target};

#[derive(clap::Args)]
pub struct StatsArgs {
    /// Material files (default: every `*.toml` in `materials`).
    pub files: Vec<PathBuf>,
    /// Every allowed variant, not only the default filter.
    #[arg(long)]
    pub all_variants: bool,
    /// Instead of the per-variant table: each material's static variants against one dynamic
    /// uber-shader built from the same source (every varying feature branched at run time).
    #[arg(long)]
    pub uber: bool,
    /// Refuse materials with more static variants than this.
    #[arg(long, default_value_t = variants::DEFAULT_VARIANT_BUDGET)]
    pub max_variants: u64,
}

/// Diagnostics rendered against the sources they point into.
fn located<T>(sources: &mut SourceMap, r: Result<T, Vec<Diagnostic>>) -> Result<T, Failure> {
    r.map_err(|diags| Failure { diags, sources: Some(std::mem::take(sources)) })
}

/// Counts after spirv-opt -O (through the `spirv-tools` crate on the installed SPIRV-Tools,
/// as `weft build --optimize performance` runs it).
fn optimized(bytes: &[u8]) -> Result<SpirvStats, Failure> {
    let fail = |message: String| Failure { diags: vec![Diagnostic::error(Code::CommandLine, message)], sources: None };
    let out = weft_compiler::emit::spirv_opt::optimize(bytes, weft_compiler::emit::Optimize::Performance)
        .map_err(|e| fail(e.to_string()))?;
    spirv_stats(&out).ok_or_else(|| fail("spirv-opt wrote a module weft cannot read".into()))
}

fn cell(s: Option<SpirvStats>) -> String {
    match s {
        Some(s) => format!("{} | {} | {} | {}", s.instructions, s.samples, s.alu, s.branches),
        None => "- | - | - | -".into(),
    }
}

/// Mean of the static variants' counts.
fn mean(list: &[SpirvStats]) -> [f64; 4] {
    let n = list.len().max(1) as f64;
    let sum = |f: fn(&SpirvStats) -> usize| list.iter().map(f).sum::<usize>() as f64 / n;
    [sum(|s| s.instructions), sum(|s| s.samples), sum(|s| s.alu), sum(|s| s.branches)]
}

fn uber_table(files: &[PathBuf], all_variants: bool, budget: u64) -> Result<(), Failure> {
    println!("Static variants (mean, after spirv-opt -O) against one dynamic uber-shader (after -O).");
    println!();
    println!("| material | static variants | instr | samples | ALU | branches | uber instr | samples | ALU | branches | uber / static instr | ALU |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for f in files {
        let mut sources = SourceMap::new();
        let fe = weft_compiler::load(&mut sources, f);
        let fe = located(&mut sources, fe)?;
        let keys = variants::selected(&fe.material, all_variants, budget);
        let keys = located(&mut sources, keys)?;
        let mut statics = Vec::new();
        for key in &keys {
            let v = weft_compiler::compile_variant(&fe, key, &[Target::SpirV]).map_err(|d| vec![d]);
            let v = located(&mut sources, v)?;
            statics.push(optimized(&v.outputs[0].bytes)?);
        }
        let name = fe.material.name.clone();
        let uber = weft_compiler::compile_uber_shader(fe, &keys, &[Target::SpirV]).map_err(|d| vec![d]);
        let uber = located(&mut sources, uber)?;
        let u = optimized(&uber.outputs[0].bytes)?;
        let s = mean(&statics);
        println!(
            "| {name} | {} | {:.0} | {:.1} | {:.0} | {:.1} | {} | {} | {} | {} | {:.2} | {:.2} |",
            keys.len(),
            s[0],
            s[1],
            s[2],
            s[3],
            u.instructions,
            u.samples,
            u.alu,
            u.branches,
            u.instructions as f64 / s[0],
            u.alu as f64 / s[2],
        );
    }
    Ok(())
}

pub fn run(args: StatsArgs) -> Result<(), Failure> {
    let files = if args.files.is_empty() {
        weft_compiler::library::material_files(Path::new("materials"))
            .map_err(|d| Failure { diags: vec![d], sources: None })?
    } else {
        args.files
    };
    if args.uber {
        return uber_table(&files, args.all_variants, args.max_variants);
    }
    let mut sources = SourceMap::new();
    println!(
        "| material | variant | instr | samples | ALU | branches | instr -O | samples -O | ALU -O | branches -O |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut parsed = weft_compiler::ParseCache::default();
    for f in &files {
        let fe = weft_compiler::load_with(&mut sources, &mut parsed, f);
        let fe = located(&mut sources, fe)?;
        let keys = variants::selected(&fe.material, args.all_variants, args.max_variants);
        let keys = located(&mut sources, keys)?;
        for key in keys {
            let v = weft_compiler::compile_variant(&fe, &key, &[Target::SpirV]).map_err(|d| vec![d]);
            let v = located(&mut sources, v)?;
            let bytes = &v.outputs[0].bytes;
            println!(
                "| {} | {} | {} | {} |",
                fe.material.name,
                key.display(&fe.material),
                cell(spirv_stats(bytes)),
                cell(Some(optimized(bytes)?))
            );
        }
    }
    Ok(())
}
