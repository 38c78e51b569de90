// The note under the play controls when runs were still closing in on their goal as the
// scenario's duration ran out (data-testid="duration-note"): which robots, how far they
// still were, and that a longer duration shows them arrive. A run counts when it did not
// converge, ran to the duration (a run stopped sooner was stopped by something else, said
// by the alert) and its error was still falling (core's convergence rate over the run's last
// quarter fast enough to reach the stop distance within 25 durations more; a robot standing
// still, as Kanayama's beside a waiting reference, is not; nor is a posture start on or
// inside its manifold circle, which cannot drive forward to its goal: the κmax note's). A
// student who raises v_des in Fig. 6 sees every card fail in 40 s: the note says the run was
// too short, not the law wrong. Made once every run of an edit is in.

import { fixed, robotList } from '../format.js';
import { inputFor, labelOf } from '../fields.js';
import { isPosture } from '../edits.js';

/** A distance left (m), to a tenth of a millimetre below 1 cm. */
const distance = (e) => fixed(e, e < 0.01 ? 4 : 3);

/** Falling at over 1e-3 1/s, a rate that reaches the stop distance within 25 durations more
 *  (a rate of ±1e-14 is a robot standing still, or an error levelling off short of its goal:
 *  core's fit over a constant error gives either sign). The bound is generous: a run's rate
 *  may grow as it nears (Fig. 6 at v_des = 0.45 m/s falls at 0.010 1/s by 40 s, which would
 *  take 590 s more, and arrives at 250 s). */
const closingIn = (s, stop, duration) => s.rate > 1e-3 && Math.log(s.final_e / stop) / s.rate < 25 * duration;

export function mountDurationNote(lab) {
  const { root, store } = lab;
  const box = root.querySelector('[data-testid="duration-note"]');
  store.subscribe(['results', 'ui'], ({ results, doc }) => {
    if (results && !results.complete) return;
    let text = '';
    if (results) {
      const duration = results.plan.settings['sim.duration'];
      const stop = results.plan.settings['sim.stop_distance'];
      const groups = [];
      const left = [];
      const posture = isPosture(results.plan);
      for (const g of results.groups) {
        const short = [];
        g.runs.forEach((run, i) => {
          const s = run?.summary;
          // (A posture start on or inside its manifold circle, z₁(0) ≤ 0, cannot drive
          // forward to its goal at all: the κmax note says so.)
          if (s && !s.converged && s.duration >= duration * (1 - 1e-9) && closingIn(s, stop, duration) && !(posture && run.samples.z1[0] <= 0)) {
            short.push(i);
            left.push(s.final_e);
          }
        });
        if (short.length) groups.push(`${results.groups.length > 1 ? `${g.name} ` : ''}${robotList(short)}`);
      }
      if (groups.length) {
        const [lo, hi] = [Math.min(...left), Math.max(...left)];
        const input = inputFor(root, 'sim.duration', doc);
        const act = input ? `raise ${labelOf(input)}` : 'in the full lab (↗), raise the duration';
        const e = lo === hi ? `${distance(lo)} m` : `${distance(lo)} to ${distance(hi)} m`;
        const to = posture ? 'goal' : 'reference';
        text = `${groups.join('; ').replace(/^./, (c) => c.toUpperCase())} had not converged when the runs ended at the duration, ${duration} s: `
          + `still ${e} from the ${to} and closing in. ${act.replace(/^./, (c) => c.toUpperCase())} to watch ${left.length > 1 ? 'them' : 'it'} arrive (the law has not failed: the run was too short).`;
      }
    }
    if (box.textContent !== text) box.textContent = text;
    box.hidden = !text;
  });
}
