//! The benchmark workloads for the Node harness (`tests/bench/wasm-bench.mjs`), only in a
//! package built with the `bench` feature: the page's package does not carry them.

use crate::convert::argument;
use pathmanifold::bench as b;
use wasm_bindgen::prelude::*;

/// Runs one of the shared benchmark workloads (`pathmanifold::bench::WORKLOADS`, by id) and
/// returns its steps, for the harness to time.
#[wasm_bindgen(js_name = benchRun)]
pub fn bench_run(id: &str) -> Result<f64, JsValue> {
    b::run(id).map(|steps| steps as f64).ok_or_else(|| argument("benchRun", &format!("unknown workload '{id}'")))
}

/// The workloads, in the harnesses' order: `[{ id, label, repeat }]`.
#[wasm_bindgen(js_name = benchWorkloads)]
pub fn bench_workloads() -> js_sys::Array {
    b::WORKLOADS
        .iter()
        .map(|w| {
            let o = js_sys::Object::new();
            for (k, v) in
                [("id", JsValue::from_str(w.id)), ("label", JsValue::from_str(w.label)), ("repeat", w.repeat.into())]
            {
                let _ = js_sys::Reflect::set(&o, &JsValue::from_str(k), &v);
            }
            JsValue::from(o)
        })
        .collect()
}
