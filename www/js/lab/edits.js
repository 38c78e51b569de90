// Edits of the scenario document, as pure functions from (document, what the user did) to
// the next document. World poses the document does not spell out (polar starts, a goal or
// a path start left out) come from the simulation's plan: core resolved them.
//
// The rule for the goal (the path's start in tracking and following): moving or turning it
// carries every start with it. Polar starts are stored relative to it and follow by
// themselves; Cartesian ones (any start that was dragged) are moved by the same rigid
// motion, so the whole fan keeps its shape. A start moves alone only when it is dragged.

import { clone, getField, switchPath, switchTask, withField } from '../scenario.js';

/** Keyboard steps of a focused handle: metres per arrow press, radians per turn press. */
export const STEP = 0.05;
export const TURN = (5 * Math.PI) / 180;

const round = (v, d = 3) => Math.round(v * 10 ** d) / 10 ** d;

/** The task in force is posture regulation (core's reading of the document). */
export const isPosture = (plan) => plan?.settings['task.type'] === 'posture';

/** The controller block the panel edits: the first of `controllers` in compare mode. */
export const primary = (doc) => doc.controllers?.[0] ?? doc.controller ?? {};
export const primaryPath = (doc) => (doc.controllers ? 'controllers.0' : 'controller');

/** The document path of panel field `name` ('controller.k1' -> 'controllers.0.k1' in compare mode). */
export const docPath = (doc, name) => name.replace(/^controller\./, `${primaryPath(doc)}.`);

/** What dragging the scene's own handles does, for the hint under the world view. */
export function dragRule(doc, plan) {
  if (doc?.task?.path?.type === 'waypoints') return 'drag a waypoint to reshape the path (the robots stay where they are)';
  return isPosture(plan) || !plan ? 'drag the goal (its dot or heading tip) and every robot moves with it'
    : 'drag the path\'s start (its dot or heading tip) and every robot moves with it';
}

/** Where the goal (posture) or the path's start is: the document's, else the plan's reference. */
function anchor(doc, plan) {
  const base = isPosture(plan) ? 'task.goal' : 'task.path.start';
  const own = getField(doc, base);
  const ref = plan?.reference;
  return { base, pose: { ...ref, ...own } };
}

/** Start i's world pose: the document's own when Cartesian (so a drag shows at once), else core's. */
export function startPose(doc, plan, i) {
  const s = doc.starts?.[i];
  if (s && Number.isFinite(s.x) && Number.isFinite(s.y) && Number.isFinite(s.heading)) return { x: s.x, y: s.y, heading: s.heading };
  return plan?.starts[i] ?? null;
}

/** Every draggable pose: [{ name, kind: 'position' | 'heading', x, y, heading, owner }]. */
export function handles(doc, plan) {
  if (!doc || !plan) return [];
  const list = [];
  const add = (name, kind, pose, owner) => list.push({ name, kind, x: pose.x, y: pose.y, heading: pose.heading, owner });
  const points = doc.task?.path?.type === 'waypoints' ? doc.task.path.points : null;
  if (points) {
    points.forEach(([x, y], k) => add(`path-${k}`, 'position', { x, y, heading: 0 }, 'path'));
  } else {
    const { pose } = anchor(doc, plan);
    const owner = isPosture(plan) ? 'goal' : 'path';
    add('goal-position', 'position', pose, owner);
    add('goal-heading', 'heading', pose, owner);
  }
  for (let i = 0; i < plan.shown; i++) {
    const p = startPose(doc, plan, i);
    if (!p) continue;
    add(`robot-${i}-position`, 'position', p, i);
    add(`robot-${i}-heading`, 'heading', p, i);
  }
  return list;
}

/** The position handle of the pose document field `field` names ('task.path.points[2]' →
 *  'path-2', 'starts[1].x' → 'robot-1-position', 'task.goal.heading' → 'goal-position'), or ''. */
export function handleOf(field = '') {
  const point = /^task\.path\.points\[(\d+)\]/.exec(field);
  if (point) return `path-${point[1]}`;
  const start = /^starts\[(\d+)\]/.exec(field);
  if (start) return `robot-${start[1]}-position`;
  return /^task\.(goal|path\.start)\b/.test(field) ? 'goal-position' : '';
}

/** The document with handle `name` moved to world point `w`, or turned towards it; for
 *  `robot-<i>-phase` (a start dragged in a plane of the phase portrait), `w` is
 *  { e, theta, alpha }: the start given about the goal. */
export function moveHandle(doc, plan, name, w) {
  const phase = /^robot-(\d+)-phase$/.exec(name);
  if (phase) {
    const starts = clone(doc.starts);
    starts[Number(phase[1])] = { e: round(w.e), theta: round(w.theta, 4), alpha: round(w.alpha, 4) };
    return { ...doc, starts };
  }
  const robot = /^robot-(\d+)-(position|heading)$/.exec(name);
  if (robot) {
    const i = Number(robot[1]);
    const p = startPose(doc, plan, i);
    if (!p) return doc;
    const next = robot[2] === 'position' ? { ...p, x: w.x, y: w.y } : { ...p, heading: Math.atan2(w.y - p.y, w.x - p.x) };
    const starts = clone(doc.starts);
    starts[i] = { x: round(next.x), y: round(next.y), heading: round(next.heading, 4) };
    return { ...doc, starts };
  }
  if (name === 'goal-position' || name === 'goal-heading') {
    const { base, pose } = anchor(doc, plan);
    const next = name === 'goal-position'
      ? { ...pose, x: round(w.x), y: round(w.y) }
      : { ...pose, heading: round(Math.atan2(w.y - pose.y, w.x - pose.x), 4) };
    const moved = withField(doc, base, { x: next.x, y: next.y, heading: next.heading });
    return carryStarts(moved, pose, next);
  }
  const point = /^path-(\d+)$/.exec(name);
  if (point) {
    const points = clone(doc.task.path.points);
    points[Number(point[1])] = [round(w.x), round(w.y)];
    return withField(doc, 'task.path.points', points);
  }
  return doc;
}

/** `doc` with its Cartesian starts moved by the rigid motion that takes pose `from` to `to`
 *  (polar starts are relative to the goal already). */
function carryStarts(doc, from, to) {
  if (!Array.isArray(doc.starts)) return doc;
  const turn = (to.heading ?? 0) - (from.heading ?? 0);
  const c = Math.cos(turn), s = Math.sin(turn);
  let changed = false;
  const starts = doc.starts.map((p) => {
    if (!(p && Number.isFinite(p.x) && Number.isFinite(p.y) && Number.isFinite(p.heading))) return p;
    const dx = p.x - from.x, dy = p.y - from.y;
    const q = { ...p, x: round(to.x + c * dx - s * dy, 6), y: round(to.y + s * dx + c * dy, 6), heading: round(p.heading + turn, 6) };
    changed ||= q.x !== p.x || q.y !== p.y || q.heading !== p.heading;
    return q;
  });
  return changed ? { ...doc, starts } : doc;
}

/** The document after an arrow key on handle `name`: `dx`, `dy` steps or `turn` steps. */
export function keyHandle(doc, plan, name, { dx, dy, turn }) {
  let pose;
  if (name.startsWith('robot-')) pose = startPose(doc, plan, Number(name.split('-')[1]));
  else if (name.startsWith('path-')) {
    const [x, y] = doc.task.path.points[Number(name.split('-')[1])];
    pose = { x, y, heading: 0 };
  } else pose = anchor(doc, plan).pose;
  if (!pose) return doc;
  const target = name.endsWith('-heading')
    ? { x: pose.x + Math.cos(pose.heading + turn * TURN), y: pose.y + Math.sin(pose.heading + turn * TURN) }
    : { x: pose.x + dx * STEP, y: pose.y + dy * STEP };
  return moveHandle(doc, plan, name, target);
}

/** The document with one more robot: a polar start at 1.5 m, spread round the reference. */
export function addRobot(doc) {
  const n = doc.starts?.length ?? 0;
  const theta = (((n * 137.508) % 360) - 180) * (Math.PI / 180);
  return { ...doc, starts: [...(doc.starts ?? []), { e: 1.5, theta: round(theta, 4), alpha: 0 }] };
}

/** The document without its last robot (it keeps one). */
export function removeRobot(doc) {
  return (doc.starts?.length ?? 0) > 1 ? { ...doc, starts: doc.starts.slice(0, -1) } : doc;
}

/** The document with the compared controllers `types` after the primary one (whose type is
 *  the document's, else the one core runs: the plan's first group). */
export function compareWith(doc, plan, types) {
  const first = { type: plan?.groups[0].controller, ...primary(doc) };
  const next = { ...doc };
  delete next.controller;
  delete next.controllers;
  if (types.length) next.controllers = [first, ...types.map((type) => ({ type }))];
  else if (Object.keys(first).length) next.controller = first;
  return next;
}

/**
 * The document after panel field `name` took `value` (a checkbox's boolean, a select's or
 * an input's text). `summary` is the first run's summary (for the gains in force).
 */
export function setField(doc, plan, name, value, summary) {
  if (name === 'task.type') return { ...doc, task: switchTask(doc.task ?? {}, value) };
  if (name === 'task.path.type') return withField(doc, 'task.path', switchPath(doc.task?.path ?? {}, value, plan?.reference ?? {}));
  if (name === 'actuator.type') return { ...doc, actuator: { type: value } };
  if (name === 'gains.manual') {
    const c = primary(doc);
    // Manual gains start from the gains in force (the paper's rule, as core evaluated it).
    if (value && !(Number.isFinite(summary?.k1) && Number.isFinite(summary?.k2))) return doc;
    const gains = value ? { k1: round(summary.k1, 4), k2: round(summary.k2, 4) } : { k1: null, k2: null };
    return withField(doc, primaryPath(doc), { ...c, type: 'kim_minor', ...gains });
  }
  const path = docPath(doc, name);
  if (typeof value === 'boolean') return withField(doc, path, value);
  const text = value.trim();
  // An empty number field leaves the value to core (its default); anything else is passed on
  // as typed, so that core names the field when it is not a valid number.
  const parsed = text === '' ? (name.startsWith('controller.') ? null : undefined) : Number.isFinite(Number(text)) ? Number(text) : text;
  return withField(doc, path, parsed);
}
