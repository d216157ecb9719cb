//! Every whole-material input a fuzz target once failed on (`tests/fuzz-regressions/*.toml`)
//! goes through the whole pipeline again: no internal error, and when it compiles, every
//! WGSL output parses again and the first variant passes spirv-val and glslangValidator.
//! (Inputs of the code-only targets, `*.weft`, have unit tests in the compiler.)

use weft_tests::{root, run_pipeline, validate_with_tools, Outcome};

#[test]
fn fuzz_findings_stay_fixed() {
    let dir = root().join("tests/fuzz-regressions");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/fuzz-regressions exists")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no regression inputs in {}", dir.display());
    let tmp = tempfile::tempdir().expect("temp dir");
    for f in &files {
        let text = std::fs::read_to_string(f).expect("readable");
        match run_pipeline(&text, 64) {
            Err(finding) => panic!("{}: {finding}", f.display()),
            Ok(Outcome::Rejected) => {}
            Ok(Outcome::Compiled { variants }) => {
                if let Some(first) = variants.first() {
                    validate_with_tools(first, tmp.path()).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
                }
            }
        }
    }
}
