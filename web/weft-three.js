// weft-three.js: weft materials on three.js meshes (three's WebGLRenderer, GLSL ES 3.00).
//
//   import * as THREE from 'three';
//   import * as weft from './weft.js';
//   import { WeftMesh, createWeftTarget } from './weft-three.js';
//   const lib = await weft.Library.open('/shaders-out/');
//   const mesh = await WeftMesh.create(lib, lib.instance('satin'), new THREE.SphereGeometry(1, 128, 64));
//   scene.add(mesh);
//   mesh.prepare(renderer, scene, camera);   // links the programs, binds the uniform blocks
//
// The camera, the mesh's world transform, the first DirectionalLight and the AmbientLights
// come from the three.js scene. Each pass of the material's current variant is one child
// mesh with that pass's blend, cull and depth write; shell passes are one instanced draw.
//
// The GL conventions (manifest `conventions["glsl-es"]`): naga's vertex stage negates
// clip-space y and maps depth from WebGPU's 0..1 to GL's -1..1. three.js renders in GL's
// orientation, so the frame's view-projection is three's projection remapped to depth 0..1
// and pre-flipped in y; the two flips cancel and faces keep three's counter-clockwise
// winding. Uniform blocks are bound to binding points 0 (frame), 1 (material), 2 (draw), by
// the names the manifest lists; three.js binds the samplers by name.
//
// Output is linear HDR radiance, as weft-runtime's: render into `createWeftTarget()` and
// show it with `WeftToneMap` (ACES as `weft render`, then sRGB).

import * as THREE from 'three';
import { WeftError, frameBytes, drawBytes, fallbackTexture, skyEnvironment } from './weft.js';
import { GROUP_FRAME, GROUP_MATERIAL, GROUP_DRAW } from './weft-abi.js';

const POINT = { frame: GROUP_FRAME, material: GROUP_MATERIAL, draw: GROUP_DRAW };

/** The manifest's (WebGPU's) blend factor names to three.js's. */
const THREE_BLEND = {
  zero: THREE.ZeroFactor, one: THREE.OneFactor, src: THREE.SrcColorFactor, 'one-minus-src': THREE.OneMinusSrcColorFactor,
  'src-alpha': THREE.SrcAlphaFactor, 'one-minus-src-alpha': THREE.OneMinusSrcAlphaFactor, 'dst-alpha': THREE.DstAlphaFactor,
  'one-minus-dst-alpha': THREE.OneMinusDstAlphaFactor, dst: THREE.DstColorFactor, 'one-minus-dst': THREE.OneMinusDstColorFactor,
};
const THREE_OP = { add: THREE.AddEquation, subtract: THREE.SubtractEquation, 'reverse-subtract': THREE.ReverseSubtractEquation, min: THREE.MinEquation, max: THREE.MaxEquation };

/** GL depth -1..1 to WebGPU's 0..1, then y negated (naga's GL vertex stage negates it back). */
const GL_TO_WEFT = new THREE.Matrix4().set(1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 1);

/** A three.js texture from a weft Texture (sRGB or linear as made, mipmapped, repeating). */
export function threeTexture(t) {
  if (t._three) return t._three;
  const tex = new THREE.DataTexture(t.data, t.width, t.height, THREE.RGBAFormat, THREE.UnsignedByteType);
  tex.colorSpace = t.colorSpace === 'srgb' ? THREE.SRGBColorSpace : THREE.NoColorSpace;
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  tex.magFilter = THREE.LinearFilter;
  tex.minFilter = THREE.LinearMipmapLinearFilter;
  tex.generateMipmaps = true;
  tex.flipY = false;
  tex.needsUpdate = true;
  t._three = tex;
  return tex;
}

let defaultSky = null;
/** weft.js's default environment (weft-runtime's sky, prefiltered), computed once. */
export function defaultEnvironment() {
  return (defaultSky ??= skyEnvironment(256));
}

/** A three.js texture of an equirectangular environment (`skyEnvironment()`'s form): half float, its own mips. */
export function environmentTexture(env) {
  if (env._three) return env._three;
  const half = (data) => Uint16Array.from(data, (v) => THREE.DataUtils.toHalfFloat(v));
  const tex = new THREE.DataTexture(half(env.levels[0]), env.width, env.height, THREE.RGBAFormat, THREE.HalfFloatType);
  tex.mipmaps = env.levels.map((data, i) => ({ data: half(data), width: Math.max(env.width >> i, 1), height: Math.max(env.height >> i, 1) }));
  tex.generateMipmaps = false;
  tex.wrapS = THREE.RepeatWrapping;
  tex.wrapT = THREE.ClampToEdgeWrapping;
  tex.magFilter = THREE.LinearFilter;
  tex.minFilter = THREE.LinearMipmapLinearFilter;
  tex.colorSpace = THREE.NoColorSpace;
  tex.flipY = false;
  tex.needsUpdate = true;
  env._three = tex;
  return tex;
}

/**
 * The attributes weft's vertex stages read, by the names naga gave them (`_p2vs_locationN`,
 * N the manifest's `vertex_layout` location), from a three.js geometry: position,
 * normal, tangent (computed when absent; w = handedness), uv, uv1 (uv when absent).
 */
export function weftGeometry(lib, source) {
  const g = source.index ? source : source.toNonIndexed();
  if (!g.getAttribute('tangent') && g.index && g.getAttribute('uv') && g.getAttribute('normal')) g.computeTangents();
  const from = {
    position: g.getAttribute('position'),
    normal: g.getAttribute('normal'),
    tangent: g.getAttribute('tangent'),
    uv0: g.getAttribute('uv'),
    uv1: g.getAttribute('uv1') ?? g.getAttribute('uv'),
  };
  const out = new THREE.InstancedBufferGeometry();
  out.setIndex(g.index);
  for (const a of lib.manifest.engine.vertex_layout.attributes) {
    const attr = from[a.name];
    if (!attr) throw new WeftError('Invalid', `the geometry has no \`${a.name}\` attribute, which weft's vertex stage reads`);
    out.setAttribute(`_p2vs_location${a.location}`, attr);
  }
  out.instanceCount = 1;
  out.boundingSphere = g.boundingSphere ?? (g.computeBoundingSphere(), g.boundingSphere);
  return out;
}

/** A three.js geometry holding a weft.js `Mesh` (the runtime's procedural meshes, vertex for vertex). */
export function geometryFromWeftMesh(mesh) {
  const g = new THREE.BufferGeometry();
  const buf = new THREE.InterleavedBuffer(mesh.vertices, 14);
  g.setAttribute('position', new THREE.InterleavedBufferAttribute(buf, 3, 0));
  g.setAttribute('normal', new THREE.InterleavedBufferAttribute(buf, 3, 3));
  g.setAttribute('tangent', new THREE.InterleavedBufferAttribute(buf, 4, 6));
  g.setAttribute('uv', new THREE.InterleavedBufferAttribute(buf, 2, 10));
  g.setAttribute('uv1', new THREE.InterleavedBufferAttribute(buf, 2, 12));
  g.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
  g.computeBoundingSphere();
  return g;
}

/** A three.js object drawing one weft material instance on a geometry. */
export class WeftMesh extends THREE.Group {
  /** Loads the variant's GLSL ES files and builds one child mesh per pass. */
  /**
   * `options.environment`: an equirectangular environment as `skyEnvironment()` makes
   * (default: that sky, as weft-runtime's); `options.environmentIntensity` (default 1, 0
   * turns reflections off) and `options.environmentAmbient` (default 1: the environment's
   * harmonics as diffuse ambient, added to the scene's AmbientLights; both 0 are `weft
   * render --no-environment`).
   */
  static async create(lib, instance, geometry, options = {}) {
    const m = new WeftMesh(lib, instance, geometry, options);
    await m.update();
    return m;
  }

  constructor(lib, instance, geometry, { environment = defaultEnvironment(), environmentIntensity = 1, environmentAmbient = 1 } = {}) {
    super();
    this.environment = environment;
    this.lib = lib;
    this.instance = instance;
    this.source = geometry;
    this.geometryForWeft = weftGeometry(lib, geometry);
    this.built = null;
    this.buffers = new Map();
    this.frame = { ambient: [0, 0, 0], environmentIntensity, environmentAmbient, time: 0, aov: 0 };
  }

  /** Rebuilds the passes when a static feature or texture changed (call after `setFeature`). */
  async update() {
    const inst = this.instance;
    const variant = inst.variant();
    const info = inst.info;
    const files = variant.files['glsl-es'];
    if (!files) throw new WeftError('MissingShader', `${variant.key}: the library has no GLSL ES for this variant`);
    const key = `${variant.key}|${inst.textures.map((t) => (t ? 1 : 0)).join('')}`;
    if (this.built === key) return;
    const [vs, fs] = await Promise.all(files.map((i) => this.lib.text(info, i)));
    const strip = (s) => s.replace(/^#version 300 es\s*\n/, '');
    const names = info.gl_names[variant.gl_names];
    const uniforms = { naga_vs_first_instance: { value: 0 } };
    const blocks = [];
    for (const stage of ['vertex', 'fragment']) {
      for (const [resource, glName] of Object.entries(names[stage].blocks)) {
        if (!(resource in POINT)) throw new WeftError('Manifest', `\`${resource}\` is not a uniform block of the engine ABI`);
        blocks.push([glName, POINT[resource]]);
      }
      for (const [resource, glName] of Object.entries(names[stage].samplers)) {
        if (resource === 'environment') uniforms[glName] = { value: environmentTexture(this.environment) };
        else {
          const ti = info.textures.findIndex((t) => t.name === resource);
          if (ti < 0) throw new WeftError('Manifest', `\`${resource}\` is neither the environment nor a texture of ${info.name}`);
          const t = inst.textures[ti] ?? fallbackTexture(info.textures[ti].fallback, info.textures[ti].color);
          uniforms[glName] = { value: threeTexture(t) };
        }
      }
    }
    for (const child of [...this.children]) {
      this.remove(child);
      /** @type {THREE.Mesh<THREE.BufferGeometry, THREE.ShaderMaterial>} */ (child).material.dispose();
    }
    inst.passes().forEach((pass, pi) => {
      const material = new THREE.RawShaderMaterial({
        name: `${info.name} / ${variant.key} / ${pass.name}`,
        glslVersion: THREE.GLSL3,
        vertexShader: strip(vs),
        fragmentShader: strip(fs),
        uniforms,
        depthWrite: pass.depth_write,
        depthTest: true,
        depthFunc: { 'less-equal': THREE.LessEqualDepth }[pass.depth_compare],
        side: pass.cull === 'back' ? THREE.FrontSide : pass.cull === 'front' ? THREE.BackSide : THREE.DoubleSide,
        transparent: !!pass.blend,
      });
      if (pass.blend) {
        const { color: c, alpha: a } = pass.blend;
        Object.assign(material, {
          blending: THREE.CustomBlending,
          blendSrc: THREE_BLEND[c.src], blendDst: THREE_BLEND[c.dst], blendEquation: THREE_OP[c.op],
          blendSrcAlpha: THREE_BLEND[a.src], blendDstAlpha: THREE_BLEND[a.dst], blendEquationAlpha: THREE_OP[a.op],
        });
      }
      const geometry = this.geometryForWeft.clone();
      geometry.instanceCount = Math.max(pass.instances, 1);
      const mesh = new THREE.Mesh(geometry, material);
      mesh.frustumCulled = false;
      mesh.renderOrder = pass.queue * 16 + pi;
      mesh.userData.blocks = blocks;
      mesh.onBeforeRender = (renderer, scene, camera) => this.#bind(renderer, scene, camera, mesh, material, blocks, pass);
      this.add(mesh);
    });
    this.built = key;
  }

  #ubo(gl, name, bytes, point) {
    let buf = this.buffers.get(name);
    if (!buf) {
      buf = gl.createBuffer();
      this.buffers.set(name, buf);
    }
    const data = new Uint8Array(Math.max(16, Math.ceil(bytes.byteLength / 16) * 16) + 256);
    data.set(new Uint8Array(bytes));
    gl.bindBuffer(gl.UNIFORM_BUFFER, buf);
    gl.bufferData(gl.UNIFORM_BUFFER, data, gl.DYNAMIC_DRAW);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, point, buf);
  }

  /**
   * Links the programs of every pass (three.js `compile` on the scene the mesh is in) and
   * binds their uniform blocks to the group binding points. Call it once the mesh is in
   * `scene`, and again after `update()` rebuilt the passes; drawing before it is an error.
   */
  prepare(renderer, scene, camera) {
    renderer.compile(scene, camera);
    for (const mesh of this.#passMeshes()) this.#bindBlocks(renderer, mesh.material, mesh.userData.blocks);
    this.prepared = this.built;
  }

  /**
   * `prepare` without blocking the page: three.js `compileAsync` links the programs (in
   * parallel where the driver has KHR_parallel_shader_compile) before the first frame that
   * draws the mesh, so no frame pays for them.
   */
  async prepareAsync(renderer, scene, camera) {
    await renderer.compileAsync(scene, camera);
    for (const mesh of this.#passMeshes()) this.#bindBlocks(renderer, mesh.material, mesh.userData.blocks);
    this.prepared = this.built;
  }

  #bindBlocks(renderer, material, blocks) {
    const gl = renderer.getContext();
    // The program three.js linked for this material: bind its blocks to the group points.
    const program = renderer.properties.get(material).currentProgram?.program;
    if (!program) return false;
    if (!program._weftBound) {
      for (const [glName, point] of blocks) {
        const index = gl.getUniformBlockIndex(program, glName);
        if (index === gl.INVALID_INDEX) throw new WeftError('BadShader', `${material.name}: uniform block \`${glName}\` is not in the program`);
        gl.uniformBlockBinding(program, index, point);
      }
      program._weftBound = true;
    }
    return true;
  }

  #bind(renderer, scene, camera, mesh, material, blocks, pass) {
    const gl = renderer.getContext();
    if (!this.#bindBlocks(renderer, material, blocks)) {
      // three.js links the program after this hook: without `prepare` the first frame would
      // read every block from binding point 0.
      throw new WeftError('Invalid', `${material.name}: call \`prepare(renderer, scene, camera)\` after adding or updating a WeftMesh`);
    }
    this.#frame(scene, camera);
    const vp = new THREE.Matrix4().multiplyMatrices(GL_TO_WEFT, camera.projectionMatrix).multiply(camera.matrixWorldInverse);
    const eye = new THREE.Vector3().setFromMatrixPosition(camera.matrixWorld);
    const dir = new THREE.Vector3();
    camera.getWorldDirection(dir);
    const sc = {
      ...this.frame,
      camera: { viewProj: new Float32Array(vp.elements), eye: eye.toArray(), direction: dir.toArray(), kind: camera.isOrthographicCamera ? 'orthographic' : 'perspective' },
    };
    this.#ubo(gl, 'frame', frameBytes(this.lib, sc, 1, this.environment), POINT.frame);
    const shells = pass.shell_count;
    this.#ubo(gl, `draw${mesh.id}`, drawBytes(this.lib, new Float32Array(mesh.matrixWorld.elements), shells), POINT.draw);
    if (this.instance.info.uniform_block) this.#ubo(gl, 'material', this.instance.block, POINT.material);
    gl.bindBuffer(gl.UNIFORM_BUFFER, null);
  }

  /** The children: one mesh (with its ShaderMaterial) per pass. */
  #passMeshes() {
    return /** @type {THREE.Mesh<THREE.BufferGeometry, THREE.ShaderMaterial>[]} */ (this.children);
  }

  /** Lights from the three.js scene: the first DirectionalLight, every AmbientLight. */
  #frame(scene, camera) {
    /** @type {THREE.DirectionalLight | null} */
    let sun = null;
    const ambient = [0, 0, 0];
    scene.traverseVisible((o) => {
      if (o.isDirectionalLight && !sun) sun = o;
      if (o.isAmbientLight) o.color.toArray().forEach((c, i) => (ambient[i] += c * o.intensity));
    });
    if (sun) {
      const from = new THREE.Vector3().setFromMatrixPosition(sun.matrixWorld);
      const to = new THREE.Vector3().setFromMatrixPosition(sun.target.matrixWorld);
      this.frame.mainLight = { direction: from.sub(to).normalize().toArray(), color: sun.color.toArray().map((c) => c * sun.intensity) };
    } else this.frame.mainLight = { direction: [0, 1, 0], color: [0, 0, 0] };
    this.frame.ambient = ambient;
    this.frame.pointLights = [];
    void camera;
  }

  dispose() {
    for (const mesh of this.#passMeshes()) mesh.material.dispose();
  }
}

/** An HDR render target for weft meshes (RGBA half float, with depth). */
export function createWeftTarget(width, height) {
  return new THREE.WebGLRenderTarget(width, height, { type: THREE.HalfFloatType, depthBuffer: true, colorSpace: THREE.LinearSRGBColorSpace });
}

/** A full-screen pass showing an HDR target: ACES (as `weft render`), sRGB, over a background. */
export class WeftToneMap {
  constructor(background = [0.18, 0.18, 0.18]) {
    this.scene = new THREE.Scene();
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
    this.material = new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      uniforms: { hdr: { value: null }, background: { value: new THREE.Vector3(...background) } },
      vertexShader: `in vec3 position; out vec2 uv; void main() { uv = position.xy * 0.5 + 0.5; gl_Position = vec4(position.xy, 0.0, 1.0); }`,
      fragmentShader: `precision highp float; uniform sampler2D hdr; uniform vec3 background; in vec2 uv; out vec4 color;
        vec3 aces(vec3 x) { x *= 0.6; return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
        vec3 srgb(vec3 v) { return mix(1.055 * pow(v, vec3(1.0 / 2.4)) - 0.055, v * 12.92, vec3(lessThanEqual(v, vec3(0.0031308)))); }
        void main() { vec4 c = texture(hdr, uv); color = vec4(srgb(aces(c.rgb) + background * (1.0 - clamp(c.a, 0.0, 1.0))), 1.0); }`,
      depthTest: false,
      depthWrite: false,
    });
    this.scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.material));
  }

  render(renderer, target) {
    this.material.uniforms.hdr.value = target.texture;
    renderer.setRenderTarget(null);
    renderer.render(this.scene, this.camera);
  }
}
