//! Numbers in a scenario document, read with errors in the user's words.
//!
//! serde's own messages name Rust types (`invalid type: string "north", expected f64`).
//! These deserializers say what the field needs instead (`expected a number, got the text
//! "north"`), and read the strings `"NaN"`, `"Infinity"` and `"-Infinity"` (how the wasm
//! binding passes JavaScript's non-finite numbers, which JSON cannot carry) as the error
//! `not finite`. So every number a document holds is finite once it is parsed, but a
//! start's ([`optional_start`]): those strings are read as the values, for the start's own
//! check to refuse that start alone.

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
    d.deserialize_option(Opt { lenient: false })
}

/// A start's number, or `null` / absent for "not set": as [`optional`], but the strings
/// `"NaN"`, `"Infinity"` and `"-Infinity"` (JavaScript's non-finite numbers, as the binding
/// passes them) are read as those values, for the start's own check to refuse: a start that
/// is not finite loses only itself (`docs/bad-inputs.md`), not the whole document.
pub(super) fn optional_start<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    d.deserialize_option(Opt { lenient: true })
}

/// The visitor of [`optional`] and (`lenient`) [`optional_start`].
struct Opt {
    lenient: bool,
}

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
        if self.lenient {
            d.deserialize_any(self)
        } else {
            finite(d).map(Some)
        }
    }
    // (A deserializer that skips `visit_some` reaches these directly.)
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Option<f64>, E> {
        match v {
            "NaN" if self.lenient => Ok(Some(f64::NAN)),
            "Infinity" if self.lenient => Ok(Some(f64::INFINITY)),
            "-Infinity" if self.lenient => Ok(Some(f64::NEG_INFINITY)),
            _ => Finite.visit_str(v).map(Some),
        }
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Option<f64>, E> {
        if self.lenient {
            Ok(Some(v))
        } else {
            Finite.visit_f64(v).map(Some)
        }
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Option<f64>, E> {
        Finite.visit_i64(v).map(Some)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Option<f64>, E> {
        Finite.visit_u64(v).map(Some)
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Option<f64>, E> {
        Finite.visit_bool(v).map(Some)
    }
    fn visit_seq<A: de::SeqAccess<'de>>(self, a: A) -> Result<Option<f64>, A::Error> {
        Finite.visit_seq(a).map(Some)
    }
    fn visit_map<A: de::MapAccess<'de>>(self, a: A) -> Result<Option<f64>, A::Error> {
        Finite.visit_map(a).map(Some)
    }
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
    let list: Option<alloc::vec::Vec<Point>> = serde::Deserialize::deserialize(d)?;
    Ok(list.map(|l| l.into_iter().map(|Point(p)| p).collect()))
}

/// A point `[x, y]` (m): a list of two finite numbers. A list of another length is
/// counted to its end, so that JSON text and a JSON value get the same message (`invalid
/// length 3, expected a point [x, y] (m)`; serde_json's text reader would stop at the
/// third number with `trailing characters`).
struct Point([f64; 2]);

/// A finite number as a list element.
struct Coordinate(f64);

impl<'de> serde::Deserialize<'de> for Coordinate {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        finite(d).map(Coordinate)
    }
}

impl<'de> serde::Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Pair;
        impl<'de> Visitor<'de> for Pair {
            type Value = Point;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a point [x, y] (m)")
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Point, A::Error> {
                let mut p = [0.0; 2];
                for (i, c) in p.iter_mut().enumerate() {
                    match seq.next_element::<Coordinate>()? {
                        Some(Coordinate(v)) => *c = v,
                        None => return Err(de::Error::invalid_length(i, &self)),
                    }
                }
                let mut more = 0;
                while seq.next_element::<de::IgnoredAny>()?.is_some() {
                    more += 1;
                }
                match more {
                    0 => Ok(Point(p)),
                    more => Err(de::Error::invalid_length(2 + more, &self)),
                }
            }
        }
        d.deserialize_seq(Pair)
    }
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

    #[test]
    fn seventeen_digit_numbers_read_correctly_rounded() {
        // serde_json without `float_roundtrip` reads these one unit in the last place off
        // (0.9008966719419208); the CLI enables it, as do these tests.
        for text in
            ["0.9008966719419209", "-0.00010569866164366327", "-1.81996730402717e-179", "-1.603964615428183e143"]
        {
            let d: Doc = serde_json::from_str(&alloc::format!(r#"{{ "x": {text} }}"#)).unwrap();
            assert_eq!(d.x.to_bits(), text.parse::<f64>().unwrap().to_bits(), "{text}");
        }
    }

    #[test]
    fn a_point_is_two_numbers() {
        #[derive(Deserialize, Debug)]
        struct Path {
            #[serde(deserialize_with = "super::points")]
            points: Option<alloc::vec::Vec<[f64; 2]>>,
        }
        let read = |json: &str| serde_json::from_str::<Path>(json).map(|p| p.points);
        assert_eq!(read(r#"{ "points": [[0, 1], [2.5, -3]] }"#).unwrap(), Some(alloc::vec![[0.0, 1.0], [2.5, -3.0]]));
        let message = |json: &str| alloc::string::ToString::to_string(&read(json).unwrap_err());
        assert!(message(r#"{ "points": [[0, 1, 2]] }"#).starts_with("invalid length 3, expected a point [x, y] (m)"));
        assert!(message(r#"{ "points": [[0]] }"#).starts_with("invalid length 1, expected a point [x, y] (m)"));
        assert!(message(r#"{ "points": [[0, "a"]] }"#).starts_with("expected a number, got the text \"a\""));
        assert!(message(r#"{ "points": [{}] }"#).starts_with("invalid type: map, expected a point [x, y] (m)"));
    }
}
