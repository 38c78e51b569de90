// Scenario documents: the presets, share-link encoding, and small immutable edits.

const PI = Math.PI;
// Samples every 20 ms; the adaptive steps at 1e-8 m: about as accurate as the page's RK4 at
// dt = 10 ms was (the presets' Kim–Minor runs within 1.5e-7 m of 1e-12 m runs), with a quarter
// of the default 1e-10 m's law evaluations near a moving reference (docs/speed.md). The laws
// that run RK4 (astolfi) ignore it.
const page = { dt: 0.01, record_every: 2, stop_distance: 0.001, tolerance: 1e-8 };

/** The presets offered by the page, reproducing the paper's figures.
 *  Intermediate goals are left to core's default (planned for kim_minor only), but for
 *  compare mode, where Kim–Minor runs direct like the laws it is compared with. */
export const PRESETS = {
  fig5: {
    name: 'Fig. 5 posture regulation: e(0) = 2 m, θ(0) = α(0) = nπ/4',
    limits: { v_max: 0.5, kappa_max: 3 },
    task: { type: 'posture', goal: { x: 0, y: 0, heading: 0 } },
    starts: [-3, -2, -1, 0, 1, 2, 3, 4].map((n) => ({ e: 2, theta: (n * PI) / 4, alpha: (n * PI) / 4 })),
    sim: { ...page, duration: 60 },
  },
  fig6: {
    name: 'Fig. 6 trajectory tracking: v_des = 0.1 m/s, κ_des = 1 1/m, Q1–Q3',
    limits: { v_max: 0.5, kappa_max: 3 },
    task: { type: 'trajectory', path: { type: 'arc', start: { x: 0, y: 0, heading: 0 }, curvature: 1 }, speed: 0.1 },
    starts: [-PI / 12, 0, PI / 12].map((theta) => ({ e: 0.5, theta, alpha: 0 })),
    sim: { ...page, duration: 40 },
  },
  path: {
    name: 'Path following: a line at 0.2 m/s; the reference waits for far robots',
    limits: { v_max: 0.5, kappa_max: 3 },
    task: { type: 'path', path: { type: 'line', start: { x: 0, y: 0, heading: 0 } }, speed: 0.2, wait_distance: 1 },
    starts: [
      { x: -2, y: 0.8, heading: 0 },
      { x: -1.5, y: -1, heading: 0.8 },
      { x: -2.5, y: 0.2, heading: -1 },
    ],
    sim: { ...page, duration: 40 },
  },
  waypoints: {
    name: 'Trajectory tracking along waypoints rounded within κ_max',
    limits: { v_max: 0.5, kappa_max: 3 },
    task: { type: 'trajectory', speed: 0.15, path: { type: 'waypoints', points: [[0, 0], [2, 0], [2, 2], [0, 2], [0, 1]] } },
    starts: [
      { x: -0.6, y: 0.4, heading: -0.5 },
      { x: -1, y: 0, heading: 0 },
    ],
    sim: { ...page, duration: 90 },
  },
  compare: {
    name: 'Compare mode: Kim–Minor against the classic unicycle laws from Fig. 5 starts',
    limits: { v_max: 0.5, kappa_max: 3 },
    task: { type: 'posture', goal: { x: 0, y: 0, heading: 0 }, intermediate_goals: false },
    starts: [1, 2, 4].map((n) => ({ e: 2, theta: (n * PI) / 4, alpha: (n * PI) / 4 })),
    controllers: [{ type: 'kim_minor' }, { type: 'aicardi' }, { type: 'astolfi', v_clamp: 0.5, omega_clamp: 1.5 }, { type: 'park_kuipers' }],
    sim: { ...page, duration: 60 },
  },
  zones: {
    name: 'Zone 2/3 starts: intermediate goals keep each leg within κ_max',
    limits: { v_max: 0.5, kappa_max: 3 },
    task: { type: 'posture', goal: { x: 0, y: 0, heading: 0 } },
    starts: [
      { x: 0.05, y: 0.25, heading: 1 },
      { x: 0.3, y: -0.45, heading: 3 },
      { x: 0.3, y: 0.75, heading: 0 },
    ],
    sim: { ...page, duration: 90 },
  },
};

/** The presets that open with the geometry overlay on (where the view has room for it:
 *  panels/maps.js): the paper's two figures of the law's geometry. */
export const GEOMETRY_PRESETS = ['fig5', 'fig6'];

export const clone = (v) => structuredClone(v);

/** Each preset's JSON text, by name (presetNamed compares with it at every edit). */
const PRESET_TEXTS = Object.entries(PRESETS).map(([name, doc]) => [name, JSON.stringify(doc)]);

/** The preset `doc` is, value for value ('fig5', ...), or 'custom'. `text` is its JSON when the caller has it. */
export function presetNamed(doc, text = JSON.stringify(doc)) {
  return PRESET_TEXTS.find(([, t]) => t === text)?.[0] ?? 'custom';
}

/** The unfinished end of a word or number of JSON: a beginning of `true`, `false`, `null`, or of a number. */
const PARTIAL_WORD = /(?:tr?u?|fa?l?s?|nu?l?|-?\d*\.?\d*(?:[eE][-+]?\d*)?)$/;

/**
 * Whether JSON `text`, which does not parse, is the beginning of one that would: a document cut
 * short on its way (a link a course page or a mail shortened), not mistyped. It is, if closing
 * what it leaves open makes it parse: an unfinished string, a dangling `:` or `,`, a key
 * without its value, an unfinished word or number, the open arrays and objects. (Told from the
 * text, not from the parser's message, which each browser words its own way.)
 */
export function cutShort(text) {
  const closers = [];
  let inString = false, escaped = false;
  for (const c of text) {
    if (inString) {
      if (escaped) escaped = false;
      else if (c === '\\') escaped = true;
      else if (c === '"') inString = false;
    } else if (c === '"') inString = true;
    else if (c === '{') closers.push('}');
    else if (c === '[') closers.push(']');
    else if ((c === '}' || c === ']') && closers.pop() !== c) return false;
  }
  if (!closers.length && !inString) return false;
  const close = closers.reverse().join('');
  const ends = inString ? [`${escaped ? text.slice(0, -1) : text}"`] : [text.trimEnd(), text.trimEnd().replace(PARTIAL_WORD, '')];
  const parses = (t) => {
    try {
      JSON.parse(t + close);
      return true;
    } catch {
      return false;
    }
  };
  return ends.some((t) => {
    const body = t.replace(/,\s*$/, '');
    return [body, `${body}null`, `${body}:null`].some(parses);
  });
}

/** The share-link hash for a scenario (docs/scenario.md: `#scenario=` + encodeURIComponent(JSON)). */
export function toHash(scenario) {
  return '#scenario=' + encodeURIComponent(JSON.stringify(scenario));
}

/**
 * The scenario text a location hash carries (`#scenario=...`, decoded), or null when there
 * is none. The text is only ever parsed as JSON, by the element: the link is data, never code.
 */
export function scenarioText(hash) {
  if (!hash || hash.length < 2) return null;
  return new URLSearchParams(hash.slice(1)).get('scenario');
}

/** Sets `path` ("task.speed") in a copy of `doc` to `value`; `undefined` deletes it. */
export function withField(doc, path, value) {
  const out = clone(doc);
  const keys = path.split('.');
  let o = out;
  for (const k of keys.slice(0, -1)) {
    if (o[k] === null || typeof o[k] !== 'object') o[k] = {};
    o = o[k];
  }
  const last = keys[keys.length - 1];
  if (value === undefined) delete o[last];
  else o[last] = value;
  return out;
}

/** Reads `path` from `doc`, or undefined. */
export function getField(doc, path) {
  return path.split('.').reduce((o, k) => (o === undefined || o === null ? undefined : o[k]), doc);
}

/**
 * A task block switched to `type`, keeping the fields that still apply. A new path task
 * gets the page's starting example (Fig. 6's arc at 0.1 m/s); what a field left out means
 * is core's business (the panel shows the values in force, from the simulation's plan).
 */
export function switchTask(task, type) {
  const keep = (...fields) => Object.fromEntries(fields.filter((f) => task[f] !== undefined).map((f) => [f, task[f]]));
  if (type === 'posture') return { type, ...keep('goal', 'intermediate_goals') };
  const path = task.path ?? { type: 'arc', curvature: 1 };
  const speed = task.speed ?? 0.1;
  if (type === 'trajectory') return { type, path, speed };
  return { type, path, speed, ...keep('wait_distance') };
}

/**
 * A path block switched to `type`: new waypoints are a 2 m square from `from` (the path's
 * start in force, `{ x, y }`, from the simulation's plan).
 */
export function switchPath(path, type, from) {
  const start = path.start;
  if (type === 'arc') return { type, ...(start && { start }), curvature: path.curvature ?? 1 };
  if (type === 'line') return { type, ...(start && { start }) };
  const { x, y } = from;
  return { type, points: path.points ?? [[x, y], [x + 2, y], [x + 2, y + 2], [x, y + 2]] };
}
