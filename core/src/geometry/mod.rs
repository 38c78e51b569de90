//! Layer 2, geometry: poses, the polar error coordinates, the circular path manifold,
//! reference paths and grids of start positions. Pure functions of positions and angles.

mod grid;
mod manifold;
mod path;
mod polar;
mod pose;

pub use grid::Grid;
pub use manifold::{Circle, PathManifold};
pub use path::{Path, PathError, PathPoint, Segment};
pub use polar::PolarError;
pub use pose::Pose;
