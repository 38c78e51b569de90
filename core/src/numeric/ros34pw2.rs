//! ROS34PW2, the four-stage linearly implicit (Rosenbrock-W) method of order 3 of Rang and
//! Angermann (2005), with an embedded solution of order 2, for the stiff stretches of a run.
//!
//! With `W = I - gamma h J` (`J` an approximation of the Jacobian `f'(y)`, `gamma =
//! 0.43586652150845900`), each stage solves one linear system with the same `W`:
//!
//! ```text
//! W k_i = h f(y + sum_{j<i} a_ij k_j) + h J sum_{j<i} gamma_ij k_j,   i = 1..4
//! y_new = y + sum_i b_i k_i,   y_hat = y + sum_i b_hat_i k_i
//! ```
//!
//! It is of order 3 for *any* `J` (a W-method: its order conditions hold whatever matrix
//! stands in the stages), so a forward-difference Jacobian, even one reused over several
//! steps, does not cost accuracy; L-stable and stiffly accurate (`b` is the last row of
//! `a + gamma`, so its stability function vanishes at infinity), so a decaying mode of any
//! speed is damped, however long the step. That is what an explicit method cannot do near a
//! moving reference, where the closed loop has a
//! mode of rate about `(2 |v| + v_r) / e` that grows without bound as `e -> 0`; and where
//! accuracy limits the steps, order 3 takes them several times as long as an order-2
//! method would at the same tolerance. `y_new - y_hat` is the error estimate.
//!
//! The first stage's `f` is the step's start derivative, so a step calls `f` three times,
//! and solves four systems with one factorization. Only `+ - * /`, `sqrt` and (for the next
//! step's size) `libm`'s `cbrt`, in a fixed order: the same bits natively and in wasm.

// Component loops index several arrays at once: clearer as index loops.
#![allow(clippy::needless_range_loop)]
// The coefficients as Rang and Angermann published them (17 digits; the nearest doubles).
#![allow(clippy::excessive_precision)]
// `!(x > 0.0)` is true for NaN on purpose: a NaN step or distance is refused like a bad one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::dop853::{Vector, N, ROUNDING};
use super::math::{max, sqrt};

/// `gamma`, the diagonal of the method (a root of `gamma^3 - 3 gamma^2 + 3/2 gamma - 1/6`,
/// Rang and Angermann's choice for L-stability).
const GAMMA: f64 = 4.3586652150845900e-1;
/// The stages' arguments: `a_ij`, `j < i` (the fourth stage evaluates `f` at `y + k_3`).
const A: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [8.7173304301691801e-1, 0.0, 0.0],
    [8.4457060015369423e-1, -1.1299064236484185e-1, 0.0],
    [0.0, 0.0, 1.0],
];
/// The stages' coupling through `J`: `gamma_ij`, `i > j`.
const G: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [-8.7173304301691801e-1, 0.0, 0.0],
    [-9.0338057013044082e-1, 5.4180672388095326e-2, 0.0],
    [2.4212380706095346e-1, -1.2232505839045147, 5.4526025533510214e-1],
];
/// The weights of the order-3 solution (the last row of `a + gamma`: stiffly accurate).
const B: [f64; 4] = [2.4212380706095346e-1, -1.2232505839045147, 1.5452602553351020, 4.3586652150845900e-1];
/// The weights of the embedded order-2 solution.
const B_HAT: [f64; 4] = [3.7810903145819369e-1, -9.6042292212423178e-2, 0.5, 2.1793326075422950e-1];

/// A square matrix of the state's size.
pub(crate) type Matrix = [[f64; N]; N];

/// The Jacobian of `f` at `y` (whose value there is `f0`) by forward differences, each
/// component perturbed by `sqrt(eps)` times its size or its `scale`; the columns of the
/// components `f` does not depend on (`constant[c]`) are left 0. Calls `f` once per other
/// component.
pub(crate) fn jacobian(
    mut f: impl FnMut(&Vector) -> Vector,
    y: &Vector,
    f0: &Vector,
    scale: &Vector,
    constant: &[bool; N],
) -> Matrix {
    let mut j = [[0.0; N]; N];
    for c in (0..N).filter(|&c| !constant[c]) {
        let mut yp = *y;
        let delta = 1.5e-8 * max(libm::fabs(y[c]), max(scale[c], 1e-300) * 1e6);
        yp[c] += delta;
        let delta = yp[c] - y[c]; // the step actually taken
        let fp = f(&yp);
        for r in 0..N {
            j[r][c] = (fp[r] - f0[r]) / delta;
        }
    }
    j
}

/// `W = I - gamma h J`, factored in place (LU with partial pivoting) with its row order.
#[derive(Clone, Debug)]
pub(crate) struct Factored {
    lu: Matrix,
    perm: [usize; N],
}

impl Factored {
    /// Factors `I - gamma h J`. `None` if it is singular (then take a smaller step).
    pub(crate) fn new(jacobian: &Matrix, h: f64) -> Option<Factored> {
        let mut lu = [[0.0; N]; N];
        for r in 0..N {
            for c in 0..N {
                lu[r][c] = if r == c { 1.0 } else { 0.0 } - GAMMA * h * jacobian[r][c];
            }
        }
        let mut perm: [usize; N] = core::array::from_fn(|i| i);
        for k in 0..N {
            let mut p = k;
            for r in k + 1..N {
                if libm::fabs(lu[r][k]) > libm::fabs(lu[p][k]) {
                    p = r;
                }
            }
            if !(libm::fabs(lu[p][k]) > 1e-300) {
                return None;
            }
            lu.swap(k, p);
            perm.swap(k, p);
            for r in k + 1..N {
                let m = lu[r][k] / lu[k][k];
                lu[r][k] = m;
                for c in k + 1..N {
                    lu[r][c] -= m * lu[k][c];
                }
            }
        }
        Some(Factored { lu, perm })
    }

    /// Solves `W x = b`.
    pub(crate) fn solve(&self, b: &Vector) -> Vector {
        let mut x = [0.0; N];
        for (r, &p) in self.perm.iter().enumerate() {
            x[r] = b[p];
        }
        for r in 0..N {
            for c in 0..r {
                x[r] -= self.lu[r][c] * x[c];
            }
        }
        for r in (0..N).rev() {
            for c in r + 1..N {
                x[r] -= self.lu[r][c] * x[c];
            }
            x[r] /= self.lu[r][r];
        }
        x
    }
}

/// One attempted step.
pub(crate) struct Step {
    /// The third-order solution at the end of the step.
    pub(crate) y: Vector,
    /// The error norm, RMS of `y - y_hat` over `scale` (accept when `< 1`).
    pub(crate) error: f64,
}

/// One step of size `h` from `y` (derivative `f0`) with the Jacobian approximation `j` and
/// `W = I - gamma h j` factored for that `h` (`w`). Calls `f` three times.
pub(crate) fn step(
    mut f: impl FnMut(&Vector) -> Vector,
    y: &Vector,
    f0: &Vector,
    h: f64,
    j: &Matrix,
    w: &Factored,
    scale: &Vector,
) -> Step {
    let mut k = [[0.0; N]; 4];
    for i in 0..4 {
        let (mut at, mut coupled) = (*y, [0.0; N]);
        for m in 0..i {
            for c in 0..N {
                at[c] += A[i][m] * k[m][c];
                coupled[c] += G[i][m] * k[m][c];
            }
        }
        let fi = if i == 0 { *f0 } else { f(&at) };
        let mut rhs = [0.0; N];
        for r in 0..N {
            let mut jg = 0.0;
            for c in 0..N {
                jg += j[r][c] * coupled[c];
            }
            rhs[r] = h * (fi[r] + jg);
        }
        k[i] = w.solve(&rhs);
    }
    let mut y_new = *y;
    let mut sum = 0.0;
    for c in 0..N {
        let (mut d, mut d_hat) = (0.0, 0.0);
        for i in 0..4 {
            d += B[i] * k[i][c];
            d_hat += B_HAT[i] * k[i][c];
        }
        y_new[c] += d;
        let sc = scale[c] + ROUNDING * max(libm::fabs(y[c]), libm::fabs(y_new[c]));
        let e = (d - d_hat) / sc;
        sum += e * e;
    }
    Step { y: y_new, error: sqrt(sum / N as f64) }
}

/// The factor to multiply the step size by after a step with error norm `error` (an error
/// estimate of order 2, so the exponent is -1/3), within 0.2 to 5.
pub(crate) fn factor(error: f64, after_rejection: bool) -> f64 {
    let raw = if error == 0.0 { 5.0 } else { 0.9 / libm::cbrt(error) };
    let f = crate::numeric::math::clamp(raw, 0.2, 5.0);
    if after_rejection && error < 1.0 {
        super::math::min(1.0, f)
    } else {
        f
    }
}

/// The cubic Hermite interpolant through `(y0, f0)` and `(y1, f1)` over a step of size `h`,
/// at fraction `theta` in `[0, 1]`: third-order, as the method is.
pub(crate) fn hermite(y0: &Vector, f0: &Vector, y1: &Vector, f1: &Vector, h: f64, theta: f64) -> Vector {
    let t2 = theta * theta;
    let t3 = t2 * theta;
    let (h00, h10, h01, h11) = (2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + theta, -2.0 * t3 + 3.0 * t2, t3 - t2);
    let mut y = [0.0; N];
    for i in 0..N {
        y[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i];
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stiff linear system: a slow rotation in (0, 1), modes of rate 1e6 and 1 in (2, 3),
    /// and constants. Exact solution known.
    fn f(y: &Vector) -> Vector {
        [-0.5 * y[1], 0.5 * y[0], -1e6 * (y[2] - libm::cos(0.0)), -y[3], 0.0, 1.0, -2.0 * y[6]]
    }

    fn run(steps: usize, t: f64) -> Vector {
        let h = t / steps as f64;
        let mut y = [1.0, 0.0, 5.0, 1.0, 2.0, 0.0, 1.0];
        for _ in 0..steps {
            let f0 = f(&y);
            let j = jacobian(f, &y, &f0, &[1e-9; N], &[false; N]);
            let w = Factored::new(&j, h).expect("regular");
            y = step(f, &y, &f0, h, &j, &w, &[1.0; N]).y;
        }
        y
    }

    /// A pendulum with a stiff component (rate 50) relaxing to `cos` of its angle.
    fn pendulum(y: &Vector) -> Vector {
        [y[1], -libm::sin(y[0]), -50.0 * (y[2] - libm::cos(y[0])), 0.0, 0.0, 0.0, 0.0]
    }

    /// `steps` steps over 2 s, every one with the Jacobian of the start: a W-method's
    /// stale matrix.
    fn run_stale(steps: usize) -> Vector {
        let h = 2.0 / steps as f64;
        let y0 = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let j = jacobian(pendulum, &y0, &pendulum(&y0), &[1e-9; N], &[false; N]);
        let w = Factored::new(&j, h).expect("regular");
        let mut y = y0;
        for _ in 0..steps {
            y = step(pendulum, &y, &pendulum(&y), h, &j, &w, &[1.0; N]).y;
        }
        y
    }

    #[test]
    fn solves_linear_systems_exactly() {
        let j = [
            [4.0, 1.0, 0.0, 0.0, 0.0, 2.0, 0.0],
            [1.0, -3.0, 0.5, 0.0, 0.0, 0.0, 1.0],
            [0.0, 0.5, 2.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 7.0, 0.0, 0.0],
            [3.0, 0.0, 0.0, 7.0, -1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0],
            [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 3.0],
        ];
        let w = Factored::new(&j, -1.0 / GAMMA).expect("regular"); // W = I + J
        let x = [1.0, -2.0, 0.5, 3.0, 0.25, -1.0, 2.0];
        let mut b = [0.0; N];
        for r in 0..N {
            b[r] = x[r];
            for c in 0..N {
                b[r] += j[r][c] * x[c];
            }
        }
        let got = w.solve(&b);
        assert!((0..N).all(|i| libm::fabs(got[i] - x[i]) < 1e-12), "{got:?}");
    }

    #[test]
    fn the_step_is_of_order_three_and_damps_the_stiff_mode() {
        let t = 2.0;
        let exact = [libm::cos(0.5 * t), libm::sin(0.5 * t), 1.0, libm::exp(-t), 2.0, t, libm::exp(-2.0 * t)];
        let err = |y: Vector| (0..N).map(|i| libm::fabs(y[i] - exact[i])).fold(0.0, f64::max);
        // Steps 1e5 times longer than the fast mode's time scale stay stable.
        let (a, b) = (err(run(20, t)), err(run(40, t)));
        let order = libm::log2(a / b);
        assert!((2.8..3.2).contains(&order), "observed order {order} ({a:e}, {b:e})");
        assert!(a < 1e-4, "{a}");
    }

    #[test]
    fn the_order_holds_with_a_stale_jacobian() {
        // The Jacobian of the start, never updated: by 2 s the pendulum has swung through
        // its lowest point and the matrix is far from the true one. A W-method's order
        // conditions hold for any matrix: still order 3 (steps of 12.5 and 6.25 ms, 0.6 and
        // 0.3 times the stiff component's time scale; a classical Rosenbrock method of
        // order 3, RODAS3, gives order 1 here).
        let reference = run_stale(2560);
        let err = |y: Vector| (0..3).map(|i| libm::fabs(y[i] - reference[i])).fold(0.0, f64::max);
        let (a, b) = (err(run_stale(160)), err(run_stale(320)));
        let order = libm::log2(a / b);
        assert!((2.75..3.25).contains(&order), "observed order {order} ({a:e}, {b:e})");
    }

    #[test]
    fn one_step_damps_a_mode_of_any_speed() {
        // Component 2 relaxes to 1 at rate 1e6: one step of 1 s (h * rate = 1e6) from 5
        // leaves it within 1e-4 of 1. (An A-stable method that is not L-stable, the
        // trapezoidal rule say, would leave it near -3: its stability function tends to -1.)
        let y0 = [1.0, 0.0, 5.0, 1.0, 2.0, 0.0, 1.0];
        let f0 = f(&y0);
        let j = jacobian(f, &y0, &f0, &[1e-9; N], &[false; N]);
        let y1 = step(f, &y0, &f0, 1.0, &j, &Factored::new(&j, 1.0).expect("regular"), &[1.0; N]).y;
        assert!(libm::fabs(y1[2] - 1.0) < 1e-4, "{}", y1[2]);
    }

    #[test]
    fn the_error_estimate_is_of_the_embedded_order() {
        // One step of h and of h / 2 from the same state of the swing: the estimate
        // `y - y_hat` is the embedded order-2 solution's local error, O(h^3), and the
        // solution's own local error (against 1 000 steps of h / 1000) O(h^4).
        let swing = |y: &Vector| [y[1], -libm::sin(y[0]), 0.0, 0.0, 0.0, 0.0, 0.0];
        let y0 = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let one = |h: f64| {
            let f0 = swing(&y0);
            let j = jacobian(swing, &y0, &f0, &[1e-9; N], &[false; N]);
            step(swing, &y0, &f0, h, &j, &Factored::new(&j, h).expect("regular"), &[1.0; N])
        };
        let fine = |h: f64| {
            let mut y = y0;
            for _ in 0..1000 {
                let fy = swing(&y);
                let j = jacobian(swing, &y, &fy, &[1e-9; N], &[false; N]);
                y = step(swing, &y, &fy, h / 1000.0, &j, &Factored::new(&j, h / 1000.0).expect("regular"), &[1.0; N]).y;
            }
            y
        };
        let local = |h: f64| {
            let (y, exact) = (one(h).y, fine(h));
            (0..3).map(|i| libm::fabs(y[i] - exact[i])).fold(0.0, f64::max)
        };
        let estimate_order = libm::log2(one(0.1).error / one(0.05).error);
        assert!((2.7..3.3).contains(&estimate_order), "estimate of order {estimate_order}");
        let local_order = libm::log2(local(0.1) / local(0.05));
        assert!((3.6..4.4).contains(&local_order), "local error of order {local_order}");
    }

    #[test]
    fn the_tableau_is_stiffly_accurate_and_consistent() {
        // b is the last row of a + gamma (the step's end is its last stage), and both
        // solutions' weights sum to 1 (order 1 at least).
        for (j, &b) in B.iter().enumerate() {
            let row = if j < 3 { A[3][j] + G[3][j] } else { GAMMA };
            assert!(libm::fabs(row - b) < 1e-15, "b[{j}] = {b}, a + gamma: {row}");
        }
        assert!(libm::fabs(B.iter().sum::<f64>() - 1.0) < 1e-15);
        assert!(libm::fabs(B_HAT.iter().sum::<f64>() - 1.0) < 1e-15);
    }

    #[test]
    fn hermite_interpolation_is_exact_for_cubics() {
        // y(t) = t^3 - t in every component.
        let (y0, f0) = ([0.0; N], [-1.0; N]);
        let (h, y1, f1) = (2.0, [6.0; N], [11.0; N]);
        let y = hermite(&y0, &f0, &y1, &f1, h, 0.25);
        assert!((0..N).all(|i| libm::fabs(y[i] - (0.125 - 0.5)) < 1e-14), "{y:?}");
    }
}
