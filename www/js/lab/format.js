// How the panels write numbers for a reader: fixed decimals where they read well, the
// exponent form where fixed decimals would be a row of digits (|v| ≥ 1e5: a start far inside
// a huge manifold circle has z₁ = −1.41e+9 m, not −1414213560.37 m), and a peak curvature
// of 1e6 1/m or more as what it is, a turn on the spot (core records ±1e9 1/m when v = 0).
// Ordinals and robot lists are written here too.

/** From this magnitude on a readout is written with an exponent (three significant digits). */
export const LARGE = 1e5;
/** A curvature at least this large is a turn on the spot (core records ±1e9 1/m when v = 0). */
export const ON_THE_SPOT = 1e6;

/** A readout keeps at most this many significant digits in its decimals: 10710.826 1/m
 *  reads 10711 1/m, beside 1.18e+5 1/m, not as eight digits. */
export const SIGNIFICANT = 5;

/** `v` with `d` decimals, fewer where it has more than SIGNIFICANT digits (never "-0.00"),
 *  with an exponent from LARGE on; '–' when not finite. */
export function fixed(v, d = 3) {
  const x = Number(v);
  if (!Number.isFinite(x)) return '–';
  if (Math.abs(x) >= LARGE) return x.toExponential(2);
  // The digits before the point as written, after rounding (9999.96 is written 10000).
  const digits = (decimals) => (Math.abs(x) >= 1 ? Math.abs(x).toFixed(decimals).split('.')[0].length : 0);
  let decimals = Math.min(d, Math.max(0, SIGNIFICANT - digits(d)));
  decimals = Math.min(decimals, Math.max(0, SIGNIFICANT - digits(decimals)));
  const text = (Object.is(Math.round(x * 10 ** decimals), -0) ? 0 : x).toFixed(decimals);
  return Math.abs(Number(text)) >= LARGE ? x.toExponential(2) : text;
}

/** `fixed` with a typographic minus sign, for text that is read, never parsed. */
export const shown = (v, d = 3) => fixed(v, d).replace('-', '−');

/** A peak |κ| in 1/m: `fixed`, or "∞ (turns on the spot)" from ON_THE_SPOT on. */
export const kappaText = (k, d = 3) => (Number(k) >= ON_THE_SPOT ? '∞ (turns on the spot)' : fixed(k, d));

/** A peak |κ| with its unit, "3.182 1/m", or "∞ (turns on the spot)" from ON_THE_SPOT on. */
export const kappaReadout = (k, d = 3) => (Number(k) >= ON_THE_SPOT ? kappaText(k) : `${fixed(k, d)} 1/m`);

/** Robots by index in words: "robot 3", "robots 1, 2 and 5" (`Robot` with `capital`). */
export function robotList(xs, capital = false) {
  const text = xs.length === 1 ? `robot ${xs[0]}` : `robots ${xs.slice(0, -1).join(', ')} and ${xs.at(-1)}`;
  return capital ? `R${text.slice(1)}` : text;
}

/** An ordinal in English: 1st, 2nd, 3rd, 4th, 11th, 12th, 13th, 21st, 102nd. */
export function ordinal(n) {
  const tens = n % 100, ones = n % 10;
  const suffix = tens >= 11 && tens <= 13 ? 'th' : ones === 1 ? 'st' : ones === 2 ? 'nd' : ones === 3 ? 'rd' : 'th';
  return `${n}${suffix}`;
}
