//! Every README gallery picture (`runtime/examples/gallery/shots.rs`) against its file in
//! `docs/gallery/`, with reference.rs's tolerances and ꟻLIP. A missing picture is a failure;
//! `cargo run --release -p weft-runtime --example gallery` (or `WEFT_BLESS=1` here) rewrites
//! them: look at them before committing.

mod common;
#[path = "../examples/gallery/shots.rs"]
mod shots;

use std::path::PathBuf;
use weft_runtime::*;

#[test]
fn every_gallery_picture_matches_docs_gallery() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/gallery");
    let tmp = tempfile::tempdir().expect("temp dir");
    let shots = shots::shots(&gpu, &lib).expect("gallery scenes");
    // Every picture in docs/gallery/ is a shot, and every shot a picture there.
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("docs/gallery")
        .filter_map(|e| e.ok()?.file_name().to_str()?.strip_suffix(".png").map(str::to_string))
        .collect();
    files.sort();
    let mut names: Vec<String> = shots.iter().map(|s| s.name.clone()).collect();
    names.sort();
    if std::env::var_os("WEFT_BLESS").is_none() {
        assert_eq!(names, files, "the gallery's shots and the files in docs/gallery/ differ");
    }
    let mut failures = Vec::new();
    for shot in shots {
        let img = renderer.render(&lib, &shot.scene, shots::SIZE, shots::SIZE).expect("render");
        let path = dir.join(format!("{}.png", shot.name));
        if std::env::var_os("WEFT_BLESS").is_some() {
            render::write_png(&img, Aov::Beauty, &path).expect("write");
            continue;
        }
        // As the example writes it: tone-mapped 8-bit sRGB, then read back as numbers.
        let fresh = tmp.path().join(format!("{}.png", shot.name));
        render::write_png(&img, Aov::Beauty, &fresh).expect("write");
        let got = Image::read_png_linear(&fresh).expect("read");
        let Ok(want) = Image::read_png_linear(&path) else {
            failures.push(format!("{}: docs/gallery/{}.png is missing or unreadable", shot.name, shot.name));
            continue;
        };
        if (got.width, got.height) != (want.width, want.height) {
            failures.push(format!(
                "{}: {}x{}, the file is {}x{}",
                shot.name, got.width, got.height, want.width, want.height
            ));
            continue;
        }
        let c = common::compare_images(&want, &got);
        eprintln!("{}: {c}", shot.name);
        if !c.passes() {
            failures.push(format!("{}: {c}", shot.name));
        }
    }
    assert!(
        failures.is_empty(),
        "gallery pictures differ (rerun the gallery example, look, commit):\n{}",
        failures.join("\n")
    );
}
