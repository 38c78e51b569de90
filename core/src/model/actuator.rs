//! Actuator models between the law's command and the robot's actual motion.

use super::Command;

/// How the commanded `(v, omega)` becomes the robot's actual motion.
///
/// The paper notes that the law's commands at `t = 0` rarely match the robot's actual
/// velocities and cascades the controller with actuator dynamics (Sec. VI, after Bacciotti
/// Thm. 19.2). `FirstOrder` is that cascade on a differential drive: each actual velocity
/// follows its command through a first-order lag. `Steering` is the cascade of a car-like
/// robot, whose actuated state is its speed and its steering (the path curvature): both
/// follow their commands through lags.
///
/// Each model has a two-number state (see [`Actuator::initial_state`]): `(v, omega)` for
/// `FirstOrder`, `(v, kappa)` for `Steering`, unused for `Ideal`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Actuator {
    /// The robot moves exactly as commanded (actual = commanded).
    Ideal,
    /// `v' = (v_cmd - v) / tau_v`, `omega' = (omega_cmd - omega) / tau_omega`.
    ///
    /// Equal time constants keep the ratio `omega / v` of the command's jump: the actual
    /// curvature then jumps with the command, lag or not.
    FirstOrder {
        /// Time constant of the speed loop (s), `> 0`.
        tau_v: f64,
        /// Time constant of the turn-rate loop (s), `> 0`.
        tau_omega: f64,
    },
    /// `v' = (v_cmd - v) / tau_v`, `kappa' = (kappa_cmd - kappa) / tau_kappa`, `omega = v kappa`,
    /// with `kappa_cmd = omega_cmd / v_cmd` the command's curvature (finite, see
    /// [`Command::kappa`]): the steering moves towards the commanded curvature at a finite
    /// rate, from `kappa0`.
    Steering {
        /// Time constant of the speed loop (s), `> 0`.
        tau_v: f64,
        /// Time constant of the steering (s), `> 0`.
        tau_kappa: f64,
        /// The steering's curvature at `t = 0` (1/m), finite.
        kappa0: f64,
    },
}

impl Actuator {
    /// The actuator's state at `t = 0` for a robot moving at `motion` (its actual `v`, `omega`).
    pub fn initial_state(&self, motion: Command) -> Command {
        match *self {
            Actuator::Steering { kappa0, .. } => Command { v: motion.v, omega: kappa0 },
            _ => motion,
        }
    }

    /// The motion the robot actually has, given its actuator state and the command.
    pub fn applied(&self, state: Command, command: Command) -> Command {
        match self {
            Actuator::Ideal => command,
            Actuator::FirstOrder { .. } => state,
            Actuator::Steering { .. } => Command { v: state.v, omega: state.v * state.omega },
        }
    }

    /// Rate (1/s) of the actuator's fastest mode: `1 / tau` of its shortest lag (0 for
    /// `Ideal`). The adaptive integrator adds it to the law's (see
    /// [`crate::Law::stiffness`]) to tell when an explicit step would be unstable: a lag much
    /// shorter than the step is stiff.
    pub fn stiffness(&self) -> f64 {
        match *self {
            Actuator::Ideal => 0.0,
            Actuator::FirstOrder { tau_v, tau_omega } => 1.0 / f64::min(tau_v, tau_omega),
            Actuator::Steering { tau_v, tau_kappa, .. } => 1.0 / f64::min(tau_v, tau_kappa),
        }
    }

    /// Time derivative of the actuator state: `(v', omega')` (m/s², rad/s²), or for
    /// `Steering` `(v', kappa')` (m/s², 1/(m s)).
    pub fn rate(&self, state: Command, command: Command) -> Command {
        match *self {
            Actuator::Ideal => Command::default(),
            Actuator::FirstOrder { tau_v, tau_omega } => {
                Command { v: (command.v - state.v) / tau_v, omega: (command.omega - state.omega) / tau_omega }
            }
            Actuator::Steering { tau_v, tau_kappa, .. } => {
                Command { v: (command.v - state.v) / tau_v, omega: (command.kappa() - state.omega) / tau_kappa }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steering_follows_the_commanded_curvature_with_its_lag() {
        let a = Actuator::Steering { tau_v: 0.2, tau_kappa: 0.5, kappa0: 0.0 };
        let state = a.initial_state(Command { v: 0.3, omega: 0.6 });
        assert_eq!(state, Command { v: 0.3, omega: 0.0 }, "the steering starts at kappa0, not at omega / v");
        let command = Command { v: 0.5, omega: 1.5 }; // kappa_cmd = 3
        assert_eq!(a.applied(state, command), Command { v: 0.3, omega: 0.0 });
        let r = a.rate(state, command);
        assert!((r.v - 1.0).abs() < 1e-15 && (r.omega - 6.0).abs() < 1e-15, "{r:?}");
    }

    #[test]
    fn equal_first_order_lags_keep_the_commands_curvature() {
        let a = Actuator::FirstOrder { tau_v: 0.1, tau_omega: 0.1 };
        let (state, command) = (Command::default(), Command { v: 0.5, omega: 1.59 });
        let r = a.rate(state, command);
        // One small step from rest: the actual curvature is the command's at once.
        let after = Command { v: 1e-3 * r.v, omega: 1e-3 * r.omega };
        assert!((after.kappa() - command.kappa()).abs() < 1e-12);
    }
}
