// The figure exports of an element (figure.js): the world view with its key as an SVG
// document, or as a PNG rasterized from that SVG at `scale` times its on-screen size (2 by
// default: crisp on slides and in print). The CSV and JSON exports are the simulation
// worker's (sim-client.js), byte for byte the CLI's.

import { figure } from './figure.js';
import { toSVG } from './figure-svg.js';

/** Scales the PNG export offers. */
export const PNG_SCALES = [1, 2, 3, 4];

/** The element's world view and key as SVG text. */
export async function svgText(lab) {
  return toSVG(await figure(lab));
}

/** The element's world view and key as a PNG blob, `scale` times the figure's CSS size. */
export async function pngBlob(lab, scale = 2) {
  const fig = await figure(lab);
  const url = URL.createObjectURL(new Blob([toSVG(fig)], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(fig.width * scale);
    canvas.height = Math.round(fig.height * scale);
    const ctx = canvas.getContext('2d');
    ctx.drawImage(img, 0, 0, canvas.width, canvas.height);
    return await new Promise((ok, no) => canvas.toBlob((b) => (b ? ok(b) : no(new Error('the PNG could not be encoded'))), 'image/png'));
  } finally {
    URL.revokeObjectURL(url);
  }
}
