//! Intermediate goals (paper Sec. V-B): detours that make each leg start in Zone 1.

use super::zone::{classify, direct_run_ok, ZoneCheck};
use crate::error::Error;
use crate::geometry::{PathManifold, PolarError, Pose};
use crate::model::{Limits, Task, Zone};
use crate::sim::{Budget, RunSummary, Scene};
use alloc::vec::Vec;
use glam::DVec2;

/// Distances behind the goal (in manifold radii) tried for an intermediate goal.
pub const VIA_DISTANCES: [f64; 8] = [2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 11.0, 15.0];

/// Intermediate goal postures for a start that cannot reach `goal` directly within the
/// curvature bound; empty if none is needed or none was found.
///
/// Candidates lie on the goal's x axis behind it, at [`VIA_DISTANCES`] times `radius`,
/// with the goal's heading: the last leg is then a straight drive onto the goal. The
/// nearest candidate from which `start` is in Zone 1 is taken; if there is none, the
/// nearest one whose direct run from `start` keeps the bound. Each candidate costs
/// one zone classification, so the search stops at the first that works.
///
/// The work is spent from `budget`.
pub fn intermediate_goals(
    limits: &Limits,
    radius: f64,
    start: &Pose,
    goal: &Pose,
    check: &ZoneCheck,
    budget: &Budget,
) -> Result<Vec<Pose>, Error> {
    let candidates = VIA_DISTANCES
        .iter()
        .map(|k| Pose { position: goal.to_world(DVec2::new(-k * radius, 0.0)), heading: goal.heading });
    for via in candidates.clone() {
        if classify(limits, radius, start, &via, check, budget)? == Zone::One {
            return Ok(alloc::vec![via]);
        }
    }
    for via in candidates {
        if direct_run_ok(limits, radius, start, &via, check, budget)? {
            return Ok(alloc::vec![via]);
        }
    }
    Ok(Vec::new())
}

/// The intermediate goals a posture start needs, judged from its direct run; empty when
/// the direct run is the answer (or the task is not posture regulation).
///
/// Only a start inside the manifold circles (Zone 3), or one whose direct run breaks
/// `kappa_max (1 + tolerance)` or does not converge, gets a detour (see
/// [`intermediate_goals`]); a start already within `sim.stop_distance` of the goal never
/// does (its run stops at t = 0).
///
/// The work is spent from `budget`.
pub fn detour(scene: &Scene, start: &Pose, direct: &RunSummary, budget: &Budget) -> Result<Vec<Pose>, Error> {
    let Task::Posture { goal } = scene.task() else { return Ok(Vec::new()) };
    let check = ZoneCheck::default();
    let radius = scene.radius();
    let limits = scene.limits();
    let limit = limits.kappa_max * (1.0 + check.tolerance);
    let p = PolarError::from_poses(start, goal);
    if p.e < scene.sim().stop_distance {
        // Already there: the direct run stops at t = 0 (a start 0.5 mm from the goal lies
        // inside its manifold circle, and drove out 7.9 m to an intermediate goal and back).
        return Ok(Vec::new());
    }
    // Inside a manifold circle (Zone 3, z1(0) <= 0) the law drives backwards: the paper
    // needs z1(0) > 0 for forward motion, so such a start always gets a detour.
    let inside = PathManifold::new(radius).z1(p.e, p.theta) <= 0.0;
    if !inside && direct.converged && direct.max_abs_kappa <= limit {
        return Ok(Vec::new());
    }
    intermediate_goals(limits, radius, start, goal, &check, budget)
}
