// The demo: a three.js scene (camera, a directional light, an ambient light) with a weft
// material on a sphere, and a parameter panel generated from the manifest: sliders with
// ranges and labels, colour pickers, feature menus, texture slots. Errors are shown, never a
// blank canvas. `window.weftDemo` lets the browser tests drive it.
import * as THREE from 'three';
import * as weft from '../weft.js';
import { WeftMesh, createWeftTarget, WeftToneMap, geometryFromWeftMesh } from '../weft-three.js';

const canvas = document.getElementById('canvas');
const errorBox = document.getElementById('error');
const controls = document.getElementById('controls');
const select = document.getElementById('material');
// URL parameters: `?material=NAME` (default laser) and `?lib=URL` (a library folder, default
// the repository's shaders-out/), e.g. /web/demo/?material=fur&lib=/my-lib/.
const params = new URLSearchParams(location.search);
const DEFAULT_MATERIAL = 'laser';
const libPath = params.get('lib') ?? '../../shaders-out/';

const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(canvas.width, canvas.height, false);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 50);
camera.position.set(0, 0.4, 3.2);
camera.lookAt(0, 0, 0);
const sun = new THREE.DirectionalLight(0xffffff, 1.2);
sun.position.set(-0.4, 0.6, 0.7);
scene.add(sun, sun.target, new THREE.AmbientLight(0xffffff, 0.05));
const target = createWeftTarget(canvas.width, canvas.height);
const toneMap = new WeftToneMap();
const geometry = geometryFromWeftMesh(weft.Mesh.uvSphere(128, 64));

let lib = null;
let current = null; // { instance, mesh }

function showError(e) {
  errorBox.textContent = e ? String(e.message ?? e) : '';
}

function draw() {
  renderer.setRenderTarget(target);
  renderer.setClearColor(0x000000, 0);
  renderer.clear();
  renderer.render(scene, camera);
  toneMap.render(renderer, target);
}

/** Linear RGB of an `<input type=color>` value (which is sRGB). */
const hexToLinear = (hex) => [1, 3, 5].map((i) => {
  const v = parseInt(hex.slice(i, i + 2), 16) / 255;
  return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4);
});
const linearToHex = (rgb) => '#' + rgb.slice(0, 3).map((v) => {
  const s = v <= 0.0031308 ? v * 12.92 : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
  return Math.round(Math.min(Math.max(s, 0), 1) * 255).toString(16).padStart(2, '0');
}).join('');

function group(name) {
  const key = name || 'Parameters';
  let fs = controls.querySelector(`fieldset[data-group="${CSS.escape(key)}"]`);
  if (!fs) {
    fs = document.createElement('fieldset');
    fs.dataset.group = key;
    fs.innerHTML = `<legend>${key}</legend>`;
    controls.append(fs);
  }
  return fs;
}

function row(parent, labelText, input, doc) {
  const label = document.createElement('label');
  label.title = doc ?? '';
  const text = document.createElement('span');
  text.textContent = labelText;
  const value = document.createElement('span');
  value.className = 'value';
  label.append(text, input, value);
  parent.append(label);
  return value;
}

async function apply(fn) {
  try {
    await fn();
    await current.mesh.update();
    if (current.mesh.prepared !== current.mesh.built) await current.mesh.prepareAsync(renderer, scene, camera);
    showError(null);
  } catch (e) {
    showError(e);
  }
  draw();
}

/** The panel of one material, from its manifest entry alone. */
function buildPanel(info, inst) {
  controls.replaceChildren();
  // The manifest's panel order: features, then the material's own groups, then the ones it
  // inherits (the Standard's); groups are created in this order and filled below.
  if (info.features.some((f) => !f.group)) group('Features');
  for (const g of info.groups) group(g);
  for (const f of info.features) {
    const s = document.createElement('select');
    s.name = `feature:${f.name}`;
    for (const v of f.values) s.append(new Option(v, v, false, v === inst.feature(f.name)));
    s.onchange = () => apply(() => inst.setFeature(f.name, s.value));
    row(group(f.group || 'Features'), f.label || f.name, s, f.doc);
  }
  for (const p of info.params) {
    const fs = group(p.group);
    if (p.type === 'color') {
      const input = document.createElement('input');
      input.type = 'color';
      input.name = p.name;
      input.value = linearToHex(inst.get(p.name));
      input.oninput = () => apply(() => inst.set(p.name, [...hexToLinear(input.value), inst.get(p.name)[3]]));
      row(fs, p.label || p.name, input, p.doc);
    } else if (p.type === 'bool') {
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.name = p.name;
      input.checked = inst.get(p.name);
      input.onchange = () => apply(() => inst.set(p.name, input.checked));
      row(fs, p.label || p.name, input, p.doc);
    } else if (['f32', 'i32', 'u32'].includes(p.type)) {
      const input = document.createElement('input');
      input.name = p.name;
      const [lo, hi] = p.range ?? [p.type === 'u32' ? 0 : -10, 10];
      Object.assign(input, { type: 'range', min: lo, max: hi, step: p.type === 'f32' ? (hi - lo) / 200 : 1, value: inst.get(p.name) });
      const value = row(fs, p.label || p.name, input, `${p.doc ?? ''}${p.unit ? ` (${p.unit})` : ''}`);
      value.textContent = Number(inst.get(p.name)).toFixed(p.type === 'f32' ? 2 : 0);
      input.oninput = () => apply(() => {
        inst.set(p.name, Number(input.value));
        value.textContent = Number(input.value).toFixed(p.type === 'f32' ? 2 : 0);
      });
    } else {
      // vec2..vec4: one number field per component.
      const wrap = document.createElement('span');
      const n = { vec2: 2, vec3: 3, vec4: 4 }[p.type];
      const inputs = Array.from({ length: n }, (_, i) => {
        const input = document.createElement('input');
        Object.assign(input, { type: 'number', step: 0.05, value: inst.get(p.name)[i], name: `${p.name}.${i}` });
        input.onchange = () => apply(() => inst.set(p.name, inputs.map((x) => Number(x.value))));
        wrap.append(input);
        return input;
      });
      row(fs, p.label || p.name, wrap, p.doc);
    }
  }
  for (const t of info.textures) {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = 'image/*';
    input.name = `texture:${t.name}`;
    input.onchange = () => apply(async () => {
      const file = input.files[0];
      if (file) inst.setTexture(t.name, await weft.Texture.fromImage(file, t.color));
    });
    row(group(t.ui_group || 'Textures'), `${t.label || t.name} (${t.color})`, input, t.doc);
  }
}

async function selectMaterial(name) {
  if (current) {
    scene.remove(current.mesh);
    current.mesh.dispose();
  }
  const instance = lib.instance(name);
  const mesh = await WeftMesh.create(lib, instance, geometry);
  scene.add(mesh);
  await mesh.prepareAsync(renderer, scene, camera);
  current = { instance, mesh };
  buildPanel(instance.info, instance);
  showError(null);
  draw();
}

/** Pixels of the canvas (RGBA8, rows bottom to top), for the tests. */
function pixels() {
  const gl = renderer.getContext();
  const out = new Uint8Array(canvas.width * canvas.height * 4);
  gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
}

const ready = (async () => {
  lib = await weft.Library.open(libPath);
  for (const name of lib.materialNames) select.append(new Option(name, name));
  select.onchange = () => selectMaterial(select.value).catch(showError);
  // ?material=NAME picks the material; an unknown name is said, with the library's
  // names, and the page still shows the default one.
  const wanted = params.get('material') ?? DEFAULT_MATERIAL;
  const known = lib.materialNames;
  const name = known.includes(wanted) ? wanted : (known.includes(DEFAULT_MATERIAL) ? DEFAULT_MATERIAL : known[0]);
  select.value = name;
  await selectMaterial(name);
  if (name !== wanted) {
    showError(`unknown material \`${wanted}\` in ${libPath}${weft.hint(wanted, known)}; it has ${known.join(', ')}. Showing \`${name}\`.`);
  }
})().catch((e) => {
  showError(e);
  throw e;
});

window.weftDemo = { ready, selectMaterial, pixels, draw, get instance() { return current?.instance; }, get error() { return errorBox.textContent; }, controls };
