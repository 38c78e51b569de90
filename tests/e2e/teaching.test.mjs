// The teaching lab (issue 12, explain, edit, layout): the preset notes, the law with the
// selected run's recorded values, the glossary and tooltips, the κmax note and the steering
// actuator, keyboard play/step/undo, resets, invalid fields, warnings, a bad link kept in the
// address bar, the goal carrying every start, and the layout at 1280x800 and 360x740.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  openPage, openClockedPage, runFrames, twoFrames, waitForState, summaries, waitSummaryCount, handle, settledShareLink, scenarioFromLink,
  resolveStarts, alertText, problems, screenshot, DESKTOP, NARROW, UPDATE_TIMEOUT, useBrowser,
} from './helpers.mjs';
import { PRESETS } from '../../www/js/scenario.js';

const input = (page, name) => page.locator(`[data-testid="panel"] [name="${name}"]`);

/** Types `value` into panel field `name` and commits it (as leaving the field does). */
async function setField(page, name, value) {
  const el = input(page, name);
  await el.fill(String(value));
  await el.dispatchEvent('change');
}

/** Chooses `value` in the panel select `name`. */
const choose = (page, name, value) => input(page, name).selectOption(value);

/** Records every `run` event's detail on window.__runs (the newest last). */
const recordRuns = (page) => page.evaluate(() => {
  window.__runs = [];
  document.querySelector('pathmanifold-lab').addEventListener('run', (ev) => window.__runs.push(ev.detail));
});

/** Waits for a run event whose scenario has actuator `type` with `key` = `value`; returns its detail. */
async function runWith(page, what, { type, key, value }) {
  const find = ({ type, key, value }) => [...(window.__runs ?? [])].reverse()
    .find((d) => d.scenario.actuator?.type === type && d.scenario.actuator[key] === value) ?? null;
  await waitForState(page, what, find, { type, key, value });
  return page.evaluate(find, { type, key, value });
}

/** Moves the focus out of the lab (to the page's body), so that keys reach the lab's shortcuts. */
const blur = (page) => page.evaluate(() => {
  document.querySelector('pathmanifold-lab').shadowRoot.activeElement?.blur();
  document.activeElement?.blur?.();
});

const inViewport = (b, vp) => b && b.x >= -1 && b.y >= -1 && b.x + b.width <= vp.width + 1 && b.y + b.height <= vp.height + 1;

describe('explain it where it happens', () => {
  const env = useBrowser();

  it('each preset has its note next to the canvas; the glossary and every summary row explain the terms', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const explain = page.locator('[data-testid="explain"]');
    assert.equal(await explain.getAttribute('data-preset'), 'fig5');
    const text = await explain.textContent();
    for (const word of ['Space', 'z2', 'Steering', '3.18', 'Robots 1 and 5']) assert.ok(text.includes(word), `the Fig. 5 note mentions ${word}: ${text}`);
    assert.ok(await explain.isVisible(), 'the note is shown');
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitForState(page, 'the Fig. 6 note', () => $lab('[data-testid="explain"]').dataset.preset === 'fig6');
    assert.match(await explain.textContent(), /moving reference/);
    // An edit keeps the note, marked edited.
    await setField(page, 'task.speed', '0.12');
    await waitForState(page, 'the note marked edited', () => /edited/.test($lab('[data-testid="explain"] h3').textContent));
    assert.equal(await explain.getAttribute('data-preset'), 'fig6');

    const terms = await page.$$eval('[data-testid="glossary"] dt', (els) => els.map((el) => el.dataset.term));
    for (const t of ['e', 'θ', 'α', 'z1', 'z2', 'Circle I, II', 'Zone 1, 2, 3', 'rate', 'IG', 'v, ω, κ']) {
      assert.ok(terms.includes(t), `the glossary explains ${t} (${terms.join(' | ')})`);
    }
    assert.match(await page.locator('[data-testid="glossary"]').textContent(), /planned/);
    const rows = await page.$$eval('[data-testid="run-summary"] > span', (els) => els.map((el) => [el.querySelector('b').textContent, el.title]));
    assert.ok(rows.length > 0);
    for (const [label, title] of rows) assert.ok(title.length > 10, `summary row "${label}" has a tooltip`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the law shows the selected run\'s recorded values at the scrub time', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.click('[data-testid="run-summary"][data-index="2"]');
    const time = 3.37;
    await page.locator('[data-testid="scrub"]').evaluate((el, v) => {
      el.value = String(v);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    }, time);
    await waitForState(page, 'the law showing robot 2 near t = 3.37 s', (t) => {
      const d = $lab('[data-testid="law"]').dataset;
      return d.index === '2' && Number(d.t) <= t && Number(d.t) > t - 0.1;
    }, time);
    const shown = await page.locator('[data-testid="law"]').evaluate((el) => ({ ...el.dataset, text: el.textContent }));
    // Led by the idea, for a reader without the paper (a review: the panel cited (7)–(8) only).
    assert.match(await page.locator('[data-testid="law-idea"]').textContent(), /^The idea: two circles of radius r .* pass through R, .* z1 = e − 2r\|sin θ\| is the robot's gap to them .* z2 = θ \+ α /);
    // The same run, simulated by the page's own wasm package from the share link's scenario.
    const scenario = scenarioFromLink(await settledShareLink(page));
    const recorded = await page.evaluate(async ({ s, t }) => {
      const m = await import('/pkg/pathmanifold_web.js');
      await m.default();
      const run = m.simulate(s).runs[2];
      let k = 0;
      while (k + 1 < run.samples.t.length && run.samples.t[k + 1] <= t) k += 1;
      const at = (n) => run.samples[n][k];
      const leg = run.legs[at('leg')];
      return { t: at('t'), e: at('e'), theta: at('theta'), alpha: at('alpha'), z1: at('z1'), z2: at('z2'), vCmd: at('v_cmd'), omegaCmd: at('omega_cmd'), kappaCmd: at('kappa_cmd'), k1: leg.k1, k2: leg.k2 };
    }, { s: scenario, t: time });
    for (const [key, value] of Object.entries(recorded)) {
      assert.equal(Number(shown[key]), value, `the law's ${key} is the recorded value at t = ${recorded.t}`);
    }
    // The panel's four significant digits (an exponent outside [1e-3, 1e4)).
    const fmt = (x) => (Math.abs(x) >= 1e-3 && Math.abs(x) < 1e4 ? x.toPrecision(4) : x.toExponential(3)).replaceAll('-', '−');
    for (const key of ['vCmd', 'omegaCmd', 'kappaCmd', 'z1', 'z2', 'e', 'k1', 'k2']) {
      assert.ok(shown.text.includes(fmt(recorded[key])), `the printed law shows ${key} = ${fmt(recorded[key])}`);
    }
    // θ̇ is core's law at the sample (posture: v_r = ω_r = 0), shown in its own line and in (8).
    const thetaDot = Number(shown.thetaDot);
    assert.ok(Math.abs(thetaDot - recorded.vCmd * Math.sin(recorded.alpha) / recorded.e) < 1e-12, `θ̇ = v sin α / e, got ${shown.thetaDot}`);
    assert.ok(Math.abs(recorded.k2 * Math.tanh(recorded.z2) + 2 * thetaDot - recorded.omegaCmd) < 1e-12, '(8) holds with the θ̇ shown');
    assert.equal(shown.text.split(fmt(thetaDot)).length - 1, 2, `θ̇ = ${fmt(thetaDot)} is printed in its line and in (8)`);
    assert.equal(await page.locator('[data-testid="law"] math').count() >= 5, true, 'the law is written in MathML');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the law is written out with numbers along a moving reference too: path following and waypoints', async () => {
    // v_r, ω_r and θ̇ stayed symbols there (only posture and a line or arc trajectory were
    // known); core's referenceMotion gives them from the sample's t and e.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    for (const [preset, time] of [['path', 10], ['waypoints', 10]]) {
      await page.locator('[data-testid="preset"]').selectOption(preset);
      await waitForState(page, `the ${preset} preset run`, (name) => {
        const s = document.querySelector('pathmanifold-lab').store.state;
        return s.base === name && s.results?.complete;
      }, preset);
      await page.locator('[data-testid="scrub"]').evaluate((el, v) => {
        el.value = String(v);
        el.dispatchEvent(new Event('input', { bubbles: true }));
      }, time);
      await waitForState(page, `the law at t = ${time} s`, (t) => {
        const d = $lab('[data-testid="law"]').dataset;
        return Number(d.t) <= t && Number(d.t) > t - 0.1 && 'vr' in d;
      }, time);
      const d = await page.locator('[data-testid="law"]').evaluate((el) => ({ ...el.dataset }));
      const n = (k) => Number(d[k]);
      assert.ok(n('vr') > 0, `${preset}: v_r = ${d.vr}`);
      // (7) and (8) hold with the values substituted.
      assert.ok(Math.abs(n('k1') * Math.tanh(n('z1')) + n('vr') * Math.cos(n('theta')) - n('vCmd')) < 1e-12, `${preset}: (7)`);
      assert.ok(Math.abs(n('k2') * Math.tanh(n('z2')) + 2 * n('thetaDot') + n('wr') - n('omegaCmd')) < 1e-12, `${preset}: (8)`);
    }
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the κmax note says why Fig. 5 jumps at t = 0, and the steering actuator holds the actual |κ| within κmax', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const note = page.locator('[data-testid="kappa-note"]');
    assert.ok(await note.isVisible(), 'Fig. 5 shows the κmax note');
    // Over only at t = 0, as the paper expects: a note, not a warning.
    assert.equal(await note.getAttribute('data-kind'), 'start');
    assert.equal(await note.evaluate((n) => getComputedStyle(n).backgroundColor), 'rgb(242, 245, 252)');
    const text = await note.textContent();
    assert.match(text, /Robots 1 and 5/);
    assert.match(text, /3\.182 1\/m > κmax = 3/);
    assert.match(text, /t = 0/);
    assert.match(text, /Steering/);
    await recordRuns(page);

    // Equal first-order lags keep ω/v: the actual curvature still jumps.
    await choose(page, 'actuator.type', 'first_order');
    await setField(page, 'actuator.tau_omega', '0.1');
    const lagged = await runWith(page, 'the first-order runs', { type: 'first_order', key: 'tau_omega', value: 0.1 });
    const lagPeak = Math.max(...lagged.summaries.map((x) => x.max_abs_kappa_actual));
    assert.ok(lagPeak > 3.1, `equal first-order lags keep the actual |κ| above κmax (${lagPeak})`);
    await waitForState(page, 'the note about equal lags', () => /ratio ω\/v/.test($lab('[data-testid="kappa-note"]').textContent));

    await choose(page, 'actuator.type', 'steering');
    await input(page, 'actuator.tau_kappa').waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT }); // the steering actuator's τκ
    assert.ok(await input(page, 'actuator.kappa0').isVisible(), 'the steering actuator has a κ0 field');
    assert.equal(await input(page, 'actuator.tau_omega').isVisible(), false, 'and no τω');
    await setField(page, 'actuator.tau_kappa', '0.3');
    const steered = await runWith(page, 'the steering runs', { type: 'steering', key: 'tau_kappa', value: 0.3 });
    assert.equal(steered.summaries.length, 8);
    for (const [i, s] of steered.summaries.entries()) {
      assert.ok(s.max_abs_kappa_actual < 3, `robot ${i}: with steering τκ = 0.3 s the actual |κ| stays below κmax (${s.max_abs_kappa_actual})`);
    }
    assert.ok(steered.summaries[1].max_abs_kappa > 3 && steered.summaries[5].max_abs_kappa > 3, 'the command still jumps above κmax');
    await waitForState(page, 'the note saying the steering holds it', () => $lab('[data-testid="kappa-note"]').dataset.kind === 'held');
    assert.match(await note.textContent(), /within κmax/);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('the κmax note says a start on its manifold circle cannot drive (v = k1 tanh 0), not that a lag would help', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    // κmax = 1: r = 1 m, and Fig. 5's robots 1 and 5 (θ(0) = ∓π/2, e = 2 m) start on their circles.
    await setField(page, 'limits.kappa_max', '1');
    const note = page.locator('[data-testid="kappa-note"]');
    await waitForState(page, 'the note on the robots that cannot drive', () => /manifold circle/.test($lab('[data-testid="kappa-note"]').textContent));
    assert.equal(await note.getAttribute('data-kind'), 'over', 'a start that cannot drive is a warning');
    const text = await note.textContent();
    const stuck = text.split(/(?<=\.)(?=Robot)/).find((l) => l.startsWith('Robots 1 and 5'));
    assert.match(stuck, /z₁\(0\) = 0\.000 m .*on its manifold circle, where the law commands v = k₁ tanh z₁ ≤ 0 \(Sec\. V-B/, stuck);
    assert.match(stuck, /turns on the spot/);
    assert.doesNotMatch(stuck, /Steering|1\.00e\+9/, 'no actuator advice, no internal cap');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('runs still closing in when the duration ends are said to be too short, not failed: Fig. 6 with v_des raised', async () => {
    // Found by a review: following the Fig. 6 note's "raise v_des towards v_max", every card
    // read "not converged" in the preset's 40 s, with no word why.
    const p = await openPage(env.context, `${env.base}?preset=fig6`);
    const { page } = p;
    const note = page.locator('[data-testid="duration-note"]');
    const settled = () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && state.results.edit === state.edit;
    };
    await waitForState(page, 'the preset\'s runs in, every one converged: no note', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && state.results.groups[0].runs.every((r) => r.summary.converged) && $lab('[data-testid="duration-note"]').hidden;
    });
    await setField(page, 'task.speed', '0.45');
    await note.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    await waitForState(page, 'the runs of v_des = 0.45 in', settled);
    const said = await note.textContent();
    assert.match(said, /^Robots 0, 1 and 2 had not converged when the runs ended at the duration, 40 s: still 0\.\d+ to 0\.\d+ m from the reference and closing in\. Raise duration \[s\] under Actuator & integration to watch them arrive/, said);
    assert.equal(await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.results.groups[0].runs.filter((r) => r.summary.converged).length), 0);
    await setField(page, 'sim.duration', '300');
    await waitForState(page, 'every run converged in 300 s', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && state.results.edit === state.edit && state.results.groups[0].runs.every((r) => r.summary.converged);
    }, null, { timeout: 60_000 });
    await waitForState(page, 'the note gone', () => $lab('[data-testid="duration-note"]').hidden);
    const times = await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.results.groups[0].runs.map((r) => r.summary.time));
    assert.ok(times.every((t) => t > 200 && t < 300), `about 250 s, as the Fig. 6 note says: ${times}`);
    // A robot standing still is not closing in: Kanayama's law beside path following's waiting
    // reference (core warns of it) never converges, and no longer duration would help.
    await page.selectOption('[data-testid="preset"]', 'path');
    await page.locator('[name="compare.kanayama"]').check();
    await waitForState(page, 'Kanayama\'s runs in, standing still', () => {
      const { state } = document.querySelector('pathmanifold-lab').store;
      return state.results?.complete && state.results.edit === state.edit && state.results.groups.length === 2
        && state.results.groups[1].runs.some((r) => !r.summary.converged);
    }, null, { timeout: 60_000 });
    assert.equal(await note.isHidden(), true, `no note for a robot that stands still: ${await note.textContent()}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a reference turning close to κmax is warned of, and the κmax note names it as the likely cause', async () => {
    // Found by a review: Fig. 6 at κdes = 2.9 (of 3) peaked at 1e4 to 1e5 1/m with no reason given.
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'fig6');
    await waitForState(page, 'the Fig. 6 preset', () => document.querySelector('pathmanifold-lab').store.state.base === 'fig6'
      && document.querySelector('pathmanifold-lab').store.state.results?.complete);
    assert.equal(await page.locator('[data-testid="field-warning"]').count(), 0, 'the paper\'s κdes = 1 is usual');
    await setField(page, 'task.path.curvature', '2.9');
    const warning = page.locator('[data-testid="field-warning"][data-field="task.path.curvature"]');
    await warning.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    const said = await warning.textContent();
    assert.match(said, /turns at 97 % of κmax, .* commands \|κ\| far over the limit/, 'in the panel\'s words');
    assert.doesNotMatch(said, /kappa|v_max|limits\./, `no code names: ${said}`);
    await waitForState(page, 'the note\'s cause', () => /The likely cause \(⚠ by κdes\): the reference turns at 97 % of κmax/.test($lab('[data-testid="kappa-note"]').textContent), null,
      { timeout: 60_000, show: () => $lab('[data-testid="kappa-note"]').textContent });
    assert.doesNotMatch(await page.locator('[data-testid="kappa-note"]').textContent(), /\d{5}\.\d/, 'no peak written as a row of decimals');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('intermediate goals default to on for Kim–Minor only', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    assert.equal(await input(page, 'task.intermediate_goals').isChecked(), true, 'Fig. 5 (Kim–Minor): intermediate goals on');
    assert.equal(PRESETS.fig5.task.intermediate_goals, undefined, 'the Fig. 5 preset leaves them to core');
    const doc = { controller: { type: 'park_kuipers' }, starts: [{ x: 0.3, y: 0.75, heading: 0 }], sim: { duration: 30 } };
    await page.goto(`${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    await page.waitForSelector('body[data-ready="true"]', { state: 'attached' });
    await waitSummaryCount(page, 1);
    assert.equal(await input(page, 'task.intermediate_goals').isChecked(), false, 'park_kuipers: intermediate goals off');
    assert.match(await page.locator('[data-testid="run-summary"]').textContent(), /IG off/);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('consistent editing', () => {
  const env = useBrowser();

  it('Space plays and pauses, the arrows step the clock by 0.1 s', async () => {
    const p = await openClockedPage(env.base);
    const { page } = p;
    try {
      const play = page.locator('[data-testid="play"]');
      const scrub = page.locator('[data-testid="scrub"]');
      await blur(page);
      assert.equal(await play.getAttribute('aria-label'), 'Play');
      await page.keyboard.press('Space');
      await runFrames(page, 2);
      assert.equal(await play.getAttribute('aria-label'), 'Pause', 'Space starts playing');
      const t0 = Number(await scrub.inputValue());
      await runFrames(page, 20);
      assert.ok(Number(await scrub.inputValue()) > t0, 'the clock advances while playing');
      await page.keyboard.press('Space');
      await runFrames(page, 1);
      assert.equal(await play.getAttribute('aria-label'), 'Play', 'Space again pauses');
      const t1 = Number(await scrub.inputValue());
      await page.keyboard.press('ArrowRight');
      await runFrames(page, 1);
      assert.ok(Math.abs(Number(await scrub.inputValue()) - (t1 + 0.1)) < 1e-6, `→ steps 0.1 s (${t1} -> ${await scrub.inputValue()})`);
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      await runFrames(page, 1);
      assert.ok(Math.abs(Number(await scrub.inputValue()) - (t1 - 0.1)) < 1e-6, '← steps back 0.1 s');
      // Typing in a field keeps its keys: Space there does not play.
      await input(page, 'sim.duration').focus();
      await page.keyboard.press('Space');
      await runFrames(page, 1);
      assert.equal(await play.getAttribute('aria-label'), 'Play', 'Space typed in a field does not play');
      // On the time slider (after scrubbing) Space plays: the slider has no use for it.
      await scrub.focus();
      await page.keyboard.press('Space');
      await runFrames(page, 1);
      assert.equal(await play.getAttribute('aria-label'), 'Pause', 'Space on the time slider plays');
      // ... and its arrows step 0.1 s too, as the hint says (not the slider's own 0.01 s).
      await page.keyboard.press('Space');
      await runFrames(page, 1);
      const t2 = Number(await scrub.inputValue());
      await page.keyboard.press('ArrowRight');
      await runFrames(page, 1);
      assert.ok(Math.abs(Number(await scrub.inputValue()) - (t2 + 0.1)) < 1e-6, `→ on the time slider steps 0.1 s (${t2} -> ${await scrub.inputValue()})`);
      // ↑ and ↓ as → and ←; Page Up and Page Down as Shift+→ and Shift+← (1 s).
      const steps = [['ArrowUp', 0.2], ['ArrowDown', 0.1], ['PageUp', 1.1], ['PageDown', 0.1]];
      for (const [key, expected] of steps) {
        await page.keyboard.press(key);
        await runFrames(page, 1);
        const t = Number(await scrub.inputValue());
        assert.ok(Math.abs(t - (t2 + expected)) < 1e-6, `${key} on the time slider: ${t2} + ${expected} s, got ${t}`);
      }
      await page.keyboard.press('Space');
      await runFrames(page, 1);
      // On a focused handle too (its arrows move it; Space has no other use there).
      await page.locator('[data-handle="robot-0-position"]').focus();
      await page.keyboard.press('Space');
      await runFrames(page, 1);
      assert.equal(await play.getAttribute('aria-label'), 'Play', 'Space on a handle pauses');
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });

  it('a link that opens a preset as it is (?preset=fig6) shows Reset to preset only; after another preset, Reset to link goes back to it', async () => {
    // Found by a review: "Reset to link" stood beside "Reset to preset", doing the same.
    const p = await openPage(env.context, `${env.base}?preset=fig6`);
    const { page } = p;
    const link = page.locator('[data-testid="reset-to-link"]');
    assert.equal(await link.isHidden(), true, 'the link is the preset');
    await page.selectOption('[data-testid="preset"]', 'fig5');
    await waitForState(page, 'Fig. 5, and the way back to the link', () => document.querySelector('pathmanifold-lab').store.state.base === 'fig5'
      && !$lab('[data-testid="reset-to-link"]').hidden);
    await link.click();
    await waitForState(page, 'the link\'s Fig. 6 again', () => document.querySelector('pathmanifold-lab').store.state.preset === 'fig6'
      && $lab('[data-testid="reset-to-link"]').hidden);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a value typed back makes the scenario its preset again, as an undo does', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const named = (preset) => waitForState(page, `the preset ${preset}`, (want) => document.querySelector('pathmanifold-lab').store.state.preset === want
      && $lab('[data-testid="preset"]').value === want, preset);
    await setField(page, 'limits.v_max', '0.4');
    await named('custom');
    await setField(page, 'limits.v_max', '0.5');
    await named('fig5');
    await waitForState(page, 'the note not marked edited', () => !/\(edited\)/.test($lab('[data-testid="explain"] h3').textContent));
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('Ctrl+Z restores the previous document, Ctrl+Shift+Z redoes; reset to preset restores the preset', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const first = scenarioFromLink(await settledShareLink(page));
    assert.deepEqual(first, PRESETS.fig5);
    assert.equal(await page.locator('[data-testid="reset-to-link"]').isHidden(), true, 'no link: no "Reset to link"');
    await setField(page, 'limits.v_max', '0.4');
    await waitForState(page, 'the edited share link', () => $lab('[data-testid="share-link"]').value.includes(encodeURIComponent('"v_max":0.4')));
    const edited = scenarioFromLink(await settledShareLink(page));
    assert.equal(edited.limits.v_max, 0.4);
    await blur(page);
    await page.keyboard.press('Control+z');
    await waitForState(page, 'the undone share link', () => $lab('[data-testid="share-link"]').value.includes(encodeURIComponent('"v_max":0.5')));
    assert.deepEqual(scenarioFromLink(await settledShareLink(page)), first, 'Ctrl+Z restores the previous document');
    assert.equal(await input(page, 'limits.v_max').inputValue(), '0.5', 'and the panel shows it');
    await page.keyboard.press('Control+Shift+Z');
    await waitForState(page, 'the redone share link', () => $lab('[data-testid="share-link"]').value.includes(encodeURIComponent('"v_max":0.4')));
    assert.deepEqual(scenarioFromLink(await settledShareLink(page)), edited, 'Ctrl+Shift+Z redoes it');

    await page.click('[data-testid="add-robot"]');
    await waitSummaryCount(page, 9);
    await page.click('[data-testid="reset-to-preset"]');
    await waitSummaryCount(page, 8);
    assert.deepEqual(scenarioFromLink(await settledShareLink(page)), PRESETS.fig5, 'reset to preset restores the preset\'s document');
    assert.equal(await page.locator('[data-testid="preset"]').inputValue(), 'fig5');

    // Undoing a preset switch brings the preset back, not a 'custom' copy of it.
    await page.locator('[data-testid="preset"]').selectOption('fig6');
    await waitForState(page, 'the Fig. 6 share link', () => $lab('[data-testid="share-link"]').value.includes('trajectory'));
    await blur(page);
    await page.keyboard.press('Control+z');
    await waitForState(page, 'Fig. 5 again', () => $lab('[data-testid="preset"]').value === 'fig5' && !$lab('[data-testid="share-link"]').value.includes('trajectory'));
    assert.deepEqual(scenarioFromLink(await settledShareLink(page)), PRESETS.fig5, 'the undone switch restores Fig. 5');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('reset to link restores the linked document', async () => {
    const doc = { limits: { v_max: 0.4, kappa_max: 2 }, starts: [{ x: 1.5, y: 0.5, heading: 0.3 }, { e: 1, theta: 1, alpha: 0.5 }] };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    const { page } = p;
    const reset = page.locator('[data-testid="reset-to-link"]');
    assert.ok(await reset.isVisible(), 'opened from a link: "Reset to link" is offered');
    await page.click('[data-testid="add-robot"]');
    await waitSummaryCount(page, 3);
    await setField(page, 'limits.kappa_max', '2.5');
    await waitForState(page, 'the edited link', () => $lab('[data-testid="share-link"]').value.includes(encodeURIComponent('"kappa_max":2.5')));
    await reset.click();
    await waitSummaryCount(page, 2);
    await waitForState(page, 'the linked document again', () => $lab('[data-testid="share-link"]').value.includes(encodeURIComponent('"kappa_max":2}')));
    assert.deepEqual(scenarioFromLink(await settledShareLink(page)), doc, 'reset to link restores the link\'s document');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('dragging the goal carries every start, dragged or not', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    // Robot 0 moved (stored as a world pose), the others polar.
    await handle(page, 'robot-0-position').focus();
    await page.keyboard.press('ArrowUp');
    const before = scenarioFromLink(await settledShareLink(page).then(async (l) => {
      await waitForState(page, 'robot 0 stored as a world pose', () => /%22x%22/.test($lab('[data-testid="share-link"]').value));
      return settledShareLink(page);
    }));
    assert.ok(Number.isFinite(before.starts[0].x), 'robot 0 is stored in world coordinates');
    const s0 = await resolveStarts(page, before);
    await handle(page, 'goal-position').focus();
    await page.keyboard.press('Shift+ArrowRight'); // 0.25 m
    await waitForState(page, 'the moved goal', () => /%22x%22%3A0.25/.test($lab('[data-testid="share-link"]').value));
    const after = scenarioFromLink(await settledShareLink(page));
    const s1 = await resolveStarts(page, after);
    for (let i = 0; i < s0.length; i++) {
      assert.ok(Math.abs(s1[i].x - s0[i].x - 0.25) < 1e-6 && Math.abs(s1[i].y - s0[i].y) < 1e-6,
        `robot ${i} moved with the goal (${JSON.stringify(s0[i])} -> ${JSON.stringify(s1[i])})`);
    }
    assert.match(await page.locator('.drag-rule').textContent(), /drag the goal .*every robot moves with it/);
    // The hint says what the scene's own handles do: a path's start carries the robots, a waypoint does not.
    for (const [preset, rule] of [['path', /drag the path's start .*every robot moves with it/], ['waypoints', /drag a waypoint to reshape the path \(the robots stay/]]) {
      await page.selectOption('[data-testid="preset"]', preset);
      await waitForState(page, `the drag rule of ${preset}`, (source) => new RegExp(source).test($lab('.drag-rule').textContent), rule.source);
    }
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a bad field is marked aria-invalid until fixed; κmax = 1e-9 and k2 = 1000 get warnings next to their fields', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const kmax = input(page, 'limits.kappa_max');
    await setField(page, 'limits.kappa_max', '-1');
    await waitForState(page, 'κmax marked invalid', () => $lab('[name="limits.kappa_max"]').getAttribute('aria-invalid') === 'true');
    const alert = await alertText(page);
    assert.match(alert, /^κmax \[1\/m\] under Limits: .*\(marked in the panel; limits\.kappa_max in the scenario document\)\. The picture shows the last scenario that ran\.$/, `the alert names the field, led by its place in the panel (${alert})`);
    assert.match(alert, /κmax \[1\/m\] under Limits/, 'and says where it is in the panel');
    await setField(page, 'limits.kappa_max', '3');
    await waitForState(page, 'κmax valid again', () => !$lab('[name="limits.kappa_max"]').hasAttribute('aria-invalid'));
    assert.equal(await alertText(page), '');

    await setField(page, 'limits.kappa_max', '1e-9');
    const warning = page.locator('[data-testid="field-warning"][data-field="limits.kappa_max"]');
    await warning.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    assert.match(await warning.textContent(), /radius/);
    assert.equal(await warning.evaluate((el) => Boolean(el.previousElementSibling?.querySelector('[name="limits.kappa_max"]'))), true,
      'the warning sits right after its field');
    assert.equal(await kmax.getAttribute('aria-describedby'), await warning.getAttribute('id'));
    await setField(page, 'limits.kappa_max', '3');
    await warning.waitFor({ state: 'detached', timeout: UPDATE_TIMEOUT });

    await input(page, 'gains.manual').check();
    await waitForState(page, 'the manual gains', () => !$lab('[name="controller.k2"]').closest('[hidden]'));
    await setField(page, 'controller.k2', '1000');
    await page.locator('[data-testid="field-warning"][data-field="controller.k2"]').waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a warning about a value goes once the field holds another that is refused', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await setField(page, 'limits.kappa_max', '1e-9');
    const warning = page.locator('[data-testid="field-warning"][data-field="limits.kappa_max"]');
    await warning.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    // Refused: the warning was about 1e-9, which the field no longer holds.
    await setField(page, 'limits.kappa_max', '-1');
    await waitForState(page, 'κmax marked invalid', () => $lab('[name="limits.kappa_max"]').getAttribute('aria-invalid') === 'true');
    await warning.waitFor({ state: 'detached', timeout: UPDATE_TIMEOUT });
    assert.equal(await page.locator('[data-testid="field-error"]').count(), 1, 'the field\'s error is under it');
    // Another field's warning stays while a third field is refused: it is about a value still held.
    await setField(page, 'limits.kappa_max', '1e-9');
    await warning.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    await setField(page, 'limits.v_max', '-1');
    await waitForState(page, 'vmax marked invalid', () => $lab('[name="limits.v_max"]').getAttribute('aria-invalid') === 'true');
    await twoFrames(page);
    assert.equal(await warning.count(), 1, 'the κmax warning stays');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a number field refuses letters and text that is no number with a word, and keeps the scenario', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const vmax = input(page, 'limits.v_max');
    const before = await settledShareLink(page);
    // Select the value and type letters: Chromium would drop them without a word.
    await vmax.click();
    await vmax.press('Control+a');
    await vmax.pressSequentially('abc');
    const refused = await alertText(page);
    assert.match(refused, /^vmax \[m\/s\] under Limits: a letter \("c"\) cannot be part of a number.*\(marked in the panel; limits\.v_max in the scenario document\)$/, `the alert names the field and the character (${refused})`);
    assert.match(refused, /vmax \[m\/s\] under Limits/, 'and says where the field is');
    assert.equal(await vmax.inputValue(), '0.5', 'the field keeps its value (the selection was not replaced)');
    assert.equal(await vmax.getAttribute('aria-invalid'), 'true');
    await vmax.press('Tab');
    await waitForState(page, 'the refusal gone once the field is left with a number', () => $lab('[data-testid="alert"]').hidden);
    // Text that is no number as a whole: the browser reports it as empty, which would reset the field.
    await vmax.click();
    await vmax.press('Control+a');
    await vmax.pressSequentially('1e');
    await vmax.press('Tab');
    await waitForState(page, 'the refusal of "1e"', () => /not a number/.test($lab('[data-testid="alert"]').textContent));
    assert.match(await alertText(page), /^vmax \[m\/s\] under Limits: what is typed is not a number .*the scenario keeps 0\.5 \(marked in the panel; limits\.v_max in the scenario document\)$/);
    assert.equal(await vmax.getAttribute('aria-invalid'), 'true');
    assert.equal(await settledShareLink(page), before, 'the scenario is unchanged');
    await setField(page, 'limits.v_max', '0.4');
    await waitForState(page, 'v_max 0.4 taken', () => $lab('[name="limits.v_max"]').getAttribute('aria-invalid') !== 'true'
      && decodeURIComponent($lab('[data-testid="share-link"]').value).includes('"v_max":0.4'));
    assert.equal(await alertText(page), '');
    // A decimal comma, as a European keyboard types it, is the point it means (it read 35).
    const kmax = input(page, 'limits.kappa_max');
    await kmax.click();
    await kmax.press('Control+a');
    await kmax.pressSequentially('3,5');
    assert.equal(await kmax.inputValue(), '3.5');
    await kmax.press('Tab');
    await waitForState(page, 'kappa_max 3.5 taken', () => decodeURIComponent($lab('[data-testid="share-link"]').value).includes('"kappa_max":3.5'));
    assert.equal(await alertText(page), '');
    // ... but not a second point: "3.5,2" read 3.52.
    await kmax.click();
    await kmax.press('End');
    await kmax.pressSequentially(',2');
    assert.equal(await kmax.inputValue(), '3.52', 'the comma refused, the 2 typed');
    assert.match(await alertText(page), /"," cannot be part of 3\.5: a number has one decimal point/);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('an emptied field says that its default is in force, and what it held (Ctrl+Z brings it back)', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const notice = page.locator('[data-testid="notice"]');
    await setField(page, 'limits.v_max', '1');
    await waitForState(page, 'v_max 1 taken', () => decodeURIComponent($lab('[data-testid="share-link"]').value).includes('"v_max":1'));
    assert.equal(await notice.isVisible(), false, 'no notice for a number typed');
    await setField(page, 'limits.v_max', '');
    await notice.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    assert.equal(await notice.textContent(), 'vmax [m/s] under Limits was emptied: its default, 0.5, is in force (Ctrl+Z or ↶ brings back 1).');
    // ... and under the field itself, which it describes (on a phone the note is a screen away).
    const line = page.locator('[data-testid="field-note"]');
    assert.equal(await line.textContent(), 'Was emptied: its default, 0.5, is in force (Ctrl+Z or ↶ brings back 1).');
    assert.equal(await page.evaluate(() => $lab('[data-testid="field-note"]').parentElement === $lab('[name="limits.v_max"]').closest('label').parentElement
      && $lab('[name="limits.v_max"]').getAttribute('aria-describedby').split(' ').includes('field-note')), true, 'the line is under v_max and describes it');
    await blur(page);
    assert.equal(await input(page, 'limits.v_max').inputValue(), '0.5', 'once left, the field shows the value in force');
    assert.ok(!decodeURIComponent(await settledShareLink(page)).includes('v_max'), 'the document leaves v_max to its default');
    // A gain's default is the paper's rule.
    await input(page, 'gains.manual').check();
    await waitForState(page, 'the manual gains', () => !$lab('[name="controller.k1"]').closest('[hidden]')
      && $lab('[data-testid="notice"]').hidden);
    const k1 = await input(page, 'controller.k1').inputValue();
    await input(page, 'controller.k1').fill('');
    await input(page, 'controller.k1').press('Tab'); // to k2, untouched
    await waitForState(page, 'the gain\'s notice', () => /^k1 \[m\/s\] under Controller was emptied/.test($lab('[data-testid="notice"]').textContent));
    assert.equal(await notice.textContent(), `k1 [m/s] under Controller was emptied: the paper's rule sets it (Ctrl+Z or ↶ brings back ${k1}).`);
    // Ctrl+Z in the next field (it holds nothing typed) undoes the lab's edit, as the note
    // says, and the answer has no such notice.
    assert.equal(await page.evaluate(() => $labActive()?.name), 'controller.k2');
    await page.keyboard.press('Control+z');
    await waitForState(page, 'k1 back', () => $lab('[data-testid="notice"]').hidden
      && /"k1":/.test(decodeURIComponent($lab('[data-testid="share-link"]').value)));
    assert.equal(await input(page, 'controller.k1').inputValue(), k1);
    // Typed and not yet committed, a field keeps its own undo.
    await input(page, 'controller.k2').pressSequentially('9');
    const typed = await input(page, 'controller.k2').inputValue();
    await page.keyboard.press('Control+z');
    assert.notEqual(await input(page, 'controller.k2').inputValue(), typed, 'the browser undid the typing');
    assert.ok(/"k1":/.test(decodeURIComponent(await settledShareLink(page))), 'and the lab did not undo again');
    // A field that has no default, emptied, is refused: it stays empty (not the value in force
    // before), and the alert names it.
    await page.locator('[data-testid="preset"]').selectOption('fig6');
    await waitSummaryCount(page, 3);
    await input(page, 'task.speed').fill('');
    await input(page, 'task.speed').press('Tab'); // (the edit is made as the field is left)
    await waitForState(page, 'the refusal of an empty v_des', () => /^vdes \[m\/s\] under Task: missing/.test($lab('[data-testid="alert"]').textContent));
    assert.equal(await input(page, 'task.speed').inputValue(), '', 'the emptied field stays empty');
    assert.equal(await input(page, 'task.speed').getAttribute('aria-invalid'), 'true');
    assert.equal(await page.locator('[data-testid="field-error"]').textContent(), "missing (type 'trajectory' needs it)", 'the error under the field');
    assert.ok((await input(page, 'task.speed').getAttribute('aria-describedby')).split(' ').includes('field-error'));
    assert.equal(await page.locator('[data-testid="field-note"]').count(), 0, 'the older edit\'s note is gone');
    assert.equal(await notice.isVisible(), false, 'from under the view too');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('Ctrl+Z in the field just committed with Enter shows the value it brought back; in a field holding refused text it is the field\'s own', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const vmax = input(page, 'limits.v_max');
    await vmax.fill('1');
    await vmax.press('Enter');
    await waitForState(page, 'v_max 1 taken', () => /"v_max":1[,}]/.test(decodeURIComponent($lab('[data-testid="share-link"]').value)));
    await vmax.press('Control+z');
    await waitForState(page, 'the undo shown in the field', () => $lab('[name="limits.v_max"]').value === '0.5'
      && /"v_max":0\.5/.test(decodeURIComponent($lab('[data-testid="share-link"]').value)));
    // κmax = 2.5 committed, then "1e" refused in v_max: Ctrl+Z there is the field's, not the lab's.
    await setField(page, 'limits.kappa_max', '2.5');
    await waitForState(page, 'κmax 2.5 taken', () => /"kappa_max":2\.5/.test(decodeURIComponent($lab('[data-testid="share-link"]').value)));
    await vmax.click();
    await vmax.press('Control+a');
    await vmax.pressSequentially('1e');
    await vmax.press('Enter');
    await waitForState(page, 'the refusal of "1e"', () => /not a number/.test($lab('[data-testid="alert"]').textContent));
    await vmax.press('Control+z');
    assert.match(decodeURIComponent(await settledShareLink(page)), /"kappa_max":2\.5/, 'the lab did not undo κmax');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a card never says "none needed" next to zone 3: a huge radius puts the Fig. 5 starts inside their circles', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await setField(page, 'controller.radius', '100');
    // Every card's rows by label, once the zone checks are in.
    await waitForState(page, 'the zones of r = 100', () => {
      const all = $$lab('[data-testid="run-summary"] [data-zone]').map((z) => z.textContent);
      return all.length === 8 && all.every((z) => /^[123]$/.test(z)) && all.includes('3');
    });
    const rows = await page.evaluate(() => $$lab('[data-testid="run-summary"]').map((c) => Object.fromEntries([...c.querySelectorAll(':scope > span')].map((r) => [r.querySelector('b').textContent, r.lastElementChild.textContent]))));
    for (const c of rows.filter((r) => r.zone === '3')) assert.notEqual(c.IG, 'none needed', `a Zone 3 start: ${JSON.stringify(c)}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a bad link typed into the address bar of the open page is refused as on a fresh page, not drawn over the runs', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await page.selectOption('[data-testid="preset"]', 'path');
    await waitSummaryCount(page, 3);
    const bad = JSON.stringify({ limits: { vmax: 1 }, starts: [{ x: 1, y: 0, heading: 0 }] });
    const hash = `#scenario=${encodeURIComponent(bad)}`;
    await page.evaluate((h) => { location.hash = h; }, hash);
    await waitForState(page, 'the refusal', () => /could not be opened.*Showing Fig\. 5 instead/.test($lab('[data-testid="alert"]').textContent));
    const refused = await alertText(page);
    assert.match(refused, /^The share link could not be opened: limits\.vmax: unknown field/);
    assert.doesNotMatch(refused, /\.\.|The picture shows/, `one message, not two that disagree (${refused})`);
    await waitSummaryCount(page, 8); // Fig. 5, not the bad document's one start over the path runs
    assert.equal(await page.locator('[data-testid="preset"]').inputValue(), 'fig5');
    assert.equal(await page.locator('[data-testid="reset-to-link"]').isHidden(), true, 'nothing to reset to');
    await settledShareLink(page);
    assert.equal(await page.evaluate(() => location.hash), hash, 'the bad link is still in the address bar');
    await page.click('[data-testid="undo"]');
    await waitSummaryCount(page, 3);
    assert.equal(await page.locator('[data-testid="preset"]').inputValue(), 'path', 'undo goes back to the document before the link');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a bad share link stays in the address bar', async () => {
    for (const bad of [JSON.stringify({ limits: { v_max: -1 }, starts: [{ x: 1, y: 0, heading: 0 }] }), '{not json']) {
      const hash = `#scenario=${encodeURIComponent(bad)}`;
      const p = await openPage(env.context, `${env.base}${hash}`);
      const { page } = p;
      assert.ok((await alertText(page)).length > 0, 'the bad link is explained');
      await waitSummaryCount(page, 8); // Fig. 5 instead
      assert.equal(await page.evaluate(() => location.hash), hash, `the bad link (${bad}) is still in the address bar`);
      assert.equal(await page.locator('[data-testid="reset-to-link"]').isHidden(), true, 'a bad link has nothing to reset to');
      await page.close();
    }
  });
});

describe('layout keeps the canvas in view', () => {
  const env = useBrowser();

  it('at 1280x800 play, scrub, presets and the show options are in view with the canvas centre', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await screenshot(page, 'teaching-desktop.png');
    const canvas = await page.locator('canvas[data-testid="world"]').boundingBox();
    const c = { x: canvas.x + canvas.width / 2, y: canvas.y + canvas.height / 2 };
    assert.ok(c.x > 0 && c.y > 0 && c.x < DESKTOP.width && c.y < DESKTOP.height, `the canvas centre is in view (${JSON.stringify(c)})`);
    for (const sel of ['[data-testid="play"]', '[data-testid="scrub"]', '[data-testid="preset"]', '[name="show.manifold"]', '[name="show.zones"]']) {
      assert.ok(inViewport(await page.locator(sel).first().boundingBox(), DESKTOP), `${sel} is in view at 1280x800`);
    }
    // The panel scrolls on its own: its last controls come into view without moving the canvas.
    await page.locator('[data-testid="export-json"]').scrollIntoViewIfNeeded();
    const moved = await page.locator('canvas[data-testid="world"]').boundingBox();
    assert.ok(inViewport(await page.locator('[data-testid="export-json"]').boundingBox(), DESKTOP), 'the panel\'s last button can be reached');
    assert.ok(Math.abs(moved.y - canvas.y) < 1, `reaching it leaves the canvas where it was (${canvas.y} -> ${moved.y})`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('at 360x740 the preset select and play are on the first screen; a wide table says it scrolls', async () => {
    const p = await openPage(env.context, env.base, { viewport: NARROW });
    const { page } = p;
    await screenshot(page, 'teaching-narrow.png');
    assert.ok(inViewport(await page.locator('[data-testid="preset"]').boundingBox(), NARROW), 'the preset select is on the first screen');
    assert.ok(inViewport(await page.locator('[data-testid="play"]').boundingBox(), NARROW), 'play is on the first screen');
    await page.selectOption('[data-testid="preset"]', 'compare');
    await waitForState(page, 'the compare table marked as scrolling', () => $lab('[data-testid="compare-wrap"]').hasAttribute('data-scrolls'));
    assert.ok(await page.locator('[data-testid="scroll-hint"]').isVisible(), 'the hint is shown');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});
