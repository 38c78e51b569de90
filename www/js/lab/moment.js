// The moment a link opens at: the display time, the selected run, the part of the world in
// view and what is drawn over it, as the one who shared it saw them. After the scenario in
// the link's hash:
//
//   #scenario=...&t=12.5&robot=3&group=1&view=0.5,-0.2,4,3&show=manifold,geometry&colors=robot
//
// `t` the display time (s), `robot` the selected start (0 the first), `group` its controller
// in compare mode (0 the first), `view` the world box in view: its centre and its width and
// height (m), which a window of another size fits whole; `show` the overlays drawn (of
// manifold, geometry and zones; `none`), `colors` what colours the paths (kappa or robot).
// Each is written only where it is not the lab's default: `t` when paused after t = 0 (a
// playing lab's link has no time), `robot` and `group` when not 0, `view` once the view was
// zoomed or panned (else the receiver's lab fits the scene as usual), `show` and `colors`
// once the user (or a link) chose them, where they differ from what the lab opens the
// scenario with (the geometry overlay on for the Fig. 5 and Fig. 6 presets, the manifold
// circles on, the paths coloured by |κ|/κmax); `show` also where the lab's own choice drew
// the geometry overlay that the scenario, edited from Fig. 5 or 6, no longer opens with. A
// part that is not valid, or names what the scenario does not have, is reported and left
// out; the scenario still opens (docs/scenario.md, *Links and embedding*). The element's
// `moment` event tells a page when the moment shown changes.

import { GEOMETRY_PRESETS } from '../scenario.js';
import { SHOW } from './store.js';

/** The keys of a moment in a link's hash. */
export const MOMENT_KEYS = ['t', 'robot', 'group', 'view', 'show', 'colors'];

/** The overlays `show=` names, as the store's `show` has them. */
const OVERLAYS = ['manifold', 'geometry', 'zones'];
/** What `colors=` may say. */
const COLORS = ['kappa', 'robot'];

/** What the lab opens a document that is preset `preset` ('custom' for none) with. */
const opening = (preset) => ({ ...SHOW, geometry: GEOMETRY_PRESETS.includes(preset) });

/** Digits a view box's numbers keep in a link. */
const VIEW_DIGITS = 4;

/**
 * The hash parameters of the moment `state` shows ('&t=12.5&robot=3', '' when it is the
 * default one). `box` is the world box in view, { cx, cy, w, h } (m), or null.
 */
export function momentParams({ time, playing, selected, view, show, showChosen, preset }, box) {
  const parts = [];
  if (!playing && time > 0) parts.push(`t=${+time.toFixed(3)}`);
  if (selected.index) parts.push(`robot=${selected.index}`);
  if (selected.group) parts.push(`group=${selected.group}`);
  if (view.moved && box) parts.push(`view=${[box.cx, box.cy, box.w, box.h].map((v) => +v.toPrecision(VIEW_DIGITS)).join(',')}`);
  const open = opening(preset);
  // The lab's own choice travels too where it draws more than a receiver's lab would open
  // the scenario with: an edited Fig. 5 keeps the geometry overlay its preset turned on (a
  // custom scenario opens without it). A choice to draw less (a small view's) stays the
  // sender's: the receiver's lab chooses for its own view.
  const carried = showChosen || (show.geometry && !open.geometry);
  if (carried && OVERLAYS.some((k) => show[k] !== open[k])) parts.push(`show=${OVERLAYS.filter((k) => show[k]).join(',') || 'none'}`);
  if (showChosen && show.colors !== open.colors) parts.push(`colors=${show.colors}`);
  return parts.map((p) => `&${p}`).join('');
}

/** The moment's parts a location hash carries, as text ({ t: '12.5' }; {} when none). */
export function momentText(hash) {
  const params = new URLSearchParams((hash ?? '').slice(1));
  return Object.fromEntries(MOMENT_KEYS.filter((k) => params.has(k)).map((k) => [k, params.get(k)]));
}

/** `text` read as a number when it is one as a whole, else NaN ('' is none). */
const number = (text) => (String(text).trim() === '' ? NaN : Number(text));

/**
 * The moment `text` ({ t, robot, group, view, show, colors } as text, any of them) asks of
 * runs that end at `end` (s), with `groups` controllers and `robots` of the scenario's `total`
 * starts shown (the page caps heavy links): { time, selected, box, show, colors } (each absent
 * where not given or not valid; `show` the overlays' fields of the store's `show`, `colors`
 * its colouring) and `problems`, one phrase per part left out or changed,
 * in the link's words, with what is shown instead ('robot=9: the scenario has 8 robots, 0 to 7;
 * robot 0 is selected').
 */
export function resolveMoment(text, { end, groups, robots, total = robots }) {
  const out = { problems: [] };
  const given = (key) => String(text[key]).slice(0, 40);
  const whole = (key) => {
    const n = number(text[key]);
    return Number.isInteger(n) && n >= 0 ? n : null;
  };
  let robot = 0, group = 0;
  if (text.robot !== undefined) {
    const n = whole('robot');
    if (n !== null && n < robots) robot = n;
    else if (n !== null && n < total) out.problems.push(`robot=${given('robot')}: the lab simulates the first ${robots} of the scenario's ${total} robots (0 to ${robots - 1}); robot 0 is selected`);
    else if (n !== null) out.problems.push(`robot=${given('robot')}: the scenario has ${total === 1 ? 'one robot, 0' : `${total} robots, 0 to ${total - 1}`}; robot 0 is selected`);
    else out.problems.push(`robot=${given('robot')} is not a robot's number (robot=0 is the first); robot 0 is selected`);
  }
  if (text.group !== undefined) {
    const n = whole('group');
    if (n !== null && n < groups) group = n;
    else if (groups === 1) out.problems.push(`group=${given('group')}: the scenario compares no controllers (group names one of compare mode's)`);
    else if (n !== null) out.problems.push(`group=${given('group')}: the scenario compares ${groups} controllers, 0 to ${groups - 1}; the first one's run is selected`);
    else out.problems.push(`group=${given('group')} is not a controller's number (group=0 is the first); the first one's run is selected`);
  }
  if (robot || group) out.selected = { group, index: robot };
  if (text.t !== undefined) {
    const t = number(text.t);
    if (!(Number.isFinite(t) && t >= 0)) out.problems.push(`t=${given('t')} is not a time in seconds (such as t=12.5); shown from t = 0`);
    else if (t > end) {
      out.time = end;
      out.problems.push(`t=${+t.toPrecision(6)} is after the runs' end; shown at their end, ${+end.toFixed(3)} s`);
    } else out.time = t;
  }
  if (text.view !== undefined) {
    const v = String(text.view).split(',').map(number);
    if (v.length === 4 && v.every(Number.isFinite) && v[2] > 0 && v[3] > 0) out.box = { cx: v[0], cy: v[1], w: v[2], h: v[3] };
    else out.problems.push(`view=${given('view')} is not a view (its centre and its width and height in metres, such as view=0,0,4,3); the whole scene is shown`);
  }
  if (text.show !== undefined) {
    // Read without case or spaces; `none` with overlays named beside it is those overlays.
    const names = String(text.show).split(',').map((n) => n.trim().toLowerCase()).filter(Boolean);
    const wrong = names.filter((n) => !OVERLAYS.includes(n) && n !== 'none');
    const how = '(show= lists manifold, geometry and zones, or says none); the lab\'s own choice is shown';
    if (!names.length) out.problems.push(`show= names no overlay ${how}`);
    else if (wrong.length) out.problems.push(`show=${given('show')}: ${wrong.map((n) => `"${n.slice(0, 20)}"`).join(', ')} ${wrong.length === 1 ? 'names' : 'name'} no overlay ${how}`);
    else out.show = Object.fromEntries(OVERLAYS.map((k) => [k, names.includes(k)]));
  }
  if (text.colors !== undefined) {
    const c = String(text.colors).trim().toLowerCase();
    if (COLORS.includes(c)) out.colors = c;
    else out.problems.push(`colors=${given('colors')} names no path colouring (colors=kappa or colors=robot); the paths are coloured as the lab chooses`);
  }
  return out;
}

/** Keeps the store's `shownMoment` (momentParams' text for what is shown, which the share
 *  link and the embed bar's Full lab link carry) and dispatches the element's `moment` event
 *  (detail: { params }) whenever it changes, for a page that keeps it in its address (page.js). */
export function watchMoment(lab) {
  lab.store.subscribe(['results', 'time', 'playing', 'selected', 'view', 'show', 'showChosen', 'preset'], (state) => {
    if (!state.results) return;
    const params = momentParams(state, lab.world.box());
    if (params === state.shownMoment) return;
    lab.store.update({ shownMoment: params });
    lab.emit('moment', { params });
  }, { paced: true });
}
