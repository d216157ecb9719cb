//! The first hour of a new user, as a test: the README's own commands, in its order, on a
//! fresh copy of the repository (the files git tracks or would track: nothing built,
//! nothing ignored), with `weft` on `PATH` where `cargo install` puts it. The install line
//! itself is run by `scripts/test.sh` (`cargo install --path cli ...`), which then runs this.
//! Steps: `weft build`; the single-picture examples; every bundled material rendered with
//! its defaults and compared with its gallery picture, and not a white ball; the material
//! template saved outside the repository, checked, rendered and built; the demo page served
//! by `node web/serve.mjs` at the URL it prints. If this fails, the README lies.

#[path = "../../runtime/tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use weft_runtime::Image;

fn readme(root: &Path) -> String {
    std::fs::read_to_string(root.join("README.md")).expect("README.md")
}

/// The README's text from the heading `title` to the next heading of that level.
fn section<'a>(readme: &'a str, title: &str) -> &'a str {
    let start = readme.find(&format!("\n{title}\n")).unwrap_or_else(|| panic!("README.md has no `{title}`"));
    let level = title.split(' ').next().unwrap_or("##");
    let body = &readme[start + title.len() + 2..];
    let end = body.find(&format!("\n{level} ")).unwrap_or(body.len());
    &body[..end]
}

/// The command lines of a section: code lines (indented four spaces, or inside a ```
/// fence) that start with `weft `, without their `# comments`. Prose is never run.
fn weft_lines(text: &str) -> Vec<String> {
    let mut fenced = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        let code = if fenced { Some(line) } else { line.strip_prefix("    ") };
        if let Some(cmd) = code.map(str::trim).filter(|l| l.starts_with("weft ") || *l == "weft") {
            out.push(cmd.split(" #").next().unwrap_or(cmd).trim().to_string());
        }
    }
    out
}

/// A copy of the working tree as a clean clone would have it: `git ls-files` (tracked, and
/// untracked files that are not ignored).
fn fresh_copy(root: &Path, to: &Path) {
    let list = Command::new("git")
        .args(["ls-files", "-z", "--cached", "--others", "--exclude-standard"])
        .current_dir(root)
        .output()
        .expect("git runs (the newcomer test copies what git tracks)");
    assert!(list.status.success(), "git ls-files: {}", String::from_utf8_lossy(&list.stderr));
    for rel in list.stdout.split(|b| *b == 0).filter(|r| !r.is_empty()) {
        let rel = Path::new(std::str::from_utf8(rel).expect("utf-8 paths"));
        let from = root.join(rel);
        if !from.is_file() {
            continue; // deleted in the working tree, not yet committed
        }
        let dest = to.join(rel);
        std::fs::create_dir_all(dest.parent().expect("a parent")).expect("mkdir");
        std::fs::copy(&from, &dest).unwrap_or_else(|e| panic!("copy {}: {e}", from.display()));
    }
}

struct Newcomer {
    /// Where `weft` is, first on PATH.
    bin: PathBuf,
}

impl Newcomer {
    /// Runs a README line with `sh` in `dir`, as a user pastes it.
    fn run(&self, dir: &Path, line: &str) -> Output {
        let path = format!("{}:{}", self.bin.display(), std::env::var("PATH").unwrap_or_default());
        Command::new("sh").args(["-c", line]).current_dir(dir).env("PATH", path).output().expect("sh runs")
    }

    fn ok(&self, dir: &Path, line: &str) -> String {
        let o = self.run(dir, line);
        assert!(o.status.success(), "`{line}` in {} failed:\n{}", dir.display(), String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    }
}

/// Mean linear RGB of the picture's centre square (a fifth of its side): the subject.
fn centre_colour(img: &Image) -> [f32; 3] {
    let (w, h) = (img.width, img.height);
    let (mut sum, mut n) = ([0f32; 3], 0f32);
    for y in h * 2 / 5..h * 3 / 5 {
        for x in w * 2 / 5..w * 3 / 5 {
            let p = img.pixel(x, y);
            for c in 0..3 {
                sum[c] += p[c];
            }
            n += 1.0;
        }
    }
    sum.map(|s| s / n)
}

#[test]
fn the_readme_commands_work_in_order_on_a_fresh_copy() {
    let root = common::root();
    let tmp = tempfile::tempdir().expect("tmp");
    let repo = tmp.path().join("weft");
    fresh_copy(&root, &repo);
    let text = readme(&repo);
    let user = Newcomer { bin: Path::new(env!("CARGO_BIN_EXE_weft")).parent().expect("bin dir").to_path_buf() };

    // Install: the README names the toolchain and the command (scripts/test.sh runs it).
    let install = section(&text, "## Install");
    assert!(install.contains("cargo install --path cli") && install.contains("Rust 1.95"), "{install}");

    // The main job: compile the bundled materials.
    let build = weft_lines(section(&text, "## Two commands"));
    assert_eq!(build.first().map(String::as_str), Some("weft build"), "{build:?}");
    let out = user.ok(&repo, &build[0]);
    assert!(out.contains("8 materials"), "{out}");
    assert!(repo.join("shaders-out/manifest.json").is_file());

    // The single pictures, then every default-only gallery command, against its picture.
    let gallery = section(&text, "## Gallery");
    for line in weft_lines(gallery).iter().filter(|l| !l.contains("docs/gallery/")) {
        user.ok(&repo, line);
    }
    let pictures = tmp.path().join("pictures");
    std::fs::create_dir_all(&pictures).expect("mkdir");
    let mut compared = Vec::new();
    for line in weft_lines(gallery).iter().filter(|l| l.contains("docs/gallery/")) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let defaults = !words.iter().any(|w| ["--set", "--feature", "--texture", "--mesh"].contains(w));
        if !defaults {
            continue;
        }
        let file = words.iter().find(|w| w.starts_with("docs/gallery/")).expect("the picture");
        let fresh = pictures.join(Path::new(file).file_name().expect("a name"));
        user.ok(&repo, &line.replace(file, &fresh.to_string_lossy()));
        let want = Image::read_png_linear(&repo.join(file)).expect("the gallery picture");
        let got = Image::read_png_linear(&fresh).expect("the fresh picture");
        let c = common::compare_images(&want, &got);
        assert!(c.passes(), "`{line}` does not make its gallery picture: {c}");
        compared.push(file.to_string());
    }
    for m in ["laser", "glitter", "fur"] {
        assert!(compared.iter().any(|f| f.contains(&format!("{m}-sphere"))), "{m} has a defaults-only gallery command");
    }

    // What the README says each bundled material looks like with its defaults: fur is tan,
    // glitter purple, gauze pink, satin red, laser colourful, velvet dark red, denim blue;
    // none is a white ball.
    for m in ["fur", "glitter", "gauze", "satin", "laser", "velvet", "denim"] {
        let png = pictures.join(format!("{m}-defaults.png"));
        user.ok(&repo, &format!("weft render materials/{m}.toml --size 128 -o {}", png.display()));
        let [r, g, b] = centre_colour(&Image::read_png_linear(&png).expect("read"));
        let (hi, lo) = (r.max(g).max(b), r.min(g).min(b));
        let saturated = hi - lo > 0.08 || (hi > 0.01 && lo < 0.5 * hi);
        assert!(saturated, "{m} with its defaults is grey or white: mean linear ({r:.2}, {g:.2}, {b:.2})");
        let looks = match m {
            "fur" => r > g && g > b,
            "glitter" => b > g && r > g,
            "gauze" | "satin" | "velvet" => r > g && r > b,
            "denim" => b > r && b > g,
            _ => true,
        };
        assert!(looks, "{m} with its defaults: mean linear ({r:.2}, {g:.2}, {b:.2})");
    }

    // The template, saved outside the repository, as the README says.
    let template = section(&text, "## A material");
    let toml = template.split("```toml\n").nth(1).and_then(|t| t.split("```").next()).expect("the template");
    let elsewhere = tmp.path().join("elsewhere");
    std::fs::create_dir_all(&elsewhere).expect("mkdir");
    std::fs::write(elsewhere.join("gauze.toml"), toml).expect("save the template");
    let tries: Vec<String> = weft_lines(template).into_iter().filter(|l| l.contains("gauze.toml")).collect();
    assert!(tries.len() >= 2, "the README says how to try the template: {tries:?}");
    // All but the window (`weft view` is tested under Xvfb in view.rs).
    for line in tries.iter().filter(|l| !l.starts_with("weft view")) {
        user.ok(&elsewhere, line);
    }
    assert!(elsewhere.join("gauze.png").is_file(), "the template renders");
    // It looks like gauze as written: checked without a warning, sheer where it faces the
    // camera (the picture's alpha), denser toward its edge, and coloured.
    let check = user.run(&elsewhere, "weft check gauze.toml");
    assert!(!String::from_utf8_lossy(&check.stderr).contains("warning"), "{}", String::from_utf8_lossy(&check.stderr));
    let img = Image::read_png_linear(&elsewhere.join("gauze.png")).expect("the template's picture");
    let (w, h) = (img.width, img.height);
    let at = |tenths: u32| img.pixel(w / 2, h / 2 + h * tenths / 20);
    let (centre, mid, rim) = (at(0), at(3), at(6));
    assert!(mid[3] > 0.02 && mid[3] < 0.6, "sheer where it faces the camera: alpha {}", mid[3]);
    assert!(centre[3] <= mid[3] && rim[3] > mid[3] + 0.1, "denser toward the edge: alpha {centre:?} {mid:?} {rim:?}");
    assert!(mid[0] > mid[1] && mid[0] > mid[2], "coloured: {mid:?}");
    assert!(template.contains("`weft build DIR -o OUT`"), "{template}");
    user.ok(tmp.path(), "weft build elsewhere -o elsewhere-lib");
    let manifest = std::fs::read_to_string(tmp.path().join("elsewhere-lib/manifest.json")).expect("built");
    assert!(manifest.contains("\"my_gauze\""), "the template's material is in the library");

    // The demo: `node web/serve.mjs` prints the URL to open; the page, its scripts, three.js
    // and the library are served. (The browser tests draw it.)
    let modules = root.join("web/node_modules");
    assert!(modules.is_dir(), "npm ci --prefix web first (scripts/test.sh does)");
    std::os::unix::fs::symlink(&modules, repo.join("web/node_modules")).expect("link node_modules");
    demo_is_served(&repo);
}

fn demo_is_served(repo: &Path) {
    use std::io::{BufRead, Read, Write};
    let mut node = Command::new("node")
        .args(["web/serve.mjs", "0"])
        .current_dir(repo)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("node runs web/serve.mjs");
    let mut line = String::new();
    let read = std::io::BufReader::new(node.stdout.take().expect("stdout")).read_line(&mut line);
    let url = line.split_whitespace().find(|w| w.starts_with("http://")).map(str::to_string);
    let result = (|| -> Result<(), String> {
        read.map_err(|e| e.to_string())?;
        let url = url.ok_or_else(|| format!("serve.mjs printed no URL: {line}"))?;
        let rest = url.strip_prefix("http://").ok_or("not http")?;
        let (host, path) = rest.split_once('/').ok_or("no path")?;
        assert_eq!(path, "web/demo/", "the URL the README says to open");
        let get = |path: &str| -> Result<String, String> {
            let mut s = std::net::TcpStream::connect(host).map_err(|e| e.to_string())?;
            write!(s, "GET {path} HTTP/1.0\r\nHost: {host}\r\n\r\n").map_err(|e| e.to_string())?;
            let mut body = String::new();
            s.read_to_string(&mut body).map_err(|e| e.to_string())?;
            if !body.starts_with("HTTP/1.1 200") {
                return Err(format!("GET {path}: {}", body.lines().next().unwrap_or("")));
            }
            Ok(body)
        };
        let page = get("/web/demo/")?;
        assert!(page.contains("demo.js") && page.contains("?material=NAME"), "the page documents its URL parameters");
        get("/web/demo/demo.js")?;
        get("/web/node_modules/three/build/three.module.js")?;
        let manifest = get("/shaders-out/manifest.json")?;
        assert!(manifest.contains(&format!("\"format_version\": {}", weft_runtime::manifest::FORMAT_VERSION)));
        Ok(())
    })();
    let _ = node.kill();
    let _ = node.wait();
    result.unwrap_or_else(|e| panic!("the demo is not served: {e}"));
}
