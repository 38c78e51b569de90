//! One evaluation of the closed loop: the reference, the polar error, the law's command,
//! the actuator and the state derivative, at one RK4 stage.
//!
//! The first stage of each (sub)step is evaluated exactly (through `libm`) or chained from
//! the previous one's; the other three take their sines, bearing and `tanh` from it by
//! the series of [`crate::numeric::math`] (an [`Anchor`]).

use super::Simulation;
use crate::geometry::{PathManifold, PolarError, Pose};
use crate::law::PolarTrig;
use crate::model::{Command, RefState};
use crate::numeric::angle::unwrap;
use crate::numeric::math::{bearing_step, norm, SinCos, Tanh};
use glam::DVec2;

#[derive(Clone, Copy, Debug)]
pub(super) struct State {
    pub(super) pose: Pose,
    pub(super) s: f64,
    pub(super) actual: Command,
}

#[derive(Clone, Copy, Debug)]
pub(super) struct Eval {
    pub(super) reference: RefState,
    pub(super) polar: PolarError,
    pub(super) command: Command,
    pub(super) z1: f64,
    pub(super) z2: f64,
    pub(super) applied: Command,
    pub(super) deriv: [f64; 6],
}

/// What the other three stages of an RK4 (sub)step take from its first, exact
/// evaluation: the headings' sines and cosines, the bearing and the law's `tanh` values.
#[derive(Clone, Copy, Debug)]
pub(super) struct Anchor {
    pub(super) heading: SinCos,
    pub(super) ref_heading: SinCos,
    /// Unit vector from the robot to the reference (`None` inside the guard distance).
    pub(super) bearing: Option<DVec2>,
    pub(super) polar: PolarError,
    /// Kim–Minor's `tanh(z1)`, `tanh(z2)` (`None` for the other laws).
    pub(super) tanh: Option<[Tanh; 2]>,
}

/// One in this many first evaluations of a (sub)step is exact (through `libm`); the ones
/// in between take their sines, bearing and `tanh` from the previous one's, as the inner
/// stages do (see [`crate::math`]). Each link adds at most about 2 ulp, so the chained
/// values stay within a few dozen ulp of the exact ones.
pub(super) const EXACT_EVERY: u32 = 16;

impl Simulation {
    /// The law and the state derivative at `x`: exactly through `libm` when `near` is
    /// `None` (returning the [`Anchor`] for the step's other stages), else from `near`'s
    /// values (see [`crate::math`]). `previous` is the polar error the bearing unwraps against.
    #[inline(always)]
    pub(super) fn eval(&self, x: &State, previous: &PolarError, near: Option<&Anchor>) -> (Eval, Anchor) {
        let reference = self.task().reference(x.s, |r| norm(x.pose.position - r.position));
        self.eval_at(x, reference, None, previous, near)
    }

    /// [`Simulation::eval`] with the reference at `x` already known, and the sine and
    /// cosine of its heading when the caller has them (`ref_trig`).
    #[inline(always)]
    pub(super) fn eval_at(
        &self,
        x: &State,
        reference: RefState,
        ref_trig: Option<SinCos>,
        previous: &PolarError,
        near: Option<&Anchor>,
    ) -> (Eval, Anchor) {
        let rp = reference.pose;
        let heading = match near {
            Some(a) => a.heading.near(x.pose.heading),
            None => SinCos::of(x.pose.heading),
        };
        let ref_heading = match (self.goal_trig, ref_trig, near) {
            (Some(goal), _, _) => goal,
            (None, Some(trig), _) => trig,
            (None, None, Some(a)) => a.ref_heading.near(rp.heading),
            (None, None, None) => SinCos::of(rp.heading),
        };
        let d = rp.position - x.pose.position;
        let e = norm(d);
        let inv_e = 1.0 / e;
        let (polar, trig, bearing) = if e >= self.hold {
            // The bearing's direction is the unit vector from the robot to the reference:
            // theta and alpha are that bearing less phi_r and less phi, so their sines and
            // cosines follow from angle differences without calling sin or cos again.
            // Products with d run alongside the square root and the division; one multiply by
            // 1 / e after them (rather than first making the unit vector) shortens the chain.
            let turned = near.and_then(|a| Some((a, bearing_step(a.bearing?, d, inv_e)?)));
            let theta = match turned {
                Some((a, turn)) => a.polar.theta + turn - (rp.heading - a.ref_heading.angle),
                None => unwrap(libm::atan2(d.y, d.x) - rp.heading, previous.theta),
            };
            let (sr, cr) = (ref_heading.sin, ref_heading.cos);
            let trig = PolarTrig {
                sin_theta: (d.y * cr - d.x * sr) * inv_e,
                cos_theta: (d.x * cr + d.y * sr) * inv_e,
                sin_alpha: (d.y * heading.cos - d.x * heading.sin) * inv_e,
            };
            (PolarError { e, theta, alpha: theta - x.pose.heading + rp.heading }, trig, Some(d * inv_e))
        } else {
            // Too close for a bearing: hold theta (see PolarError::track).
            let theta = previous.theta;
            let polar = PolarError { e, theta, alpha: theta - x.pose.heading + rp.heading };
            (polar, PolarTrig::of(&polar), None)
        };
        let z1 = PathManifold::new(self.radius).z1_sin(polar.e, trig.sin_theta);
        let z2 = PathManifold::z2(polar.theta, polar.alpha);
        if self.captured.is_some() {
            // Riding with the reference: the law's equilibrium command, see GUARD_FRACTION.
            let m = reference.motion;
            let command = Command { v: m.v_r, omega: m.omega_r };
            let deriv = [0.0, 0.0, 0.0, m.v_r, 0.0, 0.0];
            let anchor = Anchor { heading, ref_heading, bearing, polar, tanh: None };
            return (Eval { reference, polar, command, z1, z2, applied: command, deriv }, anchor);
        }
        let (command, tanh) =
            self.law.command_near(&polar, &trig, reference.motion, inv_e, near.and_then(|a| a.tanh.as_ref()));
        let applied = self.actuator.applied(x.actual, command);
        let rate = self.actuator.rate(x.actual, command);
        let deriv =
            [applied.v * heading.cos, applied.v * heading.sin, applied.omega, reference.motion.v_r, rate.v, rate.omega];
        let anchor = Anchor { heading, ref_heading, bearing, polar, tanh };
        (Eval { reference, polar, command, z1, z2, applied, deriv }, anchor)
    }

    /// The state derivative at `x + h d` (an inner RK4 stage), from the (sub)step's anchor.
    #[inline(always)]
    pub(super) fn stage(&self, x: &State, d: &[f64; 6], h: f64, previous: &PolarError) -> [f64; 6] {
        self.eval(&Self::offset(x, d, h), previous, self.anchor.as_ref()).0.deriv
    }

    /// The first evaluation of a (sub)step: exact every [`EXACT_EVERY`]-th time, chained
    /// from the previous first evaluation (one (sub)step away) in between.
    #[inline(always)]
    /// Its anchor is left in `self.anchor` for the (sub)step's other stages.
    pub(super) fn first_eval(&mut self, x: &State, previous: &PolarError) -> Eval {
        let near = self.anchor.as_ref().filter(|_| self.chain + 1 < EXACT_EVERY);
        let chained = near.is_some();
        let (ev, anchor) = self.eval(x, previous, near);
        self.chain = if chained { self.chain + 1 } else { 0 };
        self.anchor = Some(anchor);
        ev
    }

    pub(super) fn polar_at(&self, x: &State, previous: &PolarError) -> PolarError {
        let reference = self.task().reference(x.s, |r| norm(x.pose.position - r.position));
        PolarError::track(&x.pose, &reference.pose, previous, self.hold)
    }

    pub(super) fn offset(x: &State, d: &[f64; 6], h: f64) -> State {
        State {
            pose: Pose::new(x.pose.position.x + h * d[0], x.pose.position.y + h * d[1], x.pose.heading + h * d[2]),
            s: x.s + h * d[3],
            actual: Command { v: x.actual.v + h * d[4], omega: x.actual.omega + h * d[5] },
        }
    }
}
