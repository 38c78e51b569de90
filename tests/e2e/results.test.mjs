// The merging of the simulation worker's answers (www/js/lab/results.js), in Node: answers
// for older edits than the one shown are dropped, a partial plan keeps the other starts'
// runs, a full one replaces them all.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { mergeRuns, planMessages } from '../../www/js/lab/results.js';

const plan = (over = {}) => ({
  full: true, total: 3, shown: 3, runs: 3, groups: [{ label: 'kim_minor', controller: 'kim_minor' }], starts: [], rejected: [],
  settings: {}, reference: { x: 0, y: 0, heading: 0 }, radius: 1 / 3, zones: true, ...over,
});
const run = (name) => ({ summary: { name }, legs: [], samples: {} });

describe('merging the simulation\'s answers', () => {
  it('a full plan replaces every run; parts fill them in', () => {
    let r = mergeRuns(null, { edit: 1, plan: plan(), entries: [[0, [run('a0')]]], done: false }, { doc: 1 });
    assert.deepEqual(r.groups[0].runs.map((x) => x?.summary.name ?? null), ['a0', null, null]);
    assert.equal(r.complete, false);
    r = mergeRuns(r, { edit: 1, entries: [[1, [run('a1')]], [2, [run('a2')]]], done: true });
    assert.deepEqual(r.groups[0].runs.map((x) => x.summary.name), ['a0', 'a1', 'a2']);
    assert.equal(r.complete, true);
    assert.deepEqual(r.doc, { doc: 1 });
  });

  it('a partial plan keeps the runs of the starts it does not re-run', () => {
    let r = mergeRuns(null, { edit: 1, plan: plan(), entries: [[0, [run('a0')]], [1, [run('a1')]], [2, [run('a2')]]], done: true }, 'A');
    r = mergeRuns(r, { edit: 2, plan: plan({ full: false, runs: 1 }), entries: [[1, [run('b1')]]], done: true }, 'B');
    assert.deepEqual(r.groups[0].runs.map((x) => x.summary.name), ['a0', 'b1', 'a2']);
    assert.equal(r.edit, 2);
    assert.equal(r.doc, 'B');
  });

  it('an answer for an older edit than the one shown is dropped', () => {
    const shown = mergeRuns(null, { edit: 5, plan: plan(), entries: [[0, [run('new')]]], done: true }, 'newer');
    const stale = { edit: 4, plan: plan(), entries: [[0, [run('old')]]], done: true };
    assert.equal(mergeRuns(shown, stale, 'older'), shown, 'the same results, untouched');
    assert.equal(mergeRuns(shown, { edit: 3, entries: [[1, [run('old')]]], done: true }), shown, 'a part of an older edit too');
  });

  it('a rejected start has no run and is named', () => {
    const p = plan({ rejected: [{ index: 1, field: 'starts[1].x', message: 'the start is at the reference point' }], runs: 2 });
    const r = mergeRuns(null, { edit: 1, plan: p, entries: [[0, [run('a0')]], [2, [run('a2')]]], done: true }, 'A');
    assert.equal(r.groups[0].runs[1], null);
    assert.equal(planMessages(p), 'dropped starts[1].x: the start is at the reference point');
  });
});
