//! Allowable initial conditions (paper Sec. V-B, Fig. 4): Zones 1, 2 and 3, measured.
//!
//! Zone 3 is geometric: `z1(0) <= 0`, inside the manifold circle through the goal on the
//! start's side, where converging needs reverse motion. Zones 1 and 2 are measured: a
//! position is Zone 1 when ideal-actuator posture runs from [`ZoneCheck::headings`]
//! evenly spaced headings, with the paper's gains, all keep the peak commanded |kappa|
//! within `kappa_max (1 + tolerance)`; otherwise Zone 2. The default 10 % tolerance absorbs
//! the jump of the ideal command at `t = 0` (the paper's own Fig. 5 start `theta(0) = pi/2`
//! commands 3.18 1/m > 3 there), which the paper handles with the actuator cascade.
//!
//! The check runs are adaptive ([`ZoneCheck::integrator`]): a run is judged by its peak
//! |kappa|, which its monitor takes at each step's end and, in steps that come near the
//! limit, locates inside the step on the dense output, so a long step cannot step over
//! the crest that decides the verdict.

use crate::error::Error;
use crate::geometry::{Grid, PathManifold, PolarError, Pose};
use crate::law::ControllerConfig;
use crate::model::{Limits, Task, Zone};
use crate::sim::{Budget, Integrator, RunSummary, Scene, SimConfig, Simulation};
use alloc::collections::BTreeMap;
use alloc::vec::Vec;

/// How zones are measured: the headings tried and the tolerance on the curvature bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZoneCheck {
    /// Initial headings tried, evenly spaced over the full turn. Default 16.
    pub headings: usize,
    /// Relative tolerance: a run keeps the bound if its peak commanded |kappa| is at
    /// most `kappa_max (1 + tolerance)`. Default 0.1 (see the crate docs for why).
    pub tolerance: f64,
    /// How the check runs are integrated. Default adaptive at 1e-6 m: a check run is judged
    /// by its peak |kappa| and whether it converges, and on the Fig. 5 grid (31 x 31 over
    /// 4.8 m, 16 headings) and on another goal and limits that gives the verdicts of RK4 at
    /// both 10 ms and 1 ms in every cell, 20 times faster than RK4 at 10 ms.
    pub integrator: Integrator,
    /// Time step of the check runs (s): RK4's step, or the adaptive runs' forced step where
    /// no error-controlled step succeeds. Default 0.01.
    pub dt: f64,
    /// Longest check run (s). Default 120.
    pub duration: f64,
    /// A check run is over once within this distance of the goal (m). Default 0.01.
    pub stop_distance: f64,
}

impl Default for ZoneCheck {
    fn default() -> Self {
        ZoneCheck {
            headings: 16,
            tolerance: 0.1,
            integrator: Integrator::Adaptive { tolerance: 1e-6 },
            dt: 0.01,
            duration: 120.0,
            stop_distance: 0.01,
        }
    }
}

/// The fraction of a check's curvature limit from which an adaptive check run's peaks are
/// located inside its steps (see [`Simulation::watching_peaks_above`]): on the grids named
/// at [`ZoneCheck::integrator`] the steps' ends alone flipped 2 of 961 verdicts at 1e-8 m
/// (a crest of 3.3078 1/m read as 3.2967 against the limit 3.3); located, none.
pub(super) const WATCH_FROM: f64 = 0.8;

/// The ideal-actuator posture run from `start` to `goal` that the zone checks make, with
/// the paper's gains and no samples recorded.
fn check_run(limits: &Limits, radius: f64, start: &Pose, goal: &Pose, check: &ZoneCheck) -> Simulation {
    let scene = Scene::trusted(
        *limits,
        Task::Posture { goal: *goal },
        ControllerConfig::KimMinor { k1: None, k2: None, radius: Some(radius) },
        SimConfig {
            dt: check.dt,
            duration: check.duration,
            stop_distance: check.stop_distance,
            record_every: u32::MAX,
            integrator: check.integrator,
        },
    );
    Simulation::build(&scene, *start, &[])
        .without_samples()
        .watching_peaks_above(WATCH_FROM * limits.kappa_max * (1.0 + check.tolerance))
}

/// The check runs from `starts` to `goal` (RK4 ones two at a time in lockstep), each stopped
/// early once its peak commanded |kappa| exceeds `limit` (1/m).
fn check_runs(
    limits: &Limits,
    radius: f64,
    starts: impl IntoIterator<Item = Pose>,
    goal: &Pose,
    check: &ZoneCheck,
    limit: f64,
    budget: &Budget,
) -> Result<Vec<RunSummary>, Error> {
    let sims = starts.into_iter().map(|start| check_run(limits, radius, &start, goal, check));
    let runs = crate::sim::run_all(sims, |sim| sim.monitor().max_abs_kappa > limit, budget)?;
    Ok(runs.into_iter().map(|run| run.summary).collect())
}

/// A check run kept the bound: it converged with its peak |kappa| within `limit` (1/m).
fn kept(summary: &RunSummary, limit: f64) -> bool {
    summary.converged && summary.max_abs_kappa <= limit
}

/// True if the run from `start` (with its own heading) keeps the curvature bound within
/// the check's tolerance and converges.
///
/// The work is spent from `budget` (the budget error once it runs out).
pub fn direct_run_ok(
    limits: &Limits,
    radius: f64,
    start: &Pose,
    goal: &Pose,
    check: &ZoneCheck,
    budget: &Budget,
) -> Result<bool, Error> {
    let limit = limits.kappa_max * (1.0 + check.tolerance);
    Ok(check_runs(limits, radius, [*start], goal, check, limit, budget)?.iter().all(|s| kept(s, limit)))
}

/// The zone of `start`'s position relative to `goal` (its heading is ignored).
///
/// Zone 3 if `z1(0) <= 0` for the manifold of `radius`; otherwise Zone 1 if a run from
/// every one of `check.headings` headings keeps the bound (as [`direct_run_ok`] judges
/// it), else Zone 2. The headings run in pairs, stopping at the first pair that fails; the
/// work is spent from `budget` (at most `check.headings` runs of `check.duration` each).
pub fn classify(
    limits: &Limits,
    radius: f64,
    start: &Pose,
    goal: &Pose,
    check: &ZoneCheck,
    budget: &Budget,
) -> Result<Zone, Error> {
    let p = PolarError::from_poses(start, goal);
    if PathManifold::new(radius).z1(p.e, p.theta) <= 0.0 {
        return Ok(Zone::Three);
    }
    let n = check.headings.max(1);
    let limit = limits.kappa_max * (1.0 + check.tolerance);
    let headings: Vec<f64> = (0..n).map(|j| goal.heading + core::f64::consts::TAU * j as f64 / n as f64).collect();
    // Two headings at a time (a lockstep pair for RK4), stopping at the first pair that fails.
    for pair in headings.chunks(2) {
        let starts = pair.iter().map(|&heading| Pose { position: start.position, heading });
        if !check_runs(limits, radius, starts, goal, check, limit, budget)?.iter().all(|s| kept(s, limit)) {
            return Ok(Zone::Two);
        }
    }
    Ok(Zone::One)
}

/// Zones over `grid`, stored row by row (`j * nx + i`).
///
/// Cells within [`PolarError::GUARD`] of the goal are `None` (no bearing there). The
/// manifold is symmetric about the goal's x axis, so mirrored cells are computed once.
///
/// The work is spent from `budget`.
pub fn zone_grid(
    limits: &Limits,
    radius: f64,
    goal: &Pose,
    grid: &Grid,
    check: &ZoneCheck,
    budget: &Budget,
) -> Result<Vec<Option<Zone>>, Error> {
    let mut cache: BTreeMap<(u64, u64), Option<Zone>> = BTreeMap::new();
    let mut out = Vec::with_capacity(grid.len());
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let p = grid.point(i, j);
            let local = goal.to_local(p);
            // Key on the mirrored local position, rounded to a nanometre.
            let key = ((local.x * 1e9) as i64 as u64, (libm::fabs(local.y) * 1e9) as i64 as u64);
            let z = match cache.get(&key) {
                Some(z) => *z,
                None if local.length() < PolarError::GUARD => None,
                None => Some(classify(limits, radius, &Pose { position: p, heading: 0.0 }, goal, check, budget)?),
            };
            cache.insert(key, z);
            out.push(z);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_4, TAU};

    /// A check run from `start`, adaptive at `tolerance` (watching its peaks, as every check run).
    fn run_from(limits: Limits, goal: Pose, start: Pose, tolerance: f64) -> Simulation {
        let check = ZoneCheck { integrator: Integrator::Adaptive { tolerance }, ..ZoneCheck::default() };
        check_run(&limits, 1.0 / limits.kappa_max, &start, &goal, &check)
    }

    #[test]
    fn a_located_arrival_converges_where_its_distance_rounds_above_the_stop_distance() {
        // Found on a zone grid: the arrival located at e = 0.01 evaluates to a hair above it.
        let limits = Limits { v_max: 1.0, kappa_max: 1.5 };
        let start = Pose::new(-0.599_999_999_999_999_6, -5.52, 0.7 + FRAC_PI_4);
        let run = run_from(limits, Pose::new(1.0, -2.0, 0.7), start, 1e-6).run();
        let s = &run.summary;
        assert!(s.final_e >= 0.01 && s.final_e < 0.01 * (1.0 + 1e-12), "the case: {}", s.final_e);
        assert!(s.converged, "{s:?}");
        assert_eq!(s.time, Some(s.duration), "converged from the located arrival on");
    }

    #[test]
    fn a_watched_run_finds_the_crest_its_steps_ends_miss() {
        // Fig. 5's limits from (-0.96, -1.6): the peak of |kappa| is 3.3078 1/m (RK4 at
        // 1 ms and at 10 ms agree to 1e-6), against a zone check's limit of 3.3.
        let (goal, start) = (Pose::new(0.0, 0.0, 0.0), Pose::new(-0.96, -1.6, TAU * 14.0 / 16.0));
        let watched = || run_from(Limits::PAPER, goal, start, 1e-8);
        let ends_only = || watched().watching_peaks_above(f64::INFINITY);
        let (a, b) = (ends_only().run().summary, watched().run().summary);
        assert!(a.max_abs_kappa < 3.3, "the steps' ends alone read {}", a.max_abs_kappa);
        assert!((b.max_abs_kappa - 3.307_8).abs() < 1e-4, "located: {}", b.max_abs_kappa);
        // Watching never changes the trajectory.
        assert_eq!((a.duration, a.final_e, a.steps), (b.duration, b.final_e, b.steps));
    }
}
