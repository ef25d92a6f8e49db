//! No input breaks the parser: any text gets an interpretation, the same one every
//! time and within a time limit, and a text that is not understood names words that are
//! in it, where they are. Random texts, soups of known words, and the corpus sentences
//! mutated.

use proptest::prelude::*;
use steward_parser::{Context, Interpretation, Parser, Question, Utterance};
use steward_testkit::{CASE_LIMIT, config, mutated, seeds, within};

fn parser() -> &'static Parser {
    static P: std::sync::OnceLock<Parser> = std::sync::OnceLock::new();
    P.get_or_init(|| Parser::default_home().expect("builds"))
}

/// Words the lexicon knows, so that random sentences get deep into the chart.
const WORDS: &[&str] = &[
    "bring", "me", "a", "the", "pepsi", "coke", "to", "bob", "alice", "and", "then", "it", "find",
    "in", "kitchen", "on", "dining", "table", "from", "put", "go", "not", "is", "i", "don't",
    "know", "please", "drink", "drinks", "give", "take", "grasp", "side", "room", "where", "yes",
    "no", "how", "many", "there", "are", ",", "?", "other", "than", "him",
];

/// The contexts a sentence may arrive in.
fn context() -> impl Strategy<Value = Context> {
    prop_oneof![
        Just(Context::new()),
        Just(Context::new().speaker("alice")),
        Just(
            Context::new()
                .speaker("bob")
                .asked(Question::where_is("pepsi1"))
        ),
        Just(Context::new().speaker("alice").asked(Question::Order)),
        Just(Context::new().asked(Question::Name)),
        Just(Context::new().speaker("alice").instance("coke", "coke2")),
    ]
}

/// Pieces of sentences to insert: punctuation, contractions, the words that chain and
/// coordinate, names of the home, and what the tokenizer treats specially.
const PIECES: &[&str] = &[
    " and",
    " then",
    ",",
    ".",
    "?",
    "!",
    "'s",
    "n't",
    "'",
    "-",
    " the",
    " a",
    " it",
    " me",
    " not",
    " bring",
    " coke",
    " dining table",
    " alice",
    " bob",
    " i",
    " don't",
    "\u{2019}",
    " ",
    "  ",
    "\t",
    "\n",
    "É",
    " of",
    " to",
    " on",
    " other than",
];

/// Parses on a thread of its own, within the time limit of a case.
fn bounded_parse(text: &str, ctx: &Context) -> Interpretation {
    let (text, ctx) = (text.to_string(), ctx.clone());
    within(CASE_LIMIT, "parse", move || parser().parse(&text, &ctx))
}

/// What any interpretation must be: of the text given, and, when not understood, about
/// words that are in it at the columns it says.
fn assert_sound(text: &str, i: &Interpretation) {
    assert_eq!(i.text, text);
    assert_eq!(i.kind, i.utterance.kind());
    if let Utterance::Unknown(nu) = &i.utterance {
        let words = steward_parser::token::tokenize(text);
        for w in &nu.words {
            assert!(
                words
                    .words
                    .iter()
                    .any(|t| t.text == w.word && t.column == w.column),
                "{:?} at column {} is not a word of {text:?}",
                w.word,
                w.column
            );
        }
    }
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn any_text_gets_an_interpretation(text in "\\PC{0,80}", ctx in context()) {
        assert_sound(&text, &bounded_parse(&text, &ctx));
    }

    #[test]
    fn mutated_corpus_sentences_get_an_interpretation(
        text in mutated(seeds::sentences(), PIECES),
        ctx in context(),
    ) {
        assert_sound(&text, &bounded_parse(&text, &ctx));
    }

    #[test]
    fn known_words_in_any_order_parse_the_same_twice(words in prop::collection::vec(prop::sample::select(WORDS), 0..14)) {
        let text = words.join(" ");
        let ctx = Context::new().speaker("alice");
        let a = parser().parse(&text, &ctx);
        let b = parser().parse(&text, &ctx);
        prop_assert_eq!(a, b);
    }
}

/// Symbols to learn words for: kinds, a category, a room, a person, none of the home's.
const SYMBOLS: &[&str] = &["pepsi", "coke", "drink", "kitchen1", "alice", "florp", ""];

proptest! {
    #![proptest_config(config(100))]

    /// Any word taught for any symbol is learned or refused with a reason; the parser
    /// then still reads the corpus's sentences, and a word learned is a name.
    #[test]
    fn any_word_is_learned_or_refused_and_the_parser_goes_on(
        word in prop_oneof![
            "\\PC{0,24}",
            mutated(seeds::sentences(), PIECES),
            prop::sample::select(WORDS).prop_map(str::to_string),
        ],
        symbol in prop::sample::select(SYMBOLS),
        text in mutated(seeds::sentences(), PIECES),
    ) {
        let (w, s, t) = (word.clone(), symbol.to_string(), text.clone());
        let (learned, i) = within(CASE_LIMIT, "learn", move || {
            let mut p = parser().clone();
            let learned = p.learn(&w, &s).is_ok();
            (learned, p.parse(&t, &Context::new().speaker("alice")))
        });
        assert_sound(&text, &i);
        if learned {
            let words = steward_parser::token::tokenize(&word).texts().join(" ");
            let mut p = parser().clone();
            p.learn(&word, symbol).expect("learned once, learned again");
            prop_assert!(p.vocabulary().get(symbol).is_some_and(|n| n.names.contains(&words)));
        }
    }
}

/// Answers to "what is a florp?" to mutate: the forms `meaning_in` reads, and others.
const ANSWERS: &[&str] = &[
    "a florp is a pepsi",
    "florps are drinks",
    "it's a kind of coke",
    "no, that is the kitchen",
    "uh, a dining table",
    "bring me a coke",
    "yes",
];

proptest! {
    #![proptest_config(config(100))]

    /// Whatever a person answers to "what is a WORD?", for whatever word, the reading
    /// ends in time, and what it names is a symbol of the home, by a name it has.
    #[test]
    fn any_answer_to_what_is_it_names_a_symbol_of_the_home_or_nothing(
        answer in prop_oneof![
            "\\PC{0,40}",
            mutated(ANSWERS.iter().map(|a| a.to_string()).collect(), PIECES),
            prop::collection::vec(prop::sample::select(WORDS), 0..8).prop_map(|w| w.join(" ")),
        ],
        word in prop_oneof![Just(String::new()), Just("florp".to_string()), "\\PC{0,12}"],
    ) {
        let (a, w) = (answer.clone(), word.clone());
        let meant = within(CASE_LIMIT, "meaning_in", move || parser().meaning_in(&a, &w));
        if let Some(m) = meant {
            let n = parser().vocabulary().get(&m.symbol);
            prop_assert!(
                n.is_some_and(|n| n.names.iter().chain(&n.plurals).any(|x| steward_parser::token::tokenize(x).texts().join(" ") == m.name)),
                "{answer:?} named {m:?}"
            );
        }
    }
}

proptest! {
    #![proptest_config(config(24))]

    /// Long soups of known words, up to past the length limit: the chart's work limit,
    /// not luck, keeps each within its time.
    #[test]
    fn long_soups_of_known_words_end_in_time(words in prop::collection::vec(prop::sample::select(WORDS), 25..45)) {
        let text = words.join(" ");
        let ctx = Context::new().speaker("alice");
        assert_sound(&text, &bounded_parse(&text, &ctx));
    }
}

/// Guards the length limit: a very long text is refused at once, not parsed for ever.
#[test]
fn a_text_past_the_limit_is_refused_with_the_reason() {
    let long = "bring me a coke and ".repeat(20);
    let i = parser().parse(&long, &Context::new());
    let Utterance::Unknown(nu) = &i.utterance else {
        panic!("{:?}", i.utterance);
    };
    assert!(nu.to_string().contains("too many"), "{nu}");
}

/// Guards the chart's cost on the longest sentences allowed: a 40-word chain parses
/// well within a turn-taking gap, even in a debug build.
#[test]
fn the_longest_sentence_allowed_parses_in_time() {
    let text = "go to the kitchen , find the coke , grasp it and bring it to bob then go to the dining room , find the pepsi and bring it to me and then go to the side table";
    let start = std::time::Instant::now();
    let i = parser().parse(text, &Context::new().speaker("alice"));
    let took = start.elapsed();
    assert!(
        matches!(i.utterance, Utterance::Command { .. }),
        "{:?}",
        i.utterance
    );
    assert!(took.as_secs_f64() < 5.0, "took {took:?}");
}

/// Guards the chart's work limit: coordinations of many noun phrases once took 14 s
/// in a release build (every bracketing was an analysis of its own). They merge now,
/// and no sentence may take long, whatever it is.
#[test]
fn the_most_ambiguous_sentences_end_quickly() {
    let texts = [
        "bring me a coke and a pepsi and a water and a coke and a pepsi and a water and a coke and a pepsi and a water and a coke and a pepsi and a water and a coke",
        "coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke , coke",
        "give Alice a coke and Bob a pepsi and Alice a water and Bob a coke and Alice a pepsi and Bob a water and Alice a coke and Bob a pepsi and Alice a water and Bob",
        "on the dining table and on the end table and on the side table and on the cabinet and in the kitchen and in the dining room and on the side board and in the living room",
    ];
    for text in texts {
        let start = std::time::Instant::now();
        let i = parser().parse(text, &Context::new().speaker("alice"));
        let took = start.elapsed();
        assert!(
            took.as_secs_f64() < 10.0,
            "{took:?} for {text}: {:?}",
            i.kind
        );
    }
}
