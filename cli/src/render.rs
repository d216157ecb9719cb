//! `weft render`: compile (or look up) a material and render it headless.

use crate::Failure;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use weft_compiler::diag::{Code, Diagnostic};
use weft_runtime::{Aov, Camera, Environment, Gpu, Library, Mesh, Renderer, Scene, Texture};

/// Where a material name is looked up, and the values it is given (`weft render`, `weft export`).
#[derive(clap::Args)]
pub struct MaterialValues {
    /// Library to look names up in (default `shaders-out`).
    #[arg(long)]
    pub lib: Option<PathBuf>,
    /// Parameter value, e.g. `--set smoothness=0.8 --set color=1,0.5,0.2`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Feature value, e.g. `--feature alpha_mode=fade` (toggles: on/off, true/false).
    #[arg(long = "feature", value_name = "NAME=VALUE")]
    pub feature: Vec<String>,
}

#[derive(clap::Args)]
pub struct RenderArgs {
    /// A material .toml (compiled in memory: the variant drawn) or a material name in --lib;
    /// left out with a glTF `--mesh`, each part is drawn with the file's own material, mapped
    /// onto --lib's materials by their `[[gltf]]` rows (README, "Bring your glTF").
    pub material: Option<String>,
    #[command(flatten)]
    pub values: MaterialValues,
    /// Texture from a PNG, uploaded in the slot's declared colour space.
    #[arg(long = "texture", value_name = "NAME=PNG")]
    pub texture: Vec<String>,
    /// sphere | plane | cube | cloth | FILE.gltf | FILE.glb
    #[arg(long, default_value = "sphere")]
    pub mesh: String,
    /// perspective | ortho (ortho: from +Z, world x,y in [-1,1] fill the image)
    #[arg(long, default_value = "perspective")]
    pub camera: String,
    /// beauty | alpha | albedo | normal, or all (with `-o NAME.exr`: every AOV as a layer).
    /// In a PNG, beauty is tone-mapped 8-bit sRGB and AOVs 16-bit linear; in an OpenEXR
    /// file everything is linear half float, beauty before tone mapping.
    #[arg(long, default_value = "beauty")]
    pub aov: String,
    /// N or WxH
    #[arg(long, default_value = "512")]
    pub size: String,
    /// Draw the look-development backdrop behind the subject: a matte checker of 8 x 8 grey
    /// squares 1.8 units behind it, drawn with the Standard (compiled beside a `.toml`; from
    /// a library, its `standard`), so sheer fabric and sparkle read against something.
    #[arg(long)]
    pub backdrop: bool,
    /// Light without the environment: no reflections and no ambient from it.
    #[arg(long)]
    pub no_environment: bool,
    /// Light with this equirectangular HDR map (`.hdr` or `.exr`, linear radiance, +Y up)
    /// instead of the procedural sky.
    #[arg(long, value_name = "FILE")]
    pub environment: Option<PathBuf>,
    /// Samples per pixel (multisample anti-aliasing of edges and silhouettes): 1 turns it
    /// off; 1 and 4 work everywhere, 2, 8 and 16 where the device has them.
    #[arg(long, default_value_t = 4)]
    pub samples: u32,
    /// Render K times larger on each side and box-filter down: K² shaded samples per pixel,
    /// the reference that anti-aliasing is measured against (slow: K² the work).
    #[arg(long, default_value_t = 1, value_name = "K")]
    pub supersample: u32,
    #[command(flatten)]
    pub rig: RigArgs,
    /// The image to write: `.png`, or `.exr` for linear output.
    #[arg(short, long)]
    pub out: PathBuf,
}

/// The look-development rig ([`weft_runtime::lookdev`]): the orbit camera, the key light and
/// a turntable. Unset values keep the defaults: the three-quarter view of the unit sphere
/// and the key light from the upper left front.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct RigArgs {
    /// Camera yaw in degrees about +Y (0 looks from +Z; positive turns toward +X).
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    pub yaw: Option<f32>,
    /// Camera pitch in degrees above the target's horizon (-89..=89; default 7.1).
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    pub pitch: Option<f32>,
    /// Camera distance from the target in world units (default 3.22; the sphere's radius is 1).
    #[arg(long, allow_hyphen_values = true, value_name = "UNITS")]
    pub distance: Option<f32>,
    /// Vertical field of view in degrees (1..=150; default 40).
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    pub fov: Option<f32>,
    /// Key light azimuth in degrees about +Y from +Z toward +X (default -29.7).
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    pub light_azimuth: Option<f32>,
    /// Key light elevation in degrees above the horizon (-90..=90; default 36.9).
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    pub light_elevation: Option<f32>,
    /// Key light colour: linear `r,g,b`, or sRGB `#rrggbb` / `srgb(r, g, b)` (default white).
    #[arg(long, value_name = "COLOR")]
    pub light_color: Option<String>,
    /// Key light intensity, multiplying its colour (default 1.2).
    #[arg(long, allow_hyphen_values = true, value_name = "X")]
    pub light_intensity: Option<f32>,
    /// Write N frames of a turntable as one looping animated PNG (`-o NAME.png`): the camera
    /// orbits the subject once (`--spin light`: the light circles it; `--spin object`: the
    /// subject turns under the light, camera and light orbiting together).
    #[arg(long, value_name = "N")]
    pub turntable: Option<u32>,
    /// What the turntable turns: camera | light | object.
    #[arg(long, default_value = "camera")]
    pub spin: String,
    /// Turntable frames per second.
    #[arg(long, default_value_t = 12)]
    pub fps: u16,
    /// Degrees the turntable turns over its N frames (frame i at + DEG x i / N): 360 loops;
    /// less is a short orbit or light sweep, as `weft bench --stability` measures.
    #[arg(long, default_value_t = 360.0, allow_hyphen_values = true, value_name = "DEG")]
    pub sweep: f32,
}

/// The most turntable frames `--turntable` renders.
pub const MAX_TURNTABLE_FRAMES: u32 = 720;

/// What [`RigArgs`] asks for, checked.
pub(crate) struct Rig {
    /// `None`: the `--camera` given (no orbit flag was set).
    pub(crate) orbit: Option<weft_runtime::Orbit>,
    pub(crate) light: weft_runtime::DirectionalLight,
    pub(crate) turntable: Option<Turntable>,
}

/// A checked `--turntable`: (frames, what turns, frames a second, degrees over the frames).
pub(crate) type Turntable = (u32, weft_runtime::Spin, u16, f32);

/// `--light-color`: a colour as a colour parameter takes it ([`weft_runtime::Value::parse`]:
/// linear numbers, `#rrggbb`, `srgb(...)`), its alpha unused, every channel finite and 0 or more.
fn light_color(text: &str) -> Result<glam::Vec3, Failure> {
    let bad = |why: String| user(format!("--light-color `{text}`: {why}"));
    let rgb = match weft_runtime::Value::parse(weft_interface::ParamType::Color, text) {
        Ok(weft_runtime::Value::Vec4([r, g, b, _])) => glam::Vec3::new(r, g, b),
        Ok(other) => return Err(bad(format!("parsed as {other:?}, not a colour"))),
        Err(m) => return Err(bad(format!("expected linear r,g,b or sRGB #rrggbb / srgb(r, g, b): {m}"))),
    };
    if !rgb.is_finite() || rgb.min_element() < 0.0 {
        return Err(bad("expected three finite numbers, 0 or more (linear r,g,b)".into()));
    }
    Ok(rgb)
}

impl RigArgs {
    /// The orbit, light and turntable asked for; `perspective` says whether `--camera` is the
    /// perspective one (orbit flags and turntables of the camera need it).
    pub(crate) fn resolve(&self, perspective: bool) -> Result<Rig, Failure> {
        let turntable = self.turntable()?;
        let moves_camera = turntable.is_some_and(|(_, spin, _, _)| spin != weft_runtime::Spin::Light);
        let orbit_flags = [self.yaw, self.pitch, self.distance, self.fov];
        let orbit = if orbit_flags.iter().any(Option::is_some) || moves_camera {
            if !perspective {
                return Err(user(
                    "--yaw, --pitch, --distance, --fov and camera turntables move the perspective camera; \
                     leave out --camera ortho",
                ));
            }
            Some(self.orbit()?)
        } else {
            None
        };
        Ok(Rig { orbit, light: self.light()?, turntable })
    }

    /// The orbit camera: the flags given, the default orbit's values for the others.
    fn orbit(&self) -> Result<weft_runtime::Orbit, Failure> {
        let d = weft_runtime::Orbit::default();
        let o = weft_runtime::Orbit {
            yaw_degrees: self.yaw.unwrap_or(d.yaw_degrees),
            pitch_degrees: self.pitch.unwrap_or(d.pitch_degrees),
            distance: self.distance.unwrap_or(d.distance),
            fov_y_degrees: self.fov.unwrap_or(d.fov_y_degrees),
            target: d.target,
        };
        o.check().map_err(|e| user(e.to_string()))?;
        Ok(o)
    }

    /// The key light: `Scene::new`'s, with the angles, colour and intensity given.
    fn light(&self) -> Result<weft_runtime::DirectionalLight, Failure> {
        let default = weft_runtime::Scene::new(weft_runtime::Camera::perspective_default()).main_light;
        let mut light = default;
        if self.light_azimuth.is_some() || self.light_elevation.is_some() {
            let (az, el) = weft_runtime::lookdev::light_angles(default.direction);
            let (az, el) = (self.light_azimuth.unwrap_or(az), self.light_elevation.unwrap_or(el));
            light.direction =
                weft_runtime::lookdev::checked_light_direction(az, el).map_err(|e| user(e.to_string()))?;
        }
        if self.light_color.is_some() || self.light_intensity.is_some() {
            let color = self.light_color.as_deref().map(light_color).transpose()?.unwrap_or(glam::Vec3::ONE);
            let intensity = self.light_intensity.unwrap_or(default.color.x);
            if !intensity.is_finite() || intensity < 0.0 {
                return Err(user(format!("--light-intensity {intensity} must be a finite number, 0 or more")));
            }
            light.color = color * intensity;
        }
        Ok(light)
    }

    /// `--turntable N` with its spin, frame rate and sweep, checked.
    fn turntable(&self) -> Result<Option<Turntable>, Failure> {
        let Some(n) = self.turntable else { return Ok(None) };
        if n == 0 || n > MAX_TURNTABLE_FRAMES {
            return Err(user(format!("--turntable {n}: expected 1..={MAX_TURNTABLE_FRAMES} frames")));
        }
        let spin = weft_runtime::Spin::parse(&self.spin)
            .ok_or_else(|| user(format!("unknown --spin `{}`; expected camera, light or object", self.spin)))?;
        if self.fps == 0 {
            return Err(user("--fps 0: expected 1 or more frames a second"));
        }
        if !self.sweep.is_finite() || self.sweep.abs() > 3600.0 {
            return Err(user(format!("--sweep {}: expected degrees within -3600..=3600", self.sweep)));
        }
        Ok(Some((n, spin, self.fps, self.sweep)))
    }
}

pub(crate) fn user(msg: impl Into<String>) -> Failure {
    Failure { diags: vec![Diagnostic::error(Code::CommandLine, msg.into())], sources: None }
}

pub(crate) fn runtime(e: weft_runtime::Error) -> Failure {
    let d = match e {
        weft_runtime::Error::Gpu { .. } => Diagnostic::internal(e.to_string()),
        other => Diagnostic::error(Code::RenderFailed, other.to_string()),
    };
    Failure { diags: vec![d], sources: None }
}

pub(crate) fn split(kv: &str, what: &str) -> Result<(String, String), Failure> {
    kv.split_once('=')
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .ok_or_else(|| user(format!("{what} `{kv}` is not NAME=VALUE")))
}

fn parse_size(s: &str) -> Result<(u32, u32), Failure> {
    let bad = || user(format!("size `{s}` is not N or WxH (1..=8192)"));
    let (w, h) = match s.split_once('x') {
        Some((w, h)) => (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?),
        None => {
            let n = s.parse().map_err(|_| bad())?;
            (n, n)
        }
    };
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err(bad());
    }
    Ok((w, h))
}

/// A compiled material: every variant as WGSL in a temporary library.
pub(crate) struct Loaded {
    pub(crate) lib: Library,
    pub(crate) name: String,
    /// The temporary library, when compiled in memory (removed on drop).
    _dir: Option<tempfile::TempDir>,
}

/// Why a compile failed: the rendered text, and the diagnostics when there are some.
pub(crate) struct CompileFailure {
    pub(crate) text: String,
    build: Option<Box<weft_compiler::library::BuildFailure>>,
}

impl From<String> for CompileFailure {
    fn from(text: String) -> Self {
        CompileFailure { text, build: None }
    }
}

/// The name of the Standard material compiled beside a material for `--backdrop`.
pub(crate) const BACKDROP_MATERIAL: &str = "weft_backdrop";

/// Compiles `path` for one picture: only the variant that `features` (NAME=VALUE, toggles
/// also true/false) and feature-linked `textures` select, so the time to the first pixel does
/// not grow with the material's variant space; with `backdrop`, also the default variant of
/// `weft:standard` as [`BACKDROP_MATERIAL`]. Unknown names are left to the runtime, which
/// reports them with did-you-mean hints.
pub(crate) fn compile_one(
    path: &Path,
    features: &[(String, String)],
    textures: &[String],
    backdrop: bool,
) -> Result<Loaded, CompileFailure> {
    let mut sources = weft_compiler::diag::SourceMap::new();
    let fe = weft_compiler::load(&mut sources, path).map_err(|diagnostics| CompileFailure {
        text: String::new(),
        build: Some(Box::new(weft_compiler::library::BuildFailure { diagnostics, sources })),
    })?;
    let m = &fe.material;
    let mut chosen: std::collections::BTreeMap<usize, usize> = Default::default();
    for (k, v) in features {
        let Some(fi) = m.feature(k) else { continue };
        let f = &m.features[fi];
        let v = match (f.toggle, v.as_str()) {
            (true, "true") => "on",
            (true, "false") => "off",
            _ => v.as_str(),
        };
        if let (weft_compiler::material::FeatureMode::Static, Some(vi)) = (f.mode, f.value_index(v)) {
            chosen.insert(fi, vi);
        }
    }
    for t in textures {
        if let Some((fi, vi)) = m.textures.iter().find(|x| &x.name == t).and_then(|x| x.feature) {
            if m.features[fi].mode == weft_compiler::material::FeatureMode::Static {
                chosen.insert(fi, vi);
            }
        }
    }
    let key: Vec<String> =
        chosen.iter().map(|(&fi, &vi)| format!("{}={}", m.features[fi].name, m.features[fi].values[vi])).collect();
    let mut selection = weft_compiler::variants::Selection::one(&m.name, &key.join(","));
    let dir = tempfile::tempdir().map_err(|e| format!("cannot create a temporary directory: {e}"))?;
    let mut files = vec![path.to_path_buf()];
    if backdrop {
        if m.name == BACKDROP_MATERIAL {
            return Err(
                format!("`--backdrop` compiles weft:standard as `{BACKDROP_MATERIAL}`: rename this material").into()
            );
        }
        let file = dir.path().join("backdrop.toml");
        let text = format!("[material]\nname = \"{BACKDROP_MATERIAL}\"\nextends = \"weft:standard\"\n");
        std::fs::write(&file, text).map_err(|e| format!("cannot write {}: {e}", file.display()))?;
        files.push(file);
        selection.keys.insert(BACKDROP_MATERIAL.to_string(), vec![String::new()]);
    }
    let name = m.name.clone();
    build_library(dir, &files, selection, name)
}

/// Compiles the `selection` of `files` into a WGSL library in `dir`; the material drawn is
/// `name`.
fn build_library(
    dir: tempfile::TempDir,
    files: &[std::path::PathBuf],
    selection: weft_compiler::variants::Selection,
    name: String,
) -> Result<Loaded, CompileFailure> {
    let options = weft_compiler::Options {
        targets: vec![weft_compiler::Target::Wgsl],
        incremental: false,
        selection: Some(selection),
        ..Default::default()
    };
    let out = dir.path().join("lib");
    let summary = weft_compiler::library::build_files(files, &out, &options)
        .map_err(|f| CompileFailure { text: f.render(), build: Some(Box::new(f)) })?;
    // The one variant asked for is not allowed (its constraints): say why.
    if let Some(why) = summary.skipped.first() {
        return Err(why.clone().into());
    }
    let lib = Library::open(&out).map_err(|e| e.to_string())?;
    Ok(Loaded { lib, name, _dir: Some(dir) })
}

impl Loaded {
    /// The key of the (only) variant of a library compiled on demand.
    pub(crate) fn lib_key(&self) -> String {
        self.lib.material(&self.name).ok().and_then(|m| m.variants.first().map(|v| v.key.clone())).unwrap_or_default()
    }
}

impl From<CompileFailure> for Failure {
    fn from(f: CompileFailure) -> Self {
        match f.build {
            Some(b) => Failure { diags: b.diagnostics, sources: Some(b.sources) },
            None => user(f.text),
        }
    }
}

/// Whether `a` and `b` name one existing file (through links, `..` or a hard link).
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
        false
    }
    #[cfg(not(unix))]
    matches!((std::fs::canonicalize(a), std::fs::canonicalize(b)), (Ok(x), Ok(y)) if x == y)
}

/// `-o` must not be one of the render's inputs: the material file, a texture, the mesh or
/// the environment map would be replaced by the picture.
fn refuse_overwriting_an_input(args: &RenderArgs) -> Result<(), Failure> {
    let mut inputs: Vec<(String, PathBuf)> = Vec::new();
    if let Some(material) = args.material.as_ref().filter(|m| m.ends_with(".toml")) {
        inputs.push(("the material".into(), PathBuf::from(material)));
    }
    for t in &args.texture {
        let (k, v) = split(t, "--texture")?;
        inputs.push((format!("texture `{k}`"), PathBuf::from(v)));
    }
    inputs.push(("the mesh".into(), PathBuf::from(&args.mesh)));
    if let Some(env) = &args.environment {
        inputs.push(("the environment map".into(), env.clone()));
    }
    match inputs.into_iter().find(|(_, p)| same_file(p, &args.out)) {
        Some((what, p)) => Err(user(format!(
            "`-o {}` is {what} (`{}`): the picture would replace it; write it somewhere else",
            args.out.display(),
            p.display()
        ))),
        None => Ok(()),
    }
}

pub fn run(args: RenderArgs) -> Result<(), Failure> {
    let (width, height) = parse_size(&args.size)?;
    // An input named as the output is the worse mistake: say that first.
    refuse_overwriting_an_input(&args)?;
    let (exr, aovs) = output_plan(&args)?;
    let camera = match args.camera.as_str() {
        "perspective" => Camera::perspective_default(),
        "ortho" => Camera::ortho_front(),
        other => return Err(user(format!("unknown camera `{other}`; expected perspective or ortho"))),
    };
    let rig = args.rig.resolve(!camera.is_orthographic())?;
    if rig.turntable.is_some() && (exr || aovs != [Aov::Beauty]) {
        return Err(user("--turntable writes beauty as an animated PNG: use `-o NAME.png` and no --aov"));
    }
    let camera = rig.orbit.map_or(camera, |o| o.camera());
    // Refused before any work: an output that is not a regular file, a size the device
    // cannot render.
    weft_runtime::files::check_writable(&args.out).map_err(runtime)?;
    // Read before the GPU is opened, so a bad map costs nothing.
    let environment = args.environment.as_ref().map(Environment::from_file).transpose().map_err(runtime)?;
    let gpu = Gpu::new().map_err(runtime)?;
    let mut renderer = Renderer::new(&gpu).map_err(runtime)?;
    renderer.check_size(width, height).map_err(runtime)?;
    renderer.set_samples(args.samples).map_err(runtime)?;
    let frame = Frame { width, height, supersample: args.supersample };
    let (loaded, mut scene, label) = match &args.material {
        Some(material) => material_scene(&args, &gpu, material, camera)?,
        None => gltf_scene(&args, &gpu, camera)?,
    };
    let lib = &loaded.lib;
    scene.main_light = rig.light;
    if let Some(env) = environment {
        scene.environment = env;
    }
    if args.no_environment {
        scene.environment = Environment::off();
    }
    if args.backdrop {
        add_backdrop(&gpu, lib, &mut scene)?;
    }
    let done = match rig.turntable {
        Some(turntable) => {
            let orbit = rig.orbit.unwrap_or_default();
            let what =
                render_turntable(&mut renderer, lib, &mut scene, &frame, (&orbit, &rig.light), turntable, &args.out)?;
            format!("{label} {width}x{height}, {what},")
        }
        None => {
            render_stills(&mut renderer, lib, &mut scene, &frame, &aovs, exr, &args.out)?;
            format!("{label} {width}x{height}")
        }
    };
    println!("weft: rendered {done} on {} -> {}", gpu.describe(), args.out.display());
    Ok(())
}

/// Whether `-o` is an OpenEXR file (linear: beauty before tone mapping) rather than a PNG
/// (tone-mapped sRGB), and the AOVs to write (`--aov all`: every one, as EXR layers).
fn output_plan(args: &RenderArgs) -> Result<(bool, Vec<Aov>), Failure> {
    let exr = args.out.extension().is_some_and(|e| e.eq_ignore_ascii_case("exr"));
    let png = args.out.extension().is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !exr && !png {
        return Err(user(format!(
            "`{}`: weft render writes `.png` (tone-mapped sRGB) or `.exr` (linear); name the file with one of them",
            args.out.display()
        )));
    }
    let aovs = match args.aov.as_str() {
        "all" if exr => Aov::ALL.to_vec(),
        "all" => return Err(user("`--aov all` writes every AOV as a layer of one OpenEXR file: use `-o NAME.exr`")),
        name => vec![Aov::parse(name).ok_or_else(|| {
            user(format!("unknown AOV `{name}`; expected beauty, alpha, albedo, normal or all (with -o NAME.exr)"))
        })?],
    };
    Ok((exr, aovs))
}

/// The picture's size and `--supersample` factor.
struct Frame {
    width: u32,
    height: u32,
    supersample: u32,
}

impl Frame {
    fn draw(&self, renderer: &mut Renderer, lib: &Library, scene: &Scene) -> Result<weft_runtime::Image, Failure> {
        match self.supersample {
            1 => renderer.render(lib, scene, self.width, self.height),
            k => renderer.render_supersampled(lib, scene, self.width, self.height, k),
        }
        .map_err(runtime)
    }
}

/// `--backdrop`: a floor and wall drawn with the library's Standard.
fn add_backdrop(gpu: &Gpu, lib: &Library, scene: &mut Scene) -> Result<(), Failure> {
    // Compiled beside a `.toml` as BACKDROP_MATERIAL; a built library has its `standard`.
    let standard = if lib.material(BACKDROP_MATERIAL).is_ok() { BACKDROP_MATERIAL } else { "standard" };
    let backdrop = lib.instance(standard).map_err(|e| {
        user(format!("--backdrop draws with the library's `standard` material, which it cannot open: {e}"))
    })?;
    scene.add_backdrop(gpu, backdrop).map_err(runtime)
}

/// `--turntable`: the frames of the orbit or light sweep, as one animated PNG at `out`.
/// Returns what was written, in words.
fn render_turntable(
    renderer: &mut Renderer,
    lib: &Library,
    scene: &mut Scene,
    frame: &Frame,
    (orbit, light): (&weft_runtime::Orbit, &weft_runtime::DirectionalLight),
    (frames, spin, fps, sweep): Turntable,
    out: &Path,
) -> Result<String, Failure> {
    let mut images = Vec::with_capacity(frames as usize);
    for i in 0..frames {
        let (o, light) = weft_runtime::lookdev::turntable_frame(orbit, light, spin, sweep, i, frames);
        if spin != weft_runtime::Spin::Light {
            scene.camera = o.camera();
        }
        scene.main_light = light;
        images.push(frame.draw(renderer, lib, scene)?);
    }
    weft_runtime::write_turntable(&images, fps, out).map_err(runtime)?;
    Ok(format!("a {frames}-frame turntable of the {} at {fps} fps", spin.name()))
}

/// One picture per AOV: the layers of one OpenEXR file, or the PNG of the one AOV.
fn render_stills(
    renderer: &mut Renderer,
    lib: &Library,
    scene: &mut Scene,
    frame: &Frame,
    aovs: &[Aov],
    exr: bool,
    out: &Path,
) -> Result<(), Failure> {
    let mut images = Vec::new();
    for &aov in aovs {
        scene.aov = aov;
        images.push((aov, frame.draw(renderer, lib, scene)?));
    }
    if exr {
        let layers: Vec<(&str, &weft_runtime::Image)> = images.iter().map(|(a, img)| (a.name(), img)).collect();
        weft_runtime::texture::write_exr(out, &layers).map_err(runtime)
    } else {
        let (aov, image) = &images[0];
        weft_runtime::render::write_png(image, *aov, out).map_err(runtime)
    }
}

/// The scene of one material on `--mesh`, with `--set`, `--feature` and `--texture` applied;
/// the label names the material and its variant.
fn material_scene(
    args: &RenderArgs,
    gpu: &Gpu,
    material: &str,
    camera: Camera,
) -> Result<(Loaded, Scene, String), Failure> {
    let mesh = Arc::new(Mesh::from_spec(&args.mesh).map_err(runtime)?);
    let choice = MaterialChoice {
        material,
        lib: args.values.lib.clone(),
        set: &args.values.set,
        feature: &args.values.feature,
        texture: &args.texture,
        backdrop: args.backdrop,
    };
    let (loaded, m) = load_material(&choice, Some(gpu))?;
    let label = format!("`{}` ({})", loaded.name, m.variant_key());
    let mut scene = Scene::new(camera);
    scene.add(mesh, m);
    Ok((loaded, scene, label))
}

/// The material a command draws or exports, and the values it is given.
pub(crate) struct MaterialChoice<'a> {
    /// A `.toml` (compiled in memory) or a material name in `lib`.
    pub(crate) material: &'a str,
    pub(crate) lib: Option<PathBuf>,
    pub(crate) set: &'a [String],
    pub(crate) feature: &'a [String],
    pub(crate) texture: &'a [String],
    /// Compile the Standard beside a `.toml` for the backdrop.
    pub(crate) backdrop: bool,
}

/// The instance `choice` names, with its features, textures (which need `gpu`) and values.
pub(crate) fn load_material(
    choice: &MaterialChoice,
    gpu: Option<&Gpu>,
) -> Result<(Loaded, weft_runtime::MaterialInstance), Failure> {
    // A .toml is compiled in memory (the one variant drawn, WGSL), anything else is a
    // library name.
    let loaded = if choice.material.ends_with(".toml") {
        let features = choice.feature.iter().map(|f| split(f, "--feature")).collect::<Result<Vec<_>, _>>()?;
        let textures: Vec<String> =
            choice.texture.iter().map(|t| split(t, "--texture").map(|(k, _)| k)).collect::<Result<_, _>>()?;
        compile_one(Path::new(choice.material), &features, &textures, choice.backdrop)?
    } else {
        let dir = choice.lib.clone().unwrap_or_else(|| PathBuf::from("shaders-out"));
        Loaded { lib: Library::open(&dir).map_err(runtime)?, name: choice.material.to_string(), _dir: None }
    };
    let mut m = loaded.lib.instance(&loaded.name).map_err(runtime)?;
    // All features at once, with those that the textures switch on: a library compiled on
    // demand holds only the final variant, not the ones on the way to it.
    let mut features = choice.feature.iter().map(|f| split(f, "--feature")).collect::<Result<Vec<_>, _>>()?;
    for t in choice.texture {
        let (k, _) = split(t, "--texture")?;
        if let Some(link) = m.info.textures.iter().find(|x| x.name == k).and_then(|x| x.feature.clone()) {
            features.push((link.name, link.value));
        }
    }
    let pairs: Vec<(&str, &str)> = features.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    m.set_features(&pairs).map_err(runtime)?;
    for t in choice.texture {
        let (k, v) = split(t, "--texture")?;
        let gpu = gpu.ok_or_else(|| user("--texture needs a GPU, which this command does not open"))?;
        let space = m.texture_space(&k).map_err(runtime)?;
        let tex = Texture::from_png(gpu, &v, space).map_err(runtime)?;
        m.set_texture(&k, tex).map_err(runtime)?;
    }
    for s in choice.set {
        let (k, v) = split(s, "--set")?;
        m.set_text(&k, &v).map_err(runtime)?;
    }
    Ok((loaded, m))
}

/// The scene of a glTF `--mesh` drawn with its own materials, mapped onto `--lib`'s; what the
/// mapping dropped is printed as warnings.
fn gltf_scene(args: &RenderArgs, gpu: &Gpu, camera: Camera) -> Result<(Loaded, Scene, String), Failure> {
    if !(args.mesh.ends_with(".gltf") || args.mesh.ends_with(".glb")) {
        return Err(user("name a MATERIAL (a .toml or a name in --lib), or a glTF `--mesh` to draw its own materials"));
    }
    if !args.values.set.is_empty() || !args.values.feature.is_empty() || !args.texture.is_empty() {
        return Err(user(
            "--set, --feature and --texture apply to a MATERIAL: name one, or leave them out to draw the glTF's own",
        ));
    }
    let dir = args.values.lib.clone().unwrap_or_else(|| PathBuf::from("shaders-out"));
    let loaded = Loaded { lib: Library::open(&dir).map_err(runtime)?, name: String::new(), _dir: None };
    let file = weft_runtime::load_gltf(gpu, &loaded.lib, Path::new(&args.mesh)).map_err(runtime)?;
    for w in &file.warnings {
        eprintln!("weft: warning: {w}");
    }
    let names: Vec<String> = file.parts.iter().map(|(_, m)| format!("`{}`", m.info.name)).collect();
    let label = format!("`{}` with its {} material(s) as {}", args.mesh, file.parts.len(), names.join(", "));
    let mut scene = Scene::new(camera);
    for (mesh, m) in file.parts {
        scene.add(mesh, m);
    }
    Ok((loaded, scene, label))
}
