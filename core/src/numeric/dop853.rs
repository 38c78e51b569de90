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

use super::math::sqrt;

/// Components of the state this integrator advances.
pub(crate) const N: usize = 7;
/// A state or derivative vector.
pub(crate) type Vector = [f64; N];

/// The stage matrix, row `i` the coefficients of stages `0..i` (zeros elsewhere).
const A: [[f64; 16]; 16] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.05260015195876773, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0197250569845379, 0.0591751709536137, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.02958758547680685, 0.0, 0.08876275643042054, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.2413651341592667, 0.0, -0.8845494793282861, 0.924834003261792, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.037037037037037035, 0.0, 0.0, 0.17082860872947386, 0.12546768756682242, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.037109375, 0.0, 0.0, 0.17025221101954405, 0.06021653898045596, -0.017578125, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.03709200011850479, 0.0, 0.0, 0.17038392571223998, 0.10726203044637328, -0.015319437748624402, 0.008273789163814023, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.6241109587160757, 0.0, 0.0, -3.3608926294469414, -0.868219346841726, 27.59209969944671, 20.154067550477894, -43.48988418106996, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.47766253643826434, 0.0, 0.0, -2.4881146199716677, -0.590290826836843, 21.230051448181193, 15.279233632882423, -33.28821096898486, -0.020331201708508627, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [-0.9371424300859873, 0.0, 0.0, 5.186372428844064, 1.0914373489967295, -8.149787010746927, -18.52006565999696, 22.739487099350505, 2.4936055526796523, -3.0467644718982196, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [2.273310147516538, 0.0, 0.0, -10.53449546673725, -2.0008720582248625, -17.9589318631188, 27.94888452941996, -2.8589982771350235, -8.87285693353063, 12.360567175794303, 0.6433927460157636, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259, 0.0, 0.0, 0.0, 0.0],
    [0.056167502283047954, 0.0, 0.0, 0.0, 0.0, 0.0, 0.25350021021662483, -0.2462390374708025, -0.12419142326381637, 0.15329179827876568, 0.00820105229563469, 0.007567897660545699, -0.008298, 0.0, 0.0, 0.0],
    [0.03183464816350214, 0.0, 0.0, 0.0, 0.0, 0.028300909672366776, 0.053541988307438566, -0.05492374857139099, 0.0, 0.0, -0.00010834732869724932, 0.0003825710908356584, -0.00034046500868740456, 0.1413124436746325, 0.0, 0.0],
    [-0.42889630158379194, 0.0, 0.0, 0.0, 0.0, -4.697621415361164, 7.683421196062599, 4.06898981839711, 0.3567271874552811, 0.0, 0.0, 0.0, -0.0013990241651590145, 2.9475147891527724, -9.15095847217987, 0.0],
];
/// Weights of the 8th-order solution (stages 0..12).
const B: [f64; 12] = [0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259];
/// Weights of the 3rd- and 5th-order error estimates (stages 0..13).
const E3: [f64; 13] = [-0.18980075407240762, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585, -0.4226823213237919, -0.1521609496625161, 0.20136540080403034, 0.02265179219836082, 0.0];
const E5: [f64; 13] = [0.01312004499419488, 0.0, 0.0, 0.0, 0.0, -1.2251564463762044, -0.4957589496572502, 1.6643771824549864, -0.35032884874997366, 0.3341791187130175, 0.08192320648511571, -0.022355307863886294, 0.0];
/// The dense output's coefficients of degree 4 to 7.
const D: [[f64; 16]; 4] = [
    [-8.428938276109013, 0.0, 0.0, 0.0, 0.0, 0.5667149535193777, -3.0689499459498917, 2.38466765651207, 2.117034582445028, -0.871391583777973, 2.2404374302607883, 0.6315787787694688, -0.08899033645133331, 18.148505520854727, -9.194632392478356, -4.436036387594894],
    [10.427508642579134, 0.0, 0.0, 0.0, 0.0, 242.28349177525817, 165.20045171727028, -374.5467547226902, -22.113666853125306, 7.733432668472264, -30.674084731089398, -9.332130526430229, 15.697238121770845, -31.139403219565178, -9.35292435884448, 35.81684148639408],
    [19.985053242002433, 0.0, 0.0, 0.0, 0.0, -387.0373087493518, -189.17813819516758, 527.8081592054236, -11.57390253995963, 6.8812326946963, -1.0006050966910838, 0.7777137798053443, -2.778205752353508, -60.19669523126412, 84.32040550667716, 11.99229113618279],
    [-25.69393346270375, 0.0, 0.0, 0.0, 0.0, -154.18974869023643, -231.5293791760455, 357.6391179106141, 93.40532418362432, -37.45832313645163, 104.0996495089623, 29.8402934266605, -43.53345659001114, 96.32455395918828, -39.17726167561544, -149.72683625798564],
];

/// Safety factor of the step-size rule.
const SAFETY: f64 = 0.9;
/// Smallest and largest change of the step size from one step to the next.
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

/// One attempted step from `y` (whose derivative is `f0`) of size `h`.
pub(crate) struct Step {
    /// The 8th-order solution at the end of the step.
    pub(crate) y: Vector,
    /// The error norm (accept the step when `< 1`).
    pub(crate) error: f64,
    /// The stages 0..12 (stage 12 is filled in by [`Step::dense`] with `f(y)` at the end).
    k: [Vector; 16],
}

/// `y + h * sum_j a[j] k[j]` over the first `n` stages.
#[inline(always)]
fn combine(y: &Vector, h: f64, a: &[f64; 16], k: &[Vector; 16], n: usize) -> Vector {
    let mut out = *y;
    for (i, o) in out.iter_mut().enumerate() {
        let mut sum = 0.0;
        for j in 0..n {
            sum += a[j] * k[j][i];
        }
        *o += h * sum;
    }
    out
}

/// Takes one step of size `h` from `y` with derivative `f0`; `scale` holds each
/// component's absolute tolerance (`> 0`). Calls `f` 11 times.
pub(crate) fn step(mut f: impl FnMut(&Vector) -> Vector, y: &Vector, f0: &Vector, h: f64, scale: &Vector) -> Step {
    let mut k = [[0.0; N]; 16];
    k[0] = *f0;
    for s in 1..12 {
        k[s] = f(&combine(y, h, &A[s], &k, s));
    }
    let mut y_new = *y;
    for (i, o) in y_new.iter_mut().enumerate() {
        let mut sum = 0.0;
        for (j, b) in B.iter().enumerate() {
            sum += b * k[j][i];
        }
        *o += h * sum;
    }
    let (mut e5, mut e3) = (0.0, 0.0);
    for i in 0..N {
        let (mut s5, mut s3) = (0.0, 0.0);
        for j in 0..12 {
            s5 += E5[j] * k[j][i];
            s3 += E3[j] * k[j][i];
        }
        let (s5, s3) = (s5 / scale[i], s3 / scale[i]);
        e5 += s5 * s5;
        e3 += s3 * s3;
    }
    let error = if e5 == 0.0 && e3 == 0.0 {
        0.0
    } else {
        libm::fabs(h) * e5 / sqrt((e5 + 0.01 * e3) * N as f64)
    };
    Step { y: y_new, error, k }
}

/// The factor to multiply the step size by after a step with error norm `error`: for an
/// accepted step (`error < 1`) at most 10 (at most 1 right after a rejection), for a
/// rejected one at least 0.2.
pub(crate) fn factor(error: f64, after_rejection: bool) -> f64 {
    if error < 1.0 {
        let grow = if error == 0.0 { MAX_FACTOR } else { super::math::min(MAX_FACTOR, SAFETY * libm::pow(error, -0.125)) };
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
pub(crate) struct Dense {
    y0: Vector,
    f: [Vector; 7],
}

impl Step {
    /// The dense output over this (accepted) step from `y0` (derivative `f0`) of size `h`,
    /// given the derivative `f1` at its end. Calls `f` 3 more times.
    pub(crate) fn dense(
        mut self,
        mut f: impl FnMut(&Vector) -> Vector,
        y0: &Vector,
        f0: &Vector,
        f1: &Vector,
        h: f64,
    ) -> Dense {
        self.k[12] = *f1;
        for s in 13..16 {
            self.k[s] = f(&combine(y0, h, &A[s], &self.k, s));
        }
        let mut out = [[0.0; N]; 7];
        for i in 0..N {
            let dy = self.y[i] - y0[i];
            out[0][i] = dy;
            out[1][i] = h * f0[i] - dy;
            out[2][i] = 2.0 * dy - h * (f1[i] + f0[i]);
            for (r, d) in D.iter().enumerate() {
                let mut sum = 0.0;
                for (j, dj) in d.iter().enumerate() {
                    sum += dj * self.k[j][i];
                }
                out[3 + r][i] = h * sum;
            }
        }
        Dense { y0: *y0, f: out }
    }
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
        for _ in 0..steps {
            y = step(f, &y, &f(&y), h, &[1.0; N]).y;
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
        for h in [0.05, 0.1, 0.2, 0.4] {
            let s = step(f, &y, &f(&y), h, &[1e-12; N]);
            let e = exact(h);
            let true_err = (0..N).map(|i| libm::fabs(s.y[i] - e[i])).fold(0.0, f64::max) / 1e-12;
            // The estimate bounds the 8th-order solution's error from above (it is a
            // lower-order estimate) but within a few orders of magnitude.
            assert!(s.error > true_err && s.error < 1e7 * true_err.max(1e-3), "h {h}: {} vs {true_err}", s.error);
        }
    }

    #[test]
    fn dense_output_is_of_order_seven_and_exact_at_the_ends() {
        let y = exact(0.0);
        let f0 = f(&y);
        let mut worst = [0.0f64; 2];
        for (w, h) in worst.iter_mut().zip([0.4, 0.2]) {
            let s = step(f, &y, &f0, h, &[1.0; N]);
            let y1 = s.y;
            let dense = s.dense(f, &y, &f0, &f(&y1), h);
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
