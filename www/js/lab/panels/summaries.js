// One card per run of the first controller, with the hooks docs/scenario.md lists
// (data-testid="run-summary", data-index, data-converged, data-time, data-max-v,
// data-max-abs-kappa, a child [data-zone] in posture tasks). Values over a limit are marked
// where core's monitor counted steps over it. At most MAX_CARDS cards are shown. A card is
// made once per start and then filled in place as its runs change (a drag changes one).
// Every row has a tooltip (lessons.js) and its term in the glossary; max |κ| adds the
// actual peak when the actuator makes it differ from the command, and in posture tasks the
// IG row says whether intermediate goals were planned (summary.planned).

import { robotColor } from '../../colors.js';
import { isPosture } from '../edits.js';
import { SUMMARY_TIPS } from '../lessons.js';
import { fixed, kappaReadout } from '../format.js';

/** Most run cards shown (docs/scenario.md, the page's caps). */
export const MAX_CARDS = 100;

const num = (v, d = 3) => (v == null ? '' : fixed(v, d));
const ROWS = [['t'], ['max v'], ['max |κ|'], ['path', 'extra'], ['rate', 'extra'], ['circle', 'extra'], ['zone'], ['IG']];

/** An empty card for start i: its rows, to be filled by `fill`. */
function card(i) {
  const li = document.createElement('li');
  li.dataset.testid = 'run-summary';
  li.dataset.index = String(i);
  li.tabIndex = 0;
  li.setAttribute('aria-label', `Robot ${i}: show its plots`);
  li.style.setProperty('--c', robotColor(i));
  const head = document.createElement('strong');
  const rows = ROWS.map(([label, extra]) => {
    const p = document.createElement('span');
    if (extra) p.classList.add('extra');
    p.title = SUMMARY_TIPS[label];
    const b = document.createElement('b');
    b.textContent = label;
    const value = document.createElement('span');
    if (label === 'zone') value.dataset.zone = '';
    p.append(b, ' ', value);
    return { p, value };
  });
  li.append(head, ...rows.map((r) => r.p));
  return { li, head, rows };
}

function fill(c, run, i, state) {
  const s = run.summary;
  const d = c.li.dataset;
  d.converged = String(s.converged);
  d.time = s.time == null ? '' : String(s.time);
  d.maxV = String(s.max_v);
  d.maxAbsKappa = String(s.max_abs_kappa);
  // Planned but one leg: either the direct run was fine (converged, its peak command within
  // the planner's kappa_max (1 + 10 %)), or no candidate goal helped.
  const kmax = state.results.plan.settings['limits.kappa_max'];
  // The zone as the card shows it (the page's zone check, else the run's own).
  const zone = state.zones[i] ?? s.zone;
  const igNone = (r) => (r.converged && r.max_abs_kappa <= kmax * 1.1 && zone !== 3 ? 'none needed' : 'none found (no candidate helps)');
  c.head.textContent = `Robot ${i} ${s.converged ? '✓' : '✗'}`;
  const posture = isPosture(state.results.plan);
  const legs = run.legs.length;
  const values = [
    [s.converged ? `${num(s.time, 1)} s` : `not converged, e = ${num(s.final_e, 4)} m`, !s.converged],
    [`${num(s.max_v)} m/s`, s.violations.v > 0],
    [`${kappaReadout(s.max_abs_kappa)}${Math.abs(s.max_abs_kappa_actual - s.max_abs_kappa) > 5e-4 ? ` (actual ${kappaReadout(s.max_abs_kappa_actual)})` : ''}`, s.violations.kappa > 0],
    [`${num(s.path_length, 2)} m`],
    [s.rate == null ? '–' : `${num(s.rate)} 1/s`],
    [s.circle],
    [posture ? String(zone ?? (state.results.plan.zones ? '…' : '–')) : null],
    [posture ? (!s.planned ? 'off' : legs > 1 ? `${legs - 1} planned, ${legs} legs` : igNone(s)) : legs > 1 ? `${legs} legs` : null],
  ];
  values.forEach(([text, bad], k) => {
    const { p, value } = c.rows[k];
    if (p.hidden !== (text === null)) p.hidden = text === null;
    if (text !== null && value.textContent !== text) value.textContent = text;
    if (p.classList.contains('bad') !== Boolean(bad)) p.classList.toggle('bad', Boolean(bad));
  });
}

export function mountSummaries(lab) {
  const { root, store } = lab;
  const list = root.querySelector('[data-testid="summaries"]');
  const more = root.querySelector('[data-testid="more-runs"]');
  const cards = []; // index -> { li, head, rows, run, zone }

  const select = (li) => lab.select(0, Number(li.dataset.index));
  list.addEventListener('click', (ev) => { const li = ev.target.closest('li'); if (li) select(li); });
  list.addEventListener('keydown', (ev) => {
    const li = ev.target.closest('li');
    if (li && (ev.key === 'Enter' || ev.key === ' ')) { ev.preventDefault(); select(li); }
  });

  store.subscribe(['results', 'zones', 'selected'], (state) => {
    const runs = state.results?.groups[0].runs ?? [];
    const items = [];
    const kind = `${isPosture(state.results?.plan)} ${state.results?.plan.zones}`;
    for (let i = 0; i < runs.length && items.length < MAX_CARDS; i++) {
      const run = runs[i];
      if (!run) continue;
      const c = (cards[i] ??= card(i));
      if (c.run !== run || c.zone !== state.zones[i] || c.kind !== kind) {
        fill(c, run, i, state);
        Object.assign(c, { run, zone: state.zones[i], kind });
      }
      const selected = state.selected.group === 0 && state.selected.index === i;
      if (c.li.classList.contains('selected') !== selected) c.li.classList.toggle('selected', selected);
      items.push(c.li);
    }
    cards.length = Math.min(cards.length, runs.length);
    const shown = runs.filter(Boolean).length;
    more.hidden = shown <= MAX_CARDS;
    more.textContent = `Cards for the first ${MAX_CARDS} of ${shown} runs; the CSV and JSON exports hold them all.`;
    // Only touch the list when its cards changed, so that focus and scrolling stay.
    if (items.length !== list.children.length || items.some((li, k) => list.children[k] !== li)) list.replaceChildren(...items);
  }, { paced: true });
}
