// The pictures (issue 12): the geometry overlay, the phase portrait, path colours by robot,
// the key, the map palettes, stale maps, label placement, handles and Fit. Each test reads
// what the page drew (its hooks, its canvases' pixels) and compares it with the recorded
// runs, which the test simulates itself with the page's wasm package.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { ROBOT_COLORS, OVER_LIMIT } from '../../www/js/colors.js';
import {
  openPage, waitForState, waitRenderedTime, settledShareLink, scenarioFromLink, handle, centre, problems, useBrowser, twoFrames, finger, NARROW,
} from './helpers.mjs';

const DEG = 180 / Math.PI;

/** Sets the display time to `t` (s) as the scrub bar does, and waits until the canvas shows it. */
async function scrubTo(page, t) {
  await page.evaluate((t) => {
    const s = $lab('[data-testid="scrub"]');
    s.value = String(t);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, t);
  await waitRenderedTime(page, Number(await page.evaluate(() => $lab('[data-testid="scrub"]').value)));
}

/** Loads preset `name` and waits until the canvas shows its runs, all of them. */
async function loadPreset(page, name) {
  const before = await page.evaluate(() => $lab('canvas[data-testid="world"]').dataset.renderedEdit);
  await page.locator('[data-testid="preset"]').selectOption(name);
  await waitForState(page, `the ${name} preset drawn`, (before) => {
    const c = $lab('canvas[data-testid="world"]');
    return c.dataset.renderedEdit !== before && document.querySelector('pathmanifold-lab').store.state.results?.complete
      && String(document.querySelector('pathmanifold-lab').store.state.results.edit) === c.dataset.renderedEdit;
  }, before);
  await settledShareLink(page);
}

/** The runs of the scenario the page shows, simulated in the page with its wasm package:
 *  per run, the series `names` as plain arrays. */
async function runsOfPage(page, names) {
  const scenario = scenarioFromLink(await settledShareLink(page));
  return page.evaluate(async ({ s, names }) => {
    const m = await import('/pkg/pathmanifold_web.js');
    await m.default();
    return m.simulate(s).runs.map((r) => (r.error ? null : Object.fromEntries(names.map((n) => [n, Array.from(r.samples[n])]))));
  }, { s: scenario, names });
}

/** Linear interpolation of series `ys` over times `ts` at `t` (as core's Samples::at, for smooth series). */
function at(ts, ys, t) {
  let k = 0;
  while (k + 1 < ts.length && ts[k + 1] <= t) k++;
  if (k + 1 >= ts.length) return ys[ts.length - 1];
  const f = (t - ts[k]) / (ts[k + 1] - ts[k]);
  return ys[k] + f * (ys[k + 1] - ys[k]);
}

/** Screen point (CSS px, page coordinates) of world point (x, y) in Fig. 5: from the goal
 *  handle at the origin and robot 3's start at (-2, 0). */
async function fig5Screen(page) {
  const g = await centre(handle(page, 'goal-position'));
  const r3 = await centre(handle(page, 'robot-3-position'));
  const k = (g.x - r3.x) / 2;
  return (x, y) => ({ x: g.x + x * k, y: g.y - y * k });
}

/** RGBA of the world canvas at page point p (CSS px). */
function worldPixel(page, p) {
  return page.evaluate(({ x, y }) => {
    const c = $lab('canvas[data-testid="world"]');
    const r = c.getBoundingClientRect();
    const k = c.width / r.width;
    return Array.from(c.getContext('2d').getImageData(Math.round((x - r.left) * k), Math.round((y - r.top) * k), 1, 1).data);
  }, p);
}

const rgbOf = (css) => css.match(/[\d.]+/g).slice(0, 3).map(Number);
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));

/** The box (page px) of `selector` once it has held still over two animation frames (the
 *  notes above a panel can still come in as an edit's runs complete). */
async function stillBox(page, selector) {
  let last = null;
  for (let i = 0; i < 100; i++) {
    const box = await page.evaluate(async (sel) => {
      await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
      return $lab(sel).getBoundingClientRect().toJSON();
    }, selector);
    if (last && box.x === last.x && box.y === last.y && box.width === last.width && box.height === last.height) return box;
    last = box;
  }
  throw new Error(`${selector} kept moving over 200 frames`);
}

/** What a failed wait on a drag in phase plane `plane` shows instead (diagnostics). */
const dragState = (plane) => new Function(`const { state } = document.querySelector('pathmanifold-lab').store;
  return { edit: state.edit, dragging: state.dragging, results: state.results?.edit, complete: state.results?.complete, drawn: $lab('[data-plane="${plane}"] canvas.phase-base').dataset.drawnEdit };`);

/** Presses at `from` in phase plane `plane` ('theta-e' or 'z1-z2') and moves to `to`,
 *  holding: waits until a run of the drag (an edit after `edit`) is drawn there, checks that
 *  the axes held still, and returns them (the plane's data-frame). */
async function holdDragIn(page, plane, from, to, edit) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 8 });
  const frameOf = (plane) => $lab(`[data-plane="${plane}"] canvas.phase-base`).dataset.frame;
  const frame = await page.evaluate(frameOf, plane);
  await waitForState(page, 'a run of the drag drawn in the plane', ([plane, edit]) => Number($lab(`[data-plane="${plane}"] canvas.phase-base`).dataset.drawnEdit) > Number(edit), [plane, edit], { show: dragState(plane) });
  assert.equal(await page.evaluate(frameOf, plane), frame, 'the axes hold still during the drag');
  return frame;
}

/** Waits until a drag in phase plane `plane` ('theta-e' or 'z1-z2') has ended and its runs
 *  are in and drawn there (`what` names the wait). */
const planeDrawnAfterDrag = (page, plane, what) => waitForState(page, what, (plane) => {
  const { state } = document.querySelector('pathmanifold-lab').store;
  const c = $lab(`[data-plane="${plane}"] canvas.phase-base`);
  return !state.dragging && state.results?.complete && state.results.edit === state.edit && c.dataset.drawnEdit === String(state.edit);
}, plane);

/** Scrolls the phase portrait into view (it draws while it is in view). */
const showPortrait = (page) => page.evaluate(() => $lab('[data-testid="phase-portrait"]').scrollIntoView({ block: 'center' }));

/** The keys of the world view's key entries. */
const keyEntries = (page) => page.$$eval('[data-testid="key"] [data-key]', (els) => els.map((el) => el.dataset.key));

describe('pictures: geometry overlay and phase portrait', () => {
  const env = useBrowser();

  it('the geometry overlay shows the selected run\'s recorded e, θ, α at the scrub time', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    assert.equal(await page.locator('[name="show.geometry"]').isChecked(), true, 'on by default in Fig. 5');
    const runs = await runsOfPage(page, ['t', 'e', 'theta', 'alpha', 'z1', 'z2']);
    const values = page.locator('[data-testid="geometry-values"]');
    for (const [robot, t] of [[0, 0], [0, 4.3], [5, 12.5]]) {
      if (robot !== 0) await page.locator(`[data-testid="run-summary"][data-index="${robot}"]`).click();
      await scrubTo(page, t);
      await waitForState(page, `the values of robot ${robot} at t = ${t}`, ({ robot, t }) => {
        const d = $lab('[data-testid="geometry-values"]').dataset;
        return d.robot === String(robot) && Number(d.time) === t;
      }, { robot, t });
      assert.ok(await values.isVisible(), 'the values are shown over the canvas');
      const d = await values.evaluate((el) => ({ ...el.dataset, text: el.textContent }));
      const r = runs[robot];
      const want = { e: at(r.t, r.e, t), theta: at(r.t, r.theta, t), alpha: at(r.t, r.alpha, t) };
      for (const k of ['e', 'theta', 'alpha']) {
        assert.ok(Math.abs(Number(d[k]) - want[k]) < 1e-9, `robot ${robot} at t = ${t}: ${k} = ${d[k]}, recorded ${want[k]}`);
      }
      const minus = (s) => s.replace('-', '−');
      const text = d.text.replace(/\u00a0/g, ' ');
      assert.ok(text.includes(`e = ${minus(want.e.toFixed(2))} m`), `the text shows e rounded: ${text} (e = ${want.e})`);
      assert.ok(text.includes(`θ = ${minus((want.theta * DEG).toFixed(1))}°`), `the text shows θ in degrees: ${text}`);
      assert.ok(text.includes(`α = ${minus((want.alpha * DEG).toFixed(1))}°`), `the text shows α in degrees: ${text}`);
      assert.match(d.text, new RegExp(`^Robot ${robot},`), 'it names the selected robot');
    }
    // The robot's own circle through R (core's Playback.sample): radius e / (2 |sin θ|).
    const own = await page.evaluate(() => {
      const lab = document.querySelector('pathmanifold-lab');
      const s = lab.playback.sample(0, 5, 12.5);
      const at = (n) => s[lab.series.indexOf(n)];
      return { radius: s[lab.series.length + 5], e: at('e'), theta: at('theta') };
    });
    const want = own.e / (2 * Math.abs(Math.sin(own.theta)));
    assert.ok(Math.abs(own.radius - want) < 1e-9 * want, `robot 5's own circle: radius ${own.radius}, e / (2|sin θ|) = ${want}`);
    // The marks are drawn and keyed; switched off, they and their values go.
    assert.deepEqual((await keyEntries(page)).filter((k) => ['geometry', 'theta', 'alpha', 'z1', 'own-circle'].includes(k)).sort(), ['alpha', 'geometry', 'own-circle', 'theta', 'z1']);
    await page.locator('[name="show.geometry"]').uncheck();
    await waitForState(page, 'the geometry values hidden', () => $lab('[data-testid="geometry-values"]').hidden);
    await waitForState(page, 'the geometry marks gone from the key', () => !$lab('[data-testid="key"] [data-key="geometry"]'));
    // Fig. 6 opens with it on, the Zone 2/3 preset with it off.
    await loadPreset(page, 'fig6');
    assert.equal(await page.locator('[name="show.geometry"]').isChecked(), true, 'on in Fig. 6');
    await loadPreset(page, 'zones');
    assert.equal(await page.locator('[name="show.geometry"]').isChecked(), false, 'off in the Zone 2/3 preset');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a start\'s ring dragged in the (θ, e) plane moves that start there, its α kept, the axes still; one undo step', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const edit = await page.evaluate(() => $lab('canvas[data-testid="world"]').dataset.renderedEdit);
    // (Drawn for every run of the edit: its axes take in every run's samples.)
    await waitForState(page, 'the (θ, e) plane drawn for every run', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      return state.results?.complete && state.results.edit === state.edit && c.dataset.drawnEdit === String(state.edit) && c.dataset.drawnComplete === 'true';
    });
    await page.locator('[data-plane="theta-e"]').scrollIntoViewIfNeeded();
    const { f, before } = await page.evaluate(() => {
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      const { state } = document.querySelector('pathmanifold-lab').store;
      return { f: JSON.parse(c.dataset.frame), before: { start: state.doc.starts[3], past: state.history.past.length } };
    });
    assert.deepEqual(before.start, { e: 2, theta: 0, alpha: 0 }, 'Fig. 5\'s robot 3 starts at e = 2, θ = α = 0');
    // (At 5 s, so that no robot's dot of the display time is at its start.)
    await page.locator('[data-testid="scrub"]').fill('5');
    await waitForState(page, 'the phase dots at 5 s', () => $$lab('canvas.phase-dots').every((c) => c.dataset.drawnTime === '5'));
    // (Where the plane is now: a note above it may have come meanwhile.)
    const r = await stillBox(page, '[data-plane="theta-e"] canvas.phase-base');
    const at = (theta, e) => ({ x: r.x + f.box.l + ((theta - f.x0) / (f.x1 - f.x0)) * (f.box.r - f.box.l), y: r.y + f.box.b - ((e - f.y0) / (f.y1 - f.y0)) * (f.box.b - f.box.t) });
    const from = at(0, 2), to = at(0.6, 1.2);
    // While it is held, the plane draws the drag's runs on the axes it had.
    const frame = await holdDragIn(page, 'theta-e', from, to, edit);
    assert.equal(JSON.parse(frame).x0, f.x0);
    // A dashed ring in robot 3's colour stays under the pointer (where the start goes).
    const ghost = await page.evaluate(([x, y, rgb]) => {
      const c = $lab('[data-plane="theta-e"] canvas.phase-dots');
      const r = c.getBoundingClientRect();
      const k = c.width / r.width;
      const [cx, cy] = [(x - r.left) * k, (y - r.top) * k];
      const px = c.getContext('2d').getImageData(Math.round(cx - 10 * k), Math.round(cy - 10 * k), Math.round(20 * k), Math.round(20 * k));
      let n = 0;
      for (let i = 0; i < px.data.length; i += 4) {
        if (px.data[i + 3] > 150 && Math.hypot(px.data[i] - rgb[0], px.data[i + 1] - rgb[1], px.data[i + 2] - rgb[2]) < 60) n += 1;
      }
      return n;
    }, [to.x, to.y, [0x17, 0xbe, 0xcf]]);
    assert.ok(ghost >= 8, `a ring of robot 3's colour under the pointer (${ghost} pixels)`);
    await page.mouse.up();
    await planeDrawnAfterDrag(page, 'theta-e', 'robot 3\'s new start drawn');
    const after = await page.evaluate(() => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return { start: state.doc.starts[3], past: state.history.past.length, selected: state.selected.index, others: state.doc.starts.filter((s, i) => i !== 3) };
    });
    assert.ok(Math.abs(after.start.theta - 0.6) < 0.02 && Math.abs(after.start.e - 1.2) < 0.02 && after.start.alpha === 0, `robot 3 starts at θ ≈ 0.6, e ≈ 1.2, α = 0 (${JSON.stringify(after.start)})`);
    assert.equal(after.past, before.past + 1, 'one undo step for the drag');
    assert.equal(after.selected, 3, 'the robot dragged is the one selected');
    assert.equal(after.others.length, 7);
    // Undo brings the start back.
    await page.keyboard.press('Control+z');
    await waitForState(page, 'the start back', () => JSON.stringify(document.querySelector('pathmanifold-lab').store.state.doc.starts[3]) === JSON.stringify({ e: 2, theta: 0, alpha: 0 }));
    // A click 4 px beside the ring, without moving, selects robot 3 and moves nothing (on the
    // plane as drawn for the undone start, all its runs in).
    await page.evaluate(() => document.querySelector('pathmanifold-lab').select(0, 0));
    const undone = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.edit);
    await waitForState(page, 'the plane drawn for the undone start', (undone) => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      return state.edit === undone && state.results?.complete && state.results.edit === undone && c.dataset.drawnEdit === String(undone)
        && c.dataset.drawnRobot === '0';
    }, undone);
    const { f2, r2 } = await page.evaluate(() => {
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      return { f2: JSON.parse(c.dataset.frame), r2: c.getBoundingClientRect().toJSON() };
    });
    const ring = { x: r2.x + f2.box.l + ((0 - f2.x0) / (f2.x1 - f2.x0)) * (f2.box.r - f2.box.l), y: r2.y + f2.box.b - ((2 - f2.y0) / (f2.y1 - f2.y0)) * (f2.box.b - f2.box.t) };
    const past = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.history.past.length);
    await page.mouse.click(ring.x + 4, ring.y);
    await waitForState(page, 'robot 3 selected', () => document.querySelector('pathmanifold-lab').store.state.selected.index === 3);
    const clicked = await page.evaluate(() => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return { start: state.doc.starts[3], past: state.history.past.length, dragging: state.dragging };
    });
    assert.deepEqual(clicked, { start: { e: 2, theta: 0, alpha: 0 }, past, dragging: '' }, 'a click is no edit and no undo step');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a start\'s ring dragged in the (z₁, z₂) plane moves that start to those surfaces, its θ kept; one undo step', async () => {
    // In the plane where the manifold is the origin: z₁ sets e (e = z₁ + 2r|sin θ|), z₂ sets α
    // (α = z₂ − θ), core's manifoldStart.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const plane = '[data-plane="z1-z2"]';
    const edit = await page.evaluate(() => $lab('canvas[data-testid="world"]').dataset.renderedEdit);
    // (Drawn for every run of the edit: its axes take in every run's samples.)
    await waitForState(page, 'the (z₁, z₂) plane drawn for every run', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const c = $lab('[data-plane="z1-z2"] canvas.phase-base');
      return state.results?.complete && state.results.edit === state.edit && c.dataset.drawnEdit === String(state.edit) && c.dataset.drawnComplete === 'true';
    });
    await page.locator(plane).scrollIntoViewIfNeeded();
    const { f, before } = await page.evaluate(() => {
      const c = $lab('[data-plane="z1-z2"] canvas.phase-base');
      const { state } = document.querySelector('pathmanifold-lab').store;
      return { f: JSON.parse(c.dataset.frame), before: { start: state.doc.starts[5], past: state.history.past.length } };
    });
    assert.deepEqual(before.start, { e: 2, theta: Math.PI / 2, alpha: Math.PI / 2 }, 'Fig. 5\'s robot 5 starts at e = 2, θ = α = π/2');
    await page.locator('[data-testid="scrub"]').fill('5');
    await waitForState(page, 'the phase dots at 5 s', () => $$lab('canvas.phase-dots').every((c) => c.dataset.drawnTime === '5'));
    const r = await stillBox(page, '[data-plane="z1-z2"] canvas.phase-base');
    /** The page point of (z₁, z₂) in a plane drawn with frame `f` in canvas box `r`. */
    const inPlane = (f, r) => (z1, z2) => ({ x: r.x + f.box.l + ((z1 - f.x0) / (f.x1 - f.x0)) * (f.box.r - f.box.l), y: r.y + f.box.b - ((z2 - f.y0) / (f.y1 - f.y0)) * (f.box.b - f.box.t) });
    const at = inPlane(f, r);
    const radius = f.radius;
    const from = at(2 - 2 * radius, Math.PI), to = at(1, 1);
    await holdDragIn(page, 'z1-z2', from, to, edit);
    await page.mouse.up();
    await planeDrawnAfterDrag(page, 'z1-z2', 'robot 5\'s new start drawn');
    const after = await page.evaluate(() => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const run = state.results.groups[0].runs[5];
      return { start: state.doc.starts[5], past: state.history.past.length, selected: state.selected.index, z: [run.samples.z1[0], run.samples.z2[0]] };
    });
    const { e, theta, alpha } = after.start;
    assert.ok(Math.abs(theta - Math.PI / 2) < 1e-4, `θ kept (${theta})`);
    assert.ok(Math.abs(e - (1 + 2 * radius)) < 0.03 && Math.abs(alpha - (1 - Math.PI / 2)) < 0.03, `e ≈ 1 + 2r, α ≈ 1 − π/2 (${JSON.stringify(after.start)})`);
    // (A start whose direct run would break the curvature bound gets an intermediate goal, and
    // its run is measured from that: this one needs none.)
    assert.ok(Math.abs(after.z[0] - 1) < 0.03 && Math.abs(after.z[1] - 1) < 0.03, `the run starts where it was dropped: z₁ ≈ 1, z₂ ≈ 1 (${after.z})`);
    assert.equal(after.past, before.past + 1, 'one undo step for the drag');
    assert.equal(after.selected, 5, 'the robot dragged is the one selected');
    // Dropped at the plane's left edge: e = z₁ + 2r|sin θ|, and at least 1 cm (left of
    // z₁ = −2r|sin θ| no posture has that z₁).
    const { f2, r2 } = await page.evaluate(() => {
      const c = $lab('[data-plane="z1-z2"] canvas.phase-base');
      return { f2: JSON.parse(c.dataset.frame), r2: c.getBoundingClientRect().toJSON() };
    });
    const ring = inPlane(f2, r2)(after.z[0], after.z[1]), far = { x: r2.x + f2.box.l + 2, y: ring.y };
    await page.mouse.move(ring.x, ring.y);
    await page.mouse.down();
    await page.mouse.move(far.x, far.y, { steps: 6 });
    await page.mouse.up();
    const z1 = f2.x0 + ((far.x - r2.x - f2.box.l) / (f2.box.r - f2.box.l)) * (f2.x1 - f2.x0);
    const want = Math.max(0.01, z1 + 2 * radius);
    await waitForState(page, 'robot 5 at the left edge\'s e', (want) => Math.abs(document.querySelector('pathmanifold-lab').store.state.doc.starts[5].e - want) < 0.02, want);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await waitForState(page, 'both drags undone', () => JSON.stringify(document.querySelector('pathmanifold-lab').store.state.doc.starts[5]) === JSON.stringify({ e: 2, theta: Math.PI / 2, alpha: Math.PI / 2 }));
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the phase portrait draws the manifold, every run, the scrub time and follows selection', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const portrait = page.locator('[data-testid="phase-portrait"]');
    assert.ok(await portrait.isVisible(), 'the phase portrait is shown');
    const edit = await page.evaluate(() => $lab('canvas[data-testid="world"]').dataset.renderedEdit);
    await waitForState(page, 'both planes drawn for the runs shown', (edit) => $$lab('[data-testid="phase-portrait"] canvas.phase-base').every((c) => c.dataset.drawnEdit === edit), edit);
    // (θ, e): pixels of the manifold's colour along e = 2r|sin θ|, Zone 3 shaded under it, nothing above the box.
    const probe = await page.evaluate(() => {
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      const f = JSON.parse(c.dataset.frame);
      const k = c.width / c.getBoundingClientRect().width;
      const ctx = c.getContext('2d');
      const sx = (x) => f.box.l + ((x - f.x0) / (f.x1 - f.x0)) * (f.box.r - f.box.l);
      const sy = (y) => f.box.b - ((y - f.y0) / (f.y1 - f.y0)) * (f.box.b - f.box.t);
      const near = (x, y, rgb) => {
        const img = ctx.getImageData(Math.round(x * k) - 3, Math.round(y * k) - 3, 7, 7).data;
        for (let i = 0; i < img.length; i += 4) {
          if (img[i + 3] > 200 && Math.hypot(img[i] - rgb[0], img[i + 1] - rgb[1], img[i + 2] - rgb[2]) < 40) return true;
        }
        return false;
      };
      const onCurve = [-1.2, -0.9, -0.5, 0.5, 0.9, 1.2].map((th) => near(sx(th), sy(2 * f.radius * Math.abs(Math.sin(th))), [0x6b, 0x5b, 0xd2]));
      const under = ctx.getImageData(Math.round(sx(Math.PI / 2) * k), Math.round(sy(f.radius * 0.5) * k), 1, 1).data;
      return { onCurve, underAlpha: under[3], radius: f.radius };
    });
    assert.ok(Math.abs(probe.radius - 1 / 3) < 1e-6, `the plan's radius r = 1/κmax (${probe.radius})`);
    assert.ok(probe.onCurve.filter(Boolean).length >= 5, `the manifold's colour along e = 2r|sin θ|: ${probe.onCurve}`);
    assert.ok(probe.underAlpha > 0, 'Zone 3 (z₁ ≤ 0) is shaded under the curve');
    // The dots: at the scrub time, where the selected run's recorded (θ, e) and (z₁, z₂) are.
    const runs = await runsOfPage(page, ['t', 'e', 'theta', 'z1', 'z2']);
    await page.locator('[data-testid="run-summary"][data-index="2"]').click();
    await scrubTo(page, 6);
    await showPortrait(page); // it draws while it is in view
    await waitForState(page, 'the dots drawn at t = 6 for robot 2', () => $$lab('[data-testid="phase-portrait"] canvas.phase-dots').every((c) => c.dataset.drawnTime === '6')
      && $$lab('[data-testid="phase-portrait"] canvas.phase-base').every((c) => c.dataset.drawnRobot === '2'));
    const r = runs[2];
    const want = { 'theta-e': [at(r.t, r.theta, 6), at(r.t, r.e, 6)], 'z1-z2': [at(r.t, r.z1, 6), at(r.t, r.z2, 6)] };
    for (const [plane, [x, y]] of Object.entries(want)) {
      const rgba = await page.evaluate(({ plane, x, y }) => {
        const base = $lab(`[data-plane="${plane}"] canvas.phase-base`), dots = $lab(`[data-plane="${plane}"] canvas.phase-dots`);
        const f = JSON.parse(base.dataset.frame);
        const k = dots.width / dots.getBoundingClientRect().width;
        const px = f.box.l + ((x - f.x0) / (f.x1 - f.x0)) * (f.box.r - f.box.l), py = f.box.b - ((y - f.y0) / (f.y1 - f.y0)) * (f.box.b - f.box.t);
        return Array.from(dots.getContext('2d').getImageData(Math.round(px * k), Math.round(py * k), 1, 1).data);
      }, { plane, x, y });
      assert.ok(rgba[3] > 200 && dist(rgba, hex('#2ca02c')) < 60, `robot 2's dot (its colour) at its recorded state in ${plane}: ${rgba}`);
    }
    // Clicking robot 6's curve at its start selects robot 6.
    await showPortrait(page);
    const start = await page.evaluate(({ th, e }) => {
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      const f = JSON.parse(c.dataset.frame);
      const r = c.getBoundingClientRect();
      return { x: r.left + f.box.l + ((th - f.x0) / (f.x1 - f.x0)) * (f.box.r - f.box.l), y: r.top + f.box.b - ((e - f.y0) / (f.y1 - f.y0)) * (f.box.b - f.box.t) };
    }, { th: runs[6].theta[0], e: runs[6].e[0] });
    await page.mouse.click(start.x, start.y);
    await waitForState(page, 'robot 6 selected by a click on its curve', () => $lab('[data-testid="geometry-values"]').dataset.robot === '6');
    // It follows an edit: another preset's runs are drawn.
    await loadPreset(page, 'fig6');
    await showPortrait(page);
    const edit6 = await page.evaluate(() => $lab('canvas[data-testid="world"]').dataset.renderedEdit);
    await waitForState(page, 'the planes drawn for Fig. 6', (edit) => $$lab('[data-testid="phase-portrait"] canvas.phase-base').every((c) => c.dataset.drawnEdit === edit), edit6);
    const axes = await page.evaluate(() => JSON.parse($lab('[data-plane="theta-e"] canvas.phase-base').dataset.frame));
    assert.ok(axes.y1 < 1.5, `Fig. 6's e (0.5 m at most) sets the e axis (to ${axes.y1})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('on a short view (a 1280 x 720 projector at 150 %) the key starts folded, on the desktop open', async () => {
    for (const [viewport, open] of [[{ width: 853, height: 480 }, false], [{ width: 1280, height: 800 }, true]]) {
      const p = await openPage(env.context, env.base, { viewport });
      const { page } = p;
      await waitForState(page, 'the key shown', () => !$lab('[data-testid="key"]').hidden);
      const view = await page.locator('canvas[data-testid="world"]').evaluate((c) => c.clientHeight);
      assert.equal(await page.locator('[data-testid="key"]').evaluate((el) => el.open), open, `${viewport.width} x ${viewport.height} (the view ${view} px tall)`);
      assert.deepEqual(p.errors, [], problems(p));
      await page.close();
    }
  });

  it('at 360 x 740 the planes stack and the key starts folded', async () => {
    const p = await openPage(env.context, env.base, { viewport: NARROW });
    const { page } = p;
    const boxes = await page.$$eval('[data-testid="phase-portrait"] figure', (els) => els.map((el) => el.getBoundingClientRect().toJSON()));
    assert.equal(boxes.length, 2);
    assert.ok(boxes[1].top >= boxes[0].bottom - 1, `the (z₁, z₂) plane is under the (θ, e) plane: ${JSON.stringify(boxes)}`);
    assert.ok(boxes.every((b) => b.width > 250 && b.right <= NARROW.width), 'each plane takes the width');
    assert.equal(await page.locator('[data-testid="key"]').evaluate((el) => el.open), false, 'the key is folded on a phone');
    // Every label on the canvas lies inside it (the α label was cut at its left edge).
    const { labels, size } = await page.evaluate(() => ({ labels: JSON.parse($lab('[data-testid="world"]').dataset.labels), size: $lab('[data-testid="world"]').dataset.renderedSize }));
    const [cw, ch] = size.split('x').map(Number);
    assert.ok(labels.length >= 5, `the geometry's labels are drawn: ${labels.map((l) => l.text)}`);
    for (const l of labels) assert.ok(l.x0 >= -1 && l.y0 >= -1 && l.x1 <= cw + 1 && l.y1 <= ch + 1, `"${l.text}" inside ${size}: ${JSON.stringify(l)}`);
    // Opened, it lies over the robots' handles (they showed through it and took its clicks).
    await page.locator('[data-testid="key"] summary').click();
    const covered = await page.evaluate(() => {
      const key = $lab('[data-testid="key"]').getBoundingClientRect();
      return $$lab('[data-handle]').map((h) => h.getBoundingClientRect()).filter((r) => {
        const [x, y] = [r.x + r.width / 2, r.y + r.height / 2];
        return x > key.left + 2 && x < key.right - 2 && y > key.top + 2 && y < key.bottom - 2;
      }).map((r) => {
        const el = $labAt(r.x + r.width / 2, r.y + r.height / 2);
        return Boolean(el?.closest('[data-testid="key"]'));
      });
    });
    assert.ok(covered.length > 0, 'some handles lie under the open key on a phone');
    assert.ok(covered.every(Boolean), `the key is on top at every handle under it: ${covered}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('pictures: the phase portrait on a touch screen', () => {
  const env = useBrowser(NARROW, { hasTouch: true });

  it('one finger drags a start\'s ring in the (θ, e) plane, even straight down, without scrolling the page', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    // Every run in, and the plane (drawn once in view) drawn for them: the notes above the
    // plane, and its axes, are then final.
    await waitForState(page, 'every run in', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && state.results.edit === state.edit;
    });
    await page.locator('[data-plane="theta-e"]').scrollIntoViewIfNeeded();
    await waitForState(page, 'the (θ, e) plane drawn for all the runs', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      return c.dataset.drawnEdit === String(state.edit) && c.dataset.drawnComplete === 'true';
    });
    await twoFrames(page);
    const { f, r, scroll } = await page.evaluate(() => {
      const c = $lab('[data-plane="theta-e"] canvas.phase-base');
      return { f: JSON.parse(c.dataset.frame), r: c.getBoundingClientRect().toJSON(), scroll: window.scrollY };
    });
    const at = (theta, e) => ({ x: r.x + f.box.l + ((theta - f.x0) / (f.x1 - f.x0)) * (f.box.r - f.box.l), y: r.y + f.box.b - ((e - f.y0) / (f.y1 - f.y0)) * (f.box.b - f.box.t) });
    const { swipe } = await finger(env.context, page);
    // Robot 3 starts at e = 2, θ = α = 0 (Fig. 5): straight down to e = 1.2, a swipe that
    // would scroll the page.
    const from = at(0, 2), to = at(0, 1.2);
    await swipe(from.x, from.y, 0, to.y - from.y);
    await waitForState(page, 'robot 3\'s new start in', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return !state.dragging && state.doc.starts[3].e !== 2 && state.results?.complete && state.results.edit === state.edit;
    });
    const after = await page.evaluate(() => ({ start: document.querySelector('pathmanifold-lab').store.state.doc.starts[3], scroll: window.scrollY }));
    assert.ok(Math.abs(after.start.e - 1.2) < 0.05 && Math.abs(after.start.theta) < 0.05 && after.start.alpha === 0, `robot 3 starts at e ≈ 1.2, θ ≈ 0, α = 0 (${JSON.stringify(after.start)})`);
    assert.equal(after.scroll, scroll, 'the page did not scroll');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('pictures: colours, key and maps', () => {
  const env = useBrowser();

  it('paths coloured by robot: robot 3\'s straight path in its colour, by |κ| otherwise', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('[name="show.geometry"]').uncheck();
    const end = Number(await page.evaluate(() => $lab('[data-testid="scrub"]').max));
    await scrubTo(page, end);
    const to = await fig5Screen(page);
    const point = to(-1, 0); // on robot 3's path from (-2, 0) straight to the goal
    const kappa = await worldPixel(page, point);
    assert.ok(dist(kappa, [68, 1, 84]) < 70, `|κ| = 0 is the ramp's dark end: ${kappa}`);
    assert.deepEqual(await keyEntries(page).then((k) => k.includes('paths')), true);
    await page.locator('[name="show.colors"]').selectOption('robot');
    await waitForState(page, 'the key naming robot colours', () => /robot/.test($lab('[data-testid="key"] [data-key="paths"]')?.textContent ?? ''));
    const robot = await worldPixel(page, point);
    assert.ok(dist(robot, hex(ROBOT_COLORS[3])) < 60, `robot 3's colour on its path: ${robot}`);
    for (const [i, c] of ROBOT_COLORS.entries()) assert.ok(dist(hex(c), hex(OVER_LIMIT)) > 100, `robot ${i}'s colour ${c} is not the over-limit red`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the selected run is drawn over a highlighter band, and the key says so', async () => {
    // Found by a review: in compare mode a row clicked in the table was marked nowhere in the view.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('[name="show.geometry"]').uncheck(); // (its e line would lie on robot 3's path)
    const to = await fig5Screen(page);
    const beside = { ...to(-1, 0), y: to(-1, 0).y + 4 }; // 4 px off robot 3's straight path to the goal
    const band = [252, 230, 157]; // SELECTED_BAND over the view's ground
    await page.evaluate(() => document.querySelector('pathmanifold-lab').select(0, 3));
    await waitForState(page, 'robot 3 selected and drawn', () => document.querySelector('pathmanifold-lab').store.state.selected.index === 3
      && $lab('[data-testid="key"] [data-key="selected"]'));
    await twoFrames(page);
    const on = await worldPixel(page, beside);
    assert.ok(dist(on, band) < 40, `the band beside robot 3's path: ${on}`);
    await page.evaluate(() => document.querySelector('pathmanifold-lab').select(0, 0));
    await waitForState(page, 'robot 0 selected', () => document.querySelector('pathmanifold-lab').store.state.selected.index === 0);
    await twoFrames(page);
    const off = await worldPixel(page, beside);
    assert.ok(off[2] > 235 && dist(off, band) > 60, `no band there once robot 0 is selected: ${off}`);
    assert.match(await page.locator('[data-testid="key"] [data-key="selected"]').textContent(), /the selected run/);
    // Compare mode, the case the review met: a row of another law clicked in the table.
    await page.selectOption('[data-testid="preset"]', 'compare');
    await waitForState(page, 'the compare preset drawn', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.base === 'compare' && state.results?.complete && state.results.groups.length > 1
        && $lab('canvas[data-testid="world"]').dataset.renderedEdit === String(state.edit);
    });
    const row = page.locator('[data-testid="compare-table"] tbody tr').filter({ hasNotText: /Kim/ }).first();
    await row.click();
    const picked = await page.evaluate(() => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const run = state.results.groups[state.selected.group].runs[state.selected.index];
      const k = Math.floor(run.samples.t.length / 2);
      return { group: state.selected.group, x: run.samples.x[k], y: run.samples.y[k] };
    });
    assert.ok(picked.group > 0, 'another law\'s run selected');
    await twoFrames(page);
    // Somewhere within 5 px of its path's middle the band shows (the path itself is drawn over it).
    const around = await page.evaluate(({ x, y }) => {
      const lab = document.querySelector('pathmanifold-lab');
      const c = $lab('canvas[data-testid="world"]');
      const r = c.getBoundingClientRect();
      const v = lab.store.state.view;
      const sx = r.width / 2 + (x - v.cx) * v.scale, sy = r.height / 2 - (y - v.cy) * v.scale;
      const k = c.width / r.width;
      const out = [];
      for (const [dx, dy] of [[4, 0], [-4, 0], [0, 4], [0, -4], [3, 3], [-3, -3], [3, -3], [-3, 3]]) {
        out.push(Array.from(c.getContext('2d').getImageData(Math.round((sx + dx) * k), Math.round((sy + dy) * k), 1, 1).data));
      }
      return out;
    }, picked);
    assert.ok(around.some((px) => dist(px, band) < 45), `the band beside the selected ${JSON.stringify(picked)} run: ${JSON.stringify(around)}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
    // Embedded with the view alone, nobody chose robot 0: no band.
    const e = await openPage(env.context, `${env.base}?embed=1`);
    await waitForState(e.page, 'the embedded view drawn', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && $lab('canvas[data-testid="world"]').dataset.renderedEdit === String(state.edit) && $lab('[data-testid="key"] [data-key="paths"]');
    });
    assert.equal(await e.page.locator('[data-testid="key"] [data-key="selected"]').count(), 0, 'no band drawn (the key lists every mark drawn)');
    assert.deepEqual(e.errors, [], problems(e));
    await e.page.close();
  });

  it('the key lists exactly the marks drawn', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    let keys = await keyEntries(page);
    for (const k of ['paths', 'robots', 'start', 'goal', 'circle-I', 'circle-II', 'geometry']) assert.ok(keys.includes(k), `Fig. 5 keys ${k}: ${keys}`);
    for (const k of ['reference', 'ig', 'zones', 'basin']) assert.ok(!keys.includes(k), `Fig. 5 draws no ${k}: ${keys}`);
    await page.locator('[name="show.manifold"]').uncheck();
    await waitForState(page, 'the circles gone from the key', () => !$lab('[data-testid="key"] [data-key="circle-I"]'));
    await page.locator('[name="show.zones"]').check();
    await waitForState(page, 'the zones in the key', () => Boolean($lab('[data-testid="key"] [data-key="zones"]')), null, { timeout: 60_000 });
    await loadPreset(page, 'fig6');
    keys = await keyEntries(page);
    assert.ok(keys.includes('reference') && !keys.includes('goal') && !keys.includes('zones'), `Fig. 6 keys the reference, no goal, no zones: ${keys}`);
    assert.equal(await page.locator('[name="show.zones"]').isDisabled(), true, 'the zone overlay is off for a moving reference');
    assert.match(await page.evaluate(() => $lab('[name="show.zones"]').closest('label').title), /defined for posture regulation/);
    await loadPreset(page, 'zones');
    keys = await keyEntries(page);
    assert.ok(keys.includes('ig'), `the Zone 2/3 preset keys its intermediate goals: ${keys}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('an edit that moves a robot\'s handle under the open key folds the key out of its way', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const key = page.locator('[data-testid="key"]');
    assert.equal(await key.evaluate((k) => k.open), true, 'the key is open at 1280 x 800');
    const box = await key.boundingBox();
    // A pan that takes handles under it leaves it open (no edit moved them), and Fit brings them back.
    const world = await page.locator('[data-testid="world"]').boundingBox();
    await page.mouse.move(world.x + 300, world.y + 40);
    await page.mouse.down();
    await page.mouse.move(world.x + 600, world.y + 260, { steps: 6 });
    await page.mouse.up();
    await waitForState(page, 'handles under the key', () => {
      const r = $lab('[data-testid="key"]').getBoundingClientRect();
      return $$lab('[data-handle]').some((h) => {
        const c = h.getBoundingClientRect();
        return c.x + c.width / 2 > r.left && c.x + c.width / 2 < r.right && c.y + c.height / 2 > r.top && c.y + c.height / 2 < r.bottom;
      });
    });
    assert.equal(await key.evaluate((k) => k.open), true, 'a pan leaves the key open');
    await page.locator('[data-testid="fit"]').click();
    await waitForState(page, 'fitted again', () => !document.querySelector('pathmanifold-lab').store.state.view.moved);
    // Drag the goal 250 px right: every robot moves with it, and robot 6's start lands where the key was.
    const goal = await centre(handle(page, 'goal-position'));
    await page.mouse.move(goal.x, goal.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(goal.x + 25 * i, goal.y);
    await page.mouse.up();
    await waitForState(page, 'the key folded', () => !$lab('[data-testid="key"]').open && !$lab('[data-handle].dragging'));
    const under = await page.evaluate((r) => $$lab('[data-handle]').map((h) => {
      const c = h.getBoundingClientRect();
      return { name: h.dataset.handle, x: c.x + c.width / 2, y: c.y + c.height / 2 };
    }).filter((h) => h.x > r.x && h.x < r.x + r.width && h.y > r.y && h.y < r.y + r.height)
      .map((h) => ({ ...h, top: $labAt(h.x, h.y)?.dataset?.handle ?? null })), box);
    assert.ok(under.length > 0, 'some handle is where the open key was');
    for (const h of under) assert.equal(h.top, h.name, `${h.name} is in reach`);
    // Opened again over them, it stays open and on top (a key opened to be read).
    await page.locator('[data-testid="key"] summary').click();
    await waitForState(page, 'the key open again', () => $lab('[data-testid="key"]').open);
    await page.locator('[data-testid="play"]').click();
    await waitForState(page, 'a few frames drawn', () => Number($lab('[data-testid="world"]').dataset.renderedTime) > 0.5);
    assert.equal(await key.evaluate((k) => k.open), true, 'it stays open while the scene plays');
    const h = under[0];
    assert.ok(await page.evaluate(({ x, y }) => Boolean($labAt(x, y)?.closest('[data-testid="key"]')), h), 'and on top of the handles under it');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('over a basin map the zones are hatched, not tinted: Zone 1 clear, Zone 2 one way, Zone 3 both ways', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('[data-testid="basin-run"]').click();
    await page.locator('[name="show.zones"]').check();
    await waitForState(page, 'both maps done', () => {
      const s = document.querySelector('pathmanifold-lab').store.state;
      return s.basinMap?.done === s.basinMap?.total && !s.basinMap.running && s.zoneMap?.done === s.zoneMap?.total && !s.zoneMap.running;
    }, null, { timeout: 120_000 });
    await waitForState(page, 'the hatched zones in the key', () => Boolean($lab('[data-testid="key"] [data-key="zones-hatched"]')));
    const keys = await keyEntries(page);
    assert.ok(keys.includes('basin') && !keys.includes('zones'), `the key names the hatching, not the tints: ${keys}`);
    assert.equal(await page.locator('[data-testid="zone-key"]').evaluate((k) => k.classList.contains('hatched')), true, 'the Show panel\'s zone key is hatched too');
    // Per zone cell (its zone read from the tinted picture's alpha), the hatched picture's lines.
    const cells = await page.evaluate(() => {
      const { zoneMap: m } = document.querySelector('pathmanifold-lab').store.state;
      const px = (canvas) => canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
      const [filled, hatched] = [px(m.image), px(m.hatched)];
      const c = filled.width / m.grid.nx;
      const byAlpha = { 41: 1, 82: 2, 102: 3 };
      const out = { 1: [], 2: [], 3: [] };
      for (let j = 0; j < m.grid.ny; j++) {
        for (let i = 0; i < m.grid.nx; i++) {
          const zone = byAlpha[filled.data[((j * c + c / 2) * filled.width + i * c + c / 2) * 4 + 3]];
          if (!zone) continue;
          let rising = 0, falling = 0, other = 0;
          for (let y = j * c; y < (j + 1) * c; y++) {
            for (let x = i * c; x < (i + 1) * c; x++) {
              if (!hatched.data[(y * hatched.width + x) * 4 + 3]) continue;
              if ((x + y) % 6 === 0) rising++; else if (x % 6 === y % 6) falling++; else other++;
            }
          }
          out[zone].push({ rising, falling, other });
        }
      }
      return out;
    });
    for (const zone of [1, 2, 3]) assert.ok(cells[zone].length > 0, `the Fig. 5 overlay has Zone ${zone} cells`);
    assert.ok(cells[1].every((k) => k.rising + k.falling + k.other === 0), 'Zone 1 cells are clear');
    assert.ok(cells[2].every((k) => k.rising > 0 && k.falling === 0 && k.other === 0), 'Zone 2 cells are hatched one way');
    assert.ok(cells[3].every((k) => k.rising > 0 && k.falling > 0 && k.other === 0), 'Zone 3 cells are hatched both ways');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('zone and basin swatches share no colour, and match the maps\' palettes', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const zone = await page.$$eval('[data-testid="zone-key"] [data-code]', (els) => els.map((el) => getComputedStyle(el).backgroundColor));
    const basin = await page.$$eval('[data-testid="basin-key"] [data-code]', (els) => els.map((el) => getComputedStyle(el).backgroundColor));
    assert.equal(zone.length, 3);
    assert.equal(basin.length, 3);
    for (const z of zone) {
      for (const b of basin) assert.ok(dist(rgbOf(z), rgbOf(b)) > 60, `zone ${z} and basin ${b} are far apart`);
    }
    for (const set of [zone, basin]) {
      for (let i = 0; i < 3; i++) for (let j = i + 1; j < 3; j++) assert.ok(dist(rgbOf(set[i]), rgbOf(set[j])) > 40, `${set[i]} and ${set[j]} differ`);
    }
    const palettes = await page.evaluate(async () => {
      const c = await import('/js/colors.js');
      const rgb = (pal) => [1, 2, 3].map((k) => Array.from(pal.subarray(8 * k, 8 * k + 3)));
      return { zone: rgb(c.ZONE_PALETTE), basin: rgb(c.BASIN_PALETTE) };
    });
    zone.forEach((z, k) => assert.deepEqual(rgbOf(z), palettes.zone[k], 'the zone swatch is the zone palette\'s colour'));
    basin.forEach((b, k) => assert.deepEqual(rgbOf(b), palettes.basin[k], 'the basin swatch is the basin palette\'s colour'));
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a basin map is marked stale when the scene changes and cleared by a preset', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('[name="basin.cells"]').selectOption('11');
    await page.click('[data-testid="basin-run"]');
    await waitForState(page, 'the basin map in the key', () => Boolean($lab('[data-testid="key"] [data-key="basin"]')));
    assert.equal(await page.locator('[data-testid="basin-stale"]').isVisible(), false, 'fresh');
    // The exported figure keys the map's cells too.
    const svg = await page.evaluate(() => document.querySelector('pathmanifold-lab').exportSVG());
    assert.match(svg, /basin: converged within limits, over a limit, not converged/, 'the figure\'s key names the basin map\'s colours');
    // A robot moved: the map does not depend on the starts.
    const link = await settledShareLink(page);
    await handle(page, 'robot-0-position').focus();
    await page.keyboard.press('ArrowLeft');
    await waitForState(page, 'robot 0 re-simulated', (link) => $lab('[data-testid="share-link"]').value !== link, link);
    await settledShareLink(page);
    assert.equal(await page.locator('[data-testid="basin-stale"]').isVisible(), false, 'still fresh after moving a start');
    // The limit changed: stale, in the panel and in the key.
    const vmax = page.locator('[name="limits.v_max"]');
    await vmax.fill('0.4');
    await vmax.press('Tab');
    await waitForState(page, 'the basin map marked stale', () => !$lab('[data-testid="basin-stale"]').hidden);
    // The key is the world view's, drawn with its next frame.
    await waitForState(page, 'the key to call the basin map stale', () => /stale/.test($lab('[data-testid="key"] [data-key="basin"]')?.textContent ?? ''),
      undefined, { show: () => $lab('[data-testid="key"] [data-key="basin"]')?.textContent });
    // Set back, the map is the scene's again (the note stayed).
    await vmax.fill('0.5');
    await vmax.press('Tab');
    await waitForState(page, 'the basin map fresh again', () => $lab('[data-testid="basin-stale"]').hidden
      && !document.querySelector('pathmanifold-lab').store.state.basinMap.stale);
    await waitForState(page, 'the key to drop "stale"', () => !/stale/.test($lab('[data-testid="key"] [data-key="basin"]')?.textContent ?? 'stale'));
    // Another preset: cleared.
    await loadPreset(page, 'fig6');
    await waitForState(page, 'the basin map cleared', () => !$lab('[data-testid="key"] [data-key="basin"]') && $lab('[data-testid="basin-stale"]').hidden
      && !document.querySelector('pathmanifold-lab').store.state.basinMap);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('pictures: handles, labels and Fit', () => {
  const env = useBrowser();

  /** Every handle's box and what is topmost at its centre. */
  const handleHits = (page) => page.evaluate(() => $$lab('[data-handle]').map((el) => {
    const r = el.getBoundingClientRect();
    const x = r.left + r.width / 2, y = r.top + r.height / 2;
    return { name: el.dataset.handle, w: r.width, h: r.height, x, y, hit: $labAt(x, y)?.closest('[data-handle]')?.dataset.handle ?? null };
  }));

  for (const preset of ['fig5', 'fig6', 'zones']) {
    it(`${preset}: handles are 24 px targets and each is topmost at its own centre`, async () => {
      const p = await openPage(env.context, env.base);
      const { page } = p;
      if (preset !== 'fig5') await loadPreset(page, preset);
      for (const robot of [0, 1, 2]) {
        await page.locator(`[data-testid="run-summary"][data-index="${robot}"]`).click();
        await waitForState(page, `robot ${robot}'s handles on top`, (r) => $lab(`[data-handle="robot-${r}-position"]`).classList.contains('selected'), robot);
        await page.evaluate(() => $lab('.world-wrap').scrollIntoView({ block: 'start' }));
        await page.mouse.move(0, 0); // no hover
        for (const h of await handleHits(page)) {
          // (To a thousandth of a pixel: a handle placed at a fraction of one measures 23.99997.)
          assert.ok(h.w >= 24 - 1e-3 && h.h >= 24 - 1e-3, `${preset}: ${h.name} is ${h.w} x ${h.h} px`);
          assert.equal(h.hit, h.name, `${preset}, robot ${robot} selected: the handle at ${h.name}'s centre is ${h.hit}`);
        }
      }
      assert.deepEqual(p.errors, [], problems(p));
      await page.close();
    });
  }

  it('zones: labels overlap neither each other nor a handle', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await loadPreset(page, 'zones');
    const labels = await page.evaluate(() => JSON.parse($lab('canvas[data-testid="world"]').dataset.labels));
    const texts = labels.map((l) => l.text);
    // Intermediate goals close together on screen share one label ("2 IGs"): every one is counted once.
    const igs = texts.reduce((n, t) => n + (t === 'IG' ? 1 : Number(/^(\d+) IGs$/.exec(t)?.[1] ?? 0)), 0);
    assert.ok(igs >= 2 && texts.includes('goal'), `the IG and goal labels are placed: ${texts}`);
    assert.ok(texts.filter((t) => /IG/.test(t) && !/at IG/.test(t)).length < igs, `the zones preset's two nearby IGs share a label: ${texts}`);
    // The IGs' manifold circles are small in this view: labelled I and II alone, the key saying whose they are.
    assert.ok(texts.includes('I') && texts.includes('II') && !texts.some((t) => /at IG/.test(t)), `short circle labels: ${texts}`);
    assert.match(await page.evaluate(() => $lab('[data-testid="key"] [data-key="circle-I"]').textContent), /Circle I \(the IG's\)/);
    const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
    // (By more than half a pixel: data-labels holds the boxes rounded to whole pixels.)
    const over = (a, b) => Math.min(a.x1, b.x1) > Math.max(a.x0, b.x0) + 0.5 && Math.min(a.y1, b.y1) > Math.max(a.y0, b.y0) + 0.5;
    for (let i = 0; i < labels.length; i++) {
      for (let j = i + 1; j < labels.length; j++) assert.ok(!over(labels[i], labels[j]), `"${labels[i].text}" and "${labels[j].text}" do not overlap`);
    }
    const handles = (await handleHits(page)).map((h) => ({ name: h.name, x0: h.x - 12 - canvas.x, x1: h.x + 12 - canvas.x, y0: h.y - 12 - canvas.y, y1: h.y + 12 - canvas.y }));
    for (const l of labels) {
      for (const h of handles) assert.ok(!over(l, h), `"${l.text}" ${JSON.stringify(l)} is clear of ${h.name}`);
    }
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('Fit keeps Fig. 6\'s Circle I in view', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await loadPreset(page, 'fig6');
    await page.click('[data-testid="fit"]');
    await settledShareLink(page);
    // The path starts at the origin (the goal handle); robot 1 starts 0.5 m behind it.
    const g = await centre(handle(page, 'goal-position'));
    const r1 = await centre(handle(page, 'robot-1-position'));
    const k = (g.x - r1.x) / 0.5;
    const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
    const r = 1 / 3; // Circle I: centre (0, -r), radius r
    const box = { left: g.x - r * k, right: g.x + r * k, top: g.y, bottom: g.y + 2 * r * k };
    assert.ok(k > 0, `robot 1 is left of the path's start (${k} px/m)`);
    assert.ok(box.left >= canvas.x && box.right <= canvas.x + canvas.width && box.top >= canvas.y && box.bottom <= canvas.y + canvas.height,
      `Circle I ${JSON.stringify(box)} lies in the canvas ${JSON.stringify(canvas)}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('Fit keeps the intermediate goals in view, also those a run stops short of', async () => {
    // The Zone 2/3 starts, stopped after 0.3 s: the runs are 1.3 m and more from their
    // intermediate goals. Without the manifold circles (drawn at the intermediate goal).
    const { PRESETS } = await import('../../www/js/scenario.js');
    const doc = { ...PRESETS.zones, sim: { ...PRESETS.zones.sim, duration: 0.3 } };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}&show=none`);
    const { page } = p;
    await waitForState(page, 'the runs in and fitted', () => {
      const lab = document.querySelector('pathmanifold-lab');
      const { state } = lab.store;
      return state.results?.complete && !state.view.fit && lab.playback.marks().length > 0;
    });
    const { marks, view, w, h } = await page.evaluate(() => {
      const lab = document.querySelector('pathmanifold-lab');
      const c = $lab('canvas[data-testid="world"]').getBoundingClientRect();
      return { marks: [...lab.playback.marks()], view: lab.store.state.view, w: c.width, h: c.height };
    });
    for (let i = 0; i < marks.length; i += 3) {
      const [x, y] = [w / 2 + (marks[i] - view.cx) * view.scale, h / 2 - (marks[i + 1] - view.cy) * view.scale];
      assert.ok(x >= 0 && x <= w && y >= 0 && y <= h, `intermediate goal (${marks[i]}, ${marks[i + 1]}) m at (${x}, ${y}) px lies in the ${w} x ${h} canvas`);
    }
    assert.ok(marks.length >= 6, `two or more intermediate goals (${marks.length / 3})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('plot axes name their units', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await waitForState(page, 'the plots drawn', () => $$lab('[data-plot]').every((el) => el.dataset.axes));
    const labels = await page.$$eval('[data-plot]', (els) => Object.fromEntries(els.map((el) => [el.dataset.plot, el.dataset.axes.split('|')])));
    assert.deepEqual(labels.states, ['t [s]', 'e, z₁ [m]', 'θ, α, z₂ [rad]']);
    assert.deepEqual(labels.commands, ['t [s]', 'v [m/s]', 'κ [1/m]']);
    assert.deepEqual(labels.error, ['t [s]', 'e [m]']);
    // The stacked plots' time axes line up (the error plot keeps an empty right axis).
    const areas = await page.$$eval('[data-plot] .u-over', (els) => els.map((el) => el.getBoundingClientRect()).map((r) => [Math.round(r.left), Math.round(r.right)]));
    assert.equal(new Set(areas.map(String)).size, 1, `one plotting width: ${JSON.stringify(areas)}`);
    // ... and one time scale: every plot ends where the longest run it shows ends.
    await waitForState(page, 'the time axes set', () => $$lab('[data-plot]').every((el) => el.dataset.tEnd));
    const ends = await page.$$eval('[data-plot]', (els) => els.map((el) => Number(el.dataset.tEnd)));
    assert.equal(new Set(ends).size, 1, `one time axis: ${ends}`);
    // The series on the right-hand axis are dashed, in the legend too.
    const swatches = await page.$$eval('[data-plot="states"] .u-legend .u-series', (rows) => Object.fromEntries(rows.map((r) => [r.querySelector('.u-label').textContent, r.querySelector('.u-marker').style.borderStyle])));
    assert.deepEqual(swatches, { 'e [m]': 'solid', 'θ [rad]': 'dashed', 'α [rad]': 'dashed', 'z₁ [m]': 'solid', 'z₂ [rad]': 'dashed' });
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a click on a plot goes to the time under it, on every plot and the slider; a drag along one scrubs', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await waitForState(page, 'every run plotted', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && $lab('[data-testid="plots"]').dataset.drawnEdit === String(state.edit);
    });
    const end = Number(await page.locator('[data-testid="scrub"]').getAttribute('max')); // (the plots' time axis: the runs' span)
    const over = page.locator('[data-plot="commands"] .u-over');
    await over.scrollIntoViewIfNeeded();
    await twoFrames(page);
    const box = await over.boundingBox();
    await page.mouse.click(box.x + box.width * 0.25, box.y + box.height / 2);
    await waitForState(page, 'the time a quarter along', (end) => Math.abs(document.querySelector('pathmanifold-lab').store.state.time - end / 4) < end / 100, end,
      { show: () => document.querySelector('pathmanifold-lab').store.state.time });
    const t = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.time);
    assert.ok(Math.abs(Number(await page.locator('[data-testid="scrub"]').inputValue()) - t) < 0.01, 'the slider is there too');
    await waitForState(page, 'every plot\'s time line there', () => {
      const lines = $$lab('[data-plot] .time-line').map((el) => el.getBoundingClientRect().x);
      return lines.length === 3 && lines.every((x) => Math.abs(x - lines[0]) < 1.5) && !$lab('[data-plot] .time-line').hidden;
    });
    // A drag along the plot scrubs: the time follows the pointer, and stays where it lifts.
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
    await page.mouse.down();
    await waitForState(page, 'the time at the press, half along', (end) => Math.abs(document.querySelector('pathmanifold-lab').store.state.time - end / 2) < end / 100, end);
    await page.mouse.move(box.x + box.width * 0.75, box.y + box.height / 2, { steps: 5 });
    await waitForState(page, 'the time following the drag, three quarters along', (end) => Math.abs(document.querySelector('pathmanifold-lab').store.state.time - (3 * end) / 4) < end / 100, end);
    await page.mouse.up();
    await page.mouse.move(box.x + box.width * 0.9, box.y + box.height / 2);
    await twoFrames(page);
    assert.ok(Math.abs(await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.time) - (3 * end) / 4) < end / 100, 'lifted, the pointer no longer moves the time');
    const tEnd = Number(await page.locator('[data-plot="commands"]').getAttribute('data-t-end'));
    assert.ok(Math.abs(tEnd - end) < 1e-6, `the time axis as it was, no zoom: ${tEnd} against ${end}`);
    assert.ok(await page.locator('[data-testid="plots-hint"]').isVisible(), 'the plots say how');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});
