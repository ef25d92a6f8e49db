//! No arena breaks the reasoner: the repository's homes (version 1) and arenas
//! (version 2) mutated as text and as documents (an entry removed or doubled, a
//! reference pointed elsewhere, a number at the edge of a float) are read, or refused
//! with a syntax error at a line and column of the text or an error at a path into the
//! document; and an arena that is read makes a serve-drink domain that checks and
//! translates, its places to go, category tree and instances included.

use proptest::prelude::*;
use steward_core::DataError;
use steward_core::home::Home;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::translate::translate;
use steward_testkit::json::resolves;
use steward_testkit::{CASE_LIMIT, config, json_mutated, mutated, seeds, within};

/// Pieces of JSON to insert into the text.
const PIECES: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "\"",
    "\"id\": \"x\"",
    "null",
    "1e999",
    "-",
    "0",
    "\\u0000",
    "\\",
    " ",
    "\n",
];

/// Strings to put into a document: what the domain reserves, what is not a symbol, what
/// the tokenizer treats specially, a long name.
const STRINGS: &[&str] = &[
    "",
    " ",
    "none",
    "thing",
    "gripper",
    "room",
    "true",
    "Kitchen",
    "dining table",
    "a b",
    "pepsi1",
    "x_plane1",
    "1abc",
    "é",
    "%",
    "\"",
    "'s",
    "it",
    "me",
    ",",
    "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa",
];

fn seed_texts() -> Vec<String> {
    seeds::texts(&seeds::homes())
}

/// Reads a home, and from what reads, the serve-drink domain; every error is where it
/// says. Returns whether the home was read.
fn check_home(text: String) -> bool {
    let t = text.clone();
    let result = within(CASE_LIMIT, "home and domain", move || {
        Home::parse(&t, "mutated.json").map(|home| {
            let domain = serve_drink(&home, None).map(|d| translate(&d).text().len());
            (home, domain)
        })
    });
    match result {
        Ok((home, Ok(program))) => {
            assert!(program > 0);
            assert!(
                !home.rooms.is_empty() || !home.locations.is_empty() || !home.people.is_empty()
            );
            true
        }
        Ok((_, Err(e))) => panic!("a home that reads must make a domain that checks: {e}\n{text}"),
        Err(DataError::Syntax {
            line,
            column,
            message,
            ..
        }) => {
            steward_testkit::assert_in_text(&text, line, column, &message);
            false
        }
        Err(DataError::Invalid { at, message, .. }) => {
            let doc: serde_json::Value = serde_json::from_str(&text).expect("it parsed");
            assert!(
                resolves(&doc, &at),
                "{at} is not in the document: {message}"
            );
            assert!(!message.trim().is_empty());
            false
        }
        Err(e @ DataError::Version { .. }) => {
            assert!(e.to_string().contains("version"), "{e}");
            false
        }
        Err(e) => panic!("a home in memory is not read from a file: {e}"),
    }
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn mutated_home_texts_read_or_say_where(text in mutated(seed_texts(), PIECES)) {
        check_home(text);
    }

    #[test]
    fn mutated_home_documents_read_or_say_where(text in json_mutated(seed_texts(), STRINGS)) {
        check_home(text);
    }
}

/// The seeds themselves are homes.
#[test]
fn every_home_of_the_repository_reads() {
    for seed in seeds::homes() {
        assert!(check_home(seed.text.clone()), "{}", seed.name);
    }
}
