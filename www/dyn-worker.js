// Module worker: the rotordynamics (Campbell diagram, mode shapes, participation) on the
// coefficient database, off the main thread and apart from the live solve so that a speed
// sweep never delays a slider move. Glue only: the analysis is `DynamicsSession` (Rust,
// src/web_dynamics.rs).
//
// In: {type: 'init', bytes} (the database file), {type: 'campbell', id, load, speedMin,
// speedMax, nSpeeds}. Out: {type: 'available', available}, {type: 'ready'} (session built),
// {type: 'result', id, result, ms}, {type: 'error', id, message}. Only the newest pending
// request is computed.
import * as rl from './pkg/rotorlab.js';

let session = null;
let pending = null;
let scheduled = false;
const loaded = rl.default();
loaded.then(() => postMessage({ type: 'available', available: typeof rl.DynamicsSession === 'function' }),
  (err) => postMessage({ type: 'error', id: -1, message: `the dynamics could not start: ${err}` }));

function message(err) {
  if (err instanceof WebAssembly.RuntimeError) {
    try { return `Rust panic: ${rl.lastPanic() || err}`; } catch { return String(err); }
  }
  return String(err && err.message ? err.message : err);
}

async function run() {
  await loaded;
  scheduled = false;
  const req = pending;
  pending = null;
  if (!req || !session) return;
  try {
    const t0 = performance.now();
    const result = session.campbell(req.load, req.speedMin, req.speedMax, req.nSpeeds);
    postMessage({ type: 'result', id: req.id, load: req.load, result, ms: performance.now() - t0 });
  } catch (err) {
    postMessage({ type: 'error', id: req.id, message: message(err) });
    if (err instanceof WebAssembly.RuntimeError) close();
  }
  if (pending) schedule();
}

function schedule() {
  if (!scheduled) {
    scheduled = true;
    setTimeout(run, 0);
  }
}

onmessage = async (e) => {
  const m = e.data;
  if (m.type === 'init') {
    await loaded;
    try {
      session = new rl.DynamicsSession(new Uint8Array(m.bytes));
      postMessage({ type: 'ready' });
      if (pending) schedule();
    } catch (err) {
      postMessage({ type: 'error', id: -1, message: message(err) });
    }
  } else if (m.type === 'campbell') {
    pending = m;
    if (session) schedule();
  }
};
