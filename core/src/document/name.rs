//! Names in a scenario document (the `type` of a block, `sim.integrator`), read with errors
//! in the user's words.
//!
//! serde's enums, read from JSON text, answer anything but a string with serde_json's
//! `expected value`, and from a JSON value with `invalid type: null, expected string or map`
//! (the map being serde's form of a variant with fields, which a name never has). These
//! readers take a name as text and say what else they got (`expected a name, got null`);
//! an unknown name keeps serde's message, which lists the names there are
//! (``unknown variant `circle`, expected one of `arc`, `line`, `waypoints` ``).

use core::fmt;
use core::marker::PhantomData;
use serde::de::{self, Deserialize, Deserializer, Visitor};

/// Reads a name of `T` (a fieldless enum, its variants named by serde), `null` too with
/// `or_null`. The name becomes `T` in the visitor, where an unknown one is an error of the
/// value that holds it.
struct Name<T> {
    or_null: bool,
    kind: PhantomData<T>,
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for Name<T> {
    type Value = Option<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a name")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Option<T>, E> {
        T::deserialize(de::value::StrDeserializer::<de::value::Error>::new(v)).map(Some).map_err(E::custom)
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Option<T>, E> {
        Err(E::custom(alloc::format!("expected a name, got the number {}", crate::numeric::decimal::Shown(v))))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Option<T>, E> {
        Err(E::custom(alloc::format!("expected a name, got the number {v}")))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Option<T>, E> {
        Err(E::custom(alloc::format!("expected a name, got the number {v}")))
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Option<T>, E> {
        Err(E::custom(alloc::format!("expected a name, got {v}")))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Option<T>, E> {
        if self.or_null {
            Ok(None)
        } else {
            Err(E::custom("expected a name, got null"))
        }
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, _: A) -> Result<Option<T>, A::Error> {
        Err(de::Error::custom("expected a name, got a list"))
    }

    fn visit_map<A: de::MapAccess<'de>>(self, _: A) -> Result<Option<T>, A::Error> {
        Err(de::Error::custom("expected a name, got an object"))
    }
}

/// One of the names of `T` (a fieldless enum, its variants named by serde).
pub(super) fn kind<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<T, D::Error> {
    d.deserialize_any(Name { or_null: false, kind: PhantomData })?
        .ok_or_else(|| de::Error::custom("expected a name, got null"))
}

/// One of the names of `T`, or `null` / absent for "not set".
pub(super) fn optional_kind<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<T>, D::Error> {
    d.deserialize_any(Name { or_null: true, kind: PhantomData })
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
