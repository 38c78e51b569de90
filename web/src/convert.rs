//! Conversions between JS values and core's types: the binding's one place for them.
//!
//! A scenario arrives as a plain JS object, becomes a JSON tree (core's `Tree`, numbers
//! exactly as given) and is read by the CLI's reader, with exactly its semantics and
//! messages (unknown fields are errors; JavaScript's non-finite numbers, which JSON
//! cannot carry, arrive as the strings `"NaN"`, `"Infinity"`, `"-Infinity"` and are named
//! as not finite). Every error leaves as a JS `Error` whose message is core's `field:
//! message` text and whose `field` and `kind` properties hold the path and the kind.

use js_sys::{Array, Float64Array, Object, Reflect};
use pathmanifold::document::{Compiled, Scenario, Tree};
use pathmanifold::{Error, ErrorKind, Pose, Run};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Deepest nesting accepted in a scenario object (a real one is 5 levels deep).
const MAX_DEPTH: usize = 32;

/// A core error as a JS `Error` with `field` and `kind` (`"input"`, `"budget"` or `"internal"`).
pub fn error(e: &Error) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    let kind = match e.kind {
        ErrorKind::Internal => "internal",
        ErrorKind::Budget => "budget",
        ErrorKind::Input => "input",
    };
    let _ = Reflect::set(&err, &"field".into(), &e.field.as_str().into());
    let _ = Reflect::set(&err, &"kind".into(), &kind.into());
    err.into()
}

/// A bad argument of the JS API itself (not of the scenario): an input error naming it.
pub fn argument(name: &str, message: &str) -> JsValue {
    error(&Error::new(name, message))
}

/// Reads a scenario document from a JS object.
pub fn scenario(value: &JsValue) -> Result<Scenario, JsValue> {
    let tree = to_tree(value, 0).map_err(|message| argument("", &message))?;
    Scenario::from_tree(&tree).map_err(|e| error(&e))
}

/// Reads and compiles a scenario document.
pub fn compiled(value: &JsValue) -> Result<Compiled, JsValue> {
    scenario(value)?.compile().map_err(|e| error(&e))
}

/// Reads a scenario document and compiles its scene alone (`Scenario::compile_scene`): for
/// the requests that run none of its starts (the reference, the manifold, the maps), so
/// that a document whose recordings pass the bound in all (1000 robots, of which the page
/// runs the first 200) still has its reference drawn.
pub fn compiled_scene(value: &JsValue) -> Result<Compiled, JsValue> {
    scenario(value)?.compile_scene().map_err(|e| error(&e))
}

/// Converts a JS value to a JSON tree, members in the object's order. Integral numbers
/// become integers, so `record_every: 10` reads as a count; any other number (`-0` too, as
/// the CLI reads it from text) is kept exactly; functions, symbols and `undefined` are
/// errors or omitted as in `JSON.stringify`.
fn to_tree(v: &JsValue, depth: usize) -> Result<Tree, String> {
    if depth > MAX_DEPTH {
        return Err(format!("nested deeper than {MAX_DEPTH} levels (or cyclic)"));
    }
    if v.is_null() {
        return Ok(Tree::Null);
    }
    if let Some(b) = v.as_bool() {
        return Ok(Tree::Bool(b));
    }
    if let Some(x) = v.as_f64() {
        return Ok(if !x.is_finite() {
            // As `x.to_string()` with `inf` written out (without formatting a float).
            Tree::Text(String::from(if x.is_nan() {
                "NaN"
            } else if x > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            }))
        } else if x.fract() == 0.0 && x.abs() < 9.0e15 && !(x == 0.0 && x.is_sign_negative()) {
            if x < 0.0 {
                Tree::Signed(x as i64)
            } else {
                Tree::Unsigned(x as u64)
            }
        } else {
            Tree::Float(x)
        });
    }
    if let Some(s) = v.as_string() {
        return Ok(Tree::Text(s));
    }
    if Array::is_array(v) {
        let a: &Array = v.unchecked_ref();
        return a.iter().map(|item| to_tree(&item, depth + 1)).collect::<Result<Vec<_>, _>>().map(Tree::List);
    }
    if v.is_object() && !v.is_function() {
        let mut members = Vec::new();
        for entry in Object::entries(v.unchecked_ref()).iter() {
            let pair: &Array = entry.unchecked_ref();
            let value = pair.get(1);
            if value.is_undefined() || value.is_function() {
                continue;
            }
            members.push((pair.get(0).as_string().unwrap_or_default(), to_tree(&value, depth + 1)?));
        }
        return Ok(Tree::Object(members));
    }
    Err(String::from(if v.is_undefined() {
        "no scenario given (undefined)"
    } else {
        "not JSON data (a function, symbol or bigint)"
    }))
}

/// Any serializable value as a plain JS value (objects, arrays, numbers, null).
pub fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| error(&Error { kind: ErrorKind::Internal, field: String::new(), message: format!("output: {e}") }))
}

/// Sets `target[key] = value`.
pub fn set(target: &Object, key: &str, value: &JsValue) -> Result<(), JsValue> {
    Reflect::set(target, &key.into(), value).map(|_| ())
}

/// A pose as `{ x, y, heading }` (heading wrapped into (-pi, pi]).
pub fn pose(p: &Pose) -> Result<JsValue, JsValue> {
    let o = Object::new();
    set(&o, "x", &p.position.x.into())?;
    set(&o, "y", &p.position.y.into())?;
    set(&o, "heading", &pathmanifold::wrap(p.heading).into())?;
    Ok(o.into())
}

/// A rejected start's entry: `{ error: { field, message } }`.
pub fn rejected(e: &Error) -> Result<JsValue, JsValue> {
    let o = Object::new();
    let detail = Object::new();
    set(&detail, "field", &e.field.as_str().into())?;
    set(&detail, "message", &e.message.as_str().into())?;
    set(&o, "error", &detail.into())?;
    Ok(o.into())
}

/// A run as `{ summary, legs, samples, fingerprint }`, each sample series a `Float64Array`:
/// views of one buffer per run (one copy, one allocation for the JS heap to track).
pub fn run(run: &Run) -> Result<JsValue, JsValue> {
    run_with(run, &run.samples)
}

/// [`run`] with every `every`-th of its samples and its last (`Samples::every`) for the
/// page to draw; its summary and fingerprint are still the whole run's.
pub fn run_drawn(run: &Run, every: usize) -> Result<JsValue, JsValue> {
    if every <= 1 {
        return self::run(run);
    }
    run_with(run, &run.samples.every(every))
}

fn run_with(run: &Run, drawn: &pathmanifold::Samples) -> Result<JsValue, JsValue> {
    let o = Object::new();
    set(&o, "summary", &to_js(&run.summary)?)?;
    set(&o, "legs", &to_js(&run.legs)?)?;
    let n = drawn.len();
    let total = u32::try_from(n * pathmanifold::SERIES.len()).map_err(|_| argument("samples", "too many to return"))?;
    // A finished run's series lie back to back: one copy (otherwise one per series).
    let buffer = match drawn.as_flat() {
        Some(flat) => Float64Array::from(flat),
        None => {
            let buffer = Float64Array::new_with_length(total);
            for (i, (_, values)) in drawn.series().enumerate() {
                buffer.subarray((i * n) as u32, ((i + 1) * n) as u32).copy_from(values);
            }
            buffer
        }
    };
    let samples = Object::new();
    for (i, (name, _)) in drawn.series().enumerate() {
        // Within `total`, checked above.
        set(&samples, name, &buffer.subarray((i * n) as u32, ((i + 1) * n) as u32).into())?;
    }
    set(&o, "samples", &samples.into())?;
    set(&o, "fingerprint", &format!("{:016x}", run.samples.fingerprint()).into())?;
    Ok(o.into())
}

/// Each entry a run or a rejected start.
pub fn entries(runs: &[Result<Run, Error>]) -> Result<Array, JsValue> {
    runs.iter()
        .map(|r| match r {
            Ok(r) => run(r),
            Err(e) => rejected(e),
        })
        .collect()
}
