// Module worker: the live coupled solve, off the main thread. Glue only — the session, its
// warm start and all physics are in Rust (src/web/live.rs).
//
// Protocol. In: {type: 'solve', id, load, speed, cavitation, grid: [nθ, nz]};
// {type: 'debug-panic'} (the browser test's panic path; only builds with the cargo feature
// `test-hooks` export `debugPanic`). Out: {type: 'ready'}; {type: 'result', id, state,
// solveMs, rebuilt}; {type: 'error', id, message, panic}.
// Only the newest pending request is solved: requests that arrive while a solve runs replace
// each other, the stale ones are dropped (the page also keeps at most one in flight).
import * as rl from './pkg/rotorlab.js';
import { describeError, newestOnly } from './worker-common.js';

let session = null;
let poisoned = false;
const ready = rl.default();

ready.then(() => postMessage({ type: 'ready' }), (err) => {
  postMessage({ type: 'error', id: -1, message: `the solver could not start: ${err}`, panic: true });
});

// Reports `err` for request `id`; after a Rust panic this worker stops (the page starts a
// fresh one).
function fail(id, err) {
  const { message, panic } = describeError(err, rl.lastPanic);
  if (panic) poisoned = true;
  postMessage({ type: 'error', id, message, panic });
  if (panic) close();
}

const solves = newestOnly(ready, (req) => {
  if (poisoned) return;
  try {
    let rebuilt = false;
    if (!session) {
      session = new rl.LiveSession(req.cavitation, req.grid[0], req.grid[1]);
      rebuilt = true;
    } else {
      rebuilt = session.reconfigure(req.cavitation, req.grid[0], req.grid[1]);
    }
    const t0 = performance.now();
    const state = session.solve(req.load, req.speed);
    const solveMs = performance.now() - t0;
    postMessage({ type: 'result', id: req.id, state, solveMs, rebuilt });
  } catch (err) {
    fail(req.id, err);
  }
});

onmessage = async (e) => {
  if (e.data && e.data.type === 'solve') {
    solves.put(e.data);
    solves.schedule();
  } else if (e.data && e.data.type === 'debug-panic') {
    await ready;
    if (typeof rl.debugPanic !== 'function') {
      postMessage({ type: 'error', id: -1, message: 'this build has no debugPanic (cargo feature test-hooks)', panic: false });
      return;
    }
    try {
      rl.debugPanic();
    } catch (err) {
      fail(-1, err);
    }
  }
};
