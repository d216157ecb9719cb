//! Building a directory of materials into an output directory, atomically, and the
//! `build.rs` front end [`Build`].

use crate::diag::{render_all, Code, Diagnostic, SourceMap};
use crate::emit::Target;
use crate::out_dir::FINGERPRINTS_FILE;
use crate::reflect;
use crate::{fingerprint, load_with, out_dir, CompiledMaterial, Frontend, Options};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a build wrote.
#[derive(Clone, Debug, Default)]
pub struct BuildSummary {
    /// Materials in the library.
    pub materials: usize,
    /// Variants in the library.
    pub variants: usize,
    /// Shader files written (content-addressed: identical text is one file).
    pub files: usize,
    /// Bytes of those files.
    pub bytes: u64,
    /// Wall time of the build.
    pub seconds: f64,
    /// Materials copied unchanged from the previous build ([`Options::incremental`]).
    pub reused: usize,
    /// Variants compiled by this build (the rest were reused).
    pub compiled_variants: usize,
    /// Every input read (material files), for `cargo:rerun-if-changed`.
    pub inputs: Vec<PathBuf>,
    /// What this build did with the leftovers of an earlier build that was killed (a tree
    /// restored or removed), one line each; see docs/architecture.md (`out_dir`).
    pub recovered: Vec<String>,
    /// With [`Options::selection`]: listed variants that no longer exist, one line each.
    pub skipped: Vec<String>,
    /// Warnings of the materials compiled (E0607: static feature values that change
    /// nothing), rendered as `weft check` renders diagnostics; empty when there are none.
    pub warnings: String,
}

impl std::fmt::Display for BuildSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for note in self.recovered.iter().chain(&self.skipped) {
            writeln!(f, "weft: {note}")?;
        }
        write!(
            f,
            "weft: {} materials ({} unchanged), {} variants ({} compiled), {} files, {} bytes in {:.2} s",
            self.materials, self.reused, self.variants, self.compiled_variants, self.files, self.bytes, self.seconds
        )
    }
}

/// A failed build: diagnostics and the sources they point into.
pub struct BuildFailure {
    /// Every problem found, in the order found.
    pub diagnostics: Vec<Diagnostic>,
    /// The sources the diagnostics point into (render them against it).
    pub sources: SourceMap,
}

impl BuildFailure {
    /// The diagnostics as the command line prints them (plain text, no colour).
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

/// The material files of a directory, sorted by name. Every `*.toml` entry must be a
/// regular file (or a link to one): a directory, FIFO, device, dangling or looping link
/// named like a material is an error, never silently skipped.
pub fn material_files(dir: &Path) -> Result<Vec<PathBuf>, Diagnostic> {
    let rd = std::fs::read_dir(dir).map_err(|e| {
        Diagnostic::error(Code::FileUnreadable, format!("cannot read material directory `{}`: {e}", dir.display()))
    })?;
    let mut files = Vec::new();
    let mut refused = Vec::new();
    for entry in rd {
        let entry = entry.map_err(|e| {
            Diagnostic::error(Code::FileUnreadable, format!("cannot read material directory `{}`: {e}", dir.display()))
        })?;
        let p = entry.path();
        if p.extension().is_none_or(|x| x != "toml") {
            continue;
        }
        match crate::material::file_kind(&p) {
            None => files.push(p),
            Some(kind) => refused.push(format!("`{}` is {kind}", p.display())),
        }
    }
    files.sort();
    refused.sort();
    if let Some(first) = refused.first() {
        let mut d = Diagnostic::error(Code::NotAFile, format!("{first}, not a material file"));
        for more in &refused[1..] {
            d = d.note(format!("also: {more}"));
        }
        return Err(d.note("every `*.toml` in a material directory is compiled; rename or remove these"));
    }
    if files.is_empty() {
        return Err(Diagnostic::error(Code::NoMaterials, format!("no `*.toml` material files in `{}`", dir.display())));
    }
    Ok(files)
}

/// Largest usage list read (64 MiB: about half a million variants).
pub const MAX_USAGE_BYTES: u64 = 64 << 20;

/// Reads a usage list (`docs/usage.md`, written by weft-runtime's `Library::write_usage`)
/// as the variants to build. A special file, a file that is not a usage list of this
/// version, or a key that is not a key is an error naming the file.
pub fn read_usage(path: &Path) -> Result<crate::variants::Selection, Diagnostic> {
    use std::io::Read;
    let shown = path.display();
    if let Some(kind) = crate::material::file_kind(path) {
        return Err(Diagnostic::error(Code::NotAFile, format!("usage list `{shown}` is {kind}, not a file")));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_USAGE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| Diagnostic::error(Code::FileUnreadable, format!("cannot read usage list `{shown}`: {e}")))?;
    if bytes.len() as u64 > MAX_USAGE_BYTES {
        return Err(Diagnostic::error(
            Code::FileTooLarge,
            format!("usage list `{shown}` is larger than {MAX_USAGE_BYTES} bytes"),
        ));
    }
    let usage: weft_interface::Usage = serde_json::from_slice(&bytes).map_err(|e| {
        Diagnostic::error(Code::InvalidUsageList, format!("`{shown}` is not a usage list: {e}"))
            .note("a usage list is JSON: {\"format\": \"weft-usage\", \"version\": 1, \"variants\": [{\"material\", \"key\", \"passes\"}]} (docs/usage.md)")
    })?;
    if usage.format != weft_interface::USAGE_FORMAT || usage.version != weft_interface::USAGE_VERSION {
        return Err(Diagnostic::error(
            Code::InvalidUsageList,
            format!(
                "`{shown}` is `{}` version {}; this weft reads `{}` version {}",
                usage.format,
                usage.version,
                weft_interface::USAGE_FORMAT,
                weft_interface::USAGE_VERSION
            ),
        ));
    }
    Ok(crate::variants::Selection::from_usage(&usage))
}

/// Compiles `files` and writes `out` atomically: on any error nothing in `out` changes.
/// With [`Options::incremental`], a material whose fingerprint and files are unchanged in
/// `out` is copied from there instead of compiled.
pub fn build_files(files: &[PathBuf], out: &Path, options: &Options) -> Result<BuildSummary, BuildFailure> {
    build_sources(&out_dir::Sources { dirs: Vec::new(), files: files.to_vec() }, out, options, &|_, _| {})
}

/// [`build_files`] over `sources.files`, refusing an `out` that is, contains or lies inside
/// one of `sources.dirs`.
fn build_sources(
    input: &out_dir::Sources,
    out: &Path,
    options: &Options,
    progress: Progress<'_>,
) -> Result<BuildSummary, BuildFailure> {
    let start = Instant::now();
    let files = &input.files;
    let fail = |d: Diagnostic| BuildFailure { diagnostics: vec![d], sources: SourceMap::new() };
    out_dir::check_output(out, input).map_err(fail)?;
    let (guard, recovered) = out_dir::prepare(out).map_err(fail)?;
    let mut sources = SourceMap::new();
    let mut diags = Vec::new();
    let mut frontends = Vec::new();
    let mut parsed = crate::ParseCache::default();
    for f in files {
        match load_with(&mut sources, &mut parsed, f) {
            Ok(fe) => frontends.push(fe),
            Err(d) => diags.extend(d),
        }
    }
    diags.extend(name_errors(&frontends, options));
    let inputs: Vec<PathBuf> = files.to_vec();
    let previous = if options.incremental { previous_build(out) } else { Default::default() };
    let jobs: Vec<(Frontend, String, Option<Reused>)> = frontends
        .into_iter()
        .map(|fe| {
            let hash = fingerprint(&fe, &sources, options);
            let reused = previous.get(&fe.material.name).and_then(|(entry, old)| reuse(out, entry, old, &hash));
            (fe, hash, reused)
        })
        .collect();
    // Shards of one build share an id: every material's fingerprint without the shard.
    let shard_build = options.shard.map(|_| {
        let whole = Options { shard: None, ..options.clone() };
        let mut ids: Vec<String> = jobs
            .iter()
            .map(|(fe, _, _)| format!("{}={}", fe.material.name, fingerprint(fe, &sources, &whole)))
            .collect();
        ids.sort();
        crate::hash::sha256_hex(ids.join("\n").as_bytes())
    });
    let written = write_outputs(jobs, out, options, (recovered, shard_build), &guard, &mut diags, progress);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(BuildFailure { diagnostics: diags, sources });
    }
    let warnings: Vec<Diagnostic> =
        diags.into_iter().filter(|d| d.severity == crate::diag::Severity::Warning).collect();
    let warnings = render_all(&warnings, &sources);
    let mut summary = written.map_err(|d| BuildFailure { diagnostics: vec![d], sources })?;
    summary.warnings = warnings;
    summary.seconds = start.elapsed().as_secs_f64();
    summary.inputs = inputs;
    Ok(summary)
}

/// Material names must be unique (they name the output folders), and a variant list may
/// only name materials that are built.
fn name_errors(frontends: &[Frontend], options: &Options) -> Vec<Diagnostic> {
    let mut diags = Vec::new();
    let mut names = std::collections::HashMap::new();
    for fe in frontends {
        if let Some(prev) = names.insert(fe.material.name.clone(), fe.material.name_span) {
            diags.push(
                Diagnostic::error(
                    Code::DuplicateMaterialName,
                    format!("two materials are named `{}`", fe.material.name),
                )
                .at(fe.material.name_span, "second material with this name")
                .also(prev, "first one"),
            );
        }
    }
    let Some(sel) = &options.selection else { return diags };
    let mut all: Vec<&str> = names.keys().map(String::as_str).collect();
    all.sort_unstable();
    for name in sel.keys.keys().filter(|n| !names.contains_key(*n)) {
        let d = Diagnostic::error(
            Code::UnknownMaterial,
            format!("the variant list names material `{name}`, which is not among the materials built"),
        );
        let d = crate::diag::suggest(d, name, names.keys().map(String::as_str), "material");
        diags.push(d.note(format!("materials: {}", all.join(", "))));
    }
    diags
}

/// A material taken from the previous build: its manifest entry and its files (path
/// relative to the output, size), checked against their names.
struct Reused {
    entry: weft_interface::Material,
    hash: String,
    files: Vec<(String, u64)>,
}

impl Reused {
    fn variant_count(&self) -> usize {
        self.entry.variants.len()
    }
}

/// The manifest file's text; the engine interface comes from any material's program.
fn manifest_text(
    any: &Frontend,
    entries: Vec<weft_interface::Material>,
    options: &Options,
    shard_build: Option<&str>,
) -> Result<String, Diagnostic> {
    let mut manifest = reflect::manifest(&any.program, entries, options);
    if let (Some(build), Some(shard), Some(b)) = (shard_build, options.shard, manifest.build.as_mut()) {
        b.shard = Some(weft_interface::Shard { build: build.to_string(), count: shard.count, index: shard.index });
    }
    let value = serde_json::to_value(&manifest).map_err(|e| Diagnostic::internal(format!("manifest: {e}")))?;
    Ok(reflect::json::to_text(&value))
}

enum Built {
    Compiled(CompiledMaterial, String),
    Reused(Frontend, Box<Reused>),
}

/// The material entries of `out/manifest.json` with their fingerprints, by name; empty when
/// either file is missing or not of this format.
fn previous_build(out: &Path) -> std::collections::HashMap<String, (weft_interface::Material, String)> {
    let mut map = std::collections::HashMap::new();
    let read = |name: &str| std::fs::read_to_string(out.join(name)).ok();
    let (Some(manifest), Some(fingerprints)) = (read("manifest.json"), read(FINGERPRINTS_FILE)) else {
        return map;
    };
    let Ok(manifest) = weft_interface::read_manifest(&manifest) else { return map };
    let Ok(fingerprints) = serde_json::from_str::<std::collections::BTreeMap<String, String>>(&fingerprints) else {
        return map;
    };
    if manifest.format_version != reflect::FORMAT_VERSION {
        return map;
    }
    for m in manifest.materials {
        if let Some(hash) = fingerprints.get(&m.name) {
            map.insert(m.name.clone(), (m, hash.clone()));
        }
    }
    map
}

/// `.weft-fingerprints.json`: (material name, fingerprint) pairs.
fn fingerprints_text<'a>(pairs: impl Iterator<Item = (&'a str, &'a str)>) -> String {
    let map: serde_json::Map<String, serde_json::Value> =
        pairs.map(|(name, hash)| (name.to_string(), serde_json::json!(hash))).collect();
    serde_json::to_string_pretty(&map).unwrap_or_default() + "\n"
}

impl Built {
    fn fingerprint(&self) -> (&str, &str) {
        match self {
            Built::Compiled(cm, h) => (&cm.frontend.material.name, h),
            Built::Reused(fe, r) => (&fe.material.name, &r.hash),
        }
    }
}

/// The previous outputs of a material if its fingerprint is `hash` and every file it lists
/// is present with the SHA-256 its name records.
fn reuse(out: &Path, entry: &weft_interface::Material, old: &str, hash: &str) -> Option<Reused> {
    if old != hash {
        return None;
    }
    let mut files: Vec<(String, u64)> = Vec::new();
    for index in 0..entry.files.len() as u32 {
        let rel = entry.path(index)?;
        // Only plain relative paths inside `out`, named by their content.
        if Path::new(&rel).components().any(|c| !matches!(c, std::path::Component::Normal(_))) {
            return None;
        }
        let bytes = std::fs::read(out.join(&rel)).ok()?;
        if !reflect::matches_its_name(&rel, &bytes) {
            return None;
        }
        files.push((rel, bytes.len() as u64));
    }
    Some(Reused { entry: entry.clone(), hash: hash.to_string(), files })
}

/// Compiles every material in `dir` into `out`.
pub fn build_dir(dir: &Path, out: &Path, options: &Options) -> Result<BuildSummary, BuildFailure> {
    build_dir_with_progress(dir, out, options, &|_, _| {})
}

/// A build's progress: (variants compiled, variants to compile), called from worker threads
/// after each variant. The library never prints; a front end draws it (the CLI: a bar on a
/// terminal).
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// [`build_dir`], reporting progress.
pub fn build_dir_with_progress(
    dir: &Path,
    out: &Path,
    options: &Options,
    progress: Progress<'_>,
) -> Result<BuildSummary, BuildFailure> {
    let files = material_files(dir).map_err(|d| BuildFailure { diagnostics: vec![d], sources: SourceMap::new() })?;
    build_sources(&out_dir::Sources { dirs: vec![dir.to_path_buf()], files }, out, options, progress)
}

/// When every material was reused and the manifest would not change, `out` is already what
/// this build would write: nothing is written (a no-op rebuild).
fn up_to_date(
    jobs: &[(Frontend, String, Option<Reused>)],
    out: &Path,
    options: &Options,
    shard_build: Option<&str>,
) -> Option<BuildSummary> {
    let mut summary = BuildSummary { materials: jobs.len(), ..Default::default() };
    let mut entries = Vec::new();
    for (_, _, r) in jobs {
        let r = r.as_ref()?;
        summary.reused += 1;
        summary.variants += r.variant_count();
        summary.files += r.files.len();
        summary.bytes += r.files.iter().map(|(_, n)| n).sum::<u64>();
        entries.push(r.entry.clone());
    }
    let text = manifest_text(&jobs.first()?.0, entries, options, shard_build).ok()?;
    let old = std::fs::read(out.join("manifest.json")).ok()?;
    let fingerprints = std::fs::read(out.join(FINGERPRINTS_FILE)).ok()?;
    let expected = fingerprints_text(jobs.iter().map(|(fe, h, _)| (fe.material.name.as_str(), h.as_str())));
    (old == text.as_bytes() && fingerprints == expected.as_bytes()).then(|| {
        summary.files += 2;
        summary.bytes += (old.len() + fingerprints.len()) as u64;
        summary
    })
}

/// Compiles what is not reused and writes every output and the manifest into a fresh
/// temporary directory beside `out`, then swaps it into place (see [`crate::out_dir`] for
/// the guarantees). Materials go one after another, each in chunks of variants whose files
/// are written as soon as they are compiled ([`crate::compile_material_streaming`]), so
/// memory does not grow with the variant space. Compile errors go to `diags` (every
/// material is still compiled, to report them all) and leave `out` untouched.
fn write_outputs(
    jobs: Vec<(Frontend, String, Option<Reused>)>,
    out: &Path,
    options: &Options,
    (recovered, shard_build): (Vec<String>, Option<String>),
    guard: &out_dir::Guard,
    diags: &mut Vec<Diagnostic>,
    progress: Progress<'_>,
) -> Result<BuildSummary, Diagnostic> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    // A no-op rebuild: every material reused and the manifest unchanged.
    if !diags.iter().any(Diagnostic::is_error) {
        if let Some(summary) = up_to_date(&jobs, out, options, shard_build.as_deref()) {
            return Ok(BuildSummary { recovered, ..summary });
        }
    }
    let tree = out_dir::TreeWriter::create(guard)?;
    let total: usize = jobs
        .iter()
        .filter(|(_, _, r)| r.is_none())
        .map(|(fe, _, _)| crate::variants_to_build(fe, options).map_or(0, |(k, _)| k.len()))
        .sum();
    let compiled = AtomicUsize::new(0);
    let mut summary = BuildSummary { materials: jobs.len(), ..Default::default() };
    let mut entries = Vec::new();
    let mut built: Vec<Built> = Vec::new();
    for (fe, hash, reused) in jobs {
        if let Some(r) = reused {
            summary.reused += 1;
            summary.variants += r.variant_count();
            // Content-addressed files never change: link them, copy where that fails.
            for (rel, size) in &r.files {
                tree.link(&out.join(rel), rel, *size)?;
            }
            entries.push(r.entry.clone());
            built.push(Built::Reused(fe, Box::new(r)));
            continue;
        }
        let counter = || progress(compiled.fetch_add(1, Ordering::Relaxed) + 1, total);
        match compile_into(&tree, fe, options, &counter)? {
            Ok((cm, files)) => {
                summary.variants += cm.variants.len();
                summary.compiled_variants += cm.variants.len();
                summary.skipped.extend(cm.skipped.iter().cloned());
                let keys: Vec<crate::variants::VariantKey> = cm.variants.iter().map(|v| v.key.clone()).collect();
                diags.extend(crate::redundant::redundant_feature_values(&cm.frontend.material, &keys, &files));
                diags.extend(crate::redundant::dead_texture_samples(&cm.frontend, &keys));
                diags.extend(crate::unseen::unseen_looks(&cm.frontend, &keys));
                entries.push(reflect::material_entry(&cm, &files));
                built.push(Built::Compiled(cm, hash));
            }
            Err(d) => diags.extend(d),
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Ok(summary);
    }
    let Some(first) = built.first() else {
        return Err(Diagnostic::error(Code::NoMaterials, "no materials to build"));
    };
    let first = match first {
        Built::Compiled(cm, _) => &cm.frontend,
        Built::Reused(fe, _) => fe,
    };
    let text = manifest_text(first, entries, options, shard_build.as_deref())?;
    tree.write("manifest.json", text.as_bytes())?;
    tree.write(FINGERPRINTS_FILE, fingerprints_text(built.iter().map(Built::fingerprint)).as_bytes())?;
    (summary.files, summary.bytes) = tree.written();
    tree.commit(out)?;
    Ok(BuildSummary { recovered, ..summary })
}

/// A material compiled into the output tree, with each variant's files.
type CompiledInto = (CompiledMaterial, Vec<Vec<reflect::FileEntry>>);

/// Compiles `fe` into `tree`, each variant's files written (content-addressed) as it is
/// done and `done` called once per variant: the compiled material and each variant's files,
/// or its diagnostics. The outer error is the tree's (a file that cannot be written).
fn compile_into(
    tree: &out_dir::TreeWriter,
    fe: Frontend,
    options: &Options,
    done: &(dyn Fn() + Sync),
) -> Result<Result<CompiledInto, Vec<Diagnostic>>, Diagnostic> {
    let name = fe.material.name.clone();
    let per_variant: std::sync::Mutex<std::collections::HashMap<crate::variants::VariantKey, Vec<reflect::FileEntry>>> =
        Default::default();
    let sink = |v: &crate::CompiledVariant| -> Result<(), Diagnostic> {
        let mut fs = Vec::new();
        for o in &v.outputs {
            let sha = crate::hash::sha256_hex(&o.bytes);
            let file = reflect::output_name(o, &sha);
            tree.write_addressed(&format!("{name}/{file}"), &sha, &o.bytes)?;
            fs.push(reflect::FileEntry {
                target: o.target,
                stage: o.stage,
                name: file,
                glsl_names: o.glsl_names.clone(),
            });
        }
        per_variant.lock().map_err(|_| Diagnostic::internal("build state poisoned"))?.insert(v.key.clone(), fs);
        done();
        Ok(())
    };
    let cm = match crate::compile_material_streaming(fe, options, &sink, false) {
        Ok(cm) => cm,
        Err(d) => return Ok(Err(d)),
    };
    let mut per_variant = per_variant.into_inner().map_err(|_| Diagnostic::internal("build state poisoned"))?;
    let files = cm.variants.iter().map(|v| per_variant.remove(&v.key).unwrap_or_default()).collect();
    Ok(Ok((cm, files)))
}

/// The `build.rs` front end: compiles a material directory into `OUT_DIR` (or a chosen
/// directory), tells cargo which inputs to watch, and turns diagnostics into cargo errors.
/// Beside the outputs it writes `materials.rs` (typed bindings, written by the internal `codegen` stage): include it with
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
    /// A build of `materials/` into `shaders-out/` with every default target and the default variant filters.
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

    /// Build these targets (default: [`Target::ALL`]).
    pub fn targets(mut self, targets: &[Target]) -> Self {
        self.options.targets = targets.to_vec();
        self
    }

    /// Build every allowed variant instead of each material's `[variants] build` filter.
    pub fn all_variants(mut self, yes: bool) -> Self {
        self.options.all_variants = yes;
        self
    }

    /// Refuse materials whose static variant space is larger than `n`.
    pub fn max_variants(mut self, n: u64) -> Self {
        self.options.max_variants = n;
        self
    }

    /// Run spirv-opt's performance or size recipe on the SPIR-V (needs SPIRV-Tools installed).
    pub fn optimize(mut self, level: crate::emit::Optimize) -> Self {
        self.options.optimize = Some(level);
        self
    }

    /// Build exactly these variants (for example [`read_usage`] of a recorded session).
    pub fn selection(mut self, selection: crate::variants::Selection) -> Self {
        self.options.selection = Some(selection);
        self
    }

    /// The directory `run` writes to.
    pub fn output_dir(&self) -> Option<PathBuf> {
        self.out_dir.clone().or_else(|| std::env::var_os("OUT_DIR").map(|d| PathBuf::from(d).join("weft")))
    }

    /// Compiles and writes. Inside a cargo build script (`OUT_DIR` set) it prints
    /// `cargo::rerun-if-changed` for each input, one `cargo::error` line per line of diagnostics
    /// and one `cargo::warning` line per line of warnings;
    /// this is the only place weft prints, because printing is how build scripts talk.
    pub fn run(&self) -> Result<BuildSummary, BuildFailure> {
        let in_build_script = std::env::var_os("OUT_DIR").is_some() && std::env::var_os("CARGO_MANIFEST_DIR").is_some();
        let Some(out) = self.output_dir() else {
            return Err(BuildFailure {
                diagnostics: vec![Diagnostic::error(
                    Code::InvalidOutputDirectory,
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
            let text = std::fs::read_to_string(out.join("manifest.json")).map_err(|e| {
                fail(Diagnostic::error(Code::WriteFailed, format!("cannot read the manifest just written: {e}")))
            })?;
            let manifest = weft_interface::read_manifest(&text)
                .map_err(|e| fail(Diagnostic::internal(format!("manifest: {e}"))))?;
            let code = crate::codegen::rust_bindings(&manifest, &out).map_err(|e| fail(Diagnostic::internal(e)))?;
            // Unchanged bindings are not rewritten (no-op rebuilds touch nothing).
            let path = out.join("materials.rs");
            if std::fs::read(&path).ok().as_deref() != Some(code.as_bytes()) {
                out_dir::write_atomic(&path, code.as_bytes()).map_err(fail)?;
            }
            Ok(summary)
        });
        if in_build_script {
            match &r {
                Ok(summary) => {
                    for line in summary.warnings.lines() {
                        println!("cargo::warning={line}");
                    }
                    println!("cargo::rustc-env=WEFT_OUT_DIR={}", out.display())
                }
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
