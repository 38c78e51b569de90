//! Runs stepped two at a time in lockstep compute exactly what each computes alone: the
//! same samples, summaries and legs, bit for bit, for every task, controller and actuator.
#![allow(clippy::unwrap_used)]

use pathmanifold::document::Scenario;
use pathmanifold::{prepare, run, run_starts, Pose};

fn doc(json: &str) -> Scenario {
    serde_json::from_str(json).expect("valid scenario")
}

/// Each start run alone, one step at a time, against all of them through `run_starts`.
fn assert_lockstep_matches_alone(scenario: &Scenario) {
    let compiled = scenario.compile().unwrap();
    let (scene, options, starts) = (compiled.scene(), &compiled.options, compiled.poses().unwrap());
    let together = run_starts(scene, &starts, options);
    assert_eq!(together.len(), starts.len());
    for (i, (start, got)) in starts.iter().zip(together).enumerate() {
        let alone = run(scene, *start, options).unwrap();
        let got = got.unwrap();
        assert_eq!(got.summary, alone.summary, "start {i}: summary");
        assert_eq!(got.legs, alone.legs, "start {i}: legs");
        assert_eq!(got.samples.fingerprint(), alone.samples.fingerprint(), "start {i}: samples");
        assert_eq!(got.samples, alone.samples, "start {i}: samples");
        // And stepping by hand gives the same run.
        let mut sim = prepare(scene, *start, options).unwrap();
        while sim.step() {}
        assert_eq!(sim.into_run(), alone, "start {i}: stepped");
    }
}

#[test]
fn fig5_with_zones_and_intermediate_goals_is_the_same_in_lockstep() {
    let mut s = doc(include_str!("../../examples/fig5.json"));
    s.sim.dt = 0.01;
    s.sim.zones = true;
    s.task.intermediate_goals = Some(true);
    assert_lockstep_matches_alone(&s);
}

#[test]
fn intermediate_goal_detours_are_the_same_in_lockstep() {
    assert_lockstep_matches_alone(&doc(include_str!("../../examples/intermediate-goals.json")));
}

#[test]
fn tracking_with_substeps_and_capture_is_the_same_in_lockstep() {
    // Fig. 6: near the moving reference the steps split into substeps, then the run is captured.
    let mut s = doc(include_str!("../../examples/fig6.json"));
    s.sim.dt = 0.01;
    s.sim.duration = 30.0;
    assert_lockstep_matches_alone(&s);
}

#[test]
fn path_following_and_waypoints_are_the_same_in_lockstep() {
    assert_lockstep_matches_alone(&doc(include_str!("../../examples/path-following.json")));
    assert_lockstep_matches_alone(&doc(include_str!("../../examples/waypoints.json")));
}

#[test]
fn other_controllers_and_the_actuator_cascade_are_the_same_in_lockstep() {
    // Three starts: an odd count leaves one run to finish alone.
    let posture = r#"{ "type": "posture", "goal": { "x": 0, "y": 0, "heading": 0 } }"#;
    let arc = r#"{ "type": "trajectory", "speed": 0.1,
                   "path": { "type": "arc", "start": { "x": 0, "y": 0, "heading": 0 }, "curvature": 1 } }"#;
    for (task, controller) in [
        (arc, r#"{ "type": "kanayama" }"#),
        (arc, r#"{ "type": "kim_minor" }"#),
        (posture, r#"{ "type": "astolfi", "v_clamp": 0.5, "omega_clamp": 1.5 }"#),
        (posture, r#"{ "type": "aicardi" }"#),
        (posture, r#"{ "type": "park_kuipers" }"#),
        (posture, r#"{ "type": "kim_minor" }"#),
    ] {
        let json = format!(
            r#"{{ "task": {task}, "controller": {controller},
                 "actuator": {{ "type": "first_order", "tau_v": 0.2, "tau_omega": 0.1 }},
                 "starts": [ {{ "x": -1, "y": 0.5, "heading": 0 }}, {{ "x": 1.5, "y": -0.2, "heading": 2 }},
                             {{ "x": 0.3, "y": 1.2, "heading": -1 }} ],
                 "sim": {{ "dt": 0.01, "duration": 30 }} }}"#
        );
        assert_lockstep_matches_alone(&doc(&json));
    }
}

#[test]
fn a_bad_start_among_good_ones_loses_only_itself_in_lockstep() {
    let compiled = doc(include_str!("../../examples/fig5.json")).compile().unwrap();
    let (scene, options) = (compiled.scene(), &compiled.options);
    let mut starts = compiled.poses().unwrap();
    starts.insert(1, Pose::new(f64::NAN, 0.0, 0.0));
    let runs = run_starts(scene, &starts, options);
    assert_eq!(runs.len(), starts.len());
    assert_eq!(runs[1].as_ref().unwrap_err().field, "x");
    assert_eq!(runs[2].as_ref().unwrap(), &run(scene, starts[2], options).unwrap());
}
