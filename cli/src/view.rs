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

use crate::render::{compile_one, split, Loaded};
use crate::Failure;
use eframe::egui;
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use weft_compiler::diag::{Code, Diagnostic};
use weft_runtime::{tone_map, Camera, Gpu, Image, MaterialInstance, Mesh, Renderer, Scene, Texture, Value};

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
    /// Size of the rendered view in pixels (square).
    #[arg(long, default_value_t = 512)]
    pub size: u32,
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
    let loaded = compile_one(&args.material, &features, &[])?;
    let mesh = load_mesh(&args.mesh).map_err(user)?;
    let mut instance = loaded.lib.instance(&loaded.name).map_err(|e| user(e.to_string()))?;
    let mut touched = HashSet::new();
    let pairs: Vec<(&str, &str)> = features.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    instance.set_features(&pairs).map_err(|e| user(e.to_string()))?;
    touched.extend(features.iter().map(|(k, _)| k.clone()));
    for p in &args.set {
        let (k, v) = split(p, "--set")?;
        instance.set_text(&k, &v).map_err(|e| user(e.to_string()))?;
        touched.insert(k);
    }
    // One GPU for the whole process; the renderer borrows it for as long as the window lives.
    let gpu: &'static Gpu = Box::leak(Box::new(Gpu::new().map_err(|e| user(e.to_string()))?));
    let renderer = Renderer::new(gpu).map_err(|e| user(e.to_string()))?;
    let outcome: Arc<Mutex<Option<Result<String, String>>>> = Arc::new(Mutex::new(None));
    let size = args.size as f32;
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([size + 400.0, size.max(600.0) + 24.0])
            .with_title(format!("weft view — {}", args.material.display())),
        ..Default::default()
    };
    let plan = args.screenshot.clone().map(|path| Plan {
        path,
        frames: args.frames,
        reloads: args.reloads,
        deadline: Instant::now() + Duration::from_secs(args.timeout),
        requested: false,
        image: Arc::new(Mutex::new(None)),
    });
    let state_outcome = outcome.clone();
    let material = args.material.clone();
    let mesh_spec = args.mesh.clone();
    let result = eframe::run_native(
        "weft-view",
        native,
        Box::new(move |cc| {
            let viewer = Viewer::new(
                cc.egui_ctx.clone(),
                material,
                loaded,
                instance,
                gpu,
                renderer,
                mesh,
                mesh_spec,
                args.size,
                plan,
                state_outcome,
                touched,
            )?;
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
    let outcome = outcome.lock().map(|mut o| o.take()).unwrap_or(None);
    match outcome {
        Some(Ok(message)) => {
            println!("{message}");
            Ok(())
        }
        Some(Err(message)) => Err(user(message)),
        None => Ok(()),
    }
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

/// The camera orbits the origin; the defaults reproduce `Camera::perspective_default()`.
#[derive(Clone, Copy)]
struct Orbit {
    yaw: f32,
    pitch: f32,
    distance: f32,
}

impl Default for Orbit {
    fn default() -> Self {
        let eye = glam::Vec3::new(0.0, 0.4, 3.2);
        Orbit { yaw: 0.0, pitch: (eye.y / eye.length()).asin(), distance: eye.length() }
    }
}

impl Orbit {
    fn camera(&self) -> Camera {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let eye = glam::Vec3::new(cp * sy, sp, cp * cy) * self.distance;
        match Camera::perspective_default() {
            Camera::Perspective { target, up, fov_y_degrees, near, far, .. } => {
                Camera::Perspective { eye, target, up, fov_y_degrees, near, far }
            }
            other => other,
        }
    }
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
    environment: bool,
    texture: Option<egui::TextureHandle>,
    /// The last frame rendered (linear HDR), for the screenshot button.
    last_image: Option<Image>,
    dirty: bool,
    /// Params, features and textures the user changed: kept across reloads.
    touched: HashSet<String>,
    texture_files: BTreeMap<String, String>,
    error: Option<String>,
    status: String,
    save_name: String,
    reload_tx: Sender<(Compile, Result<Loaded, String>)>,
    reload_rx: Receiver<(Compile, Result<Loaded, String>)>,
    /// Variants compiled so far (one library each), by key: switching back is immediate.
    variants: BTreeMap<String, Loaded>,
    /// Static feature values asked for while their variant compiles (the old one stays shown).
    pending: Option<Vec<(String, String)>>,
    changes: Receiver<()>,
    _watcher: Option<notify::RecommendedWatcher>,
    reload_due: Option<Instant>,
    compiling: bool,
    reloads: u32,
    frames_current: u32,
    plan: Option<Plan>,
    outcome: Arc<Mutex<Option<Result<String, String>>>>,
    viewport_px: Option<egui::Rect>,
}

impl Viewer {
    #[allow(clippy::too_many_arguments)]
    fn new(
        ctx: egui::Context,
        path: PathBuf,
        loaded: Loaded,
        instance: MaterialInstance,
        gpu: &'static Gpu,
        renderer: Renderer<'static>,
        mesh: Mesh,
        mesh_spec: String,
        size: u32,
        plan: Option<Plan>,
        outcome: Arc<Mutex<Option<Result<String, String>>>>,
        touched: HashSet<String>,
    ) -> Result<Viewer, Box<dyn std::error::Error + Send + Sync>> {
        let (reload_tx, reload_rx) = channel();
        let (change_tx, changes) = channel();
        // Watch the material's folder: the file itself and siblings it extends.
        let watcher = {
            use notify::Watcher;
            let repaint = ctx.clone();
            let mut w = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
                if let Ok(e) = event {
                    let relevant = e.kind.is_modify() || e.kind.is_create();
                    if relevant && e.paths.iter().any(|p| p.extension().is_some_and(|x| x == "toml")) {
                        let _ = change_tx.send(());
                        repaint.request_repaint();
                    }
                }
            })?;
            let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
            w.watch(dir, notify::RecursiveMode::NonRecursive)?;
            Some(w)
        };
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
            environment: true,
            texture: None,
            last_image: None,
            dirty: true,
            touched,
            texture_files: BTreeMap::new(),
            error: None,
            status: String::new(),
            save_name,
            reload_tx,
            reload_rx,
            variants: BTreeMap::new(),
            pending: None,
            changes,
            _watcher: watcher,
            reload_due: None,
            compiling: false,
            reloads: 0,
            frames_current: 0,
            plan,
            outcome,
            viewport_px: None,
        })
    }

    fn scene(&self) -> Scene {
        let mut scene = Scene::new(self.orbit.camera());
        if let Some((az, el)) = self.light {
            let (sa, ca) = az.to_radians().sin_cos();
            let (se, ce) = el.to_radians().sin_cos();
            scene.main_light.direction = glam::Vec3::new(ce * sa, se, ce * ca);
        }
        if !self.environment {
            scene.environment.intensity = 0.0;
        }
        scene.add(self.mesh.clone(), self.instance.clone());
        scene
    }

    /// Renders the material if anything changed, into the egui texture (tone-mapped, sRGB,
    /// over [`BACKGROUND`]).
    fn refresh(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
        self.frames_current = 0;
        let scene = self.scene();
        match self.renderer.render(&self.loaded.lib, &scene, self.size, self.size) {
            Ok(hdr) => {
                let mapped = tone_map(&hdr);
                let mut rgba = Vec::with_capacity(mapped.rgba.len() * 4);
                for p in &mapped.rgba {
                    let a = p[3].clamp(0.0, 1.0);
                    for (c, bg) in BACKGROUND.iter().enumerate() {
                        let v = (weft_runtime::texture::linear_to_srgb(p[c]) * 255.0).round().clamp(0.0, 255.0);
                        rgba.push((v * a + f32::from(*bg) * (1.0 - a)).round() as u8);
                    }
                    rgba.push(255);
                }
                let image = egui::ColorImage::from_rgba_unmultiplied([self.size as usize, self.size as usize], &rgba);
                match &mut self.texture {
                    Some(t) => t.set(image, egui::TextureOptions::NEAREST),
                    None => {
                        self.texture =
                            Some(self.ctx.load_texture("weft-viewport", image, egui::TextureOptions::NEAREST))
                    }
                }
                self.last_image = Some(hdr);
            }
            Err(e) => self.status = format!("render failed: {e}"),
        }
    }

    /// File events, finished background compiles, and new compiles when due.
    fn poll_reload(&mut self) {
        let mut changed = false;
        while self.changes.try_recv().is_ok() {
            changed = true;
        }
        if changed {
            // Editors write in several steps: wait until the file has been quiet briefly.
            self.reload_due = Some(Instant::now() + Duration::from_millis(150));
        }
        if let Some(due) = self.reload_due {
            if Instant::now() >= due && !self.compiling {
                self.reload_due = None;
                self.spawn_compile(Compile::Reload, self.static_features(&[]));
            } else {
                self.ctx.request_repaint_after(Duration::from_millis(50));
            }
        }
        while let Ok((what, result)) = self.reload_rx.try_recv() {
            self.compiling = false;
            match (what, result) {
                (Compile::Reload, Ok(loaded)) => match self.carry_over(&loaded, &[]) {
                    Ok(instance) => {
                        // The sources changed: variants compiled before are stale.
                        self.variants.clear();
                        self.loaded = loaded;
                        self.instance = instance;
                        self.error = None;
                        self.reloads += 1;
                        self.status = format!("reloaded ({})", self.reloads);
                        println!("weft view: reloaded {} ({})", self.path.display(), self.reloads);
                        self.dirty = true;
                    }
                    Err(e) => self.error = Some(e),
                },
                (Compile::Variant(wanted), Ok(loaded)) => {
                    self.pending = None;
                    let key = self.key_of(&wanted);
                    match self.switch_to(loaded, &wanted) {
                        Ok(()) => {
                            self.error = None;
                            self.status = format!("compiled {key}");
                            println!("weft view: compiled variant {key}");
                        }
                        Err(e) => self.status = e,
                    }
                }
                (Compile::Reload, Err(text)) => {
                    self.status = "compile error: showing the last good material".into();
                    println!("weft view: compile error in {}", self.path.display());
                    self.error = Some(text);
                }
                (Compile::Variant(_), Err(text)) => {
                    self.pending = None;
                    self.status = "that variant does not compile: showing the last one".into();
                    self.error = Some(text);
                }
            }
        }
    }

    /// The static feature values shown, with `overrides` applied.
    fn static_features(&self, overrides: &[(String, String)]) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> = self
            .instance
            .info
            .features
            .iter()
            .filter(|f| f.mode == weft_runtime::manifest::FeatureMode::Static)
            .filter_map(|f| self.instance.feature(&f.name).ok().map(|v| (f.name.clone(), v.to_string())))
            .collect();
        for (k, v) in overrides {
            match out.iter_mut().find(|(n, _)| n == k) {
                Some(slot) => slot.1 = v.clone(),
                None => out.push((k.clone(), v.clone())),
            }
        }
        out
    }

    fn key_of(&self, features: &[(String, String)]) -> String {
        features.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(",")
    }

    /// Shows the variant with these static feature values changed: at once when it was
    /// compiled before, else after a background compile (the current one stays on screen).
    fn request_variant(&mut self, overrides: Vec<(String, String)>) {
        for (k, _) in &overrides {
            self.touched.insert(k.clone());
        }
        let wanted = self.static_features(&overrides);
        let key = self.key_of(&wanted);
        if let Some(loaded) = self.variants.remove(&key) {
            if let Err(e) = self.switch_to(loaded, &wanted) {
                self.status = e;
            }
            return;
        }
        if self.compiling {
            self.status = "busy compiling; pick it again in a moment".into();
            return;
        }
        self.pending = Some(wanted.clone());
        self.spawn_compile(Compile::Variant(wanted.clone()), wanted);
        self.status = format!("compiling {key}…");
    }

    /// Shows `loaded` (a one-variant library) with what the user changed carried over; the
    /// library shown so far is kept for switching back.
    fn switch_to(&mut self, loaded: Loaded, wanted: &[(String, String)]) -> Result<(), String> {
        let instance = self.carry_over(&loaded, wanted)?;
        let old = std::mem::replace(&mut self.loaded, loaded);
        self.variants.insert(old.lib_key(), old);
        self.instance = instance;
        self.dirty = true;
        Ok(())
    }

    fn spawn_compile(&mut self, what: Compile, features: Vec<(String, String)>) {
        self.compiling = true;
        if matches!(what, Compile::Reload) {
            self.status = "compiling…".into();
        }
        let (tx, path, ctx) = (self.reload_tx.clone(), self.path.clone(), self.ctx.clone());
        std::thread::spawn(move || {
            let _ = tx.send((what, compile_one(&path, &features, &[]).map_err(|f| f.text)));
            ctx.request_repaint();
        });
    }

    /// A fresh instance of a (re)compiled material with what the user changed carried over
    /// (where the param, feature or texture still exists with the same type) and the
    /// static feature values `wanted`, all features set at once (the library may hold only
    /// that one variant).
    fn carry_over(&self, loaded: &Loaded, wanted: &[(String, String)]) -> Result<MaterialInstance, String> {
        let mut next = loaded.lib.instance(&loaded.name).map_err(|e| e.to_string())?;
        for p in &self.instance.info.params {
            if !self.touched.contains(&p.name) {
                continue;
            }
            let same_type = next.info.params.iter().any(|q| q.name == p.name && q.ty == p.ty);
            if let (true, Ok(v)) = (same_type, self.instance.get(&p.name)) {
                let _ = next.set(&p.name, v);
            }
        }
        let mut features: Vec<(String, String)> = self
            .instance
            .info
            .features
            .iter()
            .filter(|f| self.touched.contains(&f.name) && next.info.features.iter().any(|g| g.name == f.name))
            .filter_map(|f| self.instance.feature(&f.name).ok().map(|v| (f.name.clone(), v.to_string())))
            .collect();
        for (k, v) in wanted {
            match features.iter_mut().find(|(n, _)| n == k) {
                Some(slot) => slot.1 = v.clone(),
                None => features.push((k.clone(), v.clone())),
            }
        }
        let pairs: Vec<(&str, &str)> = features.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
        next.set_features(&pairs).map_err(|e| e.to_string())?;
        for (name, file) in &self.texture_files {
            if let Ok(space) = next.texture_space(name) {
                if let Ok(t) = Texture::from_png(self.gpu, file, space) {
                    let _ = next.set_texture(name, t);
                }
            }
        }
        Ok(next)
    }

    fn feature_controls(&mut self, ui: &mut egui::Ui) {
        let features = self.instance.info.features.clone();
        if features.is_empty() {
            return;
        }
        egui::CollapsingHeader::new("Features").default_open(true).show(ui, |ui| {
            for f in &features {
                let current = self.instance.feature(&f.name).map(str::to_string).unwrap_or_default();
                let label = shown_name(&f.label, &f.name);
                let mut chosen = current.clone();
                let response = if f.toggle {
                    let mut on = current == "on";
                    let r = ui.checkbox(&mut on, &label);
                    chosen = if on { "on".into() } else { "off".into() };
                    r
                } else {
                    egui::ComboBox::from_label(&label)
                        .selected_text(&current)
                        .show_ui(ui, |ui| {
                            for v in &f.values {
                                ui.selectable_value(&mut chosen, v.clone(), v);
                            }
                        })
                        .response
                };
                let tip = format!("{}{}({} feature)", f.doc, if f.doc.is_empty() { "" } else { "\n" }, f.mode);
                response.on_hover_text(tip);
                if chosen != current {
                    match self.instance.set_feature(&f.name, &chosen) {
                        // Not compiled yet: compile it, keep showing this one.
                        Err(weft_runtime::Error::VariantNotBuilt { .. }) => {
                            self.request_variant(vec![(f.name.clone(), chosen)])
                        }
                        r => self.user_change(&f.name, r),
                    }
                }
            }
        });
    }

    fn param_controls(&mut self, ui: &mut egui::Ui) {
        let params = self.instance.info.params.clone();
        let mut groups: BTreeMap<String, Vec<weft_runtime::manifest::ParamInfo>> = BTreeMap::new();
        let mut order: Vec<String> = Vec::new();
        for p in params {
            let g = if p.group.is_empty() { "Parameters".to_string() } else { p.group.clone() };
            if !order.contains(&g) {
                order.push(g.clone());
            }
            groups.entry(g).or_default().push(p);
        }
        for g in order {
            let Some(list) = groups.get(&g) else { continue };
            egui::CollapsingHeader::new(&g).default_open(true).show(ui, |ui| {
                for p in list {
                    self.param_control(ui, p);
                }
            });
        }
    }

    fn param_control(&mut self, ui: &mut egui::Ui, p: &weft_runtime::manifest::ParamInfo) {
        let Ok(value) = self.instance.get(&p.name) else { return };
        let label = shown_name(&p.label, &p.name);
        let mut tip = p.doc.clone();
        if let Some(u) = &p.unit {
            tip.push_str(&format!("{}unit: {u}", if tip.is_empty() { "" } else { "\n" }));
        }
        if let Some([lo, hi]) = p.range {
            tip.push_str(&format!("{}range: {lo} .. {hi}", if tip.is_empty() { "" } else { "\n" }));
        }
        let range = p.range.map(|[lo, hi]| (lo as f32, hi as f32));
        let mut next = value;
        let response = ui
            .horizontal(|ui| match &mut next {
                Value::F32(v) => match range {
                    Some((lo, hi)) => ui.add(egui::Slider::new(v, lo..=hi).text(&label)),
                    None => ui.add(egui::DragValue::new(v).speed(0.01).prefix(format!("{label} "))),
                },
                Value::Vec4(v) if p.ty == weft_runtime::manifest::ParamType::Color => {
                    let mut c = egui::Rgba::from_rgba_unmultiplied(v[0], v[1], v[2], v[3]);
                    let r = egui::widgets::color_picker::color_edit_button_rgba(
                        ui,
                        &mut c,
                        egui::widgets::color_picker::Alpha::OnlyBlend,
                    );
                    let rgba = c.to_rgba_unmultiplied();
                    *v = rgba;
                    ui.label(&label);
                    r
                }
                Value::Vec2(v) => vector(ui, v, &label),
                Value::Vec3(v) => vector(ui, v, &label),
                Value::Vec4(v) => vector(ui, v, &label),
                Value::I32(v) => match range {
                    Some((lo, hi)) => ui.add(egui::Slider::new(v, lo as i32..=hi as i32).text(&label)),
                    None => ui.add(egui::DragValue::new(v).prefix(format!("{label} "))),
                },
                Value::U32(v) => match range {
                    Some((lo, hi)) => {
                        ui.add(egui::Slider::new(v, lo.max(0.0) as u32..=hi.max(0.0) as u32).text(&label))
                    }
                    None => ui.add(egui::DragValue::new(v).prefix(format!("{label} "))),
                },
                Value::Bool(v) => ui.checkbox(v, &label),
            })
            .inner;
        if !tip.is_empty() {
            response.on_hover_text(tip);
        }
        if next != value {
            let r = self.instance.set(&p.name, next);
            self.user_change(&p.name, r);
        }
    }

    /// After the user set `name`: remember it (kept across reloads) and re-render, or say why not.
    fn user_change(&mut self, name: &str, result: weft_runtime::Result<()>) {
        match result {
            Ok(()) => {
                self.touched.insert(name.to_string());
                self.dirty = true;
            }
            Err(e) => self.status = e.to_string(),
        }
    }

    fn texture_controls(&mut self, ui: &mut egui::Ui) {
        let textures = self.instance.info.textures.clone();
        if textures.is_empty() {
            return;
        }
        egui::CollapsingHeader::new("Textures").default_open(false).show(ui, |ui| {
            for t in &textures {
                let label = shown_name(&t.label, &t.name);
                ui.label(format!("{label} ({}, {}; fallback {})", t.dimension, t.color, t.fallback))
                    .on_hover_text(&t.doc);
                let file = self.texture_files.entry(t.name.clone()).or_default();
                let mut load = false;
                ui.horizontal(|ui| {
                    ui.add(egui::TextEdit::singleline(file).hint_text("PNG file").desired_width(220.0));
                    load = ui.button("Load").clicked();
                });
                if load {
                    let file = file.clone();
                    let space = t.color;
                    match Texture::from_png(self.gpu, &file, space)
                        .and_then(|tex| self.instance.set_texture(&t.name, tex))
                    {
                        Ok(()) => {
                            self.status = format!("loaded {file} into {}", t.name);
                            self.dirty = true;
                        }
                        // The texture switches on a variant not compiled yet.
                        Err(weft_runtime::Error::VariantNotBuilt { .. }) if t.feature.is_some() => {
                            if let Some(link) = &t.feature {
                                self.request_variant(vec![(link.name.clone(), link.value.clone())]);
                            }
                        }
                        Err(e) => {
                            self.status = e.to_string();
                            self.texture_files.remove(&t.name);
                        }
                    }
                }
            }
        });
        self.texture_files.retain(|_, f| !f.is_empty());
    }

    fn scene_controls(&mut self, ui: &mut egui::Ui) {
        egui::CollapsingHeader::new("Scene").default_open(true).show(ui, |ui| {
            let mut spec = self.mesh_spec.clone();
            ui.horizontal(|ui| {
                egui::ComboBox::from_label("mesh").selected_text(&spec).show_ui(ui, |ui| {
                    for m in ["sphere", "plane", "cloth", "cube"] {
                        ui.selectable_value(&mut spec, m.to_string(), m);
                    }
                });
            });
            let mut gltf = if spec.ends_with(".gltf") || spec.ends_with(".glb") { spec.clone() } else { String::new() };
            ui.horizontal(|ui| {
                ui.add(egui::TextEdit::singleline(&mut gltf).hint_text("glTF file").desired_width(220.0));
                if ui.button("Load").clicked() && !gltf.is_empty() {
                    spec = gltf.clone();
                }
            });
            if spec != self.mesh_spec {
                match load_mesh(&spec) {
                    Ok(m) => {
                        self.mesh = Arc::new(m);
                        self.mesh_spec = spec;
                        self.dirty = true;
                    }
                    Err(e) => self.status = e,
                }
            }
            self.dirty |= ui.checkbox(&mut self.environment, "environment (reflections)").changed();
            let (mut az, mut el) = self.light.unwrap_or_else(|| {
                let d = Scene::new(Camera::perspective_default()).main_light.direction;
                (d.x.atan2(d.z).to_degrees(), d.y.asin().to_degrees())
            });
            let a = ui.add(egui::Slider::new(&mut az, -180.0..=180.0).text("light azimuth °"));
            let e = ui.add(egui::Slider::new(&mut el, -89.0..=89.0).text("light elevation °"));
            if a.changed() || e.changed() {
                self.light = Some((az, el));
                self.dirty = true;
            }
            if ui.button("Reset camera and light").clicked() {
                self.orbit = Orbit::default();
                self.light = None;
                self.dirty = true;
            }
        });
    }

    fn save_controls(&mut self, ui: &mut egui::Ui) {
        egui::CollapsingHeader::new("Save").default_open(true).show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.label("name");
                ui.text_edit_singleline(&mut self.save_name);
            });
            ui.horizontal(|ui| {
                if ui
                    .button("Save as material")
                    .on_hover_text("NAME.toml beside the material: extends it with the current values as defaults")
                    .clicked()
                {
                    self.status = self.save_material().unwrap_or_else(|e| e);
                }
                if ui.button("Save preset").on_hover_text("NAME.preset.json: the current values").clicked() {
                    self.status = self.save_preset().unwrap_or_else(|e| e);
                }
                if ui.button("Screenshot").on_hover_text("NAME.png: the view, tone-mapped").clicked() {
                    self.status = self.save_screenshot().unwrap_or_else(|e| e);
                }
            });
        });
    }

    fn save_dir(&self) -> PathBuf {
        self.path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf()
    }

    fn valid_save_name(&self) -> Result<String, String> {
        let n = self.save_name.trim();
        if weft_compiler::material::is_identifier(n) {
            Ok(n.to_string())
        } else {
            Err(format!("`{n}` is not a material name (ASCII letters, digits, `_`)"))
        }
    }

    /// A child material: `extends` this one, with every current value as its default.
    fn save_material(&self) -> Result<String, String> {
        let name = self.valid_save_name()?;
        let parent = self.path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        let text = child_material(&parent, &name, &self.instance);
        let path = self.save_dir().join(format!("{name}.toml"));
        write_atomically(&path, text.as_bytes())?;
        Ok(format!("saved {}", path.display()))
    }

    fn save_preset(&self) -> Result<String, String> {
        let name = self.valid_save_name()?;
        let mut params = serde_json::Map::new();
        for p in &self.instance.info.params {
            if let Ok(v) = self.instance.get(&p.name) {
                params.insert(p.name.clone(), serde_json::from_str(&toml_value(&v)).unwrap_or(serde_json::Value::Null));
            }
        }
        let mut features = serde_json::Map::new();
        for f in &self.instance.info.features {
            if let Ok(v) = self.instance.feature(&f.name) {
                features.insert(f.name.clone(), serde_json::json!(v));
            }
        }
        let json = serde_json::json!({"material": self.loaded.name, "params": params, "features": features});
        let path = self.save_dir().join(format!("{name}.preset.json"));
        let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())? + "\n";
        write_atomically(&path, text.as_bytes())?;
        Ok(format!("saved {}", path.display()))
    }

    fn save_screenshot(&self) -> Result<String, String> {
        let name = self.valid_save_name()?;
        let image = self.last_image.as_ref().ok_or("nothing rendered yet")?;
        let path = self.save_dir().join(format!("{name}.png"));
        weft_runtime::render::write_png(image, weft_runtime::Aov::Beauty, &path).map_err(|e| e.to_string())?;
        Ok(format!("saved {}", path.display()))
    }

    /// `--screenshot`: request the capture when ready, write it when it arrives.
    fn drive_plan(&mut self, ctx: &egui::Context) {
        let Some(plan) = &mut self.plan else { return };
        ctx.request_repaint();
        let arrived = plan.image.lock().ok().and_then(|mut i| i.take());
        if let Some(image) = arrived {
            let result = write_color_image(&image, &plan.path).map(|()| {
                let vp = self.viewport_px.unwrap_or(egui::Rect::NOTHING);
                format!(
                    "weft view: screenshot {} (window {}x{}, viewport at {},{} {}x{} px)",
                    plan.path.display(),
                    image.size[0],
                    image.size[1],
                    vp.min.x.round(),
                    vp.min.y.round(),
                    vp.width().round(),
                    vp.height().round()
                )
            });
            if let Ok(mut o) = self.outcome.lock() {
                *o = Some(result);
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            self.plan = None;
            return;
        }
        if Instant::now() > plan.deadline {
            if let Ok(mut o) = self.outcome.lock() {
                *o = Some(Err(format!(
                    "timed out: {} of {} reloads, {} frames{}",
                    self.reloads,
                    plan.reloads,
                    self.frames_current,
                    self.error.as_ref().map(|e| format!("; last compile error:\n{e}")).unwrap_or_default()
                )));
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            self.plan = None;
            return;
        }
        let ready = self.reloads >= plan.reloads && self.frames_current >= plan.frames && !self.dirty;
        if ready && !plan.requested {
            plan.requested = true;
            let slot = plan.image.clone();
            let repaint = ctx.clone();
            ctx.request_screenshot(move |image| {
                if let Ok(mut s) = slot.lock() {
                    *s = Some(image);
                }
                repaint.request_repaint();
            });
        }
    }
}

/// The text of a material named `name` that extends the sibling file `parent`.toml with
/// every current value of `instance` as its default.
fn child_material(parent: &str, name: &str, instance: &MaterialInstance) -> String {
    let mut text =
        format!("# Saved by `weft view` from {parent}.toml.\n[material]\nname = \"{name}\"\nextends = \"{parent}\"\n");
    for p in &instance.info.params {
        if let Ok(v) = instance.get(&p.name) {
            text.push_str(&format!("\n[params.{}]\ndefault = {}\n", p.name, toml_value(&v)));
        }
    }
    for f in &instance.info.features {
        if let Ok(v) = instance.feature(&f.name) {
            text.push_str(&format!("\n[features.{}]\ndefault = \"{v}\"\n", f.name));
        }
    }
    text
}

/// What the panel calls an item: its label, or its name when it has none.
fn shown_name(label: &str, name: &str) -> String {
    if label.is_empty() { name } else { label }.to_string()
}

fn vector<const N: usize>(ui: &mut egui::Ui, v: &mut [f32; N], label: &str) -> egui::Response {
    let mut response = ui.add(egui::DragValue::new(&mut v[0]).speed(0.01));
    for c in v.iter_mut().skip(1) {
        response |= ui.add(egui::DragValue::new(c).speed(0.01));
    }
    ui.label(label);
    response
}

/// A value as TOML (and JSON) text.
fn toml_value(v: &Value) -> String {
    let list = |xs: &[f32]| format!("[{}]", xs.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", "));
    match v {
        Value::F32(x) => format!("{x:?}"),
        Value::Vec2(x) => list(x),
        Value::Vec3(x) => list(x),
        Value::Vec4(x) => list(x),
        Value::I32(x) => x.to_string(),
        Value::U32(x) => x.to_string(),
        Value::Bool(x) => x.to_string(),
    }
}

fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    // Never replace a link, device or FIFO with a regular file.
    weft_runtime::files::check_writable(path).map_err(|e| e.to_string())?;
    let tmp = path.with_extension(format!("tmp-{}", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("cannot write {}: {e}", path.display())
    })
}

/// An egui screenshot (sRGB 8-bit, premultiplied alpha; the window is opaque) as RGB PNG.
fn write_color_image(image: &egui::ColorImage, path: &Path) -> Result<(), String> {
    let [w, h] = image.size;
    let mut rgb = Vec::with_capacity(w * h * 3);
    for p in &image.pixels {
        rgb.extend_from_slice(&[p.r(), p.g(), p.b()]);
    }
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, w as u32, h as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(&rgb).map_err(|e| e.to_string())?;
    }
    write_atomically(path, &bytes)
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
            if let Some(t) = &self.texture {
                let size = egui::vec2(self.size as f32, self.size as f32) / ctx.pixels_per_point();
                let response = ui.add(egui::Image::new((t.id(), size)).sense(egui::Sense::drag()));
                let ppp = ctx.pixels_per_point();
                self.viewport_px = Some(egui::Rect::from_min_max(
                    (response.rect.min.to_vec2() * ppp).to_pos2(),
                    (response.rect.max.to_vec2() * ppp).to_pos2(),
                ));
                if response.dragged() {
                    let d = response.drag_delta();
                    self.orbit.yaw -= d.x * 0.01;
                    self.orbit.pitch = (self.orbit.pitch + d.y * 0.01).clamp(-1.5, 1.5);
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
            self.frames_current += 1;
        } else {
            ctx.request_repaint();
        }
        self.drive_plan(&ctx);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// "Save as material" writes a child that loads, and whose defaults are the values the
    /// user set.
    #[test]
    fn a_saved_material_loads_with_the_current_values_as_defaults() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let tmp = tempfile::tempdir().expect("temp dir");
        for m in ["standard", "satin"] {
            std::fs::copy(root.join(format!("materials/{m}.toml")), tmp.path().join(format!("{m}.toml")))
                .expect("copy");
        }
        let sheen = [("sheen".to_string(), "on".to_string())];
        let Ok(loaded) = compile_one(&tmp.path().join("satin.toml"), &sheen, &[]) else { panic!("satin compiles") };
        let mut inst = loaded.lib.instance(&loaded.name).expect("instance");
        inst.set("smoothness", 0.25f32).expect("set");
        inst.set("color", [0.5f32, 0.25, 0.125, 1.0]).expect("set");
        inst.set_feature("sheen", "on").expect("feature");
        let text = child_material("satin", "satin_custom", &inst);
        std::fs::write(tmp.path().join("satin_custom.toml"), &text).expect("write");
        let child = match compile_one(&tmp.path().join("satin_custom.toml"), &[], &[]) {
            Ok(c) => c,
            Err(f) => panic!("the saved material does not compile:\n{}\n{text}", f.text),
        };
        let fresh = child.lib.instance("satin_custom").expect("instance");
        assert_eq!(fresh.get("smoothness").expect("get"), Value::F32(0.25));
        assert_eq!(fresh.get("color").expect("get"), Value::Vec4([0.5, 0.25, 0.125, 1.0]));
        assert_eq!(fresh.feature("sheen").expect("feature"), "on");
        assert_eq!(fresh.block_bytes(), inst.block_bytes(), "every value carried");
    }
}
