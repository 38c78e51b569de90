// One card per run of the first controller, with the hooks docs/scenario.md lists
// (data-testid="run-summary", data-index, data-converged, data-time, data-max-v,
// data-max-abs-kappa, a child [data-zone] in posture tasks). Values over a limit are marked
// where core's monitor counted steps over it. At most MAX_CARDS cards are shown.

import { robotColor } from '../../colors.js';
import { isPosture } from '../edits.js';

/** Most run cards shown (docs/scenario.md, the page's caps). */
export const MAX_CARDS = 100;

const num = (v, d = 3) => (v == null ? '' : Number(v).toFixed(d));

function card(run, i, state) {
  const s = run.summary;
  const li = document.createElement('li');
  li.dataset.testid = 'run-summary';
  li.dataset.index = String(i);
  li.dataset.converged = String(s.converged);
  li.dataset.time = s.time == null ? '' : String(s.time);
  li.dataset.maxV = String(s.max_v);
  li.dataset.maxAbsKappa = String(s.max_abs_kappa);
  li.tabIndex = 0;
  li.setAttribute('aria-label', `Robot ${i}: show its plots`);
  li.style.setProperty('--c', robotColor(i));
  const row = (label, value, bad = false, extra = false) => {
    const p = document.createElement('span');
    p.className = `${bad ? 'bad' : ''}${extra ? ' extra' : ''}`;
    const b = document.createElement('b');
    b.textContent = label;
    p.append(b, ' ', value);
    return p;
  };
  const head = document.createElement('strong');
  head.textContent = `Robot ${i} ${s.converged ? '✓' : '✗'}`;
  li.append(
    head,
    row('t', s.converged ? `${num(s.time, 1)} s` : `not converged, e = ${num(s.final_e, 4)} m`, !s.converged),
    row('max v', `${num(s.max_v)} m/s`, s.violations.v > 0),
    row('max |κ|', `${num(s.max_abs_kappa)} 1/m`, s.violations.kappa > 0),
    row('path', `${num(s.path_length, 2)} m`, false, true),
    row('rate', s.rate == null ? '–' : `${num(s.rate)} 1/s`, false, true),
    row('circle', s.circle, false, true),
  );
  if (isPosture(state.results.plan)) {
    const z = document.createElement('span');
    z.dataset.zone = '';
    z.textContent = String(state.zones[i] ?? s.zone ?? (state.results.plan.zones ? '…' : '–'));
    li.append(row('zone', z));
  }
  if (run.legs.length > 1) li.append(row('legs', `${run.legs.length} (${run.legs.length - 1} intermediate goal${run.legs.length > 2 ? 's' : ''})`));
  return li;
}

export function mountSummaries(lab) {
  const { root, store } = lab;
  const list = root.querySelector('[data-testid="summaries"]');
  const more = root.querySelector('[data-testid="more-runs"]');
  const cards = new Map(); // index -> { run, zone, li }

  const select = (li) => lab.select(0, Number(li.dataset.index));
  list.addEventListener('click', (ev) => { const li = ev.target.closest('li'); if (li) select(li); });
  list.addEventListener('keydown', (ev) => {
    const li = ev.target.closest('li');
    if (li && (ev.key === 'Enter' || ev.key === ' ')) { ev.preventDefault(); select(li); }
  });

  store.subscribe(['results', 'zones', 'selected'], (state) => {
    const runs = state.results?.groups[0].runs ?? [];
    const keep = new Set();
    const items = [];
    for (let i = 0; i < runs.length && items.length < MAX_CARDS; i++) {
      const run = runs[i];
      if (!run) continue;
      keep.add(i);
      let c = cards.get(i);
      const kind = `${isPosture(state.results.plan)} ${state.results.plan.zones}`;
      if (!c || c.run !== run || c.zone !== state.zones[i] || c.kind !== kind) {
        c = { run, zone: state.zones[i], kind, li: card(run, i, state) };
        cards.set(i, c);
      }
      c.li.classList.toggle('selected', state.selected.group === 0 && state.selected.index === i);
      items.push(c.li);
    }
    for (const i of cards.keys()) if (!keep.has(i)) cards.delete(i);
    const shown = runs.filter(Boolean).length;
    more.hidden = shown <= MAX_CARDS;
    more.textContent = `Cards for the first ${MAX_CARDS} of ${shown} runs; the CSV and JSON exports hold them all.`;
    // Only touch the list when its cards changed, so that focus and scrolling stay.
    if (items.length !== list.children.length || items.some((li, k) => list.children[k] !== li)) list.replaceChildren(...items);
  });
}
