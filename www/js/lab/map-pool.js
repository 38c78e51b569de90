// A grid map (the basin map or the zone overlay) computed by one pool of map workers
// (www/js/workers/map-worker.js), `navigator.hardwareConcurrency` of them, each holding the
// scenario parsed once. Jobs (rows) are handed out two at a time per worker, so none waits
// for the page between rows; each answer is a picture of its rows, put into one canvas
// that the world view draws as a single image. Cancel terminates the workers.
//
// Test gate (docs/scenario.md, *The page*): a gated map hands out a job only when
// `release(n)` has allowed n more rows (a zone job of two rows takes two).

const WORKER_URL = new URL('../workers/map-worker.js', import.meta.url);
/** Jobs in flight per worker. */
const PIPELINE = 2;

export class MapRun {
  /**
   * @param {object} o
   * @param {WebAssembly.Module} o.module
   * @param {object} o.job    what the MapJob is built from (see map-worker.js), with nx, ny, cell
   * @param {boolean} o.gated hold the jobs until released
   * @param {() => void} o.onProgress  called as rows arrive (the picture changed)
   * @param {(error: object) => void} o.onError
   */
  constructor({ module, job, gated, onProgress, onError }) {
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
    this.canvas = new OffscreenCanvas(job.nx * job.cell, job.ny * job.cell);
    this.ctx = this.canvas.getContext('2d');
    // Zones also come outlined, for drawing over a basin map.
    this.outlined = job.zones ? new OffscreenCanvas(job.nx * job.cell, job.ny * job.cell) : null;
    this.octx = this.outlined?.getContext('2d');
    const n = Math.max(1, Math.min(navigator.hardwareConcurrency || 2, count));
    this.workers = Array.from({ length: n }, () => this.spawn(module));
  }

  spawn(module) {
    const w = new Worker(WORKER_URL, { type: 'module' });
    w.busy = 0;
    w.onmessage = ({ data }) => this.receive(w, data);
    w.postMessage({ type: 'init', module, job: this.job });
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
      this.cancel();
      this.onError(data.error);
      return;
    }
    w.busy -= 1;
    this.paint(this.ctx, data.j, data.image);
    if (data.outline) this.paint(this.octx, data.j, data.outline);
    this.done += this.rowsOf(data.j);
    if (this.done >= this.total) this.finish();
    else this.feed(w);
    this.onProgress();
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

  finish() {
    this.running = false;
    this.workers.forEach((w) => w.terminate());
  }

  cancel() {
    this.finish();
  }
}
