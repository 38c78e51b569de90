//! One time step: the prologue (first evaluation, monitoring, recording, stop rules, legs,
//! capture), then RK4 substeps; and two runs stepped in lockstep with interleaved stages.

use super::eval::{Eval, State};
use super::Simulation;
use crate::geometry::{PolarError, Pose};
use crate::law::Law;
use crate::numeric::math::norm;

/// What the first part of a step decided.
#[allow(clippy::large_enum_variant)] // returned once per step and consumed at once; a box would allocate
enum Prologue {
    /// The step is over: `true` if the run goes on (a leg began, a captured step was
    /// taken), `false` once it is done.
    Over(bool),
    /// Integrate `n` RK4 substeps of `h` from `x0`, whose first evaluation is `k1`.
    Integrate { x0: State, k1: Eval, n: u32, h: f64 },
}

/// One RK4 substep for each of `N` runs at once, stage by stage: lane `l` advances
/// `sims[l]` by `h[l]` from `x[l]`, whose first evaluation is `k[l]` (its anchor in
/// `sims[l].anchor`). Returns each new state and the distance driven. The lanes are
/// independent; interleaving them only lets their dependency chains overlap.
#[inline(always)]
fn rk4_lanes<const N: usize>(sims: [&Simulation; N], x: [&State; N], k: [&Eval; N], h: [f64; N]) -> [(State, f64); N] {
    let mut k2 = [[0.0; 6]; N];
    for l in 0..N {
        k2[l] = sims[l].stage(x[l], &k[l].deriv, 0.5 * h[l], &k[l].polar);
    }
    let mut k3 = [[0.0; 6]; N];
    for l in 0..N {
        k3[l] = sims[l].stage(x[l], &k2[l], 0.5 * h[l], &k[l].polar);
    }
    let mut k4 = [[0.0; 6]; N];
    for l in 0..N {
        k4[l] = sims[l].stage(x[l], &k3[l], h[l], &k[l].polar);
    }
    let mut out = [(*x[0], 0.0); N];
    for l in 0..N {
        let mut d = [0.0; 6];
        for (j, dj) in d.iter_mut().enumerate() {
            *dj = (k[l].deriv[j] + 2.0 * (k2[l][j] + k3[l][j]) + k4[l][j]) / 6.0;
        }
        let next = Simulation::offset(x[l], &d, h[l]);
        out[l] = (next, norm(next.pose.position - x[l].pose.position));
    }
    out
}

/// An intermediate leg ends within this fraction of the radius of its goal.
pub(crate) const VIA_FRACTION: f64 = 0.25;

/// Tracking and following runs hold the polar angles below `GUARD_FRACTION * stop_distance`.
///
/// Near a moving reference the closed loop has a fast mode of rate about
/// `(2 |v| + v_r) / e` (lateral offsets are corrected along ever smaller manifold
/// circles), so it grows stiff as `e -> 0`. Each step is split into RK4 substeps that
/// resolve that rate (at most [`MAX_SUBSTEPS`]). Below the guard a run headed along its
/// reference (see [`CAPTURE_HEADING`]) is *captured*:
/// the bearing carries no information a real sensor could give, so the robot rides
/// with the reference frame at its last offset, commanded with the law's equilibrium
/// `v = v_r`, `omega = omega_r`, and `e` stays there.
pub(crate) const GUARD_FRACTION: f64 = 0.01;

/// The capture guard takes only a robot headed within this angle (rad) of its reference's
/// heading: riding with R at the law's equilibrium command moves the robot along R's
/// heading, which a unicycle turned away from it cannot do. A converging run reaches the
/// guard turned by about `e` times the path's curvature (1e-5 rad in Fig. 6); one that
/// reverses into R turned away from it (a start the law drives backwards) is not converged,
/// and its run goes on through R.
pub(crate) const CAPTURE_HEADING: f64 = 0.01;

/// True if a robot turned by `dheading` (rad, any number of turns) from its reference's
/// heading, commanded at speed `v` beside a reference moving at `v_r` (m/s), may be captured:
/// headed along R (see [`CAPTURE_HEADING`]) and, once it has moved (`started`), driving with
/// it, its speed within half of `v_r`'s. A robot reversing into R headed along it (`v` near
/// `-v_r`) is not converged either: riding would flip its speed. At `t = 0` the command
/// comes from a bearing inside the guard, which carries no information: the heading alone
/// decides.
pub(crate) fn capturable(dheading: f64, v: f64, v_r: f64, started: bool) -> bool {
    libm::fabs(crate::numeric::angle::wrap(dheading)) <= CAPTURE_HEADING
        && (!started || libm::fabs(v - v_r) <= 0.5 * libm::fabs(v_r))
}

/// Most RK4 substeps one time step is split into.
pub(crate) const MAX_SUBSTEPS: u32 = 1000;

impl Simulation {
    /// Advances one time step; returns `false` (and does nothing) once the run is done.
    ///
    /// Each call first evaluates the law at the current state (monitoring and, every
    /// `record_every` steps, recording it), applies the stop rules, then takes one
    /// RK4 step of the robot, reference parameter and actuator states.
    pub fn step(&mut self) -> bool {
        if self.adaptive.is_some() {
            return self.adaptive_step();
        }
        let prologue = self.prologue();
        self.complete(prologue)
    }

    /// Advances `a` and `b` one step each, exactly as [`Simulation::step`] would, with
    /// their RK4 stages interleaved when both take a single substep: the two dependency
    /// chains then overlap in the CPU (1.35x natively, about 1.3x in wasm).
    pub(crate) fn step_pair(a: &mut Simulation, b: &mut Simulation) -> [bool; 2] {
        if a.adaptive.is_some() || b.adaptive.is_some() {
            return [a.step(), b.step()];
        }
        match (a.prologue(), b.prologue()) {
            (
                Prologue::Integrate { x0: xa, k1: ka, n: 1, h: ha },
                Prologue::Integrate { x0: xb, k1: kb, n: 1, h: hb },
            ) => {
                let [(na, da), (nb, db)] = rk4_lanes([&*a, &*b], [&xa, &xb], [&ka, &kb], [ha, hb]);
                a.end_step(na, da, &ka.polar, 1);
                b.end_step(nb, db, &kb.polar, 1);
                [true, true]
            }
            (pa, pb) => [a.complete(pa), b.complete(pb)],
        }
    }

    #[inline(always)]
    fn complete(&mut self, prologue: Prologue) -> bool {
        match prologue {
            Prologue::Over(more) => more,
            Prologue::Integrate { x0, k1, n, h } => {
                self.integrate(x0, k1, n, h);
                true
            }
        }
    }

    /// The first part of a step: the first evaluation, monitoring, recording, stop rules,
    /// legs, capture; then how to integrate (or that the step is over).
    #[inline(always)]
    fn prologue(&mut self) -> Prologue {
        if self.done {
            return Prologue::Over(false);
        }
        let x0 = self.state;
        let previous = self.polar;
        let k1 = self.first_eval(&x0, &previous);
        let first = self.last.is_none();
        self.last = Some((k1.reference.pose, k1.polar.e));
        self.monitor.observe(k1.command, k1.applied);
        let e = k1.polar.e;
        let stop = self.sim.stop_distance;
        let last_leg = self.legs.len() == self.tasks.len();
        if e < stop && last_leg {
            self.below_since.get_or_insert(self.t);
        } else {
            self.below_since = None;
        }
        if self.record && (first || self.steps % u64::from(self.sim.record_every) == 0) {
            self.record(self.sample(&k1));
        }
        let reference_stopped = self.task().is_posture() || (k1.reference.motion.v_r == 0.0 && self.task().has_end());
        let arrived = if last_leg { reference_stopped && e < stop } else { e < VIA_FRACTION * self.radius };
        if arrived && !last_leg {
            if let Some(leg) = self.legs.last_mut() {
                leg.end_time = self.t;
            }
            self.begin_leg();
            return Prologue::Over(true);
        }
        if arrived || self.t >= self.sim.duration - 0.5 * self.sim.dt {
            self.finish(&k1);
            return Prologue::Over(false);
        }
        let v_r = k1.reference.motion.v_r;
        let tracking = self.captured.is_none() && !self.task().is_posture() && matches!(self.law, Law::KimMinor(_));
        let dheading = x0.pose.heading - k1.reference.pose.heading;
        let capturable = tracking && capturable(dheading, k1.command.v, v_r, self.steps > 0);
        if tracking && self.adaptive.is_none() {
            // The bearing is held below the capture guard only for a run the guard may take;
            // one it refuses goes on through R with the law's own hold (see `hold`).
            self.hold = if capturable { self.guard } else { PolarError::GUARD };
        }
        if capturable && e < self.guard {
            let reference = &k1.reference.pose;
            self.captured = Some((reference.to_local(x0.pose.position), x0.pose.heading - reference.heading, self.t));
        }
        if let Some((offset, dheading, _)) = self.captured {
            let h = self.sim.dt;
            // s' = v_r is constant while captured (e is frozen), so one Euler step is exact.
            let s1 = x0.s + h * v_r;
            let reference = self.task().reference(s1, |_| e).pose;
            let pose = Pose { position: reference.to_world(offset), heading: reference.heading + dheading };
            self.path_length += norm(pose.position - x0.pose.position);
            self.state = State { pose, s: s1, actual: k1.command };
            self.steps += 1;
            self.substeps += 1;
            self.evaluations += 1;
            self.t = self.steps as f64 * h;
            self.polar = self.polar_at(&self.state, &k1.polar);
            return Prologue::Over(true);
        }
        let stiff = self.law.stiffness(k1.command, v_r, e) * self.sim.dt;
        let n = if stiff > 1.0 { libm::ceil(stiff).min(f64::from(MAX_SUBSTEPS)) as u32 } else { 1 };
        Prologue::Integrate { x0, k1, n, h: self.sim.dt / f64::from(n) }
    }

    /// `n` RK4 substeps of `h` from `x0` (first evaluation `k1`), then the step's end.
    #[inline(always)]
    fn integrate(&mut self, x0: State, k1: Eval, n: u32, h: f64) {
        let (mut x, mut k, mut driven) = (x0, k1, 0.0);
        for i in 0..n {
            if i > 0 {
                let previous = k.polar;
                k = self.first_eval(&x, &previous);
            }
            let [(next, d)] = rk4_lanes([&*self], [&x], [&k], [h]);
            driven += d;
            x = next;
        }
        self.end_step(x, driven, &k.polar, n);
    }

    #[inline(always)]
    fn end_step(&mut self, x: State, driven: f64, last: &PolarError, substeps: u32) {
        self.path_length += driven;
        self.state = x;
        self.steps += 1;
        self.substeps += u64::from(substeps);
        self.evaluations += 4 * u64::from(substeps);
        self.t = self.steps as f64 * self.sim.dt;
        // The next step's first evaluation computes the bearing at the new state; unwrapping
        // it against the last substep's is exact as long as it turned by less than pi.
        self.polar = *last;
    }
}
