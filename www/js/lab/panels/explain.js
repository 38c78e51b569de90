// The note next to the canvas (data-testid="explain", data-preset naming the note): what the
// preset the document started from shows, what to watch and what to try (lab/lessons.js).
// Once the document is edited the note stays, marked as edited; a document that came from
// no preset gets the general note.

import { CUSTOM_NOTE, PRESET_NOTES } from '../lessons.js';

export function mountExplain(lab) {
  const { root, store } = lab;
  const box = root.querySelector('[data-testid="explain"]');
  let shown = null;

  store.subscribe(['base', 'preset'], (state) => {
    const name = PRESET_NOTES[state.base] ? state.base : 'custom';
    const edited = name !== 'custom' && state.preset !== state.base;
    const key = `${name} ${edited}`;
    if (shown === key) return;
    shown = key;
    const note = PRESET_NOTES[name] ?? CUSTOM_NOTE;
    box.dataset.preset = name;
    // The note is this module's own static markup (lessons.js), never user input.
    box.innerHTML = `<h3>${note.title}${edited ? ' <small>(edited)</small>' : ''}</h3>
      <p>${note.shows}</p><p><b>Watch:</b> ${note.watch}</p>
      <p class="try-head"><b>Try:</b></p><ul>${note.try.map((t) => `<li>${t}</li>`).join('')}</ul>`;
  });
}
