//! Layer 1, numerics: angles kept continuous along a run ([`angle`]), the hot loop's
//! elementary functions ([`math`]), and the adaptive integrator's two methods: the
//! explicit pair [`dop853`] and the linearly implicit [`ros34pw2`] for stiff stretches; and
//! numbers written in decimal for messages ([`decimal`]). Depends on nothing but `libm`,
//! `glam` and `zmij` (the shortest digits of a float).

pub(crate) mod angle;
pub(crate) mod decimal;
pub(crate) mod dop853;
pub(crate) mod math;
pub(crate) mod ros34pw2;
