//! `weft check`: check materials and print diagnostics, once or on every change.

use crate::{watch, Failure};
use std::path::PathBuf;
use weft_compiler::diag::{Diagnostic, SourceMap};
use weft_compiler::{Options, Target};

#[derive(clap::Args)]
pub struct CheckArgs {
    /// Material files (`*.toml`) to check.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Also lower and validate every variant (not only the default filter).
    #[arg(long)]
    pub all_variants: bool,
    /// Check, then again on every change to a `.toml` beside the files or to a `.weft`
    /// module they import, until Ctrl-C.
    #[arg(long)]
    pub watch: bool,
}

pub fn run(args: CheckArgs, sources: &mut SourceMap) -> Result<(), Failure> {
    let CheckArgs { files, all_variants, watch } = args;
    if !watch {
        return check(sources, &files, all_variants);
    }
    let mut dirs = watch::dirs_of(&files);
    dirs.extend(watch::module_dirs(&files));
    dirs.sort();
    dirs.dedup();
    watch::watch(&dirs, "check", || {
        let mut sources = SourceMap::new();
        check(&mut sources, &files, all_variants)
            .map_err(|f| Failure { diags: f.diags, sources: Some(f.sources.unwrap_or(sources)) })
    })
}

fn check(sources: &mut SourceMap, files: &[PathBuf], all_variants: bool) -> Result<(), Failure> {
    let mut diags = Vec::new();
    let mut count = 0usize;
    let mut parsed = weft_compiler::ParseCache::default();
    for f in files {
        match weft_compiler::load_with(sources, &mut parsed, f) {
            Err(d) => diags.extend(d),
            Ok(fe) => {
                let options = Options { all_variants, targets: vec![Target::Wgsl], ..Options::default() };
                match weft_compiler::compile_material(fe, &options) {
                    Ok(cm) => {
                        count += cm.variants.len();
                        diags.extend(weft_compiler::look_warnings(&cm));
                    }
                    Err(d) => diags.extend(d),
                }
            }
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags.into());
    }
    crate::print_diagnostics(&diags, sources);
    println!("weft: {} file(s) ok, {count} variant(s) validated", files.len());
    Ok(())
}
