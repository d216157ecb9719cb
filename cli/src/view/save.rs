//! Saving: a child material with the current values as defaults, a preset, a screenshot;
//! every file written atomically.

use super::*;

impl Viewer {
    pub(super) fn save_controls(&mut self, ui: &mut egui::Ui) {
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

    pub(super) fn save_dir(&self) -> PathBuf {
        self.path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf()
    }

    pub(super) fn valid_save_name(&self) -> Result<String, String> {
        let n = self.save_name.trim();
        if weft_compiler::material::is_identifier(n) {
            Ok(n.to_string())
        } else {
            Err(format!("`{n}` is not a material name (ASCII letters, digits, `_`)"))
        }
    }

    /// A child material: `extends` this one, with every current value as its default.
    pub(super) fn save_material(&self) -> Result<String, String> {
        let name = self.valid_save_name()?;
        let parent = self.path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        let text = child_material(&parent, &name, &self.instance);
        let path = self.save_dir().join(format!("{name}.toml"));
        write_atomically(&path, text.as_bytes())?;
        Ok(format!("saved {}", path.display()))
    }

    pub(super) fn save_preset(&self) -> Result<String, String> {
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

    pub(super) fn save_screenshot(&self) -> Result<String, String> {
        let name = self.valid_save_name()?;
        let image = self.frame.last_image.as_ref().ok_or("nothing rendered yet")?;
        let path = self.save_dir().join(format!("{name}.png"));
        weft_runtime::render::write_png(image, weft_runtime::Aov::Beauty, &path).map_err(|e| e.to_string())?;
        Ok(format!("saved {}", path.display()))
    }
}

/// The text of a material named `name` that extends the sibling file `parent`.toml with
/// every current value of `instance` as its default.
pub(super) fn child_material(parent: &str, name: &str, instance: &MaterialInstance) -> String {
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

/// A value as TOML (and JSON) text.
pub(super) fn toml_value(v: &Value) -> String {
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

pub(super) fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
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
pub(super) fn write_color_image(image: &egui::ColorImage, path: &Path) -> Result<(), String> {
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
        let Ok(loaded) = compile_one(&tmp.path().join("satin.toml"), &sheen, &[], false) else {
            panic!("satin compiles")
        };
        let mut inst = loaded.lib.instance(&loaded.name).expect("instance");
        inst.set("smoothness", 0.25f32).expect("set");
        inst.set("color", [0.5f32, 0.25, 0.125, 1.0]).expect("set");
        inst.set_feature("sheen", "on").expect("feature");
        let text = child_material("satin", "satin_custom", &inst);
        std::fs::write(tmp.path().join("satin_custom.toml"), &text).expect("write");
        let child = match compile_one(&tmp.path().join("satin_custom.toml"), &[], &[], false) {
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
