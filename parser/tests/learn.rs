//! Words the parser does not know: what it asks about them, and words it learns at run
//! time for a kind or a category, used in the next sentence, with the errors of the
//! words it cannot take.

use steward_parser::{Context, LearnError, Parser, Utterance, UtteranceKind};

fn parser() -> Parser {
    Parser::default_home().expect("the built-in parser builds")
}

fn alice() -> Context {
    Context::new().speaker("alice")
}

#[test]
fn an_unknown_word_is_asked_about_with_no_column() {
    let p = parser();
    let ask = |text: &str| match p.parse(text, &alice()).utterance {
        Utterance::Unknown(nu) => (nu.to_string(), nu.question()),
        other => panic!("{text}: {other:?}"),
    };
    let (why, question) = ask("bring me a florp");
    assert_eq!(why, "unknown words: 'florp'");
    assert_eq!(question.as_deref(), Some("what is a florp?"));
    let (_, question) = ask("bring me a peppsi");
    assert_eq!(question.as_deref(), Some("did you mean pepsi?"));
    let Utterance::Unknown(nu) = p.parse("bring me a peppsi", &alice()).utterance else {
        panic!("not unknown");
    };
    assert_eq!(
        nu.words[0].column, 12,
        "the column is kept, for steward parse"
    );
    assert_eq!(nu.words[0].suggestions[0].symbol.as_deref(), Some("pepsi"));
}

#[test]
fn a_word_learned_for_a_kind_is_used_in_the_next_order() {
    let mut p = parser();
    assert_eq!(
        p.parse("bring me a florp", &alice()).kind,
        UtteranceKind::Unknown
    );
    p.learn("florp", "pepsi").expect("florp is a pepsi");
    let i = p.parse("bring me a florp", &alice());
    assert_eq!(
        i.asp,
        [
            "goal(1) :- obtained(O,alice,maxstep), pepsi(O).",
            ":- not goal(1)."
        ]
    );
    // Its plural, and a category.
    p.learn("fizzy pop", "drink")
        .expect("a category learns too");
    let i = p.parse(
        "tell me how many fizzy pops there are on the end table",
        &alice(),
    );
    assert_eq!(
        i.asp[0],
        "goal(1) :- toldcount(alice,drink,endtable1,maxstep)."
    );
    assert_eq!(p.learned().len(), 2);
    assert_eq!(p.learned()[0].word, "florp");
    // Learning it again is nothing new.
    p.learn("Florp", "pepsi").expect("the same name");
    assert_eq!(p.learned().len(), 2);
}

#[test]
fn a_word_that_cannot_be_learned_says_why() {
    let mut p = parser();
    let err = |p: &mut Parser, word: &str, symbol: &str| p.learn(word, symbol).expect_err(word);
    assert!(matches!(
        err(&mut p, "florp", "banana"),
        LearnError::UnknownSymbol { .. }
    ));
    assert!(matches!(
        err(&mut p, "florp", "kitchen1"),
        LearnError::NotAThing { .. }
    ));
    assert!(matches!(
        err(&mut p, "?!", "pepsi"),
        LearnError::NoWords { .. }
    ));
    assert!(matches!(
        err(&mut p, "a b c d e", "pepsi"),
        LearnError::TooLong { .. }
    ));
    for taken in ["the", "coke", "bring", "robot"] {
        let e = err(&mut p, taken, "pepsi");
        assert!(matches!(e, LearnError::Taken { .. }), "{taken}: {e}");
    }
    assert_eq!(
        err(&mut p, "coke", "pepsi").to_string(),
        "'coke' means something already: a name of coke"
    );
    // Nothing was learned, and "the coke" is still a coke.
    assert!(p.learned().is_empty());
    let i = p.parse("bring me the coke", &alice());
    assert_eq!(i.asp[0], "goal(1) :- obtained(O,alice,maxstep), coke(O).");
}

/// What people answer to "what is a florp?", in the forms a person would, names the
/// symbol; an answer of another kind names nothing, so that it is read as itself.
#[test]
fn an_answer_to_what_is_it_names_the_kind_or_category() {
    let p = parser();
    let meant = |answer: &str| p.meaning_in(answer, "florp").map(|m| (m.symbol, m.name));
    let pepsi = Some(("pepsi".to_string(), "pepsi".to_string()));
    for answer in [
        "a florp is a pepsi",
        "florp is pepsi",
        "it is a pepsi",
        "it's a kind of pepsi",
        "that is a pepsi",
        "a pepsi",
        "Pepsi.",
        "uh, a pepsi",
        "no, it is a pepsi",
        "florps are pepsis",
    ] {
        let want = if answer.contains("pepsis") {
            Some(("pepsi".to_string(), "pepsis".to_string()))
        } else {
            pepsi.clone()
        };
        assert_eq!(meant(answer), want, "{answer}");
    }
    assert_eq!(
        meant("a florp is a drink"),
        Some(("drink".to_string(), "drink".to_string()))
    );
    // A room is named too: `learn` says why it cannot take the word.
    assert_eq!(
        meant("it is the kitchen").map(|m| m.0).as_deref(),
        Some("kitchen1")
    );
    for other in [
        "bring me a coke",
        "yes",
        "no",
        "a florp is a banana",
        "on the end table",
    ] {
        assert_eq!(meant(other), None, "{other}");
    }
}
