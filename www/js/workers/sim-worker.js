// The simulation worker of one <pathmanifold-lab>: it holds one stateful `Lab` (wasm,
// web/src/lab.rs) for the element's scenario and reuses it for every edit, as
// wasm-bindgen's wasm-in-web-worker example holds one object per worker.
//
// Protocol (www/js/lab/sim-client.js is the other side; docs/scenario.md, *The page*):
//   in:  { type: 'init', module }                      the compiled wasm module
//        { type: 'run', edit, scenario, scenes, limit } simulate edit number `edit`
//        { type: 'gate', on } / { type: 'release', n } test gate: hold each run until released
//        { type: 'export', id, format, scenario }      the CLI's JSON or CSV of a scenario
//   out: { type: 'runs', edit, plan?, entries, done }  a part of the runs (plan with the first)
//        { type: 'failed', edit, error }               the document was rejected ({ field, message, kind })
//        { type: 'superseded', edit }                  dropped unstarted or between parts for a newer edit
//        { type: 'zones', edit, zones }                measured zones, [[index, zone], ...]
//        { type: 'export', id, text } | { type: 'export', id, error }
// Runs are handled one at a time, in order. Every edit is posted as it happens; a run whose
// edit is older than the newest one heard of is dropped before it starts or between its
// parts, so the worker only computes the latest.

import init, { Lab, simulateCsv, simulateJson } from '../../pkg/pathmanifold_web.js';

/** Time budget of one part of a simulation (ms): the first part is shorter, to show something soon. */
const FIRST_PART_MS = 20;
const PART_MS = 40;

let ready = null;
let lab = null;
let newest = 0;
let queue = Promise.resolve();
let tokens = Infinity;
let wake = null;

const post = (message) => self.postMessage(message);
/** An error as { field, message, kind }, the message without core's `field: ` prefix. */
function described(e) {
  const field = e?.field ?? '';
  const text = e?.message ?? String(e);
  return { field, message: field && text.startsWith(`${field}: `) ? text.slice(field.length + 2) : text, kind: e?.kind ?? 'internal' };
}
/** Lets the messages that arrived meanwhile (a newer edit) be handled. */
const breathe = () => new Promise((ok) => {
  const channel = new MessageChannel();
  channel.port1.onmessage = () => ok();
  channel.port2.postMessage(0);
});
/** The test gate: waits until a release lets this run through. */
async function gate() {
  while (tokens <= 0) await new Promise((ok) => { wake = ok; });
  tokens -= 1;
}

async function run({ edit, scenario, scenes, limit }) {
  await gate();
  if (edit < newest) return post({ type: 'superseded', edit });
  let plan;
  try {
    plan = JSON.parse(lab.load(scenario, limit, scenes));
  } catch (e) {
    return post({ type: 'failed', edit, error: described(e) });
  }
  let left = plan.runs;
  let first = true;
  do {
    let entries;
    try {
      entries = lab.advance(first ? FIRST_PART_MS : PART_MS);
    } catch (e) {
      return post({ type: 'failed', edit, error: described(e) });
    }
    left -= entries.length;
    post({ type: 'runs', edit, plan: first ? plan : undefined, entries, done: left <= 0 });
    first = false;
    if (left > 0) {
      await breathe();
      if (edit < newest) return post({ type: 'superseded', edit });
    }
  } while (left > 0);
  for (;;) {
    await breathe();
    if (edit < newest) return;
    const zones = lab.zones(PART_MS);
    if (!zones) return;
    if (zones.length) post({ type: 'zones', edit, zones });
  }
}

function exportText({ id, format, scenario }) {
  try {
    post({ type: 'export', id, text: format === 'csv' ? simulateCsv(scenario) : simulateJson(scenario) });
  } catch (e) {
    post({ type: 'export', id, error: described(e) });
  }
}

const later = (job) => { queue = queue.then(() => ready).then(job); };

self.onmessage = ({ data }) => {
  switch (data.type) {
    case 'init':
      ready = init({ module_or_path: data.module }).then(() => { lab = new Lab(); });
      break;
    case 'run':
      newest = Math.max(newest, data.edit);
      later(() => run(data));
      break;
    case 'gate':
      tokens = data.on ? 0 : Infinity;
      wake?.();
      break;
    case 'release':
      tokens += data.n;
      wake?.();
      break;
    case 'export':
      later(() => exportText(data));
      break;
    default:
      break;
  }
};
