//! The `weft` binary: commands, exit codes (0 ok, 1 user error, 2 internal error) and
//! atomic output.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn weft(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_weft")).args(args).current_dir(root()).output().expect("run weft")
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

/// `weft ARGS` running in the background, and its stdout line by line.
fn spawn_lines(args: &[&str]) -> (std::process::Child, std::sync::mpsc::Receiver<String>) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    let (tx, rx) = std::sync::mpsc::channel();
    let stdout = child.stdout.take().expect("stdout");
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    (child, rx)
}

/// Every file under `dir` with its bytes, sorted by path.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("readable").flatten() {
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

#[test]
fn check_accepts_the_bundled_materials() {
    let o = weft(&["check", "materials/standard.toml"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("ok"));
}

#[test]
fn check_reports_user_errors_with_exit_code_1() {
    let o = weft(&["check", "tests/fail/unknown_name.toml"]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert!(err.contains("unknown name `colr`"), "{err}");
    assert!(err.contains("tests/fail/unknown_name.toml:8:17"), "file:line:col in {err}");
    assert!(err.contains("did you mean `color`?"));
}

#[test]
fn missing_file_is_a_user_error() {
    let o = weft(&["check", "materials/no_such_material.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("cannot read"));
}

#[test]
fn variants_lists_every_key_and_the_count() {
    let o = weft(&["variants", "materials/standard.toml"]);
    assert!(o.status.success());
    let out = text(&o.stdout);
    assert_eq!(out.lines().filter(|l| l.contains("alpha_mode=")).count(), 64);
    assert!(out.contains("64 variants"), "{out}");
    assert!(out.contains("* alpha_mode=opaque,normal_map=off,metallic_map=off,emission=off,detail=off"));
}

#[test]
fn emit_prints_one_output() {
    let o = weft(&[
        "emit",
        "materials/standard.toml",
        "--variant",
        "normal_map=on",
        "--target",
        "glsl",
        "--stage",
        "fragment",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.starts_with("#version 450 core"));
    assert!(out.contains("normal_map") || out.contains("_group_1_binding_5_fs"), "normal map bound");

    let o = weft(&["emit", "materials/standard.toml", "--target", "glsl"]);
    assert_eq!(o.status.code(), Some(1), "per-stage target without --stage");
    let o = weft(&["emit", "materials/standard.toml", "--variant", "normal_map=maybe"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("has no value `maybe`"));
}

#[test]
fn a_failed_build_leaves_the_previous_output_byte_identical() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tmp.path().join("materials");
    std::fs::create_dir_all(&mats).expect("mkdir");
    std::fs::copy(root().join("materials/standard.toml"), mats.join("standard.toml")).expect("copy");
    let out = tmp.path().join("out");
    let good = weft(&["build", &mats.to_string_lossy(), "-o", &out.to_string_lossy(), "--targets", "wgsl,spirv"]);
    assert!(good.status.success(), "{}", text(&good.stderr));
    assert!(text(&good.stdout).starts_with("weft: 1 materials (0 unchanged), 12 variants"), "{}", text(&good.stdout));
    let before = snapshot(&out);
    assert!(before.len() > 12);

    // A second material that fails to check: the build stops before writing anything.
    std::fs::copy(root().join("tests/fail/type_mismatch.toml"), mats.join("broken.toml")).expect("copy");
    let bad = weft(&["build", &mats.to_string_lossy(), "-o", &out.to_string_lossy()]);
    assert_eq!(bad.status.code(), Some(1));
    assert_eq!(snapshot(&out), before, "output changed after a failed build");
    let leftovers: Vec<_> = std::fs::read_dir(tmp.path()).expect("list").flatten().map(|e| e.file_name()).collect();
    assert_eq!(leftovers.len(), 2, "no temporary directories left behind: {leftovers:?}");
}

#[test]
fn an_incremental_build_recompiles_only_the_touched_material_and_matches_a_full_build() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tmp.path().join("materials");
    std::fs::create_dir_all(&mats).expect("mkdir");
    for m in ["standard", "gauze", "satin"] {
        std::fs::copy(root().join(format!("materials/{m}.toml")), mats.join(format!("{m}.toml"))).expect("copy");
    }
    let out = tmp.path().join("out");
    let (m, o) = (mats.to_string_lossy().to_string(), out.to_string_lossy().to_string());
    let first = weft(&["build", &m, "-o", &o]);
    assert!(first.status.success(), "{}", text(&first.stderr));
    assert!(text(&first.stdout).contains("3 materials (0 unchanged)"), "{}", text(&first.stdout));

    // Nothing changed: nothing compiles, and the output is byte-identical.
    let before = snapshot(&out);
    let again = weft(&["build", &m, "-o", &o]);
    assert!(text(&again.stdout).contains("3 materials (3 unchanged)"), "{}", text(&again.stdout));
    assert!(text(&again.stdout).contains("(0 compiled)"), "{}", text(&again.stdout));
    assert_eq!(snapshot(&out), before);

    // One material edited: only its variants compile.
    let gauze = mats.join("gauze.toml");
    let edited = std::fs::read_to_string(&gauze).expect("read").replace("default = 1.5\n", "default = 1.6\n");
    std::fs::write(&gauze, edited).expect("write");
    let touched = weft(&["build", &m, "-o", &o]);
    assert!(text(&touched.stdout).contains("3 materials (2 unchanged)"), "{}", text(&touched.stdout));
    assert!(text(&touched.stdout).contains("(4 compiled)"), "gauze has 4 variants: {}", text(&touched.stdout));

    // A damaged output file is noticed (its hash no longer matches) and rebuilt.
    let victim = out.join("satin").read_dir().expect("satin dir").flatten().next().expect("a file").path();
    std::fs::write(&victim, b"damaged").expect("write");
    let repaired = weft(&["build", &m, "-o", &o]);
    assert!(text(&repaired.stdout).contains("3 materials (2 unchanged)"), "{}", text(&repaired.stdout));

    // And the result equals a full build from scratch.
    let full = tmp.path().join("full");
    let f = weft(&["build", &m, "-o", &full.to_string_lossy(), "--force"]);
    assert!(f.status.success(), "{}", text(&f.stderr));
    assert_eq!(snapshot(&out), snapshot(&full));
}

/// A build that fails halfway through writing: the largest shader file of the new build
/// exceeds the file-size limit (`ulimit -f`, SIGXFSZ ignored, so the write fails with
/// EFBIG) after smaller files were written. The previous output must be untouched and no
/// temporary directory left behind.
#[test]
fn a_build_that_fails_while_writing_leaves_the_previous_output_byte_identical() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let mats = tmp.path().join("materials");
    std::fs::create_dir_all(&mats).expect("mkdir");
    let standard = mats.join("standard.toml");
    std::fs::copy(root().join("materials/standard.toml"), &standard).expect("copy");
    let out = tmp.path().join("out");
    let (m, o) = (mats.to_string_lossy().to_string(), out.to_string_lossy().to_string());
    assert!(weft(&["build", &m, "-o", &o]).status.success());
    let before = snapshot(&out);
    let mut sizes: Vec<usize> = before.iter().map(|(_, b)| b.len()).collect();
    sizes.sort_unstable();
    let (Some(&biggest), Some(&smallest)) = (sizes.last(), sizes.first()) else { panic!("outputs missing") };
    let limit_kib = biggest / 1024 - 1;
    assert!(smallest < limit_kib * 1024, "some files must be written before one fails");

    // Change the material so that the new build differs, then build under the limit.
    let source = std::fs::read_to_string(&standard).expect("read");
    std::fs::write(&standard, format!("{source}\n[params.extra_gloss]\ntype = \"f32\"\ndefault = 0.5\n"))
        .expect("write");
    let script = format!("trap '' XFSZ; ulimit -f {limit_kib}; exec \"$0\" build \"$1\" -o \"$2\"");
    let failed =
        Command::new("bash").args(["-c", &script, env!("CARGO_BIN_EXE_weft"), &m, &o]).output().expect("run bash");
    let err = text(&failed.stderr);
    assert_eq!(failed.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write") && err.contains("error[E0704]"), "{err}");
    assert_eq!(snapshot(&out), before, "output changed after a build that failed while writing");
    let leftovers: Vec<_> = std::fs::read_dir(tmp.path()).expect("list").flatten().map(|e| e.file_name()).collect();
    assert_eq!(leftovers.len(), 2, "no temporary directories left behind: {leftovers:?}");
}

#[test]
fn unknown_target_is_refused() {
    let o = weft(&["build", "materials", "-o", "/nonexistent/never", "--targets", "dxil"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("unknown target `dxil`"));
}

#[test]
fn render_writes_a_png_and_aovs_as_16_bit() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let out = tmp.path().join("standard.png");
    let o = weft(&[
        "render",
        "materials/standard.toml",
        "--size",
        "48",
        "--set",
        "smoothness=0.9",
        "-o",
        &out.to_string_lossy(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let bytes = std::fs::read(&out).expect("png written");
    assert_eq!(&bytes[1..4], b"PNG");
    // An AOV: 16 bits per channel (IHDR bit depth at byte 24).
    let aov = tmp.path().join("albedo.png");
    let o = weft(&[
        "render",
        "materials/standard.toml",
        "--size",
        "32",
        "--camera",
        "ortho",
        "--aov",
        "albedo",
        "-o",
        &aov.to_string_lossy(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read(&aov).expect("aov")[24], 16);
}

/// `weft render -o NAME.exr` writes linear half floats: an AOV holds its exact value (the
/// albedo of a colour parameter, coverage in alpha), beauty is the radiance before tone
/// mapping (the PNG of the same render is its tone map, pixel for pixel), and `--aov all`
/// writes every AOV as a named layer of one file.
#[cfg(feature = "render")]
#[test]
fn render_writes_linear_openexr() {
    use weft_runtime::texture::{linear_to_srgb, read_exr};
    let tmp = tempfile::tempdir().expect("temp dir");
    let exr = tmp.path().join("all.exr");
    let png = tmp.path().join("beauty.png");
    let common = ["materials/standard.toml", "--camera", "ortho", "--size", "32", "--set", "color=0.25,0.5,0.75,1"];
    let run = |extra: &[&str]| {
        let mut args = vec!["render"];
        args.extend_from_slice(&common);
        args.extend_from_slice(extra);
        let o = weft(&args);
        assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    };
    run(&["--aov", "all", "-o", &exr.to_string_lossy()]);
    run(&["-o", &png.to_string_lossy()]);
    let bytes = std::fs::read(&exr).expect("exr written");
    assert_eq!(bytes[..4], [0x76, 0x2f, 0x31, 0x01], "OpenEXR magic number");
    let layers = read_exr(&exr).expect("reads back");
    let names: Vec<&str> = layers.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["beauty", "alpha", "albedo", "normal"]);
    let layer = |n: &str| &layers.iter().find(|(name, _)| name == n).expect("layer").1;
    let (beauty, alpha, albedo) = (layer("beauty"), layer("alpha"), layer("albedo"));
    assert_eq!((beauty.width, beauty.height), (32, 32));
    // The sphere covers the centre, not the corner.
    let centre = albedo.pixel(16, 16);
    for (got, want) in centre.iter().zip([0.25, 0.5, 0.75, 1.0]) {
        assert!((got - want).abs() < 2e-3, "albedo at the centre: {centre:?}");
    }
    assert_eq!(alpha.pixel(16, 16)[0], 1.0);
    assert_eq!(alpha.pixel(0, 0), [0.0; 4], "the background is empty");
    // Beauty is linear radiance: its tone map, as `weft render` writes a PNG, is the PNG.
    let tone_mapped = weft_runtime::tone_map(beauty);
    let decoder = png::Decoder::new(std::io::Cursor::new(std::fs::read(&png).expect("png written")));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    reader.next_frame(&mut buf).expect("png pixels");
    let mut worst = 0f32;
    for (i, p) in tone_mapped.rgba.iter().enumerate() {
        for c in 0..3 {
            let straight = if p[3] > 0.0 && p[3] < 1.0 { (p[c] / p[3]).min(1.0) } else { p[c] };
            worst = worst.max((linear_to_srgb(straight) * 255.0 - f32::from(buf[i * 4 + c])).abs());
        }
    }
    assert!(worst <= 1.0, "the PNG is the EXR's beauty tone-mapped (largest difference {worst} of 255)");
    let untouched = beauty.rgba.iter().zip(&tone_mapped.rgba).any(|(a, b)| (a[0] - b[0]).abs() > 0.01);
    assert!(untouched, "the EXR holds radiance before tone mapping");
    // `all` needs an EXR.
    let o = weft(&["render", "materials/standard.toml", "--aov", "all", "-o", &png.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("-o NAME.exr"), "{}", text(&o.stderr));
}

#[test]
fn render_lights_with_an_hdr_environment_file() {
    use weft_runtime::texture::read_exr;
    let tmp = tempfile::tempdir().expect("temp dir");
    // A mirror sphere: the studio's dark walls and bright soft box against the sky's blue.
    let mirror = ["--camera", "ortho", "--size", "32", "--set", "metallic=1", "--set", "smoothness=1"];
    let render = |extra: &[&str], out: &Path| {
        let mut args = vec!["render", "materials/standard.toml"];
        args.extend_from_slice(&mirror);
        args.extend_from_slice(extra);
        let o_str = out.to_string_lossy().to_string();
        args.extend_from_slice(&["-o", &o_str]);
        let o = weft(&args);
        assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
        read_exr(out).expect("exr").remove(0).1
    };
    let studio = render(&["--environment", "examples/environments/studio.hdr"], &tmp.path().join("studio.exr"));
    let sky = render(&[], &tmp.path().join("sky.exr"));
    // Low on the sphere the mirror shows the floor: the studio's is grey, the sky's ground warm.
    let (s, k) = (studio.pixel(16, 27), sky.pixel(16, 27));
    assert!((s[0] - s[2]).abs() < 0.02 && k[0] > k[2] + 0.01, "studio {s:?}, sky {k:?}");
    assert!(studio.pixel(16, 10)[1] > 3.0 * sky.pixel(16, 10)[1], "the soft box is brighter than the sky");
    // A file that is no map: exit 1 with its name, and nothing written.
    let bad = tmp.path().join("notes.hdr");
    std::fs::write(&bad, "just text").expect("write");
    let out = tmp.path().join("never.png");
    let o = weft(&[
        "render",
        "materials/standard.toml",
        "--environment",
        &bad.to_string_lossy(),
        "-o",
        &out.to_string_lossy(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("notes.hdr"), "{}", text(&o.stderr));
    assert!(!out.exists());
}

/// `-o` naming one of the render's inputs (directly, through a link or a hard link) is refused
/// with exit 1 and the input left as it was.
#[test]
fn render_refuses_to_overwrite_its_inputs() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let material = tmp.path().join("mine.toml");
    std::fs::copy(root().join("materials/standard.toml"), &material).expect("copy");
    let map = tmp.path().join("studio.hdr");
    std::fs::copy(root().join("examples/environments/studio.hdr"), &map).expect("copy");
    let hard = tmp.path().join("hard.hdr");
    std::fs::hard_link(&map, &hard).expect("hard link");
    let (m, e, h) =
        (material.to_string_lossy().to_string(), map.to_string_lossy().to_string(), hard.to_string_lossy().to_string());
    let before = (std::fs::read(&material).expect("read"), std::fs::read(&map).expect("read"));
    for (args, what) in [
        (vec!["render", &m, "-o", &m], "the material"),
        (vec!["render", &m, "--environment", &e, "-o", &e], "the environment map"),
        (vec!["render", &m, "--environment", &e, "-o", &h], "the environment map"),
    ] {
        let o = weft(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        assert!(text(&o.stderr).contains(what), "{args:?}: {}", text(&o.stderr));
    }
    assert_eq!(
        before,
        (std::fs::read(&material).expect("read"), std::fs::read(&map).expect("read")),
        "inputs untouched"
    );
}

#[test]
fn render_refuses_bad_arguments_with_exit_code_1() {
    let out = std::env::temp_dir().join("weft-never.png");
    for args in [
        vec!["render", "materials/standard.toml", "--mesh", "teapot", "-o"],
        vec!["render", "materials/standard.toml", "--set", "smoothness=3", "-o"],
        vec!["render", "materials/standard.toml", "--feature", "alpha_mode=glass", "-o"],
        vec!["render", "materials/standard.toml", "--size", "0", "-o"],
        vec!["render", "no_such_material", "--lib", "shaders-out", "-o"],
    ] {
        let mut a = args.clone();
        let p = out.to_string_lossy().to_string();
        a.push(&p);
        let o = weft(&a);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", text(&o.stderr));
        assert!(!text(&o.stderr).is_empty());
    }
}

/// `weft build --variants-from`: bad usage lists are user errors (exit 1) that write nothing;
/// a good one builds exactly its variants and names those that no longer exist.
#[test]
fn variants_from_a_usage_list() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let out = tmp.path().join("out");
    let o = out.to_string_lossy().to_string();
    let list = |name: &str, text: &str| {
        let p = tmp.path().join(name);
        std::fs::write(&p, text).expect("write");
        p.to_string_lossy().to_string()
    };
    let usage = |variants: &str| format!(r#"{{"format": "weft-usage", "version": 1, "variants": [{variants}]}}"#);
    let cases = [
        (list("not-json.json", "{\"format\": \"weft-usage\", "), "is not a usage list"),
        (list("other.json", r#"{"format": "weft-usage", "version": 9, "variants": []}"#), "version 9"),
        (list("unknown.json", &usage(r#"{"material": "lazer", "key": "default"}"#)), "did you mean `laser`"),
        (list("malformed.json", &usage(r#"{"material": "laser", "key": "control custom"}"#)), "is not a variant key"),
    ];
    for (file, expected) in &cases {
        let r = weft(&["build", "materials", "-o", &o, "--variants-from", file]);
        assert_eq!(r.status.code(), Some(1), "{file}: {}", text(&r.stderr));
        assert!(text(&r.stderr).contains(expected), "{file}: {}", text(&r.stderr));
        assert!(!out.exists(), "{file}: a failed build wrote {}", out.display());
    }
    #[cfg(unix)]
    {
        let fifo = tmp.path().join("fifo.json");
        assert!(Command::new("mkfifo").arg(&fifo).status().expect("mkfifo").success());
        let r = weft(&["build", "materials", "-o", &o, "--variants-from", &fifo.to_string_lossy()]);
        assert_eq!(r.status.code(), Some(1));
        assert!(text(&r.stderr).contains("is a FIFO"), "{}", text(&r.stderr));
    }
    let good = list(
        "good.json",
        &usage(
            r#"{"material": "laser", "key": "control=custom,curve=sin"}, {"material": "laser", "key": "curve=tan"}, {"material": "satin", "key": "default"}"#,
        ),
    );
    let r = weft(&["build", "materials", "-o", &o, "--variants-from", &good]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let stdout = text(&r.stdout);
    assert!(stdout.contains("2 variants") && stdout.contains("`curve=tan` no longer exists"), "{stdout}");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).expect("manifest")).expect("JSON");
    let keys = |name: &str| -> Vec<String> {
        manifest["materials"]
            .as_array()
            .expect("materials")
            .iter()
            .filter(|m| m["name"] == name)
            .flat_map(|m| {
                m["variants"].as_array().expect("variants").iter().map(|v| v["key"].as_str().unwrap_or("").to_string())
            })
            .collect()
    };
    assert_eq!(keys("laser").len(), 1);
    assert!(keys("laser")[0].contains("control=custom") && keys("laser")[0].contains("curve=sin"));
    assert_eq!(keys("satin").len(), 1);
    assert!(keys("standard").is_empty());
    assert_eq!(manifest["build"]["selected"], true);
}

/// `weft build --shard I/N` on N "machines", then `weft merge`: the same library as one
/// build, byte for byte (manifest and every shader file), for the default set and for the
/// Standard shader's whole space. Wrong specs and wrong sets of shards are errors.
#[test]
fn shards_merge_into_the_one_machine_build() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let p = |name: &str| tmp.path().join(name).to_string_lossy().to_string();
    let without_cache = |dir: &str| -> Vec<(PathBuf, Vec<u8>)> {
        snapshot(Path::new(dir)).into_iter().filter(|(f, _)| !f.ends_with(".weft-fingerprints.json")).collect()
    };
    let std_dir = tmp.path().join("std");
    std::fs::create_dir_all(&std_dir).expect("mkdir");
    std::fs::copy(root().join("materials/standard.toml"), std_dir.join("standard.toml")).expect("copy");
    let std_dir = std_dir.to_string_lossy().to_string();
    for (name, dir, extra, n) in
        [("default", "materials", &[][..], 3), ("standard-all", std_dir.as_str(), &["--all-variants"][..], 4)]
    {
        let single = p(&format!("{name}-single"));
        let mut args = vec!["build", dir, "-o", &single];
        args.extend(extra);
        let r = weft(&args);
        assert!(r.status.success(), "{}", text(&r.stderr));
        let shards: Vec<String> = (1..=n).map(|i| p(&format!("{name}-shard{i}"))).collect();
        for (i, out) in shards.iter().enumerate() {
            let spec = format!("{}/{n}", i + 1);
            let mut args = vec!["build", dir, "-o", out, "--shard", &spec];
            args.extend(extra);
            let r = weft(&args);
            assert!(r.status.success(), "{}", text(&r.stderr));
        }
        let merged = p(&format!("{name}-merged"));
        // Shards in any order.
        let mut args = vec!["merge", merged.as_str()];
        args.extend(shards.iter().rev().map(String::as_str));
        let r = weft(&args);
        assert!(r.status.success(), "{}", text(&r.stderr));
        let (a, b) = (without_cache(&single), without_cache(&merged));
        assert!(a.len() > 10 && a.len() == b.len(), "{} files against {}", a.len(), b.len());
        for ((pa, ba), (pb, bb)) in a.iter().zip(&b) {
            assert_eq!(pa.strip_prefix(&single).ok(), pb.strip_prefix(&merged).ok());
            assert!(ba == bb, "{} differs from the one-machine build", pb.display());
        }
        // A shard says which part of which build it is.
        let part: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(Path::new(&shards[0]).join("manifest.json")).expect("manifest"),
        )
        .expect("JSON");
        assert_eq!(part["build"]["shard"]["count"], n);
    }
    // Bad specs.
    for spec in ["3/2", "0/0", "1/0", "a/b", "2"] {
        let r = weft(&["build", "materials", "-o", &p("bad"), "--shard", spec]);
        assert_eq!(r.status.code(), Some(1), "{spec}");
        assert!(text(&r.stderr).contains("is not I/N"), "{spec}: {}", text(&r.stderr));
    }
    // Wrong sets of shards: nothing is written.
    let s = |i: usize| p(&format!("default-shard{i}"));
    let other = p("other-shard1");
    let r = weft(&["build", "materials", "-o", &other, "--shard", "1/3", "--all-variants"]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let out = p("never");
    for (shards, expected) in [
        (vec![s(1), s(2)], "missing"),
        (vec![s(1), s(1), s(2), s(3)], "are both shard 1/3"),
        (vec![other.clone(), s(2), s(3)], "shards of different builds"),
        (vec![p("default-single"), s(2), s(3)], "is not a shard"),
    ] {
        let mut args = vec!["merge", out.as_str()];
        args.extend(shards.iter().map(String::as_str));
        let r = weft(&args);
        assert_eq!(r.status.code(), Some(1), "{shards:?}");
        assert!(text(&r.stderr).contains(expected), "{shards:?}: {}", text(&r.stderr));
        assert!(!Path::new(&out).exists());
    }
    let r = weft(&["merge", &s(1), &s(1), &s(2), &s(3)]);
    assert_eq!(r.status.code(), Some(1));
    assert!(text(&r.stderr).contains("shard"), "{}", text(&r.stderr));
}

/// `weft info`: what a library holds, in text and JSON, agreeing with the manifest; one file
/// printed byte for byte; clear errors for what is no library.
#[test]
fn info_describes_a_library() {
    let lib = root().join("shaders-out");
    let l = lib.to_string_lossy().to_string();
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(lib.join("manifest.json")).expect("manifest")).expect("JSON");
    let r = weft(&["info", &l]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    for m in manifest["materials"].as_array().expect("materials") {
        let n = m["variants"].as_array().expect("variants").len();
        assert!(
            text(&r.stdout).contains(&format!(
                "material {} ({}.toml): {n} variants",
                m["name"].as_str().unwrap_or(""),
                m["name"].as_str().unwrap_or("")
            )),
            "{}",
            text(&r.stdout)
        );
    }
    // One material in detail, as JSON: offsets, bindings and variants are the manifest's.
    let r = weft(&["info", &l, "laser", "--json"]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let info: serde_json::Value = serde_json::from_slice(&r.stdout).expect("JSON");
    let laser =
        manifest["materials"].as_array().expect("materials").iter().find(|m| m["name"] == "laser").expect("laser");
    let ours = &info["materials"][0];
    assert_eq!(ours["name"], "laser");
    for (a, b) in ours["params"].as_array().expect("params").iter().zip(laser["params"].as_array().expect("params")) {
        assert_eq!((&a["name"], &a["offset"], &a["range"]), (&b["name"], &b["offset"], &b["range"]));
    }
    for (a, b) in
        ours["textures"].as_array().expect("textures").iter().zip(laser["textures"].as_array().expect("textures"))
    {
        assert_eq!((&a["name"], &a["binding"], &a["unit"]), (&b["name"], &b["binding"], &b["unit"]));
    }
    assert_eq!(
        ours["variants"].as_array().expect("variants").len(),
        laser["variants"].as_array().expect("variants").len()
    );
    let bytes: u64 = ours["bytes"].as_object().expect("bytes").values().filter_map(|v| v.as_u64()).sum();
    assert!(bytes > 100_000, "{bytes}");
    // --print: the default variant's files, byte for byte; a partial key selects a variant.
    let v0 = &laser["variants"][0];
    let file = |i: &serde_json::Value| {
        lib.join("laser").join(laser["files"][i.as_u64().expect("index") as usize].as_str().expect("name"))
    };
    let r = weft(&[
        "info",
        &l,
        "--print",
        "laser",
        "--variant",
        v0["key"].as_str().expect("key"),
        "--target",
        "glsl-es",
        "--stage",
        "fragment",
    ]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert_eq!(r.stdout, std::fs::read(file(&v0["files"]["glsl-es"][1])).expect("file"));
    let r = weft(&["info", &l, "--print", "laser"]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert!(text(&r.stdout).contains("fn fs_main"), "WGSL of the default variant");
    // Errors, exit 1.
    let tmp = tempfile::tempdir().expect("tmp");
    let old = tmp.path().join("old");
    std::fs::create_dir_all(&old).expect("mkdir");
    std::fs::write(old.join("manifest.json"), r#"{"format_version": 1, "materials": []}"#).expect("write");
    for (args, expected) in [
        (vec!["info", "materials"], "is not a weft library"),
        (vec!["info", &old.to_string_lossy()], "manifest format 1"),
        (vec!["info", &l, "lazer"], "did you mean `laser`"),
        (vec!["info", &l, "--print", "laser", "--variant", "control=velvet"], "has no value `velvet`"),
        (vec!["info", &l, "--print", "laser", "--variant", "contrl=custom"], "did you mean `control`"),
        (vec!["info", &l, "--print", "laser", "--target", "dxil"], "no target `dxil`"),
        (vec!["info", &l, "--print", "laser", "--target", "glsl"], "--stage vertex"),
    ] {
        let r = weft(&args);
        assert_eq!(r.status.code(), Some(1), "{args:?}");
        assert!(text(&r.stderr).contains(expected), "{args:?}: {}", text(&r.stderr));
    }
}

/// Progress: nothing on stderr when it is not a terminal (CI logs stay clean); a bar of
/// variants when asked for (a terminal, or WEFT_PROGRESS=always).
#[test]
fn a_build_shows_progress_only_where_it_helps() {
    let tmp = tempfile::tempdir().expect("tmp");
    let out = tmp.path().join("out").to_string_lossy().to_string();
    let quiet = weft(&["build", "materials", "-o", &out, "--targets", "wgsl"]);
    assert!(quiet.status.success());
    assert!(quiet.stderr.is_empty(), "stderr: {}", text(&quiet.stderr));
    let shown = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["build", "materials", "-o", &out, "--targets", "wgsl", "--force"])
        .current_dir(root())
        .env("WEFT_PROGRESS", "always")
        .output()
        .expect("run weft");
    assert!(shown.status.success());
    // The bar counts every variant the build writes (the manifest's count).
    let manifest: serde_json::Value =
        serde_json::from_slice(&std::fs::read(tmp.path().join("out/manifest.json")).expect("manifest")).expect("json");
    let variants: usize = manifest["materials"]
        .as_array()
        .expect("materials")
        .iter()
        .map(|m| m["variants"].as_array().map_or(0, Vec::len))
        .sum();
    assert!(variants > 60, "{variants} variants");
    let expected = format!("/{variants} variants");
    assert!(text(&shown.stderr).contains(&expected), "expected {expected}; stderr: {}", text(&shown.stderr));
}

/// `weft build --watch`: rebuilds when a material changes (incrementally: only it), keeps
/// the last good output on an error, and ends cleanly on Ctrl-C.
#[cfg(unix)]
#[test]
fn build_watch_rebuilds_on_change_and_stops_on_ctrl_c() {
    let tmp = tempfile::tempdir().expect("tmp");
    let mats = tmp.path().join("materials");
    std::fs::create_dir_all(&mats).expect("mkdir");
    for m in ["standard", "satin"] {
        std::fs::copy(root().join(format!("materials/{m}.toml")), mats.join(format!("{m}.toml"))).expect("copy");
    }
    let out = tmp.path().join("out");
    let (mut child, rx) =
        spawn_lines(&["build", &mats.to_string_lossy(), "-o", &out.to_string_lossy(), "--targets", "wgsl", "--watch"]);
    let mut seen = String::new();
    let mut wait_for = |needle: &str| {
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
        while std::time::Instant::now() < deadline {
            if let Ok(line) = rx.recv_timeout(std::time::Duration::from_millis(200)) {
                seen.push_str(&line);
                seen.push('\n');
                if line.contains(needle) {
                    return line;
                }
            }
        }
        panic!("no `{needle}` in:\n{seen}");
    };
    wait_for("watching");
    assert!(out.join("manifest.json").is_file());
    // An edit: only satin recompiles.
    let satin = mats.join("satin.toml");
    let original = std::fs::read_to_string(&satin).expect("read");
    std::fs::write(&satin, format!("{original}\n# an edit\n")).expect("write");
    let line = wait_for("materials (");
    assert!(line.contains("(1 unchanged)"), "{line}");
    let good = std::fs::read(out.join("manifest.json")).expect("manifest");
    // A broken edit: the output stays as it was.
    std::fs::write(&satin, original.replace("[code]", "[code]\nbroken = '''fn ( '''\n")).expect("write");
    wait_for("build failed; the last good output is unchanged");
    assert_eq!(std::fs::read(out.join("manifest.json")).expect("manifest"), good);
    // Fixed again: rebuilt.
    std::fs::write(&satin, &original).expect("write");
    wait_for("materials (");
    // Ctrl-C: a clean exit.
    let pid = child.id().to_string();
    assert!(Command::new("kill").args(["-INT", &pid]).status().expect("kill").success());
    wait_for("stopped");
    let status = child.wait().expect("wait");
    assert!(status.success(), "{status:?}");
}

/// `weft check --watch`: checks again on each change and reports errors without exiting.
#[cfg(unix)]
#[test]
fn check_watch_reports_each_change() {
    let tmp = tempfile::tempdir().expect("tmp");
    let file = tmp.path().join("standard.toml");
    std::fs::copy(root().join("materials/standard.toml"), &file).expect("copy");
    let (mut child, rx) = spawn_lines(&["check", &file.to_string_lossy(), "--watch"]);
    let wait_for = |needle: &str| {
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
        while std::time::Instant::now() < deadline {
            if let Ok(line) = rx.recv_timeout(std::time::Duration::from_millis(200)) {
                if line.contains(needle) {
                    return;
                }
            }
        }
        panic!("no `{needle}`");
    };
    wait_for("1 file(s) ok");
    wait_for("watching");
    std::fs::write(&file, "[material]\nname = 3\n").expect("write");
    wait_for("check failed");
    std::fs::copy(root().join("materials/standard.toml"), &file).expect("copy");
    wait_for("1 file(s) ok");
    assert!(Command::new("kill").args(["-INT", &child.id().to_string()]).status().expect("kill").success());
    wait_for("stopped");
    assert!(child.wait().expect("wait").success());
}

/// `--message-format json`: problems outside material files carry their stable codes too, and
/// every stderr line is one JSON object (docs/diagnostics.md); the human form shows the code.
#[test]
fn diagnostics_outside_material_files_have_stable_codes_in_both_formats() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let t = |name: &str| tmp.path().join(name).to_string_lossy().to_string();
    std::fs::create_dir(tmp.path().join("empty")).expect("mkdir");
    std::fs::create_dir(tmp.path().join("twins")).expect("mkdir");
    for f in ["a.toml", "b.toml"] {
        let twin = "[material]\nname = \"twin\"\nextends = \"weft:standard\"\n";
        std::fs::write(tmp.path().join("twins").join(f), twin).expect("write");
    }
    let usage = |name: &str, text: &str| {
        std::fs::write(tmp.path().join(name), text).expect("write");
        t(name)
    };
    let bad_version = usage("v9.json", r#"{"format": "weft-usage", "version": 9, "variants": []}"#);
    let unknown = usage(
        "unknown.json",
        r#"{"format": "weft-usage", "version": 1, "variants": [{"material": "lazer", "key": "default"}]}"#,
    );
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["check".into(), "no/such/material.toml".into()], "E0001"),
        (vec!["build".into(), t("empty"), "-o".into(), t("out")], "E0701"),
        (vec!["build".into(), t("twins"), "-o".into(), t("out")], "E0702"),
        (vec!["build".into(), "materials".into(), "-o".into(), "materials".into()], "E0703"),
        (vec!["info".into(), t("empty")], "E0705"),
        (vec!["info".into(), "shaders-out".into(), "--print".into(), "corduroy".into()], "E0707"),
        (vec!["build".into(), "materials".into(), "-o".into(), t("out"), "--targets".into(), "dxil".into()], "E0901"),
        (vec!["check".into(), "--no-such-flag".into(), "materials/satin.toml".into()], "E0901"),
        (vec!["emit".into(), "materials/laser.toml".into(), "--variant".into(), "curve sin".into()], "E0604"),
        (
            vec!["build".into(), "materials".into(), "-o".into(), t("out"), "--variants-from".into(), bad_version],
            "E0605",
        ),
        (vec!["build".into(), "materials".into(), "-o".into(), t("out"), "--variants-from".into(), unknown], "E0606"),
        (vec!["merge".into(), t("merged"), "shaders-out".into()], "E0706"),
        #[cfg(feature = "render")]
        (
            vec![
                "render".into(),
                "materials/standard.toml".into(),
                "--set".into(),
                "no_such_param=1".into(),
                "-o".into(),
                t("never.png"),
            ],
            "E0902",
        ),
    ];
    for (args, code) in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let human = weft(&args);
        assert_eq!(human.status.code(), Some(1), "{args:?}: {}", text(&human.stderr));
        assert!(text(&human.stderr).contains(&format!("error[{code}]")), "{args:?}: {}", text(&human.stderr));
        let mut json_args = vec!["--message-format", "json"];
        json_args.extend(&args);
        // Mesa writes to stderr without a runtime directory; give it one.
        let json = Command::new(env!("CARGO_BIN_EXE_weft"))
            .args(&json_args)
            .current_dir(root())
            .env("XDG_RUNTIME_DIR", tmp.path())
            .output()
            .expect("run weft");
        assert_eq!(json.status.code(), Some(1), "{args:?}");
        let stderr = text(&json.stderr);
        let lines: Vec<&str> = stderr.lines().collect();
        assert!(!lines.is_empty(), "{args:?}: no diagnostics");
        for line in &lines {
            let d: serde_json::Value = serde_json::from_str(line)
                .unwrap_or_else(|e| panic!("{args:?}: not one JSON object per line ({e}): {line}"));
            assert_eq!(d["severity"], "error", "{line}");
            assert!(d["rendered"]
                .as_str()
                .is_some_and(|r| r.contains(&format!("error[{}]", d["code"].as_str().unwrap_or("?")))));
        }
        let first: serde_json::Value = serde_json::from_str(lines[0]).expect("JSON");
        assert_eq!(first["code"], *code, "{args:?}: {stderr}");
    }

    // A material error in JSON: the place of the caret, 1-based.
    let o = weft(&["check", "--message-format=json", "tests/fail/unknown_name.toml"]);
    assert_eq!(o.status.code(), Some(1));
    let d: serde_json::Value = serde_json::from_str(text(&o.stderr).lines().next().expect("a line")).expect("JSON");
    assert_eq!(d["code"], "E0301");
    assert_eq!(d["file"], "tests/fail/unknown_name.toml");
    assert_eq!((d["start"]["line"].as_u64(), d["start"]["column"].as_u64()), (Some(8), Some(17)));
    assert_eq!(d["help"][0], "did you mean `color`?");

    // hlsl-direct without SPIRV-Cross on PATH: the tool's failure, with its code.
    let o = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["--message-format", "json", "build", "materials", "-o", &t("out"), "--targets", "hlsl-direct"])
        .current_dir(root())
        .env("PATH", tmp.path())
        .output()
        .expect("run weft");
    assert_eq!(o.status.code(), Some(1), "{}", text(&o.stderr));
    let d: serde_json::Value = serde_json::from_str(text(&o.stderr).lines().next().expect("a line")).expect("JSON");
    assert_eq!(d["code"], "E0802", "{}", text(&o.stderr));
    assert!(!tmp.path().join("out").exists(), "failed builds write nothing");

    // A build that fails in JSON mode prints no progress bar, even when asked for one.
    let o = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["build", "--message-format", "json", &t("twins"), "-o", &t("out")])
        .current_dir(root())
        .env("WEFT_PROGRESS", "always")
        .output()
        .expect("run weft");
    for line in text(&o.stderr).lines() {
        assert!(line.starts_with('{'), "only JSON on stderr: {line}");
    }
}

/// `weft emit --target specialized`: the variant's program after specialisation, where the
/// static features are folded (what a variant really computes, before any back end).
#[test]
fn emit_prints_the_specialised_program_of_a_variant() {
    let text_of = |variant: &str| {
        let o = weft(&["emit", "materials/laser.toml", "--target", "specialized", "--variant", variant]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        text(&o.stdout)
    };
    let custom = text_of("control=custom,curve=sin");
    let ring = text_of("control=hue_ring,curve=cos");
    assert!(custom.contains("fn fragment_main(") && custom.contains("fn vertex_main("), "{custom}");
    assert_ne!(custom, ring, "different static features, different programs");
    assert!(!custom.contains("feature.control") && !custom.contains("feature.curve"), "static tests are folded");
}

/// A static feature value that changes no shader is a warning (E0607) naming the feature,
/// the variants where it happens and the exclusion to write; the build still succeeds.
#[test]
fn a_feature_value_that_changes_nothing_is_a_warning() {
    let tmp = tempfile::tempdir().expect("tmp");
    let src = tmp.path().join("src");
    std::fs::create_dir_all(&src).expect("mkdir");
    std::fs::write(
        src.join("idle.toml"),
        r#"[material]
name = "idle"
extends = "weft:standard"

[features.sparkle]
values = [false, true]

[features.tint]
values = [false, true]

[variants]
build = ["sparkle,tint"]

[code]
surface = '''
fn surface(s: inout Surface) {
    if feature.tint {
        s.albedo = s.albedo * vec3<f32>(1.0, 0.5, 0.5);
    }
    if feature.sparkle && feature.tint {
        s.albedo = s.albedo * 2.0;
    }
}
'''
"#,
    )
    .expect("write");
    let out = tmp.path().join("out");
    let o = weft(&["build", &src.to_string_lossy(), "-o", &out.to_string_lossy()]);
    let stderr = text(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("warning[E0607]: `sparkle = on` gives the same shaders as `sparkle = off`"), "{stderr}");
    assert!(stderr.contains("in the variants default"), "{stderr}");
    // Where tint is on, sparkle matters: that combination is not listed.
    assert!(!stderr.contains("tint=on;") && !stderr.contains("variants tint=on"), "{stderr}");
    assert!(!stderr.contains("`tint = on` gives"), "tint changes the program: {stderr}");
    assert!(out.join("manifest.json").is_file());
}

/// A texture sampled only into a value nothing reads (here: an argument the helper ignores
/// when `plain` is on) is a warning (E0608) naming the texture and the variants.
#[test]
fn a_texture_sampled_into_nothing_is_a_warning() {
    let tmp = tempfile::tempdir().expect("tmp");
    let src = tmp.path().join("src");
    std::fs::create_dir_all(&src).expect("mkdir");
    std::fs::write(
        src.join("deadtex.toml"),
        r#"[material]
name = "deadtex"
extends = "weft:standard"

[textures.mask]
color = "linear"

[features.plain]
values = [false, true]

[variants]
build = ["plain"]

[code]
surface = '''
fn tint_by(c: vec3<f32>, m: f32) -> vec3<f32> {
    if feature.plain {
        return c;
    }
    return c * m;
}

fn surface(s: inout Surface) {
    let m = sample(mask, s.uv).r;
    s.albedo = tint_by(s.albedo, m);
}
'''
"#,
    )
    .expect("write");
    let out = tmp.path().join("out");
    let o = weft(&["build", &src.to_string_lossy(), "-o", &out.to_string_lossy()]);
    let stderr = text(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("warning[E0608]: texture `mask` is sampled only into values nothing reads"), "{stderr}");
    assert!(stderr.contains("in the variants plain=on (other features"), "{stderr}");
    // Where the helper reads it (plain = off), nothing is reported.
    assert!(!stderr.contains("plain=off"), "{stderr}");
}

/// A Unix tool: a closed stdout ends a command quietly with SIGPIPE's status (as `ls | head`),
/// not with a panic or an error message.
#[cfg(unix)]
#[test]
fn a_closed_stdout_ends_a_command_quietly() {
    use std::io::Read;
    use std::os::unix::process::ExitStatusExt;
    for args in [&["variants", "materials/laser.toml"][..], &["info", "shaders-out", "--json"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_weft"))
            .args(args)
            .current_dir(root())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("spawn");
        let mut first = [0u8; 16];
        child.stdout.take().expect("stdout").read_exact(&mut first).expect("some output");
        // The pipe is closed here (the reader is dropped), as `head` does.
        let out = child.wait_with_output().expect("wait");
        assert_eq!(out.status.signal(), Some(libc::SIGPIPE), "{args:?}: {:?}", out.status);
        assert!(out.stderr.is_empty(), "{args:?}: {}", text(&out.stderr));
    }
}

/// Help is help: bare `weft` prints it on stdout with status 0; every argument of build and
/// check has a line of help.
#[test]
fn help_is_printed_as_help_and_describes_every_argument() {
    let o = weft(&[]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("Usage: weft"), "{}", text(&o.stdout));
    assert!(o.stderr.is_empty(), "{}", text(&o.stderr));
    let build = text(&weft(&["build", "--help"]).stdout);
    for line in ["[DIR]  The folder of material files", "-o, --out <OUT>"] {
        assert!(build.contains(line), "build --help lacks `{line}`:\n{build}");
    }
    assert!(build.contains("The output folder"), "{build}");
    let check = text(&weft(&["check", "--help"]).stdout);
    assert!(check.contains("<FILES>...  Material files"), "{check}");
}

/// Paths that do not exist say so; an image name weft cannot write is refused, not written
/// as a PNG; a render without XDG_RUNTIME_DIR prints no driver noise.
#[test]
fn missing_paths_unknown_image_formats_and_a_quiet_driver() {
    let o = weft(&["info", "no/such/library"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("`no/such/library` does not exist"), "{}", text(&o.stderr));
    let tmp = tempfile::tempdir().expect("tmp");
    let jpg = tmp.path().join("x.jpg");
    let o = weft(&["render", "standard", "--size", "16", "-o", &jpg.to_string_lossy()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("writes `.png` (tone-mapped sRGB) or `.exr` (linear)"), "{}", text(&o.stderr));
    assert!(!jpg.exists(), "nothing is written");
    let png = tmp.path().join("x.png");
    let o = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["render", "standard", "--size", "16", "-o", &png.to_string_lossy()])
        .current_dir(root())
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .expect("run weft");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(!text(&o.stderr).contains("XDG_RUNTIME_DIR"), "{}", text(&o.stderr));
}

/// The albedo AOV (16-bit linear) of the ortho sphere's centre pixel, rendered with `args`.
#[cfg(feature = "render")]
fn centre_albedo(dir: &Path, args: &[&str]) -> Result<[f32; 3], String> {
    let out = dir.join("albedo.png");
    let mut all = vec!["render", "materials/standard.toml", "--camera", "ortho", "--aov", "albedo", "--size", "9"];
    all.extend_from_slice(args);
    let out_s = out.to_string_lossy().to_string();
    all.extend(["-o", &out_s]);
    let o = weft(&all);
    if !o.status.success() {
        return Err(text(&o.stderr));
    }
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&out).expect("open")));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png data");
    // Pixel (4, 4): RGBA, 16 bits per channel.
    let px = 4 * info.line_size + 4 * 8;
    let channel = |c: usize| u16::from_be_bytes([buf[px + 2 * c], buf[px + 2 * c + 1]]) as f32 / 65535.0;
    Ok([channel(0), channel(1), channel(2)])
}

/// Colours on the command line are linear numbers, or sRGB written `#rrggbb` or
/// `srgb(r, g, b)`, converted to linear (0x80 is 0.2159); a malformed one is a user error
/// that says how to write it.
#[cfg(feature = "render")]
#[test]
fn render_takes_srgb_colour_text_and_converts_it_to_linear() {
    let tmp = tempfile::tempdir().expect("tmp");
    let hex = centre_albedo(tmp.path(), &["--set", "color=#804020"]).expect("hex renders");
    let function = centre_albedo(tmp.path(), &["--set", "color=srgb(0.50196, 0.25098, 0.12549)"]).expect("srgb()");
    let linear = centre_albedo(tmp.path(), &["--set", "color=0.2158605,0.0512695,0.0144438"]).expect("numbers");
    for c in 0..3 {
        assert!((hex[c] - linear[c]).abs() < 1e-3, "#804020 is linear {linear:?}, got {hex:?}");
        assert!((function[c] - linear[c]).abs() < 1e-3, "srgb() is linear {linear:?}, got {function:?}");
    }
    assert!((hex[0] - 0.2159).abs() < 2e-3, "not the sRGB value 0.502 itself: {hex:?}");
    let bad = centre_albedo(tmp.path(), &["--set", "color=#80402"]).expect_err("a 5-digit hex colour");
    assert!(bad.contains("write #rrggbb or #rrggbbaa"), "{bad}");
}

/// `--backdrop` draws the checker behind the subject (the background is otherwise clear,
/// alpha 0), from a `.toml` compiled in memory and from a library alike.
#[cfg(feature = "render")]
#[test]
fn render_backdrop_fills_the_background_with_the_checker() {
    let tmp = tempfile::tempdir().expect("tmp");
    let corner_alpha = |material: &str, backdrop: bool| {
        let out = tmp.path().join("alpha.png");
        let out_s = out.to_string_lossy().to_string();
        let mut args = vec!["render", material, "--aov", "alpha", "--size", "24", "-o", &out_s];
        if backdrop {
            args.push("--backdrop");
        }
        let o = weft(&args);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&out).expect("open")));
        let mut reader = decoder.read_info().expect("png header");
        let mut buf = vec![0; reader.output_buffer_size().expect("size")];
        reader.next_frame(&mut buf).expect("png data");
        u16::from_be_bytes([buf[0], buf[1]])
    };
    assert_eq!(corner_alpha("materials/gauze.toml", false), 0, "no backdrop: a clear background");
    assert_eq!(corner_alpha("materials/gauze.toml", true), 65535, "the backdrop covers the corner");
    assert_eq!(corner_alpha("standard", true), 65535, "from shaders-out, with its `standard`");
}

/// `weft build .` inside the material folder: the default output would lie inside the
/// sources; the error says which `-o` to use, and that command works.
#[test]
fn building_from_inside_the_material_folder_names_the_output_to_use() {
    let tmp = tempfile::tempdir().expect("tmp");
    let mats = tmp.path().join("mine");
    std::fs::create_dir_all(&mats).expect("mkdir");
    std::fs::write(mats.join("plain.toml"), "[material]\nname = \"plain\"\nextends = \"weft:standard\"\n")
        .expect("write");
    let run =
        |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_weft")).args(args).current_dir(&mats).output().expect("run");
    let o = run(&["build", "."]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert!(err.contains("write `weft build . -o ../shaders-out`"), "{err}");
    let o = run(&["build", ".", "-o", "../shaders-out"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(tmp.path().join("shaders-out/manifest.json").is_file());
}

/// Standard base64 (with padding), for the data URIs of generated glTF files.
fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::new();
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16 | (*c.get(1).unwrap_or(&0) as u32) << 8 | *c.get(2).unwrap_or(&0) as u32;
        for i in 0..4 {
            out.push(if i <= c.len() { A[(n >> (18 - 6 * i) & 63) as usize] as char } else { '=' });
        }
    }
    out
}

#[test]
fn render_draws_a_gltf_with_its_own_materials_and_says_what_it_dropped() {
    let dir = tempfile::tempdir().expect("temp dir");
    // One triangle facing +z, with a red, double-sided material.
    let positions: [[f32; 3]; 3] = [[-0.8, -0.8, 0.0], [0.8, -0.8, 0.0], [0.0, 0.8, 0.0]];
    let bytes: Vec<u8> = positions.iter().flatten().flat_map(|f| f.to_le_bytes()).collect();
    let gltf = format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}], "nodes": [{{"mesh": 0}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}, "material": 0}}]}}],
  "materials": [{{"name": "red", "doubleSided": true, "pbrMetallicRoughness": {{"baseColorFactor": [0.9, 0.05, 0.05, 1], "metallicFactor": 0}}}}],
  "buffers": [{{"byteLength": 36, "uri": "data:application/octet-stream;base64,{}"}}],
  "bufferViews": [{{"buffer": 0, "byteLength": 36}}],
  "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [-0.8, -0.8, 0], "max": [0.8, 0.8, 0]}}]}}"#,
        base64(&bytes)
    );
    let mesh = dir.path().join("triangle.gltf");
    std::fs::write(&mesh, gltf).expect("write");
    let out = dir.path().join("t.png");
    let (m, o) = (mesh.to_str().expect("utf-8"), out.to_str().expect("utf-8"));
    let r = weft(&["render", "--mesh", m, "--camera", "ortho", "--size", "32", "-o", o]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert!(text(&r.stderr).contains("warning: `red`: doubleSided dropped"), "{}", text(&r.stderr));
    assert!(text(&r.stdout).contains("with its 1 material(s) as `standard`"), "{}", text(&r.stdout));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&out).expect("png")));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let centre = ((16 * info.width + 16) * 4) as usize;
    let px = &buf[centre..centre + 4];
    assert!(px[0] > 2 * px[1] && px[3] == 255, "the file's red: {px:?}");
    // Without a MATERIAL the mesh must be a glTF, and --set has nothing to apply to.
    for (args, want) in [
        (vec!["render", "--mesh", "sphere", "-o", o], "name a MATERIAL"),
        (
            vec!["render", "--mesh", m, "--set", "metallic=1", "-o", o],
            "--set, --feature and --texture apply to a MATERIAL",
        ),
    ] {
        let r = weft(&args);
        assert_eq!(r.status.code(), Some(1), "{args:?}");
        assert!(text(&r.stderr).contains(want), "{args:?}: {}", text(&r.stderr));
    }
}

/// `weft export` writes each bundled material (from shaders-out, no GPU) as a `.glb` that
/// the Khronos glTF-Validator (npm `gltf-validator`, pinned in web/package.json) accepts with
/// no error and no warning; what glTF cannot carry is a note on stderr.
#[test]
fn export_writes_gltf_the_khronos_validator_accepts() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut files = Vec::new();
    for m in ["standard", "satin", "laser", "glitter", "gauze", "fur"] {
        let out = dir.path().join(format!("{m}.glb"));
        let o = out.to_str().expect("utf-8").to_string();
        let mut args = vec!["export", m, "--mesh", "cube", "-o", &o];
        if m == "satin" {
            args.extend(["--feature", "sheen=on"]);
        }
        let r = weft(&args);
        assert!(r.status.success(), "{m}: {}", text(&r.stderr));
        assert!(text(&r.stdout).contains("WEFT_materials_weft"), "{m}: {}", text(&r.stdout));
        if m == "glitter" {
            assert!(text(&r.stderr).contains("flakes have no glTF form"), "{}", text(&r.stderr));
        }
        files.push(o);
    }
    let script = root().join("web/test/validate_gltf.mjs");
    let r = Command::new("node").arg(&script).args(&files).current_dir(root()).output().expect("run node");
    let report = text(&r.stdout);
    assert!(r.status.success(), "the validator found errors:\n{report}{}", text(&r.stderr));
    assert_eq!(report.lines().count(), files.len(), "{report}");
    for line in report.lines() {
        assert!(line.contains(r#""errors":0,"warnings":0"#), "{line}");
    }
    // Not a .glb, and an output that is the mesh it reads, are refused.
    let before = std::fs::read(&files[0]).expect("the standard's file");
    for (args, want) in [
        (vec!["export", "standard", "-o", "x.gltf"], "binary glTF (`.glb`) or MaterialX with OpenPBR (`.mtlx`)"),
        (vec!["export", "standard", "--mesh", &files[0], "-o", &files[0]], "is the mesh"),
    ] {
        let r = weft(&args);
        assert_eq!(r.status.code(), Some(1), "{args:?}");
        assert!(text(&r.stderr).contains(want), "{args:?}: {}", text(&r.stderr));
    }
    assert_eq!(std::fs::read(&files[0]).expect("still there"), before, "the mesh is left as it was");
}

/// `weft export -o NAME.mtlx`: each bundled material as a MaterialX document with an OpenPBR
/// Surface that MaterialX itself (PyPI `materialx`, installed by .ci/run) validates against
/// its standard libraries and turns into GLSL and OSL (`tests/mtlx_check.py`).
#[test]
fn export_writes_materialx_openpbr_that_materialx_validates_and_generates() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut files = Vec::new();
    for m in ["standard", "satin", "laser", "glitter", "gauze", "fur"] {
        let out = dir.path().join(format!("{m}.mtlx"));
        let o = out.to_str().expect("utf-8").to_string();
        let mut args = vec!["export", m, "-o", &o];
        if m == "satin" {
            args.extend(["--feature", "sheen=on", "--set", "sheen_color=0.7,0.6,0.5"]);
        }
        let r = weft(&args);
        assert!(r.status.success(), "{m}: {}", text(&r.stderr));
        let doc = std::fs::read_to_string(&out).expect("written");
        assert!(doc.contains("<open_pbr_surface"), "{doc}");
        if m == "satin" {
            assert!(doc.contains(r#"<input name="fuzz_color" type="color3" value="0.7, 0.6, 0.5" />"#), "{doc}");
        }
        if m == "fur" {
            assert!(text(&r.stderr).contains("not in OpenPBR: fur's shells"), "{}", text(&r.stderr));
        }
        // Each input once (gauze's opacity is its fade alpha times the weave's mean).
        let mut names: Vec<&str> =
            doc.lines().filter_map(|l| l.split("<input name=\"").nth(1)?.split('"').next()).collect();
        let all = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), all, "{m}: an input written twice:\n{doc}");
        files.push(o);
    }
    let r = Command::new("python3").arg(root().join("tests/mtlx_check.py")).args(&files).output().expect("run python3");
    let report = text(&r.stdout);
    assert!(r.status.success(), "MaterialX refused a document:\n{report}{}", text(&r.stderr));
    assert_eq!(report.lines().filter(|l| l.contains(": ok: genglsl")).count(), files.len(), "{report}");
}

/// `weft flip`: 0 for a picture against itself, more for a visible change, and pictures of
/// two sizes refused with exit code 1.
#[test]
fn flip_measures_the_difference_of_two_pictures() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = |n: &str| dir.path().join(n).to_str().expect("utf-8").to_string();
    let (a, b, c) = (path("a.png"), path("b.png"), path("c.png"));
    for (out, extra) in [(&a, "smoothness=0.5"), (&b, "smoothness=0.95")] {
        let r = weft(&["render", "standard", "--camera", "ortho", "--size", "64", "--set", extra, "-o", out]);
        assert!(r.status.success(), "{}", text(&r.stderr));
    }
    let r = weft(&["render", "standard", "--size", "32", "-o", &c]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let mean = |x: &str, y: &str| -> f32 {
        let r = weft(&["flip", x, y]);
        assert!(r.status.success(), "{}", text(&r.stderr));
        text(&r.stdout).split_whitespace().next().and_then(|v| v.parse().ok()).expect("a number first")
    };
    assert_eq!(mean(&a, &a), 0.0);
    let changed = mean(&a, &b);
    assert!(changed > 0.01, "a smoother highlight is visible: {changed}");
    let r = weft(&["flip", &a, &c]);
    assert_eq!(r.status.code(), Some(1));
    assert!(text(&r.stderr).contains("compares pictures of one size"), "{}", text(&r.stderr));
}

/// `weft show` prints every shipped file a diagnostic can point into, byte for byte, and
/// `weft emit` takes a built-in material's `weft:` name.
#[test]
fn show_prints_every_shipped_file_and_emit_takes_weft_names() {
    let list = weft(&["show"]);
    assert!(list.status.success(), "{}", String::from_utf8_lossy(&list.stderr));
    let listed = String::from_utf8_lossy(&list.stdout).to_string();
    for (name, text) in weft_compiler::builtin_files() {
        assert!(listed.lines().any(|l| l.starts_with(&format!("{name} "))), "{name} listed:\n{listed}");
        let shown = weft(&["show", &name]);
        assert!(shown.status.success());
        assert_eq!(String::from_utf8_lossy(&shown.stdout), text, "{name}");
    }
    let bare = weft(&["show", "sheen"]);
    assert_eq!(String::from_utf8_lossy(&bare.stdout), weft_compiler::builtin_file("weft:sheen").expect("shipped"));
    let typo = weft(&["show", "weft:shen"]);
    assert_eq!(typo.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&typo.stderr).contains("did you mean `weft:sheen`?"));
    // The fields interchange rows may name, as the catalogue gives them.
    let catalogue = weft(&["show", "interchange"]);
    assert!(catalogue.status.success() && listed.lines().any(|l| l.starts_with("interchange ")), "{listed}");
    let text = String::from_utf8_lossy(&catalogue.stdout).to_string();
    assert_eq!(text, weft_interface::interchange::catalogue_markdown());
    for field in ["`extensions.KHR_materials_sheen.sheenColorFactor`", "`fuzz_color`", "`alphaMode`"] {
        assert!(text.contains(field), "{field} in:\n{text}");
    }
    // Each summary is a sentence or cut at a word, never mid-word.
    for line in listed.lines() {
        assert!(line.ends_with("...") || !line.ends_with(','), "{line}");
    }

    let standard = weft(&["emit", "weft:standard"]);
    assert!(standard.status.success(), "{}", String::from_utf8_lossy(&standard.stderr));
    assert!(String::from_utf8_lossy(&standard.stdout).contains("@fragment"));
    let module = weft(&["emit", "weft:sheen"]);
    assert_eq!(module.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&module.stderr).contains("weft show weft:sheen"));
}

/// A user's own material outside the repository, first class (issue 34): `velour` imports
/// two shipped modules (`weft::sheen`, `weft::math`) and one of its own (`lobes.weft`) and
/// declares its glTF and OpenPBR interchange. It checks, renders (its pile shows), builds,
/// exports to a `.glb` the Khronos glTF-Validator passes and a `.mtlx`, and comes back from
/// the glTF through its declaration alone (no weft entry) with the values it went out with.
/// A material that declares no rows exports as its base, with one note naming its own
/// params and features.
#[test]
fn a_user_material_with_modules_and_interchange_round_trips_through_gltf() {
    let dir = tempfile::tempdir().expect("temp dir");
    let src = dir.path().join("velour");
    std::fs::create_dir(&src).expect("mkdir");
    for f in ["velour.toml", "lobes.weft"] {
        std::fs::copy(root().join("cli/tests/fixtures/velour").join(f), src.join(f)).expect("copy the fixture");
    }
    std::fs::write(
        src.join("nap.toml"),
        "[material]\nname = \"nap\"\nextends = \"weft:standard\"\n\n[params.nap_height]\ntype = \"f32\"\ndefault = 0.5\n\n[features.brushed]\nvalues = [false, true]\n",
    )
    .expect("write nap.toml");
    let path = |p: &Path| p.to_str().expect("utf-8").to_string();
    let (material, lib) = (path(&src.join("velour.toml")), path(&dir.path().join("lib")));
    let r = weft(&["check", &material]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    // Rendered with and without its pile: the pile's sheen adds light.
    let mut means = Vec::new();
    for pile in ["pile=off", "pile=on"] {
        let png = path(&dir.path().join(format!("{pile}.png")));
        let r = weft(&["render", &material, "--feature", pile, "--size", "64", "-o", &png]);
        assert!(r.status.success(), "{}", text(&r.stderr));
        let img = weft_runtime::Image::read_png_linear(Path::new(&png)).expect("a picture");
        let (w, h) = (img.width, img.height);
        let sum: f32 = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| img.pixel(x, y)[..3].iter().sum::<f32>())
            .sum();
        means.push(sum);
    }
    assert!(means[1] > means[0] * 1.02, "the pile shows: {means:?}");
    let r = weft(&["build", &path(&src), "-o", &lib]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let glb = path(&dir.path().join("velour.glb"));
    let set = ["--feature", "pile=on", "--set", "pile_color=0.7,0.4,0.5", "--set", "pile_roughness=0.6"];
    let r = weft(&[&["export", "velour", "--lib", &lib, "-o", &glb][..], &set[..]].concat());
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert!(text(&r.stderr).contains("velour's rim has no glTF form"), "its note: {}", text(&r.stderr));
    let script = root().join("web/test/validate_gltf.mjs");
    let v = Command::new("node").arg(&script).arg(&glb).current_dir(root()).output().expect("run node");
    assert!(text(&v.stdout).contains(r#""errors":0,"warnings":0"#), "{}{}", text(&v.stdout), text(&v.stderr));
    let mtlx = path(&dir.path().join("velour.mtlx"));
    let r = weft(&[&["export", "velour", "--lib", &lib, "-o", &mtlx][..], &set[..]].concat());
    assert!(r.status.success(), "{}", text(&r.stderr));
    let doc = std::fs::read_to_string(&mtlx).expect("the document");
    assert!(doc.contains(r#"<input name="fuzz_color" type="color3" value="0.7, 0.4, 0.5" />"#), "{doc}");

    // Back through the declaration alone: the weft entry removed.
    let library = weft_runtime::Library::open(&lib).expect("the library opens");
    let infos: Vec<&weft_runtime::manifest::MaterialInfo> = library.materials().map(|m| &**m).collect();
    let mut json = weft_runtime::gltf_material::gltf_json(&std::fs::read(&glb).expect("read")).expect("glTF JSON");
    json["materials"][0]["extensions"].as_object_mut().expect("extensions").remove("WEFT_materials_weft");
    let mapped = weft_runtime::gltf_material::map_materials(&json, &infos).expect("maps");
    let m = &mapped[0];
    assert_eq!(m.material, "velour", "{m:?}");
    assert!(m.features.iter().any(|(f, v)| f == "pile" && v == "on"), "{m:?}");
    let get = |name: &str| m.params.iter().rev().find(|(n, _)| n == name).map(|(_, v)| *v);
    assert_eq!(get("pile_color"), Some(weft_runtime::Value::Vec4([0.7, 0.4, 0.5, 1.0])), "{m:?}");
    assert_eq!(get("pile_roughness"), Some(weft_runtime::Value::F32(0.6)), "{m:?}");
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);

    // No declaration: its base's form and one note naming what it drops.
    let r = weft(&["export", "nap", "--lib", &lib, "-o", &path(&dir.path().join("nap.glb"))]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let notes: Vec<String> =
        text(&r.stderr).lines().filter(|l| l.contains("declares no glTF rows")).map(String::from).collect();
    assert_eq!(notes.len(), 1, "{}", text(&r.stderr));
    assert!(notes[0].contains("`nap_height`") && notes[0].contains("`brushed`"), "{}", notes[0]);
}

/// A look that cannot show is a warning of `weft check` (issue 34): `s.alpha` written in an
/// opaque default variant (E0609, naming the alpha modes under which it shows), and a param
/// no built variant reads (E0610). Written the way that shows, the same material checks
/// clean, as does every bundled material.
#[test]
fn check_warns_of_a_look_that_cannot_show() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("voile.toml");
    let body = |alpha_mode: &str, extra: &str| {
        format!(
            "[material]\nname = \"voile\"\nextends = \"weft:standard\"\n{alpha_mode}\n[params.sheer]\ntype = \"f32\"\ndefault = 0.5\nrange = [0.0, 1.0]\n{extra}\n[code]\nsurface = '''\nfn surface(s: inout Surface) {{\n    s.alpha = sheer;\n}}\n'''\n"
        )
    };
    std::fs::write(&file, body("", "[params.knob]\ntype = \"f32\"\ndefault = 0.5\n")).expect("write");
    let r = weft(&["check", file.to_str().expect("utf-8")]);
    let stderr = text(&r.stderr);
    assert!(r.status.success(), "warnings do not fail a check: {stderr}");
    assert!(
        stderr.contains("warning[E0609]: `s.alpha` is written, but the default variant never reads it"),
        "{stderr}"
    );
    assert!(stderr.contains("voile.toml:16:5"), "located at the write: {stderr}");
    assert!(stderr.contains("alpha_mode=fade") && stderr.contains("alpha_mode=transparent"), "{stderr}");
    assert!(stderr.contains("warning[E0610]: param `knob` is read by no built variant"), "{stderr}");
    assert!(!stderr.contains("`sheer`"), "sheer is read: {stderr}");
    // Machine-readable too.
    let r = weft(&["check", "--message-format", "json", file.to_str().expect("utf-8")]);
    assert!(
        text(&r.stderr).lines().any(|l| l.contains("\"E0609\"") && l.contains("\"warning\"")),
        "{}",
        text(&r.stderr)
    );
    std::fs::write(&file, body("\n[features.alpha_mode]\ndefault = \"fade\"\n", "")).expect("write");
    let r = weft(&["check", file.to_str().expect("utf-8")]);
    assert!(r.status.success() && !text(&r.stderr).contains("warning"), "{}", text(&r.stderr));
    for m in ["standard", "gauze", "laser", "glitter", "satin", "fur", "velvet", "denim"] {
        let r = weft(&["check", &format!("materials/{m}.toml")]);
        assert!(r.status.success() && !text(&r.stderr).contains("warning"), "{m}: {}", text(&r.stderr));
    }
}
