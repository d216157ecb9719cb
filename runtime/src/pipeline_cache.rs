//! The GPU objects a [`crate::Library`] has had made for it (shader modules, bind group
//! layouts, pipelines), the usage list drawing records, and the library target they are made
//! from. The library owns one; the renderer fills it. A module of its own so that the library
//! does not depend on the renderer.

use std::collections::HashMap;
use std::sync::Arc;

/// The library target a [`crate::Renderer`] draws from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ShaderSource {
    /// The WGSL files.
    #[default]
    Wgsl,
    /// The SPIR-V files, handed to the driver as they are where the device allows it
    /// (Vulkan: `PASSTHROUGH_SHADERS`), else through wgpu's SPIR-V front end; for example
    /// to check what `weft build --optimize` shipped.
    SpirV,
}

impl ShaderSource {
    /// The manifest's target for these files.
    pub fn target(self) -> weft_interface::Target {
        match self {
            ShaderSource::Wgsl => weft_interface::Target::Wgsl,
            ShaderSource::SpirV => weft_interface::Target::SpirV,
        }
    }
}

/// What a pipeline is made for: (material, variant key, pass index, colour format, shader
/// source, sample count).
pub(crate) type PipelineKey = (String, String, usize, wgpu::TextureFormat, ShaderSource, u32);

/// GPU objects made from a library: created on first use, reused after.
#[derive(Default)]
pub struct PipelineCache {
    pub(crate) modules: HashMap<String, Arc<wgpu::ShaderModule>>,
    pub(crate) layouts: HashMap<String, Arc<wgpu::BindGroupLayout>>,
    pub(crate) pipelines: HashMap<PipelineKey, Arc<wgpu::RenderPipeline>>,
    /// Number of pipelines created.
    pub created: usize,
    /// Of those, the ones created while drawing (by [`crate::Renderer::render`] or
    /// [`crate::Renderer::pipeline`]) because no [`crate::Renderer::prewarm`] had made them: each is a
    /// shader compile in a frame.
    pub created_on_render_path: usize,
    /// Every (material, variant key, pass index) drawn, kept across devices (the usage list).
    pub(crate) used: std::collections::BTreeSet<(String, String, usize)>,
    /// The device the cached objects belong to; another device empties the cache.
    gpu: u64,
}

impl PipelineCache {
    pub(crate) fn for_gpu(&mut self, gpu: u64) {
        if self.gpu != gpu {
            self.modules.clear();
            self.layouts.clear();
            self.pipelines.clear();
            self.gpu = gpu;
        }
    }
}
