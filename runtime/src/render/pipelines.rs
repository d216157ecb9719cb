//! The renderer's GPU objects for a variant's pass: bind group layouts and samplers, the
//! shader module (WGSL or SPIR-V, passthrough where the device has it), the pipeline with its
//! pass state, and the driver's pipeline cache kept between runs.

use super::*;

/// The entry points of `source`'s files, as the library's conventions name them.
fn entry_points(source: ShaderSource, lib: &Library) -> Result<weft_interface::EntryPoints> {
    let target = source.target();
    lib.manifest.conventions.get(target.name()).map(|c| c.entry_points.clone()).ok_or_else(|| Error::MissingShader {
        path: "manifest.json".into(),
        message: format!("the library has no conventions for {target} (it was built without that target)"),
    })
}

pub(super) fn uniform_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

pub(super) fn texture_entry(binding: u32, cube: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: if cube { wgpu::TextureViewDimension::Cube } else { wgpu::TextureViewDimension::D2 },
            multisampled: false,
        },
        count: None,
    }
}

pub(super) fn sampler_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
        count: None,
    }
}

/// The frame, material and draw layouts placed at their group numbers (the interface's).
fn group_order([frame, material, draw]: [&wgpu::BindGroupLayout; 3]) -> [Option<&wgpu::BindGroupLayout>; 3] {
    let mut out = [None; 3];
    for (group, layout) in [(GROUP_FRAME, frame), (GROUP_MATERIAL, material), (GROUP_DRAW, draw)] {
        out[group as usize] = Some(layout);
    }
    out
}

/// The sampler the manifest's state describes.
pub(super) fn sampler_descriptor(state: &SamplerState) -> wgpu::SamplerDescriptor<'static> {
    use weft_interface::{AddressMode, FilterMode};
    let address = |m| match m {
        AddressMode::Repeat => wgpu::AddressMode::Repeat,
        AddressMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        AddressMode::MirrorRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    let filter = |f| match f {
        FilterMode::Nearest => wgpu::FilterMode::Nearest,
        FilterMode::Linear => wgpu::FilterMode::Linear,
    };
    wgpu::SamplerDescriptor {
        label: Some("weft sampler"),
        address_mode_u: address(state.address_mode_u),
        address_mode_v: address(state.address_mode_v),
        address_mode_w: address(state.address_mode_u),
        mag_filter: filter(state.mag_filter),
        min_filter: filter(state.min_filter),
        mipmap_filter: match state.mipmap_filter {
            FilterMode::Nearest => wgpu::MipmapFilterMode::Nearest,
            FilterMode::Linear => wgpu::MipmapFilterMode::Linear,
        },
        anisotropy_clamp: state.max_anisotropy.clamp(1, u16::MAX as u32) as u16,
        ..Default::default()
    }
}

fn blend_factor(f: BlendFactor) -> wgpu::BlendFactor {
    use wgpu::BlendFactor as F;
    match f {
        BlendFactor::Zero => F::Zero,
        BlendFactor::One => F::One,
        BlendFactor::SrcAlpha => F::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha => F::OneMinusSrcAlpha,
        BlendFactor::DstAlpha => F::DstAlpha,
        BlendFactor::OneMinusDstAlpha => F::OneMinusDstAlpha,
        BlendFactor::Src => F::Src,
        BlendFactor::OneMinusSrc => F::OneMinusSrc,
        BlendFactor::Dst => F::Dst,
        BlendFactor::OneMinusDst => F::OneMinusDst,
    }
}

/// The pass's blend state, exactly as the manifest gives it.
fn blend_state(pass: &PassInfo) -> Result<Option<wgpu::BlendState>> {
    let Some(b) = &pass.blend else {
        return Ok(None);
    };
    let component = |c: &weft_interface::BlendComponent| wgpu::BlendComponent {
        src_factor: blend_factor(c.src),
        dst_factor: blend_factor(c.dst),
        operation: match c.op {
            BlendOp::Add => wgpu::BlendOperation::Add,
            BlendOp::Subtract => wgpu::BlendOperation::Subtract,
            BlendOp::ReverseSubtract => wgpu::BlendOperation::ReverseSubtract,
            BlendOp::Min => wgpu::BlendOperation::Min,
            BlendOp::Max => wgpu::BlendOperation::Max,
        },
    };
    Ok(Some(wgpu::BlendState { color: component(&b.color), alpha: component(&b.alpha) }))
}

impl<'g> Renderer<'g> {
    /// The file in `dir` that holds this device's pipeline cache (named by driver), or
    /// `None` where the back end has no pipeline cache (only Vulkan has one).
    fn pipeline_cache_file(&self, dir: &std::path::Path) -> Option<std::path::PathBuf> {
        if !self.gpu.device.features().contains(wgpu::Features::PIPELINE_CACHE) {
            return None;
        }
        wgpu::util::pipeline_cache_key(&self.gpu.adapter_info).map(|name| dir.join(name))
    }

    /// Uses the driver's pipeline cache kept in `dir` (from an earlier
    /// [`Renderer::save_pipeline_cache`]), so pipelines this driver compiled in an earlier
    /// run are not compiled again: every pipeline made afterwards reads and fills it.
    /// Returns whether the back end has one (Vulkan); a missing file starts an empty cache,
    /// and data from another driver or wgpu version is ignored by wgpu and the driver.
    pub fn load_pipeline_cache(&mut self, dir: &std::path::Path) -> Result<bool> {
        if dir.exists() && !dir.is_dir() {
            return Err(Error::Invalid(format!(
                "the pipeline cache folder `{}` is not a directory; give a folder (it is created if missing)",
                dir.display()
            )));
        }
        let Some(file) = self.pipeline_cache_file(dir) else { return Ok(false) };
        let data = match file.exists() {
            true => Some(crate::files::read_bounded(&file, 256 << 20)?),
            false => None,
        };
        let cache = self.gpu.scoped("creating the pipeline cache", || {
            // SAFETY: the data is what `save_pipeline_cache` wrote for this adapter (the
            // file is named by vendor and device). wgpu checks its header (version, adapter)
            // and the driver its own; `fallback` makes data they refuse an empty cache.
            unsafe {
                self.gpu.device.create_pipeline_cache(&wgpu::PipelineCacheDescriptor {
                    label: Some("weft pipelines"),
                    data: data.as_deref(),
                    fallback: true,
                })
            }
        })?;
        self.pipeline_cache = Some(cache);
        Ok(true)
    }

    /// Writes the pipeline cache into `dir` (atomically), for the next run's
    /// [`Renderer::load_pipeline_cache`]. Returns whether there was one to write.
    pub fn save_pipeline_cache(&self, dir: &std::path::Path) -> Result<bool> {
        let (Some(cache), Some(file)) = (&self.pipeline_cache, self.pipeline_cache_file(dir)) else {
            return Ok(false);
        };
        let Some(data) = cache.get_data() else { return Ok(false) };
        std::fs::create_dir_all(dir).map_err(|e| Error::Io { path: dir.to_path_buf(), source: e })?;
        crate::files::write_atomic(&file, &data)?;
        Ok(true)
    }

    pub(super) fn material_layout(&self, lib: &Library, info: &MaterialInfo) -> Result<Arc<wgpu::BindGroupLayout>> {
        let mut cache = self.cache(lib)?;
        if let Some(l) = cache.layouts.get(&info.name) {
            return Ok(l.clone());
        }
        let mut entries = Vec::new();
        if info.uniform_block.is_some() {
            entries.push(uniform_entry(UNIFORM_BINDING));
        }
        for t in &info.textures {
            entries.push(texture_entry(t.binding, t.dimension == TextureDimension::Cube));
            entries.push(sampler_entry(t.sampler_binding));
        }
        let layout = self.gpu.scoped("creating a material layout", || {
            self.gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(&info.name),
                entries: &entries,
            })
        })?;
        let layout = Arc::new(layout);
        cache.layouts.insert(info.name.clone(), layout.clone());
        Ok(layout)
    }

    /// The pipeline of a variant's pass: from the cache, or created. On the render path
    /// (`on_render_path`) the draw is recorded in the usage list and a creation is counted.
    pub(crate) fn pipeline_of(
        &self,
        lib: &Library,
        info: &MaterialInfo,
        variant: &VariantInfo,
        pass_index: usize,
        on_render_path: bool,
    ) -> Result<Arc<wgpu::RenderPipeline>> {
        let key = (info.name.clone(), variant.key.clone(), pass_index, COLOR_FORMAT, self.shader_source, self.samples);
        {
            let mut cache = self.cache(lib)?;
            if on_render_path {
                cache.used.insert((info.name.clone(), variant.key.clone(), pass_index));
            }
            if let Some(p) = cache.pipelines.get(&key) {
                return Ok(p.clone());
            }
        }
        let material_layout = self.material_layout(lib, info)?;
        let module = self.shader_module(lib, info, variant)?;
        let pass = info
            .passes_of(variant)
            .get(pass_index)
            .ok_or_else(|| Error::Invalid(format!("variant has no pass {pass_index}")))?;
        let label = format!("{} / {}", info.name, variant.key);
        let pipeline = self
            .gpu
            .scoped(&format!("creating the pipeline of {label}"), || {
                self.create_pipeline(lib, &module, &material_layout, pass, &variant.key)
            })
            .and_then(|p| p)
            .map_err(|e| match e {
                Error::Gpu { message, .. } => {
                    Error::BadShader { path: format!("{} / {} (pipeline)", info.name, variant.key), message }
                }
                other => other,
            })?;
        let pipeline = Arc::new(pipeline);
        let mut cache = self.cache(lib)?;
        cache.created += 1;
        cache.created_on_render_path += usize::from(on_render_path);
        Ok(cache.pipelines.entry(key).or_insert(pipeline).clone())
    }

    /// The pipeline of (material, current variant, pass) for the HDR target, created now if
    /// no [`Renderer::prewarm`] made it: counted in [`PipelineCache::created_on_render_path`].
    pub fn pipeline(
        &self,
        lib: &Library,
        m: &MaterialInstance,
        pass_index: usize,
    ) -> Result<Arc<wgpu::RenderPipeline>> {
        self.pipeline_of(lib, &m.info, m.variant()?, pass_index, true)
    }

    /// The shader module of `variant` in the renderer's [`ShaderSource`]: from the library's
    /// cache, or read (hash-checked), handed to the device (SPIR-V as it is where the device
    /// allows), and cached.
    fn shader_module(
        &self,
        lib: &Library,
        info: &MaterialInfo,
        variant: &VariantInfo,
    ) -> Result<Arc<wgpu::ShaderModule>> {
        let file = match self.shader_source {
            ShaderSource::Wgsl => variant.files.wgsl,
            ShaderSource::SpirV => variant.files.spirv,
        };
        let index = file.ok_or_else(|| Error::MissingShader {
            path: variant.key.clone(),
            message: format!("the library has no {:?} for this variant", self.shader_source),
        })?;
        let path = info.path(index).unwrap_or_default();
        let poisoned = || Error::Invalid("pipeline cache poisoned".into());
        let cached = lib.cache.lock().map_err(|_| poisoned())?.modules.get(&path).cloned();
        if let Some(m) = cached {
            return Ok(m);
        }
        let (path, bytes) = lib.read_material_file(info, index)?;
        let source = self.source_of(&path, bytes)?;
        let module = Arc::new(self.create_module(lib, &path, source)?);
        lib.cache.lock().map_err(|_| poisoned())?.modules.insert(path, module.clone());
        Ok(module)
    }

    /// A shader file's bytes (checked against its name already) as the source wgpu takes.
    fn source_of(&self, path: &str, bytes: Vec<u8>) -> Result<wgpu::ShaderSource<'static>> {
        Ok(match self.shader_source {
            ShaderSource::Wgsl => wgpu::ShaderSource::Wgsl(
                String::from_utf8(bytes)
                    .map_err(|_| Error::MissingShader { path: path.to_string(), message: "not UTF-8".into() })?
                    .into(),
            ),
            ShaderSource::SpirV => {
                if !bytes.len().is_multiple_of(4) {
                    return Err(Error::BadShader {
                        path: path.to_string(),
                        message: "not SPIR-V (length not a multiple of 4)".into(),
                    });
                }
                let words: Vec<u32> =
                    bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
                wgpu::ShaderSource::SpirV(words.into())
            }
        })
    }

    /// The module of `source` (SPIR-V as-is where the device takes passthrough shaders). A
    /// library's shader that does not compile is the library's fault, not a bug: `BadShader`.
    fn create_module(
        &self,
        lib: &Library,
        path: &str,
        source: wgpu::ShaderSource<'static>,
    ) -> Result<wgpu::ShaderModule> {
        let passthrough = self.gpu.device.features().contains(wgpu::Features::PASSTHROUGH_SHADERS);
        let ep = entry_points(self.shader_source, lib)?;
        self.gpu
            .scoped(&format!("compiling {path}"), || match source {
                wgpu::ShaderSource::SpirV(words) if passthrough => {
                    let entry = |name: &str| wgpu::PassthroughShaderEntryPoint {
                        name: name.to_string().into(),
                        workgroup_size: (1, 1, 1),
                    };
                    let desc = wgpu::ShaderModuleDescriptorPassthrough {
                        label: Some(path),
                        entry_points: vec![entry(&ep.vertex), entry(&ep.fragment)].into(),
                        spirv: Some(words),
                        ..Default::default()
                    };
                    // SAFETY: the driver gets the module as-is. It is the file the
                    // manifest names, checked against its SHA-256 above, and weft's
                    // build validated it with naga and spirv-val.
                    unsafe { self.gpu.device.create_shader_module_passthrough(desc) }
                }
                source => {
                    self.gpu.device.create_shader_module(wgpu::ShaderModuleDescriptor { label: Some(path), source })
                }
            })
            .map_err(|e| match e {
                Error::Gpu { message, .. } => Error::BadShader { path: path.to_string(), message },
                other => other,
            })
    }

    /// The render pipeline of one pass: the engine's bind groups with the material's, the
    /// vertex layout, the pass's cull, depth and blend state, the renderer's sample count.
    fn create_pipeline(
        &self,
        lib: &Library,
        module: &wgpu::ShaderModule,
        material_layout: &wgpu::BindGroupLayout,
        pass: &weft_interface::Pass,
        label: &str,
    ) -> Result<wgpu::RenderPipeline> {
        let blend = blend_state(pass)?;
        let cull = match pass.cull {
            Cull::Back => Some(wgpu::Face::Back),
            Cull::Front => Some(wgpu::Face::Front),
            Cull::None => None,
        };
        let ep = entry_points(self.shader_source, lib)?;
        let layout = self.gpu.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &group_order([&self.frame_layout, material_layout, &self.draw_layout]),
            immediate_size: 0,
        });
        Ok(self.gpu.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some(&ep.vertex),
                compilation_options: Default::default(),
                buffers: &[Some(Vertex::layout())],
            },
            primitive: wgpu::PrimitiveState { cull_mode: cull, front_face: wgpu::FrontFace::Ccw, ..Default::default() },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(pass.depth_write),
                depth_compare: Some(match pass.depth_compare {
                    weft_interface::CompareFunction::LessEqual => wgpu::CompareFunction::LessEqual,
                }),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState { count: self.samples, ..Default::default() },
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some(&ep.fragment),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOR_FORMAT,
                    blend,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: self.pipeline_cache.as_ref(),
        }))
    }
}
