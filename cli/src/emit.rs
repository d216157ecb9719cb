//! `weft emit`: one output of one variant on stdout.

use crate::{parse_targets, usage, Failure};
use std::io::Write;
use std::path::{Path, PathBuf};
use weft_compiler::diag::{Code, Diagnostic, SourceMap};
use weft_compiler::{variants, Target};

#[derive(clap::Args)]
pub struct EmitArgs {
    pub file: PathBuf,
    /// Full or partial key, e.g. `curve=sin,control=custom` (others take their default).
    #[arg(long, default_value = "")]
    pub variant: String,
    /// A target (wgsl, spirv, glsl, glsl-es, hlsl, msl, hlsl-direct), or `specialized`: the
    /// variant's program after the specialisation stage, as DSL-like text.
    #[arg(long, default_value = "wgsl")]
    pub target: String,
    /// For per-stage targets (GLSL): vertex or fragment.
    #[arg(long)]
    pub stage: Option<String>,
}

pub fn run(args: EmitArgs, sources: &mut SourceMap) -> Result<(), Failure> {
    emit(sources, &args.file, &args.variant, &args.target, args.stage.as_deref())
}

fn emit(sources: &mut SourceMap, file: &Path, variant: &str, target: &str, stage: Option<&str>) -> Result<(), Failure> {
    let specialized = target == "specialized";
    let target = if specialized { Target::Wgsl } else { parse_targets(Some(vec![target.to_string()]))?[0] };
    let fe = load(sources, file)?;
    let key = variants::parse_key(&fe.material, variant)
        .map_err(|m| Failure::from(vec![Diagnostic::error(Code::NotAVariantKey, m)]))?;
    if specialized {
        // What the variant computes once its static features are folded (what lowering reads).
        let text = fe.specialized_text(&key).map_err(|d| Failure::from(vec![d]))?;
        return std::io::stdout().write_all(text.as_bytes()).map_err(|e| usage(format!("cannot write to stdout: {e}")));
    }
    let v = weft_compiler::compile_variant(&fe, &key, &[target]).map_err(|d| vec![d])?;
    let stage = match stage {
        None => None,
        Some("vertex") => Some(weft_compiler::emit::Stage::Vertex),
        Some("fragment") => Some(weft_compiler::emit::Stage::Fragment),
        Some(other) => return Err(usage(format!("unknown stage `{other}`; expected vertex or fragment"))),
    };
    let picked: Vec<_> =
        v.outputs.iter().filter(|o| stage.is_none() || o.stage.is_none() || o.stage == stage).collect();
    if picked.len() > 1 && stage.is_none() {
        return Err(usage(format!(
            "target {} has one file per stage; pass --stage vertex or --stage fragment",
            target.name()
        )));
    }
    let mut stdout = std::io::stdout();
    for o in picked {
        let _ = stdout.write_all(&o.bytes);
    }
    Ok(())
}

/// Loads the material at `file`, or the built-in material it names (`weft:standard`). A
/// shading module (`weft:sheen`) is no material: it has no variant to print.
fn load(sources: &mut SourceMap, file: &Path) -> Result<weft_compiler::Frontend, Failure> {
    let name = file.to_string_lossy();
    if !name.starts_with("weft:") {
        return Ok(weft_compiler::load(sources, file)?);
    }
    let Some(text) = weft_compiler::builtin_file(&name) else {
        return Err(usage(format!("weft ships no file `{name}` (`weft show` lists them)")));
    };
    if !weft_compiler::material::BUILTINS.iter().any(|(n, _)| format!("weft:{n}") == name) {
        return Err(usage(format!(
            "`{name}` is a shading module, not a material: it has no variants to emit; `weft show {name}` prints it"
        )));
    }
    Ok(weft_compiler::load_str(sources, &name, text)?)
}
