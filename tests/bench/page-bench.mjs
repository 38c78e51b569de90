// Chromium harness: times re-simulations inside the page, as a user's edit triggers them,
// in headless Chromium (playwright-core, Debian's /usr/bin/chromium). Needs `./dev build`.
// Usage: node tests/bench/page-bench.mjs [--runs N]
//
// Reports the median and best of N (default 30) calls of the page's own wasm API on the
// page's own presets: all eight Fig. 5 robots at dt = 10 ms (a limit or gain edit
// re-simulates them all), one Fig. 5 robot (a drag re-simulates only it), and Fig. 6.
import { launchProfile, startServer, stopServer, READY_TIMEOUT } from '../e2e/helpers.mjs';

const arg = process.argv.indexOf('--runs');
const runs = arg > 0 ? Number(process.argv[arg + 1]) : 30;
if (!(Number.isInteger(runs) && runs > 0)) {
  console.error('page-bench: --runs takes a positive integer');
  process.exit(2);
}

const { server, base } = await startServer();
const profile = await launchProfile();
try {
  const page = await profile.context.newPage();
  await page.goto(base);
  await page.waitForSelector('body[data-ready="true"]', { timeout: READY_TIMEOUT });
  const rows = await page.evaluate(async (n) => {
    // The same module instances the page uses (already initialized by it).
    const pm = await import('./pkg/pathmanifold_web.js');
    const { PRESETS } = await import('./js/scenario.js');
    const asPage = (doc) => ({ ...doc, sim: { ...doc.sim, zones: false } }); // main.js simulate()
    const time = (doc) => {
      const ms = [];
      let steps = 0;
      for (let i = 0; i < n; i++) {
        const t0 = performance.now();
        const result = pm.simulate(doc);
        ms.push(performance.now() - t0);
        steps = result.runs.reduce((s, r) => s + (r.summary?.substeps ?? 0), 0);
      }
      ms.sort((a, b) => a - b);
      return { median: ms[Math.floor(n / 2)], best: ms[0], steps };
    };
    const fig5 = asPage(PRESETS.fig5);
    return [
      ['Fig. 5, 8 robots, dt = 10 ms', time(fig5)],
      ['Fig. 5, one robot (theta(0) = pi)', time({ ...fig5, starts: [fig5.starts[7]] })],
      ['Fig. 6, 3 robots, dt = 10 ms', time(asPage(PRESETS.fig6))],
    ];
  }, runs);
  const version = profile.context.browser()?.version() ?? 'Chromium';
  console.log(`re-simulation in the page (${version}, headless), ${runs} runs each`);
  console.log('workload                              median [ms]  best [ms]   RK4 steps');
  for (const [name, { median, best, steps }] of rows) {
    console.log(`${name.padEnd(38)}${median.toFixed(2).padStart(11)}${best.toFixed(2).padStart(11)}${String(steps).padStart(12)}`);
  }
} finally {
  await profile.close();
  await stopServer(server);
}
