//! The work budget and the integrator's limits: no input keeps a request busy for long
//! before it hears why.
#![allow(clippy::unwrap_used)]

use pathmanifold::analysis::{sweep, Resolution};
use pathmanifold::document::{run_groups, Scenario};
use pathmanifold::glam::DVec2;
use pathmanifold::{
    run, run_starts, Actuator, Budget, Command, ErrorKind, Grid, Integrator, Limits, Pose, RunOptions, Scene,
    SimConfig, Task,
};

fn scenario(json: &str) -> Scenario {
    Scenario::from_json(json).unwrap()
}

#[test]
fn a_request_past_its_budget_stops_with_a_named_error() {
    // Fig. 5's eight runs take about 6 k evaluations each, their zone checks more; allow 20 k.
    let mut compiled = scenario(include_str!("../../examples/fig5.json")).compile().unwrap();
    compiled.options.budget = 20_000;
    let e = run_groups(&compiled).unwrap_err();
    assert_eq!((e.kind, e.field.as_str()), (ErrorKind::Budget, "sim"));
    assert!(e.message.contains("more than 20000 law evaluations"), "{}", e.message);
    // The same with the default budget runs.
    compiled.options.budget = Budget::DEFAULT_LIMIT;
    assert!(run_groups(&compiled).is_ok());
}

#[test]
fn the_budget_stops_the_work_within_one_step_of_its_limit() {
    let sim = SimConfig { dt: 0.01, integrator: Integrator::Rk4, ..SimConfig::default() };
    let scene = Scene::builder(Task::Posture { goal: Pose::new(0.0, 0.0, 0.0) }).sim(sim).build().unwrap();
    let grid = Grid { min: DVec2::new(-2.0, -2.0), step: DVec2::splat(1.0), nx: 5, ny: 5 };
    let budget = Budget::new(50_000);
    let e = sweep(&scene, &grid, &[0.0], Resolution::Exact, &budget).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Budget);
    // Spent step by step: the work stops at the first lockstep pair past the limit (two
    // posture RK4 steps of four evaluations).
    assert!(budget.used() > 50_000 && budget.used() <= 50_008, "{}", budget.used());
    // With room enough the same map is made.
    assert_eq!(sweep(&scene, &grid, &[0.0], Resolution::Exact, &Budget::default()).unwrap().len(), 25);
}

#[test]
fn a_fixed_step_too_long_for_the_turn_rate_is_rejected_with_the_way_out() {
    // The paper's Fig. 5 with v_max = 1e6: RK4 cannot resolve a turn rate of 3e6 rad/s.
    let sim = SimConfig { dt: 0.01, integrator: Integrator::Rk4, ..SimConfig::default() };
    let fast = Limits { v_max: 1e6, kappa_max: 3.0 };
    let e = Scene::builder(Task::Posture { goal: Pose::new(0.0, 0.0, 0.0) }).limits(fast).sim(sim).build().unwrap_err();
    assert_eq!(e.field, "limits.v_max");
    assert!(e.message.contains("too fast for RK4") && e.message.contains("adaptive"), "{}", e.message);
    // A v_max a shorter step can resolve names sim.dt and the step it needs.
    let e = Scene::builder(Task::Posture { goal: Pose::new(0.0, 0.0, 0.0) })
        .limits(Limits { v_max: 500.0, kappa_max: 3.0 })
        .sim(sim)
        .build()
        .unwrap_err();
    assert_eq!(e.field, "sim.dt");
    assert!(e.message.contains("lower sim.dt to 1.67e-3 s"), "{}", e.message);
    // A product that overflows names the limit at fault.
    let e = Scene::builder(Task::Posture { goal: Pose::new(0.0, 0.0, 0.0) })
        .limits(Limits { v_max: 1e308, kappa_max: 3.0 })
        .build()
        .unwrap_err();
    assert_eq!(e.field, "limits.v_max");
}

#[test]
fn the_adaptive_integrator_answers_an_absurd_v_max_within_the_budget() {
    let sim = SimConfig { dt: 0.01, integrator: Integrator::Adaptive { tolerance: 1e-8 }, ..SimConfig::default() };
    let scene = Scene::builder(Task::Posture { goal: Pose::new(0.0, 0.0, 0.0) })
        .limits(Limits { v_max: 1e6, kappa_max: 3.0 })
        .sim(sim)
        .build()
        .unwrap();
    let starts = [Pose::new(2.0, 0.0, 0.0), Pose::new(-1.0, 1.0, 2.0)];
    for run in run_starts(&scene, &starts, &RunOptions::DIRECT) {
        // A bounded result, or the budget's error: never an unbounded amount of work.
        match run {
            Ok(run) => {
                assert!(run.summary.evaluations <= Budget::DEFAULT_LIMIT);
                assert!(run.samples.series().all(|(_, v)| v.iter().all(|x| x.is_finite())));
            }
            Err(e) => assert_eq!(e.kind, ErrorKind::Budget),
        }
    }
}

#[test]
fn a_request_that_cannot_fit_is_refused_before_it_starts() {
    // 1000 robots tracking an endless arc for half an hour at dt = 0.1 ms: 1.8e10 steps at least.
    let starts: Vec<String> =
        (0..1000).map(|i| format!(r#"{{ "x": {}, "y": -1, "heading": 0 }}"#, i as f64 * 0.01)).collect();
    let doc = scenario(&format!(
        r#"{{ "task": {{ "type": "trajectory", "path": {{ "type": "arc", "curvature": 1 }}, "speed": 0.1 }},
             "starts": [{}], "sim": {{ "dt": 0.0001, "duration": 1800, "record_every": 100000, "integrator": "rk4" }} }}"#,
        starts.join(",")
    ));
    let e = run_groups(&doc.compile().unwrap()).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Budget);
    // One robot is refused too when its least work (18 M steps) passes a small budget.
    let mut one = doc.compile().unwrap();
    one.starts.truncate(1);
    one.options.budget = 1000;
    assert_eq!(run_groups(&one).unwrap_err().kind, ErrorKind::Budget);
}

#[test]
fn the_shortest_lag_converges_at_every_dt_without_blowing_up() {
    // A lag at Integrator::MIN_LAG is stiff at the longest dt (1 / tau * dt = 50): the
    // step control must resolve it (or, where it cannot, damp it with an implicit forced
    // step), never take an explicit step of dt across it.
    let goal = Pose::new(0.0, 0.0, 0.0);
    let limits = Limits::PAPER;
    for actuator in [
        Actuator::FirstOrder { tau_v: Integrator::MIN_LAG, tau_omega: Integrator::MIN_LAG },
        Actuator::Steering { tau_v: Integrator::MIN_LAG, tau_kappa: Integrator::MIN_LAG, kappa0: 0.0 },
    ] {
        for dt in [SimConfig::DT_RANGE.1, 0.01, 0.001] {
            let sim = SimConfig { dt, duration: 60.0, ..SimConfig::default() };
            let scene = Scene::builder(Task::Posture { goal })
                .limits(limits)
                .actuator(actuator, Command::default())
                .sim(sim)
                .build()
                .unwrap();
            let run = run(&scene, Pose::new(-1.0, 0.5, 0.0), &RunOptions::default()).unwrap();
            let s = &run.summary;
            assert!(s.converged, "{actuator:?} at dt = {dt}: {s:?}");
            assert!(s.max_v_actual <= limits.v_max * (1.0 + 1e-6), "{actuator:?} at dt = {dt}: {s:?}");
            assert!(s.max_abs_kappa_actual <= limits.kappa_max * 1.01, "{actuator:?} at dt = {dt}: {s:?}");
            assert!(s.evaluations < 400_000, "{actuator:?} at dt = {dt}: {} evaluations", s.evaluations);
        }
    }
    // Shorter than that is refused by name (bad_input.rs).
    let sim = SimConfig { dt: 0.01, ..SimConfig::default() };
    let short = Actuator::FirstOrder { tau_v: 1e-4, tau_omega: 0.1 };
    let e = Scene::builder(Task::Posture { goal }).actuator(short, Command::default()).sim(sim).build().unwrap_err();
    assert_eq!(e.field, "actuator.tau_v");
}
