// The note under the play controls whenever a run's command exceeds κmax, or vmax
// (data-testid="kappa-note"): which robots, the peak commanded and actual |κ| from their
// summaries, whether the command was over at t = 0 (its first recorded sample), why, and
// what to try (a posture start on or inside its manifold circle, which cannot drive at all,
// apart). With the steering actuator holding the actual curvature within the limit
// the note says so (data-kind="held"); a command over κmax only from t = 0 until it first came
// within it (the law's first command, decaying: Fig. 5's robots 1 and 5 for 0.66 s) is the
// paper's own remark (its Sec. V: the law's first v and κ "rarely match those of the robot"),
// not a fault of the user's (data-kind="start", styled as a note, not a warning: Fig. 5 opens
// with it); otherwise data-kind="over". It is made when every run
// of an edit has arrived. Embedded (no parameter panel: someone's course notes), a note of
// more than two lines is folded to two, with a "more" button (data-testid="kappa-more") that
// unfolds it until its words change.

import { ON_THE_SPOT, fixed, kappaReadout, robotList } from '../format.js';
import { inPanelWords } from '../fields.js';

const f3 = (x) => fixed(x, 3);
/** A peak curvature in words: from ON_THE_SPOT on the robot turned on the spot (core records ±1e9). */
const peakText = (k) => (k >= ON_THE_SPOT ? 'turns on the spot' : `peak ${f3(k)} 1/m`);
const list = (xs) => robotList(xs, true);

/** Sentences about the runs of one Kim–Minor group whose command exceeded κmax; `panel`:
 *  the element shows the parameter panel the advice names (else it points to the full lab);
 *  `tight`: core's warning of a reference path turning close to κmax, the likely cause. */
function kimMinor(all, kmax, settings, panel, tight) {
  const act = (verb) => (panel ? verb : `in the full lab (↗), ${verb}`);
  const actuator = settings['actuator.type'];
  // A posture start on or inside its manifold circle: v = k1 tanh z1 <= 0 from the start
  // (Sec. V-B), no lag helps: said apart.
  const posture = settings['task.type'] === 'posture';
  const stuck = all.filter((o) => posture && o.z1 <= 0);
  const over = all.filter((o) => !stuck.includes(o));
  // Over from t = 0 only: its first command over, and never again once within the limit.
  const atStart = over.filter((o) => o.first > kmax * (1 + 1e-9) && !o.again);
  const later = over.filter((o) => !atStart.includes(o));
  const peak = (os, key) => Math.max(...os.map((o) => o[key]));
  const out = [];
  if (stuck.length) {
    const z1 = Math.max(...stuck.map((o) => o.z1));
    out.push({ text: `${list(stuck.map((o) => o.i))}: z₁(0) = ${f3(z1)} m${stuck.length > 1 ? ' at most' : ''}: the start lies ${Math.abs(z1) < 1e-9 ? 'on' : 'inside'} its manifold circle, where the law commands v = k₁ tanh z₁ ≤ 0 (Sec. V-B: posture regulation needs z₁(0) > 0), so ${peak(stuck, 'cmd') >= ON_THE_SPOT ? 'the robot turns on the spot instead of driving to its goal' : 'a robot that drives forward only cannot set off towards its goal'}. No actuator lag helps: move the start out of Zone 3${settings['task.intermediate_goals'] ? ' (the planner found no intermediate goal for it)' : `, or ${act('tick')} "intermediate goals"`}.`, kind: 'over' });
  }
  if (atStart.length) {
    const cmd = peak(atStart, 'cmd'), actual = peak(atStart, 'actual');
    let why;
    if (actuator === 'ideal') {
      why = `That is the law's first command, at t = 0, and the ideal actuator follows any command at once, however far from what the robot was doing: its actual |κ| is ${f3(actual)} 1/m too. The paper's remedy is a cascade with actuator dynamics: ${act('try')} Actuator → Steering (car-like) with τκ = 0.3 s.`;
    } else if (actuator === 'first_order') {
      why = `That is the law's first command, at t = 0. Lags on v and ω with equal time constants keep the ratio ω/v, the curvature: the actual |κ| still reaches ${f3(actual)} 1/m: ${act('try')} Actuator → Steering (car-like), whose steering cannot jump.`;
    } else {
      why = actual <= kmax * (1 + 1e-9)
        ? `That is the law's first command, at t = 0; the steering follows it through its lag, so the actual |κ| peaks at ${f3(actual)} 1/m, within κmax.`
        : `That is the law's first command, at t = 0; the steering lags it, but the actual |κ| still reaches ${f3(actual)} 1/m: ${act('try')} a longer τκ.`;
    }
    out.push({ text: `${list(atStart.map((o) => o.i))}: the commanded |κ| reaches ${atStart.length > 1 ? 'up to ' : ''}${f3(cmd)} 1/m > κmax = ${kmax} 1/m. ${why}`, kind: actual <= kmax * (1 + 1e-9) ? 'held' : 'start' });
  }
  if (later.length) {
    const planned = later.every((o) => o.planned);
    const hint = settings['task.type'] === 'posture' && !planned
      ? ` These starts run without intermediate goals: ${act('tick')} "intermediate goals" to plan legs that keep within κmax.`
      : tight ? ` The likely cause (⚠ by ${tight.field === 'task.path.radius' ? 'the corner radius' : 'κdes'}): ${tight.message}.` : '';
    out.push({ text: `${list(later.map((o) => o.i))}: the commanded |κ| exceeds κmax = ${kmax} 1/m during the run (${later.length > 1 ? 'the highest peak' : 'peak'} ${kappaReadout(peak(later, 'cmd'))}, actual ${kappaReadout(peak(later, 'actual'))}; each robot's card has its own).${hint}`, kind: 'over' });
  }
  return out;
}

/** Whether the recorded command |κ| passes `kmax` again after it first came within it. */
function overAgain(kappa, kmax) {
  const bound = kmax * (1 + 1e-9);
  let i = 0;
  while (i < kappa.length && Math.abs(kappa[i]) > bound) i++;
  for (; i < kappa.length; i++) if (Math.abs(kappa[i]) > bound) return true;
  return false;
}

export function mountKappaNote(lab) {
  const { root, store } = lab;
  const box = root.querySelector('[data-testid="kappa-note"]');
  const lines = box.querySelector('.lines');
  const more = box.querySelector('[data-testid="kappa-more"]');
  let shownText = '';
  let unfolded = false;
  /** Folds the note to two lines where it is embedded and longer (once laid out). */
  const fold = () => {
    box.classList.toggle('folded', lab.hidden('parameters') && !unfolded);
    const long = lab.hidden('parameters') && (unfolded || lines.scrollHeight > lines.clientHeight + 1);
    more.hidden = !long;
    more.textContent = unfolded ? 'less' : 'more';
    more.setAttribute('aria-expanded', String(unfolded));
  };
  more.addEventListener('click', () => {
    unfolded = !unfolded;
    fold();
  });
  new ResizeObserver(() => { if (!box.hidden) fold(); }).observe(box);

  store.subscribe(['results', 'ui'], ({ results, warnings }) => {
    // Runs arrive in parts: the note is made once they are all in (the last one stays meanwhile).
    if (results && !results.complete) return;
    const said = [];
    if (results) {
      const { settings } = results.plan;
      const kmax = settings['limits.kappa_max'];
      const vmax = settings['limits.v_max'];
      const others = [];
      const fast = []; // runs whose |v| command passed v_max (a compared law's, or manual gains)
      for (const g of results.groups) {
        const quick = g.runs.map((run, i) => [run, i]).filter(([run]) => run?.summary.violations.v > 0);
        if (quick.length) fast.push(`${results.groups.length > 1 ? `${g.name} ` : ''}robot${quick.length > 1 ? 's' : ''} ${quick.map(([run, i]) => `${i} (${f3(run.summary.max_v)} m/s)`).join(', ')}`);
        const over = [];
        g.runs.forEach((run, i) => {
          if (!run || !(run.summary.violations.kappa > 0)) return;
          const s = run.summary;
          const k = run.samples.kappa_cmd;
          over.push({ i, cmd: s.max_abs_kappa, actual: s.max_abs_kappa_actual, first: Math.abs(k[0]), again: overAgain(k, kmax), planned: s.planned, z1: run.samples.z1[0] });
        });
        if (!over.length) continue;
        if (g.controller === 'kim_minor') {
          // In compare mode the law leads: "Kim & Minor 2008, robot 1: the commanded ...".
          const named = (text) => (results.groups.length > 1 ? `${g.name}, ${text.replace(/^Robot/, 'robot')}` : text);
          const cause = warnings.find((w) => w.kind === 'tight_reference');
          const tight = cause && { ...cause, message: inPanelWords(root, cause.message, store.state.doc) };
          for (const l of kimMinor(over, kmax, settings, !lab.hidden('parameters'), tight)) said.push({ ...l, text: named(l.text) });
        } else {
          // Each robot with its own peak: one turning on the spot does not speak for the others.
          others.push(`${g.name} robot${over.length > 1 ? 's' : ''} ${over.map((o) => `${o.i} (${peakText(o.cmd)})`).join(', ')}`);
        }
      }
      if (others.length) {
        said.push({ text: `Over κmax = ${kmax} 1/m under laws that do not take it into account (only Kim–Minor's manifold does): ${others.join('; ')}.`, kind: 'over' });
      }
      if (fast.length) said.push({ text: `Over vmax = ${vmax} m/s (the card's or table's red |v|): ${fast.join('; ')}.`, kind: 'over' });
    }
    box.hidden = !said.length;
    // The box is as grave as its gravest line: over, then start, then held.
    box.dataset.kind = ['over', 'start', 'held'].find((k) => said.some((l) => l.kind === k)) ?? 'over';
    const text = said.map((l) => l.text).join('\n');
    if (shownText !== text) {
      shownText = text;
      unfolded = false;
      lines.replaceChildren(...said.map((l) => {
        const p = document.createElement('p');
        p.textContent = l.text;
        return p;
      }));
    }
    if (!box.hidden) fold();
  }, { paced: true });
}
