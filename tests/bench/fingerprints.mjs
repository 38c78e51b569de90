// Checks that the shipped page package (www/pkg, optimized by wasm-opt) computes every
// fingerprinted trajectory bit for bit as the native build (tests/fingerprints.json).
import { readFileSync } from 'node:fs';
import assert from 'node:assert/strict';
import init, { simulate } from '../../www/pkg/pathmanifold_web.js';

const file = (p) => readFileSync(new URL(p, import.meta.url), 'utf8');
await init({ module_or_path: readFileSync(new URL('../../www/pkg/pathmanifold_web_bg.wasm', import.meta.url)) });

// The same scenarios as tests/src/lib.rs (SCENARIOS), and the same cases (cases()): each
// with RK4 under its own name and, unless it names its integrator, with the adaptive
// integrator under `<name>_adaptive`.
const base = {
  fig5: file('../../examples/fig5.json'),
  fig6: file('../../examples/fig6.json'),
  path_following: file('../../examples/path-following.json'),
  waypoints: file('../../examples/waypoints.json'),
  intermediate_goals: file('../../examples/intermediate-goals.json'),
  compare: file('../../examples/compare.json'),
  kanayama: file('../../examples/kanayama.json'),
  digits: JSON.stringify({
    starts: [{ x: -1.8199673040271697, y: 0.9008966719419209, heading: -0.00010569866164366327 }],
    sim: { duration: 30 },
  }),
  first_order: JSON.stringify({
    starts: [{ e: 1.5, theta: 2.0, alpha: -1.0 }],
    actuator: { type: 'first_order', tau_v: 0.2, tau_omega: 0.05, v0: 0.1 },
    sim: { dt: 0.005 },
  }),
  firmware: JSON.stringify({
    limits: { v_max: 0.5, kappa_max: 3.0 },
    task: { type: 'posture', goal: { x: 0, y: 0, heading: 0 }, intermediate_goals: false },
    starts: [{ e: 2, theta: 3.141592653589793, alpha: 3.141592653589793 }],
    sim: { dt: 0.01, duration: 60, stop_distance: 0.001, record_every: 50, zones: false, integrator: 'rk4' },
  }),
};
const scenarios = {};
for (const [name, text] of Object.entries(base)) {
  const doc = JSON.parse(text);
  const sim = doc.sim ?? {};
  if (typeof sim.integrator === 'string') {
    scenarios[name] = doc;
  } else {
    scenarios[name] = { ...doc, sim: { ...sim, integrator: 'rk4' } };
    scenarios[`${name}_adaptive`] = { ...doc, sim: { ...sim, integrator: 'adaptive' } };
  }
}
const expected = JSON.parse(file('../fingerprints.json'));
assert.deepEqual(Object.keys(scenarios).sort(), Object.keys(expected).sort(), 'same scenario set as the native test');
let n = 0;
for (const [name, doc] of Object.entries(scenarios)) {
  const result = simulate(doc);
  const runs = (result.groups ?? [{ runs: result.runs }]).flatMap((g) => g.runs);
  assert.deepEqual(runs.map((r) => r.fingerprint), expected[name], `${name}: the page package differs from native`);
  n += runs.length;
}
console.log(`${n} passed, 0 failed: the page package's trajectories equal the native ones bit for bit`);
