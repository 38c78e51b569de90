// The time plots (panels/plots.js) as one standalone SVG document, for slides and papers:
// each plot as the screen shows it (its axes, ticks and grid as uPlot laid them out, its
// series, limit lines and the display time's line) over its legend, the three stacked, in
// CSS pixels. Nothing is computed again: positions come from each live plot's own scales
// (`valToPos`) and tick values, so the picture is the one on screen, drawn as vectors.
//
// A series is written as polylines clipped to its plot's box, leaving out points closer than
// a quarter pixel to the last one written (a run's 15 000 samples are a few thousand points
// at a plot's width); a missing value breaks it unless the series spans its gaps (the error
// plot's runs, joined on one time axis), a value off its axis (≤ 0 on a log axis) always.

import { FONT, measurer } from './figure.js';
import { esc, n } from './figure-svg.js';

/** Where a limit line's name stands (CSS px from the line at `y`, down positive): above an
 *  upper limit, below a lower one, but never past the plot box's `top` or `bottom` (a name
 *  below a line at the bottom edge stood on the time axis's labels). */
export function limitNameDy(value, y, top, bottom) {
  const below = value < 0 ? y + 12 <= bottom : y - 12 < top;
  return below ? 12 : -3;
}

/** Points closer than this (px) to the last one written are left out. */
const THIN_PX = 0.25;
const TITLE_PX = 22, LEGEND_ROW_PX = 16, GAP_PX = 14;

/** Plot `u`'s series `i` as polylines in CSS px of the plot's box (offset `x0`, `y0`). */
function seriesLines(u, i, x0, y0) {
  const s = u.series[i];
  const xs = u.data[0], ys = u.data[i];
  const lines = [];
  let line = [], last = null;
  const close = () => {
    if (line.length > 1) lines.push(line);
    line = [];
    last = null;
  };
  let lastK = ys.length - 1;
  while (lastK >= 0 && ys[lastK] == null) lastK--;
  for (let k = 0; k < xs.length; k++) {
    const v = ys[k];
    const px = u.valToPos(xs[k], 'x'), py = v == null ? NaN : u.valToPos(v, s.scale);
    if (!Number.isFinite(px) || !Number.isFinite(py)) {
      if (!s.spanGaps || v != null) close();
      continue;
    }
    const p = [x0 + px, y0 + py];
    if (last && k !== lastK && Math.hypot(p[0] - last[0], p[1] - last[1]) < THIN_PX) continue;
    line.push(p);
    last = p;
  }
  close();
  return lines;
}

const colorOf = (u, i) => {
  const c = u.series[i].stroke;
  return typeof c === 'function' ? c(u, i) : c;
};
const dashOf = (dash) => (dash?.length ? ` stroke-dasharray="${dash.join(' ')}"` : '');

/** One plot's SVG at vertical offset `top`: { svg, height }. `plot` is panels/plots.js's
 *  { name, title, u, pxRatio (uPlot's canvas px per CSS px), limits: [{ value, scale, color,
 *  dash, name, left }], time }. */
function plotSVG(plot, top, index, measure) {
  const { u, title, limits = [], time, pxRatio: pr } = plot;
  const box = { l: u.bbox.left / pr, t: u.bbox.top / pr, w: u.bbox.width / pr, h: u.bbox.height / pr };
  const y0 = top + TITLE_PX;
  // The time axis's name under its ticks (closer than on screen, where uPlot leaves room).
  const labelY = y0 + box.t + box.h + 32;
  const parts = [`<text x="0" y="${n(top + 15)}" font-size="13" font-weight="600" fill="#5d6675">${esc(title)}</text>`];
  const clip = `pm-plot-${index}`;
  parts.push(`<clipPath id="${clip}"><rect x="${n(box.l)}" y="${n(y0 + box.t)}" width="${n(box.w)}" height="${n(box.h)}"/></clipPath>`);
  // Axes: grid, ticks' labels and names, where uPlot put them.
  for (const axis of u.axes) {
    if (!axis.show || !axis._show || !axis._splits) continue;
    const side = axis.side;
    const vertical = side === 1 || side === 3;
    const key = axis.scale;
    axis._splits.forEach((v, k) => {
      const text = axis._values?.[k];
      const pos = u.valToPos(v, key);
      if (!Number.isFinite(pos)) return;
      if (vertical) {
        const y = y0 + box.t + pos;
        if (axis.grid?.show !== false) parts.push(`<line x1="${n(box.l)}" y1="${n(y)}" x2="${n(box.l + box.w)}" y2="${n(y)}" stroke="#eee"/>`);
        if (text !== '' && text != null) {
          const x = side === 3 ? box.l - 6 : box.l + box.w + 6;
          parts.push(`<text x="${n(x)}" y="${n(y + 4)}" font-size="11" fill="#555" text-anchor="${side === 3 ? 'end' : 'start'}">${esc(text)}</text>`);
        }
      } else {
        const x = box.l + pos;
        if (axis.grid?.show !== false) parts.push(`<line x1="${n(x)}" y1="${n(y0 + box.t)}" x2="${n(x)}" y2="${n(y0 + box.t + box.h)}" stroke="#eee"/>`);
        if (text !== '' && text != null) parts.push(`<text x="${n(x)}" y="${n(y0 + box.t + box.h + 15)}" font-size="11" fill="#555" text-anchor="middle">${esc(text)}</text>`);
      }
    });
    const label = String(axis.label ?? '').trim();
    if (!label) continue;
    if (vertical) {
      const x = side === 3 ? 12 : u.width - 14; // (turned a quarter, a name's letters stand to the right of its x)
      const y = y0 + box.t + box.h / 2;
      parts.push(`<text transform="translate(${n(x)} ${n(y)}) rotate(${side === 3 ? -90 : 90})" font-size="12" font-weight="600" fill="#555" text-anchor="middle">${esc(label)}</text>`);
    } else {
      parts.push(`<text x="${n(box.l + box.w / 2)}" y="${n(labelY)}" font-size="12" font-weight="600" fill="#555" text-anchor="middle">${esc(label)}</text>`);
    }
  }
  parts.push(`<rect x="${n(box.l)}" y="${n(y0 + box.t)}" width="${n(box.w)}" height="${n(box.h)}" fill="none" stroke="#ddd"/>`);
  // Series, limit lines and the display time, inside the box.
  const inside = [];
  for (let i = 1; i < u.series.length; i++) {
    const s = u.series[i];
    if (s.show === false) continue;
    for (const line of seriesLines(u, i, box.l, y0 + box.t)) {
      inside.push(`<polyline class="series" data-series="${esc(s.label)}" points="${line.map(([x, y]) => `${n(x)},${n(y)}`).join(' ')}" fill="none" stroke="${esc(colorOf(u, i))}" stroke-width="${n(s.width ?? 1)}"${dashOf(s.dash)} stroke-linejoin="round"/>`);
    }
  }
  const names = []; // the limit lines' names, which may stand just outside the box
  for (const l of limits) {
    const y = y0 + box.t + u.valToPos(l.value, l.scale);
    if (!(y >= y0 + box.t - 0.5 && y <= y0 + box.t + box.h + 0.5)) continue;
    inside.push(`<line class="limit" x1="${n(box.l)}" y1="${n(y)}" x2="${n(box.l + box.w)}" y2="${n(y)}" stroke="${l.color}"${dashOf(l.dash)}/>`);
    const x = l.left ? box.l + 4 : box.l + box.w - 4;
    const dy = limitNameDy(l.value, y, y0 + box.t, y0 + box.t + box.h);
    names.push(`<text x="${n(x)}" y="${n(y + dy)}" font-size="11" fill="#777" text-anchor="${l.left ? 'start' : 'end'}">${esc(l.name)}</text>`);
  }
  const tx = u.valToPos(time, 'x');
  if (tx >= 0 && tx <= box.w) inside.push(`<line class="time" x1="${n(box.l + tx)}" y1="${n(y0 + box.t)}" x2="${n(box.l + tx)}" y2="${n(y0 + box.t + box.h)}" stroke="#d0021b" stroke-width="1.5"/>`);
  parts.push(`<g clip-path="url(#${clip})">${inside.join('')}</g>`, ...names);
  // The legend: each series' swatch and name, in rows under the plot.
  let x = box.l, y = labelY + 20;
  for (let i = 1; i < u.series.length; i++) {
    const s = u.series[i];
    if (s.show === false) continue;
    const w = 23 + measure(String(s.label), 11) + 12;
    if (x + w > u.width && x > box.l) {
      x = box.l;
      y += LEGEND_ROW_PX;
    }
    parts.push(`<line x1="${n(x)}" y1="${n(y - 4)}" x2="${n(x + 18)}" y2="${n(y - 4)}" stroke="${esc(colorOf(u, i))}" stroke-width="${n(Math.max(2, s.width ?? 1))}"${dashOf(s.dash)}/>`);
    parts.push(`<text x="${n(x + 23)}" y="${n(y)}" font-size="11" fill="#333">${esc(s.label)}</text>`);
    x += w;
  }
  return { svg: `<g class="plot" data-plot="${esc(plot.name)}">${parts.join('')}</g>`, height: y + 8 - top };
}

/** The plots, stacked, as SVG text: { svg, width, height } (CSS px). */
export function plotsSVG(plots) {
  const width = Math.max(...plots.map((p) => p.u.width));
  const groups = [];
  const measure = measurer(); // the legends' widths
  let top = 0;
  plots.forEach((p, i) => {
    const { svg, height } = plotSVG(p, top, i, measure);
    groups.push(svg);
    top += height + GAP_PX;
  });
  const height = Math.ceil(top - GAP_PX);
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="${esc(FONT)}">`
    + `<rect width="100%" height="100%" fill="#fff"/>${groups.join('')}</svg>`;
  return { svg, width, height };
}
