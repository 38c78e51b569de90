//! One law, three tasks: path following, waypoint tracking, cascaded actuators, zones and
//! intermediate goals.
#![allow(clippy::unwrap_used)]

use core::f64::consts::PI;
use pathmanifold::analysis::{classify, ZoneCheck};
use pathmanifold::document::{simulate, Scenario};
use pathmanifold::glam::DVec2;
use pathmanifold::{Budget, Limits, Path, Pose, Scene, SimConfig, Simulation, Task, Zone};

fn scenario(json: &str) -> Scenario {
    serde_json::from_str(json).expect("valid scenario")
}

#[test]
fn path_following_converges_onto_the_line_and_drives_at_speed() {
    let doc = scenario(
        r#"{ "task": { "type": "path", "path": { "type": "line", "start": { "x": 0, "y": 0, "heading": 0 } }, "speed": 0.2 },
             "starts": [ { "x": -1.0, "y": 0.8, "heading": 0.5 }, { "x": 0.5, "y": -1.5, "heading": 3.0 } ],
             "sim": { "duration": 80 } }"#,
    );
    for run in simulate(&doc).unwrap() {
        assert!(run.summary.converged, "{:?}", run.summary);
        let (y, v) = (run.samples.get("y").unwrap(), run.samples.get("v").unwrap());
        assert!(y.last().unwrap().abs() < 1e-3, "on the line");
        assert!((v.last().unwrap() - 0.2).abs() < 1e-3, "at the path speed");
        assert!(run.summary.max_v <= 0.5);
    }
}

#[test]
fn path_following_reference_waits_for_a_far_robot() {
    let doc = scenario(
        r#"{ "task": { "type": "path", "path": { "type": "line" }, "speed": 0.2, "wait_distance": 1.0 },
             "starts": [ { "x": -3, "y": 0, "heading": 0 } ], "sim": { "duration": 2, "record_every": 1 } }"#,
    );
    let run = &simulate(&doc).unwrap()[0];
    let ref_x = run.samples.get("ref_x").unwrap();
    assert!(ref_x.iter().all(|&x| x == 0.0), "the reference does not move while e > wait_distance");
}

/// The page's path-following preset (www/js/scenario.js) at wait distance `d_w`: each run's
/// (time to converge, path length, peak |v|).
fn path_preset(d_w: f64) -> Vec<(f64, f64, f64)> {
    let doc = scenario(&format!(
        r#"{{ "limits": {{ "v_max": 0.5, "kappa_max": 3 }},
             "task": {{ "type": "path", "path": {{ "type": "line", "start": {{ "x": 0, "y": 0, "heading": 0 }} }}, "speed": 0.2, "wait_distance": {d_w} }},
             "starts": [ {{ "x": -2, "y": 0.8, "heading": 0 }}, {{ "x": -1.5, "y": -1, "heading": 0.8 }}, {{ "x": -2.5, "y": 0.2, "heading": -1 }} ],
             "sim": {{ "dt": 0.01, "record_every": 2, "stop_distance": 0.001, "tolerance": 1e-8, "duration": 40 }} }}"#
    ));
    simulate(&doc).unwrap().iter().map(|r| (r.summary.time.unwrap(), r.summary.path_length, r.summary.max_v)).collect()
}

/// What the page's path-following note tells a student to compare (lessons.js): a reference
/// that waits spares the robots the chase (a shorter path, slower), at about the same time
/// to converge; one that keeps its timetable (a wait distance of 100 m) is chased near v_max.
#[test]
fn a_waiting_reference_spares_the_chase_a_timetable_makes_the_robots_race() {
    let (waits, timetable) = (path_preset(0.1), path_preset(100.0));
    for ((t0, len0, v0), (t1, len1, v1)) in waits.into_iter().zip(timetable) {
        assert!(len0 < 0.7 * len1, "a third shorter: {len0} m against {len1} m");
        assert!(v0 < 0.65 * v1 && v0 < 0.3 && v1 > 0.42, "a little over half the speed: {v0} m/s against {v1} m/s");
        assert!((t0 - t1).abs() < 3.0, "and about as long: {t0} s against {t1} s");
    }
}

#[test]
fn trajectory_on_waypoints_ends_as_posture_regulation_at_the_last_point() {
    let doc = scenario(
        r#"{ "task": { "type": "trajectory", "speed": 0.15,
                       "path": { "type": "waypoints", "points": [[0,0],[2,0],[2,2],[0,2]] } },
             "starts": [ { "x": -0.5, "y": -0.3, "heading": 0 } ], "sim": { "duration": 120 } }"#,
    );
    let run = &simulate(&doc).unwrap()[0];
    assert!(run.summary.converged, "{:?}", run.summary);
    let (x, y) = (run.samples.get("x").unwrap(), run.samples.get("y").unwrap());
    assert!(f64::hypot(x.last().unwrap() - 0.0, y.last().unwrap() - 2.0) < 1e-3);
    assert!(run.summary.duration < 120.0, "stops once the reference has stopped and the robot arrived");
    assert_eq!(run.summary.violations.v, 0);
}

#[test]
fn cascaded_actuator_starts_at_rest_and_reports_actual_apart_from_commanded() {
    let doc = scenario(
        r#"{ "starts": [ { "e": 2, "theta": 1.5707963267948966, "alpha": 1.5707963267948966 } ],
             "actuator": { "type": "first_order", "tau_v": 0.3, "tau_omega": 0.3 } }"#,
    );
    let run = &simulate(&doc).unwrap()[0];
    let s = &run.summary;
    assert!(s.converged);
    let (v, v_cmd) = (run.samples.get("v").unwrap(), run.samples.get("v_cmd").unwrap());
    assert_eq!(v[0], 0.0, "the robot starts at rest");
    assert!(v_cmd[0] > 0.4, "while the law commands full speed");
    assert!(s.max_v_actual <= s.max_v + 1e-12);
    assert_ne!(s.max_abs_kappa, s.max_abs_kappa_actual);
}

#[test]
fn zone_three_is_inside_the_manifold_circles() {
    let limits = Limits::PAPER;
    let goal = Pose::new(0.0, 0.0, 0.0);
    let check = ZoneCheck::default();
    // Centre of Circle I (0, -r) and II (0, r) with r = 1/3.
    for y in [-1.0 / 3.0, 1.0 / 3.0, 0.2, -0.5] {
        let p = Pose::new(0.0, y, 0.0);
        assert_eq!(
            classify(&limits, 1.0 / 3.0, &p, &goal, &check, &Budget::unlimited()).unwrap(),
            Zone::Three,
            "y = {y}"
        );
    }
}

#[test]
fn far_start_behind_goal_is_zone_one_near_start_beside_it_is_not() {
    let limits = Limits::PAPER;
    let goal = Pose::new(0.0, 0.0, 0.0);
    let check = ZoneCheck::default();
    assert_eq!(
        classify(&limits, 1.0 / 3.0, &Pose::new(-2.0, 0.0, 0.0), &goal, &check, &Budget::unlimited()).unwrap(),
        Zone::One
    );
    assert_eq!(
        classify(&limits, 1.0 / 3.0, &Pose::new(0.3, 0.75, 0.0), &goal, &check, &Budget::unlimited()).unwrap(),
        Zone::Two
    );
}

#[test]
fn zone_three_start_gets_an_intermediate_goal_and_every_leg_keeps_the_bound() {
    let doc = scenario(r#"{ "starts": [ { "x": 0.05, "y": 0.25, "heading": 1.0 } ] }"#);
    let run = &simulate(&doc).unwrap()[0];
    assert_eq!(run.summary.zone, Some(Zone::Three));
    assert_eq!(run.legs.len(), 2, "{:?}", run.legs);
    assert!(run.legs[0].intermediate && !run.legs[1].intermediate);
    assert!(run.summary.converged);
    assert!(run.summary.max_abs_kappa <= 3.0 * 1.1, "{}", run.summary.max_abs_kappa);
    let direct = scenario(
        r#"{ "task": { "type": "posture", "intermediate_goals": false }, "starts": [ { "x": 0.05, "y": 0.25, "heading": 1.0 } ] }"#,
    );
    let direct = &simulate(&direct).unwrap()[0];
    assert!(
        direct.summary.max_abs_kappa > 3.3,
        "without the detour the bound breaks: {}",
        direct.summary.max_abs_kappa
    );
}

#[test]
fn a_posture_start_already_within_the_stop_distance_stops_at_once_without_a_detour() {
    // Found by a review: 0.5 mm from the goal (stop distance 1 mm by default) a start lies
    // inside its manifold circle (Zone 3), and three of these four drove out 7.2-7.9 m to an
    // intermediate goal and back, commanding |kappa| up to 3.21 1/m.
    let doc = scenario(
        r#"{ "starts": [ { "x": 0.0005, "y": 0, "heading": 0 }, { "x": -0.0005, "y": 0, "heading": 0 },
                         { "x": 0, "y": 0.0005, "heading": 0 }, { "x": 0.0005, "y": 0, "heading": 0.5 } ] }"#,
    );
    for (i, run) in simulate(&doc).unwrap().iter().enumerate() {
        let s = &run.summary;
        assert_eq!(run.legs.len(), 1, "start {i}: {:?}", run.legs);
        assert!(s.converged && s.time == Some(0.0) && s.path_length == 0.0, "start {i}: {s:?}");
    }
}

#[test]
fn the_reference_motion_at_a_sample_time_is_how_the_recorded_reference_moves() {
    // Task::motion_at_time (what the law panel substitutes for v_r, omega_r) against the
    // recorded reference: its heading turns at omega_r along waypoints (trajectory), and it
    // advances at v_r, slowed by the robot's distance, along a line (path following).
    let wp = Path::waypoints(&[DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.0, 2.0)], 2.0 / 3.0).unwrap();
    let tasks = [
        Task::Trajectory { path: wp, speed: 0.15 },
        Task::PathFollowing { path: Path::line(Pose::new(0.0, 0.0, 0.0)), speed: 0.2, wait_distance: 1.0 },
    ];
    for task in tasks {
        let sim = SimConfig { dt: 0.01, duration: 30.0, record_every: 1, ..SimConfig::default() };
        let scene = Scene::builder(task.clone()).sim(sim).build().unwrap();
        let run = Simulation::new(&scene, Pose::new(-1.0, 0.6, 0.0)).unwrap().run();
        let get = |n: &str| run.samples.get(n).unwrap();
        let (t, e, rx, ry, rh) = (get("t"), get("e"), get("ref_x"), get("ref_y"), get("ref_heading"));
        let mut checked = 0;
        for i in 0..t.len() - 1 {
            let (a, b) = (task.motion_at_time(t[i], e[i]).unwrap(), task.motion_at_time(t[i + 1], e[i + 1]).unwrap());
            if (a.omega_r - b.omega_r).abs() > 1e-12 || (a.v_r - b.v_r).abs() > 0.01 {
                continue; // a fillet begins or ends between the two samples, or the path does
            }
            let h = t[i + 1] - t[i];
            let turn = (rh[i + 1] - rh[i]) / h;
            let speed = ((rx[i + 1] - rx[i]).powi(2) + (ry[i + 1] - ry[i]).powi(2)).sqrt() / h;
            assert!(
                (turn - a.omega_r).abs() < 1e-9,
                "{task:?} at t = {}: turns at {turn}, omega_r {}",
                t[i],
                a.omega_r
            );
            assert!(
                (speed - 0.5 * (a.v_r + b.v_r)).abs() < 1e-4,
                "{task:?} at t = {}: {speed} m/s, v_r {}",
                t[i],
                a.v_r
            );
            checked += 1;
        }
        assert!(checked > 2500, "{task:?}: {checked} intervals");
    }
    let far = Task::PathFollowing {
        path: Path::waypoints(&[DVec2::ZERO, DVec2::X], 0.5).unwrap(),
        speed: 0.2,
        wait_distance: 1.0,
    };
    assert_eq!(far.motion_at_time(1.0, 0.5), None, "along waypoints, how far R has come depends on the run");
}

#[test]
fn stepping_by_hand_equals_run() {
    let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
    let scene = Scene::builder(task)
        .limits(Limits::PAPER)
        .sim(SimConfig { duration: 5.0, ..SimConfig::default() })
        .build()
        .unwrap();
    let start = Pose::new(-0.5, 0.1, 0.2);
    let whole = Simulation::new(&scene, start).unwrap().run();
    let mut sim = Simulation::new(&scene, start).unwrap();
    while sim.step() {}
    assert!(sim.is_done() && (sim.time() - 5.0).abs() < 1e-9);
    assert_eq!(sim.into_run(), whole);
}

#[test]
fn heading_given_with_extra_turns_gives_the_same_run() {
    let a = scenario(r#"{ "starts": [ { "x": 1, "y": 1, "heading": 0.5 } ], "sim": { "duration": 10 } }"#);
    let mut b = a.clone();
    b.starts[0].heading = Some(0.5 + 4.0 * PI);
    let (ra, rb) = (&simulate(&a).unwrap()[0], &simulate(&b).unwrap()[0]);
    let (xa, xb) = (ra.samples.get("x").unwrap(), rb.samples.get("x").unwrap());
    assert!(xa.iter().zip(xb).all(|(p, q)| (p - q).abs() < 1e-12));
}

/// Fig. 5 with an actuator: the peaks of the commanded and the actual curvature.
fn fig5_kappa_peaks(actuator: &str) -> Vec<(f64, f64)> {
    let mut doc = scenario(include_str!("../../examples/fig5.json"));
    doc.actuator = serde_json::from_str(actuator).unwrap();
    doc.sim.zones = false;
    doc.task.intermediate_goals = Some(false);
    simulate(&doc).unwrap().iter().map(|r| (r.summary.max_abs_kappa, r.summary.max_abs_kappa_actual)).collect()
}

#[test]
fn equal_first_order_lags_keep_the_curvature_jump_at_the_start() {
    // v and omega lag alike, so their ratio jumps with the command: the robot's actual
    // curvature reaches the commanded 3.18 1/m at theta(0) = pi/2 as with an ideal actuator.
    let peaks = fig5_kappa_peaks(r#"{ "type": "first_order", "tau_v": 0.1, "tau_omega": 0.1 }"#);
    assert!((peaks[5].1 - 3.18).abs() < 0.01, "{:?}", peaks[5]);
}

#[test]
fn a_steering_lag_keeps_the_actual_curvature_within_kappa_max() {
    // A car-like robot's steering follows the commanded curvature with a 0.3 s lag: the
    // command still jumps to 3.18 1/m at t = 0, the robot's curvature stays below 3 1/m on
    // all eight Fig. 5 starts. A 0.1 s lag is too quick for that (3.13 1/m).
    let peaks = fig5_kappa_peaks(r#"{ "type": "steering", "tau_v": 0.1, "tau_kappa": 0.3 }"#);
    for (i, (cmd, actual)) in peaks.iter().enumerate() {
        assert!(*actual < 3.0, "start {i}: actual {actual}");
        if i == 1 || i == 5 {
            assert!((cmd - 3.18).abs() < 0.01 && *actual > 2.95, "start {i}: {cmd} {actual}");
        }
    }
    let quick = fig5_kappa_peaks(r#"{ "type": "steering", "tau_v": 0.1, "tau_kappa": 0.1 }"#);
    assert!(quick[5].1 > 3.1, "{:?}", quick[5]);
}

/// Fig. 6's arc at `speed` (m/s) for `duration` (s), the page's tolerance.
fn fig6(speed: f64, duration: f64) -> Vec<pathmanifold::Run> {
    let doc = scenario(&format!(
        r#"{{ "limits": {{ "v_max": 0.5, "kappa_max": 3 }},
             "task": {{ "type": "trajectory", "path": {{ "type": "arc", "curvature": 1.0 }}, "speed": {speed} }},
             "starts": [ {{ "e": 0.5, "theta": -0.2617993877991494, "alpha": 0 }}, {{ "e": 0.5, "theta": 0, "alpha": 0 }},
                         {{ "e": 0.5, "theta": 0.2617993877991494, "alpha": 0 }} ],
             "sim": {{ "dt": 0.01, "record_every": 2, "stop_distance": 0.001, "tolerance": 1e-8, "duration": {duration} }} }}"#
    ));
    simulate(&doc).unwrap()
}

#[test]
fn a_run_cut_short_by_its_duration_while_still_closing_in_says_so() {
    // Found by a review: following the Fig. 6 note's "raise v_des towards v_max", every run
    // read "not converged" in 40 s, with no word that they were still arriving.
    for run in fig6(0.45, 40.0) {
        let s = &run.summary;
        assert!(!s.converged && s.closing_in, "out of time, still closing in: {s:?}");
    }
    for run in fig6(0.45, 300.0) {
        let s = &run.summary;
        assert!(s.converged && !s.closing_in, "given the time, it arrives (after about 250 s): {s:?}");
        assert!(s.time.unwrap() > 200.0 && s.time.unwrap() < 300.0, "{s:?}");
    }
}

#[test]
fn a_robot_standing_still_or_stopped_early_is_not_closing_in() {
    // Kanayama's law beside a reference that waits for it: neither moves, and no longer
    // duration would help (core warns of the pairing).
    let doc = scenario(
        r#"{ "task": { "type": "path", "path": { "type": "line" }, "speed": 0.2, "wait_distance": 0.1 },
             "controller": { "type": "kanayama" },
             "starts": [ { "x": -2, "y": 0.8, "heading": 0 } ], "sim": { "duration": 40 } }"#,
    );
    let s = &simulate(&doc).unwrap()[0].summary;
    assert!(!s.converged && !s.closing_in, "standing still: {s:?}");
    // A tracking run that converged runs on to its duration: converged, not closing in.
    for run in fig6(0.1, 40.0) {
        assert!(run.summary.converged && !run.summary.closing_in, "{:?}", run.summary);
    }
    // A posture run stopped early by its arrival neither.
    let doc = scenario(r#"{ "starts": [ { "x": -2, "y": 0, "heading": 0 } ], "sim": { "duration": 60 } }"#);
    let s = &simulate(&doc).unwrap()[0].summary;
    assert!(s.converged && s.duration < 60.0 && !s.closing_in, "{s:?}");
}

#[test]
fn a_run_out_of_time_on_its_way_to_an_intermediate_goal_is_not_closing_in_on_its_goal() {
    // Found by a review: its e and rate are measured to the intermediate goal, so "still
    // 0.05 m from the goal and closing in" would be wrong by the whole last leg.
    // (A Zone 3 start: in 25 s it has looped out and is closing in on its intermediate goal.)
    let doc = scenario(r#"{ "starts": [ { "x": 0.1, "y": 0.1, "heading": 1.5 } ], "sim": { "duration": 25 } }"#);
    let run = &simulate(&doc).unwrap()[0];
    assert!(run.legs.last().unwrap().intermediate, "stopped before the last leg: {:?}", run.legs);
    assert!(run.summary.rate.unwrap() > 0.1, "falling fast, towards the intermediate goal: {:?}", run.summary);
    assert!(!run.summary.converged && !run.summary.closing_in, "{:?}", run.summary);
}

#[test]
fn a_posture_start_inside_its_manifold_circle_is_not_closing_in() {
    // Zone 3 without intermediate goals: z1(0) < 0, and the law breaks the curvature bound
    // to get out (the page's κmax note says so); a longer duration is not the remedy, though
    // its error is falling when a short run ends.
    let doc = scenario(
        r#"{ "starts": [ { "x": 0.1, "y": 0.1, "heading": 1.5 } ],
             "task": { "intermediate_goals": false }, "sim": { "duration": 1 } }"#,
    );
    let run = &simulate(&doc).unwrap()[0];
    let s = &run.summary;
    assert!(run.samples.get("z1").unwrap()[0] < 0.0, "inside the circle");
    assert!(s.rate.unwrap() > 0.1, "falling: {s:?}");
    assert!(!s.converged && !s.closing_in, "{s:?}");
}
