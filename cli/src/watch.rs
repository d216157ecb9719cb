//! `--watch` for `weft build` and `weft check`: run once, then again whenever a `.toml` file
//! or a `.weft` module in the watched directories changes (debounced: editors write in several steps), one
//! summary line per run. A failed run prints its diagnostics and leaves the last good output
//! as it was (builds are atomic and incremental). Ctrl-C ends it with exit status 0.

use crate::Failure;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::sync::Arc;
use std::time::{Duration, Instant};
use weft_compiler::diag::{Code, Diagnostic, SourceMap};

fn fail(message: String) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, message)], sources: None }
}

/// The directories to watch for `files`: each file's folder, once.
pub fn dirs_of(files: &[PathBuf]) -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = files
        .iter()
        .map(|f| f.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf())
        .collect();
    dirs.sort();
    dirs.dedup();
    dirs
}

fn report(result: Result<(), Failure>, what: &str) {
    if let Err(f) = result {
        crate::print_diagnostics(&f.diags, f.sources.as_ref().unwrap_or(&SourceMap::new()));
        println!("weft: {what} failed; the last good output is unchanged");
    }
}

/// Whether `path` is a file a material build reads: a material (`.toml`) or a shading
/// module (`.weft`).
pub fn is_source(path: &Path) -> bool {
    path.extension().is_some_and(|x| x == "toml" || x == "weft")
}

/// The folders of the modules the materials `files` import (directly or not), beside
/// `dirs_of(files)`: what a watcher must see so that an edited module rebuilds. Materials
/// that do not load add nothing (the first run reports them).
pub fn module_dirs(files: &[PathBuf]) -> Vec<PathBuf> {
    let mut modules = Vec::new();
    for f in files {
        let mut sources = SourceMap::new();
        if let Ok(fe) = weft_compiler::load(&mut sources, f) {
            let names = fe.program.module_files.iter().map(|&m| sources.name(m).to_string());
            modules.extend(names.filter(|n| !n.starts_with("weft:")).map(PathBuf::from));
        }
    }
    dirs_of(&modules)
}

/// Runs `run` now and after every change under `dirs` until Ctrl-C.
pub fn watch(dirs: &[PathBuf], what: &str, mut run: impl FnMut() -> Result<(), Failure>) -> Result<(), Failure> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst))
        .map_err(|e| fail(format!("cannot catch Ctrl-C: {e}")))?;
    let (tx, rx) = channel();
    let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
        if let Ok(e) = event {
            let relevant = e.kind.is_modify() || e.kind.is_create() || e.kind.is_remove();
            if relevant && e.paths.iter().any(|p| is_source(p)) {
                let _ = tx.send(());
            }
        }
    })
    .map_err(|e| fail(format!("cannot watch files: {e}")))?;
    use notify::Watcher;
    for d in dirs {
        watcher
            .watch(d, notify::RecursiveMode::NonRecursive)
            .map_err(|e| fail(format!("cannot watch `{}`: {e}", d.display())))?;
    }
    report(run(), what);
    let shown: Vec<String> = dirs.iter().map(|d| d.display().to_string()).collect();
    println!("weft: watching {} for changes (Ctrl-C to stop)", shown.join(", "));
    loop {
        if stop.load(Ordering::SeqCst) {
            println!("weft: stopped");
            return Ok(());
        }
        match rx.recv_timeout(Duration::from_millis(100)) {
            Ok(()) => {
                // Quiet for 150 ms before building.
                let mut quiet_since = Instant::now();
                while quiet_since.elapsed() < Duration::from_millis(150) {
                    if rx.recv_timeout(Duration::from_millis(50)).is_ok() {
                        quiet_since = Instant::now();
                    }
                }
                report(run(), what);
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => return Err(fail("the file watcher stopped".into())),
        }
    }
}
