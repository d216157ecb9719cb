//! What to render: cameras, lights, an environment, objects.

use crate::environment::EnvironmentMap;
use crate::library::MaterialInstance;
use crate::mesh::Mesh;
use glam::{Mat4, Vec3};
use std::sync::Arc;

/// A camera. Clip space follows wgpu (depth 0..1).
#[derive(Clone, Copy, Debug)]
pub enum Camera {
    Perspective {
        eye: Vec3,
        target: Vec3,
        up: Vec3,
        fov_y_degrees: f32,
        near: f32,
        far: f32,
    },
    /// Looks from `eye` at `target`; `half_height` world units from the centre to the top
    /// edge (and `half_height` x aspect to the right edge, or exactly `half_height` when
    /// `square` is set).
    Orthographic {
        eye: Vec3,
        target: Vec3,
        up: Vec3,
        half_height: f32,
        square: bool,
    },
}

impl Camera {
    /// The documented test camera: from +Z toward the origin along -Z, +Y up, world x, y
    /// in [-1, 1] mapped exactly onto the image (x right, y up) whatever its aspect.
    pub fn ortho_front() -> Camera {
        Camera::Orthographic {
            eye: Vec3::new(0.0, 0.0, 5.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
            half_height: 1.0,
            square: true,
        }
    }

    /// A three-quarter view of the unit sphere.
    pub fn perspective_default() -> Camera {
        Camera::Perspective {
            eye: Vec3::new(0.0, 0.4, 3.2),
            target: Vec3::ZERO,
            up: Vec3::Y,
            fov_y_degrees: 40.0,
            near: 0.05,
            far: 50.0,
        }
    }

    pub fn eye(&self) -> Vec3 {
        match *self {
            Camera::Perspective { eye, .. } | Camera::Orthographic { eye, .. } => eye,
        }
    }

    /// Unit vector the camera looks along.
    pub fn direction(&self) -> Vec3 {
        match *self {
            Camera::Perspective { eye, target, .. } | Camera::Orthographic { eye, target, .. } => {
                (target - eye).normalize_or(-Vec3::Z)
            }
        }
    }

    pub fn is_orthographic(&self) -> bool {
        matches!(self, Camera::Orthographic { .. })
    }

    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        match *self {
            Camera::Perspective { eye, target, up, fov_y_degrees, near, far } => {
                Mat4::perspective_rh(fov_y_degrees.to_radians(), aspect, near, far) * Mat4::look_at_rh(eye, target, up)
            }
            Camera::Orthographic { eye, target, up, half_height, square } => {
                let hw = if square { half_height } else { half_height * aspect };
                let dist = (target - eye).length();
                Mat4::orthographic_rh(-hw, hw, -half_height, half_height, 0.01, dist * 2.0 + 10.0)
                    * Mat4::look_at_rh(eye, target, up)
            }
        }
    }
}

/// A directional light: `direction` points from the surface toward the light.
#[derive(Clone, Copy, Debug)]
pub struct DirectionalLight {
    pub direction: Vec3,
    /// Linear RGB radiance scale (colour x intensity).
    pub color: Vec3,
}

#[derive(Clone, Copy, Debug)]
pub struct PointLight {
    pub position: Vec3,
    pub color: Vec3,
    /// Distance at which the light fades to zero.
    pub range: f32,
}

/// The environment: a distant radiance map (the procedural sky, or an HDR file), which the
/// renderer prefilters by roughness for reflections and projects onto spherical harmonics
/// for diffuse ambient (`FrameUniforms.ambient_sh`, Unity's `ShadeSH9`).
#[derive(Clone, Debug)]
pub struct Environment {
    /// Multiplier of reflections; 0 turns them off.
    pub intensity: f32,
    /// Multiplier of the diffuse ambient taken from the map (Unity's environment lighting
    /// intensity); 0 leaves only [`Scene::ambient`].
    pub ambient: f32,
    /// The map; `None` is the procedural sky ([`crate::environment::sky`]). A renderer
    /// prefilters a map once and reuses it while the same `Arc` is drawn.
    pub map: Option<Arc<EnvironmentMap>>,
}

impl Environment {
    /// The procedural sky, reflections and ambient at 1.
    pub fn sky() -> Environment {
        Environment { intensity: 1.0, ambient: 1.0, map: None }
    }

    /// No environment light at all: neither reflections nor ambient from a map.
    pub fn off() -> Environment {
        Environment { intensity: 0.0, ambient: 0.0, map: None }
    }

    /// An equirectangular HDR map read from `path` (`.hdr` or `.exr`; see
    /// [`EnvironmentMap::from_file`]), reflections and ambient at 1.
    pub fn from_file(path: impl AsRef<std::path::Path>) -> crate::Result<Environment> {
        Ok(Environment::from_map(EnvironmentMap::from_file(path)?))
    }

    /// `map`, reflections and ambient at 1.
    pub fn from_map(map: EnvironmentMap) -> Environment {
        Environment { intensity: 1.0, ambient: 1.0, map: Some(Arc::new(map)) }
    }
}

/// An object: a mesh, its material and its object-to-world transform.
#[derive(Clone)]
pub struct Object {
    pub mesh: Arc<Mesh>,
    pub material: MaterialInstance,
    pub transform: Mat4,
    /// Shells drawn by a shell pass (overrides the pass's instance count when set).
    pub shells: Option<u32>,
}

/// What the fragment stage writes (`FrameUniforms.debug_output`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Aov {
    /// Lit colour (HDR, linear; tone-mapped when written as PNG).
    #[default]
    Beauty,
    /// Final alpha.
    Alpha,
    /// Final albedo after the material's modulation, linear.
    Albedo,
    /// World normal * 0.5 + 0.5.
    Normal,
}

impl Aov {
    /// Every output, beauty first.
    pub const ALL: [Aov; 4] = [Aov::Beauty, Aov::Alpha, Aov::Albedo, Aov::Normal];

    /// Its name on the command line and as an EXR layer.
    pub fn name(self) -> &'static str {
        match self {
            Aov::Beauty => "beauty",
            Aov::Alpha => "alpha",
            Aov::Albedo => "albedo",
            Aov::Normal => "normal",
        }
    }

    /// The value of `FrameUniforms.debug_output` that selects it.
    pub fn code(self) -> u32 {
        match self {
            Aov::Beauty => 0,
            Aov::Alpha => 1,
            Aov::Albedo => 2,
            Aov::Normal => 3,
        }
    }

    /// The output named `s` ([`Aov::name`]).
    pub fn parse(s: &str) -> Option<Aov> {
        Aov::ALL.into_iter().find(|a| a.name() == s)
    }
}

#[derive(Clone)]
pub struct Scene {
    pub camera: Camera,
    pub main_light: DirectionalLight,
    /// At most 4.
    pub point_lights: Vec<PointLight>,
    /// Flat ambient, linear RGB, added to the environment's (Unity's ambient colour; what
    /// multiplies the diffuse colour, irradiance over pi).
    pub ambient: Vec3,
    pub environment: Environment,
    pub objects: Vec<Object>,
    pub aov: Aov,
    /// Seconds, for animated materials.
    pub time: f32,
}

impl Scene {
    /// A lit default: key light from the upper left front, the sky for reflections and
    /// ambient (as Unity's default skybox lighting), no flat ambient.
    pub fn new(camera: Camera) -> Scene {
        Scene {
            camera,
            main_light: DirectionalLight { direction: Vec3::new(-0.4, 0.6, 0.7).normalize(), color: Vec3::splat(1.2) },
            point_lights: Vec::new(),
            ambient: Vec3::ZERO,
            environment: Environment::sky(),
            objects: Vec::new(),
            aov: Aov::Beauty,
            time: 0.0,
        }
    }

    pub fn add(&mut self, mesh: Arc<Mesh>, material: MaterialInstance) -> &mut Object {
        self.objects.push(Object { mesh, material, transform: Mat4::IDENTITY, shells: None });
        let last = self.objects.len() - 1;
        &mut self.objects[last]
    }

    /// Adds the look-development backdrop behind a subject at the origin: a 5.2-unit square
    /// 1.8 units behind it (z = -1.8, facing +z), a matte checker of 8 x 8 squares of sRGB
    /// 0.5 and 0.16 grey, so sheer fabric and sparkle read against something. `standard` is
    /// an instance of the Standard material (`weft:standard`, any library); its albedo map
    /// and smoothness (0.1) are set here.
    pub fn add_backdrop(&mut self, gpu: &crate::Gpu, mut standard: MaterialInstance) -> crate::Result<()> {
        const SIDE: u32 = 64;
        let mut rgba = Vec::with_capacity((SIDE * SIDE * 4) as usize);
        for y in 0..SIDE {
            for x in 0..SIDE {
                let light = (x / (SIDE / 8) + y / (SIDE / 8)).is_multiple_of(2);
                let c = if light { 128 } else { 41 };
                rgba.extend([c, c, c, 255]);
            }
        }
        let pixels = crate::Pixels { width: SIDE, height: SIDE, rgba };
        let checker = crate::Texture::from_pixels(gpu, &pixels, crate::ColorSpace::Srgb, "backdrop checker")?;
        standard.set("smoothness", 0.1)?;
        standard.set_texture("albedo_map", checker)?;
        self.add(Arc::new(Mesh::plane(1)), standard).transform =
            Mat4::from_translation(Vec3::new(0.0, 0.0, -1.8)) * Mat4::from_scale(Vec3::splat(2.6));
        Ok(())
    }
}
