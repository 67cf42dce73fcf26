// Real-browser test of the rotorlab page (issue 8): serve www/ + pkg/, open it in Debian's
// headless Chromium through playwright-core and check, as a student would use it:
//   * the wasm loads (application/wasm), the worker solves, the database arrives;
//   * every canvas has non-blank content, and the content and the readouts change when the
//     load and speed sliders move; hover readouts, CSV download, the state in the URL;
//   * no console error, no request to another origin;
//   * invalid URL values fall back to defaults with a notice;
//   * a second run with a corrupted database shows the banner and the live charts still draw
//     (at devicePixelRatio 2 in an 820 px window, checking the HiDPI backing store).
// Measured (printed, and written to target/e2e/page-perf.json): time to first plot, slider
// move → redrawn plots (median), wasm bundle gzipped. Screenshots go to target/e2e/.
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(path.join(repo, '.tools', 'package.json'));
const { chromium } = require('playwright-core');
const outDir = path.join(repo, 'target/e2e');
fs.mkdirSync(outDir, { recursive: true });

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed += 1;
  else failed += 1;
  const d = String(detail);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${d ? ` — ${d.length > 600 ? `${d.slice(0, 600)}…` : d}` : ''}`);
}
const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
};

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

async function launch(dir, scale, width = 1280) {
  return chromium.launchPersistentContext(dir, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width, height: 900 },
    deviceScaleFactor: scale,
    acceptDownloads: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
  });
}

function watch(page, origin) {
  const log = { errors: [], foreign: [] };
  page.on('console', (msg) => { if (msg.type() === 'error') log.errors.push(msg.text()); });
  page.on('pageerror', (err) => log.errors.push(String(err)));
  page.on('request', (req) => {
    const u = req.url();
    if (!u.startsWith(origin) && !u.startsWith('blob:') && !u.startsWith('data:')) log.foreign.push(u);
  });
  return log;
}

// Per drawn canvas: share of pixels that are not background, and a hash of the pixels.
const canvasSummary = () => {
  const out = {};
  for (const c of document.querySelectorAll('canvas[data-chart]')) {
    if (!c.dataset.drawn) { out[c.dataset.chart] = null; continue; }
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] !== 0 && (d[i] < 245 || d[i + 1] < 245 || d[i + 2] < 245)) ink += 1;
      h = Math.imul(h ^ (d[i] | (d[i + 1] << 8) | (d[i + 2] << 16)), 16777619);
    }
    out[c.dataset.chart] = { ink: ink / (d.length / 4), hash: h >>> 0, w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight };
  }
  return out;
};
const readouts = () => Object.fromEntries([...document.querySelectorAll('#readouts dd')].map((d) => [d.dataset.key, d.textContent]));

async function moveSlider(page, id, value) {
  const before = await page.evaluate(() => window.rotorlabPerf.results + window.rotorlabPerf.errors);
  await page.evaluate(([i, v]) => {
    const el = document.getElementById(i);
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, [id, value]);
  await page.waitForFunction((b) => window.rotorlabPerf.results + window.rotorlabPerf.errors > b, before, { timeout: 20000 });
}

const LIVE = ['pressure', 'film', 'rotor', 'mr', 'k', 'c', 'trk', 'ratio'];
const DYN = ['campbell', 'modes', 'participation'];
const { server, url } = await startServer();
const origin = new URL(url).origin;
const perfOut = {};
const dirs = [];
let context;
try {
  const wasmPath = path.join(repo, 'pkg/rotorlab_bg.wasm');
  const wasmResponse = await fetch(new URL('pkg/rotorlab_bg.wasm', url));
  check('wasm is served as application/wasm', wasmResponse.headers.get('content-type') === 'application/wasm',
    String(wasmResponse.headers.get('content-type')));
  const gz = zlib.gzipSync(fs.readFileSync(wasmPath), { level: 9 }).length;
  perfOut.wasmBytes = fs.statSync(wasmPath).size;
  perfOut.wasmGzipBytes = gz;
  check('wasm bundle ≤ 623 KB gzipped (the scripts/test budget)', gz <= 623 * 1000, `${(gz / 1000).toFixed(0)} KB gzip (${(perfOut.wasmBytes / 1000).toFixed(0)} KB raw; KB = 1000 B)`);

  // ---- run 1: the page as a student uses it ------------------------------------------------
  dirs.push(fs.mkdtempSync(path.join(os.tmpdir(), 'rotorlab-chromium-')));
  context = await launch(dirs[0], 1);
  let page = context.pages()[0] || (await context.newPage());
  let log = watch(page, origin);
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.rotorlabPerf && window.rotorlabPerf.firstPlotMs !== null, null, { timeout: 30000 });
  await page.waitForFunction(() => /loads/.test(document.getElementById('db-status').textContent)
    || document.querySelector('[data-kind="database"]'), null, { timeout: 30000 });
  const version = await page.textContent('#version');
  const crate = fs.readFileSync(path.join(repo, 'Cargo.toml'), 'utf8').match(/^version = "([^"]+)"/m)[1];
  check('page shows the version computed in wasm', version === crate, version);
  check('database loaded with a progress bar at 100 %',
    (await page.evaluate(() => document.getElementById('db-progress').value)) === 1,
    await page.textContent('#db-status'));
  const lrms = await page.evaluate(() => document.getElementById('lambda-rms').textContent);
  check('λ_RMS of the database shown', /λ_RMS = \d/.test(lrms), lrms);
  perfOut.firstPlotMs = await page.evaluate(() => window.rotorlabPerf.firstPlotMs);
  check('time to first plot measured', perfOut.firstPlotMs > 0, `${perfOut.firstPlotMs.toFixed(0)} ms (goal ≤ 2000 ms)`);
  await page.waitForFunction((n) => document.querySelectorAll('canvas[data-chart][data-drawn]').length >= n, LIVE.length, { timeout: 10000 });

  const c0 = await page.evaluate(canvasSummary);
  for (const id of LIVE) check(`canvas ${id} has content`, c0[id] && c0[id].ink > 0.01, c0[id] ? `${(100 * c0[id].ink).toFixed(1)} % ink` : 'not drawn');
  const r0 = await page.evaluate(readouts);
  check('readouts shown', r0.eps && r0.m_r && r0.p_max, JSON.stringify(r0));

  // charts 5–7: the dynamics worker's first Campbell sweep
  await page.waitForFunction(() => window.rotorlabPerf.dynResults >= 1, null, { timeout: 120000 });
  const d0 = await page.evaluate(canvasSummary);
  for (const id of DYN) check(`canvas ${id} has content`, d0[id] && d0[id].ink > 0.01, d0[id] ? `${(100 * d0[id].ink).toFixed(1)} % ink` : 'not drawn');
  const crit = await page.textContent('#criticals');
  check('critical speeds listed', /rpm/.test(crit), crit);

  const dynBefore = await page.evaluate(() => window.rotorlabPerf.dynResults);
  await moveSlider(page, 'load', 25);
  const c1 = await page.evaluate(canvasSummary);
  const r1 = await page.evaluate(readouts);
  for (const id of LIVE) check(`canvas ${id} changes with the load`, c1[id] && c1[id].hash !== c0[id].hash);
  check('readouts change with the load', r1.eps !== r0.eps && r1.load !== r0.load, `ε ${r0.eps} → ${r1.eps}, p_max ${r0.p_max} → ${r1.p_max}`);
  await page.waitForFunction((b) => window.rotorlabPerf.dynResults > b, dynBefore, { timeout: 120000 });
  const d1 = await page.evaluate(canvasSummary);
  for (const id of DYN) check(`canvas ${id} changes with the load`, d1[id] && d1[id].hash !== d0[id].hash);
  const dm = await page.evaluate(() => window.rotorlabPerf.dynMs);
  perfOut.campbellMs = median(dm);
  console.log(`info Campbell sweep (${dm.length}): median ${perfOut.campbellMs.toFixed(0)} ms`);

  await moveSlider(page, 'speed', 6000);
  const c2 = await page.evaluate(canvasSummary);
  const r2 = await page.evaluate(readouts);
  for (const id of LIVE) check(`canvas ${id} changes with the speed`, c2[id] && c2[id].hash !== c1[id].hash);
  check('readouts change with the speed', r2.eps !== r1.eps && r2.speed !== r1.speed, `ε ${r1.eps} → ${r2.eps}`);
  check('state is in the URL', /F=25&rpm=6000/.test(page.url()), page.url());
  // the sweep belongs to the load; the live speed is marked on it and moves with the slider
  const dynNow = await page.evaluate(() => window.rotorlabPerf.dynResults);
  check('Campbell diagram marks the new speed without a new sweep',
    c2.campbell && c2.campbell.hash !== d1.campbell.hash && dynNow === dynBefore + 1,
    `sweeps ${dynNow - dynBefore} since the load move`);

  // slider move → redrawn plots, each move waited for (what a student dragging sees per step)
  await page.evaluate(() => { for (const k of ['redrawMs', 'solveMs', 'drawMs']) window.rotorlabPerf[k].length = 0; });
  for (let i = 0; i < 16; i++) {
    await moveSlider(page, i % 2 ? 'speed' : 'load', i % 2 ? 3000 + 100 * i : 5 + i);
  }
  const p = await page.evaluate(() => window.rotorlabPerf);
  perfOut.redrawMedianMs = median(p.redrawMs);
  perfOut.redrawMaxMs = Math.max(...p.redrawMs);
  perfOut.solveMedianMs = median(p.solveMs);
  perfOut.drawMedianMs = median(p.drawMs);
  perfOut.redrawSamples = p.redrawMs.length;
  check('slider move → redraw measured', p.redrawMs.length >= 16,
    `median ${perfOut.redrawMedianMs.toFixed(0)} ms (solve ${perfOut.solveMedianMs.toFixed(0)} ms, draw ${perfOut.drawMedianMs.toFixed(0)} ms), max ${perfOut.redrawMaxMs.toFixed(0)} ms, n = ${p.redrawMs.length} (goal ≤ 100 ms)`);

  // the same at the database's 72 × 15 film grid (reported, the default live grid is 48 × 11)
  await page.selectOption('#grid', '72x15');
  await page.waitForFunction(() => /72×15/.test(document.querySelector('#readouts dd[data-key="grid"]')?.textContent || ''), null, { timeout: 20000 });
  await page.evaluate(() => { for (const k of ['redrawMs', 'solveMs', 'drawMs']) window.rotorlabPerf[k].length = 0; });
  for (let i = 0; i < 10; i++) await moveSlider(page, i % 2 ? 'speed' : 'load', i % 2 ? 3000 + 100 * i : 5 + i);
  const p72 = await page.evaluate(() => window.rotorlabPerf);
  perfOut.redrawMedianMs72 = median(p72.redrawMs);
  perfOut.solveMedianMs72 = median(p72.solveMs);
  console.log(`info 72×15 grid: slider → redraw median ${perfOut.redrawMedianMs72.toFixed(0)} ms (solve ${perfOut.solveMedianMs72.toFixed(0)} ms)`);
  await page.selectOption('#grid', '48x11');
  await page.waitForFunction(() => /48×11/.test(document.querySelector('#readouts dd[data-key="grid"]')?.textContent || ''), null, { timeout: 20000 });

  // a fast drag: 30 inputs without waiting — stale requests are dropped, the last one wins
  const resultsBefore = p.results;
  await page.evaluate(() => {
    const el = document.getElementById('load');
    for (let i = 0; i <= 30; i++) { el.value = String(i * 0.5); el.dispatchEvent(new Event('input', { bubbles: true })); }
  });
  await page.waitForFunction(() => /^15(\.0)? N$/.test(document.querySelector('#readouts dd[data-key="load"]')?.textContent || ''), null, { timeout: 20000 });
  const solvedDuringDrag = (await page.evaluate(() => window.rotorlabPerf.results)) - resultsBefore;
  check('a fast drag solves only the newest request', solvedDuringDrag < 31 && solvedDuringDrag >= 1, `${solvedDuringDrag} solves for 31 inputs`);

  // hover readouts
  const box = await page.locator('#chart-pressure').boundingBox();
  await page.mouse.move(box.x + box.width * 0.45, box.y + box.height * 0.5);
  const hp = await page.textContent('#hover-pressure');
  check('hover readout on the pressure map', /p = /.test(hp), hp);

  // CSV download of the M_r chart
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('.tools[data-for="mr"] button:nth-child(2)')]);
  const csvPath = path.join(outDir, 'mr.csv');
  await dl.saveAs(csvPath);
  const csv = fs.readFileSync(csvPath, 'utf8');
  check('CSV download of the M_r chart', dl.suggestedFilename() === 'rotorlab-mr.csv' && csv.split('\n').length > 10 && /J4/.test(csv),
    `${csv.split('\n').length} lines, header ${csv.split('\n')[0]}`);
  const [dlp] = await Promise.all([page.waitForEvent('download'), page.click('.tools[data-for="rotor"] button:nth-child(1)')]);
  const pngPath = path.join(outDir, 'rotor.png');
  await dlp.saveAs(pngPath);
  const sig = fs.readFileSync(pngPath).subarray(0, 8).toString('hex');
  check('PNG download of the rotor chart', sig === '89504e470d0a1a0a', sig);

  // bearing and λ controls redraw without a solve
  const cb = await page.evaluate(canvasSummary);
  await page.selectOption('#bearing', 'J2');
  await page.waitForFunction(() => document.querySelector('#readouts dd[data-key="eps"]')?.previousSibling?.textContent.startsWith('J2'));
  const ca = await page.evaluate(canvasSummary);
  check('selecting J2 redraws the pressure map', ca.pressure.hash !== cb.pressure.hash);

  await page.screenshot({ path: path.join(outDir, 'page.png'), fullPage: true });
  check('no console errors', log.errors.length === 0, log.errors.join(' | '));
  check('no request to another origin', log.foreign.length === 0, log.foreign.join(' '));

  // a point the solver rejects (load beyond the slider's range, forced): error banner, the
  // charts keep the last converged state, the next valid move solves again
  const ce0 = await page.evaluate(canvasSummary);
  const results0 = await page.evaluate(() => window.rotorlabPerf.results);
  await page.evaluate(() => {
    const el = document.getElementById('load');
    el.max = '100';
    el.value = '60';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForSelector('[data-kind="solver"]', { timeout: 20000 });
  const solverBanner = await page.textContent('[data-kind="solver"]');
  const ce1 = await page.evaluate(canvasSummary);
  check('a rejected point → banner, last converged state kept', /did not solve/.test(solverBanner) && ce1.pressure.hash === ce0.pressure.hash
    && (await page.evaluate(() => window.rotorlabPerf.results)) === results0, solverBanner.trim());
  await page.evaluate(() => { document.getElementById('load').max = '30'; });
  await moveSlider(page, 'load', 18);
  check('the next valid move solves and clears the banner', (await page.$('[data-kind="solver"]')) === null);

  // a Rust panic in the worker → banner, a fresh worker, the page keeps working (debugPanic:
  // pkg/ must be built with the cargo feature test-hooks, as scripts/test does)
  await page.evaluate(() => window.rotorlabDebug.panicWorker());
  await page.waitForSelector('[data-kind="solver"]', { timeout: 20000 });
  const panicBanner = await page.textContent('[data-kind="solver"]');
  check('a Rust panic → banner with its message', /panic/i.test(panicBanner) && /deliberate panic/.test(panicBanner), panicBanner.trim());
  await moveSlider(page, 'load', 22);
  const cp = await page.evaluate(canvasSummary);
  check('after the panic a fresh worker solves again', (await page.evaluate(() => window.rotorlabPerf.workerRestarts)) === 1
    && cp.pressure.hash !== ce1.pressure.hash && (await page.$('[data-kind="solver"]')) === null);

  // invalid URL values → defaults + notice
  await page.goto(`${url}?F=99&rpm=abc&bearing=J2&grid=7x7`, { waitUntil: 'load' });
  await page.waitForSelector('[data-kind="url"]', { timeout: 15000 });
  const notice = await page.textContent('[data-kind="url"]');
  const vals = await page.evaluate(() => [document.getElementById('load').value, document.getElementById('speed').value, document.getElementById('bearing').value]);
  check('invalid URL values fall back to defaults with a notice', vals[0] === '12.5' && vals[1] === '3000' && vals[2] === 'J2' && /F=99/.test(notice),
    `${vals.join(', ')}; ${notice}`);
  await context.close();
  context = null;

  // ---- run 2: corrupted database, devicePixelRatio 2, a narrow window ---------------------------
  dirs.push(fs.mkdtempSync(path.join(os.tmpdir(), 'rotorlab-chromium-')));
  context = await launch(dirs[1], 2, 820);
  page = context.pages()[0] || (await context.newPage());
  log = watch(page, origin);
  await page.route('**/data/default-rig.rldb', (route) => route.fulfill({
    status: 200, contentType: 'application/octet-stream', body: Buffer.from('this is not a rotorlab database'),
  }));
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForSelector('[data-kind="database"]', { timeout: 30000 });
  const banner = await page.textContent('[data-kind="database"]');
  check('corrupted database → banner', /could not be loaded/.test(banner), banner.trim());
  await page.waitForFunction(() => document.querySelector('#chart-pressure[data-drawn]'), null, { timeout: 30000 });
  const cc = await page.evaluate(canvasSummary);
  check('live charts still drawn without the database', cc.pressure && cc.pressure.ink > 0.01 && cc.rotor && cc.rotor.ink > 0.01);
  const drawBanners = await page.evaluate(() => [...document.querySelectorAll('#banners [data-kind^="draw-"], #banners [data-kind="panic"]')].map((b) => b.textContent));
  check('a narrow window (820 CSS px) draws every chart', drawBanners.length === 0, drawBanners.join(' | '));
  check('HiDPI: backing store is 2× the CSS size', cc.pressure.w === 2 * cc.pressure.cw && cc.pressure.h === 2 * cc.pressure.ch,
    `${cc.pressure.w}×${cc.pressure.h} for ${cc.pressure.cw}×${cc.pressure.ch} CSS px`);
  await moveSlider(page, 'load', 20);
  const cd = await page.evaluate(canvasSummary);
  check('live solve still works without the database', cd.pressure.hash !== cc.pressure.hash);
  await page.evaluate(() => { for (const k of ['redrawMs', 'solveMs', 'drawMs']) window.rotorlabPerf[k].length = 0; });
  for (let i = 0; i < 8; i++) await moveSlider(page, i % 2 ? 'speed' : 'load', i % 2 ? 3000 + 100 * i : 5 + i);
  const p2 = await page.evaluate(() => window.rotorlabPerf);
  perfOut.redrawMedianMsDpr2 = median(p2.redrawMs);
  perfOut.drawMedianMsDpr2 = median(p2.drawMs);
  console.log(`info devicePixelRatio 2 (no database): slider → redraw median ${perfOut.redrawMedianMsDpr2.toFixed(0)} ms (draw ${perfOut.drawMedianMsDpr2.toFixed(0)} ms)`);
  await page.screenshot({ path: path.join(outDir, 'page-corrupt-db.png'), fullPage: false });
  check('no console errors (corrupted database run)', log.errors.length === 0, log.errors.join(' | '));

  // a missing database (HTTP 404; the browser logs the failed request itself)
  await page.unroute('**/data/default-rig.rldb');
  await page.route('**/data/default-rig.rldb', (route) => route.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' }));
  await page.reload({ waitUntil: 'load' });
  await page.waitForSelector('[data-kind="database"]', { timeout: 30000 });
  const missing = await page.textContent('[data-kind="database"]');
  await page.waitForFunction(() => document.querySelector('#chart-pressure[data-drawn]'), null, { timeout: 30000 });
  check('missing database → banner, live charts drawn', /HTTP 404/.test(missing), missing.trim());
} catch (err) {
  check('browser test ran to the end', false, String(err && err.stack ? err.stack : err));
} finally {
  if (context) await context.close();
  server.kill();
  for (const d of dirs) fs.rmSync(d, { recursive: true, force: true });
}
fs.writeFileSync(path.join(outDir, 'page-perf.json'), JSON.stringify(perfOut, null, 2));
console.log(`page performance: ${JSON.stringify(perfOut)}`);
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
