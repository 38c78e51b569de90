// Share links: the URL hash and the share-link input, round trips, and bad links.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  launchProfile, openPage, summaries, waitSummaryCount, waitSummaryChange, waitForState, handle, shareLink, scenarioFromLink, resolveStarts,
  alertText, screenshot, problems, READY_TIMEOUT, UPDATE_TIMEOUT, useBrowser,
} from './helpers.mjs';

describe('share links', () => {
  const env = useBrowser();

  /** Opens `link` in a brand-new browser profile and returns its summaries. */
  async function openFresh(link, expectedCount) {
    const fresh = await launchProfile();
    try {
      const p = await openPage(fresh.context, link);
      await waitSummaryCount(p.page, expectedCount);
      const runs = await summaries(p.page);
      const restored = scenarioFromLink(await shareLink(p.page));
      const alert = await alertText(p.page);
      return { runs, restored, alert, errors: p.errors };
    } finally {
      await fresh.close();
    }
  }

  it('the URL hash and the share-link input carry the current scenario', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const link = await shareLink(page);
    assert.ok(link.startsWith(env.base), `the share link ${link.slice(0, 80)}... is an absolute URL of the page`);
    const s = scenarioFromLink(link);
    assert.equal(s.starts?.length, 8, 'the share link holds eight starts');
    const hash = await page.evaluate(() => location.hash);
    assert.ok(hash.startsWith('#scenario='), `location.hash is #scenario=... (${hash.slice(0, 40)})`);
    assert.deepEqual(scenarioFromLink(hash), s, 'the URL hash and the share link agree');
    const raw = link.slice(link.indexOf('#scenario=') + '#scenario='.length);
    assert.equal(raw, encodeURIComponent(JSON.stringify(s)), 'the hash is encodeURIComponent(JSON.stringify(scenario))');

    const historyLength = await page.evaluate(() => history.length);
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitSummaryCount(page, 3);
    await page.waitForFunction(() => {
      try {
        return $linkScenario(location.hash).starts.length === 3;
      } catch { return false; }
    }, null, { timeout: UPDATE_TIMEOUT });
    assert.deepEqual(scenarioFromLink(await page.evaluate(() => location.href)), scenarioFromLink(await shareLink(page)),
      'after a preset change the hash and the share link still agree');
    const hashBefore = await page.evaluate(() => location.hash);
    await handle(page, 'robot-0-position').focus();
    await page.keyboard.press('ArrowUp');
    await page.waitForFunction((h) => location.hash !== h, hashBefore, { timeout: UPDATE_TIMEOUT });
    assert.equal(await page.evaluate(() => history.length), historyLength,
      'the hash is replaced (history.replaceState), not pushed: history.length stays');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a moved robot survives the round trip through a share link', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const before = await summaries(page);
    const link0 = await shareLink(page);
    await handle(page, 'robot-2-position').focus();
    await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('Shift+ArrowRight');
    await waitSummaryChange(page, 2, before[2]);
    // The share link is written a moment after each press: wait for the one with both moves
    // (Shift+arrow moves 0.25 m; a moved start is stored as a world pose).
    const s0 = (await resolveStarts(page, scenarioFromLink(link0)))[2];
    const linkStart2 = () => {
      try {
        return $linkScenario($lab('[data-testid="share-link"]').value).starts[2];
      } catch { return null; }
    };
    await waitForState(page, 'a share link with robot 2 moved 0.25 m up and 0.25 m right', ({ x, y }) => {
      let s;
      try {
        s = $linkScenario($lab('[data-testid="share-link"]').value).starts[2];
      } catch { return false; }
      return Math.abs(s.x - x) < 0.002 && Math.abs(s.y - y) < 0.002;
    }, { x: s0.x + 0.25, y: s0.y + 0.25 }, { show: linkStart2 });
    // The summaries were redrawn by each press, before its share link was written.
    const runs = await summaries(page);
    const link = await shareLink(page);
    assert.notEqual(link, link0, 'the share link changed with the scene');
    // The page writes its hash at most every 100 ms while edits stream in: wait for the last.
    await waitForState(page, 'the URL hash to show the share link\'s scenario',
      (l) => location.hash === l.slice(l.indexOf('#')), link);
    assert.deepEqual(scenarioFromLink(await page.evaluate(() => location.href)), scenarioFromLink(link),
      'the URL hash follows the edit');
    const fresh = await openFresh(link, 8);
    assert.deepEqual(fresh.restored, scenarioFromLink(link), 'the fresh page restores the same scenario');
    assert.deepEqual(fresh.runs.map((r) => r.time), runs.map((r) => r.time), 'data-time of every robot matches');
    assert.deepEqual(fresh.runs, runs, 'every summary attribute matches');
    assert.equal(fresh.alert, '', 'no alert for a good link');
    assert.deepEqual(fresh.errors, [], 'no console errors on the restored page');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a share link carries the moment shown: the time paused at, the selected robot and a zoomed view', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const link0 = await shareLink(page);
    assert.doesNotMatch(link0, /&(t|robot|group|view)=/, 'the default moment adds nothing');
    // Select robot 3 by its card, scrub to 12.5 s, zoom in once.
    await page.locator('[data-testid="run-summary"][data-index="3"]').click();
    await page.locator('[data-testid="scrub"]').fill('12.5');
    await page.locator('[data-testid="zoom-in"]').click();
    await waitForState(page, 'the link of the moment', () => /&t=12\.5&robot=3&view=[-0-9.e]+(,[-0-9.e]+){3}$/.test($lab('[data-testid="share-link"]').value));
    const link = await shareLink(page);
    assert.deepEqual(scenarioFromLink(link), scenarioFromLink(link0), 'the same scenario');
    // The address follows, so that a reload or a bookmark opens there too.
    await waitForState(page, 'the address with the moment', (l) => location.hash === l.slice(l.indexOf('#')), link);
    const shown = await page.evaluate(() => {
      const { view } = document.querySelector('pathmanifold-lab').store.state;
      const canvas = $lab('[data-testid="world"]').getBoundingClientRect();
      return { cx: view.cx, cy: view.cy, w: canvas.width / view.scale, h: canvas.height / view.scale };
    });
    // Opened in a window of another size, the link shows that moment, the box in view whole.
    const fresh = await launchProfile({ width: 1000, height: 900 });
    try {
      const q = await openPage(fresh.context, link);
      await waitSummaryCount(q.page, 8);
      await waitForState(q.page, 'the moment applied', () => {
        const s = document.querySelector('pathmanifold-lab').store.state;
        return s.time === 12.5 && s.selected.index === 3 && s.view.moved && !s.view.box;
      });
      const opened = await q.page.evaluate(() => {
        const { view } = document.querySelector('pathmanifold-lab').store.state;
        const canvas = $lab('[data-testid="world"]').getBoundingClientRect();
        return { cx: view.cx, cy: view.cy, w: canvas.width / view.scale, h: canvas.height / view.scale, rendered: $lab('[data-testid="world"]').dataset.renderedTime };
      });
      assert.ok(Math.abs(opened.cx - shown.cx) < 1e-3 * shown.w && Math.abs(opened.cy - shown.cy) < 1e-3 * shown.h, `the same centre (${JSON.stringify(opened)} against ${JSON.stringify(shown)})`);
      assert.ok(opened.w >= shown.w * 0.999 && opened.h >= shown.h * 0.999, 'the whole box in view');
      assert.ok(Math.abs(opened.w - shown.w) < 1e-3 * shown.w || Math.abs(opened.h - shown.h) < 1e-3 * shown.h, 'and no more than fits it');
      assert.equal(await q.page.locator('[data-testid="run-summary"][data-index="3"]').getAttribute('class').then((c) => c.includes('selected')), true, 'robot 3\'s card is the selected one');
      assert.equal(await alertText(q.page), '');
      // Its address keeps the moment (the box is the one this window shows, as wide or as tall).
      const view = link.slice(link.indexOf('&view='));
      await waitForState(q.page, 'the opened address with the link\'s own moment', (v) => location.hash.endsWith(`&t=12.5&robot=3${v}`), view);
      assert.ok((await shareLink(q.page)).endsWith(view), 'and its share link passes the link\'s box on unchanged (a window of another shape fits a larger one)');
      assert.deepEqual(q.errors, [], problems(q));
      // A moment naming what the scenario does not have: said, the rest shown.
      const bad = link.replace('robot=3', 'robot=9').replace('t=12.5', 't=500').replace(/view=[^&]*/, 'view=1,2');
      const r = await openPage(fresh.context, bad);
      await waitSummaryCount(r.page, 8);
      await waitForState(r.page, 'the moment\'s notice', () => /The link's moment/.test($lab('[data-testid="notice"]').textContent));
      const notice = await r.page.locator('[data-testid="notice"]').textContent();
      assert.match(notice, /robot=9: the scenario has 8 robots, 0 to 7; robot 0 is selected/);
      assert.match(notice, /t=500 is after the runs' end; shown at their end, 46\.65 s/);
      assert.match(notice, /view=1,2 is not a view .*; the whole scene is shown/);
      const state = await r.page.evaluate(() => { const s = document.querySelector('pathmanifold-lab').store.state; return { t: s.time, index: s.selected.index, moved: s.view.moved }; });
      assert.deepEqual({ index: state.index, moved: state.moved }, { index: 0, moved: false });
      assert.ok(Math.abs(state.t - 46.65) < 0.01, `at the runs' end (${state.t})`);
      assert.equal(await alertText(r.page), '', 'no alert: the scenario opened');
      assert.deepEqual(r.errors, [], problems(r));
    } finally {
      await fresh.close();
    }
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a share link carries what is drawn over the runs: the overlays and the paths\' colours', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const link0 = await shareLink(page);
    assert.doesNotMatch(link0, /&(show|colors)=/, 'Fig. 5 as it opens adds nothing');
    // Edited, Fig. 5 is a custom scenario, which a lab opens without the geometry overlay:
    // the link carries the overlay Fig. 5 turned on, so that its receiver sees what was seen
    // (found by a review).
    const vMax = page.locator('[data-testid="panel"] [name="limits.v_max"]');
    await vMax.fill('0.4');
    await vMax.dispatchEvent('change');
    await waitForState(page, 'the edited link with the geometry overlay', () => /&show=manifold,geometry$/.test($lab('[data-testid="share-link"]').value));
    const edited = await openPage(env.context, await shareLink(page));
    await waitSummaryCount(edited.page, 8);
    await waitForState(edited.page, 'the receiver sees the geometry overlay', () => {
      const { show, preset } = document.querySelector('pathmanifold-lab').store.state;
      return preset === 'custom' && show.geometry && show.manifold;
    });
    await edited.page.close();
    await page.keyboard.press('Control+z');
    await waitForState(page, 'Fig. 5 again, its link bare', (link0) => $lab('[data-testid="share-link"]').value === link0, link0);
    // Fig. 5 opens with the geometry overlay on: turned off, with the manifold circles, and
    // the paths coloured by robot.
    await page.locator('[data-testid="panel"] [name="show.geometry"]').uncheck();
    await page.locator('[data-testid="panel"] [name="show.manifold"]').uncheck();
    await page.locator('[data-testid="panel"] [name="show.colors"]').selectOption('robot');
    await waitForState(page, 'the link of what is shown', () => $lab('[data-testid="share-link"]').value.endsWith('&show=none&colors=robot'));
    await page.locator('[data-testid="panel"] [name="show.zones"]').check();
    await waitForState(page, 'the link with the zones', () => $lab('[data-testid="share-link"]').value.endsWith('&show=zones&colors=robot'));
    const link = await shareLink(page);
    // Another preset keeps what the user chose to draw, and its link says so.
    await page.locator('[data-testid="preset"]').selectOption('fig6');
    await waitForState(page, 'Fig. 6\'s link with the overlays chosen', () => {
      const l = $lab('[data-testid="share-link"]').value;
      return document.querySelector('pathmanifold-lab').store.state.preset === 'fig6' && l.endsWith('&show=geometry,zones&colors=robot');
    });
    const q = await openPage(env.context, link);
    await waitSummaryCount(q.page, 8);
    // (The preset's own choice, the geometry on, gives way to the link's.)
    await waitForState(q.page, 'the link\'s overlays', () => {
      const { show, zoneMap } = document.querySelector('pathmanifold-lab').store.state;
      return JSON.stringify(show) === JSON.stringify({ manifold: false, zones: true, geometry: false, colors: 'robot' }) && Boolean(zoneMap);
    });
    assert.equal(await q.page.locator('[data-testid="panel"] [name="show.colors"]').inputValue(), 'robot');
    assert.equal(await alertText(q.page), '');
    await q.page.close();
    // A link's colours alone leave the overlays to the lab (Fig. 5: the geometry on).
    const c = await openPage(env.context, link0 + '&colors=robot');
    await waitSummaryCount(c.page, 8);
    await waitForState(c.page, 'the colours, and the preset\'s own overlays', () => {
      const { show } = document.querySelector('pathmanifold-lab').store.state;
      return JSON.stringify(show) === JSON.stringify({ manifold: true, zones: false, geometry: true, colors: 'robot' })
        && $lab('[data-testid="share-link"]').value.endsWith('#' + location.hash.slice(1)) && location.hash.endsWith('&colors=robot');
    });
    await c.page.close();
    // A part that names no overlay is said, and the lab's own choice shown.
    const bad = link0 + '&show=geometry,circles&colors=rainbow';
    const r = await openPage(env.context, bad);
    await waitSummaryCount(r.page, 8);
    await waitForState(r.page, 'the moment\'s notice', () => /The link's moment/.test($lab('[data-testid="notice"]').textContent));
    const notice = await r.page.locator('[data-testid="notice"]').textContent();
    assert.match(notice, /show=geometry,circles: "circles" names no overlay \(show= lists manifold, geometry and zones, or says none\); the lab's own choice is shown/);
    assert.match(notice, /colors=rainbow names no path colouring \(colors=kappa or colors=robot\)/);
    const shown = await r.page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.show);
    assert.deepEqual(shown, { manifold: true, zones: false, geometry: true, colors: 'kappa' });
    assert.deepEqual(r.errors, [], problems(r));
    await r.page.close();
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a fig6 share link restores three robots', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitSummaryCount(page, 3);
    await page.waitForFunction(() => {
      try {
        return $linkScenario($lab('[data-testid="share-link"]').value).starts.length === 3;
      } catch { return false; }
    }, null, { timeout: UPDATE_TIMEOUT });
    const runs = await summaries(page);
    const fresh = await openFresh(await shareLink(page), 3);
    assert.deepEqual(fresh.runs, runs, 'the three summaries match');
    assert.equal(fresh.restored.task?.type, 'trajectory');
    await page.close();
  });

  const badLinks = [
    ['not JSON', () => `${env.base}#scenario=%7Bnot-json`, /not valid JSON/],
    // A link its course page or mail cut short (a review: it read "Unterminated string in JSON").
    ['a scenario cut off', () => `${env.base}#scenario=${encodeURIComponent('{"name":"Posture regulation","starts":[{"x":1,"y":2')}`, /stops short after 51 characters, as a link cut off on its way does; copy the whole link again/],
    ['sim.dt = 5', async () => {
      const p = await openPage(env.context, env.base);
      const s = scenarioFromLink(await shareLink(p.page));
      await p.page.close();
      s.sim = { ...(s.sim ?? {}), dt: 5 };
      return `${env.base}#scenario=${encodeURIComponent(JSON.stringify(s))}`;
    }, /dt/],
    ['an unknown field', async () => {
      const p = await openPage(env.context, env.base);
      const s = scenarioFromLink(await shareLink(p.page));
      await p.page.close();
      s.bogus_field = 1;
      return `${env.base}#scenario=${encodeURIComponent(JSON.stringify(s))}`;
    }, /bogus_field/],
  ];

  for (const [what, makeLink, mentions] of badLinks) {
    it(`a share link with ${what} shows an alert and the page keeps working`, async () => {
      const link = await makeLink();
      const p = await openPage(env.context, link, { waitReady: false });
      const { page } = p;
      await page.waitForFunction(() => $$lab('[role="alert"]')
        .some((el) => el.textContent.trim().length > 0), null, { timeout: READY_TIMEOUT });
      const message = await alertText(page);
      assert.ok(message.length >= 8, `a visible, readable message in [role=alert]: "${message}"`);
      assert.doesNotMatch(message, /\[object |undefined|^Error$/, `the message is readable: "${message}"`);
      if (mentions) assert.match(message, mentions, `the message names the bad field: "${message}"`);
      if (what === 'not JSON') await screenshot(page, 'desktop-bad-link.png');
      // The default scene is still rendered.
      await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: READY_TIMEOUT });
      assert.ok(await page.locator('canvas[data-testid="world"]').isVisible(), 'the canvas is still shown');
      await waitSummaryCount(page, 8);
      for (const r of await summaries(page)) assert.equal(r.converged, 'true', `default robot ${r.index} rendered`);
      // Presets still work, and choosing one clears the alert.
      await page.selectOption('[data-testid="preset"]', 'fig6');
      await waitSummaryCount(page, 3);
      assert.equal(await page.locator('canvas[data-testid="world"]').count(), 1);
      await waitForState(page, 'the alert to clear', () => $$lab('[role="alert"]')
        .every((el) => el.textContent.trim() === '' || el.hidden || getComputedStyle(el).display === 'none'),
      null, { show: () => $lab('[role="alert"]')?.textContent });
      assert.equal(await alertText(page), '', 'the alert clears once a good scenario is shown');
      assert.deepEqual(p.pageErrors, [], 'no uncaught exceptions');
      await page.close();
    });
  }
});
