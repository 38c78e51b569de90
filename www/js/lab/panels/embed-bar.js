// The embed bar, beside the play controls of an element that shows no parameter panel (an
// iframe's `?embed=1`, or an element in someone's notes): the way out, a link that opens the
// full lab with the scenario shown, and the way back, "reset to link", which loads the
// scenario the element was opened with (state.linked: its `scenario` attribute or the share
// link) again after drags and key presses moved it. The full lab's toolbar has its own
// "Reset to link" (panels/history.js); both call the element's resetToLink().

import { labLink } from './share.js';

export function mountEmbedBar(lab) {
  const { root, store } = lab;
  const reset = root.querySelector('[data-testid="reset-link"]');
  const open = root.querySelector('[data-testid="open-lab"]');

  reset.addEventListener('click', () => lab.resetToLink());

  store.subscribe(['ui', 'doc', 'good', 'linked'], (state) => {
    const shown = !state.ui.controls.has('parameters');
    reset.hidden = !shown || !state.linked;
    open.hidden = !shown;
    if (!shown) return; // (the full lab: nothing here to keep up with a drag)
    reset.disabled = !state.linked || JSON.stringify(state.doc) === JSON.stringify(state.linked);
    if (state.good) {
      const href = labLink(state.good);
      if (open.getAttribute('href') !== href) open.setAttribute('href', href);
    }
  }, { paced: true });
}
