// Real-browser test of the rotorlab page: serve www/ + pkg/, open it in Debian's headless
// Chromium through playwright-core, and check that the wasm module loads (with the
// application/wasm MIME type), computes, reacts to a slider, and logs no console error.
// A screenshot goes to target/e2e/.
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(path.join(repo, '.tools', 'package.json'));
const { chromium } = require('playwright-core');

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed += 1;
  else failed += 1;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
}

async function startServer() {
  const server = spawn(process.execPath, [path.join(repo, 'scripts/serve.mjs'), '--port', '0'], {
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('server did not start')), 10000);
    server.stdout.on('data', (chunk) => {
      const m = /(http:\/\/[^\s]+)/.exec(String(chunk));
      if (m) {
        clearTimeout(timer);
        resolve(m[1]);
      }
    });
  });
  return { server, url };
}

const { server, url } = await startServer();
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'rotorlab-chromium-'));
let context;
try {
  const wasmResponse = await fetch(new URL('pkg/rotorlab_bg.wasm', url));
  check('wasm is served as application/wasm', wasmResponse.headers.get('content-type') === 'application/wasm',
    String(wasmResponse.headers.get('content-type')));

  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
  const page = context.pages()[0] || (await context.newPage());
  const consoleErrors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') consoleErrors.push(msg.text()); });
  page.on('pageerror', (err) => consoleErrors.push(String(err)));

  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => document.getElementById('version').textContent !== '…', null, { timeout: 15000 });
  const version = await page.textContent('#version');
  const crate = fs.readFileSync(path.join(repo, 'Cargo.toml'), 'utf8').match(/^version = "([^"]+)"/m)[1];
  check('page shows the version computed in wasm', version === crate, version);

  const h0 = Number(await page.textContent('#hmin'));
  // defaults ε = 0.6, ki = 0.2, α = φ: H_min = 1 − 0.6 − 0.1 = 0.3
  check('H_min computed in Rust for the default sliders', Math.abs(h0 - 0.3) < 1e-4, String(h0));
  await page.fill('#eps', '0.8');
  await page.dispatchEvent('#eps', 'input');
  const h1 = Number(await page.textContent('#hmin'));
  check('moving the ε slider recomputes H_min', Math.abs(h1 - 0.1) < 1e-4, String(h1));

  fs.mkdirSync(path.join(repo, 'target/e2e'), { recursive: true });
  await page.screenshot({ path: path.join(repo, 'target/e2e/smoke.png'), fullPage: true });
  check('no console errors', consoleErrors.length === 0, consoleErrors.join(' | '));
} catch (err) {
  check('browser test ran to the end', false, String(err && err.stack ? err.stack : err));
} finally {
  if (context) await context.close();
  server.kill();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
