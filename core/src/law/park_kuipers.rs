//! Park & Kuipers 2011, as ROS 2 nav2's graceful controller computes it: curvature from an
//! egocentric polar law, speed slowed with curvature.

use crate::geometry::PolarError;
use crate::model::Command;
use crate::numeric::angle::wrap;
use crate::numeric::math::clamp;

/// Park & Kuipers 2011, "A smooth control law for graceful motion of differential
/// wheeled mobile robots in 2D environment", as ROS 2 nav2's graceful controller
/// computes it (`smooth_control_law.cpp`), with nav2's parameter names and defaults.
///
/// Egocentric coordinates: `r = e`, nav2's `phi = -theta`, `delta = -alpha`. Curvature
/// `kappa = -(1/r) [k_delta (delta - atan(-k_phi phi)) + (1 + k_phi / (1 + (k_phi phi)^2)) sin delta]`,
/// then `v = v_linear_max / (1 + beta |kappa|^lambda)`, slowed within `slowdown_radius`
/// to `v_linear_max r / slowdown_radius`, clamped to `[v_linear_min, v_linear_max]`;
/// `omega = kappa v` clamped to `v_angular_max`, and `v = omega / kappa` after that clamp.
/// nav2's rotate-in-place phases (initial and final rotation) are not part of the law
/// and are left out. `deceleration_max` (nav2 has no such parameter; its ROS 1 ancestor
/// limited the approach speed to `sqrt(2 a r)`) applies that limit when set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParkKuipers {
    /// Target-orientation gain `k_phi` (dimensionless). Default 2.
    pub k_phi: f64,
    /// Heading gain `k_delta` (dimensionless). Default 1.
    pub k_delta: f64,
    /// Speed reduction with curvature `beta` (dimensionless). Default 0.4.
    pub beta: f64,
    /// Exponent of the speed reduction `lambda`. Default 2.
    pub lambda: f64,
    /// Distance (m) within which speed falls linearly to the goal. Default 1.5.
    pub slowdown_radius: f64,
    /// Deceleration limit (m/s²) on the approach speed `sqrt(2 a r)`; `None` (nav2) = off.
    pub deceleration_max: Option<f64>,
    /// Smallest forward speed (m/s) before the angular clamp. Default 0.1.
    pub v_linear_min: f64,
    /// Largest forward speed (m/s). Default 0.5.
    pub v_linear_max: f64,
    /// Largest |omega| (rad/s). Default 1.
    pub v_angular_max: f64,
}

impl Default for ParkKuipers {
    fn default() -> Self {
        ParkKuipers {
            k_phi: 2.0,
            k_delta: 1.0,
            beta: 0.4,
            lambda: 2.0,
            slowdown_radius: 1.5,
            deceleration_max: None,
            v_linear_min: 0.1,
            v_linear_max: 0.5,
            v_angular_max: 1.0,
        }
    }
}

impl ParkKuipers {
    /// The path curvature the law asks for at error `p` (1/m); 0 within [`PolarError::GUARD`].
    pub fn curvature(&self, p: &PolarError) -> f64 {
        if p.e < PolarError::GUARD {
            return 0.0;
        }
        let (phi, delta) = (-wrap(p.theta), -wrap(p.alpha));
        let prop = self.k_delta * (delta - libm::atan(-self.k_phi * phi));
        let kp = self.k_phi * phi;
        let feedback = (1.0 + self.k_phi / (1.0 + kp * kp)) * libm::sin(delta);
        -(prop + feedback) / p.e
    }

    /// The command at error `p`.
    pub fn command(&self, p: &PolarError) -> Command {
        let kappa = self.curvature(p);
        let mut v = self.v_linear_max / (1.0 + self.beta * libm::pow(libm::fabs(kappa), self.lambda));
        v = crate::numeric::math::min(v, self.v_linear_max * p.e / self.slowdown_radius);
        if let Some(a) = self.deceleration_max {
            v = crate::numeric::math::min(v, crate::numeric::math::sqrt(2.0 * a * p.e));
        }
        v = clamp(v, self.v_linear_min, self.v_linear_max);
        let omega = clamp(kappa * v, -self.v_angular_max, self.v_angular_max);
        if kappa != 0.0 {
            v = omega / kappa;
        }
        Command { v, omega }
    }
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // hand-computed values that happen to be sqrt(2) and pi/2
mod tests {
    //! Values computed by hand (double precision) from the source's published equations.
    use super::*;
    use crate::geometry::Pose;
    use core::f64::consts::FRAC_PI_2;

    fn err(robot: (f64, f64, f64), goal: (f64, f64, f64)) -> PolarError {
        PolarError::from_poses(&Pose::new(robot.0, robot.1, robot.2), &Pose::new(goal.0, goal.1, goal.2))
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{a} vs {b}");
    }

    #[test]
    fn park_kuipers_matches_nav2_smooth_control_law() {
        let law = ParkKuipers::default();
        for (robot, goal, kappa, v, w) in [
            ((0.0, 0.0, 0.0), (1.0, 1.0, FRAC_PI_2), 0.633907041349, 0.430761448763, 0.273062715512),
            ((0.0, 0.0, 0.5), (2.0, 0.0, 0.0), -0.969138307906, 0.363453546782, -0.352236755331),
            ((1.0, 1.0, -0.2), (3.0, 4.0, 0.8), 1.13492227058, 0.329985210094, 0.374507563896),
            ((0.0, 0.0, 0.0), (0.5, 0.0, 0.0), 0.0, 0.166666666667, 0.0),
            ((0.0, 0.0, 0.0), (0.2, 0.2, FRAC_PI_2), 3.16953520674, 0.1, 0.316953520674),
        ] {
            let p = err(robot, goal);
            close(law.curvature(&p), kappa);
            let c = law.command(&p);
            close(c.v, v);
            close(c.omega, w);
        }
        let slow = ParkKuipers { v_angular_max: 0.3, ..ParkKuipers::default() };
        let c = slow.command(&err((0.0, 0.0, 0.0), (0.2, 0.2, FRAC_PI_2)));
        close(c.v, 0.0946511019539);
        close(c.omega, 0.3);
    }
}
