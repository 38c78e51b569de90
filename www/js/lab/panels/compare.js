// Compare mode: a legend of the controllers' line styles and a sortable table of every
// controller's runs (shown when the scenario lists several controllers); a table wider
// than its box says that it scrolls sideways.

import { CONTROLLER_STYLES } from '../../colors.js';
import { fixed, kappaText } from '../format.js';

/** [key, header, sort value, the header's tooltip]. */
const COLUMNS = [
  ['controller', 'controller', (g) => g.name, 'The control law, with its published gains.'],
  ['robot', 'robot', (g, r, i) => i, 'The start (the same for every law).'],
  ['converged', 'converged', (g, r) => (r.summary.converged ? 1 : 0), '✓ when e stayed below the stop distance (1 mm) before the run\'s end.'],
  ['time', 't [s]', (g, r) => r.summary.time ?? Infinity, 'Time from which e stayed below the stop distance.'],
  ['path', 'path [m]', (g, r) => r.summary.path_length, 'Distance driven.'],
  ['max_v', 'max |v| [m/s]', (g, r) => r.summary.max_v, 'Peak commanded speed; red over vmax.'],
  ['max_kappa', 'max |κ| [1/m]', (g, r) => r.summary.max_abs_kappa, 'Peak commanded curvature; red over κmax; ∞ where the law turns the robot on the spot (v = 0, ω ≠ 0).'],
  ['violations', 'steps over v / κ', (g, r) => r.summary.violations.v + r.summary.violations.kappa, 'How many integration steps commanded more than vmax / κmax.'],
];

function swatch(k, controller) {
  const c = document.createElement('canvas');
  c.width = 72; c.height = 20;
  const ctx = c.getContext('2d');
  const st = CONTROLLER_STYLES[controller] ?? CONTROLLER_STYLES.kim_minor;
  ctx.lineWidth = 4;
  ctx.setLineDash(st.dash.map((d) => d * 2));
  ctx.strokeStyle = k === 0 ? 'rgb(33,145,140)' : st.color;
  ctx.beginPath(); ctx.moveTo(0, 10); ctx.lineTo(72, 10); ctx.stroke();
  return c;
}

export function mountCompare(lab) {
  const { root, store } = lab;
  const wrap = root.querySelector('[data-testid="compare-wrap"]');
  const legend = root.querySelector('[data-testid="controller-legend"]');
  const head = root.querySelector('[data-testid="compare-table"] thead tr');
  const body = root.querySelector('[data-testid="compare-table"] tbody');

  // A table wider than its box marks the box data-scrolls, which shows the hint line (lab.css).
  const scrolls = () => {
    const over = wrap.scrollWidth > wrap.clientWidth + 1;
    if (over !== wrap.hasAttribute('data-scrolls')) wrap.toggleAttribute('data-scrolls', over);
  };
  const sized = new ResizeObserver(scrolls);
  sized.observe(wrap);
  sized.observe(root.querySelector('[data-testid="compare-table"]'));

  body.addEventListener('click', (ev) => {
    const tr = ev.target.closest('tr');
    if (tr) lab.select(Number(tr.dataset.group), Number(tr.dataset.index));
  });
  body.addEventListener('keydown', (ev) => {
    const tr = ev.target.closest('tr');
    if (tr && (ev.key === 'Enter' || ev.key === ' ')) { ev.preventDefault(); lab.select(Number(tr.dataset.group), Number(tr.dataset.index)); }
  });
  head.addEventListener('click', (ev) => {
    const th = ev.target.closest('th');
    if (!th) return;
    const { key, dir } = store.state.sort;
    store.update({ sort: { key: th.dataset.key, dir: key === th.dataset.key ? -dir : 1 } });
  });

  store.subscribe(['results', 'selected', 'sort'], (state) => {
    const groups = state.results?.groups ?? [];
    wrap.hidden = groups.length < 2;
    if (groups.length < 2 || lab.hidden('compare')) return;
    legend.replaceChildren(...groups.map((g, k) => {
      const item = document.createElement('span');
      item.append(swatch(k, g.controller), k === 0 ? `${g.name} (coloured by |κ|)` : g.name);
      return item;
    }));
    const { key, dir } = state.sort;
    head.replaceChildren(...COLUMNS.map(([k, title, , tip]) => {
      const th = document.createElement('th');
      th.title = tip;
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = title + (key === k ? (dir > 0 ? ' ▲' : ' ▼') : '');
      if (key === k) th.setAttribute('aria-sort', dir > 0 ? 'ascending' : 'descending');
      th.dataset.key = k;
      th.append(b);
      return th;
    }));
    const col = COLUMNS.find((c) => c[0] === key) ?? COLUMNS[1];
    const rows = groups.flatMap((g, k) => g.runs.flatMap((r, i) => (r ? [{ g, k, r, i }] : [])));
    rows.sort((a, b) => {
      const va = col[2](a.g, a.r, a.i), vb = col[2](b.g, b.r, b.i);
      return (va < vb ? -1 : va > vb ? 1 : a.k - b.k || a.i - b.i) * dir;
    });
    body.replaceChildren(...rows.map(({ g, k, r, i }) => {
      const tr = document.createElement('tr');
      tr.dataset.group = String(k);
      tr.dataset.index = String(i);
      tr.tabIndex = 0;
      tr.classList.toggle('selected', k === state.selected.group && i === state.selected.index);
      const s = r.summary;
      const cells = [
        [g.name], [String(i)], [s.converged ? '✓' : '✗', !s.converged], [s.time == null ? '–' : fixed(s.time, 1)],
        [fixed(s.path_length, 2)], [fixed(s.max_v), s.violations.v > 0],
        [kappaText(s.max_abs_kappa, 2), s.violations.kappa > 0],
        [`${s.violations.v} / ${s.violations.kappa}`, s.violations.v + s.violations.kappa > 0],
      ];
      tr.append(...cells.map(([text, bad]) => {
        const td = document.createElement('td');
        td.textContent = text;
        if (bad) td.className = 'bad';
        return td;
      }));
      return tr;
    }));
  }, { paced: true });
}
