//! The README's gallery is a list of `weft render` commands, and this test runs every one of
//! them (from the repository root, as a user would) and compares its picture with the file
//! in `docs/gallery/` (the render tests' per-pixel tolerances and ꟻLIP). So every gallery
//! picture is a command a user can copy and vary, and none can drift from what weft draws.
//! A missing picture, or one no command makes, is a failure. `WEFT_BLESS=1` runs the
//! commands as written, rewriting the pictures: look at them before committing.

#[path = "../../runtime/tests/common/mod.rs"]
mod common;

use std::process::Command;
use weft_runtime::Image;

/// The marked block of README.md that holds the gallery's commands.
const BEGIN: &str = "<!-- gallery commands: cli/tests/gallery.rs runs every line -->";
const END: &str = "<!-- end of the gallery commands -->";

/// One picture: its name (the file stem in docs/gallery/) and the command's arguments after
/// `weft`.
struct GalleryCommand {
    name: String,
    args: Vec<String>,
}

fn readme_commands() -> Vec<GalleryCommand> {
    let readme = std::fs::read_to_string(common::root().join("README.md")).expect("README.md");
    let start = readme.find(BEGIN).expect("README.md has the gallery commands' start marker");
    let end = readme[start..].find(END).expect("README.md has the gallery commands' end marker") + start;
    let mut out = Vec::new();
    for line in
        readme[start + BEGIN.len()..end].lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with("```"))
    {
        assert!(!line.contains(['"', '\'', '\\']), "keep gallery commands free of quoting: {line}");
        let words: Vec<String> = line.split_whitespace().map(str::to_string).collect();
        assert!(words.len() > 2 && words[0] == "weft" && words[1] == "render", "not a `weft render` command: {line}");
        let o = words.iter().position(|w| w == "-o").unwrap_or_else(|| panic!("no -o in: {line}"));
        let out_file = words.get(o + 1).unwrap_or_else(|| panic!("-o without a file in: {line}"));
        let name = out_file
            .strip_prefix("docs/gallery/")
            .and_then(|f| f.strip_suffix(".png"))
            .unwrap_or_else(|| panic!("a gallery command writes docs/gallery/NAME.png: {line}"));
        out.push(GalleryCommand { name: name.to_string(), args: words[1..].to_vec() });
    }
    out
}

#[test]
fn every_readme_gallery_command_makes_its_picture() {
    let root = common::root();
    let textures = Command::new("python3").arg(root.join("scripts/gallery_textures.py")).arg("--check").output();
    let textures = textures.expect("python3 runs scripts/gallery_textures.py");
    assert!(textures.status.success(), "{}", String::from_utf8_lossy(&textures.stderr));

    let bless = std::env::var_os("WEFT_BLESS").is_some();
    let commands = readme_commands();
    let dir = root.join("docs/gallery");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("docs/gallery")
        .filter_map(|e| e.ok()?.file_name().to_str()?.strip_suffix(".png").map(str::to_string))
        .collect();
    files.sort();
    let mut names: Vec<String> = commands.iter().map(|c| c.name.clone()).collect();
    names.sort();
    let before = names.len();
    names.dedup();
    assert_eq!(before, names.len(), "two gallery commands write one picture");
    if !bless {
        assert_eq!(names, files, "the README's gallery commands and the pictures in docs/gallery/ differ");
    }
    let tmp = tempfile::tempdir().expect("temp dir");
    let mut failures = Vec::new();
    for c in &commands {
        let fresh = tmp.path().join(format!("{}.png", c.name));
        let mut args = c.args.clone();
        if !bless {
            let o = args.iter().position(|w| w == "-o").expect("-o") + 1;
            args[o] = fresh.to_string_lossy().into_owned();
        }
        let run = Command::new(env!("CARGO_BIN_EXE_weft")).args(&args).current_dir(&root).output().expect("run weft");
        if !run.status.success() {
            failures.push(format!(
                "{}: `weft {}` failed:\n{}",
                c.name,
                c.args.join(" "),
                String::from_utf8_lossy(&run.stderr)
            ));
            continue;
        }
        if bless {
            continue;
        }
        // Every frame of a turntable (an animated PNG), or the one picture.
        let got = Image::read_png_frames(&fresh).expect("read the fresh picture");
        let Ok(want) = Image::read_png_frames(&dir.join(format!("{}.png", c.name))) else {
            failures.push(format!("{}: docs/gallery/{}.png is missing or unreadable", c.name, c.name));
            continue;
        };
        if got.len() != want.len() {
            failures.push(format!("{}: {} frames, the file has {}", c.name, got.len(), want.len()));
            continue;
        }
        let frames = want.len();
        for (i, (got, want)) in got.iter().zip(&want).enumerate() {
            let frame = if frames > 1 { format!("{} frame {i}", c.name) } else { c.name.clone() };
            if (got.width, got.height) != (want.width, want.height) {
                failures
                    .push(format!("{frame}: {}x{}, the file is {}x{}", got.width, got.height, want.width, want.height));
                break;
            }
            let comparison = common::compare_images(want, got);
            if !comparison.passes() {
                failures.push(format!("{frame}: {comparison}"));
            }
        }
        eprintln!("{}: {frames} frame(s) compared", c.name);
    }
    assert!(
        failures.is_empty(),
        "gallery pictures differ (WEFT_BLESS=1 cargo test -p weft --test gallery, look, commit):\n{}",
        failures.join("\n")
    );
}

/// Fur's shells each composite five layers found along the view ray (issue 23): four shell
/// draws instead of twenty. The picture must stay the one the twenty single-layer shells
/// drew (`runtime/tests/reference/fur-20-shells-512.png`, `weft render materials/fur.toml
/// --size 512` with the fur.toml before the change): ꟻLIP at most 0.05, the issue's bound
/// (measured: 0.047), where five single-layer shells are at 0.21 and three shells of seven
/// layers at 0.064. Both at one sample per pixel and with the hard strand test (the
/// reference predates MSAA and the strand filter, issue 24): the comparison is of the
/// shells' compositing, not of anti-aliasing.
#[test]
fn fur_in_four_shells_draws_the_twenty_shell_picture() {
    let root = common::root();
    let tmp = tempfile::tempdir().expect("temp dir");
    let out = tmp.path().join("fur.png");
    let run = Command::new(env!("CARGO_BIN_EXE_weft"))
        .args(["render", "materials/fur.toml", "--size", "512", "--samples", "1", "--set", "strand_filter=0", "-o"])
        .arg(&out)
        .current_dir(&root)
        .output()
        .expect("run weft");
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let got = Image::read_png_linear(&out).expect("read the picture");
    let want = Image::read_png_linear(&root.join("runtime/tests/reference/fur-20-shells-512.png"))
        .expect("runtime/tests/reference/fur-20-shells-512.png");
    let flip = common::Flip::between(&want, &got);
    eprintln!("fur, 4 shells x 5 layers against 20 shells: {flip}");
    assert!(flip.mean <= 0.05, "fur drifted from the twenty-shell picture: {flip}");
}
