//! Numbers in a scenario document, read with errors in the user's words.
//!
//! serde's own messages name Rust types (`invalid type: string "north", expected f64`).
//! These deserializers say what the field needs instead (`expected a number, got the text
//! "north"`), and read the strings `"NaN"`, `"Infinity"` and `"-Infinity"` (how the wasm
//! binding passes JavaScript's non-finite numbers, which JSON cannot carry) as the error
//! `not finite`. So every number a document holds is finite once it is parsed.

use core::fmt;
use serde::de::{self, Deserializer, Unexpected, Visitor};

struct Finite;

impl<'de> Visitor<'de> for Finite {
    type Value = f64;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<f64, E> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(E::custom("not finite"))
        }
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<f64, E> {
        Ok(v as f64)
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<f64, E> {
        Ok(v as f64)
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<f64, E> {
        match v {
            "NaN" | "Infinity" | "-Infinity" => Err(E::custom(alloc::format!("not finite ({v})"))),
            _ => Err(E::custom(alloc::format!("expected a number, got the text \"{v}\""))),
        }
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<f64, E> {
        Err(E::custom(alloc::format!("expected a number, got {v}")))
    }

    fn visit_unit<E: de::Error>(self) -> Result<f64, E> {
        Err(E::custom("expected a number, got null"))
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, _: A) -> Result<f64, A::Error> {
        Err(de::Error::custom("expected a number, got a list"))
    }

    fn visit_map<A: de::MapAccess<'de>>(self, _: A) -> Result<f64, A::Error> {
        Err(de::Error::custom("expected a number, got an object"))
    }
}

/// A finite number.
pub(super) fn finite<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    d.deserialize_any(Finite)
}

/// A finite number, or `null` / absent for "not set".
pub(super) fn optional<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    struct Opt;
    impl<'de> Visitor<'de> for Opt {
        type Value = Option<f64>;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a number or null")
        }
        fn visit_none<E: de::Error>(self) -> Result<Option<f64>, E> {
            Ok(None)
        }
        fn visit_unit<E: de::Error>(self) -> Result<Option<f64>, E> {
            Ok(None)
        }
        fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Option<f64>, D::Error> {
            finite(d).map(Some)
        }
    }
    d.deserialize_option(Opt)
}

/// A whole number `>= 1` that fits in 32 bits (a count such as `record_every`).
pub(super) fn count<'de, D: Deserializer<'de>>(d: D) -> Result<u32, D::Error> {
    let v = finite(d)?;
    if v.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&v) {
        Ok(v as u32)
    } else {
        Err(de::Error::invalid_value(Unexpected::Float(v), &"a whole number >= 1"))
    }
}

/// A list of `[x, y]` points, each a pair of finite numbers.
pub(super) fn points<'de, D: Deserializer<'de>>(d: D) -> Result<Option<alloc::vec::Vec<[f64; 2]>>, D::Error> {
    #[derive(serde::Deserialize)]
    #[serde(expecting = "a point [x, y] (m)")]
    struct Point(#[serde(deserialize_with = "finite")] f64, #[serde(deserialize_with = "finite")] f64);
    let list: Option<alloc::vec::Vec<Point>> = serde::Deserialize::deserialize(d)?;
    Ok(list.map(|l| l.into_iter().map(|Point(x, y)| [x, y]).collect()))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use serde::Deserialize;

    #[derive(Deserialize, Debug)]
    struct Doc {
        #[serde(deserialize_with = "super::finite")]
        x: f64,
        #[serde(default, deserialize_with = "super::optional")]
        y: Option<f64>,
        #[serde(default = "one", deserialize_with = "super::count")]
        n: u32,
    }

    fn one() -> u32 {
        1
    }

    fn err(json: &str) -> alloc::string::String {
        alloc::string::ToString::to_string(&serde_json::from_str::<Doc>(json).unwrap_err())
    }

    #[test]
    fn numbers_read_as_numbers() {
        let d: Doc = serde_json::from_str(r#"{ "x": 2, "y": -0.5, "n": 10 }"#).unwrap();
        assert_eq!((d.x, d.y, d.n), (2.0, Some(-0.5), 10));
        let d: Doc = serde_json::from_str(r#"{ "x": 1e-3, "y": null }"#).unwrap();
        assert_eq!((d.x, d.y, d.n), (1e-3, None, 1));
    }

    #[test]
    fn errors_say_what_the_field_needs() {
        assert!(err(r#"{ "x": "north" }"#).starts_with("expected a number, got the text \"north\""));
        assert!(err(r#"{ "x": true }"#).starts_with("expected a number, got true"));
        assert!(err(r#"{ "x": null }"#).starts_with("expected a number, got null"));
        assert!(err(r#"{ "x": [1] }"#).starts_with("expected a number, got a list"));
        assert!(err(r#"{ "x": "Infinity" }"#).starts_with("not finite (Infinity)"));
        assert!(err(r#"{ "x": 1, "y": "NaN" }"#).starts_with("not finite (NaN)"));
        assert!(err(r#"{ "x": 1, "n": -3 }"#).contains("expected a whole number >= 1"));
        assert!(err(r#"{ "x": 1, "n": 2.5 }"#).contains("expected a whole number >= 1"));
    }
}
