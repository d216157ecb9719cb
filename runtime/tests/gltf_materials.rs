//! glTF materials in (issue 25): the mapping of core metallic-roughness and the KHR cloth
//! extensions onto weft's materials, its warnings and errors, and a file drawn with its own
//! materials. Every file is generated here.

mod common;
mod data_uri;

use data_uri::base64;
use serde_json::{json, Value as Json};
use weft_runtime::gltf_material::{map_materials, Bake, MappedMaterial};
use weft_runtime::*;

/// The mapping of a file whose materials are `materials` (and `extra` merged into the root).
fn map(materials: Json, extra: Json) -> Result<Vec<MappedMaterial>, String> {
    let mut root =
        json!({"asset": {"version": "2.0"}, "materials": materials, "textures": [{"source": 0}, {"source": 0}]});
    if let (Some(r), Some(e)) = (root.as_object_mut(), extra.as_object()) {
        r.extend(e.clone());
    }
    let lib = common::library();
    let infos: Vec<&weft_runtime::manifest::MaterialInfo> = lib.materials().map(|m| &**m).collect();
    map_materials(&root, &infos)
}

fn param(m: &MappedMaterial, name: &str) -> Value {
    m.params.iter().rev().find(|(n, _)| *n == name).map(|(_, v)| *v).unwrap_or_else(|| panic!("no `{name}` in {m:?}"))
}

fn feature<'a>(m: &'a MappedMaterial, name: &str) -> Option<&'a str> {
    m.features.iter().rev().find(|(n, _)| *n == name).map(|(_, v)| v.as_str())
}

#[test]
fn core_metallic_roughness_maps_onto_the_standard() {
    let mapped = map(
        json!([{
            "name": "wool",
            "pbrMetallicRoughness": {
                "baseColorFactor": [0.8, 0.2, 0.1, 0.9], "metallicFactor": 0.25, "roughnessFactor": 0.3,
                "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"scale": [4, 2], "offset": [0.5, 0]}}},
                "metallicRoughnessTexture": {"index": 1}
            },
            "normalTexture": {"index": 1, "scale": 0.5},
            "occlusionTexture": {"index": 1, "strength": 0.75},
            "emissiveFactor": [1.0, 0.5, 0.0],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2.0}, "KHR_materials_clearcoat": {}},
            "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true
        }]),
        json!({}),
    )
    .expect("maps");
    let m = &mapped[0];
    assert_eq!((m.material.as_str(), m.name.as_str()), ("standard", "wool"));
    assert_eq!(param(m, "color"), Value::Vec4([0.8, 0.2, 0.1, 0.9]));
    assert_eq!(param(m, "metallic"), Value::F32(0.25));
    assert_eq!(param(m, "smoothness"), Value::F32(1.0 - 0.3), "smoothness is 1 - roughness");
    assert_eq!(param(m, "main_tiling"), Value::Vec4([4.0, 2.0, 0.5, 0.0]));
    assert_eq!(param(m, "normal_scale"), Value::F32(0.5));
    assert_eq!(param(m, "occlusion_strength"), Value::F32(0.75));
    assert_eq!(param(m, "emission_color"), Value::Vec4([2.0, 1.0, 0.0, 1.0]), "factor x strength");
    assert_eq!(param(m, "cutoff"), Value::F32(0.3));
    for (f, v) in [("alpha_mode", "cutout"), ("metallic_map", "on"), ("normal_map", "on"), ("emission", "on")] {
        assert_eq!(feature(m, f), Some(v), "{f}");
    }
    let slots: Vec<(&str, bool, Bake)> = m.textures.iter().map(|t| (t.slot.as_str(), t.srgb, t.bake)).collect();
    assert_eq!(
        slots,
        [
            ("albedo_map", true, Bake::None),
            ("metallic_gloss_map", false, Bake::MetallicRoughness { metallic: 0.25, roughness: 0.3 }),
            ("normal_map", false, Bake::None),
            ("occlusion_map", false, Bake::Occlusion),
        ]
    );
    let warnings = m.warnings.join("\n");
    assert!(warnings.contains("KHR_materials_clearcoat dropped"), "{warnings}");
    assert!(warnings.contains("doubleSided dropped"), "{warnings}");
    // BLEND is fade; an empty material is glTF's defaults (metallic 1, roughness 1).
    let mapped = map(json!([{"alphaMode": "BLEND"}, {}]), json!({})).expect("maps");
    assert_eq!(feature(&mapped[0], "alpha_mode"), Some("fade"));
    assert_eq!((param(&mapped[1], "metallic"), param(&mapped[1], "smoothness")), (Value::F32(1.0), Value::F32(0.0)));
    assert_eq!(mapped[1].name, "material 1");
    assert!(mapped[1].warnings.is_empty() && mapped[1].textures.is_empty());
}

#[test]
fn the_cloth_extensions_map_onto_satin_laser_and_velvet() {
    let mapped = map(
        json!([
            {"extensions": {"KHR_materials_sheen": {"sheenColorFactor": [0.9, 0.8, 0.7], "sheenRoughnessFactor": 0.1},
                "KHR_materials_anisotropy": {"anisotropyStrength": 0.0}}},
            {"extensions": {"KHR_materials_anisotropy": {"anisotropyStrength": 0.6, "anisotropyRotation": 1.0}}},
            {"extensions": {"KHR_materials_iridescence": {"iridescenceFactor": 0.8, "iridescenceIor": 1.5,
                "iridescenceThicknessMinimum": 200, "iridescenceThicknessMaximum": 600},
                "KHR_materials_sheen": {}}}
        ]),
        json!({"extensionsUsed": ["KHR_materials_sheen", "KHR_materials_anisotropy", "KHR_materials_iridescence"]}),
    )
    .expect("maps");
    let (sheen, aniso, film) = (&mapped[0], &mapped[1], &mapped[2]);
    assert_eq!((sheen.material.as_str(), feature(sheen, "sheen")), ("satin", Some("on")));
    assert_eq!(param(sheen, "sheen_color"), Value::Vec4([0.9, 0.8, 0.7, 1.0]));
    assert_eq!(param(sheen, "sheen_roughness"), Value::F32(0.3), "clamped into satin's range");
    assert!(sheen.warnings.iter().any(|w| w.contains("clamped to 0.3")), "{:?}", sheen.warnings);
    assert_eq!((aniso.material.as_str(), feature(aniso, "sheen")), ("satin", Some("off")));
    assert_eq!(param(aniso, "anisotropy"), Value::F32(0.6));
    let Value::F32(angle) = param(aniso, "thread_angle") else { panic!("an angle") };
    assert!((angle - 1.0f32.to_degrees()).abs() < 1e-4, "radians to degrees: {angle}");
    assert_eq!((film.material.as_str(), feature(film, "control")), ("laser", Some("thin_film")));
    for (p, v) in [("iridescence", 0.8), ("film_ior", 1.5), ("thickness_min", 200.0), ("thickness_max", 600.0)] {
        assert_eq!(param(film, p), Value::F32(v), "{p}");
    }
    assert!(film.warnings.iter().any(|w| w.contains("KHR_materials_sheen dropped")), "{:?}", film.warnings);
    // Sheen alone is velvet's: the material whose rows read it and nothing the file lacks.
    let mapped = map(
        json!([{"extensions": {"KHR_materials_sheen": {"sheenColorFactor": [0.5, 0.2, 0.3], "sheenRoughnessFactor": 0.1}}}]),
        json!({}),
    )
    .expect("maps");
    let pile = &mapped[0];
    assert_eq!(pile.material, "velvet", "{pile:?}");
    assert_eq!(param(pile, "sheen_color"), Value::Vec4([0.5, 0.2, 0.3, 1.0]));
    assert_eq!(param(pile, "sheen_roughness"), Value::F32(0.2), "clamped into velvet's range");
    assert!(pile.warnings.iter().any(|w| w.contains("clamped to 0.2")), "{:?}", pile.warnings);
}

#[test]
fn bad_materials_are_errors_that_say_where() {
    let cases = [
        (
            json!([{"pbrMetallicRoughness": {"metallicFactor": 1.5}}]),
            json!({}),
            "materials[0].pbrMetallicRoughness.metallicFactor = 1.5 is outside [0, 1]",
        ),
        (
            json!([{}, {"normalTexture": {"index": 7}}]),
            json!({}),
            "materials[1].normalTexture.index = 7, but the file has 2 textures",
        ),
        (json!([{"alphaMode": "CUTOUT"}]), json!({}), "alphaMode = `CUTOUT`; expected OPAQUE, MASK or BLEND"),
        (
            json!([{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1]}}]),
            json!({}),
            "baseColorFactor must be 4 numbers in [0, 1]",
        ),
        (json!([{"emissiveFactor": [0, 0, -1]}]), json!({}), "emissiveFactor must be 3 numbers"),
        (
            json!([]),
            json!({"extensionsRequired": ["KHR_draco_mesh_compression"]}),
            "requires `KHR_draco_mesh_compression`, which weft does not map",
        ),
    ];
    for (materials, extra, want) in cases {
        let e = map(materials, extra).expect_err(want);
        assert!(e.contains(want), "{e}\nwanted: {want}");
    }
}

/// Two quads side by side (x < 0: material 0, x > 0: material 1), facing +z, and `materials`.
fn two_quads(materials: Json, textures: Json, images: Json) -> String {
    let quad = |x0: f32| [[x0, -0.5, 0.0], [x0 + 0.9, -0.5, 0.0], [x0 + 0.9, 0.5, 0.0], [x0, 0.5, 0.0]];
    let positions: Vec<[f32; 3]> = quad(-0.95).into_iter().chain(quad(0.05)).collect();
    let normals = [[0.0f32, 0.0, 1.0]; 8];
    let uvs: Vec<[f32; 2]> = (0..2).flat_map(|_| [[0.0f32, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]]).collect();
    let indices: [u16; 6] = [0, 1, 2, 0, 2, 3];
    let mut bytes: Vec<u8> = Vec::new();
    bytes.extend(positions.iter().flatten().flat_map(|f| f.to_le_bytes()));
    bytes.extend(normals.iter().flatten().flat_map(|f| f.to_le_bytes()));
    bytes.extend(uvs.iter().flatten().flat_map(|f| f.to_le_bytes()));
    bytes.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    let prim = |first: usize, material: usize| json!({"attributes": {"POSITION": first, "NORMAL": first + 1, "TEXCOORD_0": first + 2}, "indices": 6, "material": material});
    let view = |offset: usize, len: usize| json!({"buffer": 0, "byteOffset": offset, "byteLength": len});
    let acc = |view: usize, offset: usize, count: usize, ty: &str, ct: u32| json!({"bufferView": view, "byteOffset": offset, "componentType": ct, "count": count, "type": ty});
    let position = |offset| {
        let mut a = acc(0, offset, 4, "VEC3", 5126);
        let (lo, hi) = if offset == 0 { (-0.95, -0.05) } else { (0.05, 0.95) };
        a["min"] = json!([lo, -0.5, 0.0]);
        a["max"] = json!([hi, 0.5, 0.0]);
        a
    };
    json!({
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [prim(0, 0), prim(3, 1)]}],
        "buffers": [{"byteLength": bytes.len(), "uri": format!("data:application/octet-stream;base64,{}", base64(&bytes))}],
        "bufferViews": [view(0, 96), view(96, 96), view(192, 64), view(256, 12)],
        "accessors": [
            position(0), acc(1, 0, 4, "VEC3", 5126), acc(2, 0, 4, "VEC2", 5126),
            position(48), acc(1, 48, 4, "VEC3", 5126), acc(2, 32, 4, "VEC2", 5126),
            acc(3, 0, 6, "SCALAR", 5123)
        ],
        "materials": materials, "textures": textures, "images": images
    })
    .to_string()
}

/// A 2x2 PNG of one colour, as a data URI.
fn png_uri(rgba: [u8; 4]) -> String {
    let mut out = Vec::new();
    {
        let mut e = png::Encoder::new(&mut out, 2, 2);
        e.set_color(png::ColorType::Rgba);
        e.set_depth(png::BitDepth::Eight);
        let mut w = e.write_header().expect("header");
        w.write_image_data(&rgba.repeat(4)).expect("pixels");
    }
    format!("data:image/png;base64,{}", base64(&out))
}

#[test]
fn a_gltf_draws_each_part_with_its_own_material() {
    let gpu = common::gpu();
    let lib = common::library();
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("two.gltf");
    let text = two_quads(
        json!([
            {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.05, 0.05, 1], "metallicFactor": 0, "roughnessFactor": 0.8}},
            {"name": "green map", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0, "roughnessFactor": 0.8}}
        ]),
        json!([{"source": 0}]),
        json!([{"uri": png_uri([20, 200, 20, 255])}]),
    );
    std::fs::write(&path, text).expect("write");
    let file = load_gltf(&gpu, &lib, &path).expect("loads");
    assert_eq!(file.parts.len(), 2, "one part per material");
    assert!(file.warnings.is_empty(), "{:?}", file.warnings);
    let mut scene = Scene::new(Camera::ortho_front());
    for (mesh, m) in file.parts {
        scene.add(mesh, m);
    }
    let img = Renderer::new(&gpu).expect("renderer").render(&lib, &scene, 64, 64).expect("render");
    let (left, right) = (img.pixel(16, 32), img.pixel(48, 32));
    assert!(left[0] > 3.0 * left[1] && left[0] > 3.0 * left[2], "the red factor: {left:?}");
    assert!(right[1] > 3.0 * right[0] && right[1] > 3.0 * right[2], "the green texture: {right:?}");
    assert_eq!(img.pixel(32, 4)[3], 0.0, "nothing drawn outside the quads");
}

#[test]
fn a_broken_gltf_material_is_an_error_naming_the_file() {
    let gpu = common::gpu();
    let lib = common::library();
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = [
        (
            json!([{}, {"pbrMetallicRoughness": {"roughnessFactor": -1}}]),
            json!([]),
            json!([]),
            "roughnessFactor = -1 is outside",
        ),
        (
            json!([{}, {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]),
            json!([{"source": 0}]),
            json!([{"uri": "missing.png"}]),
            "missing.png",
        ),
        (
            json!([{}, {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]),
            json!([{"source": 0}]),
            json!([{"uri": "data:image/png;base64,AAAA"}]),
            "texture 0",
        ),
    ];
    for (i, (materials, textures, images, want)) in cases.into_iter().enumerate() {
        let path = dir.path().join(format!("bad{i}.gltf"));
        std::fs::write(&path, two_quads(materials, textures, images)).expect("write");
        let e = load_gltf(&gpu, &lib, &path).err().unwrap_or_else(|| panic!("case {i} loads"));
        let text = e.to_string();
        assert!(text.contains(want) && text.contains(&format!("bad{i}.gltf")), "case {i}: {text}");
    }
}

/// `m` exported, written as a `.glb` on a small sphere (without the exact weft entry when
/// `exact` is false) and loaded back: the instance the file's material becomes.
fn round_trip(gpu: &Gpu, lib: &Library, m: &MaterialInstance, exact: bool) -> MaterialInstance {
    use weft_runtime::gltf_material::{export_material, glb, WEFT_EXTENSION};
    let mut exported = export_material(m).expect("exports");
    if !exact {
        exported.json["extensions"].as_object_mut().expect("extensions").remove(WEFT_EXTENSION);
        exported.extensions.retain(|e| *e != WEFT_EXTENSION);
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("m.glb");
    std::fs::write(&path, glb(&Mesh::uv_sphere(8, 4), &exported)).expect("write");
    let mut file = load_gltf(gpu, lib, &path).expect("loads back");
    assert_eq!(file.parts.len(), 1);
    file.parts.remove(0).1
}

#[test]
fn every_material_comes_back_exactly_through_the_weft_entry() {
    let gpu = common::gpu();
    let lib = common::library();
    for name in ["standard", "satin", "laser", "glitter", "gauze", "fur", "velvet", "denim"] {
        let mut m = lib.instance(name).expect("bundled");
        // Off-default values, so that a value left at its default would show.
        for p in m.info.params.clone() {
            if let Ok(Value::F32(x)) = m.get(&p.name) {
                let _ = m.set(&p.name, x * 0.75 + 0.01);
            }
        }
        let back = round_trip(&gpu, &lib, &m, true);
        assert_eq!(back.name(), name);
        assert_eq!(back.variant_key(), m.variant_key(), "{name}");
        for p in &m.info.params {
            assert_eq!(back.get(&p.name).ok(), m.get(&p.name).ok(), "{name}.{}", p.name);
        }
    }
}

#[test]
fn without_the_weft_entry_satin_comes_back_through_sheen_and_anisotropy() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut m = lib.instance("satin").expect("satin");
    m.set_feature("sheen", "on").expect("sheen");
    for (p, v) in [
        ("sheen_color", "0.6,0.5,0.4"),
        ("sheen_roughness", "0.45"),
        ("anisotropy", "0.5"),
        ("thread_angle", "30"),
        ("smoothness", "0.6"),
        ("color", "0.3,0.1,0.2"),
    ] {
        m.set_text(p, v).expect(p);
    }
    let back = round_trip(&gpu, &lib, &m, false);
    assert_eq!((back.name(), back.feature("sheen").ok()), ("satin", Some("on")));
    let near = |p: &str| match (back.get(p).expect(p), m.get(p).expect(p)) {
        (Value::F32(a), Value::F32(b)) => (a - b).abs() < 1e-4,
        (Value::Vec4(a), Value::Vec4(b)) => a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-4),
        (a, b) => a == b,
    };
    for p in ["sheen_color", "sheen_roughness", "anisotropy", "thread_angle", "smoothness", "color", "metallic"] {
        assert!(near(p), "{p}: {:?} against {:?}", back.get(p), m.get(p));
    }
    // What glTF cannot say comes back at satin's defaults.
    let fresh = lib.instance("satin").expect("satin");
    assert_eq!(back.get("warp_weight").ok(), fresh.get("warp_weight").ok());
}

#[test]
fn without_the_weft_entry_laser_comes_back_as_its_thin_film() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut m = lib.instance("laser").expect("laser");
    m.set_feature("control", "thin_film").expect("thin film");
    for (p, v) in [("film_ior", "1.6"), ("thickness_min", "150"), ("thickness_max", "700"), ("iridescence", "0.7")] {
        m.set_text(p, v).expect(p);
    }
    let back = round_trip(&gpu, &lib, &m, false);
    assert_eq!((back.name(), back.feature("control").ok()), ("laser", Some("thin_film")));
    for p in ["film_ior", "thickness_min", "thickness_max", "iridescence"] {
        assert_eq!(back.get(p).ok(), m.get(p).ok(), "{p}");
    }
}

#[test]
fn an_entry_naming_a_material_the_library_lacks_falls_back_to_the_gltf_form() {
    use weft_runtime::gltf_material::{export_material, glb, WEFT_EXTENSION};
    let gpu = common::gpu();
    let lib = common::library();
    let mut m = lib.instance("satin").expect("satin");
    m.set_feature("sheen", "on").expect("sheen");
    let mut exported = export_material(&m).expect("exports");
    exported.json["extensions"][WEFT_EXTENSION]["material"] = "corduroy".into();
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("corduroy.glb");
    std::fs::write(&path, glb(&Mesh::uv_sphere(8, 4), &exported)).expect("write");
    let file = load_gltf(&gpu, &lib, &path).expect("loads");
    assert_eq!(file.parts[0].1.name(), "satin", "the KHR form, mapped");
    assert_eq!(file.parts[0].1.feature("sheen").ok(), Some("on"));
    assert!(
        file.warnings.iter().any(|w| w.contains("names `corduroy`, which the library lacks")),
        "{:?}",
        file.warnings
    );
}
