//! The path-tracking reference the document reader is checked against (tests/fuzz.rs,
//! tests/schema.rs): serde_path_to_error over a `serde_json::Value`, and its one difference
//! from `document::tree`, by design ([`agrees`]).

use pathmanifold::document::Scenario;
use serde_json::Value;

/// The field and message serde_path_to_error gives for the first error of `doc`, or the
/// scenario it reads.
pub fn tracked(doc: &Value) -> Result<Scenario, (String, String)> {
    serde_path_to_error::deserialize::<_, Scenario>(doc.clone()).map_err(|e| {
        let path = e.path().to_string();
        (if path == "." { String::new() } else { path }, e.into_inner().to_string())
    })
}

/// Whether the parser (`Scenario::from_json` of the document's text, as the CLI reads a file)
/// and the reference read `doc` alike: the same scenario, or the same first error's field and
/// message. Its one difference, by design: a list where a block (an object) belongs is refused
/// (`document::tree`'s `deserialize_struct`), where serde's derived readers over a `Value` read
/// it as the fields in order (`"limits": []` as the defaults, a start `[1, 0, 0]` as x, y,
/// heading). There the two are compared on the document with that list made `null`, which
/// both refuse or take alike at the same place, so that a disagreement before it still shows.
pub fn agrees(doc: &Value) -> Result<(), String> {
    let mut doc = doc.clone();
    loop {
        let text = doc.to_string();
        let read = Scenario::from_json(&text);
        let Err(e) = &read else {
            return match tracked(&doc) {
                Ok(b) if read.as_ref().ok() == Some(&b) => Ok(()),
                other => Err(format!("from_json {read:?}, serde_path_to_error {other:?}: {text}")),
            };
        };
        if refuses_a_list_for_an_object(e, &doc) {
            doc = nulled(&doc, &e.field).ok_or_else(|| format!("no list at {}: {text}", e.field))?;
            continue;
        }
        return match tracked(&doc) {
            Err((field, message)) if (&field, &message) == (&e.field, &e.message) => Ok(()),
            other => Err(format!("from_json {e:?}, serde_path_to_error {other:?}: {text}")),
        };
    }
}

/// Whether `e` is the parser's refusal of a list in an object's place, at a list of `doc`.
fn refuses_a_list_for_an_object(e: &pathmanifold::Error, doc: &Value) -> bool {
    e.message.starts_with("invalid type: sequence, expected ")
        && e.message.contains(": an object with")
        && nulled(doc, &e.field).is_some()
}

/// `doc` with the list at an error's field path (`starts[1]`, `limits`; empty for the
/// document) made `null`; `None` where no list is there.
fn nulled(doc: &Value, path: &str) -> Option<Value> {
    let mut out = doc.clone();
    let mut v = &mut out;
    for part in path.split('.') {
        let mut pieces = part.split('[');
        let key = pieces.next()?;
        if !key.is_empty() {
            v = v.get_mut(key)?;
        }
        for index in pieces {
            v = v.get_mut(index.strip_suffix(']')?.parse::<usize>().ok()?)?;
        }
    }
    v.is_array().then(|| *v = Value::Null)?;
    Some(out)
}
