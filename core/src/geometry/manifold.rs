//! The circular path manifold (paper eq. 4), its sliding surfaces (eq. 6) and its geometry.

use crate::geometry::{PolarError, Pose};
use glam::DVec2;

/// Which circle of the manifold a run converges along (paper Sec. IV, Fig. 3).
///
/// Chosen once, from `theta(0)`: Circle I for `0 <= theta(0) <= pi`, Circle II for
/// `-pi <= theta(0) < 0` (docs/scenario.md, *The paper's traps*). Circle I lies on the right
/// of the reference (negative local y), Circle II on its left.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Circle {
    /// `0 <= theta(0) <= pi`; centre at local `(0, -r)`.
    I,
    /// `-pi <= theta(0) < 0`; centre at local `(0, +r)`.
    II,
}

impl Circle {
    /// The circle the paper selects for an initial bearing `theta0` (rad, wrapped into `(-pi, pi]`).
    pub fn for_theta0(theta0: f64) -> Circle {
        if theta0 >= 0.0 {
            Circle::I
        } else {
            Circle::II
        }
    }

    /// Side of the reference's x axis the centre lies on: -1 for Circle I, +1 for Circle II.
    pub fn side(self) -> f64 {
        match self {
            Circle::I => -1.0,
            Circle::II => 1.0,
        }
    }
}

/// The circular path manifold of radius `r` (m): `e = sqrt(2) r eta`, `alpha = -theta`,
/// with `eta = sqrt(1 - cos 2 theta) = sqrt(2) |sin theta|`.
///
/// Robot positions on the manifold lie on the two circles of radius `r` tangent to the
/// reference heading at the reference point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathManifold {
    /// Radius (m), `>= 1 / kappa_max` so that the manifold respects the curvature limit.
    pub radius: f64,
}

impl PathManifold {
    /// A manifold of the given radius (m). The caller ensures `radius > 0` and finite.
    pub const fn new(radius: f64) -> Self {
        PathManifold { radius }
    }

    /// `eta = sqrt(1 - cos 2 theta)`, computed as `sqrt(2) |sin theta|` (exact and smooth).
    pub fn eta(theta: f64) -> f64 {
        core::f64::consts::SQRT_2 * libm::fabs(libm::sin(theta))
    }

    /// Distance error (m) of the manifold at bearing `theta` (rad): `sqrt(2) r eta = 2 r |sin theta|`.
    pub fn e_on_manifold(&self, theta: f64) -> f64 {
        2.0 * self.radius * libm::fabs(libm::sin(theta))
    }

    /// Sliding surface `z1 = e - sqrt(2) r eta` (m). Negative inside the circles (Zone 3).
    pub fn z1(&self, e: f64, theta: f64) -> f64 {
        e - self.e_on_manifold(theta)
    }

    /// [`PathManifold::z1`] from `sin theta`: `e - 2 r |sin theta|`.
    pub fn z1_sin(&self, e: f64, sin_theta: f64) -> f64 {
        e - 2.0 * self.radius * libm::fabs(sin_theta)
    }

    /// Sliding surface `z2 = theta + alpha` (rad).
    pub fn z2(theta: f64, alpha: f64) -> f64 {
        theta + alpha
    }

    /// The polar error at bearing `theta` (rad) whose surfaces are `z1` (m) and `z2` (rad):
    /// [`PathManifold::z1`] and [`PathManifold::z2`] undone with `theta` kept,
    /// `e = z1 + 2 r |sin theta|` and `alpha = z2 - theta` (the lab's phase portrait moves a
    /// start so, dragged in the (z1, z2) plane).
    ///
    /// Two surfaces fix two of the three coordinates, so the bearing is the caller's. `e`
    /// comes out negative for a `z1` below `-2 r |sin theta|`, which no posture has (the
    /// caller keeps `e` at or above a least distance); `alpha` is not wrapped.
    pub fn polar_at(&self, z1: f64, z2: f64, theta: f64) -> PolarError {
        PolarError { e: z1 + self.e_on_manifold(theta), theta, alpha: z2 - theta }
    }

    /// Centre (world, m) of `circle` for a reference at `reference`.
    pub fn centre(&self, reference: &Pose, circle: Circle) -> DVec2 {
        reference.to_world(DVec2::new(0.0, circle.side() * self.radius))
    }

    /// Both circles, for drawing: `[(Circle::I, centre), (Circle::II, centre)]` (world, m).
    pub fn circles(&self, reference: &Pose) -> [(Circle, DVec2); 2] {
        [(Circle::I, self.centre(reference, Circle::I)), (Circle::II, self.centre(reference, Circle::II))]
    }

    /// The circle through `point` (world, m) that touches the reference's heading at its
    /// position, as `(centre, radius)` (m): the manifold's family, of any radius. Its radius
    /// is `e / (2 |sin theta|)` for the point's polar error; a robot on it with `z2 = 0`
    /// heads along it, and in posture regulation keeps to it (`z1 / e` stays fixed), so
    /// `r` of the manifold is the tightest a run may take (`z1 >= 0`: radius `>= r`).
    ///
    /// `None` on the reference's heading line (`sin theta = 0`: the "circle" is that line)
    /// and at the reference itself.
    pub fn circle_through(reference: &Pose, point: DVec2) -> Option<(DVec2, f64)> {
        let local = reference.to_local(point);
        if local.y == 0.0 {
            return None;
        }
        // The centre (0, c) is as far from the point as from the reference: x^2 + (y - c)^2 = c^2.
        let c = local.length_squared() / (2.0 * local.y);
        c.is_finite().then(|| (reference.to_world(DVec2::new(0.0, c)), libm::fabs(c)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn the_circle_through_a_point_touches_the_reference_and_has_radius_e_over_2_sin_theta() {
        let reference = Pose::new(0.5, 1.0, 0.3);
        for (e, theta) in [(2.0, 0.7), (0.3, -2.5), (1e-3, 1e-4), (5.0, PI / 2.0)] {
            let robot = PolarError { e, theta, alpha: 0.0 }.robot_pose(&reference);
            let (centre, radius) = PathManifold::circle_through(&reference, robot.position).unwrap();
            let want = e / (2.0 * libm::fabs(libm::sin(theta)));
            assert!((radius - want).abs() <= 1e-9 * want, "e {e} theta {theta}: {radius} vs {want}");
            assert!(((robot.position - centre).length() - radius).abs() <= 1e-9 * radius);
            assert!(((reference.position - centre).length() - radius).abs() <= 1e-9 * radius);
            // Tangent to the reference's heading at the reference.
            assert!((centre - reference.position).dot(reference.direction()).abs() <= 1e-9 * radius);
        }
        // The manifold circle is one of them.
        let m = PathManifold::new(1.0 / 3.0);
        let on = PolarError { e: m.e_on_manifold(1.0), theta: 1.0, alpha: -1.0 }.robot_pose(&reference);
        let (centre, radius) = PathManifold::circle_through(&reference, on.position).unwrap();
        assert!((radius - m.radius).abs() < 1e-12 && (centre - m.centre(&reference, Circle::I)).length() < 1e-12);
    }

    #[test]
    fn no_circle_through_a_point_on_the_reference_heading_line_or_the_reference() {
        let reference = Pose::new(0.0, 0.0, 0.0);
        assert_eq!(PathManifold::circle_through(&reference, DVec2::new(-2.0, 0.0)), None);
        assert_eq!(PathManifold::circle_through(&reference, DVec2::ZERO), None);
    }

    #[test]
    fn manifold_points_lie_on_circle_and_have_z1_zero() {
        let m = PathManifold::new(1.0 / 3.0);
        let reference = Pose::new(0.5, 1.0, 0.3);
        for i in 1..12 {
            let theta = PI * i as f64 / 12.0;
            let p = PolarError { e: m.e_on_manifold(theta), theta, alpha: -theta };
            let robot = p.robot_pose(&reference);
            let c = m.centre(&reference, Circle::for_theta0(theta));
            assert!(((robot.position - c).length() - m.radius).abs() < 1e-12, "theta {theta}");
            assert!(m.z1(p.e, theta).abs() < 1e-15);
            // The robot heading is tangent to the circle.
            let radial = (robot.position - c).normalize();
            assert!(radial.dot(robot.direction()).abs() < 1e-12);
        }
    }

    #[test]
    fn a_polar_error_placed_at_two_surfaces_has_those_surfaces_and_keeps_its_bearing() {
        let m = PathManifold::new(1.0 / 3.0);
        for (z1, z2, theta) in [(0.0, 0.0, 1.0), (0.4, -1.2, -2.5), (-0.1, 0.3, PI / 2.0), (1.5, 2.0, 0.0)] {
            let p = m.polar_at(z1, z2, theta);
            assert_eq!(p.theta, theta);
            assert!((m.z1(p.e, p.theta) - z1).abs() <= 1e-15, "z1 {z1}: {p:?}");
            assert!(
                (PathManifold::z2(p.theta, p.alpha) - z2).abs() <= 4.0 * f64::EPSILON * (z2.abs() + theta.abs()),
                "z2 {z2}: {p:?}"
            );
        }
        // On the manifold (z1 = z2 = 0), a start heads along its circle, alpha = -theta.
        let on = m.polar_at(0.0, 0.0, 0.7);
        assert_eq!((on.e, on.alpha), (m.e_on_manifold(0.7), -0.7));
        // Below -2 r |sin theta| no posture has that z1: e comes out negative, for the caller.
        assert!(m.polar_at(-1.0, 0.0, 0.5).e < 0.0);
    }
}
