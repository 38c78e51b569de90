//! The recorded series: their one definition, from which everything else follows.
//!
//! [`with_series!`](crate::with_series) holds the list (name, unit, meaning), in column
//! order. This module expands it into [`Sample`] (one field per series), [`SERIES`] (names,
//! units and meanings, for CSV headers, plot axes and documentation) and the column count;
//! the wasm binding expands the same list into its TypeScript `SeriesName` type. Adding a
//! series is one line in the list.

/// Calls `$callback! { name: "unit", "meaning"; ... }` with every recorded series, in
/// column order (see [`SERIES`]). For code generated from the series list (the wasm
/// binding's TypeScript types); not needed to use the crate.
#[doc(hidden)]
#[macro_export]
macro_rules! with_series {
    ($callback:ident) => {
        $callback! {
            t: "s", "time";
            x: "m", "robot x";
            y: "m", "robot y";
            heading: "rad", "robot heading phi, wrapped into (-pi, pi]";
            e: "m", "distance error e to the reference";
            theta: "rad", "bearing theta of the reference from its heading (continuous)";
            alpha: "rad", "bearing alpha of the reference from the robot heading (continuous)";
            z1: "m", "distance surface z1 = e - sqrt(2) r eta (0 on the manifold)";
            z2: "rad", "angle surface z2 = theta + alpha (0 on the manifold)";
            v: "m/s", "actual speed";
            omega: "rad/s", "actual turn rate";
            kappa: "1/m", "actual curvature omega / v";
            v_cmd: "m/s", "commanded speed";
            omega_cmd: "rad/s", "commanded turn rate";
            kappa_cmd: "1/m", "commanded curvature";
            ref_x: "m", "reference x";
            ref_y: "m", "reference y";
            ref_heading: "rad", "reference heading, wrapped into (-pi, pi]";
            leg: "", "index of the leg (0 unless intermediate goals were planned)";
        }
    };
}

/// One recorded series: its name (the result document's key and the CSV column), unit
/// (SI; empty for a count) and meaning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Series {
    /// Name, e.g. `"kappa_cmd"`.
    pub name: &'static str,
    /// Unit, e.g. `"1/m"`.
    pub unit: &'static str,
    /// What it is.
    pub meaning: &'static str,
}

macro_rules! define_series {
    ($($name:ident: $unit:literal, $meaning:literal;)*) => {
        /// One recorded instant of a run, one field per series of [`SERIES`].
        ///
        /// Angles `theta`, `alpha` are continuous; `heading` and `ref_heading` are wrapped
        /// into `(-pi, pi]`. `v`, `omega`, `kappa` are what the robot actually does; the
        /// `_cmd` values are the law's command.
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct Sample {
            $(#[doc = concat!($meaning, " (", $unit, ").")] pub $name: f64,)*
        }

        /// Every recorded series, in column order.
        pub const SERIES: [Series; COLUMNS] = [$(Series { name: stringify!($name), unit: $unit, meaning: $meaning },)*];

        /// Number of recorded series.
        pub(crate) const COLUMNS: usize = [$(stringify!($name)),*].len();

        impl Sample {
            /// The values in [`SERIES`] order.
            #[inline]
            pub(crate) fn values(&self) -> [f64; COLUMNS] {
                [$(self.$name,)*]
            }
        }
    };
}

with_series!(define_series);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_follow_the_order_of_series() {
        let s = Sample { t: 1.0, x: 2.0, kappa_cmd: 3.0, leg: 4.0, ..Sample::default() };
        let v = s.values();
        let at = |name: &str| v[SERIES.iter().position(|s| s.name == name).expect("a series")];
        assert_eq!((at("t"), at("x"), at("kappa_cmd"), at("leg")), (1.0, 2.0, 3.0, 4.0));
        assert_eq!(v.iter().filter(|&&x| x != 0.0).count(), 4);
    }

    #[test]
    fn names_are_unique_and_units_si() {
        for (i, a) in SERIES.iter().enumerate() {
            assert!(SERIES[i + 1..].iter().all(|b| b.name != a.name), "{}", a.name);
            assert!(["s", "m", "rad", "m/s", "rad/s", "1/m", ""].contains(&a.unit), "{}", a.unit);
        }
        assert_eq!(SERIES.len(), 19);
    }
}
