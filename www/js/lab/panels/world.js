// The world view: a metric canvas with pan and zoom, crisp on high-DPI screens, with the
// runs drawn from the element's wasm Playback (paths as Path2D data, robots at the display
// time), the map pictures, and focusable DOM handles over every draggable pose.
//
// It draws in the element's animation frame, once per frame at most, whenever a field it
// shows changed. Overlays are drawn in the order of `OVERLAYS` (the geometry of e, θ, α on
// the selected robot is the last, geometry.js). Each frame's labels keep clear of the handles
// and of each other (labels.js), and the key lists the marks the frame drew (key.js). A
// click (or tap) on the ground selects the robot whose path passes nearest, within a few px.

import { CONTROLLER_STYLES, OVER_LIMIT, SELECTED_BAND, robotColor } from '../../colors.js';
import { handleOf, handles, isPosture } from '../edits.js';
import { GRID_STROKE, dart, grid, pathStyle } from '../drawing.js';
import { IG_GROUP_PX, LabelSprites, Labels, around, igLabel, labelGroups, square } from '../labels.js';
import { RobotPaths } from '../robot-paths.js';
import { shown } from '../format.js';
import { mountGeometry } from './geometry.js';
import { mountKey } from './key.js';

const HEADING_PX = 44; // screen length of a heading handle's arm
const HANDLE_PX = 24; // a handle's hit target (lab.css .handle)
/** An angle (rad) in degrees, in [-180, 180). */
const wrapDeg = (a) => ((((a * 180) / Math.PI + 180) % 360) + 360) % 360 - 180 || 0;
const ARMS = [HEADING_PX, 58, 72, 86, 30, 100]; // heading arms tried where a tip would cover another handle
const UNITS = 1e4; // Playback.paths: path data in 0.1 mm
/** A click within this of a robot's path selects it (px; a finger's tap: TOUCH_CLICK_PX);
 *  a press that moves over CLICK_MOVE_PX is a pan, not a click. */
const CLICK_PX = 8;
const TOUCH_CLICK_PX = 18;
const CLICK_MOVE_PX = 4;
const REFERENCE_KEY = 65535;
/** Manifold circles smaller than this radius on screen (px) are labelled "I", "II" alone (no "(at IG)"). */
const LONG_CIRCLE_LABEL_PX = 40;
/** The panels that show which run is selected (its card, its row, its plots, its curve, its law). */
const SELECTING_PANELS = ['summaries', 'compare', 'plots', 'phase', 'explain'];
/**
 * How close (m) a path's next point may be to the last one drawn and still be left out: about
 * a third of a CSS pixel at `scale` (px/m), in powers of two, so that a zoom changes it only once
 * in a factor of two. (A Fig. 5 frame's 15 000 samples become a few thousand points: stroking
 * them in software was the largest part of a frame.)
 */
const pathTolerance = (scale) => 2 ** Math.floor(Math.log2(0.35 / scale));
const KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

export function mountWorld(lab) {
  const { root, store } = lab;
  const canvas = root.querySelector('canvas[data-testid="world"]');
  const layer = root.querySelector('.handles');
  const ctx = canvas.getContext('2d');
  const decoder = new TextDecoder();
  const els = new Map(); // handle name -> button
  const said = root.querySelector('[data-testid="handle-said"]');
  const keyEl = root.querySelector('[data-testid="key"]');
  // The readout of the geometry values over the view's top left (hidden when off), and
  // where it ends (px from the view's top; 0 when hidden).
  const readout = root.querySelector('[data-testid="geometry-values"]');
  const readoutBottom = () => (readout.hidden ? 0 : readout.offsetTop + readout.offsetHeight);
  const drags = new Map(); // button -> what starts its drag (bindHandle)
  const cancels = new Map(); // button -> what takes its drag back, if one is on
  const pointers = new Map();
  let size = { w: 0, h: 0, dpr: 1 };
  let dirty = true;
  let paths = { key: '', list: [] };
  let band = { key: '', path: null }; // the selected run's whole path (drawPaths)
  let list = [];
  const geometry = mountGeometry(lab);
  const key = mountKey(lab);
  let robotPaths = null; // RobotPaths while the paths are coloured by robot
  let drawn = new Set(); // the kinds of mark this frame drew, for the key
  let labels = null; // this frame's label placement
  const sprites = new LabelSprites(); // the labels' images, kept across frames
  const back = new OffscreenCanvas(1, 1); // the background, see paintBackground
  const bctx = back.getContext('2d');
  let backOf = null; // what `back` shows

  const view = () => store.state.view;
  const toScreen = (p) => {
    const v = view();
    return { x: size.w / 2 + (p.x - v.cx) * v.scale, y: size.h / 2 - (p.y - v.cy) * v.scale };
  };
  const toWorld = (s) => {
    const v = view();
    return { x: v.cx + (s.x - size.w / 2) / v.scale, y: v.cy - (s.y - size.h / 2) / v.scale };
  };
  const arms = new Map(); // handle owner -> its heading arm (px), lengthened where tips would collide
  let armsKey = '';
  let handlesVersion = 0; // counts syncHandles, for the arms' cache
  /** Where a heading handle's tip is in the world, its arm drawn at `scale` px/m. */
  const tip = (pose, scale = view().scale) => {
    const d = (arms.get(pose.owner) ?? HEADING_PX) / scale;
    return { x: pose.x + d * Math.cos(pose.heading), y: pose.y + d * Math.sin(pose.heading) };
  };
  const setView = (v) => store.update({ view: { ...view(), ...v } });
  /** Where handle pose `h` is drawn on screen (a heading's at its arm's tip). */
  const screenOf = (h) => toScreen(h.kind === 'heading' ? tip(h) : h);

  function zoomAt(screen, factor) {
    const before = toWorld(screen);
    const scale = Math.max(10, Math.min(4000, view().scale * factor));
    const v = { ...view(), scale };
    const after = { x: v.cx + (screen.x - size.w / 2) / scale, y: v.cy - (screen.y - size.h / 2) / scale };
    setView({ scale, cx: v.cx + before.x - after.x, cy: v.cy + before.y - after.y, moved: true, linked: null });
  }

  /** Fits the runs (and the reference path, the intermediate goals, the handles, and the
   *  manifold circles at the selected run's reference at t = 0 and now) in view with a
   *  margin, at a scale of at most `most` px/m. */
  function fit(most = Infinity) {
    const v = fitted(true, most);
    if (v) setView({ ...v, fit: false, moved: false, linked: null });
  }

  /** The view { cx, cy, scale } that fits the scene (see fit), clear of the open key when
   *  `clearOfKey` (a figure, whose key is a band under it, is not), at most `most` px/m;
   *  null before there are runs. */
  function fitted(clearOfKey, most = Infinity) {
    const e = lab.playback?.extent();
    if (!e || !(e[3] >= e[1])) return null;
    let [x0, y0, x1, y1] = [e[1] - 0.2, e[2] - 0.2, e[3] + 0.2, e[4] + 0.2];
    const { selected, time, show } = store.state;
    for (const t of show.manifold ? [0, time] : []) {
      const s = lab.playback.sample(selected.group, selected.index, t);
      const n = lab.series.length;
      for (let k = 0; s.length > n && k < 2; k++) {
        const [r, cx, cy] = [s[n], s[n + 1 + 2 * k], s[n + 2 + 2 * k]];
        [x0, y0, x1, y1] = [Math.min(x0, cx - r - 0.1), Math.min(y0, cy - r - 0.1), Math.max(x1, cx + r + 0.1), Math.max(y1, cy + r + 0.1)];
      }
    }
    // Clear of the scale bar and the geometry values at the top, and of the key: beside it
    // or above it, whichever leaves the larger picture.
    const kw = clearOfKey && !keyEl.hidden && keyEl.open ? keyEl.offsetWidth + 16 : 0;
    const kh = kw ? keyEl.offsetHeight + 26 : 0;
    // (The readout of the geometry values, over the view's top left, grows to three lines on
    // a phone: the scene keeps below it too; a figure has no readout.)
    // (See draw: a fit again once it grew.)
    const top = Math.max(48, clearOfKey ? readoutBottom() + 4 : 0), bottom = 20;
    const areas = [{ w: size.w - kw, h: size.h - top - bottom }, { w: size.w, h: size.h - top - Math.max(bottom, kh) }];
    // The handles too, whose heading arms reach a length in px from their starts (a small
    // view cut the tips off at its edge): at the scale of the fit, found in a few rounds.
    const boxAt = (scale) => {
      let b = [x0, y0, x1, y1];
      const r = HANDLE_PX / 2 / scale;
      for (const el of els.values()) {
        const { x, y } = el.pose.kind === 'heading' ? tip(el.pose, scale) : el.pose;
        b = [Math.min(b[0], x - r), Math.min(b[1], y - r), Math.max(b[2], x + r), Math.max(b[3], y + r)];
      }
      return b;
    };
    let box = [x0, y0, x1, y1], beside = true, scale = 0;
    for (let round = 0; round < 3; round++) {
      const w = Math.max(0.5, box[2] - box[0]), h = Math.max(0.5, box[3] - box[1]);
      const [a, b] = areas.map((area) => 0.92 * Math.min(area.w / w, area.h / h));
      beside = a >= b;
      scale = Math.max(10, Math.min(2000, most, beside ? a : b));
      box = boxAt(scale);
    }
    const best = areas[beside ? 0 : 1];
    // The box goes as near the canvas's middle as the key leaves room for: beside the key,
    // the box of a scene that fills the height (Fig. 5's fan) slides from the middle of the
    // area left of it up to the key's edge; above it, a wide one down to its top.
    const bw = (box[2] - box[0]) * scale, bh = (box[3] - box[1]) * scale, middle = (size.h - top - bottom) / 2;
    const sx = beside ? Math.max(best.w / 2, Math.min(size.w / 2, best.w - bw / 2)) : size.w / 2;
    const sy = top + (beside ? best.h / 2 : Math.max(best.h / 2, Math.min(middle, best.h - bh / 2)));
    return { cx: (box[0] + box[2]) / 2 - (sx - size.w / 2) / scale, cy: (box[1] + box[3]) / 2 + (sy - size.h / 2) / scale, scale };
  }

  /** Shows the world box `b` ({ cx, cy, w, h }, m: a link's view) whole, centred; the
   *  moment shown keeps that box (`linked`) until the view is zoomed, panned or fitted, so
   *  that a window of another shape does not pass on a larger one. */
  function showBox(b) {
    const scale = Math.max(10, Math.min(4000, Math.min(size.w / b.w, size.h / b.h)));
    setView({ cx: b.cx, cy: b.cy, scale, fit: false, moved: true, box: null, linked: b });
  }

  /** The world box in view ({ cx, cy, w, h }, m; a link's own while it is shown as it came),
   *  or null before the canvas has a size. */
  const box = () => view().linked ?? (size.w > 0 ? { cx: view().cx, cy: view().cy, w: size.w / view().scale, h: size.h / view().scale } : null);

  let resizes = 0; // counts the canvas's changes of size (a drag reads its place again)
  function resize() {
    resizes += 1;
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    // Keep the same part of the world in view when the canvas changes size; a view the
    // user did not zoom or pan is fitted to the scene again (full screen, a phone turned).
    if (size.w > 0 && size.h > 0 && (r.width !== size.w || r.height !== size.h) && r.width > 0 && r.height > 0) {
      const k = Math.min(r.width / size.w, r.height / size.h);
      size = { w: r.width, h: r.height, dpr };
      setView(view().moved ? { scale: view().scale * k } : { scale: view().scale * k, fit: true });
    } else size = { w: r.width, h: r.height, dpr };
    invalidate();
  }

  function invalidate() {
    dirty = true;
    lab.requestFrame();
  }

  // ---------- pan and zoom ----------
  canvas.addEventListener('wheel', (ev) => {
    if (lab.gestures && !lab.gestures.zooms(ev)) return; // embedded: a plain wheel scrolls the host page (lab/gesture-gate.js)
    ev.preventDefault();
    const r = canvas.getBoundingClientRect();
    zoomAt({ x: ev.clientX - r.left, y: ev.clientY - r.top }, Math.exp(-ev.deltaY * 0.0015));
  }, { passive: false });
  // A press on the ground that does not move (a click or a tap) selects the robot whose
  // path passes within CLICK_PX of it (core's playback measures the paths), as a click
  // of its card does; a press that pans selects nothing.
  let press = null; // { id, x, y, moved }
  canvas.addEventListener('pointerdown', (ev) => {
    canvas.setPointerCapture(ev.pointerId);
    pointers.set(ev.pointerId, { x: ev.clientX, y: ev.clientY });
    press = pointers.size === 1 ? { id: ev.pointerId, x: ev.clientX, y: ev.clientY, moved: false } : null;
  });
  const end = (ev) => pointers.delete(ev.pointerId);
  canvas.addEventListener('pointerup', (ev) => {
    // (A mouse's main button only: a right click is no selection.)
    const tap = press?.id === ev.pointerId && !press.moved && pointers.size === 1 && ev.button === 0;
    press = null;
    end(ev);
    const { results, selected } = lab.store.state;
    if (!tap || !results || !lab.playback) return;
    const r = canvas.getBoundingClientRect();
    const w = toWorld({ x: ev.clientX - r.left, y: ev.clientY - r.top });
    const within = (ev.pointerType === 'touch' ? TOUCH_CLICK_PX : CLICK_PX) / view().scale;
    // (Any law's path in compare mode: each is drawn.)
    const [group, index] = lab.playback.nearest(w.x, w.y, within);
    if (group !== undefined && (group !== selected.group || index !== selected.index)) lab.select(group, index);
  });
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('pointermove', (ev) => {
    const prev = pointers.get(ev.pointerId);
    if (!prev) return;
    const now = { x: ev.clientX, y: ev.clientY };
    pointers.set(ev.pointerId, now);
    if (press && (press.id !== ev.pointerId || Math.hypot(now.x - press.x, now.y - press.y) > CLICK_MOVE_PX)) press.moved = true;
    if (pointers.size === 1) {
      // Embedded or in one column, one finger pans the view only once a tap gave it the gestures (gesture-gate.js).
      if (ev.pointerType === 'touch' && lab.gestures && !lab.gestures.touchPans()) return;
      setView({ cx: view().cx - (now.x - prev.x) / view().scale, cy: view().cy + (now.y - prev.y) / view().scale, moved: true, linked: null });
    } else if (pointers.size === 2) {
      const other = [...pointers.entries()].find(([id]) => id !== ev.pointerId)[1];
      const d0 = Math.hypot(prev.x - other.x, prev.y - other.y), d1 = Math.hypot(now.x - other.x, now.y - other.y);
      const r = canvas.getBoundingClientRect();
      if (d0 > 0) zoomAt({ x: (now.x + other.x) / 2 - r.left, y: (now.y + other.y) / 2 - r.top }, d1 / d0);
    }
  });
  root.querySelector('[data-testid="fit"]').addEventListener('click', () => fit());
  root.querySelector('[data-testid="zoom-in"]').addEventListener('click', () => zoomAt({ x: size.w / 2, y: size.h / 2 }, 1.25));
  root.querySelector('[data-testid="zoom-out"]').addEventListener('click', () => zoomAt({ x: size.w / 2, y: size.h / 2 }, 0.8));
  new ResizeObserver(() => resize()).observe(canvas);

  // Full screen (the corners button), for a lecture hall: the view, the play controls and
  // what follows them (the browser's Esc leaves it). Off where the page may not (an iframe
  // without allow="fullscreen").
  const stage = root.querySelector('.stage');
  const full = root.querySelector('[data-testid="fullscreen"]');
  full.hidden = !document.fullscreenEnabled;
  full.addEventListener('click', () => {
    // (Refused, or already left: the page stays as it is.)
    if (root.fullscreenElement === stage) document.exitFullscreen().catch(() => {});
    else stage.requestFullscreen().catch(() => {});
  });
  // Full screen, the view is the screen's height less what lies above it and under it down
  // to the last note (the play controls, a message, the κ and duration notes): a note cut by
  // the screen's edge went unread. What follows the notes scrolls. (Embedded, the view is the
  // flex column's rest, and the messages lie over it.)
  const wrap = root.querySelector('.world-wrap');
  const isShown = (el) => el.getClientRects().length > 0;
  // (Not the phone's "Go to" links between them: the notes are what must not be cut.)
  const underView = ['.transport', '[data-testid="alert"]', '[data-testid="notice"]', '[data-testid="kappa-note"]', '[data-testid="duration-note"]']
    .map((sel) => stage.querySelector(sel));
  const fitFullScreen = () => {
    if (root.fullscreenElement !== stage || lab.hasAttribute('embed')) {
      wrap.style.removeProperty('height');
      return;
    }
    const last = underView.filter(isShown).at(-1) ?? wrap;
    const top = stage.getBoundingClientRect().top - stage.scrollTop;
    const below = parseFloat(getComputedStyle(last).marginBottom) + parseFloat(getComputedStyle(stage).paddingBottom);
    const others = last.getBoundingClientRect().bottom + below - top - wrap.offsetHeight;
    const h = `${Math.max(240, Math.floor(innerHeight - others))}px`;
    if (wrap.style.height !== h) wrap.style.height = h;
  };
  const notesSized = new ResizeObserver(() => fitFullScreen());
  stage.addEventListener('fullscreenchange', () => {
    // A drag on then is taken back: in full screen the browser keeps Esc for leaving it, so
    // Esc meant for the drag ends full screen instead, and the view changes under it.
    for (const c of cancels.values()) c();
    const on = root.fullscreenElement === stage;
    full.setAttribute('aria-pressed', String(on));
    full.title = on ? 'Leave full screen (Esc)' : 'Full screen (Esc leaves it)';
    // (A note shown, hidden or wrapped anew while full screen sizes the view again.)
    if (on) for (const el of [stage, ...underView]) notesSized.observe(el);
    else notesSized.disconnect();
    fitFullScreen();
  });

  // ---------- handles ----------
  function bindHandle(el) {
    let dragging = false;
    // The canvas's place on screen, taken when a drag starts and again after the canvas
    // changed size (asking for it at every move would make the browser lay the page out
    // again each time).
    let rect = null, rectOf = -1;
    let last = null; // the drag's last point (world, m); null before its first move
    const world = (ev) => {
      if (rectOf !== resizes) [rect, rectOf] = [canvas.getBoundingClientRect(), resizes];
      return toWorld({ x: ev.clientX - rect.left, y: ev.clientY - rect.top });
    };
    // A drag taken back (Escape, the page leaving full screen): the document before it.
    const cancel = () => {
      if (!dragging) return;
      dragging = false;
      el.classList.remove('dragging');
      lab.dragHandle(el.dataset.handle, null, 'cancel');
    };
    cancels.set(el, cancel);
    drags.set(el, (ev) => {
      rectOf = -1;
      el.setPointerCapture(ev.pointerId);
      el.focus();
      dragging = true;
      last = null;
      el.classList.add('dragging');
      lab.dragHandle(el.dataset.handle, null, 'start');
    });
    // Where handles overlap (starts close together in a small view), the one whose centre is
    // nearest the pointer is taken, not the one on top.
    el.addEventListener('pointerdown', (ev) => {
      ev.preventDefault();
      ev.stopPropagation();
      drags.get(nearestHandle(ev, el))(ev);
    });
    el.addEventListener('pointermove', (ev) => {
      if (!dragging) return;
      last = world(ev);
      lab.dragHandle(el.dataset.handle, last, 'move');
    });
    // A drag the browser took for a scroll of the page (pointercancel: embedded on a phone, a
    // swipe that starts on a handle) is undone; one that lost its capture otherwise ends where
    // its last move left it.
    const stop = (ev) => {
      if (!dragging) return;
      if (ev.type === 'pointercancel') return cancel();
      dragging = false;
      el.classList.remove('dragging');
      lab.dragHandle(el.dataset.handle, ev.type === 'pointerup' ? world(ev) : last, 'end');
    };
    el.addEventListener('pointerup', stop);
    el.addEventListener('pointercancel', stop);
    el.addEventListener('lostpointercapture', stop); // the capture lost any other way
    el.addEventListener('keydown', (ev) => {
      // Escape during a drag takes it back, as a cancelled touch.
      if (ev.key === 'Escape' && dragging) {
        ev.preventDefault();
        cancel();
        return;
      }
      const k = KEYS[ev.key];
      if (!k) return;
      ev.preventDefault();
      const step = ev.shiftKey ? 5 : 1;
      const turn = el.dataset.kind === 'heading' ? (ev.key === 'ArrowLeft' || ev.key === 'ArrowUp' ? 1 : -1) * step : 0;
      lab.keyHandle(el.dataset.handle, { dx: k[0] * step, dy: k[1] * step, turn }, ev.repeat);
    });
  }

  /** The handle whose centre is nearest the pointer of `ev`, of those under it; `el` (the one
   *  the browser gave the event to) where none is nearer. */
  function nearestHandle(ev, el) {
    const r = canvas.getBoundingClientRect();
    const at = { x: ev.clientX - r.left, y: ev.clientY - r.top };
    const far = (h) => {
      const s = screenOf(h.pose);
      return Math.hypot(s.x - at.x, s.y - at.y);
    };
    let best = el, d = far(el);
    for (const h of els.values()) {
      const dh = far(h);
      if (h !== el && dh < d - 1 && dh <= HANDLE_PX / 2 && !h.classList.contains('offscreen')) [best, d] = [h, dh];
    }
    return best;
  }

  function syncHandles(state) {
    handlesVersion += 1;
    list = handles(state.doc, state.results?.plan);
    const refusedHandle = handleOf(state.error?.field);
    const seen = new Set();
    for (const h of list) {
      seen.add(h.name);
      let el = els.get(h.name);
      if (!el) {
        el = document.createElement('button');
        el.type = 'button';
        el.className = `handle ${h.kind}`;
        el.dataset.handle = h.name;
        el.dataset.kind = h.kind;
        bindHandle(el);
        layer.append(el);
        els.set(h.name, el);
      }
      const who = typeof h.owner === 'number' ? `Robot ${h.owner} start` : h.owner === 'goal' ? 'Goal' : h.name.startsWith('path-') ? `Path point ${h.name.slice(5)}` : 'Path start';
      // Its value too, for a screen reader after each arrow key (and the tooltip).
      const value = h.kind === 'heading' ? `${shown(wrapDeg(h.heading), 0)}°` : `x ${shown(h.x, 2)} m, y ${shown(h.y, 2)} m`;
      const label = `${h.name.startsWith('path-') ? who : `${who} ${h.kind}`}: ${value}`;
      if (el.getAttribute('aria-label') !== label) {
        el.setAttribute('aria-label', label);
        el.title = label;
        // A focused handle moved by its keys says where it is now (a changed name alone is
        // not read out); a drag, at 60 answers a second, says nothing.
        if (root.activeElement === el && !state.dragging) said.textContent = label;
      }
      const color = typeof h.owner === 'number' ? robotColor(h.owner) : h.owner === 'goal' ? '#111' : '#555';
      if (el.color !== color) {
        el.color = color;
        el.style.setProperty('--c', color);
      }
      el.pose = h;
      const chosen = h.owner === state.selected.index;
      if (el.classList.contains('selected') !== chosen) el.classList.toggle('selected', chosen);
      // A handle dropped where the document was refused (a waypoint too close to the next)
      // stays there, marked, while the picture shows the last scenario that ran; so is the
      // one the error names, where that is another (a short segment names its far end).
      const refused = state.error?.edit === state.edit && (h.name === refusedHandle || h.name === state.editField);
      if (el.classList.contains('invalid') !== refused) {
        el.classList.toggle('invalid', refused);
        if (refused) el.setAttribute('aria-invalid', 'true');
        else el.removeAttribute('aria-invalid');
      }
    }
    for (const [name, el] of els) {
      if (!seen.has(name)) {
        // A handle removed while it is dragged (an undo, a new scenario) ends the drag.
        if (state.dragging === name) store.update({ dragging: '' });
        el.remove();
        els.delete(name);
        drags.delete(el);
        cancels.delete(el);
      }
    }
  }

  // The open key's box in the view (CSS px), measured when the key or the view changes size
  // (a ResizeObserver each), not in every frame.
  const boxOf = (el) => ({ x0: el.offsetLeft, y0: el.offsetTop, x1: el.offsetLeft + el.offsetWidth, y1: el.offsetTop + el.offsetHeight });
  let keyBox = null;
  const measureKey = () => {
    keyBox = keyEl.hidden || !keyEl.open ? null : boxOf(keyEl);
    invalidate();
  };
  new ResizeObserver(measureKey).observe(keyEl);
  new ResizeObserver(measureKey).observe(canvas);
  // The geometry readout's box, as the key's (it grows to three lines on a phone): the
  // canvas's labels keep clear of it (a review found the α label under it).
  let readoutBox = null;
  new ResizeObserver(() => {
    readoutBox = readout.hidden ? null : boxOf(readout);
    invalidate();
  }).observe(readout);

  // Whether a handle was under the open key in the last frame, and the key's box and the
  // view then.
  let covering = { covered: false, box: null, view: null };
  function placeHandles() {
    let covered = false;
    for (const el of els.values()) {
      const h = el.pose;
      const s = screenOf(h);
      const transform = `translate(${s.x}px, ${s.y}px)`;
      if (el.style.transform !== transform) el.style.transform = transform;
      const off = !(s.x >= -20 && s.y >= -20 && s.x <= size.w + 20 && s.y <= size.h + 20);
      if (el.classList.contains('offscreen') !== off) el.classList.toggle('offscreen', off);
      covered ||= Boolean(keyBox) && s.x > keyBox.x0 - 12 && s.x < keyBox.x1 + 12 && s.y > keyBox.y0 - 12 && s.y < keyBox.y1 + 12;
    }
    // A handle that moves under the open key in the world (an edit: the goal dragged, every
    // robot with it, once their runs place them) folds the key out of its way; a key opened
    // over handles (on a phone), or a view panned or zoomed so that they pass under it, leaves
    // it open, on top.
    const v = view();
    if (covered && !covering.covered && covering.box === keyBox && covering.view === v) keyEl.open = false;
    covering = { covered, box: keyBox, view: v };
  }

  // ---------- drawing ----------
  function drawGrid(ctx) {
    const g = grid(view(), size.w, size.h); // drawing.js, as the figure's
    ctx.lineWidth = 1;
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#8a8f98';
    // Lines first, then the labels on a light backing, so that no line strikes through a
    // label (a minus sign under a grid line reads as nothing).
    const labels = [];
    for (const l of g.xs) {
      ctx.strokeStyle = l.axis ? GRID_STROKE.axis : GRID_STROKE.line;
      ctx.beginPath(); ctx.moveTo(l.at, 0); ctx.lineTo(l.at, size.h); ctx.stroke();
      if (l.labelled) labels.push([l.label, l.at + 3, size.h - 4]);
    }
    for (const l of g.ys) {
      ctx.strokeStyle = l.axis ? GRID_STROKE.axis : GRID_STROKE.line;
      ctx.beginPath(); ctx.moveTo(0, l.at); ctx.lineTo(size.w, l.at); ctx.stroke();
      if (l.labelled) labels.push([l.label, 3, l.at - 3]);
    }
    for (const [text, lx, ly] of labels) {
      const w = ctx.measureText(text).width;
      if (lx + w > size.w - 2) continue;
      ctx.fillStyle = 'rgba(255, 255, 255, 0.8)';
      ctx.fillRect(lx - 1, ly - 10, w + 2, 12);
      ctx.fillStyle = '#8a8f98';
      ctx.fillText(text, lx, ly);
    }
    const px = g.bar, x0 = 14, y0 = 18;
    ctx.strokeStyle = '#333'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x0 + px, y0); ctx.moveTo(x0, y0 - 4); ctx.lineTo(x0, y0 + 4); ctx.moveTo(x0 + px, y0 - 4); ctx.lineTo(x0 + px, y0 + 4); ctx.stroke();
    ctx.fillStyle = '#333';
    ctx.fillText(`${g.step} m`, x0 + px + 6, y0 + 4);
  }

  /**
   * The background (the fill, the maps, the grid) changes with the view, the canvas's size
   * and the maps only: it is painted into `back` when one of them changes, and copied in
   * every frame. (An OffscreenCanvas: its text needs no style of the page's, whereas setting
   * the font of the page's canvas brought the page's style and layout up to date, a forced
   * layout in every frame of a drag.)
   */
  function paintBackground(state) {
    const zones = state.show.zones && isPosture(state.results?.plan) ? state.zoneMap : null;
    const of = { view: state.view, w: size.w, h: size.h, dpr: size.dpr, pw: canvas.width, ph: canvas.height, basin: state.basinMap, zones };
    if (backOf && Object.keys(of).every((k) => of[k] === backOf[k])) return;
    backOf = of;
    if (back.width !== canvas.width || back.height !== canvas.height) {
      back.width = canvas.width;
      back.height = canvas.height;
    }
    bctx.setTransform(size.dpr, 0, 0, size.dpr, 0, 0);
    bctx.fillStyle = '#fbfbfd';
    bctx.fillRect(0, 0, size.w, size.h);
    // A basin map computed for an earlier scenario stays, faded, until computed again (maps.js).
    if (state.basinMap) {
      bctx.save();
      bctx.globalAlpha = state.basinMap.stale ? 0.35 : 1;
      drawMap(bctx, state.basinMap);
      bctx.restore();
    }
    drawMap(bctx, zones, Boolean(state.basinMap));
    drawGrid(bctx);
  }

  /** A map picture scaled over its grid (cell centres at x0 + i step, y0 + j step); the
   *  hatched one when `hatched` (zones over a basin map). */
  function drawMap(ctx, map, hatched = false) {
    const image = hatched ? map?.hatched : map?.image;
    if (!image) return;
    const { x0, y0, step, nx, ny } = map.grid;
    const a = toScreen({ x: x0 - step / 2, y: y0 + (ny - 0.5) * step });
    const b = toScreen({ x: x0 + (nx - 0.5) * step, y: y0 - step / 2 });
    ctx.save();
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(image, a.x, a.y, b.x - a.x, b.y - a.y);
    ctx.restore();
  }

  /** The runs' paths, as the Playback writes them, styled by key. */
  function drawPaths(state) {
    const tolerance = pathTolerance(view().scale);
    const key = `${state.time}|${lab.tracks}|${tolerance}`;
    if (paths.key !== key) {
      const text = decoder.decode(lab.playback.paths(state.time, tolerance));
      paths = { key, list: text ? text.split('\n').map((line) => {
        const cut = line.indexOf(' ');
        return { key: Number(line.slice(0, cut)), path: new Path2D(line.slice(cut + 1)) };
      }) : [] };
    }
    const v = view();
    const k = (v.scale / UNITS) * size.dpr;
    const groups = state.results?.groups ?? [];
    ctx.save();
    ctx.setTransform(k, 0, 0, -k, size.dpr * (size.w / 2 - v.cx * v.scale), size.dpr * (size.h / 2 + v.cy * v.scale));
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    const px = size.dpr / k; // one CSS pixel in path units
    const byRobot = state.show.colors === 'robot' && state.results;
    if (byRobot) {
      robotPaths ??= new RobotPaths(lab.pm);
      robotPaths.sync(state.results, lab.tracks);
    } else if (robotPaths) {
      robotPaths.clear();
      robotPaths = null;
    }
    if (paths.list.length) drawn.add('paths');
    // The selected run (its card, its row in compare mode's table) over a highlighter band,
    // where there is more than one run to tell it from and a panel that shows the selection
    // (not in an embedded view alone, where nobody chose robot 0).
    const { group, index } = state.selected;
    const runs = groups.reduce((n, g) => n + g.runs.length, 0);
    const selects = SELECTING_PANELS.some((name) => !lab.hidden(name));
    const bandKey = runs > 1 && selects ? `${group}|${index}|${lab.tracks}|${tolerance}` : '';
    if (band.key !== bandKey) {
      const text = bandKey ? decoder.decode(lab.playback.path(group, index, tolerance)) : '';
      band = { key: bandKey, path: text ? new Path2D(text) : null };
    }
    if (band.path) {
      Object.assign(ctx, { strokeStyle: SELECTED_BAND, lineWidth: 10 * px, globalAlpha: 1 });
      ctx.setLineDash([]);
      ctx.stroke(band.path);
      drawn.add('selected');
    }
    for (const { key: style, path } of paths.list) {
      const over = style !== REFERENCE_KEY && ((style & 255) >> 1) === 99;
      if (style !== REFERENCE_KEY && style & 1) drawn.add('future');
      if (over) drawn.add('over');
      if (style !== REFERENCE_KEY && style >> 8 > 0) drawn.add('controllers');
      // By robot: the first controller's paths come from RobotPaths, over-limit stretches on top.
      if (byRobot && style !== REFERENCE_KEY && style >> 8 === 0) continue;
      const st = pathStyle(style, groups); // drawing.js: the figure exports stroke alike
      Object.assign(ctx, { strokeStyle: st.color, lineWidth: st.width * px, globalAlpha: st.alpha });
      ctx.setLineDash(st.dash.map((d) => d * px));
      ctx.stroke(path);
    }
    if (byRobot) {
      robotPaths.draw(ctx, state.time, px, tolerance);
      for (const { key: style, path } of paths.list) {
        if (style === REFERENCE_KEY || style >> 8 !== 0 || ((style & 255) >> 1) !== 99) continue;
        Object.assign(ctx, { strokeStyle: OVER_LIMIT, lineWidth: 4 * px, globalAlpha: style & 1 ? 0.4 : 1 });
        ctx.setLineDash([]);
        ctx.stroke(path);
      }
    }
    ctx.restore();
  }

  function drawCircles(s, suffix = '') {
    const [radius, ix, iy, iix, iiy] = s;
    ctx.save();
    ctx.setLineDash([3, 4]);
    ctx.lineWidth = 1.5;
    const R = radius * view().scale;
    for (const [x, y, color, label] of [[ix, iy, '#6b5bd2', 'I'], [iix, iiy, '#c2419a', 'II']]) {
      const p = toScreen({ x, y });
      ctx.strokeStyle = color;
      ctx.beginPath(); ctx.arc(p.x, p.y, R, 0, 2 * Math.PI); ctx.stroke();
      // At the centre, else just inside or outside the rim, wherever nothing else is.
      const rim = (r) => [[0, -r], [0, r], [-r, 0], [r, 0]];
      labels.place(label + suffix, p.x, p.y, color, { offsets: [[0, 0], ...rim(R * 0.6), ...rim(R + 10), ...around(12)] });
    }
    drawn.add('circles');
    ctx.restore();
  }

  /** A goal pose's mark (a ring and its heading), kept clear of labels; returns its screen point. */
  function drawPose(pose, color, dashed) {
    const p = toScreen(pose);
    ctx.save();
    ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 2;
    if (dashed) ctx.setLineDash([3, 3]);
    ctx.beginPath(); ctx.arc(p.x, p.y, 9, 0, 2 * Math.PI); ctx.stroke();
    ctx.setLineDash([]);
    const a = -pose.heading;
    ctx.beginPath(); ctx.moveTo(p.x, p.y); ctx.lineTo(p.x + 22 * Math.cos(a), p.y + 22 * Math.sin(a)); ctx.stroke();
    ctx.beginPath(); ctx.arc(p.x, p.y, 2.5, 0, 2 * Math.PI); ctx.fill();
    ctx.restore();
    labels.avoid(square(p.x, p.y, 20));
    return p;
  }

  const labelPose = (p, text, color) => labels.place(text, p.x, p.y, color, { offsets: [[-10, 16], [10, 16], [-10, -16], [10, -16], ...around(14), ...around(30)] });

  /** A unicycle body: a dart pointing along the heading, at least 14 px long. */
  function drawRobot(pose, fill, stroke) {
    const [a, b, c, d] = dart(toScreen(pose), pose.heading, view().scale); // drawing.js, as the figure's
    ctx.save();
    ctx.fillStyle = fill; ctx.strokeStyle = stroke; ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(...a); ctx.lineTo(...b); ctx.lineTo(...c); ctx.lineTo(...d);
    ctx.closePath(); ctx.fill(); ctx.stroke();
    ctx.restore();
  }

  function drawRuns(state) {
    const { results, time, selected } = state;
    if (!results || !lab.playback) return;
    drawPaths(state);
    const sel = lab.playback.sample(selected.group, selected.index, time);
    if (state.show.manifold && sel.length) {
      // On a leg towards an intermediate goal the circles are that goal's: the labels say so
      // where the circles are large enough on screen to carry the words (small, as in the
      // Zone 2/3 preset's view, "I (at IG)" crowded the IGs' own label: the key says it).
      const run = results.groups[selected.group]?.runs[selected.index];
      const leg = run?.legs[Math.round(sel[lab.series.indexOf('leg')])];
      const circles = sel.slice(lab.series.length);
      drawCircles(circles, leg?.intermediate && circles[0] * view().scale >= LONG_CIRCLE_LABEL_PX ? ' (at IG)' : '');
      if (leg?.intermediate) drawn.add('circles-at-ig');
    }
    // Every goal's mark is drawn before any label, so that no label lies on one. Intermediate
    // goals closer than IG_GROUP_PX on screen share one label ("3 IGs").
    const marks = lab.playback.marks();
    const igs = [];
    for (let k = 0; k + 2 < marks.length; k += 3) igs.push(drawPose({ x: marks[k], y: marks[k + 1], heading: marks[k + 2] }, '#555', true));
    if (igs.length) drawn.add('ig');
    const anchor = list.find((h) => h.name === 'goal-position');
    if (isPosture(results.plan) && anchor) {
      labelPose(drawPose(anchor, '#111', false), 'goal', '#111');
      drawn.add('goal');
    }
    for (const { p, n } of labelGroups(igs, IG_GROUP_PX)) labelPose(p, igLabel(n), '#555');
    if (!isPosture(results.plan) && sel.length) {
      drawn.add('reference');
      const at = (name) => sel[lab.series.indexOf(name)];
      drawRobot({ x: at('ref_x'), y: at('ref_y'), heading: at('ref_heading') }, 'rgba(60,60,60,0.35)', '#444');
    }
    for (const h of list) {
      if (h.kind !== 'position' || typeof h.owner !== 'number') continue;
      drawn.add('start');
      const p = toScreen(h), q = toScreen(tip(h));
      ctx.save(); ctx.strokeStyle = robotColor(h.owner); ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(p.x, p.y); ctx.lineTo(q.x, q.y); ctx.stroke(); ctx.restore();
    }
    const poses = lab.playback.poses(time);
    const count = results.plan.shown;
    for (let k = 0; k * 3 < poses.length; k++) {
      const pose = { x: poses[3 * k], y: poses[3 * k + 1], heading: poses[3 * k + 2] };
      if (!Number.isFinite(pose.x)) continue;
      drawn.add('robots');
      const g = Math.floor(k / count), i = k % count;
      if (g === 0) drawRobot(pose, robotColor(i), '#111');
      else drawRobot(pose, 'rgba(255,255,255,0.85)', (CONTROLLER_STYLES[results.groups[g]?.controller] ?? CONTROLLER_STYLES.kim_minor).color);
    }
  }

  const OVERLAYS = [
    (state) => {
      paintBackground(state);
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(back, 0, 0);
      ctx.restore();
      if (state.basinMap) drawn.add('basin');
      if (backOf.zones) drawn.add('zones');
    },
    (state) => drawRuns(state),
    (state) => geometry.draw(state, { ctx, toScreen, scale: view().scale, labels }).forEach((m) => drawn.add(m)),
  ];

  /**
   * Each heading handle's arm: the first of ARMS whose tip lies clear of every position
   * handle and of the tips placed before it (the selected robot's first, then the goal's),
   * else the one farthest from them, so that no heading handle hides under another handle.
   */
  function layoutArms(state) {
    // They change with the handles, the view and the selection only, not with the time.
    const v = view();
    const key = `${handlesVersion}|${v.cx}|${v.cy}|${v.scale}|${state.selected.index}|${size.w}x${size.h}`;
    if (key === armsKey) return;
    armsKey = key;
    arms.clear();
    // The handles' centres filed in cells of a handle's size: only neighbours are compared.
    const cells = new Map();
    const cellOf = (q) => `${Math.floor(q.x / HANDLE_PX)} ${Math.floor(q.y / HANDLE_PX)}`;
    const file = (q) => {
      const k = cellOf(q);
      if (!cells.has(k)) cells.set(k, []);
      cells.get(k).push(q);
    };
    for (const el of els.values()) if (el.pose.kind === 'position') file(toScreen(el.pose));
    const room = (q) => {
      let m = Infinity;
      const i0 = Math.floor(q.x / HANDLE_PX), j0 = Math.floor(q.y / HANDLE_PX);
      for (let i = i0 - 1; i <= i0 + 1; i++) {
        for (let j = j0 - 1; j <= j0 + 1; j++) {
          for (const c of cells.get(`${i} ${j}`) ?? []) m = Math.min(m, Math.hypot(c.x - q.x, c.y - q.y));
        }
      }
      return m;
    };
    const heads = [...els.values()].map((el) => el.pose).filter((h) => h.kind === 'heading');
    const rank = (h) => (h.owner === state.selected.index ? 0 : typeof h.owner === 'number' ? 2 : 1);
    heads.sort((a, b) => rank(a) - rank(b));
    for (const h of heads) {
      const p = toScreen(h);
      const at = (arm) => ({ x: p.x + arm * Math.cos(h.heading), y: p.y - arm * Math.sin(h.heading) });
      let arm = HEADING_PX, best = -1;
      for (const a of ARMS) {
        const r = room(at(a));
        if (r >= HANDLE_PX * 0.85) { arm = a; break; }
        if (r > best) { arm = a; best = r; }
      }
      arms.set(h.owner, arm);
      file(at(arm));
    }
  }

  /** The boxes the labels keep clear of: every handle on screen, and the key. */
  function keepClear() {
    const boxes = readoutBox ? [readoutBox] : [];
    for (const el of els.values()) {
      const h = el.pose;
      const s = screenOf(h);
      boxes.push(square(s.x, s.y, HANDLE_PX));
    }
    return boxes;
  }

  // The view follows the scene until the user zooms or pans it: an edit that leaves a handle
  // (a start dragged off the canvas or cut by its edge, its heading's tip) or an intermediate goal the runs
  // planned outside the canvas fits it again once its runs are all in and no drag is on,
  // once for that edit. A path that runs past the edge does not (the view would jump at
  // every drop near it), and the view never zooms in by itself.
  let checkedFor = -1;
  function escapes(state) {
    const { results, view: v } = state;
    if (v.moved || v.linked || state.dragging || !results?.complete || results.edit !== state.edit || checkedFor === results.edit || !(size.w > 0)) return false;
    checkedFor = results.edit;
    // (Out: a handle cut by the canvas's edge too, its centre within half a handle of it.)
    const m = HANDLE_PX / 2;
    const out = (s) => !(s.x >= m && s.y >= m && s.x <= size.w - m && s.y <= size.h - m);
    for (const el of els.values()) if (out(screenOf(el.pose))) return true;
    const marks = lab.playback.marks(); // the intermediate goals, [x, y, heading, ...]
    for (let i = 0; i + 2 < marks.length; i += 3) if (out(toScreen({ x: marks[i], y: marks[i + 1] }))) return true;
    return false;
  }

  function draw() {
    if (!dirty) return;
    dirty = false;
    if (store.state.view.box && size.w > 0) showBox(store.state.view.box);
    const state = store.state;
    // A fit asked for by an edit (a preset, a link) waits for that edit's runs, not the last ones shown.
    const fitting = state.view.fit && !state.dragging && state.results?.complete && state.results.edit === state.edit && lab.playback && size.w > 0;
    const readoutBefore = fitting ? readoutBottom() : 0;
    if (fitting) fit();
    else if (escapes(state)) fit(view().scale); // (never zooming in)
    ctx.setTransform(size.dpr, 0, 0, size.dpr, 0, 0);
    drawn = new Set();
    layoutArms(state);
    labels = new Labels(ctx, keepClear(), sprites, size.dpr, size);
    for (const overlay of OVERLAYS) overlay(store.state);
    placeHandles();
    // The key's first showing changes the room a fit has, as a readout of the geometry that
    // grew (a third line) or came: fit again in the next frame.
    if ((key.render(store.state, drawn) || readoutBottom() > readoutBefore) && fitting) setView({ fit: true });
    // What the canvas shows now, for tests that wait for a drawn state (tests/e2e).
    canvas.dataset.renderedSize = `${size.w}x${size.h}`;
    canvas.dataset.renderedTime = state.results ? String(state.time) : '';
    canvas.dataset.renderedEdit = state.results ? String(state.results.edit) : '';
    const placed = JSON.stringify(labels.placed.map((b) => ({ text: b.text, x0: Math.round(b.x0), y0: Math.round(b.y0), x1: Math.round(b.x1), y1: Math.round(b.y1) })));
    if (canvas.dataset.labels !== placed) canvas.dataset.labels = placed;
  }

  store.subscribe(['doc', 'results', 'selected', 'error'], (state) => syncHandles(state));
  // (A drag's end too: the geometry's values, paced during a drag, are shown as they are.)
  store.subscribe(['doc', 'results', 'time', 'selected', 'view', 'show', 'zoneMap', 'basinMap', 'dragging'], invalidate);
  resize();

  return { draw, invalidate, fit, fitted, box, canvas, handle: (name) => els.get(name) };
}
