// Module worker: the live coupled solve, off the main thread. Glue only — the session, its
// warm start and all physics are in Rust (src/web/live.rs).
//
// Protocol. In: {type: 'solve', id, load, speed, cavitation, grid: [nθ, nz]}.
// Out: {type: 'ready'}; {type: 'result', id, state, solveMs, rebuilt};
//      {type: 'error', id, message, panic}.
// Only the newest pending request is solved: requests that arrive while a solve runs replace
// each other, the stale ones are dropped (the page also keeps at most one in flight).
import init, { LiveSession, debugPanic, lastPanic } from './pkg/rotorlab.js';

let session = null;
let pending = null;
let scheduled = false;
let poisoned = false;
const ready = init();

ready.then(() => postMessage({ type: 'ready' }), (err) => {
  postMessage({ type: 'error', id: -1, message: `the solver could not start: ${err}`, panic: true });
});

// The Rust panic message (kept by the panic hook) instead of the bare "unreachable".
function panicMessage(err) {
  try {
    return lastPanic() || String(err);
  } catch {
    return String(err);
  }
}

function schedule() {
  if (!scheduled) {
    scheduled = true;
    setTimeout(run, 0);
  }
}

async function run() {
  await ready;
  scheduled = false;
  const req = pending;
  pending = null;
  if (!req || poisoned) return;
  try {
    let rebuilt = false;
    if (!session) {
      session = new LiveSession(req.cavitation, req.grid[0], req.grid[1]);
      rebuilt = true;
    } else {
      rebuilt = session.reconfigure(req.cavitation, req.grid[0], req.grid[1]);
    }
    const t0 = performance.now();
    const state = session.solve(req.load, req.speed);
    const solveMs = performance.now() - t0;
    postMessage({ type: 'result', id: req.id, state, solveMs, rebuilt });
  } catch (err) {
    // A Rust panic aborts as a WebAssembly.RuntimeError ("unreachable"); the module's memory
    // can no longer be trusted, so this worker stops and the page starts a fresh one.
    const panic = err instanceof WebAssembly.RuntimeError;
    if (panic) poisoned = true;
    postMessage({ type: 'error', id: req.id, message: panic ? panicMessage(err) : String(err && err.message ? err.message : err), panic });
    if (panic) close();
  }
  if (pending) schedule();
}

onmessage = async (e) => {
  if (e.data && e.data.type === 'solve') {
    pending = e.data;
    schedule();
  } else if (e.data && e.data.type === 'debug-panic') {
    // the browser test's panic path (see debugPanic in src/web/live.rs)
    await ready;
    try {
      debugPanic();
    } catch (err) {
      poisoned = true;
      postMessage({ type: 'error', id: -1, message: panicMessage(err), panic: err instanceof WebAssembly.RuntimeError });
      close();
    }
  }
};
