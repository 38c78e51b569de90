//! The measured exponential convergence rate of a run's distance error.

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

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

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
}
