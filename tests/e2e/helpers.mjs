import { before, after } from 'node:test';
// Shared helpers for the browser end-to-end tests (not a test file itself: node --test only
// picks up *.test.mjs here). Each test file starts one static server and one Chromium
// profile (a fresh temporary --user-data-dir) and opens a new page per test; a test on the
// fake clock (openClockedPage) has a profile of its own.
//
// No test waits for a duration or measures one: a test waits for a state of the page (with a
// generous timeout that only bounds a broken page), runs page time on Playwright's fake
// clock, or holds a worker's computation at a chosen row with the page's test gate.
import { chromium, errors as playwrightErrors } from 'playwright-core';
import { mkdtemp, mkdir, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../../scripts/serve.mjs';

export const SCREENSHOTS = fileURLToPath(new URL('./screenshots/', import.meta.url));
export const DESKTOP = { width: 1280, height: 800 };
export const NARROW = { width: 360, height: 740 };
/** How long the page may take to render the first results (wasm compile + 8 runs). */
export const READY_TIMEOUT = 30_000;
/** How long a re-simulation after an edit may take: a bound for a broken page only. (15 s
 *  was passed once, by the Zone 2/3 preset's first runs, 1.5 s on an idle machine, while a
 *  second CI run compiled wasm-pack on both cores beside the suite.) */
export const UPDATE_TIMEOUT = 30_000;

const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/** Starts the static server for www/ on a random port; returns { server, base }. */
export async function startServer() {
  const server = await serve(0);
  return { server, base: `http://127.0.0.1:${server.address().port}/` };
}

export function stopServer(server) {
  return new Promise((ok) => (server ? server.close(() => ok()) : ok()));
}

/**
 * Installed in every page before its scripts: the lab lives in the shadow root of a
 * <pathmanifold-lab>, which `document.querySelector` does not enter (Playwright's locators
 * and $$eval do). In-page test code reaches it with
 *   $lab(selector, which = 0)   the first match in the `which`-th element's shadow root;
 *   $$lab(selector, which = 0)  every match, as an array;
 *   $labActive(which = 0)       the focused element inside it;
 *   $labAt(x, y, which = 0)     the element inside it at a viewport point;
 *   $linkScenario(link)         the scenario a share link carries.
 */
function labQueries() {
  const root = (which) => document.querySelectorAll('pathmanifold-lab')[which]?.shadowRoot;
  globalThis.$lab = (sel, which = 0) => root(which)?.querySelector(sel) ?? null;
  globalThis.$$lab = (sel, which = 0) => [...(root(which)?.querySelectorAll(sel) ?? [])];
  globalThis.$labActive = (which = 0) => root(which)?.activeElement ?? null;
  globalThis.$labAt = (x, y, which = 0) => root(which)?.elementFromPoint(x, y) ?? null;
  // The scenario of a share link (its `#scenario=`, read as the page reads it: a moment's
  // `&t=...` may follow).
  globalThis.$linkScenario = (link) => JSON.parse(new URLSearchParams(link.slice(link.indexOf('#') + 1)).get('scenario'));
}

/** A Chromium profile in a fresh temporary directory; close() also deletes the directory.
 *  `hasTouch`: a touch screen (touch events, Playwright's page.touchscreen);
 *  `deviceScaleFactor`: device pixels per CSS pixel (a laptop's 2). */
export async function launchProfile(viewport = DESKTOP, { hasTouch = false, deviceScaleFactor = 1 } = {}) {
  const dir = await mkdtemp(join(tmpdir(), 'pathmanifold-e2e-'));
  const launch = () => chromium.launchPersistentContext(dir, {
    executablePath: '/usr/bin/chromium',
    args: CHROMIUM_ARGS,
    viewport,
    hasTouch,
    deviceScaleFactor,
    acceptDownloads: true,
  });
  // Chromium itself has crashed while starting (SIGSEGV before any page, once, with both
  // cores busy): such a launch is tried once more, and says so. A page's own failures are
  // never retried.
  const context = await launch().catch((e) => {
    console.error(`# Chromium did not start (${String(e.message).split('\n')[0]}); launching it once more`);
    return launch();
  });
  await context.addInitScript(labQueries);
  return {
    context,
    async close() {
      await context.close().catch(() => {});
      await rm(dir, { recursive: true, force: true });
    },
  };
}

/**
 * Registers before/after hooks in the current `describe` that start the server and one
 * browser profile (at `viewport`, with launchProfile's `options`) and stop them; returns `{ base, context }` filled in once
 * the hooks have run.
 */
export function useBrowser(viewport = DESKTOP, options = {}) {
  const env = { base: '', context: null };
  let server, profile;
  before(async () => {
    ({ server, base: env.base } = await startServer());
    profile = await launchProfile(viewport, options);
    env.context = profile.context;
  });
  after(async () => {
    await profile?.close();
    await stopServer(server);
  });
  return env;
}

/**
 * One finger on the touch screen of `page` (a context with `hasTouch`), by CDP's touch events,
 * timestamped 40 ms apart: `swipe(x, y, dx, dy)` puts it down at (x, y) (CSS px), moves it by
 * (dx, dy) in ten steps, holds it still for five more (so that a swipe the page takes for a
 * scroll ends without a fling still scrolling it) and lifts it.
 */
export async function finger(context, page) {
  const cdp = await context.newCDPSession(page);
  let clock = Date.now() / 1000;
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points, timestamp: (clock += 0.04) });
  return {
    async swipe(x, y, dx, dy) {
      await touch('touchStart', [{ x, y }]);
      for (let i = 1; i <= 10; i++) await touch('touchMove', [{ x: x + (dx * i) / 10, y: y + (dy * i) / 10 }]);
      for (let i = 0; i < 5; i++) await touch('touchMove', [{ x: x + dx, y: y + dy }]);
      await touch('touchEnd', []);
    },
  };
}

/**
 * Opens `url` in a new page of `context` and collects its problems:
 * `errors` holds console messages of type "error" and uncaught exceptions ("pageerror"),
 * `pageErrors` only the uncaught exceptions, `badResponses` every HTTP status >= 400.
 */
export async function openPage(context, url, { viewport, waitReady = true, hook = false } = {}) {
  const page = await context.newPage();
  if (viewport) await page.setViewportSize(viewport);
  // `hook`: the test hook without the map gate (to hold the simulation worker, holdSim).
  if (hook) await page.addInitScript(() => { window.__PATHMANIFOLD_TEST__ = { gate: false }; });
  return gotoWatched(page, url, waitReady);
}

async function gotoWatched(page, url, waitReady) {
  const errors = [];
  const pageErrors = [];
  const badResponses = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') {
      const where = msg.location()?.url;
      errors.push(`console.error: ${msg.text()}${where ? ` (${where})` : ''}`);
    }
  });
  page.on('pageerror', (err) => {
    errors.push(`pageerror: ${err.message}`);
    pageErrors.push(err.message);
  });
  page.on('response', (res) => {
    if (res.status() >= 400) badResponses.push(`${res.status()} ${res.url()}`);
  });
  page.on('requestfailed', (req) => badResponses.push(`failed ${req.url()} ${req.failure()?.errorText}`));
  await page.goto(url);
  if (waitReady) await waitReady_(page);
  return { page, errors, pageErrors, badResponses };
}

/**
 * Opens `url` in a page of its own fresh browser profile that runs on Playwright's fake
 * clock: time flows while the page loads, and once it is ready the clock is paused, so
 * timers, requestAnimationFrame and performance.now advance only by `page.clock.runFor`.
 * (The clock belongs to the whole browser context, hence the profile of its own.)
 * `gate: true` sets the page's test hook (window.__PATHMANIFOLD_TEST__, see
 * www/js/lab/test-hook.js) before the page's scripts run: its map workers then compute a
 * row only when the test calls `release(page, which, n)`. Returns openPage's result plus close(), which closes the profile.
 */
export async function openClockedPage(url, { viewport = DESKTOP, gate = false } = {}) {
  const profile = await launchProfile(viewport);
  try {
    const page = await profile.context.newPage();
    if (gate) await page.addInitScript(() => { window.__PATHMANIFOLD_TEST__ = { gate: true }; });
    await page.clock.install();
    const p = await gotoWatched(page, url, true);
    await page.clock.pauseAt(await page.evaluate(() => Date.now() + 1000));
    // One frame, so that the last frame's timestamp is on the clock's 16 ms frame grid: from
    // here on runFor(16 k) runs exactly k animation frames, 16 k ms apart in all.
    await page.clock.runFor(16);
    return { ...p, close: () => profile.close() };
  } catch (e) {
    await profile.close();
    throw e;
  }
}

/** Runs `n` animation frames (16 ms each) of a page on the fake clock (openClockedPage). */
export function runFrames(page, n) {
  return page.clock.runFor(16 * n);
}

/**
 * Lets `n` more rows of the page's gated 'basin' or 'zones' map through, or `n` more runs
 * of a held 'sim' worker; `lab` is the element's index (default: every element). False
 * when no such computation is running.
 */
export function release(page, which, n, lab) {
  return page.evaluate(({ which, n, lab }) => window.__PATHMANIFOLD_TEST__.release(which, n, lab ?? undefined), { which, n, lab: lab ?? null });
}

/** Holds (or frees) every run of the simulation worker of element `lab` (default: every one;
 *  `on` = 'parts': each part of a run too);
 *  the page must have the test hook (openPage's `hook`, or openClockedPage). */
export function holdSim(page, on = true, lab) {
  return page.evaluate(({ on, lab }) => window.__PATHMANIFOLD_TEST__.hold('sim', on, lab ?? undefined), { on, lab: lab ?? null });
}

/**
 * Waits until `fn(arg)` is truthy in the page. The timeout is only a bound for a broken
 * page, never the thing tested: when it expires the wait fails, naming `what` (and what
 * `show(arg)`, evaluated in the page, returns then).
 */
export async function waitForState(page, what, fn, arg, { timeout = UPDATE_TIMEOUT, show } = {}) {
  try {
    await page.waitForFunction(fn, arg, { timeout });
  } catch (e) {
    if (!(e instanceof playwrightErrors.TimeoutError)) throw e;
    const now = show ? `; instead: ${JSON.stringify(await page.evaluate(show, arg))}` : '';
    throw new Error(`waited ${timeout} ms for ${what}; it did not happen${now}`);
  }
}

/** Waits for two animation frames of a page on the real clock: what was drawn before is on screen. */
export function twoFrames(page) {
  return page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
}

/** Waits until the world canvas has been drawn at scene time `t` (the page's data-rendered-time). */
export function waitRenderedTime(page, t) {
  return waitForState(page, `the canvas drawn at t = ${t}`,
    (t) => Number($lab('canvas[data-testid="world"]').dataset.renderedTime) === t, Number(t));
}

/**
 * Waits until the page is ready, its share link shows the first scene, and the world canvas
 * (with the handles over it) has been drawn at the size it has now: the view redraws a frame
 * after a resize, and the layout can still change as the page starts.
 */
async function waitReady_(page) {
  await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: READY_TIMEOUT });
  await settledShareLink(page);
  await waitCanvasSized(page);
}

/** Waits until the world canvas has been drawn at its current size (the view's data-rendered-size). */
export function waitCanvasSized(page) {
  return waitForState(page, 'the canvas drawn at its size', () => {
    const c = $lab('canvas[data-testid="world"]');
    const r = c.getBoundingClientRect();
    return c.dataset.renderedSize === `${r.width}x${r.height}`;
  }, null, { show: () => {
    const c = $lab('canvas[data-testid="world"]');
    const r = c.getBoundingClientRect();
    return { box: `${r.width}x${r.height}`, drawn: c.dataset.renderedSize };
  } });
}

/** Resolves with `promise`, or fails naming `what` if it has not settled within `timeout` (a bound only). */
export async function within(promise, what, timeout = UPDATE_TIMEOUT) {
  let timer;
  try {
    return await Promise.race([promise, new Promise((_, no) => {
      timer = setTimeout(() => no(new Error(`waited ${timeout} ms for ${what}; it did not happen`)), timeout);
    })]);
  } finally {
    clearTimeout(timer);
  }
}
export { waitReady_ as waitReady };

/** Every run-summary's data-* attributes, sorted by data-index. */
export async function summaries(page) {
  const list = await page.$$eval('[data-testid="run-summary"]', (els) =>
    els.map((el) => ({
      index: el.dataset.index,
      converged: el.dataset.converged,
      time: el.dataset.time,
      maxV: el.dataset.maxV,
      maxAbsKappa: el.dataset.maxAbsKappa,
    })),
  );
  return list.sort((a, b) => Number(a.index) - Number(b.index));
}

/** Waits until there are exactly `n` run-summary elements. */
export async function waitSummaryCount(page, n, timeout = UPDATE_TIMEOUT) {
  await page.waitForFunction(
    (n) => $$lab('[data-testid="run-summary"]').length === n,
    n,
    { timeout },
  );
}

/** Waits until run-summary `index` differs from `before` (compared on time, max-v, max-abs-kappa, converged). */
export async function waitSummaryChange(page, index, before, timeout = UPDATE_TIMEOUT) {
  await page.waitForFunction(
    ({ index, before }) => {
      const el = $lab(`[data-testid="run-summary"][data-index="${index}"]`);
      if (!el) return false;
      const d = el.dataset;
      return d.time !== before.time || d.maxV !== before.maxV || d.maxAbsKappa !== before.maxAbsKappa
        || d.converged !== before.converged;
    },
    { index: String(index), before },
    { timeout },
  );
}

/** The handle element with `data-handle=name`. */
export function handle(page, name) {
  return page.locator(`[data-handle="${name}"]`);
}

/** Centre of an element in page (viewport) coordinates. */
export async function centre(locator) {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no bounding box (not rendered)');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** The scenario carried by a share link (`...#scenario=<encodeURIComponent(JSON)>`). */
export function scenarioFromLink(link) {
  const i = link.indexOf('#scenario=');
  if (i < 0) throw new Error(`no #scenario= in ${link}`);
  // (As the page reads it: the moment's `&t=...` may follow the scenario.)
  return JSON.parse(new URLSearchParams(link.slice(i + 1)).get('scenario'));
}

export async function shareLink(page) {
  return page.locator('[data-testid="share-link"]').inputValue();
}

/**
 * The share link once it shows the scene as it is: no handle is being dragged (a drag ends
 * with the re-simulation of the drop) and no newer link is waiting to be written (the page
 * writes it a moment after each edit and marks it data-pending meanwhile).
 */
export async function settledShareLink(page) {
  await waitForState(page, 'the share link of the current scene', () =>
    !$lab('[data-handle].dragging')
    && !('pending' in $lab('[data-testid="share-link"]').dataset)
    && $lab('[data-testid="share-link"]').value.includes('#scenario='));
  return shareLink(page);
}

/** Text of the [role=alert] element(s) that are visible (empty string when none). */
export async function alertText(page) {
  return page.$$eval('[role="alert"]', (els) =>
    els
      .filter((el) => {
        const s = getComputedStyle(el);
        const r = el.getBoundingClientRect();
        return !el.hidden && s.display !== 'none' && s.visibility !== 'hidden' && r.width > 0 && r.height > 0;
      })
      .map((el) => el.textContent.trim())
      .filter(Boolean)
      .join(' | '),
  );
}

/** World start poses of a scenario, resolved by the page's own wasm package. */
export async function resolveStarts(page, scenario) {
  return page.evaluate(async (s) => {
    const m = await import('/pkg/pathmanifold_web.js');
    await m.default();
    return m.resolveStarts(s);
  }, scenario);
}

export async function screenshot(page, name, options = {}) {
  await mkdir(SCREENSHOTS, { recursive: true });
  await page.screenshot({ path: join(SCREENSHOTS, name), ...options });
}

/** A message listing what went wrong on a page, for assertion failures. */
export function problems(p) {
  return [...p.errors, ...p.badResponses].join('\n');
}
