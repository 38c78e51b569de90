// Core's warnings about valid but absurd values (κmax = 1e-9, k2 = 1000; wasm `warnings()`,
// computed by the simulation worker with each plan), in the panel's words: each shown next to its panel field as
// data-testid="field-warning" data-field=<document path>, the input marked (class warned,
// aria-describedby the warning); one whose field has no input is listed at the top of the
// panel (data-testid="warnings"). They never stop a run.

import { describedBy, inPanelWords, inputFor } from '../fields.js';

export function mountWarnings(lab) {
  const { root, store } = lab;
  const general = root.querySelector('[data-testid="warnings"]');
  let shown = []; // [{ el, input }]
  let key = '';

  store.subscribe(['warnings', 'doc', 'results'], (state) => {
    const next = JSON.stringify(state.warnings) + (state.results?.edit ?? '');
    if (next === key) return;
    key = next;
    for (const { el, input } of shown) {
      el.remove();
      if (input) {
        input.classList.remove('warned');
        describedBy(input, el.id, false);
      }
    }
    shown = [];
    const loose = [];
    state.warnings.forEach((w, k) => {
      const input = inputFor(root, w.field, state.doc);
      const el = document.createElement('p');
      el.className = 'field-warning';
      el.dataset.testid = 'field-warning';
      el.dataset.field = w.field;
      el.id = `warning-${k}`;
      const message = inPanelWords(root, w.message, state.doc);
      el.textContent = input ? `⚠ ${message}` : `⚠ ${w.field}: ${message}`;
      if (input) {
        input.closest('label').after(el);
        input.classList.add('warned');
        describedBy(input, el.id, true);
      } else loose.push(el);
      shown.push({ el, input });
    });
    general.replaceChildren(...loose);
    general.hidden = !loose.length;
  }, { paced: true });
}
