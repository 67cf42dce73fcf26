// Module worker: the rotordynamics (Campbell diagram, mode shapes, participation) on the
// coefficient database, off the main thread and apart from the live solve so that a speed
// sweep never delays a slider move. Glue only: the analysis is `DynamicsSession` (Rust,
// src/web/dynamics.rs).
//
// In: {type: 'init', bytes} (the database file), {type: 'campbell', id, load, speedMin,
// speedMax, nSpeeds}. Out: {type: 'ready'} (session built), {type: 'result', id, load,
// result, ms}, {type: 'error', id, message}. Only the newest pending request is computed.
import * as rl from './pkg/rotorlab.js';
import { describeError, newestOnly } from './worker-common.js';

let session = null;
const loaded = rl.default();
loaded.catch((err) => postMessage({ type: 'error', id: -1, message: `the dynamics could not start: ${err}` }));

// Reports `err` for request `id`; after a Rust panic this worker stops.
function fail(id, err) {
  const { message, panic } = describeError(err, rl.lastPanic);
  postMessage({ type: 'error', id, message: panic ? `Rust panic: ${message}` : message });
  if (panic) close();
}

const sweeps = newestOnly(loaded, (req) => {
  if (!session) return;
  try {
    const t0 = performance.now();
    const result = session.campbell(req.load, req.speedMin, req.speedMax, req.nSpeeds);
    postMessage({ type: 'result', id: req.id, load: req.load, result, ms: performance.now() - t0 });
  } catch (err) {
    fail(req.id, err);
  }
});

onmessage = async (e) => {
  const m = e.data;
  if (m.type === 'init') {
    await loaded;
    try {
      session = new rl.DynamicsSession(new Uint8Array(m.bytes));
      postMessage({ type: 'ready' });
      if (sweeps.pending) sweeps.schedule();
    } catch (err) {
      fail(-1, err);
    }
  } else if (m.type === 'campbell') {
    sweeps.put(m);
    if (session) sweeps.schedule();
  }
};
