//! `weft bench --stability`: how each material holds still while it moves (issue 24).
//!
//! Per material (its default variant and values, on the sphere, from the default camera):
//! a short camera orbit and a sweep of the key light, each rendered at one sample per pixel,
//! with the default anti-aliasing (`weft render`'s: 4x MSAA, and the material's own
//! filtering at its defaults: the parameters of [`weft_interface::ANTI_ALIASING_GROUP`]) and
//! as an 8 x 8 supersampled reference; one sample and the reference shade unfiltered (those
//! parameters at 0). Every frame is turned into the picture a viewer sees (ACES, straight alpha
//! over sRGB mid-grey, 8-bit sRGB), then measured against the reference's frame:
//!
//! - error: ꟻLIP (`nv-flip`, 67 pixels per degree), mean over the frame's pixels;
//! - flicker: the mean over pixels and frame pairs of |ΔI - ΔR|, where ΔI is the change of
//!   a pixel's luma (Rec. 709 weights on the sRGB-encoded values, 0..1) from one frame to
//!   the next in the measured sequence and ΔR the same change in the reference. A sequence
//!   that changes exactly as the reference does has none; shimmer and crawl add to it.
//!
//! And the frame time on this device (best of the sequence) at one sample, at one sample
//! with the material's filtering, and with the default anti-aliasing: the cost of each
//! measure.

use crate::render_bench::{fail, runtime, wgsl_library};
use crate::Failure;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};
use weft_runtime::lookdev::{turntable_frame, Orbit, Spin};
use weft_runtime::{display_beauty, Image, Library, Mesh, Renderer, Scene};

/// How one sequence is rendered.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// One sample per pixel, nothing else.
    OneSample,
    /// One sample with the material's own filtering (for the cost of each measure).
    Filtered,
    /// What `weft render` does by default.
    Default,
    /// 8 x 8 supersampled, one sample each: what the others are measured against.
    Reference,
}

/// `weft render`'s default samples per pixel (`--samples`).
const DEFAULT_SAMPLES: u32 = 4;
const REFERENCE_FACTOR: u32 = 8;
/// Degrees the camera turns, and the light, between frames: a 15-second turntable at 24
/// frames a second turns the camera 1 degree a frame.
const ORBIT_STEP: f32 = 1.0;
const LIGHT_STEP: f32 = 3.0;
/// Flicker below which a sequence does not flicker: a quarter of an 8-bit step per pixel.
const FLICKER_FLOOR: f64 = 0.25 / 255.0;

/// One sequence's display frames and its best frame time.
struct Sequence {
    frames: Vec<Vec<[f32; 3]>>,
    best: Duration,
}

/// The sRGB-encoded display colour of `img` over mid-grey, 0..1 (what FLIP and the eye
/// compare; not yet quantised to 8 bits, so that flicker is not rounding).
fn display(img: &Image) -> Vec<[f32; 3]> {
    let grey = weft_runtime::texture::srgb_to_linear(0.5);
    display_beauty(img)
        .rgba
        .iter()
        .map(|p| {
            std::array::from_fn(|c| {
                weft_runtime::texture::linear_to_srgb((p[c] * p[3] + grey * (1.0 - p[3])).clamp(0.0, 1.0))
            })
        })
        .collect()
}

/// Sets every parameter of the material's anti-aliasing group
/// ([`weft_interface::ANTI_ALIASING_GROUP`]) to `value`, or back to its default (`None`).
fn set_anti_aliasing(m: &mut weft_runtime::MaterialInstance, value: Option<f32>) -> Result<(), Failure> {
    let names: Vec<(String, f32)> = m
        .info
        .params
        .iter()
        .filter(|p| p.group == weft_interface::ANTI_ALIASING_GROUP)
        .filter_map(|p| match &p.default {
            weft_interface::ParamDefault::Float(d) => Some((p.name.clone(), *d as f32)),
            _ => None,
        })
        .collect();
    for (name, default) in names {
        m.set(&name, value.unwrap_or(default)).map_err(runtime)?;
    }
    Ok(())
}

fn render_sequence(
    renderer: &mut Renderer,
    lib: &Library,
    scene: &mut Scene,
    spin: Spin,
    mode: Mode,
    (size, frames): (u32, u32),
) -> Result<Sequence, Failure> {
    renderer.set_samples(if mode == Mode::Default { DEFAULT_SAMPLES } else { 1 }).map_err(runtime)?;
    // One sample and the reference shade unfiltered; the other modes filter as the material says.
    let filtering = if matches!(mode, Mode::Default | Mode::Filtered) { None } else { Some(0.0) };
    for object in &mut scene.objects {
        set_anti_aliasing(&mut object.material, filtering)?;
    }
    let (orbit, light) = (Orbit::default(), scene.main_light);
    let step = if spin == Spin::Camera { ORBIT_STEP } else { LIGHT_STEP };
    let mut out = Sequence { frames: Vec::new(), best: Duration::MAX };
    for i in 0..frames {
        let (o, l) = turntable_frame(&orbit, &light, spin, step * frames as f32, i, frames);
        scene.camera = o.camera();
        scene.main_light = l;
        let t = Instant::now();
        let img = match mode {
            Mode::Reference => renderer.render_supersampled(lib, scene, size, size, REFERENCE_FACTOR),
            _ => renderer.render(lib, scene, size, size),
        }
        .map_err(runtime)?;
        out.best = out.best.min(t.elapsed());
        out.frames.push(display(&img));
    }
    scene.main_light = light;
    Ok(out)
}

fn flip_mean(reference: &[[f32; 3]], test: &[[f32; 3]], size: u32) -> f32 {
    let rgb8 = |px: &[[f32; 3]]| -> Vec<u8> { px.iter().flatten().map(|v| (v * 255.0).round() as u8).collect() };
    let map = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(size, size, &rgb8(reference)),
        nv_flip::FlipImageRgb8::with_data(size, size, &rgb8(test)),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    nv_flip::FlipPool::from_image(&map).mean()
}

fn luma(p: &[f32; 3]) -> f32 {
    0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]
}

/// Mean over pixels and frame pairs of |ΔI - ΔR| (see the module docs).
fn flicker(test: &Sequence, reference: &Sequence) -> f64 {
    let (mut sum, mut n) = (0.0f64, 0usize);
    for (t, r) in test.frames.windows(2).zip(reference.frames.windows(2)) {
        for (((a0, a1), b0), b1) in t[0].iter().zip(&t[1]).zip(&r[0]).zip(&r[1]) {
            let dt = luma(a1) - luma(a0);
            let dr = luma(b1) - luma(b0);
            sum += f64::from((dt - dr).abs());
            n += 1;
        }
    }
    sum / n.max(1) as f64
}

/// A sequence's error and flicker against the reference.
struct Measured {
    flip_mean: f32,
    flip_worst: f32,
    flicker: f64,
}

fn measure(test: &Sequence, reference: &Sequence, size: u32) -> Measured {
    let flips: Vec<f32> = test.frames.iter().zip(&reference.frames).map(|(t, r)| flip_mean(r, t, size)).collect();
    Measured {
        flip_mean: flips.iter().sum::<f32>() / flips.len().max(1) as f32,
        flip_worst: flips.iter().copied().fold(0.0, f32::max),
        flicker: flicker(test, reference),
    }
}

/// `weft bench --stability`: the table described in the module docs, for every material of
/// `files` (its default variant and values), `frames` frames a sequence at `size` pixels.
pub fn run(files: &[PathBuf], size: u32, frames: u32) -> Result<(), Failure> {
    if !(2..=120).contains(&frames) {
        return Err(fail(format!("--frames {frames}: a sequence needs 2 to 120 frames")));
    }
    let (_tmp, lib) = wgsl_library(files, size)?;
    let gpu = weft_runtime::Gpu::new().map_err(runtime)?;
    let mut renderer = Renderer::new(&gpu).map_err(runtime)?;
    renderer.check_size(size * REFERENCE_FACTOR, size * REFERENCE_FACTOR).map_err(runtime)?;
    let meshes = [("sphere", Arc::new(Mesh::uv_sphere(128, 64))), ("cloth", Arc::new(Mesh::cloth(96)))];
    println!(
        "stability on {}: {size}x{size}, {frames} frames, camera orbit {ORBIT_STEP} deg a frame, light sweep \
         {LIGHT_STEP} deg a frame; reference {REFERENCE_FACTOR}x{REFERENCE_FACTOR} supersampled; default = \
         {DEFAULT_SAMPLES}x MSAA",
        gpu.describe()
    );
    println!(
        "{:<10} {:<6} {:<7} {:>9} {:>9} {:>9} {:>10} {:>9} {:>6} {:>8} {:>8} {:>8}",
        "material",
        "mesh",
        "motion",
        "FLIP 1spp",
        "FLIP def",
        "worst def",
        "flick 1spp",
        "flick def",
        "ratio",
        "ms 1spp",
        "ms filt",
        "ms def"
    );
    let mut names = lib.material_names();
    names.sort();
    for name in names {
        for (mesh_name, mesh) in &meshes {
            let mut scene = Scene::new(Orbit::default().camera());
            scene.add(mesh.clone(), lib.instance(name).map_err(runtime)?);
            for spin in [Spin::Camera, Spin::Light] {
                let mut seq = |mode| render_sequence(&mut renderer, &lib, &mut scene, spin, mode, (size, frames));
                let reference = seq(Mode::Reference)?;
                let one = seq(Mode::OneSample)?;
                let filtered = seq(Mode::Filtered)?;
                let default = seq(Mode::Default)?;
                let (m1, md) = (measure(&one, &reference, size), measure(&default, &reference, size));
                let ratio = if m1.flicker < FLICKER_FLOOR {
                    "-".to_string()
                } else {
                    format!("{:.2}", md.flicker / m1.flicker)
                };
                println!(
                    "{name:<10} {mesh_name:<6} {:<7} {:>9.4} {:>9.4} {:>9.4} {:>10.5} {:>9.5} {ratio:>6} {:>8.1} {:>8.1} \
                     {:>8.1}",
                    spin.name(),
                    m1.flip_mean,
                    md.flip_mean,
                    md.flip_worst,
                    m1.flicker,
                    md.flicker,
                    one.best.as_secs_f64() * 1e3,
                    filtered.best.as_secs_f64() * 1e3,
                    default.best.as_secs_f64() * 1e3,
                );
            }
        }
    }
    println!(
        "ratio: the default's flicker over one sample's (goal: at most 0.5; `-` where one sample flickers less \
         than {FLICKER_FLOOR:.5}, a quarter of an 8-bit step a pixel, which leaves nothing to halve); FLIP def: goal at \
         most 0.05"
    );
    Ok(())
}
