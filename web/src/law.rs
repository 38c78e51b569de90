//! The law (7)-(8) at one state, for the lab's law panel: it substitutes a recorded sample
//! into the printed law and shows every term, θ̇ included, as core computes it.

use crate::convert::{argument, set};
use js_sys::{Object, Reflect};
use pathmanifold::{Gains, KimMinor, PolarError, RefMotion};
use wasm_bindgen::prelude::*;

/// Kim & Minor's law (7)-(8) evaluated at `{ k1, k2, r, e, theta, alpha, v_r, omega_r }`
/// (gains in m/s and rad/s, the manifold radius and `e` in m, angles in rad, the reference's
/// speed and turn rate): `{ v, omega, z1, z2, thetaDot }`, with `thetaDot` the `θ̇` of the
/// error dynamics (1) that (8) feeds forward (0 below `e = 1e-9` m, as in the simulator).
///
/// Throws an `Error` naming the first field that is missing or not a finite number, or a
/// radius that is not > 0, an `e` that is negative, or values whose terms overflow.
#[wasm_bindgen(js_name = kimMinorLaw, unchecked_return_type = "KimMinorTerms")]
pub fn kim_minor_law(
    #[wasm_bindgen(unchecked_param_type = "KimMinorState")] state: JsValue,
) -> Result<JsValue, JsValue> {
    let field = |name: &str| -> Result<f64, JsValue> {
        let value = Reflect::get(&state, &name.into()).ok().and_then(|v| v.as_f64());
        value.filter(|v| v.is_finite()).ok_or_else(|| argument(name, "must be a finite number"))
    };
    let gains = Gains { k1: field("k1")?, k2: field("k2")? };
    let radius = field("r")?;
    if radius <= 0.0 {
        return Err(argument("r", "must be > 0"));
    }
    let e = field("e")?;
    if e < 0.0 {
        return Err(argument("e", "must be >= 0"));
    }
    let polar = PolarError { e, theta: field("theta")?, alpha: field("alpha")? };
    let reference = RefMotion { v_r: field("v_r")?, omega_r: field("omega_r")? };
    let out = KimMinor::new(gains, radius).evaluate(&polar, reference);
    let terms = [out.command.v, out.command.omega, out.z1, out.z2, out.theta_dot];
    if !terms.iter().all(|t| t.is_finite()) {
        return Err(argument("e", "is too small for these values: a term of the law overflows"));
    }
    let o = Object::new();
    set(&o, "v", &out.command.v.into())?;
    set(&o, "omega", &out.command.omega.into())?;
    set(&o, "z1", &out.z1.into())?;
    set(&o, "z2", &out.z2.into())?;
    set(&o, "thetaDot", &out.theta_dot.into())?;
    Ok(o.into())
}
