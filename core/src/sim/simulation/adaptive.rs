//! The adaptive integrator's time step: error-controlled steps of DOP853, or of ROS34PW2 where
//! the closed loop is stiff, in the reference's frame, with the recording, the stop rule
//! and the legs' ends located on the dense output.
//!
//! **The state** is integrated relative to the reference: the robot's offset `xi` from the
//! reference point in the reference's frame (m), its heading relative to the reference's
//! (rad), the path parameter `s` (m), the actuator's `v`, `omega`, and the distance driven:
//!
//! ```text
//! xi'   = v (cos dphi, sin dphi) - (v_r, 0) + omega_r (xi_y, -xi_x)
//! dphi' = omega - omega_r,   s' = v_r,   driven' = |v|
//! ```
//!
//! For posture regulation this is the world frame turned to the goal's; near a moving
//! reference it takes the reference's own motion (an arc, say) out of what the error control
//! must resolve: there the state decays smoothly towards 0 and steps can be long.
//!
//! **Each call** of [`Simulation::step`] takes one accepted step and then records every sample
//! of the uniform grid `t = n dt record_every` inside it from the dense output (degree 7 for
//! DOP853, cubic Hermite for ROS34PW2), the law evaluated exactly at each; locates, by regula
//! falsi on `e = |xi|` of the dense output, the instant `e` reaches the leg's event distance
//! (the stop distance where the reference stands still, a posture goal or a finite path's end;
//! an intermediate goal's radius; or the capture guard of a moving reference), and the instant
//! a moving reference's run gets within the stop distance (its time to converge; the run goes
//! on); and lets the monitor see the command at the step's end (and, for a run that watches its
//! peaks, the crest of |kappa| located inside a step near them).
//!
//! **Stiffness.** Near a moving reference the loop has a mode of rate about `(2 |v| + v_r) / e`
//! ([`crate::Law::stiffness`]). An explicit method is stable only for steps below a few times
//! the inverse of that rate; when the accuracy-limited step is longer than twice that, the step
//! is taken with ROS34PW2 (linearly implicit, L-stable, of order 3, with a forward-difference
//! Jacobian) instead, whose steps only accuracy limits, and the recording grid: a stiff step
//! ends on the next sample instant it would cross, so that samples are accepted states (a run
//! that is only judged, [`Simulation::judged_only`], takes them whole but where its peaks of
//! |kappa| are watched).
//!
//! **Breakpoints.** A waypoint path's curvature is piecewise constant, so `omega_r` (and, at
//! a finite path's end, `v_r`) jumps where a segment ends ([`crate::Path::next_break`]): no
//! step across the jump meets the tolerance. A step that would cross one ends on it instead,
//! its stages seeing the reference on the near side, and the next begins on the far side
//! with the step size the error control proposed before the breakpoint shortened it. Where
//! `v_r` depends on the robot (path following), a step aimed by the rate at its start lands
//! off the breakpoint and is aimed again by the secant, up to [`AIMS`] times.
//!
//! **Forced steps.** Where no step a thousand times shorter than `dt` meets the tolerance
//! (a switching law chattering on its switching surface), one step of `dt` (or to the next
//! breakpoint) is taken without error control (`summary.forced_steps`): only once a step at
//! that floor has been tried and rejected, never for a short proposal carried over.

// `!(x > 0.0)` is true for NaN on purpose: a NaN step or distance is refused like a bad one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::eval::{Eval, State};
use super::step::capturable;
use super::Simulation;
use crate::geometry::{PolarError, Pose};
use crate::law::PolarTrig;
use crate::model::{Command, RefState};
use crate::numeric::angle::unwrap;
use crate::numeric::dop853::{self, Vector, N};
use crate::numeric::math::{clamp, max, min, norm, SinCos};
use crate::numeric::ros34pw2;
use core::cell::Cell;
use glam::DVec2;

/// DOP853's real stability boundary is at `-6.4`; explicit steps keep `h * rate` below this
/// (`rate` is the loop's stiffness as estimated, [`crate::Law::stiffness`]), and so does a
/// forced step, or it is implicit.
const EXPLICIT_LIMIT: f64 = 5.0;
/// Longest step (s). (The polar angles of a step's stages are unwrapped against the step's
/// start, so a step must not turn them by half a turn: a step whose end turned `theta` by
/// more than a quarter turn is taken again, shorter.)
const MAX_STEP: f64 = 5.0;
/// A rejected step shrinks to this multiple of the floor at least, once, before a forced one.
const FLOOR_TRY: f64 = 1.001;
/// Most times a step is aimed again at a breakpoint it missed.
const AIMS: u32 = 4;
/// Longest stretch (s) a captured run rides in one piece (its path length is the sum of chords).
const RIDE_CHUNK: f64 = 0.25;
/// Implicit steps one Jacobian serves (see [`Adaptive::jacobian`]).
const JACOBIAN_REUSE: u32 = 8;
/// Iterations of the event search: regula falsi (Illinois) to `1e-13` of the step.
const EVENT_ITERATIONS: usize = 80;

/// The adaptive integrator's state between steps.
#[derive(Clone, Debug)]
pub(super) struct Adaptive {
    /// Local error tolerance (m), see [`crate::Integrator::Adaptive`].
    tolerance: f64,
    /// The state in the reference's frame and the evaluation there (`None` before a leg's
    /// first step).
    here: Option<(Vector, Vector, Eval)>,
    /// The next step size to try (s); 0 before the first step.
    h: f64,
    /// Index of the next sample of the recording grid.
    next_sample: u64,
    /// Scratch space of the explicit method's stages.
    stages: dop853::Stages,
    /// The Jacobian the implicit steps use (see [`Linearized`]).
    jacobian: Option<Linearized>,
}

/// The Jacobian the implicit steps use, and how many more steps may reuse it (ROS34PW2 keeps
/// its order with any matrix, so a recent one does: it is made afresh after a rejection, at
/// a new leg, or every [`JACOBIAN_REUSE`] steps). Its factored `I - gamma h J` is kept for
/// the next step of the same size: where the steps land on the recording grid near a moving
/// reference, that is most of them.
#[derive(Clone, Debug)]
struct Linearized {
    matrix: ros34pw2::Matrix,
    uses: u32,
    factored: Option<(f64, ros34pw2::Factored)>,
}

impl Adaptive {
    pub(super) fn new(tolerance: f64) -> Self {
        Adaptive { tolerance, here: None, h: 0.0, next_sample: 1, stages: dop853::Stages::default(), jacobian: None }
    }
}

/// The dense output of an accepted step, either method's.
#[allow(clippy::large_enum_variant)] // on the stack for one step, consumed at once
enum Dense {
    Explicit(dop853::Dense),
    Implicit { y0: Vector, f0: Vector, y1: Vector, f1: Vector, h: f64 },
}

impl Dense {
    fn at(&self, theta: f64) -> Vector {
        match self {
            Dense::Explicit(d) => d.at(theta),
            Dense::Implicit { y0, f0, y1, f1, h } => ros34pw2::hermite(y0, f0, y1, f1, *h, theta),
        }
    }
}

/// `e = |xi|` of a state in the reference's frame (m).
fn distance(y: &Vector) -> f64 {
    norm(DVec2::new(y[0], y[1]))
}

impl Simulation {
    /// The state `x` (driven `driven` m so far) in the frame of the reference there.
    fn relative(&self, x: &State, driven: f64) -> Vector {
        let reference = self.task().reference(x.s, |r| norm(x.pose.position - r.position)).pose;
        let xi = reference.to_local(x.pose.position);
        [xi.x, xi.y, x.pose.heading - reference.heading, x.s, x.actual.v, x.actual.omega, driven]
    }

    /// The world state of `y`, the reference there and its heading's sine and cosine.
    fn world(&self, y: &Vector) -> (State, RefState, SinCos) {
        let e = distance(y);
        let reference = self.task().reference(y[3], |_| e);
        let rp = reference.pose;
        let trig = match self.goal_trig {
            Some(goal) => goal,
            None => SinCos::of(rp.heading),
        };
        let (c, s) = (trig.cos, trig.sin);
        let position = rp.position + DVec2::new(c * y[0] - s * y[1], s * y[0] + c * y[1]);
        let x = State {
            pose: Pose { position, heading: rp.heading + y[2] },
            s: y[3],
            actual: Command { v: y[4], omega: y[5] },
        };
        (x, reference, trig)
    }

    /// The derivative of `y` (see the module docs), the law evaluated exactly in the
    /// reference's frame, the angles unwrapped against `previous`. What the stages of a step
    /// evaluate: the polar error and its sines straight from `xi`, one `sincos` of the
    /// relative heading, the reference's motion without its pose.
    fn derivative(&mut self, y: &Vector, previous: &PolarError) -> Vector {
        self.derivative_inlined(y, previous)
    }

    /// [`Self::derivative`]'s body, inlined into the one caller where it pays: the stages of
    /// [`Self::explicit_step`], 11 of a step's 12 evaluations, whose state and derivative
    /// then stay in registers instead of going through memory at each call (measured: 4 to
    /// 5 % less time per evaluation on Fig. 5). Every other caller shares the one copy
    /// [`Self::derivative`] keeps out of line.
    #[inline(always)]
    fn derivative_inlined(&mut self, y: &Vector, previous: &PolarError) -> Vector {
        self.evaluations += 1;
        let (xi, dphi) = (DVec2::new(y[0], y[1]), y[2]);
        let e = norm(xi);
        let (motion, _) = self.task().motion_at(y[3], e);
        let relative = SinCos::of(dphi);
        let (polar, trig, inv_e) = if e >= self.hold {
            let inv_e = 1.0 / e;
            let theta = unwrap(libm::atan2(-xi.y, -xi.x), previous.theta);
            let (sin_theta, cos_theta) = (-xi.y * inv_e, -xi.x * inv_e);
            let sin_alpha = sin_theta * relative.cos - cos_theta * relative.sin;
            (PolarError { e, theta, alpha: theta - dphi }, PolarTrig { sin_theta, cos_theta, sin_alpha }, inv_e)
        } else {
            // Too close for a bearing: hold theta (see PolarError::track).
            let polar = PolarError { e, theta: previous.theta, alpha: previous.theta - dphi };
            (polar, PolarTrig::of(&polar), 1.0 / e)
        };
        let actual = Command { v: y[4], omega: y[5] };
        let (command, _) = self.law.command_near(&polar, &trig, motion, inv_e, None);
        let applied = self.actuator.applied(actual, command);
        let rate = self.actuator.rate(actual, command);
        let (v, omega) = (applied.v, applied.omega);
        [
            v * relative.cos - motion.v_r + motion.omega_r * y[1],
            v * relative.sin - motion.omega_r * y[0],
            omega - motion.omega_r,
            motion.v_r,
            rate.v,
            rate.omega,
            libm::fabs(v),
        ]
    }

    /// [`Self::derivative`] with the path parameter held at `s_max` (m) at most.
    fn derivative_up_to(&mut self, y: &Vector, previous: &PolarError, s_max: f64) -> Vector {
        self.derivative(&held(y, s_max), previous)
    }

    /// The law at `y` as the world sees it (an [`Eval`], for the monitor, the samples and the
    /// stop rules), the derivative of `y` and its world state (which the step that ends at
    /// `y` takes, without converting it again).
    fn evaluate(&mut self, y: &Vector, previous: &PolarError) -> (Eval, Vector, State) {
        let (x, k) = self.world_eval(y, previous);
        (k, self.derivative(y, previous), x)
    }

    /// The world state of `y` and the law there as the world sees it (an [`Eval`]), not
    /// counted. One function of its own: a step's ends, its samples and its crest search
    /// share one copy of the law instead of inlining it each (the wasm's size).
    #[inline(never)]
    fn world_eval(&self, y: &Vector, previous: &PolarError) -> (State, Eval) {
        let (x, reference, trig) = self.world(y);
        (x, self.eval_at(&x, reference, Some(trig), previous, None).0)
    }

    /// One accepted adaptive step (see the module docs); `false` once the run is done.
    pub(super) fn adaptive_step(&mut self) -> bool {
        if self.done {
            return false;
        }
        let Some(mut ad) = self.adaptive.take() else { return false };
        let more = self.adaptive_step_with(&mut ad);
        self.adaptive = Some(ad);
        more
    }

    fn adaptive_step_with(&mut self, ad: &mut Adaptive) -> bool {
        if let Some((offset, dheading, _)) = self.captured {
            return self.ride(ad, offset, dheading);
        }
        // The first evaluation of a leg: monitor, record, stop rules, as a fixed step's prologue.
        let (y0, f0, here) = match ad.here {
            Some(here) => here,
            None => {
                let y = self.relative(&self.state, self.path_length);
                let previous = self.polar;
                let (k, f, _) = self.evaluate(&y, &previous);
                self.observe(&k);
                if self.record {
                    self.record(self.sample(&k));
                }
                if self.ends_here(&k, false) {
                    return !self.done;
                }
                ad.here = Some((y, f, k));
                (y, f, k)
            }
        };
        if self.captures()
            && distance(&y0) < self.guard
            && capturable(y0[2], here.command.v, here.reference.motion.v_r, self.t > 0.0)
        {
            // A step from within the guard, headed along R (a start there): captured at once,
            // as RK4's prologue captures it; the next steps ride.
            let reference = &here.reference.pose;
            let x = &self.state;
            self.captured = Some((reference.to_local(x.pose.position), x.pose.heading - reference.heading, self.t));
            return true;
        }
        let scale = [ad.tolerance; N];
        let ad_tolerance = ad.tolerance;
        let previous = here.polar;
        let t0 = self.t;
        let remaining = self.sim.duration - t0;
        if ad.h == 0.0 {
            ad.h = self.initial_step(&f0, &scale);
        }
        let rate =
            self.law.stiffness(here.command, here.reference.motion.v_r, here.polar.e) + self.actuator.stiffness();
        let mut h = min(min(ad.h, MAX_STEP), remaining);
        let mut rejected = false;
        // The sample time a stiff step lands on exactly, if it does.
        let mut landing = None;
        // Where no step a thousand times shorter than dt meets the tolerance (a law that
        // switches, chattering on its switching surface), the step is taken at dt without
        // error control, as a fixed-step method would (counted in `summary.forced_steps`).
        // A rejected step shrinks no further than just above the floor: one step there is
        // tried before any is forced.
        let floor = 1e-3 * min(self.sim.dt, remaining);
        let shrink =
            |h: f64, factor: f64| if h > FLOOR_TRY * floor { max(h * factor, FLOOR_TRY * floor) } else { h * factor };
        // Where the reference's curvature (or, at a path's end, its speed) jumps, the
        // derivative does: a step across it cannot meet the tolerance (its steps would shrink
        // to the floor and be forced). Steps end on the breakpoint instead (`h_break`, from
        // the path parameter's rate at the step's start) and the next begins on its far side.
        // Where v_r depends on the robot (path following), a step aimed at the breakpoint
        // can land short of it or beyond: it is aimed again, by the secant through its
        // start and its end, a few times.
        let breakpoint = self.task().path().and_then(|p| p.next_break(y0[3])).filter(|_| f0[3] > 0.0);
        let h_break = Cell::new(breakpoint.map_or(f64::INFINITY, |b| (b - y0[3]) / f0[3]));
        let mut aims = 0;
        let clip = |h: f64| min(h, h_break.get());
        // Misses the breakpoint by more than rounding: (b, y1) -> the step to aim at it instead.
        let missed = |h: f64, y1: &Vector| match breakpoint {
            Some(b) if h == h_break.get() && libm::fabs(y1[3] - b) > 1e-3 * ad_tolerance && y1[3] > y0[3] => {
                Some(h * (b - y0[3]) / (y1[3] - y0[3]))
            }
            _ => None,
        };
        // The step size the error control proposed before a sample or a breakpoint
        // shortened it (the next proposal's floor after a breakpoint).
        let mut proposed = 0.0;
        // A step that ends on the breakpoint sees the reference on its own side throughout
        // (its last stages, at the breakpoint within rounding, would see the far side).
        let below = breakpoint.map_or(f64::INFINITY, |b| f64::from_bits(b.to_bits() - 1));
        let up_to = |h: f64| if h == h_break.get() { below } else { f64::INFINITY };
        let (y1, explicit, next_h) = loop {
            if aims == 0 {
                proposed = h;
            }
            // Only rejections force a step: a first try below the floor is a proposal
            // carried over from a short step (one shortened to land on a sample), which
            // error-controlled steps grow back from.
            if !(h > floor) && (rejected || !(h > 0.0)) {
                landing = None;
                h = clip(min(self.sim.dt, remaining));
                let s_max = up_to(h);
                // Where an actuator lag is far shorter than dt, the forced step is ROS34PW2's,
                // which damps the lag however long the step; DOP853 would blow it up. (Not
                // for the law's own fast mode: its command is not smooth where steps fail,
                // and a linearization there misleads ROS34PW2 more than DOP853 errs.)
                let stiff = self.actuator.stiffness() * h > EXPLICIT_LIMIT;
                let y1 = if stiff {
                    let jacobian = self.jacobian(&y0, &f0, &scale, &previous, s_max);
                    ros34pw2::Factored::new(&jacobian, h)
                        .map(|w| self.implicit_step(&y0, &f0, h, (&jacobian, &w), &scale, &previous, s_max).y)
                } else {
                    Some(self.explicit_step(&mut ad.stages, &y0, &f0, h, &scale, &previous, s_max).0)
                };
                self.substeps += 1;
                if let Some(y1) = y1.filter(|y| y.iter().all(|v| v.is_finite())) {
                    self.forced_steps += 1;
                    break (y1, !stiff, h);
                }
                // Not even that: the state is not finite there. End the run (not converged).
                debug_assert!(false, "the adaptive step failed at t = {} s", self.t);
                self.finish(&here);
                return false;
            }
            if rate * h > 2.0 * EXPLICIT_LIMIT {
                // Stiff: land on the next recording sample, so that samples are accepted
                // states (interpolating across a stiff step would disturb the fast mode the
                // command is sensitive to).
                // (The grid is the same whether the run records or not, so that recording
                // never changes a trajectory; a run that is only judged keeps it where its
                // crests of |kappa| are searched inside the steps, so that they are searched
                // on steps as short as an exact run's. A sample within rounding of the start
                // was taken there already.)
                landing = None;
                let tg = ad.next_sample as f64 * self.sim.dt * f64::from(self.sim.record_every);
                let lands = self.lands || libm::fabs(here.command.kappa()) >= self.peak_watch;
                if lands && tg - t0 > 1e-9 * max(1.0, t0) && tg - t0 < h {
                    h = tg - t0;
                    landing = Some(tg);
                }
                if h_break.get() < h {
                    landing = None;
                }
                h = clip(h);
                let s_max = up_to(h);
                let (matrix, uses, factored) = match ad.jacobian.take() {
                    Some(l) if l.uses > 0 && !rejected => (l.matrix, l.uses - 1, l.factored),
                    _ => (self.jacobian(&y0, &f0, &scale, &previous, s_max), JACOBIAN_REUSE, None),
                };
                let w = match factored {
                    Some((size, w)) if size == h => Some(w),
                    _ => ros34pw2::Factored::new(&matrix, h),
                };
                let Some(w) = w else {
                    rejected = true;
                    h = shrink(h, 0.5);
                    continue;
                };
                let s = self.implicit_step(&y0, &f0, h, (&matrix, &w), &scale, &previous, s_max);
                ad.jacobian = Some(Linearized { matrix, uses, factored: Some((h, w)) });
                self.substeps += 1;
                let finite = s.y.iter().all(|v| v.is_finite());
                if s.error < 1.0 && finite && self.turned_little(&s.y, &previous) {
                    match missed(h, &s.y) {
                        Some(aim) if aims < AIMS => {
                            (h, aims) = (aim, aims + 1);
                            h_break.set(aim);
                            continue;
                        }
                        _ => break (s.y, false, h * ros34pw2::factor(s.error, rejected)),
                    }
                }
                rejected = true;
                h = shrink(h, if s.error >= 1.0 && finite { min(ros34pw2::factor(s.error, false), 0.5) } else { 0.5 });
            } else {
                h = clip(min(h, EXPLICIT_LIMIT / max(rate, 1e-300)));
                let s_max = up_to(h);
                let (y1, error) = self.explicit_step(&mut ad.stages, &y0, &f0, h, &scale, &previous, s_max);
                self.substeps += 1;
                let finite = y1.iter().all(|v| v.is_finite());
                if error < 1.0 && finite && self.turned_little(&y1, &previous) {
                    match missed(h, &y1) {
                        Some(aim) if aims < AIMS => {
                            (h, aims) = (aim, aims + 1);
                            h_break.set(aim);
                            continue;
                        }
                        _ => break (y1, true, h * dop853::factor(error, rejected)),
                    }
                }
                rejected = true;
                // Too large an error shrinks the step by the rule; a step that turned the
                // bearing too far (or went non-finite) is halved.
                h = shrink(h, if error >= 1.0 && finite { dop853::factor(error, false) } else { 0.5 });
            }
        };
        // On a breakpoint: the path parameter exactly there (rounding left it a few ulps
        // off), the step's end evaluated on its own side for the dense output, and again on
        // the far side for what follows. The proposal after it is the step's own.
        let at_break = breakpoint.filter(|&b| h == h_break.get() && libm::fabs(y1[3] - b) <= 1e-3 * ad.tolerance);
        ad.h = if at_break.is_some() { max(next_h, proposed) } else { next_h };
        if at_break.is_some() {
            ad.jacobian = None; // linearized with the near side's omega_r
        }
        let t1 = match landing {
            Some(tg) if !explicit => tg,
            _ if h >= remaining => self.sim.duration,
            _ => t0 + h,
        };
        let (k1, f1, x1) = match at_break {
            Some(_) => self.evaluate(&with_s(&y1, min(y1[3], below)), &previous),
            None => self.evaluate(&y1, &previous),
        };
        // Where the step ends: at its end, or at an event inside it.
        let stopped = self.reference_stopped(here.reference.motion.v_r);
        let event = self.event_distance(stopped).filter(|&d| distance(&y1) < d && distance(&y0) >= d);
        let every = self.sim.dt * f64::from(self.sim.record_every);
        let sample_inside = self.record && ad.next_sample as f64 * every <= t1;
        let watch = self.peak_watch.is_finite()
            && max(libm::fabs(here.command.kappa()), libm::fabs(k1.command.kappa())) >= self.peak_watch;
        // A moving reference's run goes on below the stop distance: the instant it gets there
        // (its time to converge, if it stays there) is located on the dense output as well.
        let stop = self.sim.stop_distance;
        let last_leg = self.legs.len() == self.tasks.len();
        let crossing = last_leg && !stopped && distance(&y1) < stop && distance(&y0) >= stop;
        // The dense output costs three more evaluations: only for a step that needs it.
        let dense = if explicit && (sample_inside || event.is_some() || watch || crossing) {
            Dense::Explicit(dop853::dense(|y| self.derivative(y, &previous), &mut ad.stages, &y0, &f0, &y1, &f1, h))
        } else {
            Dense::Implicit { y0, f0, y1, f1, h }
        };
        // Where the event happens inside the step. A moving reference's event is the capture
        // guard, which takes only a robot headed along R (`y[2]` is its heading relative to
        // R's, see step::CAPTURE_HEADING): one turned away from R goes on through it.
        let guard = event.is_some() && last_leg && !stopped;
        let located = match event.map(|d| locate(&dense, d)) {
            Some(theta) => {
                let y = dense.at(theta);
                let (k, f, x) = self.evaluate(&y, &previous);
                let taken = !guard || capturable(y[2], k.command.v, k.reference.motion.v_r, true);
                taken.then_some((theta, y, f, k, x))
            }
            None => None,
        };
        let (t_end, y_end, f_end, k_end, x_end) = match located {
            Some((theta, y, f, k, x)) => (t0 + theta * (t1 - t0), y, f, k, x),
            None => match at_break {
                Some(b) => {
                    let y = with_s(&y1, b);
                    let (k, f, x) = self.evaluate(&y, &previous);
                    (t1, y, f, k, x)
                }
                None => (t1, y1, f1, k1, x1),
            },
        };
        self.record_between(ad, &dense, t0, t1, t_end, &previous);
        if watch {
            let ends = max(libm::fabs(here.command.kappa()), libm::fabs(k_end.command.kappa()));
            self.watch_between(&dense, t0, t1, t_end, &previous, ends);
        }
        self.path_length = y_end[6];
        self.state = x_end;
        self.t = t_end;
        self.steps += 1;
        self.polar = k_end.polar;
        self.observe(&k_end);
        if crossing && self.below_since == Some(t_end) {
            self.below_since = Some(t0 + locate(&dense, stop) * (t1 - t0));
        }
        // A located event: the leg's goal or the stop distance reached (an arrival), or,
        // near a moving reference, the capture guard.
        let capture = located.is_some() && guard;
        if capture {
            let reference = &k_end.reference.pose;
            let x = &self.state;
            self.captured = Some((reference.to_local(x.pose.position), x.pose.heading - reference.heading, t_end));
        }
        ad.here = Some((y_end, f_end, k_end));
        if self.ends_here(&k_end, located.is_some() && !capture) {
            if !self.done {
                // A new leg began: its reference frame, first evaluation and Jacobian come next.
                ad.here = None;
                ad.jacobian = None;
                ad.next_sample = self.next_sample_after(self.t);
            }
            return !self.done;
        }
        true
    }

    /// One DOP853 step of `h` from `y0` (derivative `f0`), its stages seeing the path up to
    /// `s_max`. The error-controlled and the forced steps share this one copy of the method
    /// (a dozen evaluations a call: the call itself costs nothing).
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn explicit_step(
        &mut self,
        stages: &mut dop853::Stages,
        y0: &Vector,
        f0: &Vector,
        h: f64,
        scale: &Vector,
        previous: &PolarError,
        s_max: f64,
    ) -> (Vector, f64) {
        dop853::step(|y| self.derivative_inlined(&held(y, s_max), previous), stages, y0, f0, h, scale)
    }

    /// One ROS34PW2 step of `h` from `y0` with the Jacobian and `I - gamma h J` factored
    /// (`linear`), shared as [`Self::explicit_step`] is.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    fn implicit_step(
        &mut self,
        y0: &Vector,
        f0: &Vector,
        h: f64,
        linear: (&ros34pw2::Matrix, &ros34pw2::Factored),
        scale: &Vector,
        previous: &PolarError,
        s_max: f64,
    ) -> ros34pw2::Step {
        ros34pw2::step(|y| self.derivative_up_to(y, previous, s_max), y0, f0, h, linear.0, linear.1, scale)
    }

    /// The forward-difference Jacobian at `y0` (derivative `f0`) for the implicit steps.
    #[inline(never)]
    fn jacobian(
        &mut self,
        y0: &Vector,
        f0: &Vector,
        scale: &Vector,
        previous: &PolarError,
        s_max: f64,
    ) -> ros34pw2::Matrix {
        let constant = self.constant_columns();
        ros34pw2::jacobian(|y| self.derivative_up_to(y, previous, s_max), y0, f0, scale, &constant)
    }

    /// The state's components the derivative does not depend on (the Jacobian's zero
    /// columns): the distance driven, and with an ideal actuator the actuator's state.
    fn constant_columns(&self) -> [bool; N] {
        let ideal = matches!(self.actuator, crate::model::Actuator::Ideal);
        [false, false, false, false, ideal, ideal, true]
    }

    /// True if the bearing `theta` at `y` is within a quarter turn of `previous`'s: the
    /// unwrapping of a step's stages against its start is then exact.
    fn turned_little(&self, y: &Vector, previous: &PolarError) -> bool {
        if distance(y) < self.hold {
            return true; // no bearing there: theta is held
        }
        let theta = libm::atan2(-y[1], -y[0]);
        libm::fabs(crate::numeric::angle::wrap(theta - previous.theta)) < core::f64::consts::FRAC_PI_2
    }

    /// What an accepted state leaves: the monitor's observation, the `last` reference and
    /// distance, and the time from which `e` has stayed below the stop distance.
    fn observe(&mut self, k: &Eval) {
        self.last = Some((k.reference.pose, k.polar.e));
        self.monitor.observe(k.command, k.applied);
        let last_leg = self.legs.len() == self.tasks.len();
        if last_leg && k.polar.e < self.sim.stop_distance {
            self.below_since.get_or_insert(self.t);
        } else {
            self.below_since = None;
        }
    }

    /// The stop rules at a state: the leg's goal reached (next leg), the run converged or
    /// its reference at rest with the robot there, or the duration over; `located` says the
    /// step ended at a located arrival. `true` if this leg's steps end here (`self.done`
    /// tells whether the run does).
    fn ends_here(&mut self, k: &Eval, located: bool) -> bool {
        let e = k.polar.e;
        let last_leg = self.legs.len() == self.tasks.len();
        let reference_stopped = self.reference_stopped(k.reference.motion.v_r);
        let stop = self.sim.stop_distance;
        let arrived =
            located || if last_leg { reference_stopped && e < stop } else { e < Self::VIA_FRACTION * self.radius };
        if arrived && !last_leg {
            if let Some(leg) = self.legs.last_mut() {
                leg.end_time = self.t;
            }
            self.begin_leg();
            return true;
        }
        if arrived || self.t >= self.sim.duration - 1e-12 * max(1.0, self.sim.duration) {
            if located && last_leg {
                // Arrived at the stop distance, located: converged now, even where the
                // distance evaluated there rounds to a hair above it.
                self.located_arrival = true;
                self.below_since.get_or_insert(self.t);
            }
            self.finish(k);
            return true;
        }
        false
    }

    /// The distance at which the current leg's next event happens, if it has one: an
    /// intermediate goal's radius; the stop distance once the reference has `stopped` (a
    /// posture goal, or a finite path's end), located like a goal's; the capture guard of a
    /// moving reference. (A moving reference's run goes on below the stop distance: the
    /// instant it gets there is located apart, as its time to converge.)
    fn event_distance(&self, stopped: bool) -> Option<f64> {
        let last_leg = self.legs.len() == self.tasks.len();
        if !last_leg {
            return Some(Self::VIA_FRACTION * self.radius);
        }
        if stopped {
            return Some(self.sim.stop_distance);
        }
        (self.captures() && self.captured.is_none()).then_some(self.guard)
    }

    /// True if the reference stands still, its speed being `v_r` (m/s): a posture goal, or
    /// a finite path's end (or its start, for a far robot the reference waits for).
    fn reference_stopped(&self, v_r: f64) -> bool {
        self.task().is_posture() || (v_r == 0.0 && self.task().has_end())
    }

    /// True if the run is captured below the guard (Kim–Minor near a moving reference).
    fn captures(&self) -> bool {
        !self.task().is_posture() && matches!(self.law, crate::law::Law::KimMinor(_))
    }

    /// The index of the first recording-grid sample after time `t`.
    fn next_sample_after(&self, t: f64) -> u64 {
        let every = self.sim.dt * f64::from(self.sim.record_every);
        (libm::floor(t / every) as u64).saturating_add(1)
    }

    /// Records the grid samples in `(t0, t_end]` of the step `[t0, t1]`, from the dense output.
    fn record_between(
        &mut self,
        ad: &mut Adaptive,
        dense: &Dense,
        t0: f64,
        t1: f64,
        t_end: f64,
        previous: &PolarError,
    ) {
        // (The grid moves on whether the run records or not: stiff steps land on it.)
        let every = self.sim.dt * f64::from(self.sim.record_every);
        loop {
            let tg = ad.next_sample as f64 * every;
            if !(tg <= t_end) {
                break;
            }
            ad.next_sample += 1;
            if tg <= t0 || !self.record {
                continue;
            }
            // The law as the world sees it, counted as one evaluation; a sample needs no
            // derivative.
            let (x, k) = self.world_eval(&dense.at((tg - t0) / (t1 - t0)), previous);
            self.evaluations += 1;
            self.record(self.sample_at(tg, &x, &k));
        }
    }

    /// Shows the monitor the step's crest of commanded |kappa| in `(t0, t_end)` of the step
    /// `[t0, t1]`, located on the dense output (see [`Simulation::watching_peaks_above`]):
    /// three interior points, then, if one of them is higher than both ends, a golden-section search
    /// between its neighbours to a thousandth of the step.
    fn watch_between(&mut self, dense: &Dense, t0: f64, t1: f64, t_end: f64, previous: &PolarError, ends: f64) {
        let end = (t_end - t0) / (t1 - t0);
        let kappa = |this: &mut Self, theta: f64| {
            let (_, k) = this.world_eval(&dense.at(theta), previous);
            this.monitor.observe_crest(k.command);
            libm::fabs(k.command.kappa())
        };
        let at = [0.25 * end, 0.5 * end, 0.75 * end];
        let values = [kappa(self, at[0]), kappa(self, at[1]), kappa(self, at[2])];
        let (mut best, mut top) = (0, values[0]);
        for (i, &v) in values.iter().enumerate().skip(1) {
            if v > top {
                (best, top) = (i, v);
            }
        }
        if !(top > ends) {
            return;
        }
        let (mut a, mut b) = (at[best] - 0.25 * end, at[best] + 0.25 * end);
        const G: f64 = 0.618_033_988_749_894_8;
        let (mut c, mut d) = (b - G * (b - a), a + G * (b - a));
        let (mut fc, mut fd) = (kappa(self, c), kappa(self, d));
        while b - a > 1e-3 * end {
            if fc > fd {
                (b, d, fd) = (d, c, fc);
                c = b - G * (b - a);
                fc = kappa(self, c);
            } else {
                (a, c, fc) = (c, d, fd);
                d = a + G * (b - a);
                fd = kappa(self, d);
            }
        }
    }

    /// A step of a captured run: the robot rides with the reference at its offset, to the
    /// next recording sample (or the end), with the law's equilibrium command.
    fn ride(&mut self, ad: &mut Adaptive, offset: DVec2, dheading: f64) -> bool {
        let every = self.sim.dt * f64::from(self.sim.record_every);
        let e = self.polar.e;
        let Some((_, _, here)) = ad.here else { return false };
        let v_r = here.reference.motion.v_r;
        // To the next grid sample, which may lie less than dt ahead (a capture just before
        // it): a ride of at least dt would pass it, and every sample after it.
        if self.record && ad.next_sample as f64 * every <= self.t {
            ad.next_sample = self.next_sample_after(self.t);
        }
        let t_next = if self.record { ad.next_sample as f64 * every } else { f64::INFINITY };
        let t_end = min(min(self.sim.duration, t_next), self.t + RIDE_CHUNK);
        let s1 = self.state.s + (t_end - self.t) * v_r;
        let reference = self.task().reference(s1, |_| e);
        let pose = Pose { position: reference.pose.to_world(offset), heading: reference.pose.heading + dheading };
        self.path_length += norm(pose.position - self.state.pose.position);
        let m = reference.motion;
        self.state = State { pose, s: s1, actual: Command { v: m.v_r, omega: m.omega_r } };
        self.t = t_end;
        self.steps += 1;
        self.evaluations += 1;
        let (x, previous) = (self.state, self.polar);
        let (k, _) = self.eval(&x, &previous, None);
        self.polar = k.polar;
        self.observe(&k);
        if self.record && t_end == t_next {
            ad.next_sample += 1;
            self.record(self.sample(&k));
        }
        ad.here = Some(([0.0; N], [0.0; N], k));
        !self.ends_here(&k, false)
    }

    /// A first step size (s): Hairer's estimate from the derivative's size relative to the
    /// tolerance, within `[dt, MAX_STEP]`.
    fn initial_step(&self, f: &Vector, scale: &Vector) -> f64 {
        let mut d = 0.0;
        for i in 0..N {
            let r = f[i] / scale[i];
            d += r * r;
        }
        let d = crate::numeric::math::sqrt(d / N as f64);
        let h = if d > 1e-5 { libm::pow(0.01 / d, 1.0 / 8.0) } else { MAX_STEP };
        clamp(h, min(self.sim.dt, MAX_STEP), MAX_STEP)
    }
}

/// `y` with the path parameter `s` (m).
fn with_s(y: &Vector, s: f64) -> Vector {
    let mut y = *y;
    y[3] = s;
    y
}

/// `y` with the path parameter `s` held at `s_max` (m) at most.
#[inline(always)]
fn held(y: &Vector, s_max: f64) -> Vector {
    if y[3] > s_max {
        with_s(y, s_max)
    } else {
        *y
    }
}

/// The fraction of the step at which `e` falls to `d` (it is above at 0, below at 1), by
/// regula falsi (Illinois); the state returned is strictly past the threshold.
fn locate(dense: &Dense, d: f64) -> f64 {
    let g = |theta: f64| distance(&dense.at(theta)) - d;
    let (mut a, mut b) = (0.0, 1.0);
    let (mut ga, mut gb) = (g(a), g(b));
    if !(ga > 0.0) {
        return 0.0;
    }
    if !(gb < 0.0) {
        return 1.0;
    }
    let mut side = 0i8;
    for _ in 0..EVENT_ITERATIONS {
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c > a && c < b { c } else { 0.5 * (a + b) };
        let gc = g(c);
        if gc >= 0.0 {
            a = c;
            ga = gc;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        } else {
            b = c;
            gb = gc;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        }
        if b - a < 1e-13 {
            break;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Path;
    use crate::model::Task;
    use crate::sim::{Integrator, Scene, SimConfig};

    #[test]
    fn the_relative_derivative_is_the_world_one_turned() {
        let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.3), 1.0), speed: 0.1 };
        let sim = SimConfig { integrator: Integrator::Adaptive { tolerance: 1e-8 }, ..SimConfig::default() };
        let scene = Scene::builder(task).sim(sim).build().unwrap();
        let mut s = Simulation::new(&scene, Pose::new(-0.4, 0.2, 0.1)).unwrap();
        for y in [[0.3, -0.2, 0.4, 0.7, 0.1, 0.0, 0.0], [-0.01, 0.002, -0.2, 3.0, 0.0, 0.0, 1.0]] {
            let previous = s.polar;
            let d = s.derivative(&y, &previous);
            let (x, reference, trig) = s.world(&y);
            let (k, _) = s.eval_at(&x, reference, Some(trig), &previous, None);
            // World velocity turned into the reference frame, less the frame's own motion.
            let (c, sn) = (trig.cos, trig.sin);
            let (vx, vy) = (k.deriv[0], k.deriv[1]);
            let m = reference.motion;
            let want_x = c * vx + sn * vy - m.v_r + m.omega_r * y[1];
            let want_y = -sn * vx + c * vy - m.omega_r * y[0];
            assert!((d[0] - want_x).abs() < 1e-12 && (d[1] - want_y).abs() < 1e-12, "{d:?} vs {want_x} {want_y}");
            assert!((d[2] - (k.deriv[2] - m.omega_r)).abs() < 1e-12, "{} vs {}", d[2], k.deriv[2]);
            assert!((d[3] - k.deriv[3]).abs() < 1e-15);
        }
    }

    #[test]
    fn explicit_steps_stay_inside_dop853s_stability_interval() {
        // DOP853's stability function R(-z) on the negative real axis: one step of y' = -y
        // of length z. |R| <= 1 up to z = 6.4; the explicit steps keep z = h * rate below
        // EXPLICIT_LIMIT, with a fifth to spare for a rate that is only estimated.
        let r = |z: f64| {
            let f = |y: &Vector| y.map(|v| -v);
            let y = [1.0; N];
            dop853::step(f, &mut dop853::Stages::default(), &y, &f(&y), z, &[1.0; N]).0[0]
        };
        let boundary = (1..=800).map(|i| f64::from(i) * 0.01).find(|&z| libm::fabs(r(z)) > 1.0).unwrap();
        assert!((6.3..6.5).contains(&boundary), "|R(-z)| > 1 from z = {boundary}");
        assert!(EXPLICIT_LIMIT <= 0.8 * boundary, "{EXPLICIT_LIMIT} against {boundary}");
    }

    #[test]
    fn a_run_captured_just_before_a_sample_records_every_sample_after() {
        // Fig. 6's arc from e(0) = 0.5 m, alpha(0) = 0: at theta(0) = 0.26 the capture guard
        // was reached at t = 39.7498 s, 0.2 ms before the sample at 39.75 s; the ride then
        // stepped a dt at a time past it and never landed on the grid again: no sample from
        // 39.74 s to the end at 60 s (the plots and the page drew a chord across the circle).
        let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
        let sim = SimConfig { dt: 0.01, duration: 60.0, record_every: 1, ..SimConfig::default() };
        let scene = Scene::builder(task).sim(sim).build().unwrap();
        for theta in [-0.26, -0.2, 0.1, 0.2, 0.25, 0.26, 0.27, 0.3, 0.4] {
            // The polar start (2): the robot at e behind the reference at bearing theta, alpha = 0.
            let (e, alpha) = (0.5, 0.0);
            let start = Pose::new(-e * libm::cos(theta), -e * libm::sin(theta), theta - alpha);
            let run = Simulation::new(&scene, start).unwrap().run();
            assert!(run.summary.captured_at.is_some(), "theta {theta}: captured");
            let t = run.samples.get("t").unwrap();
            assert_eq!(t.len(), 6001, "theta {theta}: one sample every 10 ms to 60 s");
            let gap = t.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
            assert!((gap - 0.01).abs() < 1e-9, "theta {theta}: a gap of {gap} s");
        }
    }

    #[test]
    fn a_step_shortened_to_land_on_a_sample_forces_no_step_after_it() {
        // A cell of the page's Fig. 6 basin map (dt = 10 ms, samples every 20 ms): riding
        // the arc at e = 5.7e-5 m, a stiff step that landed on the sample at t = 39.94 s was
        // 1.1e-6 s long, and the proposal after it, under the floor of 1e-5 s, once forced a
        // step of dt without error control: its bearing jumped threefold and the monitor read
        // |kappa| = 4.31 1/m, where RK4 at 1 ms peaks at 3.249 (the start's own command).
        let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
        let sim = SimConfig { dt: 0.01, duration: 40.0, stop_distance: 0.001, record_every: 2, ..SimConfig::default() };
        let scene = Scene::builder(task).sim(sim).build().unwrap();
        let start = Pose::new(-0.342_857_142_857_142_97, -1.790_476_190_476_190_3, 0.0);
        let s = Simulation::new(&scene, start).unwrap().run().summary;
        assert_eq!(s.forced_steps, 0, "{s:?}");
        assert!(s.converged && (s.max_abs_kappa - 3.249_276).abs() < 1e-6, "{s:?}");
    }

    #[test]
    fn a_step_ends_on_a_corner_of_the_path_and_the_next_begins_past_it() {
        // The page's waypoints preset from (-1.41, -1.64): each step that crossed a fillet's
        // end, where omega_r jumps by v_r / r, failed the tolerance down to the floor and was
        // forced at dt, explicitly, near the reference where the loop is stiff: |kappa| read
        // 261 1/m. RK4 peaks at 2.974 (1 ms) and 2.987 (0.1 ms) at the jump, converging at
        // 32.52 s.
        let points = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [0.0, 1.0]].map(|[x, y]| glam::DVec2::new(x, y));
        let path = Path::waypoints(&points, 2.0 / 3.0).unwrap(); // the document's default: twice the tightest turn
        let task = Task::Trajectory { path, speed: 0.15 };
        let sim = SimConfig { dt: 0.01, duration: 60.0, stop_distance: 0.001, record_every: 2, ..SimConfig::default() };
        let scene = Scene::builder(task).sim(sim).build().unwrap();
        let start = Pose::new(-1.409_523_809_523_809_4, -1.638_095_238_095_238, 0.0);
        let s = Simulation::new(&scene, start).unwrap().run().summary;
        assert_eq!(s.forced_steps, 0, "{s:?}");
        assert!(s.max_abs_kappa > 2.98 && s.max_abs_kappa <= 3.0, "{s:?}");
        assert!((s.time.unwrap() - 32.52).abs() < 0.01, "{s:?}");
    }

    /// A cell of the page's Fig. 6 basin map, at the page's 1e-8 m: the scene and the start.
    fn fig6_map_cell() -> (Scene, Pose) {
        let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
        let integrator = Integrator::Adaptive { tolerance: 1e-8 };
        let sim = SimConfig { dt: 0.01, duration: 40.0, stop_distance: 0.001, record_every: 2, integrator };
        (Scene::builder(task).sim(sim).build().unwrap(), Pose::new(-0.8, -0.8, 0.0))
    }

    #[test]
    fn a_judged_run_takes_its_stiff_steps_whole_and_agrees_with_the_landed_run() {
        // Unrecorded, the Fig. 6 map cell's stiff steps still land on every 20 ms sample of
        // the recording grid (so that recording never changes a trajectory): 1 024 steps,
        // 5 610 evaluations. Judged only, they are as long as their error allows: 194 and
        // 2 006, the same verdict and peaks, the time within 0.2 ms (26.1191 s; 1e-12 m:
        // 26.11923 s).
        let (scene, start) = fig6_map_cell();
        let landed = Simulation::new(&scene, start).unwrap().without_samples().run().summary;
        let judged = Simulation::new(&scene, start).unwrap().judged_only().run().summary;
        assert!(judged.steps * 4 < landed.steps, "{} against {} steps", judged.steps, landed.steps);
        assert!(
            judged.evaluations * 3 < landed.evaluations * 2,
            "{} against {}",
            judged.evaluations,
            landed.evaluations
        );
        assert_eq!((judged.converged, judged.forced_steps), (landed.converged, 0));
        // Both locate the arrival inside a step; their trajectories differ within the tolerance.
        assert!((judged.time.unwrap() - landed.time.unwrap()).abs() < 1e-3, "{judged:?} {landed:?}");
        assert!((judged.max_abs_kappa - landed.max_abs_kappa).abs() < 1e-6, "{judged:?} {landed:?}");
        assert!((judged.path_length - landed.path_length).abs() < 1e-5, "{judged:?} {landed:?}");
    }

    #[test]
    fn a_judged_run_lands_the_stiff_steps_whose_crests_it_searches() {
        // The same cell, its peaks watched from 0.5 1/m: tracking the arc (kappa = 1 1/m),
        // every stiff step begins above the watch, so the judged run lands them all, as the
        // unrecorded run does: the same steps and the same summary.
        let (scene, start) = fig6_map_cell();
        let run = |judged: bool| {
            let sim = Simulation::new(&scene, start).unwrap().without_samples().watching_peaks_above(0.5);
            if judged { sim.judged_only() } else { sim }.run().summary
        };
        let (landed, judged) = (run(false), run(true));
        assert_eq!((judged.steps, judged.evaluations), (landed.steps, landed.evaluations));
        assert_eq!(
            (judged.time, judged.max_abs_kappa, judged.path_length),
            (landed.time, landed.max_abs_kappa, landed.path_length)
        );
    }

    /// The page's waypoints path (corners rounded at twice the tightest turn), followed.
    fn waypoints_followed(tolerance: f64) -> Scene {
        let points = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [0.0, 1.0]].map(|[x, y]| glam::DVec2::new(x, y));
        let path = Path::waypoints(&points, 2.0 / 3.0).unwrap();
        let task = Task::PathFollowing { path, speed: 0.15, wait_distance: 1.0 };
        let integrator = Integrator::Adaptive { tolerance };
        let sim = SimConfig { dt: 0.01, duration: 90.0, stop_distance: 0.001, record_every: 2, integrator };
        Scene::builder(task).sim(sim).build().unwrap()
    }

    #[test]
    fn a_step_aimed_at_a_breakpoint_of_a_followed_path_lands_on_it() {
        // Following, v_r = speed (1 - e / wait_distance) changes within a step, so a step
        // aimed at a breakpoint by the rate at its start landed up to 2e-5 m off it; and the
        // first try past the second fillet's end, rejected once, fell under the floor and
        // was forced at dt: |kappa| read 199 1/m at 1e-8 and at 1e-12 m. RK4 at 1 ms: 2.86
        // (sampled after the jump at the fillet), converged at 24.796 s (RK4 at 0.1 ms:
        // 24.7955 s, each seen at its first step's end below the stop distance; here it is
        // located inside the step, at 24.7944 s at both tolerances).
        for tolerance in [1e-8, 1e-12] {
            let start = Pose::new(-1.25, 0.0, 0.0);
            let s = Simulation::new(&waypoints_followed(tolerance), start).unwrap().run().summary;
            assert_eq!(s.forced_steps, 0, "{s:?}");
            assert!(s.max_abs_kappa > 2.86 && s.max_abs_kappa <= 3.0, "{s:?}");
            assert!((s.time.unwrap() - 24.7944).abs() < 1e-4, "{s:?}");
        }
    }
}
