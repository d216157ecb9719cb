// weft.js: a library: its manifest, its files checked against their SHA-256 names.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import { FILE_HASH_DIGITS, FORMAT_VERSION, WeftError, hint } from './names.js';
import { MaterialInstance } from './instance.js';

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
