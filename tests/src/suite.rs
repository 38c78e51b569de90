//! The wasm suite: every check goes through the same exported API the page uses.

use js_sys::{Array, Float64Array, Reflect, JSON};
use pathmanifold_web as web;
use wasm_bindgen::{JsCast, JsValue};

/// Parses JSON text into a JS object, like the page's scenario state.
pub fn js(text: &str) -> JsValue {
    JSON::parse(text).expect("test JSON parses")
}

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &key.into()).expect("property")
}

fn num(v: &JsValue, key: &str) -> f64 {
    get(v, key).as_f64().unwrap_or_else(|| panic!("{key} is a number"))
}

/// The runs of a simulated scenario.
pub fn runs(scenario: &str) -> Vec<JsValue> {
    let result = web::simulate(js(scenario)).expect("simulates");
    get(&result, "runs").dyn_into::<Array>().expect("runs array").iter().collect()
}

/// One sample series of a run, copied out of its `Float64Array`.
pub fn series(run: &JsValue, name: &str) -> Vec<f64> {
    get(&get(run, "samples"), name).dyn_into::<Float64Array>().expect("Float64Array").to_vec()
}

/// The error message thrown for `scenario`, after checking that it is a JS `Error` whose
/// `field` property is the start of its message (the path it names) and whose `kind` is
/// `"input"`.
pub fn error_of(scenario: JsValue) -> String {
    let shown = JSON::stringify(&scenario).ok().and_then(|s| JsValue::from(s).as_string()).unwrap_or_default();
    let Err(err) = web::simulate(scenario) else { panic!("accepted: {shown}") };
    let field = get(&err, "field").as_string().expect("the error has a field property");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("input"), "{shown}");
    let err: js_sys::Error = err.dyn_into().expect("a JS Error");
    let message = String::from(err.message());
    assert!(message.starts_with(&field) && !message.is_empty(), "{shown}: field '{field}' vs message '{message}'");
    message
}

/// Fig. 5: all eight starts converge within v_max and kappa_max.
pub fn fig5_converges_within_limits() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    assert_eq!(runs.len(), 8);
    for run in &runs {
        let s = get(run, "summary");
        assert_eq!(get(&s, "converged"), JsValue::TRUE);
        assert!(num(&s, "final_e") < 1e-3);
        assert!(num(&s, "max_v") <= 0.5);
        assert!(series(run, "v").iter().all(|&v| (0.0..=0.5).contains(&v)));
    }
    // theta(0) = +-pi/4 mirror about the x axis.
    let (a, b) = (series(&runs[2], "y"), series(&runs[4], "y"));
    assert!(a.iter().zip(&b).all(|(p, q)| (p + q).abs() < 1e-9));
}

/// Fig. 6: Q1-Q3 end at v_des and kappa_des.
pub fn fig6_tracks_v_des_and_kappa_des() {
    for run in runs(include_str!("../../examples/fig6.json")) {
        assert_eq!(get(&get(&run, "summary"), "converged"), JsValue::TRUE);
        let (t, v, k) = (series(&run, "t"), series(&run, "v"), series(&run, "kappa"));
        for i in (0..t.len()).filter(|&i| t[i] > 20.0) {
            assert!((v[i] - 0.1).abs() < 2e-3 && (k[i] - 1.0).abs() < 1e-2, "t = {}", t[i]);
        }
    }
}

/// Every fingerprinted run equals the native build's bit for bit (`fingerprints.json`).
pub fn fingerprints_equal_native() {
    let expected = JSON::parse(crate::EXPECTED).expect("fingerprints.json parses");
    for (name, text) in crate::cases() {
        let (name, text) = (name.as_str(), text.as_str());
        let want: Vec<JsValue> = get(&expected, name).dyn_into::<Array>().expect("array").iter().collect();
        let result = web::simulate(js(text)).expect("simulates");
        let groups = get(&result, "groups");
        let all: Vec<JsValue> = if groups.is_undefined() {
            get(&result, "runs").dyn_into::<Array>().unwrap().iter().collect()
        } else {
            let groups: Vec<Array> =
                groups.dyn_into::<Array>().unwrap().iter().map(|g| get(&g, "runs").dyn_into().unwrap()).collect();
            groups.iter().flat_map(|runs| runs.iter()).collect()
        };
        let got: Vec<JsValue> = all.iter().map(|r| get(r, "fingerprint")).collect();
        assert_eq!(got, want, "{name}: wasm trajectories differ from native");
    }
}

/// `n` copies of one Cartesian start, comma-separated.
fn starts_json(n: usize) -> String {
    vec![r#"{ "x": 1, "y": 0, "heading": 0 }"#; n].join(",")
}

/// Bad documents throw errors naming the field, whatever JS value they come as.
pub fn bad_input_throws_named_errors() {
    let cases = [
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": "north" } ] }"#, "starts[0].heading"),
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "sim": { "dt": 2 } }"#, "sim.dt"),
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "bogus": true }"#, "bogus"),
        (r#"{ "starts": [] }"#, "starts"),
        (r#"{ "limits": { "v_max": -1 }, "starts": [ { "x": 1, "y": 0, "heading": 0 } ] }"#, "limits.v_max"),
        (
            r#"{ "task": { "type": "trajectory", "path": { "type": "waypoints", "points": [[0,0]] }, "speed": 0.1 }, "starts": [ { "x": 1, "y": 0, "heading": 0 } ] }"#,
            "task.path.points",
        ),
    ];
    for (text, field) in cases {
        let msg = error_of(js(text));
        assert!(msg.starts_with(field), "{text}: {msg}");
    }
    // A recording too large for memory over all runs, though each run alone is within its cap.
    let many = starts_json(1000);
    let msg = error_of(js(&format!(
        r#"{{ "starts": [{many}], "sim": {{ "dt": 0.01, "duration": 3600, "record_every": 2 }} }}"#
    )));
    assert!(msg.starts_with("sim.record_every") && msg.contains("at most 4000000"), "{msg}");
    // Values JSON cannot carry but JS can: in a start, that start's error beside the good
    // runs; elsewhere, the document's.
    let nan = js(r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 }, { "x": -2, "y": 0, "heading": 0 } ] }"#);
    let start = Reflect::get(&get(&nan, "starts"), &0.into()).unwrap();
    Reflect::set(&start, &"heading".into(), &f64::NAN.into()).unwrap();
    let result = web::simulate(nan).expect("the good start runs");
    let runs: Vec<JsValue> = get(&result, "runs").dyn_into::<Array>().unwrap().iter().collect();
    assert_eq!(get(&get(&runs[0], "error"), "field"), JsValue::from("starts[0].heading"));
    assert_eq!(get(&get(&runs[1], "summary"), "converged"), JsValue::TRUE);
    let errors: Vec<JsValue> = get(&result, "errors").dyn_into::<Array>().unwrap().iter().collect();
    assert_eq!(errors[0].as_string().unwrap(), "starts[0].heading: not finite (NaN)");
    let inf = js(r#"{ "limits": { "v_max": 1 }, "starts": [ { "x": 1, "y": 0, "heading": 0 } ] }"#);
    Reflect::set(&get(&inf, "limits"), &"v_max".into(), &f64::INFINITY.into()).unwrap();
    let msg = error_of(inf);
    assert!(msg.starts_with("limits.v_max") && msg.contains("Infinity"), "{msg}");
    // Not a scenario at all: the message says what a scenario is (or that none was given).
    // A list too (serde's readers would have taken `[]` as a document of defaults).
    for v in [JsValue::NULL, JsValue::from(3), JsValue::from("text"), js("[]")] {
        let msg = error_of(v);
        assert!(msg.contains("expected a scenario document"), "{msg}");
    }
    assert!(error_of(JsValue::UNDEFINED).contains("no scenario given"));
}

/// Stepping the `Simulation` class gives the run `simulate` gives.
pub fn simulation_class_steps_to_the_same_run() {
    let text = include_str!("../../examples/fig6.json");
    let mut sim = web::Simulation::new(js(text), 1).expect("starts");
    while sim.step(500) {}
    assert!(sim.done() && (sim.time() - 60.0).abs() < 1e-9);
    let stepped = sim.finish().expect("run");
    let whole = &runs(text)[1];
    assert_eq!(get(&stepped, "fingerprint"), get(whole, "fingerprint"));
    assert!(web::Simulation::new(js(text), 7).is_err(), "no start 7");
}

/// The page's drawing helpers (reference path, manifold circles) agree with the geometry.
pub fn drawing_helpers_agree_with_the_manifold() {
    let fig5 = js(include_str!("../../examples/fig5.json"));
    let m = web::manifold_circles(fig5.clone(), 0.0, 0.0, 0.0).expect("circles");
    assert!((num(&m, "radius") - 1.0 / 3.0).abs() < 1e-15);
    let circles: Vec<JsValue> = get(&m, "circles").dyn_into::<Array>().unwrap().iter().collect();
    assert_eq!(get(&circles[0], "circle"), JsValue::from("I"));
    assert!((num(&circles[0], "y") + 1.0 / 3.0).abs() < 1e-15);
    assert_eq!(web::zone_at(fig5.clone(), 0.0, 0.4).unwrap(), 3);
    assert_eq!(web::zone_at(fig5.clone(), -2.0, 0.0).unwrap(), 1);
    let grid = web::zone_grid(fig5.clone(), -1.0, -1.0, 1.0, 3, 3, 16).unwrap().to_vec();
    assert_eq!(grid.len(), 9);
    assert_eq!(grid[4], 0, "the goal cell");
    assert_eq!(grid[0], grid[6], "mirror symmetry about the x axis");
    let starts: Array = web::resolve_starts(fig5).unwrap().dyn_into().unwrap();
    assert_eq!(starts.length(), 8);
    let last = starts.get(7);
    assert!((num(&last, "x") - 2.0).abs() < 1e-12);
    let fig6 = js(include_str!("../../examples/fig6.json"));
    let path = web::reference_path(fig6, 1.0, 0.1).unwrap().to_vec();
    assert_eq!(path.len(), 22);
    assert!(path.chunks(2).all(|p| (p[0].hypot(p[1] - 1.0) - 1.0).abs() < 1e-12), "on the unit circle about (0, 1)");
    // The reference of a document whose 1000 robots' recordings pass the bound in all (the
    // page runs the first 200): drawn, for its starts are not compiled (the page failed to
    // open such a link). Its motion is Fig. 6's v_des = 0.1 m/s, kappa_des = 1 1/m.
    let mut heavy: serde_json::Value = serde_json::from_str(include_str!("../../examples/fig6.json")).unwrap();
    heavy["sim"] = serde_json::json!({ "dt": 0.01, "duration": 90, "record_every": 2 });
    heavy["starts"] = serde_json::Value::Array(vec![serde_json::json!({ "x": 0.5, "y": 0, "heading": 0 }); 1000]);
    let heavy = js(&heavy.to_string());
    assert!(web::validate(heavy.clone()).is_err(), "over the recording bound");
    let reference = web::Reference::new(heavy.clone()).expect("the reference of a heavy document");
    assert_eq!(reference.path(1.0, 0.1).unwrap().to_vec(), path);
    let m = reference.motion(3.0, 0.2).unwrap();
    assert!((num(&m, "v_r") - 0.1).abs() < 1e-15 && (num(&m, "omega_r") - 0.1).abs() < 1e-15);
    assert_eq!(web::reference_motion(heavy.clone(), 3.0, 0.2).map(|m| num(&m, "v_r")).unwrap(), num(&m, "v_r"));
    assert!((num(&web::manifold_circles(heavy, 0.0, 0.0, 0.0).unwrap(), "radius") - 1.0 / 3.0).abs() < 1e-15);
}

/// The law at one state (`kimMinorLaw`, the law panel's θ̇) gives a Fig. 5 run's recorded
/// command at its samples, and names the field it refuses.
pub fn the_law_at_a_sample_gives_its_recorded_command() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    let run = &runs[2];
    let radius = num(&get(run, "summary"), "radius");
    let legs: Array = get(run, "legs").dyn_into().unwrap();
    let [e, theta, alpha, z1, z2, v_cmd, omega_cmd, leg] =
        ["e", "theta", "alpha", "z1", "z2", "v_cmd", "omega_cmd", "leg"].map(|n| series(run, n));
    let mut checked = 0;
    for k in (0..e.len()).step_by(25).filter(|&k| e[k] > 1e-3) {
        let gains = legs.get(leg[k] as u32);
        let (k1, k2) = (num(&gains, "k1"), num(&gains, "k2"));
        let state = js(&format!(
            r#"{{ "k1": {k1:e}, "k2": {k2:e}, "r": {radius:e}, "e": {:e}, "theta": {:e}, "alpha": {:e}, "v_r": 0, "omega_r": 0 }}"#,
            e[k], theta[k], alpha[k]
        ));
        let out = web::kim_minor_law(state).expect("the law at a recorded state");
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
        assert!(close(num(&out, "z1"), z1[k]) && close(num(&out, "z2"), z2[k]), "z1, z2 at sample {k}");
        assert!(close(num(&out, "v"), v_cmd[k]), "v at sample {k}: {} vs {}", num(&out, "v"), v_cmd[k]);
        assert!(close(num(&out, "omega"), omega_cmd[k]), "omega at sample {k}");
        // (8) posture: omega = k2 tanh z2 + 2 theta_dot; (1): theta_dot = v sin(alpha) / e.
        let theta_dot = num(&out, "thetaDot");
        assert!(close(theta_dot, v_cmd[k] * alpha[k].sin() / e[k]), "theta_dot at sample {k}");
        assert!(close(k2 * z2[k].tanh() + 2.0 * theta_dot, omega_cmd[k]), "(8) at sample {k}");
        checked += 1;
    }
    assert!(checked > 10, "{checked} samples checked");
    for (text, field) in [
        (r#"{ "k1": 1, "k2": 1, "r": 0.3, "e": 1, "alpha": 0, "v_r": 0, "omega_r": 0 }"#, "theta"),
        (r#"{ "k1": 1, "k2": 1, "r": 0, "e": 1, "theta": 0, "alpha": 0, "v_r": 0, "omega_r": 0 }"#, "r"),
        (r#"{ "k1": 1, "k2": 1, "r": 0.3, "e": -1, "theta": 0, "alpha": 0, "v_r": 0, "omega_r": 0 }"#, "e"),
        (r#"{ "k1": "1", "k2": 1, "r": 0.3, "e": 1, "theta": 0, "alpha": 0, "v_r": 0, "omega_r": 0 }"#, "k1"),
    ] {
        let err = web::kim_minor_law(js(text)).expect_err(text);
        assert_eq!(get(&err, "field").as_string().as_deref(), Some(field), "{text}");
    }
}

/// Property test inside wasm: random starts, limits and references through the JS API.
pub fn properties() {
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut runner = TestRunner::new_with_rng(
        Config { cases: 24, ..Config::default() },
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let strategy =
        (0.05f64..2.0, 0.5f64..6.0, -3.0f64..3.0, -3.0f64..3.0, -7.0f64..7.0, 0u8..3, 0.0f64..0.9, -1.0f64..1.0);
    runner
        .run(&strategy, |(v_max, kappa_max, x, y, heading, kind, speed, curv)| {
            prop_assume!(x.hypot(y) > 1e-3);
            let task = match kind {
                0 => String::from(r#"{ "type": "posture" }"#),
                1 => format!(
                    r#"{{ "type": "trajectory", "path": {{ "type": "arc", "curvature": {} }}, "speed": {} }}"#,
                    curv * kappa_max,
                    speed * v_max
                ),
                _ => format!(r#"{{ "type": "path", "path": {{ "type": "line" }}, "speed": {} }}"#, speed * v_max),
            };
            let text = format!(
                r#"{{ "limits": {{ "v_max": {v_max}, "kappa_max": {kappa_max} }}, "task": {task},
                     "starts": [ {{ "x": {x}, "y": {y}, "heading": {heading} }} ],
                     "sim": {{ "dt": 0.01, "duration": 15, "zones": false }} }}"#
            );
            let run = &runs(&text)[0];
            for name in ["x", "y", "e", "v", "kappa", "z1", "z2"] {
                prop_assert!(series(run, name).iter().all(|v| v.is_finite()), "{name} finite");
            }
            prop_assert!(num(&get(run, "summary"), "max_v") <= v_max * (1.0 + 1e-9));
            Ok(())
        })
        .expect("property holds");
}

/// A Zone 3 start gets intermediate goals through the JS API.
pub fn planner_detours_zone_three_starts() {
    let fig5 = js(include_str!("../../examples/fig5.json"));
    let none = web::plan_intermediate_goals(fig5.clone(), -2.0, 0.0, 0.0).expect("plans");
    assert_eq!(none.dyn_into::<Array>().unwrap().length(), 0, "a Zone 1 start needs no detour");
    let vias: Array = web::plan_intermediate_goals(fig5, 0.05, 0.25, 1.0).expect("plans").dyn_into().unwrap();
    assert_eq!(vias.length(), 1);
    let via = vias.get(0);
    assert!(num(&via, "x") < 0.0 && num(&via, "y").abs() < 1e-12, "behind the goal on its axis");
    let fig6 = js(include_str!("../../examples/fig6.json"));
    assert!(web::plan_intermediate_goals(fig6, 1.0, 1.0, 0.0).is_err(), "posture only");
}

/// Compare mode returns one group per controller; sweep cells match single runs.
pub fn compare_mode_and_sweeps_through_the_js_api() {
    let result = web::simulate(js(include_str!("../../examples/compare.json"))).expect("simulates");
    let groups: Vec<JsValue> = get(&result, "groups").dyn_into::<Array>().unwrap().iter().collect();
    let names: Vec<String> = groups.iter().map(|g| get(g, "controller").as_string().unwrap()).collect();
    assert_eq!(names, ["kim_minor", "aicardi", "astolfi", "park_kuipers"]);
    for g in &groups {
        assert_eq!(get(g, "runs").dyn_into::<Array>().unwrap().length(), 3);
    }
    // A 3 x 3 map: its cells are the individual runs' outcomes.
    let doc = js(include_str!("../../examples/compare.json"));
    for index in 0..4 {
        let map = web::sweep_grid(doc.clone(), index, -1.0, -1.0, 1.0, 3, 3, 0.0).expect("sweeps");
        let codes = get(&map, "codes").dyn_into::<js_sys::Uint8Array>().unwrap().to_vec();
        let times = get(&map, "times").dyn_into::<Float64Array>().unwrap().to_vec();
        assert_eq!(codes.len(), 9);
        assert_eq!(codes[4], 0, "goal cell");
        for (k, (&code, &t)) in codes.iter().zip(&times).enumerate().filter(|(k, _)| *k != 4) {
            let (x, y) = (-1.0 + (k % 3) as f64, -1.0 + (k / 3) as f64);
            let one = js(include_str!("../../examples/compare.json"));
            let ctl = Reflect::get(&get(&one, "controllers"), &index.into()).unwrap();
            Reflect::set(&one, &"controller".into(), &ctl).unwrap();
            Reflect::delete_property(one.unchecked_ref::<js_sys::Object>(), &"controllers".into()).unwrap();
            Reflect::set(&one, &"starts".into(), &js(&format!(r#"[{{ "x": {x}, "y": {y}, "heading": 0 }}]"#))).unwrap();
            let run = &runs(&JSON::stringify(&one).unwrap().as_string().unwrap())[0];
            let s = get(run, "summary");
            let converged = get(&s, "converged") == JsValue::TRUE;
            assert_eq!(code == 3, !converged, "cell {k} of controller {index}");
            if converged {
                assert_eq!(t, num(&s, "time"));
            }
        }
    }
    assert!(web::sweep_grid(doc, 9, 0.0, 0.0, 1.0, 2, 2, 0.0).is_err(), "no controller 9");
}

/// The page's lab refuses a pair of starts whose compared RK4 controllers cannot fit the
/// work budget together before any of them runs (each alone would: 2 starts of 9 M steps),
/// with the budget's own error, not after the first controller ran into the 0.8 s deadline.
pub fn the_lab_refuses_compared_controllers_that_cannot_fit_together_at_once() {
    let doc = js(r#"{ "task": { "type": "path", "path": { "type": "line" }, "speed": 0.2 },
        "controllers": [ { "type": "astolfi" }, { "type": "astolfi", "label": "again" } ],
        "starts": [ { "x": -1, "y": 0.5, "heading": 0 }, { "x": -1, "y": -0.5, "heading": 0 } ],
        "sim": { "dt": 0.0004, "duration": 3600, "integrator": "rk4", "record_every": 1000 } }"#);
    let mut lab = web::Lab::new();
    let plan = lab.load(doc, 200, String::from("heavy")).expect("compiles");
    assert!(plan.contains(r#""runs":2"#), "{plan}");
    let e = lab.advance(10_000.0).expect_err("refused");
    let message = get(&e, "message").as_string().unwrap();
    assert!(message.starts_with("sim: the request needs more than 25000000 law evaluations"), "{message}");
    assert_eq!(get(&e, "kind"), JsValue::from("budget"));
}

/// A bad start's entry is its error; the other starts still run.
pub fn a_bad_start_keeps_the_good_runs() {
    let result =
        web::simulate(js(r#"{ "starts": [ { "x": -2, "y": 0, "heading": 0 }, { "e": 0, "theta": 0, "alpha": 0 } ] }"#))
            .expect("runs");
    let runs: Vec<JsValue> = get(&result, "runs").dyn_into::<Array>().unwrap().iter().collect();
    assert_eq!(runs.len(), 2);
    assert_eq!(get(&get(&runs[0], "summary"), "converged"), JsValue::TRUE);
    assert_eq!(get(&get(&runs[1], "error"), "field"), JsValue::from("starts[1].e"));
    let errors: Vec<JsValue> = get(&result, "errors").dyn_into::<Array>().unwrap().iter().collect();
    assert!(errors[0].as_string().unwrap().starts_with("starts[1].e: the start is at the reference point"));
}

/// The view's paths leave out what a pixel cannot show: with a tolerance, every stretch
/// keeps its style and its two ends, its points are at least that far apart (but for the
/// last), and there are fewer of them; without one, every sample is written.
pub fn paths_leave_out_what_a_pixel_cannot_show() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    let mut pb = web::Playback::new();
    pb.configure(1, runs.len() as u32, 0.5, 3.0, 1.0 / 3.0, true, Vec::new());
    for (i, run) in runs.iter().enumerate() {
        let t: Float64Array = get(&get(run, "samples"), "t").dyn_into().expect("Float64Array");
        pb.set_track(0, i as u32, &t, Vec::new());
    }
    // Each line: its key and its points (path data in 0.1 mm).
    let lines = |tolerance: f64| -> Vec<(String, Vec<(f64, f64)>)> {
        let text = String::from_utf8(pb.paths(20.0, tolerance)).expect("ASCII");
        text.lines()
            .map(|line| {
                let mut words = line.split(' ');
                let key = words.next().expect("a key").to_string();
                let nums: Vec<f64> = words.map(|w| w.trim_start_matches('M').parse().expect("a number")).collect();
                (key, nums.chunks_exact(2).map(|p| (p[0], p[1])).collect())
            })
            .collect()
    };
    let (every, fewer) = (lines(0.0), lines(0.005));
    let count = |l: &[(String, Vec<(f64, f64)>)]| l.iter().map(|(_, p)| p.len()).sum::<usize>();
    let samples: usize = runs.iter().map(|r| series(r, "t").len()).sum();
    assert_eq!(count(&every), samples - runs.len() + every.len(), "every sample, and each stretch's first point again");
    assert!(count(&fewer) * 3 < count(&every), "{} of {} points", count(&fewer), count(&every));
    assert_eq!(every.len(), fewer.len(), "the same stretches");
    for ((k0, all), (k1, some)) in every.iter().zip(&fewer) {
        assert_eq!(k0, k1, "the same styles");
        assert_eq!((all.first(), all.last()), (some.first(), some.last()), "the same ends");
        for w in some[..some.len() - 1].windows(2) {
            assert!((w[1].0 - w[0].0).hypot(w[1].1 - w[0].1) >= 50.0 - 1.0, "5 mm apart (in 0.1 mm units, rounded)");
        }
    }
}

/// One run's whole path (the view's band under the selected run): every sample without a
/// tolerance, in the units and points `paths` writes, its ends kept with one; nothing for a
/// run not held.
pub fn a_runs_path_is_its_samples_in_the_paths_units() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    let mut pb = web::Playback::new();
    pb.configure(1, 2, 0.5, 3.0, 1.0 / 3.0, true, Vec::new());
    let t: Float64Array = get(&get(&runs[3], "samples"), "t").dyn_into().expect("Float64Array");
    pb.set_track(0, 0, &t, Vec::new());
    let points = |tolerance: f64| -> Vec<(f64, f64)> {
        let text = String::from_utf8(pb.path(0, 0, tolerance)).expect("ASCII");
        let nums: Vec<f64> =
            text.strip_prefix('M').expect("M").split(' ').map(|w| w.parse().expect("a number")).collect();
        nums.chunks_exact(2).map(|p| (p[0], p[1])).collect()
    };
    let (x, y) = (series(&runs[3], "x"), series(&runs[3], "y"));
    let every = points(0.0);
    assert_eq!(every.len(), x.len(), "every sample");
    for (k, p) in every.iter().enumerate() {
        assert_eq!(*p, ((x[k] * 1e4).round(), (y[k] * 1e4).round()), "sample {k} in 0.1 mm");
    }
    let fewer = points(0.005);
    assert!(fewer.len() * 3 < every.len(), "{} of {} points", fewer.len(), every.len());
    assert_eq!((fewer.first(), fewer.last()), (every.first(), every.last()), "the same ends");
    assert!(pb.path(0, 1, 0.0).is_empty(), "a run not held");
    assert!(pb.path(3, 0, 0.0).is_empty(), "a group that is none");
}

/// The playback's extent is the box of every path and every intermediate goal, which a run
/// that ends early need not reach (the view fits it); the duration is the longest run's.
pub fn the_extent_holds_the_paths_and_the_intermediate_goals() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    let mut pb = web::Playback::new();
    pb.configure(1, 1, 0.5, 3.0, 1.0 / 3.0, true, Vec::new());
    let t: Float64Array = get(&get(&runs[0], "samples"), "t").dyn_into().expect("Float64Array");
    let (x, y) = (series(&runs[0], "x"), series(&runs[0], "y"));
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    pb.set_track(0, 0, &t, Vec::new());
    let duration = *series(&runs[0], "t").last().expect("samples");
    assert_eq!(pb.extent(), vec![duration, min(&x), min(&y), max(&x), max(&y)], "the path's box");
    pb.set_track(0, 0, &t, vec![7.0, -6.0, 0.5]);
    assert_eq!(pb.extent(), vec![duration, min(&x), -6.0, 7.0, max(&y)], "and its intermediate goal");
    assert_eq!(pb.marks(), vec![7.0, -6.0, 0.5]);
}

/// The phase portrait's (z1, z2) plane places a start by its surfaces, its bearing kept
/// (`manifoldStart`): at a recorded sample's z1, z2 and theta, that sample's e and alpha;
/// a radius or a value it cannot take is named.
pub fn a_start_placed_at_a_samples_surfaces_is_that_samples_polar_error() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    let run = &runs[2];
    let radius = num(&get(run, "summary"), "radius");
    let [e, theta, alpha, z1, z2, leg] = ["e", "theta", "alpha", "z1", "z2", "leg"].map(|n| series(run, n));
    let placed = (0..e.len()).step_by(97).filter(|&k| leg[k] == 0.0).inspect(|&k| {
        let p = web::manifold_start(radius, z1[k], z2[k], theta[k]).expect("a start at the surfaces");
        assert_eq!(num(&p, "theta"), theta[k]);
        assert!((num(&p, "e") - e[k]).abs() <= 1e-12 && (num(&p, "alpha") - alpha[k]).abs() <= 1e-12, "sample {k}");
    });
    assert!(placed.count() > 5);
    let field = |e: JsValue| get(&e, "field").as_string();
    assert_eq!(field(web::manifold_start(0.0, 0.0, 0.0, 0.0).expect_err("r = 0")).as_deref(), Some("radius"));
    assert_eq!(field(web::manifold_start(0.3, f64::NAN, 0.0, 0.0).expect_err("NaN")).as_deref(), Some("z1"));
}

/// A click in the view selects the run whose path passes nearest (`Playback.nearest`):
/// between its samples too, of any controller's runs (compare mode), and none further than
/// asked.
pub fn a_click_beside_a_path_finds_its_run_in_any_group() {
    let runs = runs(include_str!("../../examples/fig5.json"));
    let mut pb = web::Playback::new();
    pb.configure(2, 2, 0.5, 3.0, 1.0 / 3.0, true, Vec::new());
    let samples = |i: usize| -> Float64Array { get(&get(&runs[i], "samples"), "t").dyn_into().expect("Float64Array") };
    pb.set_track(0, 0, &samples(3), Vec::new());
    pb.set_track(1, 1, &samples(6), Vec::new());
    let (x, y) = (series(&runs[3], "x"), series(&runs[3], "y"));
    for k in [0, x.len() / 3, x.len() - 2] {
        let (px, py) = (0.5 * (x[k] + x[k + 1]), 0.5 * (y[k] + y[k + 1]));
        assert_eq!(pb.nearest(px, py, 1e-3), vec![0, 0], "on run 3's path, between samples {k} and {}", k + 1);
    }
    let (x6, y6) = (series(&runs[6], "x"), series(&runs[6], "y"));
    assert_eq!(pb.nearest(x6[5], y6[5] + 1e-4, 1e-3), vec![1, 1], "beside run 6's path, the second law's second robot");
    assert!(pb.nearest(50.0, 50.0, 0.1).is_empty(), "far from every path");
    assert!(pb.nearest(x[0], y[0], f64::NAN).is_empty(), "within no distance");
}
