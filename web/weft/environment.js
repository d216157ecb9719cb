// weft.js: the environment: weft-runtime's procedural sky, prefiltered, and its harmonics.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import { SKY_SH } from '../weft-sky.js';
import { vec3 } from './math.js';

// ---------------------------------------------------------------------------------------
// The environment: weft-runtime's procedural sky, prefiltered the same way

/** Linear radiance of weft-runtime's procedural sky in direction `d` (world space, +Y up). */
export function sky(d) {
  d = vec3.normalize(d);
  const up = d[1];
  const zenith = [0.25, 0.45, 0.9], horizon = [1, 0.92, 0.8], ground = [0.22, 0.2, 0.18];
  const t = up >= 0 ? Math.pow(up, 0.5) : Math.pow(-up, 0.35);
  const to = up >= 0 ? zenith : ground;
  const sun = Math.pow(Math.max(vec3.dot(d, vec3.normalize([-0.3, 0.7, 0.65])), 0), 600) * 40;
  return [0, 1, 2].map((c) => horizon[c] + (to[c] - horizon[c]) * t + sun);
}

function equirectDir(u, v) {
  const phi = (u - 0.5) * 2 * Math.PI, theta = v * Math.PI;
  return [Math.sin(theta) * Math.sin(phi), Math.cos(theta), -Math.sin(theta) * Math.cos(phi)];
}

function reverseBits(i) {
  let r = 0;
  for (let b = 0; b < 32; b++) r = r * 2 + ((i >>> b) & 1);
  return r;
}

function prefilter(n, alpha, samples) {
  if (samples <= 1) return sky(n);
  const up = Math.abs(n[1]) < 0.99 ? [0, 1, 0] : [1, 0, 0];
  const t = vec3.normalize(vec3.cross(up, n)), b = vec3.cross(n, t);
  const sum = [0, 0, 0];
  let weight = 0;
  for (let i = 0; i < samples; i++) {
    // Hammersley point, GGX importance sample of the half vector; N = V = R.
    const u1 = (i + 0.5) / samples, u2 = reverseBits(i) / 4294967296;
    const phi = 2 * Math.PI * u2;
    const cosT = Math.sqrt((1 - u1) / (1 + (alpha * alpha - 1) * u1)), sinT = Math.sqrt(Math.max(1 - cosT * cosT, 0));
    const h = [0, 1, 2].map((c) => t[c] * sinT * Math.cos(phi) + b[c] * sinT * Math.sin(phi) + n[c] * cosT);
    const nh = vec3.dot(n, h);
    const l = [0, 1, 2].map((c) => 2 * nh * h[c] - n[c]);
    const nl = vec3.dot(n, l);
    if (nl > 0) {
      const s = sky(l);
      for (let c = 0; c < 3; c++) sum[c] += s[c] * nl;
      weight += nl;
    }
  }
  return weight > 0 ? sum.map((x) => x / weight) : sky(n);
}

// The constants of the real L2 basis Y00; Y1m (y, z, x); Y2-2 xy, Y2-1 yz, Y21 xz; Y20 (3z^2 - 1); Y22 (x^2 - y^2).
const SH_K = [0.2820947917738781, 0.4886025119029199, 1.0925484305920792, 0.31539156525252005, 0.5462742152960396];

/** The nine basis functions integrated over the patch of texel (x, y) of a w x h map (weft-runtime's `basis_integrals`). */
function basisIntegrals(x, y, w, h) {
  const t0 = (Math.PI * y) / h, t1 = (Math.PI * (y + 1)) / h;
  const m0 = Math.cos(t0), m1 = Math.cos(t1);
  const tOne = m0 - m1, tCos2 = (m0 ** 3 - m1 ** 3) / 3;
  const tSin = (t1 - t0) / 2 - (Math.sin(2 * t1) - Math.sin(2 * t0)) / 4;
  const tCos = (m0 * m0 - m1 * m1) / 2, tSin2 = tOne - tCos2;
  const tSinCos = (Math.sin(t1) ** 3 - Math.sin(t0) ** 3) / 3;
  const tau = 2 * Math.PI;
  const p0 = (x / w - 0.5) * tau, p1 = ((x + 1) / w - 0.5) * tau;
  const half = (p1 - p0) / 2, q = (Math.sin(2 * p1) - Math.sin(2 * p0)) / 4;
  const pOne = p1 - p0, pSin = Math.cos(p0) - Math.cos(p1), pCos = Math.sin(p1) - Math.sin(p0);
  const pSin2 = half - q, pCos2 = half + q, pSinCos = (Math.sin(p1) ** 2 - Math.sin(p0) ** 2) / 2;
  const [k0, k1, k2, k20, k22] = SH_K;
  const area = tOne * pOne;
  return [
    k0 * area, k1 * tCos * pOne, k1 * -tSin * pCos, k1 * tSin * pSin,
    k2 * tSinCos * pSin, k2 * -tSinCos * pCos, k20 * (3 * tSin2 * pCos2 - area), k2 * -tSin2 * pSinCos,
    k22 * (tSin2 * pSin2 - tCos2 * pOne),
  ];
}

/**
 * The diffuse ambient of an equirectangular radiance map of `width` x `height`
 * (`radiance(direction) -> [r, g, b]` at each texel centre), as weft-runtime's
 * `EnvironmentMap::sh`: L2 spherical harmonics of its irradiance over pi, each texel constant
 * over its patch of the sphere and the basis integrated over the patch exactly, packed as
 * Unity's seven vectors `SHAr, SHAg, SHAb, SHBr, SHBg, SHBb, SHC` (a Float32Array of 28,
 * `FrameUniforms.ambient_sh`).
 */
export function shAmbient(width, height, radiance) {
  const sums = Array.from({ length: 9 }, () => [0, 0, 0]);
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) {
    const l = radiance(equirectDir((x + 0.5) / width, (y + 0.5) / height));
    const integrals = basisIntegrals(x, y, width, height);
    for (let i = 0; i < 9; i++) for (let c = 0; c < 3; c++) sums[i][c] += l[c] * integrals[i];
  }
  // The clamped cosine's bands (pi, 2 pi / 3, pi / 4), over pi.
  const band = [1, 2 / 3, 2 / 3, 2 / 3, 0.25, 0.25, 0.25, 0.25, 0.25];
  const L = sums.map((v, i) => v.map((x) => x * band[i]));
  const out = new Float32Array(28);
  for (let c = 0; c < 3; c++) {
    out.set([L[3][c] * SH_K[1], L[1][c] * SH_K[1], L[2][c] * SH_K[1], L[0][c] * SH_K[0] - L[6][c] * SH_K[3]], c * 4);
    out.set([L[4][c] * SH_K[2], L[5][c] * SH_K[2], L[6][c] * 3 * SH_K[3], L[7][c] * SH_K[2]], 12 + c * 4);
    out[24 + c] = L[8][c] * SH_K[4];
  }
  return out;
}

/** Unity's ShadeSH9 of packed harmonics (`shAmbient()`'s form) at unit normal `n`, not clamped. */
export function shadeSh9(sh, [x, y, z]) {
  const vb = [x * y, y * z, z * z, z * x], vc = x * x - y * y;
  return [0, 1, 2].map((c) => {
    const a = c * 4, b = 12 + c * 4;
    return sh[a] * x + sh[a + 1] * y + sh[a + 2] * z + sh[a + 3] + sh[b] * vb[0] + sh[b + 1] * vb[1] + sh[b + 2] * vb[2] + sh[b + 3] * vb[3] + sh[24 + c] * vc;
  });
}

/**
 * weft-runtime's environment: the sky as an equirectangular linear HDR map of `width` x
 * `width / 2`, mip i prefiltered with a GGX lobe for Unity's mapping (mip = r' * 6,
 * r' = r (1.7 - 0.7 r)), and its diffuse ambient: weft-runtime's, from a 512 x 256 grid
 * (shipped in web/weft-sky.js). `{width, height, levels: [Float32Array RGBA per mip], sh: Float32Array(28)}`.
 */
export function skyEnvironment(width = 256) {
  const levels = [];
  let w = width, h = Math.max(width >> 1, 1), level = 0;
  for (;;) {
    const rp = Math.min(level / 6, 1);
    const r = rp <= 0 ? 0 : (1.7 - Math.sqrt(Math.max(1.7 * 1.7 - 2.8 * rp, 0))) / 1.4;
    const alpha = Math.max(r * r, 1e-4);
    const samples = level === 0 ? 1 : 96;
    const px = new Float32Array(w * h * 4);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      const c = prefilter(equirectDir((x + 0.5) / w, (y + 0.5) / h), alpha, samples);
      px.set([c[0], c[1], c[2], 1], (y * w + x) * 4);
    }
    levels.push(px);
    if (w === 1 && h === 1) break;
    w = Math.max(w >> 1, 1);
    h = Math.max(h >> 1, 1);
    level++;
  }
  // The ambient is weft-runtime's, shipped as data (web/weft-sky.js); `shAmbient` computes
  // the same for other environments, and the browser tests check the two agree.
  return { width, height: Math.max(width >> 1, 1), levels, sh: new Float32Array(SKY_SH) };
}

let defaultSky = null;
/** The sky every renderer starts with (computed once). */
export function defaultEnvironment() {
  return (defaultSky ??= skyEnvironment(256));
}
