//! Kim & Minor's path-manifold kinematic controller for unicycle robots under velocity and
//! curvature limits: one time-invariant law for posture regulation, path following and
//! trajectory tracking.
//!
//! The crate follows the paper (Y. Kim and M. A. Minor, "Kinematic Motion Control of
//! Wheeled Mobile Robots Considering Curvature Constraints", ICRA 2008):
//!
//! * [`PolarError`]: error coordinates `(e, theta, alpha)` (eq. 2), kept continuous along
//!   a run so that the ray in front of the goal is not a false attractor;
//! * [`PathManifold`]: the circles `e = sqrt(2) r eta`, `alpha = -theta` (eq. 4) and the
//!   sliding surfaces `z1`, `z2` (eq. 6);
//! * [`KimMinor`]: the law (7)-(8) and [`Gains::paper_rule`] (Sec. VI);
//! * [`Task`] and [`Path`]: the moving reference of the three tasks;
//! * [`Simulation`]: fixed-step RK4 with stop rule, legs, [`Actuator`] cascade, [`Monitor`];
//! * [`zone`]: the allowable-initial-condition zones (Sec. V-B), measured, and
//!   [`plan`]: intermediate goals;
//! * [`Scenario`]: the JSON scenario document shared by the CLI, the wasm API and the page.
//!
//! * [`run_starts`]: many starts at once, two at a time in lockstep with interleaved stages,
//!   each exactly as alone; [`math`]: the hot loop's elementary functions.
//!
//! Units are SI (m, s, rad); headings follow REP-103 (counter-clockwise from +x). Every
//! elementary function goes through `libm` or through short series using only `+ - * /` and
//! `sqrt`, so native and wasm builds compute bit-identical trajectories. `no_std` with
//! `alloc` without the default `std` feature (which only brings the hardware square root).
//!
//! ```
//! use pathmanifold::{Pose, Scene, Simulation};
//! // The paper's worst case (Fig. 5): 2 m in front of the goal, facing away from it.
//! let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0));
//! let run = Simulation::new(&scene, Pose::new(2.0, 0.0, 0.0)).unwrap().run();
//! assert!(run.summary.converged && run.summary.final_e < 1e-3);
//! assert!(run.summary.max_v <= 0.5);
//! ```
//!
//! **Zones.** Zone 3 is geometric: `z1(0) <= 0`, inside a manifold circle. Zones 1 and 2
//! are measured: a position is Zone 1 when runs from 16 evenly spaced initial headings
//! all keep the peak commanded |kappa| within `kappa_max (1 + 0.1)`. The 10% tolerance
//! absorbs the jump of the ideal-actuator command at `t = 0` (the paper's own Fig. 5
//! start `theta(0) = pi/2` commands 3.18 1/m > 3 there), which the paper handles with
//! the actuator cascade rather than in the zone estimate.
#![no_std]
#![cfg_attr(docsrs, feature(doc_auto_cfg))]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod actuator;
mod angle;
mod baselines;
mod batch;
pub mod bench;
mod control;
mod controller;
mod error;
mod manifold;
pub mod math;
mod metrics;
mod path;
pub mod plan;
mod polar;
mod pose;
mod result;
mod scenario;
mod sim;
pub mod sweep;
mod task;
pub mod zone;

pub use actuator::Actuator;
pub use angle::{curvature, sinc, unwrap, wrap, KAPPA_CAP};
pub use baselines::{Aicardi, Astolfi, Kanayama, ParkKuipers};
pub use batch::run_starts;
pub use control::{Command, Gains, KimMinor, LawOutput, Limits, PolarTrig, RefMotion};
pub use controller::{ControllerConfig, Law};
pub use error::Error;
pub use glam::DVec2;
pub use manifold::{Circle, PathManifold};
pub use metrics::{convergence_rate, Monitor, Sample, Samples, Violations, LIMIT_SLACK, SERIES};
pub use path::{Path, PathError, PathPoint, Segment};
pub use polar::{PolarError, E_GUARD};
pub use pose::Pose;
pub use result::{csv, ResultDoc};
pub use scenario::{
    check_scene, simulate, simulate_groups, ActuatorDoc, ActuatorKind, Compiled, ControllerDoc, ControllerKind, Group,
    LimitsDoc, PathDoc, PathKind, PoseDoc, Scenario, SimDoc, StartDoc, TaskDoc, TaskKind, MAX_CONTROLLERS,
    MAX_DURATION, MAX_ROBOTS, MAX_TOTAL_SAMPLES,
};
pub use sim::{
    run, Leg, Run, RunSummary, Scene, SimConfig, Simulation, DT_RANGE, GUARD_FRACTION, MAX_SAMPLES, MAX_STEPS,
    MAX_SUBSTEPS, VIA_FRACTION,
};
pub use task::{RefState, Task};
pub use zone::{Zone, ZoneCheck};

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;
