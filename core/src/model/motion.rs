//! Unicycle motion: a robot's `(v, omega)` command and the reference frame's motion.

/// Motion of the reference frame R: forward speed `v_r` (m/s, `>= 0`) and turn rate
/// `omega_r = v_r kappa_r` (rad/s). Both are 0 for posture regulation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RefMotion {
    /// Reference speed (m/s).
    pub v_r: f64,
    /// Reference angular velocity (rad/s).
    pub omega_r: f64,
}

/// A velocity command for a unicycle: forward speed `v` (m/s) and turn rate `omega` (rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Forward speed (m/s).
    pub v: f64,
    /// Turn rate `phi-dot` (rad/s), counter-clockwise positive.
    pub omega: f64,
}

impl Command {
    /// Path curvature of this command, `omega / v` (1/m), finite (see [`crate::curvature`]).
    pub fn kappa(&self) -> f64 {
        crate::numeric::angle::curvature(self.v, self.omega)
    }
}
