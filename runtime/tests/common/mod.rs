//! Shared by the render tests: the bundled materials compiled once into a temp dir.
#![allow(dead_code)] // each test crate uses its own part

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use weft_runtime::{Gpu, Image, Library};

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every bundled material with its default variant filter, WGSL only.
pub fn library_dir() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().expect("temp dir");
        let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
        weft_compiler::library::build_dir(&root().join("materials"), &dir.path().join("lib"), &options)
            .unwrap_or_else(|f| panic!("bundled materials must build:\n{}", f.render()));
        dir
    })
    .path()
}

pub fn library() -> Library {
    Library::open(library_dir().join("lib")).expect("library opens")
}

/// Lavapipe is installed by .ci/run: no adapter is a failure, not a skip.
pub fn gpu() -> Gpu {
    Gpu::new().unwrap_or_else(|e| panic!("{e}"))
}

/// The largest mean ꟻLIP a reference comparison accepts: below a change one notices at a
/// glance (`flip_sees_a_visible_change` measures a bar across a sixth of the sphere picture,
/// 10% darker, at 0.053, and 60% darker at 0.158).
pub const FLIP_MEAN_LIMIT: f32 = 0.02;

/// ꟻLIP between two display images (sRGB, 8 bits per channel as PNG holds them; alpha left
/// out), at its default 67 pixels per degree (a 0.7 m view of a 4K 24-inch screen): 0 is
/// identical, 1 the largest difference.
pub struct Flip {
    pub mean: f32,
    /// The 99th percentile of the per-pixel error: how bad the worst visible spot is.
    pub p99: f32,
    pub max: f32,
}

impl Flip {
    pub fn between(reference: &Image, test: &Image) -> Flip {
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

/// A picture against its reference (both display images read back as numbers): the mean
/// and largest per-channel difference, and ꟻLIP.
pub struct Comparison {
    pub mean: f64,
    pub worst: f32,
    pub flip: Flip,
}

/// The per-pixel limits of a reference comparison (mean 0.004, worst 0.15 of full scale) and
/// [`FLIP_MEAN_LIMIT`].
impl Comparison {
    pub fn passes(&self) -> bool {
        self.mean < 0.004 && self.worst < 0.15 && self.flip.mean < FLIP_MEAN_LIMIT
    }
}

impl std::fmt::Display for Comparison {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "mean difference {:.5}, worst {:.3} (limits 0.004, 0.15); {} (limit: mean {FLIP_MEAN_LIMIT})",
            self.mean, self.worst, self.flip
        )
    }
}

/// Compares two images of the same size.
pub fn compare_images(want: &Image, got: &Image) -> Comparison {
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
    Comparison { mean, worst, flip: Flip::between(want, got) }
}

/// One job of a `tests/gl_draw.py` packet: the scene's uniform bytes as weft-runtime uploads
/// them (`Renderer::uniform_bytes`) and the material block, written into `dir` under `name`,
/// for the variant `key` of `material`, drawn at `size` squared. The mesh is the packet's
/// `vertices.bin` and `indices.bin`.
#[allow(clippy::too_many_arguments)]
pub fn gl_job(
    dir: &Path,
    renderer: &mut weft_runtime::Renderer,
    lib: &Library,
    scene: &weft_runtime::Scene,
    name: &str,
    key: &str,
    block: &[u8],
    size: u32,
) -> serde_json::Value {
    let bytes = renderer.uniform_bytes(lib, scene, size, size).expect("uniform bytes");
    let write = |file: String, data: &[u8]| {
        std::fs::write(dir.join(&file), data).expect("write");
        file
    };
    let draws: Vec<_> = bytes
        .draws
        .iter()
        .enumerate()
        .map(|(i, d)| serde_json::json!({ "pass": d.pass, "instances": d.instances, "bytes": write(format!("{name}.draw{i}.bin"), &d.bytes) }))
        .collect();
    serde_json::json!({
        "name": name, "material": name, "key": key, "size": size,
        "vertices": "vertices.bin", "indices": "indices.bin",
        "frame": write(format!("{name}.frame.bin"), &bytes.frame),
        "block": write(format!("{name}.block.bin"), block),
        "draws": draws,
    })
}
