//! The path-tracking reference the document reader is checked against (tests/fuzz.rs,
//! tests/schema.rs): serde_path_to_error over a `serde_json::Value`, and its one difference
//! from `document::tree`, by design.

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

/// The one difference from the reference: a list where a block (an object) belongs is refused
/// (`document::tree`'s `deserialize_struct`), where serde's derived readers over a `Value` read
/// it as the fields in order (`"limits": []` as the defaults, a start `[1, 0, 0]` as x, y,
/// heading). Such an error must name a list in the document, in an object's place.
pub fn refuses_a_list_for_an_object(e: &pathmanifold::Error, doc: &Value) -> bool {
    e.message.starts_with("invalid type: sequence, expected ")
        && e.message.contains(": an object with")
        && at(doc, &e.field).is_some_and(Value::is_array)
}

/// The value at an error's field path (`starts[1].x`, `task.path.points[3]`, empty for the
/// document).
fn at<'a>(doc: &'a Value, path: &str) -> Option<&'a Value> {
    let mut v = doc;
    for part in path.split('.') {
        let mut pieces = part.split('[');
        let key = pieces.next()?;
        if !key.is_empty() {
            v = v.get(key)?;
        }
        for index in pieces {
            v = v.get(index.strip_suffix(']')?.parse::<usize>().ok()?)?;
        }
    }
    Some(v)
}
