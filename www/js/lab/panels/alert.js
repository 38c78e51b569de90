// Messages: the newest edit's error (or the starts it lost) in the role=alert element, and
// notes that are not errors (a capped scenario) in a role=status element. Always text,
// never markup: a message may quote a share link.

export function mountAlert(lab) {
  const { root, store } = lab;
  const alert = root.querySelector('[data-testid="alert"]');
  const notice = root.querySelector('[data-testid="notice"]');
  store.subscribe(['error', 'notice'], (state) => {
    const text = state.error?.text ?? '';
    if (alert.textContent !== text) alert.textContent = text;
    alert.hidden = !text;
    notice.textContent = state.notice;
    notice.hidden = !state.notice;
  });
}
