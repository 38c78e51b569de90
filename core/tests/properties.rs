//! Property tests over random starts, limits and references: finite outputs, bounded
//! speed, no panic.
#![allow(clippy::unwrap_used)]

use pathmanifold::glam::DVec2;
use pathmanifold::{
    prepare, Actuator, Command, ControllerConfig, Limits, Path, Pose, Run, RunOptions, Scene, SimConfig, Task,
};
use proptest::prelude::*;

fn finite_run(run: &Run) -> bool {
    run.samples.series().all(|(_, v)| v.iter().all(|x| x.is_finite()))
        && run.summary.final_e.is_finite()
        && run.summary.max_abs_kappa.is_finite()
        && run.summary.path_length.is_finite()
        && run.summary.rate.is_none_or(f64::is_finite)
}

fn task(kind: u8, path: Path, speed: f64, goal: Pose) -> Task {
    match kind {
        0 => Task::Posture { goal },
        1 => Task::Trajectory { path, speed },
        _ => Task::PathFollowing { path, speed, wait_distance: 1.0 },
    }
}

prop_compose! {
    fn limits()(v_max in 0.05f64..3.0, kappa_max in 0.2f64..10.0) -> Limits {
        Limits { v_max, kappa_max }
    }
}

prop_compose! {
    fn pose(extent: f64)(x in -extent..extent, y in -extent..extent, h in -10.0f64..10.0) -> Pose {
        Pose::new(x, y, h)
    }
}

proptest! {
    // A fixed seed: the same 48 cases every run (see fuzz.rs for exploring others).
    #![proptest_config(ProptestConfig {
        cases: 48,
        rng_seed: proptest::test_runner::RngSeed::Fixed(2008),
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_start_gives_finite_output_and_speed_within_v_max_plus_v_r(
        limits in limits(),
        start in pose(4.0),
        goal in pose(1.0),
        kind in 0u8..3,
        speed_frac in 0.0f64..0.9,
        curv_frac in -1.0f64..1.0,
        ideal in any::<bool>(),
    ) {
        prop_assume!((start.position - goal.position).length() > 1e-6);
        let speed = speed_frac * limits.v_max;
        let path = Path::arc(goal, curv_frac * limits.kappa_max);
        let actuator = if ideal { Actuator::Ideal } else { Actuator::FirstOrder { tau_v: 0.2, tau_omega: 0.1 } };
        let scene = Scene::builder(task(kind, path, speed, goal))
            .limits(limits)
            .controller(ControllerConfig::default())
            .actuator(actuator, Command::default())
            .sim(SimConfig { dt: 0.01, duration: 20.0, ..SimConfig::default() })
            .build()
            .expect("valid scene");
        let options = RunOptions { intermediate_goals: Some(kind == 0), zones: false, ..RunOptions::default() };
        let run = prepare(&scene, start, &options).expect("valid start").run();
        prop_assert!(finite_run(&run));
        let v_bound = limits.v_max * (1.0 + 1e-9);
        prop_assert!(run.summary.max_v <= v_bound, "max v {} > {}", run.summary.max_v, v_bound);
    }

    #[test]
    fn waypoint_paths_never_exceed_their_corner_curvature(
        pts in proptest::collection::vec((-5.0f64..5.0, -5.0f64..5.0), 2..7),
        radius in 0.34f64..1.0,
    ) {
        let pts: Vec<DVec2> = pts.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
        if let Ok(path) = Path::waypoints(&pts, radius) {
            prop_assert!(path.max_abs_curvature() <= 1.0 / radius + 1e-12);
            let end = path.at(path.length()).pose.position;
            prop_assert!((end - pts[pts.len() - 1]).length() < 1e-9);
            // Consecutive samples are continuous in position and heading.
            let n = 200;
            let mut prev = path.at(0.0).pose;
            for k in 1..=n {
                let p = path.at(path.length() * k as f64 / n as f64).pose;
                let ds = path.length() / n as f64;
                prop_assert!((p.position - prev.position).length() <= ds + 1e-9);
                prop_assert!((p.heading - prev.heading).abs() <= ds / radius + 1e-9);
                prev = p;
            }
        }
    }
}
