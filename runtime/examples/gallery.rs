//! Renders the README gallery: every bundled material on the sphere and on the cloth, and the
//! seed manual's comparisons. `cargo run --release -p weft-runtime --example gallery`
//! writes `docs/gallery/*.png` (lavapipe when there is no GPU). Textures are procedural.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use weft_runtime::*;

const SIZE: u32 = 256;

fn hash(x: u32, y: u32, seed: u32) -> f32 {
    let mut h = x.wrapping_mul(0x8da6_b343) ^ y.wrapping_mul(0xd816_3841) ^ seed.wrapping_mul(0xcb1a_b31f);
    h ^= h >> 13;
    h = h.wrapping_mul(0x5bd1_e995);
    h ^= h >> 15;
    (h & 0xffff) as f32 / 65535.0
}

fn texture(gpu: &Gpu, size: u32, space: ColorSpace, f: impl Fn(f32, f32, u32, u32) -> [f32; 4]) -> Result<Texture> {
    let mut rgba = Vec::with_capacity((size * size * 4) as usize);
    for y in 0..size {
        for x in 0..size {
            let (u, v) = ((x as f32 + 0.5) / size as f32, (y as f32 + 0.5) / size as f32);
            rgba.extend(f(u, v, x, y).map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8));
        }
    }
    Texture::from_pixels(gpu, &Pixels { width: size, height: size, rgba }, space, "procedural")
}

struct Gallery<'g> {
    gpu: &'g Gpu,
    lib: Library,
    renderer: Renderer<'g>,
    out: PathBuf,
    sphere: Arc<Mesh>,
    cloth: Arc<Mesh>,
}

impl Gallery<'_> {
    fn shot(&mut self, name: &str, m: MaterialInstance, cloth: bool) -> Result<()> {
        let mut scene = Scene::new(Camera::perspective_default());
        let mesh = if cloth { self.cloth.clone() } else { self.sphere.clone() };
        scene.add(mesh, m);
        let img = self.renderer.render(&self.lib, &scene, SIZE, SIZE)?;
        let path = self.out.join(format!("{name}.png"));
        weft_runtime::render::write_png(&img, Aov::Beauty, &path)?;
        println!("{}", path.display());
        Ok(())
    }

    fn both(&mut self, name: &str, m: MaterialInstance) -> Result<()> {
        self.shot(&format!("{name}-sphere"), m.clone(), false)?;
        self.shot(&format!("{name}-cloth"), m, true)
    }
}

fn main() -> Result<()> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let tmp = std::env::temp_dir().join(format!("weft-gallery-{}", std::process::id()));
    let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
    if let Err(f) = weft_compiler::library::build_dir(&root.join("materials"), &tmp, &options) {
        eprintln!("{}", f.render());
        std::process::exit(1);
    }
    let gpu = Gpu::new()?;
    let out = root.join("docs/gallery");
    std::fs::create_dir_all(&out).map_err(|e| Error::Io { path: out.clone(), source: e })?;
    let mut g = Gallery {
        gpu: &gpu,
        lib: Library::open(&tmp)?,
        renderer: Renderer::new(&gpu)?,
        out,
        sphere: Arc::new(Mesh::uv_sphere(128, 64)),
        cloth: Arc::new(Mesh::cloth(96)),
    };
    let noise = texture(g.gpu, 128, ColorSpace::Linear, |_, _, x, y| {
        let n = hash(x, y, 1);
        [n, n, n, 1.0]
    })?;
    // Two film layers: bands in R, rings in G.
    let offsets = texture(g.gpu, 256, ColorSpace::Linear, |u, v, _, _| {
        let r = (u * 6.0).fract();
        let g = ((((u - 0.5).powi(2) + (v - 0.5).powi(2)).sqrt()) * 8.0).fract();
        [r, g, 0.0, 1.0]
    })?;
    let weave = texture(g.gpu, 64, ColorSpace::Linear, |u, v, _, _| {
        let x = (u * 2.0 * std::f32::consts::PI).sin() * 0.35;
        let y = (v * 2.0 * std::f32::consts::PI).sin() * 0.35;
        [x * 0.5 + 0.5, y * 0.5 + 0.5, 1.0, 1.0]
    })?;
    let height = texture(g.gpu, 64, ColorSpace::Linear, |u, v, _, _| {
        let h = 0.35 + 0.65 * ((u * 12.0).sin() * (v * 6.0).sin() * 0.5 + 0.5);
        [h, h, h, 1.0]
    })?;
    let swirl = texture(g.gpu, 64, ColorSpace::Linear, |u, v, _, _| {
        let a = (u + v) * 12.0;
        [a.cos() * 0.5 + 0.5, 0.5, a.sin() * 0.5 + 0.5, 1.0]
    })?;

    // Standard.
    let mut m = g.lib.instance("standard")?;
    m.set("color", [0.8, 0.12, 0.08, 1.0])?;
    m.set("smoothness", 0.75)?;
    g.both("standard", m)?;

    // Gauze: denier 1 vs 200, and the weave in the detail slot with noise.
    let gauze = |g: &Gallery, denier: f32| -> Result<MaterialInstance> {
        let mut m = g.lib.instance("gauze")?;
        m.set("color", [0.85, 0.25, 0.35, 1.0])?;
        m.set("smoothness", 0.6)?;
        m.set("denier", denier)?;
        m.set("scatter_color", [1.0, 0.7, 0.8, 1.0])?;
        Ok(m)
    };
    let mut m = gauze(&g, 8.0)?;
    m.set_texture("noise_map", noise.clone())?;
    m.set_features(&[("normal_map", "on"), ("detail", "on")])?;
    m.set_texture("detail_normal_map", weave)?;
    g.both("gauze", m)?;
    let m = gauze(&g, 1.0)?;
    g.shot("gauze-denier-1", m, false)?;
    let m = gauze(&g, 200.0)?;
    g.shot("gauze-denier-200", m, false)?;

    // Laser: offset map off/on, cos vs sin, aniso colour off/on, thin film.
    let laser = |g: &Gallery| -> Result<MaterialInstance> {
        let mut m = g.lib.instance("laser")?;
        m.set("light_span", 1.5)?;
        m.set("saturation", 0.9)?;
        Ok(m)
    };
    g.both("laser", laser(&g)?)?;
    let mut m = laser(&g)?;
    m.set_texture("offset_map", offsets)?;
    g.shot("laser-offset-map-on", m, false)?;
    g.shot("laser-offset-map-off", laser(&g)?, false)?;
    let mut m = laser(&g)?;
    m.set_feature("curve", "sin")?;
    g.shot("laser-curve-sin", m, false)?;
    g.shot("laser-curve-cos", laser(&g)?, false)?;
    let mut m = laser(&g)?;
    m.set_feature("aniso_color", "value")?;
    m.set("color_dir", 90.0)?;
    g.shot("laser-aniso-on", m, false)?;
    let mut m = laser(&g)?;
    m.set_feature("control", "thin_film")?;
    m.set("color", [0.08, 0.08, 0.1, 1.0])?;
    m.set("thickness_max", 550.0)?;
    g.shot("laser-thin-film", m, false)?;

    // Glitter.
    let mut m = g.lib.instance("glitter")?;
    m.set("color", [0.05, 0.02, 0.1, 1.0])?;
    m.set("hue_jitter", 0.25)?;
    g.both("glitter", m.clone())?;
    m.set_feature("model", "glinty")?;
    g.shot("glitter-glinty", m, false)?;

    // Satin.
    let mut m = g.lib.instance("satin")?;
    m.set("color", [0.55, 0.04, 0.12, 1.0])?;
    m.set_feature("sheen", "on")?;
    g.both("satin", m)?;

    // Fur: plain, with force, with force and height maps.
    let fur = |g: &Gallery| -> Result<MaterialInstance> {
        let mut m = g.lib.instance("fur")?;
        m.set("color", [0.55, 0.36, 0.2, 1.0])?;
        m.set("fur_length", 0.2)?;
        m.set("layer_tiling", 6.0)?;
        m.set("force_scale", 0.0)?;
        m.set_texture("layer_map", noise.clone())?;
        Ok(m)
    };
    g.both("fur", fur(&g)?)?;
    let mut m = fur(&g)?;
    m.set("force_scale", 0.6)?;
    m.set("force_direction", [0.3, -1.0, 0.0])?;
    g.shot("fur-force", m.clone(), false)?;
    m.set_texture("force_map", swirl)?;
    m.set_texture("height_map", height)?;
    g.shot("fur-force-height-maps", m, false)?;
    let _ = std::fs::remove_dir_all(&tmp);
    Ok(())
}
