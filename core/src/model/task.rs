//! The three motion-control tasks as one moving reference frame R (paper Sec. III).

use super::RefMotion;
use crate::geometry::{Path, Pose};

/// What the robot is asked to do. One law serves all three: only the reference differs.
#[derive(Clone, Debug, PartialEq)]
pub enum Task {
    /// Posture regulation: R is fixed at `goal`.
    Posture {
        /// The goal pose.
        goal: Pose,
    },
    /// Trajectory tracking: R moves along `path` at `speed` (m/s) by the clock, `s = speed t`.
    Trajectory {
        /// The reference path.
        path: Path,
        /// Reference speed `v_des` (m/s), `>= 0`.
        speed: f64,
    },
    /// Path following: R moves along `path` with no clock, at a speed set by the robot's
    /// distance: `v_r = speed * max(0, 1 - e / wait_distance)`.
    ///
    /// The rule makes the closed loop time-invariant (the state alone sets `v_r`); a
    /// robot farther than `wait_distance` sees a reference that waits for it (posture
    /// regulation towards the current path point), and as `e -> 0` the reference
    /// reaches `speed`, so the law's equilibrium `v = v_r` drives along the path at
    /// `speed`. It slows the reference smoothly rather than switching.
    PathFollowing {
        /// The reference path.
        path: Path,
        /// Nominal speed along the path `v_des` (m/s), `>= 0`.
        speed: f64,
        /// Distance (m), `> 0`, beyond which the reference waits.
        wait_distance: f64,
    },
}

/// Where the reference is and how it moves at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefState {
    /// Pose of R (heading continuous along the path).
    pub pose: Pose,
    /// Curvature of the reference path at R (1/m).
    pub kappa_r: f64,
    /// Motion of R: `v_r` (m/s) and `omega_r = v_r kappa_r` (rad/s).
    pub motion: RefMotion,
}

impl Task {
    /// The reference at path parameter `s` (m) for a robot at distance `e` (m) from it.
    ///
    /// Finite paths end at their last point, where `v_r` becomes 0: the run then
    /// finishes as posture regulation at the path's end.
    pub fn reference(&self, s: f64, pose_only: impl FnOnce(&Pose) -> f64) -> RefState {
        match self {
            Task::Posture { goal } => RefState { pose: *goal, kappa_r: 0.0, motion: RefMotion::default() },
            Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => {
                let p = path.at(s);
                let e = if matches!(self, Task::PathFollowing { .. }) { pose_only(&p.pose) } else { 0.0 };
                RefState { pose: p.pose, kappa_r: p.curvature, motion: self.motion(p.curvature, p.at_end, e) }
            }
        }
    }

    /// The reference's motion and curvature (1/m) at path parameter `s` (m) for a robot at
    /// distance `e` (m), without its pose: what [`Task::reference`] gives as `motion` and
    /// `kappa_r`.
    pub fn motion_at(&self, s: f64, e: f64) -> (RefMotion, f64) {
        match self {
            Task::Posture { .. } => (RefMotion::default(), 0.0),
            Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => {
                let (curvature, at_end) = path.curvature_at(s);
                (self.motion(curvature, at_end, e), curvature)
            }
        }
    }

    /// The reference's motion at time `t` (s) of a run whose robot is `e` (m) from it,
    /// where `t` and `e` alone decide it: posture regulation (R stands still), trajectory
    /// tracking (R runs by the clock, `s = speed t`, and stops at a finite path's end) and
    /// path following along an arc or a line (one curvature throughout). `None` for path
    /// following along waypoints, where how far R has come depends on the whole run.
    pub fn motion_at_time(&self, t: f64, e: f64) -> Option<RefMotion> {
        match self {
            Task::Posture { .. } => Some(RefMotion::default()),
            Task::Trajectory { speed, .. } => Some(self.motion_at(speed * t, e).0),
            Task::PathFollowing { path, .. } if path.length().is_infinite() => Some(self.motion_at(0.0, e).0),
            Task::PathFollowing { .. } => None,
        }
    }

    /// The rule for `v_r`: the speed by the clock (trajectory) or slowed by the robot's
    /// distance `e` (path following), 0 at the end of a finite path.
    fn motion(&self, curvature: f64, at_end: bool, e: f64) -> RefMotion {
        let v_r = match self {
            _ if at_end => 0.0,
            Task::Posture { .. } => 0.0,
            Task::Trajectory { speed, .. } => *speed,
            Task::PathFollowing { speed, wait_distance, .. } => {
                speed * crate::numeric::math::max(0.0, 1.0 - e / wait_distance)
            }
        };
        RefMotion { v_r, omega_r: v_r * curvature }
    }

    /// The path the reference moves along; `None` for posture regulation.
    pub fn path(&self) -> Option<&Path> {
        match self {
            Task::Posture { .. } => None,
            Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => Some(path),
        }
    }

    /// The reference pose at `s = 0` (what polar starts are relative to).
    pub fn initial_reference(&self) -> Pose {
        self.reference(0.0, |_| 0.0).pose
    }

    /// `(v_des, kappa_des)` for the paper's gain rule: 0 for posture, the speed and the
    /// path's largest |curvature| otherwise.
    pub fn design_reference(&self) -> (f64, f64) {
        match self {
            Task::Posture { .. } => (0.0, 0.0),
            Task::Trajectory { path, speed } | Task::PathFollowing { path, speed, .. } => {
                (*speed, path.max_abs_curvature())
            }
        }
    }

    /// True for posture regulation (a fixed reference).
    pub fn is_posture(&self) -> bool {
        matches!(self, Task::Posture { .. })
    }

    /// True if the reference can stop (posture, or a finite path).
    pub fn has_end(&self) -> bool {
        match self {
            Task::Posture { .. } => true,
            Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => path.length().is_finite(),
        }
    }
}
