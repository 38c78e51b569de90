// The law (7)–(8) written out in MathML, with the selected run's recorded values at the
// display time substituted into it (data-testid="law"). Nothing is computed here: the
// printed formulas get the sample's e, θ, α, the leg's gains k1, k2, the manifold radius
// and the reference's motion where the task fixes it, and each line ends with the value
// the simulation recorded (v_cmd, ω_cmd, κ_cmd, z1, z2), or for θ̇ the value core's law gives at
// the sample (`kimMinorLaw`; where the reference's motion varies, θ̇ stays a symbol). The
// sample shown is the last one recorded at or before the display time; its numbers are
// also on the element as data-* (full precision) for tests: data-t, data-e, data-theta,
// data-alpha, data-z1, data-z2, data-v-cmd, data-omega-cmd, data-kappa-cmd, data-theta-dot
// (where shown), data-k1, data-k2, data-group, data-index.

import { ON_THE_SPOT, shown } from '../format.js';
import { LAW_IDEA } from '../lessons.js';

const NS = 'http://www.w3.org/1998/Math/MathML';
const DEG = 180 / Math.PI;

/** A MathML element: `m('mi', 'v')`, `m('mrow', [child, ...])`. */
function m(tag, content) {
  const el = document.createElementNS(NS, tag);
  if (Array.isArray(content)) el.append(...content);
  else if (content !== undefined) el.textContent = content;
  return el;
}
const mi = (s) => m('mi', s);
const mo = (s) => m('mo', s);
const sub = (base, s) => m('msub', [mi(base), m('mn', s)]);
const subi = (base, s) => m('msub', [mi(base), mi(s)]);
const row = (...xs) => m('mrow', xs);
/** A time derivative, its dot an accent (close over the letter, not floating above it). */
const dot = (s) => {
  const el = m('mover', [mi(s), mo('˙')]);
  el.setAttribute('accent', 'true');
  return el;
};
/** A thin space, as before a function's name after a factor ("0.5000 tanh(1.529)"). */
const thin = () => {
  const el = m('mspace');
  el.setAttribute('width', '0.167em');
  return el;
};

/** A number slot: an <mn> whose text the panel sets later. `operand`: it follows a binary
 *  operator, so a negative value is written in parentheses ("+ (−2.356)"). */
function slot(slots, key, operand = false) {
  const el = m('mn', '');
  if (operand) el.dataset.operand = '';
  (slots[key] ??= []).push(el);
  return el;
}

/** A substituted value: four significant digits (three decimals lost the check of a sum at
 *  late times, where the terms are small), an exponent outside [1e-3, 1e4), "0" for zero. */
const fmt = (x) => {
  if (!Number.isFinite(x)) return '–';
  if (x === 0) return '0';
  const a = Math.abs(x);
  const s = a >= 1e-3 && a < 1e4 ? x.toPrecision(4) : x.toExponential(3);
  return s.replaceAll('-', '−');
};

/** The index of the last sample recorded at or before `time` (the first when none is). */
function sampleIndex(t, time) {
  let lo = 0, hi = t.length - 1;
  if (hi < 0) return -1;
  if (time >= t[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (t[mid] <= time) lo = mid; else hi = mid - 1;
  }
  return lo;
}

/** The reference's motion (v_r, ω_r) at the sample, from core (the drawn runs' wasm
 *  `Reference`), where its time and e decide it, with how the task sets it in words; null
 *  where they do not (path following along waypoints). */
function referenceMotion(reference, plan, t, e) {
  let m = null;
  try {
    m = reference?.motion(t, e) ?? null;
  } catch {
    return null; // (t and e come from a recording: no error is expected here)
  }
  if (!m) return null;
  const text = {
    posture: 'Posture: R stands still, v<sub>r</sub> = ω<sub>r</sub> = 0',
    trajectory: 'Trajectory: R runs by the clock, v<sub>r</sub> = v<sub>des</sub>, ω<sub>r</sub> = v<sub>des</sub> κ at R (0 once a path\'s end is reached)',
    path: 'Path following: v<sub>r</sub> = v<sub>des</sub> max(0, 1 − e / wait_distance), ω<sub>r</sub> = v<sub>r</sub> κ at R',
  }[plan.settings['task.type']];
  return { v: m.v_r, omega: m.omega_r, text };
}

/** The printed law with its number slots: { lines: [Element], slots }. Each equation is
 *  written symbolically, then on a second line with the recorded values substituted. */
function build(known) {
  const s = {};
  const vr = () => (known ? slot(s, 'vr', true) : subi('v', 'r'));
  const wr = () => (known ? slot(s, 'wr', true) : subi('ω', 'r'));
  // θ̇'s value is core's (the law at the sample) where the reference's motion is known.
  const thetaDot = () => (known ? row(mo('·'), slot(s, 'thetaDot', true)) : dot('θ'));
  const unit = (u) => m('mtext', `\u00a0${u}`);
  const fn = (name, arg, spaced = true) => row(...(spaced ? [thin()] : []), mi(name), mo('('), arg, mo(')'));
  const abs = (x) => row(mo('|'), x, mo('|'));
  const line = (cls, ...xs) => {
    const el = m('math', [row(...xs)]);
    el.setAttribute('display', 'block');
    el.setAttribute('class', cls);
    return el;
  };
  // A substituted line and its result ("= 0.2236 m/s"), two formulas in one line of text:
  // where the panel is too narrow for both (a phone), the result wraps under the sum
  // instead of running past the panel's edge.
  const inline = (...xs) => m('math', [row(...xs)]);
  const result = (sum, key, u) => {
    const el = document.createElement('div');
    el.className = 'num-line';
    el.append(inline(...sum), ' ', inline(mo('='), slot(s, key), unit(u)));
    return el;
  };
  const lines = [
    line('sym', mi('v'), mo('='), sub('k', '1'), fn('tanh', sub('z', '1')), mo('+'), subi('v', 'r'), fn('cos', mi('θ'))),
    result([mo('='), slot(s, 'k1'), fn('tanh', slot(s, 'z1')), mo('+'), vr(), mo('·'), fn('cos', slot(s, 'theta'), false)], 'v', 'm/s'),
    line('sym', mi('ω'), mo('='), sub('k', '2'), fn('tanh', sub('z', '2')), mo('+'), m('mn', '2'), dot('θ'), mo('+'), subi('ω', 'r')),
    result([mo('='), slot(s, 'k2'), fn('tanh', slot(s, 'z2')), mo('+'), m('mn', '2'), thetaDot(), mo('+'), wr()], 'omega', 'rad/s'),
    line('sym', mi('κ'), mo('='), m('mfrac', [mi('ω'), mi('v')])),
    result([mo('='), m('mfrac', [slot(s, 'omega'), slot(s, 'v')])], 'kappa', '1/m'),
    line('sym', dot('θ'), mo('='), m('mfrac', [row(mi('v'), fn('sin', mi('α')), mo('−'), subi('v', 'r'), fn('sin', mi('θ'))), mi('e')]), mo('−'), subi('ω', 'r')),
    line('num', mo('='), m('mfrac', [row(slot(s, 'v'), mo('·'), fn('sin', slot(s, 'alpha'), false), mo('−'), vr(), mo('·'), fn('sin', slot(s, 'theta'), false)), slot(s, 'e')]), mo('−'), wr()),
    // Its value on a line of its own: after the fraction it would not fit a phone.
    ...(known ? [line('num', mo('='), slot(s, 'thetaDot'), unit('rad/s'))] : []),
    line('sym', sub('z', '1'), mo('='), mi('e'), mo('−'), m('mn', '2'), mi('r'), abs(fn('sin', mi('θ'), false))),
    result([mo('='), slot(s, 'e'), mo('−'), m('mn', '2'), mo('·'), slot(s, 'r'), mo('·'), abs(fn('sin', slot(s, 'theta'), false))], 'z1', 'm'),
    line('sym', sub('z', '2'), mo('='), mi('θ'), mo('+'), mi('α')),
    result([mo('='), slot(s, 'theta'), mo('+'), slot(s, 'alpha', true)], 'z2', 'rad'),
  ];
  return { lines, slots: s };
}

/** θ̇ as the law (7)–(8) has it at the sample's e, θ, α (core's `kimMinorLaw`); undefined
 *  when core refuses the values (it names why; the panel then shows '–'). */
function thetaDotAt(pm, v) {
  try {
    return pm.kimMinorLaw({ k1: v.k1, k2: v.k2, r: v.r, e: v.e, theta: v.theta, alpha: v.alpha, v_r: v.vr, omega_r: v.wr }).thetaDot;
  } catch {
    return undefined;
  }
}

export function mountLaw(lab) {
  const { root, store } = lab;
  const box = root.querySelector('[data-testid="law"]');
  const head = box.querySelector('.law-head');
  const body = box.querySelector('.law-body');
  const foot = box.querySelector('.law-foot');
  box.querySelector('.law-idea').innerHTML = LAW_IDEA; // (lessons.js's own markup)
  let built = { key: '', slots: {} };
  let onScreen = { run: null, k: -1 }; // the run and sample on screen: nothing to redo while they stay

  store.subscribe(['results', 'time', 'selected'], (state) => {
    const { results, selected, time } = state;
    const group = results?.groups[selected.group];
    const run = group?.runs[selected.index];
    if (!run) {
      onScreen = { run: null, k: -1 };
      box.hidden = !results;
      head.textContent = results ? 'The law: waiting for the selected run…' : '';
      return;
    }
    box.hidden = false;
    const k = sampleIndex(run.samples.t, time);
    if (onScreen.run === run && onScreen.k === k && onScreen.selected === selected) return;
    onScreen = { run, k, selected };
    const at = (name) => run.samples[name][k];
    const d = box.dataset;
    Object.assign(d, {
      group: String(selected.group), index: String(selected.index), t: String(at('t')), e: String(at('e')),
      theta: String(at('theta')), alpha: String(at('alpha')), z1: String(at('z1')), z2: String(at('z2')),
      vCmd: String(at('v_cmd')), omegaCmd: String(at('omega_cmd')), kappaCmd: String(at('kappa_cmd')),
    });
    const who = `Robot ${selected.index}${results.groups.length > 1 ? ` (${group.name})` : ''}`;
    if (group.controller !== 'kim_minor') {
      delete d.k1;
      delete d.k2;
      delete d.thetaDot;
      delete d.vr;
      delete d.wr;
      built = { key: '', slots: {} };
      body.replaceChildren();
      head.textContent = `${who} runs ${group.name}, not the law (7)–(8). At t = ${fmt(at('t'))} s it commands v = ${fmt(at('v_cmd'))} m/s, ω = ${fmt(at('omega_cmd'))} rad/s.`;
      foot.textContent = '';
      return;
    }
    const leg = run.legs[at('leg')] ?? run.legs[0];
    const ref = referenceMotion(lab.reference, results.plan, at('t'), at('e'));
    const key = `${ref ? 'known' : 'symbolic'}`;
    if (built.key !== key) {
      built = { key, ...build(Boolean(ref)) };
      body.replaceChildren(...built.lines);
    }
    const values = {
      k1: leg.k1, k2: leg.k2, r: run.summary.radius, e: at('e'), theta: at('theta'), alpha: at('alpha'),
      z1: at('z1'), z2: at('z2'), v: at('v_cmd'), omega: at('omega_cmd'), kappa: at('kappa_cmd'), vr: ref?.v, wr: ref?.omega,
    };
    values.thetaDot = ref ? thetaDotAt(lab.pm, values) : undefined;
    if (values.thetaDot === undefined) delete d.thetaDot;
    else d.thetaDot = String(values.thetaDot);
    // The reference's motion substituted (data-vr, data-wr), where core gives it.
    if (ref) Object.assign(d, { vr: String(ref.v), wr: String(ref.omega) });
    else { delete d.vr; delete d.wr; }
    for (const [name, els] of Object.entries(built.slots)) {
      // core records |κ| = 1e9 1/m for a turn without speed.
      const text = name === 'kappa' && Math.abs(values.kappa) >= ON_THE_SPOT ? '∞ (on the spot)' : fmt(values[name]);
      const operand = values[name] < 0 ? `(${text})` : text;
      for (const el of els) {
        const want = 'operand' in el.dataset ? operand : text;
        if (el.textContent !== want) el.textContent = want;
      }
    }
    d.k1 = String(leg.k1);
    d.k2 = String(leg.k2);
    const legText = run.legs.length > 1 ? `, leg ${at('leg') + 1} of ${run.legs.length}${leg.intermediate ? ' (towards an intermediate goal, to which e, θ, α are measured)' : ''}` : '';
    head.textContent = `${who} at t = ${fmt(at('t'))} s${legText}: the law (7)–(8) with its recorded values`;
    // This file's own markup (<sub>) and numbers only: nothing a user typed.
    const html = `Recorded: v = v<sub>cmd</sub>, ω = ω<sub>cmd</sub>, κ = κ<sub>cmd</sub>, z<sub>1</sub>, z<sub>2</sub>, e, θ, α (the sample at or before the display time)${ref ? '; θ̇ is the law\'s own at these values' : ''}. ${ref ? `${ref.text}.` : 'v<sub>r</sub>, ω<sub>r</sub>: the reference\'s speed and turn rate (they vary with this task).'} Gains of this leg: k<sub>1</sub> = ${fmt(leg.k1)} m/s, k<sub>2</sub> = ${fmt(leg.k2)} rad/s, r = ${fmt(run.summary.radius)} m. Angles in radians; the canvas writes them in degrees (θ = ${shown(at('theta') * DEG, 1)}°, α = ${shown(at('alpha') * DEG, 1)}°).`;
    if (foot.innerHTML !== html) foot.innerHTML = html;
  }, { paced: true });
}
