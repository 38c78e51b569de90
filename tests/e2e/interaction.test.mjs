// Editing the scene (mouse, keyboard, add/remove), playback and exports.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import {
  openPage, openClockedPage, runFrames, waitForState, waitRenderedTime, twoFrames, summaries, waitSummaryCount, waitSummaryChange,
  handle, centre, shareLink, settledShareLink, scenarioFromLink, resolveStarts, problems, alertText, UPDATE_TIMEOUT, useBrowser,
} from './helpers.mjs';
import { PRESETS } from '../../www/js/scenario.js';
import { ordinal } from '../../www/js/lab/format.js';

const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const REPO = fileURLToPath(new URL('../../', import.meta.url));

/** The CLI's `simulate` output for `scenario` (`args` e.g. ['--csv']), from a fresh debug build. */
function cli(scenario, args = []) {
  execFileSync('cargo', ['build', '-q', '-p', 'pathmanifold-cli'], { cwd: REPO, stdio: 'inherit' });
  return execFileSync(`${REPO}target/debug/pathmanifold`, ['simulate', '-', ...args], {
    cwd: REPO, input: JSON.stringify(scenario), maxBuffer: 1 << 30,
  });
}
const DEG = Math.PI / 180;

/** The scenario of the share link once it shows the scene after an edit (it must differ from `before`). */
async function nextScenario(page, before) {
  const link = await settledShareLink(page);
  assert.notEqual(link, before, 'the share link changed with the edit');
  return scenarioFromLink(link);
}

describe('editing the scene', () => {
  const env = useBrowser();

  it('dragging robot-0-position changes robot 0 only', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const before = await summaries(page);
    const link0 = await shareLink(page);
    const from = await centre(handle(page, 'robot-0-position'));
    const goal = await centre(handle(page, 'goal-position'));
    // A quarter of the way towards the goal: e goes from 2 m to about 1.5 m.
    const to = { x: from.x + 0.25 * (goal.x - from.x), y: from.y + 0.25 * (goal.y - from.y) };
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 12 });
    // Held, the handle (its ring marked as dragging) sits under the pointer: a scale on the
    // handle itself would multiply its placement (it drifted 90 px from the pointer).
    const held = handle(page, 'robot-0-position');
    await page.waitForFunction(
      ([el, x, y]) => {
        const b = el.getBoundingClientRect();
        return el.classList.contains('dragging') && Math.hypot(b.x + b.width / 2 - x, b.y + b.height / 2 - y) < 6;
      },
      [await held.elementHandle(), to.x, to.y],
      { timeout: UPDATE_TIMEOUT },
    );
    await page.mouse.up();
    await waitSummaryChange(page, 0, before[0]);
    const scenario = await nextScenario(page, link0);
    const after_ = await summaries(page);
    assert.equal(after_.length, 8);
    assert.notEqual(after_[0].time, before[0].time, `robot 0 data-time changed (${before[0].time} -> ${after_[0].time})`);
    for (let i = 1; i < 8; i++) assert.deepEqual(after_[i], before[i], `robot ${i} unchanged`);
    // The start moved to where it was dropped: about 1.5 m from the goal.
    const starts = await resolveStarts(page, scenario);
    const g = scenario.task?.goal ?? { x: 0, y: 0 };
    const e = Math.hypot(starts[0].x - g.x, starts[0].y - g.y);
    assert.ok(Math.abs(e - 1.5) < 0.1, `robot 0 start is ${e.toFixed(3)} m from the goal after the drag (expected ~1.5)`);
    // The handle followed the pointer.
    const now = await centre(handle(page, 'robot-0-position'));
    assert.ok(Math.hypot(now.x - to.x, now.y - to.y) < 6, `handle is at the drop point (${now.x},${now.y}) vs (${to.x},${to.y})`);
    assert.equal(await alertText(page), '', 'no message in [role=alert]');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a click on a robot\'s path selects it, as a drag or a key step of its handle does; a pan selects nothing', async () => {
    // Found by a review: the Fig. 5 note says "select a robot (click its card or its path)",
    // and dragging robot 3 left the readout describing robot 0.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const selected = () => page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.selected.index);
    await waitForState(page, 'the runs in and drawn', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && $lab('canvas[data-testid="world"]').dataset.renderedEdit === String(state.results.edit);
    });
    assert.equal(await selected(), 0);
    // A point of robot 4's path 20 px or more from every other path (they share the manifold
    // circles once on them), where the canvas itself takes the click.
    const at = await page.evaluate(() => {
      const lab = document.querySelector('pathmanifold-lab');
      const { state } = lab.store;
      const canvas = $lab('canvas[data-testid="world"]');
      const r = canvas.getBoundingClientRect();
      const { cx, cy, scale } = state.view;
      const screen = (x, y) => [r.left + r.width / 2 + (x - cx) * scale, r.top + r.height / 2 - (y - cy) * scale];
      const runs = state.results.groups[0].runs;
      const { x, y } = runs[4].samples;
      for (let k = 5; k < x.length / 2; k += 5) {
        const [sx, sy] = screen(x[k], y[k]);
        const apart = runs.every((run, i) => i === 4 || run.samples.x.every((xi, j) => {
          const [ox, oy] = screen(xi, run.samples.y[j]);
          return Math.hypot(ox - sx, oy - sy) > 20;
        }));
        if (apart && canvas.getRootNode().elementFromPoint(sx, sy) === canvas) return { x: sx, y: sy };
      }
      return null;
    });
    assert.ok(at, 'a point of robot 4\'s path clear of the handles and boxes');
    await page.mouse.click(at.x + 2, at.y);
    await waitForState(page, 'robot 4 selected by a click on its path', () => document.querySelector('pathmanifold-lab').store.state.selected.index === 4);
    // A press on robot 4's path that pans the view selects nothing (robot 0 selected first).
    await page.evaluate(() => document.querySelector('pathmanifold-lab').select(0, 0));
    const view0 = await page.evaluate(() => JSON.stringify(document.querySelector('pathmanifold-lab').store.state.view));
    await page.mouse.move(at.x + 2, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 60, at.y + 30, { steps: 6 });
    await page.mouse.up();
    assert.notEqual(await page.evaluate(() => JSON.stringify(document.querySelector('pathmanifold-lab').store.state.view)), view0, 'the view panned');
    assert.equal(await selected(), 0, 'a pan is no click');
    // Dragging robot 6's start selects robot 6; a key step of robot 2's heading robot 2.
    const from = await centre(handle(page, 'robot-6-position'));
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(from.x + 20, from.y + 10, { steps: 4 });
    await waitForState(page, 'robot 6 selected as its drag starts', () => document.querySelector('pathmanifold-lab').store.state.selected.index === 6);
    await page.mouse.up();
    await handle(page, 'robot-2-heading').focus();
    await page.keyboard.press('ArrowLeft');
    await waitForState(page, 'robot 2 selected by a key step of its heading', () => document.querySelector('pathmanifold-lab').store.state.selected.index === 2);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a refit for a start dragged out of view never zooms in', async () => {
    // A start 10 m from the goal: the fitted view is wide; dragged just past the canvas's
    // right edge the scene is smaller, but the view only moves to show it.
    const doc = { ...PRESETS.fig5, starts: [{ x: -10, y: 0, heading: 0 }] };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    const { page } = p;
    const box = await page.locator('canvas[data-testid="world"]').boundingBox();
    const s0 = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.view.scale);
    const from = await centre(handle(page, 'robot-0-position'));
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width + 20, box.y + box.height / 2, { steps: 10 });
    await page.mouse.up();
    await waitForState(page, 'robot 0 back inside the canvas', (b) => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const r = $lab('[data-handle="robot-0-position"]').getBoundingClientRect();
      const x = r.x + r.width / 2;
      return !state.dragging && state.results?.complete && state.results.edit === state.edit && x > b.x && x < b.x + b.width;
    }, box);
    const s1 = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.view.scale);
    assert.ok(s1 <= s0 + 1e-9, `the scale did not grow (${s0} -> ${s1} px/m)`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('where handles overlap, a press takes the one whose centre is nearest, not the one on top', async () => {
    const doc = { ...PRESETS.fig5, starts: [{ x: -1, y: 0.5, heading: 0 }, { x: -0.93, y: 0.5, heading: 0 }, { x: 1, y: -1, heading: 2 }] };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    const { page } = p;
    const c0 = await centre(handle(page, 'robot-0-position'));
    const c1 = await centre(handle(page, 'robot-1-position'));
    const gap = Math.hypot(c1.x - c0.x, c1.y - c0.y);
    assert.ok(gap > 6 && gap < 20, `the two handles overlap (${gap.toFixed(1)} px apart)`);
    // A point 3 px from robot 1's centre, towards robot 0, where the selected robot 0's
    // handle is on top.
    const at = { x: c1.x + (3 * (c0.x - c1.x)) / gap, y: c1.y + (3 * (c0.y - c1.y)) / gap };
    assert.equal(await page.evaluate(({ x, y }) => $labAt(x, y)?.closest('[data-handle]')?.dataset.handle, at), 'robot-0-position', 'robot 0 is on top there');
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x, at.y + 80, { steps: 6 });
    await page.mouse.up();
    await waitForState(page, 'the drag drawn', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return !state.dragging && state.edit > 1 && state.results?.complete && state.results.edit === state.edit;
    });
    const starts = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.doc.starts);
    assert.ok(starts[1].y < 0, `robot 1 moved down (${JSON.stringify(starts[1])})`);
    assert.deepEqual(starts[0], doc.starts[0], 'robot 0 stayed');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('Escape during a drag takes it back: the scenario as before, no undo step', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const state = () => page.evaluate(() => {
      const { doc, history } = document.querySelector('pathmanifold-lab').store.state;
      return { doc: JSON.stringify(doc), past: history.past.length };
    });
    const s0 = await state();
    const from = await centre(handle(page, 'robot-0-position'));
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(from.x + 80, from.y + 40, { steps: 8 });
    await waitForState(page, 'the drag to move robot 0', (d) => JSON.stringify(document.querySelector('pathmanifold-lab').store.state.doc) !== d, s0.doc);
    await page.keyboard.press('Escape');
    await page.mouse.move(from.x + 120, from.y + 60, { steps: 4 }); // (moves after Escape do nothing)
    await page.mouse.up();
    await waitForState(page, 'the scenario as before the drag, drawn', (d) => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return JSON.stringify(state.doc) === d && !state.dragging && state.results?.complete && state.results.edit === state.edit;
    }, s0.doc);
    assert.deepEqual(await state(), s0, 'the document and the undo history as before the drag');
    const back = await centre(handle(page, 'robot-0-position'));
    assert.ok(Math.hypot(back.x - from.x, back.y - from.y) < 1.5, `robot 0's handle back where it was (${JSON.stringify(from)} -> ${JSON.stringify(back)})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('dragging robot-0-heading turns robot 0, dragging the goal moves it', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const before = await summaries(page);
    let link = await shareLink(page);
    const h0 = (await resolveStarts(page, scenarioFromLink(link)))[0].heading;
    const r1 = await centre(handle(page, 'robot-1-position'));
    // Swing the heading handle a quarter turn round the robot (screen y grows downwards).
    const pos = await centre(handle(page, 'robot-0-position'));
    const tip = await centre(handle(page, 'robot-0-heading'));
    const dx = tip.x - pos.x;
    const dy = tip.y - pos.y;
    await page.mouse.move(tip.x, tip.y);
    await page.mouse.down();
    for (let k = 1; k <= 12; k++) {
      const a = (k / 12) * (Math.PI / 2);
      await page.mouse.move(pos.x + dx * Math.cos(a) + dy * Math.sin(a), pos.y - dx * Math.sin(a) + dy * Math.cos(a));
    }
    await page.mouse.up();
    await waitSummaryChange(page, 0, before[0]);
    const scenario = await nextScenario(page, link);
    const h1 = (await resolveStarts(page, scenario))[0].heading;
    const turned = Math.abs(wrap(h1 - h0)) / DEG;
    assert.ok(turned > 75 && turned < 105, `a quarter-turn drag turns robot 0 by about 90 deg (turned ${turned.toFixed(1)})`);
    const mid = await summaries(page);
    for (let i = 1; i < 8; i++) assert.deepEqual(mid[i], before[i], `robot ${i} unchanged by turning robot 0`);
    const r1now = await centre(handle(page, 'robot-1-position'));
    assert.ok(Math.hypot(r1now.x - r1.x, r1now.y - r1.y) < 1, 'dragging a handle does not pan the view');

    // Drag the goal: it moves by the dragged distance (robot 2 is 2 m from it, which gives the scale).
    link = await shareLink(page);
    const g = await centre(handle(page, 'goal-position'));
    const r2 = await centre(handle(page, 'robot-2-position'));
    const pxPerM = Math.hypot(r2.x - g.x, r2.y - g.y) / 2;
    await page.mouse.move(g.x, g.y);
    await page.mouse.down();
    await page.mouse.move(g.x + 30, g.y - 20, { steps: 8 });
    await page.mouse.up();
    const moved = await nextScenario(page, link);
    const g0 = scenarioFromLink(link).task?.goal ?? { x: 0, y: 0 };
    const g1 = moved.task?.goal ?? { x: 0, y: 0 };
    const dist = Math.hypot(g1.x - g0.x, g1.y - g0.y);
    const expected = Math.hypot(30, 20) / pxPerM;
    assert.ok(Math.abs(dist - expected) < 0.1 * expected + 0.02,
      `the goal moved ${dist.toFixed(3)} m for a ${expected.toFixed(3)} m drag`);
    assert.ok(g1.x > g0.x && g1.y > g0.y, `dragging right and up moves the goal towards +x, +y (${JSON.stringify(g1)})`);
    const gNow = await centre(handle(page, 'goal-position'));
    assert.ok(Math.hypot(gNow.x - g.x - 30, gNow.y - g.y + 20) < 6, 'the goal handle is at the drop point');
    assert.equal(await alertText(page), '', 'no message in [role=alert]');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the panels of numbers wait during a drag and show its final answer at its end', async () => {
    // The summaries, the law's live values and the share link are paced while a handle is
    // dragged (store.js); the drag's end must leave each showing the final edit's runs.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const pos = await centre(handle(page, 'robot-0-position'));
    await page.mouse.move(pos.x, pos.y);
    await page.mouse.down();
    assert.equal(await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.dragging), 'robot-0-position');
    await page.mouse.move(pos.x + 40, pos.y + 25, { steps: 12 });
    await page.mouse.up();
    await settledShareLink(page);
    const final = await page.evaluate(() => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      const s = state.results.groups[0].runs[0].summary;
      return { dragging: state.dragging, edit: state.edit, shown: state.results.edit, time: s.time, maxV: s.max_v, doc: state.doc };
    });
    assert.equal(final.dragging, '', 'the drag is over');
    assert.equal(final.shown, final.edit, 'the runs shown are the final edit\'s');
    const card = (await summaries(page))[0];
    assert.equal(Number(card.time), final.time, 'robot 0\'s card shows the final run');
    assert.equal(Number(card.maxV), final.maxV);
    assert.deepEqual(scenarioFromLink(await shareLink(page)).starts[0], final.doc.starts[0], 'the link holds the final start');
    const law = await page.evaluate(() => {
      const d = $lab('[data-testid="law"]').dataset;
      const run = document.querySelector('pathmanifold-lab').store.state.results.groups[0].runs[0];
      const k = run.samples.t.indexOf(Number(d.t));
      return { k, shown: Number(d.e), e: run.samples.e[k] };
    });
    assert.ok(law.k >= 0 && law.shown === law.e, `the law panel shows the final run's e at its time (${JSON.stringify(law)})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('ArrowLeft on a focused robot-0-heading changes robot 0 (5 degrees per press)', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const before = await summaries(page);
    const link0 = await shareLink(page);
    const h0 = (await resolveStarts(page, scenarioFromLink(link0)))[0].heading;
    await handle(page, 'robot-0-heading').focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowLeft');
    await waitSummaryChange(page, 0, before[0]);
    // The share link is written a moment after each press: wait for the one that shows all three.
    // (A turned start is stored as a world pose, so its heading can be read off the link.)
    const linkHeading0 = () => {
      const v = $lab('[data-testid="share-link"]').value;
      try { return $linkScenario(v).starts[0].heading; } catch { return null; }
    };
    await waitForState(page, 'a share link with robot 0 turned by 15 deg', ({ h0, turn }) => {
      const v = $lab('[data-testid="share-link"]').value;
      let h;
      try { h = $linkScenario(v).starts[0].heading; } catch { return false; }
      return typeof h === 'number' && Math.abs(Math.abs(Math.atan2(Math.sin(h - h0), Math.cos(h - h0))) - turn) < 0.05 * Math.PI / 180;
    }, { h0, turn: 15 * DEG }, { show: linkHeading0 });
    const scenario = scenarioFromLink(await shareLink(page));
    const h1 = (await resolveStarts(page, scenario))[0].heading;
    assert.ok(Math.abs(Math.abs(wrap(h1 - h0)) - 15 * DEG) < 0.1 * DEG,
      `three ArrowLeft presses turn robot 0 by 15 deg (turned ${(wrap(h1 - h0) / DEG).toFixed(3)} deg)`);
    const after_ = await summaries(page);
    const r0 = after_[0];
    assert.ok(r0.time !== before[0].time || r0.maxAbsKappa !== before[0].maxAbsKappa || r0.maxV !== before[0].maxV,
      'robot 0 summary changed');
    for (let i = 1; i < 8; i++) assert.deepEqual(after_[i], before[i], `robot ${i} unchanged`);
    assert.equal(await page.evaluate(() => $labActive()?.dataset?.handle), 'robot-0-heading', 'the handle keeps focus');
    assert.equal(await alertText(page), '', 'no message in [role=alert]');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a start dragged out of view is fitted in once its runs are in, unless the view was zoomed', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const view = () => page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.view);
    const box = await page.locator('canvas[data-testid="world"]').boundingBox();
    const inside = (name) => waitForState(page, `${name} inside the canvas`, ([n, b]) => {
      const lab = document.querySelector('pathmanifold-lab');
      const { state } = lab.store;
      const r = lab.shadowRoot.querySelector(`[data-handle="${n}"]`).getBoundingClientRect();
      const [x, y] = [r.x + r.width / 2, r.y + r.height / 2];
      return !state.dragging && state.results?.complete && state.results.edit === state.edit
        && x > b.x + 10 && x < b.x + b.width - 10 && y > b.y + 10 && y < b.y + b.height - 10;
    }, [name, box]);
    const outOfView = async (name) => {
      const from = await centre(handle(page, name));
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width + 60, box.y + box.height / 2, { steps: 10 });
      await page.mouse.up();
    };
    const v0 = await view();
    await outOfView('robot-0-position');
    await inside('robot-0-position');
    const v1 = await view();
    assert.ok(v1.scale < v0.scale, `the view zoomed out to fit the start (${v0.scale} -> ${v1.scale} px/m)`);
    assert.equal(v1.moved, false, 'the view is still the fitted one');
    // A start dropped with its handle cut by the canvas's edge (its centre 4 px from it) is
    // fitted in too (found by a review: a goal's drag left a start half clipped).
    const from = await centre(handle(page, 'robot-2-position'));
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(from.x, box.y + box.height - 4, { steps: 10 });
    await page.mouse.up();
    await inside('robot-2-position');

    // Zoomed by the user, the view stays as it is: the start goes out of view. (The wheel
    // over a corner of the canvas, clear of the handles.)
    await page.mouse.move(box.x + 15, box.y + box.height - 15);
    await page.mouse.wheel(0, -120);
    await waitForState(page, 'the wheel zoomed in', (s) => document.querySelector('pathmanifold-lab').store.state.view.scale > s, v1.scale);
    const v2 = await view();
    const edit = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.edit);
    await outOfView('robot-1-position');
    await waitForState(page, 'the drag\'s runs drawn', (e) => {
      const lab = document.querySelector('pathmanifold-lab');
      const { state } = lab.store;
      return !state.dragging && state.edit > e && state.results?.complete && state.results.edit === state.edit
        && lab.shadowRoot.querySelector('canvas[data-testid="world"]').dataset.renderedEdit === String(state.edit);
    }, edit);
    await twoFrames(page);
    const v3 = await view();
    assert.deepEqual([v3.scale, v3.cx, v3.cy], [v2.scale, v2.cx, v2.cy], 'a view the user zoomed is left as it is');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('arrow keys move a focused position handle by 0.05 m, with Shift by 0.25 m', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const h = handle(page, 'robot-1-position');
    let link = await shareLink(page);
    const s0 = (await resolveStarts(page, scenarioFromLink(link)))[1];
    const c0 = await centre(h);
    await h.focus();
    await page.keyboard.press('ArrowRight');
    let scenario = await nextScenario(page, link);
    const s1 = (await resolveStarts(page, scenario))[1];
    const d1 = Math.hypot(s1.x - s0.x, s1.y - s0.y);
    assert.ok(Math.abs(d1 - 0.05) < 0.002, `one ArrowRight moves 0.05 m (moved ${d1.toFixed(4)} m)`);
    assert.ok(Math.abs(s1.y - s0.y) < 0.002, `ArrowRight moves horizontally (dx ${s1.x - s0.x}, dy ${s1.y - s0.y})`);
    await waitForState(page, 'robot-1-position to move right on screen', ({ x }) => {
      const r = $lab('[data-handle="robot-1-position"]').getBoundingClientRect();
      return r.x + r.width / 2 > x + 0.5;
    }, c0);
    const c1 = await centre(h);
    assert.ok(c1.x > c0.x, `the handle moved right on screen (${c0.x} -> ${c1.x})`);
    // Its name says where it is now, for a screen reader.
    const said = (v) => v.toFixed(2).replace('-', '−');
    await waitForState(page, 'the handle\'s name with its new place, read out', (want) => $lab('[data-handle="robot-1-position"]').getAttribute('aria-label') === want
      && $lab('[data-testid="handle-said"]').textContent === want, `Robot 1 start position: x ${said(s1.x)} m, y ${said(s1.y)} m`);

    link = await shareLink(page);
    await page.keyboard.press('Shift+ArrowUp');
    scenario = await nextScenario(page, link);
    const s2 = (await resolveStarts(page, scenario))[1];
    const d2 = Math.hypot(s2.x - s1.x, s2.y - s1.y);
    assert.ok(Math.abs(d2 - 0.25) < 0.002, `one Shift+ArrowUp moves 0.25 m (moved ${d2.toFixed(4)} m)`);
    assert.ok(Math.abs(s2.x - s1.x) < 0.002, `ArrowUp moves vertically (dx ${s2.x - s1.x}, dy ${s2.y - s1.y})`);
    await waitForState(page, 'robot-1-position to move up on screen', ({ y }) => {
      const r = $lab('[data-handle="robot-1-position"]').getBoundingClientRect();
      return r.y + r.height / 2 < y - 0.5;
    }, c1);
    const c2 = await centre(h);
    assert.ok(c2.y < c1.y, `the handle moved up on screen (${c1.y} -> ${c2.y})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a long run is drawn from every n-th sample, its numbers the whole run\'s, and says so', async () => {
    // Found by a session: Fig. 6 for an hour recorded 180 000 samples a run; copying,
    // plotting and stroking them all held the main thread for up to 415 ms at a time.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('pathmanifold-lab [data-testid="preset"]').selectOption('fig6');
    await waitForState(page, 'the Fig. 6 preset', () => document.querySelector('pathmanifold-lab').store.state.base === 'fig6'
      && document.querySelector('pathmanifold-lab').store.state.results?.complete);
    assert.equal(await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.results.plan.every), 1, 'a preset is drawn whole');
    await page.fill('input[name="sim.duration"]', '600');
    await page.press('input[name="sim.duration"]', 'Tab');
    await waitForState(page, 'the 600 s runs', () => {
      const r = document.querySelector('pathmanifold-lab').store.state.results;
      return r?.complete && r.plan.settings['sim.duration'] === 600;
    }, null, { timeout: 60_000 });
    const drawn = await page.evaluate(async () => {
      const lab = document.querySelector('pathmanifold-lab');
      const { results, notice } = lab.store.state;
      const whole = JSON.parse(await lab.sim.export('json', results.doc));
      return { every: results.plan.every, notice, n: results.groups[0].runs[0].samples.t.length, t: Array.from(results.groups[0].runs[0].samples.t.slice(0, 3)),
        summary: results.groups[0].runs[0].summary, wholeSummary: whole.runs[0].summary, wholeN: whole.runs[0].samples.t.length, wholeT: whole.runs[0].samples.t.slice(0, 9) };
    });
    assert.equal(drawn.wholeN, 30_001, 'the export holds every sample (600 s at 20 ms)');
    assert.ok(drawn.every > 1 && drawn.n <= 10_001 && drawn.n === Math.ceil(drawn.wholeN / drawn.every) + ((drawn.wholeN - 1) % drawn.every ? 1 : 0), JSON.stringify({ ...drawn, summary: 0, wholeSummary: 0 }));
    assert.deepEqual(drawn.t, [drawn.wholeT[0], drawn.wholeT[drawn.every], drawn.wholeT[2 * drawn.every]], 'every n-th recorded sample');
    assert.deepEqual(drawn.summary, drawn.wholeSummary, 'the cards\' numbers are the whole run\'s');
    assert.match(drawn.notice, new RegExp(`records up to 30,002 samples; the lab draws every ${ordinal(drawn.every)} \\(`));
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a waypoint moved too close to its neighbour is refused, named as its handle is', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.locator('pathmanifold-lab [data-testid="preset"]').selectOption('waypoints');
    await waitForState(page, 'the waypoints preset drawn', () => !!$lab('[data-handle="path-2"]'));
    // Path point 2 at (2, 2), down towards point 1 at (2, 0): at 0.25 m from it the segment
    // is too short for the corner's fillet.
    await handle(page, 'path-2').focus();
    const playTop = () => page.evaluate(() => $lab('[data-testid="play"]').getBoundingClientRect().top);
    const before = await playTop();
    for (let i = 0; i < 7; i++) await page.keyboard.press('Shift+ArrowDown');
    await waitForState(page, 'the refusal', () => /^Path point/.test($lab('[data-testid="alert"]')?.textContent ?? ''));
    // The message lies under the play controls: they stay where the finger was.
    assert.equal(await playTop(), before, 'the play button did not move');
    assert.ok(await page.evaluate(() => $lab('[data-testid="alert"]').getBoundingClientRect().top >= $lab('[data-testid="play"]').getBoundingClientRect().bottom), 'the alert under the play controls');
    const text = await alertText(page);
    assert.match(text, /^Path point \d \(task\.path\.points\[\d\]\): .*point.*\. The picture shows the last scenario that ran\.$/, text);
    // The handle it names is marked where it was dropped (the picture shows the last run),
    // until the document is fixed.
    const named = /^Path point (\d)/.exec(text)[1];
    assert.equal(await handle(page, `path-${named}`).getAttribute('aria-invalid'), 'true', `path-${named} marked`);
    assert.equal(await handle(page, 'path-2').getAttribute('aria-invalid'), 'true', 'the moved handle marked');
    assert.equal(await page.locator('[data-handle][aria-invalid]').count(), named === '2' ? 1 : 2, 'those handles only');
    await handle(page, 'path-2').focus();
    for (let i = 0; i < 7; i++) await page.keyboard.press('Shift+ArrowUp');
    await waitForState(page, 'the waypoints accepted again', () => !$lab('[data-handle][aria-invalid]') && ($lab('[data-testid="alert"]')?.textContent ?? '') === '');
    assert.deepEqual(p.pageErrors, [], problems(p));
    await page.close();
  });

  it('add-robot adds a summary and a handle, remove-robot removes the last', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    assert.equal((await summaries(page)).length, 8);
    const before = await summaries(page);
    await page.click('[data-testid="add-robot"]');
    await waitSummaryCount(page, 9);
    assert.equal(await handle(page, 'robot-8-position').count(), 1, 'robot-8-position handle appears');
    assert.equal(await handle(page, 'robot-8-heading').count(), 1, 'robot-8-heading handle appears');
    await page.waitForFunction(() => $lab('[data-testid="share-link"]').value.includes('#scenario='));
    await page.waitForFunction(() => {
      const v = $lab('[data-testid="share-link"]').value;
      try { return $linkScenario(v).starts.length === 9; } catch { return false; }
    }, null, { timeout: UPDATE_TIMEOUT });
    const added = await summaries(page);
    assert.equal(added[8].index, '8');
    assert.ok(['true', 'false'].includes(added[8].converged), 'the new robot has a summary');
    for (let i = 0; i < 8; i++) assert.deepEqual(added[i], before[i], `robot ${i} unchanged by adding one`);

    assert.equal(await page.locator('[data-testid="remove-robot"]').textContent(), 'Remove robot 8', 'the button names the robot it removes');
    await page.click('[data-testid="remove-robot"]');
    await waitSummaryCount(page, 8);
    assert.equal(await handle(page, 'robot-8-position').count(), 0, 'robot-8-position handle is gone');
    assert.deepEqual(await summaries(page), before, 'back to the original eight');
    await page.click('[data-testid="remove-robot"]');
    await waitSummaryCount(page, 7);
    assert.equal(await handle(page, 'robot-7-position').count(), 0, 'robot-7-position handle is gone');
    assert.deepEqual(await summaries(page), before.slice(0, 7), 'the last robot was removed, the others kept');
    // Down to one robot, the button is off (it did nothing).
    for (let n = 7; n > 1; n--) {
      await page.click('[data-testid="remove-robot"]');
      await waitSummaryCount(page, n - 1);
    }
    assert.equal(await page.locator('[data-testid="remove-robot"]').isDisabled(), true, 'nothing to remove at one robot');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('playback and exports', () => {
  const env = useBrowser();
  // Playback runs on Playwright's fake clock (openClockedPage): the page's animation loop
  // advances by requestAnimationFrame timestamps, so k frames are exactly 16 k ms of page
  // time however busy the machine is.
  const SCRUB = '[data-testid="scrub"]';
  const playing = async (page) => (await page.locator('[data-testid="play"]').getAttribute('aria-label')) === 'Pause';
  /** The scene time the canvas shows (data-rendered-time), exact, and the scrub's value. */
  const shown = async (page) => ({
    time: Number(await page.locator('canvas[data-testid="world"]').getAttribute('data-rendered-time')),
    scrub: Number(await page.locator(SCRUB).inputValue()),
  });
  /** How far the scrub moves over `frames` animation frames. */
  const advance = async (page, frames) => {
    const v0 = Number(await page.locator(SCRUB).inputValue());
    await runFrames(page, frames);
    return Number(await page.locator(SCRUB).inputValue()) - v0;
  };

  it('play advances the scrub input, play again pauses, reset rewinds', async () => {
    const p = await openClockedPage(env.base);
    const { page } = p;
    try {
      const scrub = page.locator(SCRUB);
      const max = Number(await scrub.getAttribute('max'));
      const min = Number((await scrub.getAttribute('min')) ?? 0);
      assert.ok(Number.isFinite(max) && max > min, `scrub has a range (${min}..${max})`);
      await page.click('[data-testid="reset"]');
      const wasPlaying = (await advance(page, 30)) > 0;
      assert.equal(wasPlaying, await playing(page), 'the play button names the state (Pause while playing)');
      await page.click('[data-testid="play"]');
      assert.equal((await advance(page, 30)) > 0, !wasPlaying, 'play toggles the scrub between advancing and still');
      if (wasPlaying) {
        await page.click('[data-testid="play"]');
        assert.ok((await advance(page, 30)) > 0, 'the scrub advances while playing');
      }
      // Now playing: pause, and the value stays put however much page time passes.
      assert.ok(await playing(page), 'playing: the button offers Pause');
      await page.click('[data-testid="play"]');
      const paused = Number(await scrub.inputValue());
      assert.equal(await advance(page, 120), 0, 'pausing stops the scrub (two seconds of page time later it has not moved)');
      assert.equal(await playing(page), false, 'paused: the button offers Play');
      assert.ok(paused > min, 'the scrub moved from the start');
      await page.click('[data-testid="reset"]');
      await runFrames(page, 1);
      assert.equal(Number(await scrub.inputValue()), min, 'reset rewinds the scrub to its start');
      assert.equal((await shown(page)).time, min, 'reset redraws the canvas at the start');
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });

  it('the speed select changes the playback rate', async () => {
    const p = await openClockedPage(env.base);
    const { page } = p;
    try {
      const speed = page.locator('[data-testid="speed"]');
      const options = await speed.evaluate((el) => [...el.options].map((o) => o.value));
      assert.ok(options.length >= 2, `speed has several options: ${options}`);
      const numeric = options.map(Number);
      assert.ok(numeric.every((v) => Number.isFinite(v) && v > 0), `every speed is a positive factor: ${options}`);
      const lo = String(options[numeric.indexOf(Math.min(...numeric))]);
      const hi = String(options[numeric.indexOf(Math.max(...numeric))]);
      // As many frames as keep the fastest speed within half the runs' duration.
      const max = Number(await page.locator(SCRUB).getAttribute('max'));
      const frames = Math.min(100, Math.floor(max / 2 / Number(hi) / 0.016));
      assert.ok(frames >= 10, `the runs last long enough to measure (${max} s)`);
      const pageSeconds = (16 * frames) / 1000;
      const played = async (value) => {
        await speed.selectOption(value);
        await page.click('[data-testid="reset"]');
        await runFrames(page, 1); // the canvas shows t = 0
        if (!(await playing(page))) await page.click('[data-testid="play"]');
        const a = await shown(page);
        await runFrames(page, frames);
        const b = await shown(page);
        await page.click('[data-testid="play"]'); // pause
        assert.ok(Math.abs(b.scrub - b.time) <= 0.005 + 1e-9, `the scrub (${b.scrub}) shows the drawn time (${b.time})`);
        return b.time - a.time;
      };
      const d = {};
      for (const value of new Set([lo, hi, ...options.filter((o) => o === '1')])) {
        d[value] = await played(value);
        assert.ok(Math.abs(d[value] - Number(value) * pageSeconds) < 1e-6,
          `speed ${value}: ${pageSeconds} s of page time play ${Number(value) * pageSeconds} s of the runs (played ${d[value]})`);
      }
      assert.ok(Number(hi) > Number(lo), `the speeds differ (${lo}, ${hi})`);
      assert.ok(Math.abs(d[hi] / d[lo] - Number(hi) / Number(lo)) < 1e-6,
        `speed ${hi} plays ${Number(hi) / Number(lo)} times as fast as ${lo} (${d[hi]} vs ${d[lo]} s)`);
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });

  it('moving the scrub redraws the canvas', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const canvas = page.locator('canvas[data-testid="world"]');
    const scrub = page.locator(SCRUB);
    const max = await scrub.getAttribute('max');
    const min = (await scrub.getAttribute('min')) ?? '0';
    // Sets the scrub, waits until the canvas has drawn that time and the browser has shown it.
    const set = async (v) => {
      await scrub.evaluate((el, v) => {
        el.value = v;
        el.dispatchEvent(new Event('input', { bubbles: true }));
        el.dispatchEvent(new Event('change', { bubbles: true }));
      }, v);
      await waitRenderedTime(page, Number(await scrub.inputValue()));
      await twoFrames(page);
    };
    await set(min);
    const a = await canvas.screenshot();
    await set(max);
    const b = await canvas.screenshot();
    const step = Number((await scrub.getAttribute('step')) ?? 1) || 1;
    assert.ok(Math.abs(Number(await scrub.inputValue()) - Number(max)) <= step, 'the scrub is at its end');
    assert.ok(!a.equals(b), 'the canvas at the end of the runs differs from the start');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  for (const [kind, ext] of [['png', '.png'], ['csv', '.csv'], ['json', '.json']]) {
    it(`export-${kind} downloads a ${ext} file`, async () => {
      const p = await openPage(env.context, env.base);
      const { page } = p;
      const [download] = await Promise.all([
        page.waitForEvent('download', { timeout: UPDATE_TIMEOUT }),
        page.click(`[data-testid="export-${kind}"]`),
      ]);
      const name = download.suggestedFilename();
      assert.ok(name.endsWith(ext), `suggested filename ${name} ends with ${ext}`);
      const path = await download.path();
      const body = await readFile(path);
      assert.ok(body.length > 0, 'the file is not empty');
      if (kind === 'png') {
        assert.deepEqual([...body.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'PNG signature');
        assert.ok(body.length > 1000, `a real picture (${body.length} bytes)`);
      } else if (kind === 'csv') {
        const lines = body.toString('utf8').trim().split(/\r?\n/);
        assert.ok(lines.length >= 2, `a header and data rows (${lines.length} lines)`);
        const cols = lines[0].split(',').length;
        assert.ok(cols >= 2, `several columns: ${lines[0]}`);
        assert.equal(lines[1].split(',').length, cols, 'rows have the header\'s column count');
        const expected = cli(scenarioFromLink(await shareLink(page)), ['--csv']);
        assert.ok(body.equals(expected), `the CSV is byte for byte the CLI's simulate --csv (${body.length} vs ${expected.length} bytes)`);
      } else {
        const doc = JSON.parse(body.toString('utf8'));
        assert.ok(doc && typeof doc === 'object' && Object.keys(doc).length > 0, 'a non-empty JSON object');
        const expected = cli(scenarioFromLink(await shareLink(page))).toString('utf8').replace(/\n$/, '');
        assert.equal(body.toString('utf8'), expected, 'the JSON is byte for byte the CLI\'s simulate output');
      }
      assert.deepEqual(p.errors, [], problems(p));
      await page.close();
    });
  }

  it('an export over 50 MB is offered with its size first: Discard drops it, Save it downloads it', async () => {
    // 60 robots recorded every 10 ms for up to 60 s: about 63 MB of CSV.
    const starts = Array.from({ length: 60 }, (_, i) => {
      const a = (i / 60) * 2 * Math.PI;
      return { x: Number((2 * Math.cos(a)).toFixed(3)), y: Number((2 * Math.sin(a)).toFixed(3)), heading: Number(a.toFixed(4)) };
    });
    const doc = { starts, sim: { dt: 0.01, record_every: 1, duration: 60, tolerance: 1e-8 } };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    const { page } = p;
    let downloads = 0;
    page.on('download', () => { downloads += 1; });
    const offer = page.locator('[data-testid="export-offer"]');
    await page.click('[data-testid="export-csv"]');
    await offer.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    const text = await offer.textContent();
    const mb = Number(/is (\d+) MB/.exec(text)?.[1]);
    assert.ok(mb > 50 && mb < 200, `the offer gives the size in MB (${text})`);
    assert.match(text, /pathmanifold-scenario-runs\.csv is \d+ MB \(60 runs/);
    await page.click('[data-testid="export-discard"]');
    await offer.waitFor({ state: 'hidden' });
    await page.click('[data-testid="export-csv"]');
    await offer.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="export-save"]')]);
    const body = await readFile(await download.path());
    assert.equal(Math.round(body.length / 1e6), mb, 'the file is the size offered');
    assert.equal(downloads, 1, 'only Save it downloaded');
    assert.equal(await offer.isHidden(), true, 'the offer is gone once saved');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});
