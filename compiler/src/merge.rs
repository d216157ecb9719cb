//! `weft merge OUT SHARD...`: joins the shards of a build split over machines
//! (`weft build --shard I/N`) into the library one machine would have built, byte for byte
//! (manifest and shader files; the incremental-build cache `.weft-fingerprints.json` is not
//! written, so the next build into OUT compiles everything once).
//!
//! The shards must be all N parts of one build: the same sources, compiler and options (their
//! manifests carry the same `build.shard.build` id), each index once. The merged manifest is
//! rebuilt the way a build writes it: variants in canonical order, each material's tables
//! (files, GL names, pass lists, resource sets) interned in that order. Every file is checked
//! against its content-addressed name as it is copied; the output is written atomically.

use crate::diag::{Code, Diagnostic};
use crate::library::BuildSummary;
use crate::out_dir;
use crate::reflect::{self, intern};
use std::path::{Path, PathBuf};
use weft_interface as wi;

fn error(code: Code, message: impl Into<String>) -> Diagnostic {
    Diagnostic::error(code, message.into())
}

/// One shard's library, read and checked.
struct ShardLib {
    dir: PathBuf,
    manifest: wi::Manifest,
    shard: wi::Shard,
}

fn read_shard(dir: &Path) -> Result<ShardLib, Diagnostic> {
    let manifest = crate::info::open(dir)?.manifest;
    let shard = manifest.build.as_ref().and_then(|b| b.shard.clone()).ok_or_else(|| {
        error(
            Code::MergeMismatch,
            format!(
                "`{}` is not a shard (no `build.shard`): build shards with `weft build --shard I/N`",
                dir.display()
            ),
        )
    })?;
    Ok(ShardLib { dir: dir.to_path_buf(), manifest, shard })
}

/// A variant with its shared parts resolved to values, from one shard.
struct Resolved {
    order: Vec<usize>,
    key: String,
    /// (target, stage) -> (file name, source shard directory), in emit order.
    files: Vec<(wi::Target, Option<u8>, String, usize)>,
    gl_names: Option<wi::StageNames>,
    passes: Vec<wi::Pass>,
    uses: wi::Uses,
}

/// The value indices of `key` in the material's static features, for canonical order.
fn order_of(m: &wi::Material, key: &str) -> Result<Vec<usize>, Diagnostic> {
    m.key_values(key).map_err(|e| {
        error(
            Code::MergeMismatch,
            format!("material `{}`: variant key `{key}` does not match its features ({e:?})", m.name),
        )
    })
}

/// Joins `shards` into `out`.
pub fn merge(out: &Path, shards: &[PathBuf]) -> Result<BuildSummary, Diagnostic> {
    let start = std::time::Instant::now();
    let libs = read_shards(out, shards)?;
    let (merged, copies) = merged_library(&libs)?;
    let summary = write_merged(out, &merged, &copies)?;
    Ok(BuildSummary { seconds: start.elapsed().as_secs_f64(), ..summary })
}

/// Every shard of `shards`, checked to be all N parts of one build, each once, none of them
/// `out` or inside it or holding it.
fn read_shards(out: &Path, shards: &[PathBuf]) -> Result<Vec<ShardLib>, Diagnostic> {
    if shards.is_empty() {
        return Err(error(Code::MergeMismatch, "no shards to merge"));
    }
    let libs: Vec<ShardLib> = shards.iter().map(|d| read_shard(d)).collect::<Result<_, _>>()?;
    // All N parts of one build, each once.
    let first = &libs[0];
    let count = first.shard.count;
    let mut seen = vec![None::<&Path>; count as usize];
    for lib in &libs {
        let same_build = lib.shard.build == first.shard.build && lib.shard.count == count;
        if !same_build {
            return Err(error(
                Code::MergeMismatch,
                format!(
                    "`{}` and `{}` are shards of different builds (other sources, compiler or options, or another N)",
                    first.dir.display(),
                    lib.dir.display()
                ),
            ));
        }
        let slot = &mut seen[(lib.shard.index - 1) as usize];
        if let Some(other) = slot {
            return Err(error(
                Code::MergeMismatch,
                format!("`{}` and `{}` are both shard {}/{count}", other.display(), lib.dir.display(), lib.shard.index),
            ));
        }
        *slot = Some(&lib.dir);
    }
    let missing: Vec<String> =
        seen.iter().enumerate().filter(|(_, s)| s.is_none()).map(|(i, _)| format!("{}/{count}", i + 1)).collect();
    if !missing.is_empty() {
        return Err(error(
            Code::MergeMismatch,
            format!("shard(s) {} missing: a merge needs all {count} parts", missing.join(", ")),
        ));
    }
    // The merged output may not be one of the shards, inside one, or hold one.
    let out_abs = out_dir::resolve(out);
    for shard in shards {
        let s = out_dir::resolve(shard);
        if out_abs == s || out_abs.starts_with(&s) || s.starts_with(&out_abs) {
            return Err(error(
                Code::MergeMismatch,
                format!(
                    "output directory `{}` is, lies inside or contains shard `{}`; merge into a directory of its own",
                    out.display(),
                    shard.display()
                ),
            ));
        }
    }
    out_dir::check_output(out, &out_dir::Sources { dirs: shards.to_vec(), files: Vec::new() })?;
    Ok(libs)
}

/// The manifest a single machine would have written, and the files to copy into it:
/// `(source file, path in the output)`.
fn merged_library(libs: &[ShardLib]) -> Result<(wi::Manifest, Vec<(PathBuf, String)>), Diagnostic> {
    let first = &libs[0];
    let mut merged = first.manifest.clone();
    if let Some(b) = merged.build.as_mut() {
        b.shard = None;
    }
    let mut copies: Vec<(PathBuf, String)> = Vec::new(); // (source file, path in out)
    for (mi, m) in first.manifest.materials.iter().enumerate() {
        let mut resolved: Vec<Resolved> = Vec::new();
        for (si, lib) in libs.iter().enumerate() {
            let Some(sm) = lib.manifest.materials.get(mi).filter(|x| x.name == m.name) else {
                return Err(error(
                    Code::MergeMismatch,
                    format!("`{}` has no material `{}` in its place", lib.dir.display(), m.name),
                ));
            };
            for v in &sm.variants {
                let name = |i: u32| {
                    sm.files.get(i as usize).cloned().ok_or_else(|| {
                        error(
                            Code::MergeMismatch,
                            format!("`{}`: material `{}` has no file {i}", lib.dir.display(), sm.name),
                        )
                    })
                };
                let mut files = Vec::new();
                for &t in &lib.manifest.targets {
                    if let Some(i) = v.files.single(t) {
                        files.push((t, None, name(i)?, si));
                    } else if let Some([vs, fs]) = v.files.stages(t) {
                        files.push((t, Some(0), name(vs)?, si));
                        files.push((t, Some(1), name(fs)?, si));
                    }
                }
                resolved.push(Resolved {
                    order: order_of(m, &v.key)?,
                    key: v.key.clone(),
                    files,
                    gl_names: sm.names_of(v).cloned(),
                    passes: sm.passes_of(v).to_vec(),
                    uses: sm.uses_of(v),
                });
            }
        }
        resolved.sort_by(|a, b| a.order.cmp(&b.order));
        if let Some(w) = resolved.windows(2).find(|w| w[0].key == w[1].key) {
            return Err(error(
                Code::MergeMismatch,
                format!("material `{}`: variant `{}` is in two shards", m.name, w[0].key),
            ));
        }
        let target = &mut merged.materials[mi];
        target.gl_names.clear();
        target.passes.clear();
        target.uses.clear();
        target.variants.clear();
        let mut table = reflect::FileTable::default();
        for r in resolved {
            let mut vf = wi::VariantFiles::default();
            for (t, stage, file, si) in &r.files {
                let (index, new) = table.index(file);
                if new {
                    copies.push((libs[*si].dir.join(&m.name).join(file), format!("{}/{file}", m.name)));
                }
                vf.set(*t, usize::from(stage.unwrap_or(0)), index);
            }
            let gl_names = r.gl_names.map(|n| intern(&mut target.gl_names, n));
            let passes = intern(&mut target.passes, r.passes);
            let uses = intern(&mut target.uses, r.uses);
            target.variants.push(wi::Variant { files: vf, gl_names, key: r.key, passes, uses });
        }
        target.files = table.names;
    }
    Ok((merged, copies))
}

/// Writes the merged library into `out`: each file checked against its name, the manifest,
/// then one swap.
fn write_merged(out: &Path, merged: &wi::Manifest, copies: &[(PathBuf, String)]) -> Result<BuildSummary, Diagnostic> {
    let (guard, recovered) = out_dir::prepare(out)?;
    let tree = out_dir::TreeWriter::create(&guard)?;
    for (from, rel) in copies {
        let bytes = std::fs::read(from)
            .map_err(|e| error(Code::WriteFailed, format!("cannot read `{}`: {e}", from.display())))?;
        if !reflect::matches_its_name(rel, &bytes) {
            return Err(error(
                Code::InvalidLibrary,
                format!("`{}` is damaged: its SHA-256 does not match its name", from.display()),
            ));
        }
        tree.write(rel, &bytes)?;
    }
    let value = serde_json::to_value(merged).map_err(|e| Diagnostic::internal(format!("manifest: {e}")))?;
    tree.write("manifest.json", reflect::json::to_text(&value).as_bytes())?;
    let (files, bytes) = tree.written();
    let variants = merged.materials.iter().map(|m| m.variants.len()).sum();
    tree.commit(out)?;
    let summary =
        BuildSummary { materials: merged.materials.len(), recovered, files, bytes, variants, ..Default::default() };
    Ok(summary)
}
