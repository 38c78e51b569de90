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
use crate::sim::{run_all, Run, Scene, Simulation};
use alloc::vec::Vec;

/// What the runner does besides the direct run, for posture regulation. Both default to on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunOptions {
    /// Measure each start's zone ([`classify`]: 16 short extra runs per start).
    pub zones: bool,
    /// Plan intermediate goals for starts whose direct run breaks the curvature bound
    /// (or does not converge), and run the legs instead (see [`detour`]).
    pub intermediate_goals: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions { zones: true, intermediate_goals: true }
    }
}

impl RunOptions {
    /// The direct run only: no zones, no intermediate goals.
    pub const DIRECT: RunOptions = RunOptions { zones: false, intermediate_goals: false };
}

/// Runs `scene` from `start` with `options`. Errors if the start is bad (see
/// [`Scene::check_start`]; fields relative to the start).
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
    let mut runs = run_valid(scene, &[start], options);
    runs.pop().ok_or_else(|| Error::internal("the runner returned no run for a valid start"))
}

/// The simulation [`run`] steps for `start`, to step it by hand (for animation): it goes
/// through the intermediate goals the start needs (deciding that takes its direct run) and
/// reports the start's zone, as `options` ask.
pub fn prepare(scene: &Scene, start: Pose, options: &RunOptions) -> Result<Simulation, Error> {
    scene.check_start(&start)?;
    let vias = if options.intermediate_goals && scene.task().is_posture() {
        detour(scene, &start, &Simulation::build(scene, start, &[]).run().summary)
    } else {
        Vec::new()
    };
    let zone = if options.zones { zone(scene, &start) } else { None };
    Ok(Simulation::build(scene, start, &vias).with_zone(zone))
}

/// Runs `scene` from each of `starts` with `options`, in order. A bad start's entry is its
/// error (fields relative to the start); the others run, two at a time in lockstep.
pub fn run_starts(scene: &Scene, starts: &[Pose], options: &RunOptions) -> Vec<Result<Run, Error>> {
    let checked: Vec<Result<Pose, Error>> = starts.iter().map(|s| scene.check_start(s).map(|()| *s)).collect();
    run_each(scene, &checked, options)
}

/// Runs every start that is `Ok` (checked already), keeping the others' errors in place.
pub(crate) fn run_each(scene: &Scene, starts: &[Result<Pose, Error>], options: &RunOptions) -> Vec<Result<Run, Error>> {
    let valid: Vec<Pose> = starts.iter().filter_map(|s| s.as_ref().ok().copied()).collect();
    let mut runs = run_valid(scene, &valid, options).into_iter();
    starts
        .iter()
        .map(|start| match start {
            Ok(_) => runs.next().ok_or_else(|| Error::internal("the runner returned fewer runs than starts")),
            Err(e) => Err(e.clone()),
        })
        .collect()
}

/// One run per start (each checked): first every start's direct run, then the legs of
/// the starts that need intermediate goals; then each run's zone.
fn run_valid(scene: &Scene, starts: &[Pose], options: &RunOptions) -> Vec<Run> {
    let mut runs = run_all(starts.iter().map(|start| Simulation::build(scene, *start, &[])), |_| false);
    if options.intermediate_goals && scene.task().is_posture() {
        let detours: Vec<Vec<Pose>> =
            starts.iter().zip(&runs).map(|(start, run)| detour(scene, start, &run.summary)).collect();
        let redo = starts.iter().zip(&detours).filter(|(_, vias)| !vias.is_empty());
        let mut second =
            run_all(redo.map(|(start, vias)| Simulation::build(scene, *start, vias)), |_| false).into_iter();
        for (run, vias) in runs.iter_mut().zip(&detours) {
            if !vias.is_empty() {
                if let Some(legs) = second.next() {
                    *run = legs;
                }
            }
        }
    }
    if options.zones {
        for (run, start) in runs.iter_mut().zip(starts) {
            run.summary.zone = zone(scene, start);
        }
    }
    runs
}

/// The zone of a posture start (`None` for the other tasks).
fn zone(scene: &Scene, start: &Pose) -> Option<Zone> {
    let Task::Posture { goal } = scene.task() else { return None };
    Some(classify(scene.limits(), scene.radius(), start, goal, &ZoneCheck::default()))
}
