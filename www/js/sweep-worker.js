// Computes a basin map row by row off the UI thread; each row is posted as it is done,
// and the page cancels by terminating the worker.

import init, { sweepGrid } from '../pkg/pathmanifold_web.js';

const ready = init();

// Test hook (see __PATHMANIFOLD_TEST__ in main.js): a job sent with `gate` computes row j only
// once { release: n } messages have let more than j rows through.
let allowed = Infinity, wake = null;
const turn = async (j) => { while (j >= allowed) await new Promise((ok) => { wake = ok; }); };

self.onmessage = async ({ data }) => {
  if (data.release) { allowed += data.release; wake?.(); return; }
  if (data.gate) allowed = 0;
  await ready;
  const { scenario, controller, x0, y0, step, nx, ny, heading } = data;
  try {
    for (let j = 0; j < ny; j++) {
      await turn(j);
      const { codes } = sweepGrid(scenario, controller, x0, y0 + j * step, step, nx, 1, heading);
      self.postMessage({ j, codes }, [codes.buffer]);
    }
  } catch (e) {
    self.postMessage({ error: e.message });
  }
};
