//! Compare mode and basin maps: several controllers from the same starts, and sweeps
//! whose cells agree with individual runs.
#![allow(clippy::unwrap_used)]

use pathmanifold::analysis::{sweep, Cell, Resolution};
use pathmanifold::document::{simulate, simulate_groups, Scenario, StartDoc};
use pathmanifold::glam::DVec2;
use pathmanifold::{Budget, Grid, Pose, Simulation};

fn doc(json: &str) -> Scenario {
    serde_json::from_str(json).expect("valid scenario")
}

fn compare() -> Scenario {
    doc(include_str!("../../examples/compare.json"))
}

#[test]
fn compare_mode_runs_every_controller_from_the_same_starts() {
    let groups: Vec<(String, &str, Vec<pathmanifold::Run>)> = simulate_groups(&compare())
        .unwrap()
        .into_iter()
        .map(|g| (g.label, g.controller, g.runs.into_iter().map(Result::unwrap).collect()))
        .collect();
    let names: Vec<&str> = groups.iter().map(|g| g.1).collect();
    assert_eq!(names, ["kim_minor", "aicardi", "astolfi", "park_kuipers"]);
    for (label, controller, runs) in &groups {
        assert_eq!(runs.len(), 3, "{label}");
        assert!(runs.iter().all(|r| r.summary.controller == *controller));
        let x0: Vec<f64> = runs.iter().map(|r| r.samples.get("x").unwrap()[0]).collect();
        let first: Vec<f64> = groups[0].2.iter().map(|r| r.samples.get("x").unwrap()[0]).collect();
        assert_eq!(x0, first, "same starts");
    }
    // The first group is what a single-controller scenario gives.
    let mut single = compare();
    single.controllers = None;
    let alone = simulate(&single).unwrap();
    assert_eq!(alone, groups[0].2);
    // Kim-Minor alone keeps the speed limit; the textbook gains of Aicardi do not.
    assert!(groups[0].2.iter().all(|r| r.summary.max_v <= 0.5));
    assert!(groups[1].2.iter().any(|r| r.summary.max_v > 0.5));
    assert!(groups[1].2.iter().all(|r| r.summary.gains.is_none()));
}

#[test]
fn a_bad_start_does_not_lose_the_good_runs() {
    let mut d = compare();
    d.starts.insert(1, StartDoc::pose(0.0, 0.0, 0.0)); // at the goal
    d.starts.push(StartDoc { x: Some(1.0), ..Default::default() }); // incomplete
    let groups = simulate_groups(&d).unwrap();
    let full = simulate_groups(&compare()).unwrap();
    for (g, f) in groups.iter().zip(&full) {
        assert_eq!(g.runs.len(), 5);
        let errors: Vec<String> = g.errors().map(|e| e.to_string()).collect();
        assert_eq!(errors.len(), 2, "{errors:?}");
        assert!(errors[0].starts_with("starts[1].x: the start is at the reference point"), "{}", errors[0]);
        assert!(errors[1].starts_with("starts[4].y: missing"), "{}", errors[1]);
        let good: Vec<&pathmanifold::Run> = g.ok_runs().map(|(_, r)| r).collect();
        let expected: Vec<&pathmanifold::Run> = f.ok_runs().map(|(_, r)| r).collect();
        assert_eq!(good, expected, "the valid runs are exactly those of the scenario without the bad starts");
        assert_eq!(g.ok_runs().map(|(i, _)| i).collect::<Vec<_>>(), [0, 2, 3]);
    }
    // The strict entry point still rejects the request, naming the first bad start.
    assert!(simulate(&d).unwrap_err().to_string().starts_with("starts[1].x"));
}

#[test]
fn compare_mode_bad_input_names_the_controller() {
    let fails = |json: &str, field: &str| {
        let e = match Scenario::from_json(json) {
            Err(e) => e,
            Ok(d) => simulate_groups(&d).expect_err(json),
        };
        assert!(e.to_string().starts_with(field), "{json}: {e}");
    };
    let start = r#""starts": [ { "x": -1, "y": 0, "heading": 0 } ]"#;
    fails(&format!(r#"{{ {start}, "controller": {{}}, "controllers": [ {{}} ] }}"#), "controllers");
    fails(&format!(r#"{{ {start}, "controllers": [] }}"#), "controllers");
    fails(
        &format!(r#"{{ {start}, "controllers": [ {{}}, {{ "type": "astolfi", "k_beta": 1 }} ] }}"#),
        "controllers[1].k_beta",
    );
    fails(&format!(r#"{{ {start}, "controllers": [ {{ "type": "aicardi", "k1": 1 }} ] }}"#), "controllers[0].k1");
    fails(&format!(r#"{{ {start}, "controller": {{ "type": "kanayama" }} }}"#), "controller.type");
    fails(
        &format!(r#"{{ {start}, "controller": {{ "type": "park_kuipers", "v_linear_max": -1 }} }}"#),
        "controller.v_linear_max",
    );
    fails(&format!(r#"{{ {start}, "controller": {{ "type": "pid" }} }}"#), "controller.type");
    let many = ["{}"; 9].join(",");
    fails(&format!(r#"{{ {start}, "controllers": [{many}] }}"#), "controllers");
    fails(
        &format!(r#"{{ {start}, "controllers": [ {{ "label": "a" }}, {{ "type": "aicardi", "label": "a" }} ] }}"#),
        "controllers[1].label",
    );
}

#[test]
fn unlabelled_controllers_of_one_type_are_numbered_and_csv_quotes_labels() {
    let start = r#""starts": [ { "x": -1, "y": 0, "heading": 0 } ]"#;
    let two = doc(&format!(
        r#"{{ {start}, "sim": {{ "duration": 1 }}, "controllers": [ {{ "k1": 0.2 }}, {{ "k1": 0.4 }}, {{ "type": "aicardi", "label": "a, \"b\"\nc" }}, {{}} ] }}"#
    ));
    let groups = pathmanifold::document::run_groups(&two.compile().unwrap()).unwrap();
    let labels: Vec<&str> = groups.iter().map(|g| g.label.as_str()).collect();
    assert_eq!(labels, ["kim_minor", "kim_minor 2", "a, \"b\"\nc", "kim_minor 3"]);
    let text = pathmanifold::document::csv(&groups);
    let header = text.lines().next().unwrap().split(',').count();
    // The label's comma, quotes and line break stay inside its quoted field.
    assert!(text.contains("\n\"a, \"\"b\"\"\nc\",0,"), "{}", &text[..200]);
    for line in text.lines().filter(|l| l.starts_with("kim_minor")) {
        assert_eq!(line.split(',').count(), header, "{line}");
    }
}

#[test]
fn kanayama_tracks_the_fig6_arc() {
    let mut d = doc(include_str!("../../examples/fig6.json"));
    d.controller = Some(serde_json::from_str(r#"{ "type": "kanayama" }"#).unwrap());
    for run in simulate(&d).unwrap() {
        assert!(run.summary.converged, "{:?}", run.summary);
        assert!((run.samples.get("v").unwrap().last().unwrap() - 0.1).abs() < 1e-6);
    }
}

#[test]
fn sweep_cells_match_individual_runs() {
    let compiled = compare().compile().unwrap();
    let grid = Grid { min: DVec2::new(-1.5, -1.0), step: DVec2::new(1.5, 1.0), nx: 3, ny: 3 };
    let headings = [0.0, 2.0];
    for (_, scene) in &compiled.scenes {
        let cells = sweep(scene, &grid, &headings, Resolution::Exact, &Budget::unlimited()).unwrap();
        assert_eq!(cells.len(), 18);
        let mut k = 0;
        for j in 0..3 {
            for i in 0..3 {
                for &h in &headings {
                    let (x, y) = (-1.5 + 1.5 * i as f64, -1.0 + j as f64);
                    let cell = cells[k];
                    k += 1;
                    if x == 0.0 && y == 0.0 {
                        assert_eq!(cell, None, "the goal cell");
                        assert_eq!(Cell::code(None), 0);
                        continue;
                    }
                    let cell = cell.unwrap();
                    let run = Simulation::new(scene, Pose::new(x, y, h)).unwrap().run();
                    assert_eq!((cell.x, cell.y, cell.heading), (x, y, h));
                    assert_eq!(cell.converged, run.summary.converged);
                    assert_eq!(cell.time, run.summary.time);
                    assert_eq!(cell.max_abs_kappa, run.summary.max_abs_kappa);
                    assert_eq!(cell.max_v, run.summary.max_v);
                    let limits = scene.limits();
                    let within = run.summary.max_v <= limits.v_max * (1.0 + 1e-9)
                        && run.summary.max_abs_kappa <= limits.kappa_max * 1.1;
                    assert_eq!(cell.within_limits, within);
                    let code = match (run.summary.converged, within) {
                        (true, true) => 1,
                        (true, false) => 2,
                        (false, _) => 3,
                    };
                    assert_eq!(Cell::code(Some(&cell)), code, "cell ({x}, {y}, {h})");
                }
            }
        }
    }
}

#[test]
fn sweep_rejects_empty_and_oversized_grids() {
    let compiled = compare().compile().unwrap();
    let grid = |n| Grid { min: DVec2::ZERO, step: DVec2::ONE, nx: n, ny: n };
    let scene = compiled.scene();
    assert!(sweep(scene, &grid(0), &[0.0], Resolution::Exact, &Budget::unlimited()).is_err());
    assert!(sweep(scene, &grid(300), &[0.0], Resolution::Exact, &Budget::unlimited()).is_err());
    assert!(sweep(scene, &grid(2), &[f64::NAN], Resolution::Exact, &Budget::unlimited()).is_err());
}
