//! Headless rendering: an HDR (`Rgba16Float`) target, draws in queue order (opaque front to
//! back, then transparent back to front), shells as one instanced draw, readback to a
//! linear float [`Image`], and a tone map for beauty output.

use crate::environment::{EnvironmentMap, Prepared, ShAmbient};
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::library::{Library, MaterialInstance};
use crate::manifest::{
    BlendFactor, BlendOp, Cull, Fallback, MaterialInfo, PassInfo, StructInfo, TextureDimension, VariantInfo,
    GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL,
};
use crate::mesh::{Mesh, Vertex};
use crate::pipeline_cache::{PipelineCache, ShaderSource};
use crate::scene::{Aov, Environment, Scene};
use crate::texture::{ColorSpace, Image, Texture};
use glam::{Mat4, Vec3};
use std::collections::HashMap;
use std::sync::Arc;
use weft_interface::{SamplerState, ENVIRONMENT_BINDING, ENVIRONMENT_SAMPLER_BINDING, UNIFORM_BINDING};

mod output;
mod pipelines;

use output::read_back;
pub use output::{display_beauty, tone_map, write_png, write_turntable};
use pipelines::{sampler_descriptor, sampler_entry, texture_entry, uniform_entry};

pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// An environment's prefiltered mip chain on the GPU, and which map it was made from.
struct EnvironmentGpu {
    /// `None`: the procedural sky.
    source: Option<Arc<EnvironmentMap>>,
    texture: Texture,
    mips: u32,
    /// Its diffuse ambient at multiplier 1.
    sh: ShAmbient,
}

impl EnvironmentGpu {
    /// Half floats: a value above f16's largest (65504, a sun in a photographed map) is
    /// clamped to it, not turned into infinity.
    fn upload(gpu: &Gpu, source: Option<Arc<EnvironmentMap>>, prepared: &Prepared) -> Result<Self> {
        let Prepared { levels, sh } = prepared;
        let sh = *sh;
        gpu.scoped("uploading the environment", || {
            let data: Vec<Vec<u16>> = levels
                .iter()
                .map(|(_, _, px)| {
                    px.iter()
                        .flat_map(|p| p.map(|c| half::f16::from_f32(c.min(half::f16::MAX.to_f32())).to_bits()))
                        .collect()
                })
                .collect();
            let mips: Vec<(u32, u32, &[u8])> =
                levels.iter().zip(&data).map(|((w, h, _), d)| (*w, *h, bytemuck::cast_slice(d))).collect();
            let texture =
                crate::texture::upload_mips(gpu, "weft environment", wgpu::TextureFormat::Rgba16Float, 8, &mips);
            let view = texture.create_view(&Default::default());
            let texture = Texture {
                texture,
                view,
                space: ColorSpace::Linear,
                width: levels[0].0,
                height: levels[0].1,
                gpu: gpu.id,
            };
            EnvironmentGpu { source, texture, mips: levels.len() as u32, sh }
        })
    }
}

/// Renders scenes with one GPU.
pub struct Renderer<'g> {
    gpu: &'g Gpu,
    frame_layout: wgpu::BindGroupLayout,
    draw_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    env_sampler: wgpu::Sampler,
    /// The environment last drawn with (the procedural sky at first).
    environment: EnvironmentGpu,
    fallbacks: HashMap<(Fallback, bool), Texture>,
    /// What the last `render` issued.
    pub stats: DrawStats,
    /// How shell passes are drawn (default [`ShellDraws::Instanced`]).
    pub shell_draws: ShellDraws,
    /// CPU time the last `render` spent recording and finishing its command buffer (the
    /// pass's binds and draws, and the copy back), in seconds: the cost instancing saves.
    pub record_seconds: f64,
    /// Which of the library's files the pipelines are made from (default WGSL).
    pub shader_source: ShaderSource,
    /// The driver's pipeline cache, when one was loaded ([`Renderer::load_pipeline_cache`]).
    pipeline_cache: Option<wgpu::PipelineCache>,
    /// Samples per pixel of the colour and depth targets (1: no MSAA; see
    /// [`Renderer::set_samples`]).
    samples: u32,
}

/// What [`Renderer::uniform_bytes`] gives.
#[derive(Clone, Debug)]
pub struct UniformBytes {
    /// `FrameUniforms` at the manifest's offsets.
    pub frame: Vec<u8>,
    /// Every draw, in drawing order.
    pub draws: Vec<DrawBytes>,
}

/// One draw's [`UniformBytes`].
#[derive(Clone, Debug)]
pub struct DrawBytes {
    /// Index of the object in the scene.
    pub object: usize,
    /// Index of the pass in its variant's passes.
    pub pass: usize,
    /// Instances drawn (shell layers; 1 for a plain pass).
    pub instances: u32,
    /// `DrawUniforms` at the manifest's offsets.
    pub bytes: Vec<u8>,
}

/// How a shell pass (`instances` > 1) issues its layers. Both give the same image: the vertex stage
/// takes the layer from the instance index, which counts from `first_instance`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShellDraws {
    /// One instanced draw of every layer.
    #[default]
    Instanced,
    /// One draw per layer (what an engine without instancing would do; for comparison).
    Separate,
}

/// Counts of the last frame's GPU commands.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawStats {
    /// `draw_indexed` calls.
    pub draw_calls: u32,
    /// Instances over all draws (shells count one per layer).
    pub instances: u32,
}

/// Writes `bytes` at `offset`, growing nothing: fields outside `buf` are an error.
fn put(buf: &mut [u8], offset: Option<u32>, bytes: &[u8], what: &str) -> Result<()> {
    let off = offset.ok_or_else(|| Error::Invalid(format!("the manifest lacks the field `{what}`")))? as usize;
    let end = off + bytes.len();
    if end > buf.len() {
        return Err(Error::Invalid(format!("field `{what}` lies outside its struct")));
    }
    buf[off..end].copy_from_slice(bytes);
    Ok(())
}

fn struct_info<'a>(lib: &'a Library, name: &str) -> Result<&'a StructInfo> {
    lib.manifest
        .engine
        .structs
        .get(name)
        .and_then(Option::as_ref)
        .ok_or_else(|| Error::Invalid(format!("the manifest lacks struct `{name}`")))
}

pub use crate::environment::sky;

impl<'g> Renderer<'g> {
    pub fn new(gpu: &'g Gpu) -> Result<Renderer<'g>> {
        let (frame_layout, draw_layout, sampler, env_sampler) = gpu.scoped("creating the renderer", || {
            let frame_layout = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("weft frame"),
                entries: &[
                    uniform_entry(UNIFORM_BINDING),
                    texture_entry(ENVIRONMENT_BINDING, false),
                    sampler_entry(ENVIRONMENT_SAMPLER_BINDING),
                ],
            });
            let draw_layout = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("weft draw"),
                entries: &[uniform_entry(UNIFORM_BINDING)],
            });
            let sampler = gpu.device.create_sampler(&sampler_descriptor(&SamplerState::MATERIAL_TEXTURE));
            let env_sampler = gpu.device.create_sampler(&sampler_descriptor(&SamplerState::ENVIRONMENT));
            (frame_layout, draw_layout, sampler, env_sampler)
        })?;
        let environment = EnvironmentGpu::upload(gpu, None, crate::environment::sky_prepared())?;
        Ok(Renderer {
            gpu,
            frame_layout,
            draw_layout,
            sampler,
            env_sampler,
            environment,
            fallbacks: HashMap::new(),
            stats: DrawStats::default(),
            shell_draws: ShellDraws::default(),
            record_seconds: 0.0,
            shader_source: ShaderSource::Wgsl,
            pipeline_cache: None,
            samples: 1,
        })
    }

    /// The sample counts this device renders weft's targets with (RGBA16F colour and
    /// Depth32Float depth, resolved): 1 and 4 everywhere (WebGPU's core), and 2, 8 or 16
    /// where the adapter supports them for both formats.
    pub fn supported_samples(&self) -> Vec<u32> {
        if !self.gpu.device.features().contains(wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES) {
            return vec![1, 4];
        }
        let color = self.gpu.adapter.get_texture_format_features(COLOR_FORMAT).flags;
        let depth = self.gpu.adapter.get_texture_format_features(DEPTH_FORMAT).flags;
        let resolves = color.contains(wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE);
        let usable =
            |n: u32| n == 1 || (resolves && color.sample_count_supported(n) && depth.sample_count_supported(n));
        [1, 2, 4, 8, 16].into_iter().filter(|&n| usable(n)).collect()
    }

    /// Renders with `samples` samples per pixel (multisample anti-aliasing: edges and
    /// silhouettes; the shading is still once per pixel), resolved to one before read-back.
    /// A count the device does not support ([`Renderer::supported_samples`]) is an
    /// [`Error::Limit`] that lists those it does. Pipelines are made per sample count.
    pub fn set_samples(&mut self, samples: u32) -> Result<()> {
        let supported = self.supported_samples();
        if !supported.contains(&samples) {
            let list: Vec<String> = supported.iter().map(u32::to_string).collect();
            return Err(Error::Limit(format!(
                "{samples} samples per pixel: this device renders with {} ({})",
                list.join(", "),
                self.gpu.describe()
            )));
        }
        self.samples = samples;
        Ok(())
    }

    /// Samples per pixel ([`Renderer::set_samples`]; 1 by default).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Makes `env` the bound environment: prefiltered and uploaded once per map (the same
    /// `Arc` is reused; the procedural sky is kept from `new`).
    fn use_environment(&mut self, env: &Environment) -> Result<()> {
        let same = match (&env.map, &self.environment.source) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        };
        if !same {
            self.environment = match &env.map {
                Some(map) => EnvironmentGpu::upload(self.gpu, Some(map.clone()), &map.prepare())?,
                None => EnvironmentGpu::upload(self.gpu, None, crate::environment::sky_prepared())?,
            };
        }
        Ok(())
    }

    /// The library's cache of GPU objects, emptied first if they belong to another device.
    pub(crate) fn cache<'l>(&self, lib: &'l Library) -> Result<std::sync::MutexGuard<'l, PipelineCache>> {
        let mut c = lib.cache.lock().map_err(|_| Error::Invalid("pipeline cache poisoned".into()))?;
        c.for_gpu(self.gpu.id);
        Ok(c)
    }

    fn fallback(&mut self, kind: Fallback, space: ColorSpace) -> Result<Texture> {
        let key = (kind, space == ColorSpace::Srgb);
        if let Some(t) = self.fallbacks.get(&key) {
            return Ok(t.clone());
        }
        let t = Texture::fallback(self.gpu, kind, space)?;
        self.fallbacks.insert(key, t.clone());
        Ok(t)
    }

    fn frame_bytes(&self, lib: &Library, scene: &Scene, aspect: f32) -> Result<Vec<u8>> {
        let info = struct_info(lib, "FrameUniforms")?;
        let light = struct_info(lib, "PointLight")?;
        let mut b = vec![0u8; info.size as usize];
        let f = |v: f32| v.to_le_bytes();
        let v3 = |v: Vec3| bytemuck::cast::<[f32; 3], [u8; 12]>(v.into());
        put(
            &mut b,
            info.offset("view_proj"),
            bytemuck::cast_slice(&scene.camera.view_proj(aspect).to_cols_array()),
            "view_proj",
        )?;
        put(&mut b, info.offset("camera_position"), &v3(scene.camera.eye()), "camera_position")?;
        put(&mut b, info.offset("time"), &f(scene.time), "time")?;
        put(&mut b, info.offset("camera_direction"), &v3(scene.camera.direction()), "camera_direction")?;
        put(
            &mut b,
            info.offset("orthographic"),
            &u32::from(scene.camera.is_orthographic()).to_le_bytes(),
            "orthographic",
        )?;
        put(
            &mut b,
            info.offset("main_light_direction"),
            &v3(scene.main_light.direction.normalize_or(Vec3::Y)),
            "main_light_direction",
        )?;
        put(&mut b, info.offset("main_light_color"), &v3(scene.main_light.color), "main_light_color")?;
        let lights = scene.point_lights.len().min(4);
        put(&mut b, info.offset("point_light_count"), &(lights as u32).to_le_bytes(), "point_light_count")?;
        put(&mut b, info.offset("environment_intensity"), &f(scene.environment.intensity), "environment_intensity")?;
        put(&mut b, info.offset("ambient"), &v3(scene.ambient), "ambient")?;
        put(&mut b, info.offset("environment_mips"), &f(self.environment.mips as f32), "environment_mips")?;
        put(&mut b, info.offset("debug_output"), &scene.aov.code().to_le_bytes(), "debug_output")?;
        // A library compiled before the harmonics existed has no such field and never reads it.
        if let Some(at) = info.offset("ambient_sh") {
            put(&mut b, Some(at), &self.environment.sh.scaled(scene.environment.ambient).bytes(), "ambient_sh")?;
        }
        let base =
            info.offset("point_lights").ok_or_else(|| Error::Invalid("the manifest lacks `point_lights`".into()))?;
        for (i, l) in scene.point_lights.iter().take(4).enumerate() {
            let at = |name: &str| light.offset(name).map(|o| base + i as u32 * light.size + o);
            put(&mut b, at("position"), &v3(l.position), "position")?;
            put(&mut b, at("range"), &f(l.range), "range")?;
            put(&mut b, at("color"), &v3(l.color), "color")?;
        }
        Ok(b)
    }

    fn draw_bytes(&self, lib: &Library, model: Mat4, shells: u32) -> Result<Vec<u8>> {
        let info = struct_info(lib, "DrawUniforms")?;
        let mut b = vec![0u8; info.size as usize];
        put(&mut b, info.offset("model"), bytemuck::cast_slice(&model.to_cols_array()), "model")?;
        let normal = model.inverse().transpose();
        put(&mut b, info.offset("normal_matrix"), bytemuck::cast_slice(&normal.to_cols_array()), "normal_matrix")?;
        put(&mut b, info.offset("shell_count"), &shells.to_le_bytes(), "shell_count")?;
        Ok(b)
    }

    fn material_bind_group(&mut self, lib: &Library, m: &MaterialInstance) -> Result<wgpu::BindGroup> {
        let layout = self.material_layout(lib, &m.info)?;
        let mut views = Vec::new();
        for (i, t) in m.info.textures.iter().enumerate() {
            let tex = match m.bound_texture(i) {
                Some(bound) if bound.gpu != self.gpu.id => {
                    return Err(Error::Invalid(format!(
                        "texture `{}` of `{}` was created on another GPU device than this renderer's",
                        t.name, m.info.name
                    )))
                }
                Some(bound) => bound.clone(),
                None => self.fallback(t.fallback, t.color)?,
            };
            views.push((t.binding, t.sampler_binding, tex));
        }
        let gpu = self.gpu;
        let sampler = &self.sampler;
        gpu.scoped("binding a material", || {
            let block = m
                .info
                .uniform_block
                .as_ref()
                .map(|_| gpu.buffer("material block", m.block_bytes(), wgpu::BufferUsages::UNIFORM));
            let mut entries = Vec::new();
            if let Some(b) = &block {
                entries.push(wgpu::BindGroupEntry { binding: UNIFORM_BINDING, resource: b.as_entire_binding() });
            }
            for (tb, sb, tex) in &views {
                entries.push(wgpu::BindGroupEntry {
                    binding: *tb,
                    resource: wgpu::BindingResource::TextureView(&tex.view),
                });
                entries.push(wgpu::BindGroupEntry { binding: *sb, resource: wgpu::BindingResource::Sampler(sampler) });
            }
            gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some(&m.info.name),
                layout: &layout,
                entries: &entries,
            })
        })
    }

    /// Renders `scene` at `width` x `height`: the linear HDR image (for beauty) or the AOV
    /// the scene selects, background alpha 0.
    /// Whether this device can render a `width` x `height` image: within 1..=8192, the
    /// device's largest 2D texture and its largest buffer (the read-back holds 8 bytes per
    /// pixel, rows padded to 256 bytes). A size past a limit is an [`Error::Limit`] naming it.
    pub fn check_size(&self, width: u32, height: u32) -> Result<()> {
        let limits = self.gpu.device.limits();
        let side = 8192.min(limits.max_texture_dimension_2d);
        if width == 0 || height == 0 || width > side || height > side {
            return Err(Error::Limit(format!(
                "image size {width}x{height} is outside 1..={side} (the largest texture this device renders to)"
            )));
        }
        let bytes = u64::from((width * 8).div_ceil(256) * 256) * u64::from(height);
        if bytes > limits.max_buffer_size {
            // The largest square image that fits.
            let mut n = ((limits.max_buffer_size / 8) as f64).sqrt() as u32;
            while n > 1 && u64::from((n * 8).div_ceil(256) * 256) * u64::from(n) > limits.max_buffer_size {
                n -= 1;
            }
            return Err(Error::Limit(format!(
                "image size {width}x{height} needs a {bytes}-byte read-back buffer; this device allows at most {} \
                 bytes (the largest square image is {n}x{n})",
                limits.max_buffer_size
            )));
        }
        Ok(())
    }

    /// Renders `scene` at `width` x `height`: the draw list in queue order, each draw's
    /// pipeline and bind groups, one forward pass, and the HDR image read back (linear RGBA,
    /// from the f16 target).
    /// The uniform bytes [`Renderer::render`] uploads for `scene` at `width` x `height`:
    /// `FrameUniforms`, and per draw in drawing order its object, pass, instance count and
    /// `DrawUniforms` (material blocks are [`MaterialInstance::block_bytes`]). For engines
    /// checking their own bytes against weft-runtime's, and for the desktop-GL test.
    pub fn uniform_bytes(&mut self, lib: &Library, scene: &Scene, width: u32, height: u32) -> Result<UniformBytes> {
        self.check_size(width, height)?;
        self.use_environment(&scene.environment)?;
        let mut draws = Vec::new();
        for d in draw_list(scene)? {
            let o = &scene.objects[d.object];
            draws.push(DrawBytes {
                object: d.object,
                pass: d.pass,
                instances: d.instances,
                bytes: self.draw_bytes(lib, o.transform, d.shells)?,
            });
        }
        Ok(UniformBytes { frame: self.frame_bytes(lib, scene, width as f32 / height as f32)?, draws })
    }

    pub fn render(&mut self, lib: &Library, scene: &Scene, width: u32, height: u32) -> Result<Image> {
        let UniformBytes { frame: frame_bytes, draws } = self.uniform_bytes(lib, scene, width, height)?;
        let mut prepared = Vec::new();
        for d in draws {
            let o = &scene.objects[d.object];
            prepared.push(PreparedDraw {
                pipeline: self.pipeline(lib, &o.material, d.pass)?,
                material: self.material_bind_group(lib, &o.material)?,
                draw_bytes: d.bytes,
                object: d.object,
                instances: d.instances,
            });
        }
        let meshes: Vec<Arc<Mesh>> = scene.objects.iter().map(|o| o.mesh.clone()).collect();
        let padded = (width * 8).div_ceil(256) * 256;
        let mut stats = DrawStats::default();
        let mut record_seconds = 0.0;
        let gpu = self.gpu;
        let readback = gpu.scoped("rendering", || {
            self.encode(&prepared, &meshes, &frame_bytes, (width, height, padded), &mut stats, &mut record_seconds)
        })?;
        let image = read_back(gpu, readback, width, height, padded)?;
        self.stats = stats;
        self.record_seconds = record_seconds;
        Ok(image)
    }

    /// `scene` rendered at `factor` times the size on each side and box-filtered down to
    /// `width` x `height` ([`Image::box_downsample`]): `factor`² shaded samples per pixel, the
    /// reference anti-aliasing is measured against (issue 24). Everything a shader derives
    /// from its pixel footprint (mip levels, derivatives) sees the finer pixels.
    pub fn render_supersampled(
        &mut self,
        lib: &Library,
        scene: &Scene,
        width: u32,
        height: u32,
        factor: u32,
    ) -> Result<Image> {
        if !(1..=16).contains(&factor) {
            return Err(Error::Invalid(format!("supersampling by {factor}: expected 1 to 16 per side")));
        }
        let (w, h) = (width.saturating_mul(factor), height.saturating_mul(factor));
        self.check_size(w, h).map_err(|e| Error::Limit(format!("supersampling {width}x{height} by {factor}: {e}")))?;
        self.render(lib, scene, w, h)?.box_downsample(factor)
    }

    /// Records the forward pass over `prepared` and the copy into a read-back buffer, and
    /// submits them; returns that buffer. `size` is (width, height, padded bytes per row).
    fn encode(
        &self,
        prepared: &[PreparedDraw],
        meshes: &[Arc<Mesh>],
        frame_bytes: &[u8],
        size: (u32, u32, u32),
        stats: &mut DrawStats,
        record_seconds: &mut f64,
    ) -> wgpu::Buffer {
        let (width, height, _) = size;
        let gpu = self.gpu;
        let targets = Targets::new(gpu, width, height, self.samples);
        let frame_group = self.frame_group(frame_bytes);
        let mesh_bufs: Vec<(wgpu::Buffer, wgpu::Buffer, u32)> = meshes
            .iter()
            .map(|m| {
                let vb = gpu.buffer("vertices", bytemuck::cast_slice(&m.vertices), wgpu::BufferUsages::VERTEX);
                let ib = gpu.buffer("indices", bytemuck::cast_slice(&m.indices), wgpu::BufferUsages::INDEX);
                (vb, ib, m.indices.len() as u32)
            })
            .collect();
        let draw_groups: Vec<wgpu::BindGroup> = prepared
            .iter()
            .map(|d| {
                let buf = gpu.buffer("draw", &d.draw_bytes, wgpu::BufferUsages::UNIFORM);
                gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("draw"),
                    layout: &self.draw_layout,
                    entries: &[wgpu::BindGroupEntry { binding: UNIFORM_BINDING, resource: buf.as_entire_binding() }],
                })
            })
            .collect();
        let recording = std::time::Instant::now();
        let mut encoder = gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("weft") });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("weft forward"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: targets.multisampled.as_ref().map_or(&targets.color_view, |(_, v)| v),
                    depth_slice: None,
                    resolve_target: targets.multisampled.as_ref().map(|_| &targets.color_view),
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &targets.depth_view,
                    depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(GROUP_FRAME, &frame_group, &[]);
            for (d, draw_group) in prepared.iter().zip(&draw_groups) {
                self.draw(&mut pass, d, &mesh_bufs[d.object], draw_group, stats);
            }
        }
        let readback = self.copy_out(&mut encoder, &targets.color, size);
        let commands = encoder.finish();
        *record_seconds = recording.elapsed().as_secs_f64();
        gpu.queue.submit([commands]);
        readback
    }

    /// The frame's bind group: its uniforms (`frame_bytes`), the environment and its sampler.
    fn frame_group(&self, frame_bytes: &[u8]) -> wgpu::BindGroup {
        let frame_buf = self.gpu.buffer("frame", frame_bytes, wgpu::BufferUsages::UNIFORM);
        self.gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("frame"),
            layout: &self.frame_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: UNIFORM_BINDING, resource: frame_buf.as_entire_binding() },
                wgpu::BindGroupEntry {
                    binding: ENVIRONMENT_BINDING,
                    resource: wgpu::BindingResource::TextureView(&self.environment.texture.view),
                },
                wgpu::BindGroupEntry {
                    binding: ENVIRONMENT_SAMPLER_BINDING,
                    resource: wgpu::BindingResource::Sampler(&self.env_sampler),
                },
            ],
        })
    }

    /// One prepared pass of one object: its pipeline and groups, and its instances as one
    /// instanced draw or one draw each ([`ShellDraws`]).
    fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        d: &PreparedDraw,
        (vb, ib, count): &(wgpu::Buffer, wgpu::Buffer, u32),
        draw_group: &wgpu::BindGroup,
        stats: &mut DrawStats,
    ) {
        let instances = d.instances;
        pass.set_pipeline(&d.pipeline);
        pass.set_bind_group(GROUP_MATERIAL, &d.material, &[]);
        pass.set_bind_group(GROUP_DRAW, draw_group, &[]);
        pass.set_vertex_buffer(0, vb.slice(..));
        pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
        // Shells: one instanced draw; the vertex stage takes the layer from the instance.
        match self.shell_draws {
            ShellDraws::Instanced => {
                pass.draw_indexed(0..*count, 0, 0..instances);
                stats.draw_calls += 1;
            }
            ShellDraws::Separate => {
                for layer in 0..instances {
                    pass.draw_indexed(0..*count, 0, layer..layer + 1);
                    stats.draw_calls += 1;
                }
            }
        }
        stats.instances += instances;
    }

    /// Copies the resolved colour target into a buffer the CPU maps (`size`: width, height,
    /// bytes per row padded to wgpu's alignment).
    fn copy_out(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        color: &wgpu::Texture,
        size: (u32, u32, u32),
    ) -> wgpu::Buffer {
        let (width, height, padded) = size;
        let readback = self.gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: (padded * height) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: color,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        readback
    }
}

/// A frame's render targets: the single-sampled colour that is read back, the depth, and
/// with MSAA the multisampled colour that resolves into it.
struct Targets {
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    /// Depth, with the frame's sample count.
    depth_view: wgpu::TextureView,
    /// With more than one sample: the multisampled colour (resolved into `color`).
    multisampled: Option<(wgpu::Texture, wgpu::TextureView)>,
}

impl Targets {
    fn new(gpu: &Gpu, width: u32, height: u32, samples: u32) -> Targets {
        use crate::texture::render_target;
        let color = render_target(gpu, "weft hdr", (width, height, 1), COLOR_FORMAT, wgpu::TextureUsages::COPY_SRC);
        let depth =
            render_target(gpu, "weft depth", (width, height, samples), DEPTH_FORMAT, wgpu::TextureUsages::empty());
        let multisampled = (samples > 1).then(|| {
            let t = render_target(
                gpu,
                "weft hdr msaa",
                (width, height, samples),
                COLOR_FORMAT,
                wgpu::TextureUsages::empty(),
            );
            let v = t.create_view(&Default::default());
            (t, v)
        });
        Targets {
            color_view: color.create_view(&Default::default()),
            color,
            depth_view: depth.create_view(&Default::default()),
            multisampled,
        }
    }
}

/// One draw of a frame: one pass of one object.
struct Draw {
    queue: i32,
    /// From the camera to the object's centre (for sorting).
    distance: f32,
    object: usize,
    pass: usize,
    instances: u32,
    /// Shell count for the draw uniforms (0 for a pass without shells).
    shells: u32,
}

/// A draw with its pipeline, material bind group and draw-uniform bytes.
struct PreparedDraw {
    pipeline: Arc<wgpu::RenderPipeline>,
    material: wgpu::BindGroup,
    draw_bytes: Vec<u8>,
    object: usize,
    instances: u32,
}

/// Every pass of every object, in drawing order ([`weft_interface::draw_order`]).
fn draw_list(scene: &Scene) -> Result<Vec<Draw>> {
    let eye = scene.camera.eye();
    let mut draws = Vec::new();
    for (oi, o) in scene.objects.iter().enumerate() {
        let variant = o.material.variant()?;
        let center = o.transform.transform_point3(o.mesh.center());
        for (pi, p) in o.material.info.passes_of(variant).iter().enumerate() {
            // The manifest's shell_count, or the scene's own layer count for a shell pass.
            let shells = if p.shells { o.shells.unwrap_or(p.shell_count).max(1) } else { p.shell_count };
            draws.push(Draw {
                queue: p.queue,
                distance: (center - eye).length(),
                object: oi,
                pass: pi,
                instances: shells.max(1),
                shells,
            });
        }
    }
    let key =
        |d: &Draw| weft_interface::DrawKey { queue: d.queue, distance: d.distance, object: d.object, pass: d.pass };
    draws.sort_by(|a, b| weft_interface::draw_order(&key(a), &key(b)));
    Ok(draws)
}
