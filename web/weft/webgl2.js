// weft.js: the WebGL2 renderer (GLSL ES 3.00).
// One module of weft.js, by concern; web/weft.js re-exports its API.
import * as abi from '../weft-abi.js';
import { GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL, VERTEX_STRIDE, WeftError } from './names.js';
import { fallbackTexture } from './instance.js';
import { vertexAttributes } from './mesh.js';
import { defaultEnvironment } from './environment.js';
import { drawBytes, drawList, frameBytes } from './uniforms.js';
import { downsample, warmUpDraws } from './webgpu.js';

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
