//! Regenerates `shaders-out/` from `materials/` exactly as `weft build` does. CI then runs
//! `git diff --exit-code shaders-out`: a change in any output is a reviewed diff.

use weft_compiler::library::build_dir;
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
    // Every variant has all six targets (GLSL twice per target: one file per stage), every
    // file it names exists under its content-addressed name, and every file written is named
    // by some variant.
    let manifest = weft_interface::read_manifest(
        &std::fs::read_to_string(root.join("shaders-out/manifest.json")).expect("manifest written"),
    )
    .expect("a typed manifest");
    assert_eq!(manifest.format_version, weft_interface::FORMAT_VERSION);
    assert_eq!(manifest.targets.len(), 6);
    let mut named = std::collections::BTreeSet::new();
    for m in &manifest.materials {
        for v in &m.variants {
            for &t in &manifest.targets {
                let present = v.files.single(t).is_some() || v.files.stages(t).is_some();
                assert!(present, "{} {} lacks {t}", m.name, v.key);
            }
            for index in v.files.all() {
                let rel = m.path(index).expect("in the file table");
                let bytes = std::fs::read(root.join("shaders-out").join(&rel)).unwrap_or_else(|e| panic!("{rel}: {e}"));
                let hash = weft_compiler::internals::reflect::sha256_hex(&bytes);
                assert!(hash.starts_with(weft_interface::file_hash(&rel).expect("content-addressed")), "{rel}");
                named.insert(rel);
            }
        }
        let on_disk: std::collections::BTreeSet<String> = std::fs::read_dir(root.join("shaders-out").join(&m.name))
            .expect("material folder")
            .map(|e| format!("{}/{}", m.name, e.expect("entry").file_name().to_string_lossy()))
            .collect();
        let mine: std::collections::BTreeSet<String> =
            named.iter().filter(|p| p.starts_with(&format!("{}/", m.name))).cloned().collect();
        assert_eq!(on_disk, mine, "{}: files no variant names, or named files missing", m.name);
    }
    // Reviewable size.
    assert!(summary.bytes < 20 * 1024 * 1024, "shaders-out is {} bytes", summary.bytes);
}
