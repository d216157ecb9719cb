//! The environment the materials are lit by: a distant radiance map, either the procedural
//! sky or an HDR file (`.hdr` Radiance RGBE or `.exr` OpenEXR, equirectangular, linear).
//!
//! The renderer turns it into what the engine interface binds (docs/manifest.md, `engine`):
//! an equirectangular texture prefiltered by roughness for reflections
//! ([`EnvironmentMap::prefiltered`]), and L2 spherical harmonics of its irradiance for
//! diffuse ambient ([`ShAmbient`], the coefficients Unity's `ShadeSH9` evaluates).
//!
//! Directions are world space, +Y up. The equirectangular mapping is the standard library's
//! `equirect_uv`: direction d is at u = atan2(d.x, -d.z) / 2 pi + 0.5, v = acos(d.y) / pi,
//! row 0 at the zenith.

use crate::error::{Error, Result};
use glam::Vec3;
use std::f32::consts::PI;
use std::path::Path;

/// Width of the prefiltered environment texture the renderer binds (its height is half).
/// Mip level m holds perceptual roughness r with r (1.7 - 0.7 r) = m / 6, Unity's mapping.
pub const PREFILTERED_WIDTH: u32 = 256;

/// Largest side of an environment file that is read (wider maps are refused, not resampled).
pub const MAX_ENVIRONMENT_SIDE: u32 = 8192;

/// Largest `.hdr` file read, in bytes.
pub const MAX_HDR_BYTES: u64 = 512 << 20;

/// GGX samples per texel of each prefiltered mip above level 0.
const PREFILTER_SAMPLES: u32 = 96;

/// Grid the procedural sky is projected onto spherical harmonics at (width; height is half).
const SKY_SH_WIDTH: u32 = 512;

/// An equirectangular map of linear RGB radiance (rows from the zenith down, at least 2 x 1
/// texels, every value finite and not negative).
#[derive(Clone, Debug, PartialEq)]
pub struct EnvironmentMap {
    width: u32,
    height: u32,
    texels: Vec<Vec3>,
}

impl EnvironmentMap {
    /// A map from `width` x `height` texels, rows from the zenith down. Negative or
    /// non-finite values are an error (an HDR map holds radiance, which is neither).
    pub fn new(width: u32, height: u32, texels: Vec<Vec3>) -> Result<EnvironmentMap> {
        if width < 2 || height < 1 || width > MAX_ENVIRONMENT_SIDE || height > MAX_ENVIRONMENT_SIDE {
            return Err(Error::Invalid(format!(
                "an environment map of {width}x{height}: it needs 2x1 to {MAX_ENVIRONMENT_SIDE}x{MAX_ENVIRONMENT_SIDE} texels"
            )));
        }
        if texels.len() != (width * height) as usize {
            return Err(Error::Invalid(format!(
                "an environment map of {width}x{height} needs {} texels, {} were given",
                width * height,
                texels.len()
            )));
        }
        if let Some(i) = texels.iter().position(|t| !t.is_finite() || t.min_element() < 0.0) {
            return Err(Error::Invalid(format!(
                "environment texel ({}, {}) is {}: radiance must be finite and not negative",
                i as u32 % width,
                i as u32 / width,
                texels[i]
            )));
        }
        Ok(EnvironmentMap { width, height, texels })
    }

    /// The same radiance `color` in every direction.
    pub fn uniform(color: Vec3) -> Result<EnvironmentMap> {
        EnvironmentMap::new(8, 4, vec![color; 32])
    }

    /// The procedural sky ([`sky`]) sampled at the centres of a `width` x `width / 2` grid.
    pub fn sky(width: u32) -> Result<EnvironmentMap> {
        let height = (width / 2).max(1);
        let texels = grid(width, height).map(sky).collect();
        EnvironmentMap::new(width, height, texels)
    }

    /// A photographic studio, generated (the map shipped as `examples/environments/studio.hdr`
    /// is this at width 256): a large soft box above and in front of the subject (radiance 6),
    /// a warm strip light to the left (8, 6.4, 4.8), a cool rim light behind to the right
    /// (2, 3, 5), dark grey walls (0.03) and a grey floor (0.12) that darkens toward the horizon.
    pub fn studio(width: u32) -> Result<EnvironmentMap> {
        let height = (width / 2).max(1);
        let near = |d: Vec3, centre: Vec3, cos_radius: f32| {
            // 1 inside the cone, fading to 0 over a thin rim (soft light edges).
            let c = d.dot(centre.normalize());
            ((c - cos_radius) / (1.0 - cos_radius) * 8.0).clamp(0.0, 1.0)
        };
        let texels = grid(width, height)
            .map(|d| {
                let base = if d.y >= 0.0 { Vec3::splat(0.03) } else { Vec3::splat(0.12 * (-d.y).sqrt().max(0.25)) };
                let softbox = near(d, Vec3::new(0.0, 0.8, 0.6), 0.93) * Vec3::splat(6.0);
                let strip = near(d, Vec3::new(-0.9, 0.3, 0.3), 0.985) * Vec3::new(8.0, 6.4, 4.8);
                let rim = near(d, Vec3::new(0.7, 0.35, -0.6), 0.975) * Vec3::new(2.0, 3.0, 5.0);
                base.max(softbox).max(strip).max(rim)
            })
            .collect();
        EnvironmentMap::new(width, height, texels)
    }

    /// Reads an equirectangular HDR map: Radiance RGBE (`.hdr`, also `.pic`) or OpenEXR
    /// (`.exr`, its first RGB layer), chosen by the file's first bytes. Values are linear
    /// radiance; alpha is ignored. A missing, unreadable, non-regular or malformed file, or
    /// one wider than [`MAX_ENVIRONMENT_SIDE`], is an `Err` naming the file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<EnvironmentMap> {
        let path = path.as_ref();
        let bytes = crate::files::read_bounded(path, MAX_HDR_BYTES.max(crate::texture::MAX_EXR_BYTES))?;
        let named = |e: Error| match e {
            Error::Invalid(m) => Error::Environment { path: path.display().to_string(), message: m },
            other => other,
        };
        if bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]) {
            let layers = crate::texture::exr_layers(bytes, path)?;
            let (_, image) = layers.into_iter().next().ok_or_else(|| Error::Environment {
                path: path.display().to_string(),
                message: "the file has no RGB layer".into(),
            })?;
            let texels = image.rgba.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect();
            return EnvironmentMap::new(image.width, image.height, texels).map_err(named);
        }
        if bytes.starts_with(b"#?") {
            return read_hdr(&bytes).map_err(named);
        }
        Err(Error::Environment {
            path: path.display().to_string(),
            message: "neither a Radiance HDR file (it starts with `#?`) nor an OpenEXR file".into(),
        })
    }

    /// Writes the map as a Radiance RGBE `.hdr` file (replaced atomically).
    pub fn write_hdr(&self, path: &Path) -> Result<()> {
        crate::files::check_writable(path)?;
        let mut bytes = Vec::new();
        let pixels: Vec<image::Rgb<f32>> = self.texels.iter().map(|t| image::Rgb(t.to_array())).collect();
        image::codecs::hdr::HdrEncoder::new(&mut bytes)
            .encode(&pixels, self.width as usize, self.height as usize)
            .map_err(|e| Error::Write { path: path.to_path_buf(), message: e.to_string() })?;
        crate::files::write_atomic(path, &bytes)
    }

    /// Texels across (longitude).
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Texels down (latitude).
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The texels, rows from the zenith down.
    pub fn texels(&self) -> &[Vec3] {
        &self.texels
    }

    /// Radiance toward `dir`, bilinear (wrapping in longitude, clamped at the poles).
    pub fn radiance(&self, dir: Vec3) -> Vec3 {
        let (u, v) = equirect_uv(dir);
        self.bilinear(u, v)
    }

    fn bilinear(&self, u: f32, v: f32) -> Vec3 {
        let (w, h) = (self.width as i64, self.height as i64);
        let x = u * w as f32 - 0.5;
        let y = (v * h as f32 - 0.5).clamp(0.0, (h - 1) as f32);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let at = |xi: i64, yi: i64| self.texels[(yi.clamp(0, h - 1) * w + xi.rem_euclid(w)) as usize];
        let (xi, yi) = (x0 as i64, y0 as i64);
        let top = at(xi, yi).lerp(at(xi + 1, yi), fx);
        let bottom = at(xi, yi + 1).lerp(at(xi + 1, yi + 1), fx);
        top.lerp(bottom, fy)
    }

    /// Half the size, each texel the mean of the 2x2 (or 2x1) it covers.
    fn halved(&self) -> EnvironmentMap {
        let (w, h) = ((self.width / 2).max(2), (self.height / 2).max(1));
        let (sx, sy) = (self.width / w, self.height / h);
        let mut texels = Vec::with_capacity((w * h) as usize);
        for y in 0..h {
            for x in 0..w {
                let mut sum = Vec3::ZERO;
                for dy in 0..sy {
                    for dx in 0..sx {
                        sum += self.texels[((y * sy + dy) * self.width + x * sx + dx) as usize];
                    }
                }
                texels.push(sum / (sx * sy) as f32);
            }
        }
        EnvironmentMap { width: w, height: h, texels }
    }

    /// The mip chain the renderer uploads: [`PREFILTERED_WIDTH`] x half down to 1 x 1, level
    /// m the radiance convolved with a GGX lobe of perceptual roughness r, r (1.7 - 0.7 r) =
    /// min(m / 6, 1) (Unity's mapping; level 0 is the map itself, resampled). Each lobe reads
    /// the box-filtered level of this map whose texels match its samples' footprint (filtered
    /// importance sampling), so a large map does not alias.
    pub fn prefiltered(&self) -> Vec<(u32, u32, Vec<[f32; 4]>)> {
        let mut pyramid = vec![self.clone()];
        while pyramid.last().is_some_and(|m| m.width > 2) {
            let next = pyramid.last().map(EnvironmentMap::halved);
            pyramid.extend(next);
        }
        let texel_solid_angle = 4.0 * PI / (self.width * self.height) as f32;
        let lookup = |dir: Vec3, lod: f32| {
            let lod = lod.clamp(0.0, (pyramid.len() - 1) as f32);
            let (lo, t) = (lod.floor() as usize, lod.fract());
            let a = pyramid[lo].radiance(dir);
            if t > 0.0 && lo + 1 < pyramid.len() {
                a.lerp(pyramid[lo + 1].radiance(dir), t)
            } else {
                a
            }
        };
        prefiltered_levels(PREFILTERED_WIDTH, |n, alpha, level, w| {
            if level == 0 {
                // One lookup per output texel, from the level as fine as the output.
                return lookup(n, (self.width as f32 / w as f32).log2());
            }
            ggx_filter(n, alpha, PREFILTER_SAMPLES, |l, pdf| {
                let sample_solid_angle = 1.0 / (PREFILTER_SAMPLES as f32 * pdf.max(1e-6));
                lookup(l, 0.5 * (sample_solid_angle / texel_solid_angle).log2() + 1.0)
            })
        })
    }

    /// L2 spherical harmonics of this map's irradiance over pi, packed for `ShadeSH9`. Each
    /// texel is taken as constant over its patch of the sphere and every basis function is
    /// integrated over that patch exactly (closed forms in theta and phi), so the projection
    /// has no quadrature error: a uniform map gives exactly its radiance as ambient, with no
    /// leak into the higher bands.
    pub fn sh(&self) -> ShAmbient {
        let (w, h) = (self.width as usize, self.height as usize);
        let rows: Vec<BandIntegrals> = (0..h).map(|y| BandIntegrals::row(y, h)).collect();
        let columns: Vec<BandIntegrals> = (0..w).map(|x| BandIntegrals::column(x, w)).collect();
        let mut proj = ShProjection::default();
        for (y, row) in rows.iter().enumerate() {
            for (x, column) in columns.iter().enumerate() {
                proj.add(self.texels[y * w + x], basis_integrals(row, column));
            }
        }
        proj.packed()
    }
}

/// The integrals of 1, sin, cos, sin^2, sin cos and cos^2 of one angle over one band of a
/// map: for a row, of theta with the solid-angle factor sin(theta) d theta (theta from the
/// zenith); for a column, of phi = (u - 0.5) 2 pi, d phi.
struct BandIntegrals {
    one: f64,
    sin: f64,
    cos: f64,
    sin2: f64,
    sin_cos: f64,
    cos2: f64,
}

impl BandIntegrals {
    /// Row `y` of `h`: theta in [pi y / h, pi (y + 1) / h].
    fn row(y: usize, h: usize) -> BandIntegrals {
        let pi = std::f64::consts::PI;
        let (t0, t1) = (pi * y as f64 / h as f64, pi * (y + 1) as f64 / h as f64);
        let (m0, m1) = (t0.cos(), t1.cos());
        let one = m0 - m1;
        let cos2 = (m0.powi(3) - m1.powi(3)) / 3.0;
        BandIntegrals {
            one,
            // The integral of sin^2 and of sin^2 cos.
            sin: (t1 - t0) / 2.0 - ((2.0 * t1).sin() - (2.0 * t0).sin()) / 4.0,
            cos: (m0 * m0 - m1 * m1) / 2.0,
            sin2: one - cos2,
            sin_cos: (t1.sin().powi(3) - t0.sin().powi(3)) / 3.0,
            cos2,
        }
    }

    /// Column `x` of `w`.
    fn column(x: usize, w: usize) -> BandIntegrals {
        let tau = 2.0 * std::f64::consts::PI;
        let (p0, p1) = ((x as f64 / w as f64 - 0.5) * tau, ((x + 1) as f64 / w as f64 - 0.5) * tau);
        let half = (p1 - p0) / 2.0;
        let quarter_sin2 = ((2.0 * p1).sin() - (2.0 * p0).sin()) / 4.0;
        BandIntegrals {
            one: p1 - p0,
            sin: p0.cos() - p1.cos(),
            cos: p1.sin() - p0.sin(),
            sin2: half - quarter_sin2,
            sin_cos: (p1.sin().powi(2) - p0.sin().powi(2)) / 2.0,
            cos2: half + quarter_sin2,
        }
    }
}

/// The nine basis functions ([`sh_basis`]) integrated over one texel's patch, with
/// d = (sin t sin p, cos t, -sin t cos p).
fn basis_integrals(t: &BandIntegrals, p: &BandIntegrals) -> [f64; 9] {
    let [k0, k1, k2, k20, k22] = SH_K;
    let x = t.sin * p.sin;
    let y = t.cos * p.one;
    let z = -t.sin * p.cos;
    let (xy, yz) = (t.sin_cos * p.sin, -t.sin_cos * p.cos);
    let (zz, xz) = (t.sin2 * p.cos2, -t.sin2 * p.sin_cos);
    let (xx, yy) = (t.sin2 * p.sin2, t.cos2 * p.one);
    let area = t.one * p.one;
    [k0 * area, k1 * y, k1 * z, k1 * x, k2 * xy, k2 * yz, k20 * (3.0 * zz - area), k2 * xz, k22 * (xx - yy)]
}

/// Texel centres of a `w` x `h` equirectangular grid as directions, row by row.
fn grid(w: u32, h: u32) -> impl Iterator<Item = Vec3> {
    (0..h)
        .flat_map(move |y| (0..w).map(move |x| equirect_dir((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32)))
}

/// The procedural sky: zenith blue, warm horizon, grey ground, a sun toward +Y+Z (linear
/// radiance toward `d`, world space).
pub fn sky(d: Vec3) -> Vec3 {
    let d = d.normalize_or(Vec3::Y);
    let up = d.y;
    let zenith = Vec3::new(0.25, 0.45, 0.9);
    let horizon = Vec3::new(1.0, 0.92, 0.8);
    let ground = Vec3::new(0.22, 0.2, 0.18);
    let sky = if up >= 0.0 { horizon.lerp(zenith, up.powf(0.5)) } else { horizon.lerp(ground, (-up).powf(0.35)) };
    let sun_dir = Vec3::new(-0.3, 0.7, 0.65).normalize();
    let sun = d.dot(sun_dir).max(0.0).powf(600.0) * 40.0;
    sky + Vec3::splat(sun)
}

/// What the renderer uploads for an environment: its prefiltered mip chain and its diffuse
/// ambient at multiplier 1.
pub(crate) struct Prepared {
    pub(crate) levels: Vec<(u32, u32, Vec<[f32; 4]>)>,
    pub(crate) sh: ShAmbient,
}

impl EnvironmentMap {
    /// [`EnvironmentMap::prefiltered`] and [`EnvironmentMap::sh`].
    pub(crate) fn prepare(&self) -> Prepared {
        Prepared { levels: self.prefiltered(), sh: self.sh() }
    }
}

/// The procedural sky's: the mip chain as [`EnvironmentMap::prefiltered`] but with every
/// sample taken from [`sky`] itself, the ambient projected from a 512 x 256 grid of it.
/// Computed once per process (every renderer starts with it).
pub(crate) fn sky_prepared() -> &'static Prepared {
    static SKY: std::sync::OnceLock<Prepared> = std::sync::OnceLock::new();
    SKY.get_or_init(|| {
        let levels = prefiltered_levels(PREFILTERED_WIDTH, |n, alpha, level, _| {
            if level == 0 {
                sky(n)
            } else {
                ggx_filter(n, alpha, PREFILTER_SAMPLES, |l, _| sky(l))
            }
        });
        // Built directly: the sky is finite and positive, so `new`'s checks have nothing to refuse.
        let (w, h) = (SKY_SH_WIDTH, SKY_SH_WIDTH / 2);
        let grid_map = EnvironmentMap { width: w, height: h, texels: grid(w, h).map(sky).collect() };
        Prepared { levels, sh: grid_map.sh() }
    })
}

/// Direction of equirectangular coordinates (u, v) (the inverse of `equirect_uv`).
pub fn equirect_dir(u: f32, v: f32) -> Vec3 {
    let phi = (u - 0.5) * 2.0 * PI;
    let theta = v * PI;
    Vec3::new(theta.sin() * phi.sin(), theta.cos(), -theta.sin() * phi.cos())
}

/// Equirectangular coordinates of direction `d` (the standard library's `equirect_uv`).
pub fn equirect_uv(d: Vec3) -> (f32, f32) {
    let d = d.normalize_or(Vec3::Y);
    (d.x.atan2(-d.z) / (2.0 * PI) + 0.5, d.y.clamp(-1.0, 1.0).acos() / PI)
}

/// Mip levels from `width` x `width / 2` to 1 x 1; `texel(n, alpha, level, level_width)` gives
/// the prefiltered radiance around `n` for GGX roughness `alpha`.
fn prefiltered_levels(width: u32, texel: impl Fn(Vec3, f32, u32, u32) -> Vec3) -> Vec<(u32, u32, Vec<[f32; 4]>)> {
    let mut levels = Vec::new();
    let (mut w, mut h) = (width, (width / 2).max(1));
    let mut level = 0;
    loop {
        let r_prime = (level as f32 / 6.0).min(1.0);
        // Solve r' = r (1.7 - 0.7 r) for r.
        let r = if r_prime <= 0.0 { 0.0 } else { (1.7 - (1.7f32 * 1.7 - 2.8 * r_prime).max(0.0).sqrt()) / 1.4 };
        let alpha = (r * r).max(1e-4);
        let px = grid(w, h).map(|n| texel(n, alpha, level, w).extend(1.0).into()).collect();
        levels.push((w, h, px));
        if w == 1 && h == 1 {
            break;
        }
        w = (w / 2).max(1);
        h = (h / 2).max(1);
        level += 1;
    }
    levels
}

/// The GGX-lobe average around `n` (N = V = R) of `radiance(l, pdf)`, weighted by n.l, from
/// `samples` Hammersley points; `pdf` is the sample's density over directions.
fn ggx_filter(n: Vec3, alpha: f32, samples: u32, radiance: impl Fn(Vec3, f32) -> Vec3) -> Vec3 {
    let up = if n.y.abs() < 0.99 { Vec3::Y } else { Vec3::X };
    let t = up.cross(n).normalize();
    let b = n.cross(t);
    let a2 = alpha * alpha;
    let (mut sum, mut weight) = (Vec3::ZERO, 0.0);
    for i in 0..samples {
        let u1 = (i as f32 + 0.5) / samples as f32;
        let u2 = (i.reverse_bits() as f32) / 4_294_967_296.0;
        let phi = 2.0 * PI * u2;
        let cos_t = ((1.0 - u1) / (1.0 + (a2 - 1.0) * u1)).sqrt();
        let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
        let h = t * (sin_t * phi.cos()) + b * (sin_t * phi.sin()) + n * cos_t;
        let l = 2.0 * n.dot(h) * h - n;
        let nl = n.dot(l);
        if nl > 0.0 {
            // D(h) n.h / (4 v.h), with v = n: the density of l.
            let d = a2 / (PI * (cos_t * cos_t * (a2 - 1.0) + 1.0).powi(2));
            sum += radiance(l, d / 4.0) * nl;
            weight += nl;
        }
    }
    if weight > 0.0 {
        sum / weight
    } else {
        radiance(n, 1.0)
    }
}

fn read_hdr(bytes: &[u8]) -> Result<EnvironmentMap> {
    use image::ImageDecoder;
    let decoder = image::codecs::hdr::HdrDecoder::new(std::io::Cursor::new(bytes))
        .map_err(|e| Error::Invalid(format!("not a readable Radiance HDR file: {e}")))?;
    let (w, h) = decoder.dimensions();
    if w > MAX_ENVIRONMENT_SIDE || h > MAX_ENVIRONMENT_SIDE {
        return Err(Error::Invalid(format!(
            "the map is {w}x{h}; at most {MAX_ENVIRONMENT_SIDE} texels on a side are read"
        )));
    }
    let mut floats = vec![0f32; (decoder.total_bytes() / 4) as usize];
    decoder
        .read_image(bytemuck::cast_slice_mut(&mut floats))
        .map_err(|e| Error::Invalid(format!("a damaged Radiance HDR file: {e}")))?;
    let texels = floats.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])).collect();
    EnvironmentMap::new(w, h, texels)
}

/// Diffuse ambient as L2 spherical harmonics, in Unity's packed form (`unity_SHAr` ..
/// `unity_SHC`): [`ShAmbient::eval`] is `ShadeSH9`. It holds irradiance over pi, so a uniform
/// environment of radiance c gives c for every normal, and it is what multiplies the diffuse
/// colour (Unity's `gi.diffuse`). World space, +Y up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShAmbient {
    /// `[SHAr, SHAg, SHAb, SHBr, SHBg, SHBb, SHC]`: SHA* = (linear x, y, z; constant), SHB* =
    /// the (xy, yz, zz, zx) terms, SHC = the (x^2 - y^2) term per channel (w unused).
    pub coefficients: [[f32; 4]; 7],
}

impl ShAmbient {
    /// A flat ambient: `color` for every normal.
    pub fn flat(color: Vec3) -> ShAmbient {
        let mut s = ShAmbient::default();
        for c in 0..3 {
            s.coefficients[c][3] = color[c];
        }
        s
    }

    /// Every coefficient times `k`.
    pub fn scaled(self, k: f32) -> ShAmbient {
        ShAmbient { coefficients: self.coefficients.map(|v| v.map(|x| x * k)) }
    }

    /// `ShadeSH9(n)` for a unit normal: L0 + L1 + L2, not clamped (the shader clamps at 0).
    pub fn eval(&self, n: Vec3) -> Vec3 {
        let c = &self.coefficients;
        let dot4 = |a: [f32; 4], b: [f32; 4]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        let n1 = [n.x, n.y, n.z, 1.0];
        let vb = [n.x * n.y, n.y * n.z, n.z * n.z, n.z * n.x];
        let vc = n.x * n.x - n.y * n.y;
        Vec3::from_array(std::array::from_fn(|ch| dot4(c[ch], n1) + dot4(c[3 + ch], vb) + c[6][ch] * vc))
    }

    /// The bytes of `FrameUniforms.ambient_sh` (7 x `vec4<f32>`, 112 bytes, little-endian).
    pub fn bytes(&self) -> Vec<u8> {
        self.coefficients.iter().flatten().flat_map(|x| x.to_le_bytes()).collect()
    }
}

/// Accumulates radiance x basis x solid angle for the nine real L2 basis functions.
#[derive(Default)]
struct ShProjection {
    /// `[coefficient][channel]`, in f64: a 4k map sums 32 million terms.
    sums: [[f64; 3]; 9],
}

/// The constants of the real L2 basis: Y00; Y1m; Y2-2, Y2-1, Y21; Y20; Y22.
const SH_K: [f64; 5] = [
    0.282_094_791_773_878_1,
    0.488_602_511_902_919_9,
    1.092_548_430_592_079_2,
    0.315_391_565_252_520_05,
    0.546_274_215_296_039_6,
];

/// The real spherical harmonics Y00, Y1-1, Y10, Y11, Y2-2, Y2-1, Y20, Y21, Y22 of a unit
/// direction, in the (x, y, z) of world space.
#[cfg(test)]
fn sh_basis(d: Vec3) -> [f64; 9] {
    let (x, y, z) = (f64::from(d.x), f64::from(d.y), f64::from(d.z));
    [
        0.282_094_791_773_878_1,
        0.488_602_511_902_919_9 * y,
        0.488_602_511_902_919_9 * z,
        0.488_602_511_902_919_9 * x,
        1.092_548_430_592_079_2 * x * y,
        1.092_548_430_592_079_2 * y * z,
        0.315_391_565_252_520_05 * (3.0 * z * z - 1.0),
        1.092_548_430_592_079_2 * x * z,
        0.546_274_215_296_039_6 * (x * x - y * y),
    ]
}

impl ShProjection {
    /// A texel of `radiance` whose patch integrates the basis to `integrals`.
    fn add(&mut self, radiance: Vec3, integrals: [f64; 9]) {
        for (sum, y) in self.sums.iter_mut().zip(integrals) {
            for c in 0..3 {
                sum[c] += f64::from(radiance[c]) * y;
            }
        }
    }

    /// Convolved with the clamped cosine (A0 = pi, A1 = 2 pi / 3, A2 = pi / 4), over pi, and
    /// packed as Unity's seven vectors.
    #[allow(clippy::needless_range_loop)] // c is a colour channel across three tables
    fn packed(&self) -> ShAmbient {
        let band = [1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25];
        let l: [[f64; 3]; 9] = std::array::from_fn(|i| self.sums[i].map(|s| s * band[i]));
        let [k0, k1, k2, k20, k22] = SH_K;
        let mut out = ShAmbient::default();
        for c in 0..3 {
            out.coefficients[c] =
                [l[3][c] * k1, l[1][c] * k1, l[2][c] * k1, l[0][c] * k0 - l[6][c] * k20].map(|x| x as f32);
            out.coefficients[3 + c] = [l[4][c] * k2, l[5][c] * k2, l[6][c] * 3.0 * k20, l[7][c] * k2].map(|x| x as f32);
            out.coefficients[6][c] = (l[8][c] * k22) as f32;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Irradiance over pi at normal `n`, summed over every texel (no harmonics).
    fn brute_force_ambient(map: &EnvironmentMap, n: Vec3) -> Vec3 {
        let (w, h) = (map.width(), map.height());
        let mut sum = Vec3::ZERO;
        for (i, d) in grid(w, h).enumerate() {
            let y = (i as u32 / w) as f32;
            let (t0, t1) = (PI * y / h as f32, PI * (y + 1.0) / h as f32);
            let solid = (t0.cos() - t1.cos()) * 2.0 * PI / w as f32;
            sum += map.texels()[i] * n.dot(d).max(0.0) * solid;
        }
        sum / PI
    }

    #[test]
    fn a_uniform_environment_gives_its_radiance_as_ambient() {
        let c = Vec3::new(0.3, 0.5, 2.0);
        let sh = EnvironmentMap::uniform(c).unwrap().sh();
        for n in [Vec3::X, Vec3::Y, -Vec3::Y, Vec3::new(0.6, -0.48, 0.64)] {
            let e = sh.eval(n);
            assert!((e - c).abs().max_element() < 1e-5 * c.max_element(), "{n}: {e} != {c}");
        }
    }

    #[test]
    fn sh_ambient_matches_the_cosine_integral_of_the_sky() {
        let map = EnvironmentMap::sky(256).unwrap();
        let sh = map.sh();
        for n in [Vec3::Y, -Vec3::Y, Vec3::X, Vec3::Z, Vec3::new(-0.3, 0.7, 0.65).normalize()] {
            let (e, truth) = (sh.eval(n), brute_force_ambient(&map, n));
            // L2 harmonics hold irradiance to a few per cent (Ramamoorthi and Hanrahan 2001).
            assert!((e - truth).abs().max_element() < 0.03 * truth.max_element(), "{n}: {e} vs {truth}");
        }
        // The sky is brighter above than below, and ambient says so.
        assert!(sh.eval(Vec3::Y).z > 2.0 * sh.eval(-Vec3::Y).z);
    }

    #[test]
    fn a_single_bright_texel_lights_the_normals_facing_it() {
        let (w, h) = (64, 32);
        let mut texels = vec![Vec3::ZERO; w * h];
        texels[8 * w + 40] = Vec3::splat(1000.0);
        let map = EnvironmentMap::new(w as u32, h as u32, texels).unwrap();
        let d = equirect_dir(40.5 / 64.0, 8.5 / 32.0);
        let sh = map.sh();
        assert!(sh.eval(d).x > 10.0 * sh.eval(-d).x.abs());
        let (e, truth) = (sh.eval(d), brute_force_ambient(&map, d));
        assert!((e - truth).abs().x < 0.3 * truth.x, "{e} vs {truth}");
    }

    #[test]
    fn patch_integrals_match_a_fine_sum_of_the_basis() {
        // One texel of an 8 x 4 map, integrated by a 200 x 200 midpoint sum.
        let (x, y, w, h) = (3usize, 1usize, 8usize, 4usize);
        let exact = basis_integrals(&BandIntegrals::row(y, h), &BandIntegrals::column(x, w));
        let mut sum = [0f64; 9];
        let n = 200;
        for j in 0..n {
            for i in 0..n {
                let u = (x as f64 + (i as f64 + 0.5) / n as f64) / w as f64;
                let v = (y as f64 + (j as f64 + 0.5) / n as f64) / h as f64;
                let theta = v * std::f64::consts::PI;
                let d = equirect_dir(u as f32, v as f32);
                let da = theta.sin()
                    * (std::f64::consts::PI / (h * n) as f64)
                    * (2.0 * std::f64::consts::PI / (w * n) as f64);
                for (s, b) in sum.iter_mut().zip(sh_basis(d)) {
                    *s += b * da;
                }
            }
        }
        for (k, (e, s)) in exact.iter().zip(sum).enumerate() {
            assert!((e - s).abs() < 1e-5, "basis {k}: {e} vs {s}");
        }
    }

    #[test]
    fn flat_ambient_is_the_constant_term() {
        let sh = ShAmbient::flat(Vec3::new(0.1, 0.2, 0.3));
        assert_eq!(sh.eval(Vec3::new(0.0, 0.6, 0.8)), Vec3::new(0.1, 0.2, 0.3));
        assert_eq!(sh.bytes().len(), 112);
    }

    #[test]
    fn equirect_uv_inverts_equirect_dir() {
        for (u, v) in [(0.1, 0.2), (0.5, 0.5), (0.9, 0.75), (0.3, 0.99)] {
            let (u2, v2) = equirect_uv(equirect_dir(u, v));
            assert!((u - u2).abs() < 1e-5 && (v - v2).abs() < 1e-5, "({u}, {v}) -> ({u2}, {v2})");
        }
    }

    #[test]
    fn bad_maps_are_refused() {
        assert!(EnvironmentMap::new(1, 1, vec![Vec3::ONE]).is_err());
        assert!(EnvironmentMap::new(4, 2, vec![Vec3::ONE; 7]).is_err());
        let mut t = vec![Vec3::ONE; 8];
        t[3] = Vec3::new(f32::NAN, 0.0, 0.0);
        assert!(EnvironmentMap::new(4, 2, t.clone()).is_err());
        t[3] = Vec3::new(-1.0, 0.0, 0.0);
        assert!(EnvironmentMap::new(4, 2, t).is_err());
    }

    #[test]
    fn a_uniform_map_prefilters_to_itself() {
        let c = Vec3::new(0.25, 0.5, 1.5);
        let levels = EnvironmentMap::uniform(c).unwrap().prefiltered();
        assert_eq!(levels.len(), 9);
        assert_eq!((levels[0].0, levels[0].1), (PREFILTERED_WIDTH, PREFILTERED_WIDTH / 2));
        for (_, _, px) in &levels {
            for p in px {
                assert!((Vec3::new(p[0], p[1], p[2]) - c).abs().max_element() < 1e-5);
            }
        }
    }
}
