//! A lexicon file: the text form reads it or says where, and put in the place of one of
//! the built-in files (the first byte chooses which) it builds a parser that reads a
//! few sentences, or is refused at a line of it.

#![no_main]

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;
use steward_parser::lexicon::FILES;
use steward_parser::{Context, Parser, Vocabulary};

const SENTENCES: &[&str] = &[
    "bring me a coke",
    "go to the kitchen and find the pepsi",
    "on the end table",
    "I am Alice",
    "where is the water?",
];

fn vocabulary() -> &'static Vocabulary {
    static V: OnceLock<Vocabulary> = OnceLock::new();
    V.get_or_init(|| Vocabulary::default_home().expect("the paper's home"))
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, text)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    if let Err(errors) = steward_grammar::parse_lexicon(text) {
        let lines = text.split('\n').count();
        assert!(errors.0.iter().all(|e| e.line >= 1 && e.line <= lines));
        return;
    }
    let which = usize::from(which) % FILES.len();
    let files: Vec<(&str, &str)> = FILES
        .iter()
        .enumerate()
        .map(|(k, (n, t))| (*n, if k == which { text } else { *t }))
        .collect();
    if let Ok(parser) = Parser::with_lexicon(vocabulary().clone(), &files) {
        let ctx = Context::new().speaker("alice");
        for s in SENTENCES {
            let _ = parser.parse(s, &ctx);
        }
    }
});
