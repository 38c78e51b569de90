// The lab in an iframe, as a lecturer embeds it (?embed=1, &caption=, the link's hash) in a
// host page that scrolls: the controls stay in the frame with a bad link's message, the
// caption shows, "Full lab" carries the scenario, "reset to link" goes back after an edit,
// and a plain wheel scrolls the host page while Ctrl + wheel (or a click first) zooms.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { waitForState, scenarioFromLink, screenshot, useBrowser, finger, READY_TIMEOUT } from './helpers.mjs';

/** Opens the embed demo page (embed-demo.html) in `page` and waits until both its labs are ready. */
async function openDemo(page, base) {
  await page.goto(`${base}embed-demo.html`);
  await waitForState(page, 'both labs ready', () => [...document.querySelectorAll('pathmanifold-lab')].every((l) => l.dataset.ready === 'true'),
    null, { timeout: READY_TIMEOUT });
}

const ONE = { starts: [{ x: 2, y: 0, heading: 0 }] };
const link = (doc) => `#scenario=${encodeURIComponent(JSON.stringify(doc))}`;

/**
 * Opens a host page (served at `<base>host.html` by the test) holding the lab in a
 * `w` x `h` iframe at its top left, above 2000 px of text; waits for the lab in the frame.
 */
async function openHost(env, { w, h, src }) {
  const page = await env.context.newPage();
  await page.setViewportSize({ width: Math.max(w, 400), height: 600 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.route(`${env.base}host.html`, (route) => route.fulfill({
    contentType: 'text/html',
    body: `<!doctype html><html><head><meta charset="utf-8"><style>body{margin:0} iframe{display:block;border:0} .notes{height:2000px}</style></head>
<body><iframe src="${src}" width="${w}" height="${h}" title="Path-manifold controller"></iframe><p class="notes">Course notes go on.</p></body></html>`,
  }));
  await page.goto(`${env.base}host.html`);
  const frame = page.frames().find((f) => f !== page.mainFrame());
  await frame.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: READY_TIMEOUT });
  return { page, frame, errors };
}

/** Asserts the play controls (and the embed bar) are visible and inside the w x h frame at the page's top left. */
async function controlsInFrame(frame, w, h, label) {
  for (const id of ['play', 'reset', 'scrub', 'speed', 'open-lab']) {
    const el = frame.locator(`pathmanifold-lab [data-testid="${id}"]`);
    assert.ok(await el.isVisible(), `${label}: ${id} visible`);
    const b = await el.boundingBox();
    assert.ok(b.x >= 0 && b.y >= 0 && b.x + b.width <= w + 0.5 && b.y + b.height <= h + 0.5,
      `${label}: ${id} inside the ${w}x${h} frame (${JSON.stringify(b)})`);
    // Nothing lies over it: the point at its centre hits it.
    const hit = await frame.evaluate(({ x, y, id }) => $labAt(x, y)?.closest(`[data-testid="${id}"]`) !== null, { x: b.x + b.width / 2, y: b.y + b.height / 2, id });
    assert.ok(hit, `${label}: nothing covers ${id}`);
  }
  const scroll = await frame.evaluate(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
  assert.ok(scroll.w <= w + 1 && scroll.h <= h + 1, `${label}: the frame does not scroll (${scroll.w}x${scroll.h})`);
}

describe('the lab in an iframe', () => {
  const env = useBrowser();

  for (const [w, h] of [[720, 480], [360, 240]]) {
    it(`a bad link at ${w}x${h}: the message shows and every control stays in the frame`, async () => {
      const src = `${env.base}?embed=1&caption=${encodeURIComponent('Fig. 5, embedded')}#scenario=%7Bnot-json`;
      const { page, frame, errors } = await openHost(env, { w, h, src });
      await waitForState(frame, 'the message', () => ($lab('[role="alert"]')?.textContent ?? '').includes('could not be opened'));
      assert.ok(await frame.locator('pathmanifold-lab [role="alert"]').isVisible(), 'the message is visible');
      await controlsInFrame(frame, w, h, `${w}x${h}`);
      assert.ok(await frame.locator('pathmanifold-lab canvas[data-testid="world"]').isVisible(), 'the canvas is shown');
      assert.equal(await frame.locator('pathmanifold-lab [data-testid="caption"]').textContent(), 'Fig. 5, embedded', '&caption= shows');
      assert.equal(await frame.locator('pathmanifold-lab [data-testid="reset-link"]').isVisible(), false, 'a bad link has nothing to reset to');
      // Fig. 5's geometry overlay where there is room for its labels; in a small frame,
      // without the Show panel to switch it off, none (its labels covered the robots).
      await waitForState(frame, 'Fig. 5 drawn', () => Boolean(document.querySelector('pathmanifold-lab').store.state.results?.complete));
      assert.equal(await frame.evaluate(() => document.querySelector('pathmanifold-lab').store.state.show.geometry), w >= 720, `the geometry overlay at ${w}x${h}`);
      // At 360 px Play and Reset are their signs alone, and the time slider has room.
      const transport = await frame.evaluate(() => ({ play: $lab('[data-testid="play"]').innerText.trim(), reset: $lab('[data-testid="reset"]').innerText.trim(), scrub: $lab('[data-testid="scrub"]').getBoundingClientRect().width }));
      if (w <= 360) assert.deepEqual([transport.play, transport.reset], ['▶', '❙◀'], 'the signs alone');
      else assert.deepEqual([transport.play, transport.reset], ['▶ Play', 'Reset'], 'the words');
      assert.ok(transport.scrub >= 100, `the time slider is ${transport.scrub} px wide`);
      await screenshot(page, `iframe-${w}x${h}-bad-link.png`, { clip: { x: 0, y: 0, width: w, height: h } });
      // Play still works with the message up.
      await frame.locator('pathmanifold-lab [data-testid="play"]').click();
      await waitForState(frame, 'playing', () => $lab('[data-testid="play"]').getAttribute('aria-label') === 'Pause');
      assert.deepEqual(errors, []);
      await page.close();
    });
  }

  it('?preset= opens a preset without a scenario in the link, &autoplay=1 plays it; a name that is no preset is said', async () => {
    const { page, frame, errors } = await openHost(env, { w: 720, h: 480, src: `${env.base}?embed=1&preset=fig6&autoplay=1` });
    await waitForState(frame, 'Fig. 6 playing', () => {
      const { preset, results, playing, base } = document.querySelector('pathmanifold-lab').store.state;
      return preset === 'fig6' && base === 'fig6' && results?.complete && results.plan.shown === 3 && playing;
    });
    assert.equal(await frame.locator('pathmanifold-lab [role="alert"]').textContent(), '');
    await page.close();
    const bad = await openHost(env, { w: 720, h: 480, src: `${env.base}?embed=1&preset=fig7` });
    await waitForState(bad.frame, 'the message', () => /No preset is named "fig7" \(did you mean fig5\?\)/.test($lab('[role="alert"]')?.textContent ?? ''));
    assert.equal(await bad.frame.evaluate(() => document.querySelector('pathmanifold-lab').store.state.preset), 'fig5', 'Fig. 5 instead');
    assert.deepEqual([...errors, ...bad.errors], []);
    await bad.page.close();
  });

  it('"Full lab" opens the full lab (not the embed view) with the scenario shown', async () => {
    const { page, frame, errors } = await openHost(env, { w: 720, h: 480, src: `${env.base}?embed=1${link(ONE)}` });
    const href = await frame.locator('pathmanifold-lab [data-testid="open-lab"]').getAttribute('href');
    assert.ok(href.startsWith(env.base) && !href.includes('embed'), `the full lab's address: ${href}`);
    assert.deepEqual(scenarioFromLink(href), ONE);
    assert.equal(await frame.locator('pathmanifold-lab [data-testid="open-lab"]').getAttribute('target'), '_blank');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('"reset to link" brings the link\'s scenario back after an edit', async () => {
    const { page, frame, errors } = await openHost(env, { w: 720, h: 480, src: `${env.base}?embed=1${link(ONE)}` });
    await frame.evaluate(() => {
      window.__runs = [];
      document.querySelector('pathmanifold-lab').addEventListener('run', (e) => window.__runs.push(e.detail));
    });
    const reset = frame.locator('pathmanifold-lab [data-testid="reset-link"]');
    assert.ok(await reset.isVisible(), 'beside the play controls');
    assert.ok(await reset.isDisabled(), 'disabled while the scene is the link\'s');
    await frame.locator('pathmanifold-lab [data-handle="robot-0-position"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    await waitForState(frame, 'the moved robot\'s run', () => window.__runs.length === 1);
    const moved = await frame.evaluate(() => window.__runs[0].scenario);
    assert.notDeepEqual(moved, ONE, 'the robot moved');
    await waitForState(frame, 'reset to link enabled', () => !$lab('[data-testid="reset-link"]').disabled);
    await reset.click();
    await waitForState(frame, 'the link\'s scenario re-run', () => window.__runs.length === 2);
    assert.deepEqual(await frame.evaluate(() => window.__runs[1].scenario), ONE, 'back to the link\'s scenario');
    await waitForState(frame, 'reset to link disabled again', () => $lab('[data-testid="reset-link"]').disabled);
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('a plain wheel scrolls the host page; Ctrl + wheel, or a wheel after a click, zooms', async () => {
    const { page, frame, errors } = await openHost(env, { w: 720, h: 480, src: `${env.base}?embed=1${link(ONE)}` });
    const scale = () => frame.evaluate(() => document.querySelector('pathmanifold-lab').store.state.view.scale);
    const s0 = await scale();
    await page.mouse.move(360, 200);
    await page.mouse.wheel(0, 240);
    await waitForState(page, 'the host page scrolled', () => window.scrollY > 0);
    assert.equal(await scale(), s0, 'the view did not zoom');
    assert.ok(await frame.locator('pathmanifold-lab [data-testid="wheel-hint"]').isVisible(), 'a hint says how to zoom');
    await page.evaluate(() => window.scrollTo(0, 0));
    await waitForState(page, 'the host page back at the top', () => window.scrollY === 0);

    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -240);
    await page.keyboard.up('Control');
    await waitForState(frame, 'Ctrl + wheel zoomed in', (s0) => document.querySelector('pathmanifold-lab').store.state.view.scale > s0, s0);
    assert.equal(await page.evaluate(() => window.scrollY), 0, 'and the host page did not scroll');

    const s1 = await scale();
    await page.mouse.click(300, 300); // on empty canvas
    await page.mouse.wheel(0, 240);
    await waitForState(frame, 'a wheel after a click zoomed out', (s1) => document.querySelector('pathmanifold-lab').store.state.view.scale < s1, s1);
    assert.equal(await page.evaluate(() => window.scrollY), 0, 'and the host page did not scroll');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('the full lab zooms with a plain wheel and shows no embed bar', async () => {
    const page = await env.context.newPage();
    await page.goto(`${env.base}${link(ONE)}`);
    await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: READY_TIMEOUT });
    const s0 = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.view.scale);
    const box = await page.locator('canvas[data-testid="world"]').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, -240);
    await waitForState(page, 'a plain wheel zoomed in', (s0) => document.querySelector('pathmanifold-lab').store.state.view.scale > s0, s0);
    assert.equal(await page.locator('[data-testid="open-lab"]').isVisible(), false);
    assert.equal(await page.locator('[data-testid="reset-link"]').isVisible(), false);
    await page.close();
  });
});

describe('embedded elements and the keyboard', () => {
  const env = useBrowser();

  it('every control of the demo page\'s elements is named, Tab reaches each, and Enter plays; the wasm loads once', async () => {
    const page = await env.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const wasm = [];
    page.on('request', (r) => { if (r.url().endsWith('.wasm')) wasm.push(r.url()); });
    await openDemo(page, env.base);
    const unnamed = await page.evaluate(() => [...document.querySelectorAll('pathmanifold-lab')].flatMap((lab, k) =>
      [...lab.shadowRoot.querySelectorAll('button, input, select, a[href]')]
        .filter((el) => el.checkVisibility())
        .filter((el) => !(el.getAttribute('aria-label') || el.labels?.[0]?.textContent.trim() || el.textContent.trim()))
        .map((el) => `${k}: ${el.outerHTML.slice(0, 80)}`)));
    assert.deepEqual(unnamed, [], 'every visible control has a name');
    assert.equal(wasm.length, 1, `one wasm download for both elements (${wasm})`);
    assert.equal(await page.locator('pathmanifold-lab').nth(1).locator('[role="group"][aria-label="Play controls"]').count(), 1);
    // Tab from the top of the page through both elements.
    const seen = [];
    await page.evaluate(() => document.activeElement?.blur());
    for (let k = 0; k < 80 && !seen.includes('1:open-lab'); k++) {
      await page.keyboard.press('Tab');
      seen.push(await page.evaluate(() => {
        const labs = [...document.querySelectorAll('pathmanifold-lab')];
        const which = labs.indexOf(document.activeElement);
        const el = which >= 0 ? labs[which].shadowRoot.activeElement : null;
        return el ? `${which}:${el.dataset.handle ?? el.dataset.testid ?? el.localName}` : 'page';
      }));
    }
    for (const want of ['0:robot-0-position', '0:play', '0:open-lab', '1:goal-position', '1:robot-2-heading', '1:play', '1:scrub', '1:open-lab']) {
      assert.ok(seen.includes(want), `Tab reaches ${want} (${seen.join(' ')})`);
    }
    assert.ok(seen.indexOf('0:open-lab') < seen.indexOf('1:goal-position'), 'the first element, then the second');
    await page.locator('pathmanifold-lab').nth(1).locator('[data-testid="play"]').focus();
    await page.keyboard.press('Enter');
    await waitForState(page, 'Enter on play plays', () => $lab('[data-testid="play"]', 1).getAttribute('aria-label') === 'Pause');
    assert.equal(await page.locator('pathmanifold-lab').nth(0).locator('[data-testid="play"]').getAttribute('aria-label'), 'Play', 'only that element');
    assert.deepEqual(errors, []);
    await page.close();
  });

  it('the demo page\'s Fig. 5 is the lab\'s Fig. 5, run for run', async () => {
    const page = await env.context.newPage();
    const cards = (which) => page.$$eval(`pathmanifold-lab >> nth=${which} >> [data-testid="run-summary"]`, (els) => els.map((el) => ({ ...el.dataset })));
    await page.goto(env.base);
    await waitForState(page, 'the lab ready', () => document.querySelector('pathmanifold-lab')?.dataset.ready === 'true', null, { timeout: READY_TIMEOUT });
    const lab = await cards(0);
    await openDemo(page, env.base);
    const demo = await cards(0);
    assert.equal(demo.length, 8);
    // (Its angles at 6 digits put robot 7 at θ(0) = 3.141593 > π, on the other circle.)
    assert.deepEqual(demo, lab, 'the same eight runs, to the last digit of their summaries');
    await page.close();
  });

  it('an embedded element far down the notes leaves Space to the page until it has the focus', async () => {
    const page = await env.context.newPage();
    await page.route(`${env.base}notes.html`, (route) => route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html><head><meta charset="utf-8"><script type="module" src="js/lab-element.js"></script></head>
<body><p style="height:1500px">Course notes.</p><pathmanifold-lab controls="transport" scenario='${JSON.stringify(ONE)}'></pathmanifold-lab><p style="height:1500px">More notes.</p></body></html>`,
    }));
    await page.goto(`${env.base}notes.html`);
    await waitForState(page, 'the lab ready', () => document.querySelector('pathmanifold-lab')?.dataset.ready === 'true', null, { timeout: READY_TIMEOUT });
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('Space');
    await waitForState(page, 'Space paged the notes down', () => window.scrollY > 0);
    assert.equal(await page.locator('[data-testid="play"]').getAttribute('aria-label'), 'Play', 'the lab did not play');
    await page.locator('[data-testid="scrub"]').focus();
    await page.keyboard.press('Space');
    await waitForState(page, 'focused, Space plays', () => $lab('[data-testid="play"]').getAttribute('aria-label') === 'Pause');
    await page.close();
  });

  it('on a phone the demo page\'s embedded element keeps its play bar inside itself', async () => {
    const page = await env.context.newPage();
    await page.setViewportSize({ width: 360, height: 740 });
    await openDemo(page, env.base);
    const lab = page.locator('pathmanifold-lab').nth(1);
    const box = await lab.boundingBox();
    // The time too (it was dropped for room: a lecturer says "look at t = 10 s").
    for (const id of ['play', 'reset', 'scrub', 'clock', 'speed', 'reset-link', 'open-lab']) {
      const b = await lab.locator(`[data-testid="${id}"]`).boundingBox();
      assert.ok(b && b.x >= box.x - 0.5 && b.x + b.width <= box.x + box.width + 0.5, `${id} inside the element (${JSON.stringify(b)} in ${JSON.stringify(box)})`);
    }
    assert.ok((await lab.locator('[data-testid="scrub"]').boundingBox()).width >= 60, 'the time slider is wide enough to scrub');
    // The way to the full lab says where it leads (an arrow alone did not).
    assert.equal((await lab.locator('[data-testid="open-lab"]').innerText()).trim(), 'Lab ↗');
    await page.close();
  });
});

describe('embedded elements on a phone', () => {
  const env = useBrowser({ width: 360, height: 740 });

  it('a long κmax note is folded to two lines with "more", which unfolds it; the full lab does not fold it', async () => {
    const page = await env.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await openDemo(page, env.base);
    const lab = page.locator('pathmanifold-lab').nth(0); // Fig. 5: robots 1 and 5 over κmax at t = 0
    const note = lab.locator('[data-testid="kappa-note"]');
    const more = lab.locator('[data-testid="kappa-more"]');
    await waitForState(page, 'the note folded, with "more"', () => {
      const root = document.querySelectorAll('pathmanifold-lab')[0].shadowRoot;
      return root.querySelector('[data-testid="kappa-note"]').classList.contains('folded') && !root.querySelector('[data-testid="kappa-more"]').hidden;
    });
    const folded = (await note.boundingBox()).height;
    assert.ok(folded < 80, `folded to two lines and "more" (${folded} px)`);
    assert.match(await note.locator('.lines').textContent(), /Robots 1 and 5.*Steering/s, 'the whole note is there, folded');
    await more.click();
    await waitForState(page, 'the note unfolded', () => !document.querySelectorAll('pathmanifold-lab')[0].shadowRoot.querySelector('[data-testid="kappa-note"]').classList.contains('folded'));
    const unfolded = (await note.boundingBox()).height;
    assert.ok(unfolded > folded + 40, `unfolded: ${folded} -> ${unfolded} px`);
    assert.equal(await more.textContent(), 'less');
    assert.equal(await more.getAttribute('aria-expanded'), 'true');
    // The full lab shows its notes whole.
    await page.goto(env.base);
    await waitForState(page, 'the full lab\'s note', () => {
      const n = document.querySelector('pathmanifold-lab')?.shadowRoot?.querySelector('[data-testid="kappa-note"]');
      return n && !n.hidden;
    }, null, { timeout: READY_TIMEOUT });
    assert.equal(await page.locator('[data-testid="kappa-note"]').evaluate((n) => n.classList.contains('folded')), false);
    assert.equal(await page.locator('[data-testid="kappa-more"]').isVisible(), false);
    assert.deepEqual(errors, []);
    await page.close();
  });
});

describe('embedded elements on a touch screen', () => {
  const env = useBrowser({ width: 360, height: 740 }, { hasTouch: true });

  it('a swipe over the view, even from a handle, scrolls the page until a tap gives the view the gestures; one finger drags a robot sideways', async () => {
    const page = await env.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await openDemo(page, env.base);
    const { swipe: drag } = await finger(env.context, page);
    const state = () => page.evaluate(() => {
      const lab = document.querySelector('pathmanifold-lab');
      return { scroll: window.scrollY, view: { ...lab.store.state.view }, start: { ...lab.store.state.doc.starts[0] } };
    });
    const pagePans = () => !document.querySelector('pathmanifold-lab').shadowRoot.querySelector('.world-wrap').classList.contains('page-pans');
    const box = await page.locator('pathmanifold-lab').nth(0).locator('canvas[data-testid="world"]').boundingBox();
    const at = { x: box.x + box.width / 2, y: box.y + box.height * 0.7 };
    const s0 = await state();
    assert.equal(s0.scroll, 0);

    await drag(at.x, at.y, 0, -200);
    await waitForState(page, 'the swipe scrolled the page', () => window.scrollY > 0);
    const s1 = await state();
    assert.deepEqual(s1.view, s0.view, 'the swipe did not pan the view');
    assert.ok(await page.locator('pathmanifold-lab').nth(0).locator('[data-testid="wheel-hint"]').isVisible(), 'a hint says to tap the view');

    await page.evaluate(() => window.scrollTo(0, 0));
    await waitForState(page, 'the page back at the top', () => window.scrollY === 0);
    await page.touchscreen.tap(at.x, box.y + box.height * 0.3);
    await waitForState(page, 'the tap gave the view the gestures', pagePans);
    await drag(at.x, at.y, 0, -120);
    await waitForState(page, 'one finger panned the view', (cy) => document.querySelector('pathmanifold-lab').store.state.view.cy !== cy, s0.view.cy);
    assert.equal((await state()).scroll, 0, 'and the page did not scroll');

    await page.touchscreen.tap(180, 20); // the page's heading, outside the lab
    await waitForState(page, 'a tap elsewhere gave the page the swipes back', () => document.querySelector('pathmanifold-lab').shadowRoot.querySelector('.world-wrap').classList.contains('page-pans'));
    // A swipe that starts on a handle scrolls the page too, and leaves the robot (and the
    // page's swipes) as they were.
    const h1 = await page.locator('pathmanifold-lab').nth(0).locator('[data-handle="robot-1-position"]').boundingBox();
    const start1 = await page.evaluate(() => ({ ...document.querySelector('pathmanifold-lab').store.state.doc.starts[1] }));
    await drag(h1.x + h1.width / 2, h1.y + h1.height / 2, 0, -150);
    await waitForState(page, 'the swipe from a handle scrolled the page', () => window.scrollY > 0);
    await waitForState(page, 'robot 1 where it was', (s) => JSON.stringify(document.querySelector('pathmanifold-lab').store.state.doc.starts[1]) === s
      && !document.querySelector('pathmanifold-lab').store.state.dragging, JSON.stringify(start1));
    assert.ok(await page.evaluate(() => document.querySelector('pathmanifold-lab').shadowRoot.querySelector('.world-wrap').classList.contains('page-pans')), 'the page keeps the swipes');
    await page.evaluate(() => window.scrollTo(0, 0));
    await waitForState(page, 'the page back at the top again', () => window.scrollY === 0);
    const handle = await page.locator('pathmanifold-lab').nth(0).locator('[data-handle="robot-0-position"]').boundingBox();
    await drag(handle.x + handle.width / 2, handle.y + handle.height / 2, 30, 0);
    await waitForState(page, 'one finger dragged robot 0', (x0) => document.querySelector('pathmanifold-lab').store.state.doc.starts[0].x !== x0, s0.start.x);
    assert.equal((await state()).scroll, 0, 'the drag did not scroll the page');
    assert.deepEqual(errors, []);
    await page.close();
  });
});
