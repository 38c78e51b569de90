// Plots like the paper's Fig. 5(b)(c) and Fig. 6, drawn with uPlot: the selected run's
// states and commands (with v_max and ±kappa_max drawn as limit lines), and e of every run
// of its controller on a log axis, with a line at the display time. A plot is made once
// and then given new data (uPlot's setData); it is rebuilt only when its series change
// (an actuator cascade adds the commands, a robot more adds an error trace). A click on a
// plot goes to the time under it, and a drag along it scrubs the time (uPlot's own drag to
// zoom is off: inside the element's shadow root its document-level listeners never see the
// drag). The plots save as one figure, SVG or PNG (plots-svg.js), from these same plots.
//
// Every axis names its unit, and quantities of different units never share one: states
// have metres on the left (e, z₁) and radians on the right (θ, α, z₂), commands m/s on the
// left (v) and 1/m on the right (κ). Lines are drawn at sub-pixel positions (pxAlign 0):
// uPlot's default rounds every point to a whole pixel, which turns a slowly changing trace
// (e, z₁ and v near the end of a run, thousands of samples a few hundred pixels wide) into
// stair steps the recorded samples do not have.

import uPlot from '../../../vendor/uPlot.esm.js';
import { robotColor } from '../../colors.js';
import { fixed } from '../format.js';
import { rasterize, saveExport } from '../exports.js';
import { limitNameDy, plotsSVG } from '../plots-svg.js';

/** Most runs on the error plot (docs/scenario.md, the page's caps). */
export const MAX_ERROR_TRACES = 50;
/** The κ axis ends at this many κmax (a turn on the spot would stretch it to 1e9 1/m). */
const KAPPA_CLIP = 4;
/** The κ axis's ticks are at least this far apart (px). */
const MIN_TICK_PX = 28;

const fmt = (v) => (v == null ? '–' : Math.abs(v) >= 1e-3 || v === 0 ? fixed(v, 3) : v.toExponential(2));
const axis = (label) => ({ label, stroke: '#555', grid: { stroke: '#eee' }, ticks: { stroke: '#ddd' }, values: (u, vals) => vals.map((v) => (v == null ? '' : +v.toPrecision(4))) });
const line = (label, stroke, dash, scale) => ({ label, stroke, width: 1.6, dash, ...(scale && { scale }), pxAlign: 0, value: (u, v) => fmt(v) });
/** Width of every y axis (px): the same on each plot, so that the stacked plots' time axes
 *  line up; narrower on a phone, where the plot itself would be left too little. */
const Y_AXIS_PX = (u) => (u.width < 480 ? 40 : 62);
/** A y axis on `scale`, on the right (`side` 1) without a grid of its own. */
const yAxis = (label, scale, side = 3) => ({ ...axis(label), scale, side, size: Y_AXIS_PX, ...(side === 1 && { grid: { show: false } }) });
/** An empty right axis, for a plot without one to keep the others' width. */
const noAxis = (scale) => ({ scale, side: 1, size: Y_AXIS_PX, label: ' ', grid: { show: false }, ticks: { show: false }, values: () => [] });
/** A log axis's tick: 10, 1, 0.1, 0.01, 0.001, then 1e-4. */
const logTick = (v) => (v == null ? '' : v >= 1e-3 && v <= 1000 ? String(+v.toPrecision(1)) : v.toExponential(0).replace('e+', 'e'));
/** Most decades a log axis ticks (past it, every n-th). */
const LOG_TICKS = 6;
/** A log axis's ticks and grid lines: whole decades only (uPlot's 2 … 9 between them drew
 *  as grey bands), every n-th of them where more than LOG_TICKS would crowd the axis. */
const decades = (u, i, min, max) => {
  const lo = Math.ceil(Math.log10(min) - 1e-9), hi = Math.floor(Math.log10(max) + 1e-9);
  const every = Math.max(1, Math.ceil((hi - lo + 1) / LOG_TICKS));
  const out = [];
  for (let k = hi; k >= lo; k -= every) out.unshift(Number(`1e${k}`));
  return out;
};
const T = { label: 't', value: (u, v) => fmt(v) };

/** The commands plot's lines at the limits: ±v_max on the v axis, ±κmax on the κ axis. Each
 *  is named above it (below it for a lower limit, see limitNameDy): vmax at its left end (by
 *  the v axis), ±κmax at the right (by the κ axis), so that two lines close together keep
 *  their names apart. */
function limitLines(limits) {
  return [
    { value: limits.v_max, color: '#888', dash: [6, 4], scale: 'mps', name: 'vmax', left: true },
    { value: -limits.v_max, color: '#888', dash: [6, 4], scale: 'mps', name: '−vmax', left: true },
    { value: limits.kappa_max, color: '#bbb', dash: [2, 3], scale: 'kappa', name: '+κmax', left: false },
    { value: -limits.kappa_max, color: '#bbb', dash: [2, 3], scale: 'kappa', name: '−κmax', left: false },
  ];
}

/**
 * A uPlot plugin: on the commands plot, lines at the limits; on every plot, the display
 * time as a line over the plot (an element moved as time passes, so that playing never
 * redraws the series), and a press on the plot going to the time under it and a drag
 * along it moving the time with the pointer (`seek(t)`).
 */
function marks(getTime, getLimits, seek) {
  const place = (u) => {
    const t = getTime();
    const inside = t >= u.scales.x.min && t <= u.scales.x.max;
    u.timeLine.hidden = !inside;
    if (inside) u.timeLine.style.transform = `translateX(${u.valToPos(t, 'x')}px)`;
  };
  return {
    hooks: {
      init: [(u) => {
        u.timeLine = document.createElement('div');
        u.timeLine.className = 'time-line';
        u.over.append(u.timeLine);
        u.placeTime = () => place(u);
        // Pressed, the plot is a time slider: the time follows the pointer until it lifts.
        let held = -1; // the pointer pressing, or -1
        const follow = (ev) => {
          const t = u.posToVal(ev.clientX - u.over.getBoundingClientRect().left, 'x');
          if (Number.isFinite(t)) seek(t);
        };
        u.over.addEventListener('pointerdown', (ev) => {
          if (ev.button !== 0 || held !== -1) return;
          held = ev.pointerId;
          u.over.setPointerCapture(ev.pointerId);
          follow(ev);
        });
        u.over.addEventListener('pointermove', (ev) => { if (ev.pointerId === held) follow(ev); });
        const lift = (ev) => { if (ev.pointerId === held) held = -1; };
        u.over.addEventListener('pointerup', lift);
        u.over.addEventListener('pointercancel', lift);
      }],
      setScale: [(u, key) => {
        place(u);
        // For tests: where the time axis ends, once uPlot has set it (one for all plots).
        if (key === 'x') u.root.parentElement.dataset.tEnd = String(u.scales.x.max);
      }],
      setSize: [(u) => place(u)],
      draw: [(u) => {
        const ctx = u.ctx;
        const { left, width } = u.bbox;
        ctx.save();
        const limits = getLimits?.();
        if (limits) {
          ctx.lineWidth = devicePixelRatio;
          ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
          for (const { value: v, color, dash, scale: key, name, left: atLeft } of limitLines(limits)) {
            const sc = u.scales[key];
            if (!sc || !(v >= sc.min && v <= sc.max)) continue;
            const y = Math.round(u.valToPos(v, key, true));
            ctx.strokeStyle = color;
            ctx.setLineDash(dash.map((d) => d * devicePixelRatio));
            ctx.beginPath(); ctx.moveTo(left, y); ctx.lineTo(left + width, y); ctx.stroke();
            ctx.fillStyle = '#777';
            ctx.textAlign = atLeft ? 'left' : 'right';
            const x = atLeft ? left + 4 * devicePixelRatio : left + width - 4 * devicePixelRatio;
            const { top, height } = u.bbox;
            ctx.fillText(name, x, y + limitNameDy(v, y / devicePixelRatio, top / devicePixelRatio, (top + height) / devicePixelRatio) * devicePixelRatio);
          }
          ctx.setLineDash([]);
        }
        ctx.restore();
        place(u);
      }],
    },
  };
}

export function mountPlots(lab) {
  const { root, store } = lab;
  const slots = Object.fromEntries([...root.querySelectorAll('[data-plot]')].map((el) => [el.dataset.plot, el]));
  const title = root.querySelector('[data-testid="plot-robot"]');
  const section = root.querySelector('[data-testid="plots"]');
  const plots = {}; // key -> { u, shape }
  let limits = null;
  let span = [0, 1]; // the time axis of every plot (s)
  const time = () => store.state.time;
  const scrub = root.querySelector('[data-testid="scrub"]');
  /** Goes to time `t` (s), within the runs' span, as the time slider does. */
  const seek = (t) => store.update({ time: Math.min(Math.max(0, t), Number(scrub.max)) });
  const size = (el) => ({ width: Math.max(240, el.clientWidth), height: el.clientWidth < 480 ? 170 : 210 });

  /** Shows `data` in plot `key`, rebuilding it only when `shape` (its series) changed. */
  function show(key, shape, opts, data) {
    const p = plots[key];
    if (p && p.shape === shape) {
      p.u.setData(data);
      return;
    }
    p?.u.destroy();
    const el = slots[key];
    const plugins = [marks(time, key === 'commands' ? () => limits : null, seek)];
    // The legend names the series; it shows no values (a row of dashes until hovered).
    // (No drag to zoom: a drag scrubs the time, see marks.)
    plots[key] = { shape, u: new uPlot({ ...size(el), plugins, legend: { live: false }, cursor: { drag: { x: false, y: false, setScale: false } }, ...opts }, data, el) };
    // A dashed series (on the right-hand axis) gets a dashed swatch in the legend too.
    const dashed = new Set(opts.series.filter((x) => x.dash).map((x) => x.label));
    for (const row of el.querySelectorAll('.u-legend .u-series')) {
      const marker = row.querySelector('.u-marker');
      if (marker && dashed.has(row.querySelector('.u-label')?.textContent)) marker.style.borderStyle = 'dashed';
    }
    // The axes' names (uPlot draws them on its canvas), for tests: "t [s]|e, z₁ [m]|…".
    el.dataset.axes = opts.axes.map((a) => a.label).filter((l) => l.trim()).join('|');
  }

  new ResizeObserver(() => {
    for (const [k, p] of Object.entries(plots)) p.u.setSize(size(slots[k]));
  }).observe(slots.states);

  let shown = { run: null, runs: null };
  // While answers stream in (a drag), the plots follow at most every THROTTLE_MS, or three
  // times as long as their last redraw took (a plot's redraw costs more than the runs it
  // shows, and on a slow machine it would take every frame); scrolled out of view, at most
  // every HIDDEN_MS, and at once when they come into view.
  const THROTTLE_MS = 100;
  const HIDDEN_MS = 1000;
  let last = -Infinity, cost = 0, timer = 0, visible = true;
  const schedule = () => {
    if (timer) return;
    const wait = last + (visible ? Math.max(THROTTLE_MS, 3 * cost) : HIDDEN_MS) - performance.now();
    if (wait <= 0) update(store.state);
    else timer = setTimeout(() => { timer = 0; update(store.state); }, wait);
  };
  store.subscribe(['results', 'selected'], (state) => {
    title.textContent = heading(state);
    schedule();
  });
  new IntersectionObserver(([entry]) => {
    visible = entry.isIntersecting;
    if (visible && timer) { clearTimeout(timer); timer = 0; schedule(); }
  }).observe(slots.states.closest('[data-panel="plots"]') ?? slots.states);

  /** Which run the plots show ('robot 2, aicardi'), named at once (the plots follow). */
  function heading(state) {
    const groups = state.results?.groups;
    const group = groups?.[state.selected.group] ?? groups?.[0];
    if (!group) return '';
    const run = group.runs[state.selected.index] ?? group.runs.find(Boolean);
    const i = group.runs.indexOf(run);
    return groups.length > 1 ? `robot ${i}, ${group.name}` : `robot ${i}`;
  }

  function update(state) {
    last = performance.now();
    try {
      draw(state);
    } finally {
      cost = performance.now() - last;
    }
  }

  function draw(state) {
    if (lab.hidden('plots') || !state.results) return;
    const { groups, plan } = state.results;
    const group = groups[state.selected.group] ?? groups[0];
    const run = group.runs[state.selected.index] ?? group.runs.find(Boolean);
    if (!run) return;
    limits = { v_max: plan.settings['limits.v_max'], kappa_max: plan.settings['limits.kappa_max'] };
    // One time axis for the three plots: from 0 to the end of the longest run they show, so
    // that a time is at the same place on each, as the red line of the display time is.
    const runs = group.runs.filter(Boolean).slice(0, MAX_ERROR_TRACES);
    span = [0, Math.max(run.samples.t.at(-1) ?? 0, ...runs.map((r) => r.samples.t.at(-1) ?? 0)) || 1];
    if (run !== shown.run) {
      const s = run.samples;
      show('states', 'states', {
        scales: { x: { time: false, range: () => span }, m: {}, rad: {} },
        axes: [axis('t [s]'), yAxis('e, z₁ [m]', 'm'), yAxis('θ, α, z₂ [rad]', 'rad', 1)],
        series: [T, line('e [m]', '#1f77b4', undefined, 'm'), line('θ [rad]', '#ff7f0e', [5, 3], 'rad'), line('α [rad]', '#2ca02c', [5, 3], 'rad'),
          line('z₁ [m]', '#d62728', undefined, 'm'), line('z₂ [rad]', '#9467bd', [5, 3], 'rad')],
      }, [s.t, s.e, s.theta, s.alpha, s.z1, s.z2]);
      const cascade = plan.settings['actuator.type'] !== 'ideal';
      const series = [T, line('v [m/s]', '#1f77b4', undefined, 'mps'), line('κ [1/m]', '#ff7f0e', undefined, 'kappa')];
      const data = [s.t, s.v, s.kappa];
      if (cascade) {
        series.push(line('v cmd [m/s]', '#1f77b4', [4, 3], 'mps'), line('κ cmd [1/m]', '#ff7f0e', [4, 3], 'kappa'));
        data.push(s.v_cmd, s.kappa_cmd);
      }
      // Each axis always takes in its limits (v_max; ±kappa_max), drawn as lines.
      // (A run that reverses takes in −vmax too.) The κ axis stops at ±KAPPA_CLIP κmax: a
      // law that turns on the spot records |κ| = 1e9 1/m, which would flatten the rest.
      const mps = (u, min, max) => [min < 0 ? Math.min(min, -limits.v_max * 1.05) : 0, Math.max(max, limits.v_max * 1.05)];
      const clip = KAPPA_CLIP * limits.kappa_max;
      const kappa = (u, min, max) => [Math.max(Math.min(min, -limits.kappa_max * 1.05), -clip), Math.min(Math.max(max, limits.kappa_max * 1.05), clip)];
      // Its ticks at fractions or multiples of κmax (0, ±κmax at least), as far apart as
      // the plot's height allows: uPlot's own steps left a phone's short plot one tick, 0.
      const kappaTicks = (u, i, min, max) => {
        const k = limits.kappa_max;
        const px = (u.bbox.height / devicePixelRatio) / (max - min); // px per 1/m
        const step = k * ([0.5, 1, 2, 4].find((f) => f * k * px >= MIN_TICK_PX) ?? 4);
        const ticks = [];
        for (let v = Math.ceil(min / step) * step; v <= max + 1e-9 * step; v += step) ticks.push(Math.abs(v) < 1e-9 * step ? 0 : v);
        const text = ticks.join(' '); // for tests (uPlot draws them on its canvas)
        if (slots.commands.dataset.kappaTicks !== text) slots.commands.dataset.kappaTicks = text;
        return ticks;
      };
      // Core's peaks of the run (actual, and commanded where the plot draws the command).
      const peak = Math.max(run.summary.max_abs_kappa_actual, cascade ? run.summary.max_abs_kappa : 0);
      const clipped = peak > clip;
      show('commands', `commands ${cascade} ${clipped}`, {
        scales: { x: { time: false, range: () => span }, mps: { range: mps }, kappa: { range: kappa } },
        axes: [axis('t [s]'), yAxis('v [m/s]', 'mps'), { ...yAxis(clipped ? `κ [1/m] cut at ±${+clip.toPrecision(3)}` : 'κ [1/m]', 'kappa', 1), splits: kappaTicks }],
        series,
      }, data);
    }
    if (runs.length !== shown.runs?.length || runs.some((r, k) => r !== shown.runs[k]) || run !== shown.run) {
      const index = runs.indexOf(run);
      const errorTicks = (u, vals) => {
        const labels = vals.map(logTick);
        const text = labels.join(' '); // for tests (uPlot draws them on its canvas)
        if (slots.error.dataset.eTicks !== text) slots.error.dataset.eTicks = text;
        return labels;
      };
      show('error', `error ${runs.length} ${index}`, {
        scales: { x: { time: false, range: () => span }, y: { distr: 3 } },
        axes: [axis('t [s]'), { ...axis('e [m]'), size: Y_AXIS_PX, splits: decades, values: errorTicks }, noAxis('y')],
        series: [T, ...runs.map((r) => {
          const i = group.runs.indexOf(r);
          return { ...line(`e ${i}`, robotColor(i)), width: r === run ? 2.6 : 1.2, spanGaps: true };
        })],
      }, uPlot.join(runs.map((r) => [r.samples.t, r.samples.e])));
    }
    shown = { run, runs };
    for (const p of Object.values(plots)) {
      if (p.u.scales.x.max !== span[1]) p.u.setScale('x', { min: span[0], max: span[1] });
    }
    // For tests: the edit whose runs, all of them, the plots show.
    if (state.results.complete) section.dataset.drawnEdit = String(state.results.edit);
  }

  store.subscribe(['time'], () => {
    for (const p of Object.values(plots)) p.u.placeTime();
  });

  // The plots as a figure (plots-svg.js): SVG, or PNG at twice their size on white.
  const TITLES = { states: () => (title.textContent ? `States, ${title.textContent}` : 'States'), commands: () => 'Commands', error: () => 'Distance error e (log)' };
  const figureOf = () => {
    const shown = ['states', 'commands', 'error'].filter((k) => plots[k]);
    if (!shown.length) throw new Error('the plots are not drawn yet');
    return plotsSVG(shown.map((k) => ({
      name: k, title: TITLES[k](), u: plots[k].u, pxRatio: uPlot.pxRatio, time: store.state.time, limits: k === 'commands' && limits ? limitLines(limits) : [],
    })));
  };
  const save = (ext, make) => () => saveExport(lab, `-plots.${ext}`, () => make(figureOf()), 'plots');
  root.querySelector('[data-testid="plots-svg"]').addEventListener('click', save('svg', (f) => new Blob([f.svg], { type: 'image/svg+xml' })));
  root.querySelector('[data-testid="plots-png"]').addEventListener('click', save('png', (f) => rasterize(f.svg, f.width, f.height, 2)));
}
