//! A sentence, in any context the conversation gives: the parser, built once over the
//! paper's home, reads it, and what it does not understand names words of it.

#![no_main]

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;
use steward_parser::{Context, Parser, Question, Utterance};

fn parser() -> &'static Parser {
    static P: OnceLock<Parser> = OnceLock::new();
    P.get_or_init(|| Parser::default_home().expect("the paper's home"))
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, text)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    let ctx = match which % 5 {
        0 => Context::new(),
        1 => Context::new().speaker("alice"),
        2 => Context::new()
            .speaker("bob")
            .asked(Question::where_is("pepsi1")),
        3 => Context::new().speaker("alice").asked(Question::Order),
        _ => Context::new().asked(Question::Name),
    };
    let i = parser().parse(text, &ctx);
    assert_eq!(i.text, text);
    if let Utterance::Unknown(nu) = &i.utterance {
        let words = steward_parser::token::tokenize(text);
        for w in &nu.words {
            assert!(
                words
                    .words
                    .iter()
                    .any(|t| t.text == w.word && t.column == w.column)
            );
        }
    }
});
