// The world view's key (data-testid="key"): one entry for every kind of mark the last frame
// drew, and none for what it did not (the world view reports the marks it drew, by name).
// Each entry is [data-key] with a small picture drawn like the mark and a word. It lies over
// the canvas's lower right corner and folds away (a <details>); on a narrow or a short view it
// starts folded.

import { BASIN_PALETTE, CIRCLE_COLORS, CONTROLLER_STYLES, OVER_LIMIT, SELECTED_BAND, ZONE_PALETTE, hatchColor, robotColor, swatch } from '../../colors.js';

/** Entries that take a whole row of the key. */
const WIDE = ['robots', 'basin', 'paths', 'own-circle', 'zones-hatched'];
/** Robots listed with a chip each; more are summed up. */
const CHIPS = 10;
const svg = (body, w = 26) => `<svg width="${w}" height="14" viewBox="0 0 ${w} 14" aria-hidden="true">${body}</svg>`;
const line = (color, width = 2.5, dash = '', opacity = 1) => svg(`<line x1="2" y1="7" x2="24" y2="7" stroke="${color}" stroke-width="${width}" stroke-linecap="round" ${dash ? `stroke-dasharray="${dash}"` : ''} opacity="${opacity}"/>`);
const ring = (color, dash = '') => svg(`<circle cx="13" cy="7" r="5.5" fill="none" stroke="${color}" stroke-width="1.5" ${dash ? `stroke-dasharray="${dash}"` : ''}/>`);
const pose = (color, dash) => svg(`<circle cx="8" cy="7" r="5" fill="none" stroke="${color}" stroke-width="1.6" ${dash ? 'stroke-dasharray="2 2"' : ''}/><line x1="8" y1="7" x2="22" y2="7" stroke="${color}" stroke-width="1.6"/><circle cx="8" cy="7" r="1.6" fill="${color}"/>`);
const dart = (fill, stroke) => svg(`<path d="M21 7 L7 2.5 L9.5 7 L7 11.5 Z" fill="${fill}" stroke="${stroke}" stroke-width="1.2"/>`);
const cells = (palette) => [1, 2, 3].map((c) => `<i class="cell" data-code="${c}" data-color="${swatch(palette, c)}"></i>`).join('');
/** Zone `code`'s swatch as drawn over a basin map (MapJob.hatched): 1 clear, 2 ╱, 3 ╳. */
const hatch = (code) => {
  const color = hatchColor(ZONE_PALETTE, code);
  const rising = code >= 2 ? `<path d="M1 13 L11 3 M1 8 L6 3 M6 13 L11 8" stroke="${color}" stroke-width="1"/>` : '';
  const falling = code === 3 ? `<path d="M1 3 L11 13 M1 8 L6 13 M6 3 L11 8" stroke="${color}" stroke-width="1"/>` : '';
  return svg(`<rect x="1" y="3" width="10" height="10" fill="none" stroke="#8a8f9c" stroke-width="0.8"/>${rising}${falling}`, 12);
};
const escape = (text) => String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
const ramp = '<span class="ramp"></span><span class="ramp-labels"><span>0</span><span>1</span><span class="over">&gt;1</span></span>';

/**
 * The key's entries for the marks drawn (`drawn`, a Set of names the world view reports) in
 * `state`: [{ key, html }] in reading order. Names: paths, over, future, robots, start,
 * controllers, circles, goal, ig, reference, geometry (e), z1, theta, alpha, zones, basin.
 */
export function entries(state, drawn) {
  const out = [];
  const add = (key, html) => out.push({ key, html });
  const byRobot = state.show.colors === 'robot';
  const groups = state.results?.groups ?? [];
  const shown = state.results?.plan.shown ?? 0;
  if (drawn.has('paths')) {
    if (byRobot) add('paths', `${line(robotColor(0))}<span>path: its robot's colour</span>`);
    else add('paths', `<span class="k-ramp">${ramp}</span><span>path |κ|/κ<sub>max</sub></span>`);
  }
  if (drawn.has('selected')) add('selected', `${line(SELECTED_BAND, 8)}<span>the selected run</span>`);
  if (drawn.has('over')) add('over', `${line(OVER_LIMIT, 4)}<span>over κ<sub>max</sub></span>`);
  if (drawn.has('future')) add('future', `${line(byRobot ? robotColor(0) : 'rgb(33,145,140)', 2.5, '', 0.4)}<span>still to come</span>`);
  if (drawn.has('robots')) {
    const chips = Array.from({ length: Math.min(shown, CHIPS) }, (_, i) => `<i class="chip" data-color="${robotColor(i)}">${i}</i>`).join('');
    add('robots', `${dart(robotColor(0), '#111')}<span>robot${shown > 1 ? 's' : ''} ${chips}${shown > CHIPS ? ` … ${shown} (colours repeat)` : ''}</span>`);
  }
  if (drawn.has('start')) add('start', `${pose(robotColor(0), false)}<span>start (drag dot or tip)</span>`);
  if (drawn.has('controllers') && groups.length > 1) {
    for (const g of groups.slice(1)) {
      const st = CONTROLLER_STYLES[g.controller] ?? CONTROLLER_STYLES.kim_minor;
      add(`controller-${g.controller}`, `${line(st.color, 2, st.dash.join(' '))}<span>${escape(g.name)}</span>`);
    }
  }
  if (drawn.has('goal')) add('goal', `${pose('#111', false)}<span>goal</span>`);
  if (drawn.has('ig')) add('ig', `${pose('#555', true)}<span>IG: intermediate goal</span>`);
  if (drawn.has('reference')) add('reference', `${dart('rgba(60,60,60,0.35)', '#444')}<span>reference R, its path dashed</span>`);
  if (drawn.has('circles')) {
    // On a leg to an intermediate goal they are that goal's (a small view's labels say I, II only).
    add('circle-I', `${ring(CIRCLE_COLORS.I, '3 2')}<span>manifold Circle I${drawn.has('circles-at-ig') ? ' (the IG\'s)' : ''}</span>`);
    add('circle-II', `${ring(CIRCLE_COLORS.II, '3 2')}<span>Circle II</span>`);
  }
  if (drawn.has('geometry')) add('geometry', `${svg('<line x1="2" y1="7" x2="24" y2="7" stroke="#1d2330" stroke-width="1.5"/>')}<span>e: robot to R</span>`);
  if (drawn.has('z1')) add('z1', `${svg('<line x1="2" y1="7" x2="24" y2="7" stroke="#d1495b" stroke-width="4" opacity="0.8"/>')}<span>z<sub>1</sub>: gap to the manifold circle</span>`);
  if (drawn.has('own-circle')) add('own-circle', `${ring('#5b6170', '8 4 2 4')}<span>its own circle through R (kept once z<sub>2</sub> = 0)</span>`);
  if (drawn.has('theta')) add('theta', `${svg('<path d="M6 13 A11 11 0 0 1 17 2" fill="none" stroke="#2a7ab0" stroke-width="2"/>')}<span>θ at R</span>`);
  if (drawn.has('alpha')) add('alpha', `${svg('<path d="M6 13 A11 11 0 0 1 17 2" fill="none" stroke="#e07b00" stroke-width="2"/>')}<span>α at the robot</span>`);
  if (drawn.has('zones') && drawn.has('basin')) add('zones-hatched', `<span class="cells">${[1, 2, 3].map(hatch).join('')}</span><span>Zone 1, 2, 3, over every start heading (hatched over the basin map, which is for one heading)</span>`);
  else if (drawn.has('zones')) add('zones', `<span class="cells">${cells(ZONE_PALETTE)}</span><span>Zone 1, 2, 3</span>`);
  if (drawn.has('basin')) {
    const stale = state.basinMap?.stale ? ' <b class="stale">stale</b>' : '';
    add('basin', `<span class="cells">${cells(BASIN_PALETTE)}</span><span>basin: converged within limits, over a limit, not converged${stale}</span>`);
  }
  return out;
}

export function mountKey(lab) {
  const { root } = lab;
  const box = root.querySelector('[data-testid="key"]');
  const list = box.querySelector('.key-list');
  let shown = '';
  let folded = false;

  /** Shows the entries for `drawn` in `state` (called by the world view after each frame);
   *  true when the key was hidden before and shows now. */
  function render(state, drawn) {
    const items = entries(state, drawn);
    const html = items.map((e) => `<li data-key="${e.key}"${WIDE.includes(e.key) ? ' class="wide"' : ''}>${e.html}</li>`).join('');
    if (html === shown) return false;
    const appears = box.hidden && items.length > 0;
    shown = html;
    list.innerHTML = html; // the constants above, and the controllers' labels escaped
    // Colours as properties (the page's CSP allows no inline style attributes).
    for (const el of list.querySelectorAll('[data-color]')) el.style.setProperty('--c', el.dataset.color);
    box.hidden = items.length === 0;
    if (!folded) {
      folded = true;
      // Folded where it would cover much of the view: a phone, or a short view (a
      // projector's 1280 x 720 at 150 %, where the open key took 40 % of it).
      const view = box.parentElement;
      box.open = view.clientWidth >= 560 && view.clientHeight >= 360;
    }
    return appears;
  }

  return { render };
}
