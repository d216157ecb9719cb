//! The Standard shader on lavapipe, checked numerically through the AOVs on the ortho
//! unit sphere, against a CPU evaluation of BRDF1_Unity_PBS.

mod common;

use glam::Vec3;
use std::sync::Arc;
use weft_runtime::*;

const SIZE: u32 = 128;

/// World position and normal of pixel (x, y) on the unit sphere seen by `Camera::ortho_front`.
fn sphere_point(x: u32, y: u32) -> Option<Vec3> {
    let px = (x as f32 + 0.5) / SIZE as f32 * 2.0 - 1.0;
    let py = 1.0 - (y as f32 + 0.5) / SIZE as f32 * 2.0;
    let r2 = px * px + py * py;
    (r2 < 0.9).then(|| Vec3::new(px, py, (1.0 - r2).sqrt()))
}

fn samples() -> Vec<(u32, u32, Vec3)> {
    let mut out = Vec::new();
    for y in (4..SIZE).step_by(9) {
        for x in (4..SIZE).step_by(7) {
            if let Some(n) = sphere_point(x, y) {
                out.push((x, y, n));
            }
        }
    }
    out
}

fn scene(m: MaterialInstance) -> Scene {
    let mut s = Scene::new(Camera::ortho_front());
    s.ambient = Vec3::ZERO;
    s.environment = Environment::off();
    s.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
    s
}

#[test]
fn albedo_aov_equals_the_colour_set() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut m = lib.instance("standard").expect("standard");
    m.set("color", [0.8, 0.3, 0.1, 1.0]).expect("set colour");
    let mut s = scene(m);
    s.aov = Aov::Albedo;
    let img = Renderer::new(&gpu).expect("renderer").render(&lib, &s, SIZE, SIZE).expect("render");
    let pts = samples();
    assert!(pts.len() > 100);
    for (x, y, _) in pts {
        let p = img.pixel(x, y);
        for (c, want) in [0.8, 0.3, 0.1].iter().enumerate() {
            assert!((p[c] - want).abs() < 0.01, "pixel ({x},{y}) channel {c}: {} vs {want}", p[c]);
        }
    }
    // Background: alpha 0.
    assert_eq!(img.pixel(0, 0)[3], 0.0);
}

#[test]
fn normal_aov_is_the_sphere_normal() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut s = scene(lib.instance("standard").expect("standard"));
    s.aov = Aov::Normal;
    let img = Renderer::new(&gpu).expect("renderer").render(&lib, &s, SIZE, SIZE).expect("render");
    for (x, y, n) in samples() {
        let p = img.pixel(x, y);
        for c in 0..3 {
            let want = n[c] * 0.5 + 0.5;
            assert!((p[c] - want).abs() < 0.02, "pixel ({x},{y}) channel {c}: {} vs {want}", p[c]);
        }
    }
}

fn pow5(x: f32) -> f32 {
    x * x * x * x * x
}

/// BRDF1_Unity_PBS for one directional light, no ambient, no environment (RESEARCH A.4).
fn brdf1(albedo: Vec3, metallic: f32, smoothness: f32, n: Vec3, v: Vec3, l: Vec3, light: Vec3) -> Vec3 {
    let spec = Vec3::splat(0.04).lerp(albedo, metallic);
    let omr = 0.96 * (1.0 - metallic);
    let diff = albedo * omr;
    let rp = 1.0 - smoothness;
    let a = (rp * rp).max(0.002);
    let h = (l + v) / (l + v).dot(l + v).max(0.001).sqrt();
    let nv = n.dot(v).abs();
    let nl = n.dot(l).clamp(0.0, 1.0);
    let nh = n.dot(h).clamp(0.0, 1.0);
    let lh = l.dot(h).clamp(0.0, 1.0);
    let fd90 = 0.5 + 2.0 * lh * lh * rp;
    let diffuse = (1.0 + (fd90 - 1.0) * pow5(1.0 - nl)) * (1.0 + (fd90 - 1.0) * pow5(1.0 - nv)) * nl;
    let lv = nl * (nv * (1.0 - a) + a);
    let ll = nv * (nl * (1.0 - a) + a);
    let vis = 0.5 / (lv + ll + 1e-5);
    let a2 = a * a;
    let d = (nh * a2 - nh) * nh + 1.0;
    let ggx = std::f32::consts::FRAC_1_PI * a2 / (d * d + 1e-7);
    let specular = (vis * ggx * std::f32::consts::PI * nl).max(0.0);
    let f = spec + (Vec3::ONE - spec) * pow5(1.0 - lh);
    diff * light * diffuse + specular * light * f
}

fn check_brdf(metallic: f32, smoothness: f32, tolerance: f32) {
    let gpu = common::gpu();
    let lib = common::library();
    let albedo = Vec3::new(0.7, 0.5, 0.3);
    let mut m = lib.instance("standard").expect("standard");
    m.set("color", [albedo.x, albedo.y, albedo.z, 1.0]).expect("colour");
    m.set("metallic", metallic).expect("metallic");
    m.set("smoothness", smoothness).expect("smoothness");
    let mut s = scene(m);
    let l = Vec3::new(0.3, 0.5, 0.8).normalize();
    s.main_light = DirectionalLight { direction: l, color: Vec3::splat(1.0) };
    let img = Renderer::new(&gpu).expect("renderer").render(&lib, &s, SIZE, SIZE).expect("render");
    let mut worst = 0.0f32;
    for (x, y, n) in samples() {
        let want = brdf1(albedo, metallic, smoothness, n, Vec3::Z, l, Vec3::ONE);
        let p = img.pixel(x, y);
        for c in 0..3 {
            let err = (p[c] - want[c]).abs() / want[c].max(1.0);
            worst = worst.max(err);
            assert!(err < tolerance, "pixel ({x},{y}) n={n} channel {c}: got {} want {}", p[c], want[c]);
        }
    }
    eprintln!("metallic {metallic} smoothness {smoothness}: worst error {worst}");
}

#[test]
fn diffuse_setup_follows_brdf1() {
    check_brdf(0.0, 0.0, 0.02);
}

#[test]
fn glossy_dielectric_follows_brdf1() {
    // Near the highlight the GGX peak varies fast across a pixel; compare with a relative bound.
    check_brdf(0.0, 0.6, 0.03);
}

#[test]
fn metal_follows_brdf1() {
    check_brdf(1.0, 0.4, 0.03);
}

#[test]
fn switching_features_back_and_forth_never_recompiles() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let mut m = lib.instance("standard").expect("standard");
    let mesh = Arc::new(Mesh::uv_sphere(32, 16));
    for round in 0..3 {
        for mode in ["opaque", "fade", "opaque", "cutout"] {
            m.set_feature("alpha_mode", mode).expect("variant built");
            let mut s = Scene::new(Camera::ortho_front());
            s.add(mesh.clone(), m.clone());
            renderer.render(&lib, &s, 16, 16).expect("render");
        }
        assert_eq!(lib.pipelines_created(), 3, "round {round}: one pipeline per distinct variant");
    }
}

#[test]
fn setters_refuse_bad_values() {
    let lib = common::library();
    let mut m = lib.instance("standard").expect("standard");
    assert!(matches!(m.set("smoothnes", 0.5), Err(Error::UnknownParam { .. })));
    assert!(matches!(m.set("smoothness", 1.5), Err(Error::OutOfRange { .. })));
    assert!(matches!(m.set("smoothness", [1.0, 2.0]), Err(Error::WrongType { .. })));
    assert!(matches!(m.set_feature("alpha_mode", "glass"), Err(Error::UnknownFeatureValue { .. })));
    let typo = m.set_feature("alpha_mode", "fdae").expect_err("a typo");
    assert!(typo.to_string().contains("(did you mean `fade`?); values: opaque, cutout, fade, transparent"), "{typo}");
    m.set("smoothness", 0.25).expect("in range");
    assert_eq!(m.get("smoothness").expect("get"), Value::F32(0.25));
    m.set_feature("normal_map", "on").expect("toggle");
    assert_eq!(m.feature("normal_map").expect("feature"), "on");
}
