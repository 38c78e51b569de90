// Play, pause, reset, scrub and speed: the display time, advanced by the element's
// animation frames while playing (`tick`, called every frame with its timestamp).

export function mountTransport(lab) {
  const { root, store } = lab;
  const $ = (id) => root.querySelector(`[data-testid="${id}"]`);
  const play = $('play'), reset = $('reset'), scrub = $('scrub'), clock = $('clock'), speed = $('speed');
  let last = null;

  const duration = () => Number(scrub.max);

  play.addEventListener('click', () => {
    const { playing, time } = store.state;
    if (!playing && time >= duration()) store.update({ time: 0 });
    lab.setPlaying(!playing);
  });
  reset.addEventListener('click', () => {
    lab.setPlaying(false);
    store.update({ time: 0 });
  });
  scrub.addEventListener('input', () => store.update({ time: Number(scrub.value) }));
  speed.addEventListener('change', () => store.update({ speed: Number(speed.value) }));

  store.subscribe(['time', 'playing', 'speed', 'results'], (state) => {
    const max = lab.playback?.extent()[0] ?? 0;
    if (max > 0 && String(max) !== scrub.max) scrub.max = String(max);
    scrub.value = String(state.time);
    const shown = `${state.time.toFixed(2)} s`;
    if (clock.textContent !== shown) clock.textContent = shown;
    if (String(state.speed) !== speed.value) speed.value = String(state.speed);
    // The sign, and the word where there is room (`.wide`: a narrow embed shows the sign alone).
    const [sign, aria] = state.playing ? ['❚❚', 'Pause'] : ['▶', 'Play'];
    if (play.firstElementChild.textContent !== sign) {
      play.firstElementChild.textContent = sign;
      play.lastElementChild.textContent = ` ${aria}`;
    }
    if (play.getAttribute('aria-label') !== aria) play.setAttribute('aria-label', aria);
  }, { paced: true });

  /** Advances the display time by the time since the last frame (ms timestamps), while playing. */
  function tick(now) {
    const { playing, time, speed: factor } = store.state;
    const dt = last === null ? 0 : Math.min(0.1, Math.max(0, now - last) / 1000);
    last = now;
    if (!playing) return;
    const t = Math.min(duration(), time + dt * factor);
    store.update(t >= duration() ? { time: t, playing: false } : { time: t });
  }

  return { tick };
}
