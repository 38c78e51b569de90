// Computes the Zone 1/2/3 overlay off the UI thread and posts each row as it is done.
// Rows are computed from the goal's axis outwards; when the goal faces along +x or -x
// the map is symmetric about that axis, so each mirrored row is reused.

import init, { zoneGrid } from '../pkg/pathmanifold_web.js';

const ready = init();

// Test hook (see __PATHMANIFOLD_TEST__ in main.js): a job sent with `gate` computes its k-th
// row only once { release: n } messages have let more than k rows through.
let allowed = Infinity, wake = null;
const turn = async (k) => { while (k >= allowed) await new Promise((ok) => { wake = ok; }); };

self.onmessage = async ({ data }) => {
  if (data.release) { allowed += data.release; wake?.(); return; }
  if (data.gate) allowed = 0;
  await ready;
  const { scenario, x0, y0, step, nx, ny, headings, mirror } = data;
  const mid = (ny - 1) / 2;
  const order = [...Array(ny).keys()].sort((a, b) => Math.abs(a - mid) - Math.abs(b - mid));
  const done = new Map();
  try {
    for (const j of order) {
      await turn(done.size);
      const twin = ny - 1 - j;
      const row = mirror && done.has(twin) ? done.get(twin).slice() : zoneGrid(scenario, x0, y0 + j * step, step, nx, 1, headings);
      done.set(j, row);
      self.postMessage({ j, row, count: done.size });
    }
  } catch (e) {
    self.postMessage({ error: e.message });
  }
};
