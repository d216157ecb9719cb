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
    let flip = Flip::between(&want, &got);
    eprintln!("{name}: mean difference {mean:.5}, worst {worst:.3}; {flip}");
    assert!(
        mean < 0.004 && worst < 0.15 && flip.mean < FLIP_MEAN_LIMIT,
        "{name}: mean difference {mean:.5}, worst {worst:.3} (limits 0.004, 0.15); {flip} (limit: mean {FLIP_MEAN_LIMIT})"
    );
}

/// The largest mean ꟻLIP a reference comparison accepts: below a change one notices at a
/// glance (`flip_sees_a_visible_change` measures a bar across a sixth of the sphere picture,
/// 10% darker, at 0.053, and 60% darker at 0.158).
const FLIP_MEAN_LIMIT: f32 = 0.02;

/// ꟻLIP between two display images (sRGB, 8 bits per channel as PNG holds them; alpha left
/// out), at its default 67 pixels per degree (a 0.7 m view of a 4K 24-inch screen): 0 is
/// identical, 1 the largest difference.
struct Flip {
    mean: f32,
    /// The 99th percentile of the per-pixel error: how bad the worst visible spot is.
    p99: f32,
    max: f32,
}

impl Flip {
    fn between(reference: &Image, test: &Image) -> Flip {
        let rgb8 = |img: &Image| -> Vec<u8> {
            img.rgba
                .iter()
                .flat_map(|p| [p[0], p[1], p[2]])
                .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
                .collect()
        };
        let (w, h) = (reference.width, reference.height);
        let map = nv_flip::flip(
            nv_flip::FlipImageRgb8::with_data(w, h, &rgb8(reference)),
            nv_flip::FlipImageRgb8::with_data(w, h, &rgb8(test)),
            nv_flip::DEFAULT_PIXELS_PER_DEGREE,
        );
        let mut pool = nv_flip::FlipPool::from_image(&map);
        Flip { mean: pool.mean(), p99: pool.get_percentile(0.99, false), max: pool.max_value() }
    }
}

impl std::fmt::Display for Flip {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FLIP mean {:.4}, 99th percentile {:.4}, max {:.4}", self.mean, self.p99, self.max)
    }
}

/// The metric itself: zero for a picture against itself, clearly more for a visible change
/// (a dark bar across the reference), and growing with the change.
#[test]
fn flip_sees_a_visible_change() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference/standard-sphere.png");
    let reference = Image::read_png_linear(&path).expect("read reference");
    // (FLIP's pool reports the smallest positive float for a map of zeros.)
    assert!(Flip::between(&reference, &reference).max < 1e-6);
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
    let small = Flip::between(&reference, &darkened(0.1));
    let large = Flip::between(&reference, &darkened(0.6));
    eprintln!("a 10% darker bar: {small}; a 60% darker bar: {large}");
    assert!(small.mean > 0.0 && large.mean > small.mean * 2.0, "{small} / {large}");
    assert!(large.mean > FLIP_MEAN_LIMIT, "a dark bar is a failing change: {large}");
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
