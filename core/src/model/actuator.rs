//! Actuator models between the law's command and the robot's actual motion.

use super::Command;

/// How the commanded `(v, omega)` becomes the robot's actual motion.
///
/// The paper notes that the law's commands at `t = 0` rarely match the robot's
/// actual velocities and cascades the controller with actuator dynamics (Sec. VI,
/// after Bacciotti Thm. 19.2). `FirstOrder` is that cascade: each actual velocity
/// follows its command through a first-order lag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Actuator {
    /// The robot moves exactly as commanded (actual = commanded).
    Ideal,
    /// `v' = (v_cmd - v) / tau_v`, `omega' = (omega_cmd - omega) / tau_omega`.
    FirstOrder {
        /// Time constant of the speed loop (s), `> 0`.
        tau_v: f64,
        /// Time constant of the turn-rate loop (s), `> 0`.
        tau_omega: f64,
    },
}

impl Actuator {
    /// The motion the robot actually has, given its actuator state and the command.
    pub fn applied(&self, actual: Command, command: Command) -> Command {
        match self {
            Actuator::Ideal => command,
            Actuator::FirstOrder { .. } => actual,
        }
    }

    /// Time derivative of the actuator state `(v', omega')` (m/s², rad/s²).
    pub fn rate(&self, actual: Command, command: Command) -> Command {
        match *self {
            Actuator::Ideal => Command::default(),
            Actuator::FirstOrder { tau_v, tau_omega } => {
                Command { v: (command.v - actual.v) / tau_v, omega: (command.omega - actual.omega) / tau_omega }
            }
        }
    }
}
