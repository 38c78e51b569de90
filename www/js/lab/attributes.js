// What the element's `controls` attribute asks for: the panels to show, and what to say of
// the words that name none (with the panel each is likely a typo of).

import { PANELS } from './template.js';

/** Which panels an element shows, from its `controls` and `embed` attributes: the default
 *  set when `controls` is absent, empty or names no panel (see `unknownControls`). */
export function controlsOf(el) {
  const given = el.getAttribute('controls');
  const words = (given ?? '').split(/\s+/).filter((w) => w === 'all' || PANELS.includes(w));
  if (!words.length) return new Set(el.hasAttribute('embed') ? ['transport'] : PANELS);
  return new Set(words.includes('all') ? PANELS : words);
}

/** The words of `controls` that name no panel, each with the panel it is likely a typo of. */
function unknownControls(el) {
  const near = (a, b) => {
    // Edit distance at most 2 (a transposition counts once): "transprot", "sumaries".
    if (Math.abs(a.length - b.length) > 2) return false;
    const d = Array.from({ length: a.length + 1 }, (_, i) => [i, ...Array(b.length).fill(0)]);
    for (let j = 1; j <= b.length; j++) d[0][j] = j;
    for (let i = 1; i <= a.length; i++) {
      for (let j = 1; j <= b.length; j++) {
        d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
        if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
    return d[a.length][b.length] <= 2;
  };
  return (el.getAttribute('controls') ?? '').split(/\s+/).filter((w) => w && w !== 'all' && !PANELS.includes(w))
    .map((w) => ({ word: w, like: PANELS.find((p) => near(w.toLowerCase(), p)) }));
}

/** What the element says of `controls` words that name no panel, or null when there are none:
 *  `"transprot" (did you mean transport?) names no panel; the panels: transport, ...`. */
export function controlsMessage(el) {
  const unknown = unknownControls(el);
  if (!unknown.length) return null;
  const words = unknown.map(({ word, like }) => `"${word}"${like ? ` (did you mean ${like}?)` : ''}`).join(', ');
  return `${words} ${unknown.length > 1 ? 'name' : 'names'} no panel; the panels: ${PANELS.join(', ')}, or all`;
}
