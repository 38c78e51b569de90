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
