//! Elementary functions for the hot loop: hardware `sqrt`, and sines, bearings and `tanh` near a known value.
//!
//! An RK4 step evaluates the law four times at states within one step of each other.
//! The simulator takes the first evaluation of one (sub)step in sixteen through `libm`; every
//! other evaluation starts from a nearby one's values (its step's first, or the previous
//! step's first) and needs only the functions of the small differences, which short
//! Taylor series give to full precision (each evaluated in Estrin's scheme, for a short
//! dependency chain):
//!
//! * `sin(a + d)`, `cos(a + d)` from `sin a`, `cos a` by the addition formulas, with
//!   `sin d`, `cos d` to degree 7 and 8 for `|d| <= 1/32` (truncation below 3e-18);
//! * `tanh(a + d) = (tanh a + tanh d) / (1 + tanh a tanh d)`, with `tanh d` to degree 9
//!   for `|d| <= 1/32` (relative truncation below 1e-17);
//! * a bearing's change from the cross product of the two unit directions, its sine,
//!   with `asin` to degree 9 for a sine up to 1/32 (relative truncation below 3e-17).
//!
//! Outside those ranges each falls back to `libm`. Only `+ - * /` and `sqrt` are used
//! beyond `libm`, all correctly rounded in IEEE 754, so native and wasm builds still
//! compute the same bits. The results agree with `libm`'s to a couple of units in the
//! last place (unit tests below), far inside RK4's own truncation error.

use glam::DVec2;

/// Square root, correctly rounded: the hardware instruction where `std` is linked
/// (`libm`'s is a software routine on wasm32), `libm` otherwise. Same bits either way.
#[inline(always)]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// Length of `v`, `sqrt(x^2 + y^2)` as glam's `length` computes it (no overflow guard).
#[inline(always)]
pub fn norm(v: DVec2) -> f64 {
    sqrt(v.x * v.x + v.y * v.y)
}

/// The larger of `a` and `b`, or the one that is not NaN: `f64::max`'s contract, by plain
/// comparisons (wasm32 lowers `f64::max` to a call to `fmax`), with the same bits on every
/// target (of two equal zeros, `a`).
#[inline(always)]
pub fn max(a: f64, b: f64) -> f64 {
    if a >= b || b.is_nan() {
        a
    } else {
        b
    }
}

/// The smaller of `a` and `b`, or the one that is not NaN: `f64::min`'s contract, as [`max`].
#[inline(always)]
pub fn min(a: f64, b: f64) -> f64 {
    if a <= b || b.is_nan() {
        a
    } else {
        b
    }
}

/// `x` within `[lo, hi]`: `f64::clamp`'s result, bit for bit, without its panic when `lo >
/// hi` (every caller's bounds are checked or constant). That check's message writes the
/// bounds with `{:?}`, which alone kept core's float formatting in the wasm package (see
/// [`crate::numeric::decimal`]).
#[inline(always)]
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    let x = if x < lo { lo } else { x };
    if x > hi {
        hi
    } else {
        x
    }
}

/// Largest increment (rad) [`SinCos::near`] takes through its series.
pub const SIN_COS_STEP: f64 = 1.0 / 32.0;
/// Largest increment [`Tanh::near`] takes through its series.
pub const TANH_STEP: f64 = 1.0 / 32.0;
/// Largest sine of a bearing change [`bearing_step`] takes through its series.
pub const BEARING_STEP: f64 = 1.0 / 32.0;

/// An angle (rad) with its sine and cosine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SinCos {
    /// The angle (rad).
    pub angle: f64,
    /// `sin(angle)`.
    pub sin: f64,
    /// `cos(angle)`.
    pub cos: f64,
}

/// From this size on (rad) [`SinCos::of`] reduces an angle by whole turns itself: about
/// 2^20 times pi / 2, where `libm`'s reduction turns from its quick form to its exact one.
pub const HUGE_ANGLE: f64 = 1.6e6;

impl SinCos {
    /// Through `libm` (`sincos`: one range reduction, the bits of `sin` and `cos`).
    ///
    /// Beyond [`HUGE_ANGLE`] (a robot that has spun a quarter of a million turns, its
    /// heading's last bit already a tenth of a microradian) the angle is first reduced by
    /// whole turns in plain arithmetic, as inexact there as the heading itself, instead of
    /// `libm`'s exact reduction, which costs a microsecond a call at such sizes and made a
    /// run spinning at `v_max = 1e9` take 7 s of the work budget's "about a second".
    #[inline(always)]
    pub fn of(angle: f64) -> SinCos {
        let reduced = if libm::fabs(angle) < HUGE_ANGLE {
            angle
        } else {
            angle - core::f64::consts::TAU * libm::round(angle / core::f64::consts::TAU)
        };
        let (sin, cos) = libm::sincos(reduced);
        SinCos { angle, sin, cos }
    }

    /// The sine and cosine of `angle`, from this nearby angle's when within [`SIN_COS_STEP`].
    #[inline(always)]
    pub fn near(&self, angle: f64) -> SinCos {
        let d = angle - self.angle;
        let within = d.abs() <= SIN_COS_STEP; // false for NaN too
        if !within {
            return SinCos::of(angle);
        }
        let u = d * d;
        let u2 = u * u;
        let sd = d + d * u * ((-1.0 / 6.0 + u * (1.0 / 120.0)) + u2 * (-1.0 / 5040.0));
        let cd = 1.0 + u * ((-0.5 + u * (1.0 / 24.0)) + u2 * (-1.0 / 720.0 + u * (1.0 / 40_320.0)));
        SinCos { angle, sin: self.sin * cd + self.cos * sd, cos: self.cos * cd - self.sin * sd }
    }
}

/// A value with its hyperbolic tangent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tanh {
    /// The argument.
    pub x: f64,
    /// `tanh(x)`.
    pub value: f64,
}

impl Tanh {
    /// Through `libm`.
    #[inline(always)]
    pub fn of(x: f64) -> Tanh {
        Tanh { x, value: libm::tanh(x) }
    }

    /// `tanh(x)`, from this nearby value's when within [`TANH_STEP`].
    #[inline(always)]
    pub fn near(&self, x: f64) -> Tanh {
        let d = x - self.x;
        let within = d.abs() <= TANH_STEP; // false for NaN too
        if !within {
            return Tanh::of(x);
        }
        let u = d * d;
        let u2 = u * u;
        let td = d + d * u * ((-1.0 / 3.0 + u * (2.0 / 15.0)) + u2 * (-17.0 / 315.0 + u * (62.0 / 2835.0)));
        Tanh { x, value: (self.value + td) / (1.0 + self.value * td) }
    }
}

/// The angle (rad) from unit direction `from` to the direction of `to`, given
/// `inv_len = 1 / |to|`, when that turn is under 90 degrees with a sine of at most
/// [`BEARING_STEP`] (about 1.8 degrees); `None` otherwise. A few ulp of deviation of
/// `from` or `inv_len` from exact scale the result alike.
#[inline(always)]
pub fn bearing_step(from: DVec2, to: DVec2, inv_len: f64) -> Option<f64> {
    let x = (from.x * to.y - from.y * to.x) * inv_len;
    let dot = from.x * to.x + from.y * to.y;
    let within = dot > 0.0 && x.abs() <= BEARING_STEP; // false for NaN too
    if !within {
        return None;
    }
    let u = x * x;
    let u2 = u * u;
    Some(x + x * u * ((1.0 / 6.0 + u * (3.0 / 40.0)) + u2 * (5.0 / 112.0 + u * (35.0 / 1152.0))))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of `want` (at least the ulp of 1e-300).
    fn ulps(got: f64, want: f64) -> f64 {
        let ulp = f64::max(libm::fabs(want), 1e-300) * f64::EPSILON;
        libm::fabs(got - want) / ulp
    }

    #[test]
    fn an_angle_below_huge_has_libms_bits_and_a_huge_one_is_off_by_its_own_precision() {
        for x in [0.0, -1.0, 3.0, 1e3, -1e5, 1.5e6] {
            assert_eq!((SinCos::of(x).sin, SinCos::of(x).cos), libm::sincos(x), "{x}");
        }
        for x in [1.6e6, -2e7, 1e9, 3.3e12, -1e15] {
            let (s, c) = libm::sincos(x);
            let got = SinCos::of(x);
            // The reduction's error: a few ulp of the angle.
            let bound = 4.0 * libm::fabs(x) * f64::EPSILON;
            assert!(
                libm::fabs(got.sin - s) <= bound && libm::fabs(got.cos - c) <= bound,
                "{x}: {got:?} against {s} {c}"
            );
            assert_eq!(got.angle, x);
        }
        for x in [1e18, -1e300, f64::MAX] {
            let got = SinCos::of(x);
            assert!(libm::fabs(got.sin * got.sin + got.cos * got.cos - 1.0) < 1e-15, "{x}: {got:?}");
        }
    }

    /// Deterministic points spread over `[-1, 1]`, endpoints included.
    fn spread(n: u32) -> impl Iterator<Item = f64> {
        (0..=n).map(move |i| -1.0 + 2.0 * f64::from(i) / f64::from(n))
    }

    #[test]
    fn max_and_min_keep_the_std_contract() {
        let values = [0.0, -0.0, 1.0, -2.5, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e-300];
        for a in values {
            for b in values {
                let (hi, lo) = (max(a, b), min(a, b));
                if a.is_nan() && b.is_nan() {
                    assert!(hi.is_nan() && lo.is_nan());
                } else if a == b {
                    assert_eq!(hi.to_bits(), a.to_bits(), "max({a}, {b}) keeps a");
                    assert_eq!(lo.to_bits(), a.to_bits(), "min({a}, {b}) keeps a");
                } else {
                    assert_eq!(hi, f64::max(a, b), "max({a}, {b})");
                    assert_eq!(lo, f64::min(a, b), "min({a}, {b})");
                }
            }
        }
    }

    #[test]
    fn sqrt_is_correctly_rounded_like_libm() {
        for x in [0.0, 1e-300, 2.0, 3.0, 1e300, 0.1, 7.25e-9] {
            assert_eq!(sqrt(x).to_bits(), libm::sqrt(x).to_bits(), "{x}");
        }
        assert!(sqrt(-1.0).is_nan());
    }

    #[test]
    fn sin_cos_near_match_libm_over_their_range() {
        let mut worst: f64 = 0.0;
        for a in [0.0, 0.3, -1.2, 2.9, core::f64::consts::PI, -3.1, 40.0, 1e-3] {
            let base = SinCos::of(a);
            for f in spread(2000) {
                let got = base.near(a + f * SIN_COS_STEP);
                let want = SinCos::of(got.angle);
                // Absolute error against the unit circle's scale: sin, cos are within 1.
                worst = worst.max(libm::fabs(got.sin - want.sin) / f64::EPSILON);
                worst = worst.max(libm::fabs(got.cos - want.cos) / f64::EPSILON);
            }
        }
        assert!(worst <= 2.0, "worst {worst} ulp of 1");
    }

    #[test]
    fn sincos_gives_the_bits_of_sin_and_cos() {
        // SinCos::of, PolarTrig::of, Path and Pose use libm's sincos for its single range
        // reduction; the trajectories depend on its giving exactly sin's and cos's bits.
        for i in 0..200_000_u32 {
            let x = (f64::from(i) - 1e5) * 3.7e-4 + f64::from(i % 7) * 1e3;
            let (s, c) = libm::sincos(x);
            assert_eq!((s.to_bits(), c.to_bits()), (libm::sin(x).to_bits(), libm::cos(x).to_bits()), "{x}");
        }
    }

    #[test]
    fn sin_cos_near_falls_back_beyond_the_step() {
        let base = SinCos::of(0.5);
        assert_eq!(base.near(0.5 + 0.2), SinCos::of(0.7));
        let nan = base.near(f64::NAN);
        assert!(nan.sin.is_nan() && nan.cos.is_nan());
    }

    #[test]
    fn tanh_near_matches_libm_over_its_range() {
        let mut worst: f64 = 0.0;
        for a in [0.0, 0.01, -0.2, 0.7, -1.5, 3.0, 19.0, -25.0] {
            let base = Tanh::of(a);
            for f in spread(2000) {
                let got = base.near(a + f * TANH_STEP);
                worst = worst.max(libm::fabs(got.value - libm::tanh(got.x)) / f64::EPSILON);
            }
        }
        assert!(worst <= 2.0, "worst {worst} ulp of 1");
        // Near zero the error is relative: tanh(x) ~ x.
        let zero = Tanh::of(0.0);
        for x in [1e-8, -3e-5, 1e-3, 0.05] {
            assert!(ulps(zero.near(x).value, libm::tanh(x)) <= 2.0, "{x}");
        }
        assert_eq!(zero.near(0.2), Tanh::of(0.2));
    }

    #[test]
    fn bearing_step_matches_atan2_and_refuses_large_turns() {
        let mut worst: f64 = 0.0;
        for a in [0.0, 1.0, -2.0, 3.1, -3.1] {
            let from = DVec2::new(libm::cos(a), libm::sin(a));
            for f in spread(2000) {
                let turn = f * 0.031;
                let b = a + turn;
                let to = DVec2::new(libm::cos(b), libm::sin(b)) * 2.5;
                let step = bearing_step(from, to, 0.4).expect("small turn");
                let want = libm::atan2(from.x * to.y - from.y * to.x, from.x * to.x + from.y * to.y);
                worst = worst.max(libm::fabs(step - want) / f64::EPSILON);
            }
        }
        assert!(worst <= 0.5, "worst {worst} ulp of 1");
        let from = DVec2::new(1.0, 0.0);
        assert_eq!(bearing_step(from, DVec2::new(0.999, 0.04), 1.0), None);
        assert_eq!(bearing_step(from, DVec2::new(-1.0, 0.0), 1.0), None);
        assert_eq!(bearing_step(from, DVec2::new(f64::NAN, 0.0), 1.0), None);
    }
}
