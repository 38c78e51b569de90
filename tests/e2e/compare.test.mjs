// Compare mode (several controllers from the same starts, a sortable metrics table) and the
// basin map (a grid of starts computed in a Web Worker, with progress, cancel and clear).
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  launchProfile, openPage, openClockedPage, runFrames, release, waitForState, within, twoFrames, handle, summaries, waitSummaryCount, waitSummaryChange,
  shareLink, scenarioFromLink, screenshot, problems, alertText, UPDATE_TIMEOUT, SCREENSHOTS, useBrowser,
} from './helpers.mjs';
import { join } from 'node:path';

const VIEWPORT = { width: 1280, height: 900 };
const COLUMNS = ['controller', 'robot', 'converged', 'time', 'path', 'max_v', 'max_kappa', 'violations'];
const CLASSICS = ['aicardi', 'astolfi', 'park_kuipers'];
/** How the page names each controller type to a reader (never the document's code name). */
const NAMES = { kim_minor: 'Kim & Minor 2008', aicardi: 'Aicardi et al. 1995', astolfi: 'Astolfi 1999', park_kuipers: 'Park & Kuipers 2011' };
/** How long an 11-cell basin map may take (a bound for a broken page, never the thing tested). */
const BASIN_TIMEOUT = 60_000;

const ROWS = '[data-testid="compare-table"] tbody tr';
const WRAP = '[data-testid="compare-wrap"]';

/** Waits until the compare table has exactly `n` body rows (0: until compare-wrap is hidden). */
async function waitRows(page, n, timeout = UPDATE_TIMEOUT) {
  await page.waitForFunction(({ n, rows, wrap }) => {
    const w = $lab(wrap);
    if (!w) return false;
    if (n === 0) return w.hidden || getComputedStyle(w).display === 'none';
    return !w.hidden && $$lab(rows).length === n;
  }, { n, rows: ROWS, wrap: WRAP }, { timeout });
}

/** Every body row as { group, index, cells: { key: text } }, in table order. */
async function tableRows(page) {
  return page.evaluate(({ rows }) => {
    const keys = $$lab('[data-testid="compare-table"] thead th').map((th) => th.dataset.key);
    return $$lab(rows).map((tr) => ({
      group: tr.dataset.group,
      index: tr.dataset.index,
      selected: tr.classList.contains('selected'),
      cells: Object.fromEntries([...tr.cells].map((td, k) => [keys[k], td.textContent.trim()])),
    }));
  }, { rows: ROWS });
}

/** A cell's number: "–" (no time) sorts last, "∞ ..." is infinite, "a / b" is a + b. */
function cellNumber(text) {
  if (text === '–' || text.startsWith('∞')) return Infinity;
  if (text === '✓') return 1;
  if (text === '✗') return 0;
  if (text.includes('/')) return text.split('/').reduce((s, t) => s + Number(t.trim()), 0);
  const v = Number(text);
  if (!Number.isFinite(v)) throw new Error(`cell text "${text}" is not a number`);
  return v;
}

/** The th of column `key`. */
const th = (page, key) => page.locator(`[data-testid="compare-table"] thead th[data-key="${key}"]`);

async function sortBy(page, key) {
  await th(page, key).locator('button').click();
}

/** A screenshot of one element (full-page shots of this page can hang in headless Chromium). */
async function elementShot(locator, name) {
  await screenshot(locator.page(), name); // makes sure the directory exists; overwritten below
  await locator.scrollIntoViewIfNeeded();
  await locator.screenshot({ path: join(SCREENSHOTS, name) });
}

/** The world canvas as a data URL (its exact pixels). */
const canvasPixels = (page) => page.locator('canvas[data-testid="world"]').evaluate((c) => c.toDataURL('image/png'));

/** How far the scrub moves over `frames` animation frames (a page on the fake clock). */
async function advance(page, frames) {
  const v0 = Number(await page.locator('[data-testid="scrub"]').inputValue());
  await runFrames(page, frames);
  return Number(await page.locator('[data-testid="scrub"]').inputValue()) - v0;
}

/** Pauses playback and rewinds to t = 0 so the canvas is still (on either clock). */
async function stillAtStart(page, clocked = false) {
  if ((await page.locator('[data-testid="play"]').textContent()).includes('Pause')) await page.click('[data-testid="play"]');
  await page.click('[data-testid="reset"]');
  if (clocked) await runFrames(page, 2); else await twoFrames(page);
}

const progressHidden = (page) => page.locator('[data-testid="basin-progress"]').evaluate(
  (el) => el.hidden || getComputedStyle(el).display === 'none');
const progressValue = (page) => page.locator('[data-testid="basin-progress"]').evaluate((el) => el.value);

/** Waits until the basin map has `rows` of its `n` rows (the progress bar says rows / n). */
function waitBasinRows(page, rows, n) {
  return waitForState(page, `basin-progress at ${rows} of ${n} rows`,
    (v) => Math.abs($lab('[data-testid="basin-progress"]').value - v) < 1e-9, rows / n,
    { show: () => $lab('[data-testid="basin-progress"]').value });
}

/** Waits until the basin computation is over (basin-progress hidden). */
function waitBasinDone(page) {
  return waitForState(page, 'the basin map to finish (basin-progress hidden)', () => {
    const el = $lab('[data-testid="basin-progress"]');
    return el.hidden || getComputedStyle(el).display === 'none';
  }, null, { timeout: BASIN_TIMEOUT });
}

/** The scene time the canvas shows (data-rendered-time). */
const renderedTime = (page) => page.locator('canvas[data-testid="world"]').getAttribute('data-rendered-time').then(Number);

/**
 * Checks the main thread serves the user while a (gated) basin computation is in progress:
 * play toggles and the scrub advances with page time, pause stops it, and a handle moved
 * with the keyboard re-simulates its robot.
 */
async function respondsWhileComputing(page, label, { moveHandle = true } = {}) {
  const speed = Number(await page.locator('[data-testid="speed"]').inputValue());
  await page.click('[data-testid="play"]');
  assert.match(await page.locator('[data-testid="play"]').textContent(), /Pause/, `${label}: play toggles to Pause`);
  const t0 = await renderedTime(page);
  assert.ok((await advance(page, 25)) > 0, `${label}: the scrub advances`);
  assert.ok(Math.abs((await renderedTime(page)) - t0 - speed * 0.4) < 1e-6,
    `${label}: 0.4 s of page time play ${speed * 0.4} s at speed ${speed}`);
  await page.click('[data-testid="play"]');
  assert.match(await page.locator('[data-testid="play"]').textContent(), /Play/, `${label}: play toggles back`);
  assert.equal(await advance(page, 25), 0, `${label}: paused, the scrub stays`);
  if (!moveHandle) return;
  const before = (await summaries(page))[0];
  await handle(page, 'robot-0-position').focus();
  await page.keyboard.press('ArrowRight');
  await waitSummaryChange(page, 0, before);
}

async function selectPreset(page, value, robots) {
  await page.selectOption('[data-testid="preset"]', value);
  await waitSummaryCount(page, robots);
}

describe('compare mode', () => {
  const env = useBrowser(VIEWPORT);

  it('the compare preset shows a legend and a 12-row table; the summaries keep the 3 Kim–Minor runs', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    assert.equal(await page.locator(WRAP).isVisible(), false, 'compare-wrap is hidden on the default Fig. 5 page');
    const options = await page.$$eval('[data-testid="preset"] option', (os) => os.map((o) => o.value));
    assert.ok(options.includes('compare'), `the preset select offers "compare" (${options})`);
    await selectPreset(page, 'compare', 3);
    await waitRows(page, 12);
    assert.ok(await page.locator(WRAP).isVisible(), 'compare-wrap is visible');
    assert.equal(await page.locator(`${WRAP} [data-testid="controller-legend"]`).count(), 1, 'the legend is inside compare-wrap');
    assert.equal(await page.locator(`${WRAP} [data-testid="compare-table"]`).count(), 1, 'the table is inside compare-wrap');

    const legend = page.locator('[data-testid="controller-legend"]');
    assert.ok(await legend.isVisible(), 'the controller legend is visible');
    const entries = await legend.evaluate((el) => [...el.children].map((c) => c.textContent.trim()));
    assert.equal(entries.length, 4, `one legend entry per controller: ${JSON.stringify(entries)}`);
    assert.equal(entries[0], `${NAMES.kim_minor} (coloured by |κ|)`, 'the first legend entry is Kim–Minor');
    for (const [k, name] of CLASSICS.entries()) assert.equal(entries[k + 1], NAMES[name], `legend entry ${k + 1} names ${name} as a reader knows it`);
    const key = await page.$$eval('[data-testid="key"] li[data-key^="controller-"]', (els) => els.map((e) => e.textContent.trim()));
    for (const name of CLASSICS) assert.ok(key.includes(NAMES[name]), `the key names ${NAMES[name]} (${key})`);

    const keys = await page.$$eval('[data-testid="compare-table"] thead th', (ths) => ths.map((t) => t.dataset.key));
    assert.deepEqual(keys, COLUMNS, 'the header columns (th data-key)');
    for (const key of COLUMNS) {
      assert.equal(await th(page, key).locator('button').count(), 1, `th[data-key="${key}"] holds a sort button`);
    }

    const rows = await tableRows(page);
    assert.equal(rows.length, 12, '4 controllers x 3 robots');
    const pairs = rows.map((r) => `${r.group}:${r.index}`).sort();
    const expected = [];
    for (let g = 0; g < 4; g++) for (let i = 0; i < 3; i++) expected.push(`${g}:${i}`);
    assert.deepEqual(pairs, expected.sort(), 'each (controller, robot) pair has exactly one row (data-group, data-index)');
    for (const r of rows) {
      assert.equal(Object.keys(r.cells).length, COLUMNS.length, `row ${r.group}:${r.index} has a cell per column`);
      assert.equal(r.cells.robot, r.index, `row ${r.group}:${r.index}: the robot cell matches data-index`);
      for (const key of ['time', 'path', 'max_v', 'max_kappa', 'violations', 'converged']) cellNumber(r.cells[key]);
    }
    // The controller column names one controller per group; group 0 is Kim–Minor.
    const labelOf = new Map();
    for (const r of rows) {
      if (labelOf.has(r.group)) assert.equal(r.cells.controller, labelOf.get(r.group), `group ${r.group} has one controller label`);
      labelOf.set(r.group, r.cells.controller);
    }
    assert.equal(new Set(labelOf.values()).size, 4, `four distinct controller labels: ${[...labelOf.values()]}`);
    assert.equal(labelOf.get('0'), NAMES.kim_minor, 'group 0 is Kim–Minor');
    for (const [k, name] of CLASSICS.entries()) {
      assert.equal(labelOf.get(String(k + 1)), NAMES[name], `group ${k + 1} is ${name}, named as a reader knows it`);
    }

    // The summary cards are the Kim–Minor runs only.
    const cards = await summaries(page);
    assert.equal(cards.length, 3, 'three run-summary cards');
    for (const card of cards) {
      const row = rows.find((r) => r.group === '0' && r.index === card.index);
      assert.ok(row, `Kim–Minor row for robot ${card.index}`);
      assert.equal(Number(row.cells.max_v).toFixed(3), Number(card.maxV).toFixed(3),
        `card ${card.index} max v matches the Kim–Minor row`);
      const t = row.cells.time === '–' ? '' : row.cells.time;
      assert.equal(t, card.time === '' ? '' : Number(card.time).toFixed(1), `card ${card.index} time matches the Kim–Minor row`);
    }
    const share = scenarioFromLink(await shareLink(page));
    assert.deepEqual(share.controllers?.map((c) => c.type), ['kim_minor', ...CLASSICS], 'the share link lists the four controllers');
    for (const name of CLASSICS) {
      assert.ok(await page.locator(`input[name="compare.${name}"]`).isChecked(), `compare.${name} is checked in the panel`);
    }
    const basinOptions = await page.$$eval('select[name="basin.controller"] option', (os) => os.map((o) => o.value));
    assert.deepEqual(basinOptions, ['0', '1', '2', '3'], 'basin.controller offers the four controllers');
    // The note names each law's robots over the limits, each with its own peak, v as well as
    // κ (Aicardi's 2 m/s, four times vmax, was only red in the table).
    await waitForState(page, 'the note on the limits', () => /Over vmax/.test($lab('[data-testid="kappa-note"]')?.textContent ?? ''));
    const note = await page.locator('[data-testid="kappa-note"]').textContent();
    assert.match(note, /Aicardi et al\. 1995 robots 1 \(turns on the spot\), 2 \(peak \d+(\.\d)? 1\/m\)/, note);
    assert.match(note, /Over vmax = 0\.5 m\/s \(the card's or table's red \|v\|\): Aicardi et al\. 1995 robots 0 \(\d\.\d{3} m\/s\)/, note);

    await stillAtStart(page);
    await screenshot(page, 'desktop-compare.png');
    await elementShot(page.locator(WRAP), 'desktop-compare-table.png');
    assert.equal(await alertText(page), '', 'no message in [role=alert]');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('a header button sorts by its column, ascending then descending', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await selectPreset(page, 'compare', 3);
    await waitRows(page, 12);
    for (const key of ['max_v', 'path', 'max_kappa']) {
      await sortBy(page, key);
      assert.equal(await th(page, key).getAttribute('aria-sort'), 'ascending', `${key}: first click sorts ascending`);
      for (const other of COLUMNS.filter((c) => c !== key)) {
        assert.equal(await th(page, other).getAttribute('aria-sort'), null, `${key} ascending: th[data-key="${other}"] has no aria-sort`);
      }
      let values = (await tableRows(page)).map((r) => cellNumber(r.cells[key]));
      assert.equal(values.length, 12);
      for (let k = 1; k < values.length; k++) {
        assert.ok(values[k - 1] <= values[k], `${key} ascending: row ${k - 1} (${values[k - 1]}) <= row ${k} (${values[k]}) in ${values}`);
      }
      assert.ok(values[0] < values[values.length - 1], `${key}: the column is not constant (${values})`);
      await sortBy(page, key);
      assert.equal(await th(page, key).getAttribute('aria-sort'), 'descending', `${key}: second click sorts descending`);
      values = (await tableRows(page)).map((r) => cellNumber(r.cells[key]));
      for (let k = 1; k < values.length; k++) {
        assert.ok(values[k - 1] >= values[k], `${key} descending: row ${k - 1} (${values[k - 1]}) >= row ${k} (${values[k]}) in ${values}`);
      }
    }
    // Sorting by controller groups the rows by label.
    await sortBy(page, 'controller');
    assert.equal(await th(page, 'controller').getAttribute('aria-sort'), 'ascending');
    const labels = (await tableRows(page)).map((r) => r.cells.controller);
    const sorted = [...labels].sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
    assert.deepEqual(labels, sorted, `controller ascending: ${labels}`);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('clicking a table row selects it and names robot and controller above the plots', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await selectPreset(page, 'compare', 3);
    await waitRows(page, 12);
    const heading = page.locator('[data-testid="plot-robot"]');
    for (const [group, index, name] of [['1', '1', 'aicardi'], ['3', '2', 'park_kuipers'], ['2', '0', 'astolfi']]) {
      await page.click(`${ROWS}[data-group="${group}"][data-index="${index}"]`);
      await waitForState(page, `row ${group}:${index} selected`, ({ rows, group, index }) =>
        $lab(`${rows}[data-group="${group}"][data-index="${index}"]`)?.classList.contains('selected'),
      { rows: ROWS, group, index });
      const rows = await tableRows(page);
      const selected = rows.filter((r) => r.selected).map((r) => `${r.group}:${r.index}`);
      assert.deepEqual(selected, [`${group}:${index}`], `exactly the clicked row has class "selected" (${selected})`);
      const text = (await heading.textContent()).trim();
      assert.match(text, new RegExp(`robot ${index}\\b`), `plot-robot names robot ${index} ("${text}")`);
      assert.equal(text, `robot ${index}, ${NAMES[name]}`, 'plot-robot reads "robot <i>, <controller>"');
      await page.locator('[data-testid="phase-portrait"]').scrollIntoViewIfNeeded(); // drawn only when in view
      await waitForState(page, `the phase portrait names ${name}`, (law) => $lab('[data-testid="phase-note"]').textContent.startsWith(`${law}'s runs.`), NAMES[name]);
    }
    // Back to a Kim–Minor row.
    await page.click(`${ROWS}[data-group="0"][data-index="2"]`);
    const text = (await heading.textContent()).trim();
    assert.match(text, /robot 2\b/, `plot-robot names robot 2 ("${text}")`);
    assert.match(text.toLowerCase(), /kim/, `plot-robot names Kim–Minor ("${text}")`);
    assert.equal((await summaries(page)).length, 3, 'still three Kim–Minor summary cards');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  it('compare checkboxes on Fig. 5: 16 rows, the share link carries controllers and restores them; unchecking hides the table', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    await waitSummaryCount(page, 8);
    for (const name of CLASSICS) {
      const box = page.locator(`input[name="compare.${name}"]`);
      assert.ok(await box.isVisible(), `compare.${name} is visible`);
      assert.equal(await box.isChecked(), false, `compare.${name} starts unchecked`);
    }
    assert.equal(await page.locator('input[name="compare.kanayama"]').isVisible(), false,
      'compare.kanayama is hidden for a posture task');
    assert.equal(await page.locator(WRAP).isVisible(), false, 'no compare table without comparing');
    assert.equal(scenarioFromLink(await shareLink(page)).controllers, undefined, 'no "controllers" in the share link yet');

    const link0 = await shareLink(page);
    await page.check('input[name="compare.aicardi"]');
    await waitRows(page, 16);
    assert.ok(await page.locator(WRAP).isVisible(), 'compare-wrap is visible');
    const rows = await tableRows(page);
    assert.deepEqual(new Set(rows.map((r) => r.group)), new Set(['0', '1']), 'rows of groups 0 and 1');
    assert.equal(rows.filter((r) => r.group === '1').length, 8, 'eight aicardi rows');
    assert.equal((await summaries(page)).length, 8, 'still eight summary cards');
    await page.waitForFunction((b) => $lab('[data-testid="share-link"]').value !== b, link0,
      { timeout: UPDATE_TIMEOUT });
    const link = await shareLink(page);
    assert.ok(decodeURIComponent(link).includes('"controllers"'), 'the share link carries "controllers"');
    const scenario = scenarioFromLink(link);
    assert.deepEqual(scenario.controllers?.map((c) => c.type), ['kim_minor', 'aicardi'], 'controllers: kim_minor, aicardi');
    // (Fig. 5 edited is a custom scenario, so its link keeps the geometry overlay Fig. 5
    // turned on: `&show=manifold,geometry` after the scenario.)
    const raw = link.slice(link.indexOf('#scenario=') + '#scenario='.length);
    assert.equal(raw, `${encodeURIComponent(JSON.stringify(scenario))}&show=manifold,geometry`, 'the hash is encodeURIComponent(JSON), then the moment');
    // The page writes its hash at most every 100 ms while edits stream in: wait for the last.
    await waitForState(page, 'the URL hash to show the share link', (h) => location.hash === h, `#scenario=${raw}`);
    assert.equal(await page.evaluate(() => location.hash), `#scenario=${raw}`, 'the URL hash equals the share link hash');
    const basinOptions = await page.$$eval('select[name="basin.controller"] option', (os) => os.map((o) => o.value));
    assert.deepEqual(basinOptions, ['0', '1'], 'basin.controller offers both controllers');

    // The link restores the comparison in a fresh browser profile.
    const fresh = await launchProfile(VIEWPORT);
    try {
      const q = await openPage(fresh.context, link);
      await waitRows(q.page, 16);
      assert.ok(await q.page.locator(WRAP).isVisible(), 'the shared page shows compare-wrap');
      assert.equal(await q.page.locator(ROWS).count(), 16, 'the shared page has 16 rows');
      assert.ok(await q.page.locator('input[name="compare.aicardi"]').isChecked(), 'compare.aicardi is checked on the shared page');
      const restored = await tableRows(q.page);
      const byKey = (list) => Object.fromEntries(list.map((r) => [`${r.group}:${r.index}`, r.cells]));
      assert.deepEqual(byKey(restored), byKey(rows), 'the shared page shows the same metrics');
      assert.equal(await alertText(q.page), '', 'no message in [role=alert] on the shared page');
      assert.deepEqual(q.errors, [], problems(q));
    } finally {
      await fresh.close();
    }

    await page.uncheck('input[name="compare.aicardi"]');
    await waitRows(page, 0);
    assert.equal(await page.locator(WRAP).isVisible(), false, 'unchecking hides compare-wrap');
    await waitForState(page, 'a share link without "controllers"',
      () => !decodeURIComponent($lab('[data-testid="share-link"]').value).includes('"controllers"'), null,
      { show: () => decodeURIComponent($lab('[data-testid="share-link"]').value) });
    assert.equal(scenarioFromLink(await shareLink(page)).controllers, undefined, 'the share link drops "controllers"');

    // Kanayama is offered for trajectory tasks.
    await selectPreset(page, 'fig6', 3);
    assert.ok(await page.locator('input[name="compare.kanayama"]').isVisible(), 'compare.kanayama is visible for trajectory tracking');
    await page.check('input[name="compare.kanayama"]');
    await waitRows(page, 6);
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });
});

describe('basin map', () => {
  const env = useBrowser(VIEWPORT);

  it('basin map panel controls', async () => {
    const p = await openPage(env.context, env.base);
    const { page } = p;
    const fs = page.locator('fieldset[data-testid="basin"]');
    assert.ok(await fs.isVisible(), 'the basin fieldset is visible');
    assert.deepEqual(await fs.locator('select[name="basin.controller"] option').evaluateAll((os) => os.map((o) => o.value)), ['0'],
      'one controller on the Fig. 5 page');
    assert.deepEqual(await fs.locator('select[name="basin.cells"] option').evaluateAll((os) => os.map((o) => o.value)),
      ['11', '21', '31', '64'], 'cells: 11, 21, 31, 64');
    assert.equal(await fs.locator('input[name="basin.heading"]').count(), 1, 'a heading input');
    for (const id of ['basin-run', 'basin-cancel', 'basin-clear']) {
      assert.equal(await fs.locator(`[data-testid="${id}"]`).count(), 1, `${id} is in the fieldset`);
    }
    assert.ok(await page.locator('[data-testid="basin-cancel"]').isDisabled(), 'basin-cancel is disabled while idle');
    assert.ok(await page.locator('[data-testid="basin-run"]').isEnabled(), 'basin-run is enabled while idle');
    assert.equal(await page.locator('progress[data-testid="basin-progress"]').count(), 1, 'a progress element');
    assert.ok(await progressHidden(page), 'basin-progress is hidden while idle');
    // Fig. 5's runs plan intermediate goals, the map's cells do not: the panel says so
    // (a robot on a grey cell converged). A trajectory task plans none: no note.
    const direct = page.locator('[data-testid="basin-direct"]');
    await direct.waitFor({ state: 'visible', timeout: UPDATE_TIMEOUT });
    assert.match(await direct.textContent(), /without intermediate goals/);
    await selectPreset(page, 'fig6', 3);
    await direct.waitFor({ state: 'hidden', timeout: UPDATE_TIMEOUT });
    // The start heading refuses letters as the parameters do (a review: "abc" emptied it
    // without a word, and the map was computed for 0°).
    const heading = fs.locator('input[name="basin.heading"]');
    await heading.click();
    await heading.press('Control+a');
    await heading.pressSequentially('abc');
    await waitForState(page, 'the letters refused', () => /^start heading \[°\] under .*: a letter \("c"\) cannot be part of a number/.test($lab('[role="alert"]')?.textContent ?? ''),
      null, { show: () => $lab('[role="alert"]')?.textContent });
    assert.equal(await heading.inputValue(), '0', 'the field keeps its value');
    await heading.fill('');
    await heading.pressSequentially('1e');
    await page.locator('[data-testid="basin-run"]').click();
    await waitForState(page, 'no map for a heading that is no number', () => /not a number .*the map waits for one/.test($lab('[role="alert"]')?.textContent ?? ''));
    assert.equal(await page.evaluate(() => document.querySelector('pathmanifold-lab').store.state.basinMap), null, 'no map computed');
    assert.deepEqual(p.errors, [], problems(p));
    await page.close();
  });

  // The basin tests open the page with its test gate (openClockedPage, gate: true): the
  // worker computes a row only when the test releases it, so a computation is in progress,
  // with exactly the rows the test let through, for as long as the test needs.
  it('Compute with 11 cells runs in a worker, keeps the page responsive, draws the map; Clear removes it', async () => {
    const p = await openClockedPage(env.base, { viewport: VIEWPORT, gate: true });
    const { page } = p;
    try {
      const workers = [];
      page.on('worker', (w) => workers.push(w.url()));
      await stillAtStart(page, true);
      const before_ = await canvasPixels(page);
      await page.selectOption('select[name="basin.cells"]', '11');
      await page.fill('input[name="basin.heading"]', '0');
      await page.click('[data-testid="basin-run"]');
      assert.equal(await progressHidden(page), false, 'basin-progress is shown after Compute');
      assert.ok(await page.locator('[data-testid="basin-cancel"]').isEnabled(), 'basin-cancel is enabled while computing');
      assert.ok(await page.locator('[data-testid="basin-run"]').isDisabled(), 'basin-run is disabled while computing');
      assert.ok(await release(page, 'basin', 4), 'a basin computation is running');
      await waitBasinRows(page, 4, 11);
      // Responsive while the map is computed.
      await respondsWhileComputing(page, 'computing 11 cells', { moveHandle: false });
      assert.equal(await progressValue(page), 4 / 11, 'no row arrives that was not released');
      assert.equal(await progressHidden(page), false, 'still computing');

      assert.ok(await release(page, 'basin', 7), 'the computation still runs');
      await waitBasinDone(page);
      assert.equal(await progressValue(page), 1, 'all 11 rows arrived');
      assert.ok(workers.some((u) => /map-worker/.test(u)), `the map is computed in Web Workers (${workers})`);
      assert.ok(await page.locator('[data-testid="basin-run"]').isEnabled(), 'basin-run is enabled again when done');
      assert.ok(await page.locator('[data-testid="basin-cancel"]').isDisabled(), 'basin-cancel is disabled when done');

      await stillAtStart(page, true);
      const withMap = await canvasPixels(page);
      assert.notEqual(withMap, before_, 'the canvas differs once the basin map is drawn');
      await screenshot(page, 'desktop-basin.png');
      await elementShot(page.locator('fieldset[data-testid="basin"]'), 'desktop-basin-panel.png');
      await page.evaluate(() => window.scrollTo(0, 0));

      await page.click('[data-testid="basin-clear"]');
      await runFrames(page, 2);
      const cleared = await canvasPixels(page);
      assert.notEqual(cleared, withMap, 'Clear changes the canvas');
      assert.equal(cleared, before_, 'after Clear the canvas is as before Compute');
      assert.equal(await alertText(page), '', 'no message in [role=alert]');
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });

  it('Cancel stops a 31-cell computation; the main thread stays responsive meanwhile', async () => {
    const p = await openClockedPage(env.base, { viewport: VIEWPORT, gate: true });
    const { page } = p;
    try {
      await selectPreset(page, 'compare', 3);
      await page.selectOption('select[name="basin.controller"]', '0');
      await page.selectOption('select[name="basin.cells"]', '31');
      // The map is spread over navigator.hardwareConcurrency workers.
      const workers = [];
      page.on('worker', (w) => { if (/map-worker/.test(w.url())) workers.push(w); });
      const count = await page.evaluate(() => navigator.hardwareConcurrency || 2);
      await page.click('[data-testid="basin-run"]');
      await within((async () => { while (workers.length < Math.min(count, Math.ceil(31 / 2))) await new Promise((ok) => page.once('worker', ok)); })(),
        'the basin map workers to start');
      let closed = 0;
      workers.forEach((w) => w.once('close', () => { closed += 1; }));
      assert.equal(await progressHidden(page), false, 'basin-progress is shown while computing');
      assert.ok(await page.locator('[data-testid="basin-cancel"]').isEnabled(), 'basin-cancel is enabled while computing');
      assert.ok(await page.locator('[data-testid="basin-run"]').isDisabled(), 'basin-run is disabled while computing');
      assert.ok(await release(page, 'basin', 5), 'a basin computation is running');
      await waitBasinRows(page, 5, 31);
      await page.locator('fieldset[data-testid="basin"]').screenshot({ path: join(SCREENSHOTS, 'desktop-basin-running.png') });
      await respondsWhileComputing(page, 'computing 31 cells');
      const v1 = await progressValue(page);
      assert.equal(v1, 5 / 31, `progress advanced to the 5 released rows of 31 and no further before Cancel (value ${v1})`);
      assert.equal(await progressHidden(page), false, 'still computing before Cancel');

      await page.click('[data-testid="basin-cancel"]');
      assert.ok(await progressHidden(page), 'Cancel hides basin-progress');
      assert.ok(await page.locator('[data-testid="basin-run"]').isEnabled(), 'Cancel re-enables basin-run');
      assert.ok(await page.locator('[data-testid="basin-cancel"]').isDisabled(), 'Cancel disables basin-cancel');
      assert.ok(await page.locator('[data-testid="basin-partial"]').isVisible(), 'a cancelled map says it is partial');
      // Cancel terminates every worker with a row in flight; the idle ones (here all of them:
      // the gate let no row more through) wait in the element's pool for its next map, no
      // longer heard by this one.
      await runFrames(page, 2);
      const kept = await page.evaluate(() => document.querySelector('pathmanifold-lab').mapWorkers.idle.length);
      assert.equal(kept + closed, workers.length, `every map worker is terminated or idle in the pool (${kept} idle, ${closed} closed)`);
      const stopped = await progressValue(page);
      const drawn = await canvasPixels(page);
      assert.equal(await release(page, 'basin', 31), false, 'after Cancel no basin computation is left to release');
      await runFrames(page, 10);
      assert.equal(await progressValue(page), stopped, 'no more rows arrive after Cancel');
      assert.equal(await canvasPixels(page), drawn, 'the canvas is unchanged after Cancel');
      assert.ok(await progressHidden(page), 'basin-progress stays hidden after Cancel');
      await stillAtStart(page, true);
      await screenshot(page, 'desktop-basin-cancelled.png');
      // The next map takes the idle workers: no new one starts, and the map is whole.
      const started = workers.length;
      await page.click('[data-testid="basin-run"]');
      assert.ok(await release(page, 'basin', 31), 'the second computation is running');
      await waitBasinDone(page);
      assert.equal(await progressValue(page), 1, 'all 31 rows of the second map arrived');
      assert.ok(await page.locator('[data-testid="basin-partial"]').isHidden(), 'a whole map has no partial note');
      assert.equal(workers.length, started, `the second map started no worker (${workers.length - started} new)`);
      assert.equal(await alertText(page), '', 'no message in [role=alert]');
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });

  it('the zone overlay is computed in a worker row by row, drawn as it comes, and removed when unchecked', async () => {
    const p = await openClockedPage(env.base, { viewport: VIEWPORT, gate: true });
    const { page } = p;
    try {
      const zoneProgress = () => page.locator('[data-testid="zone-progress"]').evaluate(
        (el) => ({ hidden: el.hidden || getComputedStyle(el).display === 'none', value: el.value }));
      await stillAtStart(page, true);
      const plain = await canvasPixels(page);
      const started = page.waitForEvent('worker', { predicate: (w) => /map-worker/.test(w.url()), timeout: UPDATE_TIMEOUT });
      await page.check('input[name="show.zones"]');
      await started;
      assert.deepEqual(await zoneProgress(page), { hidden: false, value: 0 }, 'zone-progress is shown at 0 while the overlay is computed');
      // The overlay's rows go in mirror pairs about the goal's axis (the middle row alone):
      // 11 rows are the middle one and five pairs.
      assert.ok(await release(page, 'zones', 11), 'a zone computation is running');
      await waitForState(page, 'zone-progress at 11 of 31 rows',
        () => Math.abs($lab('[data-testid="zone-progress"]').value - 11 / 31) < 1e-9, null,
        { show: () => $lab('[data-testid="zone-progress"]').value });
      await runFrames(page, 1);
      const partial = await canvasPixels(page);
      assert.notEqual(partial, plain, 'the rows computed so far are drawn');
      assert.equal((await zoneProgress(page)).hidden, false, 'still computing with 11 of 31 rows');
      assert.ok(await release(page, 'zones', 20), 'the zone computation still runs');
      await waitForState(page, 'the zone overlay to finish (zone-progress hidden)',
        () => $lab('[data-testid="zone-progress"]').hidden, null, { timeout: BASIN_TIMEOUT });
      assert.equal((await zoneProgress(page)).value, 1, 'all 31 rows arrived');
      await runFrames(page, 1);
      const full = await canvasPixels(page);
      assert.notEqual(full, partial, 'the whole overlay differs from the partial one');
      await page.uncheck('input[name="show.zones"]');
      await runFrames(page, 2);
      assert.equal(await canvasPixels(page), plain, 'unchecking removes the overlay');
      assert.equal((await zoneProgress(page)).hidden, true, 'zone-progress is hidden');
      assert.equal(await alertText(page), '', 'no message in [role=alert]');
      assert.deepEqual(p.errors, [], problems(p));
    } finally {
      await p.close();
    }
  });
});
