//! A finished run: its summary, its legs and its recorded samples.

use crate::geometry::{Circle, PolarError, Pose};
use crate::law::Gains;
use crate::model::Zone;
use crate::record::{Samples, Violations};
use alloc::vec::Vec;

/// One leg of a run: towards an intermediate goal, or the task itself (the last leg).
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    /// Reference pose at the leg's start (the intermediate goal, or the task's reference).
    pub goal: Pose,
    /// True for a leg towards an intermediate goal.
    pub intermediate: bool,
    /// Time the leg started (s).
    pub start_time: f64,
    /// Time the leg ended (s).
    pub end_time: f64,
    /// Kim–Minor's gains on this leg (`None` for the other controllers).
    pub gains: Option<Gains>,
    /// Circle chosen from the leg's `theta(0)`.
    pub circle: Circle,
    /// Polar error at the leg's start.
    pub start_error: PolarError,
}

/// The outcome of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSummary {
    /// The final leg's reference was reached: `e < stop_distance` at the end (or, for an
    /// adaptive run, its arrival at `stop_distance` located on the dense output).
    pub converged: bool,
    /// Time (s) from which `e` stayed below `stop_distance`; `None` if not converged.
    pub time: Option<f64>,
    /// Simulated time (s).
    pub duration: f64,
    /// Final distance error (m).
    pub final_e: f64,
    /// Peak commanded |v| (m/s).
    pub max_v: f64,
    /// Peak commanded |kappa| (1/m).
    pub max_abs_kappa: f64,
    /// Peak actual |v| (m/s).
    pub max_v_actual: f64,
    /// Peak actual |kappa| (1/m).
    pub max_abs_kappa_actual: f64,
    /// Distance driven (m).
    pub path_length: f64,
    /// Circle of the first leg.
    pub circle: Circle,
    /// Intermediate goals were planned for this run: its direct run was judged and the legs
    /// run where it broke the curvature bound (see [`crate::RunOptions::intermediate_goals`]).
    pub planned: bool,
    /// Zone of the start (posture regulation only).
    pub zone: Option<Zone>,
    /// The controller's name (`kim_minor`, `aicardi`, ...).
    pub controller: &'static str,
    /// Kim–Minor's gains on the first leg (`None` for the other controllers).
    pub gains: Option<Gains>,
    /// Manifold radius (m).
    pub radius: f64,
    /// Steps over the limits (commanded).
    pub violations: Violations,
    /// Measured exponential convergence rate of `e` (1/s), see [`convergence_rate`].
    pub rate: Option<f64>,
    /// The run ran out of `sim.duration` short of its goal while still closing in on it: a
    /// longer duration shows it arrive (see [`RunSummary::closing_in_at`]). False for a run
    /// that converged or stopped for another reason, for a robot standing still or an error
    /// levelling off short of the goal, for a posture start on or inside its manifold circle
    /// (`z1(0) <= 0`), which cannot drive forward to its goal at all, for a run still on a leg
    /// towards an intermediate goal, and for a run that records no samples (its `rate` is
    /// `None`: a sweep's cells).
    pub closing_in: bool,
    /// Integration steps taken.
    pub steps: u64,
    /// RK4 substeps taken (`>= steps`; more where the loop is stiff near a moving reference).
    pub substeps: u64,
    /// Law evaluations the run took (the work; four per RK4 substep).
    pub evaluations: u64,
    /// Adaptive steps taken at `dt` without error control, where no shorter step met the
    /// tolerance (a switching law chattering on its switching surface); 0 for RK4.
    pub forced_steps: u64,
    /// The integrator's name (`rk4` or `adaptive`).
    pub integrator: &'static str,
    /// Time (s) at which a tracking or following run was captured (see [`Simulation::GUARD_FRACTION`](super::Simulation::GUARD_FRACTION)).
    pub captured_at: Option<f64>,
}

impl RunSummary {
    /// The slowest rate (1/s) that counts as closing in: below it, as at the ±1e-14 1/s that
    /// the fit gives a robot standing still, the error is levelling off, not falling.
    pub const CLOSING_RATE: f64 = 1e-3;
    /// How many durations more a rate may take to reach the stop distance and still count.
    /// Generous, as a run's rate may grow as it nears: Fig. 6 at v_des = 0.45 m/s falls at
    /// 0.010 1/s by 40 s, which would take 590 s more, and arrives at 250 s.
    pub const CLOSING_DURATIONS: f64 = 25.0;

    /// Whether an error `final_e` (m) falling at `rate` (1/s) at the end of a run of
    /// `duration` (s) is still closing in on `stop_distance` (m): a rate over
    /// [`Self::CLOSING_RATE`] that gets there within [`Self::CLOSING_DURATIONS`] durations.
    pub fn closing_in_at(rate: Option<f64>, final_e: f64, stop_distance: f64, duration: f64) -> bool {
        rate.is_some_and(|r| {
            r > Self::CLOSING_RATE && libm::log(final_e / stop_distance) / r < Self::CLOSING_DURATIONS * duration
        })
    }
}

/// A finished run: summary, legs and recorded samples.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Summary metrics.
    pub summary: RunSummary,
    /// Legs in order (one unless intermediate goals were planned).
    pub legs: Vec<Leg>,
    /// Recorded series.
    pub samples: Samples,
}
