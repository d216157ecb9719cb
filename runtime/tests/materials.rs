//! The clothing materials on lavapipe: the seed's formulas checked through the AOVs on the
//! ortho unit sphere (tolerance 0.02 absolute, many sampled pixels).

mod common;

use glam::Vec3;
use std::sync::Arc;
use weft_runtime::*;

const SIZE: u32 = 96;

/// Pixels on the ortho unit sphere with their normal (= position), inside radius `rmax`.
fn sphere_pixels(rmax: f32) -> Vec<(u32, u32, Vec3)> {
    let mut out = Vec::new();
    for y in (2..SIZE).step_by(5) {
        for x in (2..SIZE).step_by(5) {
            let px = (x as f32 + 0.5) / SIZE as f32 * 2.0 - 1.0;
            let py = 1.0 - (y as f32 + 0.5) / SIZE as f32 * 2.0;
            let r2 = px * px + py * py;
            if r2 < rmax * rmax {
                out.push((x, y, Vec3::new(px, py, (1.0 - r2).sqrt())));
            }
        }
    }
    out
}

fn render(lib: &Library, m: MaterialInstance, aov: Aov) -> Image {
    render_on(&common::gpu(), lib, m, aov)
}

fn render_on(gpu: &Gpu, lib: &Library, m: MaterialInstance, aov: Aov) -> Image {
    let mut s = Scene::new(Camera::ortho_front());
    s.aov = aov;
    s.add(Arc::new(Mesh::uv_sphere(192, 96)), m);
    Renderer::new(gpu).expect("renderer").render(lib, &s, SIZE, SIZE).expect("render")
}

#[test]
fn gauze_alpha_is_sin_theta_to_the_denier() {
    let lib = common::library();
    for denier in [1.0f32, 3.0, 10.0, 60.0] {
        let mut m = lib.instance("gauze").expect("gauze");
        m.set("denier", denier).expect("denier");
        let img = render(&lib, m, Aov::Alpha);
        let pts = sphere_pixels(0.97);
        assert!(pts.len() > 200);
        for (x, y, n) in pts {
            let cos_t = n.z.clamp(0.0, 1.0);
            let want = (1.0 - cos_t * cos_t).max(0.0).sqrt().powf(denier);
            let got = img.pixel(x, y)[0];
            assert!((got - want).abs() < 0.02, "denier {denier} at ({x},{y}): alpha {got}, sin^d {want}");
        }
    }
}

/// HSV (all 0..1) to RGB, as the spec's HSVtoRGB.
fn hsv(h: f32, s: f32, v: f32) -> Vec3 {
    let k = Vec3::new(1.0, 2.0 / 3.0, 1.0 / 3.0);
    let p = ((Vec3::splat(h) + k).fract() * 6.0 - Vec3::splat(3.0)).abs();
    v * Vec3::ONE.lerp((p - Vec3::ONE).clamp(Vec3::ZERO, Vec3::ONE), s)
}

fn assert_close(got: [f32; 4], want: Vec3, what: &str) {
    for c in 0..3 {
        assert!((got[c] - want[c]).abs() < 0.02, "{what}: channel {c} got {} want {}", got[c], want[c]);
    }
}

#[test]
fn laser_hue_ring_follows_the_seed_formula() {
    let lib = common::library();
    for (curve, span, offset, sat, bright) in [
        ("cos", 1.0f32, 0.0f32, 1.0f32, 1.0f32),
        ("sin", 1.0, 0.25, 0.8, 0.9),
        ("cos", 2.5, 0.5, 1.0, 0.7),
        ("sin", 0.4, 0.9, 0.5, 1.0),
    ] {
        let mut m = lib.instance("laser").expect("laser");
        m.set_feature("curve", curve).expect("curve");
        m.set("light_span", span).expect("span");
        m.set("light_offset", offset).expect("offset");
        m.set("saturation", sat).expect("saturation");
        m.set("brightness", bright).expect("brightness");
        let img = render(&lib, m, Aov::Albedo);
        let mut checked = 0;
        for (x, y, n) in sphere_pixels(0.95) {
            let c = n.z.clamp(0.0, 1.0);
            let xv = if curve == "cos" { 1.0 - c } else { (1.0 - c * c).max(0.0).sqrt() };
            let h = (xv * span + offset).fract();
            // Skip pixels where the hue wraps within the pixel (fract is discontinuous there).
            let next = ((xv + 0.03) * span + offset).fract();
            if (next - h).abs() > 0.5 || !(0.03..=0.97).contains(&h) {
                continue;
            }
            assert_close(
                img.pixel(x, y),
                hsv(h, sat, bright),
                &format!("{curve} span {span} offset {offset} at ({x},{y})"),
            );
            checked += 1;
        }
        assert!(checked > 150, "{checked} pixels checked");
    }
}

#[test]
fn laser_custom_ramp_is_followed() {
    let gpu = common::gpu();
    let lib = common::library();
    // A ramp that is linear in linear light: R = u, G = 1 - u, B = 0.5 (stored as sRGB).
    let w = 256u32;
    let mut rgba = Vec::new();
    for i in 0..w {
        let u = (i as f32 + 0.5) / w as f32;
        for v in [u, 1.0 - u, 0.5] {
            rgba.push((linear_to_srgb(v) * 255.0).round() as u8);
        }
        rgba.push(255);
    }
    let ramp =
        Texture::from_pixels(&gpu, &Pixels { width: w, height: 1, rgba }, ColorSpace::Srgb, "ramp").expect("ramp");
    let mut m = lib.instance("laser").expect("laser");
    // The ramp read once across the sphere's view angle, unsaturated by nothing.
    m.set("light_span", 1.0).expect("span");
    m.set("saturation", 1.0).expect("saturation");
    m.set_texture("hue_map", ramp).expect("binding the ramp selects control=custom");
    assert_eq!(m.feature("control").expect("control"), "custom");
    let img = render_on(&gpu, &lib, m.clone(), Aov::Albedo);
    let mut checked = 0;
    for (x, y, n) in sphere_pixels(0.95) {
        let u = 1.0 - n.z.clamp(0.0, 1.0);
        if !(0.05..0.95).contains(&u) {
            continue;
        }
        assert_close(img.pixel(x, y), Vec3::new(u, 1.0 - u, 0.5), &format!("ramp at ({x},{y}), u {u}"));
        checked += 1;
    }
    assert!(checked > 100);
    // A texture belongs to the device that made it: another renderer's device refuses it.
    let other = common::gpu();
    let mut s = Scene::new(Camera::ortho_front());
    s.add(Arc::new(Mesh::uv_sphere(16, 8)), m);
    assert!(Renderer::new(&other).expect("renderer").render(&lib, &s, 8, 8).is_err());
}

/// With control = custom, the offset map's layers shift the ramp lookup (ours; the seed's
/// custom ramp ignores offsets, which left the map bound but doing nothing).
#[test]
fn laser_offset_map_shifts_the_custom_ramp() {
    let gpu = common::gpu();
    let lib = common::library();
    let w = 256u32;
    let mut rgba = Vec::new();
    for i in 0..w {
        let u = (i as f32 + 0.5) / w as f32;
        for v in [u, 1.0 - u, 0.5] {
            rgba.push((linear_to_srgb(v) * 255.0).round() as u8);
        }
        rgba.push(255);
    }
    let ramp =
        Texture::from_pixels(&gpu, &Pixels { width: w, height: 1, rgba }, ColorSpace::Srgb, "ramp").expect("ramp");
    // Both layers shift by 64/255: their average is the ramp at x + 0.251, wrapped.
    let layers = Pixels { width: 1, height: 1, rgba: vec![64, 64, 0, 255] };
    let offsets = Texture::from_pixels(&gpu, &layers, ColorSpace::Linear, "offsets").expect("offsets");
    let mut m = lib.instance("laser").expect("laser");
    m.set("light_span", 1.0).expect("span");
    m.set("saturation", 1.0).expect("saturation");
    m.set_texture("hue_map", ramp).expect("ramp");
    m.set_texture("offset_map", offsets).expect("binding the map selects offset_map = on");
    assert_eq!(m.feature("offset_map").expect("offset_map"), "on");
    let img = render_on(&gpu, &lib, m, Aov::Albedo);
    let shift = 64.0 / 255.0;
    let mut checked = 0;
    for (x, y, n) in sphere_pixels(0.95) {
        let u = 1.0 - n.z.clamp(0.0, 1.0) + shift;
        let u = if u > 1.0 { u - 1.0 } else { u };
        if !(0.05..0.95).contains(&u) {
            continue;
        }
        assert_close(img.pixel(x, y), Vec3::new(u, 1.0 - u, 0.5), &format!("shifted ramp at ({x},{y}), u {u}"));
        checked += 1;
    }
    assert!(checked > 100, "{checked} pixels checked");
}

fn linear_to_srgb(v: f32) -> f32 {
    weft_runtime::texture::linear_to_srgb(v)
}

#[test]
fn laser_aniso_colour_is_constant_across_its_direction() {
    let lib = common::library();
    for (dir, along_rows) in [(0.0f32, false), (90.0, true)] {
        let mut m = lib.instance("laser").expect("laser");
        m.set_feature("aniso_color", "value").expect("aniso");
        m.set("color_dir", dir).expect("dir");
        m.set("light_span", 0.8).expect("span");
        let img = render(&lib, m, Aov::Albedo);
        let c = SIZE / 2;
        // Through the centre, orthogonal to the colour direction: one hue.
        let line: Vec<[f32; 4]> =
            (20..SIZE - 20).map(|i| if along_rows { img.pixel(i, c) } else { img.pixel(c, i) }).collect();
        for p in &line {
            assert_close(*p, Vec3::new(line[0][0], line[0][1], line[0][2]), &format!("color_dir {dir}: constant line"));
        }
        // Along the colour direction the hue changes.
        let across: Vec<[f32; 4]> =
            (20..SIZE - 20).map(|i| if along_rows { img.pixel(c, i) } else { img.pixel(i, c) }).collect();
        let spread =
            across.iter().map(|p| (p[0] - across[0][0]).abs() + (p[1] - across[0][1]).abs()).fold(0.0, f32::max);
        assert!(spread > 0.3, "color_dir {dir}: the hue must change along the direction ({spread})");
    }
}

#[test]
fn laser_thin_film_changes_the_specular_colour_only() {
    let lib = common::library();
    let mut m = lib.instance("laser").expect("laser");
    m.set_feature("control", "thin_film").expect("thin film");
    m.set("color", [0.5, 0.5, 0.5, 1.0]).expect("colour");
    let albedo = render(&lib, m.clone(), Aov::Albedo);
    assert_close(albedo.pixel(SIZE / 2, SIZE / 2), Vec3::splat(0.5), "albedo untouched by thin film");
    // Beauty differs from plain Schlick: thickness changes the reflected colour.
    let thin = render(&lib, m.clone(), Aov::Beauty);
    m.set("thickness_max", 700.0).expect("thickness");
    let thick = render(&lib, m, Aov::Beauty);
    let diff: f32 = thin.rgba.iter().zip(&thick.rgba).map(|(a, b)| (a[0] - b[0]).abs() + (a[2] - b[2]).abs()).sum();
    assert!(diff > 1.0, "film thickness must change the image ({diff})");
}

/// Beauty render of fur on the ortho sphere; returns the image (alpha = composited coverage).
fn fur_image(gpu: &Gpu, lib: &Library, set: &[(&str, Value)], layer: Option<Texture>) -> Image {
    let mut m = lib.instance("fur").expect("fur");
    for (k, v) in set {
        m.set(k, *v).unwrap_or_else(|e| panic!("{k}: {e}"));
    }
    if let Some(t) = layer {
        m.set_texture("layer_map", t).expect("layer map");
    }
    let mut s = Scene::new(Camera::Orthographic {
        eye: Vec3::new(0.0, 0.0, 5.0),
        target: Vec3::ZERO,
        up: Vec3::Y,
        half_height: 1.5,
        square: true,
    });
    s.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
    Renderer::new(gpu).expect("renderer").render(lib, &s, 150, 150).expect("render")
}

/// World radius of pixel (x, y) under the 1.5 half-height ortho camera, and its x.
fn fur_radius(x: u32, y: u32) -> (f32, f32) {
    let px = ((x as f32 + 0.5) / 150.0 * 2.0 - 1.0) * 1.5;
    let py = (1.0 - (y as f32 + 0.5) / 150.0 * 2.0) * 1.5;
    ((px * px + py * py).sqrt(), px)
}

fn noise_texture(gpu: &Gpu) -> Texture {
    let mut state = 12345u32;
    let rgba: Vec<u8> = (0..64 * 64)
        .flat_map(|_| {
            state = state.wrapping_mul(1664525).wrapping_add(1013904223);
            let v = (state >> 24) as u8;
            [v, v, v, 255]
        })
        .collect();
    Texture::from_pixels(gpu, &Pixels { width: 64, height: 64, rgba }, ColorSpace::Linear, "noise").expect("noise")
}

#[test]
fn fur_coverage_outside_the_silhouette_grows_with_length_and_ends_at_it() {
    let gpu = common::gpu();
    let lib = common::library();
    let solid = [("cutoff", Value::F32(0.0)), ("cutoff_end", Value::F32(0.0)), ("edge_fade", Value::F32(0.0))];
    let mut reach = Vec::new();
    for len in [0.1f32, 0.25, 0.4] {
        let mut set = solid.to_vec();
        set.push(("fur_length", Value::F32(len)));
        set.push(("force_scale", Value::F32(0.0)));
        let img = fur_image(&gpu, &lib, &set, None);
        let mut outermost = 0.0f32;
        for y in 0..150 {
            for x in 0..150 {
                let (r, _) = fur_radius(x, y);
                if img.pixel(x, y)[3] > 0.02 {
                    outermost = outermost.max(r);
                }
            }
        }
        let pixel = 3.0 / 150.0;
        assert!((outermost - (1.0 + len)).abs() < 2.0 * pixel, "fur_length {len}: coverage ends at radius {outermost}");
        reach.push(outermost);
    }
    assert!(reach[0] < reach[1] && reach[1] < reach[2], "coverage grows with fur_length: {reach:?}");
}

/// Sum of shell coverage outside the base silhouette, and its x centroid, within [r0, r1].
fn outside_coverage(img: &Image, r0: f32, r1: f32) -> (f32, f32) {
    let (mut sum, mut sx) = (0.0, 0.0);
    for y in 0..150 {
        for x in 0..150 {
            let (r, px) = fur_radius(x, y);
            if r > r0 && r < r1 {
                let a = img.pixel(x, y)[3];
                sum += a;
                sx += a * px;
            }
        }
    }
    (sum, if sum > 0.0 { sx / sum } else { 0.0 })
}

#[test]
fn fur_cutoff_thins_the_roots() {
    let gpu = common::gpu();
    let lib = common::library();
    let len = 0.3f32;
    let coverage = |cutoff: f32| {
        let set = [
            ("fur_length", Value::F32(len)),
            ("cutoff", Value::F32(cutoff)),
            ("cutoff_end", Value::F32(0.9)),
            ("force_scale", Value::F32(0.0)),
        ];
        let img = fur_image(&gpu, &lib, &set, Some(noise_texture(&gpu)));
        outside_coverage(&img, 1.02, 1.0 + len * 0.3).0
    };
    let (thick, thin) = (coverage(0.0), coverage(0.7));
    assert!(thin < 0.7 * thick, "raising cutoff must thin the roots: {thick} -> {thin}");
}

#[test]
fn fur_force_moves_the_coverage_along_its_direction() {
    let gpu = common::gpu();
    let lib = common::library();
    let centroid = |dir: [f32; 3]| {
        let set = [
            ("fur_length", Value::F32(0.4)),
            ("cutoff", Value::F32(0.0)),
            ("cutoff_end", Value::F32(0.0)),
            ("edge_fade", Value::F32(0.0)),
            ("force_direction", Value::Vec3(dir)),
            ("force_scale", Value::F32(1.0)),
        ];
        outside_coverage(&fur_image(&gpu, &lib, &set, None), 1.02, 1.5).1
    };
    let (right, left) = (centroid([1.0, 0.0, 0.0]), centroid([-1.0, 0.0, 0.0]));
    assert!(right > 0.05 && left < -0.05, "centroid follows the force: +x {right}, -x {left}");
}

/// Second moments (x, y) of the bright highlight of `img` around the image centre.
fn highlight_spread(img: &Image) -> (f32, f32) {
    let peak = img.rgba.iter().map(|p| p[0] + p[1] + p[2]).fold(0.0, f32::max);
    let (mut sx, mut sy, mut w) = (0.0, 0.0, 0.0);
    for y in 0..img.height {
        for x in 0..img.width {
            let p = img.pixel(x, y);
            let l = p[0] + p[1] + p[2];
            if l > 0.5 * peak {
                let dx = x as f32 - img.width as f32 / 2.0;
                let dy = y as f32 - img.height as f32 / 2.0;
                sx += l * dx * dx;
                sy += l * dy * dy;
                w += l;
            }
        }
    }
    (sx / w, sy / w)
}

#[test]
fn satin_highlight_runs_across_the_warp() {
    let lib = common::library();
    let gpu = common::gpu();
    let spread = |angle: f32| {
        let mut m = lib.instance("satin").expect("satin");
        m.set("color", [0.02, 0.02, 0.02, 1.0]).expect("dark base");
        m.set("warp_weight", 1.0).expect("warp only");
        m.set("anisotropy", 0.9).expect("anisotropy");
        m.set("smoothness", 0.7).expect("smoothness");
        m.set("thread_angle", angle).expect("angle");
        let mut s = Scene::new(Camera::ortho_front());
        s.environment = Environment::off();
        s.ambient = Vec3::ZERO;
        s.main_light = DirectionalLight { direction: Vec3::Z, color: Vec3::ONE };
        s.add(Arc::new(Mesh::uv_sphere(192, 96)), m);
        highlight_spread(&Renderer::new(&gpu).expect("renderer").render(&lib, &s, SIZE, SIZE).expect("render"))
    };
    let (h0, v0) = spread(0.0);
    let (h90, v90) = spread(90.0);
    // The highlight of a thread runs across it.
    assert!(v0 > 2.0 * h0, "warp along U: highlight taller than wide ({v0} vs {h0})");
    assert!(h90 > 2.0 * v90, "warp along V: highlight wider than tall ({h90} vs {v90})");
}

/// Woven satin is warp-faced (issue 24): at its defaults the weft's short floats add a
/// broad, dim glow to the warp's band (Irawan-Marschner's weft inclination); with the weft
/// lobe as sharp as the warp's (`weft_inclination` 0) they add a second bright streak, and
/// the highlight is a cross. Measured as what the weft lobe adds to the picture a viewer
/// sees (tone-mapped), against the warp alone, in the gallery's view and light.
#[test]
fn satin_at_its_defaults_shows_one_band_not_a_cross() {
    let lib = common::library();
    let gpu = common::gpu();
    let render = |settings: &[(&str, f32)]| {
        let mut m = lib.instance("satin").expect("satin");
        for (name, value) in settings {
            m.set(name, *value).expect("a satin param");
        }
        let mut s = Scene::new(Camera::perspective_default());
        s.environment = Environment::off();
        s.add(Arc::new(Mesh::uv_sphere(192, 96)), m);
        tone_map(&Renderer::new(&gpu).expect("renderer").render(&lib, &s, SIZE, SIZE).expect("render"))
    };
    let luma = |p: &[f32; 4]| 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    let added = |a: &Image, b: &Image| a.rgba.iter().zip(&b.rgba).map(|(p, q)| luma(p) - luma(q)).fold(0.0, f32::max);
    let warp = render(&[("warp_weight", 1.0)]);
    let weft = added(&render(&[]), &warp);
    let sharp_weft = added(&render(&[("weft_inclination", 0.0)]), &warp);
    eprintln!("the weft lobe adds at most {weft} (defaults), {sharp_weft} (as sharp as the warp)");
    assert!(sharp_weft > 0.05, "equal lobes draw a second streak: {sharp_weft}");
    assert!(weft < sharp_weft / 4.0, "defaults: a dim glow, not a streak: {weft} against {sharp_weft}");
}

fn glitter_plane(gpu: &Gpu, lib: &Library, model: &str, shift_px: u32, mask: Option<Texture>, intensity: f32) -> Image {
    let mut m = lib.instance("glitter").expect("glitter");
    m.set_feature("model", model).expect("model");
    m.set("color", [0.02, 0.02, 0.02, 1.0]).expect("dark base");
    m.set("flake_density", 60.0).expect("density");
    m.set("flake_intensity", intensity).expect("intensity");
    if let Some(t) = mask {
        m.set_texture("glitter_mask", t).expect("mask");
    }
    // 128 px over 2 world units: shifting the camera by k px moves it k / 64 units.
    let dx = shift_px as f32 / 64.0;
    let mut s = Scene::new(Camera::Orthographic {
        eye: Vec3::new(dx, 0.0, 5.0),
        target: Vec3::new(dx, 0.0, 0.0),
        up: Vec3::Y,
        half_height: 1.0,
        square: true,
    });
    s.environment = Environment::off();
    s.main_light = DirectionalLight { direction: Vec3::new(0.2, 0.3, 1.0).normalize(), color: Vec3::ONE };
    s.add(Arc::new(Mesh::plane(4)), m);
    Renderer::new(gpu).expect("renderer").render(lib, &s, 128, 128).expect("render")
}

#[test]
fn glitter_sparkles_stay_on_the_surface_when_the_camera_moves() {
    let gpu = common::gpu();
    let lib = common::library();
    for model in ["flakes", "glinty"] {
        let a = glitter_plane(&gpu, &lib, model, 0, None, 4.0);
        let b = glitter_plane(&gpu, &lib, model, 8, None, 4.0);
        let peak = a.rgba.iter().map(|p| p[0]).fold(0.0, f32::max);
        let base = glitter_plane(&gpu, &lib, model, 0, None, 0.0);
        let base_peak = base.rgba.iter().map(|p| p[0]).fold(0.0, f32::max);
        assert!(peak > 2.0 * base_peak, "{model}: glints must stand out ({peak} vs base {base_peak})");
        let mut worst = 0.0f32;
        for y in 8..120 {
            for x in 8..112 {
                // The surface moved 8 px left on screen: b[x] shows what a[x + 8] showed.
                worst = worst.max((a.pixel(x + 8, y)[0] - b.pixel(x, y)[0]).abs());
            }
        }
        assert!(
            worst < 0.02 * peak.max(1.0),
            "{model}: sparkles must move with the surface (worst {worst}, peak {peak})"
        );
    }
}

#[test]
fn glitter_mask_removes_the_glints() {
    let gpu = common::gpu();
    let lib = common::library();
    let black = Texture::from_pixels(&gpu, &Pixels::solid([0, 0, 0, 255]), ColorSpace::Linear, "mask").expect("mask");
    let masked = glitter_plane(&gpu, &lib, "flakes", 0, Some(black), 4.0);
    let base = glitter_plane(&gpu, &lib, "flakes", 0, None, 0.0);
    for (a, b) in masked.rgba.iter().zip(&base.rgba) {
        assert!((a[0] - b[0]).abs() < 0.01, "masked glitter must equal its base");
    }
}

/// The strand highlight on the ortho unit sphere: fur with white hair everywhere, no ambient
/// occlusion, force `force` (object = world space), lit only by a white light from `light`.
/// Returns the highlight alone: the render with `strand_highlight` on minus the one without.
fn strand_highlight(gpu: &Gpu, lib: &Library, light: Vec3, force: Vec3) -> Image {
    let draw = |on: bool| {
        let mut m = lib.instance("fur").expect("fur");
        let white = Texture::from_pixels(gpu, &Pixels::solid([255; 4]), ColorSpace::Linear, "hair").expect("hair");
        m.set_texture("layer_map", white).expect("layer map");
        m.set("color", [1.0, 1.0, 1.0, 1.0]).expect("colour");
        m.set("ambient_occlusion", 0.0).expect("ao");
        // Short fur: every shell covers (almost) the pixels of its base point.
        m.set("fur_length", 0.002).expect("length");
        m.set("force_direction", force.normalize().to_array()).expect("force");
        m.set("force_scale", force.length()).expect("force scale");
        m.set_feature("strand_highlight", if on { "on" } else { "off" }).expect("feature");
        let mut s = Scene::new(Camera::ortho_front());
        s.environment = Environment::off();
        s.main_light = DirectionalLight { direction: light.normalize(), color: Vec3::ONE };
        s.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
        Renderer::new(gpu).expect("renderer").render(lib, &s, SIZE, SIZE).expect("render")
    };
    let (on, off) = (draw(true), draw(false));
    let rgba = on.rgba.iter().zip(&off.rgba).map(|(a, b)| std::array::from_fn(|c| a[c] - b[c])).collect();
    Image { width: SIZE, height: SIZE, rgba }
}

/// fur.toml's strand highlight at normal `n` (= the shell's normal, the view +Z), with its
/// defaults, composited over the 4 shells as the fade blend does: each shell's 5 layers
/// composited inner to outer into its alpha and mean layer, the highlight at that layer times
/// the alpha, times the transmittance of the shells drawn over it.
fn strand_highlight_model(n: Vec3, light: Vec3, force: Vec3) -> f32 {
    let (l, v) = (light.normalize(), Vec3::Z);
    let h = (l + v).normalize();
    let lobe = |t: Vec3, exponent: f32| {
        let th = t.dot(h);
        // smoothstep(-1, 0, th)
        let s = (th + 1.0).clamp(0.0, 1.0);
        let smooth = s * s * (3.0 - 2.0 * s);
        smooth * (1.0 - th * th).max(0.0).sqrt().powf(exponent)
    };
    let (shells, sub_layers) = (4, 5);
    let edge_fade = 0.4;
    let layer_alpha = |k: f32| (1.0 - k * k + v.dot(n) - edge_fade).clamp(0.0, 1.0);
    // A shell's composite alpha and alpha-weighted mean layer (its layers 1 / 20 apart).
    let shell = |top: f32| {
        let (mut alpha, mut layer) = (0.0, 0.0);
        for k in (0..sub_layers).rev() {
            let hk = top - k as f32 / (shells * sub_layers) as f32;
            let a = layer_alpha(hk);
            alpha = a + alpha * (1.0 - a);
            layer = hk * a + layer * (1.0 - a);
        }
        (alpha, layer / f32::max(alpha, 1e-6))
    };
    let mut total = 0.0;
    for i in 0..shells {
        let (alpha, layer) = shell((i + 1) as f32 / shells as f32);
        let t = (n + 2.0 * layer * (force - n * force.length().min(1.0))).normalize();
        let primary = lobe((t + n * 0.0).normalize(), 80.0);
        let secondary = lobe((t + n * 0.3).normalize(), 20.0);
        let wrap = (0.25 + 0.75 * n.dot(l)).clamp(0.0, 1.0);
        let highlight = (0.5 * primary + 0.5 * secondary) * wrap * layer;
        let over: f32 = (i + 1..shells).map(|j| 1.0 - shell((j + 1) as f32 / shells as f32).0).product();
        total += highlight * alpha * over;
    }
    total
}

#[test]
fn fur_strand_highlight_follows_kajiya_kay_and_moves_with_the_light() {
    let gpu = common::gpu();
    let lib = common::library();
    let force = Vec3::new(0.0, -0.6, 0.0);
    let mut centroids = Vec::new();
    for light in [Vec3::new(-0.7, 0.2, 0.7), Vec3::new(0.7, 0.2, 0.7)] {
        let img = strand_highlight(&gpu, &lib, light, force);
        let pixels = sphere_pixels(0.9);
        let model: Vec<f32> = pixels.iter().map(|&(_, _, n)| strand_highlight_model(n, light, force)).collect();
        let peak = model.iter().cloned().fold(0.0, f32::max);
        assert!(peak > 0.05, "the model predicts a visible highlight ({peak})");
        let (mut got_x, mut want_x, mut got_w, mut want_w) = (0.0, 0.0, 0.0, 0.0);
        for (&(x, y, n), &want) in pixels.iter().zip(&model) {
            let got = img.pixel(x, y)[1];
            // Per pixel, to 3% of the peak (the mesh's normals are interpolated; measured: 1%).
            assert!((got - want).abs() < 0.03 * peak, "light {light}, normal {n}: highlight {got}, model {want}");
            got_x += got.max(0.0) * n.x;
            got_w += got.max(0.0);
            want_x += want * n.x;
            want_w += want;
        }
        let (got_c, want_c) = (got_x / got_w, want_x / want_w);
        let worst =
            pixels.iter().zip(&model).map(|(&(x, y, _), &w)| (img.pixel(x, y)[1] - w).abs()).fold(0.0, f32::max);
        eprintln!(
            "light {light}: peak {peak:.4}, largest difference {worst:.4}, centre x {got_c:.3} (model {want_c:.3})"
        );
        assert!((got_c - want_c).abs() < 0.02, "light {light}: highlight centre x {got_c}, model {want_c}");
        centroids.push(got_c);
    }
    // Light from the left, then from the right: the highlight crosses over with it.
    assert!(centroids[0] < -0.1 && centroids[1] > 0.1, "highlight centres {centroids:?}");
}

/// fur.toml's `pcg2d`, on the CPU (u32 arithmetic wraps, as WGSL's does).
fn pcg2d(x: u32, y: u32) -> (u32, u32) {
    let m = 1_664_525u32;
    let (mut a, mut b) = (x.wrapping_mul(m).wrapping_add(1_013_904_223), y.wrapping_mul(m).wrapping_add(1_013_904_223));
    for _ in 0..2 {
        a = a.wrapping_add(b.wrapping_mul(m));
        b = b.wrapping_add(a.wrapping_mul(m));
        a ^= a >> 16;
        b ^= b >> 16;
    }
    (a, b)
}

/// Fur on the ortho plane seen head-on, magnified (2 pixels per layer-map cell, so neither
/// mipmaps nor the procedural noise's lack of them matter), the layer map `layer` or none.
fn fur_plane(gpu: &Gpu, lib: &Library, layer: Option<Texture>) -> Image {
    let mut m = lib.instance("fur").expect("fur");
    m.set("layer_tiling", 0.5).expect("tiling");
    m.set("fur_length", 0.002).expect("length");
    m.set("edge_fade", 0.0).expect("edge fade");
    if let Some(t) = layer {
        m.set_texture("layer_map", t).expect("layer map");
    }
    let mut s = Scene::new(Camera::ortho_front());
    s.environment = Environment::off();
    s.add(Arc::new(Mesh::plane(4)), m);
    Renderer::new(gpu).expect("renderer").render(lib, &s, 128, 128).expect("render")
}

#[test]
fn fur_without_a_layer_map_grows_the_documented_procedural_noise() {
    let gpu = common::gpu();
    let lib = common::library();
    // The documented procedural map as a texture: 128 x 128 cells of pcg2d white noise (24
    // high bits), texel (x, y) = cell (x, y), linear filter, repeat.
    let noise = |swap: bool| {
        let mut rgba = Vec::new();
        for y in 0..128u32 {
            for x in 0..128u32 {
                let (a, b) = if swap { (y, x) } else { (x, y) };
                let n = (pcg2d(a, b).0 >> 8) as f32 / 16_777_215.0;
                rgba.extend([(n * 255.0).round() as u8, 0, 0, 255]);
            }
        }
        Texture::from_pixels(&gpu, &Pixels { width: 128, height: 128, rgba }, ColorSpace::Linear, "noise")
            .expect("noise")
    };
    let procedural = fur_plane(&gpu, &lib, None);
    let differing = |other: &Image| {
        let far = procedural.rgba.iter().zip(&other.rgba).filter(|(a, b)| (0..3).any(|c| (a[c] - b[c]).abs() > 0.05));
        far.count() as f32 / procedural.rgba.len() as f32
    };
    let same = differing(&fur_plane(&gpu, &lib, Some(noise(false))));
    let other = differing(&fur_plane(&gpu, &lib, Some(noise(true))));
    // Measured: 0% (the 8-bit texels round to the same side of each shell's threshold) and 55%.
    assert!(same < 0.02, "the procedural map is the documented noise: {:.1}% of pixels differ", same * 100.0);
    assert!(other > 0.10, "another noise must differ ({:.1}%), or this test proves nothing", other * 100.0);
}
