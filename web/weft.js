// weft.js: the web twin of weft-runtime. A dependency-free ES module (serve it as-is, with
// the generated weft-abi.js and weft-sky.js beside it; no bundler) that opens a library written by `weft build` (manifest format 4), checks every
// value it is given exactly as the Rust runtime does, and draws materials with WebGPU from
// the WGSL or, where `navigator.gpu` is absent, with WebGL2 from the GLSL ES 3.00 files.
//
// The contract it follows is docs/manifest.md (schema: docs/manifest.schema.json):
// - uniform blocks are written byte for byte at the offsets the manifest gives;
// - bind groups 0 (frame), 1 (material), 2 (draw); texture i at binding 1 + 2i, its sampler
//   at 2 + 2i; GL: blocks and samplers by the names in the variant's `gl_names`, texture
//   units from the manifest, `naga_vs_first_instance` set to 0;
// - passes in queue order (opaque front to back, transparent back to front), with the
//   blend, cull and depth write each pass lists; shell passes as one instanced draw;
// - every shader file is checked against the SHA-256 in its content-addressed name.
//
// Colours: parameters of type `color` are linear RGBA; textures are uploaded in the colour
// space their slot declares (`srgb` slots decode on sampling). The renderers draw linear HDR
// radiance into an RGBA16F target and show it tone-mapped (ACES, Narkowicz's fit with 0.6
// pre-exposure, as `weft render`) and sRGB-encoded.

import * as abi from './weft-abi.js';
import { SKY_SH } from './weft-sky.js';

/** The manifest format this module reads, bind groups of the engine ABI, bytes per vertex
 * and the file-name hash length: the contract's (web/weft-abi.js, generated from Rust). */
export const { FORMAT_VERSION, GROUP_FRAME, GROUP_MATERIAL, GROUP_DRAW, FILE_HASH_DIGITS, VERTEX_STRIDE } = abi;

/** Every error weft.js throws: `kind` names the class (the Rust runtime's `Error` variant). */
export class WeftError extends Error {
  constructor(kind, message) {
    super(message);
    this.name = 'WeftError';
    this.kind = kind;
  }
}

// ---------------------------------------------------------------------------------------
// Names and hints

/** Optimal string alignment distance (insertions, deletions, substitutions and swaps of
 * neighbours each cost 1): weft_interface::edit_distance. */
export function editDistance(a, b) {
  const A = [...a], B = [...b];
  const d = Array.from({ length: A.length + 1 }, (_, i) => [i, ...Array(B.length).fill(0)]);
  for (let j = 0; j <= B.length; j++) d[0][j] = j;
  for (let i = 1; i <= A.length; i++) {
    for (let j = 1; j <= B.length; j++) {
      let v = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (A[i - 1] !== B[j - 1] ? 1 : 0));
      if (i > 1 && j > 1 && A[i - 1] === B[j - 2] && A[i - 2] === B[j - 1]) v = Math.min(v, d[i - 2][j - 2] + 1);
      d[i][j] = v;
    }
  }
  return d[A.length][B.length];
}

/** The known name closest to `name`, or null: weft_interface::did_you_mean (distance at
 * most a third of the length, at least 1; ties to the first in code-point order). */
export function didYouMean(name, known) {
  const limit = Math.max(Math.floor([...name].length / 3), 1);
  let best = null;
  for (const k of known) {
    const d = editDistance(name, k);
    if (d <= limit && (best === null || d < best[0] || (d === best[0] && k < best[1]))) best = [d, k];
  }
  return best ? best[1] : null;
}

/** " (did you mean `x`?)" when a close name exists (the Rust runtime's rule). */
export function hint(name, known) {
  const k = didYouMean(name, known);
  return k === null ? '' : ` (did you mean \`${k}\`?)`;
}

// ---------------------------------------------------------------------------------------
// The library

async function sha256Hex(bytes) {
  const digest = new Uint8Array(await crypto.subtle.digest('SHA-256', bytes));
  return [...digest].map((b) => b.toString(16).padStart(2, '0')).join('');
}

/** The hash a content-addressed path promises, or null. */
export function fileHash(path) {
  const name = path.split('/').pop();
  const hash = name.slice(0, FILE_HASH_DIGITS);
  return /^[0-9a-f]+$/.test(hash) && hash.length === FILE_HASH_DIGITS && name[FILE_HASH_DIGITS] === '.' ? hash : null;
}

/** The materials of one manifest and the shader files they name. */
export class Library {
  /**
   * Opens a library: `url` is its folder (`shaders-out/`) or its `manifest.json`.
   * Rejects with a WeftError for a missing file, text that is not JSON, or another format.
   */
  static async open(url, { fetch: fetchFn = globalThis.fetch.bind(globalThis) } = {}) {
    const base = new URL(String(url).endsWith('.json') ? String(url) : String(url).replace(/\/?$/, '/manifest.json'), globalThis.location?.href);
    let response;
    try {
      response = await fetchFn(base);
    } catch (e) {
      throw new WeftError('Io', `cannot read \`${base}\`: ${e.message}`);
    }
    if (!response.ok) throw new WeftError('Io', `cannot read \`${base}\`: HTTP ${response.status}`);
    const text = await response.text();
    let manifest;
    try {
      manifest = JSON.parse(text);
    } catch (e) {
      throw new WeftError('Manifest', `invalid manifest \`${base}\`: ${e.message}`);
    }
    if (typeof manifest !== 'object' || manifest === null || !('format_version' in manifest)) {
      throw new WeftError('Manifest', `invalid manifest \`${base}\`: no \`format_version\``);
    }
    if (manifest.format_version !== FORMAT_VERSION) {
      throw new WeftError(
        'FormatVersion',
        `manifest \`${base}\` has format_version ${manifest.format_version}; weft.js reads version ${FORMAT_VERSION} only (rebuild the library with this weft: \`weft build\`)`,
      );
    }
    for (const key of ['materials', 'engine', 'targets']) {
      if (!(key in manifest)) throw new WeftError('Manifest', `invalid manifest \`${base}\`: no \`${key}\``);
    }
    return new Library(manifest, base, fetchFn);
  }

  constructor(manifest, manifestUrl, fetchFn) {
    this.manifest = manifest;
    this.url = manifestUrl;
    this.fetch = fetchFn;
    this.cache = new Map();
  }

  get materialNames() {
    return this.manifest.materials.map((m) => m.name);
  }

  /** The manifest entry of material `name`. */
  material(name) {
    const m = this.manifest.materials.find((x) => x.name === name);
    if (!m) {
      throw new WeftError('UnknownMaterial', `unknown material \`${name}\`; the library has: ${this.materialNames.join(', ')}${hint(name, this.materialNames)}`);
    }
    return m;
  }

  /** A new instance of `name` with every parameter, feature and texture at its default. */
  instance(name) {
    return new MaterialInstance(this, this.material(name));
  }

  /**
   * Every pass of every variant the library holds (what its filters built), as
   * `{ material, key, pass }` entries for a renderer's `prewarm` (weft-runtime's
   * `Library::warm_list`).
   */
  warmList() {
    const out = [];
    for (const m of this.manifest.materials) {
      for (const v of m.variants) {
        m.passes[v.passes].forEach((_, pass) => out.push({ material: m.name, key: v.key, pass }));
      }
    }
    return out;
  }

  /** An instance of `entry.material` in variant `entry.key` (a warm-list entry). */
  instanceOf(entry) {
    const inst = this.instance(entry.material);
    if (entry.key !== 'default') inst.setFeatures(entry.key.split(',').map((kv) => kv.split('=')));
    return inst;
  }

  /** The layout of an engine struct (`FrameUniforms`, `DrawUniforms`, `PointLight`). */
  struct(name) {
    const s = this.manifest.engine.structs[name];
    if (!s) throw new WeftError('Manifest', `the manifest has no engine struct \`${name}\``);
    return s;
  }

  /** Path (relative to the manifest) of file `index` of material `m`. */
  path(m, index) {
    const f = m.files[index];
    if (typeof f !== 'string') throw new WeftError('Manifest', `material \`${m.name}\` has no file ${index}`);
    return `${m.name}/${f}`;
  }

  /** The text of file `index` of material `m`, checked against the hash in its name. */
  async text(m, index) {
    const rel = this.path(m, index);
    if (this.cache.has(rel)) return this.cache.get(rel);
    const promise = (async () => {
      const expected = fileHash(rel);
      if (!expected) throw new WeftError('Manifest', `file \`${rel}\` is not named by its SHA-256`);
      if (rel.split('/').some((c) => c === '..' || c === '' || c === '.')) {
        throw new WeftError('Manifest', `file path \`${rel}\` is not a plain relative path inside the library`);
      }
      const url = new URL(rel, this.url);
      let r;
      try {
        r = await this.fetch(url);
      } catch (e) {
        throw new WeftError('MissingShader', `cannot read \`${rel}\`: ${e.message}`);
      }
      if (!r.ok) throw new WeftError('MissingShader', `cannot read \`${rel}\`: HTTP ${r.status}`);
      const bytes = new Uint8Array(await r.arrayBuffer());
      const found = await sha256Hex(bytes);
      if (!found.startsWith(expected)) {
        throw new WeftError('Damaged', `shader file \`${rel}\` is damaged: its SHA-256 is ${found}, its name records ${expected}; rebuild the library with \`weft build\``);
      }
      return new TextDecoder().decode(bytes);
    })();
    this.cache.set(rel, promise);
    promise.catch(() => this.cache.delete(rel));
    return promise;
  }
}

// ---------------------------------------------------------------------------------------
// Material instances: parameter values, features, textures

const COMPONENTS = { f32: 1, vec2: 2, vec3: 3, vec4: 4, color: 4, i32: 1, u32: 1, bool: 1 };

function describe(v) {
  if (typeof v === 'boolean') return `a bool (${v})`;
  if (typeof v === 'number') return Number.isInteger(v) ? `an integer (${v})` : `a number (${v})`;
  if (Array.isArray(v)) return `an array of ${v.length}`;
  if (v === null || v === undefined) return String(v);
  return `a ${typeof v}`;
}

/** A material with its own values: the uniform block bytes, feature values and textures. */
export class MaterialInstance {
  constructor(lib, info) {
    this.lib = lib;
    this.info = info;
    this.block = new ArrayBuffer(info.uniform_block ? info.uniform_block.size : 0);
    this.view = new DataView(this.block);
    this.features = info.features.map((f) => Math.max(0, f.values.indexOf(f.default)));
    this.textures = info.textures.map(() => null);
    this.version = 0;
    for (const p of info.params) this.#write(p, this.#coerce(p, p.default));
    info.features.forEach((f, i) => this.#writeDynamic(f, this.features[i]));
  }

  get name() {
    return this.info.name;
  }

  #param(name) {
    const p = this.info.params.find((x) => x.name === name);
    if (!p) {
      throw new WeftError('UnknownParam', `material \`${this.info.name}\` has no parameter \`${name}\`${hint(name, this.info.params.map((x) => x.name))}`);
    }
    return p;
  }

  #coerce(p, v) {
    const wrong = () => new WeftError('WrongType', `parameter \`${p.name}\` is ${p.type}, but the value given is ${describe(v)}`);
    const n = COMPONENTS[p.type];
    switch (p.type) {
      case 'f32':
        if (typeof v !== 'number') throw wrong();
        return [v];
      case 'vec2':
      case 'vec3':
      case 'vec4':
      case 'color': {
        if (!Array.isArray(v) || !v.every((x) => typeof x === 'number')) throw wrong();
        if (p.type === 'color' && v.length === 3) return [...v, 1];
        if (v.length !== n) throw wrong();
        return v.slice();
      }
      case 'i32':
        if (typeof v !== 'number' || !Number.isInteger(v) || v < -2147483648 || v > 2147483647) throw wrong();
        return [v];
      case 'u32':
        if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 4294967295) throw wrong();
        return [v];
      case 'bool':
        if (typeof v !== 'boolean') throw wrong();
        return [v ? 1 : 0];
      default:
        throw new WeftError('Manifest', `parameter \`${p.name}\` has unknown type \`${p.type}\``);
    }
  }

  #write(p, comps) {
    if (p.offset === null || p.offset === undefined) return;
    if (p.offset + 4 * comps.length > this.block.byteLength) {
      throw new WeftError('Invalid', `parameter \`${p.name}\` lies outside the uniform block`);
    }
    comps.forEach((c, i) => {
      const at = p.offset + 4 * i;
      if (p.type === 'i32') this.view.setInt32(at, c, true);
      else if (p.type === 'u32' || p.type === 'bool') this.view.setUint32(at, c, true);
      else this.view.setFloat32(at, c, true);
    });
    this.version++;
  }

  #writeDynamic(f, value) {
    if (f.uniform_offset === null || f.uniform_offset === undefined) return;
    if (f.uniform_offset + 4 > this.block.byteLength) throw new WeftError('Invalid', `feature \`${f.name}\` lies outside the uniform block`);
    this.view.setUint32(f.uniform_offset, value, true);
    this.version++;
  }

  /**
   * Sets a parameter: a number (f32, i32, u32), an array (vec2..vec4, color: linear RGBA,
   * or RGB with alpha 1), or a boolean. Checked like the Rust runtime: the name (with a
   * did-you-mean), the type, finiteness and the declared range.
   */
  set(name, value) {
    const p = this.#param(name);
    const comps = this.#coerce(p, value);
    const bad = comps.find((c) => !Number.isFinite(c));
    if (bad !== undefined) throw new WeftError('NotFinite', `parameter \`${name}\` = ${bad} is not a finite number`);
    if (p.range) {
      const [lo, hi] = p.range;
      for (const c of comps) {
        if (c < lo || c > hi) throw new WeftError('OutOfRange', `parameter \`${name}\` = ${c} is outside its range [${lo}, ${hi}]`);
      }
    }
    this.#write(p, comps);
  }

  /** Reads a parameter back from the uniform block. */
  get(name) {
    const p = this.#param(name);
    const n = COMPONENTS[p.type];
    const at = (i) => p.offset + 4 * i;
    if (p.type === 'i32') return this.view.getInt32(at(0), true);
    if (p.type === 'u32') return this.view.getUint32(at(0), true);
    if (p.type === 'bool') return this.view.getUint32(at(0), true) !== 0;
    const v = Array.from({ length: n }, (_, i) => this.view.getFloat32(at(i), true));
    return n === 1 ? v[0] : v;
  }

  #feature(name) {
    const i = this.info.features.findIndex((f) => f.name === name);
    if (i < 0) {
      throw new WeftError('UnknownFeature', `material \`${this.info.name}\` has no feature \`${name}\`${hint(name, this.info.features.map((f) => f.name))}`);
    }
    return i;
  }

  /** Sets a feature (`on`/`off` or `true`/`false` for toggles). A static feature must select a built variant. */
  setFeature(name, value) {
    this.setFeatures([[name, value]]);
  }

  /**
   * Sets several features at once (`{name: value}` or `[[name, value]]`); the variant is
   * checked only at the end, so a combination may pass through unbuilt ones. On error the
   * instance is unchanged.
   */
  setFeatures(values) {
    const saved = [this.features.slice(), this.block.slice(0)];
    try {
      for (const [name, value] of Array.isArray(values) ? values : Object.entries(values)) {
        const fi = this.#feature(name);
        const f = this.info.features[fi];
        let v = String(value);
        if (f.toggle && (value === true || v === 'true')) v = 'on';
        if (f.toggle && (value === false || v === 'false')) v = 'off';
        const vi = f.values.indexOf(v);
        if (vi < 0) throw new WeftError('UnknownFeatureValue', `feature \`${name}\` has no value \`${value}\`${hint(value, f.values)}; values: ${f.values.join(', ')}`);
        this.features[fi] = vi;
        if (f.mode !== 'static') this.#writeDynamic(f, vi);
      }
      this.variant();
      this.version++;
    } catch (e) {
      this.features = saved[0];
      new Uint8Array(this.block).set(new Uint8Array(saved[1]));
      throw e;
    }
  }

  /** The value of a feature. */
  feature(name) {
    const fi = this.#feature(name);
    return this.info.features[fi].values[this.features[fi]];
  }

  /** The canonical key of the current static feature values. */
  variantKey() {
    const parts = this.info.features
      .map((f, i) => [f, i])
      .filter(([f]) => f.mode === 'static')
      .map(([f, i]) => `${f.name}=${f.values[this.features[i]]}`);
    return parts.length ? parts.join(',') : 'default';
  }

  /** The built variant for the current features. */
  variant() {
    const key = this.variantKey();
    const v = this.info.variants.find((x) => x.key === key);
    if (!v) {
      throw new WeftError('VariantNotBuilt', `variant \`${key}\` of material \`${this.info.name}\` was not built; build it with \`weft build --all-variants\` or add it to the material's [variants] build patterns`);
    }
    return v;
  }

  /**
   * Binds a texture made with `Texture.fromPixels`/`Texture.fromImage`. It must be in the
   * colour space the slot declares. Binding a feature-linked texture switches that feature on.
   */
  setTexture(name, texture) {
    const ti = this.info.textures.findIndex((t) => t.name === name);
    if (ti < 0) {
      throw new WeftError('UnknownTexture', `material \`${this.info.name}\` has no texture \`${name}\`${hint(name, this.info.textures.map((t) => t.name))}`);
    }
    if (!(texture instanceof Texture)) throw new WeftError('Invalid', `texture \`${name}\` must be a weft Texture, not ${describe(texture)}`);
    const slot = this.info.textures[ti];
    if (texture.colorSpace !== slot.color) {
      throw new WeftError('Invalid', `texture slot \`${name}\` is ${slot.color}, but the texture was made as ${texture.colorSpace}`);
    }
    // A feature-linked texture switches its feature on.
    if (slot.feature) this.setFeatures([[slot.feature.name, slot.feature.value]]);
    this.textures[ti] = texture;
    this.version++;
  }

  /** The passes of the current variant, in draw order within the material. */
  passes() {
    return this.info.passes[this.variant().passes] ?? [];
  }

  /** The resources the current variant binds. */
  uses() {
    return this.info.uses[this.variant().uses];
  }
}

/** RGBA8 pixels with the colour space they are in (`srgb` or `linear`). */
export class Texture {
  constructor(width, height, data, colorSpace) {
    if (colorSpace !== 'srgb' && colorSpace !== 'linear') throw new WeftError('Invalid', `colour space must be \`srgb\` or \`linear\`, not \`${colorSpace}\``);
    if (!(width > 0 && height > 0) || data.length !== width * height * 4) {
      throw new WeftError('Invalid', `a ${width}x${height} RGBA8 texture needs ${width * height * 4} bytes, got ${data.length}`);
    }
    Object.assign(this, { width, height, data, colorSpace });
  }

  static fromPixels(width, height, data, colorSpace) {
    return new Texture(width, height, data instanceof Uint8Array ? data : new Uint8Array(data), colorSpace);
  }

  /** From an image, canvas or ImageBitmap, read without colour conversion. */
  static async fromImage(source, colorSpace) {
    const bitmap = await createImageBitmap(source, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d', { colorSpace: 'srgb' });
    ctx.drawImage(bitmap, 0, 0);
    const pixels = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
    return new Texture(bitmap.width, bitmap.height, new Uint8Array(pixels.buffer), colorSpace);
  }

  static solid(rgba, colorSpace) {
    return new Texture(1, 1, new Uint8Array(rgba), colorSpace);
  }
}

const FALLBACK = { white: [255, 255, 255, 255], black: [0, 0, 0, 255], grey: [128, 128, 128, 255], normal: [128, 128, 255, 255] };
const fallbacks = new Map();

/** The 1x1 texture an unbound slot samples (`fallback` of the manifest, in the slot's colour space), shared. */
export function fallbackTexture(kind, colorSpace) {
  const key = `${kind}/${colorSpace}`;
  if (!fallbacks.has(key)) {
    if (!FALLBACK[kind]) throw new WeftError('Manifest', `unknown texture fallback \`${kind}\``);
    fallbacks.set(key, Texture.solid(FALLBACK[kind], colorSpace));
  }
  return fallbacks.get(key);
}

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

function viewProj(camera, aspect) {
  if (camera.viewProj) return camera.viewProj;
  const view = mat4.lookAt(camera.eye, camera.target, camera.up);
  if (camera.kind === 'orthographic') {
    const hh = camera.halfHeight, hw = camera.square ? hh : hh * aspect;
    const dist = Math.hypot(...vec3.sub(camera.target, camera.eye));
    return mat4.mul(mat4.orthographic(-hw, hw, -hh, hh, 0.01, dist * 2 + 10), view);
  }
  return mat4.mul(mat4.perspective((camera.fovY * Math.PI) / 180, aspect, camera.near, camera.far), view);
}

/** A scene as weft-runtime's `Scene::new`: key light from the upper left front, the environment for reflections and ambient, no flat ambient. */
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

// ---------------------------------------------------------------------------------------
// Meshes: interleaved position, normal, tangent (w = handedness), uv0, uv1 (56 bytes), as
// the manifest's `vertex_layout` gives them.

/** The manifest's vertex attributes with their byte offsets (all float32xN). */
function vertexAttributes(lib) {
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
function defaultEnvironment() {
  return (defaultSky ??= skyEnvironment(256));
}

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
function drawList(sc) {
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

function halfToFloat(h) {
  const s = h & 0x8000 ? -1 : 1, e = (h >> 10) & 0x1f, f = h & 0x3ff;
  if (e === 0) return s * Math.pow(2, -14) * (f / 1024);
  if (e === 31) return f ? NaN : s * Infinity;
  return s * Math.pow(2, e - 15) * (1 + f / 1024);
}

const PRESENT_WGSL = `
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

// ---------------------------------------------------------------------------------------
// WebGPU

/** Draws weft materials with WebGPU from the library's WGSL. */
/**
 * One 4 x 4 frame per variant of `list`, after a prewarm made its pipelines: drivers that
 * finish a pipeline at its first draw (SwiftShader, llvmpipe) do that now, not in the first
 * real frame (Unity's `ShaderVariantCollection.WarmUp` draws for the same reason).
 */
async function warmUpDraws(renderer, lib, list) {
  const mesh = Mesh.uvSphere(8, 4);
  const seen = new Set();
  for (const e of list) {
    if (seen.has(`${e.material}|${e.key}`)) continue;
    seen.add(`${e.material}|${e.key}`);
    const sc = scene(Camera.orthoFront());
    sc.objects.push({ mesh, material: lib.instanceOf(e) });
    await renderer.renderHDR(lib, sc, 4, 4);
  }
}

export class WebGPURenderer {
  /** `canvas` may be null for off-screen use (`renderHDR`). */
  static async create(canvas = null, { device = null } = {}) {
    if (!device) {
      if (!globalThis.navigator?.gpu) throw new WeftError('Gpu', 'WebGPU is not available in this browser (no navigator.gpu)');
      const adapter = await navigator.gpu.requestAdapter();
      if (!adapter) throw new WeftError('Gpu', 'WebGPU has no adapter');
      device = await adapter.requestDevice();
    }
    return new WebGPURenderer(device, canvas);
  }

  constructor(device, canvas) {
    this.kind = 'webgpu';
    this.device = device;
    this.canvas = canvas;
    /** Samples per pixel of the render targets (`setSamples`; 1: no MSAA). */
    this.samples = 1;
    this.modules = new Map();
    this.pipelines = new Map();
    this.meshes = new WeakMap();
    /** Pipelines created while drawing because no `prewarm` had made them. */
    this.createdOnRenderPath = 0;
    this.textures = new WeakMap();
    this.materialLayouts = new Map();
    const U = GPUShaderStage, VF = U.VERTEX | U.FRAGMENT;
    this.frameLayout = device.createBindGroupLayout({
      label: 'weft frame',
      entries: [
        { binding: 0, visibility: VF, buffer: { type: 'uniform' } },
        { binding: 1, visibility: VF, texture: { sampleType: 'float', viewDimension: '2d' } },
        { binding: 2, visibility: VF, sampler: { type: 'filtering' } },
      ],
    });
    this.drawLayout = device.createBindGroupLayout({ label: 'weft draw', entries: [{ binding: 0, visibility: VF, buffer: { type: 'uniform' } }] });
    this.sampler = device.createSampler(abi.SAMPLER_MATERIAL_TEXTURE);
    this.envSampler = device.createSampler(abi.SAMPLER_ENVIRONMENT);
    this.setEnvironment(defaultEnvironment());
    if (canvas) {
      this.context = canvas.getContext('webgpu');
      this.format = navigator.gpu.getPreferredCanvasFormat();
      this.context.configure({ device, format: this.format, alphaMode: 'opaque' });
      const module = device.createShaderModule({ code: PRESENT_WGSL });
      this.present = device.createRenderPipeline({ layout: 'auto', vertex: { module, entryPoint: 'vs' }, fragment: { module, entryPoint: 'fs', targets: [{ format: this.format }] } });
    }
  }

  /** An equirectangular linear HDR environment: `{width, height, levels: [Float32Array RGBA per mip], sh}` (see `skyEnvironment`, the default; without `sh` it gives no ambient), or null for black. */
  setEnvironment(env) {
    const levels = env?.levels ?? [new Float32Array([0, 0, 0, 1])];
    const width = env?.width ?? 1, height = env?.height ?? 1;
    const tex = this.device.createTexture({ size: [width, height], format: 'rgba16float', mipLevelCount: levels.length, usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    levels.forEach((data, mip) => {
      const w = Math.max(width >> mip, 1), h = Math.max(height >> mip, 1);
      const half = new Uint16Array(data.length);
      for (let i = 0; i < data.length; i++) half[i] = floatToHalf(data[i]);
      this.device.queue.writeTexture({ texture: tex, mipLevel: mip }, half, { bytesPerRow: w * 8 }, [w, h]);
    });
    this.environment = tex;
    this.environmentData = env;
  }

  #texture(t) {
    let g = this.textures.get(t);
    if (g) return g;
    const mips = Math.floor(Math.log2(Math.max(t.width, t.height))) + 1;
    g = this.device.createTexture({ size: [t.width, t.height], format: t.colorSpace === 'srgb' ? 'rgba8unorm-srgb' : 'rgba8unorm', mipLevelCount: mips, usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    let [w, h, data] = [t.width, t.height, t.data];
    for (let mip = 0; mip < mips; mip++) {
      this.device.queue.writeTexture({ texture: g, mipLevel: mip }, data, { bytesPerRow: w * 4 }, [w, h]);
      [w, h, data] = downsample(w, h, data, t.colorSpace);
    }
    this.textures.set(t, g);
    return g;
  }

  #materialLayout(info) {
    if (this.materialLayouts.has(info)) return this.materialLayouts.get(info);
    const VF = GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT;
    const entries = [];
    if (info.uniform_block) entries.push({ binding: info.uniform_block.binding, visibility: VF, buffer: { type: 'uniform' } });
    for (const t of info.textures) {
      entries.push({ binding: t.binding, visibility: VF, texture: { sampleType: 'float', viewDimension: t.dimension === 'cube' ? 'cube' : '2d' } });
      entries.push({ binding: t.sampler_binding, visibility: VF, sampler: { type: 'filtering' } });
    }
    const layout = this.device.createBindGroupLayout({ label: `weft material ${info.name}`, entries });
    this.materialLayouts.set(info, layout);
    return layout;
  }

  /**
   * The render pipeline of (material, current variant, pass), made with an explicit layout
   * from the manifest. Rejects with a WeftError carrying the compiler's messages if the WGSL
   * does not compile or the pipeline does not build.
   */
  /**
   * Renders with `samples` samples per pixel (multisample anti-aliasing, resolved before
   * read-back), as weft-runtime's `Renderer::set_samples`: WebGPU has 1 and 4. Pipelines are
   * made per sample count (prewarm after setting it).
   */
  setSamples(samples) {
    if (samples !== 1 && samples !== 4) throw new WeftError('Limit', `${samples} samples per pixel: WebGPU renders with 1 or 4`);
    this.samples = samples;
  }

  async pipeline(lib, m, passIndex, format = 'rgba16float', { prewarm = false } = {}) {
    const variant = m.variant();
    if (variant.files.wgsl === undefined) throw new WeftError('MissingShader', `${variant.key}: the library has no WGSL for this variant`);
    const path = new URL(lib.path(m.info, variant.files.wgsl), lib.url).href;
    const pass = m.passes()[passIndex];
    if (!pass) throw new WeftError('Invalid', `variant has no pass ${passIndex}`);
    // The module (by its content-addressed URL) and the pass state make the pipeline.
    const key = `${path}|${JSON.stringify(pass)}|${format}|${this.samples}`;
    if (this.pipelines.has(key)) return this.pipelines.get(key);
    let module = this.modules.get(path);
    if (!module) {
      const code = await lib.text(m.info, variant.files.wgsl);
      module = this.device.createShaderModule({ label: path, code });
      const info = await module.getCompilationInfo();
      const errors = info.messages.filter((x) => x.type === 'error');
      if (errors.length) throw new WeftError('BadShader', `the GPU refuses \`${path}\` from the library: ${errors.map((e) => `${e.lineNum}:${e.linePos} ${e.message}`).join('; ')}`);
      this.modules.set(path, module);
    }
    const ep = lib.manifest.conventions.wgsl.entry_points;
    const stride = lib.manifest.engine.vertex_layout.stride;
    const attributes = vertexAttributes(lib).map(({ shaderLocation, format, offset }) => ({ shaderLocation, format, offset }));
    const component = (c) => ({ srcFactor: c.src, dstFactor: c.dst, operation: c.op });
    const blend = pass.blend ? { color: component(pass.blend.color), alpha: component(pass.blend.alpha) } : undefined;
    const layout = this.device.createPipelineLayout({ bindGroupLayouts: [this.frameLayout, this.#materialLayout(m.info), this.drawLayout] });
    const descriptor = {
      label: `${m.info.name} / ${variant.key} / ${pass.name}`,
      layout,
      vertex: { module, entryPoint: ep.vertex, buffers: [{ arrayStride: stride, attributes }] },
      fragment: { module, entryPoint: ep.fragment, targets: [{ format, blend }] },
      primitive: { topology: 'triangle-list', cullMode: pass.cull, frontFace: 'ccw' },
      depthStencil: { format: 'depth32float', depthWriteEnabled: pass.depth_write, depthCompare: pass.depth_compare },
      multisample: { count: this.samples },
    };
    let pipeline;
    if (prewarm) {
      // Off the render path: the browser compiles it without blocking the page.
      try {
        pipeline = await this.device.createRenderPipelineAsync(descriptor);
      } catch (e) {
        throw new WeftError('BadShader', `${m.info.name} / ${variant.key} (pipeline): ${e.message}`);
      }
    } else {
      this.device.pushErrorScope('validation');
      pipeline = this.device.createRenderPipeline(descriptor);
      const error = await this.device.popErrorScope();
      if (error) throw new WeftError('BadShader', `${m.info.name} / ${variant.key} (pipeline): ${error.message}`);
      this.createdOnRenderPath++;
    }
    this.pipelines.set(key, pipeline);
    return pipeline;
  }

  /**
   * Creates the pipelines of `list` (default: every pass of every variant, `lib.warmList()`)
   * with `createRenderPipelineAsync`, all at once, before the first frame, then draws each
   * variant once at 4 x 4 (`warmUpDraws`): `render` creates none (`createdOnRenderPath`
   * stays 0). Resolves with the number made.
   */
  async prewarm(lib, list = lib.warmList(), format = 'rgba16float') {
    const before = this.pipelines.size;
    // One chain per variant (its passes share a module), the variants in parallel.
    const byVariant = new Map();
    for (const e of list) {
      const k = `${e.material}|${e.key}`;
      byVariant.set(k, [...(byVariant.get(k) ?? []), e]);
    }
    await Promise.all([...byVariant.values()].map(async (entries) => {
      for (const e of entries) await this.pipeline(lib, lib.instanceOf(e), e.pass, format, { prewarm: true });
    }));
    const made = this.pipelines.size - before;
    await warmUpDraws(this, lib, list);
    return made;
  }

  #materialGroup(m) {
    const info = m.info;
    const entries = [];
    if (info.uniform_block) {
      const buf = this.device.createBuffer({ size: Math.max(16, Math.ceil(m.block.byteLength / 16) * 16), usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      this.device.queue.writeBuffer(buf, 0, m.block);
      entries.push({ binding: info.uniform_block.binding, resource: { buffer: buf } });
    }
    info.textures.forEach((t, i) => {
      const tex = m.textures[i] ? this.#texture(m.textures[i]) : this.#texture(fallbackTexture(t.fallback, t.color));
      entries.push({ binding: t.binding, resource: tex.createView() });
      entries.push({ binding: t.sampler_binding, resource: this.sampler });
    });
    return this.device.createBindGroup({ layout: this.#materialLayout(info), entries });
  }

  #uniform(bytes) {
    const buf = this.device.createBuffer({ size: Math.ceil(bytes.byteLength / 16) * 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.device.queue.writeBuffer(buf, 0, bytes);
    return buf;
  }

  /** The mesh's buffers on this renderer's device (a mesh may be drawn by several). */
  #mesh(mesh) {
    let buffers = this.meshes.get(mesh);
    if (!buffers) {
      const vb = this.device.createBuffer({ size: mesh.vertices.byteLength, usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
      this.device.queue.writeBuffer(vb, 0, mesh.vertices);
      const ib = this.device.createBuffer({ size: mesh.indices.byteLength, usage: GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST });
      this.device.queue.writeBuffer(ib, 0, mesh.indices);
      buffers = { vb, ib };
      this.meshes.set(mesh, buffers);
    }
    return buffers;
  }

  /** Draws `sc` into a new RGBA16F texture of `width` x `height`; returns it. */
  async #draw(lib, sc, width, height) {
    const d = this.device;
    const draws = drawList(sc);
    const prepared = [];
    for (const dr of draws) {
      const o = sc.objects[dr.object];
      prepared.push({ dr, o, pipeline: await this.pipeline(lib, o.material, dr.pass) });
    }
    const color = d.createTexture({ size: [width, height], format: 'rgba16float', usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC | GPUTextureUsage.TEXTURE_BINDING });
    const depth = d.createTexture({ size: [width, height], format: 'depth32float', sampleCount: this.samples, usage: GPUTextureUsage.RENDER_ATTACHMENT });
    // With MSAA: a multisampled colour target that resolves into `color`.
    const msaa = this.samples > 1 ? d.createTexture({ size: [width, height], format: 'rgba16float', sampleCount: this.samples, usage: GPUTextureUsage.RENDER_ATTACHMENT }) : null;
    const frame = d.createBindGroup({
      layout: this.frameLayout,
      entries: [
        { binding: 0, resource: { buffer: this.#uniform(frameBytes(lib, sc, width / height, this.environmentData)) } },
        { binding: 1, resource: this.environment.createView() },
        { binding: 2, resource: this.envSampler },
      ],
    });
    d.pushErrorScope('validation');
    const enc = d.createCommandEncoder();
    const pass = enc.beginRenderPass({
      colorAttachments: [
        msaa
          ? { view: msaa.createView(), resolveTarget: color.createView(), loadOp: 'clear', storeOp: 'discard', clearValue: [0, 0, 0, 0] }
          : { view: color.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 0] },
      ],
      depthStencilAttachment: { view: depth.createView(), depthLoadOp: 'clear', depthStoreOp: 'store', depthClearValue: 1 },
    });
    pass.setBindGroup(GROUP_FRAME, frame);
    for (const { dr, o, pipeline } of prepared) {
      const { vb, ib } = this.#mesh(o.mesh);
      pass.setPipeline(pipeline);
      pass.setBindGroup(GROUP_MATERIAL, this.#materialGroup(o.material));
      pass.setBindGroup(GROUP_DRAW, d.createBindGroup({ layout: this.drawLayout, entries: [{ binding: 0, resource: { buffer: this.#uniform(drawBytes(lib, dr.model, dr.shells)) } }] }));
      pass.setVertexBuffer(0, vb);
      pass.setIndexBuffer(ib, 'uint32');
      pass.drawIndexed(o.mesh.indices.length, dr.instances);
    }
    pass.end();
    d.queue.submit([enc.finish()]);
    const error = await d.popErrorScope();
    if (error) throw new WeftError('Gpu', `rendering: ${error.message}`);
    return color;
  }

  /** Renders `sc` and reads back linear HDR RGBA (rows top to bottom) as a Float32Array. */
  async renderHDR(lib, sc, width, height) {
    const color = await this.#draw(lib, sc, width, height);
    const bpr = Math.ceil((width * 8) / 256) * 256;
    const readback = this.device.createBuffer({ size: bpr * height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const enc = this.device.createCommandEncoder();
    enc.copyTextureToBuffer({ texture: color }, { buffer: readback, bytesPerRow: bpr }, [width, height]);
    this.device.queue.submit([enc.finish()]);
    await readback.mapAsync(GPUMapMode.READ);
    const halves = new Uint16Array(readback.getMappedRange());
    const out = new Float32Array(width * height * 4);
    for (let y = 0; y < height; y++) for (let x = 0; x < width * 4; x++) out[y * width * 4 + x] = halfToFloat(halves[(y * bpr) / 2 + x]);
    readback.unmap();
    color.destroy();
    return out;
  }

  /** Renders `sc` to the canvas (tone-mapped, over a grey background). */
  async render(lib, sc) {
    if (!this.canvas) throw new WeftError('Invalid', 'this renderer has no canvas');
    const { width, height } = this.canvas;
    const color = await this.#draw(lib, sc, width, height);
    const enc = this.device.createCommandEncoder();
    const pass = enc.beginRenderPass({ colorAttachments: [{ view: this.context.getCurrentTexture().createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }] });
    pass.setPipeline(this.present);
    pass.setBindGroup(0, this.device.createBindGroup({ layout: this.present.getBindGroupLayout(0), entries: [{ binding: 0, resource: color.createView() }] }));
    pass.draw(3);
    pass.end();
    this.device.queue.submit([enc.finish()]);
    await this.device.queue.onSubmittedWorkDone();
    color.destroy();
  }
}

function floatToHalf(v) {
  const f = new Float32Array([v]);
  const x = new Uint32Array(f.buffer)[0];
  const s = (x >> 16) & 0x8000, e = ((x >> 23) & 0xff) - 127 + 15, m = x & 0x7fffff;
  if (e <= 0) return s | (e < -10 ? 0 : ((m | 0x800000) >> (1 - e + 13)));
  if (e >= 31) return s | 0x7c00 | ((x & 0x7fffffff) > 0x7f800000 ? 0x200 : 0);
  return s | (e << 10) | (m >> 13);
}

/** One mip level down (2x2 box filter; in linear light for sRGB data). */
function downsample(w, h, data, space) {
  const nw = Math.max(w >> 1, 1), nh = Math.max(h >> 1, 1);
  const out = new Uint8Array(nw * nh * 4);
  const toLin = (v) => { v /= 255; return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4); };
  const toSrgb = (v) => Math.round(255 * (v <= 0.0031308 ? v * 12.92 : 1.055 * Math.pow(v, 1 / 2.4) - 0.055));
  for (let y = 0; y < nh; y++) for (let x = 0; x < nw; x++) for (let c = 0; c < 4; c++) {
    let s = 0;
    for (const [dx, dy] of [[0, 0], [1, 0], [0, 1], [1, 1]]) {
      const v = data[((Math.min(2 * y + dy, h - 1)) * w + Math.min(2 * x + dx, w - 1)) * 4 + c];
      s += space === 'srgb' && c < 3 ? toLin(v) : v;
    }
    s /= 4;
    out[(y * nw + x) * 4 + c] = space === 'srgb' && c < 3 ? toSrgb(s) : Math.round(s);
  }
  return [nw, nh, out];
}

// ---------------------------------------------------------------------------------------
// WebGL2

const GL_BLEND = abi.GL_BLEND_FACTOR;
const GL_OP = abi.GL_BLEND_EQUATION;
/** Uniform-buffer binding points: one per engine group. */
const GL_BLOCK_POINT = { frame: GROUP_FRAME, material: GROUP_MATERIAL, draw: GROUP_DRAW };

const PRESENT_VS = `#version 300 es
out vec2 uv;
void main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); uv = p; gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }`;
const PRESENT_FS = `#version 300 es
precision highp float;
uniform highp sampler2D hdr;
in vec2 uv; out vec4 color;
vec3 aces(vec3 x) { x *= 0.6; return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
vec3 srgb(vec3 v) { return mix(1.055 * pow(v, vec3(1.0 / 2.4)) - 0.055, v * 12.92, vec3(lessThanEqual(v, vec3(0.0031308)))); }
void main() {
  // The HDR target holds the image top row first (naga's GL clip-space flip): read it flipped.
  vec4 c = texture(hdr, vec2(uv.x, 1.0 - uv.y));
  color = vec4(srgb(aces(c.rgb) + vec3(0.18) * (1.0 - clamp(c.a, 0.0, 1.0))), 1.0);
}`;

/**
 * Draws weft materials with WebGL2 from the library's GLSL ES 3.00 files, following the
 * manifest's `glsl-es` conventions: naga's vertex stage flips clip-space y, so the passes
 * declare clockwise front faces and the image lands in the framebuffer top row first (the
 * same row order as WebGPU's); the canvas is drawn from it flipped back.
 */
export class WebGL2Renderer {
  static async create(canvas = null, { gl = null } = {}) {
    const c = canvas ?? new OffscreenCanvas(1, 1);
    gl = gl ?? c.getContext('webgl2', { antialias: false, premultipliedAlpha: false });
    if (!gl) throw new WeftError('Gpu', 'WebGL2 is not available in this browser');
    if (!gl.getExtension('EXT_color_buffer_float')) throw new WeftError('Gpu', 'WebGL2 lacks EXT_color_buffer_float (HDR render targets)');
    return new WebGL2Renderer(gl, canvas);
  }

  constructor(gl, canvas) {
    this.kind = 'webgl2';
    this.gl = gl;
    this.canvas = canvas;
    /** Samples per pixel of the render targets (`setSamples`; 1: no MSAA). */
    this.samples = 1;
    this.programs = new Map();
    this.meshes = new WeakMap();
    /** Programs linked while drawing because no `prewarm` had linked them. */
    this.createdOnRenderPath = 0;
    this.textures = new WeakMap();
    this.setEnvironment(defaultEnvironment());
    this.present = this.#link(PRESENT_VS, PRESENT_FS, 'present');
  }

  setEnvironment(env) {
    const gl = this.gl;
    const levels = env?.levels ?? [new Float32Array([0, 0, 0, 1])];
    const width = env?.width ?? 1, height = env?.height ?? 1;
    const tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    levels.forEach((data, mip) => gl.texImage2D(gl.TEXTURE_2D, mip, gl.RGBA16F, Math.max(width >> mip, 1), Math.max(height >> mip, 1), 0, gl.RGBA, gl.FLOAT, data));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, levels.length - 1);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    this.environment = tex;
    this.environmentData = env;
  }

  #compile(type, source, label) {
    const gl = this.gl;
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(s);
      gl.deleteShader(s);
      throw new WeftError('BadShader', `the GPU refuses \`${label}\` from the library: ${log}`);
    }
    return s;
  }

  #link(vs, fs, label) {
    const gl = this.gl;
    const p = gl.createProgram();
    gl.attachShader(p, this.#compile(gl.VERTEX_SHADER, vs, `${label} (vertex)`));
    gl.attachShader(p, this.#compile(gl.FRAGMENT_SHADER, fs, `${label} (fragment)`));
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new WeftError('BadShader', `${label}: the GLSL ES stages do not link: ${gl.getProgramInfoLog(p)}`);
    return p;
  }

  /**
   * The linked program of a material's current variant, with its uniform blocks bound to
   * the group's binding point and its samplers to the manifest's texture units. Rejects
   * with a WeftError if a stage does not compile, the pair does not link, or a name the
   * manifest lists does not resolve.
   */
  async program(lib, m, { prewarm = false } = {}) {
    const variant = m.variant();
    const files = variant.files['glsl-es'];
    if (!files) throw new WeftError('MissingShader', `${variant.key}: the library has no GLSL ES for this variant`);
    const key = files.map((i) => new URL(lib.path(m.info, i), lib.url).href).join('|');
    if (this.programs.has(key)) return this.programs.get(key);
    if (!prewarm) this.createdOnRenderPath++;
    const [vs, fs] = await Promise.all(files.map((i) => lib.text(m.info, i)));
    const label = `${lib.path(m.info, files[0])} + ${lib.path(m.info, files[1])}`;
    const gl = this.gl;
    const p = this.#link(vs, fs, label);
    const names = m.info.gl_names[variant.gl_names];
    const units = { environment: abi.ENVIRONMENT_UNIT };
    for (const t of m.info.textures) units[t.name] = t.unit;
    const blocks = [];
    const samplers = [];
    // A driver drops what the program does not read (the contract: a name may not resolve).
    const dropped = [];
    for (const stage of ['vertex', 'fragment']) {
      for (const [resource, glName] of Object.entries(names[stage].blocks)) {
        if (!(resource in GL_BLOCK_POINT)) throw new WeftError('Manifest', `${label}: \`${resource}\` is not a uniform block of the engine ABI`);
        const index = gl.getUniformBlockIndex(p, glName);
        if (index === gl.INVALID_INDEX) {
          dropped.push(glName);
          continue;
        }
        gl.uniformBlockBinding(p, index, GL_BLOCK_POINT[resource]);
        blocks.push({ resource, glName, index, size: gl.getActiveUniformBlockParameter(p, index, gl.UNIFORM_BLOCK_DATA_SIZE) });
      }
      for (const [resource, glName] of Object.entries(names[stage].samplers)) {
        if (!(resource in units)) throw new WeftError('Manifest', `${label}: \`${resource}\` is neither the environment nor a texture of the material`);
        const loc = gl.getUniformLocation(p, glName);
        if (loc === null) {
          dropped.push(glName);
          continue;
        }
        samplers.push({ resource, glName, loc, unit: units[resource] });
      }
    }
    gl.useProgram(p);
    for (const s of samplers) gl.uniform1i(s.loc, s.unit);
    const firstInstance = gl.getUniformLocation(p, 'naga_vs_first_instance');
    if (firstInstance !== null) gl.uniform1ui(firstInstance, 0);
    const program = { program: p, blocks, samplers, dropped, label };
    this.programs.set(key, program);
    return program;
  }

  /**
   * Links the programs of `list` (default: every variant, `lib.warmList()`) before the first
   * frame, then draws each variant once at 4 x 4 (`warmUpDraws`): `render` links none
   * (`createdOnRenderPath` stays 0). A WebGL2 program holds every pass of its variant (the
   * pass state is set per draw). Resolves with the number linked.
   */
  async prewarm(lib, list = lib.warmList()) {
    const before = this.programs.size;
    const seen = new Set();
    for (const e of list) {
      if (seen.has(`${e.material}|${e.key}`)) continue;
      seen.add(`${e.material}|${e.key}`);
      await this.program(lib, lib.instanceOf(e), { prewarm: true });
    }
    const made = this.programs.size - before;
    await warmUpDraws(this, lib, list);
    return made;
  }

  /** std140 offsets of a linked program's block members, by member name (for checks). */
  blockOffsets(program, block) {
    const gl = this.gl;
    const indices = gl.getActiveUniformBlockParameter(program.program, block.index, gl.UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES);
    const offsets = gl.getActiveUniforms(program.program, indices, gl.UNIFORM_OFFSET);
    const out = {};
    [...indices].forEach((ui, k) => {
      const name = gl.getActiveUniform(program.program, ui).name;
      out[name.split('.').pop().replace(/\[0\]$/, '')] = offsets[k];
      out[name] = offsets[k];
    });
    return out;
  }

  #texture(t) {
    let g = this.textures.get(t);
    if (g) return g;
    const gl = this.gl;
    g = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, g);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, t.colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8, t.width, t.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, t.data);
    let [w, h, data, mip] = [t.width, t.height, t.data, 0];
    while (w > 1 || h > 1) {
      [w, h, data] = downsample(w, h, data, t.colorSpace);
      gl.texImage2D(gl.TEXTURE_2D, ++mip, t.colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8, w, h, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
    }
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
    this.textures.set(t, g);
    return g;
  }

  #ubo(point, bytes, minSize) {
    const gl = this.gl;
    const size = Math.max(Math.ceil(bytes.byteLength / 16) * 16, minSize);
    const data = new Uint8Array(size);
    data.set(new Uint8Array(bytes));
    const buf = gl.createBuffer();
    gl.bindBuffer(gl.UNIFORM_BUFFER, buf);
    gl.bufferData(gl.UNIFORM_BUFFER, data, gl.STREAM_DRAW);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, point, buf);
    return buf;
  }

  /** The mesh's vertex array in this renderer's context (a mesh may be drawn by several). */
  #mesh(lib, mesh) {
    const gl = this.gl;
    let arrays = this.meshes.get(mesh);
    if (!arrays) {
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      const vb = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, vb);
      gl.bufferData(gl.ARRAY_BUFFER, mesh.vertices, gl.STATIC_DRAW);
      for (const a of vertexAttributes(lib)) {
        gl.enableVertexAttribArray(a.shaderLocation);
        gl.vertexAttribPointer(a.shaderLocation, a.components, gl.FLOAT, false, VERTEX_STRIDE, a.offset);
      }
      const ib = gl.createBuffer();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
      gl.bindVertexArray(null);
      arrays = { vao };
      this.meshes.set(mesh, arrays);
    }
    return arrays;
  }

  /** Draws `sc` into the bound framebuffer of `width` x `height`. */
  async #draw(lib, sc, width, height) {
    const gl = this.gl;
    const draws = drawList(sc);
    const prepared = [];
    for (const dr of draws) prepared.push({ dr, o: sc.objects[dr.object], program: await this.program(lib, sc.objects[dr.object].material) });
    gl.viewport(0, 0, width, height);
    gl.clearColor(0, 0, 0, 0);
    gl.clearDepth(1);
    gl.depthMask(true);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    const frameBytesBuf = frameBytes(lib, sc, width / height, this.environmentData);
    const temp = [];
    for (const { dr, o, program } of prepared) {
      const m = o.material;
      const pass = dr.passInfo;
      gl.useProgram(program.program);
      const minSize = (r) => Math.max(0, ...program.blocks.filter((b) => b.resource === r).map((b) => b.size));
      temp.push(this.#ubo(GL_BLOCK_POINT.frame, frameBytesBuf, minSize('frame')));
      temp.push(this.#ubo(GL_BLOCK_POINT.draw, drawBytes(lib, dr.model, dr.shells), minSize('draw')));
      if (m.info.uniform_block) temp.push(this.#ubo(GL_BLOCK_POINT.material, m.block, minSize('material')));
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, this.environment);
      m.info.textures.forEach((t, i) => {
        gl.activeTexture(gl.TEXTURE0 + t.unit);
        gl.bindTexture(gl.TEXTURE_2D, m.textures[i] ? this.#texture(m.textures[i]) : this.#texture(fallbackTexture(t.fallback, t.color)));
      });
      if (pass.blend) {
        gl.enable(gl.BLEND);
        const { color: c, alpha: a } = pass.blend;
        gl.blendFuncSeparate(GL_BLEND[c.src], GL_BLEND[c.dst], GL_BLEND[a.src], GL_BLEND[a.dst]);
        gl.blendEquationSeparate(GL_OP[c.op], GL_OP[a.op]);
      } else gl.disable(gl.BLEND);
      // The manifest's glsl-es conventions: clockwise front faces with its cull modes.
      gl.frontFace(lib.manifest.conventions['glsl-es']?.front_face === 'ccw' ? gl.CCW : gl.CW);
      if (pass.cull === 'none') gl.disable(gl.CULL_FACE);
      else {
        gl.enable(gl.CULL_FACE);
        gl.cullFace(pass.cull === 'front' ? gl.FRONT : gl.BACK);
      }
      gl.depthMask(pass.depth_write);
      gl.bindVertexArray(this.#mesh(lib, o.mesh).vao);
      gl.drawElementsInstanced(gl.TRIANGLES, o.mesh.indices.length, gl.UNSIGNED_INT, 0, dr.instances);
    }
    gl.bindVertexArray(null);
    gl.depthMask(true);
    const err = gl.getError();
    for (const b of temp) gl.deleteBuffer(b);
    if (err !== gl.NO_ERROR) throw new WeftError('Gpu', `rendering: GL error 0x${err.toString(16)}`);
  }

  /**
   * Renders with `samples` samples per pixel (multisampled renderbuffers blitted to the
   * target before read-back), as weft-runtime's `Renderer::set_samples`; a count the context
   * lacks for RGBA16F is a WeftError('Limit') that lists the ones it has.
   */
  setSamples(samples) {
    const gl = this.gl;
    const counts = [1, ...Array.from(gl.getInternalformatParameter(gl.RENDERBUFFER, gl.RGBA16F, gl.SAMPLES) ?? [])].sort((a, b) => a - b);
    if (!counts.includes(samples)) throw new WeftError('Limit', `${samples} samples per pixel: this WebGL2 context renders with ${counts.join(', ')}`);
    this.samples = samples;
  }

  /** With MSAA: a multisampled framebuffer (colour and depth renderbuffers) drawn into, then resolved. */
  #multisampled(width, height) {
    const gl = this.gl;
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    const [color, depth] = [gl.createRenderbuffer(), gl.createRenderbuffer()];
    gl.bindRenderbuffer(gl.RENDERBUFFER, color);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.RGBA16F, width, height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.DEPTH_COMPONENT32F, width, height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new WeftError('Gpu', `the ${this.samples}-sample RGBA16F render target is not complete`);
    return { fb, color, depth };
  }

  /** Draws `sc` into target `t` (through its multisampled framebuffer when it has one). */
  async #drawInto(t, lib, sc, width, height) {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.msaa ? t.msaa.fb : t.fb);
    await this.#draw(lib, sc, width, height);
    if (!t.msaa) return;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, t.msaa.fb);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, t.fb);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
  }

  #target(width, height) {
    const gl = this.gl;
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    const color = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, color);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA16F, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0);
    const depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT32F, width, height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new WeftError('Gpu', 'the RGBA16F render target is not complete');
    const msaa = this.samples > 1 ? this.#multisampled(width, height) : null;
    return { fb, color, depth, msaa };
  }

  #release(t) {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(t.fb);
    gl.deleteTexture(t.color);
    gl.deleteRenderbuffer(t.depth);
    if (t.msaa) {
      gl.deleteFramebuffer(t.msaa.fb);
      gl.deleteRenderbuffer(t.msaa.color);
      gl.deleteRenderbuffer(t.msaa.depth);
    }
  }

  /** Renders `sc` and reads back linear HDR RGBA (rows top to bottom) as a Float32Array. */
  async renderHDR(lib, sc, width, height) {
    const gl = this.gl;
    const t = this.#target(width, height);
    try {
      await this.#drawInto(t, lib, sc, width, height);
      const out = new Float32Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, out);
      return out;
    } finally {
      this.#release(t);
    }
  }

  /** Renders `sc` to the canvas (tone-mapped, over a grey background). */
  async render(lib, sc) {
    if (!this.canvas) throw new WeftError('Invalid', 'this renderer has no canvas');
    const gl = this.gl;
    const { width, height } = this.canvas;
    const t = this.#target(width, height);
    try {
      await this.#drawInto(t, lib, sc, width, height);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.viewport(0, 0, width, height);
      gl.disable(gl.DEPTH_TEST);
      gl.disable(gl.BLEND);
      gl.disable(gl.CULL_FACE);
      gl.useProgram(this.present);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, t.color);
      gl.uniform1i(gl.getUniformLocation(this.present, 'hdr'), 0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    } finally {
      this.#release(t);
    }
  }
}

/** A renderer for `canvas`: WebGPU where `navigator.gpu` works, else WebGL2. */
export async function createRenderer(canvas, { prefer = 'webgpu' } = {}) {
  if (prefer === 'webgpu' && globalThis.navigator?.gpu) {
    try {
      return await WebGPURenderer.create(canvas);
    } catch {
      // fall through to WebGL2
    }
  }
  return WebGL2Renderer.create(canvas);
}
