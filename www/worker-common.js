// What both module workers share: solving only the newest pending request, and turning a
// thrown value into the message the page shows (a Rust panic's own text, kept by the panic
// hook, instead of the bare "unreachable").

// Requests `put` while one runs replace each other; `schedule` runs `handle` on the newest
// once `ready` has resolved (and again if a newer one arrived meanwhile).
export function newestOnly(ready, handle) {
  let pending = null;
  let scheduled = false;
  async function run() {
    await ready;
    scheduled = false;
    const req = pending;
    pending = null;
    if (req) await handle(req);
    if (pending) schedule();
  }
  function schedule() {
    if (!scheduled) {
      scheduled = true;
      setTimeout(run, 0);
    }
  }
  return {
    put(req) { pending = req; },
    schedule,
    get pending() { return pending; },
  };
}

// {message, panic} for a thrown `err`. A Rust panic aborts as a WebAssembly.RuntimeError;
// the module's memory can no longer be trusted, so the worker should close after reporting.
export function describeError(err, lastPanic) {
  const panic = err instanceof WebAssembly.RuntimeError;
  if (panic) {
    try {
      return { message: lastPanic() || String(err), panic };
    } catch {
      return { message: String(err), panic };
    }
  }
  return { message: String(err && err.message ? err.message : err), panic };
}
