// A grid map (the basin map or the zone overlay) computed by one pool of map workers
// (www/js/workers/map-worker.js), `navigator.hardwareConcurrency` of them, each holding the
// scenario parsed once. Jobs (rows) are handed out two at a time per worker, so none waits
// for the page between rows; each answer is a picture of its rows, put into one canvas
// that the world view draws as a single image. A finished map gives its workers back to the
// element's `MapWorkers` (instantiated once, they take the next map's job: a map's first row
// came 60 ms sooner); Cancel terminates the workers still computing.
//
// Test gate (docs/scenario.md, *The page*): a gated map hands out a job only when
// `release(n)` has allowed n more rows (a zone job of two rows takes two).

const WORKER_URL = new URL('../workers/map-worker.js', import.meta.url);
/** Jobs in flight per worker. */
const PIPELINE = 2;
/**
 * While rows stream in, progress is reported at most every PROGRESS_MS (and at once when the
 * map is done). Each report redraws the world view, and that painting takes a core from the
 * map workers: reported per row, a 64 x 64 basin map kept the main thread 90 % busy and took
 * 1.3 s instead of 0.9 s on two cores.
 */
const PROGRESS_MS = 200;

/** The idle map workers of one element, wasm instantiated, kept for its next map. */
export class MapWorkers {
  constructor() {
    this.idle = [];
  }

  /** An idle worker, or a new one instantiating `module`. */
  take(module) {
    const w = this.idle.pop();
    if (w) return w;
    const fresh = new Worker(WORKER_URL, { type: 'module' });
    fresh.postMessage({ type: 'init', module });
    return fresh;
  }

  /** Keeps `w` (idle: its job built, no row of it in flight) for the next map, at most one
   *  a core; terminates the others. */
  give(w) {
    w.onmessage = null;
    w.onerror = null;
    if (this.idle.length >= (navigator.hardwareConcurrency || 2)) w.terminate();
    else this.idle.push(w);
  }

  /** Terminates the idle workers (the element left the page). */
  clear() {
    this.idle.splice(0).forEach((w) => w.terminate());
  }
}

export class MapRun {
  /**
   * @param {object} o
   * @param {WebAssembly.Module} o.module
   * @param {MapWorkers} o.workers  where the workers come from and go back to
   * @param {object} o.job    what the MapJob is built from (see map-worker.js), with nx, ny, cell
   * @param {boolean} o.gated hold the jobs until released
   * @param {() => void} o.onProgress  called as rows arrive (the picture changed)
   * @param {(error: object) => void} o.onError
   */
  constructor({ module, workers, job, gated, onProgress, onError }) {
    this.job = job;
    this.onProgress = onProgress;
    this.onError = onError;
    this.zones = job.zones;
    // Job j covers row j (basin, bottom row first), or rows j and ny - 1 - j (zones, from
    // the goal's axis outwards); jobs are taken from the end of `todo`.
    const count = this.zones ? Math.ceil(job.ny / 2) : job.ny;
    this.todo = [...Array(count).keys()];
    if (!this.zones) this.todo.reverse();
    this.rowsOf = (j) => (this.zones && job.ny - 1 - j !== j ? 2 : 1);
    this.total = job.ny;
    this.done = 0;
    this.tokens = gated ? 0 : Infinity;
    this.running = true;
    this.reported = -Infinity;
    this.timer = 0;
    // A gated map (a test's) reports every row: its rows come only as released, and the
    // test's page clock may stand still.
    this.interval = gated ? 0 : PROGRESS_MS;
    this.canvas = new OffscreenCanvas(job.nx * job.cell, job.ny * job.cell);
    this.ctx = this.canvas.getContext('2d');
    // Zones also come hatched, for drawing over a basin map (MapJob.hatched).
    this.hatched = job.zones ? new OffscreenCanvas(job.nx * job.cell, job.ny * job.cell) : null;
    this.hctx = this.hatched?.getContext('2d');
    // As many workers as there are cores, but none that the first rows would leave idle.
    const n = Math.max(1, Math.min(navigator.hardwareConcurrency || 2, Math.ceil(count / PIPELINE)));
    this.pool = workers;
    this.workers = Array.from({ length: n }, () => this.hire(workers.take(module)));
  }

  /** Gives worker `w` this map's job and its first rows. Until the worker says the job is
   *  built (or failed), it is not idle: it goes back to the pool only once it has said so. */
  hire(w) {
    w.busy = 0;
    w.building = true;
    w.onmessage = ({ data }) => this.receive(w, data);
    // A worker that could not start (its script or module failed to load) says nothing else.
    w.onerror = (ev) => {
      ev.preventDefault();
      this.receive(w, { type: 'failed', error: { field: '', message: `a map worker stopped: ${ev.message || 'it could not start'}`, kind: 'internal' } });
    };
    w.postMessage({ type: 'job', job: this.job });
    this.feed(w);
    return w;
  }

  /** Hands `w` jobs while it has room and the gate allows. */
  feed(w) {
    while (this.running && w.busy < PIPELINE && this.todo.length && this.tokens >= this.rowsOf(this.todo.at(-1))) {
      const j = this.todo.pop();
      this.tokens -= this.rowsOf(j);
      w.busy += 1;
      w.postMessage({ type: 'rows', j });
    }
  }

  receive(w, data) {
    if (!this.running) return;
    if (data.type === 'failed') {
      w.failed = true;
      this.cancel();
      this.onError(data.error);
      return;
    }
    if (data.type === 'job') {
      w.building = false;
      return;
    }
    w.busy -= 1;
    this.paint(this.ctx, data.j, data.image);
    if (data.hatched) this.paint(this.hctx, data.j, data.hatched);
    this.done += this.rowsOf(data.j);
    if (this.done >= this.total) this.finish();
    else this.feed(w);
    this.report();
  }

  /** Calls `onProgress` now if the interval has passed since the last call or the map is done, else once it has. */
  report() {
    if (this.timer) return;
    const wait = this.running ? this.reported + this.interval - performance.now() : 0;
    const now = () => { this.timer = 0; this.reported = performance.now(); this.onProgress(); };
    if (wait <= 0) now();
    else this.timer = setTimeout(now, wait);
  }

  /** Puts the picture of job j's rows into a canvas (its top row is the grid's highest). */
  paint(ctx, j, image) {
    const { cell, ny } = this.job;
    const twin = ny - 1 - j;
    if (this.rowsOf(j) === 1) {
      ctx.putImageData(image, 0, (ny - 1 - j) * cell);
    } else {
      // The image holds the twin row on top, row j below it.
      ctx.putImageData(image, 0, (ny - 1 - twin) * cell, 0, 0, image.width, cell);
      ctx.putImageData(image, 0, (ny - 1 - j) * cell - cell, 0, cell, image.width, cell);
    }
  }

  /** Lets `n` more rows through the test gate; false when the map is not running. */
  release(n) {
    if (!this.running) return false;
    this.tokens += n;
    this.workers.forEach((w) => this.feed(w));
    return true;
  }

  /** Stops the map: the idle workers go back to the pool, the busy ones are terminated. */
  finish() {
    this.running = false;
    clearTimeout(this.timer);
    this.timer = 0;
    for (const w of this.workers) {
      if (w.busy === 0 && !w.building && !w.failed) this.pool.give(w);
      else w.terminate();
    }
    this.workers = [];
  }

  cancel() {
    this.finish();
  }
}
