// The simulation worker's answers merged into an element's results, as pure functions.
//
// results = { edit, doc, plan, groups: [{ label, name, controller, runs: (Run | null)[] }], complete }
//   edit      the edit the newest merged answer is for (answers for older edits are stale)
//   doc       that edit's document (it compiled)
//   plan      the worker's plan for it (web/src/lab.rs, `Lab.load`)
//   groups    one per controller (`label` as the document has it, `name` as a reader knows
//             it: 'kim_minor' -> 'Kim & Minor 2008'); runs[i] is start i's run, null while it is still to come
//             (or for a rejected start)
//   complete  every run of the edit has arrived

import { controllerName } from './lessons.js';

/** `results` with the 'runs' answer `m` (for document `doc`) merged in; `results` itself when stale. */
export function mergeRuns(results, m, doc) {
  if (results && m.edit < results.edit) return results;
  let groups;
  if (m.plan) {
    const fresh = !results || m.plan.full;
    groups = m.plan.groups.map((g, k) => {
      const runs = fresh ? [] : (results.groups[k]?.runs ?? []).slice(0, m.plan.shown);
      while (runs.length < m.plan.shown) runs.push(null);
      return { label: g.label, name: controllerName(g.label), controller: g.controller, runs };
    });
    for (const r of m.plan.rejected) groups.forEach((g) => { g.runs[r.index] = null; });
  } else {
    groups = results.groups.map((g) => ({ ...g, runs: g.runs.slice() }));
  }
  for (const [index, runs] of m.entries) {
    runs.forEach((run, k) => { groups[k].runs[index] = run.error ? null : run; });
  }
  return { edit: m.edit, doc: m.plan ? doc : results.doc, plan: m.plan ?? results.plan, groups, complete: m.done };
}

/** The message naming a plan's rejected starts ('' when there is none). */
export function planMessages(plan) {
  return plan.rejected.map((r) => `dropped ${r.field}: ${r.message}`).join('; ');
}

/** The summaries a `run` event carries: one per start, null for a start without a run. */
export function summaries(results) {
  return results.groups[0].runs.map((r) => (r ? r.summary : null));
}
