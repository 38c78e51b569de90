// Messages: the newest edit's error (or the starts it lost) in the role=alert element, and
// notes that are not errors (a capped scenario) in a role=status element. Always text,
// never markup: a message may quote a share link. An error whose field is a panel input
// also says where that input is, in the panel's own words ("κmax [1/m] under Limits");
// the input itself is marked invalid by the parameter panel.

import { inputFor, labelOf } from '../fields.js';

export function mountAlert(lab) {
  const { root, store } = lab;
  const alert = root.querySelector('[data-testid="alert"]');
  const notice = root.querySelector('[data-testid="notice"]');
  store.subscribe(['error', 'notice'], (state) => {
    const e = state.error;
    let text = e?.text ?? '';
    const field = e?.field && e.edit === state.edit ? inputFor(root, e.field, state.doc) : null;
    if (field) text += ` (the field ${labelOf(field)}, marked in the panel)`;
    if (alert.textContent !== text) alert.textContent = text;
    alert.hidden = !text;
    notice.textContent = state.notice;
    notice.hidden = !state.notice;
  });
}
