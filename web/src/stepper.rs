//! A run stepped from JS, for animation: `new Simulation(scenario, index)`.

use crate::convert::{self, compiled, error, set};
use pathmanifold::prepare;
use wasm_bindgen::prelude::*;

/// A run being stepped, for animation: `new Simulation(scenario, index)` runs start `index`.
#[wasm_bindgen]
pub struct Simulation {
    inner: pathmanifold::Simulation,
}

#[wasm_bindgen]
impl Simulation {
    /// Starts start `index` of `scenario`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
        index: u32,
    ) -> Result<Simulation, JsValue> {
        let c = compiled(&scenario)?;
        let start = c.starts.get(index as usize).ok_or_else(|| {
            error(&pathmanifold::Error::new("starts", format!("no start {index}: the scenario has {}", c.starts.len())))
        })?;
        let start = start.as_ref().map_err(error)?;
        let inner = prepare(c.scene(), *start, &c.options).map_err(|e| error(&e))?;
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
        convert::pose(&self.inner.pose())
    }

    /// The reference pose `{ x, y, heading }`.
    #[wasm_bindgen(unchecked_return_type = "Pose")]
    pub fn reference(&self) -> Result<JsValue, JsValue> {
        convert::pose(&self.inner.reference())
    }

    /// The polar error `{ e, theta, alpha }` (angles continuous).
    pub fn error(&self) -> Result<JsValue, JsValue> {
        let p = self.inner.error();
        let o = js_sys::Object::new();
        set(&o, "e", &p.e.into())?;
        set(&o, "theta", &p.theta.into())?;
        set(&o, "alpha", &p.alpha.into())?;
        Ok(o.into())
    }

    /// The run so far as `{ summary, legs, samples }` (consumes the simulation).
    #[wasm_bindgen(unchecked_return_type = "Run")]
    pub fn finish(self) -> Result<JsValue, JsValue> {
        convert::run(&self.inner.into_run())
    }
}
