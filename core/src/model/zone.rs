//! The zones of allowable initial conditions (paper Sec. V-B, Fig. 4).

/// Where a start position lies relative to the goal, for posture regulation.
///
/// * `Three`: inside a manifold circle (`z1(0) <= 0`): converging needs reverse motion
///   or curvature above the limit, whatever the heading. Purely geometric.
/// * `Two`: some initial headings break the curvature bound.
/// * `One`: every initial heading keeps it: any orientation is allowable.
///
/// How Zones 1 and 2 are measured is [`crate::analysis::classify`]'s business.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Zone {
    /// Every heading keeps the curvature bound.
    One = 1,
    /// Some headings break it.
    Two = 2,
    /// Inside the manifold circles.
    Three = 3,
}
