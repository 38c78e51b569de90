//! Angle helpers: wrapping, unwrapping against a previous value, and the math every module shares.

use core::f64::consts::{PI, TAU};

/// Wraps an angle (rad) into `(-pi, pi]`.
///
/// `-pi` maps to `+pi`, so the ray in front of a goal (the robot facing away from it)
/// is `theta = +pi` and belongs to Circle I, as in the paper's Fig. 5 worst case.
/// A non-finite input is returned unchanged (callers validate first).
pub fn wrap(angle: f64) -> f64 {
    if !angle.is_finite() || (angle > -PI && angle <= PI) {
        return angle;
    }
    // Within one turn of the range one exact subtraction does (Sterbenz: |angle| lies
    // within [TAU / 2, 2 TAU]), and gives remainder's bits without its cost.
    if angle > PI && angle < 9.0 {
        return angle - TAU;
    }
    if angle <= -PI && angle > -9.0 {
        return angle + TAU;
    }
    let mut a = libm::remainder(angle, TAU); // in [-pi, pi]
    if a <= -PI {
        a += TAU;
    }
    a
}

/// Returns the angle equal to `angle` modulo `2 pi` that is closest to `previous` (rad).
///
/// This keeps a polar angle continuous along a run (docs/scenario.md, *The paper's traps*:
/// continuous angles): wrapping at every step would make `theta = +-pi` a spurious attractor.
pub fn unwrap(angle: f64, previous: f64) -> f64 {
    let d = angle - previous;
    // `wrap` is the identity on (-pi, pi]: skip its `remainder` in the common case.
    if d > -PI && d <= PI {
        previous + d
    } else {
        previous + wrap(d)
    }
}

/// `sin(x) / x`, with its limit 1 at `x = 0` (accurate near 0 through a series).
pub fn sinc(x: f64) -> f64 {
    if libm::fabs(x) < 1e-4 {
        let x2 = x * x;
        1.0 - x2 / 6.0 + x2 * x2 / 120.0
    } else {
        libm::sin(x) / x
    }
}

/// Curvature `omega / v` (1/m), finite everywhere.
///
/// When `|v| < 1e-9` m/s the ratio is undefined: it returns 0 if `|omega| < 1e-12`
/// rad/s (standing still) and `+-KAPPA_CAP` otherwise (turning on the spot).
pub fn curvature(v: f64, omega: f64) -> f64 {
    if libm::fabs(v) >= 1e-9 {
        let k = omega / v;
        crate::numeric::math::clamp(k, -KAPPA_CAP, KAPPA_CAP)
    } else if libm::fabs(omega) < 1e-12 {
        0.0
    } else {
        libm::copysign(KAPPA_CAP, omega)
    }
}

/// The largest curvature magnitude (1/m) ever reported: a robot turning on the spot.
pub const KAPPA_CAP: f64 = 1e9;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_maps_minus_pi_to_plus_pi() {
        assert_eq!(wrap(-PI), PI);
        assert_eq!(wrap(PI), PI);
        assert!((wrap(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap(-0.5) + 0.5).abs() < 1e-15);
    }

    #[test]
    fn wrap_by_one_turn_gives_the_bits_of_remainder() {
        // The remainder-based definition, against the one-subtraction fast path.
        let slow = |a: f64| {
            let mut r = libm::remainder(a, TAU);
            if r <= -PI {
                r += TAU;
            }
            r
        };
        let edges = [PI, -PI, 9.0, -9.0, 3.0 * PI, -3.0 * PI, 1.5 * TAU, -1.5 * TAU];
        for edge in edges {
            let mut a = edge;
            for _ in 0..64 {
                a = f64::from_bits(a.to_bits() + 1);
                assert_eq!(wrap(a).to_bits(), slow(a).to_bits(), "{a:e}");
                assert_eq!(wrap(-a).to_bits(), slow(-a).to_bits(), "{:e}", -a);
            }
        }
        for i in -40_000..40_000 {
            let a = f64::from(i) * 2.7e-4 + 1e-7;
            if !(a > -PI && a <= PI) {
                assert_eq!(wrap(a).to_bits(), slow(a).to_bits(), "{a:e}");
            }
        }
    }

    #[test]
    fn unwrap_stays_near_previous() {
        let prev = 3.1;
        let raw = -3.1; // just past pi
        let u = unwrap(raw, prev);
        assert!((u - (TAU - 3.1)).abs() < 1e-12);
    }

    #[test]
    fn curvature_is_finite_at_standstill() {
        assert_eq!(curvature(0.0, 0.0), 0.0);
        assert_eq!(curvature(0.0, 1.0), KAPPA_CAP);
        assert_eq!(curvature(0.5, 1.5), 3.0);
    }
}
