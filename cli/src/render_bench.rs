//! `weft bench --render`: frame times on the device `Gpu::new` picks (lavapipe without a
//! GPU), each material's default variant on the sphere, against an empty frame and the
//! plain Standard measured in the same run; and fur's shells as one instanced draw against
//! one draw per layer.

use crate::Failure;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};
use weft_compiler::diag::{Code, Diagnostic};
use weft_runtime::{Camera, Gpu, Library, Mesh, Renderer, Scene, ShellDraws};

pub(crate) fn fail(msg: impl Into<String>) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, msg.into())], sources: None }
}

pub(crate) fn runtime(e: weft_runtime::Error) -> Failure {
    fail(e.to_string())
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1000.0
}

/// Best of `n` frames (after one warm-up frame that creates pipelines and uploads).
fn frame_time(renderer: &mut Renderer, lib: &Library, scene: &Scene, size: u32, n: u32) -> Result<Duration, Failure> {
    Ok(frame_and_record(renderer, lib, scene, size, n)?.0)
}

/// Best frame time and best command-recording time of `n` frames.
fn frame_and_record(
    renderer: &mut Renderer,
    lib: &Library,
    scene: &Scene,
    size: u32,
    n: u32,
) -> Result<(Duration, Duration), Failure> {
    renderer.render(lib, scene, size, size).map_err(runtime)?;
    let (mut best, mut record) = (Duration::MAX, Duration::MAX);
    for _ in 0..n.max(1) {
        let t = Instant::now();
        renderer.render(lib, scene, size, size).map_err(runtime)?;
        best = best.min(t.elapsed());
        record = record.min(Duration::from_secs_f64(renderer.record_seconds));
    }
    Ok((best, record))
}

/// The materials' default filters compiled to WGSL in a temporary directory (returned, to
/// keep it alive) and opened.
pub(crate) fn wgsl_library(files: &[PathBuf], size: u32) -> Result<(tempfile::TempDir, Library), Failure> {
    if size == 0 || size > 8192 {
        return Err(fail(format!("--size {size} is outside 1..=8192")));
    }
    let tmp = tempfile::tempdir().map_err(|e| fail(e.to_string()))?;
    let out = tmp.path().join("lib");
    let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
    weft_compiler::library::build_files(files, &out, &options)
        .map_err(|f| Failure { diags: f.diagnostics, sources: Some(f.sources) })?;
    let lib = Library::open(&out).map_err(runtime)?;
    Ok((tmp, lib))
}

/// `weft bench --first-frame`: per material, the first frame that draws it on a cold
/// library (pipelines and shader modules created in the frame) and on a library prewarmed
/// with the material's warm list, each against the best steady frame of the same scene; and
/// the whole library's prewarm on worker threads.
pub fn first_frame(files: &[PathBuf], size: u32, n: u32, cache: Option<&std::path::Path>) -> Result<(), Failure> {
    let (tmp, _) = wgsl_library(files, size)?;
    let open = || Library::open(tmp.path().join("lib")).map_err(runtime);
    let gpu = Gpu::new().map_err(runtime)?;
    let mut renderer = Renderer::new(&gpu).map_err(runtime)?;
    if let Some(dir) = cache {
        let had = std::fs::read_dir(dir).map(|d| d.count() > 0).unwrap_or(false);
        let used = renderer.load_pipeline_cache(dir).map_err(runtime)?;
        println!(
            "pipeline cache in {}: {}",
            dir.display(),
            match (used, had) {
                (false, _) => "this back end has none",
                (true, true) => "loaded from the last run",
                (true, false) => "empty (first run)",
            }
        );
    }
    let sphere = Arc::new(Mesh::uv_sphere(128, 64));
    println!(
        "weft bench --first-frame: {size}x{size} on {}, best of {n} cold starts and of {n} steady frames",
        gpu.describe()
    );
    let names: Vec<String> = open()?.material_names().iter().map(|n| n.to_string()).collect();
    println!("\n| material | cold first frame | prewarm | prewarmed first frame | steady frame | cold / steady | prewarmed / steady (goal <= 1.2) | created in the frame (cold, prewarmed) |");
    println!("|---|---|---|---|---|---|---|---|");
    for name in &names {
        let name = name.as_str();
        let timed_first = |lib: &Library, renderer: &mut Renderer| -> Result<(Duration, Scene), Failure> {
            let mut scene = Scene::new(Camera::perspective_default());
            scene.add(sphere.clone(), lib.instance(name).map_err(runtime)?);
            let t = Instant::now();
            renderer.render(lib, &scene, size, size).map_err(runtime)?;
            Ok((t.elapsed(), scene))
        };
        // Best of n cold starts each (a fresh library has no pipelines), as the steady
        // frame is the best of n: one first frame is one noisy sample.
        let (mut cold, mut warm, mut prewarm_s) = (Duration::MAX, Duration::MAX, f64::MAX);
        let mut last = None;
        for _ in 0..n.max(1) {
            let cold_lib = open()?;
            let (t, scene) = timed_first(&cold_lib, &mut renderer)?;
            cold = cold.min(t);
            let key = scene.objects[0].material.variant_key();
            let warm_lib = open()?;
            let list: Vec<_> =
                warm_lib.warm_list().into_iter().filter(|e| e.material == name && e.key == key).collect();
            prewarm_s = prewarm_s.min(renderer.prewarm(&warm_lib, &list).map_err(runtime)?.seconds);
            warm = warm.min(timed_first(&warm_lib, &mut renderer)?.0);
            last = Some((cold_lib, warm_lib, scene));
        }
        let (cold_lib, warm_lib, scene) = last.ok_or_else(|| fail("no frame was drawn"))?;
        let steady = frame_time(&mut renderer, &cold_lib, &scene, size, n)?;
        let ratio = |a: Duration| a.as_secs_f64() / steady.as_secs_f64();
        println!(
            "| {name} | {:.1} ms | {:.1} ms | {:.1} ms | {:.1} ms | {:.2} | {:.2} | {}, {} |",
            ms(cold),
            prewarm_s * 1000.0,
            ms(warm),
            ms(steady),
            ratio(cold),
            ratio(warm),
            cold_lib.pipelines_created_on_render_path(),
            warm_lib.pipelines_created_on_render_path()
        );
    }
    // Last, so that the rows above do not find its pipelines in the driver's cache.
    let whole = open()?;
    let report = renderer.prewarm(&whole, &whole.warm_list()).map_err(runtime)?;
    println!(
        "\nprewarm of the whole library: {} pipelines in {:.0} ms on {} threads",
        report.pipelines,
        report.seconds * 1000.0,
        report.threads
    );
    if let Some(dir) = cache {
        renderer.save_pipeline_cache(dir).map_err(runtime)?;
    }
    Ok(())
}

pub fn run(files: &[PathBuf], size: u32, n: u32) -> Result<(), Failure> {
    let (_tmp, lib) = wgsl_library(files, size)?;
    let gpu = Gpu::new().map_err(runtime)?;
    let mut renderer = Renderer::new(&gpu).map_err(runtime)?;
    let sphere = Arc::new(Mesh::uv_sphere(128, 64));
    println!("weft bench --render: {size}x{size}, best of {n} frames, on {}", gpu.describe());
    println!("(a frame: upload, draw, copy back to the CPU; tone mapping is not included)");

    let empty = frame_time(&mut renderer, &lib, &Scene::new(Camera::perspective_default()), size, n)?;
    let scene_of = |name: &str| -> Result<Scene, Failure> {
        let mut scene = Scene::new(Camera::perspective_default());
        scene.add(sphere.clone(), lib.instance(name).map_err(runtime)?);
        Ok(scene)
    };
    let mut rows = Vec::new();
    for name in lib.material_names() {
        let scene = scene_of(name)?;
        let t = frame_time(&mut renderer, &lib, &scene, size, n)?;
        let key = scene.objects[0].material.variant_key();
        rows.push((name.to_string(), key, t, renderer.stats));
    }
    let standard = rows.iter().find(|r| r.0 == "standard").map(|r| r.2.saturating_sub(empty));
    println!("\n| material | default variant | frame | frame - empty | shading / Standard's | draws | instances |");
    println!("|---|---|---|---|---|---|---|");
    println!("| (empty frame) | | {:.2} ms | | | 0 | 0 |", ms(empty));
    for (name, key, t, stats) in &rows {
        let shading = t.saturating_sub(empty);
        let vs = standard.map(|s| format!("{:.2}", shading.as_secs_f64() / s.as_secs_f64())).unwrap_or_default();
        println!(
            "| {name} | {key} | {:.2} ms | {:.2} ms | {vs} | {} | {} |",
            ms(*t),
            ms(shading),
            stats.draw_calls,
            stats.instances
        );
    }

    // Shells: one instanced draw against one draw per layer, same picture.
    if let Some(fur) = lib.material_names().into_iter().find(|n| *n == "fur") {
        let scene = scene_of(fur)?;
        renderer.shell_draws = ShellDraws::Instanced;
        let instanced = frame_time(&mut renderer, &lib, &scene, size, n)?;
        let inst_stats = renderer.stats;
        renderer.shell_draws = ShellDraws::Separate;
        let separate = frame_time(&mut renderer, &lib, &scene, size, n)?;
        let sep_stats = renderer.stats;
        renderer.shell_draws = ShellDraws::Instanced;
        // Small frames, where draw overhead rather than shading dominates.
        let small = 64;
        let instanced_small = frame_time(&mut renderer, &lib, &scene, small, n)?;
        renderer.shell_draws = ShellDraws::Separate;
        let separate_small = frame_time(&mut renderer, &lib, &scene, small, n)?;
        // And a 12-triangle cube at 64x64: almost no vertex or pixel work, draw overhead only.
        let mut cube = Scene::new(Camera::perspective_default());
        cube.add(Arc::new(Mesh::cube()), lib.instance(fur).map_err(runtime)?);
        renderer.shell_draws = ShellDraws::Instanced;
        let (instanced_cube, instanced_rec) = frame_and_record(&mut renderer, &lib, &cube, small, n.max(20))?;
        renderer.shell_draws = ShellDraws::Separate;
        let (separate_cube, separate_rec) = frame_and_record(&mut renderer, &lib, &cube, small, n.max(20))?;
        renderer.shell_draws = ShellDraws::Instanced;
        println!(
            "\n| fur shells | sphere {size}x{size} | sphere {small}x{small} | cube {small}x{small} | CPU recording | draws | instances |"
        );
        println!("|---|---|---|---|---|---|---|");
        println!(
            "| one instanced draw | {:.2} ms | {:.2} ms | {:.3} ms | {:.1} us | {} | {} |",
            ms(instanced),
            ms(instanced_small),
            ms(instanced_cube),
            instanced_rec.as_secs_f64() * 1e6,
            inst_stats.draw_calls,
            inst_stats.instances
        );
        println!(
            "| one draw per layer | {:.2} ms | {:.2} ms | {:.3} ms | {:.1} us | {} | {} |",
            ms(separate),
            ms(separate_small),
            ms(separate_cube),
            separate_rec.as_secs_f64() * 1e6,
            sep_stats.draw_calls,
            sep_stats.instances
        );
        let ratio = |a: Duration, b: Duration| a.as_secs_f64() / b.as_secs_f64();
        println!(
            "| separate / instanced (goal >= 1.5) | {:.2} | {:.2} | {:.2} | {:.2} | | |",
            ratio(separate, instanced),
            ratio(separate_small, instanced_small),
            ratio(separate_cube, instanced_cube),
            ratio(separate_rec, instanced_rec)
        );
    }
    Ok(())
}
