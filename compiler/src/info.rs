//! `weft info`: what a compiled library holds, as Filament's `matinfo` shows a material
//! package: materials, parameters with offsets and ranges, textures with bindings, features,
//! variants, passes and render state, bytes per target and the build options; and one file
//! of one variant, checked against its name. Text for people, JSON for tools.

use crate::diag::{suggest, Code, Diagnostic};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use weft_interface as wi;

fn error(code: Code, message: impl Into<String>) -> Diagnostic {
    Diagnostic::error(code, message.into())
}

/// A library directory and its manifest.
pub struct Library {
    /// The directory holding `manifest.json`.
    pub dir: PathBuf,
    /// The manifest, read and checked.
    pub manifest: wi::Manifest,
}

/// Opens `dir/manifest.json`: a directory that is no weft library, a manifest that is not
/// JSON or of another format version are errors saying so.
pub fn open(dir: &Path) -> Result<Library, Diagnostic> {
    let path = dir.join("manifest.json");
    let shown = dir.display();
    if !dir.exists() {
        return Err(error(
            Code::InvalidLibrary,
            format!("`{shown}` does not exist; give the folder `weft build` wrote (`weft build -o DIR`)"),
        ));
    }
    if !dir.is_dir() {
        return Err(error(
            Code::InvalidLibrary,
            format!("`{shown}` is not a directory; give the folder `weft build` wrote"),
        ));
    }
    if let Some(kind) = crate::material::file_kind(&path) {
        return Err(error(Code::InvalidLibrary, format!("`{}` is {kind}, not a manifest", path.display())));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| {
        error(Code::InvalidLibrary, format!("`{shown}` is not a weft library: cannot read its manifest.json ({e})"))
    })?;
    let manifest = wi::read_manifest(&text).map_err(|e| {
        let why = match e {
            wi::ReadError::Version { found } => format!(
                "is manifest format {found}; this weft reads format {} (rebuild the library with `weft build`)",
                wi::FORMAT_VERSION
            ),
            wi::ReadError::NoVersion => "has no `format_version`: not a weft manifest".into(),
            wi::ReadError::Invalid(m) => format!("is not a valid manifest: {m}"),
        };
        error(Code::InvalidLibrary, format!("`{}` {why}", path.display()))
    })?;
    Ok(Library { dir: dir.to_path_buf(), manifest })
}

impl Library {
    /// The material named `name`, with a did-you-mean.
    pub fn material(&self, name: &str) -> Result<&wi::Material, Diagnostic> {
        self.manifest.materials.iter().find(|m| m.name == name).ok_or_else(|| {
            let names = self.manifest.materials.iter().map(|m| m.name.as_str());
            let d = error(Code::NotInLibrary, format!("the library has no material `{name}`"));
            suggest(d, name, names, "material").note(format!(
                "materials: {}",
                self.manifest.materials.iter().map(|m| m.name.as_str()).collect::<Vec<_>>().join(", ")
            ))
        })
    }

    /// Bytes on disk of each target's files of `m`, in the manifest's target order.
    fn bytes_per_target(&self, m: &wi::Material) -> Vec<(wi::Target, u64)> {
        let size = |i: u32| m.path(i).and_then(|p| std::fs::metadata(self.dir.join(p)).ok()).map_or(0, |md| md.len());
        self.manifest
            .targets
            .iter()
            .map(|&t| {
                let mut seen = std::collections::BTreeSet::new();
                for v in &m.variants {
                    seen.extend(v.files.single(t));
                    seen.extend(v.files.stages(t).into_iter().flatten());
                }
                (t, seen.into_iter().map(size).sum())
            })
            .collect()
    }

    /// Everything `weft info --json` prints for `m`.
    fn material_json(&self, m: &wi::Material) -> Value {
        let bytes: serde_json::Map<String, Value> =
            self.bytes_per_target(m).into_iter().map(|(t, b)| (t.name().to_string(), json!(b))).collect();
        json!({
            "name": m.name,
            "doc": m.doc,
            "source": m.source,
            "extends": m.extends,
            "uniform_block": m.uniform_block.as_ref().map(|b| json!({"group": b.group, "binding": b.binding, "size": b.size})),
            "params": m.params.iter().map(|p| json!({
                "name": p.name, "type": p.ty, "offset": p.offset, "size": p.size, "range": p.range,
                "default": p.default, "unit": p.unit, "label": p.label,
            })).collect::<Vec<_>>(),
            "textures": m.textures.iter().map(|t| json!({
                "name": t.name, "dimension": t.dimension, "color": t.color, "fallback": t.fallback,
                "group": t.group, "binding": t.binding, "sampler_binding": t.sampler_binding, "unit": t.unit,
            })).collect::<Vec<_>>(),
            "features": m.features.iter().map(|f| json!({
                "name": f.name, "mode": f.mode, "values": f.values, "default": f.default,
            })).collect::<Vec<_>>(),
            "variants": m.variants.iter().map(|v| json!({
                "key": v.key,
                "passes": m.passes_of(v),
                "textures": m.uses_of(v).textures,
            })).collect::<Vec<_>>(),
            "files": m.files.len(),
            "bytes": bytes,
        })
    }

    /// `weft info --json`: the library, or one material.
    pub fn to_json(&self, material: Option<&str>) -> Result<Value, Diagnostic> {
        let materials: Vec<Value> = match material {
            Some(name) => vec![self.material_json(self.material(name)?)],
            None => self.manifest.materials.iter().map(|m| self.material_json(m)).collect(),
        };
        Ok(json!({
            "library": self.dir.display().to_string(),
            "format_version": self.manifest.format_version,
            "compiler": self.manifest.compiler,
            "naga": self.manifest.naga,
            "targets": self.manifest.targets,
            "build": self.manifest.build,
            "materials": materials,
        }))
    }

    /// `weft info`: the library, or one material in detail, for people.
    pub fn to_text(&self, material: Option<&str>) -> Result<String, Diagnostic> {
        let mut out = String::new();
        let m = &self.manifest;
        let targets: Vec<&str> = m.targets.iter().map(|t| t.name()).collect();
        let _ = writeln!(
            out,
            "library {} (format {}, {}, naga {})",
            self.dir.display(),
            m.format_version,
            m.compiler,
            m.naga
        );
        let _ = writeln!(out, "targets: {}", targets.join(", "));
        if let Some(b) = &m.build {
            let _ = writeln!(out, "build: {}", build_options(b).join(", "));
        }
        let list: Vec<&wi::Material> = match material {
            Some(name) => vec![self.material(name)?],
            None => m.materials.iter().collect(),
        };
        for mat in list {
            let bytes: Vec<String> =
                self.bytes_per_target(mat).into_iter().map(|(t, b)| format!("{} {b}", t.name())).collect();
            let _ = writeln!(
                out,
                "\nmaterial {} ({}): {} variants, {} files; bytes: {}",
                mat.name,
                mat.source,
                mat.variants.len(),
                mat.files.len(),
                bytes.join(", ")
            );
            if material.is_some() {
                material_details(&mut out, mat);
            }
        }
        Ok(out)
    }

    /// The text (or bytes) of one file of one variant: `target` a target name, `stage`
    /// `vertex` or `fragment` for the per-stage targets. `key` may be partial
    /// (`control=custom`; the other static features at their defaults). Checked against the
    /// SHA-256 in its name.
    pub fn file(&self, material: &str, key: &str, target: &str, stage: Option<&str>) -> Result<Vec<u8>, Diagnostic> {
        let m = self.material(material)?;
        let canonical = canonical_key(m, key)?;
        let v = m.variant(&canonical).ok_or_else(|| {
            error(Code::NotInLibrary, format!("material `{material}` has no built variant `{canonical}`")).note(
                format!("built: {}", m.variants.iter().map(|v| v.key.as_str()).take(8).collect::<Vec<_>>().join("; ")),
            )
        })?;
        let t = self.manifest.targets.iter().copied().find(|t| t.name() == target).ok_or_else(|| {
            let names: Vec<&str> = self.manifest.targets.iter().map(|t| t.name()).collect();
            suggest(
                error(Code::NotInLibrary, format!("the library has no target `{target}`")),
                target,
                names.iter().copied(),
                "target",
            )
            .note(format!("targets: {}", names.join(", ")))
        })?;
        let index = match (v.files.single(t), v.files.stages(t), stage) {
            (Some(i), _, None) => i,
            (Some(_), _, Some(s)) => {
                return Err(error(
                    Code::NotInLibrary,
                    format!("target `{target}` has one file for both stages; drop `--stage {s}`"),
                ))
            }
            (None, Some([vs, _]), Some("vertex")) => vs,
            (None, Some([_, fs]), Some("fragment")) => fs,
            (None, Some(_), other) => {
                return Err(error(
                    Code::NotInLibrary,
                    format!(
                        "target `{target}` has a file per stage: give `--stage vertex` or `--stage fragment`{}",
                        other.map(|s| format!(", not `{s}`")).unwrap_or_default()
                    ),
                ))
            }
            (None, None, _) => {
                return Err(error(Code::NotInLibrary, format!("variant `{canonical}` has no `{target}` file")))
            }
        };
        let rel = m
            .path(index)
            .ok_or_else(|| error(Code::InvalidLibrary, format!("material `{material}` has no file {index}")))?;
        let path = self.dir.join(&rel);
        let bytes = std::fs::read(&path)
            .map_err(|e| error(Code::FileUnreadable, format!("cannot read `{}`: {e}", path.display())))?;
        if !crate::reflect::matches_its_name(&rel, &bytes) {
            return Err(error(
                Code::InvalidLibrary,
                format!("`{}` is damaged: its SHA-256 does not match its name", path.display()),
            ));
        }
        Ok(bytes)
    }
}

/// The manifest's spelling of a value (`one-minus-src-alpha`).
fn spelled<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string(value).unwrap_or_default().trim_matches('"').to_string()
}

/// `key` in canonical form for `m`: a full key, `default`, or a partial one.
fn canonical_key(m: &wi::Material, key: &str) -> Result<String, Diagnostic> {
    let values = m.key_values(key).map_err(|e| match e {
        wi::KeyError::NotPair(part) => error(Code::NotAVariantKey, format!("`{part}` in `{key}` is not FEATURE=VALUE")),
        wi::KeyError::UnknownFeature(name) => {
            let d = error(Code::UnknownFeature, format!("material `{}` has no static feature `{name}`", m.name));
            suggest(d, &name, m.static_features().map(|f| f.name.as_str()), "feature")
        }
        wi::KeyError::UnknownValue { feature, value, values } => error(
            Code::UnknownFeatureValue,
            format!("feature `{feature}` has no value `{value}`; values: {}", values.join(", ")),
        ),
    })?;
    Ok(m.key_text(&values))
}

/// The build options a library records, as `weft info` lists them.
fn build_options(b: &wi::BuildOptions) -> Vec<String> {
    let mut opts = vec![format!("max_variants {}", b.max_variants)];
    if b.all_variants {
        opts.push("all variants".into());
    }
    if b.selected {
        opts.push("explicit variant list".into());
    }
    if let Some(o) = b.optimize {
        let goal = match o {
            wi::SpirvOptimize::Performance => "performance",
            wi::SpirvOptimize::Size => "size",
        };
        opts.push(format!("SPIR-V optimised for {goal}"));
    }
    if let Some(s) = &b.shard {
        opts.push(format!("shard {}/{} of build {}", s.index, s.count, &s.build[..16.min(s.build.len())]));
    }
    opts
}

/// One material in full: doc, uniform block, params, textures, features, and each variant
/// with its passes' state.
fn material_details(out: &mut String, mat: &wi::Material) {
    if !mat.doc.is_empty() {
        let _ = writeln!(out, "  {}", mat.doc);
    }
    if let Some(b) = &mat.uniform_block {
        let _ = writeln!(out, "  uniform block: group {} binding {}, {} bytes", b.group, b.binding, b.size);
    }
    let _ = writeln!(out, "  params (offset, size, type, range, default):");
    for p in &mat.params {
        let range = p.range.map(|[lo, hi]| format!("[{lo}, {hi}]")).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            out,
            "    {:<24} {:>4} {:>3}  {:<6} {:<12} {}",
            p.name,
            p.offset.map(|o| o.to_string()).unwrap_or_default(),
            p.size.map(|o| o.to_string()).unwrap_or_default(),
            p.ty.name(),
            range,
            serde_json::to_string(&p.default).unwrap_or_default()
        );
    }
    let _ = writeln!(out, "  textures (binding, sampler, GL unit, colour, fallback):");
    for t in &mat.textures {
        let _ = writeln!(
            out,
            "    {:<24} group {} binding {:>2} sampler {:>2} unit {:>2}  {:<6} {}",
            t.name, t.group, t.binding, t.sampler_binding, t.unit, t.color, t.fallback
        );
    }
    let _ = writeln!(out, "  features:");
    for f in &mat.features {
        let _ = writeln!(out, "    {:<24} {:<7} {} (default {})", f.name, f.mode, f.values.join("|"), f.default);
    }
    let _ = writeln!(out, "  variants (passes: queue, blend, depth write, cull):");
    for v in &mat.variants {
        let passes: Vec<String> = mat.passes_of(v).iter().map(pass_summary).collect();
        let _ = writeln!(out, "    {}  [{}]", v.key, passes.join("; "));
    }
}

/// A pass in one line: name, shells, queue, blend, depth write, cull.
fn pass_summary(p: &wi::Pass) -> String {
    let blend = p
        .blend
        .map(|b| format!("{}*src {} {}*dst", spelled(&b.color.src), spelled(&b.color.op), spelled(&b.color.dst)));
    format!(
        "{}{} q{} {} z{} cull {}",
        p.name,
        if p.shells { format!(" x{}", p.instances) } else { String::new() },
        p.queue,
        blend.unwrap_or_else(|| "opaque".into()),
        if p.depth_write { "+" } else { "-" },
        p.cull
    )
}
