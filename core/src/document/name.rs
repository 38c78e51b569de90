//! Names in a scenario document (the `type` of a block, `sim.integrator`), read with errors
//! in the user's words.
//!
//! serde's enums, read from JSON text, answer anything but a string with serde_json's
//! `expected value`, and from a JSON value with `invalid type: null, expected string or map`
//! (the map being serde's form of a variant with fields, which a name never has). These
//! readers take a name as text and say what else they got (`expected a name, got null`);
//! an unknown name keeps serde's message, which lists the names there are
//! (``unknown variant `circle`, expected one of `arc`, `line`, `waypoints` ``).

use alloc::string::{String, ToString};
use core::fmt;
use serde::de::{self, Deserialize, Deserializer, Visitor};

/// Reads a name, `null` too with `or_null`, and checks it with `check`. One visitor for
/// every kind, so that the wasm carries one copy of the readers' code for them.
struct Name<'a> {
    or_null: bool,
    check: &'a dyn Fn(&str) -> Result<(), String>,
}

impl<'de> Visitor<'de> for Name<'_> {
    type Value = Option<String>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a name")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Option<String>, E> {
        (self.check)(v).map_err(E::custom)?;
        Ok(Some(v.into()))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Option<String>, E> {
        Err(E::custom(alloc::format!("expected a name, got the number {}", crate::error::Shown(v))))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Option<String>, E> {
        Err(E::custom(alloc::format!("expected a name, got the number {v}")))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Option<String>, E> {
        Err(E::custom(alloc::format!("expected a name, got the number {v}")))
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Option<String>, E> {
        Err(E::custom(alloc::format!("expected a name, got {v}")))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Option<String>, E> {
        if self.or_null {
            Ok(None)
        } else {
            Err(E::custom("expected a name, got null"))
        }
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, _: A) -> Result<Option<String>, A::Error> {
        Err(de::Error::custom("expected a name, got a list"))
    }

    fn visit_map<A: de::MapAccess<'de>>(self, _: A) -> Result<Option<String>, A::Error> {
        Err(de::Error::custom("expected a name, got an object"))
    }
}

/// A name of `T` (a fieldless enum, its variants named by serde), or with `or_null` also
/// `null` for "not set".
fn read<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D, or_null: bool) -> Result<Option<T>, D::Error> {
    let parse = |s: &str| T::deserialize(de::value::StrDeserializer::<de::value::Error>::new(s));
    let check = |s: &str| parse(s).map(drop).map_err(|e| e.to_string());
    let name = d.deserialize_any(Name { or_null, check: &check })?;
    name.map(|s| parse(&s).map_err(de::Error::custom)).transpose()
}

/// One of the names of `T` (a fieldless enum, its variants named by serde).
pub(super) fn kind<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<T, D::Error> {
    read(d, false)?.ok_or_else(|| de::Error::custom("expected a name, got null"))
}

/// One of the names of `T`, or `null` / absent for "not set".
pub(super) fn optional_kind<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<T>, D::Error> {
    read(d, true)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use serde::Deserialize;

    #[derive(Deserialize, Debug, PartialEq)]
    #[serde(rename_all = "snake_case")]
    enum Shape {
        Arc,
        Line,
    }

    #[derive(Deserialize, Debug)]
    struct Doc {
        #[serde(deserialize_with = "super::kind")]
        shape: Shape,
        #[serde(default, deserialize_with = "super::optional_kind")]
        other: Option<Shape>,
    }

    fn err(json: &str) -> alloc::string::String {
        alloc::string::ToString::to_string(&serde_json::from_str::<Doc>(json).unwrap_err())
    }

    #[test]
    fn a_name_reads_as_its_variant() {
        let d: Doc = serde_json::from_str(r#"{ "shape": "arc", "other": "line" }"#).unwrap();
        assert_eq!((d.shape, d.other), (Shape::Arc, Some(Shape::Line)));
        let d: Doc = serde_json::from_str(r#"{ "shape": "line", "other": null }"#).unwrap();
        assert_eq!((d.shape, d.other), (Shape::Line, None));
    }

    #[test]
    fn an_unknown_name_lists_the_names() {
        assert!(err(r#"{ "shape": "circle" }"#).starts_with("unknown variant `circle`, expected `arc` or `line`"));
    }

    #[test]
    fn errors_say_what_was_there_instead() {
        assert!(err(r#"{ "shape": null }"#).starts_with("expected a name, got null"));
        assert!(err(r#"{ "shape": 3 }"#).starts_with("expected a name, got the number 3"));
        assert!(err(r#"{ "shape": true }"#).starts_with("expected a name, got true"));
        assert!(err(r#"{ "shape": ["arc"] }"#).starts_with("expected a name, got a list"));
        assert!(err(r#"{ "shape": { "arc": 1 } }"#).starts_with("expected a name, got an object"));
        assert!(err(r#"{ "shape": "arc", "other": 2.5 }"#).starts_with("expected a name, got the number 2.5"));
        assert!(err(r#"{ "shape": 1e300 }"#).starts_with("expected a name, got the number 1e300"));
    }
}
