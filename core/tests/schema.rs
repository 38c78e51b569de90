//! `docs/scenario.schema.json` against the parser (`Scenario` deserialization + `compile`).
//!
//! The schema is what editors and other tools check scenario documents with; the parser is
//! what the CLI, the JS API and the page run. They must never disagree in the direction that
//! hurts: a document the parser accepts is one the schema accepts. The other direction holds
//! too, up to the checks JSON Schema cannot express (a value compared with another field, the
//! geometry of waypoints, ...): every such disagreement must be one of [`GAPS`], the same list
//! `docs/scenario.md` gives under *What the schema cannot express*. For structural changes
//! (unknown fields, wrong JSON types, type tags, fields a type does not use, dropped fields)
//! the two must agree exactly.
//!
//! The corpus: every example in `examples/` and a few documents that set every property the
//! schema lists, each mutated systematically (see [`mutations`]).

use pathmanifold::document::Scenario;
use serde_json::{json, Map, Value};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

mod reference;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn read_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn schema() -> Value {
    read_json(&repo().join("docs/scenario.schema.json"))
}

fn validator() -> jsonschema::Validator {
    jsonschema::draft202012::new(&schema()).expect("docs/scenario.schema.json compiles")
}

/// Every example: (file name, text, document).
fn examples() -> Vec<(String, String, Value)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(repo().join("examples")).expect("examples/") {
        let path = entry.expect("entry").path();
        if path.extension().and_then(|e| e.to_str()) == Some("json") {
            let text = std::fs::read_to_string(&path).expect("readable");
            let doc = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            out.push((path.file_name().expect("name").to_string_lossy().into_owned(), text, doc));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 5, "examples/ holds the paper's figures and more, found {}", out.len());
    out
}

/// Documents that between them set every property the schema lists, each valid.
fn full_documents() -> Vec<Value> {
    vec![
        json!({
            "$schema": "../docs/scenario.schema.json",
            "name": "posture, every posture field",
            "limits": { "v_max": 0.5, "kappa_max": 3 },
            "task": { "type": "posture", "goal": { "x": 0.5, "y": -0.5, "heading": 0.3 }, "intermediate_goals": false },
            "starts": [ { "x": 2.5, "y": 0.5, "heading": 0.1 }, { "e": 2, "theta": std::f64::consts::PI, "alpha": std::f64::consts::PI } ],
            "controller": { "type": "kim_minor", "label": "paper", "k1": 0.5, "k2": 0.7, "radius": 0.4 },
            "actuator": { "type": "first_order", "tau_v": 0.1, "tau_omega": 0.2, "v0": 0.1, "omega0": -0.1 },
            "sim": { "dt": 0.002, "duration": 30, "stop_distance": 0.002, "record_every": 5, "zones": false }
        }),
        json!({
            "name": "trajectory on an arc, every baseline's parameters",
            "task": { "type": "trajectory", "path": { "type": "arc", "start": { "x": 0, "y": 0, "heading": 0 }, "curvature": 1 }, "speed": 0.1 },
            "starts": [ { "e": 0.5, "theta": 0.2618, "alpha": 0 } ],
            "controllers": [
                { "type": "aicardi", "label": "A", "gamma": 1, "k": 3, "h": 2 },
                { "type": "astolfi", "k_rho": 3, "k_alpha": 8, "k_beta": -1.5, "reverse": false, "v_clamp": 0.5, "omega_clamp": 1.5 },
                { "type": "park_kuipers", "k_phi": 2, "k_delta": 1, "beta": 0.4, "lambda": 2, "slowdown_radius": 1.5,
                  "deceleration_max": 0.5, "v_linear_min": 0.1, "v_linear_max": 0.5, "v_angular_max": 1 },
                { "type": "kanayama", "k_x": 10, "k_y": 64, "k_theta": 16 }
            ],
            "actuator": { "type": "ideal" },
            "sim": { "duration": 20, "integrator": "adaptive", "tolerance": 1e-9 }
        }),
        json!({
            "task": { "type": "path", "path": { "type": "waypoints", "points": [[0, 0], [2, 0], [2, 2]], "radius": 0.5 }, "speed": 0.2, "wait_distance": 0.8 },
            "starts": [ { "x": -1, "y": 0.5, "heading": 0 } ],
            "actuator": { "type": "steering", "tau_v": 0.2, "tau_kappa": 0.3, "v0": 0.1, "kappa0": 0.5 }
        }),
        json!({
            "task": { "type": "trajectory", "path": { "type": "line", "start": { "x": 1, "y": 1, "heading": 1 } }, "speed": 0 },
            "starts": [ { "x": -1, "y": 0.5, "heading": 0 } ],
            "controller": null, "controllers": [ { "label": "default" } ]
        }),
    ]
}

/// Why the parser rejected a document.
#[derive(Debug)]
struct Rejection {
    /// False: `serde_json::from_value` failed; true: `compile` did.
    compile: bool,
    field: String,
    message: String,
}

/// The parser: `Scenario::from_json` of the document's text, as the CLI reads a file, then
/// `compile`, every start included. Its field and message must be serde_path_to_error's on
/// the same document as a `serde_json::Value` (but for a list in an object's place, which
/// only the parser refuses, see `reference`): the paths `document::tree` builds on the way
/// out of a reading are those of a path-tracking deserializer.
fn parse(doc: &Value) -> Result<(), Rejection> {
    if let Err(why) = reference::agrees(doc) {
        panic!("the parser and the reference disagree: {why}");
    }
    let read = Scenario::from_json(&doc.to_string());
    let scenario = read.map_err(|e| Rejection { compile: false, field: e.field, message: e.message })?;
    scenario.compile().and_then(|c| c.poses()).map(|_| ()).map_err(|e| Rejection {
        compile: true,
        field: e.field,
        message: e.message,
    })
}

/// A check of the parser's that JSON Schema cannot express, as the error it gives.
struct Gap {
    what: &'static str,
    matches: fn(&Rejection) -> bool,
}

fn field_ends(r: &Rejection, tail: &str) -> bool {
    r.field == tail || r.field.ends_with(&format!(".{tail}"))
}

/// The parser's checks the schema leaves out (listed in docs/scenario.md, *What the schema
/// cannot express*). Each compares a value with another field or needs arithmetic.
const GAPS: &[Gap] = &[
    Gap {
        what: "task.speed < limits.v_max",
        matches: |r| r.compile && r.field == "task.speed" && r.message.contains("not below limits.v_max"),
    },
    Gap {
        what: "|task.path.curvature| <= limits.kappa_max",
        matches: |r| {
            r.compile && r.field == "task.path.curvature" && r.message.contains("turns tighter than limits.kappa_max")
        },
    },
    Gap {
        what: "task.path.radius >= 1 / limits.kappa_max",
        matches: |r| {
            r.compile && r.field == "task.path.radius" && r.message.contains("tighter than 1 / limits.kappa_max")
        },
    },
    Gap {
        what:
            "waypoint geometry: no consecutive duplicates, no corner turning back, segments long enough for the corners",
        matches: |r| {
            r.compile
                && r.field.starts_with("task.path.points[")
                && ["duplicates point", "turns back on itself", "rounding its corners"]
                    .iter()
                    .any(|m| r.message.contains(m))
        },
    },
    Gap {
        what: "controller radius >= 1 / limits.kappa_max",
        matches: |r| r.compile && field_ends(r, "radius") && r.message.contains("below 1 / limits.kappa_max"),
    },
    Gap {
        what: "astolfi k_alpha > k_rho",
        matches: |r| r.compile && field_ends(r, "k_alpha") && r.message.contains("must exceed k_rho"),
    },
    Gap {
        what: "park_kuipers v_linear_max >= v_linear_min",
        matches: |r| r.compile && field_ends(r, "v_linear_max") && r.message.contains(">= v_linear_min"),
    },
    Gap {
        what: "the actuator's v0, omega0, kappa0 within the limits",
        matches: |r| {
            r.compile && r.field.starts_with("actuator.") && r.message.contains("cannot start outside its limits")
        },
    },
    Gap {
        what: "actuator time constants >= sim.dt with rk4",
        matches: |r| r.compile && r.field.starts_with("actuator.tau_") && r.message.contains("shorter than sim.dt"),
    },
    Gap {
        what: "actuator time constants >= 1e-3 s with the adaptive integrator",
        matches: |r| {
            r.compile
                && r.field.starts_with("actuator.tau_")
                && r.message.contains("the shortest lag the adaptive integrator models")
        },
    },
    Gap {
        what: "limits.v_max * limits.kappa_max finite, and with rk4 sim.dt * max(v_max kappa_max, k2) <= 2.5",
        matches: |r| {
            r.compile
                && (r.message.contains("is not a finite turn rate") || r.message.contains("too fast for RK4 at sim.dt"))
        },
    },
    Gap {
        what: "sim.duration / sim.dt <= 2e7 steps",
        matches: |r| r.compile && r.field == "sim.duration" && r.message.contains("steps of sim.dt"),
    },
    Gap {
        what: "at most 200 000 samples per run and 4 000 000 over all runs",
        matches: |r| r.compile && r.field == "sim.record_every" && r.message.contains("would record"),
    },
    Gap {
        what: "positions within 1e6 m of the origin once a polar start is resolved against its reference",
        matches: |r| r.compile && r.field.starts_with("starts[") && r.message.contains("m from the origin"),
    },
    Gap {
        what: "each controller's label its own",
        matches: |r| r.compile && field_ends(r, "label") && r.message.contains("give each controller its own"),
    },
    Gap {
        what: "a start at the reference point (e = 0)",
        matches: |r| r.compile && r.field.starts_with("starts[") && r.message.contains("at the reference point"),
    },
];

fn gap_of(r: &Rejection) -> Option<&'static str> {
    GAPS.iter().find(|g| (g.matches)(r)).map(|g| g.what)
}

/// Structural mutations must get the same verdict from both; the others may differ only by a gap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Kind {
    /// A field no block has, at each level.
    UnknownField,
    /// A value of another JSON type (not null; an array for an object too).
    WrongType,
    /// Each `type` tag of every block (and one that does not exist) in each typed block.
    TypeTag,
    /// Each property of a typed block the document lacks, set to a valid value or to null.
    UnusedField,
    /// Each member dropped.
    Dropped,
    /// Each optional value set to null, which serde reads as absent: like a drop.
    Nulled,
    /// Numbers probed, arrays shortened and lengthened, objects emptied.
    Value,
}

impl Kind {
    /// Must the schema and the parser agree exactly (no gap may explain a difference)?
    fn strict(self) -> bool {
        matches!(self, Kind::UnknownField | Kind::WrongType | Kind::TypeTag | Kind::UnusedField)
    }
}

/// JSON pointer of `key` inside `at`.
fn child(at: &str, key: &str) -> String {
    format!("{at}/{}", key.replace('~', "~0").replace('/', "~1"))
}

/// Every node of `doc`, as (pointer, value), the root first.
fn nodes(doc: &Value) -> Vec<(String, Value)> {
    fn go(at: String, v: &Value, out: &mut Vec<(String, Value)>) {
        out.push((at.clone(), v.clone()));
        match v {
            Value::Object(m) => m.iter().for_each(|(k, x)| go(child(&at, k), x, out)),
            Value::Array(a) => a.iter().enumerate().for_each(|(i, x)| go(format!("{at}/{i}"), x, out)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    go(String::new(), doc, &mut out);
    out
}

fn with(doc: &Value, at: &str, f: impl FnOnce(&mut Value)) -> Value {
    let mut d = doc.clone();
    f(d.pointer_mut(at).expect("pointer into the document"));
    d
}

/// `doc` with the node at `at` replaced by `v` (or inserted, if its parent is an object).
fn set(doc: &Value, at: &str, v: Value) -> Value {
    if doc.pointer(at).is_some() {
        return with(doc, at, |x| *x = v);
    }
    let (parent, last) = split(at);
    with(doc, parent, |p| {
        p.as_object_mut().expect("an object to insert into").insert(last, v);
    })
}

/// The pointer's parent and last segment.
fn split(at: &str) -> (&str, String) {
    let (parent, last) = at.rsplit_once('/').expect("not the root");
    (parent, last.replace("~1", "/").replace("~0", "~"))
}

fn remove(doc: &Value, at: &str) -> Value {
    let (parent, last) = split(at);
    with(doc, parent, |p| match p {
        Value::Object(m) => {
            m.remove(&last);
        }
        Value::Array(a) => {
            a.remove(last.parse::<usize>().expect("index"));
        }
        _ => unreachable!(),
    })
}

/// The blocks with a `type` tag or a Cartesian/polar choice, and their `$defs` names.
fn typed_blocks(doc: &Value) -> Vec<(String, &'static str)> {
    let mut out = Vec::new();
    for (at, v) in nodes(doc) {
        if !v.is_object() {
            continue;
        }
        let def = match at.as_str() {
            "/task" => "task",
            "/task/path" => "path",
            "/controller" => "controller",
            "/actuator" => "actuator",
            a if a.starts_with("/controllers/") && a.matches('/').count() == 2 => "controller",
            a if a.starts_with("/starts/") && a.matches('/').count() == 2 => "start",
            _ => continue,
        };
        out.push((at, def));
    }
    out
}

/// A valid value for each property of a typed block, to set where a document lacks it.
fn sample(name: &str) -> Value {
    match name {
        "goal" | "start" => json!({ "x": 0.25, "y": -0.25, "heading": 0.5 }),
        "intermediate_goals" | "reverse" => json!(false),
        "path" => json!({ "type": "line" }),
        "speed" => json!(0.1),
        "wait_distance" => json!(1),
        "curvature" => json!(0.5),
        "points" => json!([[0, 0], [1, 0]]),
        "radius" => json!(0.5),
        "label" => json!("label"),
        "k1" | "k2" | "gamma" | "k_delta" | "v_angular_max" | "x" | "y" | "heading" | "e" => json!(1),
        "theta" | "alpha" | "v0" | "omega0" | "kappa0" => json!(0.25),
        "k" | "k_rho" => json!(3),
        "h" | "k_phi" | "lambda" => json!(2),
        "k_alpha" => json!(8),
        "k_beta" => json!(-1.5),
        "v_clamp" | "v_linear_max" | "deceleration_max" => json!(0.5),
        "omega_clamp" => json!(1.5),
        "beta" => json!(0.4),
        "slowdown_radius" => json!(1.5),
        "v_linear_min" | "tau_v" | "tau_omega" | "tau_kappa" => json!(0.1),
        "k_x" => json!(10),
        "k_y" => json!(64),
        "k_theta" => json!(16),
        other => panic!("no sample value for '{other}': add one"),
    }
}

/// Values every number in a document is set to in turn.
fn probes() -> Vec<Value> {
    let floats = [
        -1e300, -3601.0, -1.0, -1e-9, -0.0, 0.0, 1e-300, 1e-9, 1e-6, 1e-5, 9.9e-6, 1e-3, 0.05, 0.0500001, 0.1, 0.333,
        0.5, 1.0, 2.0, 3.0, 10.5, 100.0, 3600.0, 3600.5, 1e300,
    ];
    let mut out: Vec<Value> = floats.iter().map(|&f| json!(f)).collect();
    out.extend([
        json!(0),
        json!(-1),
        json!(1),
        json!(7),
        json!(1000),
        json!(4_294_967_295u64),
        json!(4_294_967_296u64),
    ]);
    out
}

/// Every `type` tag the schema names (in any block), and one no block has.
fn tags(schema: &Value) -> Vec<String> {
    let mut out: BTreeSet<String> = BTreeSet::new();
    for def in schema["$defs"].as_object().expect("$defs").values() {
        for tag in def["properties"]["type"]["enum"].as_array().into_iter().flatten() {
            out.insert(tag.as_str().expect("a string tag").to_string());
        }
    }
    assert!(out.len() >= 13, "task, path, controller and actuator tags: {out:?}");
    out.insert(String::from("dance"));
    out.into_iter().collect()
}

fn json_type(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "boolean",
        Value::Number(_) => "number",
        Value::String(_) => "string",
        Value::Array(_) => "array",
        Value::Object(_) => "object",
    }
}

/// Every mutation of `doc`: (kind, what was done, the mutated document).
fn mutations(doc: &Value, schema: &Value) -> Vec<(Kind, String, Value)> {
    let mut out = Vec::new();
    let others = [json!(null), json!(true), json!("text"), json!(1), json!([]), json!({})];
    for (at, v) in nodes(doc) {
        match &v {
            Value::Object(m) => {
                out.push((
                    Kind::UnknownField,
                    format!("{at}/bogus = 1"),
                    with(doc, &at, |x| {
                        x.as_object_mut().expect("object").insert("bogus".into(), json!(1));
                    }),
                ));
                out.push((Kind::Value, format!("{at} = {{}}"), set(doc, &at, json!({}))));
                for k in m.keys() {
                    let p = child(&at, k);
                    out.push((Kind::Dropped, format!("drop {p}"), remove(doc, &p)));
                }
            }
            Value::Array(a) => {
                for i in 0..a.len() {
                    out.push((Kind::Value, format!("drop {at}/{i}"), remove(doc, &format!("{at}/{i}"))));
                }
                if let Some(first) = a.first() {
                    for n in [999, 1000, 1001] {
                        out.push((
                            Kind::Value,
                            format!("{at} = {n} copies"),
                            set(doc, &at, Value::Array(vec![first.clone(); n])),
                        ));
                    }
                    out.push((
                        Kind::Value,
                        format!("{at} = {} + 8 copies", a.len()),
                        with(doc, &at, |x| {
                            x.as_array_mut().expect("array").extend(std::iter::repeat_n(first.clone(), 8));
                        }),
                    ));
                }
            }
            Value::Number(_) => {
                for p in probes() {
                    out.push((Kind::Value, format!("{at} = {p}"), set(doc, &at, p)));
                }
            }
            _ => {}
        }
        if !at.is_empty() {
            for o in others.iter().filter(|o| json_type(o) != json_type(&v)) {
                let kind = if o.is_null() { Kind::Nulled } else { Kind::WrongType };
                out.push((kind, format!("{at} = {o}"), set(doc, &at, o.clone())));
            }
        }
    }
    for (at, def) in typed_blocks(doc) {
        let block = doc.pointer(&at).and_then(Value::as_object).expect("typed block");
        if def != "start" {
            for tag in tags(schema) {
                out.push((
                    Kind::TypeTag,
                    format!("{at}/type = {tag}"),
                    with(doc, &at, |x| {
                        x.as_object_mut().expect("object").insert("type".into(), json!(tag));
                    }),
                ));
            }
        }
        let props = schema["$defs"][def]["properties"].as_object().expect("properties of a $def");
        for name in props.keys().filter(|k| *k != "type" && !block.contains_key(*k)) {
            for value in [sample(name), Value::Null] {
                out.push((
                    Kind::UnusedField,
                    format!("{at}/{name} = {value}"),
                    with(doc, &at, |x| {
                        x.as_object_mut().expect("object").insert(name.clone(), value.clone());
                    }),
                ));
            }
        }
    }
    out
}

#[test]
fn the_schema_is_a_valid_draft_2020_12_schema() {
    let s = schema();
    assert_eq!(s["$schema"], "https://json-schema.org/draft/2020-12/schema");
    if let Err(e) = jsonschema::meta::validate(&s) {
        panic!("docs/scenario.schema.json is not a valid schema: {e}");
    }
    assert!(s.get("$id").is_none(), "no absolute $id: the schema lives in the repository");
}

#[test]
fn every_property_has_a_title_a_description_and_a_unit() {
    let s = schema();
    let mut objects = vec![(String::from("(root)"), &s)];
    for (name, def) in s["$defs"].as_object().expect("$defs") {
        objects.push((name.clone(), def));
    }
    let units = ["(m)", "(s)", "(rad)", "(m/s)", "(1/m)", "(rad/s)", "(1/s)", "(m/s²)", "(1/m²)", "(dimensionless)"];
    for (name, obj) in objects {
        assert_eq!(obj["additionalProperties"], json!(false), "{name}: unknown fields are errors, as in the parser");
        for (key, prop) in obj["properties"].as_object().unwrap_or_else(|| panic!("{name}: properties")) {
            let title = prop["title"].as_str().unwrap_or_default();
            let description = prop["description"].as_str().unwrap_or_default();
            assert!(!title.is_empty() && !description.is_empty(), "{name}.{key}: title and description");
            let numeric = ["number", "integer"]
                .iter()
                .any(|t| prop["type"] == *t || prop["type"].as_array().is_some_and(|a| a.contains(&json!(t))));
            let no_unit = description.contains("no unit");
            assert!(
                !numeric || no_unit || units.iter().any(|u| description.contains(u)),
                "{name}.{key}: a numeric field states its unit: {description}"
            );
        }
    }
}

#[test]
fn every_example_names_the_schema_first_and_validates() {
    let v = validator();
    for (name, text, doc) in examples() {
        let after_brace = text.trim_start().strip_prefix('{').map(str::trim_start);
        assert!(
            after_brace.is_some_and(|t| t.starts_with(r#""$schema": "../docs/scenario.schema.json""#)),
            "{name}: the first key is \"$schema\": \"../docs/scenario.schema.json\""
        );
        let target = repo().join("examples").join(doc["$schema"].as_str().expect("string"));
        assert!(target.is_file(), "{name}: $schema resolves to {}", target.display());
        let errors: Vec<String> = v.iter_errors(&doc).map(|e| format!("{}: {e}", e.instance_path())).collect();
        assert!(errors.is_empty(), "{name} fails the schema: {errors:#?}");
        if let Err(r) = parse(&doc) {
            panic!("{name} fails the parser: {r:?}");
        }
    }
}

/// Records, for each object schema (the root and each `$defs` entry), which of its
/// properties `doc` sets (to anything but null).
fn properties_used(schema: &Value, node: &Value, at: &str, doc: &Value, seen: &mut BTreeMap<String, BTreeSet<String>>) {
    if let Some(r) = node.get("$ref").and_then(Value::as_str) {
        let name = r.strip_prefix("#/$defs/").expect("local $defs reference");
        let at = format!("/$defs/{name}");
        return properties_used(schema, &schema["$defs"][name], &at, doc, seen);
    }
    if let Some(branches) = node.get("anyOf").and_then(Value::as_array) {
        for (i, b) in branches.iter().enumerate() {
            let fits = b.get("$ref").is_some() || b["type"].as_str() == Some(json_type(doc));
            if fits && !doc.is_null() {
                properties_used(schema, b, &format!("{at}/anyOf/{i}"), doc, seen);
            }
        }
    }
    match doc {
        Value::Object(m) => {
            let Some(props) = node.get("properties").and_then(Value::as_object) else { return };
            for (k, v) in m {
                if !v.is_null() {
                    seen.entry(at.to_string()).or_default().insert(k.clone());
                }
                if let Some(p) = props.get(k) {
                    properties_used(schema, p, &format!("{at}/properties/{k}"), v, seen);
                }
            }
        }
        Value::Array(a) => {
            if let Some(items) = node.get("items").filter(|i| i.is_object()) {
                for x in a {
                    properties_used(schema, items, &format!("{at}/items"), x, seen);
                }
            }
        }
        _ => {}
    }
}

#[test]
fn every_property_the_schema_lists_is_accepted_by_the_parser() {
    let s = schema();
    let v = validator();
    let mut seen = BTreeMap::new();
    for doc in full_documents() {
        if let Err(r) = parse(&doc) {
            panic!("the parser rejects {doc}: {r:?}");
        }
        let errors: Vec<String> = v.iter_errors(&doc).map(|e| format!("{}: {e}", e.instance_path())).collect();
        assert!(errors.is_empty(), "the schema rejects {doc}: {errors:#?}");
        properties_used(&s, &s, "", &doc, &mut seen);
    }
    let mut objects = vec![(String::new(), &s)];
    for (name, def) in s["$defs"].as_object().expect("$defs") {
        objects.push((format!("/$defs/{name}"), def));
    }
    for (at, obj) in objects {
        let listed: BTreeSet<String> = obj["properties"].as_object().expect("properties").keys().cloned().collect();
        let used = seen.get(&at).cloned().unwrap_or_default();
        let stale: Vec<&String> = listed.difference(&used).collect();
        assert!(
            stale.is_empty(),
            "schema {at:?} lists {stale:?}, which no parsed document sets: stale, or add it to full_documents()"
        );
    }
}

#[test]
fn the_schema_and_the_parser_never_disagree() {
    let s = schema();
    let v = validator();
    let mut bases: Vec<(String, Value)> = examples().into_iter().map(|(name, _, doc)| (name, doc)).collect();
    bases.extend(full_documents().into_iter().enumerate().map(|(i, d)| (format!("full document {i}"), d)));
    let mut counts: BTreeMap<(Kind, &str), usize> = BTreeMap::new();
    let mut gaps_seen: BTreeSet<&str> = BTreeSet::new();
    let mut failures = Vec::new();
    let mut total = 0;
    for (name, base) in &bases {
        for (kind, what, doc) in mutations(base, &s) {
            total += 1;
            let schema_ok = v.is_valid(&doc);
            let parsed = parse(&doc);
            let verdict = match (&parsed, schema_ok) {
                (Ok(()), true) => "both accept",
                (Err(_), false) => "both reject",
                (Ok(()), false) => {
                    let why: Vec<String> = v.iter_errors(&doc).map(|e| format!("{}: {e}", e.instance_path())).collect();
                    failures
                        .push(format!("{name}: {what} ({kind:?}): the parser accepts, the schema rejects: {why:?}"));
                    "parser only"
                }
                (Err(r), true) => {
                    match gap_of(r) {
                        Some(g) if !kind.strict() => {
                            gaps_seen.insert(g);
                        }
                        _ => failures.push(format!(
                            "{name}: {what} ({kind:?}): the schema accepts, the parser rejects with {}: {} (not a documented gap{})",
                            r.field,
                            r.message,
                            if kind.strict() { ", and structural" } else { "" }
                        )),
                    }
                    "schema only"
                }
            };
            *counts.entry((kind, verdict)).or_default() += 1;
        }
    }
    eprintln!("{total} documents from {} bases: {counts:?}", bases.len());
    eprintln!("documented gaps met: {gaps_seen:?}");
    assert!(failures.is_empty(), "{} disagreements:\n{}", failures.len(), failures.join("\n"));
    assert!(total > 5000, "the corpus is as large as it should be: {total}");
    for kind in [
        Kind::UnknownField,
        Kind::WrongType,
        Kind::TypeTag,
        Kind::UnusedField,
        Kind::Dropped,
        Kind::Nulled,
        Kind::Value,
    ] {
        assert!(counts.contains_key(&(kind, "both reject")), "some {kind:?} mutation is rejected");
    }
    for kind in [Kind::TypeTag, Kind::UnusedField, Kind::Dropped, Kind::Nulled, Kind::Value] {
        assert!(counts.contains_key(&(kind, "both accept")), "some {kind:?} mutation is accepted");
    }
}

/// One document per gap: the schema accepts it and the parser rejects it with that gap's
/// error, so the list of gaps (and docs/scenario.md's) holds nothing that is not real.
#[test]
fn each_documented_gap_is_real() {
    let v = validator();
    let base = || {
        json!({
            "task": { "type": "trajectory", "path": { "type": "arc", "curvature": 1 }, "speed": 0.1 },
            "starts": [ { "e": 0.5, "theta": 0, "alpha": 0 } ]
        })
    };
    let posture = |sim: Value| json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "sim": sim });
    let waypoints = |points: Value| {
        json!({ "task": { "type": "trajectory", "path": { "type": "waypoints", "points": points }, "speed": 0.1 },
                "starts": [ { "x": -1, "y": 0, "heading": 0 } ] })
    };
    let mut compare = json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "controllers": [] });
    compare["controllers"] = Value::Array(vec![json!({ "type": "aicardi" }); 8]);
    compare["starts"] = Value::Array((0..100).map(|i| json!({ "x": 1 + i, "y": 0, "heading": 0 })).collect());
    compare["sim"] = json!({ "duration": 600, "record_every": 100 });
    let cases: Vec<(&str, Value)> = vec![
        ("task.speed", set(&base(), "/task/speed", json!(0.5))),
        ("curvature", set(&base(), "/task/path/curvature", json!(3.5))),
        ("task.path.radius", set(&waypoints(json!([[0, 0], [2, 0], [2, 2]])), "/task/path/radius", json!(0.3))),
        ("duplicates", waypoints(json!([[0, 0], [1, 0], [1, 0]]))),
        ("turns back", waypoints(json!([[0, 0], [2, 0], [0, 0]]))),
        ("rounding", waypoints(json!([[0, 0], [0.2, 0], [0.2, 0.2]]))),
        (
            "controller radius",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "controller": { "radius": 0.2 } }),
        ),
        (
            "k_alpha",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "controller": { "type": "astolfi", "k_alpha": 2 } }),
        ),
        (
            "v_linear_max",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "controller": { "type": "park_kuipers", "v_linear_min": 0.6 } }),
        ),
        (
            "tau_v",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "actuator": { "type": "first_order", "tau_v": 0.001 },
                    "sim": { "dt": 0.01, "integrator": "rk4" } }),
        ),
        (
            "tau_kappa",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "actuator": { "type": "steering", "tau_kappa": 1e-4 } }),
        ),
        (
            "initial speed beyond the limit",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "actuator": { "type": "first_order", "v0": 2 } }),
        ),
        ("steps", posture(json!({ "dt": 0.00001, "duration": 3600 }))),
        ("samples per run", posture(json!({ "dt": 0.001, "duration": 3600, "record_every": 1 }))),
        ("samples in all", compare),
        ("start at the goal", json!({ "starts": [ { "x": 0, "y": 0, "heading": 1 } ] })),
        (
            "one label for two controllers",
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ],
                    "controllers": [ { "label": "a" }, { "type": "aicardi", "label": "a" } ] }),
        ),
        (
            "polar start resolved too far",
            json!({ "task": { "goal": { "x": 900000, "y": 0, "heading": 0 } },
                    "starts": [ { "e": 900000, "theta": 3.0, "alpha": 0 } ] }),
        ),
        (
            "rk4 too slow for the turn rate",
            json!({ "limits": { "v_max": 400 }, "starts": [ { "x": 1, "y": 0, "heading": 0 } ],
                    "sim": { "dt": 0.01, "integrator": "rk4" } }),
        ),
    ];
    let mut met = BTreeSet::new();
    for (what, doc) in cases {
        assert!(v.is_valid(&doc), "{what}: the schema accepts {doc}");
        let r = parse(&doc).expect_err(what);
        met.insert(gap_of(&r).unwrap_or_else(|| panic!("{what}: {r:?} is a documented gap")));
    }
    let all: BTreeSet<&str> = GAPS.iter().map(|g| g.what).collect();
    assert_eq!(met, all, "every gap has its case");
}

/// Checks what the schema adds beyond types and ranges: conditionals across blocks.
#[test]
fn cross_block_rules_the_schema_does_express() {
    let v = validator();
    let start = json!([{ "x": 1, "y": 0, "heading": 0 }]);
    let both =
        json!({ "starts": start, "controller": { "type": "aicardi" }, "controllers": [ { "type": "astolfi" } ] });
    let kanayama_posture = json!({ "starts": start, "controller": { "type": "kanayama" } });
    let kanayama_listed = json!({ "starts": start, "controllers": [ { "type": "aicardi" }, { "type": "kanayama" } ] });
    let null_controller = json!({ "starts": start, "controller": null, "controllers": [ { "type": "astolfi" } ] });
    for (doc, ok) in [(both, false), (kanayama_posture, false), (kanayama_listed, false), (null_controller, true)] {
        assert_eq!(v.is_valid(&doc), ok, "schema on {doc}");
        assert_eq!(parse(&doc).is_ok(), ok, "parser on {doc}");
    }
    let mut m = Map::new();
    m.insert("starts".into(), start);
    m.insert("$schema".into(), json!("https://example.invalid/anything"));
    assert!(v.is_valid(&Value::Object(m.clone())) && parse(&Value::Object(m)).is_ok(), "$schema may be any string");
}

/// serde's derived structs also read a JSON array of their fields in declaration order
/// (serde_json reads `"limits": [0.4, 2]` as v_max = 0.4, kappa_max = 2, and `"sim": []` as
/// the defaults, silently). The schema does not describe that form, and the parser refuses it
/// as the schema does, naming the field.
#[test]
fn an_object_given_as_an_array_is_refused_as_the_schema_refuses_it() {
    let v = validator();
    for (doc, field, expected) in [
        (
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "limits": [0.4, 2] }),
            "limits",
            "the limits: an object",
        ),
        (json!({ "starts": [ [1, 0, 0] ] }), "starts[0]", "a start: an object"),
        (
            json!({ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "sim": [] }),
            "sim",
            "the integration settings: an object",
        ),
    ] {
        assert!(!v.is_valid(&doc), "the schema rejects {doc}");
        let e = Scenario::from_json(&doc.to_string()).expect_err("the parser rejects it");
        assert_eq!(e.field, field, "{doc}");
        assert!(e.message.starts_with(&format!("invalid type: sequence, expected {expected}")), "{doc}: {e}");
        assert!(reference::tracked(&doc).is_ok(), "serde_json's own reading would have taken {doc}");
    }
}
