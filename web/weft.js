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

// The modules, by concern, under web/weft/; this file is the API: import it as before.

import { WebGL2Renderer } from './weft/webgl2.js';
import { WebGPURenderer } from './weft/webgpu.js';
export { FILE_HASH_DIGITS, FORMAT_VERSION, GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL, VERTEX_STRIDE, WeftError, didYouMean, editDistance, hint } from './weft/names.js';
export { Library, fileHash } from './weft/library.js';
export { MaterialInstance, Texture, fallbackTexture } from './weft/instance.js';
export { Camera, mat4, scene, vec3 } from './weft/math.js';
export { Mesh } from './weft/mesh.js';
export { shAmbient, shadeSh9, sky, skyEnvironment } from './weft/environment.js';
export { drawBytes, drawOrder, frameBytes, toSrgb8, toneMap } from './weft/uniforms.js';
export { WebGPURenderer } from './weft/webgpu.js';
export { WebGL2Renderer } from './weft/webgl2.js';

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
