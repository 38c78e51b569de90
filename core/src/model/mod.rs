//! Layer 3, the model: the robot's limits, its `(v, omega)` commands, the three tasks as
//! one moving reference, the actuator between command and motion, and the zones of
//! allowable start positions.

mod actuator;
mod limits;
mod motion;
mod task;
mod zone;

pub use actuator::Actuator;
pub use limits::Limits;
pub use motion::{Command, RefMotion};
pub use task::{RefState, Task};
pub use zone::Zone;
