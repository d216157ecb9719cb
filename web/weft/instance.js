// weft.js: material instances (parameter values, features, textures) and textures.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import { WeftError, hint } from './names.js';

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
    /** Texels on a side. */
    this.width = width;
    this.height = height;
    /** RGBA8, rows from the top. */
    this.data = data;
    /** `srgb` or `linear`: the slot colour space it may be bound to. */
    this.colorSpace = colorSpace;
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
