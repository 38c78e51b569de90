// <pathmanifold-lab> as a host page uses it: several independent elements on one page
// (www/embed-demo.html), attributes, events, the JS API, and the order of the simulation's
// answers (a stale answer never overwrites a newer edit).
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  openPage, waitForState, handle, holdSim, release, summaries, waitSummaryChange, settledShareLink, scenarioFromLink,
  alertText, problems, within, twoFrames, READY_TIMEOUT, UPDATE_TIMEOUT, useBrowser,
} from './helpers.mjs';

/** Records every element's `run`, `error` and `ready` events (capture phase: they do not bubble). */
function recordEvents() {
  window.__events = [];
  for (const type of ['run', 'error', 'ready']) {
    document.addEventListener(type, (ev) => {
      if (!(ev.target instanceof HTMLElement) || ev.target.localName !== 'pathmanifold-lab') return;
      const which = [...document.querySelectorAll('pathmanifold-lab')].indexOf(ev.target);
      window.__events.push({ type, which, detail: ev.detail });
    }, true);
  }
}

const events = (page, type, which) => page.evaluate(({ type, which }) =>
  window.__events.filter((e) => e.type === type && (which === null || e.which === which)), { type, which: which ?? null });

function waitEvents(page, type, which, n, what = `${n} ${type} event(s) of element ${which}`) {
  return waitForState(page, what, ({ type, which, n }) =>
    window.__events.filter((e) => e.type === type && e.which === which).length >= n, { type, which, n },
  { timeout: READY_TIMEOUT, show: () => window.__events.map((e) => `${e.type}@${e.which}`) });
}

/** Opens the demo page (two labs) with the event recorder; waits until both are ready. */
async function openDemo(env) {
  const page = await env.context.newPage();
  await page.addInitScript(recordEvents);
  await page.addInitScript(() => { window.__PATHMANIFOLD_TEST__ = { gate: false }; });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  const workers = [];
  page.on('worker', (w) => workers.push(w.url()));
  await page.goto(`${env.base}embed-demo.html`);
  await waitForState(page, 'both labs ready', () => [...document.querySelectorAll('pathmanifold-lab')].every((l) => l.dataset.ready === 'true'),
    null, { timeout: READY_TIMEOUT });
  return { page, errors, workers };
}

describe('<pathmanifold-lab> elements', () => {
  const env = useBrowser();

  it('two elements with different scenarios each run their own, with their own workers and events', async () => {
    const { page, errors, workers } = await openDemo(env);
    const labs = page.locator('pathmanifold-lab');
    assert.equal(await labs.count(), 2);
    const [a] = await events(page, 'run', 0);
    const [b] = await events(page, 'run', 1);
    assert.equal(a.detail.summaries.length, 8, 'element 0 runs Fig. 5 (8 robots)');
    assert.equal(a.detail.scenario.task.type, 'posture');
    assert.equal(b.detail.summaries.length, 3, 'element 1 runs Fig. 6 (3 robots)');
    assert.equal(b.detail.scenario.task.type, 'trajectory');
    assert.ok(a.detail.summaries.every((s) => s.converged) && b.detail.summaries.every((s) => s.converged), 'every run converged');
    assert.equal(workers.filter((u) => /sim-worker/.test(u)).length, 2, `one simulation worker per element (${workers})`);
    assert.equal((await events(page, 'ready', null)).length, 2, 'each element says ready once');
    // Each element's own shadow DOM: 18 handles in the first, 8 in the second.
    assert.equal(await labs.nth(0).locator('[data-handle]').count(), 18);
    assert.equal(await labs.nth(1).locator('[data-handle]').count(), 8);
    assert.equal(await labs.nth(0).locator('[data-testid="run-summary"]').count(), 8, 'the first shows its summaries');
    assert.equal(await labs.nth(1).locator('[data-testid="summaries"]').isVisible(), false, 'the embedded one shows no summaries');
    assert.ok(await labs.nth(1).locator('[data-testid="play"]').isVisible(), 'the embedded one has its play controls');
    assert.equal(await labs.nth(1).locator('[data-testid="panel"]').isVisible(), false, 'and no panel');
    assert.match(await labs.nth(0).locator('[data-testid="caption"]').textContent(), /Fig\. 5/);

    // A keyboard edit in the first re-simulates the first only.
    const before = await page.evaluate(() => window.__events.length);
    await labs.nth(0).locator('[data-handle="robot-0-position"]').focus();
    await page.keyboard.press('ArrowRight');
    await waitEvents(page, 'run', 0, 2);
    assert.equal(await page.evaluate(() => $labActive(0)?.dataset.handle), 'robot-0-position', 'the handle keeps focus');
    const later = (await page.evaluate(() => window.__events)).slice(before);
    assert.deepEqual(later.filter((e) => e.type === 'run').map((e) => e.which), [0], 'only element 0 ran again');
    const [, a2] = await events(page, 'run', 0);
    assert.ok(Number.isFinite(a2.detail.scenario.starts[0].x) && !('x' in a.detail.scenario.starts[0]), 'robot 0 moved (written back in Cartesian form)');
    assert.notDeepEqual(a2.detail.summaries[0], a.detail.summaries[0], 'robot 0 has a new run');
    assert.deepEqual(a2.detail.summaries.slice(1), a.detail.summaries.slice(1), 'the other robots kept theirs');
    // Playing one does not play the other.
    await page.evaluate(() => document.querySelectorAll('pathmanifold-lab')[1].play());
    await waitForState(page, 'element 1 playing', () => $lab('[data-testid="play"]', 1).getAttribute('aria-label') === 'Pause');
    assert.equal(await labs.nth(0).locator('[data-testid="play"]').getAttribute('aria-label'), 'Play', 'element 0 still paused');
    await page.evaluate(() => document.querySelectorAll('pathmanifold-lab')[1].pause());
    await waitForState(page, 'element 1 paused', () => $lab('[data-testid="play"]', 1).getAttribute('aria-label') === 'Play');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('attribute changes re-simulate and re-lay out; the scenario property reads and loads', async () => {
    const { page, errors } = await openDemo(env);
    const lab1 = page.locator('pathmanifold-lab').nth(1);
    const two = { task: { type: 'path', path: { type: 'line' }, speed: 0.2 }, starts: [{ x: -1, y: 0.5, heading: 0 }, { x: -1.5, y: -0.5, heading: 0.5 }], sim: { dt: 0.01, record_every: 2, duration: 30 } };
    await lab1.evaluate((el, s) => el.setAttribute('scenario', JSON.stringify(s)), two);
    await waitEvents(page, 'run', 1, 2, 'element 1 re-simulated for its new scenario attribute');
    const [, run] = await events(page, 'run', 1);
    assert.equal(run.detail.summaries.length, 2, 'two robots now');
    assert.equal(run.detail.scenario.task.type, 'path');
    assert.deepEqual(await lab1.evaluate((el) => el.scenario), two, 'the scenario property is the loaded document');
    assert.equal(await lab1.locator('[data-handle]').count(), 6, 'path start and two robots have handles');

    await lab1.evaluate((el) => el.setAttribute('caption', 'Now a line, followed.'));
    await waitForState(page, 'the new caption', () => $lab('[data-testid="caption"]', 1).textContent === 'Now a line, followed.');
    await lab1.evaluate((el) => { el.removeAttribute('embed'); el.setAttribute('controls', 'transport summaries'); });
    await waitForState(page, 'summaries shown', () => $$lab('[data-testid="run-summary"]', 1).length === 2
      && getComputedStyle($lab('[data-testid="summaries"]', 1)).display !== 'none');
    assert.equal(await lab1.locator('[data-testid="panel"]').isVisible(), false, 'no parameter panel with controls="transport summaries"');
    await lab1.evaluate((el) => el.setAttribute('controls', 'all'));
    await waitForState(page, 'the panel shown', () => getComputedStyle($lab('[data-testid="panel"]', 1)).display !== 'none');
    assert.ok(await lab1.locator('[data-testid="preset"]').isVisible(), 'controls="all" shows the parameters');

    await lab1.evaluate((el) => el.setAttribute('autoplay', ''));
    await waitForState(page, 'autoplay plays', () => $lab('[data-testid="play"]', 1).getAttribute('aria-label') === 'Pause');
    await lab1.evaluate((el) => el.pause());
    await lab1.evaluate((el) => { el.scenario = { starts: [{ x: 2, y: 0, heading: 0 }] }; });
    await waitEvents(page, 'run', 1, 3, 'element 1 ran the scenario set as a property');
    const [, , third] = await events(page, 'run', 1);
    assert.equal(third.detail.summaries.length, 1);
    assert.equal((await events(page, 'run', 0)).length, 1, 'element 0 never ran again');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('a rejected document raises an error event naming the field, marks it, and keeps the last runs', async () => {
    const { page, errors } = await openDemo(env);
    const lab0 = page.locator('pathmanifold-lab').nth(0);
    await lab0.evaluate((el) => el.setAttribute('controls', 'all'));
    const good = await lab0.locator('[data-testid="run-summary"]').count();
    // RK4 cannot resolve v_max * kappa_max = 3e6 rad/s at dt = 10 ms: core names limits.v_max.
    const doc = await lab0.evaluate((el) => el.scenario);
    await lab0.evaluate((el, d) => el.setAttribute('scenario', JSON.stringify({ ...d, limits: { v_max: 1e6, kappa_max: 3 }, sim: { ...d.sim, integrator: 'rk4', tolerance: undefined } })), doc);
    await waitEvents(page, 'error', 0, 1);
    const [e] = await events(page, 'error', 0);
    assert.equal(e.detail.field, 'limits.v_max', `the error names the field (${JSON.stringify(e.detail)})`);
    assert.match(e.detail.message, /RK4|turns/);
    await waitForState(page, 'v_max marked invalid', () => $lab('input[name="limits.v_max"]', 0).getAttribute('aria-invalid') === 'true');
    const alert = await lab0.locator('[role="alert"]').textContent();
    assert.match(alert, /^vmax \[m\/s\] under Limits: .*\(marked in the panel; limits\.v_max in the scenario document\)\. The picture shows the last scenario that ran\.$/, 'the alert names the field, led by its place in the panel');
    assert.match(alert, /too fast for RK4 at dt = 0\.01 s/, `the other fields it mentions in the panel's words (${alert})`);
    assert.equal(await lab0.locator('[data-testid="run-summary"]').count(), good, 'the last good runs stay');
    assert.equal((await events(page, 'error', 1)).length, 0, 'the other element heard nothing');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('a preset attribute opens that preset; a controls word that names no panel is reported, and so is an unknown preset', async () => {
    const page = await env.context.newPage();
    await page.addInitScript(recordEvents);
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.route(`${env.base}attributes.html`, (route) => route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><script type="module" src="js/lab-element.js"></script></head><body>
<pathmanifold-lab preset="fig6" controls="transprot sumaries"></pathmanifold-lab>
<pathmanifold-lab preset="fig7" controls="transprot"></pathmanifold-lab>
<pathmanifold-lab preset=" Fig6 " scenario='{"starts":[{"x":2,"y":0,"heading":0}]}' controls="transport"></pathmanifold-lab>
<pathmanifold-lab preset="zones" controls="transport explain"></pathmanifold-lab></body></html>`,
    }));
    await page.goto(`${env.base}attributes.html`);
    await waitForState(page, 'the labs ready', () => [...document.querySelectorAll('pathmanifold-lab')].every((l) => l.dataset.ready === 'true'),
      null, { timeout: READY_TIMEOUT });
    const lab = (k) => page.locator('pathmanifold-lab').nth(k);
    assert.equal(await lab(0).locator('[data-testid="run-summary"]').count(), 3, 'Fig. 6: three robots');
    assert.equal(await lab(0).locator('[data-testid="preset"]').inputValue(), 'fig6');
    // Both words are typos: the default panels, and a message naming each with its panel.
    await waitEvents(page, 'error', 0, 1);
    const [e] = await events(page, 'error', 0);
    assert.equal(e.detail.field, 'controls');
    assert.match(e.detail.message, /^"transprot" \(did you mean transport\?\), "sumaries" \(did you mean summaries\?\) name no panel; the panels: transport, /);
    assert.match(await lab(0).locator('[role="alert"]').textContent(), /^controls: "transprot"/);
    assert.ok(await lab(0).locator('[data-testid="play"]').isVisible(), 'the play controls are there');
    // An unknown preset: said so, and Fig. 5 instead; a mistyped controls word beside it too
    // (the alert holds one message: it was left out).
    await waitEvents(page, 'error', 1, 1);
    assert.match(await lab(1).locator('[role="alert"]').textContent(), /^No preset is named "fig7" \(did you mean fig5\?\): the presets are fig5, fig6, .*\. Also, controls: "transprot" \(did you mean transport\?\) names no panel; .*, or all\. Showing Fig\. 5 instead\.$/);
    assert.equal(await page.evaluate(() => document.querySelectorAll('pathmanifold-lab')[1].scenario.starts.length), 8, 'Fig. 5');
    // Beside a scenario, which wins, a preset is said to be ignored.
    await waitEvents(page, 'error', 2, 1);
    assert.match(await lab(2).locator('[role="alert"]').textContent(), /^preset: ignored: the scenario attribute gives the scenario shown/);
    assert.equal(await page.evaluate(() => document.querySelectorAll('pathmanifold-lab')[2].scenario.starts.length), 1);
    // Without the parameter panel, the note's experiments are pointed to the full lab.
    assert.match(await lab(3).locator('[data-testid="explain"] .try-head').textContent(), /^Try in the full lab \(Full lab ↗\)/);
    assert.equal(await lab(0).locator('[data-testid="explain"] .try-head').textContent(), 'Try:');
    // A preset set later loads.
    await lab(1).evaluate((el) => el.setAttribute('preset', 'path'));
    await waitForState(page, 'the path preset loaded', () => document.querySelectorAll('pathmanifold-lab')[1].store.state.base === 'path');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('a heavy scenario is capped with a message and the cards with a note', async () => {
    // 1000 robots (the document's bound) whose recordings would exceed the bound on samples
    // in all (1000 runs of up to 4002 samples): the lab runs the first 200, whose recordings
    // fit, so the link loads capped rather than refused (it was refused, for what the lab
    // would not run).
    const starts = Array.from({ length: 1000 }, (_, i) => ({ e: 1 + (i % 7) * 0.2, theta: (i * 0.37) % 6 - 3, alpha: 0 }));
    const doc = { starts, sim: { dt: 0.05, record_every: 1, duration: 200 } };
    // 200 robots simulated: on a loaded 2-core machine this takes a minute, so the bounds
    // here (which only bound a broken page) are generous.
    const heavy = { timeout: 180_000 };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`, { waitReady: false });
    const { page } = p;
    await waitForState(page, 'ready', () => document.body.dataset.ready === 'true', null, heavy);
    await waitForState(page, 'the cap notice', () => /1000 robots; the lab simulates the first 200/.test($lab('[data-testid="notice"]')?.textContent ?? ''), null, heavy);
    await waitForState(page, 'every run in', () => !('pending' in ($lab('[data-testid="share-link"]')?.dataset ?? { pending: 1 })), null, heavy);
    assert.equal(await page.locator('[data-testid="run-summary"]').count(), 100, 'at most 100 cards');
    assert.match(await page.locator('[data-testid="more-runs"]').textContent(), /first 100 of 200 runs/);
    assert.equal(await page.locator('[data-handle^="robot-"]').count(), 400, 'the 200 simulated robots have handles');
    assert.equal(scenarioFromLink(await settledShareLink(page)).starts.length, 1000, 'the link keeps every start');
    assert.equal(await alertText(page), '', 'a cap is not an error');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a heavy scenario along a moving reference opens capped, its reference drawn', async () => {
    // Found by a session: 1000 robots tracking Fig. 6's circle for 90 s. The lab ran the first
    // 200, but drawing the reference compiled all 1000 recordings, over the bound: the page
    // threw and never became ready.
    const starts = Array.from({ length: 1000 }, (_, i) => ({ x: 0.5 + (i % 10) * 0.05, y: -0.2 - Math.floor(i / 10) * 0.01, heading: 0 }));
    const doc = { task: { type: 'trajectory', path: { type: 'arc', curvature: 1 }, speed: 0.1 }, starts, sim: { dt: 0.01, record_every: 2, duration: 90 } };
    const heavy = { timeout: 180_000 };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`, { waitReady: false });
    const { page } = p;
    await waitForState(page, 'ready', () => document.body.dataset.ready === 'true', null, heavy);
    await waitForState(page, 'the cap notice', () => /1000 robots; the lab simulates the first 200/.test($lab('[data-testid="notice"]')?.textContent ?? ''), null, heavy);
    const drawn = await page.evaluate(() => document.querySelector('pathmanifold-lab').refPath.length);
    assert.ok(drawn > 100, `the reference path is drawn (${drawn} coordinates)`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('the order of the simulation\'s answers', () => {
  const env = useBrowser();

  it('an edit made while an older one waits supersedes it: the older one is never computed or shown', async () => {
    const p = await openPage(env.context, env.base, { hook: true });
    const { page } = p;
    await page.evaluate(recordEvents);
    const link0 = await settledShareLink(page);
    const before = await summaries(page);
    assert.ok(await holdSim(page, true), 'the simulation worker is held');
    await handle(page, 'robot-0-position').focus();
    await page.keyboard.press('ArrowRight'); // edit A: robot 0, held in the worker
    await page.fill('input[name="limits.v_max"]', '0.45');
    await page.press('input[name="limits.v_max"]', 'Tab'); // edit B: every robot
    assert.equal(await page.locator('input[name="limits.v_max"]').inputValue(), '0.45', 'the newer edit shows in the panel');
    assert.deepEqual(await summaries(page), before, 'nothing computed while held');
    assert.ok(await release(page, 'sim', 1), 'release one run: A, which a newer edit superseded');
    assert.ok(await release(page, 'sim', 1), 'release one more: B');
    await waitEvents(page, 'run', 0, 1, 'the run event of the newest edit');
    const runs = await events(page, 'run', 0);
    assert.equal(runs.length, 1, `exactly one answer was shown, for the newest edit (${runs.length})`);
    assert.equal(runs[0].detail.scenario.limits.v_max, 0.45, 'it is edit B');
    assert.ok(Number.isFinite(runs[0].detail.scenario.starts[0].x), 'B carries A\'s move too (robot 0 in Cartesian form)');
    await waitSummaryChange(page, 1, before[1]);
    const link = scenarioFromLink(await settledShareLink(page));
    assert.equal(link.limits.v_max, 0.45, 'the share link is the newest edit');
    assert.notEqual(JSON.stringify(link), JSON.stringify(scenarioFromLink(link0)));
    assert.equal(await page.locator('input[name="limits.v_max"]').inputValue(), '0.45', 'and the panel still shows it');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('edits posted while the worker is busy are all heard of before the next run starts: only the newest is computed', async () => {
    // The worker chains its runs as promises: each must first let in the messages posted
    // meanwhile, or it computes an edit already superseded (a drag in the Zone 2/3 preset,
    // 50 ms a run in one part, ran every edit it had posted and ended seconds late).
    const p = await openPage(env.context, env.base, { hook: true });
    const { page } = p;
    await page.evaluate(recordEvents);
    const before = await page.evaluate(() => document.querySelector('pathmanifold-lab').scenario.starts[0]);
    // One task: the worker kept busy (as by a long run), then edits B and C posted meanwhile.
    const [b, c] = await page.evaluate(() => {
      const lab = document.querySelector('pathmanifold-lab');
      window.__PATHMANIFOLD_TEST__.busy('sim', 1000); // far longer than posting B and C takes
      const h = $lab('[data-handle="robot-0-position"]');
      const edits = [];
      for (let k = 0; k < 2; k++) {
        h.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true, cancelable: true }));
        edits.push(lab.store.state.edit);
      }
      return edits;
    });
    assert.equal(c, b + 1, 'B and C are two edits');
    await waitForState(page, 'the answer to edit C', (c) => window.__events.some((e) => e.type === 'run' && e.detail.edit === c), c);
    const answered = (await events(page, 'run', 0)).map((r) => r.detail.edit);
    assert.deepEqual(answered, [c], `only C was computed: B, superseded before it started, never was (answers for the edits ${answered})`);
    const shown = await page.evaluate(() => document.querySelector('pathmanifold-lab').scenario.starts[0]);
    assert.notDeepEqual(shown, before, 'C moved robot 0');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a run shown in parts leaves the runs still on their way out of every panel', async () => {
    // 200 posture robots (the lab's cap) without intermediate goals (no run plans them), run
    // again in parts of 20 and 40 ms of the worker's time, the gate letting one through:
    // after it the runs on their way are null, which no panel may read (the basin panel's
    // note read them once, and threw under load). (48 robots fitted one part at times.)
    const starts = Array.from({ length: 200 }, (_, i) => ({ e: 1.5 + (i % 6) * 0.1, theta: (i * 0.37) % 6 - 3, alpha: 0.2 }));
    const task = { type: 'posture', goal: { x: 0, y: 0, heading: 0 }, intermediate_goals: false };
    const doc = { task, starts, sim: { dt: 0.01, record_every: 5, duration: 30 } };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`, { hook: true });
    const { page } = p;
    await settledShareLink(page);
    assert.ok(await holdSim(page, 'parts'));
    await handle(page, 'goal-position').focus();
    await page.keyboard.press('ArrowUp'); // every start runs again
    const a = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.edit);
    assert.ok(await release(page, 'sim', 1));
    const partly = (a) => {
      const r = document.querySelector('pathmanifold-lab').store.state.results;
      return r?.edit === a && !r.complete && r.groups[0].runs.some((run) => run === null);
    };
    await waitForState(page, 'the first part shown, runs still on their way', partly, a, {
      show: (a) => {
        const st = document.querySelector('pathmanifold-lab').store.state;
        const r = st.results;
        return { a, edit: st.edit, shown: r?.edit, complete: r?.complete, nulls: r?.groups[0].runs.filter((x) => x === null).length, n: r?.groups[0].runs.length };
      },
    });
    await twoFrames(page);
    assert.ok(await page.locator('[data-testid="basin-direct"]').isHidden(), 'no run plans intermediate goals: no note');
    assert.equal(await holdSim(page, false), true);
    await waitForState(page, 'every run in', (a) => {
      const r = document.querySelector('pathmanifold-lab').store.state.results;
      return r?.edit === a && r.complete;
    }, a);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a key press (an edit that ends no drag) drops the stale run it finds under way at its next part', async () => {
    // A drag's moves let a run under way finish unless it has taken 150 ms (so a drag shows
    // answers); any other edit is the state the user asked for, and must not wait for it.
    // Run A re-simulates 48 robots (the goal moved), in parts of 20 and 40 ms (about 100 ms
    // on an idle machine); edit B comes as A's first part is shown, and the gate holds A's
    // next part until then (on a quick machine A could otherwise end before B reaches it).
    const starts = Array.from({ length: 48 }, (_, i) => ({ e: 1.5 + (i % 6) * 0.1, theta: (i * 0.37) % 6 - 3, alpha: 0.2 }));
    const doc = { starts, sim: { dt: 0.01, record_every: 5, duration: 30 } };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`, { hook: true });
    const { page } = p;
    await settledShareLink(page);
    await page.evaluate(recordEvents);
    assert.ok(await holdSim(page, 'parts'));
    await handle(page, 'goal-position').focus();
    await page.keyboard.press('ArrowUp'); // edit A: every start runs again
    const a = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.edit);
    // Edit B is made in the same task as A's first part is shown (a round trip of the test
    // could come after A's end); it is held at the gate once it may start.
    await page.evaluate((a) => {
      const lab = document.querySelector('pathmanifold-lab');
      const h = $lab('[data-handle="goal-position"]');
      lab.store.subscribe(['results'], ({ results: r }) => {
        if (window.__edited || r?.edit !== a || r.complete) return;
        window.__edited = true;
        h.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowUp', bubbles: true, cancelable: true }));
      });
    }, a);
    assert.ok(await release(page, 'sim', 1));
    const b = a + 1;
    await waitForState(page, 'edit B made after the first part of A', (b) => window.__edited && document.querySelector('pathmanifold-lab').store.state.edit === b, b);
    // The gate opens after B was posted: A's next part finds B.
    assert.equal(await holdSim(page, false), true);
    await waitForState(page, 'the answer to edit B', (b) => window.__events.some((e) => e.type === 'run' && e.detail.edit === b), b);
    const answered = (await events(page, 'run', 0)).map((r) => r.detail.edit);
    assert.deepEqual(answered, [b], `A was dropped between its parts once B arrived (complete answers: ${answered})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('answers arrive in order: an edit let through before the next one is shown, then the next replaces it', async () => {
    const p = await openPage(env.context, env.base, { hook: true });
    const { page } = p;
    await page.evaluate(recordEvents);
    assert.ok(await holdSim(page, true));
    await handle(page, 'robot-3-position').focus();
    await page.keyboard.press('ArrowUp'); // edit A
    assert.ok(await release(page, 'sim', 1));
    await waitEvents(page, 'run', 0, 1, 'A shown');
    const edited = await page.evaluate(() => document.querySelector('pathmanifold-lab').scenario);
    await page.keyboard.press('ArrowUp'); // edit B, held
    const held = await page.evaluate(() => document.querySelector('pathmanifold-lab').scenario);
    assert.notDeepEqual(held.starts[3], edited.starts[3], 'B moved robot 3 again');
    // While B is held the canvas shows A's runs and B's handles: the edit is never rolled back.
    const shown = await page.evaluate(() => Number($lab('canvas[data-testid="world"]').dataset.renderedEdit));
    assert.ok(shown >= 1, 'the canvas shows an answered edit');
    assert.ok(await release(page, 'sim', 1));
    await waitEvents(page, 'run', 0, 2, 'B shown');
    const [a, b] = await events(page, 'run', 0);
    assert.ok(b.detail.edit > a.detail.edit, 'in edit order');
    assert.deepEqual(b.detail.scenario.starts[3], held.starts[3], 'the last answer is for the last edit');
    assert.equal(await holdSim(page, false), true);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a worker that goes quiet past the watchdog is replaced; its edit is never shown, the next one is', async () => {
    const page = await env.context.newPage();
    await page.addInitScript(() => { window.__PATHMANIFOLD_TEST__ = { gate: false }; });
    await page.addInitScript(recordEvents);
    const workers = [];
    page.on('worker', (w) => { if (/sim-worker/.test(w.url())) workers.push(w); });
    await page.goto(env.base);
    await waitForState(page, 'ready', () => document.body.dataset.ready === 'true', null, { timeout: READY_TIMEOUT });
    const before = await summaries(page);
    assert.equal(workers.length, 1);
    const closed = new Promise((ok) => workers[0].once('close', ok));
    // A watchdog of 30 ms from now on (the page's is 3 s), and a worker kept busy for a minute
    // in one task before it reads the next edit: it says nothing while it owes that answer.
    // (A long run would post its parts and, on a loaded machine, could meet its own work
    // budget before the watchdog's timer ran.)
    await page.evaluate(() => {
      window.__PATHMANIFOLD_TEST__.watchdogMs = 30;
      window.__PATHMANIFOLD_TEST__.busy('sim', 60_000);
      document.querySelector('pathmanifold-lab').scenario = { starts: [{ x: -2, y: 0.1, heading: 0 }] };
    });
    await waitEvents(page, 'error', 0, 1, 'the watchdog\'s error event');
    const [e] = await events(page, 'error', 0);
    assert.match(e.detail.message, /needed more than 0\.03 s of work and was stopped/);
    await within(closed, 'the stalled worker to be terminated');
    assert.match(await alertText(page), /needed more than/);
    assert.deepEqual(await summaries(page), before, 'the last good runs stay');
    await page.evaluate(() => { window.__PATHMANIFOLD_TEST__.watchdogMs = 60_000; });
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitEvents(page, 'run', 0, 2, 'the next edit answered by the new worker');
    const runs = await events(page, 'run', 0);
    assert.equal(runs.length, 2, 'the stalled edit was never shown');
    assert.equal(runs[1].detail.summaries.length, 3);
    assert.equal(workers.length, 2, 'a second simulation worker');
    assert.equal(await alertText(page), '', 'the message clears with the next good edit');
    await page.close();
  });

  it('an error event carries the field; the test gate of the simulation is per element', async () => {
    const p = await openPage(env.context, env.base, { hook: true });
    const { page } = p;
    await page.evaluate(recordEvents);
    await page.fill('input[name="sim.duration"]', '-5');
    await page.press('input[name="sim.duration"]', 'Tab');
    await waitEvents(page, 'error', 0, 1);
    const [e] = await events(page, 'error', 0);
    assert.equal(e.detail.field, 'sim.duration');
    assert.ok(e.detail.message.length > 5 && !e.detail.message.startsWith('sim.duration'), `the message without the field: ${e.detail.message}`);
    assert.equal(await page.locator('input[name="sim.duration"]').getAttribute('aria-invalid'), 'true');
    assert.match(await alertText(page), /^duration \[s\] under Actuator & integration: .*\(marked in the panel; sim\.duration in the scenario document\)\. The picture shows the last scenario that ran\.$/);
    assert.equal(await holdSim(page, true, 3), false, 'there is no fourth element to hold');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a value that makes the runs endless is stopped by the work budget, which points at the warned field', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.evaluate(recordEvents);
    const before = await summaries(page);
    // v_max = 1e6 is valid (core warns about it); its runs would take minutes. Each pair of
    // starts may take 0.8 s in the worker (or core's evaluation limit, whichever comes first).
    await page.fill('input[name="limits.v_max"]', '1e6');
    await page.press('input[name="limits.v_max"]', 'Tab');
    await waitEvents(page, 'error', 0, 1, 'the budget\'s error event');
    const [e] = await events(page, 'error', 0);
    assert.equal(e.detail.field, 'sim', JSON.stringify(e.detail));
    // The warned value first (a reviewer was told to shorten the duration first), then the
    // panel's own inputs (core's advice names sim.tolerance, which the page has no input for).
    assert.match(e.detail.message, /^the request needs more than .* and was stopped: the likely cause is limits\.v_max \(marked ⚠, which says why\): change it, or shorten duration \[s\] under Actuator & integration or remove robots$/,
      e.detail.message);
    assert.doesNotMatch(e.detail.message, /tolerance/);
    const alert = await alertText(page);
    assert.match(alert, /^The request needs more than .*: the likely cause is vmax \(marked ⚠/, `the alert in the panel's words, without code names (${alert})`);
    assert.equal(await page.locator('fieldset.invalid').count(), 0, 'no box is outlined as at fault: the warned field carries the ⚠');
    const warned = page.locator('[data-testid="field-warning"][data-field="limits.v_max"]');
    assert.match(await warned.textContent(), /far from a wheeled robot's top speed/);
    assert.equal(await page.locator('input[name="limits.v_max"]').getAttribute('aria-describedby'), await warned.getAttribute('id'));
    assert.deepEqual(await summaries(page), before, 'the last good runs stay');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('an embedded element opened on such a value names it as the likely cause too', async () => {
    const p = await openPage(env.context, env.base);
    const doc = await p.page.evaluate(() => document.querySelector('pathmanifold-lab').scenario);
    await p.page.close();
    const page = await env.context.newPage();
    const attr = JSON.stringify({ ...doc, limits: { ...doc.limits, v_max: 1e6 } }).replaceAll("'", '&#39;');
    await page.route(`${env.base}notes.html`, (route) => route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><script type="module" src="js/lab-element.js"></script></head><body>
<pathmanifold-lab controls="transport" scenario='${attr}'></pathmanifold-lab></body></html>`,
    }));
    await page.goto(`${env.base}notes.html`);
    await waitForState(page, 'the refusal shown', () => /Showing Fig\. 5 instead/.test($lab('[role="alert"]')?.textContent ?? ''), null, { timeout: READY_TIMEOUT });
    assert.match(await page.locator('[role="alert"]').textContent(),
      /^The scenario attribute could not be opened: sim: the request needs more than .* and was stopped: shorten .*\. The likely cause is limits\.v_max: 1000000 m\/s is far from a wheeled robot's top speed \(the paper's: 0\.5 m\/s\)\. Showing Fig\. 5 instead\.$/);
    await page.close();
  });
});
