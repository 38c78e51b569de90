//! Running scenarios: the result document as JS objects, as JSON text and as CSV.

use crate::convert::{self, compiled, error, scenario, set};
use js_sys::{Array, Object};
use pathmanifold::document::{self, run_groups, ResultDoc};
use wasm_bindgen::prelude::*;

/// Runs every start of `scenario`; returns the result document `{ runs: [...] }`.
///
/// Each run also carries `fingerprint`, a hex 64-bit hash of all its samples' bits. A
/// document-level error throws; a bad start does not stop the others: its entry is
/// `{ error: { field, message } }` and `errors` lists the messages. In compare mode
/// `groups` holds every controller's runs.
#[wasm_bindgen(unchecked_return_type = "SimulationResult")]
pub fn simulate(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<JsValue, JsValue> {
    let groups = run_groups(&compiled(&scenario)?).map_err(|e| error(&e))?;
    let result = Object::new();
    set(&result, "runs", &convert::entries(&groups[0].runs)?.into())?;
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
            set(&o, "runs", &convert::entries(&g.runs)?.into())?;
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
    let groups = run_groups(&compiled(&scenario)?).map_err(|e| error(&e))?;
    // Writing to a String cannot fail for this document (no map keys, NaN written as null);
    // the error is not formatted so that serde_json's messages stay out of the package.
    serde_json::to_string(&ResultDoc::of_groups(&groups))
        .map_err(|_| convert::argument("output", "could not be written as JSON"))
}

/// Runs `scenario` and returns the CSV table of the CLI's `simulate --csv`.
#[wasm_bindgen(js_name = simulateCsv)]
pub fn simulate_csv(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<String, JsValue> {
    Ok(document::csv(&run_groups(&compiled(&scenario)?).map_err(|e| error(&e))?))
}

/// Validates `scenario`; returns the world start poses `[{ x, y, heading }]` (polar
/// starts resolved against the reference at `t = 0`) or throws the first named error.
#[wasm_bindgen(js_name = resolveStarts, unchecked_return_type = "Pose[]")]
pub fn resolve_starts(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
) -> Result<JsValue, JsValue> {
    let poses = compiled(&scenario)?.poses().map_err(|e| error(&e))?;
    poses.iter().map(convert::pose).collect::<Result<Array, JsValue>>().map(Into::into)
}

/// Checks `scenario` without running it: throws its first error (document or start),
/// else returns nothing.
#[wasm_bindgen]
pub fn validate(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<(), JsValue> {
    self::scenario(&scenario)?.compile().and_then(|c| c.poses().map(|_| ())).map_err(|e| error(&e))
}

/// The valid values of `scenario` that are far from what a wheeled robot has (a turn of
/// radius 1e9 m, k2 = 1000 rad/s, ...): `[{ kind, field, message }]` (`kind` one of core's
/// `WarningKind` names: `far_limit`, `tight_reference`, ...), empty when there are none.
/// A document-level error throws.
#[wasm_bindgen(unchecked_return_type = "{ kind: string; field: string; message: string }[]")]
pub fn warnings(#[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue) -> Result<JsValue, JsValue> {
    compiled(&scenario)?
        .warnings
        .iter()
        .map(|w| {
            let o = Object::new();
            set(&o, "kind", &w.kind.name().into())?;
            set(&o, "field", &w.field.as_str().into())?;
            set(&o, "message", &w.message.as_str().into())?;
            Ok(JsValue::from(o))
        })
        .collect::<Result<Array, JsValue>>()
        .map(Into::into)
}
