//! WebAssembly bindings: converts JS values to and from the core crate, and nothing more.
//!
//! Every export takes the scenario document (docs/scenario.md) as a plain JS object and throws
//! a JS `Error` whose message is core's `field: message` text (its `field` property
//! holds the field path alone). Sample series come back as `Float64Array`s.

use js_sys::{Array, Float64Array, Object, Reflect, Uint8Array};
use pathmanifold::{self as pm, zone, Pose, Run, Scenario, ZoneCheck};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &'static str = r#"
/** A pose: x, y in metres, heading in radians (counter-clockwise from +x). */
export interface Pose { x: number; y: number; heading: number }
/** One start: Cartesian (world) or polar relative to the reference at t = 0. */
export type Start = Pose | { e: number; theta: number; alpha: number };
export type PathDoc =
  | { type: "arc"; start?: Pose; curvature: number }
  | { type: "line"; start?: Pose }
  | { type: "waypoints"; points: [number, number][]; radius?: number | null };
/** The scenario document of docs/scenario.md; every block but `starts` is optional. */
export interface Scenario {
  name?: string;
  limits?: { v_max?: number; kappa_max?: number };
  task?:
    | { type?: "posture"; goal?: Pose; intermediate_goals?: boolean }
    | { type: "trajectory"; path: PathDoc; speed: number }
    | { type: "path"; path: PathDoc; speed: number; wait_distance?: number };
  starts: Start[];
  controller?: ControllerDoc;
  controllers?: ControllerDoc[];
  actuator?: { type?: "ideal" } | { type: "first_order"; tau_v?: number; tau_omega?: number; v0?: number; omega0?: number };
  sim?: { dt?: number; duration?: number; stop_distance?: number; record_every?: number; zones?: boolean };
}
/** A controller and its parameters; unset ones take their published defaults. */
export type ControllerDoc =
  | { type?: "kim_minor"; label?: string; k1?: number | null; k2?: number | null; radius?: number | null }
  | { type: "aicardi"; label?: string; gamma?: number; k?: number; h?: number }
  | { type: "astolfi"; label?: string; k_rho?: number; k_alpha?: number; k_beta?: number; reverse?: boolean; v_clamp?: number; omega_clamp?: number }
  | { type: "park_kuipers"; label?: string; k_phi?: number; k_delta?: number; beta?: number; lambda?: number; slowdown_radius?: number;
      deceleration_max?: number; v_linear_min?: number; v_linear_max?: number; v_angular_max?: number }
  | { type: "kanayama"; label?: string; k_x?: number; k_y?: number; k_theta?: number };
/** A run's summary (units: m, s, rad, 1/m). */
export interface Summary {
  converged: boolean; time: number | null; duration: number; final_e: number;
  max_v: number; max_abs_kappa: number; max_v_actual: number; max_abs_kappa_actual: number;
  path_length: number; circle: "I" | "II"; zone: 1 | 2 | 3 | null; controller: string; k1: number | null; k2: number | null; radius: number;
  violations: { v: number; kappa: number }; rate: number | null; steps: number; substeps: number; captured_at: number | null;
}
export interface Leg {
  goal: Pose; intermediate: boolean; start_time: number; end_time: number; k1: number | null; k2: number | null;
  circle: "I" | "II"; start_error: { e: number; theta: number; alpha: number };
}
export type SeriesName = "t" | "x" | "y" | "heading" | "e" | "theta" | "alpha" | "z1" | "z2" | "v" | "omega" | "kappa"
  | "v_cmd" | "omega_cmd" | "kappa_cmd" | "ref_x" | "ref_y" | "ref_heading" | "leg";
/** One robot's run; `fingerprint` is a hex 64-bit hash of every sample's bits. */
export interface Run { summary: Summary; legs: Leg[]; samples: Record<SeriesName, Float64Array>; fingerprint: string }
/** The entry of a start that was rejected (the other starts still ran). */
export interface RejectedStart { error: { field: string; message: string } }
/** In compare mode (`controllers`), `groups` holds every controller's runs; `runs` is the first's. */
export interface SimulationResult {
  runs: (Run | RejectedStart)[];
  groups?: { label: string; controller: string; runs: (Run | RejectedStart)[] }[];
  /** Messages of the rejected starts, if any. */
  errors?: string[];
}
export interface ManifoldCircles { radius: number; circles: { circle: "I" | "II"; x: number; y: number }[] }
"#;

/// Installs the panic hook (a panic would be a bug: no input reaches one).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

fn error(e: &pm::Error) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    let _ = Reflect::set(&err, &"field".into(), &e.field.as_str().into());
    err.into()
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| js_sys::Error::new(&format!("output: {e}")).into())
}

fn set(target: &Object, key: &str, value: &JsValue) -> Result<(), JsValue> {
    Reflect::set(target, &key.into(), value).map(|_| ())
}

/// Reads a scenario document from a JS object, with exactly the JSON semantics of the
/// CLI: unknown fields are errors, and so are non-finite numbers (which JSON cannot
/// carry; they arrive as the strings "NaN", "Infinity", "-Infinity").
fn scenario(value: JsValue) -> Result<Scenario, JsValue> {
    let json = to_json(&value, 0).map_err(|e| error(&pm::Error::new("", e)))?;
    Scenario::deserialize_named(json).map_err(|e| error(&e))
}

/// Deepest nesting accepted in a scenario object (a real one is 5 levels deep).
const MAX_DEPTH: usize = 32;

/// Converts a JS value to JSON data. Integral numbers become integers, so `record_every:
/// 10` reads as a count; functions, symbols and `undefined` are errors or omitted as in
/// `JSON.stringify`.
fn to_json(v: &JsValue, depth: usize) -> Result<serde_json::Value, String> {
    use serde_json::Value;
    if depth > MAX_DEPTH {
        return Err(format!("nested deeper than {MAX_DEPTH} levels (or cyclic)"));
    }
    if v.is_null() {
        return Ok(Value::Null);
    }
    if let Some(b) = v.as_bool() {
        return Ok(Value::Bool(b));
    }
    if let Some(x) = v.as_f64() {
        return Ok(if !x.is_finite() {
            Value::String(x.to_string().replace("inf", "Infinity"))
        } else if x.fract() == 0.0 && x.abs() < 9.0e15 {
            Value::from(x as i64)
        } else {
            serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
        });
    }
    if let Some(s) = v.as_string() {
        return Ok(Value::String(s));
    }
    if Array::is_array(v) {
        let a: &Array = v.unchecked_ref();
        return a.iter().map(|item| to_json(&item, depth + 1)).collect::<Result<Vec<_>, _>>().map(Value::Array);
    }
    if v.is_object() && !v.is_function() {
        let mut map = serde_json::Map::new();
        for entry in Object::entries(v.unchecked_ref()).iter() {
            let pair: &Array = entry.unchecked_ref();
            let value = pair.get(1);
            if value.is_undefined() || value.is_function() {
                continue;
            }
            map.insert(pair.get(0).as_string().unwrap_or_default(), to_json(&value, depth + 1)?);
        }
        return Ok(Value::Object(map));
    }
    Err(String::from(if v.is_undefined() {
        "no scenario given (undefined)"
    } else {
        "not JSON data (a function, symbol or bigint)"
    }))
}

fn compiled(value: JsValue) -> Result<pm::Compiled, JsValue> {
    scenario(value)?.compile().map_err(|e| error(&e))
}

fn pose_js(p: &Pose) -> Result<JsValue, JsValue> {
    let o = Object::new();
    set(&o, "x", &p.position.x.into())?;
    set(&o, "y", &p.position.y.into())?;
    set(&o, "heading", &pm::wrap(p.heading).into())?;
    Ok(o.into())
}

/// A run as `{ summary, legs, samples }`, each sample series a `Float64Array`: views of
/// one buffer per run (one allocation for the JS heap to track, not nineteen).
fn run_js(run: &Run) -> Result<JsValue, JsValue> {
    let o = Object::new();
    set(&o, "summary", &to_js(&run.summary)?)?;
    set(&o, "legs", &to_js(&run.legs)?)?;
    let samples = Object::new();
    let n = run.samples.len();
    let total = u32::try_from(n * pm::SERIES.len()).map_err(|_| JsValue::from_str("samples: too many"))?;
    // A finished run's series lie back to back: one copy. (Otherwise, one per series.)
    let buffer = match run.samples.as_flat() {
        Some(flat) => Float64Array::from(flat),
        None => {
            let buffer = Float64Array::new_with_length(total);
            for (i, (_, values)) in run.samples.series().enumerate() {
                let begin = (i * n) as u32; // within `total`, checked above
                buffer.subarray(begin, begin + n as u32).copy_from(values);
            }
            buffer
        }
    };
    for (i, name) in pm::SERIES.iter().enumerate() {
        let begin = (i * n) as u32; // within `total`, checked above
        set(&samples, name, &buffer.subarray(begin, begin + n as u32).into())?;
    }
    set(&o, "samples", &samples.into())?;
    set(&o, "fingerprint", &format!("{:016x}", run.samples.fingerprint()).into())?;
    Ok(o.into())
}

/// Runs every start of `scenario`; returns the result document `{ runs: [...] }`.
///
/// Each run also carries `fingerprint`, a hex 64-bit hash of all its samples' bits. A
/// document-level error throws; a bad start does not stop the others: its entry is
/// `{ error: { field, message } }` and `errors` lists the messages.
#[wasm_bindgen(unchecked_return_type = "SimulationResult")]
pub fn simulate(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<JsValue, JsValue> {
    let doc = self::scenario(scenario)?;
    let groups = pm::simulate_groups(&doc).map_err(|e| error(&e))?;
    let runs_js = |runs: &[Result<Run, pm::Error>]| -> Result<Array, JsValue> {
        runs.iter()
            .map(|r| match r {
                Ok(run) => run_js(run),
                Err(e) => {
                    let o = Object::new();
                    let detail = Object::new();
                    set(&detail, "field", &e.field.as_str().into())?;
                    set(&detail, "message", &e.message.as_str().into())?;
                    set(&o, "error", &detail.into())?;
                    Ok(o.into())
                }
            })
            .collect()
    };
    let result = Object::new();
    set(&result, "runs", &runs_js(&groups[0].runs)?.into())?;
    let errors: Array = groups[0].errors().map(|e| JsValue::from(e.to_string())).collect();
    if errors.length() > 0 {
        set(&result, "errors", &errors.into())?;
    }
    if groups.len() > 1 {
        let out = Array::new();
        for g in &groups {
            let o = Object::new();
            set(&o, "label", &g.label.as_str().into())?;
            set(&o, "controller", &g.controller.into())?;
            set(&o, "runs", &runs_js(&g.runs)?.into())?;
            out.push(&o);
        }
        set(&result, "groups", &out.into())?;
    }
    Ok(result.into())
}

/// Runs `scenario` and returns the result document as JSON text, exactly as the CLI's
/// `simulate` prints it (for downloads).
#[wasm_bindgen(js_name = simulateJson)]
pub fn simulate_json(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<String, JsValue> {
    let groups = pm::simulate_groups(&self::scenario(scenario)?).map_err(|e| error(&e))?;
    serde_json::to_string(&pm::ResultDoc::of_groups(&groups))
        .map_err(|e| js_sys::Error::new(&format!("output: {e}")).into())
}

/// Runs `scenario` and returns the CSV table of the CLI's `simulate --csv`.
#[wasm_bindgen(js_name = simulateCsv)]
pub fn simulate_csv(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<String, JsValue> {
    let groups = pm::simulate_groups(&self::scenario(scenario)?).map_err(|e| error(&e))?;
    Ok(pm::csv(&groups))
}

/// Validates `scenario`; returns the world start poses `[{ x, y, heading }]` (polar
/// starts resolved against the reference at `t = 0`) or throws the named error.
#[wasm_bindgen(js_name = resolveStarts, unchecked_return_type = "Pose[]")]
pub fn resolve_starts(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    let c = compiled(scenario)?;
    c.starts.iter().map(pose_js).collect::<Result<Array, JsValue>>().map(Into::into)
}

/// The reference path of `scenario` as `[x0, y0, x1, y1, ...]` (m), sampled every
/// `step` m up to `length` m; empty for posture regulation.
#[wasm_bindgen(js_name = referencePath)]
pub fn reference_path(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    length: f64,
    step: f64,
) -> Result<Float64Array, JsValue> {
    let c = compiled(scenario)?;
    if !(step.is_finite() && step > 0.0 && length.is_finite() && length >= 0.0) {
        return Err(js_sys::Error::new("referencePath: step must be > 0 and length >= 0").into());
    }
    let pts = match &c.scene.task {
        pm::Task::Posture { .. } => Vec::new(),
        pm::Task::Trajectory { path, .. } | pm::Task::PathFollowing { path, .. } => path.polyline(step, length),
    };
    Ok(Float64Array::from(pts.iter().flat_map(|p| [p.x, p.y]).collect::<Vec<f64>>().as_slice()))
}

/// Centres of the manifold circles I and II for a reference at `(x, y, heading)` and the
/// scenario's radius: `{ radius, circles: [{ circle: "I", x, y }, { circle: "II", x, y }] }`.
#[wasm_bindgen(js_name = manifoldCircles, unchecked_return_type = "ManifoldCircles")]
pub fn manifold_circles(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    x: f64,
    y: f64,
    heading: f64,
) -> Result<JsValue, JsValue> {
    let c = compiled(scenario)?;
    let radius = c.scene.radius();
    let m = pm::PathManifold::new(radius);
    let circles = Array::new();
    for (circle, centre) in m.circles(&Pose::new(x, y, heading)) {
        let o = Object::new();
        set(&o, "circle", &to_js(&circle)?)?;
        set(&o, "x", &centre.x.into())?;
        set(&o, "y", &centre.y.into())?;
        circles.push(&o);
    }
    let out = Object::new();
    set(&out, "radius", &radius.into())?;
    set(&out, "circles", &circles.into())?;
    Ok(out.into())
}

fn posture_goal(c: &pm::Compiled) -> Result<Pose, JsValue> {
    match &c.scene.task {
        pm::Task::Posture { goal } => Ok(*goal),
        _ => Err(error(&pm::Error::new("task.type", "zones are defined for posture regulation"))),
    }
}

/// The zone (1, 2 or 3) of a start at `(x, y)` for the scenario's posture goal and limits.
#[wasm_bindgen(js_name = zoneAt)]
pub fn zone_at(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    x: f64,
    y: f64,
) -> Result<u8, JsValue> {
    let c = compiled(scenario)?;
    let goal = posture_goal(&c)?;
    let p = Pose::new(x, y, 0.0);
    if !p.is_finite() || (p.position - goal.position).length() < pm::E_GUARD {
        return Err(js_sys::Error::new("zoneAt: the point must be finite and off the goal").into());
    }
    Ok(zone::classify(&c.scene.limits, c.scene.radius(), &p, &goal, &ZoneCheck::default()) as u8)
}

/// Zones over an `nx` x `ny` grid from `(x0, y0)` with spacing `step` (m), row by row;
/// 0 marks the goal cell. At most 10 000 cells. `headings` (1 to 64) initial headings
/// are tried per cell (the summaries use 16; fewer is a faster, coarser estimate).
#[wasm_bindgen(js_name = zoneGrid)]
#[allow(clippy::too_many_arguments)]
pub fn zone_grid(
    scenario: JsValue,
    x0: f64,
    y0: f64,
    step: f64,
    nx: u32,
    ny: u32,
    headings: u32,
) -> Result<Uint8Array, JsValue> {
    let c = compiled(scenario)?;
    let goal = posture_goal(&c)?;
    let cells = u64::from(nx) * u64::from(ny);
    if !(x0.is_finite() && y0.is_finite() && step.is_finite() && step > 0.0) || cells == 0 || cells > 10_000 {
        return Err(js_sys::Error::new("zoneGrid: needs finite x0, y0, step > 0 and 1 to 10000 cells").into());
    }
    let grid =
        zone::Grid { min: pm::DVec2::new(x0, y0), step: pm::DVec2::splat(step), nx: nx as usize, ny: ny as usize };
    if !(1..=64).contains(&headings) {
        return Err(js_sys::Error::new("zoneGrid: headings must be 1 to 64").into());
    }
    let check = ZoneCheck { headings: headings as usize, ..ZoneCheck::default() };
    let zones = zone::grid(&c.scene.limits, c.scene.radius(), &goal, &grid, &check);
    Ok(Uint8Array::from(zones.iter().map(|z| z.map_or(0, |z| z as u8)).collect::<Vec<u8>>().as_slice()))
}

/// Intermediate goals the planner picks for a start at `(x, y, heading)` towards the
/// scenario's posture goal (Sec. V-B): `[]` when the direct run keeps the curvature
/// bound, else the goal poses of the legs before the last.
#[wasm_bindgen(js_name = planIntermediateGoals, unchecked_return_type = "Pose[]")]
pub fn plan_intermediate_goals(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    x: f64,
    y: f64,
    heading: f64,
) -> Result<JsValue, JsValue> {
    let mut c = compiled(scenario)?;
    posture_goal(&c)?;
    c.scene.intermediate_goals = true;
    c.scene.zones = false;
    let run = pm::run(&c.scene, Pose::new(x, y, heading)).map_err(|e| error(&e))?;
    run.legs
        .iter()
        .filter(|l| l.intermediate)
        .map(|l| pose_js(&l.goal))
        .collect::<Result<Array, JsValue>>()
        .map(Into::into)
}

/// Basin map of controller `controller` (index into the scenario's `controllers`, 0 for
/// a single `controller`) over an `nx` x `ny` grid from `(x0, y0)` with spacing `step`
/// (m), every start at `heading` (rad): `{ codes: Uint8Array, times: Float64Array }` row
/// by row. Codes: 0 the reference point, 1 converged within the limits, 2 converged over
/// a limit, 3 not converged; times in s, -1 where not converged. At most 10 000 cells.
#[wasm_bindgen(js_name = sweepGrid, unchecked_return_type = "{ codes: Uint8Array; times: Float64Array }")]
#[allow(clippy::too_many_arguments)]
pub fn sweep_grid(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    controller: u32,
    x0: f64,
    y0: f64,
    step: f64,
    nx: u32,
    ny: u32,
    heading: f64,
) -> Result<JsValue, JsValue> {
    let c = self::scenario(scenario)?.compile_scene().map_err(|e| error(&e))?;
    let (_, config) = c.controllers.get(controller as usize).ok_or_else(|| {
        error(&pm::Error::new(
            "controllers",
            format!("no controller {controller}: the scenario has {}", c.controllers.len()),
        ))
    })?;
    if u64::from(nx) * u64::from(ny) > 10_000 || !(step.is_finite() && step > 0.0) {
        return Err(js_sys::Error::new("sweepGrid: needs step > 0 and at most 10000 cells").into());
    }
    let grid =
        zone::Grid { min: pm::DVec2::new(x0, y0), step: pm::DVec2::splat(step), nx: nx as usize, ny: ny as usize };
    let scene = pm::Scene { controller: *config, ..c.scene };
    let cells = pm::sweep::sweep(&scene, &grid, &[heading]).map_err(|e| error(&e))?;
    let codes: Vec<u8> = cells.iter().map(|c| pm::sweep::Cell::code(c.as_ref())).collect();
    let times: Vec<f64> = cells.iter().map(|c| c.and_then(|c| c.time).unwrap_or(-1.0)).collect();
    let out = Object::new();
    set(&out, "codes", &Uint8Array::from(codes.as_slice()).into())?;
    set(&out, "times", &Float64Array::from(times.as_slice()).into())?;
    Ok(out.into())
}

/// Runs one of the shared benchmark workloads (`core::bench`) and returns its step count,
/// for the Node harness to time: `"fig5"` (dt = 1 ms), `"fig5_page"` (dt = 10 ms),
/// `"fig5_bare"` (dt = 10 ms, recording only the first and last states),
/// `"sweep"` (64 x 64 basin map; returns cells), `"floor"` and `"floor_b"` (200 000
/// steps' worth of one RK4 step's elementary functions: all through `libm`, or as the
/// simulator computes them; see `core::bench`).
#[wasm_bindgen(js_name = benchRun)]
pub fn bench_run(name: &str) -> Result<f64, JsValue> {
    use pm::bench as b;
    Ok(match name {
        "fig5" => b::run_scenario(&b::fig5(0.001, 10)) as f64,
        "fig5_page" => b::run_scenario(&b::fig5(0.01, 2)) as f64,
        "fig5_bare" => b::run_scenario(&b::fig5(0.01, u32::MAX)) as f64,
        "sweep" => b::run_sweep() as f64,
        "floor" | "floor_b" => {
            let n = 200_000;
            let checksum = if name == "floor" { b::transcendental_floor(n) } else { b::elementary_floor(n) };
            if checksum.is_finite() {
                n as f64
            } else {
                0.0
            }
        }
        other => return Err(js_sys::Error::new(&format!("benchRun: unknown workload '{other}'")).into()),
    })
}

/// A run being stepped, for animation: `new Simulation(scenario, index)` runs start `index`.
#[wasm_bindgen]
pub struct Simulation {
    inner: pm::Simulation,
}

#[wasm_bindgen]
impl Simulation {
    /// Starts start `index` of `scenario`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
        index: u32,
    ) -> Result<Simulation, JsValue> {
        let c = compiled(scenario)?;
        let start = c.starts.get(index as usize).ok_or_else(|| {
            error(&pm::Error::new("starts", format!("no start {index}: the scenario has {}", c.starts.len())))
        })?;
        let inner = pm::Simulation::new(&c.scene, *start).map_err(|e| error(&e))?;
        Ok(Simulation { inner })
    }

    /// Advances up to `steps` time steps; returns `false` once the run is done.
    pub fn step(&mut self, steps: u32) -> bool {
        for _ in 0..steps {
            if !self.inner.step() {
                return false;
            }
        }
        !self.inner.is_done()
    }

    /// Simulated time (s).
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.inner.time()
    }

    /// True once the run has stopped.
    #[wasm_bindgen(getter)]
    pub fn done(&self) -> bool {
        self.inner.is_done()
    }

    /// The robot pose `{ x, y, heading }` (heading wrapped into (-pi, pi]).
    #[wasm_bindgen(unchecked_return_type = "Pose")]
    pub fn pose(&self) -> Result<JsValue, JsValue> {
        pose_js(&self.inner.pose())
    }

    /// The reference pose `{ x, y, heading }`.
    #[wasm_bindgen(unchecked_return_type = "Pose")]
    pub fn reference(&self) -> Result<JsValue, JsValue> {
        pose_js(&self.inner.reference())
    }

    /// The polar error `{ e, theta, alpha }` (angles continuous).
    pub fn error(&self) -> Result<JsValue, JsValue> {
        let p = self.inner.error();
        let o = Object::new();
        set(&o, "e", &p.e.into())?;
        set(&o, "theta", &p.theta.into())?;
        set(&o, "alpha", &p.alpha.into())?;
        Ok(o.into())
    }

    /// The run so far as `{ summary, legs, samples }` (consumes the simulation).
    #[wasm_bindgen(unchecked_return_type = "Run")]
    pub fn finish(self) -> Result<JsValue, JsValue> {
        run_js(&self.inner.into_run())
    }
}
