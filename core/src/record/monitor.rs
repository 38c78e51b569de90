//! The constraint monitor: every step's commanded and actual motion against the limits.

use crate::model::{Command, Limits};
use crate::numeric::math::max;

/// Relative slack before a sample counts as over a limit (guards against round-off).
pub const LIMIT_SLACK: f64 = 1e-9;

/// Counts of integration steps whose command exceeded a limit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Violations {
    /// Steps with `|v_cmd| > v_max`.
    pub v: u64,
    /// Steps with `|kappa_cmd| > kappa_max`.
    pub kappa: u64,
}

/// Watches every integration step's commanded and actual motion against the limits.
#[derive(Clone, Debug, PartialEq)]
pub struct Monitor {
    limits: Limits,
    /// Peak |v| commanded (m/s).
    pub max_v: f64,
    /// Peak |kappa| commanded (1/m).
    pub max_abs_kappa: f64,
    /// Peak |v| actually driven (m/s).
    pub max_v_actual: f64,
    /// Peak |kappa| actually driven (1/m).
    pub max_abs_kappa_actual: f64,
    /// Steps over the limits (commanded).
    pub violations: Violations,
}

impl Monitor {
    /// A monitor for `limits` with nothing observed yet.
    pub fn new(limits: Limits) -> Self {
        Monitor {
            limits,
            max_v: 0.0,
            max_abs_kappa: 0.0,
            max_v_actual: 0.0,
            max_abs_kappa_actual: 0.0,
            violations: Violations::default(),
        }
    }

    /// Raises the peak commanded |kappa| to that of `command`, seen between steps (a crest
    /// located inside a step: the violation counts count steps, and the ideal actuator's
    /// actual curvature is the same).
    #[inline]
    pub fn observe_crest(&mut self, command: Command) {
        self.max_abs_kappa = max(self.max_abs_kappa, libm::fabs(command.kappa()));
    }

    /// Records one step's commanded and actual motion.
    #[inline]
    pub fn observe(&mut self, command: Command, actual: Command) {
        let (v, k) = (libm::fabs(command.v), libm::fabs(command.kappa()));
        self.max_v = max(self.max_v, v);
        self.max_abs_kappa = max(self.max_abs_kappa, k);
        self.max_v_actual = max(self.max_v_actual, libm::fabs(actual.v));
        // With an ideal actuator the robot does what it is told: one curvature, not two.
        let ka = if actual == command { k } else { libm::fabs(actual.kappa()) };
        self.max_abs_kappa_actual = max(self.max_abs_kappa_actual, ka);
        if v > self.limits.v_max * (1.0 + LIMIT_SLACK) {
            self.violations.v += 1;
        }
        if k > self.limits.kappa_max * (1.0 + LIMIT_SLACK) {
            self.violations.kappa += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monitor_counts_only_steps_over_the_limit() {
        let mut m = Monitor::new(Limits::PAPER);
        m.observe(Command { v: 0.5, omega: 1.5 }, Command { v: 0.5, omega: 1.5 });
        m.observe(Command { v: 0.6, omega: 0.0 }, Command::default());
        m.observe(Command { v: 0.1, omega: 0.4 }, Command::default());
        assert_eq!(m.violations, Violations { v: 1, kappa: 1 });
        assert_eq!(m.max_v, 0.6);
        assert!((m.max_abs_kappa - 4.0).abs() < 1e-12);
    }
}
