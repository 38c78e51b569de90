// On a phone (an element narrower than 900 px) the full lab is one long column: the view,
// the phase portrait, the law, the runs, then the parameters four screens down, then the
// plots. A row of links under the view jumps to each section, and a "↑ View" button, shown
// while the view is scrolled out of sight, brings it back: a student changes v_max and
// watches the robots at once. Both are the full lab's (data-panel="parameters"), and a
// link to a section that is not shown (hidden, or a panel the `controls` attribute leaves
// out: data-off) is hidden; it is mounted after the element marks those (lab-element.js).

/** The section a link jumps to: the element of data-testid its `data-to` names. */
const target = (root, id) => root.querySelector(`[data-testid="${id}"]`);
const shown = (el) => Boolean(el) && !el.closest('[hidden], [data-off]');

export function mountJump(lab) {
  const { root, store } = lab;
  const bar = root.querySelector('[data-testid="jump"]');
  const back = root.querySelector('[data-testid="jump-view"]');
  const stage = root.querySelector('.stage');
  const behavior = () => (matchMedia('(prefers-reduced-motion: reduce)').matches ? 'auto' : 'smooth');
  const links = [...bar.querySelectorAll('button[data-to]')];
  // The focus goes with the jump (the section takes it, tabindex -1), so that Tab goes on
  // from there; the tabindex goes with the focus, so a later click in the section does not
  // focus it.
  const go = (el) => {
    if (!el) return;
    if (!el.hasAttribute('tabindex')) {
      el.setAttribute('tabindex', '-1');
      el.addEventListener('blur', () => el.removeAttribute('tabindex'), { once: true });
    }
    el.focus({ preventScroll: true });
    if (Math.abs(el.getBoundingClientRect().top) < 2) return;
    el.scrollIntoView({ block: 'start', behavior: behavior() });
    // A section the scroll passes may grow as it comes into view (a panel drawn once it is
    // seen): where the scroll ends, the target is brought to the top again.
    const asked = performance.now();
    document.addEventListener('scrollend', () => {
      if (performance.now() - asked < 3000 && Math.abs(el.getBoundingClientRect().top) > 2) el.scrollIntoView({ block: 'start' });
    }, { once: true });
  };
  for (const b of links) b.addEventListener('click', () => go(target(root, b.dataset.to)));
  back.addEventListener('click', () => go(stage));
  // (After the panels of an edit are drawn: the law's section waits for the runs.)
  store.subscribe(['results', 'ui'], () => {
    for (const b of links) {
      const off = !shown(target(root, b.dataset.to));
      if (b.hidden !== off) b.hidden = off;
    }
  });
  // Shown once less than half of the view is on screen.
  new IntersectionObserver(([entry]) => {
    back.hidden = entry.intersectionRatio >= 0.5;
  }, { threshold: [0, 0.5, 1] }).observe(root.querySelector('canvas.world'));
}
