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
        return JSON.parse(decodeURIComponent(location.hash.slice('#scenario='.length))).starts.length === 3;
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
        return JSON.parse(decodeURIComponent($lab('[data-testid="share-link"]').value.split('#scenario=')[1])).starts[2];
      } catch { return null; }
    };
    await waitForState(page, 'a share link with robot 2 moved 0.25 m up and 0.25 m right', ({ x, y }) => {
      let s;
      try {
        s = JSON.parse(decodeURIComponent($lab('[data-testid="share-link"]').value.split('#scenario=')[1])).starts[2];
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

  it('a fig6 share link restores three robots', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitSummaryCount(page, 3);
    await page.waitForFunction(() => {
      try {
        return JSON.parse(decodeURIComponent($lab('[data-testid="share-link"]').value
          .split('#scenario=')[1])).starts.length === 3;
      } catch { return false; }
    }, null, { timeout: UPDATE_TIMEOUT });
    const runs = await summaries(page);
    const fresh = await openFresh(await shareLink(page), 3);
    assert.deepEqual(fresh.runs, runs, 'the three summaries match');
    assert.equal(fresh.restored.task?.type, 'trajectory');
    await page.close();
  });

  const badLinks = [
    ['not JSON', () => `${env.base}#scenario=%7Bnot-json`, null],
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
