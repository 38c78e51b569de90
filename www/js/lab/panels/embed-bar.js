// The embed bar, beside the play controls of an element that shows no parameter panel (an
// iframe's `?embed=1`, or an element in someone's notes): the way out, a link that opens the
// full lab with the scenario shown, at the moment shown, and the way back, "reset to link",
// which loads the scenario the element was opened with (state.linked: its `scenario` attribute or the share
// link) again after drags and key presses moved it. The full lab's toolbar has its own
// "Reset to link" (panels/history.js); both call the element's resetToLink().

import { labLink } from './share.js';

export function mountEmbedBar(lab) {
  const { root, store } = lab;
  const reset = root.querySelector('[data-testid="reset-link"]');
  const open = root.querySelector('[data-testid="open-lab"]');

  reset.addEventListener('click', () => lab.resetToLink());

  const shown = (state) => !state.ui.controls.has('parameters');
  store.subscribe(['ui', 'doc', 'linked'], (state) => {
    reset.hidden = !shown(state) || !state.linked;
    open.hidden = !shown(state);
    if (shown(state)) reset.disabled = !state.linked || JSON.stringify(state.doc) === JSON.stringify(state.linked);
  }, { paced: true });
  // The full lab opens at the moment shown (lab/moment.js), as a share link does; the
  // scenario's part is written once per scenario, not at every frame of a playback.
  let written = { doc: null, link: '' };
  store.subscribe(['ui', 'results', 'shownMoment'], (state) => {
    const doc = state.results?.doc;
    if (!shown(state) || !doc) return; // (the full lab: nothing here to keep up with)
    if (written.doc !== doc) written = { doc, link: labLink(doc) };
    const href = written.link + state.shownMoment;
    if (open.getAttribute('href') !== href) open.setAttribute('href', href);
  }, { paced: true });
}
