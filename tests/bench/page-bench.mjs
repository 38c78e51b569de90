// Chromium harness: the lab page as a user drives it, in headless Chromium (playwright-core,
// Debian's /usr/bin/chromium), from real pointer and keyboard events. Needs `./dev build`.
// Usage: node tests/bench/page-bench.mjs [--quick] [--drag-ms N] [--drags N]
//        [--only drag|resim|hostile|maps|memory] (one section) [--preset NAME] (one preset's drags)
//
// Reports (issue 11's targets in brackets):
//   - dragging a start, a heading, the goal or the path's start in every preset: updates per
//     second (answers of the simulation drawn while the pointer moves) [>= 55], the longest
//     gap between animation frames [<= 50 ms], and the time from pointer release to the
//     final state drawn [<= 50 ms];
//   - a full re-simulation of every preset: the page's worker's time [<= 8 ms], and from the
//     edit to the answer and to the frame that draws it (medians);
//   - hostile values typed into the panel (v_max = 1e6, ...): time to an answer and the
//     longest frame gap meanwhile [<= 1 s, <= 100 ms];
//   - the basin map 64 x 64 [<= 1 s] and the zone overlay [<= 0.5 s] on every worker;
//   - memory: the JS heap and the wasm memories after 10, 100 and 500 drags [within 10 %].
// Timings are wall-clock measurements of one run on this machine; they are not tests.
import { launchProfile, startServer, stopServer, READY_TIMEOUT } from '../e2e/helpers.mjs';

const args = process.argv.slice(2);
const quick = args.includes('--quick');
const opt = (name, dflt) => { const i = args.indexOf(name); return i >= 0 ? Number(args[i + 1]) : dflt; };
const DRAG_MS = opt('--drag-ms', quick ? 800 : 2000);
const DRAGS = opt('--drags', quick ? 60 : 500);
const only = args.includes('--only') ? args[args.indexOf('--only') + 1] : null;
const section = (name) => only === null || only === name;
const onlyPreset = args.includes('--preset') ? args[args.indexOf('--preset') + 1] : null;

const { server, base } = await startServer();
const profile = await launchProfile({ width: 1280, height: 800 });
const page = await profile.context.newPage();
const cdp = await profile.context.newCDPSession(page);
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

/** In the page: records frame times, run events (with their edit) and pointer releases. */
function recorder() {
  const lab = document.querySelector('pathmanifold-lab');
  const rec = { frames: [], runs: [], ups: [], changes: [] };
  window.__rec = rec;
  const frame = (t) => { rec.frames.push(t); requestAnimationFrame(frame); };
  requestAnimationFrame(frame);
  lab.addEventListener('run', (ev) => rec.runs.push({ t: performance.now(), edit: ev.detail.edit, ms: ev.detail.ms, doc: JSON.stringify(ev.detail.scenario) }));
  lab.addEventListener('pointerup', () => rec.ups.push(performance.now()), true);
  // A field's edit is applied on its change event (which does not leave the shadow root).
  lab.shadowRoot.addEventListener('change', () => rec.changes.push(performance.now()), true);
}

const lab = () => page.locator('pathmanifold-lab');
const settled = () => page.waitForFunction(() => {
  const r = document.querySelector('pathmanifold-lab').shadowRoot;
  return !('pending' in r.querySelector('[data-testid="share-link"]').dataset) && !r.querySelector('[data-handle].dragging');
}, null, { timeout: 60_000 });

async function selectPreset(name) {
  await lab().locator('[data-testid="preset"]').selectOption(name);
  await settled();
}

/** A mouse event sent as a device does: at its own pace, not waiting for the page to handle it. */
const mouse = (type, x, y, buttons = 1) => cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', buttons, clickCount: 1 });

/** Drags handle `name` round a small circle for `ms`, a pointer move every 1/60 s; returns the drag's figures. */
async function drag(name, ms = DRAG_MS) {
  const h = lab().locator(`[data-handle="${name}"]`);
  const box = await h.boundingBox();
  const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.evaluate(() => { const r = window.__rec; r.frames.length = 0; r.runs.length = 0; r.ups.length = 0; });
  await mouse('mouseMoved', c.x, c.y, 0);
  await mouse('mousePressed', c.x, c.y);
  const start = await page.evaluate(() => performance.now());
  const sent = [];
  const t0 = Date.now();
  let at = c;
  for (let k = 1; Date.now() - t0 < ms; k++) {
    const a = (2 * Math.PI * (Date.now() - t0)) / 1000;
    at = { x: c.x + 25 * Math.sin(a), y: c.y + 25 * (1 - Math.cos(a)) };
    sent.push(mouse('mouseMoved', at.x, at.y));
    const wait = t0 + (k * 1000) / 60 - Date.now();
    if (wait > 0) await sleep(wait);
  }
  await Promise.all(sent);
  await mouse('mouseReleased', at.x, at.y, 0);
  await settled();
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  return page.evaluate(({ start }) => {
    const r = window.__rec;
    const up = r.ups.at(-1);
    const during = r.runs.filter((x) => x.t >= start && x.t < up);
    const frames = r.frames.filter((t) => t >= start);
    const gaps = frames.slice(1).map((t, i) => t - frames[i]);
    const final = r.runs.at(-1);
    // The final state is drawn in the first frame after its answer.
    const drawn = r.frames.find((t) => t >= final.t) ?? final.t;
    return {
      updates: during.length / ((up - start) / 1000),
      gap: Math.max(...gaps),
      final: drawn - up,
    };
  }, { start });
}

const PRESETS = [
  ['fig5', ['robot-0-position', 'robot-0-heading', 'goal-position']],
  ['fig6', ['robot-0-position', 'robot-0-heading', 'goal-position']],
  ['path', ['robot-0-position', 'robot-0-heading', 'goal-position']],
  ['waypoints', ['robot-0-position', 'robot-0-heading', 'path-0']],
  ['zones', ['robot-0-position', 'robot-0-heading', 'goal-position']],
  ['compare', ['robot-0-position', 'robot-0-heading', 'goal-position']],
];

try {
  await page.goto(base);
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: READY_TIMEOUT });
  await page.evaluate(recorder);
  const version = profile.context.browser()?.version() ?? 'Chromium';
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  console.log(`the lab page in headless Chromium ${version}, ${cores} cores${quick ? ' (quick)' : ''}`);

  if (section('drag')) {
    console.log(`\ndragging (${DRAG_MS} ms of pointer moves at 60 Hz each)`);
    console.log('preset     handle              updates/s  max frame gap [ms]  final after release [ms]');
    for (const [preset, handles] of PRESETS) {
      if (onlyPreset && preset !== onlyPreset) continue;
      await selectPreset(preset);
      for (const name of handles) {
        const r = await drag(name);
        console.log(`${preset.padEnd(11)}${name.padEnd(20)}${r.updates.toFixed(1).padStart(9)}${r.gap.toFixed(1).padStart(20)}${r.final.toFixed(1).padStart(26)}`);
        await selectPreset(preset); // back to the preset's own poses
      }
    }

  }
  if (section('resim')) {
    console.log('\nfull re-simulation (v_max edited between 0.5 and 0.45 m/s, median of 7): the page\'s worker simulating [<= 8 ms]; from the field\'s change event to the answer, and to the frame that draws it');
    for (const [preset] of PRESETS) {
      await selectPreset(preset);
      const work = [];
      const answer = [];
      const drawn = [];
      for (let i = 0; i < 7; i++) {
        const input = lab().locator('input[name="limits.v_max"]');
        const t = await page.evaluate(() => performance.now());
        await input.fill(i % 2 ? '0.5' : '0.45');
        await input.press('Tab');
        await page.waitForFunction((t) => window.__rec.runs.some((r) => r.t > t), t, { timeout: 60_000 });
        await settled();
        await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
        const r = await page.evaluate((t) => {
          const rec = window.__rec;
          const t0 = rec.changes.find((c) => c > t);
          const run = rec.runs.find((x) => x.t > t0);
          return { work: run.ms, answer: run.t - t0, drawn: rec.frames.find((f) => f >= run.t) - t0 };
        }, t);
        work.push(r.work);
        answer.push(r.answer);
        drawn.push(r.drawn);
      }
      console.log(`${preset.padEnd(11)} simulated ${median(work).toFixed(1).padStart(5)} ms, answer ${median(answer).toFixed(1).padStart(5)} ms, drawn ${median(drawn).toFixed(1).padStart(5)} ms`);
    }

  }
  if (section('hostile')) {
    console.log('\nhostile values typed into the panel: answer, longest frame gap meanwhile');
    const fig5 = [['limits.v_max', '1e6'], ['limits.kappa_max', '1e-9'], ['controller.k2', '1000'], ['sim.duration', '3600']];
    // The other presets: a moving reference, waypoints, compare mode (Astolfi's RK4).
    const others = ['fig6', 'path', 'waypoints', 'compare'].flatMap((preset) => [['limits.v_max', '1e6', preset], ['sim.duration', '3600', preset]]);
    for (const [field, value, preset = 'fig5'] of [...fig5, ...others]) {
      await selectPreset(preset);
      await page.evaluate(() => { window.__rec.frames.length = 0; });
      if (field.startsWith('controller.k')) await lab().locator('input[name="gains.manual"]').check(), await settled();
      const input = lab().locator(`input[name="${field}"]`);
      const t0 = await page.evaluate(() => performance.now());
      await input.fill(value);
      await input.press('Tab');
      // An answer: runs newer than the edit, or the message that says why there are none.
      await page.waitForFunction((t0) => window.__rec.runs.some((r) => r.t > t0)
        || document.querySelector('pathmanifold-lab').shadowRoot.querySelector('[role="alert"]').textContent !== '', t0, { timeout: 60_000 });
      await settled();
      const r = await page.evaluate((t0) => {
        const rec = window.__rec;
        const f = rec.frames.filter((t) => t >= t0);
        const lab = document.querySelector('pathmanifold-lab').shadowRoot;
        return {
          ms: performance.now() - t0,
          gap: Math.max(0, ...f.slice(1).map((t, i) => t - f[i])),
          alert: lab.querySelector('[role="alert"]').textContent,
          converged: [...lab.querySelectorAll('[data-testid="run-summary"]')].filter((c) => c.dataset.converged === 'true').length,
          cards: lab.querySelectorAll('[data-testid="run-summary"]').length,
        };
      }, t0);
      console.log(`${preset.padEnd(10)} ${`${field} = ${value}`.padEnd(26)} ${r.ms.toFixed(0).padStart(6)} ms  gap ${r.gap.toFixed(0).padStart(4)} ms  ${r.alert ? `message: ${r.alert.slice(0, 90)}` : `bounded result (${r.converged} of ${r.cards} converged)`}`);
    }

  }
  if (section('maps')) {
    console.log('\nmaps on every worker');
    for (const preset of ['fig5', 'fig6', 'path', 'waypoints']) {
      await selectPreset(preset);
      await lab().locator('select[name="basin.cells"]').selectOption('64');
      const t0 = await page.evaluate(() => performance.now());
      await lab().locator('[data-testid="basin-run"]').click();
      await page.waitForFunction(() => document.querySelector('pathmanifold-lab').shadowRoot.querySelector('[data-testid="basin-progress"]').hidden, null, { timeout: 300_000 });
      const t1 = await page.evaluate(() => performance.now());
      console.log(`basin map 64 x 64, ${preset}: ${((t1 - t0) / 1000).toFixed(2)} s`);
      await lab().locator('[data-testid="basin-clear"]').click();
    }
    await selectPreset('fig5');
    {
      const t0 = await page.evaluate(() => performance.now());
      await lab().locator('input[name="show.zones"]').check();
      await page.waitForFunction(() => {
        const p = document.querySelector('pathmanifold-lab').shadowRoot.querySelector('[data-testid="zone-progress"]');
        return p.hidden && p.value === 1;
      }, null, { timeout: 300_000 });
      const t1 = await page.evaluate(() => performance.now());
      console.log(`zone overlay 31 x 31 (16 headings a cell), fig5: ${((t1 - t0) / 1000).toFixed(2)} s`);
      await lab().locator('input[name="show.zones"]').uncheck();
    }

  }
  if (section('memory')) {
    console.log(`\nmemory over ${DRAGS} drags of a Fig. 5 start (3 pointer moves each)`);
    await selectPreset('fig5');
    const measure = async () => {
      // The recorder's own arrays (frame times, run events with their documents) would grow
      // with the drags: emptied before each measurement, so the heap is the page's.
      await page.evaluate(() => { const r = window.__rec; r.frames.length = 0; r.runs.length = 0; r.ups.length = 0; });
      // Twice: a collection can leave what the first freed to the next.
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('HeapProfiler.collectGarbage');
      const { usedSize } = await cdp.send('Runtime.getHeapUsage');
      const wasm = await page.evaluate(() => document.querySelector('pathmanifold-lab').wasmMemory());
      return { heap: usedSize, ...wasm };
    };
    const h = lab().locator('[data-handle="robot-0-position"]');
    const small = async (i) => {
      const box = await h.boundingBox();
      const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
      const d = i % 2 ? -6 : 6;
      await page.mouse.move(c.x, c.y);
      await page.mouse.down();
      for (const k of [1, 2, 3]) await page.mouse.move(c.x + (d * k) / 3, c.y + (d * k) / 6);
      await page.mouse.up();
      await settled();
    };
    // Also after 100 drags, where the undo history (100 edits) is full: from there on an
    // edit leaves nothing behind, and what grew before is the page warming up (the history,
    // V8's optimized code).
    const MID = Math.min(100, Math.floor(DRAGS / 2));
    for (let i = 0; i < 10; i++) await small(i);
    const m10 = await measure();
    for (let i = 10; i < MID; i++) await small(i);
    const mMid = await measure();
    for (let i = MID; i < DRAGS; i++) await small(i);
    const m500 = await measure();
    const pct = (a, b) => `${(((b - a) / a) * 100).toFixed(1)} %`;
    const mb = (b) => `${(b / 1e6).toFixed(1)} MB`;
    for (const [what, key] of [['JS heap:    ', 'heap'], ['page wasm:  ', 'page'], ['worker wasm:', 'worker']]) {
      const [a, b, c] = [m10[key], mMid[key], m500[key]];
      console.log(`${what}    after 10 ${mb(a)}, after ${MID} ${mb(b)}, after ${DRAGS} ${mb(c)} (${pct(a, c)} from 10, ${pct(b, c)} from ${MID})`);
    }
  }
} finally {
  await profile.close();
  await stopServer(server);
}
