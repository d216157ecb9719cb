// weft.js: the WebGPU renderer.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import * as abi from '../weft-abi.js';
import { GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL, WeftError } from './names.js';
import { fallbackTexture } from './instance.js';
import { Camera, scene } from './math.js';
import { Mesh, vertexAttributes } from './mesh.js';
import { defaultEnvironment } from './environment.js';
import { PRESENT_WGSL, drawBytes, drawList, frameBytes, halfToFloat } from './uniforms.js';

// ---------------------------------------------------------------------------------------
// WebGPU

/** Draws weft materials with WebGPU from the library's WGSL. */
/**
 * One 4 x 4 frame per variant of `list`, after a prewarm made its pipelines: drivers that
 * finish a pipeline at its first draw (SwiftShader, llvmpipe) do that now, not in the first
 * real frame (Unity's `ShaderVariantCollection.WarmUp` draws for the same reason).
 */
export async function warmUpDraws(renderer, lib, list) {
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
export function downsample(w, h, data, space) {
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
