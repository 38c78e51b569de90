//! Astolfi 1999 in Siegwart & Nourbakhsh's form (the paper's [8], [11]): the textbook linear polar law.

use crate::geometry::PolarError;
use crate::model::Command;
use crate::numeric::angle::wrap;
use crate::numeric::math::clamp;
use core::f64::consts::{FRAC_PI_2, PI};

/// Astolfi 1999 (the paper's \[8\]) in the form of Siegwart & Nourbakhsh, *Introduction
/// to Autonomous Mobile Robots* (the paper's \[11\]), Sec. 3.6: `rho = e`, the book's
/// `alpha` is this crate's `alpha` and its `beta = -theta`:
///
/// `v = k_rho rho`, `omega = k_alpha alpha + k_beta beta`,
///
/// with the book's example gains `k_rho = 3`, `k_alpha = 8`, `k_beta = -1.5` (1/s), locally
/// exponentially stable for `k_rho > 0`, `k_beta < 0`, `k_alpha > k_rho`. When the goal
/// lies behind (`alpha` outside `(-pi/2, pi/2]`) and `reverse` is set, the robot drives
/// backwards: `v = -k_rho rho` with `alpha` and `beta` taken from the rear (`+pi`).
/// The decision is made at every call (the book fixes it once at the start). Optional
/// clamps limit `|v|` and `|omega|` independently.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Astolfi {
    /// Distance gain (1/s), `> 0`.
    pub k_rho: f64,
    /// Heading gain (1/s), `> k_rho`.
    pub k_alpha: f64,
    /// Goal-orientation gain (1/s), `< 0`.
    pub k_beta: f64,
    /// Drive backwards when the goal is behind (the book's rule). Default true.
    pub reverse: bool,
    /// Largest `|v|` (m/s) if set.
    pub v_clamp: Option<f64>,
    /// Largest `|omega|` (rad/s) if set.
    pub omega_clamp: Option<f64>,
}

impl Default for Astolfi {
    fn default() -> Self {
        Astolfi { k_rho: 3.0, k_alpha: 8.0, k_beta: -1.5, reverse: true, v_clamp: None, omega_clamp: None }
    }
}

impl Astolfi {
    /// The command at error `p`.
    pub fn command(&self, p: &PolarError) -> Command {
        let alpha = wrap(p.alpha);
        let beta = wrap(-p.theta);
        let backward = self.reverse && !(alpha > -FRAC_PI_2 && alpha <= FRAC_PI_2);
        let (v, omega) = if backward {
            (-self.k_rho * p.e, self.k_alpha * wrap(alpha + PI) + self.k_beta * wrap(beta + PI))
        } else {
            (self.k_rho * p.e, self.k_alpha * alpha + self.k_beta * beta)
        };
        let clamp = |x: f64, limit: Option<f64>| limit.map_or(x, |l| clamp(x, -l, l));
        Command { v: clamp(v, self.v_clamp), omega: clamp(omega, self.omega_clamp) }
    }
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // hand-computed values that happen to be sqrt(2) and pi/2
mod tests {
    //! Values computed by hand (double precision) from the source's published equations.
    use super::*;
    use crate::geometry::Pose;

    fn err(robot: (f64, f64, f64), goal: (f64, f64, f64)) -> PolarError {
        PolarError::from_poses(&Pose::new(robot.0, robot.1, robot.2), &Pose::new(goal.0, goal.1, goal.2))
    }

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{a} vs {b}");
    }

    #[test]
    fn astolfi_matches_the_books_gains_forward_and_backward() {
        let law = Astolfi::default();
        for (robot, goal, v, w) in [
            ((0.0, 0.0, 0.0), (1.0, 1.0, FRAC_PI_2), 4.24264068712, 5.10508806208),
            ((0.0, 0.0, PI / 4.0), (1.0, 1.0, 0.0), 4.24264068712, 1.17809724510),
            ((0.0, 0.0, 0.5), (2.0, 0.0, 0.0), 6.0, -4.0),
            ((1.0, 2.0, PI / 3.0), (0.0, 0.0, 0.0), -6.70820393250, 2.14033240947),
        ] {
            let c = law.command(&err(robot, goal));
            close(c.v, v);
            close(c.omega, w);
        }
        let clamped = Astolfi { v_clamp: Some(0.5), omega_clamp: Some(1.0), ..Astolfi::default() };
        let c = clamped.command(&err((0.0, 0.0, 0.5), (2.0, 0.0, 0.0)));
        assert_eq!((c.v, c.omega), (0.5, -1.0));
    }
}
