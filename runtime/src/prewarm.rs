//! Pipelines made before the first frame: a warm list (every pass of every variant an
//! application will draw, for the renderer's one target: RGBA16F colour, Depth32Float,
//! weft's 56-byte vertex layout, the renderer's sample count) and [`Renderer::prewarm`], which creates them on
//! worker threads, so that no frame pays for a shader compile.

use crate::error::{Error, Result};
use crate::library::Library;
use crate::render::Renderer;
use std::time::Instant;

/// One pipeline to create ahead of the first frame: pass `pass` (its index in the
/// variant's pass list) of variant `key` of `material`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct WarmEntry {
    pub material: String,
    pub key: String,
    pub pass: usize,
}

/// What [`Renderer::prewarm`] did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PrewarmReport {
    /// Entries in the list (without repeats).
    pub pipelines: usize,
    /// Of those, the ones created now (the others were in the cache already).
    pub created: usize,
    /// Wall-clock time, in seconds.
    pub seconds: f64,
    /// Worker threads used.
    pub threads: usize,
}

impl Library {
    /// Every pass of every variant the library holds, that is, what its materials' filters
    /// (`[variants] build`, `--variants-from`) built.
    pub fn warm_list(&self) -> Vec<WarmEntry> {
        let mut out = Vec::new();
        for m in &self.manifest.materials {
            for v in &m.variants {
                for pass in 0..m.passes_of(v).len() {
                    out.push(WarmEntry { material: m.name.clone(), key: v.key.clone(), pass });
                }
            }
        }
        out
    }

    /// The passes a usage list recorded ([`Library::usage`], `docs/usage.md`): what an
    /// application drew last time. A material, variant or pass the library lacks is an
    /// error that names it.
    pub fn warm_list_from_usage(&self, usage: &weft_interface::Usage) -> Result<Vec<WarmEntry>> {
        let mut out = Vec::new();
        for used in &usage.variants {
            let m = self.material(&used.material)?;
            let v = m
                .variant(&used.key)
                .ok_or_else(|| Error::VariantNotBuilt { material: used.material.clone(), key: used.key.clone() })?;
            let passes = m.passes_of(v);
            for name in &used.passes {
                let pass = passes.iter().position(|p| &p.name == name).ok_or_else(|| {
                    Error::Invalid(format!(
                        "the usage list draws pass `{name}` of `{}` / `{}`, which has passes {}",
                        used.material,
                        used.key,
                        passes.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(", ")
                    ))
                })?;
                out.push(WarmEntry { material: used.material.clone(), key: used.key.clone(), pass });
            }
        }
        Ok(out)
    }
}

impl Renderer<'_> {
    /// One 4 x 4 frame per variant of `jobs` (each job is one variant's passes), drawing the
    /// variant's passes on a small sphere with the material's defaults.
    fn warm_up_draws(&mut self, lib: &Library, jobs: &[&[WarmEntry]]) -> Result<()> {
        // Warm-up draws are not the application's: the usage list stays as it was.
        let used = self.cache(lib)?.used.clone();
        let drawn = self.draw_each_variant(lib, jobs);
        self.cache(lib)?.used = used;
        drawn
    }

    fn draw_each_variant(&mut self, lib: &Library, jobs: &[&[WarmEntry]]) -> Result<()> {
        let mesh = std::sync::Arc::new(crate::Mesh::uv_sphere(8, 4));
        for job in jobs {
            let Some(first) = job.first() else { continue };
            let mut m = lib.instance(&first.material)?;
            let pairs = weft_interface::key::parse(&first.key)
                .map_err(|e| Error::Invalid(format!("variant key `{}`: {e:?}", first.key)))?;
            m.set_features(&pairs)?;
            let mut scene = crate::Scene::new(crate::Camera::ortho_front());
            scene.add(mesh.clone(), m);
            self.render(lib, &scene, 4, 4)?;
        }
        Ok(())
    }

    /// Creates the pipelines of `list` (and their shader modules) on worker threads, one
    /// variant's passes per thread at a time, so that [`Renderer::render`] finds them all in
    /// the library's cache: then it creates none (see
    /// [`crate::pipeline_cache::PipelineCache::created_on_render_path`]). Pipelines already made are
    /// skipped. Then it draws each variant once into a 4 x 4 target, as Unity's
    /// `ShaderVariantCollection.WarmUp` does: drivers that finish a pipeline at its first
    /// draw (llvmpipe builds its fragment-shader variant then) do that work now, not in the
    /// first real frame. The first failure (a shader the device refuses, an entry the
    /// library lacks) is returned after every thread has stopped.
    pub fn prewarm(&mut self, lib: &Library, list: &[WarmEntry]) -> Result<PrewarmReport> {
        let start = Instant::now();
        let mut list = list.to_vec();
        list.sort();
        list.dedup();
        // One job per variant (the list is sorted): its passes share one shader module.
        let jobs: Vec<&[WarmEntry]> = list.chunk_by(|a, b| a.material == b.material && a.key == b.key).collect();
        let before = lib.pipelines_created();
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(jobs.len()).max(1);
        let next = std::sync::atomic::AtomicUsize::new(0);
        let results: Vec<Result<()>> = std::thread::scope(|scope| {
            let workers: Vec<_> = (0..threads)
                .map(|_| {
                    scope.spawn(|| -> Result<()> {
                        loop {
                            let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                            let Some(job) = jobs.get(i) else { return Ok(()) };
                            for e in *job {
                                let info = lib.material(&e.material)?;
                                let variant = info.variant(&e.key).ok_or_else(|| Error::VariantNotBuilt {
                                    material: e.material.clone(),
                                    key: e.key.clone(),
                                })?;
                                self.pipeline_of(lib, info, variant, e.pass, false)?;
                            }
                        }
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|w| w.join().unwrap_or_else(|_| Err(Error::Invalid("a prewarm thread panicked".into()))))
                .collect()
        });
        results.into_iter().collect::<Result<Vec<()>>>()?;
        self.warm_up_draws(lib, &jobs)?;
        Ok(PrewarmReport {
            pipelines: list.len(),
            created: lib.pipelines_created() - before,
            seconds: start.elapsed().as_secs_f64(),
            threads,
        })
    }
}
