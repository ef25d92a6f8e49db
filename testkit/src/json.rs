//! Mutations of JSON documents that keep them JSON: a value removed, duplicated,
//! replaced by another of the document's own (a reference left dangling, an id used
//! twice), by a string of the format's edge cases, by a number at the edge of what a
//! float or an integer holds, or by a value of another type; a key renamed. The text
//! mutations of [`crate::mutate`] test the reader's syntax errors; these go past them,
//! into the checks of what a well-formed document means.

use proptest::prelude::*;
use proptest::sample::Index;
use serde_json::{Map, Value};
use std::sync::Arc;

/// Numbers at the edges: zero, negatives, the largest and smallest floats, integers
/// past `u32`, `i64` and `u64`, and values just past the usual bounds.
const NUMBERS: &[f64] = &[
    0.0,
    -0.0,
    -1.0,
    1.0,
    0.5,
    2.0,
    3.0000001,
    1e-300,
    5e-324,
    -1e308,
    1e308,
    1.7976931348623157e308,
    4294967296.0,
    9.3e18,
    1.9e19,
    1e20,
    -9.3e18,
];

/// One step of a path into a document.
#[derive(Debug, Clone)]
enum Step {
    Key(String),
    At(usize),
}

#[derive(Debug, Clone)]
enum Edit {
    Remove(Index),
    Duplicate(Index),
    /// Another value of the document put here.
    Copy(Index, Index),
    Text(Index, Index),
    Number(Index, Index),
    Integer(Index, i64),
    Null(Index),
    Flip(Index),
    Empty(Index),
    RenameKey(Index, Index),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        3 => any::<Index>().prop_map(Edit::Remove),
        2 => any::<Index>().prop_map(Edit::Duplicate),
        4 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::Copy(a, b)),
        3 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::Text(a, b)),
        3 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::Number(a, b)),
        1 => (any::<Index>(), any::<i64>()).prop_map(|(a, n)| Edit::Integer(a, n)),
        1 => any::<Index>().prop_map(Edit::Null),
        1 => any::<Index>().prop_map(Edit::Flip),
        1 => any::<Index>().prop_map(Edit::Empty),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Edit::RenameKey(a, b)),
    ]
}

/// Every path into `v`, the root first, parents before their children.
fn paths(v: &Value) -> Vec<Vec<Step>> {
    let mut out = Vec::new();
    let mut todo = vec![(Vec::new(), v)];
    while let Some((path, v)) = todo.pop() {
        match v {
            Value::Object(m) => {
                for (k, child) in m {
                    let mut p = path.clone();
                    p.push(Step::Key(k.clone()));
                    todo.push((p, child));
                }
            }
            Value::Array(a) => {
                for (i, child) in a.iter().enumerate() {
                    let mut p = path.clone();
                    p.push(Step::At(i));
                    todo.push((p, child));
                }
            }
            _ => {}
        }
        out.push(path);
    }
    out
}

fn get_mut<'v>(v: &'v mut Value, path: &[Step]) -> Option<&'v mut Value> {
    path.iter().try_fold(v, |v, step| match step {
        Step::Key(k) => v.get_mut(k.as_str()),
        Step::At(i) => v.get_mut(*i),
    })
}

fn get<'v>(v: &'v Value, path: &[Step]) -> Option<&'v Value> {
    path.iter().try_fold(v, |v, step| match step {
        Step::Key(k) => v.get(k.as_str()),
        Step::At(i) => v.get(*i),
    })
}

/// Every string of a document, keys included.
fn strings(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::String(s) => out.push(s.clone()),
        Value::Array(a) => a.iter().for_each(|x| strings(x, out)),
        Value::Object(m) => {
            for (k, x) in m {
                out.push(k.clone());
                strings(x, out);
            }
        }
        _ => {}
    }
}

/// Of the same kind: both strings, both numbers, both arrays, ...
fn same_kind(a: &Value, b: &Value) -> bool {
    std::mem::discriminant(a) == std::mem::discriminant(b)
}

fn apply(doc: &mut Value, e: &Edit, extra: &[&str]) {
    let all = paths(doc);
    // The root is never removed or renamed: it stays a document.
    let pick = |i: &Index| all[i.index(all.len())].clone();
    // A path to a value like `like`, so that most edits keep the document's shape and
    // get past the reader's types into its checks.
    let pick_like = |i: &Index, like: &Value| {
        let fitting: Vec<&Vec<Step>> = all
            .iter()
            .filter(|p| get(doc, p).is_some_and(|v| same_kind(v, like)))
            .collect();
        (!fitting.is_empty()).then(|| fitting[i.index(fitting.len())].clone())
    };
    let mut pool = Vec::new();
    strings(doc, &mut pool);
    pool.extend(extra.iter().map(|s| s.to_string()));
    match e {
        Edit::Remove(i) | Edit::Duplicate(i) | Edit::RenameKey(i, _) => {
            in_parent(doc, e, &pick(i), &pool)
        }
        Edit::Copy(to, from) => {
            let value = get(doc, &pick(from)).cloned().unwrap_or(Value::Null);
            if let Some(to) = pick_like(to, &value) {
                set(doc, &to, value);
            }
        }
        Edit::Text(at, s) => {
            if let Some(at) = pick_like(at, &Value::String(String::new())) {
                set(doc, &at, Value::String(pool[s.index(pool.len())].clone()));
            }
        }
        Edit::Number(at, n) => {
            let n = serde_json::Number::from_f64(NUMBERS[n.index(NUMBERS.len())])
                .map_or(Value::Null, Value::Number);
            if let Some(at) = pick_like(at, &Value::from(0)) {
                set(doc, &at, n);
            }
        }
        Edit::Integer(at, n) => {
            if let Some(at) = pick_like(at, &Value::from(0)) {
                set(doc, &at, Value::from(*n));
            }
        }
        Edit::Null(at) => set(doc, &pick(at), Value::Null),
        Edit::Flip(at) => {
            let path = pick(at);
            let flipped = flipped(get(doc, &path));
            set(doc, &path, flipped);
        }
        Edit::Empty(at) => {
            let path = pick(at);
            let empty = emptied(get(doc, &path));
            set(doc, &path, empty);
        }
    }
}

/// The edits made in the parent of the value at `path`: the value removed, duplicated
/// (in an array), or its key renamed to a string of `pool`.
fn in_parent(doc: &mut Value, e: &Edit, path: &[Step], pool: &[String]) {
    let Some((last, parent)) = path.split_last() else {
        return;
    };
    let Some(parent) = get_mut(doc, parent) else {
        return;
    };
    match (e, last, parent) {
        (Edit::Remove(_), Step::Key(k), Value::Object(m)) => {
            m.remove(k);
        }
        (Edit::Remove(_), Step::At(i), Value::Array(a)) => {
            a.remove(*i);
        }
        (Edit::Duplicate(_), Step::At(i), Value::Array(a)) => {
            let copy = a[*i].clone();
            a.insert(*i, copy);
        }
        (Edit::RenameKey(_, k), Step::Key(old), Value::Object(m)) => {
            if let Some(v) = m.remove(old) {
                m.insert(pool[k.index(pool.len())].clone(), v);
            }
        }
        _ => {}
    }
}

/// The value as another type, or the other boolean: a numeral becomes its number (any
/// other string `true`), a number `"1"`, a list its first item, a map an empty list,
/// null `false`.
fn flipped(v: Option<&Value>) -> Value {
    match v {
        Some(Value::Bool(b)) => Value::Bool(!b),
        Some(Value::Number(_)) => Value::String("1".into()),
        Some(Value::String(s)) => s
            .parse::<f64>()
            .ok()
            .and_then(serde_json::Number::from_f64)
            .map_or(Value::Bool(true), Value::Number),
        Some(Value::Array(a)) => a.first().cloned().unwrap_or(Value::Null),
        Some(Value::Object(_)) => Value::Array(vec![]),
        Some(Value::Null) | None => Value::Bool(false),
    }
}

/// The empty value of the same type (an empty string for anything but a list or a map).
fn emptied(v: Option<&Value>) -> Value {
    match v {
        Some(Value::Array(_)) => Value::Array(vec![]),
        Some(Value::Object(_)) => Value::Object(Map::new()),
        _ => Value::String(String::new()),
    }
}

fn set(doc: &mut Value, path: &[Step], value: Value) {
    if let Some(slot) = get_mut(doc, path) {
        *slot = value;
    }
}

/// A JSON seed with one to four edits, printed as JSON again (pretty, so that a
/// syntax error downstream still has lines to name). `extra` are strings to put in
/// besides the document's own: what the format reserves, or cannot hold.
pub fn json_mutated(
    seeds: Vec<String>,
    extra: &'static [&'static str],
) -> impl Strategy<Value = String> {
    let docs: Vec<Value> = seeds
        .iter()
        .map(|s| serde_json::from_str(s).unwrap_or_else(|e| panic!("a JSON seed: {e}")))
        .collect();
    assert!(!docs.is_empty(), "mutations need a seed");
    let docs = Arc::new(docs);
    (any::<Index>(), prop::collection::vec(edit(), 1..=4)).prop_map(move |(s, edits)| {
        let mut doc = docs[s.index(docs.len())].clone();
        for e in &edits {
            apply(&mut doc, e, extra);
        }
        serde_json::to_string_pretty(&doc).unwrap_or_default()
    })
}

/// Whether a path such as `furniture[3].planes[0]` or `robot.start`, as an error names
/// a place in a document, leads to a value of `doc`.
pub fn resolves(doc: &Value, path: &str) -> bool {
    let mut v = doc;
    for part in path.split('.') {
        let (key, indices) = part.split_once('[').map_or((part, ""), |(k, i)| (k, i));
        if !key.is_empty() {
            match v.get(key) {
                Some(x) => v = x,
                None => return false,
            }
        }
        for index in indices.split('[').filter(|s| !s.is_empty()) {
            let Some(i) = index
                .strip_suffix(']')
                .and_then(|i| i.parse::<usize>().ok())
            else {
                return false;
            };
            match v.get(i) {
                Some(x) => v = x,
                None => return false,
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::strategy::ValueTree;

    #[test]
    fn mutations_stay_json_and_change_the_document() {
        let seed = r#"{"rooms": [{"id": "kitchen1", "min": {"x": 0, "y": 0}}], "people": ["alice"], "ok": true}"#;
        let mut runner = proptest::test_runner::TestRunner::deterministic();
        let mut changed = 0;
        for _ in 0..300 {
            let text = json_mutated(vec![seed.to_string()], &["", "none"])
                .new_tree(&mut runner)
                .expect("a value")
                .current();
            let v: Value = serde_json::from_str(&text).expect("still JSON");
            if v != serde_json::from_str::<Value>(seed).expect("JSON") {
                changed += 1;
            }
        }
        assert!(
            changed > 200,
            "only {changed} of 300 mutations changed the document"
        );
    }

    #[test]
    fn paths_resolve_as_errors_write_them() {
        let doc: Value =
            serde_json::from_str(r#"{"a": [{"b": [1, {"c": 2}]}], "d": {"e": 3}}"#).expect("JSON");
        for path in ["a", "a[0]", "a[0].b[1].c", "d.e", "a[0].b[1]"] {
            assert!(resolves(&doc, path), "{path}");
        }
        for path in ["x", "a[1]", "a[0].b[2]", "d.f", "a[x]"] {
            assert!(!resolves(&doc, path), "{path}");
        }
    }
}
