//! Basin maps: which start positions (and headings) each controller actually brings home.

use super::zone::ZoneCheck;
use crate::error::Error;
use crate::geometry::{Grid, PolarError, Pose};
use crate::record::LIMIT_SLACK;
use crate::sim::{Budget, RunSummary, Scene, Simulation};
use alloc::vec::Vec;

/// Most cells (positions times headings) one sweep may run.
pub const MAX_CELLS: usize = 65_536;

/// The outcome of one start in a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// Start position (world, m).
    pub x: f64,
    /// Start position (world, m).
    pub y: f64,
    /// Start heading (rad).
    pub heading: f64,
    /// The run converged (`e < stop_distance` at the end).
    pub converged: bool,
    /// Peak commanded |v| and |kappa| stayed within `v_max` and `kappa_max (1 + tolerance)`,
    /// the tolerance of the zone check (see [`ZoneCheck::tolerance`]).
    pub within_limits: bool,
    /// Time to converge (s), if it did.
    pub time: Option<f64>,
    /// Peak commanded |v| (m/s).
    pub max_v: f64,
    /// Peak commanded |kappa| (1/m).
    pub max_abs_kappa: f64,
    /// Distance driven (m).
    pub path_length: f64,
}

impl Cell {
    /// A compact code for maps: 0 at the reference point, 1 converged within the limits,
    /// 2 converged over a limit, 3 not converged.
    pub fn code(cell: Option<&Cell>) -> u8 {
        match cell {
            None => 0,
            Some(c) if c.converged && c.within_limits => 1,
            Some(c) if c.converged => 2,
            Some(_) => 3,
        }
    }

    fn of(pose: &Pose, s: &RunSummary, scene: &Scene) -> Cell {
        let tol = ZoneCheck::default().tolerance;
        let limits = scene.limits();
        let within = s.max_v <= limits.v_max * (1.0 + LIMIT_SLACK) && s.max_abs_kappa <= limits.kappa_max * (1.0 + tol);
        Cell {
            x: pose.position.x,
            y: pose.position.y,
            heading: pose.heading,
            converged: s.converged,
            within_limits: within,
            time: s.time,
            max_v: s.max_v,
            max_abs_kappa: s.max_abs_kappa,
            path_length: s.path_length,
        }
    }
}

/// Runs `scene` from every cell of `grid` with every heading of `headings` (rad) and
/// reports each outcome, positions in row order and headings innermost. Starts at the
/// scene's initial reference point give `None`. Intermediate goals are not planned: a
/// basin map shows what the law itself does.
///
/// The work is spent from `budget` (the budget error once it runs out).
pub fn sweep(scene: &Scene, grid: &Grid, headings: &[f64], budget: &Budget) -> Result<Vec<Option<Cell>>, Error> {
    let cells = grid.nx.saturating_mul(grid.ny).saturating_mul(headings.len());
    if cells == 0 || cells > MAX_CELLS {
        return Err(Error::new("sweep", alloc::format!("{cells} cells, between 1 and {MAX_CELLS}")));
    }
    if !(grid.min.is_finite() && grid.step.is_finite() && headings.iter().all(|h| h.is_finite())) {
        return Err(Error::new("sweep", "grid and headings must be finite"));
    }
    let reference = scene.task().initial_reference();
    let starts: Vec<Option<Pose>> = grid
        .points()
        .flat_map(|p| headings.iter().map(move |&heading| Pose { position: p, heading }))
        .map(|start| ((start.position - reference.position).length() >= PolarError::GUARD).then_some(start))
        .collect();
    let sims = starts.iter().flatten().map(|start| Simulation::build(scene, *start, &[]).without_samples());
    let mut runs = crate::sim::run_all(sims, |_| false, budget)?.into_iter();
    Ok(starts.iter().map(|start| Some(Cell::of(&(*start)?, &runs.next()?.summary, scene))).collect())
}
