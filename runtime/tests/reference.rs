//! Beauty images against committed references, with a tolerance. A missing reference is a
//! failure; `WEFT_BLESS=1` writes it (review the picture before committing it).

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
    let mut sum = 0.0f64;
    let mut worst = 0.0f32;
    for (a, b) in got.rgba.iter().zip(&want.rgba) {
        for c in 0..4 {
            let d = (a[c] - b[c]).abs();
            sum += d as f64;
            worst = worst.max(d);
        }
    }
    let mean = sum / (got.rgba.len() * 4) as f64;
    let _ = std::fs::remove_file(&tmp);
    assert!(mean < 0.004 && worst < 0.15, "{name}: mean difference {mean:.5}, worst {worst:.3} (limits 0.004, 0.15)");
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
