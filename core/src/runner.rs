//! Layer 9, the runner: many starts of one scene, as the paper would run them.
//!
//! For each start it measures the zone (posture regulation, when asked), runs the start
//! directly, and where the direct run breaks the curvature bound or does not converge,
//! plans intermediate goals and runs the legs instead (paper Sec. V-B). Independent runs
//! go two at a time in lockstep; each computes exactly what it would alone.

use crate::analysis::{classify, detour, ZoneCheck};
use crate::error::Error;
use crate::geometry::Pose;
use crate::model::{Task, Zone};
use crate::sim::{run_all, Budget, Run, Scene, Simulation};
use alloc::vec::Vec;

/// What the runner does besides the direct run (zones, intermediate goals: posture
/// regulation only), and how much work a request may take. Defaults: zones on, intermediate
/// goals for Kim–Minor (the paper's method for its own law), the default [`Budget`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunOptions {
    /// Measure each start's zone ([`classify`]: 16 short extra runs per start).
    pub zones: bool,
    /// Plan intermediate goals for starts whose direct run breaks the curvature bound
    /// (or does not converge), and run the legs instead (see [`detour`]). `None`: for
    /// Kim–Minor only; the classic laws run as they are unless asked (`Some(true)`).
    pub intermediate_goals: Option<bool>,
    /// Most law evaluations one request may take over all its runs (see [`Budget`]).
    pub budget: u64,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions { zones: true, intermediate_goals: None, budget: Budget::DEFAULT_LIMIT }
    }
}

impl RunOptions {
    /// True if the runner plans intermediate goals for `scene`: posture regulation, and
    /// Kim–Minor unless the options say otherwise.
    pub fn plans(&self, scene: &Scene) -> bool {
        let kim_minor = matches!(scene.controller(), crate::law::ControllerConfig::KimMinor { .. });
        scene.task().is_posture() && self.intermediate_goals.unwrap_or(kim_minor)
    }

    /// The direct run only: no zones, no intermediate goals; the default budget.
    pub const DIRECT: RunOptions =
        RunOptions { zones: false, intermediate_goals: Some(false), budget: Budget::DEFAULT_LIMIT };
}

/// Runs `scene` from `start` with `options`. Errors if the start is bad (see
/// [`Scene::check_start`]; fields relative to the start) or the work would pass the budget.
///
/// ```
/// use pathmanifold::{run, Pose, RunOptions, Scene};
/// let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0)).unwrap();
/// // 0.3 m beside the goal, facing along it: inside the manifold circle (Zone 3).
/// let run = run(&scene, Pose::new(0.0, -0.3, 0.0), &RunOptions::default()).unwrap();
/// assert!(run.summary.converged && run.legs.len() > 1); // through an intermediate goal
/// ```
pub fn run(scene: &Scene, start: Pose, options: &RunOptions) -> Result<Run, Error> {
    scene.check_start(&start)?;
    let mut runs = run_valid(scene, &[start], options, &Budget::new(options.budget))?;
    runs.pop().ok_or_else(|| Error::internal("the runner returned no run for a valid start"))
}

/// The simulation [`run`] steps for `start`, to step it by hand (for animation): it goes
/// through the intermediate goals the start needs (deciding that takes its direct run) and
/// reports the start's zone, as `options` ask.
pub fn prepare(scene: &Scene, start: Pose, options: &RunOptions) -> Result<Simulation, Error> {
    scene.check_start(&start)?;
    let budget = Budget::new(options.budget);
    let vias = if options.plans(scene) {
        let direct = run_all([Simulation::build(scene, start, &[])], |_| false, &budget)?;
        match direct.first() {
            Some(run) => detour(scene, &start, &run.summary, &budget)?,
            None => Vec::new(),
        }
    } else {
        Vec::new()
    };
    let zone = if options.zones { zone(scene, &start, &budget)? } else { None };
    Ok(Simulation::build(scene, start, &vias).with_plan(zone, options.plans(scene)))
}

/// Runs `scene` from each of `starts` with `options`, in order. A bad start's entry is its
/// error (fields relative to the start); the others run, two at a time in lockstep. If the
/// work would pass the budget, every entry is the budget error.
pub fn run_starts(scene: &Scene, starts: &[Pose], options: &RunOptions) -> Vec<Result<Run, Error>> {
    run_starts_within(scene, starts, options, &Budget::new(options.budget))
}

/// [`run_starts`], the work spent from `budget` (shared by several calls, or with a
/// deadline) instead of a new one of `options.budget`.
pub fn run_starts_within(
    scene: &Scene,
    starts: &[Pose],
    options: &RunOptions,
    budget: &Budget,
) -> Vec<Result<Run, Error>> {
    let checked: Vec<Result<Pose, Error>> = starts.iter().map(|s| scene.check_start(s).map(|()| *s)).collect();
    match run_each(scene, &checked, options, budget) {
        Ok(runs) => runs,
        Err(e) => starts.iter().map(|_| Err(e.clone())).collect(),
    }
}

/// Runs every start that is `Ok` (checked already), keeping the others' errors in place;
/// the work is spent from `budget`.
pub(crate) fn run_each(
    scene: &Scene,
    starts: &[Result<Pose, Error>],
    options: &RunOptions,
    budget: &Budget,
) -> Result<Vec<Result<Run, Error>>, Error> {
    let valid: Vec<Pose> = starts.iter().filter_map(|s| s.as_ref().ok().copied()).collect();
    let mut runs = run_valid(scene, &valid, options, budget)?.into_iter();
    Ok(starts
        .iter()
        .map(|start| match start {
            Ok(_) => runs.next().ok_or_else(|| Error::internal("the runner returned fewer runs than starts")),
            Err(e) => Err(e.clone()),
        })
        .collect())
}

/// One run per start (each checked): first every start's direct run, then the legs of
/// the starts that need intermediate goals; then each run's zone.
fn run_valid(scene: &Scene, starts: &[Pose], options: &RunOptions, budget: &Budget) -> Result<Vec<Run>, Error> {
    budget.afford(scene.least_evaluations() * starts.len() as f64)?;
    let mut runs = run_all(starts.iter().map(|start| Simulation::build(scene, *start, &[])), |_| false, budget)?;
    if options.plans(scene) {
        let mut detours: Vec<Vec<Pose>> = Vec::with_capacity(starts.len());
        for (start, run) in starts.iter().zip(&runs) {
            detours.push(detour(scene, start, &run.summary, budget)?);
        }
        let redo = starts.iter().zip(&detours).filter(|(_, vias)| !vias.is_empty());
        let second = run_all(redo.map(|(start, vias)| Simulation::build(scene, *start, vias)), |_| false, budget)?;
        let mut second = second.into_iter();
        for (run, vias) in runs.iter_mut().zip(&detours) {
            if !vias.is_empty() {
                if let Some(legs) = second.next() {
                    *run = legs;
                }
            }
        }
    }
    let planned = options.plans(scene);
    for (run, start) in runs.iter_mut().zip(starts) {
        run.summary.planned = planned;
        if options.zones {
            run.summary.zone = zone(scene, start, budget)?;
        }
    }
    Ok(runs)
}

/// The zone of a posture start (`None` for the other tasks).
fn zone(scene: &Scene, start: &Pose, budget: &Budget) -> Result<Option<Zone>, Error> {
    let Task::Posture { goal } = scene.task() else { return Ok(None) };
    classify(scene.limits(), scene.radius(), start, goal, &ZoneCheck::default(), budget).map(Some)
}
