//! Regular grids of start positions, for zone maps and basin maps.

use glam::DVec2;

/// A grid of points: `nx * ny` cells, cell `(i, j)` at `min + (i * step.x, j * step.y)` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// World position of cell (0, 0) (m).
    pub min: DVec2,
    /// Spacing (m).
    pub step: DVec2,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
}

impl Grid {
    /// Number of cells, `nx * ny` (saturating).
    pub fn len(&self) -> usize {
        self.nx.saturating_mul(self.ny)
    }

    /// True if the grid has no cells.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// World position of cell `(i, j)` (m).
    pub fn point(&self, i: usize, j: usize) -> DVec2 {
        self.min + DVec2::new(i as f64 * self.step.x, j as f64 * self.step.y)
    }

    /// Every cell's position, row by row (`j` outer, `i` inner).
    pub fn points(&self) -> impl Iterator<Item = DVec2> + '_ {
        (0..self.ny).flat_map(move |j| (0..self.nx).map(move |i| self.point(i, j)))
    }
}
