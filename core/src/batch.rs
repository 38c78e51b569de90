//! Many runs at once: two at a time in lockstep, so their dependency chains overlap.
//!
//! One RK4 step is a chain of dependent evaluations: each stage needs the one before, and
//! the CPU waits on the chain more than it computes. Two independent runs stepped together,
//! their stages interleaved ([`Simulation::step_pair`]), fill those waits: 1.35x the
//! throughput natively and about 1.3x in wasm (V8, with SIMD). Every run computes exactly
//! what it would alone; only the order of independent instructions changes.

use crate::error::Error;
use crate::pose::Pose;
use crate::sim::{Run, Scene, Simulation};
use alloc::vec::Vec;

/// Runs every simulation to its end, two at a time in lockstep, and returns the runs in
/// input order. `abandon` is asked after each step and ends a run early when it says so
/// (the run is then not `converged`).
pub(crate) fn run_all<I>(sims: I, abandon: impl Fn(&Simulation) -> bool) -> Vec<Run>
where
    I: IntoIterator<Item = Simulation>,
{
    let mut pending = sims.into_iter().enumerate();
    let mut out: Vec<Option<Run>> = Vec::new();
    let mut lanes: [Option<(usize, Simulation)>; 2] = [pending.next(), pending.next()];
    loop {
        let more = match &mut lanes {
            [Some((_, a)), Some((_, b))] => Simulation::step_pair(a, b),
            [Some((_, a)), None] => [a.step(), false],
            [None, Some((_, b))] => [false, b.step()],
            [None, None] => break,
        };
        for (lane, more) in lanes.iter_mut().zip(more) {
            let over = lane.as_ref().is_some_and(|(_, sim)| !more || abandon(sim));
            if over {
                if let Some((i, sim)) = lane.take() {
                    if out.len() <= i {
                        out.resize_with(i + 1, || None);
                    }
                    out[i] = Some(sim.into_run());
                }
                *lane = pending.next();
            }
        }
    }
    out.into_iter().flatten().collect()
}

/// Runs `scene` from each of `starts`, as [`crate::run`] does one by one (same zones,
/// same intermediate goals, same bits), the runs in lockstep pairs: first every start's
/// direct run, then the detours of the starts that need them. A bad start's entry is its
/// error; a bad scene is every entry's.
pub fn run_starts(scene: &Scene, starts: &[Pose]) -> Vec<Result<Run, Error>> {
    if let Err(e) = crate::scenario::check_scene(scene) {
        return starts.iter().map(|_| Err(e.clone())).collect();
    }
    let admitted: Vec<_> = starts.iter().map(|start| crate::sim::admit(scene, start)).collect();
    let valid = || admitted.iter().zip(starts).filter_map(|(zone, start)| Some((*zone.as_ref().ok()?, *start)));
    let mut direct = run_all(valid().map(|(zone, start)| Simulation::build(scene, start, &[], zone)), |_| false);
    if crate::sim::plans_detours(scene) {
        let detours: Vec<Vec<Pose>> =
            valid().zip(&direct).map(|((_, start), run)| crate::sim::detour(scene, &start, &run.summary)).collect();
        let redo = valid().zip(&detours).filter(|(_, vias)| !vias.is_empty());
        let second = run_all(redo.map(|((zone, start), vias)| Simulation::build(scene, start, vias, zone)), |_| false);
        let mut second = second.into_iter();
        for (run, vias) in direct.iter_mut().zip(&detours) {
            if !vias.is_empty() {
                if let Some(detoured) = second.next() {
                    *run = detoured;
                }
            }
        }
    }
    let mut direct = direct.into_iter();
    admitted
        .into_iter()
        .map(|zone| zone.and_then(|_| direct.next().ok_or_else(|| Error::new("", "internal: no run for this start"))))
        .collect()
}
