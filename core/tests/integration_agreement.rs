//! Two independent integrations agree: Cartesian RK4 with continuous angles against the
//! error dynamics (1) integrated directly, dt against dt/10, and z2 against its closed form.
#![allow(clippy::unwrap_used)]

use core::f64::consts::PI;
use pathmanifold::document::{simulate, Scenario, StartDoc};
use pathmanifold::Run;

/// Integrates the paper's error dynamics (1) under the law (7)-(8) with RK4, independently
/// of the crate's simulator, and returns the robot's world position at each recorded time.
struct ErrorDynamics {
    k1: f64,
    k2: f64,
    r: f64,
    v_r: f64,
    kappa_r: f64,
}

impl ErrorDynamics {
    fn law(&self, s: [f64; 3]) -> (f64, f64) {
        let [e, th, al] = s;
        let z1 = e - 2.0 * self.r * th.sin().abs();
        let z2 = th + al;
        let v = self.k1 * z1.tanh() + self.v_r * th.cos();
        let w_r = self.v_r * self.kappa_r;
        let th_dot = (v * al.sin() - self.v_r * th.sin()) / e - w_r;
        (v, self.k2 * z2.tanh() + 2.0 * th_dot + w_r)
    }

    fn f(&self, s: [f64; 3]) -> [f64; 3] {
        let [e, th, al] = s;
        let (v, w) = self.law(s);
        let w_r = self.v_r * self.kappa_r;
        [
            -v * al.cos() + self.v_r * th.cos(),
            v * al.sin() / e - self.v_r * th.sin() / e - w_r,
            v * al.sin() / e - self.v_r * th.sin() / e - w,
        ]
    }

    /// Reference pose at time t: an arc from the origin with heading 0.
    fn reference(&self, t: f64) -> (f64, f64, f64) {
        let s = self.v_r * t;
        if self.kappa_r == 0.0 {
            return (s, 0.0, 0.0);
        }
        let phi = self.kappa_r * s;
        (phi.sin() / self.kappa_r, (1.0 - phi.cos()) / self.kappa_r, phi)
    }

    fn positions(&self, start: [f64; 3], dt: f64, times: &[f64]) -> Vec<[f64; 2]> {
        let mut s = start;
        let mut t = 0.0;
        let mut out = Vec::new();
        for &target in times {
            while t < target - 0.5 * dt {
                let add = |a: [f64; 3], b: [f64; 3], h: f64| [a[0] + h * b[0], a[1] + h * b[1], a[2] + h * b[2]];
                let k1 = self.f(s);
                let k2 = self.f(add(s, k1, dt / 2.0));
                let k3 = self.f(add(s, k2, dt / 2.0));
                let k4 = self.f(add(s, k3, dt));
                for i in 0..3 {
                    s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
                t += dt;
            }
            let (xr, yr, pr) = self.reference(t);
            out.push([xr - s[0] * (s[1] + pr).cos(), yr - s[0] * (s[1] + pr).sin()]);
        }
        out
    }
}

fn scenario(json: &str) -> Scenario {
    serde_json::from_str(json).expect("valid scenario")
}

fn posture(theta: f64, dt: f64) -> Scenario {
    let mut s = scenario(r#"{ "starts": [], "sim": { "record_every": 1 } }"#);
    s.starts = vec![StartDoc::polar(2.0, theta, theta)];
    s.sim.dt = dt;
    s.sim.record_every = (1e-2 / dt).round() as u32;
    s
}

fn until_one_millimetre(run: &Run) -> usize {
    let e = run.samples.get("e").unwrap();
    e.iter().position(|&e| e < 1e-3).unwrap_or(e.len())
}

#[test]
fn cartesian_and_error_dynamics_agree_for_fig5_starts() {
    for n in -3..=4 {
        let theta = n as f64 * PI / 4.0;
        let run = &simulate(&posture(theta, 1e-3)).unwrap()[0];
        let g = run.summary.gains.unwrap();
        let oracle = ErrorDynamics { k1: g.k1, k2: g.k2, r: 1.0 / 3.0, v_r: 0.0, kappa_r: 0.0 };
        let end = until_one_millimetre(run);
        let (t, x, y) = (run.samples.get("t").unwrap(), run.samples.get("x").unwrap(), run.samples.get("y").unwrap());
        let start = [2.0, if n == 4 { PI } else { theta }, if n == 4 { PI } else { theta }];
        let expected = oracle.positions(start, 1e-3, &t[..end]);
        let worst = (0..end).map(|k| f64::hypot(x[k] - expected[k][0], y[k] - expected[k][1])).fold(0.0, f64::max);
        assert!(worst < 1e-6, "theta(0) = {n} pi/4: worst gap {worst:e} m");
    }
}

#[test]
fn cartesian_and_error_dynamics_agree_for_fig6_tracking() {
    let doc = scenario(include_str!("../../examples/fig6.json"));
    let runs = simulate(&doc).unwrap();
    for (run, start) in runs.iter().zip(&doc.starts) {
        let g = run.summary.gains.unwrap();
        let oracle = ErrorDynamics { k1: g.k1, k2: g.k2, r: 1.0 / 3.0, v_r: 0.1, kappa_r: 1.0 };
        let end = until_one_millimetre(run);
        let (t, x, y) = (run.samples.get("t").unwrap(), run.samples.get("x").unwrap(), run.samples.get("y").unwrap());
        let expected =
            oracle.positions([start.e.unwrap(), start.theta.unwrap(), start.alpha.unwrap()], 1e-4, &t[..end]);
        let worst = (0..end).map(|k| f64::hypot(x[k] - expected[k][0], y[k] - expected[k][1])).fold(0.0, f64::max);
        assert!(worst < 1e-6, "worst gap {worst:e} m");
    }
}

#[test]
fn dt_and_dt_over_ten_agree_until_one_millimetre() {
    for n in [-2, 1, 4] {
        let theta = n as f64 * PI / 4.0;
        let coarse = &simulate(&posture(theta, 1e-3)).unwrap()[0];
        let fine = &simulate(&posture(theta, 1e-4)).unwrap()[0];
        let end = until_one_millimetre(coarse);
        let (tc, tf) = (coarse.samples.get("t").unwrap(), fine.samples.get("t").unwrap());
        let (xc, yc) = (coarse.samples.get("x").unwrap(), coarse.samples.get("y").unwrap());
        let (xf, yf) = (fine.samples.get("x").unwrap(), fine.samples.get("y").unwrap());
        for k in 0..end {
            assert!((tc[k] - tf[k]).abs() < 1e-9, "both record every 10 ms");
            let gap = f64::hypot(xc[k] - xf[k], yc[k] - yf[k]);
            assert!(gap < 1e-6, "n = {n}, t = {}: gap {gap:e}", tc[k]);
        }
    }
}

#[test]
fn z2_follows_its_closed_form_sinh_z2_decays_exponentially() {
    // z2' = -k2 tanh z2 exactly under (8), so sinh z2(t) = sinh z2(0) exp(-k2 t).
    let run = &simulate(&posture(PI, 1e-3)).unwrap()[0];
    let k2 = run.summary.gains.unwrap().k2;
    let (t, z2) = (run.samples.get("t").unwrap(), run.samples.get("z2").unwrap());
    assert!((z2[0] - 2.0 * PI).abs() < 1e-12);
    for k in (0..t.len()).step_by(100) {
        let expected = ((2.0 * PI).sinh() * (-k2 * t[k]).exp()).asinh();
        assert!((z2[k] - expected).abs() < 1e-8, "t = {}: {} vs {expected}", t[k], z2[k]);
    }
}
