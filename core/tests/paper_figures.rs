//! The paper's Fig. 5 (posture regulation) and Fig. 6 (trajectory tracking), as checks, on
//! both integrators: every check runs the example with `rk4` and with `adaptive`.
#![allow(clippy::unwrap_used)]

use core::f64::consts::{FRAC_PI_4, PI};
use pathmanifold::document::{simulate, IntegratorKind, Scenario};
use pathmanifold::{Circle, Run, Zone};

/// Names the integrator of a failing check (when its loop panics).
struct Case(IntegratorKind);

impl Drop for Case {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("  (with the {:?} integrator)", self.0);
        }
    }
}

/// Both integrators, each check runs on.
const INTEGRATORS: [IntegratorKind; 2] = [IntegratorKind::Rk4, IntegratorKind::Adaptive];

fn load(name: &str, integrator: IntegratorKind) -> Scenario {
    let path = format!("{}/../examples/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("example scenario exists");
    let mut doc: Scenario = serde_json::from_str(&text).expect("example scenario parses");
    doc.sim.integrator = Some(integrator);
    doc
}

/// Fig. 5's eight runs, with each integrator.
fn fig5s() -> Vec<(IntegratorKind, Vec<Run>)> {
    INTEGRATORS
        .map(|i| {
            let runs = simulate(&load("fig5.json", i)).expect("fig5 runs");
            assert_eq!(runs.len(), 8);
            (i, runs)
        })
        .to_vec()
}

fn series<'a>(run: &'a Run, name: &str) -> &'a [f64] {
    run.samples.get(name).expect("series exists")
}

#[test]
fn fig5_every_orientation_converges_within_one_millimetre() {
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);
        for (i, run) in runs.iter().enumerate() {
            let s = &run.summary;
            assert!(s.converged, "start {i} did not converge: {s:?}");
            assert!(s.final_e < 1e-3, "start {i}: final e {}", s.final_e);
            assert!(s.time.is_some_and(|t| t < 60.0), "start {i}: time {:?}", s.time);
        }
    }
}

#[test]
fn fig5_speed_never_exceeds_v_max_and_only_forward() {
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);
        for (i, run) in runs.iter().enumerate() {
            assert!(run.summary.max_v <= 0.5, "start {i}: max v {}", run.summary.max_v);
            assert_eq!(run.summary.violations.v, 0);
            assert!(series(run, "v").iter().all(|&v| v >= 0.0), "start {i} reversed");
        }
    }
}

#[test]
fn fig5_paths_for_plus_and_minus_theta_mirror_about_x_axis() {
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);

        // starts are n pi/4 for n = -3..=4; pair n with -n.
        for n in 1..=3 {
            let (minus, plus) = (&runs[3 - n], &runs[3 + n]);
            assert_eq!(minus.summary.circle, Circle::II);
            assert_eq!(plus.summary.circle, Circle::I);
            let (xm, ym, xp, yp) = (series(minus, "x"), series(minus, "y"), series(plus, "x"), series(plus, "y"));
            assert_eq!(xm.len(), xp.len(), "n = {n}: same number of samples");
            for k in 0..xm.len() {
                assert!((xm[k] - xp[k]).abs() < 1e-9 && (ym[k] + yp[k]).abs() < 1e-9, "n = {n}, sample {k}");
            }
        }
    }
}

#[test]
fn fig5_worst_case_theta_pi_matches_reference_figure() {
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);

        let run = &runs[7];
        let (x, y, kappa, theta) = (series(run, "x"), series(run, "y"), series(run, "kappa"), series(run, "theta"));
        // Read off docs/paper/fig5-reference.png (computed independently from the equations).
        let max_y = y.iter().cloned().fold(f64::MIN, f64::max);
        let min_y = y.iter().cloned().fold(f64::MAX, f64::min);
        let max_x = x.iter().cloned().fold(f64::MIN, f64::max);
        assert!((max_y - 0.97).abs() < 0.05, "max y {max_y}");
        assert!((min_y + 1.47).abs() < 0.05, "min y {min_y}");
        assert!((max_x - 2.56).abs() < 0.05, "max x {max_x}");
        assert!((kappa[0] - 1.44).abs() < 0.02, "kappa(0) {}", kappa[0]);
        assert!((kappa[kappa.len() - 1] + 1.38).abs() < 0.02, "final kappa {}", kappa[kappa.len() - 1]);
        let peak_theta = theta.iter().cloned().fold(f64::MIN, f64::max);
        assert!((peak_theta - 3.61).abs() < 0.03, "theta must leave (-pi, pi]: peak {peak_theta}");
        let t = run.summary.time.expect("converged");
        assert!((t - 42.8).abs() < 1.0, "time {t}");
        assert!(run.summary.max_abs_kappa < 3.0, "worst case keeps the curvature bound: {}", run.summary.max_abs_kappa);
        assert!((run.summary.gains.unwrap().k2 - 1.5 * (0.5f64).tanh()).abs() < 1e-12);
    }
}

#[test]
fn fig5_theta_half_pi_commands_over_kappa_max_only_at_the_start() {
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);
        // docs/scenario.md, *The paper's traps*, the jump at t = 0: the ideal actuator's command
        // at t = 0 exceeds kappa_max.

        for run in [&runs[1], &runs[5]] {
            let (k, t) = (series(run, "kappa_cmd"), series(run, "t"));
            assert!((k[0].abs() - 3.18).abs() < 0.01, "kappa(0) = {}", k[0]);
            assert_eq!(k[0].abs(), run.summary.max_abs_kappa, "the peak is the jump at t = 0");
            let over: Vec<f64> = (0..k.len()).filter(|&i| k[i].abs() > 3.0).map(|i| t[i]).collect();
            assert!(over.iter().all(|&t| t < 2.0), "only the initial transient exceeds the bound: {over:?}");
            assert!(run.summary.violations.kappa > 0);
        }
    }
}

#[test]
fn fig5_straight_start_drives_straight() {
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);

        let run = &runs[3];
        assert_eq!(run.summary.max_abs_kappa, 0.0);
        assert!((run.summary.path_length - 1.999).abs() < 1e-3);
        assert_eq!(run.summary.zone, Some(Zone::One));
        assert!(
            (series(run, "theta")[0] - 0.0).abs() < 1e-15
                && (series(runs.last().unwrap(), "theta")[0] - PI).abs() < 1e-15
        );
        let _ = FRAC_PI_4;
    }
}

#[test]
fn fig5_once_z2_is_0_each_robot_drives_its_own_circle_wider_than_the_manifold() {
    // With v_r = 0 and z2 = 0 (alpha = -theta), (1) gives de/dt = -v cos(theta) and
    // dz1/dt = -v cos(theta) z1 / e: z1 / e stays fixed, so the robot keeps to the circle
    // through R tangent to R's heading that it is on, of radius e / (2 |sin theta|), and
    // |kappa| = 2 |sin theta| / e. It never reaches the manifold circle (where v = 0); with
    // z1 > 0 its circle is the wider one, |kappa| below kappa_max = 1 / r (the preset note
    // quotes robot 0's 1.79 1/m).
    for (integrator, runs) in fig5s() {
        let _case = Case(integrator);
        for (i, run) in runs.iter().enumerate() {
            let [e, theta, z1, z2, kappa] = ["e", "theta", "z1", "z2", "kappa_cmd"].map(|name| series(run, name));
            let on: Vec<usize> = (0..e.len()).filter(|&k| z2[k].abs() < 1e-3 && e[k] > 1e-2).collect();
            assert!(on.len() > 100, "robot {i}: {} samples with z2 = 0", on.len());
            let ratios: Vec<f64> = on.iter().map(|&k| z1[k] / e[k]).collect();
            let (lo, hi) = ratios.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &r| (lo.min(r), hi.max(r)));
            assert!(lo > 0.0 && hi / lo - 1.0 < 1e-2, "robot {i}: z1 / e from {lo} to {hi}");
            for &k in &on {
                let circle = 2.0 * theta[k].sin().abs() / e[k];
                assert!((kappa[k].abs() - circle).abs() <= 0.02 * circle, "robot {i} at t = {}", series(run, "t")[k]);
                assert!(kappa[k].abs() < 3.0, "robot {i}: |kappa| {} within kappa_max on its circle", kappa[k]);
            }
        }
        let last = |run: &Run| series(run, "kappa_cmd").last().unwrap().abs();
        assert!((last(&runs[0]) - 1.785).abs() < 0.01, "robot 0 ends at |kappa| = {}", last(&runs[0]));
    }
}

/// Fig. 6's three runs, with each integrator.
fn fig6s() -> Vec<(IntegratorKind, Vec<Run>)> {
    INTEGRATORS
        .map(|i| {
            let runs = simulate(&load("fig6.json", i)).expect("fig6 runs");
            assert_eq!(runs.len(), 3);
            (i, runs)
        })
        .to_vec()
}

#[test]
fn fig6_q1_q3_converge_and_track_v_des_and_kappa_des() {
    for (integrator, runs) in fig6s() {
        let _case = Case(integrator);
        for (i, run) in runs.iter().enumerate() {
            let s = &run.summary;
            assert!(s.converged, "Q{}: {s:?}", i + 1);
            let (t, v, kappa, e) = (series(run, "t"), series(run, "v"), series(run, "kappa"), series(run, "e"));
            let late: Vec<usize> = (0..t.len()).filter(|&k| t[k] >= 20.0).collect();
            assert!(late.iter().all(|&k| (v[k] - 0.1).abs() < 2e-3), "Q{}: v -> v_des", i + 1);
            assert!(late.iter().all(|&k| (kappa[k] - 1.0).abs() < 1e-2), "Q{}: kappa -> kappa_des", i + 1);
            assert!(s.max_v <= 0.5 && s.violations.v == 0 && s.violations.kappa == 0);
            // e(40 s) about 1e-5 m in the reference figure.
            let k40 = t.iter().position(|&t| t >= 39.0).expect("40 s simulated");
            assert!(e[k40] < 3e-5 && e[k40] > 5e-6, "Q{}: e(39 s) = {}", i + 1, e[k40]);
        }
    }
}

#[test]
fn fig6_measured_rate_matches_reference_slope() {
    for (integrator, runs) in fig6s() {
        let _case = Case(integrator);
        for run in &runs {
            let rate = run.summary.rate.expect("rate fitted");
            assert!((rate - 0.267).abs() < 0.02, "rate {rate}");
        }
    }
}

#[test]
fn fig6_initial_curvature_commands_match_reference_figure() {
    for (integrator, runs) in fig6s() {
        let _case = Case(integrator);

        let k0: Vec<f64> = runs.iter().map(|r| series(r, "kappa")[0]).collect();
        assert!((k0[0] + 1.58).abs() < 0.02, "{k0:?}");
        assert!((k0[1] + 0.35).abs() < 0.02, "{k0:?}");
        assert!((k0[2] - 0.68).abs() < 0.05, "{k0:?}");
    }
}
