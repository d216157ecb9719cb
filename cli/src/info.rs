//! `weft info`: what a compiled library holds, or one of its files.

use crate::{usage, Failure};
use std::io::Write;
use std::path::PathBuf;
use weft_compiler::diag::Diagnostic;

#[derive(clap::Args)]
pub struct InfoArgs {
    /// The library (default `shaders-out`).
    pub lib: Option<PathBuf>,
    /// One material in detail.
    pub material: Option<String>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Print one file: the material (with --variant, --target, --stage).
    #[arg(long, value_name = "MATERIAL")]
    pub print: Option<String>,
    /// The variant of --print: a key, partial keys allowed (default: the default variant).
    #[arg(long, default_value = "default")]
    pub variant: String,
    /// The target of --print.
    #[arg(long, default_value = "wgsl")]
    pub target: String,
    /// vertex | fragment, for the per-stage targets.
    #[arg(long)]
    pub stage: Option<String>,
}

pub fn run(args: InfoArgs) -> Result<(), Failure> {
    let InfoArgs { lib, material, json, print, variant, target, stage } = args;
    let fail = |d: Diagnostic| Failure::from(vec![d]);
    let lib = weft_compiler::info::open(&lib.unwrap_or_else(|| PathBuf::from("shaders-out"))).map_err(fail)?;
    let mut stdout = std::io::stdout();
    if let Some(m) = print {
        let bytes = lib.file(&m, &variant, &target, stage.as_deref()).map_err(fail)?;
        return stdout.write_all(&bytes).map_err(|e| usage(format!("cannot write to stdout: {e}")));
    }
    let text = if json {
        serde_json::to_string_pretty(&lib.to_json(material.as_deref()).map_err(fail)?)
            .map_err(|e| usage(e.to_string()))?
            + "\n"
    } else {
        lib.to_text(material.as_deref()).map_err(fail)?
    };
    stdout.write_all(text.as_bytes()).map_err(|e| usage(format!("cannot write to stdout: {e}")))
}
