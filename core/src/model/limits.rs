//! The robot's velocity and curvature limits, the constraint the whole crate is about.

/// Velocity and curvature limits of the robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Largest forward speed |v| (m/s), within [`Limits::RANGE`].
    pub v_max: f64,
    /// Largest path curvature |kappa| (1/m), within [`Limits::RANGE`]; `1 / kappa_max` is
    /// the tightest turn radius.
    pub kappa_max: f64,
}

impl Limits {
    /// The paper's Sec. VI limits: `v_max = 0.5` m/s, `kappa_max = 3` 1/m.
    pub const PAPER: Limits = Limits { v_max: 0.5, kappa_max: 3.0 };

    /// The accepted range of `v_max` (m/s) and of `kappa_max` (1/m): nine orders of magnitude
    /// either side of 1, far beyond any wheeled robot (values outside a robot's are warned
    /// about, see `document`), and within them every product and quotient of a run stays a
    /// float (at `kappa_max = 5e-324` the radius `1 / kappa_max` is infinite).
    pub const RANGE: (f64, f64) = (1e-9, 1e9);

    /// The tightest turning radius `1 / kappa_max` (m).
    pub fn min_radius(&self) -> f64 {
        1.0 / self.kappa_max
    }

    /// How far below [`Limits::min_radius`] (relative) a radius may be given and still be
    /// read as it: `1 / kappa_max` written to six significant digits, as the lab's fields
    /// show it (0.333333 for 1/3), is never further off.
    pub const RADIUS_ROUNDING: f64 = 5e-6;

    /// The radius (m) that a given radius `r` (m, a manifold's or a path's corners') stands
    /// for: `r` itself at or above [`Limits::min_radius`] (within 1e-12 of it, for a
    /// computed value), the minimum itself where `r` is that minimum rounded (within
    /// [`Limits::RADIUS_ROUNDING`] below it: a typed-back 0.333333 is 1/3, not a radius that
    /// breaks the curvature limit by 1e-6), and `None` further below or for a NaN.
    pub fn radius_from(&self, r: f64) -> Option<f64> {
        let min = self.min_radius();
        if r >= min * (1.0 - 1e-12) {
            Some(r)
        } else if r >= min * (1.0 - Self::RADIUS_ROUNDING) {
            Some(min)
        } else {
            None
        }
    }
}
