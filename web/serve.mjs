#!/usr/bin/env node
// A static file server for the demo: serves the repository read-only on 127.0.0.1, so that
// http://127.0.0.1:PORT/web/demo/ can load weft.js, three.js and shaders-out/.
//   node web/serve.mjs [PORT]          (default 8080; 0 picks a free port, printed)
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const port = Number(process.argv[2] ?? 8080);
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json', '.css': 'text/css', '.png': 'image/png' };
const server = http
  .createServer((req, res) => {
    const rel = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
    let file = path.normalize(path.join(root, rel));
    if (file.startsWith(root) && fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.statusCode = 404;
      return res.end('not found');
    }
    res.setHeader('content-type', TYPES[path.extname(file)] ?? 'application/octet-stream');
    fs.createReadStream(file).pipe(res);
  })
  .listen(port, '127.0.0.1', () => {
    const url = `http://127.0.0.1:${server.address().port}/web/demo/`;
    console.log(`weft demo: ${url} (library: shaders-out/; ?material=NAME, ?lib=URL of another library)`);
  });
