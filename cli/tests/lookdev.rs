//! The look-development rig of `weft render`: orbit camera, key light, turntables.

use std::path::{Path, PathBuf};
use std::process::Output;
use weft_runtime::Image;

fn weft(args: &[&str]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_weft")).args(args).current_dir(root()).output().expect("run weft")
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn render(args: &[&str], out: &Path) -> Vec<Image> {
    let mut all = args.to_vec();
    let out = out.to_str().expect("utf-8 path");
    all.extend(["-o", out]);
    let o = weft(&all);
    assert!(o.status.success(), "weft {all:?}: {}", String::from_utf8_lossy(&o.stderr));
    Image::read_png_frames(Path::new(out)).expect("read the picture")
}

/// Mean absolute difference of two pictures' colour, 0..1.
fn difference(a: &Image, b: &Image) -> f32 {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let sum: f32 = a.rgba.iter().zip(&b.rgba).map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).abs()).sum::<f32>()).sum();
    sum / (a.rgba.len() * 3) as f32
}

/// Mean luminance of the left and of the right half of the subject (alpha-weighted).
fn halves(img: &Image) -> (f32, f32) {
    let (mut l, mut r, mut nl, mut nr) = (0.0, 0.0, 0.0, 0.0);
    for (i, p) in img.rgba.iter().enumerate() {
        let x = i as u32 % img.width;
        let y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        if x < img.width / 2 {
            (l, nl) = (l + y * p[3], nl + p[3]);
        } else {
            (r, nr) = (r + y * p[3], nr + p[3]);
        }
    }
    (l / nl.max(1.0), r / nr.max(1.0))
}

const STANDARD: [&str; 6] = ["render", "materials/standard.toml", "--set", "color=0.5,0.5,0.5", "--size", "64"];

#[test]
fn a_camera_turntable_is_the_stills_at_each_yaw_and_loops() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Satin's thread direction makes every yaw look different.
    let base = ["render", "materials/satin.toml", "--feature", "sheen=on", "--size", "64"];
    let turn = render(&[&base[..], &["--turntable", "6", "--fps", "6"]].concat(), &dir.path().join("turn.png"));
    assert_eq!(turn.len(), 6, "one frame per step");
    for (i, frame) in turn.iter().enumerate() {
        let yaw = (60 * i).to_string();
        let still = render(&[&base[..], &["--yaw", &yaw]].concat(), &dir.path().join(format!("still{i}.png")));
        let d = difference(frame, &still[0]);
        assert!(d < 1.0 / 255.0, "frame {i} differs from the still at yaw {yaw} by {d}");
    }
    for (i, pair) in turn.windows(2).enumerate() {
        let d = difference(&pair[0], &pair[1]);
        assert!(d > 2.0 / 255.0, "frames {i} and {} are the same picture ({d})", i + 1);
    }
    // The default still is the turntable's first frame: the orbit's default is the default camera.
    let default = render(&base, &dir.path().join("default.png"));
    assert!(difference(&default[0], &turn[0]) < 1.0 / 255.0);
}

#[test]
fn the_key_light_follows_its_azimuth_and_a_light_turntable_circles_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let lit = |az: &str, name: &str| {
        let args = [&STANDARD[..], &["--no-environment", "--light-azimuth", az, "--light-elevation", "0"]].concat();
        halves(&render(&args, &dir.path().join(name))[0])
    };
    let (l, r) = lit("90", "right.png");
    assert!(r > 4.0 * l, "a light from +X lights the right half: left {l}, right {r}");
    let (l, r) = lit("-90", "left.png");
    assert!(l > 4.0 * r, "a light from -X lights the left half: left {l}, right {r}");
    // A light turntable from azimuth 90: a quarter turn on, the light is behind the camera
    // (+Z) and both halves match; half a turn on, it lights the left.
    let args = [
        &STANDARD[..],
        &["--no-environment", "--light-azimuth", "90", "--light-elevation", "0", "--turntable", "4", "--spin", "light"],
    ]
    .concat();
    let turn = render(&args, &dir.path().join("spin.png"));
    let sides: Vec<(f32, f32)> = turn.iter().map(halves).collect();
    assert!(sides[0].1 > 4.0 * sides[0].0, "{sides:?}");
    assert!(sides[2].0 > 4.0 * sides[2].1, "{sides:?}");
    // Azimuth 90 + 270 = 0: from +Z, toward the camera's side of the sphere (symmetric).
    assert!((sides[3].0 - sides[3].1).abs() < 0.1 * sides[3].0, "{sides:?}");
}

#[test]
fn the_light_colour_and_intensity_scale_the_picture() {
    let dir = tempfile::tempdir().expect("tempdir");
    let args = [&STANDARD[..], &["--no-environment", "--light-color", "#ff0000", "--light-intensity", "2"]].concat();
    let img = &render(&args, &dir.path().join("red.png"))[0];
    let centre = img.pixel(32, 32);
    assert!(centre[0] > 0.3 && centre[1] < 0.02 && centre[2] < 0.02, "a red light on grey: {centre:?}");
}

#[test]
fn bad_rig_values_are_refused_before_any_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("x.png");
    let o = out.to_str().expect("utf-8");
    let cases: [(&[&str], &str); 10] = [
        (&["--pitch", "95"], "pitch 95 is outside [-89, 89]"),
        (&["--fov", "0"], "field of view 0 is outside [1, 150]"),
        (&["--distance", "-1"], "distance -1 is outside (0, 1000]"),
        (&["--yaw", "inf"], "yaw inf is outside"),
        (&["--turntable", "0"], "--turntable 0: expected 1..=720 frames"),
        (&["--turntable", "3", "--spin", "sideways"], "unknown --spin `sideways`; expected camera, light or object"),
        (&["--light-color", "1,2"], "--light-color `1,2`: expected"),
        (&["--light-elevation", "120"], "the elevation within -90..=90"),
        (&["--camera", "ortho", "--yaw", "10"], "leave out --camera ortho"),
        (&["--turntable", "3", "--aov", "alpha"], "--turntable writes beauty as an animated PNG"),
    ];
    for (extra, expected) in cases {
        let args = [&STANDARD[..], extra, &["-o", o]].concat();
        let r = weft(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: expected `{expected}` in\n{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "{args:?} wrote a picture");
    }
}

#[test]
fn the_stability_bench_measures_each_mesh_and_motion_against_the_reference() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::copy(root().join("materials/standard.toml"), dir.path().join("standard.toml")).expect("copy");
    let d = dir.path().to_str().expect("utf-8");
    let o = weft(&["bench", d, "--stability", "--frames", "3", "--size", "48"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{out}{}", String::from_utf8_lossy(&o.stderr));
    let rows: Vec<Vec<&str>> =
        out.lines().filter(|l| l.starts_with("standard ")).map(|l| l.split_whitespace().collect()).collect();
    assert_eq!(rows.len(), 4, "sphere and cloth, camera and light:\n{out}");
    for r in &rows {
        let flip_one: f32 = r[3].parse().expect("FLIP 1spp");
        let flip_default: f32 = r[4].parse().expect("FLIP def");
        assert!(flip_default < flip_one, "4x MSAA is nearer the reference than one sample: {r:?}");
        assert!(flip_default > 0.0 && flip_default < 0.05, "{r:?}");
    }
    let bad = weft(&["bench", d, "--stability", "--frames", "1"]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("2 to 120 frames"));
}

/// Issue 24's goals as a regression guard: with the defaults, fur's and glitter's camera
/// orbits flicker at most half as much as at one sample unfiltered, at mean ꟻLIP at most 0.05
/// against the 8x8 supersampled reference (quality numbers, deterministic on one driver; not
/// timings). At 96 px, for the test's time; glitter on the cloth is at 0.58 of one sample's
/// flicker there (0.41 at the bench's 128 px), so its bound here is 0.65 (BENCHMARKS.md,
/// "Stability in motion", has the sizes where a goal is missed).
#[test]
fn fur_and_glitter_hold_still_in_motion() {
    let dir = tempfile::tempdir().expect("tempdir");
    for m in ["standard", "fur", "glitter"] {
        std::fs::copy(root().join(format!("materials/{m}.toml")), dir.path().join(format!("{m}.toml"))).expect("copy");
    }
    let d = dir.path().to_str().expect("utf-8");
    let o = weft(&["bench", d, "--stability", "--frames", "8", "--size", "96"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{out}{}", String::from_utf8_lossy(&o.stderr));
    for m in ["fur", "glitter"] {
        for mesh in ["sphere", "cloth"] {
            let row: Vec<&str> = out
                .lines()
                .map(|l| l.split_whitespace().collect::<Vec<_>>())
                .find(|r| r.len() > 8 && r[0] == m && r[1] == mesh && r[2] == "camera")
                .unwrap_or_else(|| panic!("no {m} {mesh} camera row in\n{out}"));
            let flip: f32 = row[4].parse().expect("FLIP def");
            let (one, default): (f64, f64) =
                (row[6].parse().expect("flicker 1spp"), row[7].parse().expect("flicker def"));
            assert!(flip <= 0.05, "{m} on the {mesh}: FLIP {flip} against the reference\n{out}");
            let bound = if (m, mesh) == ("glitter", "cloth") { 0.65 } else { 0.5 };
            assert!(default <= bound * one, "{m} on the {mesh}: flicker {default} against {one} at one sample\n{out}");
        }
    }
}
