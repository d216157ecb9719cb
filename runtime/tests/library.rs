//! Loading libraries: bad manifests, missing files and variants that were not built are
//! `Err`s with messages; shells are one instanced draw. Usage-driven builds: the runtime
//! records what it drew, `weft build --variants-from` (here: `read_usage` +
//! `Options::selection`) builds exactly that, and the rebuilt library draws the same scene.

mod common;

use std::sync::Arc;
use weft_runtime::*;

fn build(dir: &std::path::Path, files: &[std::path::PathBuf], all: bool) {
    let options =
        weft_compiler::Options { all_variants: all, targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
    weft_compiler::library::build_files(files, dir, &options).unwrap_or_else(|f| panic!("{}", f.render()));
}

#[test]
fn truncated_or_foreign_manifests_are_errors() {
    let tmp = tempfile::tempdir().expect("tmp");
    let text = std::fs::read_to_string(common::library_dir().join("lib/manifest.json")).expect("manifest");
    std::fs::write(tmp.path().join("manifest.json"), &text[..text.len() / 2]).expect("write");
    match Library::open(tmp.path()) {
        Err(Error::Manifest { message, .. }) => {
            assert!(message.contains("EOF") || message.contains("line"), "{message}")
        }
        Err(e) => panic!("wrong error: {e}"),
        Ok(_) => panic!("a truncated manifest must not load"),
    }
    std::fs::write(
        tmp.path().join("manifest.json"),
        text.replacen("\"format_version\": 4", "\"format_version\": 7", 1),
    )
    .expect("write");
    assert!(matches!(Library::open(tmp.path()), Err(Error::FormatVersion { found: 7, .. })));
    // A format-3 library (before the panel's group order) is refused with what to do.
    std::fs::write(
        tmp.path().join("manifest.json"),
        text.replacen("\"format_version\": 4", "\"format_version\": 3", 1),
    )
    .expect("write");
    let err = Library::open(tmp.path()).err().expect("format 3 is refused");
    assert!(matches!(err, Error::FormatVersion { found: 3, expected: 4, .. }), "{err}");
    assert!(err.to_string().contains("weft build"), "{err}");
    // The contract is strict: a misspelled field is an error, not silently ignored.
    std::fs::write(
        tmp.path().join("manifest.json"),
        text.replacen("\"compiler\":", "\"compiler\": \"x\", \"compilr\":", 1),
    )
    .expect("write");
    match Library::open(tmp.path()) {
        Err(Error::Manifest { message, .. }) => assert!(message.contains("unknown field `compilr`"), "{message}"),
        Err(e) => panic!("wrong error: {e}"),
        Ok(_) => panic!("a manifest with an unknown field must not load"),
    }
    assert!(matches!(Library::open(tmp.path().join("nowhere")), Err(Error::Io { .. })));
}

#[test]
fn a_missing_shader_file_is_an_error() {
    let tmp = tempfile::tempdir().expect("tmp");
    let lib_dir = tmp.path().join("lib");
    build(&lib_dir, &[common::root().join("materials/standard.toml")], false);
    let lib = Library::open(&lib_dir).expect("opens");
    let m = lib.instance("standard").expect("standard");
    let index = m.variant().expect("default variant").files.wgsl.expect("wgsl");
    let wgsl = m.info.path(index).expect("in the file table");
    std::fs::remove_file(lib_dir.join(&wgsl)).expect("remove");
    let gpu = common::gpu();
    let mut s = Scene::new(Camera::ortho_front());
    s.add(Arc::new(Mesh::uv_sphere(16, 8)), m);
    let err = Renderer::new(&gpu).expect("renderer").render(&lib, &s, 8, 8).expect_err("must fail");
    assert!(matches!(err, Error::MissingShader { .. }), "{err}");
    assert!(err.to_string().contains(&wgsl));
}

#[test]
fn selecting_a_variant_that_was_not_built_is_an_error() {
    let tmp = tempfile::tempdir().expect("tmp");
    let lib_dir = tmp.path().join("lib");
    build(&lib_dir, &[common::root().join("materials/standard.toml")], false);
    let lib = Library::open(&lib_dir).expect("opens");
    let mut m = lib.instance("standard").expect("standard");
    m.set_feature("alpha_mode", "fade").expect("built by the default filter");
    let err = m.set_feature("detail", "on").expect_err("fade + detail is not in the default filter");
    assert!(matches!(err, Error::VariantNotBuilt { .. }), "{err}");
    assert_eq!(m.feature("detail").expect("detail"), "off", "a refused change leaves the instance as it was");
}

#[test]
fn a_png_that_is_not_a_png_is_an_error() {
    let gpu = common::gpu();
    let tmp = tempfile::tempdir().expect("tmp");
    let p = tmp.path().join("fake.png");
    std::fs::write(&p, b"GIF89a not a png").expect("write");
    assert!(matches!(Texture::from_png(&gpu, &p, ColorSpace::Srgb), Err(Error::Png { .. })));
}

#[test]
fn a_texture_in_the_wrong_colour_space_is_refused_and_a_linked_one_switches_its_feature() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut m = lib.instance("standard").expect("standard");
    let srgb = Texture::from_pixels(&gpu, &Pixels::solid([128, 128, 255, 255]), ColorSpace::Srgb, "n").expect("tex");
    assert!(m.set_texture("normal_map", srgb).is_err(), "normal maps are linear data");
    let linear =
        Texture::from_pixels(&gpu, &Pixels::solid([128, 128, 255, 255]), ColorSpace::Linear, "n").expect("tex");
    m.set_texture("normal_map", linear).expect("linear normal map");
    assert_eq!(m.feature("normal_map").expect("feature"), "on");
}

#[test]
fn shells_are_one_instanced_draw() {
    let tmp = tempfile::tempdir().expect("tmp");
    let lib_dir = tmp.path().join("lib");
    build(&lib_dir, &[std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/shells.toml")], true);
    let lib = Library::open(&lib_dir).expect("opens");
    let gpu = common::gpu();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let mut s = Scene::new(Camera::ortho_front());
    s.aov = Aov::Alpha;
    let mut m = lib.instance("shells").expect("shells");
    m.set("shell_length", 0.2).expect("length");
    s.add(Arc::new(Mesh::uv_sphere(64, 32)), m);
    let img = renderer.render(&lib, &s, 64, 64).expect("render");
    assert_eq!(renderer.stats, DrawStats { draw_calls: 2, instances: 17 }, "base pass + one draw of 16 shells");
    // The outermost shell reaches radius 1.2: a pixel at radius ~1.1 is covered.
    let x = (32.0 + 1.1 * 32.0) as u32;
    assert!(img.pixel(x.min(63), 32)[3] > 0.5, "shells extend the silhouette");
    assert_eq!(img.pixel(63, 0)[3], 0.0, "corner stays background");

    // One draw per layer (the benchmark's comparison) gives the same picture.
    renderer.shell_draws = ShellDraws::Separate;
    s.aov = Aov::Beauty;
    let separate = renderer.render(&lib, &s, 64, 64).expect("render");
    assert_eq!(renderer.stats, DrawStats { draw_calls: 17, instances: 17 }, "base pass + 16 draws");
    renderer.shell_draws = ShellDraws::Instanced;
    let instanced = renderer.render(&lib, &s, 64, 64).expect("render");
    let worst = instanced
        .rgba
        .iter()
        .zip(&separate.rgba)
        .flat_map(|(a, b)| (0..4).map(move |c| (a[c] - b[c]).abs()))
        .fold(0.0f32, f32::max);
    assert!(worst < 1e-3, "separate draws differ from the instanced draw by {worst}");
}

#[test]
fn several_features_change_together_through_unbuilt_variants() {
    let lib = common::library();
    let mut m = lib.instance("gauze").expect("gauze");
    // normal_map=on alone (with detail off) is not built; together with detail it is.
    assert!(m.set_feature("normal_map", "on").is_err());
    m.set_features(&[("normal_map", "on"), ("detail", "on")]).expect("built together");
    assert_eq!(m.variant_key(), "alpha_mode=fade,normal_map=on,metallic_map=off,emission=off,detail=on,noise=off");
    assert!(m.set_features(&[("alpha_mode", "opaque")]).is_err());
    assert_eq!(m.feature("alpha_mode").expect("unchanged"), "fade");
}

/// Every number in a manifest replaced, one at a time, by a hostile value (huge, negative,
/// fractional), and every string by an empty one: opening the library, making an instance,
/// setting every param and reading the block never panics; it works or returns an `Err`.
#[test]
fn hostile_manifest_values_are_errors_not_panics() {
    let tmp = tempfile::tempdir().expect("tmp");
    let lib_dir = tmp.path().join("lib");
    build(&lib_dir, &[common::root().join("materials/gauze.toml")], false);
    let text = std::fs::read_to_string(lib_dir.join("manifest.json")).expect("manifest");
    let original: serde_json::Value = serde_json::from_str(&text).expect("json");

    fn leaves(v: &serde_json::Value, path: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
        match v {
            serde_json::Value::Object(m) => m.iter().for_each(|(k, c)| {
                path.push(k.clone());
                leaves(c, path, out);
                path.pop();
            }),
            serde_json::Value::Array(a) => a.iter().enumerate().for_each(|(i, c)| {
                path.push(i.to_string());
                leaves(c, path, out);
                path.pop();
            }),
            serde_json::Value::Number(_) | serde_json::Value::String(_) => out.push(path.clone()),
            _ => {}
        }
    }
    let mut paths = Vec::new();
    leaves(&original["materials"][0], &mut vec![], &mut paths);
    assert!(paths.len() > 100, "{} leaves", paths.len());
    let hostile =
        [serde_json::json!(4294967295u64), serde_json::json!(-1), serde_json::json!(0.5), serde_json::json!("")];
    let mut tried = 0;
    for path in &paths {
        for h in &hostile {
            let mut m = original.clone();
            let mut slot = &mut m["materials"][0];
            for k in path {
                slot = match k.parse::<usize>() {
                    Ok(i) if slot.is_array() => &mut slot[i],
                    _ => &mut slot[k.as_str()],
                };
            }
            *slot = h.clone();
            let manifest = serde_json::to_string(&m).expect("json");
            let outcome = std::panic::catch_unwind(|| {
                let Ok(lib) = Library::embedded(&manifest, &[]) else { return };
                let Ok(mut inst) = lib.instance("gauze") else { return };
                let names: Vec<String> = inst.info.params.iter().map(|p| p.name.clone()).collect();
                for n in names {
                    let _ = inst.set_text(&n, "0.5");
                    let _ = inst.get(&n);
                }
                let _ = inst.block_bytes().len();
                let _ = inst.set_feature("noise", "on");
                let _ = inst.variant();
            });
            assert!(outcome.is_ok(), "the runtime panicked with {h} at materials/0/{}", path.join("/"));
            tried += 1;
        }
    }
    assert!(tried > 400);
}

// Usage lists.

fn wgsl(selection: Option<weft_compiler::variants::Selection>, all: bool) -> weft_compiler::Options {
    weft_compiler::Options {
        targets: vec![weft_compiler::Target::Wgsl],
        all_variants: all,
        selection,
        incremental: false,
        ..Default::default()
    }
}

/// Draws laser in three feature combinations and fur once; returns the pictures.
fn session(lib: &Library, gpu: &Gpu) -> Vec<Image> {
    let mut renderer = Renderer::new(gpu).expect("renderer");
    let sphere = Arc::new(Mesh::uv_sphere(24, 12));
    let mut pictures = Vec::new();
    for features in [&[][..], &[("control", "custom"), ("curve", "sin")][..], &[("control", "thin_film")][..]] {
        let mut m = lib.instance("laser").expect("laser");
        m.set_features(features).expect("a built variant");
        let mut scene = Scene::new(Camera::ortho_front());
        scene.add(sphere.clone(), m);
        pictures.push(renderer.render(lib, &scene, 16, 16).expect("renders"));
    }
    let mut scene = Scene::new(Camera::ortho_front());
    scene.add(sphere, lib.instance("fur").expect("fur"));
    pictures.push(renderer.render(lib, &scene, 16, 16).expect("renders"));
    pictures
}

#[test]
fn a_recorded_session_rebuilds_exactly_what_it_drew() {
    let tmp = tempfile::tempdir().expect("tmp");
    let materials = ["laser", "fur", "standard"].map(|m| common::root().join(format!("materials/{m}.toml")));
    weft_compiler::library::build_files(&materials, &tmp.path().join("all"), &wgsl(None, true))
        .unwrap_or_else(|f| panic!("{}", f.render()));
    let gpu = common::gpu();
    let full = Library::open(tmp.path().join("all")).expect("opens");
    let before = session(&full, &gpu);

    let usage = full.usage();
    let listed: Vec<(&str, &str, usize)> =
        usage.variants.iter().map(|v| (v.material.as_str(), v.key.as_str(), v.passes.len())).collect();
    assert_eq!(listed.len(), 4, "{listed:?}");
    assert!(listed.iter().filter(|v| v.0 == "laser").count() == 3 && listed.iter().any(|v| v.0 == "fur"));
    // Fur draws its base and its shells: two passes, by name.
    let fur = usage.variants.iter().find(|v| v.material == "fur").expect("fur used");
    assert_eq!(fur.passes.len(), 2, "{fur:?}");
    assert!(usage.variants.windows(2).all(|w| w[0] < w[1]), "sorted, no repeats");

    let file = tmp.path().join("usage.json");
    full.write_usage(&file).expect("written");
    let selection = weft_compiler::library::read_usage(&file).expect("reads back");
    weft_compiler::library::build_files(&materials, &tmp.path().join("used"), &wgsl(Some(selection), false))
        .unwrap_or_else(|f| panic!("{}", f.render()));
    let used = Library::open(tmp.path().join("used")).expect("opens");
    assert!(used.manifest.build.as_ref().is_some_and(|b| b.selected));
    for m in &used.manifest.materials {
        let mut keys: Vec<&str> = m.variants.iter().map(|v| v.key.as_str()).collect();
        keys.sort_unstable();
        let mut wanted: Vec<&str> =
            usage.variants.iter().filter(|v| v.material == m.name).map(|v| v.key.as_str()).collect();
        wanted.sort_unstable();
        assert_eq!(keys, wanted, "{}: exactly the variants drawn", m.name);
    }
    assert!(used.material("standard").expect("listed").variants.is_empty(), "standard was not drawn");
    // The rebuilt library draws the same session, pixel for pixel.
    let after = session(&used, &gpu);
    for (a, b) in before.iter().zip(&after) {
        assert_eq!(a.rgba, b.rgba);
    }
    assert_eq!(used.usage(), usage, "the same session records the same list");
}

#[test]
fn keys_that_no_longer_exist_are_skipped_and_named() {
    let tmp = tempfile::tempdir().expect("tmp");
    let laser = common::root().join("materials/laser.toml");
    let file = tmp.path().join("usage.json");
    std::fs::write(
        &file,
        r#"{"format": "weft-usage", "version": 1, "variants": [
            {"material": "laser", "key": "control=custom", "passes": ["forward"]},
            {"material": "laser", "key": "control=velvet", "passes": ["forward"]},
            {"material": "laser", "key": "glow=on"}
        ]}"#,
    )
    .expect("write");
    let selection = weft_compiler::library::read_usage(&file).expect("reads");
    let summary = weft_compiler::library::build_files(&[laser], &tmp.path().join("out"), &wgsl(Some(selection), false))
        .unwrap_or_else(|f| panic!("{}", f.render()));
    assert_eq!(summary.variants, 1);
    assert_eq!(summary.skipped.len(), 2, "{:?}", summary.skipped);
    assert!(summary.skipped[0].contains("control=velvet") && summary.skipped[0].contains("no longer exists"));
    assert!(summary.skipped[1].contains("unknown feature `glow`"), "{:?}", summary.skipped);
    assert!(summary.to_string().contains("no longer exists"), "printed by the CLI");
}

// SPIR-V optimised by `weft build --optimize` draws what the unoptimised module draws.

fn spirv_library(dir: &std::path::Path, optimize: Option<weft_compiler::emit::Optimize>) -> Library {
    let options = weft_compiler::Options {
        targets: vec![weft_compiler::Target::Wgsl, weft_compiler::Target::SpirV],
        optimize,
        incremental: false,
        ..Default::default()
    };
    weft_compiler::library::build_dir(&common::root().join("materials"), dir, &options)
        .unwrap_or_else(|f| panic!("{}", f.render()));
    Library::open(dir).expect("opens")
}

#[test]
fn optimised_spirv_renders_like_the_unoptimised_module() {
    let tmp = tempfile::tempdir().expect("tmp");
    let plain = spirv_library(&tmp.path().join("plain"), None);
    let perf = spirv_library(&tmp.path().join("perf"), Some(weft_compiler::emit::Optimize::Performance));
    let size = spirv_library(&tmp.path().join("size"), Some(weft_compiler::emit::Optimize::Size));
    assert!(perf
        .manifest
        .build
        .as_ref()
        .is_some_and(|b| b.optimize == Some(weft_interface::SpirvOptimize::Performance)));
    let gpu = common::gpu();
    let sphere = Arc::new(Mesh::uv_sphere(48, 24));
    let draw = |lib: &Library, name: &str, source: ShaderSource| {
        let mut renderer = Renderer::new(&gpu).expect("renderer");
        renderer.shader_source = source;
        let mut scene = Scene::new(Camera::ortho_front());
        scene.add(sphere.clone(), lib.instance(name).expect("instance"));
        renderer.render(lib, &scene, 48, 48).unwrap_or_else(|e| panic!("{name} {source:?}: {e}"))
    };
    let diff = |a: &Image, b: &Image| {
        let d: Vec<f32> =
            a.rgba.iter().zip(&b.rgba).flat_map(|(p, q)| (0..4).map(move |c| (p[c] - q[c]).abs())).collect();
        (d.iter().sum::<f32>() / d.len() as f32, d.iter().cloned().fold(0.0, f32::max))
    };
    for name in plain.material_names() {
        let wgsl = draw(&plain, name, ShaderSource::Wgsl);
        let spirv = draw(&plain, name, ShaderSource::SpirV);
        let (mean, max) = diff(&wgsl, &spirv);
        assert!(mean < 1e-4 && max < 1e-2, "{name}: naga's SPIR-V against its WGSL: mean {mean}, max {max}");
        for (lib, what) in [(&perf, "-O"), (&size, "-Os")] {
            let (mean, max) = diff(&spirv, &draw(lib, name, ShaderSource::SpirV));
            // spirv-opt may reassociate and fold float arithmetic: a few ulps, not a look.
            assert!(mean < 1e-3 && max < 5e-2, "{name} {what}: mean {mean}, max {max}");
        }
    }
}

/// Feature `compile`: a library opened from material files compiles a variant the first
/// time an instance selects it, and draws it exactly as a library built ahead of time does.
/// (scripts/test.sh runs it: `cargo test --workspace --features weft-runtime/compile`.)
#[cfg(feature = "compile")]
#[test]
fn a_library_from_sources_compiles_a_missing_variant_at_first_use() {
    let laser = common::root().join("materials/laser.toml");
    let lib = Library::from_sources(&[&laser]).unwrap_or_else(|e| panic!("{e}"));
    let built = lib.material("laser").expect("laser").variants.len();
    let mut m = lib.instance("laser").expect("instance");
    // Not in laser's default filter: compiled now, not an Err.
    m.set_features(&[("alpha_mode", "transparent"), ("control", "thin_film")]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.info.variants.len(), built + 1);
    let key = m.variant_key();
    // Drawn exactly as from a library built with every variant.
    let tmp = tempfile::tempdir().expect("tmp");
    build(&tmp.path().join("all"), std::slice::from_ref(&laser), true);
    let all = Library::open(tmp.path().join("all")).expect("opens");
    let mut reference = all.instance("laser").expect("instance");
    reference.set_features(&[("alpha_mode", "transparent"), ("control", "thin_film")]).expect("built");
    assert_eq!(reference.variant_key(), key);
    let gpu = common::gpu();
    let draw = |lib: &Library, m: MaterialInstance| {
        let mut scene = Scene::new(Camera::ortho_front());
        scene.add(Arc::new(Mesh::uv_sphere(24, 12)), m);
        Renderer::new(&gpu).expect("renderer").render(lib, &scene, 24, 24).expect("renders")
    };
    assert_eq!(draw(&lib, m.clone()).rgba, draw(&all, reference).rgba);
    // A second instance finds it built; a value that does not exist is still an Err.
    let mut again = lib.instance("laser").expect("instance");
    again.set_features(&[("alpha_mode", "transparent"), ("control", "thin_film")]).expect("compiled before");
    assert!(matches!(again.set_feature("control", "velvet"), Err(Error::UnknownFeatureValue { .. })));
    // A broken source is a compile error with the diagnostics, not a panic.
    let bad = tmp.path().join("bad.toml");
    std::fs::write(&bad, "[material]\nname = \"bad\"\nextends = \"weft:nothing\"\n").expect("write");
    match Library::from_sources(&[&bad]) {
        Err(e @ Error::Compile(_)) => assert!(e.to_string().contains("nothing"), "{e}"),
        Err(e) => panic!("expected a compile error, got {e}"),
        Ok(_) => panic!("a broken material must not open"),
    }
}
