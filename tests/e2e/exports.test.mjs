// The figure exports (www/js/lab/figure.js): the SVG parses and holds one trace per robot,
// the manifold circles, the robots, the goal or the reference, the |κ| legend, the key and
// the parameters; the PNG is the same figure at 2× (or the chosen scale). The CSV and JSON
// exports are compared with the CLI byte for byte in interaction.test.mjs.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { openPage, waitForState, waitSummaryCount, problems, useBrowser, DESKTOP } from './helpers.mjs';

/** Width and height from a PNG's IHDR chunk. */
function pngSize(bytes) {
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
  return { w: bytes.readUInt32BE(16), h: bytes.readUInt32BE(20) };
}

/** What the SVG text holds, read by the page's DOMParser. */
function inspectSvg(page, text) {
  return page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const svg = doc.documentElement;
    const q = (sel) => [...svg.querySelectorAll(sel)];
    return {
      error: doc.querySelector('parsererror')?.textContent ?? null,
      root: svg.localName,
      ns: svg.namespaceURI,
      width: Number(svg.getAttribute('width')),
      height: Number(svg.getAttribute('height')),
      runs: q('g.run').map((g) => g.dataset.robot),
      traces: q('path.trace[data-robot]').map((p) => ({ robot: p.dataset.robot, d: p.getAttribute('d').length })),
      stretches: q('g.run path.stretch').length,
      circles: q('circle.manifold').length,
      robots: q('polygon.robot').length,
      goal: q('g.goal').length,
      reference: q('path.reference').length,
      referenceRobot: q('polygon.reference-robot').length,
      ramp: q('rect.legend-ramp').length + q('linearGradient#pm-ramp').length,
      legend: q('text.legend-label').map((t) => t.textContent),
      key: q('g.key-entry text').map((t) => t.textContent),
      parameters: q('text.parameters').map((t) => t.textContent).join(' '),
      title: q('text.title').map((t) => t.textContent).join(''),
    };
  }, text);
}

/** The PNG `bytes` decoded in the page: how many of its pixels are coloured (their channels
 *  `spread` or more apart: no grey), its width and its top-left pixel's RGB. */
function colouredPixels(page, bytes, spread) {
  return page.evaluate(async ([data, spread]) => {
    const bitmap = await createImageBitmap(new Blob([new Uint8Array(data)], { type: 'image/png' }));
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(bitmap, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    let coloured = 0;
    for (let k = 0; k < px.length; k += 4) if (Math.max(px[k], px[k + 1], px[k + 2]) - Math.min(px[k], px[k + 1], px[k + 2]) > spread) coloured += 1;
    return { coloured, w: bitmap.width, corner: [...px.slice(0, 3)] };
  }, [bytes, spread]);
}

/** Scrubs to `t` (s) and waits for every run plotted, with the display time's line at `t`. */
async function plottedAt(page, t) {
  await page.locator('[data-testid="scrub"]').fill(String(t));
  await waitForState(page, `every run plotted, the time at ${t} s`, (t) => {
    const { state } = document.querySelector('pathmanifold-lab').store;
    return state.time === t && state.results?.complete && $lab('[data-testid="plots"]').dataset.drawnEdit === String(state.edit)
      && !$lab('[data-plot="states"] .time-line').hidden;
  }, t);
}

describe('figure exports', () => {
  const env = useBrowser();

  it('the SVG of Fig. 5 parses and holds one trace per robot, the circles, the goal, the legend, the key and the parameters', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const download = page.waitForEvent('download');
    await page.click('[data-testid="export-svg"]');
    const file = await download;
    assert.equal(file.suggestedFilename(), 'pathmanifold-fig5.svg', 'named after the preset shown');
    const text = await readFile(await file.path(), 'utf8');
    const svg = await inspectSvg(page, text);
    assert.equal(svg.error, null, 'well-formed SVG');
    assert.equal(svg.root, 'svg');
    assert.equal(svg.ns, 'http://www.w3.org/2000/svg');
    assert.deepEqual(svg.runs, ['0', '1', '2', '3', '4', '5', '6', '7'], 'one run group per robot');
    assert.deepEqual(svg.traces.map((t) => t.robot), ['0', '1', '2', '3', '4', '5', '6', '7'], 'one trace path per robot');
    assert.ok(svg.traces.every((t) => t.d > 100), 'each trace holds the run');
    assert.ok(svg.stretches >= 8, `|κ|-coloured stretches (${svg.stretches})`);
    assert.equal(svg.circles, 2, 'manifold circles I and II');
    assert.equal(svg.robots, 8, 'the eight robots');
    assert.equal(svg.goal, 1, 'the goal');
    assert.equal(svg.ramp, 2, 'the |κ| ramp and its gradient');
    assert.deepEqual(svg.legend, ['|κ|/κmax']);
    for (const word of ['robot 0', 'robot 7', 'goal', 'manifold circles I, II', 'start pose']) assert.ok(svg.key.includes(word), `the key names ${word} (${svg.key})`);
    // Exported before anything has played (t = 0), the figure is at the runs' end: its paths
    // are not all pale "still to come" (found by a review: a washed-out slide).
    const end = await page.evaluate(() => document.querySelector('pathmanifold-lab').playback.extent()[0]);
    for (const word of ['posture regulation', 'v_max = 0.5 m/s', 'κ_max = 3 1/m', '8 robots', `t = ${end.toFixed(2)} s`]) {
      assert.ok(svg.parameters.includes(word), `the parameters say ${word}: ${svg.parameters}`);
    }
    assert.ok(end > 40, `the runs' end (${end} s)`);
    assert.ok(!svg.key.includes('to come'), `nothing is still to come (${svg.key})`);
    const canvas = await page.locator('canvas[data-testid="world"]').evaluate((c) => ({ w: c.clientWidth, h: c.clientHeight }));
    assert.equal(svg.width, canvas.w, 'the figure is as wide as the view');
    assert.ok(svg.height > canvas.h, 'with the key band under the view');
    // The API gives the same document.
    assert.equal(await page.evaluate(() => document.querySelector('pathmanifold-lab').exportSVG()), text);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a fitted view is fitted again for the figure, whose key is a band under it: no room is kept for the on-screen key', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await waitSummaryCount(page, 8);
    // Fig. 5's scene is symmetric about its goal: where the goal is in the figure and on screen.
    const goal = () => page.evaluate(async () => {
      const lab = document.querySelector('pathmanifold-lab');
      const doc = new DOMParser().parseFromString(await lab.exportSVG(), 'image/svg+xml');
      const mark = doc.querySelector('g.goal circle');
      const { view } = lab.store.state;
      const w = $lab('[data-testid="world"]').clientWidth;
      return { svg: Number(mark.getAttribute('cx')), screen: w / 2 - view.cx * view.scale, w, open: $lab('[data-testid="key"]').open };
    });
    const fitted = await goal();
    assert.equal(fitted.open, true, 'the key is open on screen (1280 x 800)');
    assert.ok(fitted.screen < 0.45 * fitted.w, `on screen the scene keeps clear of the key (goal at ${fitted.screen} of ${fitted.w} px)`);
    assert.ok(Math.abs(fitted.svg - fitted.w / 2) < 0.05 * fitted.w, `in the figure it is centred (goal at ${fitted.svg} of ${fitted.w} px)`);
    // A zoomed view is the figure's as it is.
    await page.locator('[data-testid="zoom-in"]').click();
    const zoomed = await goal();
    assert.ok(Math.abs(zoomed.svg - zoomed.screen) < 0.5, `a zoomed view is kept (${zoomed.svg} against ${zoomed.screen})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the SVG of Fig. 6 holds three traces, the reference path and the moving reference', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitSummaryCount(page, 3);
    await page.waitForFunction(() => document.querySelector('pathmanifold-lab').store.state.results?.plan.shown === 3
      && document.querySelector('pathmanifold-lab').store.state.results.complete);
    const svg = await inspectSvg(page, await page.evaluate(() => document.querySelector('pathmanifold-lab').exportSVG()));
    assert.equal(svg.error, null);
    assert.deepEqual(svg.traces.map((t) => t.robot), ['0', '1', '2']);
    assert.equal(svg.reference, 1, 'the reference path');
    assert.equal(svg.referenceRobot, 1, 'the reference at the display time');
    assert.equal(svg.goal, 0, 'no goal in tracking');
    assert.ok(svg.key.includes('reference path'));
    assert.ok(svg.parameters.includes('trajectory tracking') && svg.parameters.includes('v_des = 0.1 m/s'), svg.parameters);
    // A refused edit leaves the preset's runs drawn: the figure and the files are the
    // preset's, by title and by name (they were "(edited)" and "-edited" over its runs).
    await page.fill('input[name="task.speed"]', '-1');
    await page.press('input[name="task.speed"]', 'Tab');
    await page.waitForFunction(() => {
      const s = document.querySelector('pathmanifold-lab').store.state;
      return s.error?.edit === s.edit && s.error.field === 'task.speed';
    });
    const refused = await inspectSvg(page, await page.evaluate(() => document.querySelector('pathmanifold-lab').exportSVG()));
    assert.ok(svg.title.startsWith('Fig. 6') && !svg.title.includes('(edited)'), svg.title);
    assert.equal(refused.title, svg.title);
    const csv = page.waitForEvent('download');
    await page.click('[data-testid="export-csv"]');
    assert.equal((await csv).suggestedFilename(), 'pathmanifold-fig6-runs.csv', 'the runs it holds are the preset\'s');
    // Edited, the title keeps the preset's subject, not the values its name gives (it read
    // "v_des = 0.1 m/s ... (edited)" over a parameter line of 0.15 m/s).
    await page.fill('input[name="task.speed"]', '0.15');
    await page.press('input[name="task.speed"]', 'Tab');
    await page.waitForFunction(() => {
      const r = document.querySelector('pathmanifold-lab').store.state.results;
      return r?.doc.task.speed === 0.15 && r.complete;
    });
    const edited = await inspectSvg(page, await page.evaluate(() => document.querySelector('pathmanifold-lab').exportSVG()));
    assert.equal(edited.title, 'Fig. 6 trajectory tracking (edited)');
    assert.ok(edited.parameters.includes('v_des = 0.15 m/s'), edited.parameters);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the PNG is the figure at 2× the view by default, or at the chosen scale', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const canvas = await page.locator('canvas[data-testid="world"]').evaluate((c) => ({ w: c.clientWidth, h: c.clientHeight }));
    const figureHeight = await page.evaluate(async () => {
      const text = await document.querySelector('pathmanifold-lab').exportSVG();
      return Number(new DOMParser().parseFromString(text, 'image/svg+xml').documentElement.getAttribute('height'));
    });
    assert.equal(await page.locator('[data-testid="png-scale"]').inputValue(), '2', '2× is the default');
    const download = page.waitForEvent('download');
    await page.click('[data-testid="export-png"]');
    const file = await download;
    assert.equal(file.suggestedFilename(), 'pathmanifold-fig5.png');
    const size = pngSize(await readFile(await file.path()));
    assert.equal(size.w, 2 * canvas.w, `twice the view's width (${canvas.w} px)`);
    assert.equal(size.h, Math.round(2 * figureHeight), 'twice the figure\'s height (the view and its key band)');
    assert.ok(figureHeight > canvas.h);
    // The figure is drawn, not blank: pixels of the paths' colours in the view.
    const png = await page.evaluate(async () => [...new Uint8Array(await (await document.querySelector('pathmanifold-lab').exportPNG({ scale: 1 })).arrayBuffer())]);
    const painted = await colouredPixels(page, png, 60);
    assert.equal(painted.w, canvas.w, 'scale 1 is the view\'s size');
    assert.ok(painted.coloured > 1000, `coloured pixels in the figure (${painted.coloured})`);
    await page.selectOption('[data-testid="png-scale"]', '3');
    const download3 = page.waitForEvent('download');
    await page.click('[data-testid="export-png"]');
    const size3 = pngSize(await readFile(await (await download3).path()));
    assert.equal(size3.w, 3 * canvas.w, 'the chosen 3×');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the time plots save as an SVG and as a PNG at twice its size: every series, the axes, the limits and the display time', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await plottedAt(page, 5);
    const download = page.waitForEvent('download');
    await page.click('[data-testid="plots-svg"]');
    const file = await download;
    assert.equal(file.suggestedFilename(), 'pathmanifold-fig5-plots.svg');
    const text = await readFile(await file.path(), 'utf8');
    const svg = await page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      if (doc.querySelector('parsererror')) return { error: doc.querySelector('parsererror').textContent };
      const root = doc.documentElement;
      return {
        error: null, w: Number(root.getAttribute('width')), h: Number(root.getAttribute('height')),
        plots: [...root.querySelectorAll('g.plot')].map((g) => ({
          name: g.dataset.plot,
          series: [...new Set([...g.querySelectorAll('polyline.series')].map((l) => l.dataset.series))],
          points: Math.min(...[...g.querySelectorAll('polyline.series')].map((l) => l.getAttribute('points').split(' ').length)),
          time: [...g.querySelectorAll('line.time')].map((l) => Number(l.getAttribute('x1'))),
          texts: [...g.querySelectorAll('text')].map((t) => t.textContent),
          limits: g.querySelectorAll('line.limit').length,
        })),
      };
    }, text);
    assert.equal(svg.error, null, 'well-formed SVG');
    assert.deepEqual(svg.plots.map((g) => g.name), ['states', 'commands', 'error']);
    const [states, commands, error] = svg.plots;
    assert.deepEqual(states.series, ['e [m]', 'θ [rad]', 'α [rad]', 'z₁ [m]', 'z₂ [rad]']);
    assert.deepEqual(commands.series, ['v [m/s]', 'κ [1/m]']);
    assert.deepEqual(error.series, ['e 0', 'e 1', 'e 2', 'e 3', 'e 4', 'e 5', 'e 6', 'e 7'], 'every robot\'s e');
    for (const g of svg.plots) assert.ok(g.points >= 10, `${g.name}: every series drawn (${g.points} points or more)`);
    for (const label of ['States, robot 0', 't [s]', 'e, z₁ [m]', 'θ, α, z₂ [rad]']) assert.ok(states.texts.includes(label), `states: ${label}`);
    for (const label of ['v [m/s]', 'κ [1/m]', 'vmax', '+κmax', '−κmax']) assert.ok(commands.texts.includes(label), `commands: ${label}`);
    assert.ok(commands.limits >= 3, `the limit lines (${commands.limits})`);
    assert.ok(error.texts.includes('0.001') && error.texts.includes('10'), `the log axis's decades: ${error.texts}`);
    // The display time: one line on each plot, at one x (one time axis).
    assert.deepEqual(svg.plots.map((g) => g.time.length), [1, 1, 1]);
    assert.equal(new Set(svg.plots.map((g) => g.time[0].toFixed(1))).size, 1, `one x for 5 s: ${svg.plots.map((g) => g.time[0])}`);

    const download2 = page.waitForEvent('download');
    await page.click('[data-testid="plots-png"]');
    const png = await download2;
    assert.equal(png.suggestedFilename(), 'pathmanifold-fig5-plots.png');
    const bytes = await readFile(await png.path());
    assert.deepEqual(pngSize(bytes), { w: 2 * svg.w, h: 2 * svg.h }, 'twice the figure\'s size');
    const colours = await colouredPixels(page, [...bytes], 80);
    assert.deepEqual(colours.corner, [255, 255, 255], 'on white');
    assert.ok(colours.coloured > 5000, `coloured pixels of the series (${colours.coloured})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the phase portrait saves as a PNG at twice its size: both planes with their curves, dots and keys', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('[data-testid="scrub"]').fill('5');
    await waitForState(page, 'the phase dots at 5 s', () => $$lab('canvas.phase-dots').every((c) => c.dataset.drawnTime === '5'));
    const planes = await page.$$eval('[data-testid="phase-portrait"] canvas.phase-base', (cs) => cs.map((c) => ({ w: c.getBoundingClientRect().width, h: c.getBoundingClientRect().height })));
    const download = page.waitForEvent('download');
    await page.click('[data-testid="phase-png"]');
    const file = await download;
    assert.equal(file.suggestedFilename(), 'pathmanifold-fig5-phase.png');
    const bytes = await readFile(await file.path());
    const size = pngSize(bytes);
    const w = planes.reduce((sum, c) => sum + Math.round(c.w), 0) + 16;
    assert.equal(size.w, 2 * w, `twice the two planes' width and the gap (${w} px)`);
    assert.ok(size.h > 2 * Math.max(...planes.map((c) => c.h)), `and taller than twice a plane, for its key (${size.h} px)`);
    // Drawn: every robot's colour is there (Fig. 5's eight curves and dots).
    const colours = await colouredPixels(page, [...bytes], 80);
    assert.deepEqual(colours.corner, [255, 255, 255], 'on white');
    assert.ok(colours.coloured > 2000, `coloured pixels of the curves and dots (${colours.coloured})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('figure exports on a screen of two device pixels a CSS pixel', () => {
  const env = useBrowser(DESKTOP, { deviceScaleFactor: 2 });

  it('the time plots\' SVG puts the display time where the screen shows it', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await plottedAt(page, 12);
    assert.equal(await page.evaluate(() => devicePixelRatio), 2);
    const onScreen = await page.evaluate(() => {
      const el = $lab('[data-plot="states"]');
      return el.querySelector('.time-line').getBoundingClientRect().x - el.querySelector('canvas').getBoundingClientRect().x;
    });
    const download = page.waitForEvent('download');
    await page.click('[data-testid="plots-svg"]');
    const text = await readFile(await (await download).path(), 'utf8');
    const inSvg = await page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      return Number(doc.querySelector('g.plot[data-plot="states"] line.time').getAttribute('x1'));
    }, text);
    assert.ok(onScreen > 100, `the time line is drawn (${onScreen} px from the plot's left)`);
    assert.ok(Math.abs(inSvg - onScreen) < 1.5, `the SVG's time line at ${inSvg} px, the screen's at ${onScreen} px`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});
