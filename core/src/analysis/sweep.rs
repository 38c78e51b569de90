//! Basin maps: which start positions (and headings) each controller actually brings home.

use super::zone::{ZoneCheck, WATCH_FROM};
use crate::error::Error;
use crate::geometry::{Grid, PolarError, Pose};
use crate::record::LIMIT_SLACK;
use crate::sim::{Budget, Integrator, RunSummary, Scene, Simulation};
use alloc::vec::Vec;

/// How closely a sweep's cells follow the scene's own runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Resolution {
    /// Every cell is the scene's run from that start, bit for bit: its integrator and its
    /// tolerance, so a cell's time, peaks and path length are the run's.
    #[default]
    Exact,
    /// Every cell is judged as a zone check judges a run: its peak |kappa| located inside
    /// the steps that come near the limit, and its run only judged
    /// ([`Simulation::judged_only`]): near a moving reference its stiff steps are as long as
    /// their error allows, not cut at every recording instant, except where |kappa| is near
    /// the limit. A posture scene runs at the looser of its tolerance and the zone checks'
    /// ([`ZoneCheck::integrator`], 1e-6 m); a moving reference's scene at its own, for near
    /// the reference the robot is micrometres from it and 1e-6 m is the size of `e` itself
    /// (its implicit steps, seconds long there, were each as wrong as that allows: a Fig. 6
    /// cell's `e` read 1.7 % low at 1 mm, and peaks of 1e7 1/m flipped codes); a scene whose
    /// reference stops at the end of a finite path at its own too, its peaks seen at the
    /// steps' ends as an exact run's are (where the reference stops the law's bearing is
    /// ill-conditioned: |kappa| read 8.4 1/m at 1e-6 m where RK4 reads 2.9); an RK4 scene
    /// runs as it is. On the page's six presets' 64 x 64 maps at headings 0 and pi/2
    /// (73 728 cells) the codes differ from the exact sweep's in 58 cells (0.08 %), and there
    /// RK4 at 1 ms agrees with these in 52 (crests of |kappa| near the limit that the exact
    /// steps' ends missed) and with the exact sweep in 6; natively 1.3 (the compare preset) to
    /// 3.5 (path following) times faster (docs/speed.md). The cells' numbers are the
    /// judged runs' (a time or peak differs from the exact run's in the fifth or sixth digit
    /// at the page's 1e-8 m; a scene set as loose as 1e-6 m gets correspondingly coarser
    /// verdicts near a moving reference, where its judged steps are long: that Fig. 6 cell's
    /// time 0.06 s early, against 0.2 ms at 1e-8 m).
    Verdicts,
}

impl Resolution {
    /// The scene the cells run, and the |kappa| (1/m) above which their peaks are
    /// located inside steps.
    fn scene(self, scene: &Scene) -> (Scene, f64) {
        let check = ZoneCheck::default();
        let task = scene.task();
        let watch = WATCH_FROM * scene.limits().kappa_max * (1.0 + check.tolerance);
        match (self, scene.sim().integrator, check.integrator) {
            (Resolution::Verdicts, Integrator::Adaptive { tolerance }, Integrator::Adaptive { tolerance: coarse })
                if task.is_posture() =>
            {
                (scene.with_integrator(Integrator::Adaptive { tolerance: tolerance.max(coarse) }), watch)
            }
            // A moving reference's scene at its own tolerance; one that stops at a finite
            // path's end also without the crest search (the last arm).
            (Resolution::Verdicts, Integrator::Adaptive { .. }, Integrator::Adaptive { .. }) if !task.has_end() => {
                (scene.clone(), watch)
            }
            _ => (scene.clone(), f64::INFINITY),
        }
    }
}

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
/// basin map shows what the law itself does. `resolution` says how closely the cells
/// follow the scene's own runs.
///
/// The work is spent from `budget` (the budget error once it runs out, or before any run
/// when the cells' least work cannot fit: see [`Budget::afford`]).
pub fn sweep(
    scene: &Scene,
    grid: &Grid,
    headings: &[f64],
    resolution: Resolution,
    budget: &Budget,
) -> Result<Vec<Option<Cell>>, Error> {
    let mut maps = sweep_each(&[scene], grid, headings, resolution, budget)?;
    Ok(maps.pop().unwrap_or_default())
}

/// [`sweep`] for each of `scenes` (compared controllers) on the same cells, one map each,
/// the work of all of them from one `budget`: a request that cannot fit is refused before
/// the first map starts.
pub fn sweep_each(
    scenes: &[&Scene],
    grid: &Grid,
    headings: &[f64],
    resolution: Resolution,
    budget: &Budget,
) -> Result<Vec<Vec<Option<Cell>>>, Error> {
    let cells = grid.nx.saturating_mul(grid.ny).saturating_mul(headings.len());
    if cells == 0 || cells > MAX_CELLS {
        return Err(Error::new("sweep", alloc::format!("{cells} cells, between 1 and {MAX_CELLS}")));
    }
    if !(grid.min.is_finite() && grid.step.is_finite() && headings.iter().all(|h| h.is_finite())) {
        return Err(Error::new("sweep", "grid and headings must be finite"));
    }
    // Its far corner, as a start's position, within the bound every start is held to (the
    // grid is finite, checked above).
    let far = grid.point(grid.nx - 1, grid.ny - 1);
    let bound = crate::sim::MAX_COORDINATE;
    if [grid.min.x, grid.min.y, far.x, far.y].iter().any(|c| c.abs() > bound) {
        return Err(Error::new(
            "sweep",
            alloc::format!(
                "the grid reaches farther than {} m from the origin, the bound of every start's x and y",
                crate::numeric::decimal::Sci(bound)
            ),
        ));
    }
    let starts: Vec<Vec<Option<Pose>>> = scenes.iter().map(|scene| cell_starts(scene, grid, headings)).collect();
    let runs_scenes: Vec<(Scene, f64)> = scenes.iter().map(|scene| resolution.scene(scene)).collect();
    let least = runs_scenes.iter().zip(&starts);
    budget.afford(least.map(|((s, _), st)| s.least_evaluations() * st.iter().flatten().count() as f64).sum())?;
    let judged = resolution == Resolution::Verdicts;
    let mut maps = Vec::with_capacity(scenes.len());
    for ((scene, (runs_scene, watch)), starts) in scenes.iter().zip(&runs_scenes).zip(&starts) {
        let sims = starts.iter().flatten().map(|start| {
            let sim = Simulation::build(runs_scene, *start, &[]).watching_peaks_above(*watch);
            if judged {
                sim.judged_only()
            } else {
                sim.without_samples()
            }
        });
        let mut runs = crate::sim::run_all(sims, |_| false, budget)?.into_iter();
        maps.push(starts.iter().map(|start| Some(Cell::of(&(*start)?, &runs.next()?.summary, scene))).collect());
    }
    Ok(maps)
}

/// A sweep's starts, positions in row order and headings innermost; `None` at the scene's
/// initial reference point, where the bearing is undefined.
fn cell_starts(scene: &Scene, grid: &Grid, headings: &[f64]) -> Vec<Option<Pose>> {
    let reference = scene.task().initial_reference();
    grid.points()
        .flat_map(|p| headings.iter().map(move |&heading| Pose { position: p, heading }))
        .map(|start| ((start.position - reference.position).length() >= PolarError::GUARD).then_some(start))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ErrorKind;
    use crate::geometry::Path;
    use crate::law::ControllerConfig;
    use crate::model::Task;
    use crate::sim::SimConfig;
    use glam::DVec2;

    /// The page's settings: dt = 10 ms, samples every 20 ms, integrated by `integrator`.
    fn page_sim(duration: f64, integrator: Integrator) -> SimConfig {
        SimConfig { dt: 0.01, duration, stop_distance: 0.001, record_every: 2, integrator }
    }

    fn fig5(integrator: Integrator) -> Scene {
        Scene::builder(Task::Posture { goal: Pose::new(0.0, 0.0, 0.0) })
            .sim(page_sim(60.0, integrator))
            .build()
            .unwrap()
    }

    fn cell(scene: &Scene, start: Pose, resolution: Resolution) -> Cell {
        let grid = Grid { min: start.position, step: DVec2::ZERO, nx: 1, ny: 1 };
        sweep(scene, &grid, &[start.heading], resolution, &Budget::unlimited()).unwrap()[0].unwrap()
    }

    #[test]
    fn verdicts_find_the_crest_an_exact_adaptive_sweep_steps_over() {
        // A cell of the page's 64 x 64 Fig. 5 map: its peak |kappa| is 3.303 1/m (RK4 at
        // 1 ms and at 0.1 ms), over the map's limit 3.3; the exact sweep's steps at 1e-10 m
        // read 3.2946 at their ends.
        let start = Pose::new(1.104_761_904_761_904_4, -1.409_523_809_523_809_4, 0.0);
        let rk4 = cell(&fig5(Integrator::Rk4), start, Resolution::Exact);
        let scene = fig5(Integrator::default());
        let (exact, verdict) = (cell(&scene, start, Resolution::Exact), cell(&scene, start, Resolution::Verdicts));
        assert!(rk4.max_abs_kappa > 3.3 && !rk4.within_limits, "RK4: {rk4:?}");
        assert!(exact.within_limits && exact.max_abs_kappa < 3.295, "exact: {exact:?}");
        assert!(!verdict.within_limits && (verdict.max_abs_kappa - 3.3035).abs() < 1e-3, "verdicts: {verdict:?}");
        assert_eq!(Cell::code(Some(&verdict)), Cell::code(Some(&rk4)));
        assert!((verdict.time.unwrap() - exact.time.unwrap()).abs() < 1e-3);
    }

    #[test]
    fn a_grid_reaching_past_the_bound_of_a_start_is_refused() {
        // Found by a review: `sweep --x 2e6,2e6` ran a cell `simulate` refuses as a start.
        let scene = fig5(Integrator::default());
        for (min, step) in [(DVec2::new(2e6, 0.0), DVec2::ZERO), (DVec2::new(-1.0, 0.0), DVec2::new(2e6, 1.0))] {
            let grid = Grid { min, step, nx: 2, ny: 1 };
            let e = sweep(&scene, &grid, &[0.0], Resolution::Exact, &Budget::unlimited()).unwrap_err();
            assert!(e.field == "sweep" && e.message.contains("1e6 m"), "{e:?}");
        }
    }

    #[test]
    fn verdicts_run_an_rk4_scene_as_it_is() {
        let (scene, start) = (fig5(Integrator::Rk4), Pose::new(-1.5, 0.7, 2.0));
        assert_eq!(cell(&scene, start, Resolution::Exact), cell(&scene, start, Resolution::Verdicts));
    }

    #[test]
    fn verdicts_keep_a_coarser_tolerance_and_only_watch_its_peaks() {
        let (scene, start) = (fig5(Integrator::Adaptive { tolerance: 1e-4 }), Pose::new(-1.5, 0.7, 2.0));
        let (exact, verdict) = (cell(&scene, start, Resolution::Exact), cell(&scene, start, Resolution::Verdicts));
        assert_eq!((exact.time, exact.path_length, exact.max_v), (verdict.time, verdict.path_length, verdict.max_v));
        assert!(verdict.max_abs_kappa >= exact.max_abs_kappa, "{exact:?} {verdict:?}");
    }

    #[test]
    fn verdicts_give_the_exact_codes_on_a_fig6_grid() {
        let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
        let scene = Scene::builder(task).sim(page_sim(40.0, Integrator::default())).build().unwrap();
        let grid = Grid { min: DVec2::splat(-2.4), step: DVec2::splat(0.8), nx: 7, ny: 7 };
        let codes = |resolution| -> Vec<u8> {
            let cells = sweep(&scene, &grid, &[0.0, 2.0], resolution, &Budget::unlimited()).unwrap();
            cells.iter().map(|c| Cell::code(c.as_ref())).collect()
        };
        let exact = codes(Resolution::Exact);
        assert!(exact.contains(&1) && exact.contains(&3), "both kinds of cell: {exact:?}");
        assert_eq!(codes(Resolution::Verdicts), exact);
    }

    #[test]
    fn verdicts_keep_the_tolerance_of_a_scene_whose_reference_stops() {
        // Where the reference stops at a path's end the robot is micrometres from it: at
        // 1e-6 m the bearing there is noise (a peak of 8.4 1/m for RK4's 2.9). At the scene's
        // own 1e-8 m the judged run is the exact one but for its stiff steps, taken whole:
        // both locate the arrival inside a step (24.7944 s; RK4 at 0.1 ms sees it at
        // 24.7955 s, the end of its first step below the stop distance), and read the peak
        // within 4e-6 1/m of a run at 1e-12 m (2.9999656).
        let points = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [0.0, 1.0]].map(|[x, y]| DVec2::new(x, y));
        let path = Path::waypoints(&points, 2.0 / 3.0).unwrap();
        let task = Task::PathFollowing { path, speed: 0.15, wait_distance: 1.0 };
        let scene = Scene::builder(task).sim(page_sim(90.0, Integrator::Adaptive { tolerance: 1e-8 })).build().unwrap();
        let start = Pose::new(-1.25, 0.0, 0.0);
        let (exact, verdict) = (cell(&scene, start, Resolution::Exact), cell(&scene, start, Resolution::Verdicts));
        assert!(verdict.within_limits && verdict.max_abs_kappa <= 3.0, "{verdict:?}");
        assert!((verdict.max_abs_kappa - exact.max_abs_kappa).abs() < 1e-5, "{exact:?} {verdict:?}");
        assert!((verdict.path_length - exact.path_length).abs() < 1e-9, "{exact:?} {verdict:?}");
        assert!((verdict.time.unwrap() - exact.time.unwrap()).abs() < 1e-4, "{exact:?} {verdict:?}");
    }

    #[test]
    fn compared_rk4_maps_that_cannot_fit_together_are_refused_before_any_cell_runs() {
        // RK4 along an endless line runs every cell to the end of the duration: 10 000
        // evaluations at least each, 40 000 for one controller's four cells, within a budget
        // of 60 000; the two controllers' 80 000 are not, and the first map must not run
        // first (with the default budget and an hour's runs, it ran 25 M evaluations).
        let task = Task::PathFollowing { path: Path::line(Pose::new(0.0, 0.0, 0.0)), speed: 0.2, wait_distance: 1.0 };
        let sim = SimConfig { dt: 0.001, record_every: 20, ..page_sim(10.0, Integrator::Rk4) };
        let scene = |c: ControllerConfig| Scene::builder(task.clone()).controller(c).sim(sim).build().unwrap();
        let (a, b) = (scene(ControllerConfig::Astolfi(Default::default())), scene(ControllerConfig::default()));
        let grid = Grid { min: DVec2::new(-2.0, -0.5), step: DVec2::new(1.0, 1.0), nx: 2, ny: 2 };
        let budget = Budget::new(60_000);
        let e = sweep_each(&[&a, &b], &grid, &[0.0], Resolution::Exact, &budget).unwrap_err();
        assert_eq!((e.kind, e.field.as_str()), (ErrorKind::Budget, "sim"), "{e:?}");
        assert_eq!(budget.used(), 0, "work done before the refusal");
        // One controller's map is not refused before it runs (its four RK4 evaluations a
        // step then pass the budget on the way).
        let _ = sweep_each(&[&a], &grid, &[0.0], Resolution::Exact, &budget);
        assert!(budget.used() > 0, "one map's least work fits: it runs");
    }
}
