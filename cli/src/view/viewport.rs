//! The viewport: the scene from the orbit camera and light, rendering into the egui texture,
//! and the `--screenshot` plan.

use super::*;

/// What the viewport shows.
#[derive(Default)]
pub(super) struct Frame {
    /// The tone-mapped picture, as an egui texture.
    pub(super) texture: Option<egui::TextureHandle>,
    /// The last frame rendered (linear HDR), for the screenshot button.
    pub(super) last_image: Option<Image>,
    /// Frames rendered since the material last changed (the `--screenshot` plan waits for some).
    pub(super) current: u32,
    /// Where the picture lies in the window, in physical pixels (for the screenshot plan).
    pub(super) viewport_px: Option<egui::Rect>,
}

/// Steps of [`srgb_table`] over linear [0, 1]: fine enough that a step is under a quarter
/// of an 8-bit code even at black, where the sRGB curve is steepest (12.92 / 16384 x 255).
const SRGB_STEPS: usize = 16384;

/// Linear [0, 1] to 8-bit sRGB codes, `SRGB_STEPS + 1` entries (rounded): the viewport's
/// conversion of a frame without a `powf` per channel.
fn srgb_table() -> &'static [u8] {
    static TABLE: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        (0..=SRGB_STEPS)
            .map(|i| (weft_runtime::texture::linear_to_srgb(i as f32 / SRGB_STEPS as f32) * 255.0).round() as u8)
            .collect()
    })
}

impl Viewer {
    pub(super) fn scene(&self) -> Scene {
        let mut scene = Scene::new(self.orbit.camera());
        if let Some((az, el)) = self.light {
            scene.main_light.direction = weft_runtime::lookdev::light_direction(az, el);
        }
        scene.environment = self.environment.clone();
        scene.add(self.mesh.clone(), self.instance.clone());
        scene
    }

    /// Renders the material if anything changed, into the egui texture (tone-mapped, sRGB,
    /// over [`BACKGROUND`]).
    pub(super) fn refresh(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
        self.frame.current = 0;
        let scene = self.scene();
        match self.renderer.render(&self.loaded.lib, &scene, self.size, self.size) {
            Ok(hdr) => {
                // Straight alpha over the background, as a browser shows `weft render`'s PNG
                // (colour over the transparent target is premultiplied: MSAA edges, sheer cloth).
                let mapped = display_beauty(&hdr);
                let mut rgba = Vec::with_capacity(mapped.rgba.len() * 4);
                let srgb = srgb_table();
                for p in &mapped.rgba {
                    let a = p[3].clamp(0.0, 1.0);
                    for (c, bg) in BACKGROUND.iter().enumerate() {
                        let v = f32::from(srgb[(p[c].clamp(0.0, 1.0) * SRGB_STEPS as f32) as usize]);
                        rgba.push((v * a + f32::from(*bg) * (1.0 - a)).round() as u8);
                    }
                    rgba.push(255);
                }
                let image = egui::ColorImage::from_rgba_unmultiplied([self.size as usize, self.size as usize], &rgba);
                match &mut self.frame.texture {
                    Some(t) => t.set(image, egui::TextureOptions::NEAREST),
                    None => {
                        self.frame.texture =
                            Some(self.ctx.load_texture("weft-viewport", image, egui::TextureOptions::NEAREST))
                    }
                }
                self.frame.last_image = Some(hdr);
                self.report_reload();
            }
            Err(e) => self.status = format!("render failed: {e}"),
        }
    }

    /// After the frame that shows a reload: how long it took from the file change, by stage
    /// (stdout; `scripts/author_loop.sh` collects the lines for BENCHMARKS.md).
    fn report_reload(&mut self) {
        let Some(t) = self.reload.timing else { return };
        let (Some(compile), Some(arrived)) = (t.compile, t.arrived) else { return };
        self.reload.timing = None;
        let ms = |d: Duration| d.as_secs_f64() * 1000.0;
        let now = Instant::now();
        println!(
            "weft view: reload {} shown {:.1} ms after the change (to the compile thread {:.1}, quiet {:.1}, compile {:.1}, prewarm {:.1}, back to the window {:.1}, frame {:.1})",
            self.reload.count,
            ms(now - t.changed),
            ms(compile - t.changed),
            ms(t.times.quiet),
            ms(t.times.compile),
            ms(t.times.prewarm),
            ms((arrived - compile).saturating_sub(t.times.quiet + t.times.compile + t.times.prewarm)),
            ms(now - arrived)
        );
    }

    /// `--screenshot`: request the capture when ready, write it when it arrives.
    pub(super) fn drive_plan(&mut self, ctx: &egui::Context) {
        let Some(plan) = &mut self.plan else { return };
        // Waiting for a reload, the window is idle as a user's is (the watcher and the
        // compile thread wake it), so a reload's timing is what a user sees; otherwise it
        // repaints until the frames are shown.
        let idle = self.reload.count < plan.reloads && !self.reload.compiling && !self.reload.wanted && !self.dirty;
        if idle {
            ctx.request_repaint_after(Duration::from_millis(250));
        } else {
            ctx.request_repaint();
        }
        let arrived = plan.image.lock().ok().and_then(|mut i| i.take());
        if let Some(image) = arrived {
            let result = write_color_image(&image, &plan.path).map(|()| {
                let vp = self.frame.viewport_px.unwrap_or(egui::Rect::NOTHING);
                format!(
                    "weft view: screenshot {} (window {}x{}, viewport at {},{} {}x{} px); {} pipelines created while drawing",
                    plan.path.display(),
                    image.size[0],
                    image.size[1],
                    vp.min.x.round(),
                    vp.min.y.round(),
                    vp.width().round(),
                    vp.height().round(),
                    self.loaded.lib.pipelines_created_on_render_path()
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
                    self.reload.count,
                    plan.reloads,
                    self.frame.current,
                    self.error.as_ref().map(|e| format!("; last compile error:\n{e}")).unwrap_or_default()
                )));
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            self.plan = None;
            return;
        }
        let ready = self.reload.count >= plan.reloads && self.frame.current >= plan.frames && !self.dirty;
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
