//! Hostile files given to the runtime's loaders: glTF with cycles, out-of-range accessors,
//! empty buffers, quantised positions and device-node buffers; PNGs that decode to huge
//! images; FIFOs and `/dev/zero` as inputs; damaged libraries; non-finite values. Each must
//! be an `Err` that names the problem, quickly, without allocating the world.

mod common;
mod data_uri;

use data_uri::base64;
use std::path::Path;
use std::time::{Duration, Instant};
use weft_runtime::{Error, Mesh, Pixels};

/// One triangle: three f32 positions, then three u16 indices (padded to 4 bytes).
fn triangle_bytes() -> Vec<u8> {
    let mut b = Vec::new();
    for v in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        for c in v {
            b.extend_from_slice(&c.to_le_bytes());
        }
    }
    for i in [0u16, 1, 2, 0] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b
}

/// A glTF document over `triangle_bytes()`; `edit` changes its JSON before writing.
fn gltf(dir: &Path, name: &str, edit: impl FnOnce(&mut serde_json::Value)) -> std::path::PathBuf {
    let data = triangle_bytes();
    let mut doc = serde_json::json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": data.len(), "uri": format!("data:application/octet-stream;base64,{}", base64(&data))}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 0.0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
        ]
    });
    edit(&mut doc);
    let path = dir.join(name);
    std::fs::write(&path, serde_json::to_string(&doc).expect("json")).expect("write");
    path
}

fn mesh_error(path: &Path) -> String {
    let start = Instant::now();
    let r = Mesh::from_gltf(path);
    assert!(start.elapsed() < Duration::from_secs(20), "{} took {:?}", path.display(), start.elapsed());
    match r {
        Ok(m) => panic!("{} loaded ({} vertices); it must be refused", path.display(), m.vertices.len()),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_valid_triangle_loads() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let m = Mesh::from_gltf(&gltf(tmp.path(), "ok.gltf", |_| {})).expect("loads");
    assert_eq!(m.indices.len(), 3);
}

#[test]
fn malformed_gltf_files_are_errors_naming_the_part() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let d = tmp.path();
    type Edit = Box<dyn FnOnce(&mut serde_json::Value)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        ("cycle.gltf", Box::new(|j| j["nodes"][0]["children"] = serde_json::json!([0])), "node 0 is reached twice"),
        (
            "two_nodes_cycle.gltf",
            Box::new(|j| j["nodes"] = serde_json::json!([{"mesh": 0, "children": [1]}, {"children": [0]}])),
            "reached twice",
        ),
        ("indices_past_end.gltf", Box::new(|j| j["accessors"][1]["count"] = serde_json::json!(300)), "accessor 1"),
        (
            "index_past_vertices.gltf",
            Box::new(|j| {
                let mut data = triangle_bytes();
                data[36..38].copy_from_slice(&7u16.to_le_bytes());
                j["buffers"][0]["uri"] = format!("data:application/octet-stream;base64,{}", base64(&data)).into();
            }),
            "index 7 is past the last of its 3 vertices",
        ),
        ("empty_buffer.gltf", Box::new(|j| j["buffers"][0]["byteLength"] = serde_json::json!(0)), "buffer 0 is empty"),
        (
            "u8_positions.gltf",
            Box::new(|j| j["accessors"][0]["componentType"] = serde_json::json!(5121)),
            "accessor 0 (Positions",
        ),
        (
            "view_past_buffer.gltf",
            Box::new(|j| j["bufferViews"][1]["byteLength"] = serde_json::json!(4000)),
            "runs past the end of buffer 0",
        ),
        (
            "dev_zero_buffer.gltf",
            Box::new(|j| j["buffers"][0]["uri"] = serde_json::json!("/dev/zero")),
            "not a regular file",
        ),
        (
            "missing_buffer_file.gltf",
            Box::new(|j| j["buffers"][0]["uri"] = serde_json::json!("nowhere.bin")),
            "nowhere.bin",
        ),
        (
            "bad_percent.gltf",
            Box::new(|j| j["buffers"][0]["uri"] = serde_json::json!("bad%ZZ.bin")),
            "not valid percent-encoded",
        ),
        (
            "http_buffer.gltf",
            Box::new(|j| j["buffers"][0]["uri"] = serde_json::json!("http://example.com/x.bin")),
            "unsupported URI",
        ),
    ];
    for (name, edit, expect) in cases {
        let err = mesh_error(&gltf(d, name, edit));
        eprintln!("{name}: {err}");
        assert!(err.contains(expect), "{name}: expected `{expect}` in: {err}");
    }
}

#[test]
fn special_files_as_meshes_and_textures_are_refused_without_blocking() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let fifo = tmp.path().join("pipe.glb");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().expect("mkfifo").success());
    let err = mesh_error(&fifo);
    assert!(err.contains("FIFO"), "{err}");
    let err = Pixels::from_png(&fifo).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(err.contains("FIFO"), "{err}");
    let err = Pixels::from_png(Path::new("/dev/zero")).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(err.contains("a device"), "{err}");
    let err = mesh_error(Path::new("/dev/zero"));
    assert!(err.contains("a device"), "{err}");
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    !c
}

/// A valid 1x1 PNG whose header is then rewritten to claim `w` x `h` (CRC fixed).
fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, 1, 1);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut wr = enc.write_header().expect("header");
        wr.write_image_data(&[255, 0, 0, 255]).expect("data");
    }
    // IHDR data starts at 16 (8 signature + 4 length + 4 type); CRC covers type + data.
    bytes[16..20].copy_from_slice(&w.to_be_bytes());
    bytes[20..24].copy_from_slice(&h.to_be_bytes());
    let crc = crc32(&bytes[12..29]);
    bytes[29..33].copy_from_slice(&crc.to_be_bytes());
    bytes
}

#[test]
fn png_sizes_are_checked_before_decoding() {
    assert!(Pixels::from_png_bytes(&png_claiming(1, 1), "ok.png").is_ok());
    for (w, h) in [(16384, 16384), (8193, 1), (1, 100_000)] {
        let start = Instant::now();
        let err = Pixels::from_png_bytes(&png_claiming(w, h), "huge.png").err().map(|e| e.to_string());
        let err = err.unwrap_or_else(|| panic!("{w}x{h} decoded"));
        assert!(err.contains("not a supported size") && err.contains("8192"), "{err}");
        assert!(start.elapsed() < Duration::from_secs(2), "{w}x{h}: {:?}", start.elapsed());
    }
}

#[test]
fn non_finite_values_are_refused_for_every_type() {
    let lib = common::library();
    let mut m = lib.instance("standard").expect("instance");
    for (name, value) in [
        ("color", weft_runtime::Value::Vec4([f32::NAN; 4])),
        ("color", weft_runtime::Value::Vec4([0.0, f32::INFINITY, 0.0, 1.0])),
        ("emission_color", weft_runtime::Value::Vec3([f32::NEG_INFINITY, 0.0, 0.0])),
        ("smoothness", weft_runtime::Value::F32(f32::NAN)),
    ] {
        match m.set(name, value) {
            Err(Error::NotFinite { .. }) => {}
            other => panic!("{name} = {value:?}: expected NotFinite, got {other:?}"),
        }
    }
    assert!(m.set_text("color", "nan,0,0,1").is_err());
    assert!(m.set("color", weft_runtime::Value::Vec4([0.5, 0.5, 0.5, 1.0])).is_ok());
}

#[test]
fn a_damaged_shader_file_is_reported_with_its_name() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let lib_dir = tmp.path().join("lib");
    let options = weft_compiler::Options { targets: vec![weft_compiler::Target::Wgsl], ..Default::default() };
    weft_compiler::library::build_files(&[common::root().join("materials/standard.toml")], &lib_dir, &options)
        .unwrap_or_else(|f| panic!("{}", f.render()));
    let lib = weft_runtime::Library::open(&lib_dir).expect("opens");
    let m = lib.instance("standard").expect("instance");
    let variant = m.variant().expect("variant");
    let index = variant.files.wgsl.expect("wgsl");
    let rel = m.info.path(index).expect("in the file table");
    assert!(lib.read_material_file(&m.info, index).is_ok());
    let path = lib_dir.join(&rel);
    let mut bytes = std::fs::read(&path).expect("read");
    bytes[10] ^= 1;
    std::fs::write(&path, bytes).expect("damage");
    match lib.read_material_file(&m.info, index) {
        Err(e @ Error::Damaged { .. }) => assert!(e.to_string().contains(&rel), "{e}"),
        other => panic!("expected Damaged, got {:?}", other.map(|(_, b)| b.len())),
    }
    // Drawing it reports the same, through the renderer.
    let gpu = common::gpu();
    let mut scene = weft_runtime::Scene::new(weft_runtime::Camera::perspective_default());
    scene.add(std::sync::Arc::new(Mesh::cube()), m);
    let mut renderer = weft_runtime::Renderer::new(&gpu).expect("renderer");
    match renderer.render(&lib, &scene, 16, 16) {
        Err(Error::Damaged { .. }) => {}
        other => panic!("expected Damaged from render, got {:?}", other.map(|i| i.width)),
    }
    // Paths leaving the library are refused before any read.
    for bad in ["../manifest.json", "/etc/passwd", ""] {
        assert!(lib.read_file(bad).is_err(), "{bad}");
    }
}
