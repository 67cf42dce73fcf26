// "Newest request wins" for one worker, on the page's side: at most one request in flight;
// a request made meanwhile waits, and a newer one replaces it (the stale one is dropped).
export class NewestQueue {
  // `send(req)` posts a request to the worker; returning false means it could not (no
  // worker), and nothing is then in flight.
  constructor(send) {
    this.send = send;
    this.inFlight = null;
    this.queued = null;
  }

  request(req) {
    if (this.inFlight) this.queued = req;
    else this.#dispatch(req);
  }

  // The worker answered: returns the request it answered (nothing is in flight afterwards).
  take() {
    const req = this.inFlight;
    this.inFlight = null;
    return req;
  }

  // Sends the waiting request, if any and nothing is in flight.
  next() {
    if (this.queued && !this.inFlight) {
      const req = this.queued;
      this.queued = null;
      this.#dispatch(req);
    }
  }

  // The worker was replaced: its request is lost (the waiting one is kept).
  forget() {
    this.inFlight = null;
  }

  #dispatch(req) {
    this.inFlight = this.send(req) === false ? null : req;
  }
}
