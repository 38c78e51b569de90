//! A run's state between its recorded samples, for animation and drawing: linear
//! interpolation in time.
//!
//! The recorded instants are every `record_every`-th step plus the first and the last
//! state, so a display clock rarely falls on one. [`Samples::at`] interpolates each series
//! linearly between the two samples around `t`, with three exceptions: the wrapped angles
//! `heading` and `ref_heading` turn the short way round (and stay wrapped into `(-pi, pi]`),
//! `leg` (an index) keeps the earlier sample's value, and `t` outside the recording is
//! clamped to its first or last sample. `theta` and `alpha` are continuous already
//! (docs/scenario.md, *The paper's traps*), so they interpolate like any other value.

use super::samples::Samples;
use super::series::{Sample, COLUMNS, SERIES};
use crate::numeric::angle::wrap;

macro_rules! define_from_values {
    ($($name:ident: $unit:literal, $meaning:literal;)*) => {
        /// A sample from its values in series order.
        fn from_values(values: [f64; COLUMNS]) -> Sample {
            let mut v = values.into_iter();
            // Fields are initialized in the order written, which is the series order.
            Sample { $($name: v.next().unwrap_or(0.0),)* }
        }
    };
}

crate::with_series!(define_from_values);

/// The wrapped angle a fraction `f` of the short way from `a` to `b` (rad, into `(-pi, pi]`).
fn lerp_angle(a: f64, b: f64, f: f64) -> f64 {
    wrap(a + f * wrap(b - a))
}

/// The state at time `t` of the recorded `columns` (each series' name and values, in
/// [`crate::SERIES`] order, all of one length): see [`Samples::at`].
fn state_at<'a>(mut columns: impl Iterator<Item = (&'static str, &'a [f64])>, t: f64) -> Option<Sample> {
    let (_, times) = columns.next()?;
    let last = times.len().checked_sub(1)?;
    // The first recorded instant later than t (times increase strictly), and the two
    // samples to interpolate between; outside the recording both are the end sample.
    let (lo, hi, f) = match times.partition_point(|&s| s <= t) {
        0 => (0, 0, 0.0),
        hi if hi > last => (last, last, 0.0),
        hi => (hi - 1, hi, (t - times[hi - 1]) / (times[hi] - times[hi - 1])),
    };
    let mut values = [0.0; COLUMNS];
    values[0] = times[lo] + f * (times[hi] - times[lo]);
    for (v, (name, column)) in values.iter_mut().skip(1).zip(columns) {
        let (a, b) = (column.get(lo).copied()?, column.get(hi).copied()?);
        *v = match name {
            "heading" | "ref_heading" => lerp_angle(a, b, f),
            "leg" => a,
            // a + 0 (b - a) is a exactly: a recorded instant gives its sample.
            _ => a + f * (b - a),
        };
    }
    Some(from_values(values))
}

impl Samples {
    /// The state at time `t` (s): linear interpolation between the recorded samples
    /// around `t`, `heading` and `ref_heading` along the short way round, `leg` from the
    /// earlier sample; clamped to the first sample before the recording (or for a `t`
    /// that is NaN) and to the last after it. `None` if nothing was recorded.
    ///
    /// ```
    /// use pathmanifold::{Pose, Scene, Simulation};
    /// let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0)).unwrap();
    /// let run = Simulation::new(&scene, Pose::new(-2.0, 0.0, 0.0)).unwrap().run();
    /// let s = run.samples.at(1.234).unwrap();
    /// assert!((s.t - 1.234).abs() < 1e-12 && s.x > -2.0 && s.x < 0.0);
    /// ```
    pub fn at(&self, t: f64) -> Option<Sample> {
        state_at(self.series(), t)
    }

    /// [`Samples::at`] for samples handed over as one buffer laid out as
    /// [`Samples::as_flat`] gives them: every series back to back in [`crate::SERIES`]
    /// order, `flat.len() / SERIES.len()` values each (a run's samples sent whole, as the
    /// wasm binding and the page do). `None` if the buffer holds no whole sample.
    pub fn at_flat(flat: &[f64], t: f64) -> Option<Sample> {
        let n = flat.len() / COLUMNS;
        if n == 0 {
            return None;
        }
        state_at(SERIES.iter().map(|s| s.name).zip(flat.chunks_exact(n)), t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    fn recorded(rows: &[(f64, f64, f64, f64)]) -> Samples {
        let mut s = Samples::default();
        for &(t, x, heading, leg) in rows {
            s.push(&Sample { t, x, heading, ref_heading: -heading, theta: 4.0 * x, leg, ..Sample::default() });
        }
        s
    }

    #[test]
    fn interpolates_linearly_between_samples() {
        let s = recorded(&[(0.0, 1.0, 0.0, 0.0), (0.5, 2.0, 0.2, 0.0), (1.0, 4.0, 0.4, 1.0)]);
        let m = s.at(0.75).expect("a sample");
        assert!((m.t - 0.75).abs() < 1e-15);
        assert!((m.x - 3.0).abs() < 1e-15);
        assert!((m.heading - 0.3).abs() < 1e-15);
        assert!((m.ref_heading + 0.3).abs() < 1e-15);
        assert!((m.theta - 12.0).abs() < 1e-12, "continuous angles interpolate as values");
        assert_eq!(m.leg, 0.0, "the leg is the earlier sample's");
    }

    /// Recorded sample `k`, read column by column.
    fn sample(s: &Samples, k: usize) -> Sample {
        from_values(core::array::from_fn(|i| s.series().nth(i).map_or(0.0, |(_, c)| c[k])))
    }

    #[test]
    fn a_recorded_instant_gives_its_sample_exactly() {
        let s = recorded(&[(0.0, 1.0, 0.1, 0.0), (0.5, 2.0, 0.2, 0.0), (1.0, 4.0, 0.4, 1.0)]);
        for k in 0..3 {
            let t = s.get("t").expect("t")[k];
            assert_eq!(s.at(t), Some(sample(&s, k)), "sample {k}");
        }
        assert_eq!(s.at(1.0).map(|m| m.leg), Some(1.0));
    }

    #[test]
    fn wrapped_angles_turn_the_short_way() {
        // From just below +pi to just above -pi: 0.2 rad across the cut, not 2 pi - 0.2 back.
        let s = recorded(&[(0.0, 0.0, PI - 0.1, 0.0), (1.0, 0.0, -PI + 0.1, 0.0)]);
        let m = s.at(0.25).expect("a sample");
        assert!((m.heading - (PI - 0.05)).abs() < 1e-12, "{}", m.heading);
        let mid = s.at(0.5).expect("a sample");
        assert!((mid.heading.abs() - PI).abs() < 1e-12 && mid.heading > -PI, "{}", mid.heading);
        let m = s.at(0.75).expect("a sample");
        assert!((m.heading - (-PI + 0.05)).abs() < 1e-12, "wrapped into (-pi, pi]: {}", m.heading);
        assert!((m.ref_heading - (PI - 0.05)).abs() < 1e-12, "{}", m.ref_heading);
    }

    #[test]
    fn times_outside_the_recording_are_clamped() {
        let s = recorded(&[(0.0, 1.0, 0.0, 0.0), (1.0, 4.0, 0.4, 1.0)]);
        assert_eq!(s.at(-3.0), Some(sample(&s, 0)));
        assert_eq!(s.at(f64::NAN), Some(sample(&s, 0)));
        assert_eq!(s.at(7.0), Some(sample(&s, 1)));
        assert_eq!(s.at(f64::INFINITY), Some(sample(&s, 1)));
        let one = recorded(&[(0.0, 5.0, 1.0, 0.0)]);
        assert_eq!(one.at(0.5).map(|m| m.x), Some(5.0));
        assert_eq!(Samples::default().at(0.0), None);
    }

    #[test]
    fn a_flat_buffer_interpolates_as_its_samples() {
        let mut s = recorded(&[(0.0, 1.0, PI - 0.1, 0.0), (0.5, 2.0, -PI + 0.1, 0.0), (1.0, 4.0, 0.4, 1.0)]);
        s.shrink_to_fit();
        let flat = s.as_flat().expect("flat");
        for t in [-1.0, 0.0, 0.1, 0.25, 0.5, 0.6, 0.99, 1.0, 3.0, f64::NAN] {
            assert_eq!(Samples::at_flat(flat, t), s.at(t), "t {t}");
        }
        assert_eq!(Samples::at_flat(&flat[..COLUMNS - 1], 0.0), None, "less than one sample");
        assert_eq!(Samples::at_flat(&[], 0.0), None);
    }

    #[test]
    fn every_series_takes_part() {
        let mut s = Samples::default();
        let a = from_values(core::array::from_fn(|i| i as f64 * 0.01));
        let b = from_values(core::array::from_fn(|i| 1.0 + i as f64 * 0.01));
        s.push(&a);
        s.push(&b);
        let m = s.at(a.t + 0.5 * (b.t - a.t)).expect("a sample");
        for (k, (v, (name, _))) in m.values().iter().zip(s.series()).enumerate() {
            let want = if name == "leg" { a.values()[k] } else { 0.5 + k as f64 * 0.01 };
            assert!((v - want).abs() < 1e-12, "{name}: {v} != {want}");
        }
    }
}
