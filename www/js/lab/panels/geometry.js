// The geometry overlay (Show: "geometry e, θ, α"): for the selected run at the display
// time, the paper's polar error drawn where it is — e as the segment from the robot to its
// reference R, θ as the arc at R from R's heading to the direction robot → R, α as the arc
// at the robot from its heading to the same direction — with the manifold circle the run
// converges along, the gap z₁ between the robot and that circle along e, and in posture
// regulation the circle of the same family through the robot (the one it keeps to once
// z₂ = 0). Every number
// is the recorded sample at that time (core's e, θ, α, z₁, z₂; Playback.sample interpolates
// between samples); the arcs span the recorded angles, drawn at the recorded poses. A
// readout over the canvas (data-testid="geometry-values") gives the live values.

import { CIRCLE_COLORS } from '../../colors.js';
import { around } from '../labels.js';
import { shown } from '../format.js';

const CIRCLES = [{ label: 'I', color: CIRCLE_COLORS.I }, { label: 'II', color: CIRCLE_COLORS.II }];

const INK = '#1d2330';
const Z1 = '#d1495b';
const THETA = '#2a7ab0';
const ALPHA = '#e07b00';
const OWN = '#5b6170';
/** The robot's circle is drawn up to this radius on screen (px): beyond, it is a line here. */
const OWN_MAX_PX = 1e5;
/** |z₂| (rad) within which the robot heads along its own circle: drawn full, else faint. */
const OWN_Z2 = (5 * Math.PI) / 180;
const DEG = 180 / Math.PI;
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const fmt = shown;

export function mountGeometry(lab) {
  const { root } = lab;
  const readout = root.querySelector('[data-testid="geometry-values"]');
  // (θ and α are continuous, so z₂ = θ + α is not wrapped either: −270° is the turn the law
  // still has to take out, not −270° + 360°; the glossary says so.)
  let shown = '';

  let shownAt = -Infinity;
  function show(text, data) {
    if (text === shown) return;
    // While a handle is dragged, the values change every frame: paced like the panels of
    // numbers (store.js); the drag's final answer is drawn, and shown, once it has ended.
    if (text && !lab.store.due(shownAt)) return;
    shown = text;
    shownAt = performance.now();
    readout.hidden = !text;
    readout.textContent = text;
    for (const [k, v] of Object.entries(data)) readout.dataset[k] = String(v);
  }

  /**
   * Draws the overlay for `state` on `ctx` (CSS px, y down), with world → screen `toScreen`
   * and `scale` px per m, its labels placed by `labels` (labels.js). Returns the marks it
   * drew (for the key), or an empty list.
   */
  function draw(state, { ctx, toScreen, scale, labels }) {
    const { results, selected, time } = state;
    const run = results?.groups[selected.group]?.runs[selected.index];
    const s = state.show.geometry && run && lab.playback ? lab.playback.sample(selected.group, selected.index, time) : [];
    if (!s.length) {
      show('', {});
      return [];
    }
    const at = (name) => s[lab.series.indexOf(name)];
    const [e, theta, alpha, z1, z2] = ['e', 'theta', 'alpha', 'z1', 'z2'].map(at);
    const legIndex = Math.min(run.legs.length - 1, Math.max(0, Math.round(at('leg'))));
    const leg = run.legs[legIndex];
    const circle = leg?.circle === 'II' ? 1 : 0;
    const who = results.groups.length > 1 ? `Robot ${selected.index} (${results.groups[selected.group].name})` : `Robot ${selected.index}`;
    // Each value with its name and unit kept on one line (no-break spaces), the values apart.
    const item = (name, value, unit) => `${name}\u00a0=\u00a0${value}${unit ? `\u00a0${unit}` : ''}`;
    // On a leg towards an intermediate goal, e, θ, α are measured to that goal: said so.
    const legText = run.legs.length > 1 ? `, leg\u00a0${legIndex + 1}\u00a0of\u00a0${run.legs.length}${leg?.intermediate ? ' (R = its intermediate goal)' : ''}` : '';
    const text = [`${who}, ${item('t', fmt(time, 2), 's')}${legText}:`, item('e', fmt(e, 2), 'm'), item('θ', `${fmt(theta * DEG, 1)}°`),
      item('α', `${fmt(alpha * DEG, 1)}°`), item('z₁', fmt(z1, 2), 'm'), item('z₂', `${fmt(z2 * DEG, 1)}°`), `Circle\u00a0${CIRCLES[circle].label}`].join('   ');
    show(text, { robot: selected.index, group: selected.group, time, e, theta, alpha, z1, z2, circle: CIRCLES[circle].label });

    const P = toScreen({ x: at('x'), y: at('y') });
    const R = toScreen({ x: at('ref_x'), y: at('ref_y') });
    const phi = at('heading'), phiR = at('ref_heading');
    const radius = s[lab.series.length];
    const centre = toScreen({ x: s[lab.series.length + 1 + 2 * circle], y: s[lab.series.length + 2 + 2 * circle] });
    const marks = ['geometry'];
    ctx.save();
    ctx.lineCap = 'round';

    // The circle it converges along, solid over the dashed pair.
    ctx.strokeStyle = CIRCLES[circle].color;
    ctx.lineWidth = 2.5;
    ctx.globalAlpha = 0.85;
    ctx.beginPath(); ctx.arc(centre.x, centre.y, radius * scale, 0, 2 * Math.PI); ctx.stroke();
    ctx.globalAlpha = 1;
    // In posture regulation, the circle of that family through the robot (core's): once
    // z₂ = 0 the robot heads along it and keeps to it into R. (A moving reference's robot
    // does reach the manifold circle: no such circle is drawn.) Left out where it is a line.
    const [ownRadius, ownX, ownY] = s.slice(lab.series.length + 5);
    const posture = results.plan.settings['task.type'] === 'posture';
    if (posture && Number.isFinite(ownRadius) && ownRadius * scale < OWN_MAX_PX) {
      // Faint while the robot still turns (|z₂| over OWN_Z2): it is the circle it would
      // keep to now, not yet the one it drives.
      const c = toScreen({ x: ownX, y: ownY });
      ctx.strokeStyle = OWN; ctx.lineWidth = 1.5; ctx.setLineDash([8, 4, 2, 4]);
      ctx.globalAlpha = Math.abs(z2) <= OWN_Z2 ? 1 : 0.35;
      ctx.beginPath(); ctx.arc(c.x, c.y, ownRadius * scale, 0, 2 * Math.PI); ctx.stroke();
      ctx.globalAlpha = 1;
      ctx.setLineDash([]);
      marks.push('own-circle');
    }

    const px = e * scale;
    if (px >= 4) {
      const u = { x: (R.x - P.x) / px, y: (R.y - P.y) / px }; // screen unit vector robot -> R
      // e: the segment robot -> R.
      ctx.strokeStyle = INK; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(P.x, P.y); ctx.lineTo(R.x, R.y); ctx.stroke();
      // z1: from the robot along e to the manifold (e - z1 = 2 r |sin θ| from R).
      const m = (e - z1) * scale;
      const M = { x: R.x - u.x * m, y: R.y - u.y * m };
      if (Math.hypot(M.x - P.x, M.y - P.y) >= 2) {
        ctx.strokeStyle = Z1; ctx.lineWidth = 4; ctx.globalAlpha = 0.8;
        ctx.beginPath(); ctx.moveTo(P.x, P.y); ctx.lineTo(M.x, M.y); ctx.stroke();
        ctx.globalAlpha = 1;
      }
      ctx.fillStyle = Z1;
      ctx.beginPath(); ctx.arc(M.x, M.y, 3, 0, 2 * Math.PI); ctx.fill();
      marks.push('z1');

      // Rays the angles are measured from (the headings) and to (the direction robot -> R).
      const ray = (o, a, len, color, dash) => {
        ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.setLineDash(dash);
        ctx.beginPath(); ctx.moveTo(o.x, o.y); ctx.lineTo(o.x + len * Math.cos(-a), o.y + len * Math.sin(-a)); ctx.stroke();
        ctx.setLineDash([]);
      };
      const beta = Math.atan2(-u.y, u.x); // world angle of robot -> R
      const arm = Math.min(44, Math.max(26, 0.45 * px));
      ray(R, phiR, arm + 8, THETA, [4, 3]);
      ray(R, beta, arm + 8, INK, [2, 3]);
      ray(P, phi, arm + 8, ALPHA, [4, 3]);
      const arc = (o, from, sweep, r, color) => {
        ctx.strokeStyle = color; ctx.lineWidth = 2;
        ctx.beginPath(); ctx.arc(o.x, o.y, r, -from, -(from + sweep), sweep > 0); ctx.stroke();
        const mid = -(from + sweep / 2);
        return { x: o.x + (r + 12) * Math.cos(mid), y: o.y + (r + 12) * Math.sin(mid) };
      };
      const tTheta = arc(R, phiR, wrap(theta), arm * 0.7, THETA);
      const tAlpha = arc(P, phi, wrap(alpha), arm * 0.55, ALPHA);
      const bold = '600 13px system-ui, sans-serif';
      const near = [[0, 0], [10, 0], [-10, 0], [0, 10], [0, -10], [14, 14], [-14, 14], [14, -14], [-14, -14], ...around(26)];
      labels.place(`θ = ${fmt(theta * DEG, 1)}°`, tTheta.x, tTheta.y, THETA, { offsets: near, font: bold });
      labels.place(`α = ${fmt(alpha * DEG, 1)}°`, tAlpha.x, tAlpha.y, ALPHA, { offsets: near, font: bold });
      // e's label beside the middle of the segment, on either side.
      const n = { x: -u.y, y: u.x };
      const mid = { x: (P.x + R.x) / 2, y: (P.y + R.y) / 2 };
      const side = [14, -14, 26, -26].map((d) => [n.x * d, n.y * d]);
      const along = [0.25, -0.25].flatMap((k) => [14, -14, 28, -28].map((d) => [u.x * k * px + n.x * d, u.y * k * px + n.y * d]));
      labels.place(`e = ${fmt(e, 2)} m`, mid.x, mid.y, INK, { offsets: [...side, ...along, ...around(40)], font: bold });
      if (Math.abs(z1) * scale >= 10) labels.place(`z₁ = ${fmt(z1, 2)} m`, (P.x + M.x) / 2, (P.y + M.y) / 2, Z1, { offsets: [...side.map(([x, y]) => [-x, -y]), ...around(24), ...around(44)] });
      marks.push('theta', 'alpha');
    }
    ctx.restore();
    return marks;
  }

  return { draw };
}
