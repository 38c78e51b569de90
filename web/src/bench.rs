//! The benchmark workloads for the Node harness (`tests/bench/wasm-bench.mjs`), only in a
//! package built with the `bench` feature: the page's package does not carry them.

use crate::convert::argument;
use pathmanifold::bench as b;
use wasm_bindgen::prelude::*;

/// Runs one of the shared benchmark workloads (`pathmanifold::bench`) and returns its step
/// count, for the harness to time: `"fig5"` (dt = 1 ms), `"fig5_page"` (dt = 10 ms),
/// `"fig5_bare"` (dt = 10 ms, recording only the first and last states), `"fig5_adaptive_page"`,
/// `"fig5_adaptive_bare"`, `"fig6_page"`, `"fig6_adaptive_page"` (the adaptive integrator at
/// 1e-8, or Fig. 6), `"sweep"` and `"sweep_adaptive"` (64 x 64 basin map; returns cells), `"floor"` and `"floor_b"` (200 000 steps' worth of one RK4
/// step's elementary functions: all through `libm`, or as the simulator computes them).
#[wasm_bindgen(js_name = benchRun)]
pub fn bench_run(name: &str) -> Result<f64, JsValue> {
    Ok(match name {
        "fig5" => b::run_scenario(&b::fig5(0.001, 10)) as f64,
        "fig5_page" => b::run_scenario(&b::fig5(0.01, 2)) as f64,
        "fig5_bare" => b::run_scenario(&b::fig5(0.01, u32::MAX)) as f64,
        "fig5_adaptive_page" => b::run_scenario(&b::fig5_adaptive(1e-8, 2)) as f64,
        "fig5_adaptive_bare" => b::run_scenario(&b::fig5_adaptive(1e-8, u32::MAX)) as f64,
        "fig6_page" => b::run_scenario(&b::fig6(0.01, 2, None)) as f64,
        "fig6_adaptive_page" => b::run_scenario(&b::fig6(0.01, 2, Some(1e-8))) as f64,
        "sweep" => b::run_sweep(None) as f64,
        "sweep_adaptive" => b::run_sweep(Some(1e-8)) as f64,
        "floor" | "floor_b" => {
            let n = 200_000;
            let checksum = if name == "floor" { b::transcendental_floor(n) } else { b::elementary_floor(n) };
            if checksum.is_finite() {
                n as f64
            } else {
                0.0
            }
        }
        other => return Err(argument("benchRun", &format!("unknown workload '{other}'"))),
    })
}
