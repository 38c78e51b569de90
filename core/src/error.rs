//! The one error type: what is wrong, and with which field of the input.

use alloc::string::{String, ToString};
use core::fmt;

/// What kind of error it is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ErrorKind {
    /// Bad input: the field named is at fault. Every error a user can cause is this kind.
    #[default]
    Input,
    /// The request needs more work than its budget allows (see [`crate::Budget`]); the field
    /// names the settings that set the work (`sim`).
    Budget,
    /// A bug in this crate: an invariant did not hold. Never caused by input; please
    /// report it. Debug builds (and the tests) panic instead of returning it.
    Internal,
}

/// An error naming the field at fault with a JSON-style path (`starts[2].heading`).
///
/// Displays as `path: message`, the one-line form the CLI prints and the page shows
/// (an internal error as `internal error: message`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// What kind of error it is.
    pub kind: ErrorKind,
    /// Path of the offending field, e.g. `sim.dt` or `task.path.points[3]`; empty when
    /// the whole input is at fault.
    pub field: String,
    /// What is wrong with it, in the user's words.
    pub message: String,
}

impl Error {
    /// An input error about `field`.
    // Out of line: the errors' call sites then do not each carry the two strings' copies.
    #[cold]
    #[inline(never)]
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Error { kind: ErrorKind::Input, field: field.into(), message: message.into() }
    }

    /// An internal error: a broken invariant of this crate. Panics in debug builds, so
    /// the tests catch it; release builds return it (a panic must never reach a user).
    #[track_caller]
    pub(crate) fn internal(message: &str) -> Self {
        debug_assert!(false, "internal error: {message}");
        Error { kind: ErrorKind::Internal, field: String::new(), message: message.to_string() }
    }

    /// The same error with `prefix` put before its field path (`starts[1]` + `heading`).
    pub fn within(mut self, prefix: &str) -> Self {
        self.field = if self.field.is_empty() {
            prefix.to_string()
        } else if self.field.starts_with('[') {
            alloc::format!("{prefix}{}", self.field)
        } else {
            alloc::format!("{prefix}.{}", self.field)
        };
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.kind, self.field.is_empty()) {
            (ErrorKind::Internal, _) => write!(f, "internal error: {}", self.message),
            (_, true) => f.write_str(&self.message),
            (_, false) => write!(f, "{}: {}", self.field, self.message),
        }
    }
}

impl core::error::Error for Error {}

/// A number as a message shows it: plainly in the usual range, in scientific notation
/// beyond it (`1e300`, not three hundred digits; `1e-9`, not nine zeros).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// A number to six significant digits, trailing zeros dropped (`0.333333` for 1/3, `1.5`),
/// as the lab's fields show it: for a bound that a value written to six digits must be told
/// apart from. From 1e5 on every integer digit is written (123457, not 1.23457e5), up to
/// 1e9; beyond the plain range as [`Shown`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct SixDigits(pub f64);

impl fmt::Display for SixDigits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || !(1e-4..1e9).contains(&v.abs()) {
            return Shown(v).fmt(f);
        }
        let decimals = (5.0 - libm::floor(libm::log10(libm::fabs(v)))).clamp(0.0, 9.0) as usize;
        let text = alloc::format!("{v:.decimals$}");
        let text = if text.contains('.') { text.trim_end_matches('0').trim_end_matches('.') } else { &text };
        f.write_str(text)
    }
}

#[cfg(test)]
mod tests {
    use super::{Shown, SixDigits};
    use alloc::format;

    #[test]
    fn six_digits_are_what_a_field_shows() {
        assert_eq!(format!("{}", SixDigits(1.0 / 3.0)), "0.333333");
        assert_eq!(format!("{}", SixDigits(1.0 / 7.0)), "0.142857");
        assert_eq!(format!("{}", SixDigits(1.5)), "1.5");
        assert_eq!(format!("{}", SixDigits(2.0)), "2");
        assert_eq!(format!("{}", SixDigits(1234.56789)), "1234.57");
        assert_eq!(format!("{}", SixDigits(1e-9)), "1e-9");
    }

    #[test]
    fn shown_numbers_are_short_at_any_size() {
        assert_eq!(format!("{}", Shown(1e300)), "1e300");
        assert_eq!(format!("{}", Shown(-3601.0)), "-3601");
        assert_eq!(format!("{}", Shown(0.05)), "0.05");
        assert_eq!(format!("{}", Shown(1e-9)), "1e-9");
        assert_eq!(format!("{}", Shown(0.0)), "0");
    }
}
