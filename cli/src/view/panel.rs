//! The panel, generated from the manifest: features, params (by type, range, unit and group),
//! textures, and the scene (mesh, light, environment).

use super::*;

impl Viewer {
    pub(super) fn feature_controls(&mut self, ui: &mut egui::Ui) {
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

    pub(super) fn param_controls(&mut self, ui: &mut egui::Ui) {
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
        // The manifest's panel order: the material's own groups first, the Standard's after.
        let shown = &self.instance.info.groups;
        order.sort_by_key(|g| shown.iter().position(|x| x == g).unwrap_or(usize::MAX));
        for g in order {
            let Some(list) = groups.get(&g) else { continue };
            egui::CollapsingHeader::new(&g).default_open(true).show(ui, |ui| {
                for p in list {
                    self.param_control(ui, p);
                }
            });
        }
    }

    pub(super) fn param_control(&mut self, ui: &mut egui::Ui, p: &weft_runtime::manifest::ParamInfo) {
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
                    // Only an edit writes back: egui's premultiplied round trip moves
                    // some values by an ulp, which must not count as the user's change.
                    if r.changed() {
                        *v = c.to_rgba_unmultiplied();
                    }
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
    pub(super) fn user_change(&mut self, name: &str, result: weft_runtime::Result<()>) {
        match result {
            Ok(()) => {
                self.touched.insert(name.to_string());
                self.dirty = true;
            }
            Err(e) => self.status = e.to_string(),
        }
    }

    pub(super) fn texture_controls(&mut self, ui: &mut egui::Ui) {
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

    pub(super) fn scene_controls(&mut self, ui: &mut egui::Ui) {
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
            let env = &mut self.environment;
            let r = ui.add(egui::Slider::new(&mut env.intensity, 0.0..=2.0).text("environment reflections"));
            let a = ui.add(egui::Slider::new(&mut env.ambient, 0.0..=2.0).text("environment ambient (SH)"));
            self.dirty |= r.changed() || a.changed();
            let (mut az, mut el) = self.light.unwrap_or_else(|| {
                weft_runtime::lookdev::light_angles(Scene::new(Camera::perspective_default()).main_light.direction)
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
}

/// What the panel calls an item: its label, or its name when it has none.
pub(super) fn shown_name(label: &str, name: &str) -> String {
    if label.is_empty() { name } else { label }.to_string()
}

pub(super) fn vector<const N: usize>(ui: &mut egui::Ui, v: &mut [f32; N], label: &str) -> egui::Response {
    let mut response = ui.add(egui::DragValue::new(&mut v[0]).speed(0.01));
    for c in v.iter_mut().skip(1) {
        response |= ui.add(egui::DragValue::new(c).speed(0.01));
    }
    ui.label(label);
    response
}
