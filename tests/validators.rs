//! Every output of every variant of every bundled material, checked by an independent
//! validator: spirv-val for SPIR-V, glslangValidator for GLSL (450 and ES 300) and for
//! HLSL (its HLSL front end), naga's WGSL front end for WGSL. MSL has no validator here.
//! Also the materials of `tests/edge/`: valid inputs at the checker's limits.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use weft_compiler::library::build_dir;
use weft_compiler::Options;
use weft_tests::{files_with_suffix, root, run_tool};

/// Every bundled material as `weft build` writes it (default filters, all targets), plus
/// the whole feature space of the Standard shader (64 variants) in `out/all-standard`.
fn outputs() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().expect("temp dir");
        build_dir(&root().join("materials"), &dir.path().join("out/materials"), &Options::default())
            .unwrap_or_else(|f| panic!("bundled materials must build:\n{}", f.render()));
        // HLSL with direct sampler registers (SPIRV-Cross), for the bundled materials.
        let direct = Options { targets: vec![weft_compiler::Target::HlslDirect], ..Options::default() };
        build_dir(&root().join("materials"), &dir.path().join("direct"), &direct)
            .unwrap_or_else(|f| panic!("hlsl-direct must build:\n{}", f.render()));
        // Valid inputs at the edges (discard paths, names and types at the limits).
        build_dir(&root().join("tests/edge"), &dir.path().join("out/edge"), &Options::default())
            .unwrap_or_else(|f| panic!("tests/edge must build:\n{}", f.render()));
        let all = Options { all_variants: true, ..Options::default() };
        weft_compiler::library::build_files(
            &[root().join("materials/standard.toml")],
            &dir.path().join("out/all-standard"),
            &all,
        )
        .unwrap_or_else(|f| panic!("the Standard shader must build:\n{}", f.render()));
        dir
    })
    .path()
}

fn check_all(suffix: &str, min: usize, check: impl Fn(&PathBuf) -> Result<(), String>) {
    let files = files_with_suffix(&outputs().join("out"), suffix);
    assert!(files.len() >= min, "expected at least {min} `{suffix}` files, found {}", files.len());
    let failures: Vec<String> = files.iter().filter_map(|f| check(f).err()).collect();
    assert!(
        failures.is_empty(),
        "{} of {} `{suffix}` files failed:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

#[test]
fn spirv_passes_spirv_val() {
    check_all(".spv", 64, |f| run_tool("spirv-val", &["--target-env", "vulkan1.0", &f.to_string_lossy()]));
}

#[test]
fn glsl_450_passes_glslang() {
    let is_core = |f: &PathBuf| !f.to_string_lossy().contains(".es.");
    // OpenGL semantics: the vertex stage carries naga's `naga_vs_first_instance` uniform,
    // which GL needs for instance_index and Vulkan-style GLSL forbids.
    check_all(".vert", 64, |f| if is_core(f) { run_tool("glslangValidator", &[&f.to_string_lossy()]) } else { Ok(()) });
    // Fragment stages also compile to OpenGL SPIR-V (-G), which requires every binding.
    let out = std::env::temp_dir().join(format!("weft-glsl-{}.spv", std::process::id()));
    check_all(".frag", 64, |f| {
        if is_core(f) {
            run_tool("glslangValidator", &["-G", &f.to_string_lossy(), "-o", &out.to_string_lossy()])
        } else {
            Ok(())
        }
    });
}

#[test]
fn glsl_es_300_passes_glslang() {
    // Files are content-addressed: variants that differ only in fragment features share one
    // vertex stage, so there are fewer distinct vertex files than variants.
    check_all(".es.vert", 24, |f| run_tool("glslangValidator", &[&f.to_string_lossy()]));
    check_all(".es.frag", 64, |f| run_tool("glslangValidator", &[&f.to_string_lossy()]));
}

#[test]
fn hlsl_passes_glslang_hlsl_front_end() {
    let out = std::env::temp_dir().join(format!("weft-hlsl-{}.spv", std::process::id()));
    check_all(".hlsl", 64, |f| {
        run_tool(
            "glslangValidator",
            &["-D", "-V", "-S", "vert", "-e", "vs_main", &f.to_string_lossy(), "-o", &out.to_string_lossy()],
        )?;
        run_tool(
            "glslangValidator",
            &["-D", "-V", "-S", "frag", "-e", "fs_main", &f.to_string_lossy(), "-o", &out.to_string_lossy()],
        )
    });
}

#[test]
fn wgsl_reparses_and_validates_with_naga() {
    check_all(".wgsl", 64, |f| {
        let text = std::fs::read_to_string(f).map_err(|e| e.to_string())?;
        let module =
            naga::front::wgsl::parse_str(&text).map_err(|e| format!("{}: {}", f.display(), e.emit_to_string(&text)))?;
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
            .validate(&module)
            .map_err(|e| format!("{}: {}", f.display(), e.emit_to_string(&text)))?;
        Ok(())
    });
}

#[test]
fn msl_has_both_entry_points() {
    // No Metal toolchain here: check the writer produced both stages.
    check_all(".metal", 64, |f| {
        let text = std::fs::read_to_string(f).map_err(|e| e.to_string())?;
        if text.contains("vertex vs_mainOutput vs_main(") && text.contains("fragment fs_mainOutput fs_main(") {
            Ok(())
        } else {
            Err(format!("{}: missing an entry point", f.display()))
        }
    });
}

/// The manifest's `conventions` are true of the files: the GL targets flip clip-space y
/// and no other does, and every resource naga declares beyond the listed bindings (a GL
/// uniform, an HLSL register) is one the manifest names for that target, and is present.
#[test]
fn the_manifest_conventions_match_the_outputs() {
    let dir = root().join("shaders-out");
    let text = std::fs::read_to_string(dir.join("manifest.json")).expect("golden manifest");
    let manifest: weft_interface::Manifest = weft_interface::read_manifest(&text).expect("a typed manifest");
    for t in &manifest.targets {
        assert!(manifest.conventions.contains_key(t.name()), "no conventions for {t}");
    }
    let flip = "gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w)";
    for (target, suffixes) in [
        ("glsl", vec![".vert", ".frag"]),
        ("glsl-es", vec![".es.vert", ".es.frag"]),
        ("hlsl", vec![".hlsl"]),
        ("msl", vec![".metal"]),
        ("wgsl", vec![".wgsl"]),
    ] {
        let c = &manifest.conventions[target];
        let listed: Vec<&str> = c.injected.iter().map(|r| r.name.as_str()).collect();
        // The entry points are the ones the files define.
        let (vs, fs) = (c.entry_points.vertex.as_str(), c.entry_points.fragment.as_str());
        let mut seen = std::collections::BTreeSet::new();
        for suffix in suffixes {
            let files: Vec<_> = files_with_suffix(&dir, suffix)
                .into_iter()
                .filter(|f| target != "glsl" || !f.to_string_lossy().contains(".es."))
                .collect();
            assert!(!files.is_empty(), "no {suffix} files");
            for f in files {
                let src = std::fs::read_to_string(&f).expect("text");
                let vertex_stage = !suffix.ends_with("frag");
                if vertex_stage {
                    assert_eq!(src.contains(flip), c.clip_y_flipped, "{}: clip_y_flipped", f.display());
                }
                for entry in [vs, fs] {
                    let defined = src.lines().any(|l| {
                        let l = l.trim_start();
                        l.split(['(', ' ']).any(|w| w == entry) && !l.starts_with("//") && l.contains('(')
                    });
                    assert!(defined, "{}: no entry point `{entry}`", f.display());
                }
                for line in src.lines() {
                    let declares = line.starts_with("uniform ") || line.contains(": register(");
                    if !declares {
                        continue;
                    }
                    for word in line.split(|c: char| !c.is_ascii_alphanumeric() && c != '_') {
                        if word.starts_with("naga") {
                            assert!(
                                listed.contains(&word),
                                "{}: `{word}` is not in the manifest's conventions",
                                f.display()
                            );
                            seen.insert(word.to_string());
                        }
                    }
                }
            }
        }
        for name in listed {
            assert!(seen.contains(name), "{target}: the manifest names `{name}`, which no file declares");
        }
    }
}

/// An independent HLSL compiler accepts the `hlsl-direct` files: Slang (the `slangpy`
/// wheel, `.ci/run` installs it) loads and links every stage. (naga's own HLSL, with the DX12
/// sampler heap, is refused by Slang: `static const` initialisers that are not constant.)
#[test]
fn hlsl_direct_is_accepted_by_slang() {
    let dir = outputs().join("direct");
    let out = std::process::Command::new("python3")
        .arg(root().join("tests/slang_check.py"))
        .arg(&dir)
        .output()
        .expect("python3 runs");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "Slang refused hlsl-direct output (or is missing):\n{text}");
    // The summary line: "ACCEPTED REFUSED SECONDS" (Slang may log warnings before it).
    let accepted: usize =
        text.lines().find_map(|l| l.split_whitespace().next().and_then(|n| n.parse().ok())).unwrap_or(0);
    assert!(accepted >= 128, "only {accepted} files compiled:\n{text}");
}

/// The GL names of each variant (one table for GLSL and GLSL ES) are exactly the uniform
/// blocks and samplers each stage file declares, in both GL targets.
#[test]
fn the_gl_names_are_what_each_gl_file_declares() {
    let dir = root().join("shaders-out");
    let text = std::fs::read_to_string(dir.join("manifest.json")).expect("golden manifest");
    let manifest: weft_interface::Manifest = weft_interface::read_manifest(&text).expect("a typed manifest");
    let mut checked = 0;
    for m in &manifest.materials {
        for v in &m.variants {
            let names = m.names_of(v).expect("GL names");
            for files in [v.files.glsl.expect("glsl"), v.files.glsl_es.expect("glsl-es")] {
                for (index, listed) in files.iter().zip([&names.vertex, &names.fragment]) {
                    let rel = m.path(*index).expect("in the file table");
                    let src = std::fs::read_to_string(dir.join(&rel)).expect("readable");
                    // `uniform highp sampler2D NAME;` (a sampler) and `layout(std140) uniform
                    // NAME { ... };` (a block).
                    let declared = |blocks: bool| -> std::collections::BTreeSet<&str> {
                        src.lines()
                            .filter_map(|l| l.split_once("uniform ").map(|(_, rest)| rest))
                            .filter(|rest| rest.contains('{') == blocks)
                            .filter_map(|rest| {
                                let name = rest.split([';', '{']).next()?.split_whitespace().last()?;
                                (!name.starts_with("naga_")).then_some(name)
                            })
                            .collect()
                    };
                    assert_eq!(
                        declared(true),
                        listed.blocks.values().map(String::as_str).collect(),
                        "{}: {rel}: blocks",
                        v.key
                    );
                    assert_eq!(
                        declared(false),
                        listed.samplers.values().map(String::as_str).collect(),
                        "{}: {rel}: samplers",
                        v.key
                    );
                    // Blocks are the uniform resources, samplers the textures (one name each).
                    for resource in listed.blocks.keys() {
                        assert!(["frame", "draw", "material"].contains(&resource.as_str()), "{resource}");
                    }
                    for resource in listed.samplers.keys() {
                        assert!(
                            resource == "environment" || m.textures.iter().any(|t| t.name == *resource),
                            "{resource}"
                        );
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 4 * 64, "{checked}");
}

/// `hlsl-direct`: every stage file passes glslangValidator's HLSL front end, has no naga
/// sampler heap, and declares each material sampler directly at the register the manifest
/// gives (`register(sB, spaceG)` with B its `sampler_binding`, G its group).
#[test]
fn hlsl_direct_binds_samplers_directly_and_compiles() {
    let dir = outputs().join("direct");
    let manifest: weft_interface::Manifest =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).expect("manifest")).expect("typed");
    let out = std::env::temp_dir().join(format!("weft-hlsl-direct-{}.spv", std::process::id()));
    let mut checked = 0;
    for m in &manifest.materials {
        for v in &m.variants {
            let files = v.files.hlsl_direct.as_ref().expect("hlsl-direct files");
            for (index, stage) in [(files[0], "vert"), (files[1], "frag")] {
                let rel = m.path(index).expect("in the file table");
                let path = dir.join(&rel);
                let text = std::fs::read_to_string(&path).expect("readable");
                assert!(!text.contains("nagaSamplerHeap"), "{rel}: uses naga's sampler heap");
                for t in m.uses_of(v).textures.iter().filter_map(|n| m.textures.iter().find(|t| &t.name == n)) {
                    if stage == "frag" {
                        let decl = format!("{}_sampler : register(s{}, space{})", t.name, t.sampler_binding, t.group);
                        assert!(text.contains(&decl), "{rel}: no `{decl}`");
                    }
                }
                run_tool(
                    "glslangValidator",
                    &["-D", "-V", "-S", stage, "-e", "main", &path.to_string_lossy(), "-o", &out.to_string_lossy()],
                )
                .unwrap_or_else(|e| panic!("{e}"));
                checked += 1;
            }
        }
    }
    assert!(checked >= 128, "only {checked} hlsl-direct files checked");
}

/// A real desktop-GL driver: Mesa's OpenGL 4.5 (llvmpipe, headless through EGL without a
/// surface; `tests/gl_check.py` with PyOpenGL, which `.ci/run` installs) compiles and links
/// every GLSL 450 program of the golden build; every block and sampler `gl_names` lists
/// resolves, at the binding point or unit the manifest gives; every std140 member offset GL
/// reports is the manifest's; and only names the manifest marks droppable are dropped.
/// glslangValidator accepts what a driver may still refuse (or optimise away).
#[test]
fn mesa_desktop_gl_links_every_glsl_450_program_as_the_manifest_says() {
    let out = std::process::Command::new("python3")
        .arg(root().join("tests/gl_check.py"))
        .arg(root().join("shaders-out"))
        .output()
        .expect("python3 runs");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "Mesa's GL refused or disagreed (or PyOpenGL/EGL is missing):\n{text}");
    let counts: Vec<usize> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .last()
        .unwrap_or("")
        .split_whitespace()
        .filter_map(|n| n.parse().ok())
        .collect();
    let [programs, blocks, samplers, offsets, _dropped] = counts[..] else { panic!("no summary line:\n{text}") };
    let manifest = weft_interface::read_manifest(
        &std::fs::read_to_string(root().join("shaders-out/manifest.json")).expect("golden manifest"),
    )
    .expect("a manifest");
    let variants: usize = manifest.materials.iter().map(|m| m.variants.len()).sum();
    assert_eq!(programs, variants, "{text}");
    assert!(blocks >= 3 * variants && samplers >= variants && offsets > 3000, "{text}");
}
