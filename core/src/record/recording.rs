//! The samples of a run in progress: appended one instant at a time, laid out by series
//! once, when the run ends.
//!
//! A run records its instants in order and reads none of them back, and how many there
//! will be is known only roughly (a run that converges early stops long before its
//! duration). [`Samples`] keeps one column per series, so a push writes across every
//! column and growing moves them all. A [`Recording`] instead appends whole rows: room
//! reserved ahead is only claimed, never written, until a sample fills it, and growing is
//! one move of what is there. [`Recording::into_samples`] then writes each value once into
//! the column-major buffer of exactly the recorded length.
//!
//! In the page's Fig. 5 preset (eight runs, 15 027 samples of 19 series) recording this way
//! instead of into columns grown as they went took the simulation from 12.6 ms to 7 ms in
//! the wasm build: the zeroing and copying, not the law, had been most of it.

use super::samples::Samples;
use super::series::{Sample, COLUMNS};
use alloc::vec::Vec;

/// Samples recorded so far, one row (in [`crate::SERIES`] order) per instant.
#[derive(Clone, Debug, Default)]
pub(crate) struct Recording {
    rows: Vec<[f64; COLUMNS]>,
}

impl Recording {
    /// Claims room for `additional` more samples (nothing is written into it).
    pub(crate) fn reserve(&mut self, additional: usize) {
        self.rows.reserve(additional);
    }

    /// Appends one sample.
    #[inline]
    pub(crate) fn push(&mut self, s: &Sample) {
        self.rows.push(s.values());
    }

    /// True if nothing was recorded.
    pub(crate) fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The last recorded time (s), if any.
    pub(crate) fn last_time(&self) -> Option<f64> {
        self.rows.last().map(|row| row[0])
    }

    /// The samples laid out by series, packed ([`Samples::as_flat`] is `Some`).
    pub(crate) fn into_samples(self) -> Samples {
        let len = self.rows.len();
        let mut data = Vec::with_capacity(len * COLUMNS);
        for column in 0..COLUMNS {
            data.extend(self.rows.iter().map(|row| row[column]));
        }
        Samples::packed(data, len)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(k: usize) -> Sample {
        let k = k as f64;
        Sample { t: 0.02 * k, x: k, kappa_cmd: -k, leg: 1.0, ..Sample::default() }
    }

    #[test]
    fn a_recording_gives_the_samples_pushed_one_by_one() {
        for n in [0, 1, 2, 63, 64, 65, 1000] {
            let (mut recording, mut pushed) = (Recording::default(), Samples::default());
            recording.reserve(n / 2);
            for k in 0..n {
                recording.push(&sample(k));
                pushed.push(&sample(k));
            }
            assert_eq!(recording.last_time(), pushed.last_time(), "n {n}");
            let samples = recording.into_samples();
            assert_eq!(samples, pushed, "n {n}");
            assert_eq!(samples.fingerprint(), pushed.fingerprint(), "n {n}");
            assert_eq!(samples.as_flat().map(<[f64]>::len), Some(COLUMNS * n));
        }
    }

    #[test]
    fn an_empty_recording_has_no_last_time() {
        let recording = Recording::default();
        assert!(recording.is_empty());
        assert_eq!(recording.last_time(), None);
        assert!(recording.into_samples().is_empty());
    }
}
