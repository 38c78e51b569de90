// A figure (figure.js) as a standalone SVG document: plain shapes in CSS pixels, text as
// text, every robot's run a <g class="run" data-robot="i"> holding one <path class="trace">
// with the whole run and its |κ|-coloured stretches, so a paper's author can pick a robot
// in an editor. Nothing is fetched: map pictures are embedded as PNG data.

import { rampColor, OVER_LIMIT } from '../colors.js';
import { FONT } from './figure.js';

/** Text for SVG markup, and a coordinate to 0.01 px (also plots-svg.js's). */
export const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
export const n = (v) => (Number.isInteger(v) ? String(v) : v.toFixed(2));

function attrs(item, extra = {}) {
  const all = { ...(item.cls ? { class: item.cls } : {}), ...(item.attrs ?? {}), ...extra };
  return Object.entries(all).filter(([, v]) => v !== undefined && v !== null).map(([k, v]) => ` ${k}="${esc(v)}"`).join('');
}

/** The stroke attributes of a drawing.js style or an item's own stroke fields. */
function stroke(color, width, dash = [], alpha = 1) {
  if (!color) return { stroke: 'none' };
  return {
    stroke: color,
    'stroke-width': n(width ?? 1),
    'stroke-dasharray': dash.length ? dash.join(' ') : undefined,
    'stroke-opacity': alpha !== 1 ? alpha : undefined,
  };
}

function item(it) {
  switch (it.t) {
    case 'group': {
      const transform = it.dy ? `translate(0 ${n(it.dy)})` : undefined;
      const clip = it.clip ? 'url(#pm-clip-world)' : undefined;
      return `<g${attrs(it, { transform, 'clip-path': clip })}>${it.items.map(item).join('')}</g>`;
    }
    case 'rect':
      return `<rect${attrs(it, { x: n(it.x), y: n(it.y), width: n(it.w), height: n(it.h), fill: it.fill ?? 'none' })}/>`;
    case 'line':
      return `<line${attrs(it, { x1: n(it.x1), y1: n(it.y1), x2: n(it.x2), y2: n(it.y2), ...stroke(it.stroke, it.width, it.dash) })}/>`;
    case 'poly': {
      const tag = it.closed ? 'polygon' : 'polyline';
      const points = it.points.map(([x, y]) => `${n(x)},${n(y)}`).join(' ');
      return `<${tag}${attrs(it, { points, fill: it.fill ?? 'none', ...stroke(it.stroke, it.width, it.dash, it.alpha), 'stroke-linecap': it.closed ? undefined : 'round' })}/>`;
    }
    case 'circle':
      return `<circle${attrs(it, { cx: n(it.cx), cy: n(it.cy), r: n(it.r), fill: it.fill ?? 'none', ...stroke(it.stroke, it.width, it.dash) })}/>`;
    case 'text':
      return `<text${attrs(it, { x: n(it.x), y: n(it.y), 'font-size': it.size, 'font-weight': it.weight, fill: it.fill, 'text-anchor': it.anchor === 'middle' ? 'middle' : it.anchor === 'end' ? 'end' : undefined })}>${esc(it.text)}</text>`;
    case 'path': {
      const s = it.style;
      return `<path${attrs(it, { d: it.d, fill: 'none', ...stroke(s.color, s.width, s.dash, s.alpha), 'stroke-linecap': it.cap ?? 'round', 'stroke-linejoin': 'round' })}/>`;
    }
    case 'image':
      return `<image${attrs(it, { x: n(it.x), y: n(it.y), width: n(it.w), height: n(it.h), href: it.href, preserveAspectRatio: 'none', style: 'image-rendering:pixelated' })}/>`;
    case 'ramp':
      return `<rect${attrs(it, { x: n(it.x), y: n(it.y), width: n(it.w), height: n(it.h), rx: 4, fill: 'url(#pm-ramp)' })}/>`;
    default:
      throw new Error(`figure: unknown item ${it.t}`);
  }
}

/** The |κ|/κmax ramp as the key shows it: 0 to 1 over 90 % of its width, then over the limit. */
function rampGradient() {
  const stops = [];
  for (let k = 0; k <= 10; k++) stops.push(`<stop offset="${k * 9}%" stop-color="${rampColor(k / 10)}"/>`);
  stops.push(`<stop offset="90%" stop-color="${OVER_LIMIT}"/>`, `<stop offset="100%" stop-color="${OVER_LIMIT}"/>`);
  return `<linearGradient id="pm-ramp" x1="0" x2="1" y1="0" y2="0">${stops.join('')}</linearGradient>`;
}

/** The SVG document of figure `fig`. */
export function toSVG(fig) {
  const { width, height, world } = fig;
  return `<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="${n(width)}" height="${n(height)}" viewBox="0 0 ${n(width)} ${n(height)}" font-family="${esc(FONT)}" font-size="12">
<title>${esc(fig.title || 'pathmanifold lab')}</title>
<defs>${rampGradient()}<clipPath id="pm-clip-world"><rect x="0" y="0" width="${n(world.w)}" height="${n(world.h)}"/></clipPath></defs>
${fig.items.map(item).join('\n')}
</svg>
`;
}
