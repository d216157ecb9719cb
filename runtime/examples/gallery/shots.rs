//! The README gallery's pictures as scenes: every bundled material on the sphere and on the
//! cloth in front of a checkered backdrop (so sheer fabric and sparkle read), and the seed
//! manual's comparisons. Shared by the gallery example, which writes `docs/gallery/`, and by
//! `runtime/tests/gallery.rs`, which checks every picture against those files.

use glam::{Mat4, Vec3};
use std::sync::Arc;
use weft_runtime::*;

/// Side of every gallery picture, in pixels.
pub const SIZE: u32 = 256;

/// One picture: its file name (without `.png`) and what it shows.
pub struct Shot {
    pub name: String,
    pub scene: Scene,
}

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

struct Gallery {
    sphere: Arc<Mesh>,
    cloth: Arc<Mesh>,
    backdrop: Arc<Mesh>,
    /// A matte mid and dark grey checker, behind every subject.
    checker: MaterialInstance,
    shots: Vec<Shot>,
}

impl Gallery {
    /// The subject in front of the backdrop, lit by `Scene::new`'s key light and the sky.
    fn scene(&self, m: MaterialInstance, cloth: bool) -> Scene {
        let mut scene = Scene::new(Camera::perspective_default());
        scene.add(self.backdrop.clone(), self.checker.clone()).transform =
            Mat4::from_translation(Vec3::new(0.0, 0.0, -1.8)) * Mat4::from_scale(Vec3::splat(2.6));
        scene.add(if cloth { self.cloth.clone() } else { self.sphere.clone() }, m);
        scene
    }

    fn shot(&mut self, name: &str, m: MaterialInstance, cloth: bool) {
        let scene = self.scene(m, cloth);
        self.shots.push(Shot { name: name.to_string(), scene });
    }

    fn both(&mut self, name: &str, m: MaterialInstance) {
        self.shot(&format!("{name}-sphere"), m.clone(), false);
        self.shot(&format!("{name}-cloth"), m, true);
    }
}

/// Every gallery picture, in README order. Textures are procedural, uploaded to `gpu`.
pub fn shots(gpu: &Gpu, lib: &Library) -> Result<Vec<Shot>> {
    let checker_map = texture(gpu, 64, ColorSpace::Srgb, |u, v, _, _| {
        let on = (((u * 8.0).floor() + (v * 8.0).floor()) as u32).is_multiple_of(2);
        let c = if on { 0.5 } else { 0.16 };
        [c, c, c, 1.0]
    })?;
    let mut checker = lib.instance("standard")?;
    checker.set("smoothness", 0.1)?;
    checker.set_texture("albedo_map", checker_map)?;
    let mut g = Gallery {
        sphere: Arc::new(Mesh::uv_sphere(128, 64)),
        cloth: Arc::new(Mesh::cloth(96)),
        backdrop: Arc::new(Mesh::plane(1)),
        checker,
        shots: Vec::new(),
    };
    let noise = texture(gpu, 128, ColorSpace::Linear, |_, _, x, y| {
        let n = hash(x, y, 1);
        [n, n, n, 1.0]
    })?;
    // Two film layers, smooth and periodic across the sphere's u = 0 / 1 seam: bands in R,
    // rings in G. (A sawtooth map, fract(6 u), showed its jumps from 1 to 0 as lines.)
    let offsets = texture(gpu, 256, ColorSpace::Linear, |u, v, _, _| {
        let tau = 2.0 * std::f32::consts::PI;
        let r = 0.5 + 0.5 * (u * 6.0 * tau).sin();
        let ring = ((u - 0.5).powi(2) + (v - 0.5).powi(2)).sqrt();
        let g = 0.5 + 0.5 * (ring * 8.0 * tau).cos();
        [r, g, 0.0, 1.0]
    })?;
    let weave = texture(gpu, 64, ColorSpace::Linear, |u, v, _, _| {
        let x = (u * 2.0 * std::f32::consts::PI).sin() * 0.35;
        let y = (v * 2.0 * std::f32::consts::PI).sin() * 0.35;
        [x * 0.5 + 0.5, y * 0.5 + 0.5, 1.0, 1.0]
    })?;
    let height = texture(gpu, 64, ColorSpace::Linear, |u, v, _, _| {
        let h = 0.35 + 0.65 * ((u * 12.0).sin() * (v * 6.0).sin() * 0.5 + 0.5);
        [h, h, h, 1.0]
    })?;
    let swirl = texture(gpu, 64, ColorSpace::Linear, |u, v, _, _| {
        let a = (u + v) * 12.0;
        [a.cos() * 0.5 + 0.5, 0.5, a.sin() * 0.5 + 0.5, 1.0]
    })?;

    // Standard.
    let mut m = lib.instance("standard")?;
    m.set("color", [0.8, 0.12, 0.08, 1.0])?;
    m.set("smoothness", 0.75)?;
    g.both("standard", m);

    // Gauze: denier 1 vs 200, and the weave in the detail slot with noise at denier 1.5 (alpha
    // = sin(theta)^denier: a sheer fabric facing the camera is nearly clear at higher denier).
    let gauze = |denier: f32| -> Result<MaterialInstance> {
        let mut m = lib.instance("gauze")?;
        m.set("color", [0.85, 0.25, 0.35, 1.0])?;
        m.set("smoothness", 0.6)?;
        m.set("denier", denier)?;
        m.set("scatter_color", [1.0, 0.7, 0.8, 1.0])?;
        Ok(m)
    };
    let mut m = gauze(1.5)?;
    m.set_texture("noise_map", noise.clone())?;
    m.set_features(&[("normal_map", "on"), ("detail", "on")])?;
    m.set_texture("detail_normal_map", weave)?;
    g.both("gauze", m);
    g.shot("gauze-denier-1", gauze(1.0)?, false);
    g.shot("gauze-denier-200", gauze(200.0)?, false);

    // Laser: offset map off/on, cos vs sin, aniso colour off/on, thin film.
    let laser = || -> Result<MaterialInstance> {
        let mut m = lib.instance("laser")?;
        m.set("light_span", 1.5)?;
        m.set("saturation", 0.9)?;
        Ok(m)
    };
    g.both("laser", laser()?);
    let mut m = laser()?;
    m.set_texture("offset_map", offsets)?;
    g.shot("laser-offset-map-on", m, false);
    g.shot("laser-offset-map-off", laser()?, false);
    let mut m = laser()?;
    m.set_feature("curve", "sin")?;
    g.shot("laser-curve-sin", m, false);
    g.shot("laser-curve-cos", laser()?, false);
    let mut m = laser()?;
    m.set_feature("aniso_color", "value")?;
    m.set("color_dir", 90.0)?;
    g.shot("laser-aniso-on", m, false);
    let mut m = laser()?;
    m.set_feature("control", "thin_film")?;
    m.set("color", [0.08, 0.08, 0.1, 1.0])?;
    m.set("thickness_max", 550.0)?;
    g.shot("laser-thin-film", m, false);

    // Glitter. On the cloth, larger, fewer, brighter flakes than the default, which at 256
    // pixels are smaller than one there and average into a sheen; so single flakes flash.
    let mut m = lib.instance("glitter")?;
    m.set("color", [0.05, 0.02, 0.1, 1.0])?;
    m.set("hue_jitter", 0.25)?;
    g.shot("glitter-sphere", m.clone(), false);
    let mut cloth = m.clone();
    cloth.set("flake_density", 60.0)?;
    cloth.set("flake_size", 0.8)?;
    cloth.set("flake_intensity", 3.0)?;
    g.shot("glitter-cloth", cloth, true);
    m.set_feature("model", "glinty")?;
    g.shot("glitter-glinty", m, false);

    // Satin.
    let mut m = lib.instance("satin")?;
    m.set("color", [0.55, 0.04, 0.12, 1.0])?;
    m.set_feature("sheen", "on")?;
    g.both("satin", m);

    // Fur: plain, with force, with force and height maps.
    let fur = || -> Result<MaterialInstance> {
        let mut m = lib.instance("fur")?;
        m.set("color", [0.55, 0.36, 0.2, 1.0])?;
        m.set("fur_length", 0.2)?;
        m.set("layer_tiling", 6.0)?;
        m.set("force_scale", 0.0)?;
        m.set_texture("layer_map", noise.clone())?;
        Ok(m)
    };
    g.both("fur", fur()?);
    let mut m = fur()?;
    m.set("force_scale", 0.6)?;
    m.set("force_direction", [0.3, -1.0, 0.0])?;
    g.shot("fur-force", m.clone(), false);
    m.set_texture("force_map", swirl)?;
    m.set_texture("height_map", height)?;
    g.shot("fur-force-height-maps", m, false);
    // The strand highlight (ours; off by default): combed fur, lit from the upper left.
    let mut m = fur()?;
    m.set("force_scale", 0.5)?;
    m.set_feature("strand_highlight", "on")?;
    g.both("fur-strand-highlight", m);
    Ok(g.shots)
}
