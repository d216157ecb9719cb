//! Mesa's desktop OpenGL draws every bundled material as weft-runtime draws it. For each
//! material's default variant, weft-runtime renders the ortho unit sphere on lavapipe and
//! gives the uniform bytes it uploaded (`Renderer::uniform_bytes`); `tests/gl_draw.py`
//! draws the same mesh with the same bytes in desktop GL 4.5 (llvmpipe, through EGL) from
//! the golden library's GLSL 450 files and the manifest alone (vertex layout, binding
//! points, units, fallbacks, sampler states, pass states, the GL front face); the two
//! pictures must agree. Unbound textures sample their fallbacks in both.

mod common;

use glam::Vec3;
use serde_json::json;
use std::sync::Arc;
use weft_runtime::*;

const SIZE: u32 = 64;

#[test]
fn desktop_gl_draws_what_weft_runtime_draws() {
    let gpu = common::gpu();
    let lib = Library::open(common::root().join("shaders-out")).expect("the golden library");
    let dir = tempfile::tempdir().expect("tmp");
    let mesh = Arc::new(Mesh::uv_sphere(96, 48));
    std::fs::write(dir.path().join("vertices.bin"), bytemuck::cast_slice(&mesh.vertices)).expect("write");
    std::fs::write(dir.path().join("indices.bin"), bytemuck::cast_slice(&mesh.indices)).expect("write");
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let mut jobs = Vec::new();
    let mut references = Vec::new();
    for name in lib.material_names().into_iter().map(str::to_string).collect::<Vec<_>>() {
        let m = lib.instance(&name).expect("instance");
        let key = m.variant_key();
        let block = m.block_bytes().to_vec();
        let mut scene = Scene::new(Camera::ortho_front());
        scene.environment = Environment::off();
        scene.ambient = Vec3::splat(0.2);
        scene.add(mesh.clone(), m);
        jobs.push(common::gl_job(dir.path(), &mut renderer, &lib, &scene, &name, &key, &block, SIZE));
        let image = renderer.render(&lib, &scene, SIZE, SIZE).expect("render");
        references.push((name, image));
    }
    let packet = json!({ "library": common::root().join("shaders-out"), "jobs": jobs });
    std::fs::write(dir.path().join("packet.json"), packet.to_string()).expect("write");
    let out = std::process::Command::new("python3")
        .arg(common::root().join("tests/gl_draw.py"))
        .arg(dir.path())
        .output()
        .expect("python3 runs");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "desktop GL failed (or PyOpenGL/EGL is missing):\n{text}");
    for (name, want) in references {
        let raw = std::fs::read(dir.path().join(format!("{name}.gl.f32"))).expect("GL's picture");
        let got: &[f32] = bytemuck::cast_slice(&raw);
        let (mut sum, mut off, mut covered) = (0.0f64, 0usize, 0usize);
        for (i, w) in want.rgba.iter().enumerate() {
            let g = &got[4 * i..4 * i + 4];
            let d = (0..4).map(|c| (w[c].clamp(0.0, 4.0) - g[c].clamp(0.0, 4.0)).abs()).fold(0.0f32, f32::max);
            sum += d as f64;
            off += usize::from(d > 0.05);
            covered += usize::from(w[3] > 0.0 || g[3] > 0.0);
        }
        let n = want.rgba.len();
        let mean = sum / n as f64;
        assert!(covered > n / 2, "{name}: GL drew {covered} of {n} pixels");
        assert!(
            mean < 0.005 && off * 100 < n,
            "{name}: mean |d| {mean:.4}, {off} of {n} pixels off by more than 0.05\n{text}"
        );
        println!("{name}: mean |d| {mean:.5}, {off} of {n} pixels off by more than 0.05");
    }
}
