//! HDR environment maps: `.hdr` and `.exr` files read as linear equirectangular radiance,
//! bad files refused with the file's name, the shipped studio map equal to its generator,
//! and on lavapipe a mirror sphere reflecting the map the right way up.

mod common;

use glam::Vec3;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use weft_runtime::*;

fn studio_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/environments/studio.hdr")
}

#[test]
fn the_shipped_studio_map_is_the_generator_output() {
    let path = studio_path();
    let map = EnvironmentMap::studio(256).expect("studio");
    let tmp = tempfile::tempdir().expect("temp dir");
    let fresh = tmp.path().join("studio.hdr");
    map.write_hdr(&fresh).expect("write");
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        std::fs::copy(&fresh, &path).expect("bless");
    }
    let shipped = std::fs::read(&path).expect("examples/environments/studio.hdr is missing: run with WEFT_BLESS=1");
    assert!(
        shipped == std::fs::read(&fresh).expect("read"),
        "studio.hdr differs from EnvironmentMap::studio(256): rerun with WEFT_BLESS=1"
    );
    // And it reads back as the generator's radiance, to RGBE's precision (8-bit mantissas).
    let read = EnvironmentMap::from_file(&path).expect("read studio.hdr");
    assert_eq!((read.width(), read.height()), (256, 128));
    for (a, b) in read.texels().iter().zip(map.texels()) {
        assert!((*a - *b).abs().max_element() <= b.max_element() / 128.0 + 1e-6, "{a} vs {b}");
    }
}

#[test]
fn exr_maps_read_as_linear_radiance() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let rgba = (0..32).map(|i| [i as f32 * 0.5, 2.0, 0.25, 1.0]).collect();
    let path = tmp.path().join("map.exr");
    texture::write_exr(&path, &[("beauty", &Image { width: 8, height: 4, rgba })]).expect("write");
    let map = EnvironmentMap::from_file(&path).expect("read");
    assert_eq!((map.width(), map.height()), (8, 4));
    assert_eq!(map.texels()[5], Vec3::new(2.5, 2.0, 0.25));
}

fn refused(path: &Path) -> String {
    match EnvironmentMap::from_file(path) {
        Ok(_) => panic!("{} was accepted", path.display()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_environment_files_are_errors_that_name_the_file() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let dir = tmp.path();
    let missing = dir.join("missing.hdr");
    assert!(refused(&missing).contains("missing.hdr"));
    assert!(refused(dir).contains(&dir.display().to_string()));
    let png = dir.join("picture.hdr");
    std::fs::write(&png, b"\x89PNG\r\n\x1a\n....").expect("write");
    let e = refused(&png);
    assert!(e.contains("picture.hdr") && e.contains("neither a Radiance HDR file"), "{e}");
    // A header that promises more than the file holds.
    let truncated = dir.join("truncated.hdr");
    std::fs::write(&truncated, b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 64 +X 128\n\x02\x02\x00\x80").expect("write");
    let e = refused(&truncated);
    assert!(e.contains("truncated.hdr") && e.contains("Radiance"), "{e}");
    let huge = dir.join("huge.hdr");
    std::fs::write(&huge, b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16 +X 20000\n").expect("write");
    let e = refused(&huge);
    assert!(e.contains("huge.hdr") && e.contains("8192"), "{e}");
    // Negative radiance in an EXR (a difference image, say) is not an environment.
    let negative = dir.join("negative.exr");
    let rgba = vec![[-1.0, 0.0, 0.0, 1.0]; 8];
    texture::write_exr(&negative, &[("beauty", &Image { width: 4, height: 2, rgba })]).expect("write");
    let e = refused(&negative);
    assert!(e.contains("negative.exr") && e.contains("not negative"), "{e}");
    #[cfg(unix)]
    {
        let fifo = dir.join("pipe.hdr");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status().expect("mkfifo");
        assert!(made.success());
        assert!(refused(&fifo).contains("pipe.hdr"));
        let link = dir.join("loop.hdr");
        std::os::unix::fs::symlink(&link, &link).expect("symlink");
        assert!(refused(&link).contains("loop.hdr"));
    }
}

/// A mirror sphere (metallic, smoothness 1, white) with no lights but the environment, seen
/// by the ortho test camera.
fn mirror(lib: &Library, environment: Environment) -> Scene {
    let mut m = lib.instance("standard").expect("standard");
    m.set("color", [1.0, 1.0, 1.0, 1.0]).expect("colour");
    m.set("metallic", 1.0).expect("metallic");
    m.set("smoothness", 1.0).expect("smoothness");
    let mut s = Scene::new(Camera::ortho_front());
    s.main_light.color = Vec3::ZERO;
    s.ambient = Vec3::ZERO;
    s.environment = environment;
    s.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
    s
}

#[test]
fn a_mirror_sphere_reflects_the_map_the_right_way_up() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    // Uniform radiance: a mirror at normal incidence reflects it unchanged.
    let c = Vec3::new(0.5, 1.0, 2.0);
    let img = renderer
        .render(&lib, &mirror(&lib, Environment::from_map(EnvironmentMap::uniform(c).expect("map"))), 64, 64)
        .expect("render");
    let centre = img.pixel(32, 32);
    for ch in 0..3 {
        assert!((centre[ch] - c[ch]).abs() < 0.02 * c[ch], "centre {centre:?} vs {c}");
    }
    // Red sky, blue ground: the top of the sphere reflects the sky, the bottom the ground;
    // the camera looks along -Z, so the centre reflects +Z, on the horizon.
    let (w, h) = (64u32, 32u32);
    let texels = (0..w * h).map(|i| if i / w < h / 2 { Vec3::new(1.0, 0.0, 0.0) } else { Vec3::new(0.0, 0.0, 1.0) });
    let map = EnvironmentMap::new(w, h, texels.collect()).expect("map");
    let img = renderer.render(&lib, &mirror(&lib, Environment::from_map(map)), 64, 64).expect("render");
    let (top, bottom) = (img.pixel(32, 12), img.pixel(32, 52));
    assert!(top[0] > 0.8 && top[2] < 0.05, "top {top:?}");
    assert!(bottom[2] > 0.8 && bottom[0] < 0.05, "bottom {bottom:?}");
    // The shipped studio map: the soft box above the front lights the upper front of the
    // mirror, the dark walls the rest; and back to the sky gives the sky's picture again.
    let studio = Environment::from_file(studio_path()).expect("studio");
    let lit = renderer.render(&lib, &mirror(&lib, studio), 64, 64).expect("render");
    let sky_scene = mirror(&lib, Environment::sky());
    let sky_first = renderer.render(&lib, &sky_scene, 64, 64).expect("render");
    assert!(lit.pixel(32, 20)[1] > 20.0 * lit.pixel(32, 52)[1], "{:?} {:?}", lit.pixel(32, 20), lit.pixel(32, 52));
    let fresh = Renderer::new(&gpu).expect("renderer").render(&lib, &sky_scene, 64, 64).expect("render");
    assert_eq!(sky_first.rgba, fresh.rgba, "switching maps must not leave the old one bound");
}

/// A white diffuse sphere (metallic 0, smoothness 0) lit only by ambient: no key light, no
/// reflections; `environment.ambient` and `ambient` as given.
fn diffuse(lib: &Library, environment: Environment, flat: Vec3) -> Scene {
    let mut m = lib.instance("standard").expect("standard");
    m.set("color", [1.0, 1.0, 1.0, 1.0]).expect("colour");
    m.set("metallic", 0.0).expect("metallic");
    m.set("smoothness", 0.0).expect("smoothness");
    let mut s = Scene::new(Camera::ortho_front());
    s.main_light.color = Vec3::ZERO;
    s.ambient = flat;
    s.environment = Environment { intensity: 0.0, ..environment };
    s.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
    s
}

const SIDE: u32 = 64;

/// World normal of pixel (x, y) on the ortho unit sphere, away from its rim.
fn normal_at(x: u32, y: u32) -> Option<Vec3> {
    let px = (x as f32 + 0.5) / SIDE as f32 * 2.0 - 1.0;
    let py = 1.0 - (y as f32 + 0.5) / SIDE as f32 * 2.0;
    let r2 = px * px + py * py;
    (r2 < 0.85).then(|| Vec3::new(px, py, (1.0 - r2).sqrt()))
}

/// Unity's diffuse colour of a white dielectric: albedo x (1 - 0.04).
const WHITE_DIFFUSE: f32 = 0.96;

#[test]
fn a_uniform_environment_gives_exactly_the_flat_ambient() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let c = Vec3::new(0.2, 0.35, 0.6);
    let uniform = Environment::from_map(EnvironmentMap::uniform(c).expect("map"));
    let from_map = renderer.render(&lib, &diffuse(&lib, uniform, Vec3::ZERO), SIDE, SIDE).expect("render");
    let flat = renderer.render(&lib, &diffuse(&lib, Environment::off(), c), SIDE, SIDE).expect("render");
    let mut checked = 0;
    for y in 0..SIDE {
        for x in 0..SIDE {
            let (a, b) = (from_map.pixel(x, y), flat.pixel(x, y));
            for ch in 0..4 {
                assert!((a[ch] - b[ch]).abs() <= 1e-3 * b[ch].abs().max(1.0), "({x}, {y}): {a:?} vs {b:?}");
            }
            if normal_at(x, y).is_some() {
                // And both are the flat ambient times the diffuse colour.
                assert!((a[2] - WHITE_DIFFUSE * c.z).abs() < 2e-3, "({x}, {y}): {a:?}");
                checked += 1;
            }
        }
    }
    assert!(checked > 2000);
}

#[test]
fn the_gpu_evaluates_the_cpu_harmonics_of_each_environment() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let studio = EnvironmentMap::from_file(studio_path()).expect("studio");
    for (name, env, sh) in [
        ("sky", Environment::sky(), EnvironmentMap::sky(512).expect("sky").sh()),
        ("studio", Environment::from_map(studio.clone()), studio.sh()),
    ] {
        let img = renderer.render(&lib, &diffuse(&lib, env, Vec3::ZERO), SIDE, SIDE).expect("render");
        let mut worst = 0f32;
        for y in (2..SIDE).step_by(3) {
            for x in (2..SIDE).step_by(3) {
                let Some(n) = normal_at(x, y) else { continue };
                let want = sh.eval(n).max(Vec3::ZERO) * WHITE_DIFFUSE;
                let p = img.pixel(x, y);
                for ch in 0..3 {
                    // Half-float target; the mesh's interpolated normal differs a little from the sphere's.
                    worst = worst.max((p[ch] - want[ch]).abs() / want[ch].max(0.05));
                }
            }
        }
        assert!(worst < 0.02, "{name}: largest relative difference {worst}");
    }
    // The ambient follows the map: the sky lights the top of the sphere bluer than the bottom.
    let sky = renderer.render(&lib, &diffuse(&lib, Environment::sky(), Vec3::ZERO), SIDE, SIDE).expect("render");
    let (top, bottom) = (sky.pixel(32, 6), sky.pixel(32, 58));
    assert!(top[2] / top[0] > 1.2 * bottom[2] / bottom[0], "top {top:?}, bottom {bottom:?}");
    // `ambient` scales it: 0 leaves the sphere black.
    let off = Environment { ambient: 0.0, ..Environment::sky() };
    let dark = renderer.render(&lib, &diffuse(&lib, off, Vec3::ZERO), SIDE, SIDE).expect("render");
    assert_eq!(dark.pixel(32, 32)[..3], [0.0; 3]);
}

/// A photographed sun is far above half float's largest value (65504): the texture holds the
/// largest instead of infinity, so the picture stays finite.
#[test]
fn a_map_brighter_than_half_floats_renders_finite() {
    let gpu = common::gpu();
    let lib = common::library();
    let (w, h) = (64u32, 32u32);
    let mut texels = vec![Vec3::splat(0.5); (w * h) as usize];
    // Straight toward the camera (+Z is u = 0 / 1 on the horizon): the mirror's centre shows it.
    for x in [0, w - 1] {
        texels[(16 * w + x) as usize] = Vec3::splat(1.0e6);
        texels[(15 * w + x) as usize] = Vec3::splat(1.0e6);
    }
    let map = EnvironmentMap::new(w, h, texels).expect("map");
    let img = Renderer::new(&gpu)
        .expect("renderer")
        .render(&lib, &mirror(&lib, Environment::from_map(map)), 64, 64)
        .expect("render");
    assert!(img.rgba.iter().all(|p| p.iter().all(|c| c.is_finite())), "a pixel is not finite");
}
