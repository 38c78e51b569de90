//! Layer 5, recording: what a run leaves behind. The constraint [`Monitor`], the recorded
//! [`Samples`] of the series of [`SERIES`], the measured [`convergence_rate`] and the
//! trajectory fingerprint ([`Samples::fingerprint`]).
//!
//! It sits below the simulator (which feeds it every step) and knows nothing of it.

mod fingerprint;
mod interpolate;
mod monitor;
mod rate;
mod recording;
mod samples;
mod series;

pub use monitor::{Monitor, Violations, LIMIT_SLACK};
pub use rate::convergence_rate;
pub(crate) use recording::Recording;
pub use samples::Samples;
pub use series::{Sample, Series, SERIES};
