// The lab: scenario state, simulation through the wasm package, and the page's wiring.

import init, * as pm from '../pkg/pathmanifold_web.js';
import { PRESETS, clone, fromHash, getField, switchPath, switchTask, toHash, withField } from './scenario.js';
import { WorldView } from './view.js';
import { Plots } from './plots.js';
import { CONTROLLER_STYLES, robotColor } from './colors.js';

const $ = (sel) => document.querySelector(sel);
const TURN = (5 * Math.PI) / 180;
const STEP = 0.05;

const state = {
  doc: null, // the scenario document (plain JSON data)
  runs: [], // one per start: { summary, legs, samples, fingerprint }
  starts: [], // world start poses
  preset: 'fig5',
  selected: 0,
  time: 0,
  playing: false,
  showManifold: true,
  showZones: false,
  zones: null,
  zoneKey: '',
};

let view, plots, zoneWorker;

// ---------- test hook (used by tests/e2e only) ----------
// A test that must catch a long computation in progress opens the page with an init script
// that sets `window.__PATHMANIFOLD_TEST__ = { gate: true }`. The basin-map and zone workers
// then wait before each row until the test calls `__PATHMANIFOLD_TEST__.release(which, n)`
// ('basin' or 'zones'), which lets n more rows through; it returns false when no such worker
// is running. Without the flag nothing changes.
const TEST = window.__PATHMANIFOLD_TEST__;
const gated = Boolean(TEST?.gate);
if (gated) {
  TEST.release = (which, n = 1) => {
    const worker = which === 'zones' ? zoneWorker : basinWorker;
    worker?.postMessage({ release: n });
    return Boolean(worker);
  };
}

// ---------- errors: shown, never fatal ----------

function showError(message) {
  const el = $('[role="alert"]');
  el.textContent = message;
  el.hidden = false;
}

function clearError() {
  const el = $('[role="alert"]');
  el.textContent = '';
  el.hidden = true;
}

function guard(fn) {
  return (...args) => {
    try {
      return fn(...args);
    } catch (e) {
      showError(e?.message ?? String(e));
    }
  };
}

// ---------- simulation ----------

const isPosture = (doc) => (doc.task?.type ?? 'posture') === 'posture';

/** Simulates `doc`; throws core's named error for bad input. Zones are measured
 *  afterwards, a robot at a time (see measureZones), so a drag never waits for them. */
function simulate(doc) {
  const result = pm.simulate({ ...doc, sim: { ...doc.sim, zones: false } });
  const label = primary(doc).label ?? primary(doc).type ?? 'kim_minor';
  return result.groups ?? [{ label, controller: primary(doc).type ?? 'kim_minor', runs: result.runs }];
}

/** The controller block the panel edits: the first of `controllers` in compare mode. */
const primary = (doc) => doc.controllers?.[0] ?? doc.controller ?? { type: 'kim_minor' };
const primaryPath = (doc) => (doc.controllers ? 'controllers.0' : 'controller');

let zoneJob = 0;
/** Measures each posture start's zone (16 short runs each) in idle slices. */
function measureZones() {
  const job = ++zoneJob;
  const doc = state.doc;
  state.robotZones = [];
  if (!isPosture(doc) || doc.sim?.zones === false) return;
  const next = (i) => {
    if (job !== zoneJob || i >= state.starts.length) return;
    try {
      state.robotZones[i] = pm.zoneAt(doc, state.starts[i].x, state.starts[i].y);
    } catch {
      state.robotZones[i] = null;
    }
    const el = document.querySelector(`[data-testid="run-summary"][data-index="${i}"] [data-zone]`);
    if (el) el.textContent = String(state.robotZones[i] ?? '–');
    setTimeout(() => next(i + 1), 0);
  };
  setTimeout(() => next(0), 50);
}

/** Validates and runs `doc`, then makes it the page's scenario. Returns false (and shows
 *  why) when the document is rejected; the last good scenario stays. */
function setScenario(doc, { fit = false, preset = 'custom' } = {}) {
  let starts, groups;
  const dropped = [];
  for (;;) {
    try {
      starts = pm.resolveStarts(doc);
      groups = simulate(doc);
      break;
    } catch (e) {
      // A bad start loses only itself: drop it and keep the others (docs/scenario.md,
      // *Errors*). Anything else rejects the document and keeps the last good one.
      const bad = /^starts\[(\d+)\]/.exec(e.field ?? '');
      if (!bad || !Array.isArray(doc.starts) || doc.starts.length < 2) {
        showError(dropped.length ? `${dropped.join('; ')}; ${e.message}` : e.message);
        return false;
      }
      dropped.push(`dropped ${e.message}`);
      doc = { ...doc, starts: doc.starts.filter((_, k) => k !== Number(bad[1])) };
    }
  }
  if (dropped.length) showError(dropped.join('; '));
  else clearError();
  state.doc = doc;
  state.starts = starts;
  state.groups = groups;
  state.group = Math.min(state.group ?? 0, groups.length - 1);
  state.runs = groups[0].runs;
  const runs = state.runs;
  state.preset = preset;
  state.selected = Math.min(state.selected, runs.length - 1);
  $('[data-testid="preset"]').value = preset;
  reflectPanel();
  refreshZones();
  if (fit) fitView();
  afterResults();
  measureZones();
  return true;
}

/** Re-runs only robot `i` while it is dragged (zones skipped for speed). */
function rerunOne(doc, i) {
  const one = { ...doc, starts: [doc.starts[i]], sim: { ...doc.sim, zones: false } };
  let starts, groups;
  try {
    starts = pm.resolveStarts(one);
    groups = simulate(one);
  } catch (e) {
    showError(e.message);
    return;
  }
  clearError();
  zoneJob++;
  state.doc = doc;
  state.starts[i] = starts[0];
  groups.forEach((g, k) => { if (state.groups[k]) state.groups[k].runs[i] = g.runs[0]; });
  state.runs = state.groups[0].runs;
  if (state.robotZones) state.robotZones[i] = undefined;
  state.preset = 'custom';
  $('[data-testid="preset"]').value = 'custom';
  afterResults();
}

function afterResults() {
  const maxT = Math.max(...state.groups.flatMap((g) => g.runs.map((r) => r.summary.duration)));
  const scrub = $('[data-testid="scrub"]');
  scrub.max = String(maxT);
  if (state.time > maxT) state.time = maxT;
  scrub.value = String(state.time);
  renderSummaries();
  renderCompare();
  updatePlots();
  render();
  updateShareLink();
}

// ---------- drawing ----------

/** Linear interpolation of a run's sample series at time t (angles along the short way). */
function sampleAt(run, t, names) {
  const ts = run.samples.t;
  let lo = 0, hi = ts.length - 1;
  if (t >= ts[hi]) lo = hi;
  else {
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid;
    }
  }
  const k = Math.min(lo + 1, ts.length - 1);
  const f = k === lo ? 0 : (t - ts[lo]) / (ts[k] - ts[lo]);
  const out = {};
  for (const [key, name] of Object.entries(names)) {
    const a = run.samples[name][lo], b = run.samples[name][k];
    let d = b - a;
    if (name.endsWith('heading')) d = Math.atan2(Math.sin(d), Math.cos(d));
    out[key] = a + f * d;
  }
  return out;
}

function handles() {
  const doc = state.doc, list = [];
  const task = doc.task ?? { type: 'posture' };
  const add = (name, kind, pose, color, label, extra = {}) => list.push({ name, kind, ...pose, color, label, ...extra });
  if (isPosture(doc)) {
    const g = { x: 0, y: 0, heading: 0, ...task.goal };
    add('goal-position', 'position', g, '#111', 'Goal position');
    add('goal-heading', 'heading', g, '#111', 'Goal heading');
  } else if (task.path?.type === 'waypoints') {
    (task.path.points ?? []).forEach(([x, y], k) => add(`path-${k}`, 'position', { x, y, heading: 0 }, '#666', `Path point ${k}`));
  } else if (task.path) {
    const s = { x: 0, y: 0, heading: 0, ...task.path.start };
    add('goal-position', 'position', s, '#444', 'Path start position');
    add('goal-heading', 'heading', s, '#444', 'Path start heading');
  }
  state.starts.forEach((p, i) => {
    add(`robot-${i}-position`, 'position', p, robotColor(i), `Robot ${i} start position`, { start: true });
    add(`robot-${i}-heading`, 'heading', p, robotColor(i), `Robot ${i} start heading`);
  });
  return list;
}

let refPathCache = { key: '', xy: null };

function referencePath() {
  const doc = state.doc;
  if (isPosture(doc)) return null;
  const key = JSON.stringify([doc.task, doc.limits]);
  if (refPathCache.key !== key) {
    const speed = doc.task.speed ?? 0.1;
    const length = Math.max(8, speed * (doc.sim?.duration ?? 60) * 1.2);
    refPathCache = { key, xy: pm.referencePath(doc, length, 0.02) };
  }
  return refPathCache.xy;
}

function render() {
  if (!state.doc) return;
  const doc = state.doc, t = state.time;
  const sel = state.runs[state.selected];
  const ref = sel ? sampleAt(sel, t, { x: 'ref_x', y: 'ref_y', heading: 'ref_heading' }) : null;
  const vias = [...new Map(state.runs.flatMap((r) => r.legs.filter((l) => l.intermediate).map((l) => [`${l.goal.x.toFixed(3)},${l.goal.y.toFixed(3)}`, l.goal]))).values()];
  const posture = isPosture(doc);
  const goal = posture ? { x: 0, y: 0, heading: 0, ...doc.task?.goal } : null;
  view.setScene({
    handles: handles(),
    goal,
    refPath: referencePath(),
    reference: posture ? null : ref,
    circles: ref ? pm.manifoldCircles(doc, ref.x, ref.y, ref.heading) : null,
    showManifold: state.showManifold,
    runs: state.groups.flatMap((g, k) => g.runs.map((r) => ({
      x: r.samples.x, y: r.samples.y, kappa: r.samples.kappa, t: r.samples.t,
      style: k === 0 ? null : CONTROLLER_STYLES[g.controller],
    }))),
    robots: state.groups.flatMap((g, k) => g.runs.map((r, i) => ({
      ...sampleAt(r, t, { x: 'x', y: 'y', heading: 'heading' }),
      color: k === 0 ? robotColor(i) : CONTROLLER_STYLES[g.controller].color,
      hollow: k > 0,
    }))),
    basin: state.showBasin ? state.basin : null,
    vias,
    zones: state.showZones && posture ? state.zones : null,
    kappaMax: doc.limits?.kappa_max ?? 3,
    time: t,
  });
}

function fitView() {
  const pts = [];
  for (const r of state.groups.flatMap((g) => g.runs)) {
    const { x, y } = r.samples;
    for (let k = 0; k < x.length; k += 5) pts.push([x[k], y[k]]);
  }
  const ref = referencePath();
  if (ref) for (let k = 0; k < ref.length; k += 10) pts.push([ref[k], ref[k + 1]]);
  if (!pts.length) return;
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  view.fit({ x: Math.min(...xs) - 0.2, y: Math.min(...ys) - 0.2 }, { x: Math.max(...xs) + 0.2, y: Math.max(...ys) + 0.2 });
}

// ---------- summaries and plots ----------

const num = (v, d = 3) => (v == null ? '' : Number(v).toFixed(d));

function renderSummaries() {
  const list = $('[data-testid="summaries"]');
  const kmax = state.doc.limits?.kappa_max ?? 3;
  const vmax = state.doc.limits?.v_max ?? 0.5;
  const items = state.runs.map((run, i) => {
    const s = run.summary;
    const li = document.createElement('li');
    li.dataset.testid = 'run-summary';
    li.dataset.index = String(i);
    li.dataset.converged = String(s.converged);
    li.dataset.time = s.time == null ? '' : String(s.time);
    li.dataset.maxV = String(s.max_v);
    li.dataset.maxAbsKappa = String(s.max_abs_kappa);
    li.tabIndex = 0;
    li.setAttribute('aria-label', `Robot ${i}: show its plots`);
    li.classList.toggle('selected', i === state.selected);
    li.style.setProperty('--c', robotColor(i));
    const row = (label, value, bad = false) => {
      const p = document.createElement('span');
      p.className = bad ? 'bad' : '';
      const b = document.createElement('b');
      b.textContent = label;
      p.append(b, ' ', value);
      return p;
    };
    const head = document.createElement('strong');
    head.textContent = `Robot ${i} ${s.converged ? '✓' : '✗'}`;
    li.append(
      head,
      row('t', s.converged ? `${num(s.time, 1)} s` : `not converged, e = ${num(s.final_e, 4)} m`, !s.converged),
      row('max v', `${num(s.max_v)} m/s`, s.max_v > vmax * (1 + 1e-9)),
      row('max |κ|', `${num(s.max_abs_kappa)} 1/m`, s.max_abs_kappa > kmax * (1 + 1e-9)),
      row('path', `${num(s.path_length, 2)} m`),
      row('rate', s.rate == null ? '–' : `${num(s.rate)} 1/s`),
      row('circle', s.circle),
    );
    for (const el of [...li.children].slice(4, 7)) el.classList.add('extra');
    if (isPosture(state.doc)) {
      const v = document.createElement('span');
      v.dataset.zone = '';
      v.textContent = String(state.robotZones?.[i] ?? s.zone ?? '…');
      li.append(row('zone', v));
    }
    if (run.legs.length > 1) li.append(row('legs', `${run.legs.length} (${run.legs.length - 1} intermediate goal${run.legs.length > 2 ? 's' : ''})`));
    const select = () => { state.selected = i; state.group = 0; renderSummaries(); renderCompare(); updatePlots(); render(); };
    li.addEventListener('click', select);
    li.addEventListener('keydown', (ev) => { if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); select(); } });
    return li;
  });
  list.replaceChildren(...items);
}

function updatePlots() {
  if (document.body.classList.contains('embed')) return;
  const group = state.groups[state.group] ?? state.groups[0];
  const run = group.runs[state.selected];
  $('[data-testid="plot-robot"]').textContent = state.groups.length > 1 ? `robot ${state.selected}, ${group.label}` : `robot ${state.selected}`;
  plots.update({
    run,
    index: state.selected,
    runs: group.runs,
    limits: { v_max: state.doc.limits?.v_max ?? 0.5, kappa_max: state.doc.limits?.kappa_max ?? 3 },
    cascade: state.doc.actuator?.type === 'first_order',
  });
  plots.setTime(state.time);
}

// ---------- compare mode: legend and sortable metrics table ----------

const COLUMNS = [
  ['controller', 'controller', (g) => g.label],
  ['robot', 'robot', (g, r, i) => i],
  ['converged', 'conv.', (g, r) => (r.summary.converged ? 1 : 0)],
  ['time', 't [s]', (g, r) => r.summary.time ?? Infinity],
  ['path', 'path [m]', (g, r) => r.summary.path_length],
  ['max_v', 'max |v|', (g, r) => r.summary.max_v],
  ['max_kappa', 'max |κ|', (g, r) => r.summary.max_abs_kappa],
  ['violations', 'over v / κ', (g, r) => r.summary.violations.v + r.summary.violations.kappa],
];
const sorting = { key: 'robot', dir: 1 };

function renderCompare() {
  const wrap = $('[data-testid="compare-wrap"]');
  const comparing = state.groups.length > 1;
  wrap.hidden = !comparing;
  if (!comparing) return;
  const legend = $('[data-testid="controller-legend"]');
  legend.replaceChildren(...state.groups.map((g, k) => {
    const item = document.createElement('span');
    const swatch = document.createElement('canvas');
    swatch.width = 72; swatch.height = 20;
    const c = swatch.getContext('2d');
    const st = CONTROLLER_STYLES[g.controller];
    c.lineWidth = 4; c.setLineDash(st.dash.map((d) => d * 2));
    c.strokeStyle = k === 0 ? 'rgb(33,145,140)' : st.color;
    c.beginPath(); c.moveTo(0, 10); c.lineTo(72, 10); c.stroke();
    item.append(swatch, k === 0 ? `${g.label} (coloured by |κ|)` : g.label);
    return item;
  }));
  const kmax = state.doc.limits?.kappa_max ?? 3, vmax = state.doc.limits?.v_max ?? 0.5;
  const head = $('[data-testid="compare-table"] thead tr');
  head.replaceChildren(...COLUMNS.map(([key, title]) => {
    const th = document.createElement('th');
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = title + (sorting.key === key ? (sorting.dir > 0 ? ' ▲' : ' ▼') : '');
    b.addEventListener('click', () => { sorting.dir = sorting.key === key ? -sorting.dir : 1; sorting.key = key; renderCompare(); });
    if (sorting.key === key) th.setAttribute('aria-sort', sorting.dir > 0 ? 'ascending' : 'descending');
    th.dataset.key = key;
    th.append(b);
    return th;
  }));
  const col = COLUMNS.find((c) => c[0] === sorting.key);
  const rows = state.groups.flatMap((g, k) => g.runs.map((r, i) => ({ g, k, r, i })));
  rows.sort((a, b) => {
    const va = col[2](a.g, a.r, a.i), vb = col[2](b.g, b.r, b.i);
    return (va < vb ? -1 : va > vb ? 1 : a.k - b.k || a.i - b.i) * sorting.dir;
  });
  $('[data-testid="compare-table"] tbody').replaceChildren(...rows.map(({ g, k, r, i }) => {
    const tr = document.createElement('tr');
    tr.dataset.group = String(k);
    tr.dataset.index = String(i);
    tr.tabIndex = 0;
    tr.classList.toggle('selected', k === state.group && i === state.selected);
    const s = r.summary;
    const cells = [
      [g.label], [String(i)], [s.converged ? '✓' : '✗', !s.converged], [s.time == null ? '–' : s.time.toFixed(1)],
      [s.path_length.toFixed(2)], [s.max_v.toFixed(3), s.max_v > vmax * (1 + 1e-9)],
      [s.max_abs_kappa >= 1e6 ? '∞ (turns on the spot)' : s.max_abs_kappa.toFixed(2), s.max_abs_kappa > kmax * (1 + 1e-9)],
      [`${s.violations.v} / ${s.violations.kappa}`, s.violations.v + s.violations.kappa > 0],
    ];
    tr.append(...cells.map(([text, bad]) => {
      const td = document.createElement('td');
      td.textContent = text;
      if (bad) td.className = 'bad';
      return td;
    }));
    const select = () => { state.group = k; state.selected = i; renderSummaries(); renderCompare(); updatePlots(); render(); };
    tr.addEventListener('click', select);
    tr.addEventListener('keydown', (ev) => { if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); select(); } });
    return tr;
  }));
}

// ---------- basin maps (a Web Worker with progress, cancellable) ----------

let basinWorker = null;

function fillBasinControllers(select) {
  const labels = state.groups.map((g) => g.label);
  const keep = select.value;
  select.replaceChildren(...labels.map((l, k) => Object.assign(document.createElement('option'), { value: String(k), textContent: l })));
  select.value = keep !== '' && Number(keep) < labels.length ? keep : '0';
}

function stopBasin() {
  basinWorker?.terminate();
  basinWorker = null;
  $('[data-testid="basin-progress"]').hidden = true;
  $('[data-testid="basin-cancel"]').disabled = true;
  $('[data-testid="basin-run"]').disabled = false;
}

function runBasin() {
  stopBasin();
  const doc = state.doc;
  const n = Number($('[name="basin.cells"]').value);
  const controller = Number($('[name="basin.controller"]').value || 0);
  const heading = (Number($('[name="basin.heading"]').value) || 0) * (Math.PI / 180);
  const ref = state.groups[0].runs[0];
  const cx = ref.samples.ref_x[0], cy = ref.samples.ref_y[0];
  const extent = 2.4, step = (2 * extent) / (n - 1);
  const grid = { x0: cx - extent, y0: cy - extent, step, nx: n, ny: n, data: new Uint8Array(n * n) };
  state.basin = grid;
  state.showBasin = true;
  const progress = $('[data-testid="basin-progress"]');
  progress.hidden = false;
  progress.value = 0;
  $('[data-testid="basin-cancel"]').disabled = false;
  $('[data-testid="basin-run"]').disabled = true;
  basinWorker = new Worker(new URL('./sweep-worker.js', import.meta.url), { type: 'module' });
  basinWorker.onmessage = ({ data }) => {
    if (data.error) { showError(data.error); stopBasin(); return; }
    grid.data.set(data.codes, data.j * n);
    progress.value = (data.j + 1) / n;
    if (data.j + 1 === n) stopBasin();
    render();
  };
  basinWorker.postMessage({ scenario: doc, controller, x0: grid.x0, y0: grid.y0, step, nx: n, ny: n, heading, gate: gated });
}

// ---------- zones overlay (a Web Worker, so the page stays responsive) ----------

function refreshZones() {
  const doc = state.doc;
  if (!state.showZones || !isPosture(doc)) {
    zoneWorker?.terminate();
    zoneWorker = null;
    $('[data-testid="zone-progress"]').hidden = true;
    return;
  }
  const g = { x: 0, y: 0, heading: 0, ...doc.task?.goal };
  const key = JSON.stringify([doc.limits, doc.controller?.radius, g]);
  if (key === state.zoneKey) return;
  state.zoneKey = key;
  const n = 31, extent = 2.4, step = (2 * extent) / (n - 1);
  const mirror = Math.abs(Math.sin(g.heading)) < 1e-12;
  const grid = { x0: g.x - extent, y0: g.y - extent, step, nx: n, ny: n, data: new Uint8Array(n * n) };
  state.zones = grid;
  zoneWorker?.terminate();
  zoneWorker = new Worker(new URL('./zones-worker.js', import.meta.url), { type: 'module' });
  const progress = $('[data-testid="zone-progress"]');
  progress.hidden = false;
  progress.value = 0;
  zoneWorker.onmessage = ({ data }) => {
    if (data.error) { showError(data.error); return; }
    grid.data.set(data.row, data.j * n);
    progress.value = data.count / n;
    if (data.count === n) progress.hidden = true;
    render();
  };
  zoneWorker.postMessage({ scenario: { ...doc, starts: [{ x: g.x + 1, y: g.y + 1, heading: 0 }] }, ...grid, data: undefined, headings: 16, mirror, gate: gated });
}

// ---------- share link ----------

let shareTimer = 0;
function updateShareLink() {
  clearTimeout(shareTimer);
  // data-pending marks a link that lags the scene, for tests that wait for the current one.
  $('[data-testid="share-link"]').dataset.pending = 'true';
  shareTimer = setTimeout(() => {
    const hash = toHash(state.doc);
    history.replaceState(null, '', location.pathname + location.search + hash);
    $('[data-testid="share-link"]').value = location.href;
    delete $('[data-testid="share-link"]').dataset.pending;
  }, 30);
}

// ---------- handles ----------

function startPose(i) {
  const p = state.starts[i];
  return { x: p.x, y: p.y, heading: p.heading };
}

/** The scenario with handle `name` moved to world point `w` (or turned towards it). */
function moveHandle(name, w) {
  let doc = state.doc;
  const m = /^robot-(\d+)-(position|heading)$/.exec(name);
  if (m) {
    const i = Number(m[1]);
    const p = startPose(i);
    const next = m[2] === 'position' ? { ...p, x: w.x, y: w.y } : { ...p, heading: Math.atan2(w.y - p.y, w.x - p.x) };
    const starts = clone(doc.starts);
    starts[i] = { x: round(next.x), y: round(next.y), heading: round(next.heading, 4) };
    return { doc: { ...doc, starts }, robot: i };
  }
  const posture = isPosture(doc);
  const base = posture ? 'task.goal' : 'task.path.start';
  if (name === 'goal-position' || name === 'goal-heading') {
    const g = { x: 0, y: 0, heading: 0, ...getField(doc, base) };
    const next = name === 'goal-position' ? { ...g, x: round(w.x), y: round(w.y) } : { ...g, heading: round(Math.atan2(w.y - g.y, w.x - g.x), 4) };
    return { doc: withField(doc, base, next) };
  }
  const k = /^path-(\d+)$/.exec(name);
  if (k) {
    const pts = clone(doc.task.path.points);
    pts[Number(k[1])] = [round(w.x), round(w.y)];
    return { doc: withField(doc, 'task.path.points', pts) };
  }
  return { doc };
}

const round = (v, d = 3) => Math.round(v * 10 ** d) / 10 ** d;

let pending = null;
function onHandleMove(name, w, phase) {
  const { doc, robot } = moveHandle(name, w);
  if (phase === 'end') {
    pending = null;
    setScenario(doc);
    return;
  }
  // Coalesce pointer moves into one re-simulation per frame.
  const first = !pending;
  pending = { doc, robot };
  if (first) requestAnimationFrame(() => {
    if (!pending) return;
    const { doc: d, robot: r } = pending;
    pending = null;
    if (r === undefined) setScenario(d); else rerunOne(d, r);
  });
}

function onHandleKey(name, { dx, dy, turn }) {
  const heading = name.endsWith('-heading');
  let pose;
  if (name.startsWith('robot-')) pose = startPose(Number(name.split('-')[1]));
  else if (name.startsWith('path-')) {
    const [x, y] = state.doc.task.path.points[Number(name.split('-')[1])];
    pose = { x, y, heading: 0 };
  } else pose = { x: 0, y: 0, heading: 0, ...getField(state.doc, isPosture(state.doc) ? 'task.goal' : 'task.path.start') };
  let target;
  if (heading) {
    const h = pose.heading + turn * TURN;
    target = { x: pose.x + Math.cos(h), y: pose.y + Math.sin(h) };
  } else {
    target = { x: pose.x + dx * STEP, y: pose.y + dy * STEP };
  }
  const { doc } = moveHandle(name, target);
  setScenario(doc);
  view.handles.get(name)?.focus();
}

// ---------- panel ----------

const fields = () => [...document.querySelectorAll('[data-testid="panel"] [name]')];

function reflectPanel() {
  const doc = state.doc;
  const task = doc.task ?? { type: 'posture' };
  const ctx = new Set([task.type ?? 'posture', task.path?.type, doc.actuator?.type ?? 'ideal']);
  const manual = primary(doc).k1 != null || primary(doc).k2 != null;
  if (manual) ctx.add('manual');
  const defaults = {
    'limits.v_max': 0.5, 'limits.kappa_max': 3, 'sim.dt': 0.001, 'sim.duration': 60, 'task.type': 'posture',
    'actuator.type': 'ideal', 'task.intermediate_goals': true, 'task.wait_distance': 1, 'actuator.tau_v': 0.1, 'actuator.tau_omega': 0.1,
  };
  const gains = state.runs[0]?.summary;
  for (const el of fields()) {
    const name = el.name;
    if (name === 'gains.manual') { el.checked = manual; continue; }
    if (name === 'show.manifold') { el.checked = state.showManifold; continue; }
    if (name === 'show.zones') { el.checked = state.showZones; continue; }
    if (name.startsWith('compare.')) { el.checked = (doc.controllers ?? []).slice(1).some((c) => c.type === name.slice(8)); continue; }
    if (name.startsWith('basin.')) { if (name === 'basin.controller') fillBasinControllers(el); continue; }
    let v = getField(doc, name.replace(/^controller\./, `${primaryPath(doc)}.`)) ?? defaults[name];
    if (name === 'controller.k1' && v == null) v = gains?.k1;
    if (name === 'controller.k2' && v == null) v = gains?.k2;
    if (el.type === 'checkbox') el.checked = Boolean(v);
    else if (document.activeElement !== el) el.value = v == null ? '' : typeof v === 'number' ? String(+v.toPrecision(6)) : String(v);
  }
  for (const row of document.querySelectorAll('[data-testid="panel"] [data-for]')) {
    row.hidden = !row.dataset.for.split(' ').some((c) => ctx.has(c));
  }
}

function onField(el) {
  const name = el.name;
  let doc = state.doc;
  if (name === 'show.manifold') { state.showManifold = el.checked; render(); return; }
  if (name === 'show.zones') { state.showZones = el.checked; state.zoneKey = ''; refreshZones(); render(); return; }
  if (name.startsWith('basin.')) return;
  if (name.startsWith('compare.')) {
    const others = fields().filter((f) => f.name.startsWith('compare.') && f.checked && !f.closest('[hidden]')).map((f) => ({ type: f.name.slice(8) }));
    const first = primary(doc);
    doc = { ...doc };
    delete doc.controller;
    delete doc.controllers;
    if (others.length) doc.controllers = [first, ...others]; else doc.controller = first;
    state.group = 0;
    if (!setScenario(doc)) reflectPanel();
    return;
  }
  if (name === 'task.type') doc = { ...doc, task: switchTask(doc.task ?? {}, el.value) };
  else if (name === 'task.path.type') doc = withField(doc, 'task.path', switchPath(doc.task.path ?? {}, el.value));
  else if (name === 'actuator.type') doc = { ...doc, actuator: el.value === 'ideal' ? { type: 'ideal' } : { type: 'first_order', tau_v: 0.1, tau_omega: 0.1 } };
  else if (name === 'gains.manual') {
    const s = state.runs[0]?.summary;
    const c = primary(doc);
    doc = withField(doc, primaryPath(doc), el.checked
      ? { ...c, type: 'kim_minor', k1: round(s?.k1 ?? 0.5, 4), k2: round(s?.k2 ?? 1, 4) }
      : { ...c, type: 'kim_minor', k1: null, k2: null });
  } else if (el.type === 'checkbox') doc = withField(doc, name, el.checked);
  else {
    const text = el.value.trim();
    // A number field left empty falls back to the document default; anything else is
    // passed on as typed, so core names the field if it is not a valid number.
    const value = text === '' ? (name.startsWith('controller.') ? null : undefined) : Number.isFinite(Number(text)) ? Number(text) : text;
    doc = withField(doc, name.replace(/^controller\./, `${primaryPath(doc)}.`), value);
  }
  // A rejected value stays in its field for the user to correct; the alert explains it.
  setScenario(doc);
}

// ---------- transport ----------

let last = 0;
function frame(now) {
  if (state.playing) {
    const dt = Math.min(0.1, (now - last) / 1000);
    const speed = Number($('[data-testid="speed"]').value);
    const maxT = Number($('[data-testid="scrub"]').max);
    state.time = Math.min(maxT, state.time + dt * speed);
    if (state.time >= maxT) setPlaying(false);
    syncTime();
  }
  last = now;
  requestAnimationFrame(frame);
}

function syncTime() {
  $('[data-testid="scrub"]').value = String(state.time);
  $('[data-testid="clock"]').textContent = `${state.time.toFixed(2)} s`;
  render();
  plots?.setTime(state.time);
}

function setPlaying(on) {
  state.playing = on;
  const b = $('[data-testid="play"]');
  b.textContent = on ? 'Pause' : '▶ Play';
  b.setAttribute('aria-label', on ? 'Pause' : 'Play');
}

// ---------- exports ----------

function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// ---------- boot ----------

function wire() {
  $('[data-testid="preset"]').addEventListener('change', guard((ev) => {
    if (PRESETS[ev.target.value]) loadPreset(ev.target.value);
  }));
  for (const el of fields()) el.addEventListener('change', guard(() => onField(el)));
  $('[data-testid="play"]').addEventListener('click', () => {
    if (!state.playing && state.time >= Number($('[data-testid="scrub"]').max)) state.time = 0;
    setPlaying(!state.playing);
  });
  $('[data-testid="reset"]').addEventListener('click', () => { setPlaying(false); state.time = 0; syncTime(); });
  $('[data-testid="scrub"]').addEventListener('input', (ev) => { state.time = Number(ev.target.value); syncTime(); });
  $('[data-testid="add-robot"]').addEventListener('click', guard(() => {
    const n = state.doc.starts.length;
    const theta = ((n * 137.508) % 360 - 180) * (Math.PI / 180);
    setScenario({ ...state.doc, starts: [...state.doc.starts, { e: 1.5, theta: round(theta, 4), alpha: 0 }] });
  }));
  $('[data-testid="remove-robot"]').addEventListener('click', guard(() => {
    if (state.doc.starts.length > 1) setScenario({ ...state.doc, starts: state.doc.starts.slice(0, -1) });
  }));
  $('[data-testid="share"]').addEventListener('click', guard(async () => {
    const input = $('[data-testid="share-link"]');
    input.select();
    try { await navigator.clipboard.writeText(input.value); } catch { /* selection is the fallback */ }
  }));
  $('[data-testid="export-png"]').addEventListener('click', () => $('[data-testid="world"]').toBlob((b) => b && download('pathmanifold.png', b)));
  $('[data-testid="export-csv"]').addEventListener('click', guard(() => download('pathmanifold-runs.csv', new Blob([pm.simulateCsv(state.doc)], { type: 'text/csv' }))));
  $('[data-testid="export-json"]').addEventListener('click', guard(() => download('pathmanifold-runs.json', new Blob([pm.simulateJson(state.doc)], { type: 'application/json' }))));
  $('[data-testid="fit"]').addEventListener('click', fitView);
  $('[data-testid="basin-run"]').addEventListener('click', guard(runBasin));
  $('[data-testid="basin-cancel"]').addEventListener('click', stopBasin);
  $('[data-testid="basin-clear"]').addEventListener('click', () => { stopBasin(); state.showBasin = false; state.basin = null; render(); });
  $('[data-testid="zoom-in"]').addEventListener('click', () => view.zoomAt({ x: view.width / 2, y: view.height / 2 }, 1.25));
  $('[data-testid="zoom-out"]').addEventListener('click', () => view.zoomAt({ x: view.width / 2, y: view.height / 2 }, 0.8));
  window.addEventListener('hashchange', guard(() => {
    const doc = fromHash(location.hash);
    if (doc && JSON.stringify(doc) !== JSON.stringify(state.doc)) setScenario(doc, { fit: true });
  }));
}

function loadPreset(name) {
  state.selected = 0;
  state.time = 0;
  setPlaying(false);
  setScenario(clone(PRESETS[name]), { fit: true, preset: name });
}

/** The smallest module using a SIMD instruction (i8x16.popcnt), as wasm-feature-detect has it. */
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);

async function boot() {
  if (!WebAssembly.validate(SIMD_PROBE)) {
    throw new Error('this browser does not run WebAssembly SIMD, which the simulator needs (Chrome or Edge 91, Firefox 89, Safari 16.4 or later)');
  }
  await init();
  if (new URLSearchParams(location.search).get('embed') === '1') document.body.classList.add('embed');
  view = new WorldView($('[data-testid="world"]'), $('.handles'), { onHandleMove: guard(onHandleMove), onHandleKey: guard(onHandleKey) });
  plots = new Plots({ states: $('[data-plot="states"]'), commands: $('[data-plot="commands"]'), error: $('[data-plot="error"]') });
  wire();
  let linked = null, why = null;
  try {
    linked = fromHash(location.hash);
  } catch (e) {
    why = e.message;
  }
  const name = linked && (Object.keys(PRESETS).find((k) => JSON.stringify(PRESETS[k]) === JSON.stringify(linked)) ?? 'custom');
  if (!(linked && setScenario(linked, { fit: true, preset: name }))) {
    if (linked) why = $('[role="alert"]').textContent;
    loadPreset('fig5');
    if (why) showError(`The share link could not be opened: ${why}. Showing Fig. 5 instead.`);
  }
  requestAnimationFrame(frame);
  document.body.dataset.ready = 'true';
}

window.addEventListener('error', (ev) => {
  // The browser reports a benign ResizeObserver notice as an error event; it is not ours.
  if (/ResizeObserver loop/.test(ev.message)) return;
  showError(`Unexpected error: ${ev.message}`);
});
window.addEventListener('unhandledrejection', (ev) => showError(`Unexpected error: ${ev.reason?.message ?? ev.reason}`));
boot().catch((e) => showError(`The lab could not start: ${e.message}`));
