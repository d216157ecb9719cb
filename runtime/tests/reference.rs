//! Beauty images against committed references, with a tolerance. A missing reference is a
//! failure; `WEFT_BLESS=1` writes it (review the picture before committing it). Beside the
//! per-pixel tolerance each comparison reports ꟻLIP (NVIDIA's perceptual difference), so a
//! failure says how visible the change is.

mod common;

use glam::Vec3;
use std::path::PathBuf;
use std::sync::Arc;
use weft_runtime::*;

fn compare(name: &str, scene: &Scene, lib: &Library, size: u32) {
    let gpu = common::gpu();
    let img = Renderer::new(&gpu).expect("renderer").render(lib, scene, size, size).expect("render");
    let display = tone_map(&img);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference").join(format!("{name}.png"));
    if std::env::var_os("WEFT_BLESS").is_some() {
        display.write_png8_srgb(&path).expect("write reference");
        return;
    }
    assert!(
        path.exists(),
        "reference {} is missing; render it with WEFT_BLESS=1, look at it, commit it",
        path.display()
    );
    let tmp = std::env::temp_dir().join(format!("weft-{name}-{}.png", std::process::id()));
    display.write_png8_srgb(&tmp).expect("write");
    let (got, want) =
        (Image::read_png_linear(&tmp).expect("read"), Image::read_png_linear(&path).expect("read reference"));
    assert_eq!((got.width, got.height), (want.width, want.height));
    let _ = std::fs::remove_file(&tmp);
    let c = common::compare_images(&want, &got);
    eprintln!("{name}: {c}");
    assert!(c.passes(), "{name}: {c}");
}

/// The metric itself: zero for a picture against itself, clearly more for a visible change
/// (a dark bar across the reference), and growing with the change.
#[test]
fn flip_sees_a_visible_change() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference/standard-sphere.png");
    let reference = Image::read_png_linear(&path).expect("read reference");
    // (FLIP's pool reports the smallest positive float for a map of zeros.)
    assert!(common::Flip::between(&reference, &reference).max < 1e-6);
    let darkened = |amount: f32| {
        let mut img = Image { width: reference.width, height: reference.height, rgba: reference.rgba.clone() };
        let (w, h) = (img.width as usize, img.height as usize);
        for y in h / 3..h / 2 {
            for x in 0..w {
                for c in 0..3 {
                    img.rgba[y * w + x][c] *= 1.0 - amount;
                }
            }
        }
        img
    };
    let small = common::Flip::between(&reference, &darkened(0.1));
    let large = common::Flip::between(&reference, &darkened(0.6));
    eprintln!("a 10% darker bar: {small}; a 60% darker bar: {large}");
    assert!(small.mean > 0.0 && large.mean > small.mean * 2.0, "{small} / {large}");
    assert!(large.mean > common::FLIP_MEAN_LIMIT, "a dark bar is a failing change: {large}");
}

#[test]
fn standard_sphere_matches_its_reference() {
    let lib = common::library();
    let mut m = lib.instance("standard").expect("standard");
    m.set("color", [0.8, 0.25, 0.1, 1.0]).expect("colour");
    m.set("smoothness", 0.75).expect("smoothness");
    let mut s = Scene::new(Camera::perspective_default());
    s.point_lights.push(PointLight {
        position: Vec3::new(1.5, -0.5, 1.5),
        color: Vec3::new(0.2, 0.4, 1.5),
        range: 6.0,
    });
    s.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
    compare("standard-sphere", &s, &lib, 160);
}

#[test]
fn standard_metal_cloth_matches_its_reference() {
    let lib = common::library();
    let mut m = lib.instance("standard").expect("standard");
    m.set("color", [0.95, 0.8, 0.5, 1.0]).expect("colour");
    m.set("metallic", 1.0).expect("metallic");
    m.set("smoothness", 0.7).expect("smoothness");
    let mut s = Scene::new(Camera::perspective_default());
    s.add(Arc::new(Mesh::cloth(64)), m);
    compare("standard-metal-cloth", &s, &lib, 160);
}
