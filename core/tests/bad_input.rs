//! Every bad input gets an error naming its field; nothing panics.
#![allow(clippy::unwrap_used)]

use pathmanifold::document::{simulate, Scenario, MAX_ROBOTS};
use pathmanifold::Error;

/// Parses like the CLI and the wasm layer do: serde errors carry the JSON path.
fn run(json: &str) -> Result<(), String> {
    let doc = Scenario::from_json(json).map_err(|e| e.to_string())?;
    simulate(&doc).map(|_| ()).map_err(|e: Error| e.to_string())
}

fn fails_naming(json: &str, field: &str) {
    match run(json) {
        Ok(()) => panic!("accepted: {json}"),
        Err(msg) => assert!(msg.starts_with(field), "error for {json}\n  was: {msg}\n  expected it to name {field}"),
    }
}

const START: &str = r#""starts": [ { "x": -2, "y": 0, "heading": 0 } ]"#;

#[test]
fn limits_must_be_positive_and_finite() {
    fails_naming(&format!(r#"{{ "limits": {{ "v_max": 0 }}, {START} }}"#), "limits.v_max");
    fails_naming(&format!(r#"{{ "limits": {{ "v_max": -1 }}, {START} }}"#), "limits.v_max");
    fails_naming(&format!(r#"{{ "limits": {{ "kappa_max": 0 }}, {START} }}"#), "limits.kappa_max");
    fails_naming(&format!(r#"{{ "limits": {{ "kappa_max": 1e400 }}, {START} }}"#), "limits.kappa_max");
    // Beyond nine orders of magnitude a run's products overflow (1 / 5e-324 is infinite).
    fails_naming(&format!(r#"{{ "limits": {{ "v_max": 1e308, "kappa_max": 5e-324 }}, {START} }}"#), "limits.v_max");
    fails_naming(&format!(r#"{{ "limits": {{ "kappa_max": 5e-324 }}, {START} }}"#), "limits.kappa_max");
    fails_naming(&format!(r#"{{ "limits": {{ "v_max": 2e9 }}, {START} }}"#), "limits.v_max");
    fails_naming(&format!(r#"{{ "limits": {{ "v_max": "fast" }}, {START} }}"#), "limits.v_max");
}

#[test]
fn unknown_fields_are_rejected_where_they_stand() {
    fails_naming(&format!(r#"{{ "limit": {{}}, {START} }}"#), "limit");
    fails_naming(&format!(r#"{{ "limits": {{ "vmax": 1 }}, {START} }}"#), "limits.vmax");
    fails_naming(&format!(r#"{{ "sim": {{ "step": 0.1 }}, {START} }}"#), "sim.step");
    fails_naming(r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0, "z": 1 } ] }"#, "starts[0].z");
    fails_naming(&format!(r#"{{ "task": {{ "type": "posture", "gaol": {{}} }}, {START} }}"#), "task.gaol");
    fails_naming(&format!(r#"{{ "task": {{ "type": "dance" }}, {START} }}"#), "task.type");
    fails_naming(&format!(r#"{{ "controller": {{ "type": "pid" }}, {START} }}"#), "controller.type");
    fails_naming(&format!(r#"{{ "task": {{ "type": "posture", "speed": 0.1 }}, {START} }}"#), "task.speed");
    fails_naming(&format!(r#"{{ "actuator": {{ "tau_v": 0.1 }}, {START} }}"#), "actuator.tau_v");
    fails_naming(&format!(r#"{{ "task": {{ "type": "trajectory", "speed": 0.1 }}, {START} }}"#), "task.path");
    fails_naming(
        &format!(r#"{{ "task": {{ "type": "trajectory", "path": {{ "type": "arc" }}, "speed": 0.1 }}, {START} }}"#),
        "task.path.curvature",
    );
    fails_naming(
        &format!(r#"{{ "task": {{ "type": "trajectory", "path": {{ "type": "line" }} }}, {START} }}"#),
        "task.speed",
    );
}

#[test]
fn starts_must_be_complete_finite_and_off_the_goal() {
    fails_naming(r#"{ "starts": [] }"#, "starts");
    fails_naming(r#"{ }"#, "starts");
    fails_naming(r#"{ "starts": [ { "x": 1, "y": 0 } ] }"#, "starts[0].heading");
    fails_naming(r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 }, { "e": 1, "theta": 0 } ] }"#, "starts[1].alpha");
    fails_naming(r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0, "e": 1 } ] }"#, "starts[0]");
    fails_naming(r#"{ "starts": [ {} ] }"#, "starts[0]");
    fails_naming(r#"{ "starts": [ { "x": 0, "y": 0, "heading": 1 } ] }"#, "starts[0].x");
    fails_naming(r#"{ "starts": [ { "e": 0, "theta": 0, "alpha": 0 } ] }"#, "starts[0].e");
    fails_naming(r#"{ "starts": [ { "e": -1, "theta": 0, "alpha": 0 } ] }"#, "starts[0].e");
    fails_naming(r#"{ "starts": [ { "x": 1, "y": null, "heading": 0 } ] }"#, "starts[0].y");
}

#[test]
fn a_start_that_is_not_finite_loses_only_itself() {
    // JavaScript's non-finite numbers arrive as the texts "NaN", "Infinity", "-Infinity"
    // (JSON cannot carry them): such a start was an error of the whole document, and the
    // good runs beside it were lost.
    for (field, text) in [("x", "NaN"), ("heading", "Infinity"), ("e", "-Infinity"), ("alpha", "NaN")] {
        let start = if ["e", "theta", "alpha"].contains(&field) {
            let mut f = serde_json::json!({ "e": 1, "theta": 0.5, "alpha": 0.2 });
            f[field] = serde_json::Value::from(text);
            f
        } else {
            let mut f = serde_json::json!({ "x": 1, "y": 0.5, "heading": 0 });
            f[field] = serde_json::Value::from(text);
            f
        };
        let doc = serde_json::json!({ "starts": [ { "x": -2, "y": 0, "heading": 0 }, start ] }).to_string();
        let groups = pathmanifold::document::simulate_groups(&Scenario::from_json(&doc).unwrap()).unwrap();
        assert!(groups[0].runs[0].is_ok(), "{field}: the good start runs");
        let e = groups[0].runs[1].as_ref().unwrap_err();
        assert_eq!(e.to_string(), format!("starts[1].{field}: not finite ({text})"));
    }
    // Any other text is still a type error of the document.
    fails_naming(
        r#"{ "starts": [ { "x": "nan", "y": 0, "heading": 0 } ] }"#,
        "starts[0].x: expected a number, got the text",
    );
}

#[test]
fn a_controller_label_that_is_empty_is_refused() {
    // An empty label gave an empty CSV controller column and an unnamed group.
    for label in ["", "  "] {
        let doc = format!(r#"{{ "controllers": [ {{ "type": "kim_minor", "label": "{label}" }} ], {START} }}"#);
        fails_naming(&doc, "controllers[0].label: empty");
    }
}

#[test]
fn too_many_robots_is_an_error_not_a_hang() {
    let starts = vec![r#"{ "x": 1, "y": 1, "heading": 0 }"#; MAX_ROBOTS + 1].join(",");
    fails_naming(&format!(r#"{{ "starts": [{starts}] }}"#), "starts");
}

#[test]
fn a_recording_too_large_for_memory_over_all_runs_is_an_error() {
    // 1000 robots for an hour at dt = 10 ms, recording every 2nd step: 180 002 samples per
    // run is within the per-run cap, 180 M in all is not.
    let starts = vec![r#"{ "x": 1, "y": 1, "heading": 0 }"#; MAX_ROBOTS].join(",");
    let sim = r#""sim": { "dt": 0.01, "duration": 3600, "record_every": 2 }"#;
    fails_naming(&format!(r#"{{ {sim}, "starts": [{starts}] }}"#), "sim.record_every");
    // The same robots with a recording that fits are accepted (compiled, not run here).
    let fits = r#""sim": { "dt": 0.01, "duration": 60, "record_every": 2 }"#;
    let doc: Scenario = serde_json::from_str(&format!(r#"{{ {fits}, "starts": [{starts}] }}"#)).unwrap();
    assert!(doc.compile().is_ok());
    // Compare mode multiplies: 8 controllers of 600 robots for 60 s recording every step.
    let starts = vec![r#"{ "x": 1, "y": 1, "heading": 0 }"#; 600].join(",");
    let controllers = [r#"{ "type": "kim_minor" }"#; 8].join(",");
    let every = r#""sim": { "dt": 0.01, "duration": 60, "record_every": 1 }"#;
    fails_naming(
        &format!(r#"{{ {every}, "controllers": [{controllers}], "starts": [{starts}] }}"#),
        "sim.record_every",
    );
}

/// `n` robots at (1, 1) with integration settings `sim` (`"sim": { ... }`, or empty).
fn robots(n: usize, sim: &str) -> Scenario {
    let starts = vec![r#"{ "x": 1, "y": 1, "heading": 0 }"#; n].join(",");
    let sim = if sim.is_empty() { String::new() } else { format!("{sim}, ") };
    serde_json::from_str(&format!(r#"{{ {sim}"starts": [{starts}] }}"#)).unwrap()
}

#[test]
fn a_request_that_runs_the_first_starts_bounds_their_recording_and_the_documents_robots() {
    // 700 robots of a 60 s run at 10 ms recording every step: 4.2 M samples in all, over
    // the bound; the page's lab runs the first 200 (1.2 M), which fit. The document's own
    // bound on robots still holds for all of them.
    let doc = robots(700, r#""sim": { "dt": 0.01, "duration": 60, "record_every": 1 }"#);
    assert_eq!(doc.compile().map(|_| ()).unwrap_err().field, "sim.record_every");
    let first = doc.compile_first(200).unwrap();
    assert_eq!(first.starts.len(), 200);
    let doc = robots(MAX_ROBOTS + 1, "");
    assert_eq!(doc.compile_first(200).map(|_| ()).unwrap_err().field, "starts");
    assert_eq!(doc.compile_scene().map(|_| ()).unwrap_err().field, "starts");
}

#[test]
fn a_request_for_the_scene_alone_does_not_count_the_documents_recordings() {
    // Found on the page: a 1000-robot share link of 90 s runs (the waypoints preset's) runs
    // its first 200 robots, but drawing its reference path compiled all 1000 recordings,
    // over the bound, and the page failed to open. The scene's requests (the reference,
    // maps) run none of the document's starts.
    let doc = robots(1000, r#""sim": { "dt": 0.01, "duration": 90, "record_every": 2 }"#);
    assert_eq!(doc.compile().map(|_| ()).unwrap_err().field, "sim.record_every");
    let scene = doc.compile_scene().unwrap();
    assert!(scene.starts.is_empty());
    assert_eq!(scene.scene().sim().duration, 90.0);
}

#[test]
fn sim_settings_are_range_checked() {
    fails_naming(&format!(r#"{{ "sim": {{ "dt": 0 }}, {START} }}"#), "sim.dt");
    fails_naming(&format!(r#"{{ "sim": {{ "dt": 0.5 }}, {START} }}"#), "sim.dt");
    fails_naming(&format!(r#"{{ "sim": {{ "dt": 1e-6 }}, {START} }}"#), "sim.dt");
    fails_naming(&format!(r#"{{ "sim": {{ "duration": -1 }}, {START} }}"#), "sim.duration");
    fails_naming(&format!(r#"{{ "sim": {{ "duration": 1e9 }}, {START} }}"#), "sim.duration");
    fails_naming(&format!(r#"{{ "sim": {{ "dt": 1e-5, "duration": 3000 }}, {START} }}"#), "sim.duration");
    fails_naming(&format!(r#"{{ "sim": {{ "stop_distance": 0 }}, {START} }}"#), "sim.stop_distance");
    fails_naming(&format!(r#"{{ "sim": {{ "record_every": 0 }}, {START} }}"#), "sim.record_every");
    fails_naming(&format!(r#"{{ "sim": {{ "record_every": 1, "duration": 3600 }}, {START} }}"#), "sim.record_every");
    fails_naming(&format!(r#"{{ "sim": {{ "record_every": -3 }}, {START} }}"#), "sim.record_every");
}

#[test]
fn gains_and_radius_overrides_are_checked() {
    fails_naming(&format!(r#"{{ "controller": {{ "type": "kim_minor", "k1": 0 }}, {START} }}"#), "controller.k1");
    fails_naming(&format!(r#"{{ "controller": {{ "type": "kim_minor", "k2": -2 }}, {START} }}"#), "controller.k2");
    fails_naming(
        &format!(r#"{{ "controller": {{ "type": "kim_minor", "radius": 0.2 }}, {START} }}"#),
        "controller.radius",
    );
}

#[test]
fn references_are_checked() {
    let traj = |path: &str, speed: f64| {
        format!(r#"{{ "task": {{ "type": "trajectory", "path": {path}, "speed": {speed} }}, {START} }}"#)
    };
    fails_naming(&traj(r#"{ "type": "arc", "curvature": 4 }"#, 0.1), "task.path.curvature");
    fails_naming(&traj(r#"{ "type": "line" }"#, 0.5), "task.speed");
    fails_naming(&traj(r#"{ "type": "line" }"#, -0.1), "task.speed");
    fails_naming(&traj(r#"{ "type": "waypoints", "points": [] }"#, 0.1), "task.path.points");
    fails_naming(&traj(r#"{ "type": "waypoints", "points": [[0, 0]] }"#, 0.1), "task.path.points");
    fails_naming(&traj(r#"{ "type": "waypoints", "points": [[0, 0], [1, 0], [1, 0]] }"#, 0.1), "task.path.points[2]");
    fails_naming(
        &traj(r#"{ "type": "waypoints", "points": [[0, 0], [0.1, 0], [0.1, 0.1]] }"#, 0.1),
        "task.path.points[1]",
    );
    fails_naming(
        &traj(r#"{ "type": "waypoints", "points": [[0, 0], [1, 0]], "radius": 0.1 }"#, 0.1),
        "task.path.radius",
    );
    fails_naming(&traj(r#"{ "type": "waypoints", "points": [[0, 0], [1]] }"#, 0.1), "task.path.points[1]");
    // kappa_des so close to the limit at that speed that the rule's k2 vanishes.
    fails_naming(
        r#"{ "limits": { "v_max": 0.5, "kappa_max": 3 }, "task": { "type": "path", "path": { "type": "line" }, "speed": 0.2, "wait_distance": 0 }, "starts": [ { "x": -1, "y": 0, "heading": 0 } ] }"#,
        "task.wait_distance",
    );
}

#[test]
fn actuator_time_constants_are_checked() {
    fails_naming(&format!(r#"{{ "actuator": {{ "type": "first_order", "tau_v": 0 }}, {START} }}"#), "actuator.tau_v");
    // RK4's fixed step must resolve the lag; the adaptive integrator resolves one shorter
    // than dt, down to Integrator::MIN_LAG.
    fails_naming(
        &format!(
            r#"{{ "actuator": {{ "type": "first_order", "tau_omega": 0.005 }}, "sim": {{ "integrator": "rk4", "dt": 0.01 }}, {START} }}"#
        ),
        "actuator.tau_omega",
    );
    run(&format!(
        r#"{{ "actuator": {{ "type": "first_order", "tau_omega": 0.005 }}, "sim": {{ "duration": 5, "dt": 0.01 }}, {START} }}"#
    ))
    .expect("adaptive resolves a lag shorter than dt");
    run(&format!(
        r#"{{ "actuator": {{ "type": "first_order", "tau_omega": 0.0001 }}, "sim": {{ "integrator": "rk4", "dt": 0.0001, "duration": 5 }}, {START} }}"#
    ))
    .expect("rk4 resolves a lag as short as dt");
    // Far shorter lags (down to the smallest float) are refused by name, not integrated
    // into nonsense.
    for tau in ["0.0001", "1e-50", "5e-324"] {
        fails_naming(
            &format!(
                r#"{{ "actuator": {{ "type": "first_order", "tau_v": {tau} }}, "sim": {{ "dt": 0.01 }}, {START} }}"#
            ),
            "actuator.tau_v",
        );
        fails_naming(
            &format!(r#"{{ "actuator": {{ "type": "steering", "tau_kappa": {tau} }}, {START} }}"#),
            "actuator.tau_kappa",
        );
    }
    fails_naming(
        &format!(r#"{{ "actuator": {{ "type": "steering", "tau_kappa": -1 }}, {START} }}"#),
        "actuator.tau_kappa",
    );
    fails_naming(
        &format!(r#"{{ "actuator": {{ "type": "steering", "tau_omega": 0.1 }}, {START} }}"#),
        "actuator.tau_omega",
    );
    fails_naming(&format!(r#"{{ "actuator": {{ "type": "first_order", "kappa0": 1 }}, {START} }}"#), "actuator.kappa0");
}

#[test]
fn the_actuated_state_starts_within_the_limits() {
    // The paper's limits: v_max = 0.5 m/s, kappa_max = 3 1/m, so a turn rate of 1.5 rad/s.
    fails_naming(&format!(r#"{{ "actuator": {{ "type": "first_order", "v0": 1e308 }}, {START} }}"#), "actuator.v0");
    fails_naming(&format!(r#"{{ "actuator": {{ "type": "first_order", "v0": -0.51 }}, {START} }}"#), "actuator.v0");
    fails_naming(
        &format!(r#"{{ "actuator": {{ "type": "first_order", "omega0": 1.6 }}, {START} }}"#),
        "actuator.omega0",
    );
    fails_naming(&format!(r#"{{ "actuator": {{ "type": "steering", "kappa0": 3.5 }}, {START} }}"#), "actuator.kappa0");
    run(&format!(
        r#"{{ "actuator": {{ "type": "steering", "v0": -0.5, "kappa0": -3 }}, "sim": {{ "duration": 5 }}, {START} }}"#
    ))
    .expect("the limits themselves are allowed");
    let message = Scenario::from_json(&format!(r#"{{ "actuator": {{ "type": "first_order", "v0": 2 }}, {START} }}"#))
        .unwrap()
        .compile()
        .unwrap_err()
        .message;
    assert!(message.contains("limits.v_max = 0.5"), "the message names the limit: {message}");
}

#[test]
fn a_valid_document_with_every_block_runs() {
    run(&format!(
        r#"{{ "name": "all blocks", "limits": {{ "v_max": 0.5, "kappa_max": 3 }}, "task": {{ "type": "posture", "goal": {{ "x": 0, "y": 0, "heading": 0 }} }},
             {START}, "controller": {{ "type": "kim_minor", "k1": null, "k2": null, "radius": null }},
             "actuator": {{ "type": "ideal" }}, "sim": {{ "dt": 0.001, "duration": 60, "stop_distance": 0.001, "record_every": 10 }} }}"#
    ))
    .expect("runs");
}

#[test]
fn absurd_but_valid_values_get_a_warning_naming_the_field_and_its_kind() {
    let kinds = |json: &str| -> Vec<(String, &'static str)> {
        Scenario::from_json(json)
            .unwrap()
            .compile()
            .unwrap()
            .warnings
            .into_iter()
            .map(|w| (w.field, w.kind.name()))
            .collect()
    };
    let warned = |json: &str| -> Vec<String> { kinds(json).into_iter().map(|(field, _)| field).collect() };
    assert!(warned(&format!(r#"{{ {START} }}"#)).is_empty(), "the paper's settings are usual");
    assert_eq!(warned(&format!(r#"{{ "limits": {{ "kappa_max": 1e-9 }}, {START} }}"#)), ["limits.kappa_max"]);
    assert_eq!(warned(&format!(r#"{{ "controller": {{ "k2": 1000 }}, {START} }}"#)), ["controller.k2"]);
    assert_eq!(
        warned(&format!(r#"{{ "controllers": [ {{}}, {{ "type": "kim_minor", "k2": 1000 }} ], {START} }}"#)),
        ["controllers[1].k2"]
    );
    assert_eq!(warned(&format!(r#"{{ "sim": {{ "tolerance": 1e-4 }}, {START} }}"#)), ["sim.tolerance"]);
    // k1 past the paper's rule v_max - v_des lets |v| pass v_max (a review: k1 = 5 drove every
    // robot at about 5 m/s); the rule's own value is usual.
    assert_eq!(warned(&format!(r#"{{ "controller": {{ "k1": 5 }}, {START} }}"#)), ["controller.k1"]);
    assert!(warned(&format!(r#"{{ "controller": {{ "k1": 0.5 }}, {START} }}"#)).is_empty());
    let moving = r#""task": { "type": "trajectory", "path": { "type": "line" }, "speed": 0.2 }"#;
    assert!(warned(&format!(r#"{{ {moving}, "controller": {{ "k1": 0.3 }}, {START} }}"#)).is_empty());
    let fast = Scenario::from_json(&format!(r#"{{ {moving}, "controller": {{ "k1": 0.4 }}, {START} }}"#))
        .unwrap()
        .compile()
        .unwrap();
    assert_eq!(fast.warnings[0].field, "controller.k1");
    assert!(fast.warnings[0].message.contains("more than v_max - v_des = 0.3 m/s"), "{}", fast.warnings[0].message);
    assert_eq!(warned(&format!(r#"{{ "limits": {{ "v_max": 20 }}, {START} }}"#)), ["limits.v_max"]);
    // Kanayama's law stands still beside a path's waiting reference (found by a review: it
    // never moved, next to a Kim-Minor run that converged from the same start).
    let path = r#""task": { "type": "path", "path": { "type": "line" }, "speed": 0.25, "wait_distance": 0.5 }"#;
    assert_eq!(
        warned(&format!(
            r#"{{ {path}, "controllers": [ {{ "type": "kim_minor" }}, {{ "type": "kanayama" }} ], {START} }}"#
        )),
        ["controllers[1].type"]
    );
    // A reference turning close to kappa_max leaves nothing to correct with (found by a review:
    // Fig. 6 at kappa_des = 2.9 peaked at 1e4 to 1e5 1/m, unwarned); the paper's 1 of 3 is usual.
    let arc = |k: f64| {
        format!(r#""task": {{ "type": "trajectory", "path": {{ "type": "arc", "curvature": {k} }}, "speed": 0.1 }}"#)
    };
    assert!(warned(&format!(r#"{{ {}, {START} }}"#, arc(1.0))).is_empty());
    assert!(warned(&format!(r#"{{ {}, {START} }}"#, arc(-2.0))).is_empty());
    assert_eq!(warned(&format!(r#"{{ {}, {START} }}"#, arc(-2.9))), ["task.path.curvature"]);
    let corners = r#""task": { "type": "path", "path": { "type": "waypoints", "points": [[0, 0], [3, 0], [3, 3]], "radius": 0.4 }, "speed": 0.1 }"#;
    assert_eq!(warned(&format!(r#"{{ {corners}, {START} }}"#)), ["task.path.radius"]);
    // Each kind, as a caller asks for one (the page's κmax note, for a tight reference).
    for (json, kind) in [
        (format!(r#"{{ "limits": {{ "kappa_max": 1e-9 }}, {START} }}"#), "far_limit"),
        (format!(r#"{{ "limits": {{ "v_max": 20 }}, {START} }}"#), "far_limit"),
        (format!(r#"{{ {}, {START} }}"#, arc(-2.9)), "tight_reference"),
        (format!(r#"{{ {corners}, {START} }}"#), "tight_reference"),
        (format!(r#"{{ "controller": {{ "k1": 100 }}, {START} }}"#), "fast_gain"),
        (format!(r#"{{ "controller": {{ "k2": 1000 }}, {START} }}"#), "fast_gain"),
        (format!(r#"{{ {path}, "controller": {{ "type": "kanayama" }}, {START} }}"#), "idle_controller"),
        (format!(r#"{{ "sim": {{ "tolerance": 1e-4 }}, {START} }}"#), "coarse_integration"),
        (format!(r#"{{ "sim": {{ "integrator": "rk4", "dt": 0.05 }}, {START} }}"#), "coarse_integration"),
        (format!(r#"{{ "sim": {{ "stop_distance": 0.1 }}, {START} }}"#), "loose_stop"),
    ] {
        let got = kinds(&json);
        assert_eq!(got.len(), 1, "{json}: {got:?}");
        assert_eq!(got[0].1, kind, "{json}");
    }
}

#[test]
fn a_type_that_is_not_a_name_says_what_it_got_from_text_and_from_a_value() {
    for (json, message) in [
        (r#"{ "task": { "type": null }, "starts": [] }"#, "task.type: expected a name, got null"),
        (r#"{ "controller": { "type": 3 }, "starts": [] }"#, "controller.type: expected a name, got the number 3"),
        (r#"{ "sim": { "integrator": ["rk4"] }, "starts": [] }"#, "sim.integrator: expected a name, got a list"),
        (
            r#"{ "actuator": { "type": "lagged" }, "starts": [] }"#,
            "actuator.type: unknown variant `lagged`, expected one of",
        ),
        (
            r#"{ "task": { "type": "path", "path": { "type": "waypoints", "points": [[0, 0], [1, 0, 2]] } }, "starts": [] }"#,
            "task.path.points[1]: invalid length 3, expected a point [x, y] (m)",
        ),
    ] {
        let from_text = Scenario::from_json(json).unwrap_err().to_string();
        let value =
            serde_path_to_error::deserialize::<_, Scenario>(serde_json::from_str::<serde_json::Value>(json).unwrap());
        let e = value.unwrap_err();
        let path = e.path().to_string();
        let from_value = format!("{path}: {}", e.into_inner());
        assert!(from_text.starts_with(message), "{json}: {from_text}");
        assert!(from_value.starts_with(message), "{json}: {from_value}");
    }
}

#[test]
fn a_radius_typed_as_the_six_digits_a_field_shows_is_one_over_kappa_max() {
    // Found by a review: the lab shows the default radius 1/3 m as 0.333333; typed back, it
    // was refused as "below 1 / limits.kappa_max = 0.3333 m".
    let fig = |controller: &str, path: &str| {
        let json = format!(
            r#"{{ "controller": {{ "type": "kim_minor" {controller} }},
                 "task": {{ "type": "trajectory", "speed": 0.1, "path": {{ "type": "waypoints", "points": [[0, 0], [2, 0], [2, 2]] {path} }} }},
                 "starts": [ {{ "x": -0.5, "y": 0.3, "heading": 0 }} ], "sim": {{ "duration": 20 }} }}"#
        );
        simulate(&Scenario::from_json(&json).unwrap()).map(|runs| runs[0].samples.fingerprint())
    };
    let exact = fig(r#", "radius": 0.3333333333333333"#, r#", "radius": 0.3333333333333333"#).unwrap();
    assert_eq!(fig(r#", "radius": 0.333333"#, r#", "radius": 0.333333"#).unwrap(), exact, "the same run as 1/3");
    assert_eq!(fig("", r#", "radius": 0.3333333333333333"#).unwrap(), exact, "the default manifold radius is 1/3");
    // Five digits are a radius 1e-5 too tight, and the message tells the two apart.
    let e = fig(r#", "radius": 0.33333"#, "").unwrap_err();
    assert_eq!(e.field, "controller.radius");
    assert!(e.message.starts_with("0.33333 m is below 1 / limits.kappa_max = 0.333333 m"), "{}", e.message);
    let e = fig("", r#", "radius": 0.33333"#).unwrap_err();
    assert_eq!(
        (e.field.as_str(), e.message.as_str()),
        ("task.path.radius", "0.33333 m is tighter than 1 / limits.kappa_max = 0.333333 m")
    );
}
