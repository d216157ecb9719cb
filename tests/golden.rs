//! Regenerates `shaders-out/` from `materials/` exactly as `weft build` does. CI then runs
//! `git diff --exit-code shaders-out`: a change in any output is a reviewed diff.

use weft_compiler::build::build_dir;
use weft_compiler::Options;

#[test]
fn shaders_out_is_regenerated_from_materials() {
    let root = weft_tests::root();
    let summary = build_dir(
        &root.join("materials"),
        &root.join("shaders-out"),
        &Options { incremental: false, ..Options::default() },
    )
    .unwrap_or_else(|f| panic!("bundled materials must build:\n{}", f.render()));
    assert!(summary.materials >= 1);
    assert!(summary.variants >= summary.materials);
    // Every variant has all six targets (GLSL twice per target: one file per stage).
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root.join("shaders-out/manifest.json")).expect("manifest written"),
    )
    .expect("manifest is JSON");
    assert_eq!(manifest["format_version"], 1);
    for m in manifest["materials"].as_array().expect("materials") {
        for v in m["variants"].as_array().expect("variants") {
            let files = v["files"].as_object().expect("files");
            for t in ["wgsl", "spirv", "glsl", "glsl-es", "hlsl", "msl"] {
                assert!(files.contains_key(t), "{} {} lacks {t}", m["name"], v["key"]);
            }
            for stage in ["vertex", "fragment"] {
                let p = files["glsl"][stage].as_str().expect("glsl stage path");
                assert!(root.join("shaders-out").join(p).is_file(), "{p} missing");
            }
        }
    }
    // Reviewable size.
    assert!(summary.bytes < 20 * 1024 * 1024, "shaders-out is {} bytes", summary.bytes);
}
