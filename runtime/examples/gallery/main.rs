//! Renders the README gallery (`shots.rs`): `cargo run --release -p weft-runtime --example
//! gallery` writes `docs/gallery/*.png` (lavapipe when there is no GPU), which
//! `runtime/tests/gallery.rs` then checks every picture against.

mod shots;

use std::path::Path;
use weft_runtime::*;

fn main() -> Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let tmp = std::env::temp_dir().join(format!("weft-gallery-{}", std::process::id()));
    let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
    if let Err(f) = weft_compiler::library::build_dir(&root.join("materials"), &tmp, &options) {
        eprintln!("{}", f.render());
        std::process::exit(1);
    }
    let gpu = Gpu::new()?;
    let lib = Library::open(&tmp)?;
    let mut renderer = Renderer::new(&gpu)?;
    let out = root.join("docs/gallery");
    std::fs::create_dir_all(&out).map_err(|e| Error::Io { path: out.clone(), source: e })?;
    for shot in shots::shots(&gpu, &lib)? {
        let img = renderer.render(&lib, &shot.scene, shots::SIZE, shots::SIZE)?;
        let path = out.join(format!("{}.png", shot.name));
        render::write_png(&img, Aov::Beauty, &path)?;
        println!("{}", path.display());
    }
    let _ = std::fs::remove_dir_all(&tmp);
    Ok(())
}
