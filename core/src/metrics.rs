//! Constraint monitor, recorded sample series, and the measured convergence rate.

use crate::control::{Command, Limits};
use crate::math::max;
use alloc::vec::Vec;

/// Relative slack before a sample counts as over a limit (guards against round-off).
pub const LIMIT_SLACK: f64 = 1e-9;

/// Counts of integration steps whose command exceeded a limit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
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

/// Names of the recorded series, in the order [`Samples::series`] yields them.
pub const SERIES: [&str; 19] = [
    "t",
    "x",
    "y",
    "heading",
    "e",
    "theta",
    "alpha",
    "z1",
    "z2",
    "v",
    "omega",
    "kappa",
    "v_cmd",
    "omega_cmd",
    "kappa_cmd",
    "ref_x",
    "ref_y",
    "ref_heading",
    "leg",
];

/// One recorded instant of a run. Angles `theta`, `alpha` are continuous; `heading`
/// and `ref_heading` are wrapped into `(-pi, pi]`. `v`, `omega`, `kappa` are what the
/// robot actually does; the `_cmd` values are the law's command.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// Robot x (m).
    pub x: f64,
    /// Robot y (m).
    pub y: f64,
    /// Robot heading (rad).
    pub heading: f64,
    /// Distance error (m).
    pub e: f64,
    /// Polar bearing theta (rad).
    pub theta: f64,
    /// Polar bearing alpha (rad).
    pub alpha: f64,
    /// Surface z1 (m).
    pub z1: f64,
    /// Surface z2 (rad).
    pub z2: f64,
    /// Actual speed (m/s).
    pub v: f64,
    /// Actual turn rate (rad/s).
    pub omega: f64,
    /// Actual curvature (1/m).
    pub kappa: f64,
    /// Commanded speed (m/s).
    pub v_cmd: f64,
    /// Commanded turn rate (rad/s).
    pub omega_cmd: f64,
    /// Commanded curvature (1/m).
    pub kappa_cmd: f64,
    /// Reference x (m).
    pub ref_x: f64,
    /// Reference y (m).
    pub ref_y: f64,
    /// Reference heading (rad).
    pub ref_heading: f64,
    /// Index of the leg (0 unless intermediate goals were planned).
    pub leg: f64,
}

impl Sample {
    fn values(&self) -> [f64; 19] {
        [
            self.t,
            self.x,
            self.y,
            self.heading,
            self.e,
            self.theta,
            self.alpha,
            self.z1,
            self.z2,
            self.v,
            self.omega,
            self.kappa,
            self.v_cmd,
            self.omega_cmd,
            self.kappa_cmd,
            self.ref_x,
            self.ref_y,
            self.ref_heading,
            self.leg,
        ]
    }
}

/// Recorded series, stored column-wise in one buffer: series `i` of [`SERIES`] holds
/// `data[i * stride..][..len]`, so a push writes 19 values and bumps one length.
#[derive(Clone, Debug, Default)]
pub struct Samples {
    data: Vec<f64>,
    stride: usize,
    len: usize,
}

const COLUMNS: usize = 19;

impl Samples {
    /// Reserves room for `additional` more samples in every series.
    pub fn reserve(&mut self, additional: usize) {
        let need = self.len.saturating_add(additional);
        if need <= self.stride {
            return;
        }
        let mut data = alloc::vec![0.0; need.saturating_mul(COLUMNS)];
        for (new, old) in data.chunks_exact_mut(need).zip(self.columns()) {
            new[..old.len()].copy_from_slice(old);
        }
        self.data = data;
        self.stride = need;
    }

    /// Moves the series together (no room left between them) and frees the spare room;
    /// afterwards [`Samples::as_flat`] is `Some`. A finished [`crate::Run`]'s samples are.
    pub fn shrink_to_fit(&mut self) {
        let len = self.len;
        if self.stride != len {
            for i in 1..COLUMNS {
                self.data.copy_within(i * self.stride..i * self.stride + len, i * len);
            }
            self.stride = len;
        }
        self.data.truncate(COLUMNS * len);
        self.data.shrink_to_fit();
    }

    /// Every series back to back in [`SERIES`] order, [`Samples::len`] values each, when
    /// they are stored that way (after [`Samples::shrink_to_fit`]); `None` otherwise.
    pub fn as_flat(&self) -> Option<&[f64]> {
        (self.stride == self.len).then_some(&self.data[..COLUMNS * self.len])
    }

    /// Appends one sample.
    #[inline]
    pub fn push(&mut self, s: &Sample) {
        if self.len == self.stride {
            self.reserve(self.len.max(64));
        }
        let (len, stride) = (self.len, self.stride);
        for (i, v) in s.values().into_iter().enumerate() {
            self.data[i * stride + len] = v;
        }
        self.len += 1;
    }

    /// Number of recorded samples.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True if nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn columns(&self) -> impl Iterator<Item = &[f64]> + '_ {
        // `max(1)`: an empty buffer has stride 0, and chunks must not be empty.
        self.data.chunks_exact(self.stride.max(1)).map(|col| &col[..self.len])
    }

    /// The series by name, in [`SERIES`] order.
    pub fn series(&self) -> impl Iterator<Item = (&'static str, &[f64])> + '_ {
        SERIES.iter().copied().zip(self.columns().chain(core::iter::repeat(&[][..])))
    }

    /// One series by name, if it exists.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        let i = SERIES.iter().position(|n| *n == name)?;
        Some(self.data.get(i * self.stride..)?.get(..self.len).unwrap_or(&[]))
    }

    /// The last recorded time (s), if any.
    pub fn last_time(&self) -> Option<f64> {
        self.len.checked_sub(1).map(|i| self.data[i])
    }
}

impl PartialEq for Samples {
    /// Same samples, whatever room each has reserved.
    fn eq(&self, other: &Samples) -> bool {
        self.len == other.len && self.series().zip(other.series()).all(|((_, a), (_, b))| a == b)
    }
}

/// Exponential convergence rate of `e` (1/s): minus the least-squares slope of `ln e`
/// against `t` over the final quarter (in time) of the run up to the first sample with
/// `e < floor` (m), or of the whole run if `e` never gets there.
///
/// `floor` keeps out the stretch where `e` has settled at the singularity guard.
/// Returns `None` with fewer than 3 usable samples or a degenerate time span.
pub fn convergence_rate(t: &[f64], e: &[f64], floor: f64) -> Option<f64> {
    let t0 = *t.first()?;
    let end = e.iter().position(|&ei| ei < floor).unwrap_or(e.len() - 1);
    let t1 = t[end];
    let (t, e) = (&t[..=end], &e[..=end]);
    let from = t1 - 0.25 * (t1 - t0);
    let (mut n, mut st, mut sy, mut stt, mut sty) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&ti, &ei) in t.iter().zip(e) {
        if ti >= from && ei > 1e-12 {
            let y = libm::log(ei);
            n += 1.0;
            st += ti;
            sy += y;
            stt += ti * ti;
            sty += ti * y;
        }
    }
    let den = n * stt - st * st;
    if n < 3.0 || den <= 0.0 {
        return None;
    }
    let rate = -(n * sty - st * sy) / den;
    rate.is_finite().then_some(rate)
}

impl Samples {
    /// A 64-bit hash of every recorded value's bits, series by series: value `k` of the
    /// sequence goes to lane `k % 4`, each lane an FxHash chain (the step
    /// `h = (rotl(h, 5) ^ bits) * 0x517cc1b727220a95`; four independent chains for
    /// speed), and the lanes are folded by the same step at the end.
    ///
    /// Two builds that compute bit-identical trajectories (native and wasm, say) give
    /// the same fingerprint. Each step is a bijection of its lane for a fixed value, so a
    /// difference in any bit of any single sample always changes it.
    pub fn fingerprint(&self) -> u64 {
        const K: u64 = 0x517c_c1b7_2722_0a95;
        let step = |h: u64, bits: u64| (h.rotate_left(5) ^ bits).wrapping_mul(K);
        let mut lanes = [0xcbf2_9ce4_8422_2325_u64, 1, 2, 3];
        let mut k = 0usize;
        let mut add = |values: &[f64]| {
            let mut quads = values.chunks_exact(4);
            if k % 4 == 0 {
                for q in &mut quads {
                    for (lane, v) in lanes.iter_mut().zip(q) {
                        *lane = step(*lane, v.to_bits());
                    }
                }
                k += 4 * (values.len() / 4);
            }
            let rest = if k % 4 == 0 { quads.remainder() } else { values };
            for v in rest {
                lanes[k % 4] = step(lanes[k % 4], v.to_bits());
                k += 1;
            }
        };
        match self.as_flat() {
            Some(flat) => add(flat),
            None => self.series().for_each(|(_, values)| add(values)),
        }
        lanes.iter().fold(k as u64, |h, &lane| step(h, lane))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rate_of_exact_exponential_is_recovered() {
        let t: Vec<f64> = (0..400).map(|i| i as f64 * 0.1).collect();
        let e: Vec<f64> = t.iter().map(|t| 0.5 * libm::exp(-0.3 * t)).collect();
        let r = convergence_rate(&t, &e, 0.0).expect("enough samples");
        assert!((r - 0.3).abs() < 1e-9, "{r}");
    }

    #[test]
    fn rate_needs_three_samples() {
        assert_eq!(convergence_rate(&[0.0, 1.0], &[1.0, 0.5], 0.0), None);
        assert_eq!(convergence_rate(&[], &[], 0.0), None);
    }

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

    fn recorded(n: usize) -> Samples {
        let mut s = Samples::default();
        s.reserve(n + 13); // leave room between the series
        for i in 0..n {
            let k = i as f64;
            s.push(&Sample { t: 0.01 * k, x: k.sin(), e: 1.0 / (1.0 + k), leg: (i / 5) as f64, ..Sample::default() });
        }
        s
    }

    /// The definition, one value at a time.
    fn reference_fingerprint(s: &Samples) -> u64 {
        let step = |h: u64, bits: u64| (h.rotate_left(5) ^ bits).wrapping_mul(0x517c_c1b7_2722_0a95);
        let mut lanes = [0xcbf2_9ce4_8422_2325_u64, 1, 2, 3];
        let values: Vec<f64> = s.series().flat_map(|(_, v)| v.iter().copied()).collect();
        for (k, v) in values.iter().enumerate() {
            lanes[k % 4] = step(lanes[k % 4], v.to_bits());
        }
        lanes.iter().fold(values.len() as u64, |h, &lane| step(h, lane))
    }

    #[test]
    fn shrinking_keeps_every_series_and_the_fingerprint() {
        for n in [0, 1, 3, 4, 7, 64, 65, 130] {
            let spaced = recorded(n);
            assert!(spaced.as_flat().is_none(), "n {n}");
            let mut packed = spaced.clone();
            packed.shrink_to_fit();
            assert_eq!(packed.as_flat().map(<[f64]>::len), Some(19 * n));
            assert_eq!(packed, spaced);
            for name in SERIES {
                assert_eq!(packed.get(name), spaced.get(name), "{name}");
                assert_eq!(packed.get(name).map(<[f64]>::len), Some(n));
            }
            assert_eq!(packed.last_time(), spaced.last_time());
            assert_eq!(spaced.fingerprint(), reference_fingerprint(&spaced), "n {n}");
            assert_eq!(packed.fingerprint(), spaced.fingerprint(), "n {n}");
            // Growing again after shrinking keeps what was there.
            packed.push(&Sample { t: 99.0, ..Sample::default() });
            assert_eq!(packed.len(), n + 1);
            assert_eq!(packed.get("t").and_then(|t| t.last()), Some(&99.0));
            assert_eq!(packed.get("e").map(|e| &e[..n]), spaced.get("e"));
        }
    }

    #[test]
    fn fingerprint_changes_with_any_single_bit() {
        let s = recorded(10);
        let base = s.fingerprint();
        for name in ["t", "x", "e", "leg", "ref_heading"] {
            for i in [0, 9] {
                let mut changed = Samples::default();
                for j in 0..10 {
                    let mut sample = Sample::default();
                    let (t, x, e) = (s.get("t").unwrap()[j], s.get("x").unwrap()[j], s.get("e").unwrap()[j]);
                    sample.t = t;
                    sample.x = x;
                    sample.e = e;
                    sample.leg = s.get("leg").unwrap()[j];
                    if j == i {
                        let field = match name {
                            "t" => &mut sample.t,
                            "x" => &mut sample.x,
                            "e" => &mut sample.e,
                            "leg" => &mut sample.leg,
                            _ => &mut sample.ref_heading,
                        };
                        *field = f64::from_bits(field.to_bits() ^ 1);
                    }
                    changed.push(&sample);
                }
                assert_ne!(changed.fingerprint(), base, "{name}[{i}]");
            }
        }
    }
}
