// Node harness: times the shared benchmark workloads (`pathmanifold::bench::WORKLOADS`) in the
// wasm build (target/bench-pkg, built by `./dev bench` with the web crate's `bench` feature)
// and, given the CLI (`--native target/release/pathmanifold`), natively too, side by side:
// for each workload the native run (`pathmanifold bench --only ID`, best of its repeats) and
// the wasm run (best of as many) alternate for `--rounds` rounds, the one that goes first
// alternating too, and each side keeps its best. The machine's speed drifts by ±20 % over a
// run on this project's shared 2-core machine; measured minutes apart, a workload's two
// sides fell on different speeds of it.
//
// Usage: node tests/bench/wasm-bench.mjs [--native path/to/pathmanifold] [--rounds N] [--quick]
//        [--only id,id]
import { readFileSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { performance } from 'node:perf_hooks';
import init, { benchRun, benchWorkloads, simulate } from '../../target/bench-pkg/pathmanifold_web.js';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : args[i + 1];
};
const quick = args.includes('--quick');
const cli = option('--native', null);
const rounds = Number(option('--rounds', quick ? '1' : '3'));
await init({ module_or_path: readFileSync(new URL('../../target/bench-pkg/pathmanifold_web_bg.wasm', import.meta.url)) });
const only = option('--only', null)?.split(',');
const workloads = benchWorkloads().filter((w) => !only || only.includes(w.id));

/** The best of `n` timed calls of `f` (which returns its steps): { ms, steps }. */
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

/** The CLI's best of workload `w`'s repeats: { ms, steps }. */
const native = (w) => {
  const out = spawnSync(cli, ['bench', '--only', w.id, ...(quick ? ['--quick'] : [])], { encoding: 'utf8' });
  if (out.status !== 0) throw new Error(`${cli} bench --only ${w.id}: ${out.stderr}`);
  const m = new RegExp(`^${w.label.replace(/[()]/g, '\\$&')}\\s+([\\d.]+)\\s+(\\d+)`, 'm').exec(out.stdout);
  if (!m) throw new Error(`no row "${w.label}" in: ${out.stdout}`);
  return { ms: Number(m[1]), steps: Number(m[2]) };
};

// V8 first runs wasm in its baseline compiler and optimizes hot code in background threads:
// every workload is run before any is timed (the maps once, the rest twice), and the
// background compiles (which would take a core from a native run) are given a moment.
for (const w of workloads) for (let i = 0; i < (w.id.startsWith('sweep') ? 1 : 2); i++) benchRun(w.id);
await new Promise((ok) => setTimeout(ok, 1000));

const rows = [];
for (const w of workloads) {
  const sides = { wasm: { ms: Infinity }, native: { ms: Infinity } };
  const run = { wasm: () => best(() => benchRun(w.id), quick ? 1 : w.repeat), native: () => native(w) };
  for (let r = 0; r < rounds; r++) {
    const order = cli ? (r % 2 ? ['native', 'wasm'] : ['wasm', 'native']) : ['wasm'];
    for (const side of order) {
      const t = run[side]();
      if (t.ms < sides[side].ms) sides[side] = t;
    }
  }
  rows.push([w.label, sides.wasm, cli ? sides.native : null]);
}
// What the page does on a re-simulation: the JS API with its conversions (Float64Arrays).
if (!only) {
  const page = JSON.parse(readFileSync(new URL('../../examples/fig5.json', import.meta.url), 'utf8'));
  page.sim = { dt: 0.01, duration: 120, record_every: 2, zones: false, integrator: 'rk4' };
  page.task = { type: 'posture', intermediate_goals: false };
  rows.push(['page re-sim fig5 dt=10ms (JS API)', best(() => simulate(page).runs.reduce((n, r) => n + r.summary.substeps, 0), quick ? 1 : 5), null]);
}

console.log(`benchmark                            ${cli ? 'native [ms]' : ''}  wasm [ms]    steps      wasm steps/s   wasm/native`);
for (const [label, wasm, nat] of rows) {
  const rate = wasm.steps / (wasm.ms / 1000);
  const ratio = nat ? (nat.ms / wasm.ms).toFixed(2) : '';
  const n = cli ? (nat ? nat.ms.toFixed(2) : '').padStart(11) : '';
  console.log(`${label.padEnd(36)} ${n} ${wasm.ms.toFixed(2).padStart(10)} ${String(wasm.steps).padStart(8)} ${rate.toFixed(0).padStart(16)}   ${ratio}`);
}
if (cli) console.log(`(each side the best of ${rounds} round${rounds === 1 ? '' : 's'}, native and wasm alternating; wasm/native = native time / wasm time)`);
