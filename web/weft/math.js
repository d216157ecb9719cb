// weft.js: column-major 4x4 math in WebGPU clip space, cameras and scenes.
// One module of weft.js, by concern; web/weft.js re-exports its API.

// ---------------------------------------------------------------------------------------
// Math (column-major 4x4, WebGPU clip space: depth 0..1), the same as glam's *_rh.

export const mat4 = {
  identity: () => new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
  mul(a, b) {
    const o = new Float32Array(16);
    for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
      o[c * 4 + r] = s;
    }
    return o;
  },
  perspective(fovY, aspect, near, far) {
    const f = 1 / Math.tan(fovY / 2), r = far / (near - far);
    return new Float32Array([f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, r, -1, 0, 0, r * near, 0]);
  },
  orthographic(l, r, b, t, n, f) {
    const w = 1 / (r - l), h = 1 / (t - b), d = 1 / (n - f);
    return new Float32Array([2 * w, 0, 0, 0, 0, 2 * h, 0, 0, 0, 0, d, 0, -(l + r) * w, -(t + b) * h, d * n, 1]);
  },
  lookAt(eye, target, up) {
    const f = vec3.normalize(vec3.sub(target, eye));
    const s = vec3.normalize(vec3.cross(f, up));
    const u = vec3.cross(s, f);
    return new Float32Array([s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, -vec3.dot(s, eye), -vec3.dot(u, eye), vec3.dot(f, eye), 1]);
  },
  invert(m) {
    const inv = new Float32Array(16);
    const [a00, a01, a02, a03, a10, a11, a12, a13, a20, a21, a22, a23, a30, a31, a32, a33] = m;
    const b00 = a00 * a11 - a01 * a10, b01 = a00 * a12 - a02 * a10, b02 = a00 * a13 - a03 * a10;
    const b03 = a01 * a12 - a02 * a11, b04 = a01 * a13 - a03 * a11, b05 = a02 * a13 - a03 * a12;
    const b06 = a20 * a31 - a21 * a30, b07 = a20 * a32 - a22 * a30, b08 = a20 * a33 - a23 * a30;
    const b09 = a21 * a32 - a22 * a31, b10 = a21 * a33 - a23 * a31, b11 = a22 * a33 - a23 * a32;
    const det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
    if (!det) return mat4.identity();
    const d = 1 / det;
    inv.set([
      (a11 * b11 - a12 * b10 + a13 * b09) * d, (a02 * b10 - a01 * b11 - a03 * b09) * d, (a31 * b05 - a32 * b04 + a33 * b03) * d, (a22 * b04 - a21 * b05 - a23 * b03) * d,
      (a12 * b08 - a10 * b11 - a13 * b07) * d, (a00 * b11 - a02 * b08 + a03 * b07) * d, (a32 * b02 - a30 * b05 - a33 * b01) * d, (a20 * b05 - a22 * b02 + a23 * b01) * d,
      (a10 * b10 - a11 * b08 + a13 * b06) * d, (a01 * b08 - a00 * b10 - a03 * b06) * d, (a30 * b04 - a31 * b02 + a33 * b00) * d, (a21 * b02 - a20 * b04 - a23 * b00) * d,
      (a11 * b07 - a10 * b09 - a12 * b06) * d, (a00 * b09 - a01 * b07 + a02 * b06) * d, (a31 * b01 - a30 * b03 - a32 * b00) * d, (a20 * b03 - a21 * b01 + a22 * b00) * d,
    ]);
    return inv;
  },
  transpose(m) {
    const o = new Float32Array(16);
    for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) o[c * 4 + r] = m[r * 4 + c];
    return o;
  },
};

export const vec3 = {
  sub: (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
  dot: (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2],
  cross: (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
  normalize(a) {
    const l = Math.hypot(a[0], a[1], a[2]);
    return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, -1];
  },
};

/** Cameras, as weft-runtime's `Camera`. */
export const Camera = {
  perspective: ({ eye = [0, 0.4, 3.2], target = [0, 0, 0], up = [0, 1, 0], fovY = 40, near = 0.05, far = 50 } = {}) => ({ kind: 'perspective', eye, target, up, fovY, near, far }),
  /** From +Z; world x, y in [-1, 1] fill a square image. */
  orthoFront: () => ({ kind: 'orthographic', eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0], halfHeight: 1, square: true }),
};

export function viewProj(camera, aspect) {
  if (camera.viewProj) return camera.viewProj;
  const view = mat4.lookAt(camera.eye, camera.target, camera.up);
  if (camera.kind === 'orthographic') {
    const hh = camera.halfHeight, hw = camera.square ? hh : hh * aspect;
    const dist = Math.hypot(...vec3.sub(camera.target, camera.eye));
    return mat4.mul(mat4.orthographic(-hw, hw, -hh, hh, 0.01, dist * 2 + 10), view);
  }
  return mat4.mul(mat4.perspective((camera.fovY * Math.PI) / 180, aspect, camera.near, camera.far), view);
}

/**
 * A scene as weft-runtime's `Scene::new`: key light from the upper left front, the environment for reflections and ambient, no flat ambient.
 * @param {object} [camera] a `Camera.perspective()` (the default) or `Camera.orthoFront()`
 */
export function scene(camera = Camera.perspective()) {
  return {
    camera,
    mainLight: { direction: vec3.normalize([-0.4, 0.6, 0.7]), color: [1.2, 1.2, 1.2] },
    pointLights: [],
    ambient: [0, 0, 0],
    environmentIntensity: 1,
    environmentAmbient: 1,
    objects: [],
    aov: 0,
    time: 0,
  };
}
