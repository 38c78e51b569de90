//! The capture guard (docs/scenario.md, *The singularity at e = 0*): below 1 % of
//! `stop_distance` a tracking or following run rides with its reference R at the law's
//! equilibrium command, moving along R's heading. Only a robot headed along R may be
//! captured: one that reaches R turned away from it (the law backing it into R) is not
//! converged, and riding would slide it sideways, which a unicycle cannot do; nor is one
//! backed into R headed along it, whose speed riding would flip. Both integrators follow the
//! same rule, for a crossing of the guard and for a start inside it.
#![allow(clippy::unwrap_used)]

use pathmanifold::glam::DVec2;
use pathmanifold::{wrap, Integrator, Limits, Path, Pose, Run, Scene, SimConfig, Simulation, Task};

/// The capture guard's heading tolerance (rad), as documented.
const CAPTURE_HEADING: f64 = 0.01;

const RK4: Integrator = Integrator::Rk4;
const ADAPTIVE: Integrator = Integrator::Adaptive { tolerance: 1e-10 };

fn run(limits: Limits, task: Task, start: Pose, duration: f64, integrator: Integrator) -> Run {
    let sim = SimConfig { dt: 0.001, duration, record_every: 10, integrator, ..SimConfig::default() };
    let scene = Scene::builder(task).limits(limits).sim(sim).build().unwrap();
    Simulation::new(&scene, start).unwrap().run()
}

/// Every sample from the capture on has the robot headed along R (within the tolerance).
fn assert_rides_headed_along_r(run: &Run, what: &str) {
    let Some(at) = run.summary.captured_at else { return };
    let s = &run.samples;
    let (t, heading, reference) = (s.get("t").unwrap(), s.get("heading").unwrap(), s.get("ref_heading").unwrap());
    for i in (0..t.len()).filter(|&i| t[i] >= at) {
        let off = wrap(heading[i] - reference[i]);
        assert!(off.abs() <= CAPTURE_HEADING, "{what}: captured at {at} s, at t = {} s turned {off} rad from R", t[i]);
    }
}

#[test]
fn a_robot_backed_into_its_reference_turned_away_from_it_is_not_captured() {
    // Found by a review: the law backs this robot into R at v = -0.237 m/s; the adaptive
    // integrator located the guard there and captured it 1.870 rad off R's heading, and the
    // run "converged" at 3.58 s riding sideways at 0.143 m/s for the rest of it.
    let limits = Limits { v_max: 0.4, kappa_max: 2.0 };
    let task = Task::Trajectory { path: Path::arc(Pose::new(1.0, 1.0, 1.0), -0.8), speed: 0.15 };
    for integrator in [ADAPTIVE, RK4] {
        let r = run(limits, task.clone(), Pose::new(1.5, 1.5, -2.0), 20.0, integrator);
        assert_rides_headed_along_r(&r, &format!("{integrator:?}"));
    }
    let r = run(limits, task, Pose::new(1.5, 1.5, -2.0), 20.0, ADAPTIVE);
    assert_eq!(r.summary.captured_at, None, "{:?}", r.summary);
    assert!(!r.summary.converged, "{:?}", r.summary);
}

#[test]
fn a_robot_passing_through_its_reference_head_on_is_captured_only_headed_along_it() {
    // A line at 0.2 m/s, the robot driven backwards into R from the polar start (e, theta,
    // alpha) = (1.15531, -3.12836, -0.16384): the adaptive integrator captured it 0.73 rad
    // off R's heading at 4.49 s, where RK4 (which checks the guard at its steps' starts)
    // went on through R.
    let limits = Limits { v_max: 0.5, kappa_max: 3.0 };
    let line = Pose::new(0.3, -0.2, 0.4);
    let task = Task::Trajectory { path: Path::line(line), speed: 0.2 };
    let (e, theta, alpha): (f64, f64, f64) = (1.155_31, -3.128_36, -0.163_84);
    let start = Pose {
        position: line.to_world(DVec2::new(-e * theta.cos(), -e * theta.sin())),
        heading: line.heading + theta - alpha,
    };
    for integrator in [ADAPTIVE, RK4] {
        let r = run(limits, task.clone(), start, 60.0, integrator);
        assert_rides_headed_along_r(&r, &format!("{integrator:?}"));
        let at = r.summary.captured_at.expect("captured once it has converged");
        assert!(at > 4.6, "{integrator:?}: captured at {at} s, as the robot passed through R");
    }
}

#[test]
fn a_robot_backed_into_its_reference_headed_along_it_is_not_captured() {
    // Found by a review of the heading rule: an arc of 2 1/m at 0.2 m/s from the polar
    // start (0.5, -1.75, -0.5). The law backs the robot into R headed along it; the adaptive
    // integrator captured it at 4.25 s driving at -0.215 m/s, its speed flipped to +0.2.
    let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 2.0), speed: 0.2 };
    let (e, theta, alpha): (f64, f64, f64) = (0.5, -1.75, -0.5);
    let start = Pose::new(-e * theta.cos(), -e * theta.sin(), theta - alpha);
    for integrator in [ADAPTIVE, RK4] {
        let r = run(Limits::PAPER, task.clone(), start, 30.0, integrator);
        assert_eq!(r.summary.captured_at, None, "{integrator:?}: {:?}", r.summary);
    }
}

#[test]
fn rk4_holds_the_bearing_only_for_a_run_the_guard_may_take() {
    // An arc of 3 1/m at 0.3 m/s, stop_distance 0.5 m (a guard of 5 mm): RK4 held the bearing
    // below the guard for a run it then refused to capture, and integrated it on that stale
    // bearing (never captured, e 0.43 m, |kappa| 1.6e5); both integrators now capture it at
    // the same instant.
    let limits = Limits { v_max: 0.5, kappa_max: 3.0 };
    let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 3.0), speed: 0.3 };
    let theta: f64 = -0.2618;
    let start = Pose::new(-0.5 * theta.cos(), -0.5 * theta.sin(), theta);
    let at = |integrator: Integrator| {
        let sim = SimConfig { dt: 0.001, duration: 20.0, stop_distance: 0.5, integrator, ..SimConfig::default() };
        let scene = Scene::builder(task.clone()).limits(limits).sim(sim).build().unwrap();
        let r = Simulation::new(&scene, start).unwrap().run();
        assert!(r.summary.converged && r.summary.final_e < 0.01, "{integrator:?}: {:?}", r.summary);
        r.summary.captured_at.expect("captured")
    };
    let (rk4, adaptive) = (at(RK4), at(ADAPTIVE));
    assert!((rk4 - adaptive).abs() < 0.01, "captured at {rk4} s (RK4) and {adaptive} s (adaptive)");
}

#[test]
fn a_start_within_the_guard_is_captured_by_both_integrators_when_headed_along_its_reference() {
    // Fig. 6's arc, polar starts 5 um from R (the guard is 10 um): headed along R (theta =
    // alpha) the run rides from t = 0 with either integrator (the adaptive one never captured
    // a start inside the guard); turned 3.1 rad from R (theta = 3.1, alpha = 0) neither
    // captures it (RK4 did, and slid it backwards along the arc).
    let limits = Limits::PAPER;
    let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
    let polar = |e: f64, theta: f64, alpha: f64| Pose::new(-e * theta.cos(), -e * theta.sin(), theta - alpha);
    for integrator in [ADAPTIVE, RK4] {
        for (theta, alpha) in [(0.0, 0.0), (1.5, 1.5)] {
            let r = run(limits, task.clone(), polar(5e-6, theta, alpha), 10.0, integrator);
            assert_eq!(r.summary.captured_at, Some(0.0), "{integrator:?} theta {theta}: {:?}", r.summary);
            assert!(r.summary.converged, "{integrator:?} theta {theta}: {:?}", r.summary);
            assert_rides_headed_along_r(&r, &format!("{integrator:?} theta {theta}"));
        }
        let r = run(limits, task.clone(), polar(5e-6, 3.1, 0.0), 10.0, integrator);
        assert_rides_headed_along_r(&r, &format!("{integrator:?} turned away"));
        assert_ne!(r.summary.captured_at, Some(0.0), "{integrator:?} turned away: {:?}", r.summary);
    }
}
