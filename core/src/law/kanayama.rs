//! Kanayama, Kimura, Miyazaki, Noguchi 1990: the classic trajectory-tracking law in the robot frame.

use crate::geometry::PolarError;
use crate::model::{Command, RefMotion};
use crate::numeric::angle::wrap;

/// Kanayama, Kimura, Miyazaki, Noguchi 1990, "A stable tracking control method for an
/// autonomous mobile robot": with the error posture in the robot frame
/// `x_e = e cos(alpha)`, `y_e = e sin(alpha)`, `theta_e = phi_r - phi = alpha - theta`,
///
/// `v = v_r cos(theta_e) + K_x x_e`, `omega = omega_r + v_r (K_y y_e + K_theta sin(theta_e))`.
///
/// The paper's gains, converted from centimetres: `K_x = 10` 1/s, `K_y = 64` 1/m²,
/// `K_theta = 16` 1/m (critical damping, `K_theta^2 = 4 K_y`). A tracking law: with a
/// fixed reference (`v_r = 0`) it cannot turn, so it needs a moving reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kanayama {
    /// Along-track gain `K_x` (1/s), `> 0`.
    pub k_x: f64,
    /// Cross-track gain `K_y` (1/m²), `> 0`.
    pub k_y: f64,
    /// Heading gain `K_theta` (1/m), `> 0`.
    pub k_theta: f64,
}

impl Default for Kanayama {
    fn default() -> Self {
        Kanayama { k_x: 10.0, k_y: 64.0, k_theta: 16.0 }
    }
}

impl Kanayama {
    /// The command at error `p` for a reference moving with `r`.
    pub fn command(&self, p: &PolarError, r: RefMotion) -> Command {
        let alpha = wrap(p.alpha);
        let (x_e, y_e) = (p.e * libm::cos(alpha), p.e * libm::sin(alpha));
        let theta_e = wrap(p.alpha - p.theta);
        Command {
            v: r.v_r * libm::cos(theta_e) + self.k_x * x_e,
            omega: r.omega_r + r.v_r * (self.k_y * y_e + self.k_theta * libm::sin(theta_e)),
        }
    }
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // hand-computed values that happen to be sqrt(2) and pi/2
mod tests {
    //! Values computed by hand (double precision) from the source's published equations.
    use super::*;
    use crate::geometry::Pose;
    use core::f64::consts::PI;

    fn err(robot: (f64, f64, f64), goal: (f64, f64, f64)) -> PolarError {
        PolarError::from_poses(&Pose::new(robot.0, robot.1, robot.2), &Pose::new(goal.0, goal.1, goal.2))
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{a} vs {b}");
    }

    #[test]
    fn kanayama_matches_the_papers_example_and_wraps_heading_error() {
        let law = Kanayama::default();
        let s3 = 3f64.sqrt();
        for (robot, reference, v_r, w_r, v, w) in [
            ((1.5, 1.0, PI / 6.0), (2.5, 1.0 + s3, PI / 4.0), 0.3, 0.0, 17.6102858236, 20.4423314165),
            ((0.0, 0.0, 0.0), (0.05, 0.02, 0.1), 0.3, 0.2, 0.798501249583, 1.06320039990),
            ((1.0, -1.0, 3.0), (1.1, -0.95, -3.0), 0.5, -0.1, -0.439347349245, 0.0997519652391),
        ] {
            let c = law.command(&err(robot, reference), RefMotion { v_r, omega_r: w_r });
            close(c.v, v);
            close(c.omega, w);
        }
    }
}
