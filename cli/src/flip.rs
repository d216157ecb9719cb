//! `weft flip`: the mean ꟻLIP (NVIDIA's perceptual difference, `nv-flip`, at 67 pixels per
//! degree) between two pictures of one size, each shown as a browser shows a PNG (straight
//! alpha over sRGB mid-grey). For comparing another renderer's picture with weft's.

use crate::render::{runtime, user};
use crate::Failure;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct FlipArgs {
    /// The reference picture (PNG, 8 or 16 bits).
    pub reference: PathBuf,
    /// The picture compared with it, of the same size.
    pub test: PathBuf,
}

/// A PNG's pixels over mid-grey, as 8-bit sRGB RGB, and its size.
fn shown(path: &Path) -> Result<(Vec<u8>, u32, u32), Failure> {
    let bytes = weft_runtime::files::read_bounded(path, weft_runtime::files::MAX_PNG_BYTES).map_err(runtime)?;
    let name = path.display().to_string();
    let p = weft_runtime::Pixels::from_png_bytes(&bytes, &name).map_err(runtime)?;
    let rgb = p
        .rgba
        .chunks_exact(4)
        .flat_map(|c| {
            let a = c[3] as f32 / 255.0;
            [0, 1, 2].map(|i| (c[i] as f32 * a + 128.0 * (1.0 - a)).round() as u8)
        })
        .collect();
    Ok((rgb, p.width, p.height))
}

pub fn run(args: FlipArgs) -> Result<(), Failure> {
    let (a, w, h) = shown(&args.reference)?;
    let (b, w2, h2) = shown(&args.test)?;
    if (w, h) != (w2, h2) {
        return Err(user(format!(
            "`{}` is {w}x{h} and `{}` {w2}x{h2}: ꟻLIP compares pictures of one size",
            args.reference.display(),
            args.test.display()
        )));
    }
    let map = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(w, h, &a),
        nv_flip::FlipImageRgb8::with_data(w, h, &b),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let pool = nv_flip::FlipPool::from_image(&map);
    println!("{:.4} mean FLIP ({w}x{h}; max {:.4})", pool.mean(), pool.max_value());
    Ok(())
}
