//! Linear OpenEXR output and input: half floats round-trip, layers keep their names, and bad
//! files or paths are errors, never panics.

use weft_runtime::texture::{read_exr, write_exr};
use weft_runtime::{Error, Image};

fn ramp(width: u32, height: u32, scale: f32) -> Image {
    let rgba = (0..width * height)
        .map(|i| {
            let (x, y) = ((i % width) as f32, (i / width) as f32);
            [x * scale, y * scale, 4.0 * scale, 0.5]
        })
        .collect();
    Image { width, height, rgba }
}

#[test]
fn layers_round_trip_as_half_floats() {
    let tmp = tempfile::tempdir().expect("temp dir");
    // Radiance above 1 survives: nothing is clamped or tone-mapped.
    let (beauty, albedo) = (ramp(7, 5, 1.75), ramp(7, 5, 0.125));
    let path = tmp.path().join("two.exr");
    write_exr(&path, &[("beauty", &beauty), ("albedo", &albedo)]).expect("write");
    let layers = read_exr(&path).expect("read");
    assert_eq!(layers.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), ["beauty", "albedo"]);
    for ((_, got), want) in layers.iter().zip([&beauty, &albedo]) {
        assert_eq!((got.width, got.height), (7, 5));
        for (g, w) in got.rgba.iter().zip(&want.rgba) {
            for c in 0..4 {
                // These values are exact in f16 (multiples of 1/8 below 2048).
                assert_eq!(g[c], w[c], "{g:?} vs {w:?}");
            }
        }
    }
    // One layer is a plain RGBA image, without a layer name.
    let single = tmp.path().join("one.exr");
    write_exr(&single, &[("beauty", &beauty)]).expect("write");
    let layers = read_exr(&single).expect("read");
    assert_eq!(layers.len(), 1);
    assert_eq!(layers[0].0, "");
    assert_eq!(layers[0].1.pixel(6, 4), [6.0 * 1.75, 4.0 * 1.75, 7.0, 0.5]);
}

#[test]
fn bad_files_and_paths_are_errors() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let garbage = tmp.path().join("garbage.exr");
    std::fs::write(&garbage, b"v/1\x01 this is not an image").expect("write");
    assert!(matches!(read_exr(&garbage), Err(Error::Exr { .. })), "{:?}", read_exr(&garbage).map(|l| l.len()));
    let empty = tmp.path().join("empty.exr");
    std::fs::write(&empty, b"").expect("write");
    assert!(read_exr(&empty).is_err());
    assert!(read_exr(&tmp.path().join("missing.exr")).is_err());
    // A directory is neither read nor replaced.
    assert!(read_exr(tmp.path()).is_err());
    assert!(write_exr(tmp.path(), &[("beauty", &ramp(2, 2, 1.0))]).is_err());
    // Layers of different sizes, and no layer at all.
    let out = tmp.path().join("out.exr");
    assert!(write_exr(&out, &[("a", &ramp(2, 2, 1.0)), ("b", &ramp(3, 2, 1.0))]).is_err());
    assert!(write_exr(&out, &[]).is_err());
    assert!(!out.exists(), "a refused write leaves nothing");
}
