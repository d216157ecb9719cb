//! Prewarming: `Renderer::prewarm` creates every pipeline of a warm list before the first
//! frame, so drawing every bundled material creates none on the render path; a usage list
//! warms exactly what an application drew; a bad list is an error that names the entry.

mod common;

use std::sync::Arc;
use weft_runtime::*;

/// Every bundled material drawn once with its defaults (the default variant).
fn draw_each(lib: &Library, renderer: &mut Renderer) {
    for name in lib.material_names() {
        let mut scene = Scene::new(Camera::ortho_front());
        scene.add(Arc::new(Mesh::uv_sphere(16, 8)), lib.instance(name).expect("instance"));
        renderer.render(lib, &scene, 16, 16).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn a_prewarmed_library_creates_no_pipeline_while_drawing() {
    let gpu = common::gpu();
    // Without prewarming, the first frame of each material compiles its pipelines.
    let cold = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    draw_each(&cold, &mut renderer);
    assert!(cold.pipelines_created_on_render_path() >= cold.material_names().len(), "the counter counts");

    let lib = common::library();
    let list = lib.warm_list();
    let every: usize =
        lib.manifest.materials.iter().map(|m| m.variants.iter().map(|v| m.passes_of(v).len()).sum::<usize>()).sum();
    assert_eq!(list.len(), every, "every pass of every built variant");
    let report = renderer.prewarm(&lib, &list).expect("prewarm");
    assert_eq!((report.pipelines, report.created), (every, every), "{report:?}");
    assert!(report.threads >= 1);
    assert!(lib.usage().variants.is_empty(), "warm-up draws are not the application's usage");
    draw_each(&lib, &mut renderer);
    assert_eq!(lib.pipelines_created_on_render_path(), 0, "no pipeline is created on the render path");
    assert_eq!(lib.pipelines_created(), every, "drawing reused the prewarmed pipelines");
    // Prewarming again finds them all.
    assert_eq!(renderer.prewarm(&lib, &list).expect("again").created, 0);
}

#[test]
fn a_usage_list_warms_what_was_drawn_and_a_bad_one_names_its_entry() {
    let gpu = common::gpu();
    let first = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    draw_each(&first, &mut renderer);
    let usage = first.usage();

    let lib = common::library();
    let list = lib.warm_list_from_usage(&usage).expect("the usage list");
    assert_eq!(list.len(), first.pipelines_created(), "one entry per pipeline the first run created");
    renderer.prewarm(&lib, &list).expect("prewarm");
    draw_each(&lib, &mut renderer);
    assert_eq!(lib.pipelines_created_on_render_path(), 0);

    let mut bad = usage.clone();
    bad.variants[0].passes = vec!["glaze".into()];
    let e = lib.warm_list_from_usage(&bad).expect_err("no such pass");
    assert!(e.to_string().contains("pass `glaze`"), "{e}");
    bad.variants[0].key = "alpha_mode=glass".into();
    assert!(matches!(lib.warm_list_from_usage(&bad), Err(Error::VariantNotBuilt { .. })));
}

/// The driver's pipeline cache (Vulkan: lavapipe here) is saved and loaded again; a file
/// of garbage in its place is ignored, not an error.
#[test]
fn the_pipeline_cache_round_trips_and_survives_a_damaged_file() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("tmp");
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    assert!(renderer.load_pipeline_cache(dir.path()).expect("load"), "Vulkan has a pipeline cache");
    let list: Vec<WarmEntry> = lib.warm_list().into_iter().filter(|e| e.material == "standard").collect();
    renderer.prewarm(&lib, &list).expect("prewarm");
    assert!(renderer.save_pipeline_cache(dir.path()).expect("save"));
    let files: Vec<_> = std::fs::read_dir(dir.path()).expect("dir").flatten().collect();
    assert_eq!(files.len(), 1, "one file, named by driver");
    let saved = std::fs::read(files[0].path()).expect("read");
    assert!(!saved.is_empty());

    let mut again = Renderer::new(&gpu).expect("renderer");
    assert!(again.load_pipeline_cache(dir.path()).expect("load the saved cache"));
    again.prewarm(&common::library(), &list).expect("prewarm with the cache");

    std::fs::write(files[0].path(), b"not a pipeline cache").expect("damage it");
    let mut damaged = Renderer::new(&gpu).expect("renderer");
    assert!(damaged.load_pipeline_cache(dir.path()).expect("a damaged cache is ignored"));
    damaged.prewarm(&common::library(), &list).expect("prewarm without usable data");
}

/// A pipeline cache "folder" that is a file is refused with what to give instead.
#[test]
fn a_pipeline_cache_path_that_is_a_file_is_an_error() {
    let gpu = common::gpu();
    let file = tempfile::NamedTempFile::new().expect("tmp file");
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let e = renderer.load_pipeline_cache(file.path()).expect_err("a file is not a folder");
    assert!(e.to_string().contains("is not a directory"), "{e}");
}
