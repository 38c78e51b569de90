//! Drawing helpers: the reference path and its motion, the manifold circles, and the
//! series' units.

use crate::convert::{argument, compiled, set, to_js};
use js_sys::{Array, Float64Array, Object};
use pathmanifold::{PathManifold, Pose, Task, SERIES};
use wasm_bindgen::prelude::*;

/// The reference path of `scenario` as `[x0, y0, x1, y1, ...]` (m), sampled every
/// `step` m up to `length` m; empty for posture regulation.
#[wasm_bindgen(js_name = referencePath)]
pub fn reference_path(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    length: f64,
    step: f64,
) -> Result<Float64Array, JsValue> {
    let c = compiled(&scenario)?;
    if !(step.is_finite() && step > 0.0 && length.is_finite() && length >= 0.0) {
        return Err(argument("referencePath", "step must be > 0 and length >= 0"));
    }
    let pts = match c.scene().task() {
        Task::Posture { .. } => Vec::new(),
        Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => path.polyline(step, length),
    };
    Ok(Float64Array::from(pts.iter().flat_map(|p| [p.x, p.y]).collect::<Vec<f64>>().as_slice()))
}

/// The reference's motion `{ v_r, omega_r }` (m/s, rad/s) at time `t` (s) of a run of
/// `scenario` whose robot is `e` (m) from it, for the law panel's (8); `null` where `t` and
/// `e` do not decide it (path following along waypoints). See `Task::motion_at_time`.
#[wasm_bindgen(js_name = referenceMotion, unchecked_return_type = "{ v_r: number, omega_r: number } | null")]
pub fn reference_motion(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    t: f64,
    e: f64,
) -> Result<JsValue, JsValue> {
    // Only the task matters: the starts' caps (1000 robots' recordings) are the runs' concern.
    let c = crate::convert::scenario(&scenario)?.compile_first(1).map_err(|e| crate::convert::error(&e))?;
    if !(t.is_finite() && t >= 0.0 && e.is_finite() && e >= 0.0) {
        return Err(argument("referenceMotion", "t and e must be finite and >= 0"));
    }
    let Some(m) = c.scene().task().motion_at_time(t, e) else { return Ok(JsValue::NULL) };
    let o = Object::new();
    set(&o, "v_r", &m.v_r.into())?;
    set(&o, "omega_r", &m.omega_r.into())?;
    Ok(o.into())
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
    let radius = compiled(&scenario)?.scene().radius();
    let circles = Array::new();
    for (circle, centre) in PathManifold::new(radius).circles(&Pose::new(x, y, heading)) {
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

/// Every recorded series `[{ name, unit, meaning }]`, in column order.
#[wasm_bindgen(js_name = seriesInfo, unchecked_return_type = "{ name: SeriesName; unit: string; meaning: string }[]")]
pub fn series_info() -> Result<JsValue, JsValue> {
    SERIES
        .iter()
        .map(|s| {
            let o = Object::new();
            set(&o, "name", &s.name.into())?;
            set(&o, "unit", &s.unit.into())?;
            set(&o, "meaning", &s.meaning.into())?;
            Ok(JsValue::from(o))
        })
        .collect::<Result<Array, JsValue>>()
        .map(Into::into)
}
