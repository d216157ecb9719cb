//! Reloading and variants: file events, background compiles of the shown variant or a newly
//! picked one, and carrying the user's values over to the new material.

use super::*;

/// A finished background compile: what was compiled, and the library or the error.
type Compiled = (Compile, Result<Loaded, String>, CompileTimes);

/// How long a background compile took: the wait for the sources to be quiet, the compile
/// itself, then the pipelines' creation.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct CompileTimes {
    pub(super) quiet: Duration,
    pub(super) compile: Duration,
    pub(super) prewarm: Duration,
}

/// Hot reload and background variant compiles: the folder watcher and what the viewer is
/// waiting for.
pub(super) struct Reloads {
    /// Finished background compiles are sent here ...
    pub(super) tx: Sender<Compiled>,
    /// ... and picked up by the UI thread.
    pub(super) rx: Receiver<Compiled>,
    /// Variants compiled so far (one library each), by key: switching back is immediate.
    pub(super) variants: BTreeMap<String, Loaded>,
    /// Static feature values asked for while their variant compiles (the old one stays shown).
    pub(super) pending: Option<Vec<(String, String)>>,
    /// One event per change to a `.toml` or `.weft` file of the folders watched, stamped
    /// when the watcher saw it.
    pub(super) changes: Receiver<Instant>,
    _watcher: Option<notify::RecommendedWatcher>,
    /// When the watcher last saw a change: a reload's compile thread waits until this is
    /// [`QUIET`] old.
    pub(super) last_change: Arc<Mutex<Instant>>,
    /// A change arrived that no compile has read yet.
    pub(super) wanted: bool,
    /// A background compile is running.
    pub(super) compiling: bool,
    /// Reloads completed so far (the `--screenshot` plan waits for a number of them).
    pub(super) count: u32,
    /// The reload under way: when its first change was seen and its compile started.
    pub(super) timing: Option<ReloadTiming>,
}

/// How long a saved file waits to be quiet before the reload compiles it: editors write a
/// file in one or a few steps a few milliseconds apart (truncate and write, or write a
/// temporary file and rename it).
pub(super) const QUIET: Duration = Duration::from_millis(30);

/// The stages of one reload, from the file change the watcher saw to the frame that shows
/// it (printed as `weft view: reload N shown ... ms after the change`).
#[derive(Clone, Copy, Debug)]
pub(super) struct ReloadTiming {
    /// The watcher saw the first change of the burst.
    pub(super) changed: Instant,
    /// The UI thread started the background compile (which first waits for [`QUIET`]).
    pub(super) compile: Option<Instant>,
    /// The compiled, prewarmed material arrived on the UI thread.
    pub(super) arrived: Option<Instant>,
    /// Its compile's own times.
    pub(super) times: CompileTimes,
}

impl Reloads {
    /// Watches the folder of `path` (the material file itself and the siblings it extends)
    /// and those of the modules it imports; each change repaints `ctx`.
    pub(super) fn watch(ctx: &egui::Context, path: &Path) -> Result<Reloads, Box<dyn std::error::Error + Send + Sync>> {
        let (tx, rx) = channel();
        let (change_tx, changes) = channel();
        let last_change = Arc::new(Mutex::new(Instant::now()));
        let watcher = {
            use notify::Watcher;
            let repaint = ctx.clone();
            let last = last_change.clone();
            let mut w = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
                if let Ok(e) = event {
                    let relevant = e.kind.is_modify() || e.kind.is_create();
                    if relevant && e.paths.iter().any(|p| crate::watch::is_source(p)) {
                        let now = Instant::now();
                        if let Ok(mut l) = last.lock() {
                            *l = now;
                        }
                        let _ = change_tx.send(now);
                        repaint.request_repaint();
                    }
                }
            })?;
            // The material's folder, and the folders of the modules it imports.
            let file = [path.to_path_buf()];
            for dir in crate::watch::dirs_of(&file).iter().chain(&crate::watch::module_dirs(&file)) {
                w.watch(dir, notify::RecursiveMode::NonRecursive)?;
            }
            Some(w)
        };
        Ok(Reloads {
            tx,
            rx,
            variants: BTreeMap::new(),
            pending: None,
            changes,
            _watcher: watcher,
            last_change,
            wanted: false,
            compiling: false,
            count: 0,
            timing: None,
        })
    }
}

impl Viewer {
    /// File events, finished background compiles, and new compiles when due.
    pub(super) fn poll_reload(&mut self) {
        while let Ok(at) = self.reload.changes.try_recv() {
            if self.reload.timing.is_none_or(|t| t.compile.is_some()) {
                self.reload.timing =
                    Some(ReloadTiming { changed: at, compile: None, arrived: None, times: CompileTimes::default() });
            }
            self.reload.wanted = true;
        }
        // At once: the compile thread waits for the sources to be quiet (editors write in
        // a few steps), so that wait does not add the UI's frame to it. A change during a
        // compile reloads again when that one is done.
        if self.reload.wanted && !self.reload.compiling {
            self.reload.wanted = false;
            if let Some(t) = &mut self.reload.timing {
                t.compile = Some(Instant::now());
            }
            self.spawn_compile(Compile::Reload, self.static_features(&[]));
        }
        while let Ok((what, result, times)) = self.reload.rx.try_recv() {
            self.reload.compiling = false;
            match (what, result) {
                (Compile::Reload, Ok(loaded)) => match self.carry_over(&loaded, &[]) {
                    Ok(instance) => {
                        // The sources changed: variants compiled before are stale.
                        self.reload.variants.clear();
                        self.loaded = loaded;
                        self.instance = instance;
                        self.error = None;
                        self.reload.count += 1;
                        if let Some(t) = &mut self.reload.timing {
                            t.arrived = Some(Instant::now());
                            t.times = times;
                        }
                        self.status = format!("reloaded ({})", self.reload.count);
                        println!("weft view: reloaded {} ({})", self.path.display(), self.reload.count);
                        self.dirty = true;
                    }
                    Err(e) => self.error = Some(e),
                },
                (Compile::Variant(wanted), Ok(loaded)) => {
                    self.reload.pending = None;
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
                    self.reload.pending = None;
                    self.status = "that variant does not compile: showing the last one".into();
                    self.error = Some(text);
                }
            }
        }
    }

    /// The static feature values shown, with `overrides` applied.
    pub(super) fn static_features(&self, overrides: &[(String, String)]) -> Vec<(String, String)> {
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

    pub(super) fn key_of(&self, features: &[(String, String)]) -> String {
        features.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(",")
    }

    /// Shows the variant with these static feature values changed: at once when it was
    /// compiled before, else after a background compile (the current one stays on screen).
    pub(super) fn request_variant(&mut self, overrides: Vec<(String, String)>) {
        for (k, _) in &overrides {
            self.touched.insert(k.clone());
        }
        let wanted = self.static_features(&overrides);
        let key = self.key_of(&wanted);
        if let Some(loaded) = self.reload.variants.remove(&key) {
            if let Err(e) = self.switch_to(loaded, &wanted) {
                self.status = e;
            }
            return;
        }
        if self.reload.compiling {
            self.status = "busy compiling; pick it again in a moment".into();
            return;
        }
        self.reload.pending = Some(wanted.clone());
        self.spawn_compile(Compile::Variant(wanted.clone()), wanted);
        self.status = format!("compiling {key}…");
    }

    /// Shows `loaded` (a one-variant library) with what the user changed carried over; the
    /// library shown so far is kept for switching back.
    pub(super) fn switch_to(&mut self, loaded: Loaded, wanted: &[(String, String)]) -> Result<(), String> {
        let instance = self.carry_over(&loaded, wanted)?;
        let old = std::mem::replace(&mut self.loaded, loaded);
        self.reload.variants.insert(old.lib_key(), old);
        self.instance = instance;
        self.dirty = true;
        Ok(())
    }

    pub(super) fn spawn_compile(&mut self, what: Compile, features: Vec<(String, String)>) {
        self.reload.compiling = true;
        if matches!(what, Compile::Reload) {
            self.status = "compiling…".into();
        }
        let (tx, path, ctx, gpu) = (self.reload.tx.clone(), self.path.clone(), self.ctx.clone(), self.gpu);
        let samples = self.renderer.samples();
        let last_change = matches!(what, Compile::Reload).then(|| self.reload.last_change.clone());
        std::thread::spawn(move || {
            let waited = Instant::now();
            while let Some(last) = last_change.as_ref().and_then(|l| l.lock().ok().map(|l| *l)) {
                let quiet_at = last + QUIET;
                let now = Instant::now();
                if now >= quiet_at {
                    break;
                }
                std::thread::sleep(quiet_at - now);
            }
            let quiet = waited.elapsed();
            let started = Instant::now();
            let compiled = compile_one(&path, &features, &[], false).map_err(|f| f.text);
            let compiled = compiled.map(|loaded| (loaded, started.elapsed()));
            let result = compiled.and_then(|(loaded, compile)| {
                let warm = Instant::now();
                prewarmed(gpu, loaded, samples).map(|l| (l, CompileTimes { quiet, compile, prewarm: warm.elapsed() }))
            });
            let (result, times) = match result {
                Ok((l, t)) => (Ok(l), t),
                Err(e) => (Err(e), CompileTimes::default()),
            };
            let _ = tx.send((what, result, times));
            ctx.request_repaint();
        });
    }

    /// A fresh instance of a (re)compiled material with what the user changed carried over
    /// (where the param, feature or texture still exists with the same type) and the
    /// static feature values `wanted`, all features set at once (the library may hold only
    /// that one variant).
    pub(super) fn carry_over(&self, loaded: &Loaded, wanted: &[(String, String)]) -> Result<MaterialInstance, String> {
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
}

/// `loaded` with its pipelines made (and warmed up) here on the compile thread, by a renderer
/// of the viewer's device: the library keeps them, so the frame that switches to the new
/// variant creates none and does not stall.
fn prewarmed(gpu: &'static weft_runtime::Gpu, loaded: Loaded, samples: u32) -> Result<Loaded, String> {
    let mut renderer = Renderer::new(gpu).map_err(|e| e.to_string())?;
    renderer.set_samples(samples).map_err(|e| e.to_string())?;
    renderer.prewarm(&loaded.lib, &loaded.lib.warm_list()).map_err(|e| e.to_string())?;
    Ok(loaded)
}
