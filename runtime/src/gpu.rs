//! The GPU: instance, adapter, device and queue, and error scopes that turn wgpu's
//! validation errors into `Err` instead of wgpu's default panic.

use crate::error::{Error, Result};
use std::sync::{Arc, Mutex};

/// A wgpu device and queue.
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub adapter_info: wgpu::AdapterInfo,
    /// The adapter the device came from (what formats and sample counts it supports).
    pub(crate) adapter: wgpu::Adapter,
    /// Errors raised outside any scope (kept so they are never lost, never a panic).
    uncaptured: Arc<Mutex<Vec<String>>>,
    /// Unique per device, so GPU objects cached for one device are never used with another.
    pub(crate) id: u64,
}

static NEXT_GPU_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

impl Gpu {
    /// A buffer holding `contents` (padded to 4 bytes), written through the queue. Unlike
    /// wgpu's `create_buffer_init`, which panics when the buffer comes back invalid (a lost
    /// device, a validation error), a failure here surfaces in the caller's error scope.
    pub fn buffer(&self, label: &str, contents: &[u8], usage: wgpu::BufferUsages) -> wgpu::Buffer {
        let size = (contents.len().max(4) as u64).div_ceil(4) * 4;
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut padded = contents.to_vec();
        padded.resize(size as usize, 0);
        self.queue.write_buffer(&buffer, 0, &padded);
        buffer
    }

    /// Opens the first adapter the Vulkan/Metal/DX12 loader offers, falling back to a
    /// software adapter (lavapipe). No adapter at all is an `Err` naming what to install.
    pub fn new() -> Result<Gpu> {
        pollster::block_on(Self::open())
    }

    async fn open() -> Result<Gpu> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::PRIMARY,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let mut options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            apply_limit_buckets: false,
        };
        let adapter = match instance.request_adapter(&options).await {
            Ok(a) => a,
            Err(_) => {
                options.force_fallback_adapter = true;
                instance.request_adapter(&options).await.map_err(|e| Error::NoAdapter(e.to_string()))?
            }
        };
        let adapter_info = adapter.get_info();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("weft"),
                // SPIR-V straight to the driver where the back end can (Vulkan), for
                // `ShaderSource::SpirV`: what an engine that is not wgpu would do.
                // A driver pipeline cache where the back end has one (Vulkan), for
                // `Renderer::load_pipeline_cache`. The adapter's own sample counts (2, 8,
                // 16 where it has them; WebGPU's core guarantees 1 and 4), for
                // `Renderer::set_samples`.
                required_features: adapter.features()
                    & (wgpu::Features::PASSTHROUGH_SHADERS
                        | wgpu::Features::PIPELINE_CACHE
                        | wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES),
                required_limits: wgpu::Limits::default().using_resolution(adapter.limits()),
                experimental_features: wgpu::ExperimentalFeatures::disabled(),
                memory_hints: wgpu::MemoryHints::Performance,
                trace: wgpu::Trace::Off,
            })
            .await
            .map_err(|e| Error::Device(e.to_string()))?;
        let uncaptured = Arc::new(Mutex::new(Vec::new()));
        let sink = uncaptured.clone();
        device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut v) = sink.lock() {
                v.push(e.to_string());
            }
        }));
        let id = NEXT_GPU_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        Ok(Gpu { device, queue, adapter_info, adapter, uncaptured, id })
    }

    /// A description of the adapter, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)".
    pub fn describe(&self) -> String {
        format!("{} ({:?})", self.adapter_info.name, self.adapter_info.backend)
    }

    /// Runs `f` inside validation, out-of-memory and internal error scopes; any error
    /// they catch (or one raised outside every scope meanwhile) becomes `Err`.
    pub fn scoped<T>(&self, during: &str, f: impl FnOnce() -> T) -> Result<T> {
        let internal = self.device.push_error_scope(wgpu::ErrorFilter::Internal);
        let oom = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let errors = pollster::block_on(async {
            let mut errors = Vec::new();
            for e in [validation.pop().await, oom.pop().await, internal.pop().await].into_iter().flatten() {
                errors.push(e.to_string());
            }
            errors
        });
        let mut all = errors;
        if let Ok(mut v) = self.uncaptured.lock() {
            all.append(&mut v);
        }
        if all.is_empty() {
            Ok(value)
        } else {
            Err(Error::Gpu { during: during.to_string(), message: all.join("; ") })
        }
    }

    /// Waits for all submitted work.
    pub fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| Error::Gpu { during: "waiting for the GPU".into(), message: e.to_string() })
    }
}
