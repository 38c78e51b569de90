// A map worker: it holds one `MapJob` (wasm, web/src/jobs.rs), the scenario parsed and
// compiled once, and answers the rows the element asks for with their pictures. It is kept
// from map to map (instantiated once), each map's job replacing the last.
//
// Protocol (www/js/lab/map-pool.js is the other side):
//   in:  { type: 'init', module }    instantiate the wasm module (once)
//        { type: 'job', job: { scenario, zones, controller, x0, y0, step, nx, ny, value, palette, cell } }
//                                   build the map's MapJob (the last one freed)
//        { type: 'rows', j }        compute job j (a basin row, or a zone row and its mirror twin)
//   out: { type: 'job' }            the job is built
//        { type: 'rows', j, image, hatched } ImageData of the rows filled (and, for zones,
//                                  hatched), row j at the bottom (the twin row on top)
//        { type: 'failed', error }  { field, message, kind }

import init, { MapJob } from '../../pkg/pathmanifold_web.js';

let job = null;
let j = null;
let queue = Promise.resolve();

/** An error as { field, message, kind }, the message without core's `field: ` prefix. */
function described(e) {
  const field = e?.field ?? '';
  const text = e?.message ?? String(e);
  return { field, message: field && text.startsWith(`${field}: `) ? text.slice(field.length + 2) : text, kind: e?.kind ?? 'internal' };
}

self.onmessage = ({ data }) => {
  if (data.type === 'init') {
    queue = init({ module_or_path: data.module }).catch((e) => self.postMessage({ type: 'failed', error: described(e) }));
  } else if (data.type === 'job') {
    queue = queue.then(() => {
      try {
        job?.free();
        job = null;
        j = data.job;
        job = new MapJob(j.scenario, j.zones, j.controller, j.x0, j.y0, j.step, j.nx, j.ny, j.value, j.palette, j.cell);
        self.postMessage({ type: 'job' });
      } catch (e) {
        self.postMessage({ type: 'failed', error: described(e) });
      }
    });
  } else if (data.type === 'rows') {
    queue = queue.then(() => {
      if (!job) return;
      try {
        const image = job.rows(data.j);
        const hatched = j.zones ? job.hatched() : null;
        self.postMessage({ type: 'rows', j: data.j, image, hatched }, [image.data.buffer, ...(hatched ? [hatched.data.buffer] : [])]);
      } catch (e) {
        self.postMessage({ type: 'failed', error: described(e) });
      }
    });
  }
};
