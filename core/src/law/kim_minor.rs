//! The Kim–Minor path-manifold law (paper eqs. 7-8) and the paper's gain rule (Sec. VI).
//!
//! The law steers the robot onto the manifold of [`PathManifold`] (the circles of radius
//! `r` through the reference, eq. 4) and slides it along them to the reference: `v` drives
//! the distance surface `z1 = e - sqrt(2) r eta` to 0 through `k1 tanh z1`, `omega` drives the
//! angle surface `z2 = theta + alpha` to 0 through `k2 tanh z2`, and the feed-forward term
//! `2 theta_dot` keeps `z2` where it is while `theta` turns. `tanh` bounds both corrections,
//! so `|v| <= k1 + v_r`, and on the manifold `|kappa| <= 1 / r`: this is how the law keeps
//! `v_max` and `kappa_max` by design (Sec. IV-V).

use crate::geometry::{PathManifold, PolarError};
use crate::model::{Command, Limits, RefMotion};
use crate::numeric::math::Tanh;

/// Gains of the law: `k1` (m/s) bounds the speed correction, `k2` (rad/s) the turn-rate correction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Distance gain (m/s), `> 0`.
    pub k1: f64,
    /// Angle gain (rad/s), `> 0`.
    pub k2: f64,
}

impl Gains {
    /// The paper's rule (Sec. VI): `k1 = v_max - v_des`,
    /// `k2 = (v_max kappa_max - v_des kappa_des) tanh(1 / z1(0))`.
    ///
    /// `v_des` (m/s) and `kappa_des` (1/m) describe the reference: both 0 for posture
    /// regulation. For `z1(0) <= 0` (a start inside the manifold circles, Zone 3) the
    /// rule is undefined; this uses its limit for `z1(0) -> 0+`, `tanh(+inf) = 1`.
    /// The result may be non-positive when the reference is faster or tighter than
    /// the limits allow; callers check with [`Gains::check`].
    pub fn paper_rule(limits: &Limits, v_des: f64, kappa_des: f64, z1_0: f64) -> Gains {
        let factor = if z1_0 > 0.0 { libm::tanh(1.0 / z1_0) } else { 1.0 };
        Gains {
            k1: limits.v_max - v_des,
            k2: (limits.v_max * limits.kappa_max - v_des * libm::fabs(kappa_des)) * factor,
        }
    }

    /// `Ok` if both gains are finite and positive; otherwise names the bad gain.
    pub fn check(&self) -> Result<(), &'static str> {
        if !(self.k1.is_finite() && self.k1 > 0.0) {
            return Err("k1");
        }
        if !(self.k2.is_finite() && self.k2 > 0.0) {
            return Err("k2");
        }
        Ok(())
    }
}

/// `sin theta`, `cos theta` and `sin alpha` of a polar error, computed once per evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolarTrig {
    /// `sin(theta)`.
    pub sin_theta: f64,
    /// `cos(theta)`.
    pub cos_theta: f64,
    /// `sin(alpha)`.
    pub sin_alpha: f64,
}

impl PolarTrig {
    /// From the angles, through `libm`.
    pub fn of(p: &PolarError) -> Self {
        let (sin_theta, cos_theta) = libm::sincos(p.theta);
        PolarTrig { sin_theta, cos_theta, sin_alpha: libm::sin(p.alpha) }
    }
}

/// What the law computed at one state, for plots and diagnostics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LawOutput {
    /// The command (7)-(8).
    pub command: Command,
    /// Sliding surface `z1 = e - sqrt(2) r eta` (m).
    pub z1: f64,
    /// Sliding surface `z2 = theta + alpha` (rad).
    pub z2: f64,
    /// `theta-dot` from the error dynamics (1) with the commanded `v` (rad/s).
    pub theta_dot: f64,
}

/// The Kim–Minor path-manifold law (paper eqs. 7-8):
///
/// `v = k1 tanh z1 + v_r cos theta`,
/// `omega = k2 tanh z2 + 2 theta_dot + omega_r`,
/// with `theta_dot = (v sin alpha - v_r sin theta) / e - omega_r` from (1).
///
/// ```
/// use pathmanifold::{Gains, KimMinor, PolarError, RefMotion};
/// let law = KimMinor::new(Gains { k1: 0.5, k2: 1.0 }, 1.0 / 3.0);
/// // On the reference axis behind the goal, facing it: drive straight, no turn.
/// let out = law.evaluate(&PolarError { e: 2.0, theta: 0.0, alpha: 0.0 }, RefMotion::default());
/// assert!((out.command.v - 0.5 * 2f64.tanh()).abs() < 1e-15);
/// assert_eq!(out.command.omega, 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KimMinor {
    /// The gains.
    pub gains: Gains,
    /// The manifold (its radius `r >= 1 / kappa_max`).
    pub manifold: PathManifold,
    /// Distance (m, `>= PolarError::GUARD`) below which `theta_dot` is taken as 0 (see [`KimMinor::evaluate`]).
    pub guard: f64,
}

impl KimMinor {
    /// The law with `gains` and a manifold of `radius` (m).
    pub const fn new(gains: Gains, radius: f64) -> Self {
        KimMinor { gains, manifold: PathManifold::new(radius), guard: PolarError::GUARD }
    }

    /// The same law with a larger singularity guard (m).
    pub const fn with_guard(mut self, guard: f64) -> Self {
        self.guard = guard;
        self
    }

    /// Evaluates (7)-(8) at error `p` for reference motion `r`.
    ///
    /// Below the guard distance (default [`PolarError::GUARD`]) the term `theta_dot`, which divides
    /// by `e`, is taken as 0, its limit at the equilibrium; the result is always finite
    /// for finite input.
    pub fn evaluate(&self, p: &PolarError, r: RefMotion) -> LawOutput {
        self.evaluate_trig(p, &PolarTrig::of(p), r)
    }

    /// [`KimMinor::evaluate`] with the sines and cosines of the angles already known
    /// (the simulator gets them from the geometry without calling `sin`).
    pub fn evaluate_trig(&self, p: &PolarError, t: &PolarTrig, r: RefMotion) -> LawOutput {
        self.evaluate_near(p, t, r, 1.0 / p.e, None).0
    }

    /// [`KimMinor::evaluate_trig`] given also `inv_e = 1 / e` (1/m), taking `tanh` of both
    /// surfaces from `near` (`tanh(z1)`, `tanh(z2)` at a nearby state, the first stage of
    /// the same RK4 step) when given; returns them too, for the stages that follow.
    #[inline(always)]
    pub(crate) fn evaluate_near(
        &self,
        p: &PolarError,
        t: &PolarTrig,
        r: RefMotion,
        inv_e: f64,
        near: Option<&[Tanh; 2]>,
    ) -> (LawOutput, [Tanh; 2]) {
        let Gains { k1, k2 } = self.gains;
        let z1 = self.manifold.z1_sin(p.e, t.sin_theta);
        let z2 = PathManifold::z2(p.theta, p.alpha);
        let tanh = match near {
            Some([t1, t2]) => [t1.near(z1), t2.near(z2)],
            None => [Tanh::of(z1), Tanh::of(z2)],
        };
        let v = k1 * tanh[0].value + r.v_r * t.cos_theta;
        let theta_dot = if p.e < crate::numeric::math::max(self.guard, PolarError::GUARD) {
            0.0
        } else {
            (v * t.sin_alpha - r.v_r * t.sin_theta) * inv_e - r.omega_r
        };
        let omega = k2 * tanh[1].value + 2.0 * theta_dot + r.omega_r;
        (LawOutput { command: Command { v, omega }, z1, z2, theta_dot }, tanh)
    }
}
