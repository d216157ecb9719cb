// The in-browser half of web/test/run.mjs: every check posts its result to the runner.
import * as weft from '../weft.js';

const post = (route, body) => fetch(route, { method: 'POST', body: JSON.stringify(body) });
const results = [];
async function check(name, fn) {
  try {
    const detail = await fn();
    results.push(post('/result', { name, ok: true, detail: detail ?? '' }));
  } catch (e) {
    results.push(post('/result', { name, ok: false, detail: String(e?.stack ?? e).slice(0, 2000) }));
  }
}
const log = (text) => post('/log', { text });
window.addEventListener('error', (e) => log(`uncaught: ${e.message}`));
window.addEventListener('unhandledrejection', (e) => log(`unhandled rejection: ${e.reason}`));

/** Rejects unless `fn` throws a WeftError of `kind` whose message contains every `parts`. */
async function expectError(kind, parts, fn) {
  let err = null;
  try {
    await fn();
  } catch (e) {
    err = e;
  }
  if (!err) throw new Error(`expected a ${kind} error, nothing was thrown`);
  if (!(err instanceof weft.WeftError) || err.kind !== kind) throw new Error(`expected a ${kind} WeftError, got ${err?.kind ?? err?.name}: ${err.message}`);
  for (const p of parts) if (!err.message.includes(p)) throw new Error(`message lacks \`${p}\`: ${err.message}`);
  return err.message;
}

/** An instance of `m` with the static feature values of variant `v`. */
function instanceFor(lib, m, v) {
  const inst = lib.instance(m.name);
  if (v.key !== 'default') inst.setFeatures(v.key.split(',').map((part) => part.split('=')));
  if (inst.variantKey() !== v.key) throw new Error(`selected ${inst.variantKey()}, wanted ${v.key}`);
  return inst;
}

const toBase64 = (bytes) => {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
};

async function main() {
  const lib = await weft.Library.open('/shaders-out/');

  // The conformance vectors weft-runtime wrote (runtime/tests/conformance.rs): the same
  // inputs must give the same bytes, keys, error kinds and hints, draw order and harmonics.
  const vectors = await (await fetch('/web/test/conformance.json')).json();
  await check(`conformance: weft.js does what weft-runtime does (${vectors.instances.length} instance vectors)`, () => {
    const value = (x) => (x === 'NaN' ? NaN : x === 'Infinity' ? Infinity : Array.isArray(x) ? x.map(value) : x);
    const hex = (buf) => [...new Uint8Array(buf)].map((b) => b.toString(16).padStart(2, '0')).join('');
    const failures = [];
    for (const c of vectors.instances) {
      const inst = lib.instance(c.material);
      let error = null;
      for (const s of c.steps) {
        try {
          if (s.op === 'set') inst.set(s.name, value(s.value));
          else if (s.op === 'set_feature') inst.setFeature(s.name, s.value);
          else inst.setFeatures(s.values);
        } catch (e) {
          if (!(e instanceof weft.WeftError)) throw e;
          error = { kind: e.kind, hint: (e.message.match(/ \(did you mean `[^`]*`\?\)/) ?? [null])[0] };
        }
      }
      const want = c.error;
      if (JSON.stringify(error) !== JSON.stringify(want && { kind: want.kind, hint: want.hint })) failures.push(`${c.name}: error ${JSON.stringify(error)}, Rust ${JSON.stringify(want)}`);
      else if (inst.variantKey() !== c.key) failures.push(`${c.name}: key ${inst.variantKey()}, Rust ${c.key}`);
      else if (hex(inst.block) !== c.block) failures.push(`${c.name}: block bytes differ`);
    }
    const draws = vectors.draw_order.draws.map(([queue, distance, object, pass], i) => ({ queue, distance, object, pass, i }));
    const order = draws.slice().sort(weft.drawOrder).map((d) => d.i);
    if (JSON.stringify(order) !== JSON.stringify(vectors.draw_order.order)) failures.push(`draw order ${order}, Rust ${vectors.draw_order.order}`);
    const sh = weft.shAmbient(512, 256, weft.sky);
    const worst = Math.max(...vectors.sky_sh.flat().map((r, i) => (i % 4 === 3 && i >= 24 ? 0 : Math.abs(sh[i] - r) / Math.max(Math.abs(r), 1e-3))));
    if (!(worst < 1e-3)) failures.push(`sky harmonics differ by ${worst} (relative)`);
    if (failures.length) throw new Error(`${failures.length} disagree: ${failures.slice(0, 8).join('; ')}`);
    return `all agree; sky harmonics within ${worst.toExponential(1)}`;
  });
  const { size } = await (await fetch('/refs.json')).json();
  const gpu = await weft.WebGPURenderer.create(null);
  const gl = await weft.WebGL2Renderer.create(null);
  const variants = lib.manifest.materials.flatMap((m) => m.variants.map((v) => [m, v]));

  // Every variant: WGSL compiles without errors and each pass's pipeline builds with an
  // explicit layout made from the manifest.
  await check(`WebGPU: all ${variants.length} variants compile and their pipelines build`, async () => {
    let pipelines = 0;
    for (const [m, v] of variants) {
      const inst = instanceFor(lib, m, v);
      for (let p = 0; p < inst.passes().length; p++) {
        await gpu.pipeline(lib, inst, p);
        pipelines++;
      }
    }
    return `${gpu.modules.size} modules, ${pipelines} pipelines`;
  });

  // Every variant: GLSL ES compiles and links, every listed name resolves, and the std140
  // offsets GL reports agree with the manifest's layouts.
  await check(`WebGL2: all ${variants.length} variants link, names resolve, std140 offsets agree`, async () => {
    let members = 0;
    for (const [m, v] of variants) {
      const inst = instanceFor(lib, m, v);
      const program = await gl.program(lib, inst);
      // weft's shaders read everything they declare: no driver may drop a listed name.
      if (program.dropped.length) throw new Error(`${program.label}: ${program.dropped.join(', ')} did not resolve`);
      for (const block of program.blocks) {
        const layout = block.resource === 'material' ? m.uniform_block : lib.struct(block.resource === 'frame' ? 'FrameUniforms' : 'DrawUniforms');
        if (block.size < layout.size) throw new Error(`${program.label}: block ${block.glName} is ${block.size} bytes, the manifest says ${layout.size}`);
        const offsets = gl.blockOffsets(program, block);
        let matched = 0;
        const missing = [];
        for (const f of layout.fields) {
          // Members by name after the block's instance name (naga appends `_` to a name that
          // ends in a digit: `flake_f0_`); an array of structs by its first element's first
          // member (`point_lights[0].position`).
          const found = Object.entries(offsets)
            .map(([n, o]) => [n.split('.').slice(1).join('.'), o])
            .filter(([n]) => n === f.name || n === `${f.name}_` || n.startsWith(`${f.name}[0].`))
            .map(([, o]) => o);
          const glOffset = found.length ? Math.min(...found) : undefined;
          if (glOffset === undefined) {
            if (!f.name.startsWith('_pad')) missing.push(f.name);
            continue;
          }
          if (glOffset !== f.offset) throw new Error(`${program.label}: ${block.glName}.${f.name} is at ${glOffset} in GL, ${f.offset} in the manifest`);
          matched++;
        }
        const wanted = layout.fields.filter((f) => !f.name.startsWith('_pad')).length;
        if (matched < wanted) throw new Error(`${program.label}: only ${matched} of ${wanted} members of ${block.glName} found in GL (missing: ${missing.join(', ')}; GL has ${Object.keys(offsets).filter((n) => n.includes('.')).join(', ')})`);
        members += matched;
      }
    }
    return `${gl.programs.size} programs, ${members} member offsets checked`;
  });

  // Pictures: each material's default variant, the scene `weft render --camera ortho
  // --no-environment` draws. The runner compares them with weft render's.
  for (const m of lib.manifest.materials) {
    for (const [kind, renderer] of [['webgpu', gpu], ['webgl2', gl]]) {
      await check(`${kind}: draws ${m.name}`, async () => {
        const sc = weft.scene(weft.Camera.orthoFront());
        sc.environmentIntensity = 0;
        sc.environmentAmbient = 0;
        sc.objects.push({ mesh: sphere, material: lib.instance(m.name) });
        const hdr = await renderer.renderHDR(lib, sc, size, size);
        const rgba = weft.toSrgb8(weft.toneMap(hdr));
        await post('/image', { renderer: kind, material: m.name, rgba: toBase64(new Uint8Array(rgba.buffer)) });
      });
    }
  }

  // With the environment: weft.js's sky equals weft-runtime's, reflections and its
  // harmonics ambient and all.
  for (const name of ['standard', 'satin', 'laser']) {
    for (const [kind, renderer] of [['webgpu', gpu], ['webgl2', gl]]) {
      await check(`${kind}: draws ${name} with the sky`, async () => {
        const sc = weft.scene(weft.Camera.orthoFront());
        sc.objects.push({ mesh: sphere, material: lib.instance(name) });
        const rgba = weft.toSrgb8(weft.toneMap(await renderer.renderHDR(lib, sc, size, size)));
        await post('/image', { renderer: kind, material: `${name}+sky`, rgba: toBase64(new Uint8Array(rgba.buffer)) });
      });
    }
  }

  // MSAA: standard at 4 samples, as `weft render --samples 4` draws it; a count WebGPU
  // lacks is a Limit error.
  for (const [kind, renderer] of [['webgpu', gpu], ['webgl2', gl]]) {
    await check(`${kind}: draws standard at 4 samples`, async () => {
      renderer.setSamples(4);
      try {
        const sc = weft.scene(weft.Camera.orthoFront());
        sc.environmentIntensity = 0;
        sc.environmentAmbient = 0;
        sc.objects.push({ mesh: sphere, material: lib.instance('standard') });
        const rgba = weft.toSrgb8(weft.toneMap(await renderer.renderHDR(lib, sc, size, size)));
        await post('/image', { renderer: kind, material: 'standard+msaa', rgba: toBase64(new Uint8Array(rgba.buffer)) });
      } finally {
        renderer.setSamples(1);
      }
      let refused = null;
      try {
        renderer.setSamples(3);
      } catch (e) {
        refused = e;
      }
      if (refused?.kind !== 'Limit' || !refused.message.includes('3 samples per pixel')) throw new Error(`setSamples(3): ${refused}`);
      return 'and setSamples(3) is a Limit error';
    });
  }

  // Textures: standard with an sRGB checker albedo map (mipmapped), the same PNG weft render gets.
  const checker = await weft.Texture.fromImage(await (await fetch('/refs/checker.png')).blob(), 'srgb');
  for (const [kind, renderer] of [['webgpu', gpu], ['webgl2', gl]]) {
    await check(`${kind}: draws standard with a texture`, async () => {
      const sc = weft.scene(weft.Camera.orthoFront());
      sc.environmentIntensity = 0;
      sc.environmentAmbient = 0;
      const inst = lib.instance('standard');
      inst.setTexture('albedo_map', checker);
      sc.objects.push({ mesh: sphere, material: inst });
      const rgba = weft.toSrgb8(weft.toneMap(await renderer.renderHDR(lib, sc, size, size)));
      await post('/image', { renderer: kind, material: 'standard+checker', rgba: toBase64(new Uint8Array(rgba.buffer)) });
    });
  }

  // Prewarming: a fresh renderer that prewarms the library creates nothing while drawing
  // every material; the first frames, cold and prewarmed, against a steady one (measured,
  // reported, not asserted: BENCHMARKS.md).
  for (const [kind, make] of [['webgpu', () => weft.WebGPURenderer.create(null, { device: gpu.device })], ['webgl2', () => weft.WebGL2Renderer.create(null)]]) {
    await check(`${kind}: a prewarmed renderer creates no pipeline while drawing`, async () => {
      const frame = async (renderer, name) => {
        const sc = weft.scene(weft.Camera.orthoFront());
        sc.objects.push({ mesh: sphere, material: lib.instance(name) });
        const t = performance.now();
        await renderer.renderHDR(lib, sc, 256, 256);
        return performance.now() - t;
      };
      const cold = await make(), warm = await make();
      const t = performance.now();
      const made = await warm.prewarm(lib);
      const prewarmMs = performance.now() - t;
      const expected = kind === 'webgpu' ? lib.warmList().length : variants.length;
      if (made !== expected) throw new Error(`prewarm made ${made}, expected ${expected}`);
      const rows = [];
      for (const name of lib.materialNames) {
        const c = await frame(cold, name), w = await frame(warm, name);
        let steady = Infinity;
        for (let i = 0; i < 3; i++) steady = Math.min(steady, await frame(warm, name));
        rows.push(`${name} ${c.toFixed(0)}/${w.toFixed(0)}/${steady.toFixed(0)}`);
      }
      if (warm.createdOnRenderPath !== 0) throw new Error(`${warm.createdOnRenderPath} created while drawing after prewarm`);
      if (cold.createdOnRenderPath < lib.materialNames.length) throw new Error(`the counter counts: ${cold.createdOnRenderPath}`);
      return `prewarm ${made} in ${prewarmMs.toFixed(0)} ms; first frame cold/prewarmed/steady ms at 256: ${rows.join(', ')}`;
    });
  }

  // The three.js adapter on the same scene: an orthographic camera from +Z, the same light.
  await threeChecks(lib, size);
  // three.js's own MeshPhysicalMaterial on each material's exported glTF (issue 25's measure).
  await gltfChecks(lib, size);

  // Bad input: a clear Error, never a blank canvas.
  await check('an unknown format version is refused', () => expectError('FormatVersion', ['format_version 1', 'weft build'], () => weft.Library.open('/bad/format1/')));
  await check('a manifest that is not JSON is refused', () => expectError('Manifest', ['invalid manifest'], () => weft.Library.open('/bad/notjson/')));
  await check('a missing library is an error', () => expectError('Io', ['HTTP 404'], () => weft.Library.open('/nowhere/')));
  await check('a missing shader file is an error when drawn', async () => {
    const bad = await weft.Library.open('/bad/missing/');
    const inst = bad.instance('standard');
    const sc = weft.scene(weft.Camera.orthoFront());
    sc.objects.push({ mesh: sphere, material: inst });
    return expectError('MissingShader', ['standard/', 'HTTP 404'], () => gpu.renderHDR(bad, sc, 8, 8));
  });
  await check('a damaged shader file is an error naming it', async () => {
    const bad = await weft.Library.open('/bad/damaged/');
    const m = bad.material('standard');
    return expectError('Damaged', ['standard/ffffffffffffffff.wgsl', 'SHA-256'], () => bad.text(m, 0));
  });
  const inst = lib.instance('standard');
  await check('an unknown parameter names the closest one', () => expectError('UnknownParam', ['smoothnes', 'did you mean `smoothness`'], () => inst.set('smoothnes', 0.5)));
  await check('an out-of-range value is refused', () => expectError('OutOfRange', ['smoothness', '[0, 1]'], () => inst.set('smoothness', 1.5)));
  await check('a value of the wrong type is refused', () => expectError('WrongType', ['smoothness', 'f32'], () => inst.set('smoothness', [1, 2])));
  await check('NaN is refused', () => expectError('NotFinite', ['smoothness'], () => inst.set('smoothness', NaN)));
  await check('an unknown material names the closest one', () => expectError('UnknownMaterial', ['did you mean `satin`'], () => lib.instance('satn')));
  await check('an unknown feature value lists the values', () => expectError('UnknownFeatureValue', ['alpha_mode', 'opaque'], () => inst.setFeature('alpha_mode', 'glass')));
  await check('an unknown feature value names the closest one', () => expectError('UnknownFeatureValue', ['did you mean `fade`'], () => inst.setFeature('alpha_mode', 'fdae')));
  await check('a texture in the wrong colour space is refused', () => expectError('Invalid', ['srgb', 'linear'], () => inst.setTexture('albedo_map', weft.Texture.solid([1, 2, 3, 255], 'linear'))));
  await check('values round-trip through the uniform block', () => {
    inst.set('smoothness', 0.25);
    inst.set('color', [0.5, 0.25, 1]);
    const c = inst.get('color');
    if (inst.get('smoothness') !== 0.25 || c.join() !== '0.5,0.25,1,1') throw new Error(`read back ${inst.get('smoothness')}, ${c}`);
  });
  await check('a variant that was not built is an error when drawn, not a blank picture', async () => {
    const m = lib.material('laser');
    const unbuilt = lib.instance('laser');
    const f = m.features.find((x) => x.mode === 'static' && m.variants.every((v) => !v.key.includes(`${x.name}=${x.values.at(-1)}`)));
    if (!f) return 'every static value is built (nothing to check)';
    return expectError('VariantNotBuilt', ['laser', 'weft build --all-variants'], () => unbuilt.setFeature(f.name, f.values.at(-1)));
  });
}

/** WeftMesh in a three.js scene equal to `weft render --camera ortho --no-environment`. */
async function threeChecks(lib, size) {
  const { WeftMesh, geometryFromWeftMesh } = await import('../weft-three.js');
  const rig = await threeRig(size);
  const geometry = geometryFromWeftMesh(sphere);
  const cases = [...lib.materialNames.map((n) => [n, false]), ...['standard', 'satin', 'laser'].map((n) => [n, true])];
  for (const [name, withSky] of cases) {
    await check(`three.js adapter: draws ${name}${withSky ? ' with the sky' : ''}`, async () => {
      const scene = rig.sceneWithSun(1.2);
      const sky = withSky ? 1 : 0;
      const mesh = await WeftMesh.create(lib, lib.instance(name), geometry, { environmentIntensity: sky, environmentAmbient: sky });
      scene.add(mesh);
      mesh.prepare(rig.renderer, scene, rig.camera);
      const rgba = rig.draw(scene);
      mesh.dispose();
      await post('/image', { renderer: 'three-ortho', material: withSky ? `${name}+sky` : name, rgba: toBase64(new Uint8Array(rgba.buffer)) });
    });
  }
}

/**
 * A three.js scene equal to `weft render --camera ortho --no-environment`: the orthographic
 * camera from +Z, a half-float target; `draw` renders a scene and returns what `weft render`
 * writes (tone-mapped sRGB8, rows top to bottom).
 */
async function threeRig(size) {
  const THREE = await import('three');
  const { createWeftTarget } = await import('../weft-three.js');
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 20);
  camera.position.set(0, 0, 5);
  camera.lookAt(0, 0, 0);
  const target = createWeftTarget(size, size);
  return {
    renderer,
    camera,
    /** A scene with weft's key light (direction (-0.4, 0.6, 0.7)) at `intensity`. */
    sceneWithSun(intensity) {
      const scene = new THREE.Scene();
      const sun = new THREE.DirectionalLight(0xffffff, intensity);
      sun.position.set(-0.4, 0.6, 0.7);
      scene.add(sun, sun.target);
      return scene;
    },
    draw(scene) {
      renderer.setRenderTarget(target);
      renderer.setClearColor(0x000000, 0);
      renderer.clear();
      renderer.render(scene, camera);
      const half = new Uint16Array(size * size * 4);
      renderer.readRenderTargetPixels(target, 0, 0, size, size, half);
      renderer.setRenderTarget(null);
      // three.js keeps GL's orientation: rows bottom to top. Flip to the others' order.
      const hdr = new Float32Array(size * size * 4);
      for (let y = 0; y < size; y++) for (let x = 0; x < size * 4; x++) hdr[y * size * 4 + x] = THREE.DataUtils.fromHalfFloat(half[(size - 1 - y) * size * 4 + x]);
      return weft.toSrgb8(weft.toneMap(hdr));
    },
  };
}

/**
 * `weft export NAME -o NAME.glb` (served as /gltf/NAME.glb) loaded by three.js's GLTFLoader
 * and drawn with three.js's own MeshPhysicalMaterial, in the scene of `weft render --camera
 * ortho --no-environment`: the runner measures each picture's FLIP against weft's. The sun's
 * intensity is 1.2 pi: a Unity light of colour c gives albedo c NdotL, a three.js light
 * albedo c NdotL / pi.
 */
async function gltfChecks(lib, size) {
  const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
  const rig = await threeRig(size);
  const { gltf: looks } = await (await fetch('/refs.json')).json();
  for (const name of looks) {
    await check(`three.js draws ${name}'s exported glTF with its own material`, async () => {
      const gltf = await new GLTFLoader().loadAsync(`/gltf/${name}.glb`);
      const scene = rig.sceneWithSun(1.2 * Math.PI);
      scene.add(gltf.scene);
      let material = null;
      gltf.scene.traverse((o) => (material ??= o.material ?? null));
      const rgba = rig.draw(scene);
      await post('/image', { renderer: 'three-gltf', material: name, rgba: toBase64(new Uint8Array(rgba.buffer)) });
      const used = ['sheen', 'iridescence', 'anisotropy'].filter((k) => material?.[k] > 0);
      return `${material?.type ?? 'no material'}${used.length ? ` with ${used.join(', ')}` : ''}`;
    });
  }
}

/** The three.js demo in an iframe: each material drawn (not blank), a slider changes it. */
async function demoChecks() {
  const frame = (src) => new Promise((resolve, reject) => {
    const f = document.createElement('iframe');
    f.width = f.height = 560;
    f.src = src;
    f.onload = async () => {
      // The demo's module sets window.weftDemo once its imports resolved.
      for (let i = 0; i < 200 && !f.contentWindow.weftDemo; i++) await new Promise((r) => setTimeout(r, 25));
      if (f.contentWindow.weftDemo) resolve(f);
      else reject(new Error(`${src}: the demo did not start: ${f.contentDocument?.getElementById('error')?.textContent ?? ''}`));
    };
    f.onerror = reject;
    document.body.append(f);
  });
  const f = await frame('/web/demo/index.html?material=standard');
  const demo = f.contentWindow.weftDemo;
  await demo.ready;
  const background = Math.round(255 * (1.055 * Math.pow(0.18, 1 / 2.4) - 0.055));
  const covered = (px) => {
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i] - background) + Math.abs(px[i + 1] - background) + Math.abs(px[i + 2] - background) > 12) n++;
    return n / (px.length / 4);
  };
  const lib = demo.instance.lib;
  for (const name of lib.materialNames) {
    await check(`three.js demo: draws ${name}`, async () => {
      await demo.selectMaterial(name);
      if (demo.error) throw new Error(demo.error);
      const px = demo.pixels();
      // GL rows run bottom to top: flip for the picture.
      const w = 512, flipped = new Uint8Array(px.length);
      for (let y = 0; y < w; y++) flipped.set(px.subarray((w - 1 - y) * w * 4, (w - y) * w * 4), y * w * 4);
      await post('/image', { renderer: 'three', material: name, width: w, rgba: toBase64(flipped) });
      const c = covered(px);
      // The sphere fills about a third of the frame; sheer gauze shows mostly at its rim.
      if (c < (name === 'gauze' ? 0.03 : 0.15)) throw new Error(`only ${(c * 100).toFixed(1)}% of the canvas differs from the background`);
      return `${(c * 100).toFixed(1)}% of the canvas drawn`;
    });
  }
  await check('three.js demo: moving a slider changes the picture', async () => {
    await demo.selectMaterial('satin');
    const before = demo.pixels();
    const slider = [...demo.controls.querySelectorAll('input[type=range]')].find((x) => x.name === 'smoothness') ?? demo.controls.querySelector('input[type=range]');
    const to = Number(slider.value) > (Number(slider.min) + Number(slider.max)) / 2 ? slider.min : slider.max;
    slider.value = to;
    slider.dispatchEvent(new Event('input'));
    for (let i = 0; i < 50; i++) {
      await new Promise((r) => setTimeout(r, 40));
      const after = demo.pixels();
      let d = 0;
      for (let k = 0; k < after.length; k++) d += Math.abs(after[k] - before[k]);
      if (d / after.length > 0.2) return `${slider.name} -> ${to}: mean |d| ${(d / after.length).toFixed(2)}`;
    }
    throw new Error(`moving ${slider.name} to ${to} left the picture unchanged`);
  });
  await check('three.js demo: the material\'s own groups come first', async () => {
    await demo.selectMaterial('satin');
    const legends = [...demo.controls.querySelectorAll('fieldset > legend')].map((l) => l.textContent);
    const want = ['Features', ...demo.instance.info.groups];
    if (legends.slice(0, want.length).join('|') !== want.join('|')) throw new Error(`groups ${legends.join(', ')}; expected ${want.join(', ')} first`);
    if (legends[1] !== 'Satin') throw new Error(`the first group after Features is ${legends[1]}, not Satin`);
    return legends.join(', ');
  });
  await check('three.js demo: an unknown ?material= is named and the default is shown', async () => {
    const other = await frame('/web/demo/index.html?material=satn');
    const d = other.contentWindow.weftDemo;
    await d.ready;
    for (const part of ['unknown material `satn`', 'did you mean `satin`', 'Showing `laser`']) {
      if (!d.error.includes(part)) throw new Error(`the page shows: ${JSON.stringify(d.error)}; expected ${part}`);
    }
    if (d.instance?.info.name !== 'laser') throw new Error(`the page shows ${d.instance?.info.name}`);
    const select = other.contentDocument.getElementById('material');
    if (select.value !== 'laser') throw new Error(`the menu shows ${JSON.stringify(select.value)}`);
    return d.error;
  });
  await check('three.js demo: a bad library shows its error', async () => {
    const bad = await frame('/web/demo/index.html?lib=/bad/format1/');
    const d = bad.contentWindow.weftDemo;
    try {
      await d.ready;
    } catch {
      // shown below
    }
    if (!d.error.includes('format_version 1')) throw new Error(`the page shows: ${JSON.stringify(d.error)}`);
    return d.error;
  });
}

const sphere = weft.Mesh.uvSphere(128, 64);
main()
  .then(demoChecks)
  .catch((e) => post('/result', { name: 'the suite runs', ok: false, detail: String(e?.stack ?? e) }))
  .finally(async () => {
    await Promise.all(results);
    await post('/done', {});
  });
