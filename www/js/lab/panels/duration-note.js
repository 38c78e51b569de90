// The note under the play controls when runs were still closing in on their goal as the
// scenario's duration ran out (data-testid="duration-note"): which robots, how far they
// still were, and that a longer duration shows them arrive. Which runs those are is core's
// verdict (a run summary's `closing_in`: out of time, its error still falling fast enough,
// and for a posture a start outside its manifold circle; docs/scenario.md). A student who
// raises v_des in Fig. 6 sees every card fail in 40 s: the note says the run was too short,
// not the law wrong. Made once every run of an edit is in.

import { fixed, robotList } from '../format.js';
import { inputFor, labelOf } from '../fields.js';
import { isPosture } from '../edits.js';

/** A distance left (m), to a tenth of a millimetre below 1 cm. */
const distance = (e) => fixed(e, e < 0.01 ? 4 : 3);

export function mountDurationNote(lab) {
  const { root, store } = lab;
  const box = root.querySelector('[data-testid="duration-note"]');
  store.subscribe(['results', 'ui'], ({ results, doc }) => {
    if (results && !results.complete) return;
    let text = '';
    if (results) {
      const duration = results.plan.settings['sim.duration'];
      const groups = [];
      const left = [];
      const posture = isPosture(results.plan);
      for (const g of results.groups) {
        const short = [];
        g.runs.forEach((run, i) => {
          if (run?.summary?.closing_in) {
            short.push(i);
            left.push(run.summary.final_e);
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
