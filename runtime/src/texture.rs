//! Textures: PNG decoding, sRGB or linear formats exactly as the material declares,
//! mipmaps generated (averaged in linear light for sRGB data), 1x1 fallbacks.

use crate::error::{Error, Result};
use crate::gpu::Gpu;
use std::path::Path;

/// Colour space of texel data (the manifest's type).
pub use weft_interface::ColorSpace;

/// The largest texture side the runtime loads (texels): wgpu's default 2D limit.
pub const MAX_TEXTURE_SIDE: u32 = 8192;

/// RGBA8 pixels in memory (straight alpha).
#[derive(Clone, Debug)]
pub struct Pixels {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Pixels {
    pub fn solid(rgba: [u8; 4]) -> Pixels {
        Pixels { width: 1, height: 1, rgba: rgba.to_vec() }
    }

    /// Decodes a PNG (8 or 16 bit; grey, grey+alpha, RGB, RGBA, palette) to RGBA8.
    pub fn from_png_bytes(bytes: &[u8], name: &str) -> Result<Pixels> {
        let err = |m: String| Error::Png { path: name.to_string(), message: m };
        // The decoder may allocate no more than the largest image we accept needs.
        let limits = png::Limits { bytes: (MAX_TEXTURE_SIDE * MAX_TEXTURE_SIDE * 8) as usize };
        let mut decoder = png::Decoder::new_with_limits(std::io::Cursor::new(bytes), limits);
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().map_err(|e| err(e.to_string()))?;
        let (w, h) = (reader.info().width, reader.info().height);
        // Checked from the header, before anything the size of the image is allocated.
        if w == 0 || h == 0 || w > MAX_TEXTURE_SIDE || h > MAX_TEXTURE_SIDE {
            return Err(err(format!(
                "{w}x{h} is not a supported size: textures are 1..={MAX_TEXTURE_SIDE} texels on each side"
            )));
        }
        let size = reader.output_buffer_size().ok_or_else(|| err("image too large".into()))?;
        let mut buf = vec![0; size];
        let info = reader.next_frame(&mut buf).map_err(|e| err(e.to_string()))?;
        let data = &buf[..info.buffer_size()];
        let rgba: Vec<u8> = match info.color_type {
            png::ColorType::Rgba => data.to_vec(),
            png::ColorType::Rgb => data.chunks_exact(3).flat_map(|c| [c[0], c[1], c[2], 255]).collect(),
            png::ColorType::Grayscale => data.iter().flat_map(|&g| [g, g, g, 255]).collect(),
            png::ColorType::GrayscaleAlpha => data.chunks_exact(2).flat_map(|c| [c[0], c[0], c[0], c[1]]).collect(),
            png::ColorType::Indexed => return Err(err("palette images must be expanded".into())),
        };
        if rgba.len() != (w * h * 4) as usize {
            return Err(err("truncated image data".into()));
        }
        Ok(Pixels { width: w, height: h, rgba })
    }

    pub fn from_png(path: &Path) -> Result<Pixels> {
        let bytes = crate::files::read_bounded(path, crate::files::MAX_PNG_BYTES)?;
        Self::from_png_bytes(&bytes, &path.display().to_string())
    }

    /// The next mip level (box filter; sRGB data is averaged in linear light).
    fn half(&self, space: ColorSpace) -> Pixels {
        let (w, h) = ((self.width / 2).max(1), (self.height / 2).max(1));
        let mut out = vec![0u8; (w * h * 4) as usize];
        for y in 0..h {
            for x in 0..w {
                for c in 0..4 {
                    let mut sum = 0.0f32;
                    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let sx = (2 * x + dx).min(self.width - 1);
                        let sy = (2 * y + dy).min(self.height - 1);
                        let v = self.rgba[((sy * self.width + sx) * 4 + c) as usize] as f32 / 255.0;
                        sum += if space == ColorSpace::Srgb && c < 3 { srgb_to_linear(v) } else { v };
                    }
                    let avg = sum / 4.0;
                    let enc = if space == ColorSpace::Srgb && c < 3 { linear_to_srgb(avg) } else { avg };
                    out[((y * w + x) * 4 + c) as usize] = (enc * 255.0 + 0.5).clamp(0.0, 255.0) as u8;
                }
            }
        }
        Pixels { width: w, height: h, rgba: out }
    }
}

/// The sRGB transfer function, one rule for the whole project (weft-interface).
pub use weft_interface::color::{linear_to_srgb, srgb_to_linear};

/// A sampled 2D texture on the GPU, with its full mip chain.
#[derive(Clone, Debug)]
pub struct Texture {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    pub space: ColorSpace,
    pub width: u32,
    pub height: u32,
    /// The device that owns it (textures cannot move between devices).
    pub(crate) gpu: u64,
}

/// A 2D texture of `format` with every mip level of `levels` (width, height, tightly packed
/// bytes, `texel_bytes` per texel) uploaded; call inside a GPU error scope.
pub(crate) fn upload_mips(
    gpu: &Gpu,
    label: &str,
    format: wgpu::TextureFormat,
    texel_bytes: u32,
    levels: &[(u32, u32, &[u8])],
) -> wgpu::Texture {
    let (w0, h0) = levels.first().map(|l| (l.0, l.1)).unwrap_or((1, 1));
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: w0, height: h0, depth_or_array_layers: 1 },
        mip_level_count: levels.len().max(1) as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (i, (w, h, bytes)) in levels.iter().enumerate() {
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: i as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            bytes,
            wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(texel_bytes * w), rows_per_image: Some(*h) },
            wgpu::Extent3d { width: *w, height: *h, depth_or_array_layers: 1 },
        );
    }
    texture
}

/// A single-level 2D render target of `size` (width, height, samples per pixel).
pub(crate) fn render_target(
    gpu: &Gpu,
    label: &str,
    size: (u32, u32, u32),
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    let (width, height, samples) = size;
    gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: usage | wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    })
}

impl Texture {
    /// Uploads pixels as sRGB (`Rgba8UnormSrgb`) or linear (`Rgba8Unorm`) data.
    pub fn from_pixels(gpu: &Gpu, pixels: &Pixels, space: ColorSpace, label: &str) -> Result<Texture> {
        let mut levels = vec![pixels.clone()];
        while let Some(last) = levels.last() {
            if last.width == 1 && last.height == 1 {
                break;
            }
            let next = last.half(space);
            levels.push(next);
        }
        let format = match space {
            ColorSpace::Srgb => wgpu::TextureFormat::Rgba8UnormSrgb,
            ColorSpace::Linear => wgpu::TextureFormat::Rgba8Unorm,
        };
        gpu.scoped("uploading a texture", || {
            let mips: Vec<(u32, u32, &[u8])> = levels.iter().map(|l| (l.width, l.height, &l.rgba[..])).collect();
            let texture = upload_mips(gpu, label, format, 4, &mips);
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            Texture { texture, view, space, width: pixels.width, height: pixels.height, gpu: gpu.id }
        })
    }

    /// Loads a PNG file. `space` must match the slot it is bound to (see `MaterialInstance::set_texture`).
    pub fn from_png(gpu: &Gpu, path: impl AsRef<Path>, space: ColorSpace) -> Result<Texture> {
        let p = path.as_ref();
        let pixels = Pixels::from_png(p)?;
        Self::from_pixels(gpu, &pixels, space, &p.display().to_string())
    }

    /// The 1x1 texture an unbound slot samples.
    pub fn fallback(gpu: &Gpu, kind: weft_interface::Fallback, space: ColorSpace) -> Result<Texture> {
        use weft_interface::Fallback as F;
        let rgba = match kind {
            F::Black => [0, 0, 0, 255],
            F::Grey => [128, 128, 128, 255],
            F::Normal => [128, 128, 255, 255],
            F::White => [255, 255, 255, 255],
        };
        Self::from_pixels(gpu, &Pixels::solid(rgba), space, kind.name())
    }
}

/// A linear RGBA float image (rows top to bottom).
#[derive(Clone, Debug)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<[f32; 4]>,
}

impl Image {
    pub fn pixel(&self, x: u32, y: u32) -> [f32; 4] {
        self.rgba[(y * self.width + x) as usize]
    }

    /// 16-bit PNG with linear values (no tone map, no sRGB encoding), for AOVs.
    pub fn write_png16(&self, path: &Path) -> Result<()> {
        let mut data = Vec::with_capacity(self.rgba.len() * 8);
        for p in &self.rgba {
            for c in p {
                let v = (c.clamp(0.0, 1.0) * 65535.0 + 0.5) as u16;
                data.extend_from_slice(&v.to_be_bytes());
            }
        }
        write_png(path, self.width, self.height, png::BitDepth::Sixteen, &data)
    }

    /// 8-bit sRGB PNG of an already display-referred image (values 0..1 linear -> sRGB).
    pub fn write_png8_srgb(&self, path: &Path) -> Result<()> {
        write_png(path, self.width, self.height, png::BitDepth::Eight, &self.srgb8())
    }

    /// The mean of each `factor` x `factor` block: a box-filtered picture `factor` times
    /// smaller on each side (the width and height must be multiples of it). Colour rendered
    /// over the transparent background is premultiplied, so the mean is the right filter.
    pub fn box_downsample(&self, factor: u32) -> Result<Image> {
        if factor == 0 || !self.width.is_multiple_of(factor) || !self.height.is_multiple_of(factor) {
            return Err(Error::Invalid(format!(
                "a {}x{} picture cannot be reduced by {factor}: its sides must be multiples of it",
                self.width, self.height
            )));
        }
        let (w, h, k) = (self.width / factor, self.height / factor, factor as usize);
        let scale = 1.0 / (k * k) as f32;
        let mut rgba = vec![[0.0f32; 4]; (w * h) as usize];
        for (y, row) in self.rgba.chunks_exact(self.width as usize).enumerate() {
            let out = &mut rgba[(y / k) * w as usize..][..w as usize];
            for (x, p) in row.iter().enumerate() {
                let o = &mut out[x / k];
                for c in 0..4 {
                    o[c] += p[c] * scale;
                }
            }
        }
        Ok(Image { width: w, height: h, rgba })
    }

    /// RGBA8: colour encoded sRGB, alpha linear, both clamped to 0..1.
    fn srgb8(&self) -> Vec<u8> {
        let mut data = Vec::with_capacity(self.rgba.len() * 4);
        for p in &self.rgba {
            for (i, c) in p.iter().enumerate() {
                let v = if i < 3 { linear_to_srgb(*c) } else { c.clamp(0.0, 1.0) };
                data.push((v * 255.0 + 0.5) as u8);
            }
        }
        data
    }

    /// Writes `frames` (display-linear, one size) as an animated PNG of 8-bit sRGB frames
    /// that loops forever at `fps` frames a second; every browser plays it, and a reader
    /// without APNG support shows the first frame. Written atomically.
    pub fn write_apng8_srgb(frames: &[Image], fps: u16, path: &Path) -> Result<()> {
        crate::files::check_writable(path)?;
        let first = frames.first().ok_or_else(|| Error::Invalid("an animated PNG needs a frame".into()))?;
        if let Some(odd) = frames.iter().find(|f| (f.width, f.height) != (first.width, first.height)) {
            return Err(Error::Invalid(format!(
                "animated PNG frames differ in size: {}x{} and {}x{}",
                first.width, first.height, odd.width, odd.height
            )));
        }
        let png_err = |e: png::EncodingError| Error::Write { path: path.to_path_buf(), message: e.to_string() };
        let mut encoded = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut encoded, first.width, first.height);
            enc.set_color(png::ColorType::Rgba);
            enc.set_depth(png::BitDepth::Eight);
            enc.set_compression(png::Compression::High);
            enc.set_animated(frames.len() as u32, 0).map_err(png_err)?;
            enc.set_frame_delay(1, fps.max(1)).map_err(png_err)?;
            let mut writer = enc.write_header().map_err(png_err)?;
            for f in frames {
                writer.write_image_data(&f.srgb8()).map_err(png_err)?;
            }
            writer.finish().map_err(png_err)?;
        }
        crate::files::write_atomic(path, &encoded)
    }

    /// Reads every frame of an RGBA PNG, animated or not, as its stored values over their
    /// largest (as [`Image::read_png_linear`] does: colour still sRGB-encoded in a picture
    /// weft wrote, alpha linear).
    pub fn read_png_frames(path: &Path) -> Result<Vec<Image>> {
        read_png(path, None)
    }

    /// Reads a PNG written by [`Image::write_png16`] (or any RGBA PNG) back as linear values
    /// (its first frame, if it is animated).
    pub fn read_png_linear(path: &Path) -> Result<Image> {
        let mut frames = read_png(path, Some(1))?;
        Ok(frames.remove(0))
    }
}

/// Largest OpenEXR file [`read_exr`] reads.
pub const MAX_EXR_BYTES: u64 = 512 << 20;

/// Writes `layers` as one OpenEXR file: each a named layer of linear RGBA half floats (the
/// renderer's target is `Rgba16Float`, so nothing is lost), ZIP-compressed, colour as the
/// renderer wrote it (premultiplied by coverage, as OpenEXR expects). One layer is written
/// as a plain RGBA image that every EXR reader opens; several as a multi-part file, one part
/// named by each layer. The file is replaced atomically.
pub fn write_exr(path: &Path, layers: &[(&str, &Image)]) -> Result<()> {
    use exr::meta::attribute::ChannelDescription as Channel;
    /// Half-float RGBA, and the four channels' descriptions.
    type Texel = (f16, f16, f16, f16);
    type RgbaChannels = (Channel, Channel, Channel, Channel);
    use exr::prelude::{
        f16, Encoding, ImageAttributes, IntegerBounds, Layer, LayerAttributes, SpecificChannels, Vec2, WritableImage,
    };
    crate::files::check_writable(path)?;
    let err = |m: String| Error::Write { path: path.to_path_buf(), message: m };
    let (first_name, first) = layers.first().ok_or_else(|| err("no image to write".into()))?;
    let size = (first.width as usize, first.height as usize);
    /// One layer; the same closure type for every image, so the layers fit in one list.
    fn layer<'i>(
        name: Option<&str>,
        img: &'i Image,
    ) -> Layer<SpecificChannels<impl Fn(Vec2<usize>) -> Texel + Sync + 'i, RgbaChannels>> {
        let w = img.width as usize;
        let attributes = match name {
            Some(n) => LayerAttributes::named(n),
            None => LayerAttributes::default(),
        };
        Layer::new(
            (w, img.height as usize),
            attributes,
            Encoding::SMALL_LOSSLESS,
            SpecificChannels::rgba(move |p: Vec2<usize>| {
                let [r, g, b, a] = img.rgba[p.y() * w + p.x()];
                (f16::from_f32(r), f16::from_f32(g), f16::from_f32(b), f16::from_f32(a))
            }),
        )
    }
    let named = layers.len() > 1;
    let mut list = vec![layer(named.then_some(*first_name), first)];
    for (name, img) in &layers[1..] {
        if (img.width as usize, img.height as usize) != size {
            return Err(err(format!(
                "layer `{name}` is {}x{}, `{first_name}` {}x{}",
                img.width, img.height, size.0, size.1
            )));
        }
        list.push(layer(Some(name), img));
    }
    let image = exr::image::Image::from_layers(ImageAttributes::new(IntegerBounds::from_dimensions(size)), list);
    let mut bytes = std::io::Cursor::new(Vec::new());
    image.write().to_buffered(&mut bytes).map_err(|e| err(e.to_string()))?;
    crate::files::write_atomic(path, bytes.get_ref())
}

/// Reads every RGBA layer of an OpenEXR file as linear values: (layer name, image), the
/// unnamed layer as `""`. Each layer needs `R`, `G` and `B` (a missing `A` reads as 1),
/// at most [`MAX_TEXTURE_SIDE`] pixels on a side; the file must be a regular file of at most
/// [`MAX_EXR_BYTES`].
pub fn read_exr(path: &Path) -> Result<Vec<(String, Image)>> {
    exr_layers(crate::files::read_bounded(path, MAX_EXR_BYTES)?, path)
}

/// [`read_exr`] of a file already read; `path` names it in errors.
pub(crate) fn exr_layers(bytes: Vec<u8>, path: &Path) -> Result<Vec<(String, Image)>> {
    use exr::prelude::{ReadChannels, ReadLayers, Vec2};
    let err = |m: String| Error::Exr { path: path.display().to_string(), message: m };
    // The header first: a layer's size decides what is allocated below.
    let meta =
        exr::meta::MetaData::read_from_buffered(std::io::Cursor::new(&bytes), false).map_err(|e| err(e.to_string()))?;
    for h in &meta.headers {
        let (w, hgt) = (h.layer_size.width(), h.layer_size.height());
        if w == 0 || hgt == 0 || w > MAX_TEXTURE_SIDE as usize || hgt > MAX_TEXTURE_SIDE as usize {
            return Err(err(format!("a layer is {w}x{hgt}; at most {MAX_TEXTURE_SIDE} pixels on a side are read")));
        }
    }
    let image = exr::prelude::read()
        .no_deep_data()
        .largest_resolution_level()
        .rgba_channels(
            |size, _| Image {
                width: size.width() as u32,
                height: size.height() as u32,
                rgba: vec![[0.0; 4]; size.width() * size.height()],
            },
            |img: &mut Image, p: Vec2<usize>, (r, g, b, a): (f32, f32, f32, f32)| {
                let i = p.y() * img.width as usize + p.x();
                img.rgba[i] = [r, g, b, a];
            },
        )
        .all_layers()
        .all_attributes()
        .from_buffered(std::io::Cursor::new(bytes))
        .map_err(|e| err(e.to_string()))?;
    let mut out = Vec::new();
    for l in image.layer_data {
        let name = l.attributes.layer_name.map(|n| n.to_string()).unwrap_or_default();
        out.push((name, l.channel_data.pixels));
    }
    Ok(out)
}

/// The first `limit` frames (all without one; at least one) of an 8- or 16-bit RGBA PNG, as
/// its stored values over their largest.
fn read_png(path: &Path, limit: Option<u32>) -> Result<Vec<Image>> {
    let err = |m: String| Error::Png { path: path.display().to_string(), message: m };
    let bytes = crate::files::read_bounded(path, crate::files::MAX_PNG_BYTES)?;
    let limits = png::Limits { bytes: (MAX_TEXTURE_SIDE * MAX_TEXTURE_SIDE * 8) as usize };
    let decoder = png::Decoder::new_with_limits(std::io::Cursor::new(bytes), limits);
    let mut reader = decoder.read_info().map_err(|e| err(e.to_string()))?;
    let count = reader.info().animation_control().map_or(1, |a| a.num_frames).max(1);
    let count = limit.map_or(count, |l| count.min(l));
    let size = reader.output_buffer_size().ok_or_else(|| err("image too large".into()))?;
    let mut buf = vec![0; size];
    let mut frames = Vec::new();
    for _ in 0..count {
        let info = reader.next_frame(&mut buf).map_err(|e| err(e.to_string()))?;
        if info.color_type != png::ColorType::Rgba {
            return Err(err("expected RGBA".into()));
        }
        let data = &buf[..info.buffer_size()];
        let rgba = match info.bit_depth {
            png::BitDepth::Sixteen => data
                .chunks_exact(8)
                .map(|c| std::array::from_fn(|i| u16::from_be_bytes([c[2 * i], c[2 * i + 1]]) as f32 / 65535.0))
                .collect(),
            png::BitDepth::Eight => {
                data.chunks_exact(4).map(|c| std::array::from_fn(|i| c[i] as f32 / 255.0)).collect()
            }
            d => return Err(err(format!("unsupported bit depth {d:?}"))),
        };
        frames.push(Image { width: info.width, height: info.height, rgba });
    }
    Ok(frames)
}

fn write_png(path: &Path, w: u32, h: u32, depth: png::BitDepth, data: &[u8]) -> Result<()> {
    crate::files::check_writable(path)?;
    let png_err = |e: png::EncodingError| Error::Write { path: path.to_path_buf(), message: e.to_string() };
    let mut encoded = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut encoded, w, h);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(depth);
        let mut writer = enc.write_header().map_err(png_err)?;
        writer.write_image_data(data).map_err(png_err)?;
        writer.finish().map_err(png_err)?;
    }
    crate::files::write_atomic(path, &encoded)
}
