// What the world view draws, independent of where it is drawn: the style of each path
// stretch the Playback writes, a robot's body, the grid's lines and scale bar, and the
// manifold circles' colours. The canvas (panels/world.js) and the figure exported for slides
// and papers (figure.js, as SVG or PNG) both draw from these, so they agree.
//
// Screen coordinates are CSS pixels with y down; world coordinates metres with y up.

import { CONTROLLER_STYLES, OVER_LIMIT, rampColor } from '../colors.js';

/** Playback.paths: path data in 0.1 mm. */
export const UNITS = 1e4;
/** Playback.paths: the key of the reference path. */
export const REFERENCE_KEY = 65535;
/** The curvature bin of a stretch over the limit (web/src/playback.rs). */
export const OVER_BIN = 99;
/** The |kappa|/kappa_max bins of the ramp (bin / BINS is the ramp position). */
export const BINS = 24;
const NICE_STEPS = [0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 5, 10, 20, 50];

/** The manifold circles I and II: label and colour. */
export const CIRCLES = [{ label: 'I', color: '#6b5bd2' }, { label: 'II', color: '#c2419a' }];

/** Playback.paths' text as [{ key, d }]: one stretch of one style per line. */
export function parsePaths(text) {
  if (!text) return [];
  return text.split('\n').map((line) => {
    const cut = line.indexOf(' ');
    return { key: Number(line.slice(0, cut)), d: line.slice(cut + 1) };
  });
}

/**
 * The stroke of a path stretch keyed `key` (Playback.paths: group * 256 + bin * 2 + future):
 * { color, width, alpha, dash } with widths and dashes in CSS pixels. The first controller's
 * runs are coloured by |kappa|/kappa_max, red over the limit; a compared controller's runs
 * take its line style (`groups` names each group's controller); the part after the display
 * time is faded.
 */
export function pathStyle(key, groups = []) {
  if (key === REFERENCE_KEY) return { color: '#888', width: 2, alpha: 1, dash: [6, 5] };
  const g = key >> 8, bin = (key & 255) >> 1, future = key & 1;
  if (g === 0) {
    const over = bin === OVER_BIN;
    return { color: over ? OVER_LIMIT : rampColor(bin / BINS), width: over ? 4 : 2.5, alpha: future ? 0.4 : 1, dash: [] };
  }
  const st = CONTROLLER_STYLES[groups[g]?.controller] ?? CONTROLLER_STYLES.kim_minor;
  return { color: st.color, width: 2, alpha: future ? 0.35 : 0.95, dash: st.dash };
}

/**
 * A unicycle body at screen point `p` with world heading `heading`: a dart along the
 * heading, at least 14 px long (0.14 m at `scale` px per m). Its four corners, screen px.
 */
export function dart(p, heading, scale) {
  const L = Math.max(14, 0.14 * scale), W = L * 0.62;
  const a = -heading, c = Math.cos(a), s = Math.sin(a);
  const pt = (u, v) => [p.x + u * c - v * s, p.y + u * s + v * c];
  return [pt(0.6 * L, 0), pt(-0.4 * L, W / 2), pt(-0.25 * L, 0), pt(-0.4 * L, -W / 2)];
}

/** The grid's line colours: translucent, so that over a map's tint they darken it as they do
 *  the white background (opaque light grey struck white lines through the zones). */
export const GRID_STROKE = { line: 'rgba(20, 30, 60, 0.08)', axis: 'rgba(30, 40, 60, 0.3)' };

/**
 * The metric grid of a view ({ cx, cy, scale }) over a `w` x `h` px screen: a round step
 * at least 48 px wide, the lines (screen position, value, whether it is an axis, whether
 * it is labelled) and the scale bar's length in px. A line is not labelled where its label
 * would sit on the scale bar (top left) or on the other axis's labels (the bottom-left corner).
 */
export function grid(view, w, h) {
  const step = NICE_STEPS.find((d) => d * view.scale >= 48) ?? 100;
  const decimals = (String(step).split('.')[1] ?? '').length;
  const sx = (x) => w / 2 + (x - view.cx) * view.scale;
  const sy = (y) => h / 2 - (y - view.cy) * view.scale;
  const x0 = view.cx - w / 2 / view.scale, x1 = view.cx + w / 2 / view.scale;
  const y0 = view.cy - h / 2 / view.scale, y1 = view.cy + h / 2 / view.scale;
  const lines = (from, to, at) => {
    const out = [];
    for (let v = Math.ceil(from / step) * step; v <= to; v += step) {
      out.push({ at: Math.round(at(v)) + 0.5, label: v.toFixed(decimals), axis: Math.abs(v) < step / 2 });
    }
    return out;
  };
  const xs = lines(x0, x1, sx).map((l) => ({ ...l, labelled: l.at > 34 }));
  const ys = lines(y0, y1, sy).map((l) => ({ ...l, labelled: l.at > 40 && l.at < h - 20 }));
  return { step, xs, ys, bar: step * view.scale };
}
