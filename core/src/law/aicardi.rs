//! Aicardi, Casalino, Bicchi, Balestrino 1995: a Lyapunov law in polar coordinates (the paper's [7]).

use crate::geometry::PolarError;
use crate::model::Command;
use crate::numeric::angle::{sinc, wrap};

/// Aicardi, Casalino, Bicchi, Balestrino 1995, "Closed loop steering of unicycle-like
/// vehicles via Lyapunov techniques" (the paper's reference \[7\]), in its own polar
/// coordinates, which are this crate's:
///
/// `v = gamma e cos(alpha)`, `omega = k alpha + gamma cos(alpha) (sin(alpha) / alpha) (alpha + h theta)`.
///
/// With `V = (lambda e^2 + alpha^2 + h theta^2) / 2`, `V' = -lambda gamma e^2 cos^2 alpha - k alpha^2 <= 0`
/// for `gamma, k, h > 0`. `v` changes sign with `cos(alpha)`: the law backs up by itself
/// when the goal is behind. Speed grows with `e` (no saturation). The defaults
/// (`gamma = 1`, `k = 3`, `h = 2`) are illustrative: the paper's example gains could
/// not be checked here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aicardi {
    /// Speed gain (1/s), `> 0`.
    pub gamma: f64,
    /// Heading gain (1/s), `> 0`.
    pub k: f64,
    /// Bearing weight (dimensionless), `> 0`.
    pub h: f64,
}

impl Default for Aicardi {
    fn default() -> Self {
        Aicardi { gamma: 1.0, k: 3.0, h: 2.0 }
    }
}

impl Aicardi {
    /// The command at error `p`; `sin(alpha)/alpha` is taken as 1 at `alpha = 0`.
    pub fn command(&self, p: &PolarError) -> Command {
        let (theta, alpha) = (wrap(p.theta), wrap(p.alpha));
        let c = libm::cos(alpha);
        Command {
            v: self.gamma * p.e * c,
            omega: self.k * alpha + self.gamma * c * sinc(alpha) * (alpha + self.h * theta),
        }
    }
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // hand-computed values that happen to be sqrt(2) and pi/2
mod tests {
    //! Values computed by hand (double precision) from the source's published equations.
    use super::*;
    use crate::geometry::Pose;
    use core::f64::consts::{FRAC_PI_2, PI};

    fn err(robot: (f64, f64, f64), goal: (f64, f64, f64)) -> PolarError {
        PolarError::from_poses(&Pose::new(robot.0, robot.1, robot.2), &Pose::new(goal.0, goal.1, goal.2))
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{a} vs {b}");
    }

    #[test]
    fn aicardi_matches_hand_computed_values() {
        let law = Aicardi::default();
        for (robot, goal, v, w) in [
            ((0.0, 0.0, 0.0), (1.0, 1.0, FRAC_PI_2), 1.00000000000, 1.85619449019),
            ((0.0, 0.0, PI / 4.0), (1.0, 1.0, 0.0), 1.41421356237, 1.57079632679),
            ((0.0, 0.0, 0.5), (2.0, 0.0, 0.0), 1.75516512378, -1.92073549240),
            ((1.0, 2.0, PI / 3.0), (0.0, 0.0, 0.0), -2.23205080757, -9.10614902178),
        ] {
            let c = law.command(&err(robot, goal));
            close(c.v, v);
            close(c.omega, w);
        }
    }
}
