//! Example: materials compiled by `build.rs`, the manifest and shaders embedded in the binary.

/// The manifest written by `build.rs` (see `weft_compiler::Build`).
pub const MANIFEST: &str = include_str!(concat!(env!("WEFT_OUT_DIR"), "/manifest.json"));

/// The WGSL of a variant, by its path in the manifest.
pub fn shader(manifest: &serde_json::Value, material: &str, key: &str) -> Option<String> {
    let m = manifest["materials"].as_array()?.iter().find(|m| m["name"] == material)?;
    let v = m["variants"].as_array()?.iter().find(|v| v["key"] == key)?;
    let path = v["files"]["wgsl"].as_str()?;
    std::fs::read_to_string(std::path::Path::new(env!("WEFT_OUT_DIR")).join(path)).ok()
}

fn main() {
    let manifest: serde_json::Value = match serde_json::from_str(MANIFEST) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("embedded manifest is not JSON: {e}");
            std::process::exit(1);
        }
    };
    for m in manifest["materials"].as_array().into_iter().flatten() {
        let n = m["variants"].as_array().map_or(0, |v| v.len());
        println!("{}: {n} variants", m["name"].as_str().unwrap_or("?"));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn manifest_is_embedded_and_points_at_real_shaders() {
        let manifest: serde_json::Value = serde_json::from_str(MANIFEST).expect("JSON");
        assert_eq!(manifest["format_version"], 1);
        let key = "alpha_mode=opaque,normal_map=off,metallic_map=off,emission=off,detail=off";
        let wgsl = shader(&manifest, "standard", key).expect("standard default variant");
        assert!(wgsl.contains("@vertex") && wgsl.contains("@fragment"));
    }
}
