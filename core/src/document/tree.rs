//! A JSON document as read ([`Tree`]), and the reader of a scenario from it, whose errors
//! name their field.
//!
//! A scenario arrives as JSON text (the CLI's files) or as a structured value (the wasm
//! API's JS objects, the page's share links once `JSON.parse` has read them). Both become a
//! [`Tree`] first: members in the order written, numbers as they were given (an integer, or
//! the exact `f64` of a JS number). The scenario types' serde readers then read the tree
//! through [`TreeDeserializer`], a deserializer that adds the key or index of each member or
//! element to an error as it passes out of it, so that the error leaves with its path
//! (`starts[2].heading: expected a number, got the text "north"`).
//!
//! The path is built on the way out, one segment per level, so reading a tree costs
//! nothing for it until something fails. A path-tracking wrapper around another
//! deserializer (serde_path_to_error over a `serde_json::Value`, which the tests compare
//! this with, field and message, on every mutation of the documents in `tests/schema.rs`
//! and on random documents in `tests/fuzz.rs`) instantiates the whole document's reading
//! twice; this is the one reader, for text and for JS objects alike, so the CLI and the
//! page name the same field with the same message for a document's values. (Text that is
//! not JSON is the CLI's alone: [`Tree::from_json`] keeps the path as it parses, for its
//! errors.)
//!
//! Paths are serde_path_to_error's: `key` and `.key` for members, `[i]` for elements, the
//! empty path for the document itself. An unknown field's path ends with its key; a missing
//! one's is the object's.

use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::fmt::{self, Write as _};
use serde::de::{self, Deserialize, DeserializeSeed, Deserializer, IntoDeserializer, Unexpected, Visitor};

/// A JSON value: what any JSON text or JS object holds, members in their order.
#[derive(Clone, Debug, PartialEq)]
pub enum Tree {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// A non-negative integer as written (`10`, not `10.0`).
    Unsigned(u64),
    /// A negative integer as written.
    Signed(i64),
    /// Any other number (finite: JSON text has no others, and the binding gives a JS
    /// object's `NaN` and infinities as the texts `"NaN"`, `"Infinity"`, `"-Infinity"`).
    Float(f64),
    /// A string.
    Text(String),
    /// A list.
    List(Vec<Tree>),
    /// An object, its members in the order written (a repeated key is read twice, and the
    /// readers reject it as a duplicate field).
    Object(Vec<(String, Tree)>),
}

/// One step of a path: a member's key or an element's index.
#[derive(Debug)]
enum Segment {
    Key(String),
    Index(usize),
}

/// An error of reading a [`Tree`]: its message, and the path to it built innermost first.
#[derive(Debug)]
pub struct TreeError {
    message: String,
    reversed: Vec<Segment>,
}

impl TreeError {
    /// The error as it leaves a member or element: with that step before its path.
    #[cold]
    #[inline(never)]
    fn within(mut self, segment: Segment) -> TreeError {
        self.reversed.push(segment);
        self
    }

    /// The path, as `starts[2].heading` (empty for the document itself).
    pub fn path(&self) -> String {
        written(self.reversed.iter().rev())
    }

    /// The message, without the path.
    pub fn message(&self) -> &str {
        &self.message
    }
}

/// A path's segments, outermost first, written as `starts[2].heading`.
fn written<'a>(segments: impl Iterator<Item = &'a Segment>) -> String {
    let mut path = String::new();
    for segment in segments {
        match segment {
            Segment::Key(key) => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(key);
            }
            Segment::Index(i) => {
                use fmt::Write;
                let _ = write!(path, "[{i}]");
            }
        }
    }
    path
}

impl fmt::Display for TreeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl core::error::Error for TreeError {}

impl de::Error for TreeError {
    #[cold]
    fn custom<T: fmt::Display>(msg: T) -> TreeError {
        TreeError { message: msg.to_string(), reversed: Vec::new() }
    }

    #[cold]
    fn invalid_type(unexpected: Unexpected<'_>, expected: &dyn de::Expected) -> TreeError {
        de::Error::custom(format_args!("invalid type: {}, expected {expected}", Json(unexpected)))
    }

    #[cold]
    fn invalid_value(unexpected: Unexpected<'_>, expected: &dyn de::Expected) -> TreeError {
        de::Error::custom(format_args!("invalid value: {}, expected {expected}", Json(unexpected)))
    }
}

/// What was found, in JSON's words as serde_json gives them: `null`, not serde's `unit
/// value`, and a number in its shortest form (`1e308`, not 309 digits).
struct Json<'a>(Unexpected<'a>);

impl fmt::Display for Json<'_> {
    // Every kind in serde's own words but these two (serde's Display of a float would bring
    // in core's float formatting, see `numeric::decimal`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Unexpected::Unit => f.write_str("null"),
            Unexpected::Float(v) => write!(f, "floating point `{}`", zmij::Buffer::new().format(v)),
            Unexpected::Bool(b) => write!(f, "boolean `{b}`"),
            Unexpected::Unsigned(i) => write!(f, "integer `{i}`"),
            Unexpected::Signed(i) => write!(f, "integer `{i}`"),
            Unexpected::Char(c) => write!(f, "character `{c}`"),
            Unexpected::Str(s) => write!(f, "string {}", Quoted(s)),
            Unexpected::Bytes(_) => f.write_str("byte array"),
            Unexpected::Option => f.write_str("Option value"),
            Unexpected::NewtypeStruct => f.write_str("newtype struct"),
            Unexpected::Seq => f.write_str("sequence"),
            Unexpected::Map => f.write_str("map"),
            Unexpected::Enum => f.write_str("enum"),
            Unexpected::UnitVariant => f.write_str("unit variant"),
            Unexpected::NewtypeVariant => f.write_str("newtype variant"),
            Unexpected::TupleVariant => f.write_str("tuple variant"),
            Unexpected::StructVariant => f.write_str("struct variant"),
            Unexpected::Other(other) => f.write_str(other),
        }
    }
}

/// A string quoted as `{:?}` quotes it (`"north"`, `"a\"b"`, `"tab\t"`), but for characters
/// that are not control characters and that `{:?}` escapes all the same, which this writes as
/// they are: those it deems not printable (a zero-width space, an unassigned code point:
/// `\u{200b}`) and a combining mark at the string's start. `{:?}`'s tables of printable
/// characters are 3.9 KB of the wasm package gzipped.
struct Quoted<'a>(&'a str);

impl fmt::Display for Quoted<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_char('"')?;
        for c in self.0.chars() {
            match c {
                '"' => f.write_str("\\\"")?,
                '\\' => f.write_str("\\\\")?,
                '\n' => f.write_str("\\n")?,
                '\r' => f.write_str("\\r")?,
                '\t' => f.write_str("\\t")?,
                '\0' => f.write_str("\\0")?,
                c if c.is_control() => write!(f, "\\u{{{:x}}}", u32::from(c))?,
                c => f.write_char(c)?,
            }
        }
        f.write_char('"')
    }
}

impl Tree {
    /// Reads JSON text as a tree. An error (not JSON, a number beyond `f64`) names the
    /// path to where it was found and its place (`limits.kappa_max: number out of range at
    /// line 1 column 32`); text after the value is an error.
    pub fn from_json(text: &str) -> Result<Tree, crate::Error> {
        let mut path = Vec::new();
        let mut de = serde_json::Deserializer::from_str(text);
        Reading { path: &mut path, at: None }
            .deserialize(&mut de)
            .and_then(|tree| de.end().map(|()| tree))
            .map_err(|e| crate::Error::new(written(path.iter().take(MAX_PATH)), e.to_string()))
    }
}

/// The most segments of a path to an error in text that is not JSON: past serde_json's
/// nesting limit of 128 (`recursion limit exceeded`), the path names where the deep part
/// begins rather than every level of it.
const MAX_PATH: usize = 8;

// Reading a tree from any format, members in order.
impl<'de> Deserialize<'de> for Tree {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Tree, D::Error> {
        Reading { path: &mut Vec::new(), at: None }.deserialize(d)
    }
}

/// Reads a tree, keeping in `path` where it is: on an error, the path to it. `at` is the
/// step to the value about to be read (a member's key, an element's index), added to the
/// path only once the reader starts that value, so that an error between values (a missing
/// comma, a trailing comma, the text's end) names the list or object, not an element that
/// is not there. The caller of a read that succeeded takes `at` back off the path.
struct Reading<'p> {
    path: &'p mut Vec<Segment>,
    at: Option<Segment>,
}

impl<'de> DeserializeSeed<'de> for Reading<'_> {
    type Value = Tree;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Tree, D::Error> {
        if let Some(at) = self.at {
            self.path.push(at);
        }
        d.deserialize_any(Reading { path: self.path, at: None })
    }
}

impl<'de> Visitor<'de> for Reading<'_> {
    type Value = Tree;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_unit<E: de::Error>(self) -> Result<Tree, E> {
        Ok(Tree::Null)
    }
    fn visit_none<E: de::Error>(self) -> Result<Tree, E> {
        Ok(Tree::Null)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Tree, D::Error> {
        d.deserialize_any(Reading { path: self.path, at: None })
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Tree, E> {
        Ok(Tree::Bool(v))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Tree, E> {
        Ok(Tree::Unsigned(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Tree, E> {
        Ok(if v >= 0 { Tree::Unsigned(v as u64) } else { Tree::Signed(v) })
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Tree, E> {
        Ok(Tree::Float(v))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Tree, E> {
        Ok(Tree::Text(v.into()))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Tree, E> {
        Ok(Tree::Text(v))
    }
    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Tree, A::Error> {
        let mut items = Vec::new();
        while let Some(item) =
            seq.next_element_seed(Reading { path: self.path, at: Some(Segment::Index(items.len())) })?
        {
            self.path.pop();
            items.push(item);
        }
        Ok(Tree::List(items))
    }
    fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Tree, A::Error> {
        let mut members = Vec::new();
        while let Some(key) = map.next_key::<String>()? {
            let value = map.next_value_seed(Reading { path: self.path, at: Some(Segment::Key(key)) })?;
            match self.path.pop() {
                Some(Segment::Key(key)) => members.push((key, value)),
                _ => return Err(de::Error::custom("a member was read without its key")),
            }
        }
        Ok(Tree::Object(members))
    }
}

/// Reads a value of a serde type from a [`Tree`], naming the path of an error. A struct is
/// read from an object only (not from a list of its fields in order). An enum is read from a
/// string only (its variants without fields, as the documents' names are); an object in its
/// place (serde's form of a variant with fields) is an error.
pub struct TreeDeserializer<'a>(pub &'a Tree);

impl<'de, 'a> Deserializer<'de> for TreeDeserializer<'a> {
    type Error = TreeError;

    // Not inlined: the readers of every field share it (the wasm's size).
    #[inline(never)]
    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, TreeError> {
        match self.0 {
            Tree::Null => visitor.visit_unit(),
            Tree::Bool(b) => visitor.visit_bool(*b),
            Tree::Unsigned(n) => visitor.visit_u64(*n),
            Tree::Signed(n) => visitor.visit_i64(*n),
            Tree::Float(x) => visitor.visit_f64(*x),
            Tree::Text(s) => visitor.visit_str(s),
            Tree::List(items) => visit_list(items, visitor),
            Tree::Object(members) => visit_object(members, visitor),
        }
    }

    // Not inlined: the readers of every field share it (the wasm's size).
    #[inline(never)]
    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, TreeError> {
        match self.0 {
            Tree::Null => visitor.visit_none(),
            _ => visitor.visit_some(self),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(self, _: &'static str, visitor: V) -> Result<V::Value, TreeError> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, TreeError> {
        // The documents' enums are names (see `super::name`): a variant without fields.
        match self.0 {
            Tree::Text(s) => visitor.visit_enum(s.as_str().into_deserializer()),
            other => Err(de::Error::invalid_type(unexpected(other), &"a name")),
        }
    }

    /// A struct (every block of a document) is read from an object only. serde's derived
    /// readers would also take a list as the fields in order, as serde_json does: `"limits":
    /// [0.5, 3]` read as v_max and κmax, `"limits": []` as the defaults, both silently. The
    /// documents' schema has objects there, and a list is refused naming its field
    /// (`limits: invalid type: sequence, expected the limits: an object with ...`). (It also
    /// leaves out every struct's reader from a list, a sixth of the readers' code in wasm.)
    // Not inlined: the readers of every struct share it (the wasm's size).
    #[inline(never)]
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _: &'static str,
        _: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, TreeError> {
        match self.0 {
            Tree::Object(members) => visit_object(members, visitor),
            other => Err(de::Error::invalid_type(unexpected(other), &visitor)),
        }
    }

    #[inline(never)]
    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, TreeError> {
        match self.0 {
            Tree::List(items) => visit_list(items, visitor),
            other => Err(de::Error::invalid_type(unexpected(other), &visitor)),
        }
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        unit unit_struct tuple tuple_struct map identifier ignored_any
    }
}

/// `visitor` over a list's elements, every one of them read.
fn visit_list<'de, V: Visitor<'de>>(items: &[Tree], visitor: V) -> Result<V::Value, TreeError> {
    let mut seq = Elements { items: items.iter(), index: 0 };
    let value = visitor.visit_seq(&mut seq)?;
    match seq.items.len() {
        0 => Ok(value),
        left => Err(de::Error::invalid_length(seq.index + left, &"fewer elements in array")),
    }
}

/// `visitor` over an object's members, every one of them read.
fn visit_object<'de, V: Visitor<'de>>(members: &[(String, Tree)], visitor: V) -> Result<V::Value, TreeError> {
    let mut map = Members { members: members.iter(), value: None };
    let value = visitor.visit_map(&mut map)?;
    match map.members.len() {
        0 => Ok(value),
        _ => Err(de::Error::invalid_length(members.len(), &"fewer elements in map")),
    }
}

/// What a tree holds, in serde's words for an `invalid type` error.
fn unexpected(t: &Tree) -> Unexpected<'_> {
    match t {
        Tree::Null => Unexpected::Unit,
        Tree::Bool(b) => Unexpected::Bool(*b),
        Tree::Unsigned(n) => Unexpected::Unsigned(*n),
        Tree::Signed(n) => Unexpected::Signed(*n),
        Tree::Float(x) => Unexpected::Float(*x),
        Tree::Text(s) => Unexpected::Str(s),
        Tree::List(_) => Unexpected::Seq,
        Tree::Object(_) => Unexpected::Map,
    }
}

/// A list's elements, each error leaving with its index.
struct Elements<'a> {
    items: core::slice::Iter<'a, Tree>,
    index: usize,
}

impl<'de> de::SeqAccess<'de> for Elements<'_> {
    type Error = TreeError;

    // Not inlined: the readers of every field share it (the wasm's size).
    #[inline(never)]
    fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<Option<T::Value>, TreeError> {
        let Some(item) = self.items.next() else { return Ok(None) };
        let index = self.index;
        self.index += 1;
        seed.deserialize(TreeDeserializer(item)).map(Some).map_err(|e| e.within(Segment::Index(index)))
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len())
    }
}

/// An object's members, each error leaving with its key (an unknown key's too).
struct Members<'a> {
    members: core::slice::Iter<'a, (String, Tree)>,
    value: Option<(&'a str, &'a Tree)>,
}

impl<'de> de::MapAccess<'de> for Members<'_> {
    type Error = TreeError;

    // Not inlined: the readers of every field share it (the wasm's size).
    #[inline(never)]
    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, TreeError> {
        let Some((key, value)) = self.members.next() else { return Ok(None) };
        self.value = Some((key, value));
        let reader: de::value::StrDeserializer<'_, TreeError> = key.as_str().into_deserializer();
        seed.deserialize(reader).map(Some).map_err(|e| e.within(Segment::Key(key.clone())))
    }

    // Not inlined: the readers of every field share it (the wasm's size).
    #[inline(never)]
    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, TreeError> {
        let Some((key, value)) = self.value.take() else {
            return Err(de::Error::custom("a value was read before its key"));
        };
        seed.deserialize(TreeDeserializer(value)).map_err(|e| e.within(Segment::Key(key.into())))
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.members.len())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    struct Inner {
        a: f64,
        #[serde(default)]
        b: Option<bool>,
    }

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    struct Outer {
        inner: Inner,
        #[serde(default)]
        list: Vec<Inner>,
    }

    fn fails(json: &str) -> (String, String) {
        let tree: Tree = serde_json::from_str(json).unwrap();
        let e = Outer::deserialize(TreeDeserializer(&tree)).unwrap_err();
        (e.path(), e.message().into())
    }

    #[test]
    fn a_document_reads_as_its_type() {
        let tree = Tree::from_json(r#"{ "inner": { "a": 2 }, "list": [{ "a": -0.5, "b": true }] }"#).unwrap();
        let outer = Outer::deserialize(TreeDeserializer(&tree)).unwrap();
        assert_eq!((outer.inner.a, outer.inner.b), (2.0, None));
        assert_eq!((outer.list.len(), outer.list[0].a, outer.list[0].b), (1, -0.5, Some(true)));
    }

    #[test]
    fn a_member_error_names_its_key() {
        let (path, message) = fails(r#"{ "inner": { "a": "x" } }"#);
        assert_eq!(path, "inner.a");
        assert!(message.starts_with("invalid type: string \"x\""), "{message}");
    }

    #[test]
    fn an_element_error_names_its_index() {
        assert_eq!(fails(r#"{ "inner": { "a": 1 }, "list": [{ "a": 1 }, { "a": 1, "b": 3 }] }"#).0, "list[1].b");
    }

    #[test]
    fn a_list_in_an_objects_place_is_refused_not_read_by_position() {
        // serde_json would read `[1, true]` as Inner { a: 1, b: true }, and `[]` as a
        // struct of defaults where every field has one.
        for inner in ["[1, true]", "[]"] {
            let (path, message) = fails(&alloc::format!(r#"{{ "inner": {inner} }}"#));
            assert_eq!((path.as_str(), message.as_str()), ("inner", "invalid type: sequence, expected struct Inner"));
        }
        assert_eq!(fails(r#"{ "inner": { "a": 1 }, "list": [[2]] }"#).0, "list[0]");
    }

    #[test]
    fn an_unknown_field_names_itself_and_a_missing_one_its_object() {
        let (path, message) = fails(r#"{ "inner": { "a": 1, "z": 0 } }"#);
        assert_eq!(path, "inner.z");
        assert!(message.starts_with("unknown field `z`"), "{message}");
        assert_eq!(fails(r#"{ "inner": { "b": true } }"#), ("inner".into(), "missing field `a`".into()));
        assert_eq!(fails(r#"{ }"#), (String::new(), "missing field `inner`".into()));
    }

    #[test]
    fn text_that_is_not_json_names_where_it_failed() {
        let e = Tree::from_json(r#"{ "limits": { "kappa_max": 1e400 } }"#).unwrap_err();
        assert_eq!(e.field, "limits.kappa_max");
        assert!(e.message.starts_with("number out of range at line 1 column"), "{e}");
        let e = Tree::from_json(r#"{ "starts": [ {}, { "x": tru } ] }"#).unwrap_err();
        assert_eq!(e.field, "starts[1].x");
        // Between values: the list or object, not an element that is not there.
        for (text, field) in [
            (r#"{ "starts": [ {"x": 1}, ] }"#, "starts"),
            (r#"{ "starts": [ {"x": 1} {"x": 2} ] }"#, "starts"),
            (r#"{ "starts": [ {"x": 1}"#, "starts"),
            ("[", ""),
            (r#"{ "limits": { "v_max" 1 } }"#, "limits"),
            (r#"{ "starts": [ {"x": 1}, {"x": tru} ] }"#, "starts[1].x"),
        ] {
            assert_eq!(Tree::from_json(text).unwrap_err().field, field, "{text}");
        }
        // Nested past serde_json's limit: where the deep part begins.
        let deep = alloc::format!(r#"{{ "bogus": {}{} }}"#, "[".repeat(130), "]".repeat(130));
        let e = Tree::from_json(&deep).unwrap_err();
        assert!(e.message.starts_with("recursion limit exceeded"), "{e}");
        assert_eq!(e.field, "bogus[0][0][0][0][0][0][0]");
        let e = Tree::from_json(r#"{ "sim": {} } trailing"#).unwrap_err();
        assert_eq!((e.field.as_str(), e.message.as_str()), ("", "trailing characters at line 1 column 15"));
    }

    #[test]
    fn a_string_is_quoted_as_debug_quotes_it() {
        for s in [
            "north",
            "",
            "a\"b",
            "back\\slash",
            "tab\t, line\n, return\r, nul\0",
            "bell\u{7}",
            "\u{9b}",
            "κ 1/m",
            "😀",
            "'",
        ] {
            assert_eq!(alloc::format!("{}", Quoted(s)), alloc::format!("{s:?}"), "{s}");
        }
    }

    #[test]
    fn members_keep_their_order_and_numbers_their_kind() {
        let tree: Tree = serde_json::from_str(r#"{ "z": 1, "a": -2, "m": 0.5 }"#).unwrap();
        assert_eq!(
            tree,
            Tree::Object(alloc::vec![
                ("z".into(), Tree::Unsigned(1)),
                ("a".into(), Tree::Signed(-2)),
                ("m".into(), Tree::Float(0.5)),
            ])
        );
    }
}
