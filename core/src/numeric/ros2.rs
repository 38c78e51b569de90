//! ROS2, the two-stage linearly implicit (Rosenbrock) method of order 2 of Verwer, Spee,
//! Blom and Hundsdorfer (1999), for the stiff stretches of a run.
//!
//! With `W = I - gamma h J` (`J` an approximation of the Jacobian `f'(y)`, `gamma = 1 +
//! 1/sqrt(2)`):
//!
//! ```text
//! W k1 = f(y)
//! W k2 = f(y + h k1) - 2 k1
//! y_new = y + 3/2 h k1 + 1/2 h k2
//! ```
//!
//! It is of order 2 for *any* `W` (a W-method), so a forward-difference Jacobian does not
//! cost accuracy, and L-stable: a decaying mode of any speed is damped, however long the
//! step. That is what an explicit method cannot do near a moving reference, where the
//! closed loop has a mode of rate about `(2 |v| + v_r) / e` that grows without bound as
//! `e -> 0`. The first-order solution `y + h k1` gives the error estimate `h (k1 + k2) / 2`.
//!
//! Only `+ - * /` and `sqrt`, in a fixed order: the same bits natively and in wasm.

// Component loops index several arrays at once: clearer as index loops.
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is true for NaN on purpose: a NaN step or distance is refused like a bad one.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::dop853::{Vector, N, ROUNDING};
use super::math::{max, sqrt};

/// `gamma = 1 + 1 / sqrt(2)`: the root of `gamma^2 - 2 gamma + 1/2 = 0` that makes the
/// method L-stable.
const GAMMA: f64 = 1.0 + core::f64::consts::FRAC_1_SQRT_2;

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
    /// The second-order solution at the end of the step.
    pub(crate) y: Vector,
    /// The error norm, RMS of `h (k1 + k2) / 2` over `scale` (accept when `< 1`).
    pub(crate) error: f64,
}

/// One step of size `h` from `y` (derivative `f0`) with `W` factored for that `h`. Calls `f` once.
pub(crate) fn step(
    mut f: impl FnMut(&Vector) -> Vector,
    y: &Vector,
    f0: &Vector,
    h: f64,
    w: &Factored,
    scale: &Vector,
) -> Step {
    let k1 = w.solve(f0);
    let mut y1 = *y;
    for i in 0..N {
        y1[i] += h * k1[i];
    }
    let mut rhs = f(&y1);
    for i in 0..N {
        rhs[i] -= 2.0 * k1[i];
    }
    let k2 = w.solve(&rhs);
    let mut y_new = *y;
    let mut sum = 0.0;
    for i in 0..N {
        y_new[i] += 1.5 * h * k1[i] + 0.5 * h * k2[i];
        let sc = scale[i] + ROUNDING * max(libm::fabs(y[i]), libm::fabs(y_new[i]));
        let e = 0.5 * h * (k1[i] + k2[i]) / sc;
        sum += e * e;
    }
    Step { y: y_new, error: sqrt(sum / N as f64) }
}

/// The factor to multiply the step size by after a step with error norm `error` (an error
/// estimate of order 1, so the exponent is -1/2), within 0.2 to 5.
pub(crate) fn factor(error: f64, after_rejection: bool) -> f64 {
    let raw = if error == 0.0 { 5.0 } else { 0.9 / sqrt(error) };
    let f = raw.clamp(0.2, 5.0);
    if after_rejection && error < 1.0 {
        super::math::min(1.0, f)
    } else {
        f
    }
}

/// The cubic Hermite interpolant through `(y0, f0)` and `(y1, f1)` over a step of size `h`,
/// at fraction `theta` in `[0, 1]`: third-order, more than the method's second.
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
            let w = Factored::new(&jacobian(f, &y, &f0, &[1e-9; N], &[false; N]), h).expect("regular");
            y = step(f, &y, &f0, h, &w, &[1.0; N]).y;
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
    fn the_step_is_of_order_two_and_damps_the_stiff_mode() {
        let t = 2.0;
        let exact = [libm::cos(0.5 * t), libm::sin(0.5 * t), 1.0, libm::exp(-t), 2.0, t, libm::exp(-2.0 * t)];
        let err = |y: Vector| (0..N).map(|i| libm::fabs(y[i] - exact[i])).fold(0.0, f64::max);
        // Steps 1e5 times longer than the fast mode's time scale stay stable.
        let (a, b) = (err(run(20, t)), err(run(40, t)));
        let order = libm::log2(a / b);
        assert!((1.8..2.3).contains(&order), "observed order {order} ({a:e}, {b:e})");
        assert!(a < 1e-2, "{a}");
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
