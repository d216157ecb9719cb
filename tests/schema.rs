//! The manifest's JSON Schema: generated from the `weft-interface` types, checked in as
//! `docs/manifest.schema.json` (a difference fails; `WEFT_BLESS=1` rewrites it after a
//! reviewed change), and every manifest weft writes here validates against it with an
//! independent JSON Schema validator (the `jsonschema` crate), while broken ones do not.

use weft_compiler::Options;
use weft_tests::root;

fn schema_text() -> String {
    serde_json::to_string_pretty(&weft_interface::json_schema()).expect("the schema serialises") + "\n"
}

#[test]
fn the_checked_in_schema_is_generated_from_the_types() {
    let path = root().join("docs/manifest.schema.json");
    let fresh = schema_text();
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(&path, &fresh).expect("docs/ is writable");
        return;
    }
    let checked_in = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("{} is missing; generate it with WEFT_BLESS=1", path.display()));
    assert!(
        checked_in == fresh,
        "{} differs from the schema of the weft-interface types; review, then WEFT_BLESS=1",
        path.display()
    );
}

fn validator() -> jsonschema::Validator {
    let schema: serde_json::Value = serde_json::from_str(&schema_text()).expect("schema is JSON");
    jsonschema::validator_for(&schema).expect("the schema is a valid JSON Schema")
}

fn check(v: &jsonschema::Validator, text: &str, what: &str) {
    let doc: serde_json::Value = serde_json::from_str(text).unwrap_or_else(|e| panic!("{what}: not JSON: {e}"));
    let errors: Vec<String> = v.iter_errors(&doc).take(5).map(|e| format!("{e} at {}", e.instance_path)).collect();
    assert!(errors.is_empty(), "{what} does not validate:\n{}", errors.join("\n"));
}

#[test]
fn every_manifest_weft_writes_validates() {
    let v = validator();
    let golden = std::fs::read_to_string(root().join("shaders-out/manifest.json")).expect("golden manifest");
    check(&v, &golden, "shaders-out/manifest.json");
    let tmp = tempfile::tempdir().expect("temp dir");
    // The whole feature space of the Standard shader, one target, and the edge cases.
    let all = Options { all_variants: true, targets: vec![weft_compiler::Target::Wgsl], ..Options::default() };
    let out = tmp.path().join("all");
    weft_compiler::library::build_files(&[root().join("materials/standard.toml")], &out, &all)
        .unwrap_or_else(|f| panic!("{}", f.render()));
    check(&v, &std::fs::read_to_string(out.join("manifest.json")).expect("written"), "--all-variants standard");
    let out = tmp.path().join("edge");
    weft_compiler::library::build_dir(&root().join("tests/edge"), &out, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.render()));
    check(&v, &std::fs::read_to_string(out.join("manifest.json")).expect("written"), "tests/edge");
}

#[test]
fn broken_manifests_do_not_validate() {
    let v = validator();
    let golden: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root().join("shaders-out/manifest.json")).expect("golden"))
            .expect("JSON");
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let edits: Vec<(&str, Edit)> = vec![
        (
            "an unknown blend factor",
            Box::new(
                |m| m["materials"][1]["passes"][0][0]["blend"] = serde_json::json!({"color": {"src": "src_alpha", "dst": "one", "op": "add"}, "alpha": {"src": "one", "dst": "one", "op": "add"}}),
            ),
        ),
        (
            "a missing format_version",
            Box::new(|m| {
                m.as_object_mut().map(|o| o.remove("format_version"));
            }),
        ),
        ("a negative offset", Box::new(|m| m["materials"][0]["params"][0]["offset"] = serde_json::json!(-4))),
        ("an unknown target", Box::new(|m| m["targets"] = serde_json::json!(["dxil"]))),
        (
            "a texture colour space that does not exist",
            Box::new(|m| m["materials"][0]["textures"][0]["color"] = serde_json::json!("rgb")),
        ),
        (
            "a file index that is not a number",
            Box::new(|m| m["materials"][0]["variants"][0]["files"]["wgsl"] = serde_json::json!("0.wgsl")),
        ),
        (
            "a GL stage pair with three files",
            Box::new(|m| m["materials"][0]["variants"][0]["files"]["glsl"] = serde_json::json!([0, 1, 2])),
        ),
        (
            "a variant without files",
            Box::new(|m| {
                m["materials"][0]["variants"][0].as_object_mut().map(|o| o.remove("files"));
            }),
        ),
    ];
    for (what, edit) in edits {
        let mut m = golden.clone();
        edit(&mut m);
        assert!(!v.is_valid(&m), "a manifest with {what} validated");
    }
}
