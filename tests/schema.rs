//! The manifest's JSON Schema: generated from the `weft-interface` types, checked in as
//! `docs/manifest.schema.json` (a difference fails; `WEFT_BLESS=1` rewrites it after a
//! reviewed change), and every manifest weft writes here validates against it with an
//! independent JSON Schema validator (the `jsonschema` crate), while broken ones do not.

use weft_compiler::Options;
use weft_tests::root;

/// Compares a generated file with the checked-in one; `WEFT_BLESS=1` rewrites it instead.
fn generated(rel: &str, fresh: &str) {
    let path = root().join(rel);
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(&path, fresh).expect("the repository is writable");
        return;
    }
    let checked_in = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("{} is missing; generate it with WEFT_BLESS=1", path.display()));
    assert!(checked_in == fresh, "{} differs from the weft-interface types; review, then WEFT_BLESS=1", path.display());
}

fn schema_text() -> String {
    serde_json::to_string_pretty(&weft_interface::json_schema()).expect("the schema serialises") + "\n"
}

#[test]
fn the_checked_in_schema_is_generated_from_the_types() {
    generated("docs/manifest.schema.json", &schema_text());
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

#[test]
fn the_javascript_abi_is_generated_from_the_types() {
    generated("web/weft-abi.js", &weft_interface::javascript::abi_module());
}

const REFERENCE_BEGIN: &str = "<!-- generated by weft-interface (interface/src/reference.rs): do not edit below -->\n";
const REFERENCE_END: &str = "<!-- end of generated reference -->\n";

/// docs/manifest.md with its reference part as the types generate it now.
fn manifest_doc_with_fresh_reference(doc: &str) -> String {
    let begin =
        doc.find(REFERENCE_BEGIN).expect("docs/manifest.md has the reference's begin marker") + REFERENCE_BEGIN.len();
    let end = doc.find(REFERENCE_END).expect("docs/manifest.md has the reference's end marker");
    format!("{}\n{}{}", &doc[..begin], weft_interface::reference::reference_markdown(), &doc[end..])
}

#[test]
fn the_manifest_reference_is_generated_from_the_types() {
    let doc = std::fs::read_to_string(root().join("docs/manifest.md")).expect("docs/manifest.md");
    generated("docs/manifest.md", &manifest_doc_with_fresh_reference(&doc));
}

/// Every field of every type of the schema has a description, and the document's section
/// of that type has a row for it with that description.
#[test]
fn every_field_of_the_schema_is_described_in_the_doc() {
    let doc = std::fs::read_to_string(root().join("docs/manifest.md")).expect("docs/manifest.md");
    let fields = weft_interface::reference::fields();
    assert!(fields.len() > 100, "{} fields", fields.len());
    for (ty, field, description) in fields {
        assert!(description.len() > 3, "`{ty}.{field}` has no doc comment in weft-interface");
        let heading = format!("### `{ty}`\n");
        let section =
            doc.split(&heading).nth(1).unwrap_or_else(|| panic!("docs/manifest.md has no section for `{ty}`"));
        let section = section.split("\n### ").next().unwrap_or(section);
        let row = section.lines().find(|l| l.starts_with(&format!("| `{field}` |")));
        let row = row.unwrap_or_else(|| panic!("docs/manifest.md: `{ty}` has no row for `{field}`"));
        assert!(row.contains(&description), "docs/manifest.md: `{ty}.{field}` is not described as the types say");
    }
}
