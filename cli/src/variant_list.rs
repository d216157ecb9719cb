//! `weft variants`: every canonical variant key of a material, and the count.

use crate::Failure;
use std::path::{Path, PathBuf};
use weft_compiler::diag::SourceMap;
use weft_compiler::variants;

#[derive(clap::Args)]
pub struct VariantsArgs {
    pub file: PathBuf,
    /// Refuse materials with more static variants than this.
    #[arg(long, default_value_t = variants::DEFAULT_VARIANT_BUDGET)]
    pub max_variants: u64,
    /// List at most this many keys (the counts still cover every variant).
    #[arg(long)]
    pub limit: Option<usize>,
}

pub fn run(args: VariantsArgs, sources: &mut SourceMap) -> Result<(), Failure> {
    list_variants(sources, &args.file, args.max_variants, args.limit)
}

fn list_variants(sources: &mut SourceMap, file: &Path, budget: u64, limit: Option<usize>) -> Result<(), Failure> {
    let fe = weft_compiler::load(sources, file)?;
    let m = &fe.material;
    let all = variants::enumerate(m, budget).map_err(|d| vec![d])?;
    let built = variants::selected(m, false, budget)?;
    let mut out = String::new();
    let shown = limit.unwrap_or(usize::MAX).min(all.len());
    for k in &all[..shown] {
        let mark = if built.contains(k) { "*" } else { " " };
        let text = k.display(m).to_string();
        out.push_str(&format!("{mark} {}\n", if text.is_empty() { "default".into() } else { text }));
    }
    out.push_str(&format!(
        "{} variants ({} in the feature space, {} excluded by constraints); {} built by default (*)\n",
        all.len(),
        variants::space_size(m),
        variants::space_size(m) - all.len() as u64,
        built.len()
    ));
    if shown < all.len() {
        out.push_str(&format!("(listed the first {shown}; --limit)\n"));
    }
    print!("{out}");
    Ok(())
}
