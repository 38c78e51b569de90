//! The page's simulation, one stateful object per Web Worker (as wasm-bindgen's
//! wasm-in-web-worker example holds one object per worker): `new Lab()`, then, for every
//! edit, `load(scenario, limit)` followed by `advance(ms)` until it reports `done`, and
//! `zones(ms)` until it returns `null`.
//!
//! `load` compiles the document once and compares it with the one loaded before: when
//! every block but `starts` is the same (limits, task, controllers, actuator, integration
//! settings), only the starts whose pose (or error) changed are run again; a drag
//! re-simulates only the robot it moves. `advance` runs the starts still to do in
//! lockstep pairs, every controller each, until a time budget is spent, so a heavy
//! scenario arrives in parts and the worker can hear about a newer edit in between.
//! Zones are measured afterwards, per start, by `zones`: a drag never waits for them.

use crate::convert::{self, error};
use js_sys::Array;
use pathmanifold::analysis::{classify, ZoneCheck};
use pathmanifold::document::Compiled;
use pathmanifold::{run_starts_within, Actuator, Budget, Error, Pose, RunOptions, Task};
use wasm_bindgen::prelude::*;

/// The most time (ms) one part of the page's work (a pair of starts, every controller
/// each) may take before it is stopped with core's budget error, so that a value that makes
/// the runs endless (`v_max = 1e6`) is refused, by name, within the second the page
/// promises. The heaviest pair of the presets (path following) takes about 85 ms of wasm on
/// this project's 2-core machine, a tenth of it; switched to RK4 at dt = 1 ms, about 280 ms.
pub const PAIR_MS: f64 = 800.0;

/// Most samples of a run the page is handed to draw: a longer recording (Fig. 6 for an
/// hour, 180 000 samples a run) is drawn from every `every`-th sample (`Samples::every`,
/// the plan's `every`). Copying, plotting and stroking all of them held the page's main
/// thread for 270 to 415 ms at a time; the summaries and fingerprints are the whole
/// runs', and the exports hold every sample. The presets record at most 4 500.
pub const SHOWN_SAMPLES: f64 = 10_000.0;

/// The worker's clock (ms).
fn now() -> f64 {
    js_sys::Date::now()
}

/// A scenario being simulated in a worker, with what it has computed of it.
#[wasm_bindgen]
#[derive(Default)]
pub struct Lab {
    /// The last scenario loaded, compiled.
    compiled: Option<Compiled>,
    /// What identifies its scenes (see `load`).
    scenes: String,
    /// Per simulated start (the first `limit`): its runs are those of the loaded scenario.
    fresh: Vec<bool>,
    /// Per simulated start: its zone is still to measure.
    zone: Vec<bool>,
    /// Starts still to run, the next last.
    todo: Vec<usize>,
}

#[wasm_bindgen]
impl Lab {
    /// A lab with nothing loaded.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Lab {
        Lab::default()
    }

    /// Loads `scenario`, of which at most `limit` starts are simulated, and returns the
    /// plan as JSON text (a `LabPlan`): `{ full, total, shown, groups, starts, rejected,
    /// settings, runs, reference, radius, zones }`. `scenes` is any text that changes whenever a block of
    /// the document other than `starts` does (the page passes the document's JSON without
    /// its starts): while it stays the same, only the starts whose pose (or error) changed
    /// are run again, else every start is and `full` is true.
    /// `starts` holds each simulated start's world pose (`null` for a rejected one),
    /// `rejected` the `{ index, field, message }` of the rejected starts, `settings` the
    /// values in force by document path (the document's, or the defaults core applied),
    /// `runs` how many starts will run, `reference` the
    /// reference R at `t = 0` (the posture goal or the path's start), `radius` the manifold's,
    /// `zones` whether `zones` will measure them, and `every` every how many of the up to
    /// `recorded` samples of a run `advance` hands over (see [`SHOWN_SAMPLES`]). A document error throws and leaves
    /// the lab as it was.
    pub fn load(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
        limit: u32,
        scenes: String,
    ) -> Result<String, JsValue> {
        // Only the starts the lab runs are compiled: the samples they record are bounded, not
        // those of starts it leaves to the exports (which run the whole document).
        let doc = convert::scenario(&scenario)?;
        let total = doc.starts.len();
        let shown = total.min(limit.max(1) as usize);
        let compiled = doc.compile_first(shown).map_err(|e| convert::error(&e))?;
        let old = self.compiled.as_ref();
        let same = old.is_some() && scenes == self.scenes;
        let measure = compiled.options.zones && compiled.scene().task().is_posture();
        let (mut fresh, mut zone) = (vec![false; shown], vec![false; shown]);
        for i in 0..shown {
            let kept =
                same && self.fresh.get(i) == Some(&true) && old.and_then(|p| p.starts.get(i)) == compiled.starts.get(i);
            let bad = compiled.starts[i].is_err();
            fresh[i] = kept || bad;
            zone[i] = measure && !bad && (!kept || self.zone.get(i) == Some(&true));
        }
        let todo: Vec<usize> = (0..shown).rev().filter(|&i| !fresh[i]).collect();
        let plan = plan(&compiled, !same, total, shown, todo.len(), measure);
        *self = Lab { compiled: Some(compiled), scenes, fresh, zone, todo };
        Ok(plan)
    }

    /// Runs the starts still to do, two at a time, until about `budget_ms` have passed
    /// (at least one pair). Returns `[[index, runs], ...]`, `runs` holding the run of start
    /// `index` with each controller (the binding's `Run`, or a rejected start's `{ error
    /// }`); an empty array once every start has run. An error that is not a start's own
    /// (a limit on the work of a request) throws; the lab then forgets the scenario.
    #[wasm_bindgen(unchecked_return_type = "[index: number, runs: (Run | RejectedStart)[]][]")]
    pub fn advance(&mut self, budget_ms: f64) -> Result<Array, JsValue> {
        let started = js_sys::Date::now();
        let entries = Array::new();
        while !self.todo.is_empty() {
            let pair: Vec<usize> = (0..2).filter_map(|_| self.todo.pop()).collect();
            if let Err(e) = self.run_pair(&pair, &entries) {
                self.clear();
                return Err(error(&e));
            }
            if js_sys::Date::now() - started >= budget_ms {
                break;
            }
        }
        Ok(entries)
    }

    /// Measures the zones still to measure (posture tasks whose document asks for zones)
    /// until about `budget_ms` have passed: `[[index, zone], ...]`, or `null` once none is
    /// left. The zone is what the runner reports in `summary.zone`.
    #[wasm_bindgen(unchecked_return_type = "[index: number, zone: 1 | 2 | 3][] | null")]
    pub fn zones(&mut self, budget_ms: f64) -> JsValue {
        let Some(compiled) = &self.compiled else { return JsValue::NULL };
        let scene = compiled.scene();
        let (Task::Posture { goal }, Some(_)) = (scene.task(), self.zone.iter().position(|&z| z)) else {
            return JsValue::NULL;
        };
        let started = js_sys::Date::now();
        let out = Array::new();
        while let Some(i) = self.zone.iter().position(|&z| z) {
            self.zone[i] = false;
            let Some(Ok(start)) = compiled.starts.get(i) else { continue };
            // A zone check is bounded by itself (16 short runs); a budget error leaves the zone unknown.
            let Ok(zone) =
                classify(scene.limits(), scene.radius(), start, goal, &ZoneCheck::default(), &Budget::default())
            else {
                continue;
            };
            out.push(&Array::of2(&(i as u32).into(), &(zone as u8).into()));
            if js_sys::Date::now() - started >= budget_ms {
                break;
            }
        }
        out.into()
    }
}

impl Lab {
    /// Runs starts `pair` with every controller and appends their entries.
    fn run_pair(&mut self, pair: &[usize], entries: &Array) -> Result<(), Error> {
        let Some(compiled) = &self.compiled else { return Ok(()) };
        let poses: Vec<Pose> = pair.iter().filter_map(|&i| compiled.starts[i].as_ref().ok().copied()).collect();
        let options = RunOptions { zones: false, ..compiled.options };
        let budget = Budget::new(options.budget).with_deadline(now, PAIR_MS);
        // Every controller of the pair together, before any of them runs (as `run_groups`).
        budget.afford(compiled.scenes.iter().map(|(_, s)| s.least_evaluations() * poses.len() as f64).sum())?;
        let every = every(compiled);
        let per_group: Vec<Vec<Result<pathmanifold::Run, Error>>> =
            compiled.scenes.iter().map(|(_, scene)| run_starts_within(scene, &poses, &options, &budget)).collect();
        for (k, &index) in pair.iter().enumerate() {
            let runs = Array::new();
            for group in &per_group {
                let entry = match &group[k] {
                    Ok(run) => convert::run_drawn(run, every),
                    // A start's own error was caught when compiling; any other stops the request.
                    Err(e) if e.field.starts_with("starts") => convert::rejected(e),
                    Err(e) => return Err(e.clone()),
                };
                runs.push(&entry.map_err(|_| Error::new("", "a run could not be handed to JavaScript"))?);
            }
            entries.push(&Array::of2(&(index as u32).into(), &runs));
            self.fresh[index] = true;
        }
        Ok(())
    }

    /// Forgets the scenario: the next `load` runs every start.
    fn clear(&mut self) {
        self.compiled = None;
        self.todo.clear();
    }
}

/// JSON text being written: the plan is handed over as one string (for `JSON.parse`).
struct Json(String);

impl Json {
    /// Starts a value: a comma unless it is the first in its object or array, then the key.
    #[inline(never)]
    fn key(&mut self, key: &str) {
        if !(self.0.ends_with('{') || self.0.ends_with('[')) {
            self.0.push(',');
        }
        if !key.is_empty() {
            self.text(key);
            self.0.push(':');
        }
    }

    #[inline(never)]
    fn text(&mut self, text: &str) {
        self.0.push_str(&serde_json::to_string(text).unwrap_or_default());
    }

    #[inline(never)]
    fn num(&mut self, key: &str, value: f64) {
        self.key(key);
        // (serde_json's writer, the shortest digits: core's float formatting stays out of the package.)
        self.0.push_str(&serde_json::to_string(&value).unwrap_or_default());
    }

    fn flag(&mut self, key: &str, value: bool) {
        self.key(key);
        self.0.push_str(if value { "true" } else { "false" });
    }

    fn string(&mut self, key: &str, value: &str) {
        self.key(key);
        self.text(value);
    }

    #[inline(never)]
    fn pose(&mut self, key: &str, p: &Pose) {
        self.open(key, '{');
        self.num("x", p.position.x);
        self.num("y", p.position.y);
        self.num("heading", pathmanifold::wrap(p.heading));
        self.close('}');
    }

    #[inline(never)]
    fn open(&mut self, key: &str, bracket: char) {
        self.key(key);
        self.0.push(bracket);
    }

    fn close(&mut self, bracket: char) {
        self.0.push(bracket);
    }
}

/// Every how many samples of a run the page draws (see [`SHOWN_SAMPLES`]): 1 but for a
/// recording longer than that.
fn every(compiled: &Compiled) -> usize {
    (compiled.scene().sim().max_samples() / SHOWN_SAMPLES).ceil().max(1.0) as usize
}

/// What `load` returns (see there), as JSON text.
fn plan(compiled: &Compiled, full: bool, total: usize, shown: usize, runs: usize, zones: bool) -> String {
    let scene = compiled.scene();
    let mut j = Json(String::from("{"));
    j.flag("full", full);
    j.num("total", total as f64);
    j.num("shown", shown as f64);
    j.open("groups", '[');
    for (label, scene) in &compiled.scenes {
        j.open("", '{');
        j.string("label", label);
        j.string("controller", scene.controller().name());
        j.close('}');
    }
    j.close(']');
    j.open("starts", '[');
    for start in compiled.starts.iter().take(shown) {
        match start {
            Ok(pose) => j.pose("", pose),
            Err(_) => {
                j.key("");
                j.0.push_str("null");
            }
        }
    }
    j.close(']');
    j.open("rejected", '[');
    for (i, start) in compiled.starts.iter().take(shown).enumerate() {
        if let Err(e) = start {
            j.open("", '{');
            j.num("index", i as f64);
            j.string("field", &e.field);
            j.string("message", &e.message);
            j.close('}');
        }
    }
    j.close(']');
    j.open("settings", '{');
    settings(&mut j, compiled);
    j.close('}');
    j.num("runs", runs as f64);
    j.pose("reference", &scene.task().initial_reference());
    j.num("radius", scene.radius());
    j.flag("zones", zones);
    j.num("every", every(compiled) as f64);
    j.num("recorded", scene.sim().max_samples());
    j.close('}');
    j.0
}

/// The values in force by document path (`limits.v_max`, `task.type`, ...): the document's
/// own or, where it leaves them out, the defaults core applied.
fn settings(j: &mut Json, compiled: &Compiled) {
    let scene = compiled.scene();
    j.num("limits.v_max", scene.limits().v_max);
    j.num("limits.kappa_max", scene.limits().kappa_max);
    let (kind, speed, wait) = match scene.task() {
        Task::Posture { .. } => ("posture", None, None),
        Task::Trajectory { speed, .. } => ("trajectory", Some(*speed), None),
        Task::PathFollowing { speed, wait_distance, .. } => ("path", Some(*speed), Some(*wait_distance)),
    };
    j.string("task.type", kind);
    speed.into_iter().for_each(|v| j.num("task.speed", v));
    wait.into_iter().for_each(|v| j.num("task.wait_distance", v));
    j.flag("task.intermediate_goals", compiled.options.plans(scene));
    j.num("controller.radius", scene.radius());
    match *scene.actuator() {
        Actuator::Ideal => j.string("actuator.type", "ideal"),
        Actuator::FirstOrder { tau_v, tau_omega } => {
            j.string("actuator.type", "first_order");
            j.num("actuator.tau_v", tau_v);
            j.num("actuator.tau_omega", tau_omega);
        }
        Actuator::Steering { tau_v, tau_kappa, kappa0 } => {
            j.string("actuator.type", "steering");
            j.num("actuator.tau_v", tau_v);
            j.num("actuator.tau_kappa", tau_kappa);
            j.num("actuator.kappa0", kappa0);
        }
    }
    j.num("sim.dt", scene.sim().dt);
    j.num("sim.duration", scene.sim().duration);
}

/// The TypeScript types of `Lab`'s results.
#[wasm_bindgen(typescript_custom_section)]
const LAB_TYPES: &str = r#"
/** What `Lab.load` plans (see there), once parsed. */
export interface LabPlan {
  full: boolean; total: number; shown: number; runs: number; settings: Record<string, number | string | boolean>;
  groups: { label: string; controller: string }[];
  starts: (Pose | null)[]; rejected: { index: number; field: string; message: string }[];
  reference: Pose; radius: number; zones: boolean;
  /** The runs handed over hold every `every`-th sample and the last (1: all of them) of
   *  up to `recorded` a run. */
  every: number; recorded: number;
}
"#;
