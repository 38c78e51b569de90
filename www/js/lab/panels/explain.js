// The note next to the canvas (data-testid="explain", data-preset naming the note): what the
// preset the document started from shows, what to watch and what to try (lab/lessons.js).
// Once the document is edited the note stays, marked as edited; a document that came from
// no preset gets the general note. Embedded without the parameter panel, the experiments are
// pointed to the full lab.

import { CUSTOM_NOTE, PRESET_NOTES } from '../lessons.js';

export function mountExplain(lab) {
  const { root, store } = lab;
  const box = root.querySelector('[data-testid="explain"]');
  let shown = null;

  store.subscribe(['base', 'preset', 'ui'], (state) => {
    const name = PRESET_NOTES[state.base] ? state.base : 'custom';
    const edited = name !== 'custom' && state.preset !== state.base;
    // The experiments edit the scenario with the parameter panel: without it (embedded), the
    // note says where they can be tried, as the κ note does.
    const panel = state.ui.controls.has('parameters');
    const key = `${name} ${edited} ${panel}`;
    if (shown === key) return;
    shown = key;
    const note = PRESET_NOTES[name] ?? CUSTOM_NOTE;
    box.dataset.preset = name;
    // The note is this module's own static markup (lessons.js), never user input.
    box.innerHTML = `<h3>${note.title}${edited ? ' <small>(edited)</small>' : ''}</h3>
      <p>${note.shows}</p><p><b>Watch:</b> ${note.watch}</p>
      <p class="try-head"><b>Try${panel ? ':' : '</b> in the full lab (Full lab ↗), with its parameter panel<b>:'}</b></p><ul>${note.try.map((t) => `<li>${t}</li>`).join('')}</ul>`;
  });
}
