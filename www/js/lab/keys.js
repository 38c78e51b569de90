// The lab's keyboard shortcuts (docs/scenario.md, *Hooks*): Space plays or pauses, ← and →
// step the display time by 0.1 s (Shift: 1 s) and pause, Ctrl+Z undoes the last edit,
// Ctrl+Shift+Z (or Ctrl+Y) redoes it; ⌘ for Ctrl on a Mac. On the time slider ↑ and ↓ step
// as → and ←, and Page Up and Page Down as Shift+→ and Shift+← (its own keys step 0.01 s).
//
// A key reaches an element when the focus is inside it, or when nothing is focused (the
// page's body), it is the only <pathmanifold-lab> on the page and it is the full lab (it
// shows its parameter panel: the page is the lab). Embedded in course notes, an element
// takes keys only once focused: Space pages down and Ctrl+Z undoes the reader's typing.
// Keys that mean something to the focused control keep that meaning (see ownsKeys): Space
// on the time slider plays. Ctrl+Z in a panel field that holds nothing typed since it was
// last committed (after Tab, say) undoes the lab's last edit, as the page's notes say.

/** Seconds one arrow press steps the display time (Shift: ten times as far). */
export const STEP_S = 0.1;

/** The time slider's own keys, as the steps they take: [direction, Shift's tenfold]. */
const SCRUB_KEYS = { ArrowUp: [1, false], ArrowDown: [-1, false], PageUp: [1, true], PageDown: [-1, true] };

/** True when the key belongs to the control it was typed in: a text field keeps every key
 *  (its own undo, its own cursor) but the undo keys while it holds nothing typed since it
 *  was committed (`data-typed`, panels/params.js), a slider (but the time's) or a select its arrows, a focused
 *  handle its arrows (they move it; Space plays there), a button, check box or select its Space. */
function ownsKeys(el, key, undoKey) {
  if (!el || !(el instanceof Element)) return false;
  if (el.isContentEditable || el.closest('textarea')) return true;
  const arrow = key === 'ArrowLeft' || key === 'ArrowRight';
  const input = el.closest('input');
  if (input) {
    // (The time slider's arrows step the time as everywhere else, 0.1 s, not its own 0.01 s.)
    if (input.type === 'range') return arrow && input.dataset.testid !== 'scrub';
    if (input.type === 'checkbox' || input.type === 'radio') return key === ' ';
    if (undoKey && input.closest('[data-testid="panel"]') && !input.dataset.typed) return false;
    return true;
  }
  if (el.closest('select')) return arrow || key === ' ';
  if (el.closest('[data-handle]')) return arrow; // Space on a handle plays, as the hint says
  return key === ' ' && Boolean(el.closest('button, a, summary, [role="button"], li[tabindex], tr[tabindex]'));
}

/** The document-level listener for element `lab`; returns a function that removes it. */
export function mountKeys(lab) {
  const onKey = (ev) => {
    if (ev.defaultPrevented || ev.altKey) return;
    const target = ev.composedPath()[0];
    const inside = ev.composedPath().includes(lab);
    const idle = target === document.body || target === document.documentElement || target === document;
    const page = idle && !lab.hidden('parameters') && document.querySelectorAll('pathmanifold-lab').length === 1;
    if (!inside && !page) return;
    const mod = ev.ctrlKey || ev.metaKey;
    const key = ev.key.length === 1 ? ev.key.toLowerCase() : ev.key;
    if (ownsKeys(target, ev.key, mod && (key === 'z' || key === 'y'))) return;
    if (mod && (key === 'z' || key === 'y')) {
      ev.preventDefault();
      if (key === 'y' || ev.shiftKey) lab.redo(); else lab.undo();
      return;
    }
    if (mod) return;
    const scrub = target instanceof Element && target.closest('input[data-testid="scrub"]') && SCRUB_KEYS[key];
    if (scrub) {
      ev.preventDefault();
      lab.step(scrub[0] * STEP_S * (scrub[1] || ev.shiftKey ? 10 : 1));
    } else if (key === ' ') {
      ev.preventDefault();
      lab.togglePlay();
    } else if (key === 'ArrowRight' || key === 'ArrowLeft') {
      ev.preventDefault();
      lab.step((key === 'ArrowRight' ? 1 : -1) * STEP_S * (ev.shiftKey ? 10 : 1));
    }
  };
  document.addEventListener('keydown', onKey);
  return () => document.removeEventListener('keydown', onKey);
}
