//! Planar poses: position (m) and heading (rad, counter-clockwise from +x, REP-103).

use glam::DVec2;

/// A planar pose: position in metres and heading in radians (counter-clockwise from +x).
///
/// The heading is not wrapped: along a run it is kept continuous so that angle
/// differences never jump by `2 pi`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position (m).
    pub position: DVec2,
    /// Heading (rad), counter-clockwise from the world x axis.
    pub heading: f64,
}

impl Pose {
    /// A pose from coordinates (m) and heading (rad).
    pub const fn new(x: f64, y: f64, heading: f64) -> Self {
        Pose { position: DVec2::new(x, y), heading }
    }

    /// Unit vector along the heading.
    pub fn direction(&self) -> DVec2 {
        let (s, c) = libm::sincos(self.heading);
        DVec2::new(c, s)
    }

    /// Maps a point given in this pose's frame (x forward, y left; m) to world coordinates.
    pub fn to_world(&self, local: DVec2) -> DVec2 {
        let (s, c) = libm::sincos(self.heading);
        self.position + DVec2::new(c * local.x - s * local.y, s * local.x + c * local.y)
    }

    /// Maps a world point into this pose's frame (x forward, y left; m).
    pub fn to_local(&self, world: DVec2) -> DVec2 {
        let d = world - self.position;
        let (s, c) = libm::sincos(self.heading);
        DVec2::new(c * d.x + s * d.y, -s * d.x + c * d.y)
    }

    /// True if every component is finite.
    pub fn is_finite(&self) -> bool {
        self.position.is_finite() && self.heading.is_finite()
    }
}
