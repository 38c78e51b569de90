//! Maps over grids of start positions: zones of allowable initial conditions, basin
//! maps, and the intermediate goals one start needs.

use crate::convert::{argument, compiled_scene, error, pose, set};
use js_sys::{Array, Float64Array, Object, Uint8Array};
use pathmanifold::analysis::{classify, sweep, zone_grid, Cell, Resolution, ZoneCheck};
use pathmanifold::glam::DVec2;
use pathmanifold::{run, Budget, Grid, PolarError, Pose, RunOptions, Scene, Task};
use wasm_bindgen::prelude::*;

/// Most cells one map may have.
const MAX_CELLS: u64 = 10_000;

fn posture_goal(scene: &Scene) -> Result<Pose, JsValue> {
    match scene.task() {
        Task::Posture { goal } => Ok(*goal),
        _ => Err(error(&pathmanifold::Error::new("task.type", "zones are defined for posture regulation"))),
    }
}

/// A grid from JS numbers: `nx` x `ny` cells from `(x0, y0)` with spacing `step` (m).
fn grid(x0: f64, y0: f64, step: f64, nx: u32, ny: u32) -> Result<Grid, JsValue> {
    let cells = u64::from(nx) * u64::from(ny);
    if !(x0.is_finite() && y0.is_finite() && step.is_finite() && step > 0.0) || cells == 0 || cells > MAX_CELLS {
        return Err(argument("grid", "needs finite x0, y0, step > 0 and 1 to 10000 cells"));
    }
    Ok(Grid { min: DVec2::new(x0, y0), step: DVec2::splat(step), nx: nx as usize, ny: ny as usize })
}

/// The zone (1, 2 or 3) of a start at `(x, y)` for the scenario's posture goal and limits.
#[wasm_bindgen(js_name = zoneAt)]
pub fn zone_at(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    x: f64,
    y: f64,
) -> Result<u8, JsValue> {
    let c = compiled_scene(&scenario)?;
    let scene = c.scene();
    let goal = posture_goal(scene)?;
    let p = Pose::new(x, y, 0.0);
    if !p.is_finite() || (p.position - goal.position).length() < PolarError::GUARD {
        return Err(argument("zoneAt", "the point must be finite and off the goal"));
    }
    Ok(classify(scene.limits(), scene.radius(), &p, &goal, &ZoneCheck::default(), &Budget::default())
        .map_err(|e| error(&e))? as u8)
}

/// Zones over an `nx` x `ny` grid from `(x0, y0)` with spacing `step` (m), row by row;
/// 0 marks the goal cell. At most 10 000 cells. `headings` (1 to 64) initial headings
/// are tried per cell (the summaries use 16; fewer is a faster, coarser estimate).
#[wasm_bindgen(js_name = zoneGrid)]
pub fn zone_grid_js(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    x0: f64,
    y0: f64,
    step: f64,
    nx: u32,
    ny: u32,
    headings: u32,
) -> Result<Uint8Array, JsValue> {
    let c = compiled_scene(&scenario)?;
    let scene = c.scene();
    let goal = posture_goal(scene)?;
    let grid = grid(x0, y0, step, nx, ny)?;
    if !(1..=64).contains(&headings) {
        return Err(argument("headings", "must be 1 to 64"));
    }
    let check = ZoneCheck { headings: headings as usize, ..ZoneCheck::default() };
    let zones =
        zone_grid(scene.limits(), scene.radius(), &goal, &grid, &check, &Budget::default()).map_err(|e| error(&e))?;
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
    let c = compiled_scene(&scenario)?;
    posture_goal(c.scene())?;
    let options = RunOptions { zones: false, intermediate_goals: Some(true), ..c.options };
    let run = run(c.scene(), Pose::new(x, y, heading), &options).map_err(|e| error(&e))?;
    run.legs
        .iter()
        .filter(|l| l.intermediate)
        .map(|l| pose(&l.goal))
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
    let c = compiled_scene(&scenario)?;
    let (_, scene) = c.scenes.get(controller as usize).ok_or_else(|| {
        error(&pathmanifold::Error::new(
            "controllers",
            format!("no controller {controller}: the scenario has {}", c.scenes.len()),
        ))
    })?;
    let cells = sweep(scene, &grid(x0, y0, step, nx, ny)?, &[heading], Resolution::Exact, &Budget::default())
        .map_err(|e| error(&e))?;
    let codes: Vec<u8> = cells.iter().map(|c| Cell::code(c.as_ref())).collect();
    let times: Vec<f64> = cells.iter().map(|c| c.and_then(|c| c.time).unwrap_or(-1.0)).collect();
    let out = Object::new();
    set(&out, "codes", &Uint8Array::from(codes.as_slice()).into())?;
    set(&out, "times", &Float64Array::from(times.as_slice()).into())?;
    Ok(out.into())
}
