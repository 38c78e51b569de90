// The world view as a figure for slides and papers: what the canvas shows (the view as it is
// on screen when it was zoomed or panned, else the scene fitted to the figure again, without
// the room kept for the on-screen key, which the figure has as a band under it; at the display time; at t = 0, as on load or after Reset, at the runs' end, for
// a figure whose paths are all still to come is a pale one) plus a key band under it — the |κ|/κmax legend, what each
// mark means, and the parameters of the runs. The figure is a list of plain drawing items in
// CSS pixels (y down); figure-svg.js writes it as SVG, and the PNG export rasterizes that SVG
// at a chosen scale, so both exports are the same picture.
//
// Paths come from the same recorded samples the canvas draws, each robot's through a
// Playback of its own (same curvature bins, same path data), so every robot's run is one
// group of its own in the figure; styles and shapes come from drawing.js, as the canvas's do.
//
// Items: { t: 'rect' | 'line' | 'poly' | 'circle' | 'text' | 'path' | 'image' | 'ramp' | 'group', ... }.

import { BASIN_PALETTE, CONTROLLER_STYLES, OVER_LIMIT, ZONE_PALETTE, hatchColor, robotColor, swatch } from '../colors.js';
import { handles, isPosture } from './edits.js';
import { CIRCLES, GRID_STROKE, OVER_BIN, REFERENCE_KEY, UNITS, dart, grid, parsePaths, pathStyle } from './drawing.js';
import { IG_GROUP_PX, igLabel, labelGroups } from './labels.js';
import { PRESETS, presetNamed } from '../scenario.js';

/** The figure's font (figure-svg.js writes it on the SVG root). */
export const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
const KEY_FONT_PX = 12;
const PAD = 10;
const ROW = 22;
const HEADING_PX = 44; // a start's heading arm, as the handles show it

/** Robots listed one by one in the key; more are summed up. */
const KEY_ROBOTS = 10;

/** Text widths for the key's layout (and the plots' legends, plots-svg.js), measured with
 *  the figure's font. */
export function measurer() {
  const ctx = new OffscreenCanvas(1, 1).getContext('2d');
  return (text, px = KEY_FONT_PX, weight = 400) => {
    ctx.font = `${weight} ${px}px ${FONT}`;
    return ctx.measureText(text).width;
  };
}

/** A number for the parameter line: short, without trailing zeros. */
const num = (v) => (Number.isFinite(v) ? String(Number(v.toPrecision(4))) : String(v));

/** The path data of Playback.paths (0.1 mm, y up) in screen px of `view` over `w` x `h`. */
function toScreenPath(d, view, w, h) {
  const k = view.scale / UNITS;
  const ox = w / 2 - view.cx * view.scale, oy = h / 2 + view.cy * view.scale;
  let out = '', even = true;
  for (const tok of d.match(/M|-?\d+(?:\.\d+)?/g) ?? []) {
    if (tok === 'M') { out += 'M'; continue; }
    const v = Number(tok);
    out += even ? `${(ox + v * k).toFixed(2)} ` : `${(oy - v * k).toFixed(2)} `;
    even = !even;
  }
  return out.trim();
}

/** An OffscreenCanvas (a map picture) as a PNG data URL. */
async function dataUrl(canvas) {
  const blob = await canvas.convertToBlob({ type: 'image/png' });
  return new Promise((ok, no) => {
    const r = new FileReader();
    r.onload = () => ok(r.result);
    r.onerror = () => no(r.error);
    r.readAsDataURL(blob);
  });
}

/**
 * The run of start `index` with controller `group` as path stretches [{ key, d }], from a
 * Playback holding only that run (the lab's `pm` package, `settings` its plan's).
 */
function runPaths(pm, plan, run, group, time) {
  const pb = new pm.Playback();
  try {
    const s = plan.settings;
    pb.configure(group + 1, 1, s['limits.v_max'], s['limits.kappa_max'], plan.radius, true, []);
    pb.setTrack(group, 0, run.samples.t, []);
    return parsePaths(new TextDecoder().decode(pb.paths(time, 0)));
  } finally {
    pb.free();
  }
}

/** The parameter line of the figure at `time` (s): what a reader needs to redo the runs. */
function parameters(state, time) {
  const { results } = state;
  const s = results.plan.settings;
  const task = { posture: 'posture regulation', trajectory: 'trajectory tracking', path: 'path following' }[s['task.type']] ?? s['task.type'];
  const parts = [
    task,
    `v_max = ${num(s['limits.v_max'])} m/s`,
    `κ_max = ${num(s['limits.kappa_max'])} 1/m`,
    `r = ${num(s['controller.radius'])} m`,
  ];
  if (s['task.speed'] !== undefined) parts.push(`v_des = ${num(s['task.speed'])} m/s`);
  parts.push(`actuator ${s['actuator.type']}`);
  if (s['actuator.tau_v'] !== undefined) parts.push(`τ_v = ${num(s['actuator.tau_v'])} s`);
  parts.push(`${results.doc?.sim?.integrator ?? 'adaptive'} integrator`, `duration ${num(s['sim.duration'])} s`);
  parts.push(`${results.plan.shown} robot${results.plan.shown === 1 ? '' : 's'}`, `t = ${time.toFixed(2)} s`);
  if (results.groups.length > 1) parts.push(`controllers: ${results.groups.map((g) => g.name).join(', ')}`);
  return parts;
}

/**
 * The figure of element `lab` as it is now: { width, height, world: { w, h }, items }.
 * Async only for the map pictures, which are embedded as PNG data.
 */
export async function figure(lab) {
  const state = lab.store.state;
  const { results, show, selected } = state;
  // The view as on screen; a fitted one refitted to the whole figure, for the figure's key is
  // the band under it, not a box over the view (whose room the screen's fit keeps clear).
  const view = state.view.moved ? state.view : lab.world.fitted(false) ?? state.view;
  const time = state.time > 0 ? state.time : lab.playback.extent()[0];
  const canvas = lab.world.canvas;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  const toScreen = (p) => ({ x: w / 2 + (p.x - view.cx) * view.scale, y: h / 2 - (p.y - view.cy) * view.scale });
  const world = [{ t: 'rect', x: 0, y: 0, w, h, fill: '#fbfbfd' }];

  // Map pictures, as the canvas draws them.
  const posture = isPosture(results?.plan);
  const maps = [[state.basinMap, false], [show.zones && posture ? state.zoneMap : null, Boolean(state.basinMap)]];
  for (const [map, hatched] of maps) {
    const image = hatched ? map?.hatched : map?.image;
    if (!image) continue;
    const { x0, y0, step, nx, ny } = map.grid;
    const a = toScreen({ x: x0 - step / 2, y: y0 + (ny - 0.5) * step });
    const b = toScreen({ x: x0 + (nx - 0.5) * step, y: y0 - step / 2 });
    world.push({ t: 'image', x: a.x, y: a.y, w: b.x - a.x, h: b.y - a.y, href: await dataUrl(image), cls: 'map' });
  }

  // The grid and its scale bar.
  const g = grid(view, w, h);
  const gridItems = [];
  for (const l of g.xs) {
    gridItems.push({ t: 'line', x1: l.at, y1: 0, x2: l.at, y2: h, stroke: l.axis ? GRID_STROKE.axis : GRID_STROKE.line, width: 1 });
    if (l.labelled) gridItems.push({ t: 'text', x: l.at + 3, y: h - 4, text: l.label, size: 11, fill: '#8a8f98' });
  }
  for (const l of g.ys) {
    gridItems.push({ t: 'line', x1: 0, y1: l.at, x2: w, y2: l.at, stroke: l.axis ? GRID_STROKE.axis : GRID_STROKE.line, width: 1 });
    if (l.labelled) gridItems.push({ t: 'text', x: 3, y: l.at - 3, text: l.label, size: 11, fill: '#8a8f98' });
  }
  const bx = 14, by = 18;
  gridItems.push({ t: 'poly', points: [[bx, by], [bx + g.bar, by]], stroke: '#333', width: 2 });
  gridItems.push({ t: 'poly', points: [[bx, by - 4], [bx, by + 4]], stroke: '#333', width: 2 });
  gridItems.push({ t: 'poly', points: [[bx + g.bar, by - 4], [bx + g.bar, by + 4]], stroke: '#333', width: 2 });
  gridItems.push({ t: 'text', x: bx + g.bar + 6, y: by + 4, text: `${g.step} m`, size: 11, fill: '#333' });
  world.push({ t: 'group', cls: 'grid', items: gridItems });

  const byRobot = show.colors === 'robot';
  const key = { byRobot, robots: 0, goal: false, reference: false, circles: false, ig: false, over: false, future: false, controllers: [],
    basin: Boolean(state.basinMap?.image), zones: Boolean(show.zones && posture && state.zoneMap?.image) };
  if (results && lab.playback) {
    const { plan } = results;
    const groups = results.groups;
    // The reference path, then every run: one group per robot and controller.
    const ref = parsePaths(new TextDecoder().decode(lab.playback.paths(time, 0))).find((p) => p.key === REFERENCE_KEY);
    if (ref) {
      world.push({ t: 'path', cls: 'reference', d: toScreenPath(ref.d, view, w, h), style: pathStyle(REFERENCE_KEY) });
      key.reference = true;
    }
    groups.forEach((group, gi) => {
      group.runs.forEach((run, i) => {
        if (!run) return;
        const stretches = runPaths(lab.pm, plan, run, gi, time);
        if (!stretches.length) return;
        const trace = stretches.map((p, k) => {
          const d = toScreenPath(p.d, view, w, h);
          return k === 0 ? d : d.replace(/^M\s*[^\s]+\s+[^\s]+\s*/, '');
        }).join(' ');
        const items = [{ t: 'path', cls: 'trace', d: trace, style: { color: '#ffffff', width: 5, alpha: 0.85, dash: [] }, attrs: { 'data-robot': i, 'data-group': gi } }];
        for (const p of stretches) {
          const style = pathStyle(p.key, groups);
          // Paths coloured by robot (the Show panel's choice): the first controller's, bar the red over the limit.
          if (byRobot && gi === 0 && ((p.key & 255) >> 1) !== OVER_BIN) style.color = robotColor(i);
          items.push({ t: 'path', cls: 'stretch', d: toScreenPath(p.d, view, w, h), style, cap: 'butt' });
          if (gi === 0 && ((p.key & 255) >> 1) === OVER_BIN) key.over = true;
          if (p.key & 1) key.future = true;
        }
        world.push({ t: 'group', cls: 'run', attrs: { 'data-robot': i, 'data-group': gi, 'aria-label': `${group.name}, robot ${i}` }, items });
      });
    });
    key.robots = plan.shown;
    if (groups.length > 1) key.controllers = groups.map((gr) => ({ label: gr.name, style: CONTROLLER_STYLES[gr.controller] ?? CONTROLLER_STYLES.kim_minor, first: gr === groups[0] }));

    // The manifold circles of the selected run.
    const sel = lab.playback.sample(selected.group, selected.index, time);
    if (show.manifold && sel.length) {
      const [radius, ix, iy, iix, iiy] = sel.slice(lab.series.length);
      [[ix, iy], [iix, iiy]].forEach(([x, y], k) => {
        const p = toScreen({ x, y });
        world.push({ t: 'circle', cls: 'manifold', cx: p.x, cy: p.y, r: radius * view.scale, stroke: CIRCLES[k].color, width: 1.5, dash: [3, 4] });
        world.push({ t: 'text', x: p.x, y: p.y + 4, text: CIRCLES[k].label, size: 12, fill: CIRCLES[k].color, anchor: 'middle' });
      });
      key.circles = true;
    }
    // Intermediate goals (close together, one label, as on the page: "2 IGs"), the goal, the
    // moving reference.
    const pose = (q, color, dashed, label, cls) => {
      const p = toScreen(q), a = -q.heading;
      world.push({ t: 'group', cls, items: [
        { t: 'circle', cx: p.x, cy: p.y, r: 9, stroke: color, width: 2, dash: dashed ? [3, 3] : [] },
        { t: 'poly', points: [[p.x, p.y], [p.x + 22 * Math.cos(a), p.y + 22 * Math.sin(a)]], stroke: color, width: 2 },
        { t: 'circle', cx: p.x, cy: p.y, r: 2.5, fill: color },
        ...(label ? [{ t: 'text', x: p.x - 8, y: p.y + 18, text: label, size: 12, fill: color, anchor: 'end' }] : []),
      ] });
    };
    const marks = lab.playback.marks();
    const igs = [];
    for (let k = 0; k + 2 < marks.length; k += 3) igs.push({ x: marks[k], y: marks[k + 1], heading: marks[k + 2] });
    const named = new Map(labelGroups(igs.map(toScreen), IG_GROUP_PX).map((g) => [g.i, igLabel(g.n)]));
    igs.forEach((q, i) => pose(q, '#555', true, named.get(i) ?? '', 'intermediate-goal'));
    key.ig = marks.length > 0;
    const list = handles(state.doc, plan);
    const anchor = list.find((hd) => hd.name === 'goal-position');
    if (posture && anchor) {
      pose(anchor, '#111', false, 'goal', 'goal');
      key.goal = true;
    }
    if (!posture && sel.length) {
      const at = (name) => sel[lab.series.indexOf(name)];
      const p = toScreen({ x: at('ref_x'), y: at('ref_y') });
      world.push({ t: 'poly', cls: 'reference-robot', points: dart(p, at('ref_heading'), view.scale), fill: 'rgba(60,60,60,0.35)', stroke: '#444', width: 1.5, closed: true });
    }
    // Each start (a dot and its heading arm, as the handles show it), then each robot at the display time.
    for (const hd of list) {
      if (hd.kind !== 'position' || typeof hd.owner !== 'number') continue;
      const p = toScreen(hd), d = HEADING_PX / view.scale;
      const q = toScreen({ x: hd.x + d * Math.cos(hd.heading), y: hd.y + d * Math.sin(hd.heading) });
      const color = robotColor(hd.owner);
      world.push({ t: 'group', cls: 'start', attrs: { 'data-start': hd.owner }, items: [
        { t: 'poly', points: [[p.x, p.y], [q.x, q.y]], stroke: color, width: 2 },
        { t: 'circle', cx: p.x, cy: p.y, r: 6, fill: '#ffffff', stroke: color, width: 2 },
      ] });
    }
    const poses = lab.playback.poses(time);
    for (let k = 0; k * 3 < poses.length; k++) {
      const q = { x: poses[3 * k], y: poses[3 * k + 1], heading: poses[3 * k + 2] };
      if (!Number.isFinite(q.x)) continue;
      const gi = Math.floor(k / plan.shown), i = k % plan.shown;
      const points = dart(toScreen(q), q.heading, view.scale);
      world.push(gi === 0
        ? { t: 'poly', cls: 'robot', attrs: { 'data-robot': i }, points, fill: robotColor(i), stroke: '#111', width: 1.5, closed: true }
        : { t: 'poly', cls: 'robot', attrs: { 'data-robot': i, 'data-group': gi }, points, fill: 'rgba(255,255,255,0.85)', stroke: key.controllers[gi].style.color, width: 1.5, closed: true });
    }
  }

  const band = keyBand(state, key, w, time);
  return {
    width: w,
    height: h + band.height,
    world: { w, h },
    title: docTitle(state),
    items: [{ t: 'group', cls: 'world', clip: { x: 0, y: 0, w, h }, items: world }, { t: 'group', cls: 'key', dy: h, items: band.items }],
  };
}

/** The drawn document's name, marked when it is a preset's and the preset has been edited
 *  since: then only its subject, before the colon ("Fig. 6 trajectory tracking (edited)"),
 *  for the values it names after it ("v_des = 0.1 m/s") may no longer hold; the key's
 *  parameter line gives those in force. The drawn document is the last good one: after a
 *  refused edit, the preset itself. */
function docTitle(state) {
  const doc = state.results?.doc;
  const name = doc?.name ?? '';
  const edited = Object.values(PRESETS).some((p) => p.name === name) && presetNamed(doc) === 'custom';
  return edited ? `${name.split(':')[0]} (edited)` : name;
}

/** The band under the world view: caption or name, the |κ| legend, the key, the parameters. */
function keyBand(state, key, w, time) {
  const measure = measurer();
  const items = [{ t: 'rect', x: 0, y: 0, w, h: 0, fill: '#ffffff' }, { t: 'line', x1: 0, y1: 0.5, x2: w, y2: 0.5, stroke: '#dfe3ea', width: 1 }];
  let x = PAD, y = PAD + 12;
  const lineH = ROW;
  const newline = () => { x = PAD; y += lineH; };
  /** Places an entry `width` px wide, wrapping first when it would not fit; returns its x. */
  const place = (width) => {
    if (x > PAD && x + width > w - PAD) newline();
    const at = x;
    x += width + 14;
    return at;
  };
  let title = state.ui.caption || docTitle(state);
  // One line: cut with an ellipsis where it would not fit.
  while (title.length > 1 && measure(title, 13, 600) > w - 2 * PAD) title = `${title.slice(0, -2).trimEnd()}…`;
  if (title) {
    items.push({ t: 'text', x: PAD, y, text: title, size: 13, weight: 600, fill: '#1d2330', cls: 'title' });
    newline();
  }
  // The |κ| legend (unless the paths are coloured by robot): a label, the ramp, its ticks.
  if (!key.byRobot) {
    const label = '|κ|/κmax';
    const lw = measure(label);
    const at = place(lw + 8 + 120 + 28);
    items.push({ t: 'text', x: at, y, text: label, size: KEY_FONT_PX, fill: '#1d2330', cls: 'legend-label' });
    items.push({ t: 'ramp', x: at + lw + 8, y: y - 9, w: 120, h: 8, cls: 'legend-ramp' });
    items.push({ t: 'text', x: at + lw + 8, y: y + 11, text: '0', size: 10, fill: '#5d6675' });
    items.push({ t: 'text', x: at + lw + 8 + 108, y: y + 11, text: '1', size: 10, fill: '#5d6675', anchor: 'middle' });
    items.push({ t: 'text', x: at + lw + 8 + 124, y: y - 1, text: '>1', size: 10, fill: OVER_LIMIT });
  }
  // The key's entries: a small mark and a word each.
  const entry = (mark, text) => {
    const tw = measure(text);
    const ex = place(24 + tw);
    items.push({ t: 'group', cls: 'key-entry', items: [...mark(ex, y - 4), { t: 'text', x: ex + 24, y, text, size: KEY_FONT_PX, fill: '#1d2330' }] });
  };
  const stroke = (color, width = 2.5, dash = [], alpha = 1) => (ex, ey) => [{ t: 'poly', points: [[ex, ey], [ex + 20, ey]], stroke: color, width, dash, alpha }];
  if (key.robots > 0 && key.robots <= KEY_ROBOTS) {
    for (let i = 0; i < key.robots; i++) {
      entry((ex, ey) => [{ t: 'poly', points: dart({ x: ex + 10, y: ey }, 0, 0), fill: robotColor(i), stroke: '#111', width: 1.2, closed: true }], `robot ${i}`);
    }
  } else if (key.robots > KEY_ROBOTS) {
    entry((ex, ey) => [{ t: 'poly', points: dart({ x: ex + 10, y: ey }, 0, 0), fill: robotColor(0), stroke: '#111', width: 1.2, closed: true }], `${key.robots} robots (colours repeat every 10)`);
  }
  if (key.controllers.length) {
    for (const c of key.controllers) entry(c.first ? stroke('#21918c') : stroke(c.style.color, 2, c.style.dash), c.first ? `${c.label} (|κ| colours)` : c.label);
  }
  if (key.over) entry(stroke(OVER_LIMIT, 4), 'over κmax');
  if (key.future) entry(stroke('#21918c', 2.5, [], 0.4), 'after t (to come)');
  if (key.goal) entry((ex, ey) => [{ t: 'circle', cx: ex + 10, cy: ey, r: 6, stroke: '#111', width: 2 }, { t: 'circle', cx: ex + 10, cy: ey, r: 2, fill: '#111' }], 'goal');
  if (key.reference) entry(stroke('#888', 2, [6, 5]), 'reference path');
  if (key.circles) entry((ex, ey) => [{ t: 'circle', cx: ex + 10, cy: ey, r: 6, stroke: CIRCLES[0].color, width: 1.5, dash: [3, 4] }], 'manifold circles I, II');
  if (key.ig) entry((ex, ey) => [{ t: 'circle', cx: ex + 10, cy: ey, r: 6, stroke: '#555', width: 2, dash: [3, 3] }], 'intermediate goal (IG)');
  // The map pictures' cells, as the key on the canvas has them.
  const cells = (palette) => (ex, ey) => [1, 2, 3].map((c, k) => ({ t: 'rect', x: ex + k * 7, y: ey - 3, w: 6, h: 6, fill: swatch(palette, c) }));
  if (key.basin) entry(cells(BASIN_PALETTE), 'basin: converged within limits, over a limit, not converged');
  // Zones over a basin map are hatched (MapJob.hatched): 1 clear, 2 one way, 3 both ways.
  const hatches = (ex, ey) => [1, 2, 3].flatMap((c, k) => {
    const [x, y, stroke] = [ex + k * 7, ey - 3, hatchColor(ZONE_PALETTE, c)];
    const rising = c >= 2 ? [[[x, y + 6], [x + 6, y]], [[x, y + 3], [x + 3, y]], [[x + 3, y + 6], [x + 6, y + 3]]] : [];
    const falling = c === 3 ? [[[x, y], [x + 6, y + 6]], [[x, y + 3], [x + 3, y + 6]], [[x + 3, y], [x + 6, y + 3]]] : [];
    const frame = { t: 'poly', points: [[x, y], [x + 6, y], [x + 6, y + 6], [x, y + 6]], closed: true, stroke: '#8a8f9c', width: 0.6 };
    return [frame, ...[...rising, ...falling].map((points) => ({ t: 'poly', points, stroke, width: 0.8 }))];
  });
  if (key.zones && key.basin) entry(hatches, 'Zone 1, 2, 3, over every start heading (hatched over the basin map, which is for one heading)');
  else if (key.zones) entry(cells(ZONE_PALETTE), 'Zone 1, 2, 3');
  entry((ex, ey) => [{ t: 'circle', cx: ex + 10, cy: ey, r: 5, fill: '#ffffff', stroke: robotColor(0), width: 2 }, { t: 'poly', points: [[ex + 10, ey], [ex + 20, ey]], stroke: robotColor(0), width: 2 }], 'start pose');
  newline();
  // The parameters, wrapped at the band's width.
  if (state.results) {
    let line = '';
    for (const part of parameters(state, time)) {
      const next = line ? `${line} · ${part}` : part;
      if (line && measure(next, 11) > w - 2 * PAD) {
        items.push({ t: 'text', x: PAD, y, text: line, size: 11, fill: '#5d6675', cls: 'parameters' });
        y += 16;
        line = part;
      } else line = next;
    }
    if (line) items.push({ t: 'text', x: PAD, y, text: line, size: 11, fill: '#5d6675', cls: 'parameters' });
  }
  const height = Math.ceil(y + PAD);
  items[0].h = height;
  return { height, items };
}
