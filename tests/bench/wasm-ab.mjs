// A/B harness: times the benchmark workloads of two wasm bench packages side by side in one
// Node process, interleaved (A then B, then B then A, ...), so that the machine's drift over
// a run, which on this project's shared 2-core machine reaches ±30 %, falls on both alike.
// It is how a change's cost in wasm is told from noise: a native instruction count can miss
// it (2026-12-21: a change with 0.1 % fewer instructions natively ran Fig. 5 RK4 4-7 %
// slower in wasm, in every round).
//
// Build each package from its checkout (the web crate's `bench` feature):
//   wasm-pack build web --release --target web --out-dir /tmp/a --no-pack -- --features bench
// then: node tests/bench/wasm-ab.mjs /tmp/a /tmp/b [--rounds N] [--only fig5,fig5_page]
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { performance } from 'node:perf_hooks';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : args.splice(i, 2)[1];
};
const rounds = Number(option('--rounds', '3'));
// The workloads of web/src/bench.rs but the two basin maps (seconds each; pass --only to add them).
const names = option('--only', 'fig5,fig5_page,fig5_bare,fig5_adaptive_page,fig5_adaptive_bare,fig6_page,fig6_adaptive_page,floor,floor_b').split(',');
if (args.length !== 2 || !Number.isInteger(rounds) || rounds < 1) {
  console.error('usage: node tests/bench/wasm-ab.mjs DIR_A DIR_B [--rounds N] [--only name,name]');
  process.exit(2);
}

const load = async (dir) => {
  const m = await import(pathToFileURL(resolve(dir, 'pathmanifold_web.js')).href);
  await m.default({ module_or_path: readFileSync(resolve(dir, 'pathmanifold_web_bg.wasm')) });
  if (typeof m.benchRun !== 'function') throw new Error(`${dir}: not a bench package (build it with --features bench)`);
  return m;
};
const pkg = { A: await load(args[0]), B: await load(args[1]) };

const best = (f, n) => {
  let top = Infinity;
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    f();
    top = Math.min(top, performance.now() - t0);
  }
  return top;
};

const times = Object.fromEntries(names.map((n) => [n, { A: [], B: [] }]));
for (let round = 0; round < rounds; round++) {
  for (const name of names) {
    for (const side of round % 2 ? ['B', 'A'] : ['A', 'B']) times[name][side].push(best(() => pkg[side].benchRun(name), 5));
  }
}

console.log(`A = ${args[0]}, B = ${args[1]}; best of 5 per round, ${rounds} rounds, alternating which goes first`);
console.log('workload                    A [ms]     B [ms]    B / A   rounds (A | B)');
for (const name of names) {
  const { A, B } = times[name];
  const [a, b] = [Math.min(...A), Math.min(...B)];
  const each = (xs) => xs.map((x) => x.toFixed(2)).join(' ');
  console.log(`${name.padEnd(24)} ${a.toFixed(2).padStart(9)} ${b.toFixed(2).padStart(10)} ${(b / a).toFixed(3).padStart(8)}   ${each(A)} | ${each(B)}`);
}
