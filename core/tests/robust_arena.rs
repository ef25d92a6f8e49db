//! No arena or world file breaks steward-core: the repository's homes (version 1) and
//! arenas (version 2) and its world files, mutated as text and as documents, are read,
//! or refused with a syntax error at a line and column of the text or an error at a
//! path into the document. What reads holds together: an arena written as version 2
//! reads back the same, and a world made from it by a seed fits it.

use proptest::prelude::*;
use steward_core::{DataError, Home, World};
use steward_testkit::json::resolves;
use steward_testkit::{CASE_LIMIT, config, json_mutated, mutated, seeds, within};

/// Pieces of JSON to insert into the text.
const PIECES: &[&str] = &[
    "{", "}", "[", "]", ",", ":", "\"", "null", "true", "1e999", "-1", "0", "101", "\\u0000", "\\",
    " ", "\n",
];

/// Strings to put into a document: ids of the arenas (so that references point at the
/// wrong thing), what the domain reserves, what is not a symbol, a long name.
const STRINGS: &[&str] = &[
    "",
    " ",
    "none",
    "thing",
    "waypoint",
    "kitchen1",
    "workbench1",
    "slipway1",
    "produce",
    "citrus",
    "lime",
    "lime2",
    "ines",
    "guest1",
    "pepsi1",
    "x_plane1",
    "1abc",
    "é",
    "\"",
    "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa",
];

/// The error is where it says: in the text, or in the document.
fn assert_placed(e: &DataError, text: &str) {
    match e {
        DataError::Syntax {
            line,
            column,
            message,
            ..
        } => steward_testkit::assert_in_text(text, *line, *column, message),
        DataError::Invalid { at, message, .. } => {
            let doc: serde_json::Value = serde_json::from_str(text).expect("it parsed");
            assert!(resolves(&doc, at), "{at} is not in the document: {message}");
            assert!(!message.trim().is_empty());
        }
        DataError::Version { message, .. } => assert!(message.contains("version"), "{e}"),
        other => panic!("not an error of a text: {other}"),
    }
}

/// Reads an arena; what reads writes back the same, and a world made from it fits it.
/// Returns whether it read.
fn check_arena(text: String) -> bool {
    let t = text.clone();
    let read = within(CASE_LIMIT, "arena", move || {
        Home::read(&t, "mutated.json").map(|(home, world)| {
            let again = Home::parse(&home.to_json(), "written.json");
            let made = World::generate(&home, 7);
            let fits = made.check(&home, "generated");
            (home, world, again, fits)
        })
    });
    match read {
        Ok((home, world, again, fits)) => {
            let again = again.unwrap_or_else(|e| panic!("written as version 2: {e}\n{text}"));
            assert!(same(&again, &home), "written as version 2:\n{text}");
            fits.unwrap_or_else(|e| panic!("a world made from the arena: {e}\n{text}"));
            if let Some(w) = world {
                w.check(&home, "mutated.json")
                    .expect("checked as it was read");
            }
            true
        }
        Err(e) => {
            assert_placed(&e, &text);
            false
        }
    }
}

/// Whether two homes are the same but for the last digit of a number: serde_json reads
/// a float it wrote back to within one unit of its last place, not always to the bit.
fn same(a: &Home, b: &Home) -> bool {
    let value = |h: &Home| serde_json::from_str::<serde_json::Value>(&h.to_json()).ok();
    close(&value(a), &value(b))
}

fn close(a: &Option<serde_json::Value>, b: &Option<serde_json::Value>) -> bool {
    use serde_json::Value;
    fn near(a: &Value, b: &Value) -> bool {
        match (a, b) {
            (Value::Number(x), Value::Number(y)) => match (x.as_f64(), y.as_f64()) {
                (Some(x), Some(y)) => x == y || (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                _ => x == y,
            },
            (Value::Array(x), Value::Array(y)) => {
                x.len() == y.len() && x.iter().zip(y).all(|(x, y)| near(x, y))
            }
            (Value::Object(x), Value::Object(y)) => {
                x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| near(v, w)))
            }
            _ => a == b,
        }
    }
    matches!((a, b), (Some(a), Some(b)) if near(a, b))
}

/// Reads a world file against its arena.
fn check_world(text: String, arena: &Home) -> bool {
    let (t, a) = (text.clone(), arena.clone());
    match within(CASE_LIMIT, "world", move || {
        World::parse(&t, "mutated.json", &a)
    }) {
        Ok(w) => {
            let again = World::parse(&w.to_json(), "written.json", arena);
            assert!(again.is_ok(), "written: {again:?}\n{text}");
            true
        }
        Err(e) => {
            assert_placed(&e, &text);
            false
        }
    }
}

fn arena_texts() -> Vec<String> {
    seeds::texts(&seeds::homes())
}

fn world_texts() -> Vec<String> {
    seeds::worlds().into_iter().map(|(w, _)| w.text).collect()
}

/// The arena the world files are of (there is one, the boathouse's).
fn world_arena() -> Home {
    let (_, arena) = seeds::worlds().into_iter().next().expect("a world file");
    Home::parse(&arena.text, &arena.name).unwrap_or_else(|e| panic!("{e}"))
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn mutated_arena_texts_read_or_say_where(text in mutated(arena_texts(), PIECES)) {
        check_arena(text);
    }

    #[test]
    fn mutated_arena_documents_read_or_say_where(text in json_mutated(arena_texts(), STRINGS)) {
        check_arena(text);
    }

    #[test]
    fn mutated_world_texts_read_or_say_where(text in mutated(world_texts(), PIECES)) {
        check_world(text, &world_arena());
    }

    #[test]
    fn mutated_world_documents_read_or_say_where(text in json_mutated(world_texts(), STRINGS)) {
        check_world(text, &world_arena());
    }
}

/// The seeds themselves read, and each world with its arena.
#[test]
fn every_arena_and_world_of_the_repository_reads() {
    for seed in seeds::homes() {
        assert!(check_arena(seed.text.clone()), "{}", seed.name);
    }
    for (world, arena) in seeds::worlds() {
        let arena = Home::parse(&arena.text, &arena.name).unwrap_or_else(|e| panic!("{e}"));
        assert!(check_world(world.text.clone(), &arena), "{}", world.name);
    }
}
