//! `weft build`: compile a material folder into a library, once or on every change.

use crate::{message_format, parse_targets, usage, watch, Failure, MessageFormat};
use std::path::{Path, PathBuf};
use weft_compiler::{variants, Options, WgslCheck};

#[derive(clap::Args)]
pub struct BuildArgs {
    /// The folder of material files (`*.toml`) to build (default `materials`).
    pub dir: Option<PathBuf>,
    /// The output folder, replaced as a whole (default `shaders-out`); it must not be the
    /// material folder or lie inside it.
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Comma-separated: wgsl,spirv,glsl,glsl-es,hlsl,msl (the default: all of these), and
    /// hlsl-direct (HLSL with direct sampler registers, via SPIRV-Cross; on request only).
    #[arg(long, value_delimiter = ',')]
    pub targets: Option<Vec<String>>,
    /// Compile every allowed variant, not only each material's `[variants] build` filter.
    #[arg(long)]
    pub all_variants: bool,
    /// Refuse materials with more static variants than this.
    #[arg(long, default_value_t = variants::DEFAULT_VARIANT_BUDGET)]
    pub max_variants: u64,
    /// Compile everything, even materials whose outputs in OUT are up to date.
    #[arg(long)]
    pub force: bool,
    /// Build exactly the variants of a usage list recorded by weft-runtime
    /// (`Library::write_usage`, docs/usage.md); says which no longer exist.
    #[arg(long, value_name = "USAGE.json", conflicts_with = "all_variants")]
    pub variants_from: Option<PathBuf>,
    /// Run spirv-opt on the SPIR-V: `performance` (-O) or `size` (-Os); needs SPIRV-Tools.
    #[arg(long, value_name = "performance|size")]
    pub optimize: Option<String>,
    /// Build only the I-th of N deterministic parts of the variants (for build farms);
    /// `weft merge` joins the N outputs.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Build, then rebuild on every change to a `.toml` in DIR until Ctrl-C; a failed
    /// rebuild keeps the last good output.
    #[arg(long)]
    pub watch: bool,
    /// Also parse every WGSL output again with naga's WGSL front end, as a browser would
    /// read it (slower; the build always checks WGSL's creation-time rules on the IR).
    #[arg(long)]
    pub reparse_wgsl: bool,
}

pub fn run(args: BuildArgs) -> Result<(), Failure> {
    let BuildArgs {
        dir,
        out,
        targets,
        all_variants,
        max_variants,
        force,
        variants_from,
        optimize,
        shard,
        watch,
        reparse_wgsl,
    } = args;
    let shard = shard.as_deref().map(variants::Shard::parse).transpose().map_err(usage)?;
    let optimize = match optimize.as_deref() {
        None => None,
        Some(o) => Some(
            weft_compiler::emit::Optimize::from_name(o)
                .ok_or_else(|| usage(format!("unknown --optimize `{o}`; expected performance or size")))?,
        ),
    };
    let selection = variants_from
        .as_deref()
        .map(weft_compiler::library::read_usage)
        .transpose()
        .map_err(|d| Failure::from(vec![d]))?;
    let options = Options {
        all_variants,
        max_variants,
        incremental: !force,
        selection,
        optimize,
        shard,
        wgsl_check: if reparse_wgsl { WgslCheck::Reparse } else { WgslCheck::Rules },
        ..Options::default()
    };
    if watch {
        let root = dir.clone().unwrap_or_else(|| PathBuf::from("materials"));
        let materials: Vec<PathBuf> = std::fs::read_dir(&root)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        let mut dirs = vec![root];
        dirs.extend(watch::module_dirs(&materials));
        dirs.sort();
        dirs.dedup();
        return watch::watch(&dirs, "build", || build(dir.clone(), out.clone(), targets.clone(), options.clone()));
    }
    build(dir, out, targets, options)
}

fn build(
    dir: Option<PathBuf>,
    out: Option<PathBuf>,
    targets: Option<Vec<String>>,
    options: Options,
) -> Result<(), Failure> {
    let options = Options { targets: parse_targets(targets)?, ..options };
    let dir = dir.unwrap_or_else(|| PathBuf::from("materials"));
    let defaulted = out.is_none();
    let out = out.unwrap_or_else(|| PathBuf::from("shaders-out"));
    // A build that runs longer than a second shows a bar on stderr, when stderr is a
    // terminal; logs and pipes get nothing extra.
    use std::io::IsTerminal;
    let bar = indicatif::ProgressBar::with_draw_target(None, indicatif::ProgressDrawTarget::hidden());
    bar.set_style(
        indicatif::ProgressStyle::with_template("weft: {bar:40} {pos}/{len} variants {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    // WEFT_PROGRESS=always: show it anyway, from the start (for tests and for logs that
    // want it; without a terminal, as a line per tenth).
    let always = std::env::var_os("WEFT_PROGRESS").is_some_and(|v| v == "always");
    // JSON diagnostics own stderr: one object per line, nothing else.
    let json = message_format() == MessageFormat::Json;
    let always = always && !json;
    let tty = std::io::stderr().is_terminal() && !json;
    let delay = if always { std::time::Duration::ZERO } else { std::time::Duration::from_secs(1) };
    let started = std::time::Instant::now();
    let shown = std::sync::atomic::AtomicBool::new(false);
    let last_tenth = std::sync::atomic::AtomicUsize::new(0);
    let progress = |done: usize, total: usize| {
        if tty && started.elapsed() >= delay && !shown.swap(true, std::sync::atomic::Ordering::Relaxed) {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        bar.set_length(total as u64);
        bar.set_position(done as u64);
        if always && !tty && total > 0 {
            let tenth = done * 10 / total;
            if last_tenth.fetch_max(tenth, std::sync::atomic::Ordering::Relaxed) < tenth {
                eprintln!("weft: {done}/{total} variants");
            }
        }
    };
    let result = weft_compiler::library::build_dir_with_progress(&dir, &out, &options, &progress);
    bar.finish_and_clear();
    match result {
        Ok(summary) => {
            eprint!("{}", summary.warnings);
            println!("{summary}");
            Ok(())
        }
        Err(mut f) => {
            // The default output is `shaders-out` in the current directory; from inside
            // the material folder that is inside the sources: say which `-o` works.
            for d in &mut f.diagnostics {
                if defaulted && d.code == weft_compiler::diag::Code::InvalidOutputDirectory {
                    let beside = beside_sources(&dir);
                    d.notes.push(format!(
                        "help: the default output `shaders-out` is in the current directory; write `weft build {} -o {}`",
                        dir.display(),
                        beside.display()
                    ));
                }
            }
            Err(Failure { diags: f.diagnostics, sources: Some(f.sources) })
        }
    }
}

/// `shaders-out` beside the material folder `dir`, written relative to the current directory
/// where it can be (`../shaders-out` from inside it).
fn beside_sources(dir: &Path) -> PathBuf {
    let Ok(dir) = std::fs::canonicalize(dir) else { return PathBuf::from("../shaders-out") };
    let Some(parent) = dir.parent() else { return PathBuf::from("shaders-out") };
    let cwd = std::env::current_dir().and_then(std::fs::canonicalize).unwrap_or_default();
    match cwd.strip_prefix(parent) {
        Ok(rest) => rest.components().map(|_| std::path::Component::ParentDir).collect::<PathBuf>().join("shaders-out"),
        Err(_) => parent.join("shaders-out"),
    }
}
