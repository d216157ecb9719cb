//! `tests/fail/*.toml`: malformed materials, one test each. Each file's diagnostics, as
//! `weft check` renders them, must equal `NAME.stderr` beside it exactly, and their JSON form
//! (`--message-format json`, without the `rendered` copy of the human form) `NAME.json`. The
//! codes the case raises, in order of first appearance, must be the ones `codes.txt` lists
//! for it: that list is written by hand, so blessing cannot change a case's code silently.
//! A missing `.stderr`, `.json` or `codes.txt` line fails the test.
//! `WEFT_BLESS=1 cargo test -p weft-tests --test fail` rewrites the `.stderr` and `.json`
//! files after a reviewed change.

use libtest_mimic::{Arguments, Failed, Trial};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use weft_compiler::diag::{render_all, Code, Diagnostic, SourceMap};
use weft_compiler::Options;

/// What `weft check` prints for one file: the human form, the JSON form (one object per line,
/// `rendered` left out), and the codes in order of first appearance; `None` if it compiled.
fn diagnostics(path: &Path) -> Option<(String, String, Vec<String>)> {
    let (diags, sources) = check(path)?;
    let human = render_all(&diags, &sources);
    let mut json = String::new();
    let mut rendered = String::new();
    for d in &diags {
        let j = d.to_json(&sources);
        rendered.push_str(&j.rendered);
        let mut value = serde_json::to_value(&j).expect("a diagnostic serialises");
        if let Some(o) = value.as_object_mut() {
            o.remove("rendered");
        }
        json.push_str(&value.to_string());
        json.push('\n');
    }
    assert_eq!(rendered, human, "the JSON form's `rendered` must be the human form");
    let mut codes: Vec<String> = Vec::new();
    for d in &diags {
        if !codes.iter().any(|c| c == d.code.id()) {
            codes.push(d.code.id().to_string());
        }
    }
    Some((human, json, codes))
}

/// The diagnostics of `weft check` on one file, or `None` if it compiled.
fn check(path: &Path) -> Option<(Vec<Diagnostic>, SourceMap)> {
    let mut sources = SourceMap::new();
    let result = weft_compiler::load(&mut sources, path).and_then(|fe| {
        weft_compiler::compile_material(
            fe,
            &Options { targets: vec![weft_compiler::Target::Wgsl], ..Options::default() },
        )
    });
    Some((result.err()?, sources))
}

/// The line above the generated part of docs/diagnostics.md.
const DOC_MARKER: &str = "<!-- Everything below is generated";

/// Codes no test can raise on purpose.
const UNTESTABLE: &[(Code, &str)] = &[(Code::Internal, "a bug in weft or naga; tests assert that no input raises it")];

/// Test sources searched for codes that no material file raises.
const CODE_TESTS: &[&str] = &["../cli/tests", "../runtime/tests", "."];

/// docs/diagnostics.md below its marker: every code with its fix and an example from
/// `tests/fail` (the case named first for it in codes.txt), or the test that raises it.
fn diagnostics_doc(cases: &BTreeMap<String, PathBuf>, codes: &BTreeMap<String, Vec<String>>) -> Result<String, Failed> {
    let mut test_text = String::new();
    for dir in CODE_TESTS {
        for e in std::fs::read_dir(dir).map_err(|e| format!("{dir}: {e}"))?.flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "rs") && p.file_name().is_some_and(|n| n != "fail.rs") {
                test_text.push_str(&format!("\n@@{}\n", p.display()));
                test_text.push_str(&std::fs::read_to_string(&p).unwrap_or_default());
            }
        }
    }
    let mut out = String::new();
    let mut section = ' ';
    for &code in Code::ALL {
        let id = code.id();
        let group = id.chars().nth(2).unwrap_or(' ');
        if group != section {
            section = group;
            let title = match group {
                '0' if id < "E0100" => "Reading files and TOML",
                '1' => "The material description",
                '2' => "Shading-code syntax and size limits",
                '3' => "Names and declarations",
                '4' => "Types and calls",
                '5' => "Statements and control flow",
                '6' => "Variants",
                '7' => "Builds and libraries",
                '8' => "Target compilers",
                _ => "The command line, and bugs",
            };
            out.push_str(&format!("\n## {title}\n"));
        }
        out.push_str(&format!("\n### {id}: {}\n\n{}\n", code.title(), code.fix()));
        let case = codes
            .iter()
            .find(|(_, c)| c.first().is_some_and(|c| c == id))
            .or_else(|| codes.iter().find(|(_, c)| c.iter().any(|c| c == id)));
        if let Some((name, _)) = case {
            let path = cases.get(name).ok_or_else(|| format!("codes.txt names `{name}`, which is no case"))?;
            let (diags, sources) = check(path).ok_or_else(|| format!("{name} compiled"))?;
            let d = diags.iter().find(|d| d.code == code).ok_or_else(|| format!("{name} raises no {id}"))?;
            let shown = if path.starts_with("fail") {
                format!("tests/{}", path.display())
            } else {
                format!("`{name}` in tests/fail.rs")
            };
            out.push_str(&format!(
                "\nExample ({shown}):\n\n```text\n{}```\n",
                d.render(&sources).trim_end().to_string() + "\n"
            ));
        } else if let Some((_, why)) = UNTESTABLE.iter().find(|(c, _)| *c == code) {
            out.push_str(&format!("\nNot raised by any test: {why}.\n"));
        } else {
            // The first test file that names the code.
            let at = test_text.find(&format!("\"{id}\"")).or_else(|| test_text.find(&format!("[{id}]")));
            let Some(at) = at else {
                return Err(format!("no tests/fail case (codes.txt) and no test names {id}; add one").into());
            };
            let file = test_text[..at].rsplit("\n@@").next().and_then(|s| s.lines().next()).unwrap_or("?");
            let file = file.trim_start_matches("../").trim_start_matches("./");
            let file = if file.starts_with("compiler") || file.starts_with("runtime") {
                file.to_string()
            } else {
                format!("tests/{file}")
            };
            out.push_str(&format!("\nRaised by commands rather than by a material file; `{file}` asserts it.\n"));
        }
    }
    Ok(out)
}

fn check_diagnostics_doc(cases: BTreeMap<String, PathBuf>, codes: BTreeMap<String, Vec<String>>) -> Result<(), Failed> {
    let path = Path::new("../docs/diagnostics.md");
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let at = text.find(DOC_MARKER).ok_or_else(|| format!("{} has no line `{DOC_MARKER}`", path.display()))?;
    let head_end = text[at..].find('\n').map_or(text.len(), |i| at + i + 1);
    let wanted = format!("{}{}", &text[..head_end], diagnostics_doc(&cases, &codes)?);
    if wanted == text {
        return Ok(());
    }
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(path, wanted).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        return Ok(());
    }
    Err(format!(
        "{} is out of date: regenerate it with WEFT_BLESS=1 cargo test -p weft-tests --test fail",
        path.display()
    )
    .into())
}

/// `tests/fail/codes.txt`: `NAME: CODE CODE...` per case.
fn expected_codes() -> BTreeMap<String, Vec<String>> {
    let text = std::fs::read_to_string("fail/codes.txt").expect("tests/fail/codes.txt exists");
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_once(':'))
        .map(|(name, codes)| (name.trim().to_string(), codes.split_whitespace().map(str::to_string).collect()))
        .collect()
}

fn compare(path: &Path, expected_path: &Path, actual: &str) -> Result<(), Failed> {
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(expected_path, actual).map_err(|e| format!("cannot write {}: {e}", expected_path.display()))?;
        return Ok(());
    }
    let expected = std::fs::read_to_string(expected_path).map_err(|_| {
        format!(
            "{} is missing; the diagnostic was:\n{actual}\nreview it, then bless with WEFT_BLESS=1",
            expected_path.display()
        )
    })?;
    if expected != actual {
        return Err(format!(
            "diagnostics of {} changed ({}).\n--- expected\n{expected}\n--- actual\n{actual}",
            path.display(),
            expected_path.display()
        )
        .into());
    }
    Ok(())
}

fn run(name: &str, path: PathBuf, expected_path: PathBuf, codes: Option<Vec<String>>) -> Result<(), Failed> {
    let Some((human, json, actual_codes)) = diagnostics(&path) else {
        return Err(format!("{} compiled without errors; every file in tests/fail must fail", path.display()).into());
    };
    match codes {
        None => {
            return Err(format!(
                "tests/fail/codes.txt has no line for `{name}`; it raises `{name}: {}`",
                actual_codes.join(" ")
            )
            .into())
        }
        Some(c) if c != actual_codes => {
            return Err(format!("`{name}` raises codes {actual_codes:?}; tests/fail/codes.txt expects {c:?}").into())
        }
        Some(_) => {}
    }
    compare(&path, &expected_path, &human)?;
    compare(&path, &expected_path.with_extension("json"), &json)
}

const HEADER: &str = "[material]\nname = \"generated\"\nextends = \"weft:standard\"\n";

/// Cases too big to commit, written to `tests/generated/` (ignored by git) on each run;
/// their expected output is `fail/NAME.stderr` like the others.
fn generated() -> Vec<(&'static str, String)> {
    vec![
        // 10 MB: refused by size before it is parsed.
        (
            "huge_file",
            format!("{HEADER}{}", "# padding padding padding padding padding padding padding\n".repeat(180_000)),
        ),
        // 100 000 nested TOML arrays, one per line.
        (
            "deep_toml_arrays",
            format!(
                "{HEADER}\n[params.x]\ntype = \"f32\"\ndefault = {}{}\n",
                "[\n".repeat(100_000),
                "]".repeat(100_000)
            ),
        ),
        // 20 000 structs, each holding the one before: every type walk recursed that deep.
        (
            "deep_struct_nesting",
            format!(
                "{HEADER}\n[code]\nsurface = '''\nstruct S0 {{ x: f32, }}\n{}fn surface(s: inout Surface) {{\n    var v: S19999;\n}}\n'''\n",
                (1..20_000).map(|i| format!("struct S{i} {{ x: S{}, }}\n", i - 1)).collect::<String>()
            ),
        ),
        // A 150 000-operand sum, one operand per line, inside the 1 MB limit.
        (
            "huge_operand_chain",
            format!(
                "{HEADER}\n[code]\nsurface = '''\nfn surface(s: inout Surface) {{\n    s.alpha = {}1.0;\n}}\n'''\n",
                "1.0 +\n".repeat(150_000)
            ),
        ),
    ]
}

/// File-system cases that git cannot hold, made in `tests/generated/` on each run: a
/// material path that is a FIFO (reading it would block forever), a directory, a dangling
/// and a looping symbolic link, and a link to `/dev/zero` (it never ends).
#[cfg(unix)]
fn special_files() -> Vec<(&'static str, PathBuf)> {
    let dir = Path::new("generated");
    let mut out = Vec::new();
    let mut make = |name: &'static str, f: &dyn Fn(&Path) -> std::io::Result<()>| {
        let path = dir.join(format!("{name}.toml"));
        let _ = std::fs::remove_file(&path);
        let _ = std::fs::remove_dir(&path);
        f(&path).unwrap_or_else(|e| panic!("cannot make {}: {e}", path.display()));
        out.push((name, path));
    };
    make("special_fifo", &|p| {
        let ok = std::process::Command::new("mkfifo").arg(p).status()?.success();
        ok.then_some(()).ok_or_else(|| std::io::Error::other("mkfifo failed"))
    });
    make("special_directory", &|p| std::fs::create_dir(p));
    make("special_dangling_link", &|p| std::os::unix::fs::symlink("no-such-file.toml", p));
    make("special_link_loop", &|p| std::os::unix::fs::symlink(p.file_name().unwrap_or_default(), p));
    make("special_dev_zero", &|p| std::os::unix::fs::symlink("/dev/zero", p));
    out
}

/// An `extends` chain one level deeper than allowed, written to `tests/generated/`.
fn extends_chain() -> (&'static str, PathBuf) {
    let dir = Path::new("generated/extends_chain");
    std::fs::create_dir_all(dir).expect("tests/generated is writable");
    let depth = weft_compiler::material::MAX_EXTENDS_DEPTH + 1;
    for i in 0..=depth {
        let parent = if i == depth { "weft:standard".to_string() } else { format!("link_{}", i + 1) };
        let text = format!("[material]\nname = \"link_{i}\"\nextends = \"{parent}\"\n");
        std::fs::write(dir.join(format!("link_{i}.toml")), text).expect("tests/generated is writable");
    }
    ("extends_too_deep", dir.join("link_0.toml"))
}

fn main() {
    let args = Arguments::from_args();
    // Relative paths, so the diagnostics (and the .stderr files) do not depend on the checkout.
    let dir = Path::new("fail");
    let mut files: Vec<(String, PathBuf, PathBuf)> = std::fs::read_dir(dir)
        .expect("tests/fail exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            let name = p.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
            (name, p.clone(), p.with_extension("stderr"))
        })
        .collect();
    std::fs::create_dir_all("generated").expect("tests/generated is writable");
    for (name, text) in generated() {
        let path = Path::new("generated").join(format!("{name}.toml"));
        std::fs::write(&path, text).expect("tests/generated is writable");
        files.push((name.to_string(), path, dir.join(format!("{name}.stderr"))));
    }
    let (name, path) = extends_chain();
    files.push((name.to_string(), path, dir.join(format!("{name}.stderr"))));
    #[cfg(unix)]
    for (name, path) in special_files() {
        files.push((name.to_string(), path, dir.join(format!("{name}.stderr"))));
    }
    files.sort();
    assert!(files.len() >= 90, "tests/fail holds {} cases; at least 90 are required", files.len());
    let mut codes = expected_codes();
    let names: Vec<&String> = files.iter().map(|(n, _, _)| n).collect();
    let stale: Vec<&String> = codes.keys().filter(|k| !names.contains(k)).collect();
    assert!(stale.is_empty(), "tests/fail/codes.txt names cases that do not exist: {stale:?}");
    let cases: BTreeMap<String, PathBuf> = files.iter().map(|(n, p, _)| (n.clone(), p.clone())).collect();
    let doc_codes = codes.clone();
    let doc = Trial::test("docs_diagnostics_md", move || check_diagnostics_doc(cases, doc_codes));
    let trials = files
        .into_iter()
        .map(|(name, p, expected)| {
            let c = codes.remove(&name);
            Trial::test(name.clone(), move || run(&name, p, expected, c))
        })
        .chain([doc])
        .collect();
    libtest_mimic::run(&args, trials).exit();
}
