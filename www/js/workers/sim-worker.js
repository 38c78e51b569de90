// The simulation worker of one <pathmanifold-lab>: it holds one stateful `Lab` (wasm,
// web/src/lab.rs) for the element's scenario and reuses it for every edit, as
// wasm-bindgen's wasm-in-web-worker example holds one object per worker.
//
// Protocol (www/js/lab/sim-client.js is the other side; docs/scenario.md, *The page*):
//   in:  { type: 'init', module }                      the compiled wasm module
//        { type: 'run', edit, scenario, scenes, limit, streaming }  simulate edit number `edit`
//                                                      (`streaming`: a drag's move or a held key's repeat, more to come)
//        { type: 'gate', on } / { type: 'release', n } test gate: hold each run until released
//        { type: 'busy', ms }                            test hook: busy for `ms` in this one task
//        { type: 'export', id, format, scenario }      the CLI's JSON or CSV of a scenario
//        { type: 'memory', id }                        the size of its wasm memory (diagnostics)
//   out: { type: 'ready' }                            instantiated (the watchdog starts then)
//        { type: 'runs', edit, plan?, warnings?, entries, done, ms }  a part of the runs (plan, and
//                                                      core's warnings [{ field, message }], with the first;
//                                                      `ms` the edit's work so far: its document read, its runs simulated)
//        { type: 'failed', edit, error, warnings? }    the document was rejected ({ field, message, kind }),
//                                                      or its work stopped (with core's warnings)
//        { type: 'superseded', edit }                  dropped unstarted or between parts for a newer edit
//        { type: 'zones', edit, zones }                measured zones, [[index, zone], ...]
//        { type: 'export', id, text } | { type: 'export', id, error }
//        { type: 'memory', id, bytes }
// Runs are handled one at a time, in order. Every edit is posted as it happens; a run whose
// edit is older than the newest one heard of is dropped before it starts, and between its
// parts once it has taken longer than ABANDON_MS, or at once when the newest edit is no
// drag's move or held key's repeat (a drag's end, a key press, a typed value): so the worker
// computes the latest.

import init, { Lab, simulateCsv, simulateJson, warnings } from '../../pkg/pathmanifold_web.js';

/** Time budget of one part of a simulation (ms): the first part is shorter, to show something soon. */
const FIRST_PART_MS = 20;
const PART_MS = 40;
/** A run superseded by a drag's move after this long (ms) is dropped between its parts; a
 *  shorter one is finished first, so that a stream of edits (a drag of the goal) still shows
 *  answers. One superseded by an edit that ends the stream is dropped at its next part. */
const ABANDON_MS = 150;
/** Zones (16 check runs a start, a few ms each) wait for this long without a newer edit,
 *  so that a drag never waits for them. */
const ZONES_AFTER_MS = 150;

let ready = null;
let lab = null;
let memory = null;
let newest = 0;
/** The newest edit is a drag's move (more edits to come). */
let streaming = false;
let queue = Promise.resolve();
let tokens = Infinity;
let wake = null;
// The test gate holds each part of a run too, not only its start (`hold('sim', 'parts')`).
let partGate = false;

const post = (message, transfer = []) => self.postMessage(message, transfer);
/** The buffers holding the runs' samples (one per run, the series its views), handed over
 *  rather than copied: a Fig. 5 answer carries about 5 MB of them. */
function buffersOf(entries) {
  const buffers = new Set();
  for (const [, runs] of entries) {
    for (const run of runs) for (const series of Object.values(run.samples ?? {})) buffers.add(series.buffer);
  }
  return [...buffers];
}
/** An error as { field, message, kind }, the message without core's `field: ` prefix. */
function described(e) {
  const field = e?.field ?? '';
  const text = e?.message ?? String(e);
  return { field, message: field && text.startsWith(`${field}: `) ? text.slice(field.length + 2) : text, kind: e?.kind ?? 'internal' };
}
/** Core's warnings about a document that compiled (values valid but absurd): [{ field, message }]. */
function warned(scenario) {
  try {
    return warnings(scenario);
  } catch {
    return [];
  }
}
/** Lets the messages that arrived meanwhile (a newer edit) be handled. */
const breathe = () => new Promise((ok) => {
  const channel = new MessageChannel();
  channel.port1.onmessage = () => ok();
  channel.port2.postMessage(0);
});
/** The test gate: waits until a release lets this run (or part) through. */
async function gate() {
  while (tokens <= 0) await new Promise((ok) => { wake = ok; });
  tokens -= 1;
}

async function run({ edit, scenario, scenes, limit }) {
  await gate();
  // The runs are chained as promises, so the next one would start in the same task as the
  // last one's end, before the edits posted meanwhile are heard of: each run first lets
  // them in. (Without this a drag in the Zone 2/3 preset, 50 ms a run, ran every edit it
  // had posted, and its final state came 3.6 s after the release.)
  await breathe();
  if (edit < newest) return post({ type: 'superseded', edit });
  let plan;
  const started = performance.now();
  try {
    plan = JSON.parse(lab.load(scenario, limit, scenes));
  } catch (e) {
    return post({ type: 'failed', edit, error: described(e) });
  }
  let left = plan.runs;
  let first = true;
  let ms = performance.now() - started;
  do {
    let entries;
    const part = performance.now();
    try {
      entries = lab.advance(first ? FIRST_PART_MS : PART_MS);
    } catch (e) {
      // A document that compiled but needed too much work: its warnings (v_max = 1e6 is far
      // from a robot's) say which value is the likely cause.
      return post({ type: 'failed', edit, error: described(e), warnings: warned(scenario) });
    }
    ms += performance.now() - part;
    left -= entries.length;
    post({ type: 'runs', edit, plan: first ? plan : undefined, warnings: first ? warned(scenario) : undefined, entries, done: left <= 0, ms }, buffersOf(entries));
    first = false;
    if (left > 0) {
      if (partGate) await gate();
      await breathe();
      if (edit < newest && (!streaming || performance.now() - started > ABANDON_MS)) return post({ type: 'superseded', edit });
    }
  } while (left > 0);
  if (plan.zones) setTimeout(() => zones(edit), ZONES_AFTER_MS);
}

/** Measures the zones of edit `edit` while it is the newest and no run is under way. */
async function zones(edit) {
  while (edit === newest && !busy) {
    const measured = lab.zones(PART_MS);
    if (!measured) return;
    if (measured.length) post({ type: 'zones', edit, zones: measured });
    await breathe();
  }
}

function exportText({ id, format, scenario }) {
  try {
    post({ type: 'export', id, text: format === 'csv' ? simulateCsv(scenario) : simulateJson(scenario) });
  } catch (e) {
    post({ type: 'export', id, error: described(e) });
  }
}

let busy = false;
const later = (job) => {
  queue = queue.then(() => ready).then(async () => {
    busy = true;
    try { await job(); } finally { busy = false; }
  });
};

self.onmessage = ({ data }) => {
  switch (data.type) {
    case 'init':
      ready = init({ module_or_path: data.module }).then((exports) => {
        memory = exports.memory;
        lab = new Lab();
        post({ type: 'ready' });
      });
      break;
    case 'run':
      if (data.edit >= newest) streaming = Boolean(data.streaming);
      newest = Math.max(newest, data.edit);
      later(() => run(data));
      break;
    case 'gate':
      tokens = data.on ? 0 : Infinity;
      partGate = data.on === 'parts';
      wake?.();
      break;
    case 'release':
      tokens += data.n;
      wake?.();
      break;
    case 'busy': {
      // As a long run's last part would: the messages posted meanwhile wait for it.
      const until = performance.now() + data.ms;
      while (performance.now() < until);
      break;
    }
    case 'export':
      later(() => exportText(data));
      break;
    case 'memory':
      ready.then(() => post({ type: 'memory', id: data.id, bytes: memory.buffer.byteLength }));
      break;
    default:
      break;
  }
};
