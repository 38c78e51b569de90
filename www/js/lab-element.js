// <pathmanifold-lab>: the whole lab as one custom element (docs/scenario.md, *The page*).
//
//   <script type="module" src="js/lab-element.js"></script>
//   <pathmanifold-lab scenario='{"starts":[{"x":2,"y":0,"heading":0}]}' caption="…"></pathmanifold-lab>
//
// Attributes: `scenario` (the scenario JSON document, as the CLI reads it), `embed` (the
// canvas and the play controls only), `caption`, `autoplay`, `controls` (the panels shown,
// space-separated: transport explain summaries compare parameters basin show share plots; "all").
// Events (dispatched on the element, not bubbling): `run` when the runs of an edit have all
// arrived (detail: { scenario, summaries, groups, edit }), `error` when an edit is rejected
// or loses starts (detail: { field, message }), `ready` once, after the first runs are drawn,
// `moment` when the moment shown changes (detail: { params }, lab/moment.js).
// JS API: play(), pause(), the `scenario` property (get: the document being edited; set:
// load one), load(scenarioOrJsonText, { label, moment }), undo(), redo(), resetToLink() (the given
// scenario again), exportSVG() and exportPNG({ scale }) (the world view with its key).
//
// Each element is independent: it owns its store (lab/store.js), its simulation worker
// (lab/sim-client.js), its map workers (lab/map-pool.js) and its wasm Playback. The only
// thing elements share is the wasm package, instantiated once (lab/wasm.js). Rendering
// follows from the store: every edit changes `doc`, the simulation's answers change
// `results`, and each panel renders the fields it subscribes to.

import { wasm } from './lab/wasm.js';
import { initialState, Store } from './lab/store.js';
import { TEMPLATE } from './lab/template.js';
import { SimClient } from './lab/sim-client.js';
import { mergeRuns, planMessages, summaries } from './lab/results.js';
import { budgetAdvice, emptiedNotice, inPanelWords } from './lab/fields.js';
import { resolveMoment, watchMoment } from './lab/moment.js';
import { isPosture, keyHandle, moveHandle } from './lab/edits.js';
import { gatedAtStart, install } from './lab/test-hook.js';
import { PRESETS, clone, cutShort, presetNamed } from './scenario.js';
import { mountAlert } from './lab/panels/alert.js';
import { mountWorld } from './lab/panels/world.js';
import { mountTransport } from './lab/panels/transport.js';
import { mountSummaries } from './lab/panels/summaries.js';
import { mountCompare } from './lab/panels/compare.js';
import { mountParams } from './lab/panels/params.js';
import { mountBasin, mountShow } from './lab/panels/maps.js';
import { MapWorkers } from './lab/map-pool.js';
import { mountShare } from './lab/panels/share.js';
import { mountPlots } from './lab/panels/plots.js';
import { mountPhase } from './lab/panels/phase.js';
import { mountExplain } from './lab/panels/explain.js';
import { mountLaw } from './lab/panels/law.js';
import { mountGlossary } from './lab/panels/glossary.js';
import { mountKappaNote } from './lab/panels/kappa-note.js';
import { mountDurationNote } from './lab/panels/duration-note.js';
import { mountWarnings } from './lab/panels/warnings.js';
import { mountFieldMessages } from './lab/panels/field-messages.js';
import { mountHistory } from './lab/panels/history.js';
import { mountDragRule } from './lab/panels/drag-rule.js';
import { mountJump } from './lab/panels/jump.js';
import { mountKeys } from './lab/keys.js';
import { mountEmbedBar } from './lab/panels/embed-bar.js';
import { mountGestureGate } from './lab/gesture-gate.js';
import { controlsMessage, controlsOf, presetOf } from './lab/attributes.js';
import { pngBlob, svgText } from './lab/exports.js';
import { ordinal } from './lab/format.js';

const STYLES = [new URL('../vendor/uPlot.min.css', import.meta.url), new URL('../lab.css', import.meta.url)];
/** Most starts an element simulates (docs/scenario.md, the page's caps). */
export const MAX_ROBOTS = 200;
/** Edits kept for undo, each as its JSON text (about a third of the document's size as
 *  objects; like a share link, it keeps no -0, which runs as 0). */
const HISTORY = 100;
const FALLBACK = 'fig5';

class PathmanifoldLab extends HTMLElement {
  static observedAttributes = ['scenario', 'preset', 'embed', 'caption', 'autoplay', 'controls'];

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    this.styled = Promise.all(STYLES.map((href) => {
      const link = document.createElement('link');
      link.rel = 'stylesheet';
      link.href = href;
      root.append(link);
      return new Promise((ok) => { link.onload = ok; link.onerror = ok; });
    }));
    const t = document.createElement('template');
    t.innerHTML = TEMPLATE;
    root.append(t.content.cloneNode(true));
    this.root = root;
    this.store = new Store(initialState(this.ui()));
    this.maps = {}; // the running MapRuns by kind ('basin', 'zones')
    this.dragBefore = null; // the history and document a handle's drag started from
    this.mapWorkers = new MapWorkers(); // their idle workers, kept for the next map
    this.gated = gatedAtStart();
    this.tracks = 0; // counts changes of the Playback's runs (the world view caches its paths by it)
    this.sent = new Map(); // edit -> its document, for the answers still to come
    this.drawnWarnings = []; // core's warnings about the drawn runs' document (see receive)
    this.raf = 0;
    this.refPath = [];
    // The drawn runs' reference (a wasm `Reference`), null until the first results.
    this.reference = null;
    this.fallbackText = '';
    mountAlert(this); // messages show even if the lab cannot start
    install();
  }

  // ---------- lifecycle ----------

  connectedCallback() {
    this.unkey ??= mountKeys(this);
    this.booting ??= this.boot().catch((e) => {
      // (Until the first runs the view says it is loading; the message says why it will not.)
      this.shadowRoot.querySelector('[data-testid="loading"]').hidden = true;
      this.fail({ field: '', message: `The lab could not start: ${e.message}`, kind: 'internal' });
    });
  }

  disconnectedCallback() {
    // Removed from the page: its workers stop. Put back, it starts again with its scenario.
    this.sim?.terminate();
    this.unkey?.();
    this.unkey = null;
    Object.values(this.maps).forEach((m) => m.cancel());
    this.mapWorkers.clear();
    this.sim = null;
    this.booting = null;
    cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.store.update({ dragging: '' }); // a drag cut short by the removal is over
  }

  attributeChangedCallback(name, old, value) {
    if (old === value) return;
    if (name === 'scenario') {
      if (value !== null && this.sim) this.load(value, { label: 'scenario attribute', origin: true });
      return;
    }
    if (name === 'preset') {
      if (value !== null && this.sim && !this.hasAttribute('scenario')) this.loadPresetAttribute(value);
      return;
    }
    if (name === 'autoplay') {
      if (value !== null && this.store.state.results) this.play();
      return;
    }
    this.store.update({ ui: this.ui() });
    if (name === 'controls') this.checkAttributes();
  }

  /** Says which words of `controls` name no panel (the element then shows the others, or
   *  its default panels when none is left), and that `preset` is ignored beside `scenario`. */
  checkAttributes() {
    if (!this.sim || this.store.state.error) return; // one message at a time: the document's first
    const message = controlsMessage(this);
    if (message) this.fail({ field: 'controls', message });
    else if (this.hasAttribute('preset') && this.hasAttribute('scenario')) {
      this.fail({ field: 'preset', message: 'ignored: the scenario attribute gives the scenario shown' });
    }
  }

  /** Opens preset `name` (the `preset` attribute) as the element's own scenario, or says
   *  that it names none and shows Fig. 5. */
  loadPresetAttribute(value) {
    const { name, message } = presetOf(value, Object.keys(PRESETS));
    // A mistyped `controls` is said too: the alert holds one message, this one.
    const controls = controlsMessage(this);
    if (message) this.fallback(controls ? `${message}. Also, controls: ${controls}` : message);
    else this.load(clone(PRESETS[name]), { label: 'preset attribute', preset: name, origin: true });
  }

  ui() {
    return { embed: this.hasAttribute('embed'), controls: controlsOf(this), caption: this.getAttribute('caption') ?? '' };
  }

  async boot() {
    const [, { pm, module, memory }] = await Promise.all([this.styled, wasm()]);
    this.pm = pm;
    this.module = module;
    this.memory = memory;
    this.series = pm.seriesInfo().map((s) => s.name);
    this.playback ??= new pm.Playback();
    this.sim = new SimClient(module, (m) => this.receive(m), (e, edit) => this.stalled(e, edit));
    if (this.simHeld) this.sim.hold(this.simHeld);
    if (!this.mounted) this.mount();
    this.requestFrame();
    const attr = this.getAttribute('scenario');
    const first = this.pending ?? (attr !== null ? [attr, { label: 'scenario attribute', origin: true }] : null);
    this.pending = null;
    if (first) this.load(...first);
    else if (this.store.state.doc) this.request(this.store.state.doc, this.store.state.edit);
    else if (this.hasAttribute('preset')) this.loadPresetAttribute(this.getAttribute('preset'));
    else this.loadPreset(FALLBACK);
    this.checkAttributes();
  }

  mount() {
    this.mounted = true;
    this.world = mountWorld(this);
    this.transport = mountTransport(this);
    mountSummaries(this);
    mountCompare(this);
    mountParams(this);
    mountBasin(this);
    mountShow(this);
    mountShare(this);
    mountPlots(this);
    mountPhase(this);
    mountExplain(this);
    mountLaw(this);
    mountGlossary(this);
    mountKappaNote(this);
    mountDurationNote(this);
    mountWarnings(this);
    mountFieldMessages(this);
    watchMoment(this);
    mountHistory(this);
    mountDragRule(this);
    mountEmbedBar(this);
    this.gestures = mountGestureGate(this);
    const caption = this.root.querySelector('[data-testid="caption"]');
    const panel = this.root.querySelector('[data-testid="panel"]');
    const layout = this.root.querySelector('.layout');
    this.store.subscribe(['ui'], ({ ui }) => {
      // A panel left out is marked data-off (styled display: none), apart from its own `hidden`.
      for (const el of this.root.querySelectorAll('[data-panel]')) el.toggleAttribute('data-off', !ui.controls.has(el.dataset.panel));
      panel.toggleAttribute('data-off', ![...panel.querySelectorAll('[data-panel]')].some((el) => !el.hasAttribute('data-off')));
      layout.classList.toggle('single', panel.hasAttribute('data-off'));
      caption.textContent = ui.caption;
      caption.hidden = !ui.caption;
      this.world.invalidate();
    });
    // (After the data-off marks above, which its links read.)
    mountJump(this);
    this.store.update({ ui: { ...this.store.state.ui } });
  }

  /** True when panel `name` is not shown. */
  hidden(name) {
    return !this.store.state.ui.controls.has(name);
  }

  // ---------- the JS API ----------

  get scenario() {
    return this.store.state.doc && clone(this.store.state.doc);
  }

  set scenario(doc) {
    this.load(doc, { label: 'scenario' });
  }

  /** Loads the scenario the element was opened with (state.linked: a share link, the `scenario` attribute) again. */
  resetToLink() {
    const { linked } = this.store.state;
    if (linked) this.load(linked, { label: 'link', origin: true });
  }

  /** The world view with its key as an SVG document (text). */
  exportSVG() {
    return svgText(this);
  }

  /** The world view with its key as a PNG blob, `scale` times its on-screen size. */
  exportPNG({ scale = 2 } = {}) {
    return pngBlob(this, scale);
  }

  play() {
    this.setPlaying(true);
  }

  pause() {
    this.setPlaying(false);
  }

  /** Play or pause (Space); played to the end, play starts again from t = 0. */
  togglePlay() {
    const { playing, time } = this.store.state;
    const max = this.playback?.extent()[0] ?? 0;
    if (!playing && time >= max) this.store.update({ time: 0 });
    this.setPlaying(!playing);
  }

  /** Pauses and moves the display time by `dt` seconds (← →), within the runs' duration. */
  step(dt) {
    const max = this.playback?.extent()[0] ?? 0;
    this.setPlaying(false);
    const t = Math.round(Math.min(max, Math.max(0, this.store.state.time + dt)) * 1e6) / 1e6;
    this.store.update({ time: t });
  }

  /**
   * Loads a scenario document (an object, or its JSON text). A document that cannot be
   * opened (not JSON, not an object, or rejected by the simulation before anything was
   * shown) leaves a message naming `label` and shows Fig. 5 instead. `origin`: the document
   * is the one the element was opened with (a share link, the `scenario` attribute), which
   * the toolbar's "Reset to link" brings back. `refuse`: also once something is shown, a
   * document the simulation rejects is refused so (the page's links); otherwise its field
   * is marked and the last runs stay, as after an edit.
   */
  load(source, { label = 'scenario', preset, origin = false, refuse = false, moment = {} } = {}) {
    if (!this.sim) {
      this.pending = [source, { label, preset, origin, refuse, moment }];
      return;
    }
    let doc = source;
    if (typeof source === 'string') {
      try {
        doc = JSON.parse(source);
      } catch (e) {
        // The beginning of a document, cut short: a link a course page or a mail shortened.
        if (cutShort(source)) {
          const advice = /link/.test(label) ? 'as a link cut off on its way does; copy the whole link again' : 'the rest of it is missing';
          return this.fallback(`The ${label} could not be opened: its scenario stops short after ${source.length} characters, ${advice}`);
        }
        return this.fallback(`The ${label} could not be opened: the scenario is not valid JSON (${e.message})`);
      }
    }
    if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) {
      return this.fallback(`The ${label} could not be opened: the scenario must be a JSON object`);
    }
    const name = preset ?? presetNamed(doc);
    this.fallbackText = `The ${label} could not be opened`;
    this.store.update({ base: PRESETS[name] ? name : '', ...(origin && { linked: clone(doc) }) });
    this.edit(clone(doc), { field: '', preset: name, fit: true, history: Boolean(this.store.state.doc) });
    // The moment the link asks for (its time, selection and view: lab/moment.js), once its runs are in.
    const given = moment && typeof moment === 'object' && Object.keys(moment).length > 0;
    this.store.update({ moment: given ? { edit: this.store.state.edit, text: { ...moment } } : null });
    // `refuse`: a document that cannot run is refused as a bad link is on a fresh page
    // (message, Fig. 5), never drawn over the last document's runs (the page's links).
    this.loadEdit = refuse ? this.store.state.edit : -1;
  }

  /** Shows preset `name`; the document it replaces goes into the undo history unless `history` is false. */
  loadPreset(name, { history = true } = {}) {
    this.store.update({ selected: { group: 0, index: 0 }, time: 0 });
    this.setPlaying(false);
    this.fallbackText = '';
    this.store.update({ base: name });
    this.edit(clone(PRESETS[name]), { field: '', preset: name, fit: true, history: history && Boolean(this.store.state.doc) });
  }

  undo() {
    const { history, doc } = this.store.state;
    if (!history.past.length) return;
    const prev = history.past.at(-1);
    this.store.update({ history: { past: history.past.slice(0, -1), future: [...history.future, JSON.stringify(doc)] } });
    this.restore(prev);
  }

  /** Makes `text` (a document's JSON, from the history) current: a preset's document is that preset again, fitted. */
  restore(text) {
    const preset = presetNamed(null, text);
    const again = preset !== 'custom' && preset !== this.store.state.preset;
    if (again) this.store.update({ base: preset });
    this.edit(JSON.parse(text), { field: '', history: false, preset, fit: again });
  }

  redo() {
    const { history, doc } = this.store.state;
    if (!history.future.length) return;
    const next = history.future.at(-1);
    this.store.update({ history: { past: [...history.past, JSON.stringify(doc)], future: history.future.slice(0, -1) } });
    this.restore(next);
  }

  // ---------- edits ----------

  /** Makes `doc` the document being edited and asks the worker for its runs. `preset`: the
   *  preset `doc` is, by default found by its text (a value typed back makes it the preset
   *  again, as an undo does). */
  edit(doc, { field = '', preset, fit = false, history = true, streaming = false, emptied } = {}) {
    preset ??= presetNamed(doc);
    const state = this.store.state;
    const edit = state.edit + 1;
    // `emptied`: the value a number field held before it was emptied (see emptiedNotice).
    const patch = { doc, edit, editField: field, preset, emptied: emptied == null ? null : { edit, field, was: emptied } };
    if (history && state.doc) {
      patch.history = { past: [...state.history.past, JSON.stringify(state.doc)].slice(-HISTORY), future: [] };
    }
    if (fit) patch.view = { ...state.view, fit: true };
    this.store.update(patch);
    this.request(doc, edit, streaming);
  }

  /** Asks the worker for edit `edit` (`streaming`: a drag's move, more edits to come). */
  request(doc, edit, streaming = false) {
    // What identifies the document's scenes: every block but its starts (see Lab.load).
    const rest = { ...doc };
    delete rest.starts;
    this.sent.set(edit, doc);
    for (const k of this.sent.keys()) if (k < edit - 64) this.sent.delete(k);
    this.sim?.request(edit, doc, JSON.stringify(rest), MAX_ROBOTS, streaming);
  }

  /** A drag of handle `name`: 'start', then 'move' to world point `w`, then 'end' there, or
   *  'cancel' (the browser took it for a scroll of the page): the document before it again. */
  dragHandle(name, w, phase) {
    const { doc, results, history } = this.store.state;
    if (doc && results) {
      if (phase === 'start') {
        // One undo step for the whole drag: the document before it; the paced panels wait.
        this.dragBefore = { history, text: JSON.stringify(doc) };
        this.store.update({ history: { past: [...history.past, this.dragBefore.text].slice(-HISTORY), future: [] }, dragging: name });
        this.selectRobotOf(name);
        return;
      }
      if (phase === 'cancel') {
        const before = this.dragBefore;
        this.store.update({ history: before?.history ?? history, dragging: '' });
        if (before && before.text !== JSON.stringify(doc)) this.edit(JSON.parse(before.text), { field: name, history: false });
        return;
      }
      // (No point: a drag that ends before its first move, the document as it was.)
      const next = w ? moveHandle(doc, results.plan, name, w) : doc;
      if (next !== doc || phase === 'end') this.edit(next, { field: name, history: false, streaming: phase === 'move' });
    }
    if (phase === 'end' || phase === 'cancel') this.store.update({ dragging: '' });
  }

  /** A step of handle `name` from the keyboard (`repeat`: a held key, more steps to come). */
  keyHandle(name, step, repeat = false) {
    const { doc, results } = this.store.state;
    if (doc && results) this.edit(keyHandle(doc, results.plan, name, step), { field: name, streaming: repeat });
    this.selectRobotOf(name);
  }

  /** Selects the robot whose handle `name` is ('robot-3-position' → robot 3, of the selected
   *  controller's runs): the robot moved is the one the readout, the plots and the law panel
   *  describe. Other handles (the goal, a path's start) select nothing. */
  selectRobotOf(name) {
    const robot = /^robot-(\d+)-/.exec(name);
    const { selected } = this.store.state;
    if (robot && Number(robot[1]) !== selected.index) this.select(selected.group, Number(robot[1]));
  }

  select(group, index) {
    this.store.update({ selected: { group, index } });
  }

  setPlaying(on) {
    if (on === this.store.state.playing) return;
    this.store.update({ playing: on });
    if (on) this.requestFrame();
  }

  // ---------- the simulation's answers ----------

  receive(m) {
    const state = this.store.state;
    if (m.type === 'runs') return this.runs(m);
    if (m.type === 'zones') {
      if (state.results?.edit !== m.edit) return;
      const zones = state.zones.slice();
      for (const [i, z] of m.zones) zones[i] = z;
      this.store.update({ zones });
      return;
    }
    if (m.type === 'failed') {
      if (m.edit < (state.results?.edit ?? 0)) return;
      const { warnings } = m;
      // Stopped for its work: the values core warns about are named as the likely cause
      // (without the panel, with what their warnings say).
      const warned = m.error.kind === 'budget' ? warnings ?? [] : [];
      if (!state.results || m.edit === this.loadEdit) {
        const words = (text) => inPanelWords(this.root, text, this.sent.get(m.edit) ?? state.doc);
        const cause = warned.map((w) => ` The likely cause is ${words(w.field)}: ${words(w.message)}.`).join('');
        return this.fallback(`${this.fallbackText || 'The scenario could not be opened'}: ${this.text(m.error).replace(/\.?$/, '.')}${cause}`, { refused: true });
      }
      if (m.error.kind === 'budget') {
        // Said with the panel's own inputs where it shows them; a warned value, the likely
        // cause, comes first, for changing it is what to do (not a shorter duration).
        const advice = budgetAdvice(this.root, this.sent.get(m.edit) ?? state.doc);
        const [head, ...rest] = m.error.message.split(': ');
        const fields = warned.map((w) => w.field);
        const todo = advice || rest.join(': '); // core's advice where the panel has none of its own
        let message = `${head}: ${todo}`;
        if (fields.length) {
          message = `${head}: the likely cause is ${fields.join(', ')} (marked ⚠, which says why): `
            + `change ${fields.length === 1 ? 'it' : 'them'}, or ${todo}`;
        }
        this.fail({ ...m.error, message }, m.edit);
      } else this.fail(m.error, m.edit);
      // The warnings beside the panel are the refused document's where core gave them (a
      // budget's), else the drawn runs' but about the field refused: its value is no longer
      // the one they were about (a warning of 1e6 m/s stayed beside "must be > 0, got -1").
      // (About it: the field itself, a part of it or what it is a part of: starts[1], starts[1].x.)
      const within = (a, b) => a === b || a.startsWith(`${b}.`) || a.startsWith(`${b}[`);
      const f = m.error.field ?? '';
      const kept = warnings?.length ? warnings : this.drawnWarnings.filter((w) => !f || !(within(w.field, f) || within(f, w.field)));
      if (JSON.stringify(kept) !== JSON.stringify(state.warnings)) this.store.update({ warnings: kept });
    }
  }

  runs(m) {
    const state = this.store.state;
    const doc = this.sent.get(m.edit);
    const results = mergeRuns(state.results, m, doc);
    if (results === state.results) return; // stale: an answer for an edit older than the one shown
    const pb = this.playback;
    const patch = { results };
    let zones = state.zones.slice();
    if (m.plan) {
      const { plan } = m;
      const s = plan.settings;
      if (plan.full || !state.results || state.results.plan.groups.length !== plan.groups.length) {
        // The drawn runs' reference, compiled once (wasm): its path here, its motion for the law panel.
        this.reference?.free();
        this.reference = null; // (should the constructor throw, no freed object is left behind)
        this.reference = new this.pm.Reference(doc);
        this.refPath = isPosture(plan) ? [] : Array.from(this.reference.path(Math.max(8, (s['task.speed'] ?? 0) * s['sim.duration'] * 1.2), 0.02));
      }
      pb.configure(plan.groups.length, plan.shown, s['limits.v_max'], s['limits.kappa_max'], plan.radius, plan.full, this.refPath);
      this.drawnWarnings = patch.warnings = m.warnings ?? [];
      zones = plan.full || !state.results ? [] : zones.slice(0, plan.shown);
      const dropped = planMessages(plan);
      if (dropped) patch.error = { field: plan.rejected[0].field, message: dropped, kind: 'input', text: dropped, edit: m.edit };
      else if (state.error && state.error.edit < m.edit) patch.error = null;
      const notices = [];
      if (plan.shown < plan.total) notices.push(`This scenario has ${plan.total} robots; the lab simulates the first ${plan.shown} (the CSV and JSON exports run them all).`);
      // A long recording is drawn from every plan.every-th sample (web/src/lab.rs, SHOWN_SAMPLES).
      if (plan.every > 1) notices.push(`Each run records up to ${plan.recorded.toLocaleString('en')} samples; the lab draws every ${ordinal(plan.every)} (its numbers are the whole runs'; the CSV and JSON exports hold every sample).`);
      patch.notice = notices.join(' ');
      if (state.emptied?.edit === m.edit) patch.note = { edit: m.edit, text: emptiedNotice(this.root, doc, state.emptied, s[state.emptied.field]) };
      if (dropped && !(state.error?.text === dropped)) this.emit('error', { field: plan.rejected[0].field, message: dropped });
      const { selected } = state;
      if (selected.group >= plan.groups.length || selected.index >= plan.shown) patch.selected = { group: 0, index: 0 };
    }
    for (const [index, runs] of m.entries) {
      runs.forEach((run, g) => {
        const vias = run.error ? [] : run.legs.filter((l) => l.intermediate).flatMap((l) => [l.goal.x, l.goal.y, l.goal.heading]);
        pb.setTrack(g, index, run.error ? new Float64Array(0) : run.samples.t, vias);
      });
      zones[index] = undefined;
    }
    patch.zones = zones;
    this.tracks += 1;
    if (m.done) {
      const max = pb.extent()[0];
      if (state.time > max) patch.time = max;
      if (state.moment?.edit === m.edit) Object.assign(patch, this.atMoment(state, results, max));
    }
    this.store.update(patch);
    if (m.done) {
      this.sent.delete(m.edit);
      this.emit('run', {
        edit: m.edit,
        ms: m.ms,
        scenario: clone(results.doc),
        summaries: summaries(results),
        groups: results.groups.map((g) => ({ label: g.label, controller: g.controller, summaries: g.runs.map((r) => r?.summary ?? null) })),
      });
      if (!this.hasAttribute('data-ready')) {
        this.store.flush();
        this.requestFrame();
        requestAnimationFrame(() => {
          this.setAttribute('data-ready', 'true');
          this.emit('ready', {});
          if (this.hasAttribute('autoplay')) this.play();
        });
      }
    }
  }

  /** What shows the moment a link asked for (lab/moment.js) in the runs `results`, which end
   *  at `end` (s): the time, the selection, the view's box, the overlays, and a note of what
   *  was left out. */
  atMoment(state, results, end) {
    const { time, selected, box, show, colors, problems } = resolveMoment(state.moment.text, { end, groups: results.plan.groups.length, robots: results.plan.shown, total: results.plan.total });
    const patch = { moment: null };
    if (time !== undefined) patch.time = time;
    if (selected) patch.selected = selected;
    if (box) patch.view = { ...state.view, box, fit: false };
    // The overlays a link names replace the preset's own choice (panels/maps.js); its
    // colours alone leave that choice to the lab.
    if (show) Object.assign(patch, { show: { ...state.show, ...show }, showGiven: state.moment.edit });
    if (colors) patch.show = { ...(patch.show ?? state.show), colors };
    if (show || colors) patch.showChosen = true;
    if (problems.length) patch.note = { edit: state.moment.edit, text: `The link's moment: ${problems.join('. ')}.` };
    return patch;
  }

  stalled(error, edit) {
    const field = this.store.state.editField || 'sim';
    if (!this.store.state.results || edit === this.loadEdit) return this.fallback(`${this.fallbackText || 'The scenario could not be opened'}: ${error.message}`, { refused: true });
    this.fail({ ...error, field }, edit);
  }

  text(e) {
    // A waypoint is named as its handle is ("Path point 2"), its document path after.
    const point = /^task\.path\.points\[(\d+)\]$/.exec(e.field ?? '');
    if (point) return `Path point ${point[1]} (${e.field}): ${e.message}`;
    return e.field ? `${e.field}: ${e.message}` : e.message;
  }

  /** Shows error `e` about edit `edit` (default: the newest) and tells the host page. */
  fail(e, edit = this.store.state.edit) {
    const error = { field: e.field ?? '', message: e.message, kind: e.kind ?? 'input', text: this.text(e), edit };
    this.store.update({ error });
    this.emit('error', { field: error.field, message: error.message });
  }

  /**
   * Shows `message` and the fallback preset (Fig. 5); the message stays until the next edit.
   * `refused`: the current document is the one the simulation refused, which the undo
   * history must not keep (undoing to it would show it again, half drawn).
   */
  fallback(message, { refused = false } = {}) {
    this.store.update({ linked: null });
    this.loadPreset(FALLBACK, { history: !refused });
    this.store.update({ error: { field: '', message, kind: 'input', text: `${message.replace(/\.$/, '')}. Showing Fig. 5 instead.`, edit: this.store.state.edit, fallback: true } });
    this.emit('error', { field: '', message });
  }

  emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  // ---------- frames ----------

  /** The element's animation frames run while it is on the page (a frame with nothing to
   *  draw costs next to nothing); play times itself from the frame before it started. */
  requestFrame() {
    if (!this.raf && this.sim) this.raf = requestAnimationFrame((now) => this.frame(now));
  }

  frame(now) {
    this.raf = 0;
    this.transport.tick(now);
    this.store.flush();
    this.world.draw();
    this.requestFrame();
  }

  /** Diagnostics: the wasm memory of the page's instance and of this element's simulation
   *  worker, in bytes ({ page, worker }); the page's is shared by every element. */
  async wasmMemory() {
    return { page: this.memory?.buffer.byteLength ?? 0, worker: (await this.sim?.memory()) ?? 0 };
  }

  // ---------- the test hook (lab/test-hook.js) ----------

  testRelease(kind, n) {
    if (kind === 'sim') {
      this.sim?.release(n);
      return Boolean(this.sim);
    }
    return this.maps[kind]?.release(n) ?? false;
  }

  testHold(kind, on) {
    if (kind !== 'sim') return false;
    this.simHeld = on;
    this.sim?.hold(on);
    return true;
  }

  testBusy(kind, ms) {
    if (kind !== 'sim' || !this.sim) return false;
    this.sim.busy(ms);
    return true;
  }
}

customElements.define('pathmanifold-lab', PathmanifoldLab);
