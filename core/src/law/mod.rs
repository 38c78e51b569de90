//! Layer 4, the laws: Kim–Minor's path-manifold law and the classic laws it is compared
//! with, one file each, behind one [`ControllerConfig`] (what a scene runs) and one
//! [`Law`] (a leg's instance of it, ready to evaluate).
//!
//! Every law maps a polar error (and the reference's motion) to a `(v, omega)` command
//! and nothing else: no state, no allocation, so each can run in a robot's control loop.

mod aicardi;
mod astolfi;
mod control_loop;
mod controller;
mod kanayama;
mod kim_minor;
mod park_kuipers;

pub use aicardi::Aicardi;
pub use astolfi::Astolfi;
pub use control_loop::ControlLoop;
pub use controller::{ControllerConfig, Law};
pub use kanayama::Kanayama;
pub use kim_minor::{Gains, KimMinor, LawOutput, PolarTrig};
pub use park_kuipers::ParkKuipers;
