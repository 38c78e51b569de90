// Embed mode and the narrow (phone) layout.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  openPage, openClockedPage, runFrames, waitForState, waitCanvasSized, twoFrames, summaries, waitSummaryChange, handle, centre, screenshot, problems, alertText,
  DESKTOP, NARROW, useBrowser, finger,
} from './helpers.mjs';

/** Asserts every handle's centre lies over the world canvas. */
async function handlesOverCanvas(page, label) {
  const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
  const names = await page.$$eval('[data-handle]', (els) => els.map((el) => el.dataset.handle));
  assert.ok(names.length >= 18, `${label}: goal and eight robots have handles (${names.length})`);
  for (const name of names) {
    const c = await centre(handle(page, name));
    assert.ok(c.x >= canvas.x - 1 && c.x <= canvas.x + canvas.width + 1 && c.y >= canvas.y - 1
      && c.y <= canvas.y + canvas.height + 1,
    `${label}: ${name} at (${c.x.toFixed(0)}, ${c.y.toFixed(0)}) is over the canvas ${JSON.stringify(canvas)}`);
    const hit = await page.evaluate(({ x, y }) => {
      const el = $labAt(x, y);
      return el?.closest('[data-handle]')?.dataset.handle ?? `${el?.tagName} ${el?.className}`;
    }, c);
    assert.equal(hit, name, `${label}: nothing covers ${name} at its centre`);
  }
}

/** Asserts the play controls are visible and lie entirely inside the viewport (an embed frame does not scroll). */
async function controlsInView(page, viewport, label) {
  for (const id of ['play', 'reset', 'scrub', 'speed']) {
    const el = page.locator(`[data-testid="${id}"]`);
    assert.ok(await el.isVisible(), `${label}: [data-testid="${id}"] visible`);
    const b = await el.boundingBox();
    assert.ok(b.x >= -1 && b.y >= -1 && b.x + b.width <= viewport.width + 1 && b.y + b.height <= viewport.height + 1,
      `${label}: [data-testid="${id}"] lies inside the ${viewport.width}x${viewport.height} frame (${JSON.stringify(b)})`);
  }
  const size = await page.evaluate(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
  assert.ok(size.w <= viewport.width + 1 && size.h <= viewport.height + 1,
    `${label}: the embed page fits its frame without scrolling (scroll size ${size.w}x${size.h})`);
}

describe('embed mode', () => {
  const env = useBrowser();

  it('?embed=1 hides the panel and the plots and shows the canvas and play', async () => {
    // On the fake clock (openClockedPage), so that playing is measured in page time.
    const p = await openClockedPage(`${env.base}?embed=1`);
    const { page } = p;
    try {
      await screenshot(page, 'desktop-embed.png');
      assert.equal(await page.locator('[data-testid="panel"]').isVisible(), false, 'panel hidden');
      assert.equal(await page.locator('[data-testid="plots"]').isVisible(), false, 'plots hidden');
      assert.ok(await page.locator('canvas[data-testid="world"]').isVisible(), 'canvas visible');
      assert.ok(await page.locator('[data-testid="play"]').isVisible(), 'play visible');
      assert.equal(await alertText(page), '', 'no message in [role=alert]');
      const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
      assert.ok(canvas.width >= DESKTOP.width / 2, `the canvas takes most of the width (${canvas.width}px)`);
      await controlsInView(page, DESKTOP, 'embed 1280x800');
      // Play still works in embed mode: 25 frames are 0.4 s of page time.
      const scrub = page.locator('[data-testid="scrub"]');
      await page.click('[data-testid="reset"]');
      const v0 = Number(await scrub.inputValue());
      await page.click('[data-testid="play"]');
      await runFrames(page, 25);
      const speed = Number(await page.locator('[data-testid="speed"]').inputValue());
      const v1 = Number(await scrub.inputValue());
      assert.ok(Math.abs(v1 - v0 - 0.4 * speed) <= 0.01, `0.4 s of page time play ${0.4 * speed} s at speed ${speed} (${v0} -> ${v1})`);
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });

  it('the embed view in a small frame (360x740) keeps the canvas in view', async () => {
    const p = await openPage(env.context, `${env.base}?embed=1`, { viewport: NARROW });
    const { page } = p;
    await screenshot(page, 'narrow-360-embed.png');
    const box = await page.locator('canvas[data-testid="world"]').boundingBox();
    assert.ok(box.x >= -1 && box.x + box.width <= NARROW.width + 1, `canvas fits the width (${box.x}, ${box.width})`);
    assert.ok(await page.locator('[data-testid="play"]').isVisible(), 'play visible');
    assert.equal(await page.locator('[data-testid="panel"]').isVisible(), false, 'panel hidden');
    assert.equal(await page.locator('[data-testid="plots"]').isVisible(), false, 'plots hidden');
    const sw = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(sw <= NARROW.width + 1, `no horizontal scrollbar (scrollWidth ${sw})`);
    await controlsInView(page, NARROW, 'embed 360x740');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('narrow window (360 px)', () => {
  const env = useBrowser(NARROW);

  it('has no horizontal scrollbar, shows the canvas, and its handles still work', async () => {
    const p = await openPage(env.context, env.base, { viewport: NARROW });
    const { page } = p;
    await screenshot(page, 'narrow-360.png');
    await screenshot(page, 'narrow-360-full.png', { fullPage: true });
    const sw = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(sw <= NARROW.width + 1, `document.documentElement.scrollWidth ${sw} <= ${NARROW.width + 1}`);
    const canvas = page.locator('canvas[data-testid="world"]');
    assert.ok(await canvas.isVisible(), 'canvas visible');
    const box = await canvas.boundingBox();
    assert.ok(box.x >= -1 && box.x + box.width <= NARROW.width + 1, `canvas fits the width (x ${box.x}, w ${box.width})`);
    assert.ok(box.width >= 0.8 * NARROW.width, `canvas uses the width (${box.width}px)`);
    assert.ok(box.height >= 150, `canvas is tall enough to use (${box.height}px)`);
    await handlesOverCanvas(page, '360 px');
    assert.equal(await alertText(page), '', 'no message in [role=alert]');
    // Elements sticking out to the right (hidden by an overflow rule they would still be cut off).
    const wide = await page.evaluate((w) => [...document.querySelectorAll('body *'), ...$$lab('*')]
      .filter((el) => {
        const r = el.getBoundingClientRect();
        const s = getComputedStyle(el);
        return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && r.right > w + 1 && !el.closest('[data-handle]');
      })
      .filter((el, _, all) => !all.some((o) => o !== el && o.contains(el)))
      .map((el) => `${el.tagName.toLowerCase()}${el.dataset.testid ? `[data-testid=${el.dataset.testid}]` : ''}${el.id ? `#${el.id}` : ''}${el.className && typeof el.className === 'string' ? `.${el.className.split(' ').join('.')}` : ''} right=${Math.round(el.getBoundingClientRect().right)}`),
    NARROW.width);
    assert.deepEqual(wide, [], 'no element extends past the right edge of a 360 px window');
    // Handles still take focus and respond to the keyboard.
    const before = await summaries(page);
    const h = handle(page, 'robot-0-position');
    await h.focus();
    assert.equal(await page.evaluate(() => $labActive()?.dataset?.handle), 'robot-0-position');
    await page.keyboard.press('Shift+ArrowDown');
    await waitSummaryChange(page, 0, before[0]);
    assert.ok(await page.locator('[data-testid="panel"]').isVisible(), 'the panel is still there (below or beside)');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the links under the view go to each section, and "↑ View" comes back once the view is scrolled away', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const jump = page.locator('[data-testid="jump"]');
    const back = page.locator('[data-testid="jump-view"]');
    assert.ok(await jump.isVisible(), 'the links are shown on a phone');
    assert.ok((await jump.boundingBox()).y + 30 < NARROW.height, 'in the first screen, under the play controls');
    assert.equal(await back.isVisible(), false, 'no "↑ View" while the view is on screen');
    // Every run in and its notes shown (Fig. 5's κmax note above the sections): the column's
    // layout is final before the jumps.
    await waitForState(page, 'every run in, the κmax note shown', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && state.results.edit === state.edit && !$lab('[data-testid="kappa-note"]').hidden;
    });
    // (At the top of the screen, or as near as the end of the page lets it come.)
    const onScreen = (id) => waitForState(page, `${id} at the top of the screen`, (id) => {
      const r = $lab(`[data-testid="${id}"]`).getBoundingClientRect();
      const end = scrollY + innerHeight >= document.documentElement.scrollHeight - 1;
      return Math.abs(r.top) < 2 || (end && r.top >= 0 && r.top < innerHeight / 2);
    }, id, { show: (id) => ({ top: $lab(`[data-testid="${id}"]`).getBoundingClientRect().top, scrollY, height: document.documentElement.scrollHeight, focus: $labActive()?.dataset.testid }) });
    for (const [to, label] of [['panel', 'Parameters'], ['plots', 'Plots'], ['phase-portrait', 'Phase portrait']]) {
      await jump.getByRole('button', { name: label, exact: true }).click();
      await onScreen(to);
      await waitForState(page, '"↑ View" shown', () => !$lab('[data-testid="jump-view"]').hidden);
      assert.ok(await back.isVisible(), `"↑ View" shown at ${label}`);
      const b = await back.boundingBox();
      assert.ok(b.y + b.height <= NARROW.height && b.x + b.width <= NARROW.width, `"↑ View" inside the screen (${JSON.stringify(b)})`);
      await back.click();
      await waitForState(page, 'the view back on screen', () => {
        const r = $lab('canvas[data-testid="world"]').getBoundingClientRect();
        return r.top >= -1 && r.bottom <= innerHeight + 1 && $lab('[data-testid="jump-view"]').hidden;
      });
    }
    // A section the `controls` attribute leaves out has no link.
    await page.evaluate(() => document.querySelector('pathmanifold-lab').setAttribute('controls', 'parameters transport plots'));
    await waitForState(page, 'the links of the sections left out hidden', () => $$lab('[data-testid="jump"] button').filter((b) => !b.hidden).map((b) => b.dataset.to).join() === 'panel,plots');
    // On a desktop the parameters sit beside the view: no links.
    await page.setViewportSize(DESKTOP);
    await waitForState(page, 'the links gone on a desktop', () => !$lab('[data-testid="jump"]').checkVisibility());
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the law panel\'s substituted lines fit a phone: a result that does not fit wraps under its sum', async () => {
    // Path following at t = 10 s: "= 0.3000 tanh(0.2694) + 0.1447 · cos(−0.01070) = 0.2236 m/s"
    // ran 10 px past the panel, its unit out of sight until the reader scrolled sideways.
    const p = await openPage(env.context, env.base, { viewport: NARROW });
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'path');
    await waitForState(page, 'the path preset run', () => document.querySelector('pathmanifold-lab').store.state.results?.complete
      && document.querySelector('pathmanifold-lab').store.state.base === 'path');
    await page.evaluate(() => document.querySelector('pathmanifold-lab').store.update({ time: 10 }));
    await waitForState(page, 'the law at t = 10 s', () => Math.abs(Number($lab('[data-testid="law"]')?.dataset.t) - 10) < 0.1
      && $lab('[data-testid="law"]').dataset.vr !== undefined);
    const fit = await page.evaluate(() => {
      const body = $lab('[data-testid="law"] .law-body');
      const right = body.getBoundingClientRect().right;
      const out = $$lab('[data-testid="law"] .law-body math').filter((m) => m.getBoundingClientRect().right > right + 0.5);
      return { scroll: body.scrollWidth, width: body.clientWidth, out: out.map((m) => m.textContent) };
    });
    assert.ok(fit.scroll <= fit.width, `the law's lines fit its panel (${fit.scroll} > ${fit.width} px)`);
    assert.deepEqual(fit.out, [], 'no formula runs past the panel');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the commands plot marks 0 and ±κmax on its κ axis on a phone', async () => {
    // uPlot's own steps left the phone's short plot a single κ tick, 0.
    const p = await openPage(env.context, env.base, { viewport: NARROW });
    const { page } = p;
    await waitForState(page, 'the κ ticks drawn', () => $lab('[data-plot="commands"]')?.dataset.kappaTicks);
    const ticks = (await page.locator('[data-plot="commands"]').getAttribute('data-kappa-ticks')).split(' ').map(Number);
    for (const want of [-3, 0, 3]) assert.ok(ticks.includes(want), `κ ticks ${ticks} include ${want}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the log plot of e ticks whole decades only on a phone, its labels read as numbers', async () => {
    // uPlot's own log ticks put grid lines at 2 … 9 of every decade, which drew as grey bands.
    const p = await openPage(env.context, env.base, { viewport: NARROW });
    const { page } = p;
    await waitForState(page, 'the e ticks drawn', () => $lab('[data-plot="error"]')?.dataset.eTicks);
    // One label a tick; uPlot leaves some blank where the short plot has no room for them all.
    const all = (await page.locator('[data-plot="error"]').getAttribute('data-e-ticks')).split(' ');
    assert.ok(all.length >= 2 && all.length <= 6, `2 to 6 ticks: ${all}`);
    const labels = all.filter(Boolean);
    assert.ok(labels.length >= 2, `at least two ticks labelled: ${all}`);
    const exps = labels.map((l) => Math.log10(Number(l)));
    for (const [i, e] of exps.entries()) assert.ok(Math.abs(e - Math.round(e)) < 1e-9, `tick ${labels[i]} is a power of ten (${all})`);
    const steps = new Set(exps.slice(1).map((e, i) => Math.round(e - exps[i])));
    assert.equal(steps.size, 1, `the labels evenly spaced in decades: ${all}`);
    for (const l of labels) assert.match(l, /^(1000|100|10|1|0\.1|0\.01|0\.001|1e-?\d+)$/, `tick "${l}" reads as 1, 0.1 or 1e-4`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('resizing the window keeps the handles on the drawing and raises no error', async () => {
    const p = await openPage(env.context, env.base, { viewport: DESKTOP });
    const { page } = p;
    await handlesOverCanvas(page, '1280 px');
    await page.setViewportSize(NARROW);
    // Wait until the canvas has been redrawn at its new size (the resize observer runs a frame
    // later; the view records the size it drew at), and that frame is on screen.
    await waitForState(page, 'the canvas laid out for 360 px',
      () => $lab('canvas[data-testid="world"]').getBoundingClientRect().right <= 361);
    await waitCanvasSized(page);
    await twoFrames(page);
    await screenshot(page, 'narrow-360-resized.png');
    assert.equal(await alertText(page), '', 'no message in [role=alert] after resizing');
    const sw = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(sw <= NARROW.width + 1, `no horizontal scrollbar after resizing (scrollWidth ${sw})`);
    // The handles still sit on the drawing: robots i and i+4 are opposite each other round the goal.
    const goal = await centre(handle(page, 'goal-position'));
    for (let i = 0; i < 4; i++) {
      const a = await centre(handle(page, `robot-${i}-position`));
      const b = await centre(handle(page, `robot-${i + 4}-position`));
      assert.ok(Math.hypot((a.x + b.x) / 2 - goal.x, (a.y + b.y) / 2 - goal.y) < 4,
        `after resizing the goal handle is midway between robots ${i} and ${i + 4} (${JSON.stringify({ goal, a, b })})`);
    }
    const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
    assert.ok(goal.x >= canvas.x && goal.x <= canvas.x + canvas.width, 'the goal handle is over the resized canvas');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('the full lab on a touch screen', () => {
  const env = useBrowser(NARROW, { hasTouch: true });
  const state = (page) => page.evaluate(() => {
    const { state: s } = document.querySelector('pathmanifold-lab').store;
    return { scroll: window.scrollY, view: { cx: s.view.cx, cy: s.view.cy, scale: s.view.scale }, start: { ...s.doc.starts[1] } };
  });
  const pagePans = () => $lab('.world-wrap').classList.contains('page-pans');
  /** A point of the view (viewport px) on its ground, no handle or control over it. */
  const ground = (page) => page.evaluate(() => {
    const r = $lab('canvas.world').getBoundingClientRect();
    for (let fy = 0.9; fy > 0.3; fy -= 0.05) {
      for (let fx = 0.1; fx < 0.95; fx += 0.05) {
        const x = r.x + fx * r.width, y = r.y + fy * r.height;
        if ($labAt(x, y)?.matches('canvas.world')) return { x, y };
      }
    }
    return null;
  });

  it('in one column a swipe on the view scrolls the page until a tap gives the view the gestures, and a handle takes one finger any way', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const { swipe } = await finger(env.context, page);
    await waitForState(page, 'at 360 px the page has the swipes', pagePans);
    const at = await ground(page);
    assert.ok(at, 'a point of the view with nothing over it');
    const s0 = await state(page);
    assert.equal(s0.scroll, 0);

    await swipe(at.x, at.y, 0, -200);
    await waitForState(page, 'the swipe scrolled the page', () => window.scrollY > 0);
    assert.deepEqual((await state(page)).view, s0.view, 'the swipe did not pan the view');
    const hint = page.locator('[data-testid="wheel-hint"]');
    assert.match(await hint.textContent(), /scrolls the page: tap the view to pan it$/, 'a hint says to tap the view');

    await page.evaluate(() => window.scrollTo(0, 0));
    await waitForState(page, 'the page back at the top', () => window.scrollY === 0);
    // Straight up from robot 1's handle: a swipe the page would take, but the robot moves.
    const h1 = await centre(handle(page, 'robot-1-position'));
    await swipe(h1.x, h1.y, 0, -60);
    await waitForState(page, 'robot 1 moved and its runs in', (before) => {
      const { state: s } = document.querySelector('pathmanifold-lab').store;
      return !s.dragging && JSON.stringify(s.doc.starts[1]) !== before && s.results?.complete && s.results.edit === s.edit;
    }, JSON.stringify(s0.start));
    const s1 = await state(page);
    assert.equal(s1.scroll, 0, 'the drag from a handle did not scroll the page');
    assert.deepEqual(s1.view, s0.view, 'nor did it pan the view');

    await page.touchscreen.tap(at.x, at.y);
    await waitForState(page, 'the tap gave the view the gestures', () => !$lab('.world-wrap').classList.contains('page-pans'));
    await swipe(at.x, at.y, 0, -120);
    await waitForState(page, 'one finger panned the view', (cy) => document.querySelector('pathmanifold-lab').store.state.view.cy !== cy, s0.view.cy);
    assert.equal((await state(page)).scroll, 0, 'and the page did not scroll');
    await page.locator('[name="limits.v_max"]').tap();
    await waitForState(page, 'a tap in the panel gave the page the swipes back', () => $lab('.world-wrap').classList.contains('page-pans'));
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('beside its panel (a tablet, 1280 px) one finger pans the view at once', async () => {
    const p = await openPage(env.context, env.base, { viewport: DESKTOP });
    const { page } = p;
    const { swipe } = await finger(env.context, page);
    await waitForState(page, 'the view has the gestures', () => !$lab('.world-wrap').classList.contains('page-pans'));
    const at = await ground(page);
    const s0 = await state(page);
    await swipe(at.x, at.y, 0, -120);
    await waitForState(page, 'one finger panned the view', (cy) => document.querySelector('pathmanifold-lab').store.state.view.cy !== cy, s0.view.cy);
    assert.equal((await state(page)).scroll, s0.scroll, 'the page did not scroll');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('the panel beside the view (1280 x 800)', () => {
  const env = useBrowser();

  it('a wheel over the panel reaches its last line: at the panel\'s end the page scrolls on', async () => {
    // Found by a review: the sticky panel starts below the header, so its end (the Share &
    // export box) lay under the screen's edge, and wheeling over it stopped at the panel's end.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await waitForState(page, 'the runs in', () => document.querySelector('pathmanifold-lab').store.state.results?.complete);
    const box = await page.locator('[data-testid="panel"]').boundingBox();
    assert.ok(box.y + box.height > DESKTOP.height, `at the page's top the panel runs past the screen (${box.y + box.height} px)`);
    await page.mouse.move(box.x + box.width / 2, box.y + 200);
    const end = () => page.evaluate(() => {
      const panel = $lab('[data-testid="panel"]');
      const last = panel.lastElementChild.getBoundingClientRect();
      return { bottom: last.bottom, atEnd: panel.scrollTop + panel.clientHeight >= panel.scrollHeight - 1 };
    });
    // Each wheel waits until it moved the panel's content or the page (a wheel at both ends
    // moves neither: then the page's end is reached too).
    const where = () => page.evaluate(() => [$lab('[data-testid="panel"]').scrollTop, window.scrollY]);
    let seen = await end();
    for (let i = 0; i < 30 && !(seen.atEnd && seen.bottom <= DESKTOP.height); i++) {
      const before = await where();
      await page.mouse.wheel(0, 200);
      await waitForState(page, 'the wheel scrolled the panel or the page', (b) => {
        const now = [$lab('[data-testid="panel"]').scrollTop, window.scrollY];
        return now[0] !== b[0] || now[1] !== b[1];
      }, before);
      seen = await end();
    }
    assert.ok(seen.atEnd && seen.bottom <= DESKTOP.height, `the panel's last line is on screen at its end (${JSON.stringify(seen)})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('full screen', () => {
  const env = useBrowser();

  it('the view\'s full screen button fills the screen with the view and the play controls, and leaves it', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const full = page.locator('[data-testid="fullscreen"]');
    assert.ok(await full.isVisible(), 'the button is shown (the page may go full screen)');
    const before = await page.evaluate(() => ({ h: $lab('canvas[data-testid="world"]').clientHeight, scale: document.querySelector('pathmanifold-lab').store.state.view.scale }));
    await full.click();
    await waitForState(page, 'the stage full screen, the view fitted to it', (h0) => {
      const lab = document.querySelector('pathmanifold-lab');
      const canvas = $lab('canvas[data-testid="world"]');
      return lab.shadowRoot.fullscreenElement === $lab('.stage') && canvas.clientHeight > h0 + 100 && canvas.dataset.renderedSize === `${canvas.clientWidth}x${canvas.clientHeight}`;
    }, before.h);
    assert.equal(await full.getAttribute('aria-pressed'), 'true');
    // Fitted to the larger view (not the old view scaled with it), once its frame is drawn.
    await waitForState(page, 'the view fitted to the full screen', () => {
      const lab = document.querySelector('pathmanifold-lab');
      return Math.abs(lab.store.state.view.scale - lab.world.fitted(true).scale) < 1e-9;
    });
    const inside = await page.evaluate(() => ({ scale: document.querySelector('pathmanifold-lab').store.state.view.scale, play: $lab('[data-testid="play"]').getBoundingClientRect().bottom, screen: innerHeight }));
    assert.ok(inside.scale > before.scale, `the scene larger (${before.scale} -> ${inside.scale} px/m)`);
    assert.ok(inside.play <= inside.screen, `the play controls on the screen (${inside.play} of ${inside.screen} px)`);
    // Fig. 5's κ note under them too, whole (it was cut by the screen's edge), and the view
    // sized again when a message joins it.
    await waitForState(page, 'the κ note on the screen, whole', () => {
      const note = $lab('[data-testid="kappa-note"]');
      return !note.hidden && note.getBoundingClientRect().bottom <= innerHeight;
    }, null, { show: () => [$lab('[data-testid="kappa-note"]').getBoundingClientRect().bottom, innerHeight] });
    await page.evaluate(() => $lab('[data-testid="notice"]').replaceChildren('A notice of the test.'));
    await page.evaluate(() => { $lab('[data-testid="notice"]').hidden = false; });
    await waitForState(page, 'the notice and the κ note on the screen', () => ['notice', 'kappa-note'].every((id) => {
      const r = $lab(`[data-testid="${id}"]`).getBoundingClientRect();
      return r.height > 0 && r.bottom <= innerHeight;
    }));
    await full.click();
    await waitForState(page, 'full screen left', (h0) => !document.querySelector('pathmanifold-lab').shadowRoot.fullscreenElement && $lab('canvas[data-testid="world"]').clientHeight === h0, before.h);
    assert.equal(await full.getAttribute('aria-pressed'), 'false');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});
