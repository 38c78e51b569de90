// One element's state: declared in full here, changed only through `update`, and rendered
// by the panels that subscribe to the fields they show.
//
// `update(patch)` replaces fields (never adds one: an unknown field is a bug and throws)
// and remembers which changed; the panels' render functions run once per batch of
// updates, in a microtask (so an event handler's several updates render once), or at once
// when the element's animation frame calls `flush()` before drawing.
//
// A panel of text and numbers subscribes `paced`: while a handle is dragged it renders at
// most every PACE_MS (what changed meanwhile at once, in one render), and at the drag's end
// at once. A drag brings an answer every frame; the world view, the plots and the phase
// portrait follow each one, while numbers changing 60 times a second cannot be read, and
// laying out those panels for every answer took the main thread's time from the pictures.

/** What the world view shows besides the runs when nothing chose otherwise (see `show`). */
export const SHOW = Object.freeze({ manifold: true, zones: false, geometry: false, colors: 'kappa' });

/** The state of one <pathmanifold-lab>, every field with its meaning. */
export function initialState({ embed = false, controls = new Set(), caption = '' } = {}) {
  return {
    // The scenario being edited: plain JSON data as the user, the attribute or a link gave
    // it. It may be invalid; `error` then says why, and `results.doc` is the last valid one.
    doc: null,
    // Which preset `doc` is ('fig5', 'fig6', ...; 'custom' once edited).
    preset: 'custom',
    // The preset `doc` started from, kept through edits ('' when it came from a link that is
    // no preset): its note is shown, and "Reset to preset" loads it.
    base: '',
    // The document the element was opened with from a share link or its `scenario`
    // attribute, for "Reset to link"; null when it was not opened from one.
    linked: null,
    // Valid values far from a wheeled robot's or outside the paper's assumptions, for the
    // document shown (core's warnings): [{ kind, field, message }].
    warnings: [],
    // Counts the edits of `doc`; the simulation answers name the edit they are for.
    edit: 0,
    // The panel field of the newest edit ('limits.v_max'), to name it in messages.
    editField: '',
    // A number field the newest edit emptied, leaving its value to core's default:
    // { edit, field, was } (`was` the value it held), for the notice that says so; else null.
    emptied: null,
    // What the simulation worker computed (results.js): { edit, doc, plan, groups, complete }
    // | null. Its `doc`, the last document that compiled, is what is drawn, and what the share
    // link and the exports carry.
    results: null,
    // Per start, its measured zone (1, 2, 3) once known.
    zones: [],
    // Why an edit was rejected or lost starts: { field, message, kind, text, edit } | null
    // (`text` as the alert shows it, `edit` the edit it is about).
    error: null,
    // A note that is not an error (a scenario capped by the page): text or ''.
    notice: '',
    // A note about one edit alone (an emptied field, the parts of a link's moment left out):
    // { edit, text } | null, shown beside `notice` while that edit is the newest.
    note: null,
    // Playback: the display time (s), playing or not, the speed factor.
    time: 0,
    playing: false,
    speed: 5,
    // The run the plots (and the manifold circles) follow: controller group and start index.
    selected: { group: 0, index: 0 },
    // The world view: centre (m) and px per m; `fit` asks for a fit when results arrive;
    // `moved` once zoomed or panned since the last fit (a share link then carries the view);
    // `box` a world box { cx, cy, w, h } (m) to show whole at the next frame (a link's view),
    // `linked` that box while it is shown as it came (the moment passes it on unchanged).
    view: { cx: 0, cy: 0, scale: 120, fit: true, moved: false, box: null, linked: null },
    // The moment a link asked for (lab/moment.js), applied when the runs of edit `edit`
    // arrive: { edit, text: { t, robot, group, view, show, colors } } | null.
    moment: null,
    // The moment shown, as a link writes it after the scenario ('&t=12.5&robot=3', '' for
    // the default one; lab/moment.js, watchMoment).
    shownMoment: '',
    // What the world view shows besides the runs: the manifold circles, the zone overlay, the
    // geometry of e, θ, α on the selected robot (on for the Fig. 5 and Fig. 6 presets), and
    // what colours the paths: 'kappa' (|κ|/κmax) or 'robot'.
    show: SHOW,
    // The edit whose link's moment set `show` (its `show=`, `colors=`): the preset's own
    // choice of the geometry overlay (panels/maps.js) then gives way to it. -1 when none.
    showGiven: -1,
    // Whether the user (its Show panel) or a link ever chose `show` in this lab: a share link
    // then carries it where it differs from what the lab opens the scenario with
    // (lab/moment.js); where only the lab chose it, only the geometry overlay it turned on
    // for Fig. 5 or 6 travels (an edited Fig. 5 opens as a custom scenario, without it).
    showChosen: false,
    // The overlays the map workers compute (map-pool.js): { key, grid, done, total, running, image } | null.
    zoneMap: null,
    basinMap: null,
    // The compare table's sort column and direction (1 ascending, -1 descending).
    sort: { key: 'robot', dir: 1 },
    // Edit history for undo and redo: documents before the current one, and undone ones
    // (each as its JSON text).
    history: { past: [], future: [] },
    // Layout: canvas and transport only (embed), the panels shown, the caption.
    ui: { embed, controls, caption },
    // The handle being dragged ('robot-0-position', ...), '' when none: paced panels wait.
    dragging: '',
  };
}

/** While a handle is dragged, a paced panel renders at most this often (ms). */
const PACE_MS = 100;

export class Store {
  constructor(state) {
    this.state = Object.freeze(state);
    this.listeners = [];
    this.changed = new Set();
    this.queued = false;
    this.paceTimer = null;
  }

  /** Replaces the fields of `patch`; renders what changed in a microtask. */
  update(patch) {
    const next = { ...this.state };
    for (const [key, value] of Object.entries(patch)) {
      if (!(key in next)) throw new Error(`store: "${key}" is not a field of the lab's state`);
      if (next[key] !== value) {
        next[key] = value;
        this.changed.add(key);
      }
    }
    this.state = Object.freeze(next);
    if (this.changed.size && !this.queued) {
      this.queued = true;
      queueMicrotask(() => this.flush());
    }
  }

  /**
   * Calls `render(state, changed)` whenever one of `keys` changed ('*' for any); a `paced`
   * render waits while a handle is dragged (see the header).
   */
  subscribe(keys, render, { paced = false } = {}) {
    this.listeners.push({ keys: new Set(keys), render, paced, pending: null, last: -Infinity });
  }

  /** True if a paced render last made at `last` (ms) may be made now: no drag, or PACE_MS on. */
  due(last, now = performance.now()) {
    return this.state.dragging === '' || now - last >= PACE_MS;
  }

  /** Renders what changed since the last flush (and paced renders that are due). */
  flush() {
    this.queued = false;
    const changed = this.changed;
    this.changed = new Set();
    const now = performance.now();
    let wait = Infinity;
    for (const l of this.listeners) {
      const hit = changed.size > 0 && (l.keys.has('*') || [...changed].some((k) => l.keys.has(k)));
      if (!l.paced) {
        if (hit) l.render(this.state, changed);
        continue;
      }
      if (hit) l.pending = l.pending ? new Set([...l.pending, ...changed]) : changed;
      if (!l.pending) continue;
      if (!this.due(l.last, now)) {
        wait = Math.min(wait, l.last + PACE_MS - now);
        continue;
      }
      const what = l.pending;
      l.pending = null;
      l.last = now;
      l.render(this.state, what);
    }
    if (wait < Infinity && !this.paceTimer) {
      this.paceTimer = setTimeout(() => {
        this.paceTimer = null;
        this.flush();
      }, wait);
    }
  }
}
