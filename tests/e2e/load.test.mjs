// The default page (Fig. 5), its handles, and the presets.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  openPage, summaries, waitSummaryCount, handle, centre, shareLink, scenarioFromLink, screenshot, problems, alertText, twoFrames, UPDATE_TIMEOUT, useBrowser,
} from './helpers.mjs';

describe('default page (Fig. 5)', () => {
  const env = useBrowser();

  it('loads with no console errors and shows eight converged runs with max v <= 0.5 m/s', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await screenshot(page, 'desktop-default.png');
    assert.equal(await page.evaluate(() => document.body.dataset.ready), 'true');
    const runs = await summaries(page);
    assert.equal(runs.length, 8, 'eight run-summary elements');
    assert.deepEqual(runs.map((r) => r.index), ['0', '1', '2', '3', '4', '5', '6', '7'], 'data-index 0..7');
    for (const r of runs) {
      assert.equal(r.converged, 'true', `robot ${r.index} converged`);
      const t = Number(r.time);
      assert.ok(r.time !== '' && Number.isFinite(t) && t > 0, `robot ${r.index} data-time is a positive number: ${r.time}`);
      const v = Number(r.maxV);
      assert.ok(r.maxV !== undefined && r.maxV !== '' && Number.isFinite(v), `robot ${r.index} data-max-v is a number: ${r.maxV}`);
      assert.ok(v > 0 && v <= 0.5 + 1e-9, `robot ${r.index} max v ${v} within v_max 0.5`);
      const k = Number(r.maxAbsKappa);
      assert.ok(r.maxAbsKappa !== '' && Number.isFinite(k) && k >= 0, `robot ${r.index} data-max-abs-kappa: ${r.maxAbsKappa}`);
    }
    assert.equal(await alertText(page), '', 'no message in [role=alert]');
    assert.deepEqual(p.errors, [], `no console errors:\n${problems(p)}`);
    assert.deepEqual(p.badResponses, [], 'no failed requests');
    await page.close();
  });

  it('a share link the simulation refuses shows Fig. 5, with nothing to undo', async () => {
    // The refused document must not enter the undo history: undoing to it showed it again,
    // half drawn over Fig. 5's runs (found by a new-user review).
    const doc = { starts: [{ x: 1, y: 0, heading: 0 }], sim: { dt: 0 } };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    const { page } = p;
    await waitSummaryCount(page, 8);
    await page.waitForFunction(() => ($$lab('[role="alert"]')[0]?.textContent ?? '').includes('Showing Fig. 5 instead'), null, { timeout: UPDATE_TIMEOUT });
    await twoFrames(page);
    const text = await alertText(page);
    assert.match(text, /The share link could not be opened: sim\.dt/, text);
    assert.equal(await page.locator('pathmanifold-lab [data-testid="undo"]').isDisabled(), true, 'nothing to undo');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('shows the canvas, the panel, the plots and the play controls', async () => {
    const { page } = await openPage(env.context, env.base);
    for (const sel of ['canvas[data-testid="world"]', '[data-testid="panel"]', '[data-testid="plots"]',
      '[data-testid="play"]', '[data-testid="reset"]', '[data-testid="scrub"]', '[data-testid="speed"]',
      '[data-testid="preset"]', '[data-testid="share-link"]', '[data-testid="add-robot"]',
      '[data-testid="remove-robot"]', '[data-testid="export-png"]', '[data-testid="export-csv"]',
      '[data-testid="export-json"]']) {
      assert.ok(await page.locator(sel).first().isVisible(), `${sel} is visible`);
    }
    const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
    assert.ok(canvas.width >= 300 && canvas.height >= 200, `canvas is a usable size: ${canvas.width}x${canvas.height}`);
    assert.equal(await page.locator('[data-testid="scrub"]').getAttribute('type'), 'range');
    assert.equal(await page.locator('[data-testid="speed"]').evaluate((el) => el.tagName), 'SELECT');
    assert.equal(await page.locator('[data-testid="share-link"]').evaluate((el) => el.readOnly), true, 'share-link is readonly');
    assert.equal(await page.locator('[role="alert"]').count() >= 1, true, 'a role=alert element exists');
    await page.close();
  });

  it('says it is loading until the first runs are drawn, and no longer once a message says why not', async () => {
    // Found by a review: for about a second the view was a blank box. The package is held
    // back here until the view has said it (a route, released by the test: no timing).
    const page = await env.context.newPage();
    let release;
    const held = new Promise((ok) => { release = ok; });
    await page.route('**/*.wasm', async (route) => { await held; await route.continue(); });
    await page.goto(env.base);
    const loading = page.locator('[data-testid="loading"]');
    await loading.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    assert.equal(await loading.textContent(), 'Loading the simulator…');
    release();
    await page.waitForFunction(() => document.querySelector('pathmanifold-lab').hasAttribute('data-ready'), null, { timeout: UPDATE_TIMEOUT });
    assert.equal(await loading.isHidden(), true, 'gone once the runs are drawn');
    await page.close();
    // A browser that cannot start the lab is told why, and is not told it is loading.
    const simd = await env.context.newPage();
    await simd.addInitScript(() => { WebAssembly.validate = () => false; });
    await simd.goto(env.base);
    await simd.waitForFunction(() => /SIMD/.test($lab('[role="alert"]')?.textContent ?? ''), null, { timeout: UPDATE_TIMEOUT });
    assert.equal(await simd.locator('[data-testid="loading"]').isHidden(), true);
    await simd.close();
  });

  it('tells a browser without WebAssembly SIMD why the lab cannot start', async () => {
    const page = await env.context.newPage();
    // Such a browser rejects the SIMD probe (and would fail to compile the module).
    await page.addInitScript(() => { WebAssembly.validate = () => false; });
    await page.goto(env.base);
    await page.waitForFunction(() => /SIMD/.test($lab('[role="alert"]')?.textContent ?? ''), null, { timeout: UPDATE_TIMEOUT });
    const text = await alertText(page);
    assert.match(text, /^The lab could not start: this browser does not run WebAssembly SIMD/);
    assert.match(text, /Safari 16\.4/);
    assert.notEqual(await page.evaluate(() => document.body.dataset.ready), 'true');
    assert.equal(await page.locator('pathmanifold-lab').getAttribute('data-ready'), null, 'the element is not ready either');
    await page.close();
  });

  it('has a focusable handle over the canvas for the goal and for each robot', async () => {
    const { page } = await openPage(env.context, env.base);
    const names = ['goal-position', 'goal-heading'];
    for (let i = 0; i < 8; i++) names.push(`robot-${i}-position`, `robot-${i}-heading`);
    const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
    for (const name of names) {
      const h = handle(page, name);
      assert.equal(await h.count(), 1, `exactly one [data-handle="${name}"]`);
      assert.ok(await h.evaluate((el) => el.tabIndex >= 0), `${name} is in the tab order (tabIndex >= 0)`);
      const c = await centre(h);
      assert.ok(c.x >= canvas.x - 1 && c.x <= canvas.x + canvas.width + 1 && c.y >= canvas.y - 1
        && c.y <= canvas.y + canvas.height + 1, `${name} centre (${c.x}, ${c.y}) lies over the canvas`);
      await h.focus();
      assert.equal(await page.evaluate(() => $labActive()?.dataset?.handle), name, `${name} takes focus`);
    }
    // Robot i sits 2 m from the goal: all eight position handles are equally far from the goal handle.
    const goal = await centre(handle(page, 'goal-position'));
    const dist = [];
    for (let i = 0; i < 8; i++) {
      const c = await centre(handle(page, `robot-${i}-position`));
      dist.push(Math.hypot(c.x - goal.x, c.y - goal.y));
    }
    const mean = dist.reduce((a, b) => a + b, 0) / dist.length;
    assert.ok(mean > 20, `robot handles are away from the goal handle (${mean.toFixed(1)} px)`);
    for (const d of dist) assert.ok(Math.abs(d - mean) < 0.05 * mean + 2, `robot handles on a circle round the goal: ${dist.map((x) => x.toFixed(1))}`);
    // The position handles can be hit at their centre (nothing covers them).
    for (let i = 0; i < 8; i++) {
      const name = `robot-${i}-position`;
      const c = await centre(handle(page, name));
      const hit = await page.evaluate(({ x, y }) => {
        const el = $labAt(x, y);
        return el?.closest('[data-handle]')?.dataset.handle ?? el?.tagName;
      }, c);
      assert.equal(hit, name, `the element at ${name}'s centre is the handle itself`);
    }
    await page.close();
  });
});

describe('presets', () => {
  const env = useBrowser();

  it('offers fig5, fig6, path and zones', async () => {
    const { page } = await openPage(env.context, env.base);
    const values = await page.$$eval('[data-testid="preset"] option', (os) => os.map((o) => o.value));
    for (const v of ['fig5', 'fig6', 'path', 'zones']) assert.ok(values.includes(v), `preset option ${v} in ${values}`);
    await page.close();
  });

  it('fig6 shows three converged runs and fig5 eight', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'fig6');
    // The page replaces all summaries at once, so three of them are fig6's results.
    await waitSummaryCount(page, 3);
    let runs = await summaries(page);
    assert.deepEqual(runs.map((r) => r.index), ['0', '1', '2']);
    for (const r of runs) {
      assert.equal(r.converged, 'true', `fig6 robot ${r.index} converged`);
      assert.ok(Number(r.maxV) <= 0.5 + 1e-9, `fig6 robot ${r.index} max v ${r.maxV} <= 0.5`);
    }
    assert.equal(await handle(page, 'robot-2-position').count(), 1, 'robot-2-position handle');
    assert.equal(await handle(page, 'robot-3-position').count(), 0, 'no robot-3-position handle');
    const fig6 = scenarioFromLink(await shareLink(page));
    assert.equal(fig6.task?.type, 'trajectory', 'fig6 share link holds a trajectory task');
    assert.equal(fig6.starts?.length, 3);
    await screenshot(page, 'desktop-fig6.png');

    await page.selectOption('[data-testid="preset"]', 'fig5');
    await waitSummaryCount(page, 8);
    runs = await summaries(page);
    assert.equal(runs.length, 8);
    for (const r of runs) assert.equal(r.converged, 'true', `fig5 robot ${r.index} converged`);
    assert.equal(scenarioFromLink(await shareLink(page)).task?.type, 'posture');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  for (const preset of ['path', 'zones']) {
    it(`${preset} renders one summary per start`, async () => {
      const p = await openPage(env.context, env.base);
      const { page } = p;
      const before = await shareLink(page);
      await page.selectOption('[data-testid="preset"]', preset);
      await page.waitForFunction((b) => $lab('[data-testid="share-link"]').value !== b, before,
        { timeout: UPDATE_TIMEOUT });
      const scenario = scenarioFromLink(await shareLink(page));
      assert.ok(Array.isArray(scenario.starts) && scenario.starts.length >= 1, 'the share link holds starts');
      if (preset === 'path') assert.equal(scenario.task?.type, 'path', 'path preset is a path-following task');
      if (preset === 'zones') assert.equal(scenario.task?.type, 'posture', 'zones preset is posture regulation');
      await waitSummaryCount(page, scenario.starts.length);
      const runs = await summaries(page);
      for (const r of runs) {
        assert.ok(['true', 'false'].includes(r.converged), `robot ${r.index} data-converged is true/false`);
        if (preset === 'zones') assert.equal(r.converged, 'true', `zones robot ${r.index} converges with intermediate goals`);
      }
      for (let i = 0; i < runs.length; i++) assert.equal(await handle(page, `robot-${i}-position`).count(), 1, `robot-${i}-position handle`);
      await screenshot(page, `desktop-${preset}.png`);
      assert.equal(await alertText(page), '', 'no message in [role=alert]');
      assert.deepEqual(p.errors, [], problems(p));
      await page.close();
    });
  }
});
