//! Drawing helpers: the reference path and its motion ([`Reference`], compiled once), the
//! manifold circles, and the series' units. None of them compiles the document's starts.

use crate::convert::{argument, compiled_scene, set, to_js};
use js_sys::{Array, Float64Array, Object};
use pathmanifold::{PathManifold, Pose, Scene, Task, SERIES};
use wasm_bindgen::prelude::*;

/// A scenario's reference, compiled once: its path for drawing and its motion at a
/// sample for the law panel, however often they are asked for (the panel asks at every
/// frame of playback; compiling the document each time took 3 ms for 1000 robots).
#[wasm_bindgen]
pub struct Reference {
    scene: Scene,
}

#[wasm_bindgen]
impl Reference {
    /// The reference of `scenario` (its scene alone: the starts are not compiled).
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<Reference, JsValue> {
        let mut c = compiled_scene(&scenario)?;
        Ok(Reference { scene: c.scenes.swap_remove(0).1 })
    }

    /// The path as `[x0, y0, x1, y1, ...]` (m), sampled every `step` m up to `length` m;
    /// empty for posture regulation.
    pub fn path(&self, length: f64, step: f64) -> Result<Float64Array, JsValue> {
        if !(step.is_finite() && step > 0.0 && length.is_finite() && length >= 0.0) {
            return Err(argument("referencePath", "step must be > 0 and length >= 0"));
        }
        let pts = match self.scene.task() {
            Task::Posture { .. } => Vec::new(),
            Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => path.polyline(step, length),
        };
        Ok(Float64Array::from(pts.iter().flat_map(|p| [p.x, p.y]).collect::<Vec<f64>>().as_slice()))
    }

    /// The motion `{ v_r, omega_r }` (m/s, rad/s) at time `t` (s) of a run whose robot is
    /// `e` (m) from it, for the law panel's (8); `null` where `t` and `e` do not decide it
    /// (path following along waypoints). See `Task::motion_at_time`.
    #[wasm_bindgen(unchecked_return_type = "{ v_r: number, omega_r: number } | null")]
    pub fn motion(&self, t: f64, e: f64) -> Result<JsValue, JsValue> {
        if !(t.is_finite() && t >= 0.0 && e.is_finite() && e >= 0.0) {
            return Err(argument("referenceMotion", "t and e must be finite and >= 0"));
        }
        let Some(m) = self.scene.task().motion_at_time(t, e) else { return Ok(JsValue::NULL) };
        let o = Object::new();
        set(&o, "v_r", &m.v_r.into())?;
        set(&o, "omega_r", &m.omega_r.into())?;
        Ok(o.into())
    }
}

/// The reference path of `scenario` as `[x0, y0, x1, y1, ...]` (m), sampled every
/// `step` m up to `length` m; empty for posture regulation. ([`Reference::path`] once.)
#[wasm_bindgen(js_name = referencePath)]
pub fn reference_path(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    length: f64,
    step: f64,
) -> Result<Float64Array, JsValue> {
    Reference::new(scenario)?.path(length, step)
}

/// The reference's motion `{ v_r, omega_r }` (m/s, rad/s) at time `t` (s) of a run of
/// `scenario` whose robot is `e` (m) from it; `null` where `t` and `e` do not decide it.
/// ([`Reference::motion`] once.)
#[wasm_bindgen(js_name = referenceMotion, unchecked_return_type = "{ v_r: number, omega_r: number } | null")]
pub fn reference_motion(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    t: f64,
    e: f64,
) -> Result<JsValue, JsValue> {
    Reference::new(scenario)?.motion(t, e)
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
    let radius = compiled_scene(&scenario)?.scene().radius();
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

/// The start `{ e, theta, alpha }` (m, rad) at bearing `theta` whose sliding surfaces are
/// `z1` (m) and `z2` (rad), on a manifold of `radius` (m): `PathManifold::polar_at`, for the
/// phase portrait's (z1, z2) plane, where a dragged start keeps its bearing. `e` may come out
/// below 0 (no posture has such a `z1`): the caller keeps it at a least distance.
///
/// Throws an `Error` naming `radius` unless it is finite and > 0, or the first other value
/// that is not finite.
#[wasm_bindgen(js_name = manifoldStart, unchecked_return_type = "{ e: number, theta: number, alpha: number }")]
pub fn manifold_start(radius: f64, z1: f64, z2: f64, theta: f64) -> Result<JsValue, JsValue> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(argument("radius", "must be a finite number > 0"));
    }
    for (name, v) in [("z1", z1), ("z2", z2), ("theta", theta)] {
        if !v.is_finite() {
            return Err(argument(name, "must be a finite number"));
        }
    }
    let p = PathManifold::new(radius).polar_at(z1, z2, theta);
    let o = Object::new();
    set(&o, "e", &p.e.into())?;
    set(&o, "theta", &p.theta.into())?;
    set(&o, "alpha", &p.alpha.into())?;
    Ok(o.into())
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
