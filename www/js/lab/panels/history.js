// Undo, redo, "Reset to preset" and "Reset to link", in the toolbar above the canvas. Reset
// to preset loads the preset the document started from (state.base); reset to link the
// document the element was opened with from a share link or its `scenario` attribute
// (state.linked, through the element's resetToLink()), and is shown only when there is one
// and it is not the preset Reset to preset gives.
// Both are edits: undo brings back the document before them. (The embed bar has its own
// "reset to link" for an element without this toolbar.)

import { PRESETS } from '../../scenario.js';

export function mountHistory(lab) {
  const { root, store } = lab;
  const $ = (id) => root.querySelector(`[data-testid="${id}"]`);
  const undo = $('undo'), redo = $('redo'), preset = $('reset-to-preset'), link = $('reset-to-link');

  undo.addEventListener('click', () => lab.undo());
  redo.addEventListener('click', () => lab.redo());
  preset.addEventListener('click', () => {
    const { base } = store.state;
    if (PRESETS[base]) lab.loadPreset(base);
  });
  link.addEventListener('click', () => {
    if (store.state.linked) lab.resetToLink();
  });

  store.subscribe(['history', 'base', 'linked', 'doc'], (state) => {
    undo.disabled = !state.history.past.length;
    redo.disabled = !state.history.future.length;
    preset.disabled = !PRESETS[state.base];
    preset.title = PRESETS[state.base] ? `Back to the preset: ${PRESETS[state.base].name}` : 'This scenario did not start from a preset';
    // (A link that is a preset as it stands, `?preset=fig6`, is what Reset to preset gives.)
    link.hidden = !state.linked || (state.base in PRESETS && JSON.stringify(state.linked) === JSON.stringify(PRESETS[state.base]));
  }, { paced: true });
}
