//! The output directory of a build: what weft may replace, how it is replaced, and what a
//! killed build leaves for the next one to clean up.
//!
//! The contract, for `weft build -o OUT` and [`crate::Build`]:
//!
//! - weft only ever replaces a directory it wrote: an existing `OUT` must be empty or hold
//!   a weft `manifest.json` and nothing but what a build writes there (the manifest, the
//!   fingerprints, `materials.rs` and one folder per material the manifest names).
//! - `OUT` must not be, contain or lie inside a source directory, nor be or contain a source
//!   file; a non-directory or symbolic link `OUT` is refused.
//! - A build writes everything into `.OUT.tmp-PID` beside `OUT`, then exchanges the two in
//!   one atomic `renameat2(RENAME_EXCHANGE)` (Linux; elsewhere two renames), then removes the
//!   old tree. At every instant `OUT` is either the old or the new complete output, except on
//!   systems without an exchange, where a kill between the two renames leaves the old tree
//!   at `.OUT.old-PID`.
//! - Builds into the same parent directory take turns (an exclusive lock on that directory),
//!   so a leftover `.OUT.tmp-*` or `.OUT.old-*` found under the lock belongs to a build that
//!   was killed: the next build restores `.OUT.old-*` when `OUT` is missing, removes the rest,
//!   and reports what it did ([`crate::BuildSummary::recovered`]).

use crate::diag::{Code, Diagnostic};
use std::path::{Component, Path, PathBuf};

/// Beside the manifest: each material's [`crate::fingerprint`], for incremental builds. It is
/// not part of the manifest, so that committed outputs do not change when only the
/// compiler's sources do (ignore it in version control).
pub const FINGERPRINTS_FILE: &str = ".weft-fingerprints.json";

/// Files a build writes at the top of its output directory besides the material folders.
pub const OWN_FILES: [&str; 3] = ["manifest.json", FINGERPRINTS_FILE, "materials.rs"];

fn io(what: &str, p: &Path, e: std::io::Error) -> Diagnostic {
    Diagnostic::error(Code::WriteFailed, format!("cannot {what} `{}`: {e}", p.display()))
}

/// `path` made absolute and free of `.`/`..` and symbolic links as far as it exists; the
/// part that does not exist yet is appended as written.
pub fn resolve(path: &Path) -> PathBuf {
    let abs = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir().map(|d| d.join(path)).unwrap_or_else(|_| path.to_path_buf())
    };
    let mut existing = abs.clone();
    let mut rest = Vec::new();
    loop {
        if let Ok(c) = std::fs::canonicalize(&existing) {
            let mut out = c;
            for part in rest.iter().rev() {
                out.push(part);
            }
            return normalize(&out);
        }
        match (existing.file_name().map(|n| n.to_os_string()), existing.parent()) {
            (Some(name), Some(parent)) => {
                rest.push(name);
                existing = parent.to_path_buf();
            }
            _ => return normalize(&abs),
        }
    }
}

fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    out
}

/// What a build reads: the material directory (when building one) and every material file.
#[derive(Clone, Debug, Default)]
pub struct Sources {
    pub dirs: Vec<PathBuf>,
    pub files: Vec<PathBuf>,
}

/// Refuses an output path that would overwrite or swallow a source, or that is not a
/// directory weft may replace. Called before anything is written.
pub fn check_output(out: &Path, sources: &Sources) -> Result<(), Diagnostic> {
    let out_abs = resolve(out);
    let shown = out.display();
    for dir in &sources.dirs {
        let d = resolve(dir);
        let why = if d == out_abs {
            Some("is the material directory")
        } else if d.starts_with(&out_abs) {
            Some("contains the material directory")
        } else if out_abs.starts_with(&d) {
            Some("lies inside the material directory")
        } else {
            None
        };
        if let Some(why) = why {
            return Err(Diagnostic::error(
                Code::InvalidOutputDirectory,
                format!("output directory `{shown}` {why} `{}`", dir.display()),
            )
            .note("weft replaces its output directory as a whole; choose a directory outside the sources"));
        }
    }
    for file in &sources.files {
        let f = resolve(file);
        if f == out_abs || f.starts_with(&out_abs) {
            return Err(Diagnostic::error(
                Code::InvalidOutputDirectory,
                format!(
                    "output directory `{shown}` {} the material file `{}`",
                    if f == out_abs { "is" } else { "contains" },
                    file.display()
                ),
            )
            .note("weft replaces its output directory as a whole; choose a directory outside the sources"));
        }
    }
    let meta = match std::fs::symlink_metadata(out) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(io("inspect", out, e)),
    };
    if meta.file_type().is_symlink() {
        return Err(Diagnostic::error(
            Code::InvalidOutputDirectory,
            format!("output directory `{shown}` is a symbolic link"),
        )
        .note("weft replaces its output directory and would replace the link; give the directory it points to"));
    }
    if !meta.is_dir() {
        return Err(Diagnostic::error(
            Code::InvalidOutputDirectory,
            format!("output path `{shown}` exists and is not a directory"),
        )
        .note("`weft build` writes a directory of outputs; choose a new or a weft output directory"));
    }
    owned_by_weft(out)
}

/// An existing directory is weft's when it is empty, or holds a weft manifest and nothing
/// but what a build writes.
fn owned_by_weft(out: &Path) -> Result<(), Diagnostic> {
    let entries: Vec<std::fs::DirEntry> =
        std::fs::read_dir(out).map_err(|e| io("read", out, e))?.filter_map(Result::ok).collect();
    if entries.is_empty() {
        return Ok(());
    }
    let refuse = |why: String| {
        Err(Diagnostic::error(
            Code::InvalidOutputDirectory,
            format!("`{}` is not a weft output directory: {why}", out.display()),
        )
        .note("weft only replaces an empty directory or one it wrote; choose another output directory"))
    };
    let manifest = out.join("manifest.json");
    let materials: Vec<String> = match read_manifest_names(&manifest) {
        Some(names) => names,
        None => return refuse("it has no weft `manifest.json`".into()),
    };
    for e in &entries {
        let name = e.file_name().to_string_lossy().to_string();
        let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
        let known = if is_dir {
            materials.contains(&name)
        } else {
            OWN_FILES.contains(&name.as_str()) || is_own_temp_file(&name)
        };
        if !known {
            return refuse(format!("it holds `{name}`, which weft did not write"));
        }
    }
    Ok(())
}

/// `.materials.rs.tmp-PID` and the like: [`write_atomic`]'s temporary file, left when a
/// process is killed between writing and renaming it.
fn is_own_temp_file(name: &str) -> bool {
    OWN_FILES.iter().any(|own| {
        name.strip_prefix(&format!(".{own}.tmp-"))
            .is_some_and(|pid| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
    })
}

/// The material names of a weft manifest; `None` if the file is not one.
fn read_manifest_names(path: &Path) -> Option<Vec<String>> {
    let meta = std::fs::symlink_metadata(path).ok()?;
    if !meta.is_file() || meta.len() > 1 << 30 {
        return None;
    }
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(path).ok()?).ok()?;
    v.get("format_version")?.as_u64()?;
    v.get("engine")?;
    let names = v.get("materials")?.as_array()?.iter().filter_map(|m| m.get("name")?.as_str().map(String::from));
    Some(names.collect())
}

/// The parent and file name of `out` (the temporary trees are its siblings).
fn split(out: &Path) -> (PathBuf, String) {
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf();
    let name = out.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| "out".into());
    (parent, name)
}

/// Holds the build lock of an output directory's parent until dropped.
pub struct Guard {
    _lock: Option<std::fs::File>,
    parent: PathBuf,
    name: String,
}

impl Guard {
    /// The temporary tree this process writes.
    pub fn tmp(&self) -> PathBuf {
        self.parent.join(format!(".{}.tmp-{}", self.name, std::process::id()))
    }
}

/// Creates the parent of `out`, takes the build lock and cleans up after killed builds.
/// Returns the guard and one line per leftover restored or removed.
pub fn prepare(out: &Path) -> Result<(Guard, Vec<String>), Diagnostic> {
    let (parent, name) = split(out);
    std::fs::create_dir_all(&parent).map_err(|e| io("create", &parent, e))?;
    // Directories open read-only on Unix; where they do not, builds are not serialised.
    let lock = std::fs::File::open(&parent).ok().filter(|f| f.lock().is_ok());
    let guard = Guard { _lock: lock, parent, name };
    let notes = recover(out, &guard)?;
    Ok((guard, notes))
}

/// Leftovers of killed builds into `out`: `(path, is_old_tree)`.
fn leftovers(guard: &Guard) -> Vec<(PathBuf, bool)> {
    let tmp = format!(".{}.tmp-", guard.name);
    let old = format!(".{}.old-", guard.name);
    let Ok(rd) = std::fs::read_dir(&guard.parent) else { return Vec::new() };
    let mut found: Vec<(PathBuf, bool)> = rd
        .filter_map(Result::ok)
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().to_string();
            let (is_old, pid) = match (n.strip_prefix(&tmp), n.strip_prefix(&old)) {
                (Some(p), _) => (false, p.to_string()),
                (_, Some(p)) => (true, p.to_string()),
                _ => return None,
            };
            (!pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit())).then(|| (e.path(), is_old))
        })
        .collect();
    found.sort();
    found
}

fn recover(out: &Path, guard: &Guard) -> Result<Vec<String>, Diagnostic> {
    let mut notes = Vec::new();
    let mut found = leftovers(guard);
    if std::fs::symlink_metadata(out).is_err() {
        // Killed between the two renames: the old output is complete; put it back.
        if let Some(i) = found.iter().position(|(p, old)| *old && p.join("manifest.json").is_file()) {
            let (old, _) = found.remove(i);
            std::fs::rename(&old, out).map_err(|e| io("restore", &old, e))?;
            notes.push(format!(
                "restored `{}` from `{}`, left by a build that was killed",
                out.display(),
                old.display()
            ));
        }
    }
    if let Ok(rd) = std::fs::read_dir(out) {
        for e in rd.filter_map(Result::ok) {
            if is_own_temp_file(&e.file_name().to_string_lossy()) {
                found.push((e.path(), false));
            }
        }
    }
    for (p, _) in found {
        fault_point();
        if std::fs::symlink_metadata(&p).is_ok_and(|m| m.is_file()) {
            std::fs::remove_file(&p).map_err(|e| io("remove the leftover", &p, e))?;
            notes.push(format!("removed `{}`, left by a build that was killed", p.display()));
            continue;
        }
        std::fs::remove_dir_all(&p).map_err(|e| io("remove the leftover", &p, e))?;
        notes.push(format!("removed `{}`, left by a build that was killed", p.display()));
    }
    Ok(notes)
}

/// The temporary tree a build or a merge writes (`guard.tmp()`), put in place of the output
/// by one [`swap_in`] in [`TreeWriter::commit`]; dropped without a commit, it is removed. Every
/// write is a [`fault_point`] and is counted; content-addressed names are checked against
/// what was written under them before.
pub struct TreeWriter<'g> {
    guard: &'g Guard,
    tmp: PathBuf,
    files: std::sync::atomic::AtomicUsize,
    bytes: std::sync::atomic::AtomicU64,
    /// Content-addressed path -> the full SHA-256 of what was written there.
    addressed: std::sync::Mutex<std::collections::HashMap<String, String>>,
    committed: bool,
}

impl<'g> TreeWriter<'g> {
    /// Starts an empty temporary tree for `guard`'s output (an older one of this process is removed).
    pub fn create(guard: &'g Guard) -> Result<TreeWriter<'g>, Diagnostic> {
        let tmp = guard.tmp();
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp).map_err(|e| io("create", &tmp, e))?;
        Ok(TreeWriter {
            guard,
            tmp,
            files: Default::default(),
            bytes: Default::default(),
            addressed: Default::default(),
            committed: false,
        })
    }

    fn target(&self, rel: &str) -> Result<PathBuf, Diagnostic> {
        let path = self.tmp.join(rel);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| io("create", dir, e))?;
        }
        Ok(path)
    }

    fn count(&self, bytes: u64) {
        use std::sync::atomic::Ordering;
        fault_point();
        self.files.fetch_add(1, Ordering::Relaxed);
        self.bytes.fetch_add(bytes, Ordering::Relaxed);
    }

    /// Writes `bytes` at `rel` in the tree.
    pub fn write(&self, rel: &str, bytes: &[u8]) -> Result<(), Diagnostic> {
        let path = self.target(rel)?;
        std::fs::write(&path, bytes).map_err(|e| io("write", &path, e))?;
        self.count(bytes.len() as u64);
        Ok(())
    }

    /// Writes `bytes`, whose SHA-256 is `sha`, at the content-addressed `rel` unless it is
    /// there already; two different texts under one name (their SHA-256 share the name's 64
    /// bits) are refused rather than one pointing at the other's file.
    pub fn write_addressed(&self, rel: &str, sha: &str, bytes: &[u8]) -> Result<(), Diagnostic> {
        let first = {
            let mut names = self.addressed.lock().map_err(|_| Diagnostic::internal("build state poisoned"))?;
            match names.get(rel) {
                None => {
                    names.insert(rel.to_string(), sha.to_string());
                    true
                }
                Some(prev) if prev != sha => {
                    return Err(Diagnostic::internal(format!(
                        "two outputs share the content-addressed name `{rel}` ({prev} and {sha})"
                    )))
                }
                Some(_) => false,
            }
        };
        if first {
            self.write(rel, bytes)?;
        }
        Ok(())
    }

    /// Puts the file `from` (of `size` bytes) at `rel`: a hard link, a copy where that fails.
    pub fn link(&self, from: &Path, rel: &str, size: u64) -> Result<(), Diagnostic> {
        let to = self.target(rel)?;
        if std::fs::hard_link(from, &to).is_err() {
            std::fs::copy(from, &to).map_err(|e| io("copy", from, e))?;
        }
        self.count(size);
        Ok(())
    }

    /// Files and bytes written so far.
    pub fn written(&self) -> (usize, u64) {
        use std::sync::atomic::Ordering;
        (self.files.load(Ordering::Relaxed), self.bytes.load(Ordering::Relaxed))
    }

    /// Puts the tree in place of `out` (one swap); on failure the tree is removed.
    pub fn commit(mut self, out: &Path) -> Result<(), Diagnostic> {
        let swapped = swap_in(out, self.guard);
        self.committed = swapped.is_ok();
        swapped
    }
}

impl Drop for TreeWriter<'_> {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.tmp);
        }
    }
}

/// Puts the complete tree `guard.tmp()` in place of `out`.
pub fn swap_in(out: &Path, guard: &Guard) -> Result<(), Diagnostic> {
    let tmp = guard.tmp();
    fault_point();
    if std::fs::symlink_metadata(out).is_err() {
        std::fs::rename(&tmp, out).map_err(|e| io("create", out, e))?;
        fault_point();
        return Ok(());
    }
    if exchange(&tmp, out) {
        // `tmp` now holds the old output.
        fault_point();
        remove_tree(&tmp);
        return Ok(());
    }
    let old = guard.parent.join(format!(".{}.old-{}", guard.name, std::process::id()));
    std::fs::rename(out, &old).map_err(|e| io("replace", out, e))?;
    fault_point();
    if let Err(e) = std::fs::rename(&tmp, out) {
        let _ = std::fs::rename(&old, out);
        return Err(io("replace", out, e));
    }
    fault_point();
    remove_tree(&old);
    Ok(())
}

/// Removes a tree of ours, one entry at a time (each removal is a fault point).
fn remove_tree(p: &Path) {
    if let Ok(rd) = std::fs::read_dir(p) {
        for e in rd.filter_map(Result::ok) {
            fault_point();
            let path = e.path();
            if e.file_type().map(|t| t.is_dir()).unwrap_or(false) {
                let _ = std::fs::remove_dir_all(&path);
            } else {
                let _ = std::fs::remove_file(&path);
            }
        }
    }
    let _ = std::fs::remove_dir_all(p);
}

/// Exchanges two paths atomically; `false` where the system cannot.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> bool {
    use std::os::unix::ffi::OsStrExt;
    let (Ok(a), Ok(b)) =
        (std::ffi::CString::new(a.as_os_str().as_bytes()), std::ffi::CString::new(b.as_os_str().as_bytes()))
    else {
        return false;
    };
    // SAFETY: both are valid NUL-terminated paths; renameat2 reads them and nothing else.
    let r = unsafe {
        libc::syscall(
            libc::SYS_renameat2,
            libc::AT_FDCWD,
            a.as_ptr(),
            libc::AT_FDCWD,
            b.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    r == 0
}

#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> bool {
    false
}

/// Writes `bytes` to `path` through a temporary sibling and a rename, so `path` is never
/// seen half-written.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), Diagnostic> {
    let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io("write", &tmp, e)
    })?;
    fault_point();
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io("write", path, e)
    })
}

/// Ends the process the way `kill -9` would: no destructor, no unwinding, no core dump.
fn kill_self() -> ! {
    #[cfg(target_os = "linux")]
    // SAFETY: sending a signal to our own process id has no memory-safety preconditions.
    unsafe {
        libc::kill(libc::getpid(), libc::SIGKILL);
    }
    std::process::abort()
}

/// Test hook: with `WEFT_TEST_KILL_AT=N` in the environment, the process is killed
/// (SIGKILL) at the N-th point where a build changes the file system (a file written, a
/// rename, a removal), as a kill at that instant would stop it. Used by the kill tests; a
/// no-op otherwise.
#[doc(hidden)]
pub fn fault_point() {
    use std::sync::atomic::{AtomicU64, Ordering};
    use std::sync::OnceLock;
    static AT: OnceLock<Option<u64>> = OnceLock::new();
    static COUNT: AtomicU64 = AtomicU64::new(0);
    let at = AT.get_or_init(|| std::env::var("WEFT_TEST_KILL_AT").ok().and_then(|v| v.parse().ok()));
    if let Some(at) = *at {
        if COUNT.fetch_add(1, Ordering::SeqCst) + 1 == at {
            kill_self();
        }
    }
}
