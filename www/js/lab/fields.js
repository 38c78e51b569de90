// The parameter panel's fields named by document paths: which panel input a path from an
// error or a warning belongs to, and how the panel labels it (for messages in the user's
// words: "κmax [1/m] under Limits").

/** The panel field a document path belongs to ('controllers[0].k1' -> 'controller.k1'). */
export function fieldOf(path, doc) {
  const p = path.replace(/\[(\d+)\]/g, '.$1');
  return doc?.controllers && p.startsWith('controllers.0.') ? `controller.${p.slice('controllers.0.'.length)}` : p;
}

/** The shown panel input for document path `path`, or null. */
export function inputFor(root, path, doc) {
  const name = fieldOf(path, doc);
  const el = root.querySelector(`[data-testid="panel"] [name="${CSS.escape(name)}"]`);
  return el && !el.closest('[hidden], [data-off]') ? el : null;
}

/** The text of `input`'s row ("κmax [1/m]"). */
function rowText(input) {
  const row = input.closest('label');
  return (row?.querySelector('span')?.textContent ?? row?.textContent ?? input.name).trim();
}

/** The name of `input` in its row, without unit or place ("κmax"). */
export const nameOf = (input) => rowText(input).replace(/\s*\[.*$/, '');

/** Core's ASCII names of the law's symbols, as the page writes them (not inside a path). */
const SYMBOLS = [
  [/\|kappa\|/g, '|κ|'], [/(?<![.\w])kappa_max\b/g, 'κmax'], [/(?<![.\w])v_max\b/g, 'vmax'], [/(?<![.\w])kappa_des\b/g, 'κdes'],
  [/(?<![.\w])v_des\b/g, 'vdes'], [/(?<![.\w])v_r\b/g, 'vr'], [/(?<![.\w])omega_r\b/g, 'ωr'], [/(?<![.\w])kappa\b/g, 'κ'], [/(?<![.\w])omega\b/g, 'ω'],
];

/**
 * `text` (core's message) in the page's words: the document paths it mentions that have a
 * panel input written as the panel names them ("1 / limits.kappa_max" -> "1 / κmax"; paths
 * without an input stay), and the law's symbols as the panel writes them ("v_max kappa_max"
 * -> "vmax κmax", "|kappa|" -> "|κ|", "v_des" -> "vdes").
 */
export function inPanelWords(root, text, doc) {
  const named = text.replace(/\b(?:limits|task|controller|actuator|sim)(?:\.[a-z_0-9]+)+\b/g, (path) => {
    const input = inputFor(root, path, doc);
    return input ? nameOf(input) : path;
  });
  return SYMBOLS.reduce((t, [ascii, greek]) => t.replace(ascii, greek), named);
}

/** How the panel labels `input`: its row's text and its fieldset's legend ("κmax [1/m] under Limits"). */
export function labelOf(input) {
  const text = rowText(input);
  const legend = input.closest('fieldset')?.querySelector('legend')?.textContent.trim();
  return legend ? `${text} under ${legend}` : text;
}

/**
 * What the panel offers against a request the work budget stopped, in its own words
 * ("shorten duration [s] under Actuator & integration, or remove robots"); '' when the
 * panel does not show those inputs (an embedded element), where core's advice in document
 * paths stands. Core's advice also names `sim.tolerance`, which the panel has no input for.
 */
export function budgetAdvice(root, doc) {
  const parts = [];
  const duration = inputFor(root, 'sim.duration', doc);
  if (duration) parts.push(`shorten ${labelOf(duration)}`);
  const remove = root.querySelector('[data-testid="remove-robot"]');
  if (remove && !remove.closest('[hidden], [data-off]') && (doc?.starts?.length ?? 0) > 1) parts.push('remove robots');
  return parts.length > 1 ? `${parts.slice(0, -1).join(', ')} or ${parts.at(-1)}` : parts.join('');
}

/** The undo keys as the reader's keyboard has them (lab/keys.js takes either). */
const UNDO_KEYS = /Mac|iPhone|iPad/.test(globalThis.navigator?.platform ?? '') ? '⌘Z' : 'Ctrl+Z';

/**
 * What the lab says after number field `field` (a panel name) was emptied and its value
 * `was` left to core: "vmax [m/s] under Limits was emptied: its default, 0.5, is in
 * force (Ctrl+Z or ↶ brings back 1)". `now` is the value in force after the edit (the plan's settings),
 * undefined where the plan does not carry it; a gain's default is the paper's rule. '' when
 * the panel does not show the field.
 */
export function emptiedNotice(root, doc, emptied, now) {
  const input = inputFor(root, emptied.field, doc);
  return input ? `${labelOf(input)} ${emptiedText(emptied, now)}` : '';
}

/** What emptiedNotice says after the field's label ("was emptied: its default, 0.5, is in
 *  force (...)."), which the line under the field shows alone. */
export function emptiedText({ field, was }, now) {
  const back = `${UNDO_KEYS} or ↶ brings back ${was}`;
  if (field === 'controller.k1' || field === 'controller.k2') return `was emptied: the paper's rule sets it (${back}).`;
  if (typeof now !== 'number') return `was emptied: its default is in force (${back}).`;
  const value = +now.toPrecision(6);
  return `was emptied: its default, ${value}, is in force (${value === was ? 'the value it had' : back}).`;
}

/** Adds (`on`) or removes the id `id` among the ids of `input`'s aria-describedby. */
export function describedBy(input, id, on) {
  const ids = (input.getAttribute('aria-describedby') ?? '').split(/\s+/).filter((x) => x && x !== id);
  if (on) ids.push(id);
  if (ids.length) input.setAttribute('aria-describedby', ids.join(' '));
  else input.removeAttribute('aria-describedby');
}
