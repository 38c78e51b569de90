//! A run's trajectory fingerprint: a 64-bit hash of every recorded value's bits.
//!
//! Determinism is a contract of this crate: the same scene and start give the same bits
//! natively, in wasm and on a microcontroller. The fingerprint is how that is tested: two
//! builds that compute bit-identical samples give the same value, and one flipped bit in
//! any sample changes it.

use super::Samples;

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
