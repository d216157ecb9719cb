//! `weft`: the command-line front of weft-compiler. A thin layer: parse arguments, call the
//! library, print its diagnostics. Exit codes: 0 success, 1 user error, 2 internal error.

mod bench;
mod build;
mod check;
mod emit;
#[cfg(feature = "render")]
mod export;
#[cfg(feature = "render")]
mod flip;
mod info;
mod lsp;
mod merge;
#[cfg(feature = "render")]
mod render;
#[cfg(feature = "render")]
mod render_bench;
mod show;
#[cfg(feature = "render")]
mod stability;
mod stats;
mod variant_list;
#[cfg(feature = "viewer")]
mod view;
mod watch;

/// glibc's allocator spent a fifth of a full-space build in malloc and free (measured with
/// perf; BENCHMARKS.md): the CLI allocates with mimalloc.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use clap::{Parser, Subcommand};
use std::io::Write;
use std::process::ExitCode;
use weft_compiler::diag::{render_all, Code, Diagnostic, Severity, SourceMap};
use weft_compiler::Target;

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
pub(crate) enum MessageFormat {
    Human,
    Json,
}

/// The `--message-format` of this run (set once, before any command runs).
static MESSAGE_FORMAT: std::sync::OnceLock<MessageFormat> = std::sync::OnceLock::new();

pub(crate) fn message_format() -> MessageFormat {
    MESSAGE_FORMAT.get().copied().unwrap_or(MessageFormat::Human)
}

/// Prints `diags` on stderr in this run's message format.
pub(crate) fn print_diagnostics(diags: &[Diagnostic], sources: &SourceMap) {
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
    Build(build::BuildArgs),
    /// What a compiled library holds (like Filament's matinfo): materials, params with
    /// offsets and ranges, textures with bindings, features, variants and passes, bytes per
    /// target, build options; `--print` writes one file of one variant to stdout.
    Info(info::InfoArgs),
    /// Join the outputs of `weft build --shard I/N` (all N of one build) into one library,
    /// byte-identical to a one-machine build.
    Merge(merge::MergeArgs),
    /// Check materials and print diagnostics; write nothing.
    Check(check::CheckArgs),
    /// A language server for material files on stdin/stdout (diagnostics, hover, completion,
    /// go to definition, document symbols), for editors: `cmd = { "weft", "lsp" }`.
    Lsp,
    /// List every canonical variant key of a material, and the count.
    Variants(variant_list::VariantsArgs),
    /// Print one output of one variant to stdout.
    Emit(emit::EmitArgs),
    /// Print a file weft ships (`weft:standard`, `weft:prelude`, a `weft:` module), the
    /// files diagnostics point into; without a name, list them.
    Show(show::ShowArgs),
    /// Per-variant shader cost (SPIR-V instructions, samples, ALU, branches; also after spirv-opt -O).
    Stats(stats::StatsArgs),
    /// Time the compiler against baselines measured in the same run (see BENCHMARKS.md).
    Bench(bench::BenchArgs),
    /// Render a material headless (Vulkan; lavapipe without a GPU) to a PNG.
    #[cfg(feature = "render")]
    Render(Box<render::RenderArgs>),
    /// Write a material and its values as binary glTF (KHR extensions and the exact weft entry) or MaterialX (OpenPBR).
    #[cfg(feature = "render")]
    Export(export::ExportArgs),
    /// The mean ꟻLIP between two pictures (another renderer's against weft's, say).
    #[cfg(feature = "render")]
    Flip(flip::FlipArgs),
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
        Command::Info(args) => info::run(args),
        Command::Merge(args) => merge::run(args),
        Command::Build(args) => build::run(args),
        Command::Check(args) => check::run(args, &mut sources),
        Command::Variants(args) => variant_list::run(args, &mut sources),
        Command::Emit(args) => emit::run(args, &mut sources),
        Command::Show(args) => show::run(args),
        Command::Lsp => lsp::run(),
        Command::Bench(args) => bench::run(args),
        Command::Stats(args) => stats::run(args),
        #[cfg(feature = "render")]
        Command::Render(args) => render::run(*args),
        #[cfg(feature = "render")]
        Command::Export(args) => export::run(args),
        #[cfg(feature = "render")]
        Command::Flip(args) => flip::run(args),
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

pub(crate) struct Failure {
    pub(crate) diags: Vec<Diagnostic>,
    pub(crate) sources: Option<SourceMap>,
}

impl From<Vec<Diagnostic>> for Failure {
    fn from(diags: Vec<Diagnostic>) -> Self {
        Failure { diags, sources: None }
    }
}

pub(crate) fn usage(msg: String) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, msg)], sources: None }
}

pub(crate) fn parse_targets(list: Option<Vec<String>>) -> Result<Vec<Target>, Failure> {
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
