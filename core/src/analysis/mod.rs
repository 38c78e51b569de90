//! Layer 7, analysis: what many runs of the simulator tell about a scene. The measured
//! zones of allowable start positions ([`classify`], [`zone_grid`]), the intermediate goals
//! a start needs ([`intermediate_goals`], [`detour`]) and basin maps ([`sweep`]).
//!
//! Everything here uses the simulator; nothing below uses this layer.

mod plan;
mod sweep;
mod zone;

pub use plan::{detour, intermediate_goals, VIA_DISTANCES};
pub use sweep::{sweep, sweep_each, Cell, Resolution, MAX_CELLS};
pub use zone::{classify, direct_run_ok, zone_grid, ZoneCheck};
