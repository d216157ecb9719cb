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
    let gpu = common::gpu();
    let mut s = Scene::new(Camera::ortho_front());
    s.aov = aov;
    s.add(Arc::new(Mesh::uv_sphere(192, 96)), m);
    Renderer::new(&gpu).expect("renderer").render(lib, &s, SIZE, SIZE).expect("render")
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
