// What the lab says about one panel field, written under that field as well, where a reader
// who edits it is looking (on a phone the alert and the notes are a screen away, and on a
// wide screen the pinned panel stays beside plots scrolled far below them): the newest
// edit's error when it names a panel input (data-testid="field-error", red, beside the
// input marked invalid by panels/params.js), and an emptied field's note
// (data-testid="field-note", once that edit's runs are in). Each is the input's
// aria-describedby, so a screen reader reads it with the field. The alert and the note
// under the view say the same for the page as a whole (panels/alert.js).

import { describedBy, emptiedText, inPanelWords, inputFor } from '../fields.js';

export function mountFieldMessages(lab) {
  const { root, store } = lab;
  const make = (testid, id) => {
    const el = document.createElement('p');
    el.className = testid;
    el.dataset.testid = testid;
    el.id = id;
    return el;
  };
  const lines = [make('field-error', 'field-error'), make('field-note', 'field-note')];
  const at = new Map(); // line -> the input it is under

  /** Shows `line` with `text` under `input` (none: `line` taken away). */
  const place = (line, input, text) => {
    const was = at.get(line);
    if (was && was !== input) describedBy(was, line.id, false);
    if (!input || !text) {
      line.remove();
      at.delete(line);
      return;
    }
    if (line.textContent !== text) line.textContent = text;
    const row = input.closest('label');
    // Under the field's own warning, if it has one.
    let after = row;
    while (after.nextElementSibling?.classList.contains('field-warning')) after = after.nextElementSibling;
    if (after.nextElementSibling !== line) after.after(line);
    at.set(line, input);
    describedBy(input, line.id, true);
  };

  store.subscribe(['error', 'edit', 'emptied', 'results', 'doc', 'warnings'], (state) => {
    const e = state.error;
    const errorInput = e?.field && e.edit === state.edit && e.kind !== 'budget' ? inputFor(root, e.field, state.doc) : null;
    place(lines[0], errorInput, errorInput ? inPanelWords(root, e.message, state.doc) : '');
    const m = state.emptied;
    const noted = m && state.results?.edit === m.edit && !errorInput ? inputFor(root, m.field, state.doc) : null;
    place(lines[1], noted, noted ? emptiedText(m, state.results.plan.settings[m.field]).replace(/^./, (c) => c.toUpperCase()) : '');
  }, { paced: true });
}
