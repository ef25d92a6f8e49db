//! An arena file (version 1 or 2): steward-core reads it or says where, and what it
//! reads makes a serve-drink domain that checks and translates; the parser builds its
//! vocabulary and lexicon from it or says what is wrong.

#![no_main]

use libfuzzer_sys::fuzz_target;
use steward_core::DataError;
use steward_core::home::Home;
use steward_parser::{Context, Parser};
use steward_reasoner::domain::serve_drink;
use steward_reasoner::translate::translate;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Home::parse(text, "fuzz.json") {
        Ok(home) => {
            if let Ok(parser) = Parser::from_home(&home) {
                let _ = parser.parse("bring me a coke", &Context::new().speaker("alice"));
            }
            let d = serve_drink(&home, None)
                .unwrap_or_else(|e| panic!("a home that reads must make a domain: {e}"));
            drop(translate(&d).text());
        }
        Err(DataError::Syntax { line, column, .. }) => {
            let lines: Vec<&str> = text.split('\n').collect();
            assert!(line >= 1 && line <= lines.len());
            assert!(column <= lines[line - 1].chars().count() + 1);
        }
        Err(_) => {}
    }
});
