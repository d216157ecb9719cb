//! `weft view MATERIAL`: a live material editor generated from the material's manifest.
//!
//! The panel is built only from what the manifest says (params with their types, ranges,
//! labels, docs, units and groups; textures with their colour spaces; features and their
//! values). The material is rendered by the same [`Renderer`] as `weft render`, offscreen,
//! and shown 1:1; saving the `.toml` (or a file it extends) recompiles it in the background
//! and swaps it in, keeping what the user changed. A compile error is shown with its
//! diagnostic while the last good material stays on screen.
//!
//! `--screenshot OUT.png --frames N [--reloads K]` captures the whole window once K reloads
//! have happened and N frames have shown the current material, prints where the viewport
//! lies in it, and exits (for tests and docs).

mod panel;
mod reload;
mod save;
mod viewport;

use reload::Reloads;
use save::write_color_image;
use viewport::Frame;

use crate::render::{compile_one, split, Loaded};
use crate::Failure;
use eframe::egui;
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use weft_compiler::diag::{Code, Diagnostic};
use weft_runtime::{
    display_beauty, Camera, Environment, Gpu, Image, MaterialInstance, Mesh, Orbit, Renderer, Scene, Texture, Value,
};

#[derive(clap::Args)]
pub struct ViewArgs {
    /// The material file (.toml).
    pub material: PathBuf,
    /// sphere | plane | cube | cloth | FILE.gltf | FILE.glb
    #[arg(long, default_value = "sphere")]
    pub mesh: String,
    /// Start with this parameter value, e.g. `--set smoothness=0.8` (kept across reloads).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Start with this feature value, e.g. `--feature curve=sin` (kept across reloads).
    #[arg(long = "feature", value_name = "NAME=VALUE")]
    pub feature: Vec<String>,
    /// Light with this equirectangular HDR map (`.hdr` or `.exr`) instead of the procedural sky.
    #[arg(long, value_name = "FILE")]
    pub environment: Option<PathBuf>,
    /// Size of the rendered view in pixels (square).
    #[arg(long, default_value_t = 512)]
    pub size: u32,
    /// Samples per pixel (multisample anti-aliasing; 1 turns it off), as `weft render --samples`.
    #[arg(long, default_value_t = 4)]
    pub samples: u32,
    /// Capture the window to this PNG and exit (see --frames, --reloads).
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// With --screenshot: frames to show the current material before capturing.
    #[arg(long, default_value_t = 3)]
    pub frames: u32,
    /// With --screenshot: successful reloads to wait for before capturing.
    #[arg(long, default_value_t = 0)]
    pub reloads: u32,
    /// With --screenshot: give up (exit code 1) after this many seconds.
    #[arg(long, default_value_t = 120)]
    pub timeout: u64,
}

/// The viewport background behind the material (sRGB 8-bit), also used by the tests to
/// composite `weft render`'s straight-alpha PNG for comparison.
pub const BACKGROUND: [u8; 3] = [26, 26, 26];

fn user(msg: impl Into<String>) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, msg.into())], sources: None }
}

fn load_mesh(spec: &str) -> Result<Mesh, String> {
    Mesh::from_spec(spec).map_err(|e| e.to_string())
}

pub fn run(args: ViewArgs) -> Result<(), Failure> {
    if args.size == 0 || args.size > 4096 {
        return Err(user(format!("--size {} is outside 1..=4096", args.size)));
    }
    // Only the variant shown is compiled; picking another compiles it in the background.
    let features = args.feature.iter().map(|f| split(f, "--feature")).collect::<Result<Vec<_>, _>>()?;
    let loaded = compile_one(&args.material, &features, &[], false)?;
    let mesh = load_mesh(&args.mesh).map_err(user)?;
    let environment = match &args.environment {
        Some(path) => Environment::from_file(path).map_err(|e| user(e.to_string()))?,
        None => Environment::sky(),
    };
    let (instance, touched) = initial_instance(&loaded, &features, &args.set)?;
    // One GPU for the whole process; the renderer borrows it for as long as the window lives.
    let gpu: &'static Gpu = Box::leak(Box::new(Gpu::new().map_err(|e| user(e.to_string()))?));
    let mut renderer = Renderer::new(gpu).map_err(|e| user(e.to_string()))?;
    renderer.set_samples(args.samples).map_err(|e| user(e.to_string()))?;
    // Before the window opens: the first frame compiles nothing (variants compiled later are
    // prewarmed on their compile thread, `reload::prewarmed`).
    renderer.prewarm(&loaded.lib, &loaded.lib.warm_list()).map_err(|e| user(e.to_string()))?;
    let outcome: Arc<Mutex<Option<Result<String, String>>>> = Arc::new(Mutex::new(None));
    let size = args.size as f32;
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([size + 400.0, size.max(600.0) + 24.0])
            .with_title(format!("weft view — {}", args.material.display())),
        ..Default::default()
    };
    let plan = screenshot_plan(&args);
    let state_outcome = outcome.clone();
    let material = args.material.clone();
    let mesh_spec = args.mesh.clone();
    let result = eframe::run_native(
        "weft-view",
        native,
        Box::new(move |cc| {
            let start = Start {
                path: material,
                loaded,
                instance,
                gpu,
                renderer,
                mesh,
                mesh_spec,
                environment,
                size: args.size,
                plan,
                outcome: state_outcome,
                touched,
            };
            let viewer = Viewer::new(cc.egui_ctx.clone(), start)?;
            Ok(Box::new(viewer) as Box<dyn eframe::App>)
        }),
    );
    if let Err(e) = result {
        return Err(Failure {
            diags: vec![Diagnostic::error(Code::RenderFailed, format!("cannot open the viewer window: {e}"))
                .note("the viewer needs a display (under CI: xvfb-run) and a Vulkan driver (lavapipe)")],
            sources: None,
        });
    }
    match outcome.lock().map(|mut o| o.take()).unwrap_or(None) {
        Some(Ok(message)) => {
            println!("{message}");
            Ok(())
        }
        Some(Err(message)) => Err(user(message)),
        None => Ok(()),
    }
}

/// The shown material's instance with `--feature`'s and `--set`'s values, and the names
/// they set (kept across reloads).
fn initial_instance(
    loaded: &Loaded,
    features: &[(String, String)],
    sets: &[String],
) -> Result<(MaterialInstance, HashSet<String>), Failure> {
    let mut instance = loaded.lib.instance(&loaded.name).map_err(|e| user(e.to_string()))?;
    let mut touched = HashSet::new();
    let pairs: Vec<(&str, &str)> = features.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    instance.set_features(&pairs).map_err(|e| user(e.to_string()))?;
    touched.extend(features.iter().map(|(k, _)| k.clone()));
    for p in sets {
        let (k, v) = split(p, "--set")?;
        instance.set_text(&k, &v).map_err(|e| user(e.to_string()))?;
        touched.insert(k);
    }
    Ok((instance, touched))
}

/// `--screenshot`'s plan: the file, the frames and reloads before it, the deadline.
fn screenshot_plan(args: &ViewArgs) -> Option<Plan> {
    args.screenshot.clone().map(|path| Plan {
        path,
        frames: args.frames,
        reloads: args.reloads,
        deadline: Instant::now() + Duration::from_secs(args.timeout),
        requested: false,
        image: Arc::new(Mutex::new(None)),
    })
}

/// What a background compile was for.
#[derive(Clone, Debug)]
enum Compile {
    /// The material's files changed: the shown variant again.
    Reload,
    /// Another variant: the static feature values it was asked for.
    Variant(Vec<(String, String)>),
}

/// A `--screenshot` request.
struct Plan {
    path: PathBuf,
    frames: u32,
    reloads: u32,
    deadline: Instant,
    requested: bool,
    image: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
}

struct Viewer {
    ctx: egui::Context,
    path: PathBuf,
    loaded: Loaded,
    instance: MaterialInstance,
    gpu: &'static Gpu,
    renderer: Renderer<'static>,
    mesh: Arc<Mesh>,
    mesh_spec: String,
    size: u32,
    orbit: Orbit,
    /// (azimuth, elevation) in degrees once the user moves the light; `None` keeps the
    /// default light of `Scene::new`.
    light: Option<(f32, f32)>,
    /// What the materials are lit by (`--environment`, or the procedural sky), with the
    /// panel's reflection and ambient intensities.
    environment: Environment,
    /// What the viewport shows.
    frame: Frame,
    /// The next frame must be rendered (a value, the camera or the variant changed).
    dirty: bool,
    /// Params, features and textures the user changed: kept across reloads.
    touched: HashSet<String>,
    texture_files: BTreeMap<String, String>,
    error: Option<String>,
    status: String,
    save_name: String,
    /// Hot reload and background variant compiles.
    reload: Reloads,
    plan: Option<Plan>,
    outcome: Arc<Mutex<Option<Result<String, String>>>>,
}

/// What the viewer opens with.
struct Start {
    /// The material file shown (its folder is watched).
    path: PathBuf,
    /// Its compiled variant, and the instance with the user's `--set`/`--feature` values.
    loaded: Loaded,
    instance: MaterialInstance,
    gpu: &'static Gpu,
    renderer: Renderer<'static>,
    mesh: Mesh,
    mesh_spec: String,
    environment: Environment,
    /// Viewport size in pixels (square).
    size: u32,
    plan: Option<Plan>,
    /// Where a `--screenshot` run leaves its result for `run`.
    outcome: Arc<Mutex<Option<Result<String, String>>>>,
    /// Params and features set on the command line: kept across reloads.
    touched: HashSet<String>,
}

impl Viewer {
    fn new(ctx: egui::Context, start: Start) -> Result<Viewer, Box<dyn std::error::Error + Send + Sync>> {
        let Start { path, loaded, instance, gpu, renderer, mesh, mesh_spec, environment, size, plan, outcome, touched } =
            start;
        let reload = Reloads::watch(&ctx, &path)?;
        let save_name = format!("{}_preset", loaded.name);
        println!("weft view: watching {} for changes", path.display());
        Ok(Viewer {
            ctx,
            path,
            loaded,
            instance,
            gpu,
            renderer,
            mesh: Arc::new(mesh),
            mesh_spec,
            size,
            orbit: Orbit::default(),
            light: None,
            environment,
            frame: Frame::default(),
            dirty: true,
            touched,
            texture_files: BTreeMap::new(),
            error: None,
            status: String::new(),
            save_name,
            reload,
            plan,
            outcome,
        })
    }
}

impl eframe::App for Viewer {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.poll_reload();
        self.refresh();
        egui::Panel::left("weft-panel").exact_size(380.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.heading(&self.loaded.name);
                if !self.instance.info.doc.is_empty() {
                    ui.label(egui::RichText::new(self.instance.info.doc.clone()).small());
                }
                if let Some(err) = &self.error {
                    egui::Frame::group(ui.style()).stroke(egui::Stroke::new(1.0, egui::Color32::RED)).show(ui, |ui| {
                        ui.colored_label(egui::Color32::RED, "compile error — showing the last good material");
                        ui.label(egui::RichText::new(err.clone()).monospace().small());
                    });
                }
                ui.label(egui::RichText::new(format!("variant: {}", self.instance.variant_key())).small());
                if !self.status.is_empty() {
                    ui.label(egui::RichText::new(self.status.clone()).italics());
                }
                ui.separator();
                self.scene_controls(ui);
                self.feature_controls(ui);
                self.param_controls(ui);
                self.texture_controls(ui);
                self.save_controls(ui);
            });
        });
        egui::CentralPanel::default().show(ui, |ui| {
            if let Some(t) = &self.frame.texture {
                let size = egui::vec2(self.size as f32, self.size as f32) / ctx.pixels_per_point();
                let response = ui.add(egui::Image::new((t.id(), size)).sense(egui::Sense::drag()));
                let ppp = ctx.pixels_per_point();
                self.frame.viewport_px = Some(egui::Rect::from_min_max(
                    (response.rect.min.to_vec2() * ppp).to_pos2(),
                    (response.rect.max.to_vec2() * ppp).to_pos2(),
                ));
                if response.dragged() {
                    let d = response.drag_delta();
                    self.orbit.yaw_degrees -= (d.x * 0.01).to_degrees();
                    self.orbit.pitch_degrees =
                        (self.orbit.pitch_degrees + (d.y * 0.01).to_degrees()).clamp(-86.0, 86.0);
                    self.dirty = true;
                }
                if response.hovered() {
                    let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                    if scroll != 0.0 {
                        self.orbit.distance = (self.orbit.distance * (1.0 - scroll * 0.002)).clamp(1.2, 20.0);
                        self.dirty = true;
                    }
                }
            }
        });
        if !self.dirty {
            self.frame.current += 1;
        } else {
            ctx.request_repaint();
        }
        self.drive_plan(&ctx);
    }
}
