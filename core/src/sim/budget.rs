//! The work budget: a bound on the integration work of one request.
//!
//! A request (one scenario simulated, one row of a map, one zone check) may evaluate the
//! law at most [`Budget::limit`] times over all its runs. When it would take more, it stops
//! and says why instead of running on: no input can keep a page or a script busy for
//! minutes. The default, [`Budget::DEFAULT_LIMIT`], is about a second of work on a laptop
//! (an evaluation takes 30 to 100 ns).
//!
//! An evaluation's cost varies (a stiff run's implicit steps cost more than an explicit
//! step's), and so does the machine's speed. Where the caller has a clock and promises an
//! answer within a time, [`Budget::with_deadline`] bounds the work by that too: the page
//! gives each part of its work 0.8 s. Core has no clock of its own (`no_std`); the caller
//! passes one, which is read every [`Budget::CLOCK_EVERY`] evaluations. A deadline decides
//! only whether a request is stopped, never what a finished run computed.

use crate::error::{Error, ErrorKind};
use crate::numeric::decimal::Plain;
use core::cell::Cell;

/// How much integration work a request may do, and how much it has done.
#[derive(Debug)]
pub struct Budget {
    limit: u64,
    used: Cell<u64>,
    deadline: Option<Deadline>,
}

/// A clock (ms, any origin), the reading past which the request stops, and the span (ms)
/// it was given.
#[derive(Clone, Copy, Debug)]
struct Deadline {
    now: fn() -> f64,
    at: f64,
    ms: f64,
}

impl Budget {
    /// Law evaluations one request may take by default: about a second of work.
    pub const DEFAULT_LIMIT: u64 = 25_000_000;

    /// Law evaluations between two readings of a deadline's clock.
    pub const CLOCK_EVERY: u64 = 4096;

    /// A budget of `limit` law evaluations.
    pub fn new(limit: u64) -> Budget {
        Budget { limit, used: Cell::new(0), deadline: None }
    }

    /// The same budget, which also stops the request once `now()` (a clock in ms) has
    /// passed `ms` beyond its reading now. A `ms` that is not finite and positive sets no
    /// deadline.
    pub fn with_deadline(self, now: fn() -> f64, ms: f64) -> Budget {
        let deadline = (ms.is_finite() && ms > 0.0).then(|| Deadline { now, at: now() + ms, ms });
        Budget { deadline, ..self }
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
        let before = self.used.get();
        let used = before.saturating_add(evaluations);
        self.used.set(used);
        if used > self.limit {
            return Err(self.exceeded());
        }
        if let Some(d) = &self.deadline {
            if before / Self::CLOCK_EVERY != used / Self::CLOCK_EVERY && (d.now)() > d.at {
                return Err(stopped(alloc::format!("{} s of work", Plain(d.ms / 1000.0))));
            }
        }
        Ok(())
    }

    /// Refuses a request, before it starts, whose least work (see
    /// [`Scene::least_evaluations`](crate::Scene::least_evaluations)) would pass the limit:
    /// the budget error, with nothing spent. A request of several parts (compared
    /// controllers, a map's cells) passes the sum of all of them, so that the first part
    /// does not use the budget up before the second is refused.
    pub fn afford(&self, evaluations: f64) -> Result<(), Error> {
        if self.used.get() as f64 + evaluations > self.limit as f64 {
            return Err(self.exceeded());
        }
        Ok(())
    }

    /// The error a request gets when its work would pass the limit.
    pub(crate) fn exceeded(&self) -> Error {
        if self.limit == Self::DEFAULT_LIMIT {
            stopped(alloc::format!("{} law evaluations (about a second of work)", self.limit))
        } else {
            stopped(alloc::format!("{} law evaluations (its work budget)", self.limit))
        }
    }
}

/// The budget's error: the request needed more than `what` and was stopped.
fn stopped(what: alloc::string::String) -> Error {
    Error {
        kind: ErrorKind::Budget,
        field: alloc::string::String::from("sim"),
        message: alloc::format!(
            "the request needs more than {what} and was stopped: \
             shorten sim.duration, run fewer starts, or relax sim.tolerance (sim.dt for rk4)"
        ),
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

    /// A clock that advances 100 ms at every reading.
    fn ticking() -> f64 {
        use core::sync::atomic::{AtomicU32, Ordering};
        static READINGS: AtomicU32 = AtomicU32::new(0);
        f64::from(READINGS.fetch_add(1, Ordering::Relaxed)) * 100.0
    }

    #[test]
    fn a_deadline_stops_the_work_at_the_first_reading_past_it() {
        // Read at creation (t), then every CLOCK_EVERY evaluations: t + 100, t + 200, ...
        let b = Budget::new(u64::MAX).with_deadline(ticking, 250.0);
        let every = Budget::CLOCK_EVERY;
        // Within one stretch the clock is not read.
        assert!(b.spend(every - 1).is_ok());
        assert!(b.spend(1).is_ok()); // t + 100
        assert!(b.spend(every).is_ok()); // t + 200
        let e = b.spend(every).unwrap_err(); // t + 300 > t + 250
        assert_eq!((e.kind, e.field.as_str()), (ErrorKind::Budget, "sim"));
        assert!(e.message.contains("more than 0.25 s of work"), "{}", e.message);
    }

    #[test]
    fn a_deadline_that_is_not_a_positive_time_sets_none() {
        for ms in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let b = Budget::new(u64::MAX).with_deadline(ticking, ms);
            assert!(b.spend(100 * Budget::CLOCK_EVERY).is_ok(), "{ms}");
        }
    }
}
