//! Dormand and Prince's explicit Runge–Kutta pair of order 8(5,3) with dense output of
//! order 7 (Hairer, Nørsett and Wanner, *Solving Ordinary Differential Equations I*,
//! Sec. II.10, the code DOP853), for autonomous systems `y' = f(y)` of [`N`] components.
//!
//! One step of size `h` takes 12 evaluations of `f`: 11 inner stages plus the derivative at
//! the start, which is the previous step's last (first same as last). The new state is the
//! 8th-order combination; its local error is estimated as in DOP853 by a 5th-order
//! estimate corrected with a 3rd-order one, `|err5|^2 / sqrt(|err5|^2 + 0.01 |err3|^2)`, in
//! the RMS norm weighted by a per-component `scale` (the tolerance). A step is accepted when
//! that norm is below 1; the next step size is `h * 0.9 * norm^(-1/8)`, within a factor 0.2
//! to 10 of the last. Dense output over an accepted step takes 3 more evaluations and gives
//! a polynomial of degree 7 in `(t - t_n) / h`.
//!
//! Only `+ - * /` and `sqrt` (plus `libm::pow` in the step-size rule), in a fixed order, so
//! native and wasm builds take the same steps and compute the same bits. The coefficients
//! are Hairer's, as double-precision literals (the same as SciPy's `solve_ivp`).

// Component loops index several arrays at once: clearer as index loops.
#![allow(clippy::needless_range_loop)]

use super::math::{max, sqrt};

/// Components of the state this integrator advances.
pub(crate) const N: usize = 7;
/// A state or derivative vector.
pub(crate) type Vector = [f64; N];

/// The nonzero coefficients `(j, a_ij)` of each stage row of the matrix `A`, stage `i`
/// combining the stages `j < i` (rows 1..12: the step's stages; 13..16: the dense output's).
const ROWS: [&[(usize, f64)]; 16] = [
    &[],
    &[(0, 0.05260015195876773)],
    &[(0, 0.0197250569845379), (1, 0.0591751709536137)],
    &[(0, 0.02958758547680685), (2, 0.08876275643042054)],
    &[(0, 0.2413651341592667), (2, -0.8845494793282861), (3, 0.924834003261792)],
    &[(0, 0.037037037037037035), (3, 0.17082860872947386), (4, 0.12546768756682242)],
    &[(0, 0.037109375), (3, 0.17025221101954405), (4, 0.06021653898045596), (5, -0.017578125)],
    &[
        (0, 0.03709200011850479),
        (3, 0.17038392571223998),
        (4, 0.10726203044637328),
        (5, -0.015319437748624402),
        (6, 0.008273789163814023),
    ],
    &[
        (0, 0.6241109587160757),
        (3, -3.3608926294469414),
        (4, -0.868219346841726),
        (5, 27.59209969944671),
        (6, 20.154067550477894),
        (7, -43.48988418106996),
    ],
    &[
        (0, 0.47766253643826434),
        (3, -2.4881146199716677),
        (4, -0.590290826836843),
        (5, 21.230051448181193),
        (6, 15.279233632882423),
        (7, -33.28821096898486),
        (8, -0.020331201708508627),
    ],
    &[
        (0, -0.9371424300859873),
        (3, 5.186372428844064),
        (4, 1.0914373489967295),
        (5, -8.149787010746927),
        (6, -18.52006565999696),
        (7, 22.739487099350505),
        (8, 2.4936055526796523),
        (9, -3.0467644718982196),
    ],
    &[
        (0, 2.273310147516538),
        (3, -10.53449546673725),
        (4, -2.0008720582248625),
        (5, -17.9589318631188),
        (6, 27.94888452941996),
        (7, -2.8589982771350235),
        (8, -8.87285693353063),
        (9, 12.360567175794303),
        (10, 0.6433927460157636),
    ],
    &[
        (0, 0.054293734116568765),
        (5, 4.450312892752409),
        (6, 1.8915178993145003),
        (7, -5.801203960010585),
        (8, 0.3111643669578199),
        (9, -0.1521609496625161),
        (10, 0.20136540080403034),
        (11, 0.04471061572777259),
    ],
    &[
        (0, 0.056167502283047954),
        (6, 0.25350021021662483),
        (7, -0.2462390374708025),
        (8, -0.12419142326381637),
        (9, 0.15329179827876568),
        (10, 0.00820105229563469),
        (11, 0.007567897660545699),
        (12, -0.008298),
    ],
    &[
        (0, 0.03183464816350214),
        (5, 0.028300909672366776),
        (6, 0.053541988307438566),
        (7, -0.05492374857139099),
        (10, -0.00010834732869724932),
        (11, 0.0003825710908356584),
        (12, -0.00034046500868740456),
        (13, 0.1413124436746325),
    ],
    &[
        (0, -0.42889630158379194),
        (5, -4.697621415361164),
        (6, 7.683421196062599),
        (7, 4.06898981839711),
        (8, 0.3567271874552811),
        (12, -0.0013990241651590145),
        (13, 2.9475147891527724),
        (14, -9.15095847217987),
    ],
];
/// The nonzero weights `(j, b_j)` of the 8th-order solution.
const B: &[(usize, f64)] = &[
    (0, 0.054293734116568765),
    (5, 4.450312892752409),
    (6, 1.8915178993145003),
    (7, -5.801203960010585),
    (8, 0.3111643669578199),
    (9, -0.1521609496625161),
    (10, 0.20136540080403034),
    (11, 0.04471061572777259),
];
/// The nonzero weights `(j, e5_j, e3_j)` of the 5th- and 3rd-order error estimates.
const E: &[(usize, f64, f64)] = &[
    (0, 0.01312004499419488, -0.18980075407240762),
    (5, -1.2251564463762044, 4.450312892752409),
    (6, -0.4957589496572502, 1.8915178993145003),
    (7, 1.6643771824549864, -5.801203960010585),
    (8, -0.35032884874997366, -0.4226823213237919),
    (9, 0.3341791187130175, -0.1521609496625161),
    (10, 0.08192320648511571, 0.20136540080403034),
    (11, -0.022355307863886294, 0.02265179219836082),
];
/// The dense output's coefficients of degree 4 to 7: nonzero `(j, d_rj)` per degree.
const D: [&[(usize, f64)]; 4] = [
    &[
        (0, -8.428938276109013),
        (5, 0.5667149535193777),
        (6, -3.0689499459498917),
        (7, 2.38466765651207),
        (8, 2.117034582445028),
        (9, -0.871391583777973),
        (10, 2.2404374302607883),
        (11, 0.6315787787694688),
        (12, -0.08899033645133331),
        (13, 18.148505520854727),
        (14, -9.194632392478356),
        (15, -4.436036387594894),
    ],
    &[
        (0, 10.427508642579134),
        (5, 242.28349177525817),
        (6, 165.20045171727028),
        (7, -374.5467547226902),
        (8, -22.113666853125306),
        (9, 7.733432668472264),
        (10, -30.674084731089398),
        (11, -9.332130526430229),
        (12, 15.697238121770845),
        (13, -31.139403219565178),
        (14, -9.35292435884448),
        (15, 35.81684148639408),
    ],
    &[
        (0, 19.985053242002433),
        (5, -387.0373087493518),
        (6, -189.17813819516758),
        (7, 527.8081592054236),
        (8, -11.57390253995963),
        (9, 6.8812326946963),
        (10, -1.0006050966910838),
        (11, 0.7777137798053443),
        (12, -2.778205752353508),
        (13, -60.19669523126412),
        (14, 84.32040550667716),
        (15, 11.99229113618279),
    ],
    &[
        (0, -25.69393346270375),
        (5, -154.18974869023643),
        (6, -231.5293791760455),
        (7, 357.6391179106141),
        (8, 93.40532418362432),
        (9, -37.45832313645163),
        (10, 104.0996495089623),
        (11, 29.8402934266605),
        (12, -43.53345659001114),
        (13, 96.32455395918828),
        (14, -39.17726167561544),
        (15, -149.72683625798564),
    ],
];

/// What every component's tolerance is widened by, relative to its size: a few ulp, so that
/// a state no step can keep below its own rounding still advances.
pub(crate) const ROUNDING: f64 = 4.0 * f64::EPSILON;
/// Safety factor of the step-size rule.
const SAFETY: f64 = 0.9;
/// Smallest and largest change of the step size from one step to the next.
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

/// The stages of one step (and its dense output): scratch space, kept apart from the
/// state and reused from step to step.
#[derive(Clone, Debug)]
pub(crate) struct Stages {
    k: [Vector; 16],
}

impl Default for Stages {
    fn default() -> Self {
        Stages { k: [[0.0; N]; 16] }
    }
}

/// `y + h sum_j a_j k_j` over the nonzero coefficients `row`.
#[inline(always)]
fn combine(y: &Vector, h: f64, row: &[(usize, f64)], k: &[Vector; 16]) -> Vector {
    let mut acc = [0.0; N];
    for &(j, a) in row {
        for i in 0..N {
            acc[i] += a * k[j][i];
        }
    }
    let mut out = *y;
    for i in 0..N {
        out[i] += h * acc[i];
    }
    out
}

/// Takes one step of size `h` from `y` with derivative `f0`, the stages in `stages`;
/// `scale` holds each component's absolute tolerance (`> 0`), widened by [`ROUNDING`] of the
/// component's size. Calls `f` 11 times. Returns
/// the 8th-order solution and the error norm (accept the step when it is `< 1`).
pub(crate) fn step(
    mut f: impl FnMut(&Vector) -> Vector,
    stages: &mut Stages,
    y: &Vector,
    f0: &Vector,
    h: f64,
    scale: &Vector,
) -> (Vector, f64) {
    let k = &mut stages.k;
    k[0] = *f0;
    for s in 1..12 {
        k[s] = f(&combine(y, h, ROWS[s], k));
    }
    let y_new = combine(y, h, B, k);
    let (mut s5, mut s3) = ([0.0; N], [0.0; N]);
    for &(j, e5, e3) in E {
        for i in 0..N {
            s5[i] += e5 * k[j][i];
            s3[i] += e3 * k[j][i];
        }
    }
    let (mut e5, mut e3) = (0.0, 0.0);
    for i in 0..N {
        let sc = scale[i] + ROUNDING * max(libm::fabs(y[i]), libm::fabs(y_new[i]));
        let (a, b) = (s5[i] / sc, s3[i] / sc);
        e5 += a * a;
        e3 += b * b;
    }
    let error = if e5 == 0.0 && e3 == 0.0 { 0.0 } else { libm::fabs(h) * e5 / sqrt((e5 + 0.01 * e3) * N as f64) };
    (y_new, error)
}

/// The factor to multiply the step size by after a step with error norm `error`: for an
/// accepted step (`error < 1`) at most 10 (at most 1 right after a rejection), for a
/// rejected one at least 0.2.
pub(crate) fn factor(error: f64, after_rejection: bool) -> f64 {
    if error < 1.0 {
        let grow =
            if error == 0.0 { MAX_FACTOR } else { super::math::min(MAX_FACTOR, SAFETY * libm::pow(error, -0.125)) };
        if after_rejection {
            super::math::min(1.0, grow)
        } else {
            grow
        }
    } else {
        super::math::max(MIN_FACTOR, SAFETY * libm::pow(error, -0.125))
    }
}

/// The dense output of an accepted step: evaluate it at `theta` in `[0, 1]` of the step.
#[derive(Clone, Debug)]
pub(crate) struct Dense {
    y0: Vector,
    f: [Vector; 7],
}

/// The dense output over an accepted step from `y0` (derivative `f0`) to `y1` (derivative
/// `f1`) of size `h`, whose stages [`step`] left in `stages`. Calls `f` 3 more times.
pub(crate) fn dense(
    mut f: impl FnMut(&Vector) -> Vector,
    stages: &mut Stages,
    y0: &Vector,
    f0: &Vector,
    y1: &Vector,
    f1: &Vector,
    h: f64,
) -> Dense {
    let k = &mut stages.k;
    k[12] = *f1;
    for s in 13..16 {
        k[s] = f(&combine(y0, h, ROWS[s], k));
    }
    let mut out = [[0.0; N]; 7];
    for i in 0..N {
        let dy = y1[i] - y0[i];
        out[0][i] = dy;
        out[1][i] = h * f0[i] - dy;
        out[2][i] = 2.0 * dy - h * (f1[i] + f0[i]);
    }
    for (r, row) in D.iter().enumerate() {
        let mut acc = [0.0; N];
        for &(j, d) in row.iter() {
            for i in 0..N {
                acc[i] += d * k[j][i];
            }
        }
        for i in 0..N {
            out[3 + r][i] = h * acc[i];
        }
    }
    Dense { y0: *y0, f: out }
}

impl Dense {
    /// The state at fraction `theta` (in `[0, 1]`) of the step.
    pub(crate) fn at(&self, theta: f64) -> Vector {
        let mut y = [0.0; N];
        for (n, f) in self.f.iter().rev().enumerate() {
            for i in 0..N {
                y[i] += f[i];
                y[i] *= if n % 2 == 0 { theta } else { 1.0 - theta };
            }
        }
        for i in 0..N {
            y[i] += self.y0[i];
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotation plus decay in the first two components, constant drift in the others:
    /// `y(t)` is known in closed form.
    fn f(y: &Vector) -> Vector {
        [-0.3 * y[0] - 2.0 * y[1], 2.0 * y[0] - 0.3 * y[1], 1.0, -y[3], 0.5, 0.0, y[5]]
    }

    fn exact(t: f64) -> Vector {
        let d = libm::exp(-0.3 * t);
        [d * libm::cos(2.0 * t), d * libm::sin(2.0 * t), t, libm::exp(-t), 0.5 * t, 1.0, t]
    }

    fn error_after(steps: usize, t: f64) -> f64 {
        let h = t / steps as f64;
        let mut y = exact(0.0);
        let mut stages = Stages::default();
        for _ in 0..steps {
            y = step(f, &mut stages, &y, &f(&y), h, &[1.0; N]).0;
        }
        let e = exact(t);
        (0..N).map(|i| libm::fabs(y[i] - e[i])).fold(0.0, f64::max)
    }

    #[test]
    fn the_step_is_of_order_eight() {
        // Halving the step divides the global error by about 2^8 = 256.
        let (a, b) = (error_after(10, 2.0), error_after(20, 2.0));
        let order = libm::log2(a / b);
        assert!((7.5..8.8).contains(&order), "observed order {order} ({a:e}, {b:e})");
    }

    #[test]
    fn the_error_estimate_tracks_the_true_local_error() {
        let y = exact(0.0);
        let mut stages = Stages::default();
        for h in [0.05, 0.1, 0.2, 0.4] {
            let (y1, error) = step(f, &mut stages, &y, &f(&y), h, &[1e-12; N]);
            let e = exact(h);
            let true_err = (0..N).map(|i| libm::fabs(y1[i] - e[i])).fold(0.0, f64::max) / 1e-12;
            // The estimate bounds the 8th-order solution's error from above (it is a
            // lower-order estimate) but within a few orders of magnitude.
            assert!(error > true_err && error < 1e7 * true_err.max(1e-3), "h {h}: {error} vs {true_err}");
        }
    }

    #[test]
    fn dense_output_is_of_order_seven_and_exact_at_the_ends() {
        let y = exact(0.0);
        let f0 = f(&y);
        let mut worst = [0.0f64; 2];
        let mut stages = Stages::default();
        for (w, h) in worst.iter_mut().zip([0.4, 0.2]) {
            let (y1, _) = step(f, &mut stages, &y, &f0, h, &[1.0; N]);
            let dense = dense(f, &mut stages, &y, &f0, &y1, &f(&y1), h);
            assert_eq!(dense.at(0.0), y);
            let end = dense.at(1.0);
            assert!((0..N).all(|i| libm::fabs(end[i] - y1[i]) < 1e-15));
            for k in 1..10 {
                let theta = k as f64 / 10.0;
                let (got, want) = (dense.at(theta), exact(theta * h));
                *w = (0..N).map(|i| libm::fabs(got[i] - want[i])).fold(*w, f64::max);
            }
        }
        // Local error of a degree-7 interpolant: O(h^8); halving h divides it by ~256.
        assert!(worst[0] / worst[1] > 100.0, "{worst:?}");
    }

    #[test]
    fn the_step_size_rule_is_bounded() {
        assert_eq!(factor(0.0, false), 10.0);
        assert_eq!(factor(0.0, true), 1.0);
        assert_eq!(factor(1e9, false), 0.2);
        let f = factor(0.01, false);
        assert!(f > 1.0 && f < 10.0);
        assert!(factor(2.0, false) < 1.0);
    }
}
