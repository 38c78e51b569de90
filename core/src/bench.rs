//! The benchmark workloads, shared by `cargo bench`, `pathmanifold bench` and the wasm harness.
//! Behind the `bench` feature: not part of the library's API, and not in the page's package.

use crate::analysis::{sweep, Resolution};
use crate::document::{simulate, IntegratorKind, PathDoc, PathKind, Scenario, SimDoc, StartDoc, TaskDoc, TaskKind};
use crate::geometry::Grid;
use alloc::vec::Vec;

/// Fig. 5: the eight starts at 2 m, `theta(0) = alpha(0) = n pi/4`, posture regulation to
/// the origin without intermediate goals, RK4 at `dt` (s) to convergence, every
/// `record_every`-th step recorded. The benchmarks use dt = 1 ms (the paper's figure),
/// dt = 10 ms (the page's setting, recording every 2nd step), and dt = 10 ms with
/// `record_every = u32::MAX` (only the first and last states: the computation alone).
pub fn fig5(dt: f64, record_every: u32) -> Scenario {
    let starts = (-3..=4)
        .map(|n| {
            let a = f64::from(n) * core::f64::consts::FRAC_PI_4;
            StartDoc::polar(2.0, a, a)
        })
        .collect();
    Scenario { starts, sim: SimDoc { dt, record_every, ..sweep_scenario().sim }, ..sweep_scenario() }
}

/// [`fig5`] with the adaptive integrator at `tolerance` (m), samples every `record_every`
/// hundredths of a second (`u32::MAX`: the first and last only).
pub fn fig5_adaptive(tolerance: f64, record_every: u32) -> Scenario {
    let mut doc = fig5(0.01, record_every);
    doc.sim.integrator = Some(IntegratorKind::Adaptive);
    doc.sim.tolerance = Some(tolerance);
    doc
}

/// Fig. 6: Q1-Q3 tracking the unit-curvature arc at 0.1 m/s for 40 s, at `dt` (s) with
/// every `record_every`-th step recorded, RK4 or adaptive (at `tolerance`, m).
pub fn fig6(dt: f64, record_every: u32, tolerance: Option<f64>) -> Scenario {
    let q = 15f64.to_radians();
    let starts = [(-q, 0.0), (0.0, 0.0), (q, 0.0)].map(|(theta, alpha)| StartDoc::polar(0.5, theta, alpha));
    Scenario {
        task: TaskDoc {
            kind: TaskKind::Trajectory,
            path: Some(PathDoc { kind: Some(PathKind::Arc), curvature: Some(1.0), ..Default::default() }),
            speed: Some(0.1),
            ..Default::default()
        },
        starts: starts.to_vec(),
        sim: SimDoc {
            dt,
            duration: 40.0,
            record_every,
            zones: false,
            integrator: Some(if tolerance.is_some() { IntegratorKind::Adaptive } else { IntegratorKind::Rk4 }),
            tolerance,
            ..Default::default()
        },
        ..Default::default()
    }
}

/// The grid of the basin-map benchmark: 64 x 64 starts over [-2, 2]^2 m, heading 0,
/// Kim–Minor at dt = 10 ms.
pub fn sweep_grid() -> Grid {
    let step = 4.0 / 63.0;
    Grid { min: glam::DVec2::new(-2.0, -2.0), step: glam::DVec2::splat(step), nx: 64, ny: 64 }
}

/// Runs a scenario document; returns the integration steps taken (RK4 substeps).
pub fn run_scenario(doc: &Scenario) -> u64 {
    simulate(doc).map_or(0, |runs| runs.iter().map(|r| r.summary.substeps).sum())
}

/// Runs the 64 x 64 basin map of [`sweep_grid`] (RK4 at dt = 10 ms, or adaptive at
/// `tolerance`); returns the number of cells run.
pub fn run_sweep(tolerance: Option<f64>) -> usize {
    let mut doc = sweep_scenario();
    if let Some(t) = tolerance {
        doc.sim.integrator = Some(IntegratorKind::Adaptive);
        doc.sim.tolerance = Some(t);
    }
    let Ok(compiled) = doc.compile_scene() else { return 0 };
    sweep(compiled.scene(), &sweep_grid(), &[0.0], Resolution::Exact, &crate::sim::Budget::unlimited())
        .map_or(0, |cells: Vec<_>| cells.len())
}

/// The scenario of the basin-map benchmark (posture to the origin, dt = 10 ms).
pub fn sweep_scenario() -> Scenario {
    Scenario {
        task: TaskDoc { kind: TaskKind::Posture, intermediate_goals: Some(false), ..Default::default() },
        starts: alloc::vec![StartDoc::pose(-1.0, 0.0, 0.0)],
        sim: SimDoc {
            dt: 0.01,
            duration: 120.0,
            record_every: 2,
            zones: false,
            integrator: Some(IntegratorKind::Rk4),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Elementary-function values one posture RK4 step of the law needs: four evaluations,
/// each with `atan2` (the bearing), `sqrt` (the distance), `sin` and `cos` of the heading
/// and `tanh` of both surfaces (the sines of theta and alpha follow from the geometry).
pub const CALLS_PER_STEP: u64 = 4 * 6;

/// Floor A, the conventional one: `n` steps' worth of the [`CALLS_PER_STEP`] values one
/// RK4 step needs, each through `libm`, on varying arguments, with nothing else. Returns
/// a checksum so the work cannot be optimized away.
pub fn transcendental_floor(n: u64) -> f64 {
    let mut acc = 0.0;
    for k in 0..n {
        // Arguments vary with k but not with the results, as in a step where the calls
        // of one evaluation are independent of each other.
        let x = 0.1 + (k % 1024) as f64 * 1e-3;
        for j in 0..4 {
            let y = x + j as f64 * 0.25;
            acc += libm::atan2(y, 1.0 - y) + libm::sqrt(1.0 + y) + libm::sin(y) + libm::cos(y);
            acc += libm::tanh(y - 0.3) + libm::tanh(y + 0.2);
        }
    }
    acc
}

/// Floor B, this crate's own: `n` steps' worth of the elementary functions the simulator
/// actually evaluates for the same values (see [`crate::math`]): per step four square
/// roots and four sets of sine-cosine, bearing and two `tanh` taken near an anchor, one
/// set in sixteen through `libm` instead (`EXACT_EVERY`), on varying arguments, with
/// nothing else. Returns a checksum.
pub fn elementary_floor(n: u64) -> f64 {
    use crate::numeric::math::{bearing_step, sqrt, SinCos, Tanh};
    let mut acc = 0.0;
    let from = glam::DVec2::new(0.6, 0.8);
    for k in 0..n {
        let x = 0.1 + (k % 1024) as f64 * 1e-3;
        let anchor = (SinCos { angle: x, sin: 0.3, cos: 0.9 }, Tanh { x, value: 0.2 }, Tanh { x: -x, value: -0.2 });
        for j in 0..4 {
            let y = x + j as f64 * 0.007;
            acc += sqrt(1.0 + y);
            if j == 0 && k % 16 == 0 {
                acc += libm::atan2(y, 1.0 - y) + libm::sin(y) + libm::cos(y);
                acc += libm::tanh(y - 0.3) + libm::tanh(y + 0.2);
            } else {
                let t = anchor.0.near(y);
                // A turn of a few milliradians, as between the stages of a step.
                let turn = 0.001 + j as f64 * 0.005 + (k % 1024) as f64 * 1e-5;
                let to = glam::DVec2::new(0.6 - 0.8 * turn, 0.8 + 0.6 * turn);
                acc += t.sin + t.cos + bearing_step(from, to, 1.0).unwrap_or(0.0);
                acc += anchor.1.near(y).value + anchor.2.near(-y).value;
            }
        }
    }
    acc
}

/// One workload of the harnesses that time native and wasm side by side.
#[derive(Clone, Copy, Debug)]
pub struct Workload {
    /// Its name for [`run`]: `pathmanifold bench --only` and the wasm harness's `benchRun`.
    pub id: &'static str,
    /// What both harnesses print for it.
    pub label: &'static str,
    /// How many runs a harness keeps the best of (fewer for the maps, which take seconds).
    pub repeat: u32,
}

/// Every workload, in the order the harnesses print them.
pub const WORKLOADS: [Workload; 11] = [
    Workload { id: "fig5", label: "fig5 dt=1ms", repeat: 5 },
    Workload { id: "fig5_page", label: "fig5 dt=10ms (page)", repeat: 5 },
    Workload { id: "fig5_bare", label: "fig5 dt=10ms unrecorded", repeat: 5 },
    Workload { id: "fig5_adaptive_page", label: "fig5 adaptive 1e-8 (page)", repeat: 5 },
    Workload { id: "fig5_adaptive_bare", label: "fig5 adaptive 1e-8 unrec.", repeat: 5 },
    Workload { id: "fig6_page", label: "fig6 dt=10ms (page)", repeat: 5 },
    Workload { id: "fig6_adaptive_page", label: "fig6 adaptive 1e-8 (page)", repeat: 5 },
    Workload { id: "sweep", label: "basin map 64x64 dt=10ms", repeat: 2 },
    Workload { id: "sweep_adaptive", label: "basin map 64x64 adaptive 1e-8", repeat: 2 },
    Workload { id: "floor", label: "floor A: 24 libm calls/step", repeat: 5 },
    Workload { id: "floor_b", label: "floor B: the step's own", repeat: 5 },
];

/// The steps' worth of elementary functions each floor evaluates.
pub const FLOOR_STEPS: u64 = 200_000;

/// Runs workload `id` of [`WORKLOADS`] once and returns its steps: integration steps (RK4
/// substeps) of a scenario, cells of a map, [`FLOOR_STEPS`] of a floor; `None` for an id
/// that is not one. The scenario is built inside, as a caller of the library would.
pub fn run(id: &str) -> Option<u64> {
    Some(match id {
        "fig5" => run_scenario(&fig5(0.001, 10)),
        "fig5_page" => run_scenario(&fig5(0.01, 2)),
        "fig5_bare" => run_scenario(&fig5(0.01, u32::MAX)),
        "fig5_adaptive_page" => run_scenario(&fig5_adaptive(1e-8, 2)),
        "fig5_adaptive_bare" => run_scenario(&fig5_adaptive(1e-8, u32::MAX)),
        "fig6_page" => run_scenario(&fig6(0.01, 2, None)),
        "fig6_adaptive_page" => run_scenario(&fig6(0.01, 2, Some(1e-8))),
        "sweep" => run_sweep(None) as u64,
        "sweep_adaptive" => run_sweep(Some(1e-8)) as u64,
        "floor" => {
            core::hint::black_box(transcendental_floor(FLOOR_STEPS));
            FLOOR_STEPS
        }
        "floor_b" => {
            core::hint::black_box(elementary_floor(FLOOR_STEPS));
            FLOOR_STEPS
        }
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_workload_runs_and_an_unknown_one_is_none() {
        for w in WORKLOADS.iter().filter(|w| !w.id.starts_with("sweep") && w.id != "fig5") {
            assert!(run(w.id).is_some_and(|steps| steps > 0), "{}", w.id);
        }
        assert_eq!(run("fig7"), None);
    }
}
