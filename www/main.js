// Glue only: wire the controls, the solver worker, the database fetch and the canvases to the
// Rust/wasm side (src/web/). Chart data, drawing, hover texts, CSV, URL validation: all Rust.
import init, { version, Charts, parseQuery, stateQuery, liveGrids, lastPanic } from './pkg/rotorlab.js';
import { NewestQueue } from './queue.js';
import { hasStudy } from './site.js';

const $ = (id) => document.getElementById(id);
const LIVE_CHARTS = ['pressure', 'film', 'rotor', 'mr', 'k', 'c', 'trk', 'ratio'];
const DB_CHARTS = ['mr', 'k', 'c', 'trk', 'ratio'];
const DYN_CHARTS = ['campbell', 'modes', 'participation'];
// The Campbell sweep: the database's speed range.
const DYN_SWEEP = { speedMin: 1000, speedMax: 8000, nSpeeds: 36 };

// Measurements read by the browser test (tests/e2e) and shown nowhere else.
const perf = { firstPlotMs: null, redrawMs: [], solveMs: [], drawMs: [], results: 0, errors: 0, draws: 0, workerRestarts: 0, dynMs: [], dynResults: 0 };
// The browser test's hook for the panic path (a deliberate Rust panic in the worker; only
// wasm built with the cargo feature `test-hooks` has it, see www/worker.js).
window.rotorlabDebug = { panicWorker: () => worker.postMessage({ type: 'debug-panic' }) };
window.rotorlabPerf = perf;
// a site built without the study report (scripts/build-site) leaves its link out
if (!hasStudy) $('study-note').remove();

// --- banners ---------------------------------------------------------------------------------
function setBanner(kind, text, notice = false) {
  let el = document.querySelector(`#banners [data-kind="${kind}"]`);
  if (!el) {
    el = document.createElement('div');
    el.dataset.kind = kind;
    el.dataset.testid = `banner-${kind}`;
    el.setAttribute('role', notice ? 'status' : 'alert');
    const span = document.createElement('span');
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = '×';
    close.title = 'dismiss';
    close.addEventListener('click', () => el.remove());
    el.append(span, close);
    $('banners').append(el);
  }
  el.className = notice ? 'banner notice' : 'banner';
  el.firstChild.textContent = text;
}
const clearBanner = (kind) => document.querySelector(`#banners [data-kind="${kind}"]`)?.remove();

// --- start -----------------------------------------------------------------------------------
let charts;
try {
  await init();
  charts = new Charts();
} catch (err) {
  setBanner('start', `The simulator could not start (WebAssembly): ${err}`);
  throw err;
}
$('version').textContent = version();

for (const [nt, nz] of liveGrids()) {
  const o = document.createElement('option');
  o.value = `${nt}x${nz}`;
  o.textContent = `${nt}×${nz}${nt === 72 ? ' (database grid)' : ''}`;
  $('grid').append(o);
}

const parsed = parseQuery(location.search);
if (parsed.notices.length) setBanner('url', parsed.notices.join(' · '), true);
let state = parsed.state;

function showControls() {
  $('load').value = state.load_n;
  $('speed').value = state.speed_rpm;
  $('lambda').value = state.lambda;
  $('bearing').value = state.bearing;
  $('cavitation').value = state.cavitation;
  $('grid').value = `${state.grid[0]}x${state.grid[1]}`;
  $('load-out').textContent = `${Number(state.load_n).toFixed(1)} N`;
  $('speed-out').textContent = `${Math.round(state.speed_rpm)} rpm`;
  $('lambda-out').textContent = Number(state.lambda).toFixed(1);
}

function readControls() {
  const [nt, nz] = $('grid').value.split('x').map(Number);
  state = {
    load_n: Number($('load').value),
    speed_rpm: Number($('speed').value),
    lambda: Number($('lambda').value),
    bearing: $('bearing').value,
    cavitation: $('cavitation').value,
    grid: [nt, nz],
  };
}

function writeUrl() {
  try {
    history.replaceState(null, '', `?${stateQuery(state)}`);
  } catch (err) {
    setBanner('url', `Could not store the state in the URL: ${err}`, true);
  }
}

// --- drawing ---------------------------------------------------------------------------------
function draw(ids) {
  const t0 = performance.now();
  const dpr = window.devicePixelRatio || 1;
  for (const id of ids) {
    const canvas = $(`chart-${id}`);
    if (!canvas) continue;
    try {
      if (charts.draw(id, canvas, dpr)) {
        clearBanner(`draw-${id}`);
        perf.draws += 1;
        canvas.dataset.drawn = String(perf.draws);
        if (perf.firstPlotMs === null) perf.firstPlotMs = performance.now();
      }
    } catch (err) {
      if (err instanceof WebAssembly.RuntimeError) {
        // a Rust panic on the main thread: its message, and the advice that helps
        let msg = String(err);
        try { msg = lastPanic() || msg; } catch { /* the instance is gone */ }
        setBanner('panic', `The chart code crashed (Rust panic): ${msg}. Reload the page to continue.`);
        return;
      }
      setBanner(`draw-${id}`, `Chart “${id}” could not be drawn: ${err}`);
    }
  }
  perf.drawMs.push(performance.now() - t0);
}

function showReadouts() {
  const dl = $('readouts');
  dl.replaceChildren();
  for (const r of charts.readouts()) {
    const dt = document.createElement('dt');
    dt.textContent = r.label;
    const dd = document.createElement('dd');
    dd.textContent = r.value;
    dd.dataset.key = r.key;
    dl.append(dt, dd);
  }
}

function applyOptions() {
  try {
    charts.setOptions(state.lambda, state.bearing);
  } catch (err) {
    setBanner('options', String(err));
  }
}

// Hover readouts, PNG and CSV per chart.
function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

for (const canvas of document.querySelectorAll('canvas[data-chart]')) {
  const id = canvas.dataset.chart;
  const out = $(`hover-${id}`);
  canvas.addEventListener('mousemove', (e) => {
    out.textContent = charts.hover(id, e.offsetX, e.offsetY) ?? '';
  });
  canvas.addEventListener('mouseleave', () => { out.textContent = ''; });
}
for (const tools of document.querySelectorAll('.tools[data-for]')) {
  const id = tools.dataset.for;
  const png = document.createElement('button');
  png.type = 'button';
  png.textContent = 'PNG';
  png.title = 'download this chart as a PNG image';
  png.addEventListener('click', () => $(`chart-${id}`).toBlob((b) => b && download(`rotorlab-${id}.png`, b), 'image/png'));
  const csv = document.createElement('button');
  csv.type = 'button';
  csv.textContent = 'CSV';
  csv.title = 'download the data behind this chart';
  csv.addEventListener('click', () => download(`rotorlab-${id}.csv`, new Blob([charts.csv(id)], { type: 'text/csv' })));
  tools.append(png, csv);
}

// --- the solver worker -------------------------------------------------------------------------
let worker = null;
const solves = new NewestQueue(send);
let nextId = 1;

function startWorker() {
  worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = onWorkerMessage;
  worker.onerror = (e) => {
    e.preventDefault();
    setBanner('solver', `The solver worker failed: ${e.message || 'unknown error'}. It is being restarted.`);
    restartWorker(true);
  };
}

// Automatic restarts are limited, so that a worker that cannot even start does not loop.
const MAX_RESTARTS = 3;
function restartWorker(retry) {
  worker?.terminate();
  solves.forget();
  if (perf.workerRestarts >= MAX_RESTARTS) {
    setBanner('solver', 'The solver keeps failing; the plots keep the last converged state. Reload the page to try again.');
    worker = null;
    return false;
  }
  perf.workerRestarts += 1;
  startWorker();
  if (retry) requestSolve();
  return true;
}

function send(req) {
  if (!worker) return false;
  $('solve-status').textContent = 'solving…';
  worker.postMessage(req);
}

function requestSolve(tInput = performance.now()) {
  const req = {
    type: 'solve',
    id: nextId++,
    load: state.load_n,
    speed: state.speed_rpm,
    cavitation: state.cavitation,
    grid: state.grid,
    tInput,
  };
  solves.request(req);
}

function onWorkerMessage(e) {
  const m = e.data;
  if (m.type === 'ready') return;
  const req = solves.take();
  if (m.type === 'result') {
    perf.results += 1;
    perf.solveMs.push(m.solveMs);
    try {
      charts.setLive(m.state);
      clearBanner('solver');
    } catch (err) {
      setBanner('solver', `The solver returned an unreadable state: ${err}`);
    }
    // the Campbell diagram marks the live speed (its sweep itself follows the load only)
    draw([...LIVE_CHARTS, 'campbell']);
    showReadouts();
    if (req && req.tInput !== undefined && perf.results > 1) perf.redrawMs.push(performance.now() - req.tInput);
    const s = m.state;
    $('solve-status').textContent =
      `converged in ${s.iterations} Newton iterations${s.warm ? ' (warm start)' : ''}, ` +
      `r_rel = ${s.residual_rel.toExponential(1)}, solve ${m.solveMs.toFixed(0)} ms`;
    $('solve-status').className = '';
  } else if (m.type === 'error') {
    perf.errors += 1;
    const what = m.panic ? 'The solver crashed (Rust panic)' : 'This operating point did not solve';
    setBanner('solver', `${what}: ${m.message}. The plots keep the last converged state.`);
    $('solve-status').textContent = 'not converged — showing the last converged state';
    $('solve-status').className = 'bad';
    // the request that panicked is not retried (it would panic again)
    if (m.panic) restartWorker(false);
  }
  solves.next();
}

// --- the dynamics worker (charts 5–7) ---------------------------------------------------------
// Started once the database is here (it needs it).
let dyn = null;
let dynReady = false;
const sweeps = new NewestQueue((req) => dyn.postMessage(req));

function startDynamics(bytes) {
  dyn = new Worker(new URL('./dyn-worker.js', import.meta.url), { type: 'module' });
  dyn.onmessage = onDynMessage;
  dyn.onerror = (e) => {
    e.preventDefault();
    setBanner('dynamics', `The dynamics worker failed: ${e.message || 'unknown error'}. Charts 5–7 keep their last state.`);
  };
  $('panel-dyn').hidden = false;
  $('dyn-status').textContent = 'building the reduced rotor model…';
  dyn.postMessage({ type: 'init', bytes: bytes.buffer }, [bytes.buffer]);
}

function requestDynamics() {
  if (!dynReady) return;
  sweeps.request({ type: 'campbell', id: nextId++, load: state.load_n, ...DYN_SWEEP });
}

function showCriticals(list) {
  const ul = $('criticals');
  ul.replaceChildren();
  for (const c of list || []) {
    const li = document.createElement('li');
    li.textContent = `${c.label} (${c.whirl}): ${Math.round(c.speed_rpm)} rpm, ${c.freq_hz.toFixed(1)} Hz`;
    ul.append(li);
  }
  if (!list || list.length === 0) {
    const li = document.createElement('li');
    li.textContent = `no branch crosses 1X between ${DYN_SWEEP.speedMin} and ${DYN_SWEEP.speedMax} rpm`;
    ul.append(li);
  }
}

function onDynMessage(e) {
  const m = e.data;
  if (m.type === 'ready') {
    dynReady = true;
    requestDynamics();
    return;
  }
  sweeps.take();
  if (m.type === 'result') {
    perf.dynResults += 1;
    perf.dynMs.push(m.ms);
    try {
      charts.setDynamics(m.result);
      draw(DYN_CHARTS);
      showCriticals(m.result.critical_speeds);
      clearBanner('dynamics');
      $('dyn-status').textContent = `Campbell sweep ${DYN_SWEEP.speedMin}–${DYN_SWEEP.speedMax} rpm ` +
        `(${DYN_SWEEP.nSpeeds} speeds) at F = ${Number(m.load).toFixed(1)} N, computed in ${m.ms.toFixed(0)} ms`;
    } catch (err) {
      setBanner('dynamics', `The dynamics result could not be shown: ${err}`);
    }
  } else if (m.type === 'error') {
    setBanner('dynamics', `The Campbell diagram could not be computed: ${m.message}. Charts 5–7 keep their last state.`);
    $('dyn-status').textContent = 'not available for this load';
  }
  sweeps.next();
}

// --- the database ----------------------------------------------------------------------------
async function loadDatabase() {
  const bar = $('db-progress');
  const status = $('db-status');
  try {
    const res = await fetch('data/default-rig.rldb');
    if (!res.ok) throw new Error(`HTTP ${res.status} ${res.statusText}`);
    const total = Number(res.headers.get('Content-Length')) || 0;
    const reader = res.body.getReader();
    const chunks = [];
    let received = 0;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      received += value.length;
      if (total) bar.value = received / total;
      status.textContent = `${(received / 1024).toFixed(0)} KB${total ? ` of ${(total / 1024).toFixed(0)} KB` : ''}`;
    }
    const bytes = new Uint8Array(received);
    let at = 0;
    for (const c of chunks) { bytes.set(c, at); at += c.length; }
    bar.value = 1;
    const s = charts.loadDatabase(bytes);
    status.textContent = `${s.grid[0]} loads × ${s.grid[1]} speeds, ` +
      `${(100 * s.converged / s.states).toFixed(0)} % converged`;
    const lambdaRms = s.lambda && s.lambda.lambda;
    if (lambdaRms) {
      $('lambda-rms').textContent = `λ_RMS = ${lambdaRms.toFixed(2)}`;
      $('lambda-rms').hidden = false;
      $('lambda-rms').dataset.value = lambdaRms.toFixed(1);
    }
    draw(DB_CHARTS);
    startDynamics(bytes);
  } catch (err) {
    bar.value = 0;
    status.textContent = 'not available';
    status.className = 'bad';
    setBanner('database', `The coefficient database (data/default-rig.rldb) could not be loaded: ` +
      `${err.message || err}. The live solve still works; charts 3–4 show the live point only, charts 5–7 need it.`);
  }
}

// --- controls --------------------------------------------------------------------------------
function onInput(e) {
  const t = performance.now();
  const before = state;
  readControls();
  showControls();
  writeUrl();
  const solveKeys = ['load_n', 'speed_rpm', 'cavitation'];
  const needsSolve = solveKeys.some((k) => before[k] !== state[k]) || before.grid.join() !== state.grid.join();
  if (before.lambda !== state.lambda || before.bearing !== state.bearing) {
    applyOptions();
    if (!needsSolve) {
      draw(LIVE_CHARTS);
      showReadouts();
    }
  }
  if (needsSolve) requestSolve(e ? t : undefined);
  if (before.load_n !== state.load_n) requestDynamics();
}

for (const id of ['load', 'speed', 'lambda']) $(id).addEventListener('input', onInput);
for (const id of ['bearing', 'cavitation', 'grid']) $(id).addEventListener('change', onInput);
$('lambda-rms').addEventListener('click', (e) => {
  $('lambda').value = $('lambda-rms').dataset.value;
  onInput(e);
});
for (const b of document.querySelectorAll('.presets button')) {
  b.addEventListener('click', (e) => {
    $('load').value = b.dataset.load;
    $('speed').value = 3000;
    onInput(e);
  });
}
window.addEventListener('resize', () => { draw([...LIVE_CHARTS, ...DYN_CHARTS]); });

showControls();
applyOptions();
writeUrl();
startWorker();
requestSolve();
loadDatabase();
