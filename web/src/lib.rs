//! WebAssembly bindings of `pathmanifold`: they convert JS values to and from core's
//! types and forward, and compute nothing core does not own.
//!
//! Exports are grouped by concern: [`simulate`] (running scenarios: result documents,
//! JSON and CSV, start resolution), [`geometry`] (drawing helpers), [`law`] (the law at
//! one state, for the law panel), [`maps`] (zones, intermediate goals, basin maps) and
//! [`stepper`] (a run stepped for animation). All conversions live in [`convert`]: every
//! export but `kimMinorLaw` (one state) takes the scenario document (`docs/scenario.md`)
//! as a plain JS object, and each throws a JS `Error` whose message is core's
//! `field: message` text, with `field` and `kind` properties. The TypeScript types are in
//! [`types`].

mod convert;
pub mod geometry;
pub mod jobs;
pub mod lab;
pub mod law;
pub mod maps;
pub mod playback;
pub mod simulate;
pub mod stepper;
mod types;

#[cfg(feature = "bench")]
pub mod bench;

pub use geometry::{manifold_circles, manifold_start, reference_motion, reference_path, series_info, Reference};
pub use law::kim_minor_law;
pub use maps::{plan_intermediate_goals, sweep_grid, zone_at, zone_grid_js as zone_grid};
pub use simulate::{resolve_starts, simulate, simulate_csv, simulate_json, validate, warnings};
pub use stepper::Simulation;
pub use {jobs::MapJob, lab::Lab, playback::Playback};

use wasm_bindgen::prelude::*;

/// Installs the panic hook (a panic would be a bug: no input reaches one).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
