// When the mouse wheel zooms the world view. In the full lab (an element showing its
// parameter panel) it always does. Embedded (an iframe, or an element in course notes) a
// plain wheel scrolls the host page past the element, as any figure would; it zooms with
// Ctrl or ⌘ held, or once the view was clicked (until the pointer leaves it). A plain wheel
// over an embedded view shows a short hint saying so.

const HINT_MS = 1500;

export function mountWheelGate(lab) {
  const { root, store } = lab;
  const wrap = root.querySelector('.world-wrap');
  const hint = root.querySelector('[data-testid="wheel-hint"]');
  let active = false;
  let timer = 0;

  const hide = () => {
    clearTimeout(timer);
    hint.hidden = true;
  };
  // Capture: a press on a handle (which keeps its events to itself) counts too.
  wrap.addEventListener('pointerdown', () => {
    active = true;
    hide();
  }, true);
  wrap.addEventListener('pointerleave', () => { active = false; });

  return {
    /** True if wheel event `ev` over the view should zoom it (the world view then prevents the scroll). */
    zooms(ev) {
      if (store.state.ui.controls.has('parameters') || ev.ctrlKey || ev.metaKey || active) return true;
      hint.hidden = false;
      clearTimeout(timer);
      timer = setTimeout(hide, HINT_MS);
      return false;
    },
  };
}
