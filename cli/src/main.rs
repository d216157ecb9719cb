//! `weft`: the command-line front of weft-compiler. A thin layer: parse arguments, call the
//! library, print its diagnostics. Exit codes: 0 success, 1 user error, 2 internal error.

mod bench;
mod lsp;
#[cfg(feature = "render")]
mod render;
#[cfg(feature = "render")]
mod render_bench;
mod stats;
#[cfg(feature = "viewer")]
mod view;
mod watch;

/// glibc's allocator spent a fifth of a full-space build in malloc and free (measured with
/// perf; BENCHMARKS.md): the CLI allocates with mimalloc.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use weft_compiler::diag::{render_all, Code, Diagnostic, Severity, SourceMap};
use weft_compiler::{variants, Options, Target, WgslCheck};

#[derive(Parser)]
#[command(
    name = "weft",
    version,
    about = "Compile clothing materials (TOML + DSL) to WGSL, SPIR-V, GLSL, HLSL and MSL"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// How diagnostics are printed on stderr: `human` (file:line:col, a caret) or `json`
    /// (one object per line with code, spans and notes; docs/diagnostics.md).
    #[arg(long, global = true, value_enum, default_value_t = MessageFormat::Human)]
    message_format: MessageFormat,
}

/// The form of diagnostics on stderr.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum MessageFormat {
    Human,
    Json,
}

/// The `--message-format` of this run (set once, before any command runs).
static MESSAGE_FORMAT: std::sync::OnceLock<MessageFormat> = std::sync::OnceLock::new();

fn message_format() -> MessageFormat {
    MESSAGE_FORMAT.get().copied().unwrap_or(MessageFormat::Human)
}

/// Prints `diags` on stderr in this run's message format.
fn print_diagnostics(diags: &[Diagnostic], sources: &SourceMap) {
    let text = match message_format() {
        MessageFormat::Human => render_all(diags, sources),
        MessageFormat::Json => diags.iter().map(|d| d.to_json_line(sources) + "\n").collect(),
    };
    let _ = std::io::stderr().write_all(text.as_bytes());
}

/// Whether the raw arguments ask for JSON diagnostics (for errors clap finds itself).
fn args_want_json() -> bool {
    let args: Vec<String> = std::env::args().collect();
    args.iter().any(|a| a == "--message-format=json")
        || args.windows(2).any(|w| w[0] == "--message-format" && w[1] == "json")
}

#[derive(Subcommand)]
enum Command {
    /// Compile every material in DIR (default `materials`) into OUT (default `shaders-out`).
    Build {
        /// The folder of material files (`*.toml`) to build (default `materials`).
        dir: Option<PathBuf>,
        /// The output folder, replaced as a whole (default `shaders-out`); it must not be the
        /// material folder or lie inside it.
        #[arg(short, long)]
        out: Option<PathBuf>,
        /// Comma-separated: wgsl,spirv,glsl,glsl-es,hlsl,msl (the default: all of these), and
        /// hlsl-direct (HLSL with direct sampler registers, via SPIRV-Cross; on request only).
        #[arg(long, value_delimiter = ',')]
        targets: Option<Vec<String>>,
        /// Compile every allowed variant, not only each material's `[variants] build` filter.
        #[arg(long)]
        all_variants: bool,
        /// Refuse materials with more static variants than this.
        #[arg(long, default_value_t = variants::DEFAULT_VARIANT_BUDGET)]
        max_variants: u64,
        /// Compile everything, even materials whose outputs in OUT are up to date.
        #[arg(long)]
        force: bool,
        /// Build exactly the variants of a usage list recorded by weft-runtime
        /// (`Library::write_usage`, docs/usage.md); says which no longer exist.
        #[arg(long, value_name = "USAGE.json", conflicts_with = "all_variants")]
        variants_from: Option<PathBuf>,
        /// Run spirv-opt on the SPIR-V: `performance` (-O) or `size` (-Os); needs SPIRV-Tools.
        #[arg(long, value_name = "performance|size")]
        optimize: Option<String>,
        /// Build only the I-th of N deterministic parts of the variants (for build farms);
        /// `weft merge` joins the N outputs.
        #[arg(long, value_name = "I/N")]
        shard: Option<String>,
        /// Build, then rebuild on every change to a `.toml` in DIR until Ctrl-C; a failed
        /// rebuild keeps the last good output.
        #[arg(long)]
        watch: bool,
        /// Also parse every WGSL output again with naga's WGSL front end, as a browser would
        /// read it (slower; the build always checks WGSL's creation-time rules on the IR).
        #[arg(long)]
        reparse_wgsl: bool,
    },
    /// What a compiled library holds (like Filament's matinfo): materials, params with
    /// offsets and ranges, textures with bindings, features, variants and passes, bytes per
    /// target, build options; `--print` writes one file of one variant to stdout.
    Info {
        /// The library (default `shaders-out`).
        lib: Option<PathBuf>,
        /// One material in detail.
        material: Option<String>,
        /// JSON instead of text.
        #[arg(long)]
        json: bool,
        /// Print one file: the material (with --variant, --target, --stage).
        #[arg(long, value_name = "MATERIAL")]
        print: Option<String>,
        /// The variant of --print: a key, partial keys allowed (default: the default variant).
        #[arg(long, default_value = "default")]
        variant: String,
        /// The target of --print.
        #[arg(long, default_value = "wgsl")]
        target: String,
        /// vertex | fragment, for the per-stage targets.
        #[arg(long)]
        stage: Option<String>,
    },
    /// Join the outputs of `weft build --shard I/N` (all N of one build) into one library,
    /// byte-identical to a one-machine build.
    Merge {
        /// Where to write the library.
        out: PathBuf,
        /// The shard outputs.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
    },
    /// Check materials and print diagnostics; write nothing.
    Check {
        /// Material files (`*.toml`) to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Also lower and validate every variant (not only the default filter).
        #[arg(long)]
        all_variants: bool,
        /// Check, then again on every change to a `.toml` beside the files, until Ctrl-C.
        #[arg(long)]
        watch: bool,
    },
    /// A language server for material files on stdin/stdout (diagnostics, hover, completion,
    /// go to definition, document symbols), for editors: `cmd = { "weft", "lsp" }`.
    Lsp,
    /// List every canonical variant key of a material, and the count.
    Variants {
        file: PathBuf,
        /// Refuse materials with more static variants than this.
        #[arg(long, default_value_t = variants::DEFAULT_VARIANT_BUDGET)]
        max_variants: u64,
        /// List at most this many keys (the counts still cover every variant).
        #[arg(long)]
        limit: Option<usize>,
    },
    /// Print one output of one variant to stdout.
    Emit {
        file: PathBuf,
        /// Full or partial key, e.g. `curve=sin,control=custom` (others take their default).
        #[arg(long, default_value = "")]
        variant: String,
        /// A target (wgsl, spirv, glsl, glsl-es, hlsl, msl, hlsl-direct), or `specialized`: the
        /// variant's program after the specialisation stage, as DSL-like text.
        #[arg(long, default_value = "wgsl")]
        target: String,
        /// For per-stage targets (GLSL): vertex or fragment.
        #[arg(long)]
        stage: Option<String>,
    },
    /// Per-variant shader cost (SPIR-V instructions, samples, ALU, branches; also after spirv-opt -O).
    Stats(stats::StatsArgs),
    /// Time the compiler against baselines measured in the same run (see BENCHMARKS.md).
    Bench(bench::BenchArgs),
    /// Render a material headless (Vulkan; lavapipe without a GPU) to a PNG.
    #[cfg(feature = "render")]
    Render(render::RenderArgs),
    /// Open a live editor for a material: panel generated from its manifest, hot reload.
    #[cfg(feature = "viewer")]
    View(view::ViewArgs),
}

/// A Unix tool's process setup: a closed stdout (`weft variants ... | head`) ends the command
/// quietly with SIGPIPE's status, as `ls | head` does, instead of Rust's panic or an error;
/// and Mesa gets a private runtime directory when the environment has none (it warns on
/// every GPU command otherwise).
fn behave_like_a_unix_tool() {
    #[cfg(unix)]
    // SAFETY: at the start of main, before any thread exists; SIG_DFL is always valid.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    #[cfg(unix)]
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        use std::os::unix::fs::PermissionsExt;
        // One per user, private (0700), reused by every run: nothing accumulates.
        // SAFETY: getuid has no preconditions.
        let dir = std::env::temp_dir().join(format!("weft-runtime-{}", unsafe { libc::getuid() }));
        let private = std::fs::create_dir_all(&dir)
            .and_then(|()| std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700)))
            .is_ok();
        if private {
            // Single-threaded still (see above). Mesa only needs a writable directory.
            std::env::set_var("XDG_RUNTIME_DIR", &dir);
        }
    }
}

fn main() -> ExitCode {
    behave_like_a_unix_tool();
    // Bare `weft`: the help, as help (stdout, exit 0).
    if std::env::args_os().len() == 1 {
        use clap::CommandFactory;
        let _ = Cli::command().print_long_help();
        return ExitCode::SUCCESS;
    }
    // Usage errors are user errors (exit 1); 2 is kept for bugs in weft.
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Argument errors are E0901 diagnostics like any other (clap's text as the notes).
        Err(e) if e.use_stderr() => {
            // clap's text: "error: MESSAGE", then tips and usage.
            let text = e.render().to_string();
            let (first, rest) = text.split_once('\n').unwrap_or((&text, ""));
            let mut d = Diagnostic::error(Code::CommandLine, first.trim_start_matches("error: ").trim());
            for note in rest.split("\n\n").map(str::trim).filter(|n| !n.is_empty()) {
                d = d.note(note);
            }
            let _ = MESSAGE_FORMAT.set(if args_want_json() { MessageFormat::Json } else { MessageFormat::Human });
            print_diagnostics(&[d], &SourceMap::new());
            return ExitCode::from(1);
        }
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 1 } else { 0 });
        }
    };
    let _ = MESSAGE_FORMAT.set(cli.message_format);
    let mut sources = SourceMap::new();
    let result = match cli.command {
        Command::Info { lib, material, json, print, variant, target, stage } => (|| {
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
        })(),
        Command::Merge { out, shards } => match weft_compiler::merge::merge(&out, &shards) {
            Ok(summary) => {
                println!("{summary}");
                Ok(())
            }
            Err(d) => Err(Failure::from(vec![d])),
        },
        Command::Build {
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
        } => (|| {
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
                let dirs = vec![dir.clone().unwrap_or_else(|| PathBuf::from("materials"))];
                return watch::watch(&dirs, "build", || {
                    build(dir.clone(), out.clone(), targets.clone(), options.clone())
                });
            }
            build(dir, out, targets, options)
        })(),
        Command::Check { files, all_variants, watch: false } => check(&mut sources, &files, all_variants),
        Command::Check { files, all_variants, watch: true } => watch::watch(&watch::dirs_of(&files), "check", || {
            let mut sources = SourceMap::new();
            check(&mut sources, &files, all_variants)
                .map_err(|f| Failure { diags: f.diags, sources: Some(f.sources.unwrap_or(sources)) })
        }),
        Command::Variants { file, max_variants, limit } => list_variants(&mut sources, &file, max_variants, limit),
        Command::Emit { file, variant, target, stage } => {
            emit(&mut sources, &file, &variant, &target, stage.as_deref())
        }
        Command::Lsp => lsp::run(),
        Command::Bench(args) => bench::run(args),
        Command::Stats(args) => stats::run(args),
        #[cfg(feature = "render")]
        Command::Render(args) => render::run(args),
        #[cfg(feature = "viewer")]
        Command::View(args) => view::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure { diags, sources: own }) => {
            print_diagnostics(&diags, own.as_ref().unwrap_or(&sources));
            let internal = diags.iter().any(|d| d.severity == Severity::Internal);
            ExitCode::from(if internal { 2 } else { 1 })
        }
    }
}

struct Failure {
    diags: Vec<Diagnostic>,
    sources: Option<SourceMap>,
}

impl From<Vec<Diagnostic>> for Failure {
    fn from(diags: Vec<Diagnostic>) -> Self {
        Failure { diags, sources: None }
    }
}

fn usage(msg: String) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, msg)], sources: None }
}

fn parse_targets(list: Option<Vec<String>>) -> Result<Vec<Target>, Failure> {
    match list {
        None => Ok(Target::ALL.to_vec()),
        Some(names) => names
            .iter()
            .map(|n| {
                Target::parse(n.trim()).ok_or_else(|| {
                    usage(format!(
                        "unknown target `{n}`; expected one of: wgsl, spirv, glsl, glsl-es, hlsl, msl, hlsl-direct"
                    ))
                })
            })
            .collect(),
    }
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
                    Ok(cm) => count += cm.variants.len(),
                    Err(d) => diags.extend(d),
                }
            }
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags.into());
    }
    println!("weft: {} file(s) ok, {count} variant(s) validated", files.len());
    Ok(())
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

fn emit(sources: &mut SourceMap, file: &Path, variant: &str, target: &str, stage: Option<&str>) -> Result<(), Failure> {
    let specialized = target == "specialized";
    let target = if specialized { Target::Wgsl } else { parse_targets(Some(vec![target.to_string()]))?[0] };
    let fe = weft_compiler::load(sources, file)?;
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
