// The test hook (used by tests/e2e only; docs/scenario.md, *The page*). A test that must
// catch a computation in progress opens the page with an init script setting
// `window.__PATHMANIFOLD_TEST__ = { gate: true }`. Every element's map workers (basin map,
// zone overlay) then compute a row only when the test lets it through:
//
//   __PATHMANIFOLD_TEST__.release(kind, n, which)  lets n more rows of `kind` ('basin' or
//       'zones') through, or n more runs of the simulation worker ('sim'); `which` is the
//       element's index in document order (default: every element). Returns false when no
//       such computation is running.
//   __PATHMANIFOLD_TEST__.hold('sim', on, which)    holds (or frees) every run of the
//       simulation worker until released (a released run still gives way to an edit
//       posted before it starts, and its release is then used up); `on` = 'parts' holds
//       each later part of a run too, until released (a run then gives way to an edit
//       posted before its next part).
//   __PATHMANIFOLD_TEST__.busy('sim', ms, which)    keeps the simulation worker busy for
//       `ms` in one task, as a long run would: what is posted meanwhile waits for it.
//
// The hook finds the elements in the document; it keeps no state of its own. Without the
// object nothing changes.

const hook = () => globalThis.__PATHMANIFOLD_TEST__;

/** True when the maps of an element created now start gated. */
export const gatedAtStart = () => Boolean(hook()?.gate);

/** Installs `release`, `hold` and `busy` on the hook object (once), reaching every
 *  element's `testRelease(kind, n)`, `testHold(kind, on)` and `testBusy(kind, ms)`. */
export function install() {
  const h = hook();
  if (!h) return;
  const labs = () => [...document.querySelectorAll('pathmanifold-lab')];
  const pick = (which) => (which === undefined ? labs() : [labs()[which]].filter(Boolean));
  h.release ??= (kind, n = 1, which) => pick(which).map((l) => l.testRelease(kind, n)).some(Boolean);
  h.hold ??= (kind, on = true, which) => pick(which).map((l) => l.testHold(kind, on)).some(Boolean);
  h.busy ??= (kind, ms, which) => pick(which).map((l) => l.testBusy(kind, ms)).some(Boolean);
}
