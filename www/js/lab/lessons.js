// What the lab says to a student, as static text: a note per preset (what the paper's
// figure shows, what to watch, what to try), the glossary of every symbol and summary
// field, and the tooltip of each summary row. Plain data; the panels render it (the
// strings are this file's own markup, <sub>/<b>/<i> only, never anything a user typed).
//
// Numbers quoted here are measured by the tests: the Fig. 5 jump (3.18 1/m at t = 0 for
// θ(0) = ±π/2, core/tests/paper_figures.rs), a Fig. 5 robot keeping to its own circle once
// z2 = 0 (z1/e fixed, |κ| = 2|sin θ|/e, robot 0's 1.79 1/m; paper_figures.rs) and the
// steering actuator keeping the actual |κ| below κmax (core/tests/tasks.rs,
// tests/e2e/teaching.test.mjs), a waiting reference sparing the robots a chase
// (core/tests/tasks.rs) and Fig. 6 at v_des = 0.45 m/s converging in about 250 s
// (tests/e2e/teaching.test.mjs).

const KMAX = 'κ<sub>max</sub>';

/** The law's idea in two sentences, over the law written out (panels/law.js): what the
 *  manifold is and what z₁, z₂ measure, for a reader without the paper. */
export const LAW_IDEA = `<b>The idea:</b> two circles of radius r (Circles I and II; r = 1/${KMAX} unless set) pass through R, the goal or the moving reference, tangent to its heading: a robot driving along one reaches R at R's heading, its curvature never past 1/r. z<sub>1</sub> = e − 2r|sin θ| is the robot's gap to them (0 on a circle), z<sub>2</sub> = θ + α its heading's angle from the way a circle through R would take it; ω brings z<sub>2</sub> to 0 and v brings z<sub>1</sub> to 0, within |v| ≤ v<sub>max</sub> and |κ| ≤ ${KMAX}.`;

/** Per preset: `title`, `shows` (the figure), `watch` (what to look at), `try` (experiments). */
export const PRESET_NOTES = {
  fig5: {
    title: 'Fig. 5 — posture regulation from eight headings',
    shows: `Eight robots start 2 m from the goal at θ(0) = α(0) = nπ/4 (n = −3 … 4): robot 3 sits behind the goal facing it, robot 7 in front facing away. One law, with v<sub>max</sub> = 0.5 m/s and ${KMAX} = 3 1/m, parks all of them. The paper's Fig. 5(b)(c) plot robot 7 (θ(0) = π): click its card for the same plots below.`,
    watch: `Press <b>Space</b> and select a robot (click its card or its path): z<sub>2</sub> = θ + α reaches 0 first, as the robot turns to head along a circle through the goal tangent to its heading. From then on it drives that circle into the goal: z<sub>1</sub> and e shrink together (z<sub>1</sub>/e stays fixed, e falls exponentially) and |κ| settles at the circle's 1/radius. It never reaches its manifold circle (radius r, drawn solid for the selected robot): v = k<sub>1</sub> tanh z<sub>1</sub> would be 0 there, so in posture regulation z<sub>1</sub> → 0 only as e → 0. z<sub>1</sub> &gt; 0 keeps its own circle (grey, dash-dotted) wider than the manifold's, so once z<sub>2</sub> = 0 |κ| stays below ${KMAX} = 1/r (robot 0 settles at 1.79 1/m; its peak, on its card, comes before, while it turns).`,
    try: [
      `Robots 1 and 5 (θ(0) = ∓π/2) are red at the start: the law's first command is |κ| = 3.18 1/m &gt; ${KMAX}, and the <i>ideal</i> actuator follows it at once. Choose <b>Actuator → Steering (car-like)</b> with τ<sub>κ</sub> = 0.3 s: the steering follows its command through a lag, and the actual |κ| stays below 3 1/m on every start, while the command still jumps.`,
      `A first-order cascade with equal τ<sub>v</sub> = τ<sub>ω</sub> does not help: both lags keep the ratio ω/v, so the actual |κ| is 3.18 1/m all the same.`,
      'Drag a robot (or its heading tip) and watch its run change; drag the goal and every robot comes with it.',
    ],
  },
  fig6: {
    title: 'Fig. 6 — tracking a moving reference',
    shows: 'The reference R (grey dart) drives an arc of κ<sub>des</sub> = 1 1/m at v<sub>des</sub> = 0.1 m/s. Three robots start 0.5 m from it at θ(0) = −π/12, 0, π/12 (the paper\'s Q1–Q3).',
    watch: 'The manifold circles now travel with R. Each robot reaches its circle, rides it onto R, and then drives with R: e → 0 while v → v<sub>des</sub> and κ → κ<sub>des</sub>.',
    try: [
      'The gains follow the paper\'s rule: k<sub>1</sub> = v<sub>max</sub> − v<sub>des</sub>, k<sub>2</sub> = (v<sub>max</sub>κ<sub>max</sub> − v<sub>des</sub>|κ<sub>des</sub>|) tanh(1/z<sub>1</sub>(0)). Raise v<sub>des</sub> towards v<sub>max</sub> and watch k<sub>1</sub> and the convergence rate shrink: the runs then need longer than the preset\'s 40 s (at v<sub>des</sub> = 0.45 m/s about 250 s: raise the duration to 300 s).',
      `Set κ<sub>des</sub> close to ${KMAX}: the reference leaves the robot almost no curvature to correct with.`,
    ],
  },
  path: {
    title: 'Path following — a line, with a waiting reference',
    shows: 'R moves along a line at 0.2 m/s, but waits for a robot farther than the wait distance (1 m): following a path, unlike tracking, need not keep to a timetable.',
    watch: 'Robots far from R see it stop until they are close; then they track it like a moving goal.',
    try: ['The reference moves at v<sub>r</sub> = v<sub>des</sub> max(0, 1 − e/d<sub>w</sub>) for a wait distance d<sub>w</sub>: raise the wait distance (to 100 m, say) and it keeps to its timetable as in trajectory tracking; lower it (to 0.1 m) and it waits for each robot. Compare the cards\' path length and max |v|: chasing a reference that keeps its timetable, the robots drive about half again as far, at up to nearly v<sub>max</sub>; one that waits spares them the chase, at about the same time to converge.', 'Drag the path\'s start (its dot and heading tip): every robot moves with it.'],
  },
  waypoints: {
    title: 'Waypoints — a polyline rounded within κ<sub>max</sub>',
    shows: `The path is a polyline whose corners are rounded by arcs of radius 2/${KMAX} (twice the tightest turn), so the reference itself never asks for more curvature than the robot has, and leaves it room to correct.`,
    watch: 'The robots meet the reference, then follow every straight and every fillet; the command stays within the limits.',
    try: ['Drag a waypoint; a corner too sharp for its segments is refused with a message naming the point.'],
  },
  zones: {
    title: 'Zones 2 and 3 — intermediate goals',
    shows: `Sec. V-B of the paper, measured: a start <i>position</i> is in Zone 1 when the direct runs from it (16 headings tried) all keep the commanded |κ| within ${KMAX} + 10 % (the margin takes the ideal actuator's jump at t = 0), in Zone 2 when one does not, and in Zone 3 when it lies inside its manifold circle (z<sub>1</sub>(0) ≤ 0), where converging would need reverse motion. Whether a robot gets intermediate goals is judged on its own run.`,
    watch: 'For Zone 2 and 3 starts the planner places intermediate goals (dashed poses, IG): each leg starts in Zone 1 of its own goal, so every leg keeps within the limit. At t = 0 the circles are drawn at the first intermediate goal, the reference of the first leg. Where to put them the paper leaves open: this planner tries them only on the goal\'s axis behind it (2 to 15 manifold radii) and takes the nearest from which the start is in Zone 1, so robot 0, 0.25 m from the goal and turned away from it, drives a long loop to the one 1.67 m behind it (17.6 m in 52 s).',
    try: ['Untick <b>intermediate goals</b>: the direct runs turn red where they exceed κ<sub>max</sub>.', 'Show the Zone 1/2/3 overlay and drag a start from one zone into another.'],
  },
  compare: {
    title: 'Compare controllers — same starts, other laws',
    shows: 'Kim–Minor against the classic unicycle laws (Aicardi et al., Astolfi, Park &amp; Kuipers) from three Fig. 5 starts, with their published gains. None of the others knows κ<sub>max</sub>, and they may drive backwards (Aicardi\'s and Astolfi\'s do, from the start that faces away from the goal: their v goes negative, which the CSV shows), where Kim–Minor drives forwards only.',
    watch: 'The table ranks the runs: compare max |κ| and the time to converge. Intermediate goals are off here, so Kim–Minor too runs direct.',
    try: ['Sort the table by max |κ|; click a row to plot that run.'],
  },
};

/** The note for a document that did not come from a preset. */
export const CUSTOM_NOTE = {
  title: 'A scenario of your own',
  shows: 'The runs follow the law (7)–(8) below with the settings in the panel.',
  watch: 'Press <b>Space</b> to play, ←/→ to step by 0.1 s, and click a card to follow a robot.',
  try: ['Pick a preset to see one of the paper\'s figures.'],
};

/** The glossary: [term (markup), explanation (markup)], in the order a student meets them. */
export const GLOSSARY = [
  ['e', 'Distance from the robot to the reference R: the goal, or the moving point on the path (m).'],
  ['θ', 'Direction from the robot to R, measured from R\'s heading (rad). Kept continuous: it may leave (−π, π].'],
  ['α', 'The same direction measured from the robot\'s own heading (rad): α = 0 when the robot faces R.'],
  ['r', `Radius of the path manifold, by default 1/${KMAX} (m): the tightest turn the robot may make.`],
  ['Circle I, II', 'The manifold: the two circles of radius r through R, tangent to R\'s heading. Circle I (centre on R\'s right) for 0 ≤ θ(0) ≤ π, Circle II (left) for θ(0) &lt; 0. Once z<sub>2</sub> = 0 a robot drives a circle of this family into R, of radius e / (2|sin θ|); with z<sub>1</sub> &gt; 0 it is wider than the manifold circle, the tightest one (|κ| = 1/r).'],
  ['z<sub>1</sub>', 'Distance surface z<sub>1</sub> = e − √2 r η with η = √2 |sin θ|, i.e. e − 2r|sin θ| (m): 0 on the manifold circle, negative inside it.'],
  ['z<sub>2</sub>', 'Angle surface z<sub>2</sub> = θ + α (rad): 0 when the robot heads along a circle through R tangent to R\'s heading (the manifold circle itself when z<sub>1</sub> = 0 too). Continuous, as θ and α are, not wrapped into ±180°: a readout of −270° is the turn the law still has to take out (tanh z<sub>2</sub> in (8)).'],
  ['v, ω, κ', 'Speed (m/s), turn rate (rad/s) and curvature κ = ω/v (1/m). The law commands v<sub>cmd</sub>, ω<sub>cmd</sub>; the actuator turns them into the robot\'s actual v, ω.'],
  ['k<sub>1</sub>, k<sub>2</sub>', 'The law\'s gains (m/s, rad/s), by the paper\'s rule k<sub>1</sub> = v<sub>max</sub> − v<sub>des</sub>, k<sub>2</sub> = (v<sub>max</sub>κ<sub>max</sub> − v<sub>des</sub>|κ<sub>des</sub>|) tanh(1/z<sub>1</sub>(0)), unless set by hand.'],
  ['max v, max |κ|', 'Peaks of the <i>commanded</i> speed and curvature over the run; red where the command exceeded the limit. The card adds the actual peak when the actuator makes it differ.'],
  ['t', 'Time from which e stayed below the stop distance (1 mm): the run converged.'],
  ['path', 'Distance the robot drove (m).'],
  ['rate', 'Measured exponential convergence rate of e (1/s): minus the slope of ln e over the last quarter of the run. Larger is faster.'],
  ['Zone 1, 2, 3', `Zones of allowable initial conditions (Sec. V-B), of a start's position: Zone 1, the direct runs from 16 headings there all keep the commanded |κ| within ${KMAX} + 10 % (the margin takes the ideal actuator's jump at t = 0); Zone 2, one of them does not; Zone 3, the position is inside its manifold circle (z<sub>1</sub>(0) ≤ 0). A robot's own run may differ from its zone: it may keep the limit in Zone 2 (another heading from its position does not), or peak a little over ${KMAX} in Zone 1 (within the margin).`],
  ['IG', 'Intermediate goal: a pose the planner puts between a start and the goal when the start is inside its manifold circle (Zone 3) or its direct run breaks κ<sub>max</sub> + 10 % or does not converge (a Zone 2 start, or any start with gains that drive it too hard), so that each leg keeps within the limits. "planned" says whether a run got any; by default they are planned for Kim–Minor only.'],
  ['legs', 'A run with intermediate goals drives one leg per goal, each with its own gains and circle.'],
  ['actuator', 'Between command and motion. Ideal: the robot moves exactly as commanded. First-order: v and ω follow through lags. Steering (car-like): v and the steering\'s curvature κ follow through lags, so κ cannot jump.'],
];

/** Tooltips of the summary card's rows, by row label. */
export const SUMMARY_TIPS = {
  t: 'Time from which e stayed below the stop distance: the run converged (✗: it did not within the duration).',
  'max v': 'Peak commanded speed |v| (m/s); red when it exceeded vmax.',
  'max |κ|': 'Peak commanded curvature |κ| (1/m), and the actual peak when the actuator makes it differ; red when the command exceeded κmax.',
  path: 'Distance driven (m).',
  rate: 'Measured exponential convergence rate of e (1/s), over the last quarter of the run.',
  circle: 'The manifold circle of the first leg: I for 0 ≤ θ(0) ≤ π, II otherwise.',
  zone: 'Zone of the start\'s position (Sec. V-B): 1 when the direct runs from 16 headings there all keep |κ| within κmax + 10 %, 2 when one does not, 3 inside its manifold circle (z₁(0) ≤ 0). Of the position, not of this robot\'s own run.',
  IG: 'Intermediate goals: "off" when the planner was not applied to this run, "none needed" when it judged the direct run within the limits, "none found" when the direct run breaks them but no candidate goal behind the goal helps, else how many goals it placed and the legs driven.',
};

/** The controllers' names as a reader knows them (the documents' `type` names them in code). */
export const CONTROLLER_NAMES = {
  kim_minor: 'Kim & Minor 2008', aicardi: 'Aicardi et al. 1995', astolfi: 'Astolfi 1999',
  park_kuipers: 'Park & Kuipers 2011', kanayama: 'Kanayama et al. 1990',
};

/** A group's label for a reader: a controller's name for a type ("kim_minor 2", core's
 *  label of a second unlabelled one, reads "Kim & Minor 2008 (2)"), else the label itself. */
export function controllerName(label) {
  const [, type, n] = /^([a-z_]+)(?: (\d+))?$/.exec(label) ?? [];
  const name = CONTROLLER_NAMES[type];
  return name ? (n ? `${name} (${n})` : name) : label;
}
