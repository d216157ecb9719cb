//! `weft bench --render`: frame times on the device `Gpu::new` picks (lavapipe without a
//! GPU), each material's default variant on the sphere, against an empty frame and the
//! plain Standard measured in the same run; and the first material with a shell pass, its
//! layers as one instanced draw against one draw per layer.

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
    let scene_of = |mesh: &Arc<Mesh>, name: &str| -> Result<Scene, Failure> {
        let mut scene = Scene::new(Camera::perspective_default());
        scene.add(mesh.clone(), lib.instance(name).map_err(runtime)?);
        Ok(scene)
    };
    let empty = frame_time(&mut renderer, &lib, &Scene::new(Camera::perspective_default()), size, n)?;
    let mut rows = Vec::new();
    for name in lib.material_names() {
        let scene = scene_of(&sphere, name)?;
        let t = frame_time(&mut renderer, &lib, &scene, size, n)?;
        let key = scene.objects[0].material.variant_key();
        rows.push((name.to_string(), key, t, renderer.stats));
    }
    print_material_frames(empty, &rows);
    // Shells: one instanced draw against one draw per layer, same picture.
    let shells = |name: &&str| lib.material(name).is_ok_and(|m| m.passes.iter().flatten().any(|p| p.instances > 1));
    if let Some(shelled) = lib.material_names().into_iter().find(shells) {
        // Small frames, where draw overhead rather than shading dominates, and a 12-triangle
        // cube at 64x64: almost no vertex or pixel work, draw overhead only.
        let scenes = (scene_of(&sphere, shelled)?, scene_of(&Arc::new(Mesh::cube()), shelled)?);
        let small = 64;
        let instanced = shell_row(&mut renderer, &lib, &scenes, (size, small), n, ShellDraws::Instanced)?;
        let separate = shell_row(&mut renderer, &lib, &scenes, (size, small), n, ShellDraws::Separate)?;
        renderer.shell_draws = ShellDraws::Instanced;
        print_shell_rows(shelled, &instanced, &separate, size, small);
    }
    Ok(())
}

/// One row per material: its default variant's frame, less the empty frame, against the
/// Standard's.
fn print_material_frames(empty: Duration, rows: &[(String, String, Duration, weft_runtime::DrawStats)]) {
    let standard = rows.iter().find(|r| r.0 == "standard").map(|r| r.2.saturating_sub(empty));
    println!("\n| material | default variant | frame | frame - empty | shading / Standard's | draws | instances |");
    println!("|---|---|---|---|---|---|---|");
    println!("| (empty frame) | | {:.2} ms | | | 0 | 0 |", ms(empty));
    for (name, key, t, stats) in rows {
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
}

/// Fur's frames with one way of drawing its shells.
struct ShellRow {
    sphere: Duration,
    sphere_small: Duration,
    cube_small: Duration,
    /// CPU time recording the cube's frame.
    recording: Duration,
    /// The draws of the sphere's frame.
    stats: weft_runtime::DrawStats,
}

/// Fur on the sphere at `size` and `small`, and on the cube at `small`, its shells drawn as
/// `draws` says.
fn shell_row(
    renderer: &mut Renderer,
    lib: &Library,
    (sphere, cube): &(Scene, Scene),
    (size, small): (u32, u32),
    n: u32,
    draws: ShellDraws,
) -> Result<ShellRow, Failure> {
    renderer.shell_draws = draws;
    let sphere_time = frame_time(renderer, lib, sphere, size, n)?;
    let stats = renderer.stats;
    let sphere_small = frame_time(renderer, lib, sphere, small, n)?;
    let (cube_small, recording) = frame_and_record(renderer, lib, cube, small, n.max(20))?;
    Ok(ShellRow { sphere: sphere_time, sphere_small, cube_small, recording, stats })
}

fn print_shell_rows(material: &str, instanced: &ShellRow, separate: &ShellRow, size: u32, small: u32) {
    println!(
        "\n| {material} shells | sphere {size}x{size} | sphere {small}x{small} | cube {small}x{small} | CPU recording | draws | instances |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (what, row) in [("one instanced draw", instanced), ("one draw per layer", separate)] {
        println!(
            "| {what} | {:.2} ms | {:.2} ms | {:.3} ms | {:.1} us | {} | {} |",
            ms(row.sphere),
            ms(row.sphere_small),
            ms(row.cube_small),
            row.recording.as_secs_f64() * 1e6,
            row.stats.draw_calls,
            row.stats.instances
        );
    }
    let ratio = |a: Duration, b: Duration| a.as_secs_f64() / b.as_secs_f64();
    println!(
        "| separate / instanced (goal >= 1.5) | {:.2} | {:.2} | {:.2} | {:.2} | | |",
        ratio(separate.sphere, instanced.sphere),
        ratio(separate.sphere_small, instanced.sphere_small),
        ratio(separate.cube_small, instanced.cube_small),
        ratio(separate.recording, instanced.recording)
    );
}
