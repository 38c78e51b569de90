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
use super::series::{Sample, COLUMNS};
use crate::numeric::angle::wrap;

macro_rules! define_sample_ops {
    ($($name:ident: $unit:literal, $meaning:literal;)*) => {
        /// Every series interpolated linearly, `a + f (b - a)`.
        fn lerp(a: &Sample, b: &Sample, f: f64) -> Sample {
            Sample { $($name: a.$name + f * (b.$name - a.$name),)* }
        }

        /// A sample from its values in series order.
        fn from_values(values: [f64; COLUMNS]) -> Sample {
            let mut v = values.into_iter();
            // Fields are initialized in the order written, which is the series order.
            Sample { $($name: v.next().unwrap_or(0.0),)* }
        }
    };
}

crate::with_series!(define_sample_ops);

/// The wrapped angle a fraction `f` of the short way from `a` to `b` (rad, into `(-pi, pi]`).
fn lerp_angle(a: f64, b: f64, f: f64) -> f64 {
    wrap(a + f * wrap(b - a))
}

impl Samples {
    /// The recorded sample `k` (`k < len`).
    fn sample(&self, k: usize) -> Sample {
        let mut values = [0.0; COLUMNS];
        for (v, (_, column)) in values.iter_mut().zip(self.series()) {
            *v = column.get(k).copied().unwrap_or(0.0);
        }
        from_values(values)
    }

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
        let times = self.get("t")?;
        let last = times.len().checked_sub(1)?;
        // The first recorded instant later than t; times increase strictly.
        let hi = times.partition_point(|&s| s <= t);
        if hi == 0 {
            return Some(self.sample(0));
        }
        if hi > last {
            return Some(self.sample(last));
        }
        let lo = hi - 1;
        let (a, b) = (self.sample(lo), self.sample(hi));
        let f = (t - a.t) / (b.t - a.t);
        Some(Sample {
            heading: lerp_angle(a.heading, b.heading, f),
            ref_heading: lerp_angle(a.ref_heading, b.ref_heading, f),
            leg: a.leg,
            ..lerp(&a, &b, f)
        })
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

    #[test]
    fn a_recorded_instant_gives_its_sample_exactly() {
        let s = recorded(&[(0.0, 1.0, 0.1, 0.0), (0.5, 2.0, 0.2, 0.0), (1.0, 4.0, 0.4, 1.0)]);
        for k in 0..3 {
            let t = s.get("t").expect("t")[k];
            assert_eq!(s.at(t), Some(s.sample(k)), "sample {k}");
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
        assert_eq!(s.at(-3.0), Some(s.sample(0)));
        assert_eq!(s.at(f64::NAN), Some(s.sample(0)));
        assert_eq!(s.at(7.0), Some(s.sample(1)));
        assert_eq!(s.at(f64::INFINITY), Some(s.sample(1)));
        let one = recorded(&[(0.0, 5.0, 1.0, 0.0)]);
        assert_eq!(one.at(0.5).map(|m| m.x), Some(5.0));
        assert_eq!(Samples::default().at(0.0), None);
    }

    #[test]
    fn every_series_takes_part() {
        let mut s = Samples::default();
        let a = from_values(core::array::from_fn(|i| i as f64 * 0.01));
        let b = from_values(core::array::from_fn(|i| 1.0 + i as f64 * 0.01));
        s.push(&a);
        s.push(&b);
        let m = s.at(a.t + 0.5 * (b.t - a.t)).expect("a sample");
        let expected = lerp(&a, &b, 0.5);
        assert_eq!(m, Sample { heading: expected.heading, ref_heading: expected.ref_heading, leg: a.leg, ..expected });
        assert_eq!(m.values().iter().filter(|&&v| v == 0.0).count(), 0, "every series is set: {m:?}");
    }
}
