//! Layer 10, the documents: the scenario document the CLI, the wasm API and the page share
//! (serde types, compiled into validated scenes) and the result document (JSON and CSV).
//! Behind the `serde` feature (on by default); the contract is `docs/scenario.md`.
//!
//! ```
//! use pathmanifold::document::{simulate, Scenario};
//! let doc = Scenario::from_json(r#"{
//!     "task": { "type": "trajectory", "path": { "type": "arc", "curvature": 1.0 }, "speed": 0.1 },
//!     "starts": [ { "e": 0.5, "theta": 0.2618, "alpha": 0 } ],
//!     "sim": { "duration": 40 }
//! }"#).unwrap();
//! let run = &simulate(&doc).unwrap()[0];
//! assert!(run.summary.converged);
//! // A bad value is named by its path in the document.
//! let err = Scenario::from_json(r#"{ "starts": [ { "x": 1, "y": 0, "heading": "north" } ] }"#).unwrap_err();
//! assert_eq!(err.field, "starts[0].heading");
//! ```

mod compile;
mod name;
mod number;
mod result;
mod scenario;
mod simulate;
mod tree;

pub use compile::{Compiled, Warning, WarningKind, MAX_CONTROLLERS, MAX_ROBOTS, MAX_TOTAL_SAMPLES};
pub use result::{csv, Group, ResultDoc};
pub use scenario::{
    ActuatorDoc, ActuatorKind, ControllerDoc, ControllerKind, IntegratorKind, LimitsDoc, PathDoc, PathKind, PoseDoc,
    Scenario, SimDoc, StartDoc, TaskDoc, TaskKind,
};
pub use simulate::{run_groups, simulate, simulate_groups};
pub use tree::{Tree, TreeDeserializer, TreeError};
