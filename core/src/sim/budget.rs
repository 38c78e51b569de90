//! The work budget: a bound on the integration work of one request.
//!
//! A request (one scenario simulated, one row of a map, one zone check) may evaluate the
//! law at most [`Budget::limit`] times over all its runs. When it would take more, it stops
//! and says why instead of running on: no input can keep a page or a script busy for
//! minutes. The default, [`Budget::DEFAULT_LIMIT`], is about a second of work on a laptop
//! (an evaluation takes 30 to 100 ns).

use crate::error::{Error, ErrorKind};
use core::cell::Cell;

/// How much integration work a request may do, and how much it has done.
#[derive(Debug)]
pub struct Budget {
    limit: u64,
    used: Cell<u64>,
}

impl Budget {
    /// Law evaluations one request may take by default: about a second of work.
    pub const DEFAULT_LIMIT: u64 = 25_000_000;

    /// A budget of `limit` law evaluations.
    pub fn new(limit: u64) -> Budget {
        Budget { limit, used: Cell::new(0) }
    }

    /// No bound (for code that bounds its own work).
    pub fn unlimited() -> Budget {
        Budget::new(u64::MAX)
    }

    /// The bound (law evaluations).
    pub fn limit(&self) -> u64 {
        self.limit
    }

    /// Law evaluations spent so far.
    pub fn used(&self) -> u64 {
        self.used.get()
    }

    /// Spends `evaluations` more; the budget error once the total passes the limit.
    pub(crate) fn spend(&self, evaluations: u64) -> Result<(), Error> {
        let used = self.used.get().saturating_add(evaluations);
        self.used.set(used);
        if used > self.limit {
            return Err(self.exceeded());
        }
        Ok(())
    }

    /// True if `evaluations` more would pass the limit (a request checks its least work
    /// before it starts).
    pub(crate) fn cannot_afford(&self, evaluations: f64) -> bool {
        self.used.get() as f64 + evaluations > self.limit as f64
    }

    /// The error a request gets when its work would pass the limit.
    pub(crate) fn exceeded(&self) -> Error {
        Error {
            kind: ErrorKind::Budget,
            field: alloc::string::String::from("sim"),
            message: alloc::format!(
                "the request needs more than {} law evaluations (about a second of work) and was stopped: \
                 shorten sim.duration, run fewer starts, or relax sim.tolerance (sim.dt for rk4)",
                self.limit
            ),
        }
    }
}

impl Default for Budget {
    fn default() -> Self {
        Budget::new(Budget::DEFAULT_LIMIT)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spending_past_the_limit_is_a_budget_error_naming_sim() {
        let b = Budget::new(10);
        assert!(b.spend(6).is_ok());
        assert!(b.spend(4).is_ok());
        let e = b.spend(1).unwrap_err();
        assert_eq!((e.kind, e.field.as_str()), (ErrorKind::Budget, "sim"));
        assert!(e.message.contains("more than 10 law evaluations"), "{}", e.message);
        assert_eq!(b.used(), 11);
        assert!(Budget::unlimited().spend(u64::MAX).is_ok());
    }
}
