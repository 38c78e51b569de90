// The figure exports of an element (figure.js): the world view with its key as an SVG
// document, or as a PNG rasterized from that SVG at `scale` times its on-screen size (2 by
// default: crisp on slides and in print), and how an export is saved and named (the phase
// portrait's PNG is painted by its panel, panels/phase.js; the time plots' SVG is written by
// plots-svg.js). The CSV and JSON exports are the simulation worker's (sim-client.js), byte
// for byte the CLI's.

import { presetNamed } from '../scenario.js';
import { figure } from './figure.js';
import { toSVG } from './figure-svg.js';

/** Saves `blob` as a download named `name`. */
export function download(name, blob) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** Saves the blob `make()` resolves to as `name` under the export's stem (exportStem:
 *  `pathmanifold-fig5` + name); a failure is said in the element's alert, naming `what`. */
export async function saveExport(lab, name, make, what) {
  try {
    download(`${exportStem(lab.store.state)}${name}`, await make());
  } catch (e) {
    lab.fail({ field: '', message: `The ${what} could not be exported: ${e.message}`, kind: 'internal' });
  }
}

/** The start of an export's file name, after what it shows, so that a second preset's export
 *  does not overwrite the first's: pathmanifold-fig6, pathmanifold-fig6-edited. What it shows
 *  is the last good document: after a refused edit of a preset, the preset. */
export function exportStem({ results, base }) {
  const preset = presetNamed(results?.doc);
  return `pathmanifold-${preset !== 'custom' ? preset : base ? `${base}-edited` : 'scenario'}`;
}

/** Scales the PNG export offers. */
export const PNG_SCALES = [1, 2, 3, 4];

/** The element's world view and key as SVG text. */
export async function svgText(lab) {
  return toSVG(await figure(lab));
}

/** The element's world view and key as a PNG blob, `scale` times the figure's CSS size. */
export async function pngBlob(lab, scale = 2) {
  const fig = await figure(lab);
  return rasterize(toSVG(fig), fig.width, fig.height, scale);
}

/** SVG text of `width` x `height` CSS px as a PNG blob, `scale` times that size. */
export async function rasterize(svg, width, height, scale = 2) {
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(width * scale);
    canvas.height = Math.round(height * scale);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(img, 0, 0, canvas.width, canvas.height);
    return await new Promise((ok, no) => canvas.toBlob((b) => (b ? ok(b) : no(new Error('the PNG could not be encoded'))), 'image/png'));
  } finally {
    URL.revokeObjectURL(url);
  }
}
