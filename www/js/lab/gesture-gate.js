// Whether a gesture over the world view moves the view or the host page. In the full lab (an
// element showing its parameter panel) beside its panel, the view takes every gesture.
// Embedded (an iframe, or an element in course notes), the page comes first, as it would over
// any figure:
//
// - a plain mouse wheel scrolls the page; it zooms the view with Ctrl or ⌘ held, or once the
//   view was clicked (until the pointer leaves it);
// - a one-finger vertical swipe scrolls the page (the view's touch-action is pan-y), so a
//   reader on a phone is never stuck on a lab that fills the screen, and one finger does not
//   pan the view; a pinch still zooms it, and a tap on the view gives it every touch gesture
//   until the focus leaves it (a tap elsewhere). A swipe that starts on a robot's handle
//   scrolls the page too (Fig. 5's 16 handles cover much of a phone's view): a handle is
//   dragged with one finger sideways, or any way once the view has the gestures.
//
// The full lab in one column (900 px wide or narrower, lab.css's breakpoint: a phone, a
// tablet upright) is a long page, and the view fills most of its first screen: there too a
// one-finger swipe on the view scrolls the page until a tap gives the view the gestures, but
// a robot's handle takes one finger any way at once (dragging robots is what the full lab is
// for). The mouse wheel zooms the full lab's view at any width.
//
// A gesture given to the page shows a short hint saying how to give it to the view.

const HINT_MS = 1500;
const WHEEL_HINT = 'Ctrl + scroll (⌘ + scroll on a Mac) to zoom, or click the view first';
const TOUCH_HINT = 'A swipe here scrolls the page: tap the view to pan it and drag robots freely';
const COLUMN_HINT = 'A swipe here scrolls the page: tap the view to pan it';

export function mountGestureGate(lab) {
  const { root, store } = lab;
  const wrap = root.querySelector('.world-wrap');
  const canvas = root.querySelector('canvas.world');
  const hint = root.querySelector('[data-testid="wheel-hint"]');
  const embedded = () => !store.state.ui.controls.has('parameters');
  let wheelActive = false;
  let timer = 0;

  const hide = () => {
    clearTimeout(timer);
    hint.hidden = true;
  };
  const show = (text) => {
    hint.textContent = text;
    hint.hidden = false;
    clearTimeout(timer);
    timer = setTimeout(hide, HINT_MS);
  };
  // Touch: the page pans until a tap on the view gives it the gestures, which it keeps while
  // the focus stays in it (a handle touched on the way to a scroll does not give them).
  let viewHas = false;
  let column = false; // the full lab in one column
  const gated = () => embedded() || column;
  const touchMode = () => {
    wrap.classList.toggle('page-pans', gated() && !viewHas);
    wrap.classList.toggle('handles-pan', embedded());
  };
  store.subscribe(['ui'], touchMode);
  // (lab.css sets --one-column in its one-column container query.)
  const labBox = root.querySelector('.lab');
  new ResizeObserver(() => {
    const now = getComputedStyle(labBox).getPropertyValue('--one-column').trim() === '1';
    if (column === now) return;
    column = now;
    touchMode();
  }).observe(lab);
  canvas.addEventListener('pointerup', (ev) => {
    if (ev.pointerType !== 'touch' || !gated()) return;
    viewHas = true;
    wrap.focus({ preventScroll: true });
    touchMode();
  });
  wrap.addEventListener('focusout', () => queueMicrotask(() => {
    if (wrap.contains(root.activeElement)) return;
    viewHas = false;
    touchMode();
  }));
  // The browser took a swipe for the page: say how to give it to the view.
  wrap.addEventListener('pointercancel', (ev) => {
    if (ev.pointerType === 'touch' && wrap.classList.contains('page-pans')) show(embedded() ? TOUCH_HINT : COLUMN_HINT);
  }, true);
  // Capture: a press on a handle (which keeps its events to itself) counts too.
  wrap.addEventListener('pointerdown', () => {
    wheelActive = true;
    hide();
  }, true);
  wrap.addEventListener('pointerleave', (ev) => {
    if (ev.pointerType !== 'touch') wheelActive = false;
  });

  return {
    /** True if a one-finger touch drag on the view pans it (else the page has the swipe). */
    touchPans: () => !wrap.classList.contains('page-pans'),
    /** True if wheel event `ev` over the view should zoom it (the world view then prevents the scroll). */
    zooms(ev) {
      if (!embedded() || ev.ctrlKey || ev.metaKey || wheelActive) return true;
      show(WHEEL_HINT);
      return false;
    },
  };
}
