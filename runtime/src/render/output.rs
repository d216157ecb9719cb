//! What a frame becomes: the read-back linear image, the tone map, and the PNG, APNG and
//! display forms of beauty.

use super::*;

/// ACES filmic tone map (Narkowicz's fit, with his 0.6 pre-exposure so that scene grey 0.18
/// stays near 0.18) of linear HDR colour to display-linear 0..1; alpha kept.
pub fn tone_map(img: &Image) -> Image {
    let aces = |x: f32| {
        let x = x * 0.6;
        ((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14)).clamp(0.0, 1.0)
    };
    Image {
        width: img.width,
        height: img.height,
        rgba: img.rgba.iter().map(|p| [aces(p[0]), aces(p[1]), aces(p[2]), p[3].clamp(0.0, 1.0)]).collect(),
    }
}

/// Writes a rendered image: beauty tone-mapped as 8-bit sRGB ([`display_beauty`]), AOVs as
/// 16-bit linear.
pub fn write_png(img: &Image, aov: Aov, path: &std::path::Path) -> Result<()> {
    match aov {
        Aov::Beauty => display_beauty(img).write_png8_srgb(path),
        _ => img.write_png16(path),
    }
}

/// Beauty as an 8-bit picture stores it: tone-mapped ([`tone_map`]), with straight alpha
/// (blending over the transparent background leaves colour premultiplied by coverage).
pub fn display_beauty(img: &Image) -> Image {
    let mut t = tone_map(img);
    for p in &mut t.rgba {
        if p[3] > 0.0 && p[3] < 1.0 {
            for c in 0..3 {
                p[c] = (p[c] / p[3]).min(1.0);
            }
        }
    }
    t
}

/// Writes beauty `frames` as a looping animated PNG at `fps` ([`display_beauty`] per frame).
pub fn write_turntable(frames: &[Image], fps: u16, path: &std::path::Path) -> Result<()> {
    let shown: Vec<Image> = frames.iter().map(display_beauty).collect();
    Image::write_apng8_srgb(&shown, fps, path)
}

/// Maps the read-back buffer (rows of `padded` bytes, RGBA f16) into a linear f32 image.
pub(super) fn read_back(gpu: &Gpu, readback: wgpu::Buffer, width: u32, height: u32, padded: u32) -> Result<Image> {
    let (tx, rx) = std::sync::mpsc::channel();
    readback.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    gpu.wait()?;
    rx.recv()
        .map_err(|e| Error::Gpu { during: "reading the image back".into(), message: e.to_string() })?
        .map_err(|e| Error::Gpu { during: "reading the image back".into(), message: e.to_string() })?;
    let data = readback
        .get_mapped_range(..)
        .map_err(|e| Error::Gpu { during: "reading the image back".into(), message: e.to_string() })?;
    let mut rgba = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        let row = &data[(y * padded) as usize..(y * padded + width * 8) as usize];
        for px in row.chunks_exact(8) {
            rgba.push(std::array::from_fn(|c| {
                half::f16::from_bits(u16::from_le_bytes([px[2 * c], px[2 * c + 1]])).to_f32()
            }));
        }
    }
    drop(data);
    readback.unmap();
    Ok(Image { width, height, rgba })
}
