//! Controllers behind one interface: Kim–Minor and the classic laws it is compared with.

use super::{Aicardi, Astolfi, Gains, Kanayama, KimMinor, ParkKuipers, PolarTrig};
use crate::error::Error;
use crate::geometry::{PathManifold, PolarError};
use crate::model::{Command, Limits, RefMotion, RefState, Task};
use crate::numeric::decimal::{Plain, SixDigits};
use crate::numeric::math::{max, Tanh};
use alloc::format;

/// Which controller a scene runs, with its parameters.
///
/// `KimMinor` takes the paper's gain rule where its overrides are `None`; the others
/// carry their published default gains (see each type) and know nothing of `kappa_max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControllerConfig {
    /// Kim & Minor 2008, eqs. (7)-(8), see [`KimMinor`].
    KimMinor {
        /// Distance gain (m/s); `None` = `v_max - v_des`.
        k1: Option<f64>,
        /// Angle gain (rad/s); `None` = `(v_max kappa_max - v_des kappa_des) tanh(1 / z1(0))`.
        k2: Option<f64>,
        /// Manifold radius (m), `>= 1 / kappa_max`; `None` = `1 / kappa_max`.
        radius: Option<f64>,
    },
    /// Aicardi et al. 1995.
    Aicardi(Aicardi),
    /// Astolfi 1999 / Siegwart & Nourbakhsh.
    Astolfi(Astolfi),
    /// Park & Kuipers 2011 as in nav2.
    ParkKuipers(ParkKuipers),
    /// Kanayama et al. 1990 (tracking only).
    Kanayama(Kanayama),
}

impl Default for ControllerConfig {
    fn default() -> Self {
        ControllerConfig::KimMinor { k1: None, k2: None, radius: None }
    }
}

impl ControllerConfig {
    /// Checks the parameters for `limits` and `task`; error fields are relative to the
    /// controller block (`k2`, `k_beta`, ...).
    pub fn check(&self, limits: &Limits, task: &Task) -> Result<(), Error> {
        let positive = |v: f64, field: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::new(field, format!("must be finite and > 0, got {}", Plain(v))))
            }
        };
        let optional = |v: Option<f64>, field: &str| v.map_or(Ok(()), |v| positive(v, field));
        match *self {
            ControllerConfig::KimMinor { k1, k2, radius } => {
                optional(k1, "k1")?;
                optional(k2, "k2")?;
                optional(radius, "radius")?;
                if let Some(r) = radius {
                    // (A document's radius given as 1 / kappa_max rounded was read as that when
                    // it was compiled, Limits::radius_from; one set in code gets no such reading.)
                    if r < limits.min_radius() * (1.0 - 1e-12) {
                        return Err(Error::new(
                            "radius",
                            format!(
                                "{} m is below 1 / limits.kappa_max = {} m: the manifold would break the curvature limit",
                                Plain(r),
                                SixDigits(limits.min_radius())
                            ),
                        ));
                    }
                }
                // The rule must give positive gains (z1(0) only scales k2 by tanh > 0).
                let g = self.gains(limits, task, 1.0).unwrap_or(Gains { k1: 0.0, k2: 0.0 });
                if let Err(which) = g.check() {
                    let (v_des, kappa_des) = task.design_reference();
                    return Err(Error::new(
                        which,
                        format!(
                            "the paper's rule gives {which} <= 0 for v_des = {} m/s, kappa_des = {} 1/m: the reference is faster or tighter than the limits allow",
                            Plain(v_des),
                            Plain(kappa_des)
                        ),
                    ));
                }
            }
            ControllerConfig::Aicardi(a) => {
                positive(a.gamma, "gamma")?;
                positive(a.k, "k")?;
                positive(a.h, "h")?;
            }
            ControllerConfig::Astolfi(a) => {
                positive(a.k_rho, "k_rho")?;
                if !(a.k_beta.is_finite() && a.k_beta < 0.0) {
                    return Err(Error::new("k_beta", format!("must be < 0 for stability, got {}", Plain(a.k_beta))));
                }
                if !(a.k_alpha.is_finite() && a.k_alpha > a.k_rho) {
                    return Err(Error::new(
                        "k_alpha",
                        format!("must exceed k_rho = {} for stability, got {}", Plain(a.k_rho), Plain(a.k_alpha)),
                    ));
                }
                optional(a.v_clamp, "v_clamp")?;
                optional(a.omega_clamp, "omega_clamp")?;
            }
            ControllerConfig::ParkKuipers(p) => {
                positive(p.k_phi, "k_phi")?;
                positive(p.k_delta, "k_delta")?;
                if !(p.beta.is_finite() && p.beta >= 0.0) {
                    return Err(Error::new("beta", format!("must be finite and >= 0, got {}", Plain(p.beta))));
                }
                positive(p.lambda, "lambda")?;
                positive(p.slowdown_radius, "slowdown_radius")?;
                optional(p.deceleration_max, "deceleration_max")?;
                if !(p.v_linear_min.is_finite() && p.v_linear_min >= 0.0) {
                    return Err(Error::new(
                        "v_linear_min",
                        format!("must be finite and >= 0, got {}", Plain(p.v_linear_min)),
                    ));
                }
                positive(p.v_linear_max, "v_linear_max")?;
                if p.v_linear_max < p.v_linear_min {
                    return Err(Error::new("v_linear_max", "must be >= v_linear_min"));
                }
                positive(p.v_angular_max, "v_angular_max")?;
            }
            ControllerConfig::Kanayama(k) => {
                positive(k.k_x, "k_x")?;
                positive(k.k_y, "k_y")?;
                positive(k.k_theta, "k_theta")?;
                if task.is_posture() {
                    return Err(Error::new(
                        "type",
                        "kanayama tracks a moving reference and cannot regulate a fixed posture: use a trajectory or path task",
                    ));
                }
            }
        }
        Ok(())
    }

    /// The scenario document's name of the controller (`kim_minor`, `aicardi`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            ControllerConfig::KimMinor { .. } => "kim_minor",
            ControllerConfig::Aicardi(_) => "aicardi",
            ControllerConfig::Astolfi(_) => "astolfi",
            ControllerConfig::ParkKuipers(_) => "park_kuipers",
            ControllerConfig::Kanayama(_) => "kanayama",
        }
    }

    /// The manifold radius (m): Kim–Minor's, or `1 / kappa_max` for drawing and zones.
    pub fn radius(&self, limits: &Limits) -> f64 {
        match self {
            ControllerConfig::KimMinor { radius: Some(r), .. } => *r,
            _ => limits.min_radius(),
        }
    }

    /// Kim–Minor's gains for a leg of `task` whose start has surface value `z1_0` (m):
    /// the overrides where set, the paper's rule (see [`Gains::paper_rule`]) elsewhere.
    /// `None` for the other controllers.
    pub fn gains(&self, limits: &Limits, task: &Task, z1_0: f64) -> Option<Gains> {
        let ControllerConfig::KimMinor { k1, k2, .. } = self else { return None };
        let (v_des, kappa_des) = task.design_reference();
        let rule = Gains::paper_rule(limits, v_des, kappa_des, z1_0);
        Some(Gains { k1: k1.unwrap_or(rule.k1), k2: k2.unwrap_or(rule.k2) })
    }

    /// The law for one leg: Kim–Minor's gains depend on the leg's start error `p`.
    pub fn law(&self, limits: &Limits, task: &Task, p: &PolarError, guard: f64) -> Law {
        let radius = self.radius(limits);
        match *self {
            ControllerConfig::KimMinor { .. } => {
                let z1_0 = PathManifold::new(radius).z1(p.e, p.theta);
                let gains = self.gains(limits, task, z1_0).unwrap_or(Gains { k1: 0.0, k2: 0.0 });
                Law::KimMinor(KimMinor::new(gains, radius).with_guard(guard))
            }
            ControllerConfig::Aicardi(c) => Law::Aicardi(c),
            ControllerConfig::Astolfi(c) => Law::Astolfi(c),
            ControllerConfig::ParkKuipers(c) => Law::ParkKuipers(c),
            ControllerConfig::Kanayama(c) => Law::Kanayama(c),
        }
    }
}

/// A controller ready to evaluate: one leg's instance of a [`ControllerConfig`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Law {
    /// Kim–Minor with the leg's gains.
    KimMinor(KimMinor),
    /// Aicardi et al.
    Aicardi(Aicardi),
    /// Astolfi / Siegwart.
    Astolfi(Astolfi),
    /// Park & Kuipers.
    ParkKuipers(ParkKuipers),
    /// Kanayama et al.
    Kanayama(Kanayama),
}

impl Law {
    /// The command at polar error `p` (with its sines and cosines `t`) for the reference `r`.
    pub fn command(&self, p: &PolarError, t: &PolarTrig, r: &RefState) -> Command {
        self.command_for(p, t, r.motion)
    }

    /// [`Law::command`] given only the reference's motion (no law needs its pose).
    pub fn command_for(&self, p: &PolarError, t: &PolarTrig, r: RefMotion) -> Command {
        match self {
            Law::KimMinor(law) => law.evaluate_trig(p, t, r).command,
            Law::Aicardi(law) => law.command(p),
            Law::Astolfi(law) => law.command(p),
            Law::ParkKuipers(law) => law.command(p),
            Law::Kanayama(law) => law.command(p, r),
        }
    }

    /// [`Law::command`], given also `inv_e = 1 / e` (1/m), at a state near the one `near` came from (the first stage of the
    /// same RK4 step): Kim–Minor takes `tanh` of its surfaces from there (see
    /// `crate::math`) and returns them; the others evaluate exactly and return `None`.
    #[inline(always)]
    pub(crate) fn command_near(
        &self,
        p: &PolarError,
        t: &PolarTrig,
        r: RefMotion,
        inv_e: f64,
        near: Option<&[Tanh; 2]>,
    ) -> (Command, Option<[Tanh; 2]>) {
        match self {
            Law::KimMinor(law) => {
                let (out, tanh) = law.evaluate_near(p, t, r, inv_e, near);
                (out.command, Some(tanh))
            }
            _ => (self.command_for(p, t, r), None),
        }
    }

    /// Kim–Minor's gains, `None` for the others.
    pub fn gains(&self) -> Option<Gains> {
        match self {
            Law::KimMinor(law) => Some(law.gains),
            _ => None,
        }
    }

    /// Rate (1/s) of the closed loop's fastest mode at this state, for choosing RK4 substeps.
    ///
    /// Kim–Minor's feed-forward `2 theta_dot` corrects lateral offsets at about
    /// `(2 |v| + v_r) / e` (plus `k2`), which grows without bound near a moving
    /// reference; the other laws' rates are bounded by their gains and `|omega|`.
    pub fn stiffness(&self, command: Command, v_r: f64, e: f64) -> f64 {
        match self {
            Law::KimMinor(law) => (2.0 * f64::abs(command.v) + v_r) / max(e, law.guard) + law.gains.k2,
            _ => f64::abs(command.omega) + (f64::abs(command.v) + v_r) / max(e, 1e-3),
        }
    }
}
