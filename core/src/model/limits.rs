//! The robot's velocity and curvature limits, the constraint the whole crate is about.

/// Velocity and curvature limits of the robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest forward speed |v| (m/s), `> 0`.
    pub v_max: f64,
    /// Largest path curvature |kappa| (1/m), `> 0`; `1 / kappa_max` is the tightest turn radius.
    pub kappa_max: f64,
}

impl Limits {
    /// The paper's Sec. VI limits: `v_max = 0.5` m/s, `kappa_max = 3` 1/m.
    pub const PAPER: Limits = Limits { v_max: 0.5, kappa_max: 3.0 };

    /// The tightest turning radius `1 / kappa_max` (m).
    pub fn min_radius(&self) -> f64 {
        1.0 / self.kappa_max
    }
}
