#!/usr/bin/env node
// Minimal static server for the rotorlab page: serves `www/` at / and `pkg/` at /pkg/, or a
// built site folder (scripts/build-site) with --root. Correct MIME types (application/wasm),
// no caching, loopback only. No dependencies beyond Node.js.
//
//   node scripts/serve.mjs [--port 8000] [--host 127.0.0.1] [--root DIR]
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : dflt;
};
const port = Number(opt('--port', process.env.PORT || 8000));
const host = opt('--host', '127.0.0.1');
const root = opt('--root', null);

const mounts = root
  ? [['/', path.resolve(root)]]
  : [['/pkg/', path.join(repo, 'pkg')], ['/study/', path.join(repo, 'docs', 'study')], ['/', path.join(repo, 'www')]];

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.md': 'text/plain; charset=utf-8',
  '.bin': 'application/octet-stream',
  '.rldb': 'application/octet-stream',
  '.ts': 'text/plain; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

function resolve(urlPath) {
  for (const [prefix, dir] of mounts) {
    if (urlPath.startsWith(prefix)) {
      const rel = decodeURIComponent(urlPath.slice(prefix.length));
      const file = path.resolve(dir, '.' + path.sep + rel);
      if (file !== dir && !file.startsWith(dir + path.sep)) return null; // no escaping the mount
      return file;
    }
  }
  return null;
}

const server = http.createServer((req, res) => {
  let urlPath;
  try {
    urlPath = new URL(req.url, 'http://localhost').pathname;
  } catch {
    res.writeHead(400).end('bad request');
    return;
  }
  let file = resolve(urlPath);
  if (file && fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
  if (!file || !fs.existsSync(file)) {
    res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
    return;
  }
  const type = MIME[path.extname(file).toLowerCase()] || 'application/octet-stream';
  const body = fs.readFileSync(file);
  res.writeHead(200, {
    'Content-Type': type,
    'Content-Length': body.length,
    'Cache-Control': 'no-store',
    'X-Content-Type-Options': 'nosniff',
  });
  res.end(req.method === 'HEAD' ? undefined : body);
});

server.listen(port, host, () => {
  const addr = server.address();
  console.log(`rotorlab: serving on http://${addr.address}:${addr.port}/`);
});
