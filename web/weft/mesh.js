// weft.js: meshes: the runtime's procedural ones, vertex for vertex.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import { vec3 } from './math.js';

// ---------------------------------------------------------------------------------------
// Meshes: interleaved position, normal, tangent (w = handedness), uv0, uv1 (56 bytes), as
// the manifest's `vertex_layout` gives them.

/** The manifest's vertex attributes with their byte offsets (all float32xN). */
export function vertexAttributes(lib) {
  return lib.manifest.engine.vertex_layout.attributes.map((a) => ({
    shaderLocation: a.location,
    format: a.format,
    components: Number(a.format.slice(-1)),
    offset: a.offset,
  }));
}

export class Mesh {
  constructor(vertices, indices) {
    this.vertices = vertices; // Float32Array, 14 floats per vertex
    this.indices = indices; // Uint32Array
    let min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < vertices.length; i += 14) for (let c = 0; c < 3; c++) {
      min[c] = Math.min(min[c], vertices[i + c]);
      max[c] = Math.max(max[c], vertices[i + c]);
    }
    this.center = min.map((m, c) => (m + max[c]) / 2);
  }

  /** The unit sphere of weft-runtime's `Mesh::uv_sphere`, vertex for vertex. */
  static uvSphere(segments = 128, rings = 64) {
    segments = Math.max(segments, 3);
    rings = Math.max(rings, 2);
    const v = [];
    const PI = Math.fround(Math.PI);
    for (let r = 0; r <= rings; r++) {
      const vc = Math.fround(r / rings);
      const theta = Math.fround(Math.fround(1 - vc) * PI);
      for (let s = 0; s <= segments; s++) {
        const u = Math.fround(s / segments);
        const phi = Math.fround(Math.fround(u * 2) * PI);
        const n = [Math.sin(theta) * Math.cos(phi), Math.cos(theta), -Math.sin(theta) * Math.sin(phi)];
        v.push(...n, ...n, -Math.sin(phi), 0, -Math.cos(phi), 1, u, vc, u, vc);
      }
    }
    const idx = [];
    const row = segments + 1;
    for (let r = 0; r < rings; r++) for (let s = 0; s < segments; s++) {
      const a = r * row + s, b = a + 1, c = a + row, d = a + row + 1;
      idx.push(a, b, d, a, d, c);
    }
    return new Mesh(new Float32Array(v), new Uint32Array(idx));
  }

  /** A square in the XY plane, [-1, 1]^2, facing +Z, n x n quads (`Mesh::plane`). */
  static plane(n = 32) {
    return Mesh.grid(n, (x, y) => [[x, y, 0], [1, 0, 0], [0, 1, 0]]);
  }

  /** The draped square of `Mesh::cloth`: folds in z, deepening toward the hem. */
  static cloth(n = 96) {
    return Mesh.grid(n, (x, y) => {
      const sag = 0.5 * (1 - y);
      const z = 0.12 * sag * Math.sin(4 * x) + 0.05 * Math.cos(2 * x + 3 * y);
      const dzdx = 0.12 * sag * 4 * Math.cos(4 * x) - 0.1 * Math.sin(2 * x + 3 * y);
      const dzdy = -0.06 * Math.sin(4 * x) - 0.15 * Math.sin(2 * x + 3 * y);
      return [[x, y, z], [1, 0, dzdx], [0, 1, dzdy]];
    });
  }

  /** A grid over [-1, 1]^2 from position and its u / v derivatives at (x, y). */
  static grid(n, f) {
    n = Math.max(n, 1);
    const v = [], idx = [];
    for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) {
      const u = i / n, w = j / n;
      const [p, du, dv] = f(2 * u - 1, 2 * w - 1);
      const normal = vec3.normalize(vec3.cross(du, dv));
      const d = vec3.dot(du, normal);
      const t = vec3.normalize([du[0] - normal[0] * d, du[1] - normal[1] * d, du[2] - normal[2] * d]);
      const hand = vec3.dot(vec3.cross(normal, t), dv) >= 0 ? 1 : -1;
      v.push(...p, ...normal, ...t, hand, u, w, u, w);
    }
    const row = n + 1;
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
      const a = j * row + i;
      idx.push(a, a + 1, a + row + 1, a, a + row + 1, a + row);
    }
    return new Mesh(new Float32Array(v), new Uint32Array(idx));
  }
}
