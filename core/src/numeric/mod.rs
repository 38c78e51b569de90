//! Layer 1, numerics: angles kept continuous along a run ([`angle`]) and the hot loop's
//! elementary functions ([`math`]). Depends on nothing but `libm` and `glam`.

pub(crate) mod angle;
pub(crate) mod math;
