// Labels on the world view that do not cover each other or the handles: each frame starts
// a `Labels` with the boxes to keep clear (the handles, the key), and every label is put at
// the first of its candidate places that overlaps nothing placed before it (the least
// covered one when none is free). Text gets a white halo so that it reads over paths.
//
// A label's text is measured and drawn, halo and all, once, into a small OffscreenCanvas
// (`LabelSprites`, one per view), and each frame only copies that image: setting a font on
// the page's own canvas makes the browser resolve the page's style (a layout, the most
// costly step of a dragging frame), and stroking text for the halo is slow to raster.
//
// Screen coordinates are CSS pixels with y down.

const FONT = '12px system-ui, sans-serif';
const HEIGHT = 13;
const PAD = 2;

/** Candidate offsets of a label's centre from its anchor: right, left, below, above and the
 *  diagonals, at distance `d`, then at 2d. */
export function around(d) {
  const ring = (r) => [[r, 0], [-r, 0], [0, r], [0, -r], [r, r], [-r, r], [r, -r], [-r, -r]];
  return [...ring(d), ...ring(2 * d)];
}

/** Side of the cells (px) the boxes are filed under, so that a label is checked only against
 *  the boxes near it (a scene of 200 robots has 400 handles to keep clear). */
const CELL = 64;

const overlap = (a, b) => Math.max(0, Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0)) * Math.max(0, Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0));

/** Room round a label's text in its image (px): the halo's half width and antialiasing. */
const MARGIN = 3;
/** Most label images kept, the least recently used dropped first: a drag's changing values
 *  (θ = 41.3°, ...) make new ones. */
const SPRITES_KEPT = 512;

/** Label images by font, colour and text, drawn at the view's device-pixel ratio. */
export class LabelSprites {
  constructor() {
    this.images = new Map(); // "font|color|text" -> { image, w }
    this.dpr = 1;
    this.measure = new OffscreenCanvas(1, 1).getContext('2d');
  }

  /** The image of `text` in `color` and `font` at `dpr` device pixels a CSS pixel; `w` is
   *  the text's width (CSS px). */
  get(text, color, font, dpr) {
    if (dpr !== this.dpr) {
      this.images.clear();
      this.dpr = dpr;
    }
    const key = `${font}|${color}|${text}`;
    let sprite = this.images.get(key);
    if (sprite) {
      // The Map keeps insertion order: put it last, the most recently used.
      this.images.delete(key);
      this.images.set(key, sprite);
    } else {
      if (this.images.size >= SPRITES_KEPT) this.images.delete(this.images.keys().next().value);
      this.measure.font = font;
      const w = this.measure.measureText(text).width;
      const W = w + 2 * MARGIN, H = HEIGHT + 2 * MARGIN;
      const image = new OffscreenCanvas(Math.max(1, Math.ceil(W * dpr)), Math.ceil(H * dpr));
      const c = image.getContext('2d');
      c.scale(dpr, dpr);
      c.font = font;
      c.textAlign = 'center';
      c.textBaseline = 'middle';
      c.lineJoin = 'round';
      c.lineWidth = 3;
      c.strokeStyle = 'rgba(255,255,255,0.92)';
      c.strokeText(text, W / 2, H / 2);
      c.fillStyle = color;
      c.fillText(text, W / 2, H / 2);
      sprite = { image, w };
      this.images.set(key, sprite);
    }
    return sprite;
  }
}

export class Labels {
  /**
   * @param {CanvasRenderingContext2D} ctx  drawn on in CSS pixels, `dpr` device pixels each
   * @param {{x0,y0,x1,y1}[]} keepClear  @param {LabelSprites} sprites  @param {number} dpr
   * @param {{w,h}|null} view  the view's size (CSS px): a label's part outside it counts as covered
   */
  constructor(ctx, keepClear = [], sprites = new LabelSprites(), dpr = 1, view = null) {
    this.ctx = ctx;
    this.view = view;
    this.sprites = sprites;
    this.dpr = dpr;
    this.cells = new Map(); // "i j" -> the boxes over that cell
    this.placed = []; // [{ text, x0, y0, x1, y1 }]: the labels drawn, for tests (data-labels)
    for (const box of keepClear) this.avoid(box);
  }

  /** Keeps `box` clear of the labels placed from now on. */
  avoid(box) {
    this.visit(box, (list) => list.push(box), true);
  }

  /** Calls `fn` with the list of every cell `box` covers (made when `make`). */
  visit(box, fn, make = false) {
    for (let i = Math.floor(box.x0 / CELL); i <= Math.floor(box.x1 / CELL); i++) {
      for (let j = Math.floor(box.y0 / CELL); j <= Math.floor(box.y1 / CELL); j++) {
        const key = `${i} ${j}`;
        let list = this.cells.get(key);
        if (!list && make) this.cells.set(key, (list = []));
        if (list) fn(list);
      }
    }
  }

  /** How much of `box` the boxes kept clear cover, and the view does not (px²). */
  covered(box) {
    const seen = new Set();
    const v = this.view;
    let sum = v ? (box.x1 - box.x0) * (box.y1 - box.y0) - overlap(box, { x0: 0, y0: 0, x1: v.w, y1: v.h }) : 0;
    this.visit(box, (list) => {
      for (const b of list) {
        if (seen.has(b)) continue;
        seen.add(b);
        sum += overlap(box, b);
      }
    });
    return sum;
  }

  /**
   * Draws `text` in `color` at the first free place: its centre at anchor (x, y) plus one of
   * `offsets` (px: a label offset sideways starts `dx` from the anchor, one offset only
   * up or down is centred over it). Returns the box it took.
   */
  place(text, x, y, color, { offsets = around(14), font = FONT } = {}) {
    const { image, w } = this.sprites.get(text, color, font, this.dpr);
    let best = null;
    for (const [dx, dy] of offsets) {
      const cx = x + dx + Math.sign(dx) * (w / 2);
      const cy = y + dy;
      const box = { x0: cx - w / 2 - PAD, y0: cy - HEIGHT / 2 - PAD, x1: cx + w / 2 + PAD, y1: cy + HEIGHT / 2 + PAD };
      const covered = this.covered(box);
      if (!best || covered < best.covered) best = { box, cx, cy, covered };
      if (covered === 0) break;
    }
    // On whole device pixels, so that the copy is as sharp as the text drawn there would be.
    const { dpr } = this;
    const at = (v) => Math.round(v * dpr) / dpr;
    this.ctx.drawImage(image, at(best.cx - w / 2 - MARGIN), at(best.cy - HEIGHT / 2 - MARGIN), image.width / dpr, image.height / dpr);
    this.avoid(best.box);
    this.placed.push({ text, ...best.box });
    return best.box;
  }
}

/** The box of a square of side `size` px centred at (x, y). */
export const square = (x, y, size) => ({ x0: x - size / 2, y0: y - size / 2, x1: x + size / 2, y1: y + size / 2 });

/**
 * Screen points grouped for one label each: a point closer than `px` to a group's first
 * joins it. Returns [{ i, p, n }] (the index and point of the group's first, its size), in
 * the points' order.
 */
export function labelGroups(points, px) {
  const groups = [];
  points.forEach((p, i) => {
    const near = groups.find((g) => Math.hypot(g.p.x - p.x, g.p.y - p.y) < px);
    if (near) near.n += 1; else groups.push({ i, p, n: 1 });
  });
  return groups;
}

/** Intermediate goals closer than this on screen (px) share one label. */
export const IG_GROUP_PX = 24;

/** The label of `n` intermediate goals sharing one: "IG", "2 IGs". */
export const igLabel = (n) => (n === 1 ? 'IG' : `${n} IGs`);

