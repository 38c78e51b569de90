//! Fuzzing scenario parsing and simulation with proptest: random documents built from the
//! scenario vocabulary with hostile values. Nothing may panic, every error names its
//! field, and every accepted run is finite. CI runs a short budget from a fixed seed, so that
//! a run's verdict never depends on luck; set `PATHMANIFOLD_FUZZ_CASES` (e.g. 20000) for a
//! long run and `PATHMANIFOLD_FUZZ_SEED` (a number, or `random`) to explore other documents.
//! A document found that way becomes a named case in `bad_input.rs` (the actuator lag of
//! `5e-324` s did).
#![allow(clippy::unwrap_used)]

use pathmanifold::document::{simulate_groups, Scenario};
use proptest::prelude::*;
use serde_json::{json, Map, Value};

mod reference;

fn number() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(json!(0)),
        Just(json!(-1)),
        Just(json!(1e308)),
        Just(json!(-1e-308)),
        Just(json!(5e-324)),
        Just(json!(1e-7)),
        Just(json!(u64::MAX)),
        (-5.0f64..5.0).prop_map(|x| json!(x)),
        (0.0f64..0.05).prop_map(|x| json!(x)),
        (-10i64..10).prop_map(|x| json!(x)),
    ]
}

fn scalar() -> impl Strategy<Value = Value> {
    prop_oneof![
        4 => number(),
        1 => Just(Value::Null),
        1 => any::<bool>().prop_map(Value::Bool),
        1 => prop_oneof![Just("posture"), Just("trajectory"), Just("path"), Just("arc"), Just("line"), Just("waypoints"),
            Just("kim_minor"), Just("aicardi"), Just("astolfi"), Just("park_kuipers"), Just("kanayama"), Just("first_order"),
            Just("ideal"), Just("NaN"), Just("")]
            .prop_map(|s| json!(s)),
    ]
}

const KEYS: &[&str] = &[
    "type",
    "x",
    "y",
    "heading",
    "e",
    "theta",
    "alpha",
    "v_max",
    "kappa_max",
    "goal",
    "path",
    "speed",
    "wait_distance",
    "intermediate_goals",
    "start",
    "curvature",
    "points",
    "radius",
    "k1",
    "k2",
    "gamma",
    "k",
    "h",
    "k_rho",
    "k_alpha",
    "k_beta",
    "k_phi",
    "v_linear_min",
    "k_x",
    "tau_v",
    "tau_omega",
    "v0",
    "dt",
    "duration",
    "stop_distance",
    "record_every",
    "zones",
    "label",
    "bogus",
];

fn value() -> impl Strategy<Value = Value> {
    scalar().prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            proptest::collection::vec(inner.clone(), 0..5).prop_map(Value::Array),
            proptest::collection::vec((proptest::sample::select(KEYS), inner), 0..6)
                .prop_map(|kv| Value::Object(kv.into_iter().map(|(k, v)| (k.to_string(), v)).collect::<Map<_, _>>())),
        ]
    })
}

/// A document: the top-level blocks, each present or not, each a random value or a
/// mostly valid block with one random field.
fn document() -> impl Strategy<Value = Value> {
    let block = |valid: Value| {
        prop_oneof![6 => Just(valid.clone()), 3 => (proptest::sample::select(KEYS), value()).prop_map(move |(k, v)| {
        let mut b = valid.clone();
        match &mut b {
            Value::Array(items) => items[0][k] = v,
            other => other[k] = v,
        }
        b
    }), 1 => value()]
    };
    (
        proptest::option::of(block(json!({ "v_max": 0.5, "kappa_max": 3 }))),
        proptest::option::of(block(
            json!({ "type": "trajectory", "path": { "type": "arc", "curvature": 1 }, "speed": 0.1 }),
        )),
        block(json!([{ "x": -1, "y": 0.5, "heading": 0 }, { "e": 1, "theta": 2, "alpha": -1 }])),
        proptest::option::of(block(json!({ "type": "kim_minor" }))),
        proptest::option::of(block(json!({ "type": "first_order" }))),
        block(json!({ "dt": 0.01, "duration": 3, "zones": false })),
    )
        .prop_map(|(limits, task, starts, controller, actuator, sim)| {
            let mut d = json!({ "starts": starts, "sim": sim });
            for (k, v) in [("limits", limits), ("task", task), ("controller", controller), ("actuator", actuator)] {
                if let Some(v) = v {
                    d[k] = v;
                }
            }
            d
        })
}

/// An input error with a message, whose field path starts at a key the document holds
/// (the block or field at fault, or the unknown field itself).
fn names_a_field_of(e: &pathmanifold::Error, doc: &Value) -> bool {
    let top = e.field.split(['.', '[']).next().unwrap_or("");
    e.kind == pathmanifold::ErrorKind::Input && !e.message.is_empty() && doc.get(top).is_some()
}

fn cases() -> u32 {
    std::env::var("PATHMANIFOLD_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(2000)
}

fn seed() -> proptest::test_runner::RngSeed {
    use proptest::test_runner::RngSeed;
    match std::env::var("PATHMANIFOLD_FUZZ_SEED").ok().as_deref() {
        Some("random") => RngSeed::Random,
        Some(v) => RngSeed::Fixed(v.parse().expect("PATHMANIFOLD_FUZZ_SEED: a number or random")),
        None => RngSeed::Fixed(20081),
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        max_shrink_iters: 200,
        rng_seed: seed(),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_documents_never_panic_and_errors_name_a_field(doc in document()) {
        let text = doc.to_string();
        let parsed = Scenario::from_json(&text);
        let Ok(mut scenario) = parsed else {
            let e = parsed.unwrap_err();
            prop_assert!(names_a_field_of(&e, &doc), "{text}: {e}");
            if let Err(why) = reference::agrees(&doc) {
                return Err(TestCaseError::fail(why));
            }
            return Ok(());
        };
        // Keep each case short: the budget is for breadth, not for long runs.
        scenario.sim.duration = scenario.sim.duration.min(3.0);
        scenario.sim.dt = scenario.sim.dt.max(1e-3);
        match simulate_groups(&scenario) {
            // A valid document may need more work than a request may take (v_max = 1.8e19):
            // the budget's error, which names `sim`, is an answer too.
            Err(e) if e.kind == pathmanifold::ErrorKind::Budget => prop_assert_eq!(e.field.as_str(), "sim", "{}: {}", text, e),
            Err(e) => prop_assert!(names_a_field_of(&e, &doc), "{text}: {e}"),
            Ok(groups) => {
                for g in &groups {
                    for e in g.errors() {
                        prop_assert!(e.field.starts_with("starts[") && names_a_field_of(e, &doc), "{text}: {e}");
                    }
                }
                for run in groups.iter().flat_map(|g| g.ok_runs().map(|(_, r)| r)) {
                    prop_assert!(run.samples.series().all(|(_, v)| v.iter().all(|x| x.is_finite())), "{text}");
                    prop_assert!(run.summary.final_e.is_finite() && run.summary.max_abs_kappa.is_finite());
                }
            }
        }
    }
}
