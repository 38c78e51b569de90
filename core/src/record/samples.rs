//! The recorded samples of a run: one column-major buffer, one column per series.

use super::series::{Sample, COLUMNS, SERIES};
use alloc::vec::Vec;

/// Recorded series, stored column-wise in one buffer: series `i` of [`SERIES`] holds
/// `data[i * stride..][..len]`, so a push writes one value per series and bumps one length.
#[derive(Clone, Debug, Default)]
pub struct Samples {
    data: Vec<f64>,
    stride: usize,
    len: usize,
}

impl Samples {
    /// Samples already laid out as [`Samples::as_flat`] gives them: `len` values of each
    /// series back to back (`data.len() == COLUMNS * len`).
    pub(crate) fn packed(data: Vec<f64>, len: usize) -> Samples {
        debug_assert_eq!(data.len(), COLUMNS * len);
        Samples { data, stride: len, len }
    }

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
        SERIES.iter().map(|s| s.name).zip(self.columns().chain(core::iter::repeat(&[][..])))
    }

    /// One series by name, if it exists.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        let i = SERIES.iter().position(|s| s.name == name)?;
        Some(self.data.get(i * self.stride..)?.get(..self.len).unwrap_or(&[]))
    }

    /// The last recorded time (s), if any.
    pub fn last_time(&self) -> Option<f64> {
        self.len.checked_sub(1).map(|i| self.data[i])
    }

    /// Every `k`-th sample (the first, the `k`-th, ...) and the last, packed (for drawing a
    /// long recording: a page needs no more samples than it has pixels). `k <= 1` keeps
    /// every sample. The values are the recorded ones, bit for bit; only samples between
    /// them are left out.
    pub fn every(&self, k: usize) -> Samples {
        let k = k.max(1);
        let keep: Vec<usize> =
            (0..self.len).step_by(k).chain((self.len > 0 && (self.len - 1) % k != 0).then(|| self.len - 1)).collect();
        let mut data = Vec::with_capacity(COLUMNS * keep.len());
        for column in self.columns() {
            data.extend(keep.iter().map(|&i| column[i]));
        }
        Samples::packed(data, keep.len())
    }
}

impl PartialEq for Samples {
    /// Same samples, whatever room each has reserved.
    fn eq(&self, other: &Samples) -> bool {
        self.len == other.len && self.series().zip(other.series()).all(|((_, a), (_, b))| a == b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn every_kth_sample_keeps_the_first_and_the_last_bit_for_bit() {
        for (n, k, kept) in [(0, 3, 0), (1, 3, 1), (7, 3, 3), (9, 4, 3), (10, 3, 4), (5, 1, 5), (5, 0, 5), (5, 9, 2)] {
            let s = recorded(n);
            let thin = s.every(k);
            assert_eq!(thin.len(), kept, "n {n}, k {k}");
            assert!(thin.as_flat().is_some(), "packed");
            let (t, x) = (s.get("t").unwrap(), s.get("x").unwrap());
            let (tt, tx) = (thin.get("t").unwrap(), thin.get("x").unwrap());
            for (j, (&a, &b)) in tt.iter().zip(tx).enumerate() {
                let i = if j + 1 == kept && n > 0 { n - 1 } else { j * k.max(1) };
                assert_eq!((a.to_bits(), b.to_bits()), (t[i].to_bits(), x[i].to_bits()), "n {n}, k {k}, sample {j}");
            }
            if n > 0 {
                assert_eq!(tt.last(), t.last(), "the last sample is kept");
            }
        }
        assert_eq!(recorded(20).every(1), recorded(20), "k = 1 keeps every sample");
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
            for name in SERIES.map(|s| s.name) {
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
