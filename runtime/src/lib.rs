//! weft-runtime: loads what `weft build` wrote (or embedded bytes) and renders it with
//! wgpu 30 — headless for tests and `weft render`, or into a window.
//!
//! ```no_run
//! use weft_runtime::*;
//! let gpu = Gpu::new()?;
//! let lib = Library::open("shaders-out")?;
//! let mut m = lib.instance("standard")?;
//! m.set("smoothness", 0.8)?;
//! let mut scene = Scene::new(Camera::perspective_default());
//! scene.add(std::sync::Arc::new(Mesh::uv_sphere(128, 64)), m);
//! let image = Renderer::new(&gpu)?.render(&lib, &scene, 512, 512)?;
//! # Ok::<(), weft_runtime::Error>(())
//! ```
//!
//! Conventions tests rely on: `Camera::ortho_front()` looks from +Z toward the origin along
//! -Z, up is +Y, and maps world x, y in [-1, 1] exactly onto the image (x right, y up);
//! `Mesh::uv_sphere` is the unit sphere at the origin; the background has alpha 0.

pub mod environment;
pub mod error;
pub mod files;
pub mod gltf_material;
pub mod gpu;
mod interchange;
pub mod library;
pub mod lookdev;
pub mod manifest;
pub mod mesh;
pub mod openpbr;
pub mod pipeline_cache;
pub mod prewarm;
pub mod render;
pub mod scene;
pub mod texture;

#[cfg(feature = "compile")]
mod on_demand;
pub use environment::{EnvironmentMap, ShAmbient};
pub use error::{Error, Result};
pub use gltf_material::{load_gltf, GltfScene};
pub use gpu::Gpu;
pub use library::{Library, MaterialInstance, Value};
pub use lookdev::{Orbit, Spin};
pub use mesh::Mesh;
pub use pipeline_cache::ShaderSource;
pub use prewarm::{PrewarmReport, WarmEntry};
pub use render::{display_beauty, tone_map, write_turntable, DrawBytes, DrawStats, Renderer, ShellDraws, UniformBytes};
pub use scene::{Aov, Camera, DirectionalLight, Environment, Object, PointLight, Scene};
pub use texture::{ColorSpace, Image, Pixels, Texture};
