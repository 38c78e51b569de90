//! Polar error coordinates `(e, theta, alpha)` of a robot relative to a reference (paper eq. 2).

use crate::geometry::Pose;
use crate::numeric::angle::{unwrap, wrap};
use glam::DVec2;

/// Polar error coordinates (paper eq. 2).
///
/// * `e` (m): distance from the robot to the reference point, `>= 0`.
/// * `theta` (rad): direction from the robot to the reference, measured from the
///   reference heading.
/// * `alpha` (rad): the same direction measured from the robot heading,
///   `alpha = theta - phi + phi_r`.
///
/// Along a run the angles are continuous (not wrapped); [`PolarError::from_poses`]
/// wraps them once into `(-pi, pi]` and [`PolarError::track`] unwraps each new
/// value against the previous one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolarError {
    /// Distance error (m).
    pub e: f64,
    /// Bearing of the reference seen from the robot, relative to the reference heading (rad).
    pub theta: f64,
    /// Bearing of the reference seen from the robot, relative to the robot heading (rad).
    pub alpha: f64,
}

impl PolarError {
    /// Distance (m) below which the polar angles are undefined and are held at their last value.
    ///
    /// At `e = 0` `theta` has no meaning and the error dynamics (1) divide by `e`; every
    /// computation that would divide by `e` uses this guard instead (docs/scenario.md,
    /// *The paper's traps*: the singularity at e = 0).
    pub const GUARD: f64 = 1e-9;

    /// Error of `robot` relative to `reference`, both angles wrapped into `(-pi, pi]`.
    ///
    /// At `e < Self::GUARD` the bearing is undefined; `theta` is then 0 and
    /// `alpha = phi_r - phi` (wrapped).
    pub fn from_poses(robot: &Pose, reference: &Pose) -> Self {
        let d = robot.position - reference.position;
        let e = crate::numeric::math::norm(d);
        let theta = if e < Self::GUARD { 0.0 } else { wrap(libm::atan2(-d.y, -d.x) - reference.heading) };
        let alpha = wrap(theta - robot.heading + reference.heading);
        PolarError { e, theta, alpha }
    }

    /// Error of `robot` relative to `reference` with the angles unwrapped against `previous`.
    ///
    /// `robot.heading` and `reference.heading` must themselves be continuous along the
    /// run; then `alpha = theta - phi + phi_r` is continuous too. Below `guard` (m,
    /// at least [`Self::GUARD`]) `theta` is held at `previous.theta`.
    pub fn track(robot: &Pose, reference: &Pose, previous: &PolarError, guard: f64) -> Self {
        let d = robot.position - reference.position;
        let e = crate::numeric::math::norm(d);
        let theta = if e < crate::numeric::math::max(guard, Self::GUARD) {
            previous.theta
        } else {
            unwrap(libm::atan2(-d.y, -d.x) - reference.heading, previous.theta)
        };
        PolarError { e, theta, alpha: theta - robot.heading + reference.heading }
    }

    /// The robot pose that has this error relative to `reference` (inverse of eq. 2).
    ///
    /// The returned heading is `theta - alpha + phi_r`, not wrapped.
    pub fn robot_pose(&self, reference: &Pose) -> Pose {
        let bearing = self.theta + reference.heading;
        let (sin, cos) = libm::sincos(bearing);
        let position = reference.position - self.e * DVec2::new(cos, sin);
        Pose { position, heading: self.theta - self.alpha + reference.heading }
    }

    /// True if all three coordinates are finite.
    pub fn is_finite(&self) -> bool {
        self.e.is_finite() && self.theta.is_finite() && self.alpha.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn robot_on_ray_in_front_of_goal_has_theta_plus_pi() {
        // Robot at (2, 0) facing +x, goal at the origin facing +x: the worst case of Fig. 5.
        let p = PolarError::from_poses(&Pose::new(2.0, 0.0, 0.0), &Pose::new(0.0, 0.0, 0.0));
        assert_eq!(p.e, 2.0);
        assert_eq!(p.theta, PI);
        assert_eq!(p.alpha, PI);
    }

    #[test]
    fn polar_round_trips_through_robot_pose() {
        let reference = Pose::new(0.3, -0.2, 0.7);
        let p = PolarError { e: 0.5, theta: -PI / 12.0, alpha: 0.4 };
        let robot = p.robot_pose(&reference);
        let q = PolarError::from_poses(&robot, &reference);
        assert!((q.e - p.e).abs() < 1e-12);
        assert!((q.theta - p.theta).abs() < 1e-12);
        assert!((q.alpha - p.alpha).abs() < 1e-12);
    }

    #[test]
    fn fig6_q1_start_is_behind_and_left_of_reference() {
        let p = PolarError { e: 0.5, theta: -PI / 12.0, alpha: 0.0 };
        let robot = p.robot_pose(&Pose::new(0.0, 0.0, 0.0));
        assert!((robot.position.x + 0.5 * libm::cos(PI / 12.0)).abs() < 1e-12);
        assert!((robot.position.y - 0.5 * libm::sin(PI / 12.0)).abs() < 1e-12);
    }
}
