// The world view: a metric canvas with pan and zoom, crisp on high-DPI screens, and
// focusable DOM handles placed over every draggable pose.

import { BASIN_COLORS, kappaColor, robotColor, ZONE_COLORS } from './colors.js';

const HEADING_PX = 44; // screen length of a heading handle's arm
const NICE_STEPS = [0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 5, 10, 20, 50];

export class WorldView {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {HTMLElement} layer  element over the canvas that holds the handle buttons
   * @param {{ onHandleMove(name: string, world: {x:number,y:number}, phase: 'drag'|'end'): void,
   *           onHandleKey(name: string, key: {dx:number, dy:number, turn:number}): void,
   *           onViewChange?(): void }} events
   */
  constructor(canvas, layer, events) {
    this.canvas = canvas;
    this.layer = layer;
    this.events = events;
    this.ctx = canvas.getContext('2d');
    this.centre = { x: 0, y: 0 };
    this.scale = 120; // px per metre
    this.scene = null;
    this.handles = new Map();
    this.pointers = new Map();
    this.dpr = 1;
    new ResizeObserver(() => requestAnimationFrame(() => this.resize())).observe(canvas);
    this.resize();
    this.bindPanZoom();
  }

  resize() {
    const r = this.canvas.getBoundingClientRect();
    this.dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width * this.dpr));
    const h = Math.max(1, Math.round(r.height * this.dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    // Keep the same part of the world in view when the canvas changes size.
    if (this.width > 0 && this.height > 0 && (r.width !== this.width || r.height !== this.height)) {
      this.scale *= Math.min(r.width / this.width, r.height / this.height);
    }
    this.width = r.width;
    this.height = r.height;
    this.draw();
  }

  toScreen(p) {
    return { x: this.width / 2 + (p.x - this.centre.x) * this.scale, y: this.height / 2 - (p.y - this.centre.y) * this.scale };
  }

  toWorld(s) {
    return { x: this.centre.x + (s.x - this.width / 2) / this.scale, y: this.centre.y - (s.y - this.height / 2) / this.scale };
  }

  /** World position of a heading handle's tip for a pose. */
  headingTip(pose) {
    const d = HEADING_PX / this.scale;
    return { x: pose.x + d * Math.cos(pose.heading), y: pose.y + d * Math.sin(pose.heading) };
  }

  /** Zooms so that the box [min, max] (world) fills the view with a margin. */
  fit(min, max) {
    const w = Math.max(0.5, max.x - min.x), h = Math.max(0.5, max.y - min.y);
    this.centre = { x: (min.x + max.x) / 2, y: (min.y + max.y) / 2 };
    this.scale = Math.max(10, Math.min(2000, 0.85 * Math.min(this.width / w, this.height / h)));
    this.changed();
  }

  zoomAt(screen, factor) {
    const before = this.toWorld(screen);
    this.scale = Math.max(10, Math.min(4000, this.scale * factor));
    const after = this.toWorld(screen);
    this.centre.x += before.x - after.x;
    this.centre.y += before.y - after.y;
    this.changed();
  }

  changed() {
    this.draw();
    this.events.onViewChange?.();
  }

  bindPanZoom() {
    const c = this.canvas;
    c.addEventListener('wheel', (ev) => {
      ev.preventDefault();
      const r = c.getBoundingClientRect();
      this.zoomAt({ x: ev.clientX - r.left, y: ev.clientY - r.top }, Math.exp(-ev.deltaY * 0.0015));
    }, { passive: false });
    c.addEventListener('pointerdown', (ev) => {
      c.setPointerCapture(ev.pointerId);
      this.pointers.set(ev.pointerId, { x: ev.clientX, y: ev.clientY });
    });
    const end = (ev) => this.pointers.delete(ev.pointerId);
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('pointermove', (ev) => {
      const prev = this.pointers.get(ev.pointerId);
      if (!prev) return;
      const now = { x: ev.clientX, y: ev.clientY };
      if (this.pointers.size === 1) {
        this.centre.x -= (now.x - prev.x) / this.scale;
        this.centre.y += (now.y - prev.y) / this.scale;
        this.pointers.set(ev.pointerId, now);
        this.changed();
      } else if (this.pointers.size === 2) {
        const other = [...this.pointers.entries()].find(([id]) => id !== ev.pointerId)[1];
        const d0 = Math.hypot(prev.x - other.x, prev.y - other.y), d1 = Math.hypot(now.x - other.x, now.y - other.y);
        const r = c.getBoundingClientRect();
        this.pointers.set(ev.pointerId, now);
        if (d0 > 0) this.zoomAt({ x: (now.x + other.x) / 2 - r.left, y: (now.y + other.y) / 2 - r.top }, d1 / d0);
      }
    });
  }

  /**
   * Sets what to draw: { handles, goal, refPath (Float64Array xy), reference (pose at time),
   * circles ({radius, circles:[{x,y}]}), runs ([{ color, x, y, heading, kappa, t }]),
   * robots (poses at time), vias (intermediate goal poses), zones, kappaMax, time }.
   */
  setScene(scene) {
    this.scene = scene;
    this.syncHandles(scene.handles ?? []);
    this.draw();
  }

  syncHandles(list) {
    const seen = new Set();
    for (const h of list) {
      seen.add(h.name);
      let el = this.handles.get(h.name);
      if (!el) {
        el = document.createElement('button');
        el.type = 'button';
        el.className = `handle ${h.kind}`;
        el.dataset.handle = h.name;
        this.bindHandle(el);
        this.layer.append(el);
        this.handles.set(h.name, el);
      }
      el.setAttribute('aria-label', h.label);
      el.title = h.label;
      el.style.setProperty('--c', h.color);
      el._pose = h;
    }
    for (const [name, el] of this.handles) {
      if (!seen.has(name)) {
        el.remove();
        this.handles.delete(name);
      }
    }
    this.placeHandles();
  }

  placeHandles() {
    for (const el of this.handles.values()) {
      const h = el._pose;
      const at = h.kind === 'heading' ? this.headingTip(h) : h;
      const s = this.toScreen(at);
      const inside = s.x >= -20 && s.y >= -20 && s.x <= this.width + 20 && s.y <= this.height + 20;
      el.style.transform = `translate(${s.x}px, ${s.y}px)`;
      el.classList.toggle('offscreen', !inside);
    }
  }

  bindHandle(el) {
    let dragging = false;
    const world = (ev) => {
      const r = this.canvas.getBoundingClientRect();
      return this.toWorld({ x: ev.clientX - r.left, y: ev.clientY - r.top });
    };
    el.addEventListener('pointerdown', (ev) => {
      ev.preventDefault();
      ev.stopPropagation();
      el.setPointerCapture(ev.pointerId);
      el.focus();
      dragging = true;
      el.classList.add('dragging');
    });
    el.addEventListener('pointermove', (ev) => {
      if (dragging) this.events.onHandleMove(el.dataset.handle, world(ev), 'drag');
    });
    const stop = (ev) => {
      if (!dragging) return;
      dragging = false;
      el.classList.remove('dragging');
      this.events.onHandleMove(el.dataset.handle, world(ev), 'end');
    };
    el.addEventListener('pointerup', stop);
    el.addEventListener('pointercancel', stop);
    el.addEventListener('keydown', (ev) => {
      const step = ev.shiftKey ? 5 : 1;
      const keys = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
      const k = keys[ev.key];
      if (!k) return;
      ev.preventDefault();
      const turn = el._pose.kind === 'heading' ? (ev.key === 'ArrowLeft' || ev.key === 'ArrowUp' ? 1 : -1) * step : 0;
      this.events.onHandleKey(el.dataset.handle, { dx: k[0] * step, dy: k[1] * step, turn });
    });
  }

  draw() {
    const ctx = this.ctx;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.clearRect(0, 0, this.width, this.height);
    ctx.fillStyle = '#fbfbfd';
    ctx.fillRect(0, 0, this.width, this.height);
    const s = this.scene;
    // What the canvas shows now, for tests that wait for a rendered state (tests/e2e).
    this.canvas.dataset.renderedSize = `${this.width}x${this.height}`;
    this.canvas.dataset.renderedTime = s ? String(s.time) : '';
    if (s?.basin) this.drawCells(s.basin, BASIN_COLORS, false);
    if (s?.zones) this.drawCells(s.zones, ZONE_COLORS, Boolean(s.basin));
    this.drawGrid();
    if (!s) return;
    if (s.refPath?.length) this.drawPolyline(s.refPath, '#888', 2, [6, 5]);
    if (s.circles && s.showManifold) this.drawCircles(s.circles);
    for (const run of s.runs ?? []) {
      if (run.style) this.drawStyledRun(run, s.time);
      else this.drawRun(run, s.kappaMax, s.time);
    }
    for (const v of s.vias ?? []) this.drawPose(v, '#555', true, 'IG');
    if (s.goal) this.drawPose(s.goal, '#111', false, s.goalLabel ?? 'goal');
    if (s.reference) this.drawRobot(s.reference, 'rgba(60,60,60,0.35)', '#444');
    for (const h of s.handles ?? []) if (h.kind === 'position' && h.start) this.drawStart(h);
    for (const r of s.robots ?? []) this.drawRobot(r, r.hollow ? 'rgba(255,255,255,0.85)' : r.color, r.hollow ? r.color : '#111');
    this.placeHandles();
  }

  drawGrid() {
    const ctx = this.ctx;
    const step = NICE_STEPS.find((d) => d * this.scale >= 48) ?? 100;
    const tl = this.toWorld({ x: 0, y: 0 }), br = this.toWorld({ x: this.width, y: this.height });
    ctx.lineWidth = 1;
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#8a8f98';
    const decimals = (String(step).split('.')[1] ?? '').length;
    for (let x = Math.ceil(tl.x / step) * step; x <= br.x; x += step) {
      const sx = Math.round(this.toScreen({ x, y: 0 }).x) + 0.5;
      ctx.strokeStyle = Math.abs(x) < step / 2 ? '#b9bec7' : '#eceef2';
      ctx.beginPath(); ctx.moveTo(sx, 0); ctx.lineTo(sx, this.height); ctx.stroke();
      ctx.fillText(x.toFixed(decimals), sx + 3, this.height - 4);
    }
    for (let y = Math.ceil(br.y / step) * step; y <= tl.y; y += step) {
      const sy = Math.round(this.toScreen({ x: 0, y }).y) + 0.5;
      ctx.strokeStyle = Math.abs(y) < step / 2 ? '#b9bec7' : '#eceef2';
      ctx.beginPath(); ctx.moveTo(0, sy); ctx.lineTo(this.width, sy); ctx.stroke();
      ctx.fillText(y.toFixed(decimals), 3, sy - 3);
    }
    // Scale bar.
    const px = step * this.scale, x0 = 14, y0 = 18;
    ctx.strokeStyle = '#333'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x0 + px, y0); ctx.moveTo(x0, y0 - 4); ctx.lineTo(x0, y0 + 4); ctx.moveTo(x0 + px, y0 - 4); ctx.lineTo(x0 + px, y0 + 4); ctx.stroke();
    ctx.fillStyle = '#333';
    ctx.fillText(`${step} m`, x0 + px + 6, y0 + 4);
  }

  /** Grid cells coloured by code; `outline` strokes them instead (zones over a basin map). */
  drawCells(z, colors, outline) {
    const ctx = this.ctx;
    const w = z.step * this.scale;
    ctx.save();
    ctx.lineWidth = 1.5;
    for (let j = 0; j < z.ny; j++) {
      for (let i = 0; i < z.nx; i++) {
        const v = z.data[j * z.nx + i];
        if (!v) continue;
        const c = this.toScreen({ x: z.x0 + i * z.step, y: z.y0 + j * z.step });
        if (outline) {
          ctx.strokeStyle = colors[v].replace(/[\d.]+\)$/, '0.8)');
          ctx.strokeRect(c.x - w / 2 + 2, c.y - w / 2 + 2, w - 4, w - 4);
        } else {
          ctx.fillStyle = colors[v];
          ctx.fillRect(c.x - w / 2, c.y - w / 2, w + 0.5, w + 0.5);
        }
      }
    }
    ctx.restore();
  }

  /** A compared controller's path in its own colour and dash, faded after `time`. */
  drawStyledRun(run, time) {
    const ctx = this.ctx;
    const { x, y, t, style } = run;
    ctx.save();
    ctx.strokeStyle = style.color;
    ctx.lineWidth = 2;
    ctx.setLineDash(style.dash);
    // Samples up to `time` are the past (drawn strong), the rest the prediction (faint).
    let split = 0;
    while (split < t.length - 1 && t[split + 1] <= time) split++;
    for (const [from, to, alpha] of [[0, split, 0.95], [split, x.length - 1, 0.35]]) {
      if (to <= from) continue;
      ctx.globalAlpha = alpha;
      ctx.beginPath();
      for (let k = from; k <= to; k++) {
        const p = this.toScreen({ x: x[k], y: y[k] });
        if (k === from) ctx.moveTo(p.x, p.y); else ctx.lineTo(p.x, p.y);
      }
      ctx.stroke();
    }
    ctx.restore();
  }

  drawPolyline(xy, color, width, dash = []) {
    const ctx = this.ctx;
    ctx.save();
    ctx.strokeStyle = color; ctx.lineWidth = width; ctx.setLineDash(dash);
    ctx.beginPath();
    for (let k = 0; k < xy.length; k += 2) {
      const p = this.toScreen({ x: xy[k], y: xy[k + 1] });
      if (k === 0) ctx.moveTo(p.x, p.y); else ctx.lineTo(p.x, p.y);
    }
    ctx.stroke();
    ctx.restore();
  }

  drawCircles({ radius, circles }) {
    const ctx = this.ctx;
    ctx.save();
    ctx.setLineDash([3, 4]);
    ctx.lineWidth = 1.5;
    ctx.font = '12px system-ui, sans-serif';
    for (const c of circles) {
      const p = this.toScreen(c);
      ctx.strokeStyle = c.circle === 'I' ? '#6b5bd2' : '#c2419a';
      ctx.beginPath(); ctx.arc(p.x, p.y, radius * this.scale, 0, 2 * Math.PI); ctx.stroke();
      ctx.fillStyle = ctx.strokeStyle;
      ctx.fillText(c.circle, p.x - 3, p.y + 4);
    }
    ctx.restore();
  }

  /** A run's path, coloured by |kappa|/kappa_max per segment; the part after `time` faded. */
  drawRun(run, kappaMax, time) {
    const ctx = this.ctx;
    const { x, y, kappa, t } = run;
    const n = x.length;
    // Style of segment k (from sample k-1 to k): colour bin (99 = over the limit) and past/future.
    const style = (k) => {
      const u = Math.abs(kappa[k]) / kappaMax;
      return (u > 1 + 1e-9 ? 99 : Math.round(u * 24)) * 2 + (t[k] > time ? 1 : 0);
    };
    ctx.save();
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    let k = 1;
    while (k < n) {
      const st = style(k);
      const bin = st >> 1;
      ctx.beginPath();
      const p0 = this.toScreen({ x: x[k - 1], y: y[k - 1] });
      ctx.moveTo(p0.x, p0.y);
      while (k < n && style(k) === st) {
        const p = this.toScreen({ x: x[k], y: y[k] });
        ctx.lineTo(p.x, p.y);
        k++;
      }
      ctx.strokeStyle = kappaColor(bin === 99 ? 2 : bin / 24);
      ctx.globalAlpha = st & 1 ? 0.4 : 1;
      ctx.lineWidth = bin === 99 ? 4 : 2.5;
      ctx.stroke();
    }
    ctx.restore();
  }

  drawStart(h) {
    const ctx = this.ctx;
    const p = this.toScreen(h), tip = this.toScreen(this.headingTip(h));
    ctx.save();
    ctx.strokeStyle = h.color; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(p.x, p.y); ctx.lineTo(tip.x, tip.y); ctx.stroke();
    ctx.restore();
  }

  drawPose(pose, color, dashed, label) {
    const ctx = this.ctx;
    const p = this.toScreen(pose), r = 9;
    ctx.save();
    ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 2;
    if (dashed) ctx.setLineDash([3, 3]);
    ctx.beginPath(); ctx.arc(p.x, p.y, r, 0, 2 * Math.PI); ctx.stroke();
    ctx.setLineDash([]);
    const a = -pose.heading;
    ctx.beginPath(); ctx.moveTo(p.x, p.y); ctx.lineTo(p.x + 22 * Math.cos(a), p.y + 22 * Math.sin(a)); ctx.stroke();
    ctx.beginPath(); ctx.arc(p.x, p.y, 2.5, 0, 2 * Math.PI); ctx.fill();
    if (label) {
      ctx.font = '12px system-ui, sans-serif';
      ctx.fillText(label, p.x - 8 - ctx.measureText(label).width, p.y + 18);
    }
    ctx.restore();
  }

  /** A unicycle body: a triangle pointing along the heading, at least 14 px long. */
  drawRobot(pose, fill, stroke) {
    const ctx = this.ctx;
    const p = this.toScreen(pose);
    const L = Math.max(14, 0.14 * this.scale), W = L * 0.62;
    const a = -pose.heading, c = Math.cos(a), s = Math.sin(a);
    const pt = (u, v) => [p.x + u * c - v * s, p.y + u * s + v * c];
    ctx.save();
    ctx.fillStyle = fill; ctx.strokeStyle = stroke; ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(...pt(0.6 * L, 0)); ctx.lineTo(...pt(-0.4 * L, W / 2)); ctx.lineTo(...pt(-0.25 * L, 0)); ctx.lineTo(...pt(-0.4 * L, -W / 2));
    ctx.closePath(); ctx.fill(); ctx.stroke();
    ctx.restore();
  }
}

export { robotColor };
