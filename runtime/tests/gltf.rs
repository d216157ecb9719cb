//! glTF 2.0 loading: attributes, node transforms, MikkTSpace tangents when missing.

mod data_uri;

use data_uri::base64;
use weft_runtime::Mesh;

/// A unit quad in XY (two triangles) without tangents, under a node that translates it by
/// (0, 0, 2) and scales it by 2, with the buffer embedded as a data URI.
fn quad_gltf() -> String {
    let positions: [[f32; 3]; 4] = [[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.5, 0.5, 0.0], [-0.5, 0.5, 0.0]];
    let normals: [[f32; 3]; 4] = [[0.0, 0.0, 1.0]; 4];
    let uvs: [[f32; 2]; 4] = [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
    let indices: [u16; 6] = [0, 1, 2, 0, 2, 3];
    let mut bytes: Vec<u8> = Vec::new();
    bytes.extend(positions.iter().flatten().flat_map(|f| f.to_le_bytes()));
    bytes.extend(normals.iter().flatten().flat_map(|f| f.to_le_bytes()));
    bytes.extend(uvs.iter().flatten().flat_map(|f| f.to_le_bytes()));
    bytes.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    let b64 = base64(&bytes);
    format!(
        r#"{{
  "asset": {{"version": "2.0"}},
  "scene": 0,
  "scenes": [{{"nodes": [0]}}],
  "nodes": [{{"mesh": 0, "translation": [0, 0, 2], "scale": [2, 2, 2]}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}, "indices": 3}}]}}],
  "buffers": [{{"byteLength": {len}, "uri": "data:application/octet-stream;base64,{b64}"}}],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": 48}},
    {{"buffer": 0, "byteOffset": 48, "byteLength": 48}},
    {{"buffer": 0, "byteOffset": 96, "byteLength": 32}},
    {{"buffer": 0, "byteOffset": 128, "byteLength": 12}}
  ],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]}},
    {{"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"}},
    {{"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"}},
    {{"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}}
  ]
}}"#,
        len = bytes.len()
    )
}

#[test]
fn gltf_quad_loads_with_transform_and_generated_tangents() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("quad.gltf");
    std::fs::write(&path, quad_gltf()).expect("write");
    let mesh = Mesh::from_gltf(&path).expect("loads");
    assert_eq!(mesh.indices.len(), 6);
    for v in &mesh.vertices {
        assert!((v.position[2] - 2.0).abs() < 1e-5, "translated");
        assert!(v.position[0].abs() <= 1.0 + 1e-5 && v.position[0].abs() > 0.99, "scaled by 2");
        // u grows with +x (uv (0,1) at x=-0.5, (1,1) at x=+0.5): MikkTSpace tangent is +X.
        assert!((v.tangent[0] - 1.0).abs() < 1e-3 && v.tangent[1].abs() < 1e-3, "tangent {:?}", v.tangent);
        assert_eq!(v.normal, [0.0, 0.0, 1.0]);
    }
}

#[test]
fn broken_gltf_is_an_error() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("broken.gltf");
    std::fs::write(&path, "{ \"asset\": ").expect("write");
    assert!(matches!(Mesh::from_gltf(&path), Err(weft_runtime::Error::Mesh { .. })));
}
