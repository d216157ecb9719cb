//! Helpers shared by the workspace-level tests.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root (the parent of this crate).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("tests/ has a parent").to_path_buf()
}

/// Runs an external tool; `Err` carries its output. A missing tool is an error, not a skip:
/// `.ci/run` installs spirv-tools and glslang-tools.
pub fn run_tool(program: &str, args: &[&str]) -> Result<(), String> {
    let out = Command::new(program)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run `{program}` ({e}); install spirv-tools and glslang-tools (see .ci/run)"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{program} {}: {}\n{}",
            args.join(" "),
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

/// All files under `dir` (recursively) whose name ends with `suffix`, sorted.
pub fn files_with_suffix(dir: &Path, suffix: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(rd) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.to_string_lossy().ends_with(suffix) {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// What the whole pipeline made of one material text (see [`run_pipeline`]).
#[derive(Debug)]
pub enum Outcome {
    /// Compiled every selected variant to every target: the outputs of each variant.
    Compiled { variants: Vec<Vec<weft_compiler::emit::Output>> },
    /// Refused with user diagnostics (which rendered without trouble).
    Rejected,
}

/// Loads `text` as a material, compiles the first `max_compiled` variants its filter
/// selects (in canonical order) to all six targets, and checks each WGSL output again with
/// naga's WGSL front end and validator. `Err` is a finding for the fuzzers and property
/// tests: an internal error (a panic caught inside the compiler) or output naga rejects.
pub fn run_pipeline(text: &str, max_compiled: usize) -> Result<Outcome, String> {
    use weft_compiler::diag::{render_all, Diagnostic, Severity, SourceMap};
    let mut sources = SourceMap::new();
    let compiled = weft_compiler::load_str(&mut sources, "input.toml", text).and_then(|fe| {
        let keys =
            weft_compiler::variants::selected(&fe.material, false, weft_compiler::variants::DEFAULT_VARIANT_BUDGET)?;
        keys.iter()
            .take(max_compiled)
            .map(|k| weft_compiler::compile_variant(&fe, k, &weft_compiler::Target::ALL))
            .collect::<Result<Vec<_>, Diagnostic>>()
            .map_err(|d| vec![d])
    });
    let variants = match compiled {
        Ok(v) => v,
        Err(diags) => {
            let rendered = render_all(&diags, &sources);
            if diags.iter().any(|d| d.severity == Severity::Internal) {
                return Err(format!("internal error:\n{rendered}"));
            }
            return Ok(Outcome::Rejected);
        }
    };
    for v in &variants {
        for o in &v.outputs {
            if o.target == weft_compiler::Target::Wgsl {
                let wgsl = std::str::from_utf8(&o.bytes).map_err(|e| format!("WGSL is not UTF-8: {e}"))?;
                let module = naga::front::wgsl::parse_str(wgsl)
                    .map_err(|e| format!("emitted WGSL does not parse: {}\n{wgsl}", e.emit_to_string(wgsl)))?;
                naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
                    .validate(&module)
                    .map_err(|e| format!("emitted WGSL does not validate: {e:?}\n{wgsl}"))?;
            }
        }
    }
    Ok(Outcome::Compiled { variants: variants.into_iter().map(|v| v.outputs).collect() })
}

/// Checks one variant's outputs with each target's own compiler where one is installed:
/// spirv-val for SPIR-V, glslangValidator for GLSL 450 (OpenGL SPIR-V for fragments, which
/// requires every binding), GLSL ES 300 and HLSL (its HLSL front end, both entry points).
/// `dir` holds the temporary files. `Err` names the tool and carries its output.
pub fn validate_with_tools(outputs: &[weft_compiler::emit::Output], dir: &Path) -> Result<(), String> {
    use weft_compiler::emit::Stage;
    use weft_compiler::Target;
    let spv_out = dir.join("out.spv");
    let spv_out = spv_out.to_string_lossy();
    for o in outputs {
        let stage = match o.stage {
            Some(Stage::Vertex) => "vert",
            Some(_) => "frag",
            None => "",
        };
        let (name, check): (String, Vec<Vec<String>>) = match o.target {
            Target::SpirV => {
                ("m.spv".into(), vec![vec!["spirv-val".into(), "--target-env".into(), "vulkan1.0".into()]])
            }
            Target::Glsl if stage == "frag" => {
                ("m.frag".into(), vec![vec!["glslangValidator".into(), "-G".into(), "-o".into(), spv_out.to_string()]])
            }
            Target::Glsl => (format!("m.{stage}"), vec![vec!["glslangValidator".into()]]),
            Target::GlslEs => (format!("m.es.{stage}"), vec![vec!["glslangValidator".into()]]),
            Target::Hlsl => (
                "m.hlsl".into(),
                ["vert:vs_main", "frag:fs_main"]
                    .iter()
                    .map(|se| {
                        let (s, e) = se.split_once(':').unwrap_or_default();
                        ["glslangValidator", "-D", "-V", "-S", s, "-e", e, "-o", &spv_out].map(String::from).to_vec()
                    })
                    .collect(),
            ),
            _ => continue,
        };
        let path = dir.join(&name);
        std::fs::write(&path, &o.bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        for cmd in check {
            let mut args: Vec<&str> = cmd[1..].iter().map(String::as_str).collect();
            let file = path.to_string_lossy();
            args.push(&file);
            run_tool(&cmd[0], &args).map_err(|e| format!("{e}\n--- {name}:\n{}", String::from_utf8_lossy(&o.bytes)))?;
        }
    }
    Ok(())
}

/// [`run_pipeline`] for the fuzz targets: with `WEFT_FUZZ_TOOLS=1` in the environment, the
/// outputs of every compiled variant also go through [`validate_with_tools`].
pub fn fuzz_pipeline(text: &str, max_compiled: usize) -> Result<Outcome, String> {
    let outcome = run_pipeline(text, max_compiled)?;
    if std::env::var_os("WEFT_FUZZ_TOOLS").is_some() {
        if let Outcome::Compiled { variants } = &outcome {
            let dir = std::env::temp_dir().join(format!("weft-fuzz-tools-{}", std::process::id()));
            std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
            for outputs in variants {
                validate_with_tools(outputs, &dir)?;
            }
        }
    }
    Ok(outcome)
}
