// What the element's `controls` and `preset` attributes ask for: the panels to show and the
// preset to open, and what to say of words that name none (with the likely typo's meaning).

import { PANELS } from './template.js';

/** Which panels an element shows, from its `controls` and `embed` attributes: the default
 *  set when `controls` is absent, empty or names no panel (see `unknownControls`). */
export function controlsOf(el) {
  const given = el.getAttribute('controls');
  const words = (given ?? '').split(/\s+/).filter((w) => w === 'all' || PANELS.includes(w));
  if (!words.length) return new Set(el.hasAttribute('embed') ? ['transport'] : PANELS);
  return new Set(words.includes('all') ? PANELS : words);
}

/** The edits (a transposition counts once) that make `a` into `b`, from 3 on reported as 3. */
function distance(a, b) {
  if (Math.abs(a.length - b.length) > 2) return 3;
  const d = Array.from({ length: a.length + 1 }, (_, i) => [i, ...Array(b.length).fill(0)]);
  for (let j = 1; j <= b.length; j++) d[0][j] = j;
  for (let i = 1; i <= a.length; i++) {
    for (let j = 1; j <= b.length; j++) {
      d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return Math.min(3, d[a.length][b.length]);
}

/** The name of `names` that `word` is likely a typo of (at most two edits, the nearest
 *  first): "transprot" is transport, "fgi6" fig6. */
function likely(word, names) {
  const w = word.toLowerCase();
  let best = null, bestD = 3;
  for (const n of names) {
    const d = distance(w, n);
    if (d < bestD) [best, bestD] = [n, d];
  }
  return best;
}

/** The words of `controls` that name no panel, each with the panel it is likely a typo of. */
function unknownControls(el) {
  return (el.getAttribute('controls') ?? '').split(/\s+/).filter((w) => w && w !== 'all' && !PANELS.includes(w))
    .map((w) => ({ word: w, like: likely(w, PANELS) }));
}

/** What the element says of `controls` words that name no panel, or null when there are none:
 *  `"transprot" (did you mean transport?) names no panel; the panels: transport, ...`. */
export function controlsMessage(el) {
  const unknown = unknownControls(el);
  if (!unknown.length) return null;
  const words = unknown.map(({ word, like }) => `"${word}"${like ? ` (did you mean ${like}?)` : ''}`).join(', ');
  return `${words} ${unknown.length > 1 ? 'name' : 'names'} no panel; the panels: ${PANELS.join(', ')}, or all`;
}

/** The preset the `preset` attribute names (of `names`), read without case or surrounding
 *  space: `{ name }`, or `{ message }` saying it names none (with the one it is likely a typo of). */
export function presetOf(value, names) {
  const name = value.trim().toLowerCase();
  if (names.includes(name)) return { name };
  const like = likely(name, names);
  // (Said the same for the attribute and for a link's ?preset=, which sets it.)
  return { message: `No preset is named "${value}"${like ? ` (did you mean ${like}?)` : ''}: the presets are ${names.join(', ')}` };
}
