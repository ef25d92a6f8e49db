//! No data file breaks the parser: a lexicon file mutated (the others as they are) and a
//! home mutated, as text or as a document, build a parser or are refused with an error
//! at a file and line; and a parser built from them reads the corpus sentences without
//! a panic, each within a time limit, whatever meanings the mutations made.

use proptest::prelude::*;
use proptest::sample::Index;
use steward_core::DataError;
use steward_core::home::Home;
use steward_parser::lexicon::FILES;
use steward_parser::{Context, LexiconError, Parser, Question, Utterance, Vocabulary};
use steward_testkit::json::resolves;
use steward_testkit::{CASE_LIMIT, config, json_mutated, mutated, seeds, within};

/// Pieces of the lexicon format to insert.
const LEX_PIECES: &[&str] = &[
    "|",
    ":=",
    ":",
    "@",
    "#",
    "(",
    ")",
    "/",
    "\\",
    "[",
    "]",
    "<kind>",
    "<person>",
    "<nothing>",
    "NP",
    "S[imp]",
    "N[sg]",
    "PP[to]",
    "\\x.",
    "x",
    "bring(",
    "not(",
    "and(",
    "me",
    "it",
    "$",
    "4294967296",
    "don't",
    "'s",
    " ",
    "\n",
];

/// Strings to put into a home: the logical form's own words, what is not a symbol,
/// phrases the tokenizer splits.
const STRINGS: &[&str] = &[
    "",
    " ",
    "me",
    "it",
    "person",
    "and",
    "not",
    "the",
    "Kitchen",
    "dining table",
    "bob's",
    "don't",
    "a, b",
    "1abc",
    "é",
    "coke",
    "alice",
    "x y z w v u t s r q p o n m",
];

/// Sentences to read with a parser: some of the corpus.
fn sentences() -> Vec<String> {
    seeds::sentences()
}

fn contexts() -> [Context; 3] {
    [
        Context::new().speaker("alice"),
        Context::new()
            .speaker("bob")
            .asked(Question::where_is("pepsi1")),
        Context::new().asked(Question::Name),
    ]
}

/// Reads three sentences with a parser, each within the time limit: what is not
/// understood names words of the sentence.
fn read_with(parser: Parser, picks: &[Index]) {
    let all = sentences();
    let chosen: Vec<String> = picks
        .iter()
        .map(|i| all[i.index(all.len())].clone())
        .collect();
    let parser = std::sync::Arc::new(parser);
    for (k, text) in chosen.into_iter().enumerate() {
        let (p, t) = (std::sync::Arc::clone(&parser), text.clone());
        let ctx = contexts()[k % 3].clone();
        let i = within(CASE_LIMIT, "parse", move || p.parse(&t, &ctx));
        assert_eq!(i.text, text);
        if let Utterance::Unknown(nu) = &i.utterance {
            let words = steward_parser::token::tokenize(&text);
            for w in &nu.words {
                assert!(
                    words.words.iter().any(|t| t.text == w.word),
                    "{:?} is not a word of {text:?}",
                    w.word
                );
            }
        }
    }
}

/// A line that must be in `text`.
fn assert_line_in(line: usize, text: &str, e: &LexiconError) {
    let lines = text.split('\n').count();
    assert!(line >= 1 && line <= lines, "line {line} of {lines}: {e}");
}

fn check_lexicon(which: usize, text: String, picks: Vec<Index>) {
    let name = FILES[which].0;
    let files: Vec<(String, String)> = FILES
        .iter()
        .enumerate()
        .map(|(k, (n, t))| {
            (
                n.to_string(),
                if k == which {
                    text.clone()
                } else {
                    t.to_string()
                },
            )
        })
        .collect();
    let built = within(CASE_LIMIT, "build a parser", move || {
        let refs: Vec<(&str, &str)> = files
            .iter()
            .map(|(n, t)| (n.as_str(), t.as_str()))
            .collect();
        Parser::with_lexicon(Vocabulary::default_home().expect("the paper's home"), &refs)
    });
    match built {
        Ok(parser) => read_with(parser, &picks),
        Err(e) => {
            match &e {
                LexiconError::Syntax { file, errors } => {
                    assert_eq!(file, name, "{e}");
                    assert!(!errors.0.is_empty());
                    for err in &errors.0 {
                        assert_line_in(err.line, &text, &e);
                        assert!(err.column >= 1, "{e}");
                    }
                }
                LexiconError::UnknownClass { file, line, .. }
                | LexiconError::Untokenizable { file, line, .. } => {
                    assert_eq!(file, name, "{e}");
                    assert_line_in(*line, &text, &e);
                }
                other => panic!("the home did not change, yet: {other}"),
            }
            assert!(e.to_string().starts_with(name), "{e}");
        }
    }
}

/// A home read (by `steward-core`, as every process reads it) builds a parser, or the
/// error says where: a line and column of the text, or a path into the document.
fn check_home(text: String, picks: Vec<Index>) {
    let t = text.clone();
    let built = within(CASE_LIMIT, "build a parser", move || {
        Home::parse(&t, "mutated.json").map(|home| Parser::from_home(&home))
    });
    match built {
        Ok(Ok(parser)) => read_with(parser, &picks),
        // The home's names as the lexicon reads them: each error names what is wrong.
        Ok(Err(e)) => {
            assert!(matches!(e, LexiconError::Vocabulary(_)), "{e}");
            assert!(!e.to_string().trim().is_empty());
        }
        Err(DataError::Syntax {
            line,
            column,
            message,
            ..
        }) => {
            steward_testkit::assert_in_text(&text, line, column, &message);
        }
        Err(DataError::Invalid { at, message, .. }) => {
            let doc: serde_json::Value = serde_json::from_str(&text).expect("it parsed");
            assert!(
                resolves(&doc, &at),
                "{at} is not in the document: {message}"
            );
        }
        Err(e) => assert!(e.to_string().contains("version"), "{e}"),
    }
}

fn picks() -> impl Strategy<Value = Vec<Index>> {
    prop::collection::vec(any::<Index>(), 3)
}

proptest! {
    #![proptest_config(config(32))]

    #[test]
    fn a_mutated_lexicon_file_builds_a_parser_or_says_where(
        (which, text) in (0..FILES.len()).prop_flat_map(|k| (Just(k), mutated(vec![FILES[k].1.to_string()], LEX_PIECES))),
        picks in picks(),
    ) {
        check_lexicon(which, text, picks);
    }

    #[test]
    fn a_mutated_home_builds_a_parser_or_says_what_is_wrong(
        text in mutated(seeds::texts(&seeds::homes()), &["{", "}", "[", "]", ",", "\"", ":"]),
        picks in picks(),
    ) {
        check_home(text, picks);
    }

    #[test]
    fn a_mutated_home_document_builds_a_parser_or_says_what_is_wrong(
        text in json_mutated(seeds::texts(&seeds::homes()), STRINGS),
        picks in picks(),
    ) {
        check_home(text, picks);
    }
}
