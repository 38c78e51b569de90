//! The classic unicycle laws Kim–Minor is compared with; none of them knows `kappa_max`.
//!
//! Each is written in this crate's polar coordinates (`e`, `theta`, `alpha`, see
//! [`PolarError`]) with the mapping from its source's variables stated; angles are
//! wrapped into `(-pi, pi]` as the sources assume.

use crate::angle::{sinc, wrap};
use crate::control::{Command, RefMotion};
use crate::polar::{PolarError, E_GUARD};
use core::f64::consts::{FRAC_PI_2, PI};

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
        let clamp = |x: f64, limit: Option<f64>| limit.map_or(x, |l| x.clamp(-l, l));
        Command { v: clamp(v, self.v_clamp), omega: clamp(omega, self.omega_clamp) }
    }
}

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
    /// The path curvature the law asks for at error `p` (1/m); 0 within [`E_GUARD`].
    pub fn curvature(&self, p: &PolarError) -> f64 {
        if p.e < E_GUARD {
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
        v = crate::math::min(v, self.v_linear_max * p.e / self.slowdown_radius);
        if let Some(a) = self.deceleration_max {
            v = crate::math::min(v, crate::math::sqrt(2.0 * a * p.e));
        }
        v = v.clamp(self.v_linear_min, self.v_linear_max);
        let omega = (kappa * v).clamp(-self.v_angular_max, self.v_angular_max);
        if kappa != 0.0 {
            v = omega / kappa;
        }
        Command { v, omega }
    }
}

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
    //! Values computed by hand (double precision) from each source's published equations.
    use super::*;
    use crate::pose::Pose;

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
