// The phase portrait (data-testid="phase-portrait"): every run of the selected robot's
// controller as a curve in two planes where the path manifold is a line, drawn from the
// recorded samples the plots show.
//
//   (θ, e)   the manifold's distance surface z₁ = 0 is the curve e = 2 r |sin θ| (r the
//            plan's radius); below it (z₁ ≤ 0, inside the circles) is Zone 3, shaded.
//   (z₁, z₂) the manifold is z₁ = z₂ = 0; z₁ ≤ 0 is shaded the same way.
// Each plane's caption (the template's figcaption) names its marks.
//
// Each curve starts at a ring (t = 0) and carries a dot at the display time; the selected run
// is drawn last and thick. A run with intermediate goals is broken where a leg ends (its e,
// θ are then measured from the next leg's reference). Clicking near a curve selects its
// robot; in posture regulation a start's ring can be dragged in either plane, which moves
// that start to the e and θ dropped on in the (θ, e) plane (its α kept), or to the z₁ and z₂
// dropped on in the (z₁, z₂) plane (its θ kept: core's `manifoldStart` undoes the surfaces). The curves follow the runs at most every THROTTLE_MS (as the plots do), or every
// few times as long as the last drawing took; the dots follow the display time at once, on a
// layer of their own. At most MAX_CURVES runs are drawn (the selected one always), each
// thinned to about two points per pixel of the plane's width; a portrait out of view waits
// until it scrolls into view.

import { CIRCLE_COLORS, ZONE_RGB, robotColor } from '../../colors.js';
import { saveExport } from '../exports.js';
import { isPosture } from '../edits.js';

const THROTTLE_MS = 100;
/** Most runs drawn (docs/scenario.md, the page's caps), as on the error plot. */
export const MAX_CURVES = 50;
/** Points drawn per curve per pixel of the plane's width (a longer run is thinned evenly). */
const POINTS_PER_PX = 2;
const MARGIN = { left: 46, right: 10, top: 10, bottom: 34 };
const ZONE3 = `rgba(${ZONE_RGB[2].join(', ')}, 0.13)`;
const MANIFOLD = CIRCLE_COLORS.I;
const AXIS = '#5d6675';
const PI = Math.PI;
/** How near a start's ring a press takes it (px; a finger's touch: TOUCH_RING_PX), and the
 *  least e a drag gives a start (m). */
const RING_PX = 9;
const TOUCH_RING_PX = 22;
const MIN_E = 0.01;

/** Round tick values covering [lo, hi], about `n` of them. */
function ticks(lo, hi, n = 5) {
  const raw = (hi - lo) / n;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((k) => k * mag).find((s) => s >= raw) ?? 10 * mag;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { values: out, step };
}

/** Ticks at multiples of π/4 (or π/2, π when crowded), labelled in π. */
function piTicks(lo, hi) {
  const step = [PI / 4, PI / 2, PI].find((s) => (hi - lo) / s <= 8) ?? PI;
  const out = [];
  for (let k = Math.ceil(lo / step); k * step <= hi + 1e-9; k++) out.push(k * step);
  const label = (v) => {
    const q = Math.round((v / PI) * 4);
    if (q === 0) return '0';
    const g = q % 4 === 0 ? 4 : q % 2 === 0 ? 2 : 1;
    const num = q / g, den = 4 / g;
    const sign = num < 0 ? '−' : '';
    const a = Math.abs(num);
    return `${sign}${a === 1 ? '' : a}π${den === 1 ? '' : `/${den}`}`;
  };
  return { values: out, label };
}

/** A tick's value with as many decimals as its step has (0.25 steps read 0.25, 0.75). */
const fmtTick = (v, step) => {
  const d = (String(+step.toPrecision(6)).split('.')[1] ?? '').length;
  return v.toFixed(Math.min(3, d)).replace('-', '−');
};

export function mountPhase(lab) {
  const { root, store } = lab;
  const section = root.querySelector('[data-testid="phase-portrait"]');
  const planes = [...section.querySelectorAll('[data-plane]')].map((el) => ({
    name: el.dataset.plane, // 'theta-e' | 'z1-z2'
    el: el.querySelector('.plane-box'),
    base: el.querySelector('canvas.phase-base'),
    dots: el.querySelector('canvas.phase-dots'),
    size: { w: 0, h: 0, dpr: 1 },
    frame: null, // the axes' ranges and box, once drawn
    curves: [], // [{ index, pts: Float32Array of screen x, y }] for picking
  }));
  const note = section.querySelector('[data-testid="phase-note"]');
  let last = -Infinity, timer = 0, cost = 0;
  let visible = true, stale = false; // on screen; curves owed while it was not
  let drawnRuns = null;

  /** The runs drawn: the first MAX_CURVES of the selected controller's, and the selected
   *  one (the others are null). */
  const runsOf = (state) => {
    const groups = state.results?.groups;
    const g = groups?.[state.selected.group] ? state.selected.group : 0;
    const all = groups?.[g]?.runs ?? [];
    const sel = state.selected.group === g ? state.selected.index : -1;
    const runs = all.length > MAX_CURVES ? all.map((r, i) => (i < MAX_CURVES || i === sel ? r : null)) : all;
    return { g, runs, total: all.filter(Boolean).length };
  };

  /** What a plane plots of run `r`'s samples: [xs, ys]. */
  const series = (plane, s) => (plane.name === 'theta-e' ? [s.theta, s.e] : [s.z1, s.z2]);

  /** Sizes plane `p`'s canvases to its figure's box `r` (from a ResizeObserver: reading the
   *  layout while answers stream in would make the browser lay the page out each time). */
  function resize(p, r) {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (p.size.w === w && p.size.h === h && p.size.dpr === dpr) return false;
    p.size = { w, h, dpr };
    for (const c of [p.base, p.dots]) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    return true;
  }

  /** The plane's ranges from every run's samples (and the manifold, for θ–e). */
  function frameOf(p, runs, radius) {
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (const r of runs) {
      if (!r) continue;
      const [xs, ys] = series(p, r.samples);
      for (let k = 0; k < xs.length; k++) {
        const x = xs[k], y = ys[k];
        if (x < x0) x0 = x;
        if (x > x1) x1 = x;
        if (y < y0) y0 = y;
        if (y > y1) y1 = y;
      }
    }
    if (!(x1 >= x0)) [x0, x1, y0, y1] = [-1, 1, -1, 1];
    if (p.name === 'theta-e') {
      // θ over at least ±π/2 (the manifold's arch), e from 0 to above the arch.
      x0 = Math.min(x0, -PI / 2); x1 = Math.max(x1, PI / 2);
      y0 = 0; y1 = Math.max(y1, 2 * radius) * 1.18;
    } else {
      // Both axes through the goal at the origin.
      x0 = Math.min(x0, 0); x1 = Math.max(x1, 0); y0 = Math.min(y0, 0); y1 = Math.max(y1, 0);
      const py = 0.06 * (y1 - y0 || 1);
      y0 -= py; y1 += py;
    }
    const px = 0.04 * (x1 - x0 || 1);
    x0 -= px; x1 += px;
    const { w, h } = p.size;
    const box = { l: MARGIN.left, t: MARGIN.top, r: w - MARGIN.right, b: h - MARGIN.bottom };
    return {
      x0, x1, y0, y1, box,
      sx: (x) => box.l + ((x - x0) / (x1 - x0)) * (box.r - box.l),
      sy: (y) => box.b - ((y - y0) / (y1 - y0)) * (box.b - box.t),
    };
  }

  function drawAxes(ctx, p, f) {
    const { box } = f;
    ctx.font = '11px system-ui, sans-serif';
    ctx.lineWidth = 1;
    const xt = p.name === 'theta-e' ? piTicks(f.x0, f.x1) : ticks(f.x0, f.x1);
    const yt = ticks(f.y0, f.y1, 4);
    ctx.strokeStyle = '#eceef2';
    ctx.fillStyle = AXIS;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (const v of xt.values) {
      const x = Math.round(f.sx(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(x, box.t); ctx.lineTo(x, box.b); ctx.stroke();
      ctx.fillText(xt.label ? xt.label(v) : fmtTick(v, xt.step), x, box.b + 4);
    }
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (const v of yt.values) {
      const y = Math.round(f.sy(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(box.l, y); ctx.lineTo(box.r, y); ctx.stroke();
      ctx.fillText(fmtTick(v, yt.step), box.l - 4, y);
    }
    // The axes through zero, darker.
    ctx.strokeStyle = '#b9bec7';
    if (f.x0 < 0 && f.x1 > 0) { const x = Math.round(f.sx(0)) + 0.5; ctx.beginPath(); ctx.moveTo(x, box.t); ctx.lineTo(x, box.b); ctx.stroke(); }
    if (f.y0 < 0 && f.y1 > 0) { const y = Math.round(f.sy(0)) + 0.5; ctx.beginPath(); ctx.moveTo(box.l, y); ctx.lineTo(box.r, y); ctx.stroke(); }
    ctx.strokeStyle = '#c8cdd6';
    ctx.strokeRect(box.l + 0.5, box.t + 0.5, box.r - box.l, box.b - box.t);
    // Axis names with units.
    const [xl, yl] = p.name === 'theta-e' ? ['θ [rad]', 'e [m]'] : ['z₁ [m]', 'z₂ [rad]'];
    ctx.fillStyle = '#1d2330';
    ctx.font = '12px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillText(xl, (box.l + box.r) / 2, p.size.h - 2);
    ctx.save();
    ctx.translate(12, (box.t + box.b) / 2);
    ctx.rotate(-PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(yl, 0, 0);
    ctx.restore();
  }

  /** Zone 3 shaded and the manifold drawn, in the plane's own terms. */
  function drawManifold(ctx, p, f, radius) {
    const { box } = f;
    ctx.save();
    ctx.beginPath();
    ctx.rect(box.l, box.t, box.r - box.l, box.b - box.t);
    ctx.clip();
    ctx.fillStyle = ZONE3;
    ctx.strokeStyle = MANIFOLD;
    ctx.lineWidth = 2;
    ctx.font = '11px system-ui, sans-serif';
    if (p.name === 'theta-e') {
      const n = 240;
      const curve = new Path2D();
      for (let k = 0; k <= n; k++) {
        const th = f.x0 + ((f.x1 - f.x0) * k) / n;
        const x = f.sx(th), y = f.sy(2 * radius * Math.abs(Math.sin(th)));
        if (k === 0) curve.moveTo(x, y); else curve.lineTo(x, y);
      }
      const under = new Path2D(curve);
      under.lineTo(f.sx(f.x1), f.sy(0));
      under.lineTo(f.sx(f.x0), f.sy(0));
      under.closePath();
      ctx.fill(under);
      ctx.stroke(curve);
    } else {
      const x = f.sx(0);
      ctx.fillRect(box.l, box.t, x - box.l, box.b - box.t);
      ctx.setLineDash([5, 4]);
      ctx.beginPath(); ctx.moveTo(x, box.t); ctx.lineTo(x, box.b); ctx.stroke();
      ctx.setLineDash([]);
      // The goal: the origin, where both surfaces vanish.
      const y = f.sy(0);
      ctx.strokeStyle = '#111';
      ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(x - 5, y - 5); ctx.lineTo(x + 5, y + 5); ctx.moveTo(x - 5, y + 5); ctx.lineTo(x + 5, y - 5); ctx.stroke();
    }
    ctx.restore();
  }

  /** Run `r`'s curve in plane `p` as screen points, broken (NaN) where a leg ends. */
  function curveOf(p, f, r) {
    const [xs, ys] = series(p, r.samples);
    const legs = r.samples.leg;
    const n = xs.length;
    const stride = Math.max(1, Math.ceil(n / (POINTS_PER_PX * p.size.w)));
    const pts = [];
    let leg = legs[0];
    for (let k = 0; k < n; k = k === n - 1 ? n : Math.min(n - 1, k + stride)) {
      if (legs[k] !== leg) {
        pts.push(NaN, NaN);
        leg = legs[k];
      }
      pts.push(f.sx(xs[k]), f.sy(ys[k]));
    }
    return Float32Array.from(pts);
  }

  function stroke(ctx, pts) {
    ctx.beginPath();
    let pen = false;
    for (let k = 0; k < pts.length; k += 2) {
      const x = pts[k], y = pts[k + 1];
      if (Number.isNaN(x)) { pen = false; continue; }
      if (pen) ctx.lineTo(x, y); else ctx.moveTo(x, y);
      pen = true;
    }
    ctx.stroke();
  }

  /** Paints plane `p` as last laid out (its frame, curves and selection) on `ctx`, in CSS px
   *  (the caller's transform sets the pixels per px): its axes, the manifold, each curve
   *  with its start's ring, the selected one on top. */
  function paintPlane(ctx, p) {
    const { frame: f, curves, drawn: { sel, radius } } = p;
    drawAxes(ctx, p, f);
    drawManifold(ctx, p, f, radius);
    ctx.save();
    ctx.beginPath();
    ctx.rect(f.box.l, f.box.t, f.box.r - f.box.l, f.box.b - f.box.t);
    ctx.clip();
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    for (const { index: i, pts } of curves) {
      const chosen = i === sel;
      ctx.strokeStyle = robotColor(i);
      ctx.globalAlpha = chosen ? 1 : 0.5;
      ctx.lineWidth = chosen ? 2.8 : 1.3;
      stroke(ctx, pts);
      // The start, a ring.
      ctx.globalAlpha = chosen ? 1 : 0.7;
      ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(pts[0], pts[1], chosen ? 4.5 : 3.5, 0, 2 * PI); ctx.stroke();
    }
    ctx.restore();
  }

  /** Draws the curves of every plane (the throttled part). */
  function update(state) {
    const start = performance.now();
    timer = 0;
    if (lab.hidden('phase') || !state.results) return;
    if (!visible) {
      stale = true;
      return;
    }
    stale = false;
    const { g, runs, total } = runsOf(state);
    const radius = state.results.plan.radius;
    const sel = state.selected.group === g ? state.selected.index : -1;
    for (const p of planes) {
      if (!p.size.w) continue; // not laid out yet: its ResizeObserver brings it back
      const ctx = p.base.getContext('2d');
      ctx.setTransform(p.size.dpr, 0, 0, p.size.dpr, 0, 0);
      ctx.clearRect(0, 0, p.size.w, p.size.h);
      // (A plane's axes hold still while a start is dragged in it.)
      const f = held?.plane === p ? held.frame : frameOf(p, runs, radius);
      p.frame = f;
      p.curves = [];
      const order = runs.map((r, i) => i).filter((i) => runs[i]).sort((a, b) => (a === sel) - (b === sel));
      for (const i of order) p.curves.push({ index: i, pts: curveOf(p, f, runs[i]) });
      p.drawn = { sel, radius };
      paintPlane(ctx, p);
      p.base.dataset.drawnEdit = String(state.results.edit);
      // (Whether every run of that edit was in: the axes take in every run's samples.)
      p.base.dataset.drawnComplete = String(Boolean(state.results.complete));
      // The axes' ranges and the plot box (CSS px), for tests that read the pixels.
      p.base.dataset.frame = JSON.stringify({ x0: f.x0, x1: f.x1, y0: f.y0, y1: f.y1, box: f.box, radius });
      p.base.dataset.drawnRobot = String(sel);
    }
    drawnRuns = runs;
    const r = radius.toFixed(3);
    for (const el of section.querySelectorAll('[data-r]')) if (el.textContent !== r) el.textContent = r;
    const capped = total > MAX_CURVES ? ` The first ${MAX_CURVES} of ${total} runs are drawn.` : '';
    // In compare mode the planes show one law's runs, the selected robot's: named first.
    const groups = state.results.groups;
    const law = groups.length > 1 ? `${groups[g].name}'s runs. ` : '';
    const drag = isPosture(state.results.plan) ? ' Drag a start ○ to move it: in the (θ, e) plane to that e and θ about the goal (its α kept), in the (z₁, z₂) plane to those surfaces (its θ kept: z₁ sets its distance e, z₂ its heading α; at the origin it is on the manifold, heading along it).' : '';
    // A run with intermediate goals is drawn about its first one until it reaches it: its ring
    // is not at the start's e and θ about the goal (where a drag dropped it).
    const viaIG = runs.some((r) => r?.legs?.length > 1) ? ' A robot with intermediate goals is drawn about the first one until it reaches it (its curve breaks there), so its ○ is not where its e and θ about the goal would put it (drag that start in the view).' : '';
    const told = law + (runs.length > 1 ? 'Each curve is one robot (its colour); ○ its start, ● now. Click a curve to select it.' : '○ the start, ● now.') + drag + viaIG + capped;
    if (note.textContent !== told) note.textContent = told;
    dots(store.state);
    last = performance.now();
    cost = last - start;
  }

  /** The dots at the display time (every frame it changes). */
  function dots(state) {
    if (lab.hidden('phase') || !state.results || !lab.playback || !drawnRuns || !visible) return;
    const { g, runs } = runsOf(state);
    const sel = state.selected.group === g ? state.selected.index : -1;
    const names = lab.series;
    const ix = Object.fromEntries(['e', 'theta', 'z1', 'z2'].map((n) => [n, names.indexOf(n)]));
    const now = [];
    runs.forEach((r, i) => {
      if (!r) return;
      const s = lab.playback.sample(g, i, state.time);
      if (s.length) now.push({ i, s });
    });
    now.sort((a, b) => (a.i === sel) - (b.i === sel));
    for (const p of planes) {
      const ctx = p.dots.getContext('2d');
      ctx.setTransform(p.size.dpr, 0, 0, p.size.dpr, 0, 0);
      ctx.clearRect(0, 0, p.size.w, p.size.h);
      if (!p.frame) continue;
      p.now = { now, sel, ix };
      paintDots(ctx, p);
      p.dots.dataset.drawnTime = String(state.time);
    }
  }

  /** Paints plane `p`'s dots at the display time, as last drawn, on `ctx` (see paintPlane);
   *  while a start is dragged in it, a dashed ring under the pointer: where the start goes
   *  (its curve may start elsewhere, about an intermediate goal). */
  function paintDots(ctx, p) {
    const { frame: f, now: { now, sel, ix } } = p;
    if (held?.at && held.plane === p) {
      ctx.strokeStyle = robotColor(held.index);
      ctx.lineWidth = 2;
      ctx.setLineDash([3, 3]);
      ctx.beginPath(); ctx.arc(held.at[0], held.at[1], 7, 0, 2 * PI); ctx.stroke();
      ctx.setLineDash([]);
    }
    for (const { i, s } of now) {
      const [x, y] = p.name === 'theta-e' ? [s[ix.theta], s[ix.e]] : [s[ix.z1], s[ix.z2]];
      const chosen = i === sel;
      ctx.fillStyle = robotColor(i);
      ctx.strokeStyle = chosen ? '#111' : '#fff';
      ctx.lineWidth = chosen ? 2 : 1.2;
      ctx.beginPath(); ctx.arc(f.sx(x), f.sy(y), chosen ? 6 : 4.5, 0, 2 * PI); ctx.fill(); ctx.stroke();
    }
  }

  /** Plane `p`'s key (its figcaption's entries) as one line of text: "z₁ = 0: on the circle · Zone 3". */
  const keyText = (p) => [...p.el.closest('figure').querySelectorAll('figcaption .k')]
    .map((k) => k.textContent.replace(/\s+/g, ' ').trim().replace(/^×(?=\S)/, '× ').replace(/z([12])/g, (_, d) => `z${d === '1' ? '₁' : '₂'}`))
    .join('  ·  ');

  /** The two planes side by side as a PNG blob, `scale` times their on-screen size, on white,
   *  each with its key's words under it (for slides: the picture that explains the law). */
  async function pngOf(scale = 2) {
    const shown = planes.filter((p) => p.frame && p.size.w);
    if (!shown.length) throw new Error('the phase portrait is not drawn yet');
    const gap = 16, line = 18;
    const w = shown.reduce((sum, p) => sum + p.size.w, 0) + gap * (shown.length - 1);
    const h = Math.max(...shown.map((p) => p.size.h)) + line + 6;
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(w * scale);
    canvas.height = Math.round(h * scale);
    const ctx = canvas.getContext('2d');
    ctx.setTransform(scale, 0, 0, scale, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, w, h);
    let x = 0;
    for (const p of shown) {
      ctx.save();
      ctx.translate(x, 0);
      paintPlane(ctx, p);
      if (p.now) paintDots(ctx, p);
      ctx.fillStyle = '#333';
      ctx.font = '12px system-ui, sans-serif';
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      ctx.fillText(keyText(p), p.size.w / 2, p.size.h + 4, p.size.w);
      ctx.restore();
      x += p.size.w + gap;
    }
    return new Promise((ok, no) => canvas.toBlob((b) => (b ? ok(b) : no(new Error('the PNG could not be encoded'))), 'image/png'));
  }
  section.querySelector('[data-testid="phase-png"]').addEventListener('click', () => saveExport(lab, '-phase.png', () => pngOf(2), 'phase portrait'));

  function schedule() {
    if (timer) return;
    const wait = last + Math.max(THROTTLE_MS, 4 * cost) - performance.now();
    if (wait <= 0) update(store.state);
    else timer = setTimeout(() => update(store.state), wait);
  }

  // Dragging a start's ring in a plane moves that start there (posture regulation: a start
  // given by e, θ and α about the goal), as the phase portraits of a course let one pick an
  // initial state: in the (θ, e) plane to the e and θ dropped on, its α kept; in the (z₁, z₂)
  // plane to the surfaces dropped on, its θ kept (z₁ sets e, z₂ sets α). The plane's axes
  // hold still meanwhile. The drag is the world view's (one undo step, paced panels,
  // superseded runs).
  // While a start is dragged: { plane, name, index, alpha, theta (its start's), radius (its
  // run's manifold: in compare mode each law's own), frame,
  // pointer (its id), grab (the ring's centre less the press, px), from (the press), moved,
  // at (the ring now) }.
  let held = null;
  let dragged = null; // the plane a drag just ended on: the click that follows is not a selection
  const posture = () => isPosture(store.state.results?.plan);
  // (A run with intermediate goals starts about the first one: its ring is not at its start's
  // e and θ about the goal, and is not taken; the view's handle moves that start.)
  const ringAt = (p, x, y, px = RING_PX) => {
    if (!p.frame || !posture()) return -1;
    const { runs } = runsOf(store.state);
    let best = { d: px, index: -1 };
    for (const { index, pts } of p.curves) {
      if (runs[index]?.legs?.length > 1) continue;
      const d = Math.hypot(pts[0] - x, pts[1] - y);
      if (d < best.d) best = { d, index };
    }
    return best.index;
  };
  /** The start `{ e, theta, alpha }` a ring at (x, y) px of the held plane stands for. */
  const startAt = (x, y) => {
    const f = held.frame;
    const px = f.x0 + ((x - f.box.l) / (f.box.r - f.box.l)) * (f.x1 - f.x0);
    const py = f.y0 + ((f.box.b - y) / (f.box.b - f.box.t)) * (f.y1 - f.y0);
    const w = held.plane.name === 'theta-e'
      ? { e: py, theta: px, alpha: held.alpha }
      : lab.pm.manifoldStart(held.radius, px, py, held.theta);
    return { ...w, e: Math.max(MIN_E, w.e) };
  };
  const local = (p, ev) => {
    const r = p.dots.getBoundingClientRect();
    return [ev.clientX - r.left, ev.clientY - r.top];
  };
  // The ring keeps its offset from the pointer; a press that does not move (3 px) only
  // selects the robot: no edit, no undo step. One pointer at a time drags, in one plane.
  const MOVE_PX = 3;
  const ringPos = (ev) => {
    const [x, y] = local(held.plane, ev);
    return [x + held.grab[0], y + held.grab[1]];
  };
  /** Ends the drag: at `ev`'s place (pointerup), where it was (`ev` null), or taken back. */
  const drop = (ev, phase) => {
    const { name, plane, moved } = held;
    const end = moved ? phase : 'cancel';
    let w = null;
    try {
      if (ev && end === 'end') w = startAt(...ringPos(ev));
    } finally {
      held = null; // (a drop that could not be placed still ends the drag)
    }
    dragged = moved ? plane : null;
    lab.dragHandle(name, w, end);
    dots(store.state);
  };
  const mine = (ev) => held && ev.pointerId === held.pointer;
  for (const p of planes) {
    p.dots.addEventListener('pointerdown', (ev) => {
      if (held) return;
      dragged = null;
      const press = local(p, ev);
      const index = ringAt(p, ...press, ev.pointerType === 'touch' ? TOUCH_RING_PX : RING_PX);
      if (index < 0) return;
      const { samples, summary } = runsOf(store.state).runs[index];
      const [alpha, theta] = [samples.alpha[0], samples.theta[0]];
      if (!Number.isFinite(alpha) || !Number.isFinite(theta)) return;
      ev.preventDefault();
      p.dots.setPointerCapture(ev.pointerId);
      const { pts } = p.curves.find((c) => c.index === index);
      held = {
        plane: p, name: `robot-${index}-phase`, index, alpha, theta, radius: summary.radius, frame: p.frame, pointer: ev.pointerId,
        grab: [pts[0] - press[0], pts[1] - press[1]], from: press, moved: false, at: null,
      };
      lab.select(runsOf(store.state).g, index);
      lab.dragHandle(held.name, null, 'start');
    });
    // A touch that lands on a ring drags it instead of scrolling the page (the page would
    // take the swipe and cancel the pointer): in the full lab only, where the panels take
    // every gesture, as the world view does (see gesture-gate.js); embedded, the page scrolls.
    p.dots.addEventListener('touchstart', (ev) => {
      const t = ev.touches[0];
      const r = p.dots.getBoundingClientRect();
      const full = store.state.ui.controls.has('parameters');
      if (full && ev.touches.length === 1 && ringAt(p, t.clientX - r.left, t.clientY - r.top, TOUCH_RING_PX) >= 0) ev.preventDefault();
    }, { passive: false });
    p.dots.addEventListener('pointermove', (ev) => {
      if (!held) {
        p.dots.style.cursor = ringAt(p, ...local(p, ev)) >= 0 ? 'grab' : '';
        return;
      }
      if (!mine(ev)) return;
      const [x, y] = local(p, ev);
      held.moved ||= Math.hypot(x - held.from[0], y - held.from[1]) > MOVE_PX;
      if (!held.moved) return;
      held.at = ringPos(ev);
      lab.dragHandle(held.name, startAt(...held.at), 'move');
      dots(store.state);
    });
    p.dots.addEventListener('pointerup', (ev) => { if (mine(ev)) drop(ev, 'end'); });
    p.dots.addEventListener('pointercancel', (ev) => { if (mine(ev)) drop(null, 'cancel'); });
    p.dots.addEventListener('lostpointercapture', (ev) => { if (mine(ev)) drop(null, 'end'); });
  }

  // Clicking near a curve selects its robot.
  for (const p of planes) {
    p.dots.addEventListener('click', (ev) => {
      if (dragged === p) {
        dragged = null;
        return;
      }
      const r = p.dots.getBoundingClientRect();
      const x = ev.clientX - r.left, y = ev.clientY - r.top;
      let best = { d: 8, index: -1 };
      for (const { index, pts } of p.curves) {
        for (let k = 0; k < pts.length; k += 2) {
          const d = Math.hypot(pts[k] - x, pts[k + 1] - y);
          if (d < best.d) best = { d, index };
        }
      }
      if (best.index >= 0) lab.select(runsOf(store.state).g, best.index);
    });
  }

  const sized = new ResizeObserver((entries) => {
    let changed = false;
    for (const entry of entries) {
      const p = planes.find((q) => q.el === entry.target);
      if (p && resize(p, entry.contentRect)) changed = true;
    }
    if (changed) {
      last = -Infinity; // redraw at once: the canvases were cleared
      if (timer) clearTimeout(timer);
      timer = 0;
      schedule();
    }
  });
  for (const p of planes) sized.observe(p.el);
  new IntersectionObserver(([entry]) => {
    visible = entry.isIntersecting;
    if (visible && stale) schedule();
    else if (visible) dots(store.state);
  }).observe(section);
  store.subscribe(['results', 'selected', 'ui'], schedule);
  store.subscribe(['time'], (state) => dots(state));
}
