//! `weft stats`: per-variant shader cost from the SPIR-V, before and after `spirv-opt -O`,
//! and each material's all-default variant against the plain Standard.

use crate::Failure;
use std::path::{Path, PathBuf};
use weft_compiler::diag::{Diagnostic, SourceMap};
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

fn optimized(bytes: &[u8], dir: &Path) -> Option<SpirvStats> {
    let input = dir.join("in.spv");
    let output = dir.join("out.spv");
    std::fs::write(&input, bytes).ok()?;
    let ok = std::process::Command::new("spirv-opt")
        .arg("-O")
        .arg(&input)
        .arg("-o")
        .arg(&output)
        .output()
        .ok()?
        .status
        .success();
    if !ok {
        return None;
    }
    spirv_stats(&std::fs::read(&output).ok()?)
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

fn uber_table(files: &[PathBuf], all_variants: bool, budget: u64, dir: &Path) -> Result<(), Failure> {
    let user = |d: Vec<Diagnostic>| Failure { diags: d, sources: None };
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
            statics.extend(optimized(&v.outputs[0].bytes, dir));
        }
        let name = fe.material.name.clone();
        let uber = weft_compiler::compile_uber_shader(fe, &keys, &[Target::SpirV]).map_err(|d| vec![d]);
        let uber = located(&mut sources, uber)?;
        let (Some(u), false) = (optimized(&uber.outputs[0].bytes, dir), statics.len() < keys.len()) else {
            return Err(user(vec![Diagnostic::error("spirv-opt failed (is SPIRV-Tools installed?)")]));
        };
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
        weft_compiler::build::material_files(Path::new("materials"))
            .map_err(|d| Failure { diags: vec![d], sources: None })?
    } else {
        args.files
    };
    let tmp =
        tempfile::tempdir().map_err(|e| Failure { diags: vec![Diagnostic::error(e.to_string())], sources: None })?;
    if args.uber {
        return uber_table(&files, args.all_variants, args.max_variants, tmp.path());
    }
    let mut sources = SourceMap::new();
    println!(
        "| material | variant | instr | samples | ALU | branches | instr -O | samples -O | ALU -O | branches -O |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for f in &files {
        let fe = weft_compiler::load(&mut sources, f);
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
                cell(optimized(bytes, tmp.path()))
            );
        }
    }
    Ok(())
}
