//! The `weft` binary against a hostile user: output paths that would swallow sources or
//! user files, builds killed at every file-system step, FIFOs and links as inputs, usage
//! errors, enumerations past the budget, render outputs that are not regular files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn weft_cmd(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_weft"));
    c.args(args).current_dir(root());
    c
}

fn weft(args: &[&str]) -> Output {
    weft_cmd(args).output().expect("run weft")
}

/// Runs weft with a deadline: a hang is a failure, not a stuck test run.
fn weft_within(args: &[&str], limit: Duration) -> Output {
    let mut child = weft_cmd(args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("run weft");
    let start = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            return child.wait_with_output().expect("output");
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("weft {args:?} did not finish within {limit:?} (hangs)");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

fn s(p: &Path) -> String {
    p.to_string_lossy().to_string()
}

/// Every file under `dir` with its bytes, sorted by path (empty if `dir` is missing).
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(rd) = std::fs::read_dir(&d) else { continue };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push((p.strip_prefix(dir).expect("inside").to_path_buf(), std::fs::read(&p).expect("readable")));
            }
        }
    }
    out.sort();
    out
}

/// A material with two variants, so builds are quick and still write several files.
const TINY: &str = r#"[material]
name = "tiny"
extends = "weft:standard"

[variants]
build = ["emission"]
"#;

/// The names of the entries of `dir`.
fn entries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir).expect("list").flatten().map(|e| e.file_name().to_string_lossy().into()).collect()
}

/// `DIR/materials/tiny.toml`; returns the materials folder.
fn tiny_materials(dir: &Path) -> PathBuf {
    let mats = dir.join("materials");
    std::fs::create_dir_all(&mats).expect("mkdir");
    std::fs::write(mats.join("tiny.toml"), TINY).expect("write");
    mats
}

fn mkfifo(p: &Path) {
    assert!(Command::new("mkfifo").arg(p).status().expect("mkfifo").success());
}

#[test]
fn build_refuses_outputs_that_are_or_hold_sources_or_user_files() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tiny_materials(tmp.path());
    let notes = tmp.path().join("notes.txt");
    std::fs::write(&notes, "my notes").expect("write");
    let user_dir = tmp.path().join("photos");
    std::fs::create_dir_all(&user_dir).expect("mkdir");
    std::fs::write(user_dir.join("cat.png"), "not really a png").expect("write");
    let link = tmp.path().join("link-out");
    std::os::unix::fs::symlink(&user_dir, &link).expect("symlink");
    let before_mats = snapshot(&mats);
    let before_tmp = snapshot(tmp.path());
    for (out, expect) in [
        (mats.clone(), "is the material directory"),
        (tmp.path().to_path_buf(), "contains the material directory"),
        (mats.join("out"), "lies inside the material directory"),
        (mats.join("../materials/."), "is the material directory"),
        (notes.clone(), "exists and is not a directory"),
        (user_dir.clone(), "is not a weft output directory"),
        (link.clone(), "is a symbolic link"),
    ] {
        let o = weft(&["build", &s(&mats), "-o", &s(&out), "--targets", "wgsl"]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "-o {}: {err}", out.display());
        assert!(err.contains(expect), "-o {}: expected `{expect}` in {err}", out.display());
    }
    assert_eq!(snapshot(&mats), before_mats, "a source changed");
    assert_eq!(snapshot(tmp.path()), before_tmp, "something under the temp dir changed");
    let names = entries(tmp.path());
    assert!(!names.iter().any(|n| n.starts_with('.')), "hidden leftovers: {names:?}");

    // The same material given as a file: the output may not be or contain it.
    let o = weft(&["build", &s(&mats), "-o", &s(&mats.join("tiny.toml"))]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    // A weft output directory, and an empty one, are fine.
    let out = tmp.path().join("out");
    std::fs::create_dir_all(&out).expect("mkdir");
    assert!(weft(&["build", &s(&mats), "-o", &s(&out), "--targets", "wgsl"]).status.success());
    assert!(weft(&["build", &s(&mats), "-o", &s(&out), "--targets", "wgsl", "--force"]).status.success());
    // ... until the user puts a file of theirs in it.
    std::fs::write(out.join("README.txt"), "mine").expect("write");
    let o = weft(&["build", &s(&mats), "-o", &s(&out), "--targets", "wgsl", "--force"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("holds `README.txt`, which weft did not write"), "{}", text(&o.stderr));
    assert_eq!(std::fs::read_to_string(out.join("README.txt")).expect("kept"), "mine");
}

/// The leftovers a build killed in the swap window leaves: the old tree renamed away and
/// the new one not yet in place. The next build restores the old one, then builds.
#[test]
fn the_next_build_restores_or_removes_what_a_killed_build_left() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tiny_materials(tmp.path());
    let out = tmp.path().join("out");
    let args = ["build", &s(&mats), "-o", &s(&out), "--targets", "wgsl"].map(String::from);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    assert!(weft(&args).status.success());
    let good = snapshot(&out);
    std::fs::rename(&out, tmp.path().join(".out.old-4000001")).expect("rename");
    let half = tmp.path().join(".out.tmp-4000002");
    std::fs::create_dir_all(half.join("tiny")).expect("mkdir");
    std::fs::write(half.join("tiny/partial.wgsl"), "fn").expect("write");
    let o = weft(&args);
    let said = text(&o.stdout);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(said.contains("restored") && said.contains(".out.old-4000001"), "{said}");
    assert!(said.contains("removed") && said.contains(".out.tmp-4000002"), "{said}");
    assert_eq!(snapshot(&out), good);
    let names = entries(tmp.path());
    assert_eq!(names.len(), 2, "only materials/ and out/ remain: {names:?}");
}

/// `weft build` killed at every point where it changes the file system (the test hook
/// `WEFT_TEST_KILL_AT=N` sends it SIGKILL at the N-th), and at timed points with SIGKILL: `out` is
/// always the complete old or the complete new output, the sources never change, and the
/// next build leaves exactly the new output and nothing else.
#[test]
fn a_build_killed_at_any_point_leaves_the_old_or_the_new_output() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tmp.path().join("materials");
    std::fs::create_dir_all(&mats).expect("mkdir");
    let material = mats.join("tiny.toml");
    let out = tmp.path().join("out");
    let reference = tmp.path().join("reference");
    let build = |dest: &Path| ["build", &s(&mats), "-o", &s(dest), "--targets", "wgsl,spirv"].map(String::from);
    let run = |dest: &Path, kill_at: Option<usize>| {
        let args = build(dest);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let mut c = weft_cmd(&args);
        if let Some(n) = kill_at {
            c.env("WEFT_TEST_KILL_AT", n.to_string());
        }
        c.output().expect("run weft")
    };
    // The old output, and the new one built elsewhere for comparison.
    std::fs::write(&material, TINY).expect("write");
    assert!(run(&out, None).status.success());
    let old = snapshot(&out);
    let changed = format!("{TINY}\n[params.extra]\ntype = \"f32\"\ndefault = 0.5\n");
    std::fs::write(&material, &changed).expect("write");
    assert!(run(&reference, None).status.success());
    let new = snapshot(&reference);
    std::fs::remove_dir_all(&reference).expect("rm");
    assert_ne!(old, new);
    let restore_old = || {
        let _ = std::fs::remove_dir_all(&out);
        for (rel, bytes) in &old {
            let p = out.join(rel);
            std::fs::create_dir_all(p.parent().expect("parent")).expect("mkdir");
            std::fs::write(p, bytes).expect("write");
        }
    };
    let check = |when: &str| {
        let now = snapshot(&out);
        assert!(now == old || now == new, "{when}: the output is neither the old nor the new one");
        assert_eq!(std::fs::read_to_string(&material).expect("source"), changed, "{when}: the source changed");
    };
    let mut points = 0;
    for n in 1..500 {
        restore_old();
        let o = run(&out, Some(n));
        if o.status.success() {
            points = n - 1;
            break;
        }
        use std::os::unix::process::ExitStatusExt;
        assert_eq!(o.status.signal(), Some(9), "kill point {n}: not killed: {:?} {}", o.status, text(&o.stderr));
        check(&format!("killed at point {n}"));
    }
    assert!(points >= 10, "the build passed only {points} fault points");
    // Timed kills, spread over a build's duration.
    let start = Instant::now();
    restore_old();
    assert!(run(&out, None).status.success());
    let duration = start.elapsed();
    for i in 0..8u32 {
        restore_old();
        let args = build(&out);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let mut child = weft_cmd(&args).stdout(Stdio::null()).stderr(Stdio::null()).spawn().expect("spawn");
        std::thread::sleep(duration * i / 8);
        let _ = child.kill();
        let _ = child.wait();
        check(&format!("SIGKILL after {:?}", duration * i / 8));
    }
    // Whatever was left, the next build completes it and cleans up.
    let o = run(&out, None);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(snapshot(&out), new);
    let names = entries(tmp.path());
    assert_eq!(names.len(), 2, "only materials/ and out/ remain: {names:?}");
    eprintln!("{points} fault points, each killed once; 8 timed kills");
}

#[test]
fn material_paths_that_are_not_regular_files_are_errors_not_skips() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tiny_materials(tmp.path());
    std::os::unix::fs::symlink("missing.toml", mats.join("dangling.toml")).expect("symlink");
    std::os::unix::fs::symlink("loop.toml", mats.join("loop.toml")).expect("symlink");
    std::os::unix::fs::symlink("/dev/zero", mats.join("zero.toml")).expect("symlink");
    std::fs::create_dir_all(mats.join("folder.toml")).expect("mkdir");
    mkfifo(&mats.join("pipe.toml"));
    let o = weft_within(&["build", &s(&mats), "-o", &s(&tmp.path().join("out"))], Duration::from_secs(60));
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    for what in [
        "dangling.toml` is a dangling symbolic link",
        "loop.toml` is a symbolic link loop",
        "zero.toml` is a device",
        "folder.toml` is a directory",
        "pipe.toml` is a FIFO",
    ] {
        assert!(err.contains(what), "expected `{what}` in {err}");
    }
    assert!(!tmp.path().join("out").exists());
}

#[test]
fn fifos_given_as_inputs_never_hang() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let fifo = tmp.path().join("pipe.toml");
    mkfifo(&fifo);
    let gltf = tmp.path().join("pipe.gltf");
    mkfifo(&gltf);
    let png = tmp.path().join("pipe.png");
    mkfifo(&png);
    let png_out = s(&tmp.path().join("x.png"));
    let limit = Duration::from_secs(60);
    let o = weft_within(&["check", &s(&fifo)], limit);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("is a FIFO"), "{}", text(&o.stderr));
    let o = weft_within(&["variants", &s(&fifo)], limit);
    assert_eq!(o.status.code(), Some(1));
    let o =
        weft_within(&["render", "materials/standard.toml", "--size", "8", "--mesh", &s(&gltf), "-o", &png_out], limit);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("FIFO"), "{}", text(&o.stderr));
    let tex = format!("albedo_map={}", s(&png));
    let o =
        weft_within(&["render", "materials/standard.toml", "--size", "8", "--texture", &tex, "-o", &png_out], limit);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("FIFO"), "{}", text(&o.stderr));
}

#[test]
fn usage_errors_exit_1_and_help_exits_0() {
    // Bare `weft` is help, not an error (cli.rs: help_is_printed_as_help_and_describes_every_argument).
    for args in [
        vec!["frobnicate"],
        vec!["build", "--max-variants", "-1"],
        vec!["render", "materials/standard.toml"],
        vec!["check"],
        vec!["variants"],
    ] {
        let o = weft(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", text(&o.stderr));
        assert!(!text(&o.stderr).is_empty(), "{args:?}: a message");
    }
    let o = weft(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(text(&o.stdout).contains("Usage"));
}

#[test]
fn enumerating_commands_respect_the_variant_budget() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mut toml = String::from("[material]\nname = \"toggles\"\nextends = \"weft:standard\"\n");
    for i in 0..20 {
        toml.push_str(&format!("\n[features.t{i}]\nvalues = [false, true]\n"));
    }
    let file = tmp.path().join("toggles.toml");
    std::fs::write(&file, toml).expect("write");
    for cmd in ["variants", "stats", "check"] {
        let o = weft_within(&[cmd, &s(&file)], Duration::from_secs(60));
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{cmd}: {err}");
        assert!(err.contains("static variants; the budget is 4096"), "{cmd}: {err}");
        assert!(err.contains("toggles.toml:2:8"), "{cmd}: located: {err}");
    }
    let o = weft(&["variants", "materials/laser.toml", "--limit", "3"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert_eq!(out.lines().filter(|l| l.contains('=')).count(), 3, "{out}");
    assert!(out.contains("(listed the first 3; --limit)"), "{out}");
}

#[test]
fn render_refuses_outputs_that_are_not_regular_files() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let target = tmp.path().join("target.png");
    std::fs::write(&target, "keep me").expect("write");
    let link = tmp.path().join("link.png");
    std::os::unix::fs::symlink(&target, &link).expect("symlink");
    let fifo = tmp.path().join("pipe.png");
    mkfifo(&fifo);
    let dir = tmp.path().join("folder.png");
    std::fs::create_dir_all(&dir).expect("mkdir");
    for (out, what) in [(&link, "symbolic link"), (&fifo, "not a regular file"), (&dir, "a directory")] {
        let o =
            weft_within(&["render", "materials/standard.toml", "--size", "8", "-o", &s(out)], Duration::from_secs(60));
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(err.contains(what), "{err}");
    }
    assert!(std::fs::symlink_metadata(&link).expect("link").file_type().is_symlink());
    assert_eq!(std::fs::read_to_string(&target).expect("target"), "keep me");
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::symlink_metadata(&fifo).expect("fifo").file_type().is_fifo());
    let names = entries(tmp.path());
    assert_eq!(names.len(), 4, "nothing written beside them: {names:?}");
}

#[test]
fn render_limits_and_damaged_libraries_are_user_errors() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let png = s(&tmp.path().join("x.png"));
    // Past the device's largest buffer: a user error naming the limit, before any work.
    let o = weft(&["render", "materials/standard.toml", "--size", "5793", "-o", &png]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("read-back buffer") && err.contains("largest square image"), "{err}");
    // Non-finite values, for every parameter type.
    for set in ["color=nan,nan,nan,nan", "color=inf,0,0,1", "smoothness=nan", "emission_color=1,inf,0"] {
        let o = weft(&["render", "materials/standard.toml", "--size", "8", "--set", set, "-o", &png]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{set}: {err}");
        assert!(err.contains("not a finite number") || err.contains("outside its range"), "{set}: {err}");
    }
    // A library whose shader file was damaged after the build.
    let lib = tmp.path().join("lib");
    let mats = tiny_materials(tmp.path());
    assert!(weft(&["build", &s(&mats), "-o", &s(&lib), "--targets", "wgsl"]).status.success());
    let mut damaged = 0;
    for (rel, bytes) in snapshot(&lib).into_iter().filter(|(p, _)| p.extension().is_some_and(|x| x == "wgsl")) {
        let text_before = String::from_utf8(bytes).expect("utf-8");
        std::fs::write(lib.join(rel), text_before.replacen("fn ", "fm ", 1)).expect("damage");
        damaged += 1;
    }
    assert!(damaged > 0);
    let o = weft(&["render", "tiny", "--lib", &s(&lib), "--size", "8", "-o", &png]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("is damaged") && err.contains("tiny/") && err.contains(".wgsl"), "{err}");
}

/// `hlsl-direct` needs SPIRV-Cross; without it on PATH the build is a user error that says
/// how to install it, and writes nothing.
#[test]
fn hlsl_direct_without_spirv_cross_is_a_user_error() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tiny_materials(tmp.path());
    let empty = tmp.path().join("no-tools");
    std::fs::create_dir_all(&empty).expect("mkdir");
    let out = tmp.path().join("out");
    let o = weft_cmd(&["build", &s(&mats), "-o", &s(&out), "--targets", "hlsl-direct"])
        .env("PATH", &empty)
        .output()
        .expect("run weft");
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("needs SPIRV-Cross") && err.contains("apt-get install spirv-cross"), "{err}");
    assert!(!out.exists());
}

#[test]
fn optimize_without_spirv_tools_is_a_user_error() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tiny_materials(tmp.path());
    let empty = tmp.path().join("no-tools");
    std::fs::create_dir_all(&empty).expect("mkdir");
    let out = tmp.path().join("out");
    let o = weft_cmd(&["build", &s(&mats), "-o", &s(&out), "--optimize", "performance"])
        .env("PATH", &empty)
        .output()
        .expect("run weft");
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("SPIRV-Tools") && err.contains("apt-get install spirv-tools"), "{err}");
    assert!(!out.exists());
    // With the tools: the SPIR-V is smaller and the manifest says how it was made.
    let plain = tmp.path().join("plain");
    assert!(weft_cmd(&["build", &s(&mats), "-o", &s(&plain)]).status().expect("runs").success());
    assert!(weft_cmd(&["build", &s(&mats), "-o", &s(&out), "--optimize", "size"]).status().expect("runs").success());
    let spv_bytes = |dir: &Path| -> u64 {
        let mut n = 0;
        for e in std::fs::read_dir(dir).expect("lib").flatten().filter(|e| e.path().is_dir()) {
            for f in std::fs::read_dir(e.path()).expect("material").flatten() {
                if f.path().extension().is_some_and(|x| x == "spv") {
                    n += f.metadata().expect("meta").len();
                }
            }
        }
        n
    };
    assert!(spv_bytes(&out) < spv_bytes(&plain), "{} >= {}", spv_bytes(&out), spv_bytes(&plain));
    let manifest = std::fs::read_to_string(out.join("manifest.json")).expect("manifest");
    assert!(manifest.contains("\"optimize\": \"size\""), "{manifest}");
}

/// A module path that is not a regular file (a FIFO, a symbolic-link loop, a dangling link,
/// a directory) is an error at the import that names it, in bounded time: nothing opens a
/// FIFO and waits for a writer.
#[test]
fn module_paths_that_are_not_regular_files_are_errors_at_the_import() {
    let dir = tempfile::tempdir().expect("temp dir");
    let d = dir.path();
    mkfifo(&d.join("pipe.weft"));
    std::os::unix::fs::symlink("loop.weft", d.join("loop.weft")).expect("symlink");
    std::os::unix::fs::symlink("/nonexistent/x.weft", d.join("dangling.weft")).expect("symlink");
    std::fs::create_dir(d.join("folder.weft")).expect("mkdir");
    for (module, kind) in [
        ("pipe", "a FIFO"),
        ("loop", "a symbolic link loop"),
        ("dangling", "a dangling symbolic link"),
        ("folder", "a directory"),
    ] {
        let material = d.join(format!("m_{module}.toml"));
        let toml = format!(
            "[material]\nname = \"m\"\nextends = \"weft:standard\"\n[code]\nsurface = '''\nimport {module}::{{f}};\nfn surface(s: inout Surface) {{}}\n'''\n"
        );
        std::fs::write(&material, toml).expect("write");
        let r = weft_within(&["check", &s(&material)], Duration::from_secs(20));
        let stderr = text(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{module}: {stderr}");
        assert!(stderr.contains(&format!("{module}.weft` is {kind}, not a module file")), "{module}: {stderr}");
        assert!(
            stderr.contains(&format!("m_{module}.toml:6:8")) && stderr.contains("imported here"),
            "{module}: {stderr}"
        );
    }
}
