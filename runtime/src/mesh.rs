//! Meshes: procedural (UV sphere, plane, cube, draped cloth) and glTF 2.0, with tangent
//! frames right for anisotropic materials (tangents along +U, `w` = handedness so that
//! `cross(N, T) * w` points along +V; MikkTSpace when a glTF file has none).

use crate::error::{Error, Result};
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use std::f32::consts::PI;
use std::path::Path;

/// One vertex, in the layout of the manifest's `vertex_layout`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    /// xyz along +U, w handedness.
    pub tangent: [f32; 4],
    pub uv0: [f32; 2],
    pub uv1: [f32; 2],
}

impl Vertex {
    pub const ATTRIBUTES: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
        0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32x2, 4 => Float32x2
    ];

    pub fn layout() -> wgpu::VertexBufferLayout<'static> {
        wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &Self::ATTRIBUTES,
        }
    }
}

/// Triangles (counter-clockwise front faces).
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
}

fn v(p: Vec3, n: Vec3, t: Vec4, uv: Vec2) -> Vertex {
    Vertex { position: p.into(), normal: n.into(), tangent: t.into(), uv0: uv.into(), uv1: uv.into() }
}

impl Mesh {
    /// The unit sphere at the origin. u runs around the equator, v from the south pole (0)
    /// to the north pole (1, +Y).
    pub fn uv_sphere(segments: u32, rings: u32) -> Mesh {
        let (segments, rings) = (segments.max(3), rings.max(2));
        let mut m = Mesh::default();
        for r in 0..=rings {
            let vcoord = r as f32 / rings as f32;
            let theta = (1.0 - vcoord) * PI; // polar angle from +Y
            for s in 0..=segments {
                let u = s as f32 / segments as f32;
                let phi = u * 2.0 * PI;
                let n = Vec3::new(theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin());
                let t = Vec3::new(-phi.sin(), 0.0, -phi.cos());
                m.vertices.push(v(n, n, t.extend(1.0), Vec2::new(u, vcoord)));
            }
        }
        let row = segments + 1;
        for r in 0..rings {
            for s in 0..segments {
                let a = r * row + s;
                let (b, c, d) = (a + 1, a + row, a + row + 1);
                m.indices.extend_from_slice(&[a, b, d, a, d, c]);
            }
        }
        m
    }

    /// A square in the XY plane, [-1, 1]^2, facing +Z, `n` x `n` quads.
    pub fn plane(n: u32) -> Mesh {
        Self::grid(n, |x, y| (Vec3::new(x, y, 0.0), Vec3::X, Vec3::Y))
    }

    /// A cloth-like draped square: folds in z, falling toward the bottom edge.
    pub fn cloth(n: u32) -> Mesh {
        Self::grid(n, |x, y| {
            let sag = 0.5 * (1.0 - y); // folds deepen toward the hem
            let z = 0.12 * sag * (4.0 * x).sin() + 0.05 * (2.0 * x + 3.0 * y).cos();
            let dzdx = 0.12 * sag * 4.0 * (4.0 * x).cos() - 0.1 * (2.0 * x + 3.0 * y).sin();
            let dzdy = -0.06 * (4.0 * x).sin() - 0.15 * (2.0 * x + 3.0 * y).sin();
            (Vec3::new(x, y, z), Vec3::new(1.0, 0.0, dzdx), Vec3::new(0.0, 1.0, dzdy))
        })
    }

    /// A grid over [-1, 1]^2 given position and its u / v derivatives at (x, y).
    fn grid(n: u32, f: impl Fn(f32, f32) -> (Vec3, Vec3, Vec3)) -> Mesh {
        let n = n.max(1);
        let mut m = Mesh::default();
        for j in 0..=n {
            for i in 0..=n {
                let (u, vv) = (i as f32 / n as f32, j as f32 / n as f32);
                let (p, du, dv) = f(2.0 * u - 1.0, 2.0 * vv - 1.0);
                let normal = du.cross(dv).normalize();
                let t = (du - normal * du.dot(normal)).normalize();
                let w = if normal.cross(t).dot(dv) >= 0.0 { 1.0 } else { -1.0 };
                m.vertices.push(v(p, normal, t.extend(w), Vec2::new(u, vv)));
            }
        }
        let row = n + 1;
        for j in 0..n {
            for i in 0..n {
                let a = j * row + i;
                m.indices.extend_from_slice(&[a, a + 1, a + row + 1, a, a + row + 1, a + row]);
            }
        }
        m
    }

    /// A cube [-1, 1]^3, each face with its own UVs and tangents.
    pub fn cube() -> Mesh {
        let mut m = Mesh::default();
        let faces = [
            (Vec3::Z, Vec3::X),
            (-Vec3::Z, -Vec3::X),
            (Vec3::X, -Vec3::Z),
            (-Vec3::X, Vec3::Z),
            (Vec3::Y, Vec3::X),
            (-Vec3::Y, Vec3::X),
        ];
        for (n, t) in faces {
            let b = n.cross(t);
            let base = m.vertices.len() as u32;
            for (u, vv) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                let p = n + t * (2.0 * u - 1.0) + b * (2.0 * vv - 1.0);
                m.vertices.push(v(p, n, t.extend(1.0), Vec2::new(u, vv)));
            }
            m.indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
        m
    }

    /// Loads every mesh of a glTF 2.0 file (`.gltf` or `.glb`) with node transforms applied:
    /// positions, normals, uv0, uv1 and tangents (MikkTSpace when the file has none).
    /// The mesh a command line or a UI names: `sphere` (the unit sphere, 128 x 64), `plane`,
    /// `cube`, `cloth`, or a `.gltf` / `.glb` file.
    pub fn from_spec(spec: &str) -> Result<Mesh> {
        Ok(match spec {
            "sphere" => Mesh::uv_sphere(128, 64),
            "plane" => Mesh::plane(32),
            "cube" => Mesh::cube(),
            "cloth" => Mesh::cloth(96),
            path if path.ends_with(".gltf") || path.ends_with(".glb") => Mesh::from_gltf(Path::new(path))?,
            other => {
                return Err(Error::Invalid(format!(
                    "unknown mesh `{other}`; expected sphere, plane, cube, cloth or a .gltf/.glb file"
                )))
            }
        })
    }

    pub fn from_gltf(path: &Path) -> Result<Mesh> {
        let file = GltfFile::read(path)?;
        let mut out = Mesh::default();
        file.walk(|_, part, world| {
            if out.vertices.len() + part.vertices.len() > MAX_VERTICES {
                return Err(format!("more than {MAX_VERTICES} vertices in all"));
            }
            out.append(&part, world);
            Ok(())
        })?;
        if out.indices.is_empty() {
            return Err(file.error("no triangle meshes".into()));
        }
        Ok(out)
    }

    /// The triangles of a glTF file grouped by the `materials` index their primitives name
    /// (`None`: glTF's default material), in order of first appearance, with node
    /// transforms applied: what [`crate::gltf_material::load_gltf`] draws.
    pub fn gltf_parts(file: &GltfFile) -> Result<Vec<(Option<usize>, Mesh)>> {
        let mut parts: Vec<(Option<usize>, Mesh)> = Vec::new();
        let mut total = 0;
        file.walk(|material, part, world| {
            total += part.vertices.len();
            if total > MAX_VERTICES {
                return Err(format!("more than {MAX_VERTICES} vertices in all"));
            }
            let i = match parts.iter().position(|(m, _)| *m == material) {
                Some(i) => i,
                None => {
                    parts.push((material, Mesh::default()));
                    parts.len() - 1
                }
            };
            parts[i].1.append(&part, world);
            Ok(())
        })?;
        if parts.is_empty() {
            return Err(file.error("no triangle meshes".into()));
        }
        Ok(parts)
    }

    fn append(&mut self, part: &Mesh, world: Mat4) {
        let base = self.vertices.len() as u32;
        let nm = Mat3::from_mat4(world).inverse().transpose();
        let flip = Mat3::from_mat4(world).determinant() < 0.0;
        for vx in &part.vertices {
            let mut o = *vx;
            o.position = world.transform_point3(Vec3::from(vx.position)).into();
            o.normal = (nm * Vec3::from(vx.normal)).normalize_or_zero().into();
            let t = Mat3::from_mat4(world) * Vec3::from_slice(&vx.tangent[..3]);
            let w = if flip { -vx.tangent[3] } else { vx.tangent[3] };
            o.tangent = t.normalize_or_zero().extend(w).into();
            self.vertices.push(o);
        }
        for tri in part.indices.chunks_exact(3) {
            if flip {
                self.indices.extend_from_slice(&[base + tri[0], base + tri[2], base + tri[1]]);
            } else {
                self.indices.extend(tri.iter().map(|i| base + i));
            }
        }
    }

    /// Centre of the bounding box (for draw-order sorting).
    pub fn center(&self) -> Vec3 {
        let (mut lo, mut hi) = (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN));
        for vx in &self.vertices {
            lo = lo.min(Vec3::from(vx.position));
            hi = hi.max(Vec3::from(vx.position));
        }
        if self.vertices.is_empty() {
            Vec3::ZERO
        } else {
            (lo + hi) * 0.5
        }
    }
}

/// The largest node depth and vertex count the runtime loads from a glTF file.
pub const MAX_NODE_DEPTH: usize = 256;
pub const MAX_VERTICES: usize = 16 << 20;

/// A glTF file as read, with its buffers (within the runtime's bounds).
pub struct GltfFile {
    pub path: std::path::PathBuf,
    /// The file's bytes (the JSON, or the GLB).
    pub bytes: Vec<u8>,
    pub gltf: gltf::Gltf,
    pub buffers: Vec<gltf::buffer::Data>,
}

impl GltfFile {
    /// Reads and parses `path` and every buffer it names.
    pub fn read(path: &Path) -> Result<GltfFile> {
        let err = |m: String| Error::Mesh { path: path.display().to_string(), message: m };
        let bytes = crate::files::read_bounded(path, crate::files::MAX_GLTF_BYTES)?;
        let gltf = gltf::Gltf::from_slice(&bytes).map_err(|e| err(e.to_string()))?;
        let buffers = gltf_buffers(&gltf, path).map_err(err)?;
        Ok(GltfFile { path: path.to_path_buf(), bytes, gltf, buffers })
    }

    /// An error about this file.
    pub fn error(&self, message: String) -> Error {
        Error::Mesh { path: self.path.display().to_string(), message }
    }

    /// Calls `each(material, primitive, world)` for every triangle primitive of the default
    /// scene, walking its node tree (a node reached twice, or deeper than
    /// [`MAX_NODE_DEPTH`], is an error).
    fn walk(&self, mut each: impl FnMut(Option<usize>, Mesh, Mat4) -> std::result::Result<(), String>) -> Result<()> {
        let err = |m: String| self.error(m);
        let doc = &self.gltf.document;
        let scene = doc.default_scene().or_else(|| doc.scenes().next()).ok_or_else(|| err("no scene".into()))?;
        // The node hierarchy must be a tree: each node reached once (a node that is its own
        // descendant would otherwise be walked forever).
        let mut seen = vec![false; doc.nodes().len()];
        let mut stack: Vec<(gltf::Node, Mat4, usize)> = scene.nodes().map(|n| (n, Mat4::IDENTITY, 0)).collect();
        while let Some((node, parent, depth)) = stack.pop() {
            let i = node.index();
            if seen.get(i).copied().unwrap_or(true) {
                return Err(err(format!(
                    "node {i} is reached twice (it is its own descendant, or has two parents); \
                     glTF node hierarchies are trees"
                )));
            }
            seen[i] = true;
            if depth > MAX_NODE_DEPTH {
                return Err(err(format!("the node hierarchy is deeper than {MAX_NODE_DEPTH} levels")));
            }
            let world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
            if let Some(mesh) = node.mesh() {
                for prim in mesh.primitives() {
                    if prim.mode() != gltf::mesh::Mode::Triangles {
                        continue;
                    }
                    let where_ = format!("mesh {} primitive {}", mesh.index(), prim.index());
                    let part = primitive(&prim, &self.buffers, &where_).map_err(err)?;
                    each(prim.material().index(), part, world).map_err(err)?;
                }
            }
            stack.extend(node.children().map(|c| (c, world, depth + 1)));
        }
        Ok(())
    }

    /// The bytes of image `index` (a buffer view, a `data:` URI or a file beside the glTF).
    pub fn image_bytes(&self, index: usize) -> std::result::Result<Vec<u8>, String> {
        let image = self.gltf.document.images().nth(index).ok_or(format!("no image {index}"))?;
        match image.source() {
            gltf::image::Source::View { view, .. } => {
                let data = self.buffers.get(view.buffer().index()).ok_or(format!("image {index}: no buffer"))?;
                let range = view.offset()..view.offset() + view.length();
                data.get(range).map(<[u8]>::to_vec).ok_or(format!("image {index}: its view runs past the buffer"))
            }
            gltf::image::Source::Uri { uri, .. } => {
                let base = self.path.parent().unwrap_or(Path::new("."));
                resolve_uri(uri, base, &format!("image {index}"), crate::files::MAX_PNG_BYTES)
            }
        }
    }
}

/// The bytes a glTF URI names: a `data:` URI, or a relative file (percent-encoded) beside the
/// file, a regular file of at most `limit` bytes.
fn resolve_uri(uri: &str, base: &Path, what: &str, limit: u64) -> std::result::Result<Vec<u8>, String> {
    if uri.starts_with("data:") {
        return Ok(gltf::buffer::Data::from_source(gltf::buffer::Source::Uri(uri), None)
            .map_err(|e| format!("{what}: {e}"))?
            .0);
    }
    let rel = uri.strip_prefix("file://").or_else(|| uri.strip_prefix("file:")).unwrap_or(uri);
    if rel.contains(':') && !uri.starts_with("file:") {
        return Err(format!("{what}: unsupported URI `{uri}` (expected a relative file or data: URI)"));
    }
    let rel = percent_decode(rel).ok_or(format!("{what}: URI `{uri}` is not valid percent-encoded UTF-8"))?;
    let file = base.join(rel);
    crate::files::read_bounded(&file, limit).map_err(|e| format!("{what} (`{}`): {e}", file.display()))
}

/// Every buffer of `gltf`, read with the runtime's bounds: the GLB blob, `data:` URIs, or
/// files beside `path` (regular files only, each at most [`crate::files::MAX_GLTF_BYTES`]).
fn gltf_buffers(gltf: &gltf::Gltf, path: &Path) -> std::result::Result<Vec<gltf::buffer::Data>, String> {
    let base = path.parent().unwrap_or(Path::new("."));
    let mut blob = gltf.blob.clone();
    let mut out = Vec::new();
    for b in gltf.document.buffers() {
        let i = b.index();
        if b.length() == 0 {
            return Err(format!("buffer {i} is empty (byteLength 0)"));
        }
        let mut data = match b.source() {
            gltf::buffer::Source::Bin => {
                blob.take().ok_or(format!("buffer {i} refers to a GLB chunk the file lacks"))?
            }
            gltf::buffer::Source::Uri(uri) => {
                resolve_uri(uri, base, &format!("buffer {i}"), crate::files::MAX_GLTF_BYTES)?
            }
        };
        if data.len() < b.length() {
            return Err(format!("buffer {i} holds {} bytes, but its byteLength is {}", data.len(), b.length()));
        }
        while data.len() % 4 != 0 {
            data.push(0);
        }
        out.push(gltf::buffer::Data(data));
    }
    Ok(out)
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Checks that an accessor lies inside its buffer view and buffer and holds one of the
/// `allowed` component layouts, before anything reads it. `what` names it in errors.
fn check_accessor(
    acc: &gltf::Accessor,
    what: &str,
    buffers: &[gltf::buffer::Data],
    allowed: &[(gltf::accessor::DataType, gltf::accessor::Dimensions)],
) -> std::result::Result<(), String> {
    let name = format!("accessor {} ({what})", acc.index());
    if acc.sparse().is_some() {
        return Err(format!("{name} is sparse; weft reads plain accessors only"));
    }
    if !allowed.contains(&(acc.data_type(), acc.dimensions())) {
        let want: Vec<String> = allowed.iter().map(|(t, d)| format!("{d:?} of {t:?}")).collect();
        return Err(format!(
            "{name} holds {:?} of {:?}; expected {}",
            acc.dimensions(),
            acc.data_type(),
            want.join(" or ")
        ));
    }
    if acc.count() == 0 {
        return Err(format!("{name} has no elements"));
    }
    let view = acc.view().ok_or(format!("{name} has no buffer view"))?;
    let size = acc.size();
    let stride = view.stride().unwrap_or(size).max(size);
    let need = (acc.count() - 1)
        .checked_mul(stride)
        .and_then(|n| n.checked_add(acc.offset())?.checked_add(size))
        .ok_or(format!("{name} is too large"))?;
    if need > view.length() {
        return Err(format!("{name} needs {need} bytes of buffer view {}, which has {}", view.index(), view.length()));
    }
    let buffer =
        buffers.get(view.buffer().index()).ok_or(format!("{name}: buffer view {} has no buffer", view.index()))?;
    if view.offset().checked_add(view.length()).is_none_or(|end| end > buffer.0.len()) {
        return Err(format!(
            "{name}: buffer view {} (bytes {}..{}) runs past the end of buffer {} ({} bytes)",
            view.index(),
            view.offset(),
            view.offset().saturating_add(view.length()),
            view.buffer().index(),
            buffer.0.len()
        ));
    }
    Ok(())
}

fn primitive(
    prim: &gltf::Primitive,
    buffers: &[gltf::buffer::Data],
    where_: &str,
) -> std::result::Result<Mesh, String> {
    use gltf::accessor::{DataType as T, Dimensions as D};
    use gltf::Semantic;
    for (semantic, acc) in prim.attributes() {
        let allowed: &[(T, D)] = match semantic {
            Semantic::Positions | Semantic::Normals => &[(T::F32, D::Vec3)],
            Semantic::Tangents => &[(T::F32, D::Vec4)],
            Semantic::TexCoords(0 | 1) => &[(T::F32, D::Vec2), (T::U8, D::Vec2), (T::U16, D::Vec2)],
            _ => continue,
        };
        check_accessor(&acc, &format!("{semantic:?} of {where_}"), buffers, allowed)?;
    }
    if let Some(acc) = prim.indices() {
        check_accessor(
            &acc,
            &format!("indices of {where_}"),
            buffers,
            &[(T::U8, D::Scalar), (T::U16, D::Scalar), (T::U32, D::Scalar)],
        )?;
    }
    let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
    let positions: Vec<[f32; 3]> = reader.read_positions().ok_or(format!("{where_} has no positions"))?.collect();
    let n = positions.len();
    let indices: Vec<u32> = match reader.read_indices() {
        Some(i) => i.into_u32().collect(),
        None => (0..n as u32).collect(),
    };
    if !indices.len().is_multiple_of(3) {
        return Err(format!("{where_}: {} indices is not a whole number of triangles", indices.len()));
    }
    if let Some(bad) = indices.iter().find(|&&i| i as usize >= n) {
        return Err(format!("{where_}: index {bad} is past the last of its {n} vertices"));
    }
    let uv0: Vec<[f32; 2]> =
        reader.read_tex_coords(0).map(|t| t.into_f32().collect()).unwrap_or_else(|| vec![[0.0; 2]; n]);
    let uv1: Vec<[f32; 2]> = reader.read_tex_coords(1).map(|t| t.into_f32().collect()).unwrap_or_else(|| uv0.clone());
    let normals: Vec<[f32; 3]> = match reader.read_normals() {
        Some(ns) => ns.collect(),
        None => flat_normals(&positions, &indices),
    };
    if uv0.len() != n || uv1.len() != n || normals.len() != n {
        return Err(format!(
            "{where_}: attribute counts differ (positions {n}, normals {}, uv0 {}, uv1 {})",
            normals.len(),
            uv0.len(),
            uv1.len()
        ));
    }
    let mut mesh = Mesh {
        vertices: (0..n)
            .map(|i| Vertex {
                position: positions[i],
                normal: normals[i],
                tangent: [1.0, 0.0, 0.0, 1.0],
                uv0: uv0[i],
                uv1: uv1[i],
            })
            .collect(),
        indices,
    };
    match reader.read_tangents() {
        Some(ts) => {
            for (vx, t) in mesh.vertices.iter_mut().zip(ts) {
                vx.tangent = t;
            }
        }
        None => mesh = mikktspace_tangents(&mesh)?,
    }
    Ok(mesh)
}

fn flat_normals(p: &[[f32; 3]], idx: &[u32]) -> Vec<[f32; 3]> {
    let mut acc = vec![Vec3::ZERO; p.len()];
    for t in idx.chunks_exact(3) {
        let (a, b, c) = (Vec3::from(p[t[0] as usize]), Vec3::from(p[t[1] as usize]), Vec3::from(p[t[2] as usize]));
        let n = (b - a).cross(c - a);
        for &i in t {
            acc[i as usize] += n;
        }
    }
    acc.into_iter().map(|n| n.normalize_or(Vec3::Z).into()).collect()
}

/// Generates MikkTSpace tangents. The result is unindexed (one vertex per corner), as
/// MikkTSpace assigns tangents per face corner.
fn mikktspace_tangents(mesh: &Mesh) -> std::result::Result<Mesh, String> {
    struct Geo {
        verts: Vec<Vertex>,
    }
    impl bevy_mikktspace::Geometry for Geo {
        fn num_faces(&self) -> usize {
            self.verts.len() / 3
        }
        fn num_vertices_of_face(&self, _face: usize) -> usize {
            3
        }
        fn position(&self, face: usize, vert: usize) -> [f32; 3] {
            self.verts[face * 3 + vert].position
        }
        fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
            self.verts[face * 3 + vert].normal
        }
        fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
            self.verts[face * 3 + vert].uv0
        }
        fn set_tangent(&mut self, tangent: Option<bevy_mikktspace::TangentSpace>, face: usize, vert: usize) {
            if let Some(t) = tangent {
                self.verts[face * 3 + vert].tangent = t.tangent_encoded();
            }
        }
    }
    let mut geo = Geo { verts: mesh.indices.iter().map(|&i| mesh.vertices[i as usize]).collect() };
    bevy_mikktspace::generate_tangents(&mut geo).map_err(|e| format!("MikkTSpace: {e}"))?;
    let n = geo.verts.len() as u32;
    Ok(Mesh { vertices: geo.verts, indices: (0..n).collect() })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_frames(m: &Mesh) {
        for vx in &m.vertices {
            let n = Vec3::from(vx.normal);
            let t = Vec3::from_slice(&vx.tangent[..3]);
            assert!((n.length() - 1.0).abs() < 1e-3, "unit normal");
            if t.length() > 0.5 {
                assert!(n.dot(t).abs() < 1e-3, "tangent orthogonal to normal");
            }
        }
    }

    #[test]
    fn sphere_tangents_follow_u_and_bitangents_follow_v() {
        let m = Mesh::uv_sphere(128, 64);
        check_frames(&m);
        // On the equator, moving +v goes up (+Y) and cross(N, T) * w points there too.
        let row = 129;
        let i = 32 * row + 10;
        let (a, b) = (m.vertices[i], m.vertices[i + row]);
        let dv = Vec3::from(b.position) - Vec3::from(a.position);
        let bit = Vec3::from(a.normal).cross(Vec3::from_slice(&a.tangent[..3])) * a.tangent[3];
        assert!(bit.dot(dv) > 0.0);
        let du = Vec3::from(m.vertices[i + 1].position) - Vec3::from(a.position);
        assert!(Vec3::from_slice(&a.tangent[..3]).dot(du) > 0.0);
    }

    #[test]
    fn plane_cloth_cube_have_unit_orthogonal_frames() {
        check_frames(&Mesh::plane(4));
        check_frames(&Mesh::cloth(32));
        check_frames(&Mesh::cube());
    }
}
