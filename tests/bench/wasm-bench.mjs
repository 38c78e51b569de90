// Node harness: times the shared benchmark workloads in the wasm build (target/bench-pkg, built by
// `./dev bench` with the web crate's `bench` feature) and, when given the native figures on stdin (`pathmanifold bench`), prints
// the wasm/native ratio. Usage: node tests/bench/wasm-bench.mjs [--quick]
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import init, { benchRun, simulate } from '../../target/bench-pkg/pathmanifold_web.js';

const quick = process.argv.includes('--quick');
await init({ module_or_path: readFileSync(new URL('../../target/bench-pkg/pathmanifold_web_bg.wasm', import.meta.url)) });

const best = (f, n) => {
  let top = { ms: Infinity, steps: 0 };
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    const steps = f();
    const ms = performance.now() - t0;
    if (ms < top.ms) top = { ms, steps };
  }
  return top;
};

const repeat = quick ? 1 : 5;
const rows = [
  ['fig5 dt=1ms', best(() => benchRun('fig5'), repeat)],
  ['fig5 dt=10ms (page)', best(() => benchRun('fig5_page'), repeat)],
  ['fig5 dt=10ms unrecorded', best(() => benchRun('fig5_bare'), repeat)],
  ['fig5 adaptive 1e-8 (page)', best(() => benchRun('fig5_adaptive_page'), repeat)],
  ['fig5 adaptive 1e-8 unrec.', best(() => benchRun('fig5_adaptive_bare'), repeat)],
  ['fig6 dt=10ms (page)', best(() => benchRun('fig6_page'), repeat)],
  ['fig6 adaptive 1e-8 (page)', best(() => benchRun('fig6_adaptive_page'), repeat)],
  ['basin map 64x64 dt=10ms', best(() => benchRun('sweep'), quick ? 1 : 2)],
  ['basin map 64x64 adaptive 1e-8', best(() => benchRun('sweep_adaptive'), quick ? 1 : 2)],
  ['floor A: 24 libm calls/step', best(() => benchRun('floor'), repeat)],
  ["floor B: the step's own", best(() => benchRun('floor_b'), repeat)],
];
// What the page does on a re-simulation: the JS API with its conversions (Float64Arrays).
const page = JSON.parse(readFileSync(new URL('../../examples/fig5.json', import.meta.url), 'utf8'));
page.sim = { dt: 0.01, duration: 120, record_every: 2, zones: false, integrator: 'rk4' };
page.task = { type: 'posture', intermediate_goals: false };
rows.push(['page re-sim fig5 dt=10ms (JS API)', best(() => simulate(page).runs.reduce((n, r) => n + r.summary.substeps, 0), repeat)]);

let native = {};
if (!process.stdin.isTTY) {
  // Read to the end as it arrives: with `pathmanifold bench | node ...` the native figures
  // may still be coming (readFileSync(0) on a pipe that is not ready fails with EAGAIN).
  let text = '';
  for await (const chunk of process.stdin) text += chunk;
  for (const line of text.split('\n')) {
    const m = /^(.*?)\s{2,}([\d.]+)\s+(\d+)\s+(\d+)$/.exec(line.trim());
    if (m) native[m[1].trim()] = Number(m[4]);
  }
}
console.log('benchmark (wasm, Node)               time [ms]   steps      steps/s   wasm/native');
for (const [name, { ms, steps }] of rows) {
  const rate = steps / (ms / 1000);
  const ratio = native[name] ? (rate / native[name]).toFixed(2) : '';
  console.log(`${name.padEnd(36)} ${ms.toFixed(2).padStart(9)} ${String(steps).padStart(8)} ${rate.toFixed(0).padStart(12)}   ${ratio}`);
}
