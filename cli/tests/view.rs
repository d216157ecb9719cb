//! `weft view` in a real window under Xvfb (Debian's xvfb, installed by .ci/run; a missing
//! xvfb-run is a failure, not a skip), drawn with wgpu on lavapipe.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Must equal `view::BACKGROUND`.
const BACKGROUND: [u8; 3] = [26, 26, 26];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

struct Rgba {
    width: usize,
    height: usize,
    /// 4 bytes per pixel.
    data: Vec<u8>,
}

fn read_png(path: &Path) -> Rgba {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).expect("png exists")));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    let info = reader.next_frame(&mut buf).expect("png data");
    assert_eq!(info.bit_depth, png::BitDepth::Eight, "{}", path.display());
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("unexpected colour type {other:?}"),
    };
    let mut data = Vec::with_capacity(info.width as usize * info.height as usize * 4);
    for px in buf[..info.buffer_size()].chunks_exact(channels) {
        data.extend_from_slice(&[px[0], px[1], px[2], if channels == 4 { px[3] } else { 255 }]);
    }
    Rgba { width: info.width as usize, height: info.height as usize, data }
}

/// The viewport rectangle the viewer printed: (x, y, w, h) in pixels.
fn viewport(stdout: &str) -> (usize, usize, usize, usize) {
    let line = stdout.lines().find(|l| l.contains("viewport at")).unwrap_or_else(|| panic!("no viewport in {stdout}"));
    let rest = line.split("viewport at ").nth(1).expect("rect");
    let nums: Vec<usize> = rest
        .split(|c: char| !c.is_ascii_digit())
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().expect("number"))
        .collect();
    (nums[0], nums[1], nums[2], nums[3])
}

fn crop(img: &Rgba, (x, y, w, h): (usize, usize, usize, usize)) -> Rgba {
    assert!(x + w <= img.width && y + h <= img.height, "viewport outside the {}x{} window", img.width, img.height);
    let mut data = Vec::with_capacity(w * h * 4);
    for row in y..y + h {
        data.extend_from_slice(&img.data[(row * img.width + x) * 4..(row * img.width + x + w) * 4]);
    }
    Rgba { width: w, height: h, data }
}

/// `xvfb-run -a` picks a free display by probing, which races when two start at once:
/// the window tests take turns.
static DISPLAY_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Starts `weft view ARGS` under xvfb-run; returns the child and a line reader of stdout.
fn view(args: &[&str]) -> (std::process::Child, std::sync::mpsc::Receiver<String>) {
    let mut child = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x800x24", env!("CARGO_BIN_EXE_weft"), "view"])
        .args(args)
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("xvfb-run (Debian package xvfb, installed by .ci/run)");
    let stdout = child.stdout.take().expect("stdout");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    (child, rx)
}

fn wait_for(rx: &std::sync::mpsc::Receiver<String>, needle: &str, seen: &mut String, timeout: Duration) {
    let end = Instant::now() + timeout;
    while Instant::now() < end {
        if let Ok(line) = rx.recv_timeout(Duration::from_millis(200)) {
            seen.push_str(&line);
            seen.push('\n');
            if line.contains(needle) {
                return;
            }
        }
    }
    panic!("`{needle}` never appeared; stdout so far:\n{seen}");
}

fn finish(mut child: std::process::Child, rx: &std::sync::mpsc::Receiver<String>, seen: &mut String) {
    let end = Instant::now() + Duration::from_secs(120);
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        assert!(Instant::now() < end, "the viewer did not exit");
        std::thread::sleep(Duration::from_millis(100));
    };
    while let Ok(line) = rx.recv_timeout(Duration::from_millis(500)) {
        seen.push_str(&line);
        seen.push('\n');
    }
    let mut err = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = std::io::Read::read_to_string(&mut e, &mut err);
    }
    assert!(status.success(), "weft view failed: {status}\nstdout:\n{seen}\nstderr:\n{err}");
}

#[test]
fn the_window_shows_what_weft_render_renders() {
    let _turn = DISPLAY_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let tmp = tempfile::tempdir().expect("temp dir");
    let shot = tmp.path().join("window.png");
    let reference = tmp.path().join("render.png");
    let r = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["render", "materials/satin.toml", "--size", "512", "-o"])
        .arg(&reference)
        .current_dir(root())
        .output()
        .expect("weft render");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));

    let (child, rx) = view(&["materials/satin.toml", "--screenshot", &shot.to_string_lossy(), "--frames", "3"]);
    let mut seen = String::new();
    finish(child, &rx, &mut seen);
    let window = read_png(&shot);
    let vp = viewport(&seen);
    assert_eq!((vp.2, vp.3), (512, 512), "the view is shown 1:1");
    let shown = crop(&window, vp);

    // Not blank: the sphere covers a good part of the view, with shading across it.
    let lum: Vec<f64> = shown.data.chunks_exact(4).map(|p| (p[0] as f64 + p[1] as f64 + p[2] as f64) / 3.0).collect();
    let covered = lum.iter().filter(|&&l| (l - BACKGROUND[0] as f64).abs() > 8.0).count() as f64 / lum.len() as f64;
    let mean = lum.iter().sum::<f64>() / lum.len() as f64;
    let sd = (lum.iter().map(|l| (l - mean).powi(2)).sum::<f64>() / lum.len() as f64).sqrt();
    assert!(covered > 0.3, "only {:.0}% of the view differs from the background", covered * 100.0);
    assert!(sd > 20.0, "the view is flat (sd {sd:.1})");

    // The same picture as the headless render, composited over the viewer's background.
    let reference = read_png(&reference);
    assert_eq!((reference.width, reference.height), (512, 512));
    let mut worst = 0u8;
    let mut total = 0u64;
    for (a, b) in shown.data.chunks_exact(4).zip(reference.data.chunks_exact(4)) {
        let alpha = b[3] as f32 / 255.0;
        for c in 0..3 {
            let expected = (b[c] as f32 * alpha + BACKGROUND[c] as f32 * (1.0 - alpha)).round() as i32;
            let d = (a[c] as i32 - expected).unsigned_abs() as u8;
            worst = worst.max(d);
            total += d as u64;
        }
    }
    let mean_diff = total as f64 / (512.0 * 512.0 * 3.0);
    assert!(mean_diff < 0.5, "mean difference {mean_diff:.3} / 255 from `weft render`");
    assert!(worst <= 8, "largest difference {worst} / 255 from `weft render`");
}

#[test]
fn saving_the_material_file_reloads_it_and_a_compile_error_keeps_the_last_good_one() {
    let _turn = DISPLAY_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let tmp = tempfile::tempdir().expect("temp dir");
    for m in ["standard", "satin"] {
        std::fs::copy(root().join(format!("materials/{m}.toml")), tmp.path().join(format!("{m}.toml"))).expect("copy");
    }
    let satin = tmp.path().join("satin.toml");
    let original = std::fs::read_to_string(&satin).expect("read");
    let shot = tmp.path().join("window.png");
    let (child, rx) = view(&[
        &satin.to_string_lossy(),
        "--screenshot",
        &shot.to_string_lossy(),
        "--reloads",
        "1",
        "--frames",
        "3",
        "--timeout",
        "100",
    ]);
    let mut seen = String::new();
    wait_for(&rx, "watching", &mut seen, Duration::from_secs(60));
    // A broken save first: reported, nothing swapped.
    std::thread::sleep(Duration::from_millis(500));
    std::fs::write(&satin, original.replace("[code]", "[code]\nbroken = '''fn ( '''\n")).expect("write");
    wait_for(&rx, "compile error", &mut seen, Duration::from_secs(60));
    // Then a good one that turns the albedo (deep red by default) green.
    let green = original.replace("default = [0.55, 0.04, 0.12, 1.0]", "default = [0.05, 0.9, 0.05, 1.0]");
    assert_ne!(green, original, "satin.toml's colour default moved; update this test");
    std::fs::write(&satin, green).expect("write");
    finish(child, &rx, &mut seen);
    assert!(seen.contains("reloaded"), "{seen}");
    // The reloaded library was prewarmed on its compile thread: its frames created nothing.
    assert!(seen.contains("; 0 pipelines created while drawing"), "{seen}");
    let shown = crop(&read_png(&shot), viewport(&seen));
    let (mut r, mut g, mut n) = (0f64, 0f64, 0f64);
    for p in shown.data.chunks_exact(4) {
        if p[0] as i32 + p[1] as i32 + p[2] as i32 > 3 * BACKGROUND[0] as i32 + 30 {
            r += p[0] as f64;
            g += p[1] as f64;
            n += 1.0;
        }
    }
    assert!(n > 10_000.0, "the sphere is on screen ({n} pixels)");
    assert!(g / n > r / n + 60.0, "the reloaded albedo is green: mean R {:.0}, G {:.0}\n{seen}", r / n, g / n);
}

#[test]
fn without_a_display_or_with_a_broken_material_it_is_a_user_error() {
    let o = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["view", "materials/satin.toml"])
        .current_dir(root())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("run weft");
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("needs a display"));
    let o = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["view", "tests/fail/type_mismatch.toml"])
        .current_dir(root())
        .output()
        .expect("run weft");
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("tests/fail/type_mismatch.toml:8:16"), "{err}");
}
