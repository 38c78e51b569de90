// Paths coloured by robot (the Show panel's "path colour: robot"): the first controller's
// runs held in a wasm Playback of their own, start i as its group i, so that the path data
// it writes (Playback.paths: key = group * 256 + bin * 2 + future) names each stretch's
// robot. Only the runs that changed are handed over again; nothing is held while the
// colouring is off (`clear`).

import { robotColor } from '../colors.js';

export class RobotPaths {
  /** @param {object} pm the wasm package */
  constructor(pm) {
    this.pm = pm;
    this.playback = null;
    this.runs = []; // the run objects held, by start
    this.shape = '';
    this.decoder = new TextDecoder();
    this.cache = { key: '', list: [] };
  }

  /** Holds the first controller's runs of `results` (a run object not held yet is copied in). */
  sync(results, tracks) {
    const { plan } = results;
    const s = plan.settings;
    const runs = results.groups[0].runs;
    const shape = [runs.length, s['limits.v_max'], s['limits.kappa_max'], plan.radius].join(' ');
    if (!this.playback) this.playback = new this.pm.Playback();
    if (shape !== this.shape) {
      this.playback.configure(runs.length, 1, s['limits.v_max'], s['limits.kappa_max'], plan.radius, true, []);
      this.runs = [];
      this.shape = shape;
    }
    runs.forEach((run, i) => {
      if (this.runs[i] === run) return;
      this.runs[i] = run;
      this.playback.setTrack(i, 0, run ? run.samples.t : new Float64Array(0), []);
    });
    this.tracks = tracks;
  }

  /** The stretches at display time `t`: [{ robot, future, path: Path2D }], points closer than
   *  `tolerance` (m) to the last left out (Playback.paths). */
  paths(t, tolerance = 0) {
    const key = `${t}|${this.tracks}|${tolerance}`;
    if (this.cache.key !== key) {
      const text = this.decoder.decode(this.playback.paths(t, tolerance));
      this.cache = {
        key,
        list: text ? text.split('\n').map((line) => {
          const cut = line.indexOf(' ');
          const k = Number(line.slice(0, cut));
          return { robot: k >> 8, future: k & 1, path: new Path2D(line.slice(cut + 1)) };
        }) : [],
      };
    }
    return this.cache.list;
  }

  /** Strokes every stretch in its robot's colour (the future faded); `px` is one CSS pixel
   *  in path units (the caller has set the transform to path data units), `tolerance` as for `paths`. */
  draw(ctx, t, px, tolerance = 0) {
    ctx.save();
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.setLineDash([]);
    ctx.lineWidth = 2.5 * px;
    for (const { robot, future, path } of this.paths(t, tolerance)) {
      ctx.strokeStyle = robotColor(robot);
      ctx.globalAlpha = future ? 0.35 : 1;
      ctx.stroke(path);
    }
    ctx.restore();
  }

  /** Lets go of every run (the colouring is off). */
  clear() {
    this.playback?.free();
    this.playback = null;
    this.runs = [];
    this.shape = '';
    this.cache = { key: '', list: [] };
  }
}
