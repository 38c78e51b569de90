//! Many independent runs at once: two at a time in lockstep, so their dependency chains overlap.
//!
//! One RK4 step is a chain of dependent evaluations: each stage needs the one before, and
//! the CPU waits on the chain more than it computes. Two independent runs stepped together,
//! their stages interleaved ([`Simulation::step_pair`]), fill those waits: 1.35x the
//! throughput natively and about 1.3x in wasm (V8, with SIMD). Every run computes exactly
//! what it would alone; only the order of independent instructions changes.

use super::{Budget, Run, Simulation};
use crate::error::Error;
use alloc::vec::Vec;

/// Runs every simulation to its end, two at a time in lockstep, and returns the runs in
/// input order. `abandon` is asked after each step and ends a run early when it says so
/// (the run is then not `converged`). The work is spent from `budget`, step by step: the
/// budget error as soon as it runs out.
pub(crate) fn run_all<I>(sims: I, abandon: impl Fn(&Simulation) -> bool, budget: &Budget) -> Result<Vec<Run>, Error>
where
    I: IntoIterator<Item = Simulation>,
{
    let mut pending = sims.into_iter().enumerate();
    let mut out: Vec<Option<Run>> = Vec::new();
    let mut lanes: [Option<(usize, Simulation)>; 2] = [pending.next(), pending.next()];
    let work = |lanes: &[Option<(usize, Simulation)>; 2]| -> u64 {
        lanes.iter().flatten().map(|(_, sim)| sim.evaluations()).sum()
    };
    loop {
        let before = work(&lanes);
        let more = match &mut lanes {
            [Some((_, a)), Some((_, b))] => Simulation::step_pair(a, b),
            [Some((_, a)), None] => [a.step(), false],
            [None, Some((_, b))] => [false, b.step()],
            [None, None] => break,
        };
        budget.spend(work(&lanes) - before)?;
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
    Ok(out.into_iter().flatten().collect())
}
