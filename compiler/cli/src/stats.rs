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

pub fn run(args: StatsArgs) -> Result<(), Failure> {
    let files = if args.files.is_empty() {
        weft_compiler::build::material_files(Path::new("materials"))
            .map_err(|d| Failure { diags: vec![d], sources: None })?
    } else {
        args.files
    };
    let tmp =
        tempfile::tempdir().map_err(|e| Failure { diags: vec![Diagnostic::error(e.to_string())], sources: None })?;
    let mut sources = SourceMap::new();
    println!(
        "| material | variant | instr | samples | ALU | branches | instr -O | samples -O | ALU -O | branches -O |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for f in &files {
        let fe = weft_compiler::load(&mut sources, f).map_err(|d| Failure { diags: d, sources: None })?;
        let keys = variants::selected(&fe.material, args.all_variants, u64::MAX)
            .map_err(|d| Failure { diags: d, sources: None })?;
        for key in keys {
            let v = weft_compiler::compile_variant(&fe, &key, &[Target::SpirV])
                .map_err(|d| Failure { diags: vec![d], sources: None })?;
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
