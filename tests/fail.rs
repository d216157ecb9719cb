//! `tests/fail/*.toml`: malformed materials, one test each. Each file's diagnostics, as
//! `weft check` renders them, must equal `NAME.stderr` beside it exactly. A missing
//! `.stderr` file fails the test. `WEFT_BLESS=1 cargo test -p weft-tests --test fail`
//! rewrites them after a reviewed change.

use libtest_mimic::{Arguments, Failed, Trial};
use std::path::{Path, PathBuf};
use weft_compiler::diag::{render_all, SourceMap};
use weft_compiler::Options;

/// What `weft check` prints for one file, or `None` if it compiled.
fn diagnostics(path: &Path) -> Option<String> {
    let mut sources = SourceMap::new();
    let result = weft_compiler::load(&mut sources, path).and_then(|fe| {
        weft_compiler::compile_material(
            fe,
            &Options { targets: vec![weft_compiler::Target::Wgsl], ..Options::default() },
        )
    });
    match result {
        Ok(_) => None,
        Err(d) => Some(render_all(&d, &sources)),
    }
}

fn run(path: PathBuf, expected_path: PathBuf) -> Result<(), Failed> {
    let Some(actual) = diagnostics(&path) else {
        return Err(format!("{} compiled without errors; every file in tests/fail must fail", path.display()).into());
    };
    if std::env::var_os("WEFT_BLESS").is_some() {
        std::fs::write(&expected_path, &actual)
            .map_err(|e| format!("cannot write {}: {e}", expected_path.display()))?;
        return Ok(());
    }
    let expected = std::fs::read_to_string(&expected_path).map_err(|_| {
        format!(
            "{} is missing; the diagnostic was:\n{actual}\nreview it, then bless with WEFT_BLESS=1",
            expected_path.display()
        )
    })?;
    if expected != actual {
        return Err(format!(
            "diagnostics of {} changed.\n--- expected\n{expected}\n--- actual\n{actual}",
            path.display()
        )
        .into());
    }
    Ok(())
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
    #[cfg(unix)]
    for (name, path) in special_files() {
        files.push((name.to_string(), path, dir.join(format!("{name}.stderr"))));
    }
    files.sort();
    assert!(files.len() >= 90, "tests/fail holds {} cases; at least 90 are required", files.len());
    let trials = files.into_iter().map(|(name, p, expected)| Trial::test(name, move || run(p, expected))).collect();
    libtest_mimic::run(&args, trials).exit();
}
