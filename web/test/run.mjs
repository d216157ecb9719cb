#!/usr/bin/env node
// Browser tests of weft.js and the three.js adapter, in a real headless Chromium (WebGPU on
// Dawn/SwiftShader, WebGL2 on ANGLE/SwiftShader). No driver package: this script serves the
// repository on 127.0.0.1, starts the system chromium on a test page, and the page posts
// its results back. It also renders each material with `weft render` (lavapipe) and compares
// those pictures with the browser's.
//
//   node web/test/run.mjs            (WEFT_BIN=path/to/weft, CHROMIUM=path/to/chromium)
//
// Exit status 0 when every check passed, 1 otherwise (and when the browser is missing).

import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';
import zlib from 'node:zlib';
import { spawn, spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const weft = process.env.WEFT_BIN ?? path.join(root, 'target/debug/weft');
const chromium = process.env.CHROMIUM ?? 'chromium';
const SIZE = 96;
const TIMEOUT_S = Number(process.env.WEFT_BROWSER_TIMEOUT ?? 300);

/** Image agreement: mean absolute difference per channel (0..255), and the share of pixels
 * whose largest channel difference exceeds EDGE (a few codes at silhouette edges). */
const TOLERANCE = { mean: 0.5, edge: 24, edgeShare: 0.005 };
/** Fur against lavapipe: each shell keeps a pixel where the procedural hair noise passes a
 * hard threshold, so a sub-pixel hair (most at the silhouette) lands on a different pixel
 * when SwiftShader and lavapipe interpolate uv a few ulps apart. Measured: mean 0.88, 1.54%
 * of pixels; between WebGPU and WebGL2 (one rasterizer) the usual tolerance holds. Issue
 * 24's coverage anti-aliasing of the strands is what removes this. */
const FUR_TOLERANCE = { mean: 1.2, edge: 24, edgeShare: 0.025 };
/** Denim against lavapipe through the three.js adapter: its twill's cell edges are about a
 * pixel apart, so the same few-ulp difference in interpolated uv moves an edge to the next
 * pixel. Measured: mean 0.84, 0.60% of pixels (weft.js on WebGPU and WebGL2: 0.15, 0.02%). */
const PATTERN_TOLERANCE = { mean: 1.2, edge: 24, edgeShare: 0.012 };

const failures = [];
const passed = [];
function record(name, ok, detail = '') {
  (ok ? passed : failures).push({ name, detail });
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
}

// ---------------------------------------------------------------------------------------
// Reference pictures from weft render (lavapipe)

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'weft-browser-'));
const manifest = JSON.parse(fs.readFileSync(path.join(root, 'shaders-out/manifest.json'), 'utf8'));
const materials = manifest.materials.map((m) => m.name);
const references = {};
/**
 * `weft render MATERIAL` of the built library from the ortho test camera at SIZE, one sample
 * unless `args` say otherwise, kept as `references[label]`; a failure is recorded as `what`.
 */
function reference(label, material, args, what) {
  const out = path.join(tmp, `${label}.png`);
  const samples = args.includes('--samples') ? [] : ['--samples', '1'];
  const r = spawnSync(weft, ['render', material, '--lib', path.join(root, 'shaders-out'), '--camera', 'ortho', '--size', String(SIZE), ...samples, ...args, '-o', out], { encoding: 'utf8' });
  if (r.status !== 0) record(what, false, `${r.error ?? ''}${r.stderr}`);
  else references[label] = decodePng(fs.readFileSync(out));
}
for (const name of materials) reference(name, name, ['--no-environment'], `weft render ${name}`);

// A checker texture (sRGB), for the texture path: standard's albedo map.
const checkerPath = path.join(tmp, 'checker.png');
{
  const n = 64, px = new Uint8Array(n * n * 4);
  for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) {
    const on = ((x >> 3) + (y >> 3)) % 2 === 0;
    px.set(on ? [230, 180, 40, 255] : [30, 60, 200, 255], (y * n + x) * 4);
  }
  fs.writeFileSync(checkerPath, encodePng(n, n, px));
  reference('standard+checker', 'standard', ['--no-environment', '--texture', `albedo_map=${checkerPath}`], 'weft render standard with a texture');
}

// With 4x MSAA: the standard, as weft.js draws it after setSamples(4).
reference('standard+msaa', 'standard', ['--no-environment', '--samples', '4'], 'weft render standard at 4 samples');

// With the environment (the procedural sky): a few materials whose look depends on it.
const SKY = ['standard', 'satin', 'laser'];
for (const name of SKY) reference(`${name}+sky`, name, [], `weft render ${name} with the sky`);

// Each material as glTF (`weft export`), at its defaults and at the feature values whose glTF
// form differs most, for three.js's own materials.
const gltfDir = path.join(tmp, 'gltf');
fs.mkdirSync(gltfDir);
const FEATURE_LOOKS = [['satin', 'sheen=on'], ['laser', 'control=thin_film'], ['standard', 'alpha_mode=fade'], ['glitter', 'model=glinty']];
const gltfLooks = [...materials.map((n) => ({ label: n, material: n, args: [] })), ...FEATURE_LOOKS.map(([n, f]) => ({ label: `${n}_${f.replace('=', '_')}`, material: n, args: ['--feature', f] }))];
for (const look of gltfLooks) {
  if (look.args.length) reference(look.label, look.material, ['--no-environment', ...look.args], `weft render ${look.material} ${look.args.join(' ')}`);
  const r = spawnSync(weft, ['export', look.material, ...look.args, '--lib', path.join(root, 'shaders-out'), '--mesh', 'sphere', '-o', path.join(gltfDir, `${look.label}.glb`)], { encoding: 'utf8' });
  if (r.status !== 0) record(`weft export ${look.label}`, false, `${r.error ?? ''}${r.stderr}`);
}

/** A minimal PNG reader for what weft writes: 8-bit RGBA, not interlaced. */
function decodePng(buf) {
  let pos = 8;
  let width = 0, height = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[9] !== 6 || data[12] !== 0) throw new Error('expected an 8-bit RGBA PNG without interlacing');
    } else if (type === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * 4;
  const out = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= 4 ? out[y * stride + x - 4] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= 4 && y > 0 ? out[(y - 1) * stride + x - 4] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][filter];
      out[y * stride + x] = (line[x] + pred) & 255;
    }
  }
  return { width, height, rgba: out };
}

/** Compares premultiplied colour (what shows over black) and alpha: the straight colour of
 * a nearly transparent pixel is not visible, and its 8-bit value is mostly rounding. */
/** An 8-bit RGBA PNG (for WEFT_BROWSER_DUMP=DIR: every picture the page posts). */
function encodePng(width, height, rgba) {
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (buf) => {
    let c = 0xffffffff;
    for (const b of buf) c = crcTable[(c ^ b) & 255] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type, data) => {
    const out = Buffer.alloc(12 + data.length);
    out.writeUInt32BE(data.length, 0);
    out.write(type, 4, 'ascii');
    data.copy(out, 8);
    out.writeUInt32BE(crc(out.subarray(4, 8 + data.length)), 8 + data.length);
    return out;
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr.set([8, 6, 0, 0, 0], 8);
  const raw = Buffer.alloc(height * (width * 4 + 1));
  for (let y = 0; y < height; y++) Buffer.from(rgba.buffer, rgba.byteOffset + y * width * 4, width * 4).copy(raw, y * (width * 4 + 1) + 1);
  return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr), chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
}

function compare(a, b, tolerance = TOLERANCE) {
  let sum = 0, edges = 0, max = 0;
  const n = a.length / 4;
  const value = (img, i, c) => (c === 3 ? img[4 * i + 3] : (img[4 * i + c] * img[4 * i + 3]) / 255);
  for (let i = 0; i < n; i++) {
    let worst = 0;
    for (let c = 0; c < 4; c++) {
      const d = Math.abs(value(a, i, c) - value(b, i, c));
      sum += d;
      worst = Math.max(worst, d);
    }
    if (worst > tolerance.edge) edges++;
    max = Math.max(max, worst);
  }
  const mean = sum / (n * 4), edgeShare = edges / n;
  return { ok: mean <= tolerance.mean && edgeShare <= tolerance.edgeShare, text: `premultiplied RGBA: mean |d| ${mean.toFixed(3)}, ${(edgeShare * 100).toFixed(2)}% pixels > ${tolerance.edge}, max ${max.toFixed(0)}` };
}

function coverage(rgba) {
  let covered = 0;
  for (let i = 3; i < rgba.length; i += 4) if (rgba[i] > 0) covered++;
  return covered / (rgba.length / 4);
}

// ---------------------------------------------------------------------------------------
// The server: the repository read-only, broken libraries for the error tests, results in

const images = {};
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json', '.wgsl': 'text/plain', '.png': 'image/png' };

/** Libraries that are wrong on purpose, each a manifest (and files) derived from shaders-out. */
function brokenLibrary(kind, rest) {
  const m = structuredClone(manifest);
  if (kind === 'format1') m.format_version = 1;
  if (kind === 'missing' || kind === 'damaged') {
    // Every file points at one this server invents (same extension).
    for (const mat of m.materials) mat.files = mat.files.map((f) => (kind === 'missing' ? '0000000000000000' : 'ffffffffffffffff') + f.slice(16));
  }
  if (kind === 'notjson' && rest === 'manifest.json') return { type: 'application/json', body: '{"format_version": 2, ' };
  if (rest === 'manifest.json') return { type: 'application/json', body: JSON.stringify(m) };
  if (kind === 'damaged' && rest.includes('/ffffffffffffffff.')) return { type: 'text/plain', body: '// not what the name promises\n' };
  const file = path.join(root, 'shaders-out', rest);
  if (kind !== 'missing' && fs.existsSync(file)) return { type: 'text/plain', body: fs.readFileSync(file) };
  return null;
}

let finish;
const done = new Promise((resolve) => (finish = resolve));
const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://127.0.0.1');
  if (req.method === 'POST') {
    const chunks = [];
    req.on('data', (c) => chunks.push(c));
    req.on('end', () => {
      const body = JSON.parse(Buffer.concat(chunks).toString('utf8') || '{}');
      if (url.pathname === '/result') record(body.name, body.ok, body.detail);
      else if (url.pathname === '/image') {
        const rgba = Uint8Array.from(Buffer.from(body.rgba, 'base64'));
        images[`${body.renderer}/${body.material}`] = rgba;
        if (process.env.WEFT_BROWSER_DUMP) {
          const side = body.width ?? Math.round(Math.sqrt(rgba.length / 4));
          fs.mkdirSync(process.env.WEFT_BROWSER_DUMP, { recursive: true });
          fs.writeFileSync(path.join(process.env.WEFT_BROWSER_DUMP, `${body.renderer}-${body.material}.png`), encodePng(side, rgba.length / 4 / side, rgba));
        }
      }
      else if (url.pathname === '/log') console.log(`  [page] ${body.text}`);
      else if (url.pathname === '/done') finish(body);
      res.end('{}');
    });
    return;
  }
  let rel = decodeURIComponent(url.pathname);
  const bad = rel.match(/^\/bad\/([a-z0-9]+)\/(.*)$/);
  if (bad) {
    const r = brokenLibrary(bad[1], bad[2]);
    if (!r) {
      res.statusCode = 404;
      return res.end('not found');
    }
    res.setHeader('content-type', r.type);
    return res.end(r.body);
  }
  if (rel === '/refs/checker.png') {
    res.setHeader('content-type', 'image/png');
    return res.end(fs.readFileSync(checkerPath));
  }
  const glb = rel.match(/^\/gltf\/([a-z0-9_]+)\.glb$/);
  if (glb && fs.existsSync(path.join(gltfDir, `${glb[1]}.glb`))) {
    res.setHeader('content-type', 'model/gltf-binary');
    return res.end(fs.readFileSync(path.join(gltfDir, `${glb[1]}.glb`)));
  }
  if (rel === '/refs.json') {
    res.setHeader('content-type', 'application/json');
    return res.end(JSON.stringify({ size: SIZE, materials, gltf: gltfLooks.map((l) => l.label) }));
  }
  const file = path.normalize(path.join(root, rel));
  if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.statusCode = 404;
    return res.end('not found');
  }
  res.setHeader('content-type', TYPES[path.extname(file)] ?? 'application/octet-stream');
  res.end(fs.readFileSync(file));
});

await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const port = server.address().port;
const page = process.env.WEFT_BROWSER_PAGE ?? '/web/test/browser.html';
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'weft-chromium-'));
const args = [
  '--headless=new', '--no-sandbox', '--enable-unsafe-webgpu', '--enable-unsafe-swiftshader',
  '--no-first-run', '--no-default-browser-check', '--disable-background-networking', '--disable-extensions',
  `--user-data-dir=${profile}`, `http://127.0.0.1:${port}${page}`,
];
const started = Date.now();
const browser = spawn(chromium, args, { stdio: ['ignore', 'ignore', 'pipe'] });
let browserLog = '';
browser.stderr.on('data', (d) => (browserLog += d.toString()));
const exited = new Promise((resolve) => browser.on('exit', (code, signal) => resolve({ code, signal })));
browser.on('error', (e) => finish({ error: `cannot start \`${chromium}\`: ${e.message} (apt-get install chromium)` }));
const timer = new Promise((resolve) => setTimeout(() => resolve({ error: `no result after ${TIMEOUT_S} s` }), TIMEOUT_S * 1000));
const outcome = await Promise.race([done, timer, exited.then((e) => ({ error: `chromium exited (${e.code ?? e.signal}) before the page finished` }))]);
browser.kill('SIGKILL');
await exited;
server.close();
if (outcome.error) {
  record('the browser page ran to the end', false, outcome.error);
  const tail = browserLog.split('\n').filter((l) => !/dbus|Fontconfig|UPower/.test(l)).slice(-15).join('\n');
  if (tail) console.log(tail);
}

// ---------------------------------------------------------------------------------------
// Pictures: weft.js on WebGPU, weft.js on WebGL2, weft render on lavapipe

for (const name of [...materials, 'standard+checker', 'standard+msaa', ...SKY.map((n) => `${n}+sky`)]) {
  const ref = references[name];
  const gpu = images[`webgpu/${name}`], gl = images[`webgl2/${name}`], three = images[`three-ortho/${name}`];
  const againstLavapipe = name === 'fur' ? FUR_TOLERANCE : name === 'denim' ? PATTERN_TOLERANCE : TOLERANCE;
  if (!ref || !gpu || !gl) {
    record(`${name}: pictures from all three renderers`, false, `missing: ${[!ref && 'weft render', !gpu && 'WebGPU', !gl && 'WebGL2'].filter(Boolean).join(', ')}`);
    continue;
  }
  if (name !== 'standard+checker' && name !== 'standard+msaa') {
    if (!three) record(`${name}: a picture from the three.js adapter`, false, 'missing');
    else {
      const t = compare(three, ref.rgba, againstLavapipe);
      record(`${name}: the three.js adapter agrees with weft render`, t.ok, t.text);
    }
  }
  const cov = coverage(ref.rgba);
  // A sheer material (gauze: alpha = sin(theta)^denier) covers little of the sphere.
  record(`${name}: weft render draws the material`, cov > 0.15, `coverage ${(cov * 100).toFixed(1)}%`);
  const a = compare(gpu, ref.rgba, againstLavapipe);
  record(`${name}: weft.js WebGPU agrees with weft render`, a.ok, a.text);
  const b = compare(gl, ref.rgba, againstLavapipe);
  record(`${name}: weft.js WebGL2 agrees with weft render`, b.ok, b.text);
  const c = compare(gl, gpu);
  record(`${name}: weft.js WebGL2 agrees with WebGPU`, c.ok, c.text);
}

// The difference a material's glTF form makes: three.js's MeshPhysicalMaterial on the exported
// file against weft render, as mean FLIP (`weft flip`). Informational, except that each
// picture must exist and the Standard's, which glTF expresses whole, must stay close.
const gltfFlip = {};
for (const { label: name } of gltfLooks) {
  const three = images[`three-gltf/${name}`];
  if (!three || !references[name]) {
    record(`${name}: a picture of its glTF from three.js`, false, 'missing');
    continue;
  }
  const a = path.join(tmp, `flip-ref-${name}.png`), b = path.join(tmp, `flip-three-${name}.png`);
  fs.writeFileSync(a, encodePng(SIZE, SIZE, references[name].rgba));
  fs.writeFileSync(b, encodePng(SIZE, SIZE, three));
  const r = spawnSync(weft, ['flip', a, b], { encoding: 'utf8' });
  const value = Number.parseFloat(r.stdout);
  gltfFlip[name] = value;
  const bound = name === 'standard' ? 0.1 : 1;
  record(`${name}: three.js on its glTF against weft render`, r.status === 0 && value <= bound, r.status === 0 ? `FLIP ${value.toFixed(4)}${bound < 1 ? ` (at most ${bound})` : ''}` : r.stderr);
}
console.log(`glTF FLIP (three.js's own materials against weft render, ${SIZE} px, ortho, sun only): ${Object.entries(gltfFlip).map(([n, v]) => `${n} ${v.toFixed(4)}`).join(', ')}`);

// MSAA is not a no-op: the 4-sample picture's silhouette differs from the one-sample one.
{
  const one = images['webgpu/standard'], four = images['webgpu/standard+msaa'];
  let edge = 0;
  if (one && four) for (let i = 3; i < one.length; i += 4) if (Math.abs(one[i] - four[i]) > 32) edge++;
  const share = edge / (SIZE * SIZE);
  record('standard+msaa: 4 samples soften the silhouette one sample draws hard', share > 0.01, `${(share * 100).toFixed(2)}% of pixels change alpha by more than 32`);
}

fs.rmSync(tmp, { recursive: true, force: true });
fs.rmSync(profile, { recursive: true, force: true, maxRetries: 5 });
console.log(`\nbrowser tests: ${passed.length} passed, ${failures.length} failed in ${((Date.now() - started) / 1000).toFixed(1)} s (chromium ${page})`);
process.exit(failures.length ? 1 : 0);
