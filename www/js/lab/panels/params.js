// The parameter panel: the preset, every field of the document the panel edits (named by
// its document path), the compared controllers, and add/remove robot. A field shows the
// document's value or, where the document leaves it out, the value in force (the plan's
// settings, core's defaults) once that document's runs are in. The field an error names is
// marked invalid; an emptied field that was refused stays empty.
//
// A number field refuses with a word what the browser would drop without one: a character
// that cannot be part of a number (Chromium ignores the key), and text that is no number
// as a whole (`1e`, `1e+`: the browser reports an empty value, which would have reset the
// field to its default). Either leaves the document, and what the field shows, as they were.
// A decimal comma typed is the point it means ("3,5" read 35: the browser dropped the comma).

import { PRESETS, getField } from '../../scenario.js';
import { addRobot, compareWith, docPath, primary, removeRobot, setField } from '../edits.js';
import { fieldOf } from '../fields.js';

/** What a number field's typing may insert: the characters of a decimal number. */
const NUMBER_TEXT = /^[0-9eE.+-]*$/;

export function mountParams(lab) {
  const { root, store } = lab;
  const panel = root.querySelector('[data-testid="panel"]');
  const preset = root.querySelector('[data-testid="preset"]');
  const fields = () => [...panel.querySelectorAll('[name]')].filter((el) => !el.name.startsWith('basin.') && !el.name.startsWith('show.'));

  preset.addEventListener('change', () => {
    if (PRESETS[preset.value]) lab.loadPreset(preset.value);
  });
  const refuse = (el, message) => lab.fail({ field: el.name, message, kind: 'typing' });
  // (The basin map's start heading too, which is no document field.)
  for (const el of panel.querySelectorAll('input[type="number"]')) {
    el.addEventListener('beforeinput', (e) => {
      const typed = e.data ?? e.dataTransfer?.getData('text/plain') ?? '';
      if (NUMBER_TEXT.test(typed)) return;
      e.preventDefault();
      // A decimal comma (a European keyboard's) is typed as the point it means, unless the
      // number has its point already ("3.5,2" read 3.52).
      if (typed === ',' && /^[^.eE]*$/.test(el.value) && document.execCommand('insertText', false, '.')) return;
      if (typed === ',') {
        refuse(el, `"," cannot be part of ${el.value}: a number has one decimal point, and no thousands separator (1000)`);
        return;
      }
      // (Letters come one key at a time: "abc" is refused at "a", at "b" and at "c".)
      const what = /^\p{L}$/u.test(typed) ? `a letter ("${typed}")` : `"${typed.slice(0, 20)}"`;
      refuse(el, `${what} cannot be part of a number: type digits, a point, a minus sign or an exponent (0.5, -2, 1e-3)`);
    });
    // A refusal while typing is over once the field is left with a number in it.
    el.addEventListener('blur', () => {
      if (store.state.error?.kind === 'typing' && store.state.error.field === el.name && !el.validity.badInput) store.update({ error: null });
    });
  }
  for (const el of fields()) {
    // What is typed and not yet committed keeps the field's own undo keys (lab/keys.js).
    el.addEventListener('input', () => { el.dataset.typed = 'true'; });
    el.addEventListener('change', () => {
      const { doc, results } = store.state;
      if (!doc) return;
      if (el.validity?.badInput) {
        const kept = getField(doc, docPath(doc, el.name)) ?? results?.plan.settings[el.name];
        refuse(el, `what is typed is not a number (0.5, -2 and 1e-3 are); the scenario keeps ${kept ?? 'its default'}`);
        return; // (still typed: not committed)
      }
      delete el.dataset.typed;
      if (el.name.startsWith('compare.')) {
        const types = fields().filter((f) => f.name.startsWith('compare.') && f.checked && !f.closest('[hidden]')).map((f) => f.name.slice(8));
        lab.edit(compareWith(doc, results?.plan, types), { field: 'controllers' });
        return;
      }
      const value = el.type === 'checkbox' ? el.checked : el.value;
      const summary = results?.groups[0].runs.find(Boolean)?.summary;
      const next = setField(doc, results?.plan, el.name, value, summary);
      // A change that leaves the document as it is (a field left again) is no edit: no undo step.
      if (JSON.stringify(next) === JSON.stringify(doc)) return;
      // An emptied number field leaves its value to core's default: the lab says so, and what it held.
      const emptied = typeof value === 'string' && value.trim() === '' ? getField(doc, docPath(doc, el.name)) : undefined;
      lab.edit(next, { field: el.name, emptied });
    });
  }
  root.querySelector('[data-testid="add-robot"]').addEventListener('click', () => store.state.doc && lab.edit(addRobot(store.state.doc), { field: 'starts' }));
  // "Remove robot" says which one it removes (the last: the others keep their numbers and
  // colours), and is off when one is left.
  const remove = root.querySelector('[data-testid="remove-robot"]');
  remove.addEventListener('click', () => store.state.doc && lab.edit(removeRobot(store.state.doc), { field: 'starts' }));
  store.subscribe(['doc'], ({ doc }) => {
    const n = doc?.starts?.length ?? 0;
    const text = n > 1 ? `Remove robot ${n - 1}` : 'Remove robot';
    if (remove.textContent !== text) remove.textContent = text;
    remove.disabled = n <= 1;
    remove.title = n <= 1 ? 'A scenario keeps at least one robot' : `Remove robot ${n - 1}, the last one (the others keep their numbers)`;
  });

  const show = (state) => {
    const { doc, results } = state;
    if (!doc) return;
    if (preset.value !== state.preset) preset.value = state.preset;
    const settings = results?.plan.settings ?? {};
    const inForce = (name) => settings[name];
    const c = primary(doc);
    const manual = c.k1 != null || c.k2 != null;
    const context = new Set([inForce('task.type') ?? doc.task?.type, doc.task?.path?.type, inForce('actuator.type') ?? doc.actuator?.type]);
    if (manual) context.add('manual');
    const gains = results?.groups[0].runs.find(Boolean)?.summary;
    const settled = results?.edit === state.edit;
    // A request stopped by the work budget names `sim`, but no input of it is at fault: its
    // message says what to change, and the values core warns about carry their ⚠.
    const bad = state.error?.edit === state.edit && state.error.field && state.error.kind !== 'budget' ? fieldOf(state.error.field, doc) : '';
    for (const el of fields()) {
      const name = el.name;
      let value;
      // Where the document leaves a field out, the value in force is known once the runs of
      // this very document are in: until then (or after it was refused) the field keeps what
      // it shows, an emptied one empty, not the value in force of the document before.
      let known = true;
      if (name === 'gains.manual') value = manual;
      else if (name.startsWith('compare.')) value = (doc.controllers ?? []).slice(1).some((x) => x.type === name.slice(8));
      else {
        value = getField(doc, docPath(doc, name));
        if (value == null && !settled) {
          known = false;
        } else {
          if (value == null && name === 'controller.k1') value = gains?.k1;
          if (value == null && name === 'controller.k2') value = gains?.k2;
          if (value == null) value = inForce(name);
        }
      }
      if (known && el.type === 'checkbox') {
        if (el.checked !== Boolean(value)) el.checked = Boolean(value);
      } else if (known && !(root.activeElement === el && el.dataset.typed) && !(bad && bad === name)) {
        // (A focused field is rewritten once what it holds is committed: after Enter, an
        // undo from it shows the value it brought back.)
        const text = value == null ? '' : typeof value === 'number' ? String(+value.toPrecision(6)) : String(value);
        if (el.value !== text) el.value = text;
        delete el.dataset.typed;
      }
      const invalid = Boolean(bad) && (bad === name || bad.startsWith(`${name}.`));
      if (invalid !== el.classList.contains('invalid')) {
        if (invalid) el.setAttribute('aria-invalid', 'true'); else el.removeAttribute('aria-invalid');
        el.classList.toggle('invalid', invalid);
      }
    }
    // A whole block at fault (`sim`, `limits`) marks its fieldset.
    for (const fs of panel.querySelectorAll('[data-block]')) {
      const blocks = fs.dataset.block.split(' ');
      const invalid = Boolean(bad) && blocks.includes(bad.split('.')[0]) && !fs.querySelector('.invalid');
      if (fs.classList.contains('invalid') !== invalid) fs.classList.toggle('invalid', invalid);
    }
    for (const row of panel.querySelectorAll('[data-for]')) {
      const hidden = !row.dataset.for.split(' ').some((k) => context.has(k));
      if (row.hidden !== hidden) row.hidden = hidden;
    }
  };
  store.subscribe(['doc', 'results', 'preset', 'error'], show, { paced: true });
  // A field is not rewritten while it has the focus: once left, it shows the value in force
  // (an emptied one its default, committed with Enter before the answer came).
  panel.addEventListener('focusout', () => queueMicrotask(() => show(store.state)));
}
