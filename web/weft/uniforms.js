// weft.js: uniform bytes at the manifest's offsets, draw order, tone map.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import * as abi from '../weft-abi.js';
import { WeftError } from './names.js';
import { mat4, vec3, viewProj } from './math.js';

// ---------------------------------------------------------------------------------------
// Uniform bytes, from the manifest's engine struct layouts

function putField(view, layout, name, values, kind = 'f32', base = 0) {
  const f = layout.fields.find((x) => x.name === name);
  if (!f) throw new WeftError('Manifest', `the manifest lacks \`${name}\``);
  values.forEach((v, i) => {
    const at = base + f.offset + 4 * i;
    if (kind === 'u32') view.setUint32(at, v, true);
    else view.setFloat32(at, v, true);
  });
}

/**
 * FrameUniforms bytes at the manifest's offsets for a scene (see `scene()`) lit by
 * `environment` (`skyEnvironment()`'s form; its `sh`, scaled by `sc.environmentAmbient`,
 * is the diffuse ambient, none where it has no `sh`); `sc.camera.viewProj` overrides the
 * camera's matrices.
 */
export function frameBytes(lib, sc, aspect, environment, viewProjFix = null) {
  const info = lib.struct('FrameUniforms');
  const light = lib.struct('PointLight');
  const buf = new ArrayBuffer(info.size);
  const view = new DataView(buf);
  let vp = viewProj(sc.camera, aspect);
  if (viewProjFix) vp = mat4.mul(viewProjFix, vp);
  putField(view, info, 'view_proj', [...vp]);
  const eye = sc.camera.eye;
  putField(view, info, 'camera_position', eye);
  putField(view, info, 'time', [sc.time ?? 0]);
  putField(view, info, 'camera_direction', sc.camera.direction ?? vec3.normalize(vec3.sub(sc.camera.target, eye)));
  putField(view, info, 'orthographic', [sc.camera.kind === 'orthographic' ? 1 : 0], 'u32');
  putField(view, info, 'main_light_direction', vec3.normalize(sc.mainLight.direction));
  putField(view, info, 'main_light_color', sc.mainLight.color);
  const lights = (sc.pointLights ?? []).slice(0, 4);
  putField(view, info, 'point_light_count', [lights.length], 'u32');
  putField(view, info, 'environment_intensity', [sc.environmentIntensity ?? 1]);
  putField(view, info, 'ambient', sc.ambient);
  putField(view, info, 'environment_mips', [environment?.levels?.length ?? 1]);
  // A library compiled before the harmonics existed has no such field and never reads it.
  if (info.fields.some((f) => f.name === 'ambient_sh') && environment?.sh) {
    const k = sc.environmentAmbient ?? 1;
    putField(view, info, 'ambient_sh', [...environment.sh].map((x) => x * k));
  }
  putField(view, info, 'debug_output', [sc.aov ?? 0], 'u32');
  const base = info.fields.find((f) => f.name === 'point_lights').offset;
  lights.forEach((l, i) => {
    putField(view, light, 'position', l.position, 'f32', base + i * light.size);
    putField(view, light, 'range', [l.range], 'f32', base + i * light.size);
    putField(view, light, 'color', l.color, 'f32', base + i * light.size);
  });
  return buf;
}

/** DrawUniforms bytes: `model` (column-major object to world), its inverse transpose, the shell count. */
export function drawBytes(lib, model, shells) {
  const info = lib.struct('DrawUniforms');
  const buf = new ArrayBuffer(info.size);
  const view = new DataView(buf);
  putField(view, info, 'model', [...model]);
  putField(view, info, 'normal_matrix', [...mat4.transpose(mat4.invert(model))]);
  putField(view, info, 'shell_count', [shells], 'u32');
  return buf;
}

/** The draws of a scene in weft-runtime's order: queue, then opaque front to back and transparent back to front. */
export function drawList(sc) {
  const draws = [];
  const eye = sc.camera.eye;
  sc.objects.forEach((o, oi) => {
    const passes = o.material.passes();
    const model = o.transform ?? mat4.identity();
    const c = o.mesh.center;
    const wc = [0, 1, 2].map((r) => model[r] * c[0] + model[4 + r] * c[1] + model[8 + r] * c[2] + model[12 + r]);
    const distance = Math.hypot(...vec3.sub(wc, eye));
    passes.forEach((p, pi) => {
      const shells = p.shells ? Math.max(o.shells ?? p.shell_count, 1) : p.shell_count;
      draws.push({ queue: p.queue, distance, object: oi, pass: pi, passInfo: p, instances: Math.max(shells, 1), shells, model });
    });
  });
  draws.sort(drawOrder);
  return draws;
}

/** weft_interface::draw_order: ascending queue; within a queue at or below
 * `QUEUE_OPAQUE_MAX` nearest first, above it farthest first; then object, then pass. */
export function drawOrder(a, b) {
  return a.queue - b.queue || (a.queue > abi.QUEUE_OPAQUE_MAX ? b.distance - a.distance : a.distance - b.distance) || a.object - b.object || a.pass - b.pass;
}

/** Linear HDR -> display: the ACES fit `weft render` uses, then straight alpha. */
export function toneMap(rgba) {
  const aces = (x) => {
    x *= 0.6;
    return Math.min(Math.max((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0), 1);
  };
  const out = new Float32Array(rgba.length);
  for (let i = 0; i < rgba.length; i += 4) {
    const a = Math.min(Math.max(rgba[i + 3], 0), 1);
    for (let c = 0; c < 3; c++) {
      let v = aces(rgba[i + c]);
      if (a > 0 && a < 1) v = Math.min(v / a, 1);
      out[i + c] = v;
    }
    out[i + 3] = a;
  }
  return out;
}

/** Display-linear 0..1 -> 8-bit sRGB, as weft-runtime writes its PNGs. */
export function toSrgb8(rgba) {
  const enc = (v) => (v <= 0.0031308 ? v * 12.92 : 1.055 * Math.pow(v, 1 / 2.4) - 0.055);
  const out = new Uint8ClampedArray(rgba.length);
  for (let i = 0; i < rgba.length; i += 4) {
    for (let c = 0; c < 3; c++) out[i + c] = Math.round(Math.min(Math.max(enc(rgba[i + c]), 0), 1) * 255);
    out[i + 3] = Math.round(Math.min(Math.max(rgba[i + 3], 0), 1) * 255);
  }
  return out;
}

export function halfToFloat(h) {
  const s = h & 0x8000 ? -1 : 1, e = (h >> 10) & 0x1f, f = h & 0x3ff;
  if (e === 0) return s * Math.pow(2, -14) * (f / 1024);
  if (e === 31) return f ? NaN : s * Infinity;
  return s * Math.pow(2, e - 15) * (1 + f / 1024);
}

export const PRESENT_WGSL = `
@group(0) @binding(0) var hdr: texture_2d<f32>;
struct Out { @builtin(position) pos: vec4<f32>, @location(0) uv: vec2<f32> }
@vertex fn vs(@builtin(vertex_index) i: u32) -> Out {
  let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
  return Out(vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0), vec2<f32>(p.x, 1.0 - p.y));
}
fn aces(x0: vec3<f32>) -> vec3<f32> { let x = x0 * 0.6; return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), vec3(0.0), vec3(1.0)); }
fn srgb(v: vec3<f32>) -> vec3<f32> { return select(1.055 * pow(v, vec3(1.0 / 2.4)) - 0.055, v * 12.92, v <= vec3(0.0031308)); }
@fragment fn fs(o: Out) -> @location(0) vec4<f32> {
  let size = vec2<f32>(textureDimensions(hdr));
  let c = textureLoad(hdr, vec2<i32>(o.uv * size), 0);
  let bg = vec3(0.18);
  return vec4(srgb(aces(c.rgb) + bg * (1.0 - clamp(c.a, 0.0, 1.0))), 1.0);
}`;
