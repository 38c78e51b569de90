// Messages: the newest edit's error (or the starts it lost) in the role=alert element, and
// notes that are not errors (a capped scenario; the newest edit's own note, store `note`) in
// a role=status element. Always text,
// never markup: a message may quote a share link. An error whose field is a panel input
// is led by where that input is, in the panel's own words ("κmax [1/m] under Limits: must
// be > 0, got -1 (marked in the panel; limits.kappa_max in the scenario document)"), the
// document's name last, for those who write scenario files; the input itself is marked
// invalid by the parameter panel.

import { inPanelWords, inputFor, labelOf } from '../fields.js';

export function mountAlert(lab) {
  const { root, store } = lab;
  const alert = root.querySelector('[data-testid="alert"]');
  const notice = root.querySelector('[data-testid="notice"]');
  store.subscribe(['error', 'notice', 'note', 'edit'], (state) => {
    const e = state.error;
    // Led by the field's place in the panel when it has an input there, its document path
    // after; the other fields it mentions named as the panel names them. A request the work
    // budget stopped is about the whole integration (`sim`, no one input): its message stands
    // alone. When the scenario that failed is not the one drawn, the alert says so (a link
    // refused for Fig. 5 says that itself).
    const field = e?.field && e.edit === state.edit ? inputFor(root, e.field, state.doc) : null;
    let text = '';
    if (field) text = `${labelOf(field)}: ${inPanelWords(root, e.message, state.doc)} (marked in the panel; ${e.field} in the scenario document)`;
    else if (e?.kind === 'budget') text = inPanelWords(root, e.message.replace(/^./, (c) => c.toUpperCase()), state.doc);
    else text = e?.text ?? '';
    if (text && e.kind !== 'typing' && !e.fallback && state.results && state.results.edit < e.edit) {
      text = `${text.replace(/\.$/, '')}. The picture shows the last scenario that ran.`;
    }
    if (alert.textContent !== text) alert.textContent = text;
    alert.hidden = !text;
    // The plan's notes, and the newest edit's own (lab/store.js, `note`).
    const notes = [state.notice, state.note?.edit === state.edit ? state.note.text : ''].filter(Boolean).join(' ');
    if (notice.textContent !== notes) notice.textContent = notes;
    notice.hidden = !notes;
  });
}
