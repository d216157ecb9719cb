//! Example: materials compiled by `build.rs`, the whole library embedded in the binary, and
//! materials filled through generated structs instead of string names.

// MANIFEST, FILES and one module per material with its `Params` struct.
include!(concat!(env!("WEFT_OUT_DIR"), "/materials.rs"));

use std::sync::Arc;
use weft_runtime::{Camera, Gpu, Library, Mesh, Renderer, Scene};

/// The embedded library.
pub fn library() -> weft_runtime::Result<Library> {
    Library::embedded(MANIFEST, FILES)
}

fn main() -> weft_runtime::Result<()> {
    let lib = library()?;
    for name in lib.material_names() {
        println!("{name}: {} variants", lib.material(name)?.variants.len());
    }
    let gpu = Gpu::new()?;
    let mut m = lib.instance(standard::NAME)?;
    m.set_params(&standard::Params { color: [0.9, 0.3, 0.2, 1.0], smoothness: 0.8, ..Default::default() })?;
    let mut scene = Scene::new(Camera::perspective_default());
    scene.add(Arc::new(Mesh::uv_sphere(128, 64)), m);
    let image = Renderer::new(&gpu)?.render(&lib, &scene, 256, 256)?;
    weft_runtime::render::write_png(&image, scene.aov, std::path::Path::new("build-example.png"))?;
    println!("wrote build-example.png");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use weft_runtime::Aov;

    #[test]
    fn generated_params_match_the_manifest_defaults() {
        let lib = library().expect("embedded library");
        let m = lib.instance(standard::NAME).expect("standard");
        assert_eq!(bytemuck::bytes_of(&standard::Params::default()), m.block_bytes());
        assert!(
            standard::VARIANTS.contains(&"alpha_mode=opaque,normal_map=off,metallic_map=off,emission=off,detail=off")
        );
    }

    #[test]
    fn typed_params_render_from_the_embedded_library() {
        let gpu = Gpu::new().unwrap_or_else(|e| panic!("{e}"));
        let lib = library().expect("embedded library");
        let mut m = lib.instance(standard::NAME).expect("standard");
        m.set_params(&standard::Params { color: [0.2, 0.6, 0.9, 1.0], ..Default::default() }).expect("in range");
        let mut scene = Scene::new(Camera::ortho_front());
        scene.aov = Aov::Albedo;
        scene.add(Arc::new(Mesh::uv_sphere(64, 32)), m);
        let img = Renderer::new(&gpu).expect("renderer").render(&lib, &scene, 32, 32).expect("render");
        let p = img.pixel(16, 16);
        for (c, want) in [0.2, 0.6, 0.9].iter().enumerate() {
            assert!((p[c] - want).abs() < 0.01, "channel {c}: {} vs {want}", p[c]);
        }
    }

    #[test]
    fn out_of_range_typed_params_are_refused() {
        let lib = library().expect("embedded library");
        let mut m = lib.instance(standard::NAME).expect("standard");
        let before = m.block_bytes().to_vec();
        assert!(m.set_params(&standard::Params { smoothness: 2.0, ..Default::default() }).is_err());
        assert_eq!(m.block_bytes(), &before[..]);
    }
}
