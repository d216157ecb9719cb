//! Building a directory of materials into an output directory, atomically, and the
//! `build.rs` front end [`Build`].

use crate::diag::{render_all, Diagnostic, SourceMap};
use crate::emit::Target;
use crate::reflect;
use crate::{compile_material, load, CompiledMaterial, Options};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a build wrote.
#[derive(Clone, Debug, Default)]
pub struct BuildSummary {
    pub materials: usize,
    pub variants: usize,
    pub files: usize,
    pub bytes: u64,
    pub seconds: f64,
    /// Every input read (material files), for `cargo:rerun-if-changed`.
    pub inputs: Vec<PathBuf>,
}

impl std::fmt::Display for BuildSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "weft: {} materials, {} variants, {} files, {} bytes in {:.2} s",
            self.materials, self.variants, self.files, self.bytes, self.seconds
        )
    }
}

/// A failed build: diagnostics and the sources they point into.
pub struct BuildFailure {
    pub diagnostics: Vec<Diagnostic>,
    pub sources: SourceMap,
}

impl BuildFailure {
    pub fn render(&self) -> String {
        render_all(&self.diagnostics, &self.sources)
    }
    /// Exit code: 2 when any diagnostic is an internal error, else 1.
    pub fn exit_code(&self) -> i32 {
        if self.diagnostics.iter().any(|d| d.severity == crate::diag::Severity::Internal) {
            2
        } else {
            1
        }
    }
}

impl std::fmt::Debug for BuildFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.render())
    }
}

/// The material files of a directory, sorted by name.
pub fn material_files(dir: &Path) -> Result<Vec<PathBuf>, Diagnostic> {
    let rd = std::fs::read_dir(dir)
        .map_err(|e| Diagnostic::error(format!("cannot read material directory `{}`: {e}", dir.display())))?;
    let mut files: Vec<PathBuf> = rd
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml") && p.is_file())
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(Diagnostic::error(format!("no `*.toml` material files in `{}`", dir.display())));
    }
    Ok(files)
}

/// Compiles `files` and writes `out` atomically: on any error nothing in `out` changes.
pub fn build_files(files: &[PathBuf], out: &Path, options: &Options) -> Result<BuildSummary, BuildFailure> {
    let start = Instant::now();
    let mut sources = SourceMap::new();
    let mut diags = Vec::new();
    let mut frontends = Vec::new();
    for f in files {
        match load(&mut sources, f) {
            Ok(fe) => frontends.push(fe),
            Err(d) => diags.extend(d),
        }
    }
    // Material names must be unique: they name the output folders.
    let mut names = std::collections::HashMap::new();
    for fe in &frontends {
        if let Some(prev) = names.insert(fe.material.name.clone(), fe.material.name_span) {
            diags.push(
                Diagnostic::error(format!("two materials are named `{}`", fe.material.name))
                    .at(fe.material.name_span, "second material with this name")
                    .also(prev, "first one"),
            );
        }
    }
    let inputs: Vec<PathBuf> = files.to_vec();
    use rayon::prelude::*;
    let results: Vec<Result<CompiledMaterial, Vec<Diagnostic>>> =
        frontends.into_par_iter().map(|fe| compile_material(fe, options)).collect();
    let mut compiled = Vec::new();
    for r in results {
        match r {
            Ok(c) => compiled.push(c),
            Err(d) => diags.extend(d),
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(BuildFailure { diagnostics: diags, sources });
    }
    let mut summary =
        write_outputs(&compiled, out, &options.targets).map_err(|d| BuildFailure { diagnostics: vec![d], sources })?;
    summary.seconds = start.elapsed().as_secs_f64();
    summary.inputs = inputs;
    Ok(summary)
}

/// Compiles every material in `dir` into `out`.
pub fn build_dir(dir: &Path, out: &Path, options: &Options) -> Result<BuildSummary, BuildFailure> {
    let files = material_files(dir).map_err(|d| BuildFailure { diagnostics: vec![d], sources: SourceMap::new() })?;
    build_files(&files, out, options)
}

/// Writes every output and the manifest into a fresh temporary directory beside `out`,
/// then swaps it into place.
fn write_outputs(compiled: &[CompiledMaterial], out: &Path, targets: &[Target]) -> Result<BuildSummary, Diagnostic> {
    let io =
        |what: &str, p: &Path, e: std::io::Error| Diagnostic::error(format!("cannot {what} `{}`: {e}", p.display()));
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| io("create", parent, e))?;
    let name = out.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| "out".into());
    let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).map_err(|e| io("create", &tmp, e))?;
    let result = (|| {
        let mut summary = BuildSummary { materials: compiled.len(), ..Default::default() };
        let mut per_material = Vec::new();
        for cm in compiled {
            let m = &cm.frontend.material;
            std::fs::create_dir_all(tmp.join(&m.name)).map_err(|e| io("create", &tmp.join(&m.name), e))?;
            let mut by_hash: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
            let mut files: Vec<Vec<reflect::FileEntry>> = Vec::new();
            for (vi, v) in cm.variants.iter().enumerate() {
                summary.variants += 1;
                // Identical modules share files: point at the first variant that had it.
                if let Some(&first) = by_hash.get(v.module_hash.as_str()) {
                    let shared = files[first].clone();
                    files.push(shared);
                    continue;
                }
                by_hash.insert(&v.module_hash, vi);
                let mut fs = Vec::new();
                for o in &v.outputs {
                    let rel = reflect::output_path(m, &v.key, o);
                    let path = tmp.join(&rel);
                    std::fs::write(&path, &o.bytes).map_err(|e| io("write", &path, e))?;
                    summary.files += 1;
                    summary.bytes += o.bytes.len() as u64;
                    fs.push(reflect::FileEntry {
                        target: o.target,
                        stage: o.stage,
                        hash: reflect::sha256_hex(&o.bytes),
                        path: rel,
                        glsl_names: o.glsl_names.clone(),
                    });
                }
                files.push(fs);
            }
            per_material.push((cm, files));
        }
        let manifest = reflect::manifest(&per_material, targets);
        let text =
            serde_json::to_string_pretty(&manifest).map_err(|e| Diagnostic::internal(format!("manifest: {e}")))? + "\n";
        let mpath = tmp.join("manifest.json");
        std::fs::write(&mpath, &text).map_err(|e| io("write", &mpath, e))?;
        summary.files += 1;
        summary.bytes += text.len() as u64;
        Ok(summary)
    })();
    let summary = match result {
        Ok(s) => s,
        Err(d) => {
            let _ = std::fs::remove_dir_all(&tmp);
            return Err(d);
        }
    };
    // Swap: the old output stays intact until the new one is complete.
    let old = parent.join(format!(".{name}.old-{}", std::process::id()));
    let had_old = out.exists();
    if had_old {
        std::fs::rename(out, &old).map_err(|e| io("replace", out, e))?;
    }
    if let Err(e) = std::fs::rename(&tmp, out) {
        if had_old {
            let _ = std::fs::rename(&old, out);
        }
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(io("replace", out, e));
    }
    if had_old {
        let _ = std::fs::remove_dir_all(&old);
    }
    Ok(summary)
}

/// The `build.rs` front end: compiles a material directory into `OUT_DIR` (or a chosen
/// directory), tells cargo which inputs to watch, and turns diagnostics into cargo errors.
/// Beside the outputs it writes `materials.rs` (see [`crate::codegen`]): include it with
/// `include!(concat!(env!("WEFT_OUT_DIR"), "/materials.rs"))` for one typed `Params` struct
/// per material and the whole library embedded (`MANIFEST`, `FILES`).
///
/// ```no_run
/// // build.rs
/// if weft_compiler::Build::new().materials("materials").run().is_err() {
///     std::process::exit(1);
/// }
/// ```
#[derive(Clone, Debug)]
pub struct Build {
    materials: PathBuf,
    out_dir: Option<PathBuf>,
    options: Options,
}

impl Default for Build {
    fn default() -> Self {
        Self::new()
    }
}

impl Build {
    pub fn new() -> Self {
        Build { materials: PathBuf::from("materials"), out_dir: None, options: Options::default() }
    }

    /// Directory of `*.toml` materials (default `materials`).
    pub fn materials(mut self, dir: impl Into<PathBuf>) -> Self {
        self.materials = dir.into();
        self
    }

    /// Where to write (default: `$OUT_DIR/weft`).
    pub fn out_dir(mut self, dir: impl Into<PathBuf>) -> Self {
        self.out_dir = Some(dir.into());
        self
    }

    pub fn targets(mut self, targets: &[Target]) -> Self {
        self.options.targets = targets.to_vec();
        self
    }

    pub fn all_variants(mut self, yes: bool) -> Self {
        self.options.all_variants = yes;
        self
    }

    pub fn max_variants(mut self, n: u64) -> Self {
        self.options.max_variants = n;
        self
    }

    /// The directory `run` writes to.
    pub fn output_dir(&self) -> Option<PathBuf> {
        self.out_dir.clone().or_else(|| std::env::var_os("OUT_DIR").map(|d| PathBuf::from(d).join("weft")))
    }

    /// Compiles and writes. Inside a cargo build script (`OUT_DIR` set) it prints
    /// `cargo::rerun-if-changed` for each input and one `cargo::error` line per line of diagnostics;
    /// this is the only place weft prints, because printing is how build scripts talk.
    pub fn run(&self) -> Result<BuildSummary, BuildFailure> {
        let in_build_script = std::env::var_os("OUT_DIR").is_some() && std::env::var_os("CARGO_MANIFEST_DIR").is_some();
        let Some(out) = self.output_dir() else {
            return Err(BuildFailure {
                diagnostics: vec![Diagnostic::error(
                    "no output directory: call `.out_dir(..)` or run inside a build script",
                )],
                sources: SourceMap::new(),
            });
        };
        if in_build_script {
            println!("cargo::rerun-if-changed={}", self.materials.display());
            if let Ok(files) = material_files(&self.materials) {
                for f in files {
                    println!("cargo::rerun-if-changed={}", f.display());
                }
            }
        }
        let r = build_dir(&self.materials, &out, &self.options).and_then(|summary| {
            // Rust bindings beside the outputs: typed parameter structs and the embedded library.
            let fail = |d: Diagnostic| BuildFailure { diagnostics: vec![d], sources: SourceMap::new() };
            let text = std::fs::read_to_string(out.join("manifest.json"))
                .map_err(|e| fail(Diagnostic::error(format!("cannot read the manifest just written: {e}"))))?;
            let manifest: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| fail(Diagnostic::internal(format!("manifest: {e}"))))?;
            let code = crate::codegen::rust_bindings(&manifest, &out).map_err(|e| fail(Diagnostic::internal(e)))?;
            std::fs::write(out.join("materials.rs"), code)
                .map_err(|e| fail(Diagnostic::error(format!("cannot write materials.rs: {e}"))))?;
            Ok(summary)
        });
        if in_build_script {
            match &r {
                Ok(_) => println!("cargo::rustc-env=WEFT_OUT_DIR={}", out.display()),
                Err(f) => {
                    for line in f.render().lines() {
                        println!("cargo::error={line}");
                    }
                }
            }
        }
        r
    }
}
