// The element's side of its simulation worker (www/js/workers/sim-worker.js, whose header
// lists the protocol): every edit is posted with its number, and answers older than the
// newest one applied are dropped. A worker that goes quiet for longer than the watchdog
// while it owes an answer is stopped and replaced, and the element hears why; the page
// never waits on it.

const WORKER_URL = new URL('../workers/sim-worker.js', import.meta.url);

/**
 * How long the worker may go without a word while it owes an answer (ms). Core bounds every
 * request's work (its budget is about a second, and parts of a run are posted as they are
 * done); this is the last resort, for a browser far slower than expected. The test hook may
 * set `watchdogMs`.
 */
export const WATCHDOG_MS = 3000;
const watchdog = () => globalThis.__PATHMANIFOLD_TEST__?.watchdogMs ?? WATCHDOG_MS;

export class SimClient {
  /**
   * @param {WebAssembly.Module} module   the compiled wasm package
   * @param {(message: object) => void} onMessage  every answer, as the worker sent it
   * @param {(error: {field: string, message: string, kind: string}, edit: number) => void} onStall
   */
  constructor(module, onMessage, onStall) {
    this.module = module;
    this.onMessage = onMessage;
    this.onStall = onStall;
    this.gated = false;
    this.owed = 0; // the newest edit posted and not answered yet (0: none)
    this.exports = new Map();
    this.nextExport = 1;
    this.timer = 0;
    this.start();
  }

  start() {
    this.ready = false;
    this.worker = new Worker(WORKER_URL, { type: 'module' });
    this.worker.onmessage = ({ data }) => this.receive(data);
    this.worker.postMessage({ type: 'init', module: this.module });
    if (this.gated) this.worker.postMessage({ type: 'gate', on: true });
  }

  /** Posts edit `edit` of `scenario`: at most `limit` starts are simulated; `scenes` names its other blocks. */
  request(edit, scenario, scenes, limit, streaming = false) {
    this.owed = edit;
    this.worker.postMessage({ type: 'run', edit, scenario, scenes, limit, streaming });
    this.arm();
  }

  receive(data) {
    if (data.type === 'ready') {
      this.ready = true;
      this.arm();
      return;
    }
    if (data.type === 'export' || data.type === 'memory') {
      const job = this.exports.get(data.id);
      this.exports.delete(data.id);
      if (data.error) job?.reject(Object.assign(new Error(data.error.message), data.error));
      else job?.resolve(data.type === 'memory' ? data.bytes : data.text);
      return;
    }
    const finished = data.type === 'failed' || data.type === 'superseded' || (data.type === 'runs' && data.done);
    if (finished && data.edit >= this.owed) this.owed = 0;
    this.arm();
    this.onMessage(data);
  }

  /** (Re)starts the watchdog while an answer is owed, the worker is up and the test gate open. */
  arm() {
    clearTimeout(this.timer);
    if (!this.owed || this.gated || !this.ready) return;
    this.timer = setTimeout(() => this.stall(), watchdog());
  }

  stall() {
    const edit = this.owed;
    this.worker.terminate();
    this.owed = 0;
    this.start();
    for (const job of this.exports.values()) job.reject(new Error('the simulation worker was restarted'));
    this.exports.clear();
    this.onStall({
      field: '',
      kind: 'budget',
      message: `the simulation needed more than ${watchdog() / 1000} s of work and was stopped; the last good results stay`,
    }, edit);
  }

  /** The CLI's JSON or CSV output for `scenario`, computed in the worker. */
  export(format, scenario) {
    const id = this.nextExport++;
    return new Promise((resolve, reject) => {
      this.exports.set(id, { resolve, reject });
      this.worker.postMessage({ type: 'export', id, format, scenario });
    });
  }

  /** The size of the worker's wasm memory in bytes (diagnostics). */
  memory() {
    const id = this.nextExport++;
    return new Promise((resolve, reject) => {
      this.exports.set(id, { resolve, reject });
      this.worker.postMessage({ type: 'memory', id });
    });
  }

  /** Test gate: hold every run until `release` lets it through. */
  hold(on) {
    this.gated = on;
    this.worker.postMessage({ type: 'gate', on });
    this.arm();
  }

  release(n) {
    this.worker.postMessage({ type: 'release', n });
  }

  /** Test hook: keeps the worker busy for `ms` in one task. */
  busy(ms) {
    this.worker.postMessage({ type: 'busy', ms });
  }

  terminate() {
    clearTimeout(this.timer);
    this.worker.terminate();
  }
}
