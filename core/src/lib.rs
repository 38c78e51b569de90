//! Kim & Minor's path-manifold kinematic controller for unicycle robots under velocity and
//! curvature limits: one time-invariant law for posture regulation, path following and
//! trajectory tracking.
//!
//! The crate follows the paper (Y. Kim and M. A. Minor, "Kinematic Motion Control of
//! Wheeled Mobile Robots Considering Curvature Constraints", ICRA 2008). Its layers read
//! from the bottom up, each using only the ones below it (`docs/architecture.md`):
//!
//! 1. numerics: angles kept continuous, the hot loop's elementary functions;
//! 2. geometry: [`Pose`], [`PolarError`] (eq. 2), [`PathManifold`] (eqs. 4, 6), [`Path`], [`Grid`];
//! 3. model: [`Limits`], [`Command`], [`Task`] (the moving reference of the three tasks),
//!    [`Actuator`], [`Zone`];
//! 4. laws: [`KimMinor`] (eqs. 7-8) with [`Gains::paper_rule`] (Sec. VI), and the classic
//!    laws it is compared with, behind [`ControllerConfig`];
//! 5. recording: [`Monitor`], [`Samples`] of the [`SERIES`], [`convergence_rate`], fingerprints;
//! 6. simulation: the validated [`Scene`], one robot's [`Simulation`] (RK4 or adaptive), the [`Run`];
//! 7. [`analysis`]: measured zones, intermediate goals, basin maps;
//! 8. the runner: [`run`] and [`run_starts`] (zones and intermediate goals; RK4 runs in lockstep);
//! 9. [`document`] (feature `serde`): the scenario and result documents.
//!
//! Units are SI (m, s, rad); headings follow REP-103 (counter-clockwise from +x). Every
//! elementary function goes through `libm` or through short series using only `+ - * /` and
//! `sqrt`, so native, wasm and microcontroller builds compute bit-identical trajectories.
//! `no_std` with `alloc`: `--no-default-features` leaves out `std` (the hardware square
//! root, same bits) and `serde` (the documents).
//!
//! ```
//! use pathmanifold::{Pose, Scene, Simulation};
//! // The paper's worst case (Fig. 5): 2 m in front of the goal, facing away from it.
//! let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0)).unwrap();
//! let run = Simulation::new(&scene, Pose::new(2.0, 0.0, 0.0)).unwrap().run();
//! assert!(run.summary.converged && run.summary.final_e < 1e-3);
//! assert!(run.summary.max_v <= 0.5);
//! ```
#![no_std]
#![cfg_attr(docsrs, feature(doc_auto_cfg))]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod error;
mod geometry;
mod law;
mod model;
mod numeric;
mod record;
mod runner;
mod sim;

pub mod analysis;
#[cfg(feature = "bench")]
#[doc(hidden)]
pub mod bench;
#[cfg(feature = "serde")]
pub mod document;

pub use error::{Error, ErrorKind};
pub use geometry::{Circle, Grid, Path, PathError, PathManifold, PathPoint, PolarError, Pose, Segment};
/// glam, whose `DVec2` this crate's positions are (re-exported so versions match).
pub use glam;
pub use law::ControlLoop;
pub use law::{Aicardi, Astolfi, ControllerConfig, Gains, Kanayama, KimMinor, Law, LawOutput, ParkKuipers};
pub use model::{Actuator, Command, Limits, RefMotion, Task, Zone};
pub use numeric::angle::{unwrap, wrap};
pub use record::{convergence_rate, Monitor, Sample, Samples, Series, Violations, SERIES};
pub use runner::{prepare, run, run_starts, run_starts_within, RunOptions};
pub use sim::{Budget, Integrator, Leg, Run, RunSummary, Scene, SceneBuilder, SimConfig, Simulation};

/// The README's Rust examples, compiled and run as doctests.
#[cfg(all(doctest, feature = "serde"))]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;
