//! Layer 6, one-run simulation: the validated [`Scene`], one robot's [`Simulation`] (the
//! robot, the reference parameter and the actuator state integrated by fixed-step RK4 or
//! error-controlled steps, see [`Integrator`], with legs, stop rule and capture), the
//! finished [`Run`], and runs stepped two at a time in lockstep.
//!
//! **Determinism** is a contract of this layer: a run is a pure function of its scene and
//! start, computed with `+ - * /`, `sqrt` and `libm` only, so native, wasm and
//! microcontroller builds give the same bits (the fingerprint tests), and a run stepped
//! in a lockstep pair gives exactly what it gives alone (`core/tests/lockstep.rs`).

mod budget;
mod integrator;
mod lockstep;
mod run;
mod scene;
mod simulation;

pub use budget::Budget;
pub use integrator::Integrator;
pub(crate) use lockstep::run_all;
pub use run::{Leg, Run, RunSummary};
pub(crate) use scene::MAX_COORDINATE;
pub use scene::{Scene, SceneBuilder, SimConfig};
pub use simulation::Simulation;
