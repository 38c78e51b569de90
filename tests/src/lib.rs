//! Shared test data and suites: the scenarios whose trajectories are fingerprinted, and
//! the suite that drives the JS API under wasm (see `tests/node.rs`).
#![allow(clippy::unwrap_used)]

#[cfg(target_arch = "wasm32")]
pub mod suite;

/// Scenarios whose every run is fingerprinted: each task type, both actuators, a start
/// that needs an intermediate goal, and every controller (compare mode). Names key
/// `fingerprints.json`; each lists its runs group by group.
pub const SCENARIOS: [(&str, &str); 10] = [
    ("fig5", include_str!("../../examples/fig5.json")),
    ("fig6", include_str!("../../examples/fig6.json")),
    ("path_following", include_str!("../../examples/path-following.json")),
    ("waypoints", include_str!("../../examples/waypoints.json")),
    ("intermediate_goals", include_str!("../../examples/intermediate-goals.json")),
    ("compare", include_str!("../../examples/compare.json")),
    ("kanayama", include_str!("../../examples/kanayama.json")),
    (
        // Numbers of 16 and 17 digits that serde_json reads one unit in the last place off
        // without `float_roundtrip`: the CLI (which enables it) and JSON.parse in the page
        // must start these robots at the same bits.
        "digits",
        r#"{ "starts": [ { "x": -1.8199673040271697, "y": 0.9008966719419209, "heading": -0.00010569866164366327 } ],
             "sim": { "duration": 30 } }"#,
    ),
    (
        "first_order",
        r#"{ "starts": [ { "e": 1.5, "theta": 2.0, "alpha": -1.0 } ],
             "actuator": { "type": "first_order", "tau_v": 0.2, "tau_omega": 0.05, "v0": 0.1 },
             "sim": { "dt": 0.005 } }"#,
    ),
    (
        // The run the firmware makes on a Cortex-M in QEMU (firmware/src/lib.rs), which
        // scripts/firmware-test.sh checks against this entry: Fig. 5's theta(0) = pi start,
        // dt = 10 ms (a 100 Hz loop), every 50th step recorded (to fit 64 KiB of RAM).
        "firmware",
        r#"{ "limits": { "v_max": 0.5, "kappa_max": 3.0 },
             "task": { "type": "posture", "goal": { "x": 0, "y": 0, "heading": 0 }, "intermediate_goals": false },
             "starts": [ { "e": 2, "theta": 3.141592653589793, "alpha": 3.141592653589793 } ],
             "sim": { "dt": 0.01, "duration": 60, "stop_distance": 0.001, "record_every": 50, "zones": false,
                      "integrator": "rk4" } }"#,
    ),
];

/// Every fingerprinted case: each scenario of [`SCENARIOS`] with the RK4 integrator (under
/// its own name; the fingerprints RK4 has had since before the adaptive integrator) and,
/// unless it names its integrator, with the adaptive one at its default tolerance (under
/// `<name>_adaptive`), as JSON text.
pub fn cases() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (name, text) in SCENARIOS {
        let doc: serde_json::Value = serde_json::from_str(text).unwrap();
        let with = |integrator: &str| {
            let mut d = doc.clone();
            d["sim"]["integrator"] = serde_json::Value::from(integrator);
            d.to_string()
        };
        if doc["sim"]["integrator"].is_string() {
            out.push((name.to_string(), text.to_string()));
        } else {
            out.push((name.to_string(), with("rk4")));
            out.push((format!("{name}_adaptive"), with("adaptive")));
        }
    }
    out
}

/// The committed fingerprints (`fingerprints.json`): scenario name -> one hex string per run.
pub const EXPECTED: &str = include_str!("../fingerprints.json");

/// Native fingerprints of every scenario, as the JSON object stored in `fingerprints.json`.
pub fn native_fingerprints() -> serde_json::Value {
    let mut out = serde_json::Map::new();
    for (name, text) in cases() {
        let doc: pathmanifold::document::Scenario = serde_json::from_str(&text).unwrap();
        let groups = pathmanifold::document::simulate_groups(&doc).unwrap();
        let prints = groups
            .iter()
            .flat_map(|g| g.ok_runs().map(|(_, r)| r))
            .map(|r| serde_json::Value::from(format!("{:016x}", r.samples.fingerprint())))
            .collect();
        out.insert(name.to_string(), serde_json::Value::Array(prints));
    }
    serde_json::Value::Object(out)
}
