//! The public API as the executive uses it: a parser for a home, a context, and the
//! typed utterance behind the printed ASP.

use steward_parser::{
    Arg, Belief, Condition, Context, Parser, PlaceSort, Query, Question, Referent, Step,
    Unsupported, Utterance, UtteranceKind,
};

fn parser() -> Parser {
    Parser::default_home().expect("the built-in parser builds")
}

#[test]
fn a_command_carries_its_typed_goal() {
    let i = parser().parse(
        "find a coke in the kitchen then grasp it and bring it to Bob",
        &Context::new(),
    );
    let Utterance::Command { goal, speaker } = &i.utterance else {
        panic!("{:?}", i.utterance);
    };
    assert_eq!(goal.id, 1);
    assert_eq!(*speaker, None);
    let steps: Vec<&Step> = goal.parts.iter().map(|p| &p.step).collect();
    assert_eq!(steps, [&Step::Var(1), &Step::Var(2), &Step::Max]);
    let o = Arg::Var("O".into());
    assert_eq!(
        goal.parts[0].conditions,
        [
            Condition::Found { thing: o.clone() },
            Condition::BelievedAt {
                thing: o.clone(),
                place: Arg::Sym("kitchen1".into()),
            }
        ]
    );
    assert_eq!(
        goal.parts[2].conditions,
        [Condition::Obtained {
            thing: o,
            person: Arg::Sym("bob".into()),
        }]
    );
    assert_eq!(goal.sorts[0].sort, "coke");
    assert_eq!(i.asp, goal.asp());
}

#[test]
fn an_answer_carries_its_beliefs_and_their_precision() {
    let p = parser();
    let ctx = Context::new()
        .speaker("alice")
        .asked(Question::where_is("pepsi1"));
    let precise = p.parse("on the dining table", &ctx);
    let vague = p.parse("in the dining room", &ctx);
    let none = p.parse("I have no clue", &ctx);
    let facts = |u: &Utterance| match u {
        Utterance::Answer { facts } => facts.clone(),
        other => panic!("{other:?}"),
    };
    assert_eq!(facts(&precise.utterance)[0].precise(), Some(true));
    assert_eq!(facts(&vague.utterance)[0].precise(), Some(false));
    assert_eq!(
        facts(&none.utterance),
        [Belief::NeedSearch {
            object: "pepsi1".into()
        }]
    );
    let Belief::At { place, .. } = &facts(&vague.utterance)[0] else {
        panic!("not a location");
    };
    assert_eq!(place.sort, PlaceSort::Room);
}

#[test]
fn the_other_kinds_say_what_they_are() {
    let p = parser();
    let ctx = Context::new();
    let kind = |t: &str| p.parse(t, &ctx).kind;
    assert_eq!(kind("I am Alice"), UtteranceKind::Identity);
    assert_eq!(kind("yes"), UtteranceKind::Affirm);
    assert_eq!(kind("nope"), UtteranceKind::Deny);
    assert_eq!(kind("where is the pepsi?"), UtteranceKind::Question);
    assert_eq!(kind("follow Bob"), UtteranceKind::Command);
    assert_eq!(kind("tell Bob a joke"), UtteranceKind::Unsupported);
    assert_eq!(kind("bring me a banana"), UtteranceKind::Unknown);
    assert_eq!(
        p.parse("where is the pepsi", &ctx).utterance,
        Utterance::Question(Query::WhereIs {
            what: Referent::Kind("pepsi".into())
        })
    );
    assert_eq!(
        p.parse("hello", &ctx).utterance,
        Utterance::Unsupported(Unsupported::Greeting)
    );
    let unknown = p.parse("bring me a banana", &ctx);
    assert_eq!(unknown.unknown_words, ["banana"]);
    assert!(unknown.logical_form.is_none());
}

#[test]
fn derivations_name_their_rules_and_entries() {
    let d = parser().derivations("bring me a pepsi");
    let (analysis, lines) = &d[0];
    assert_eq!(analysis.category.to_string(), "S[imp]");
    assert_eq!(lines[0], "S[imp] : bring(a(pepsi), me)  >");
    assert!(
        lines
            .iter()
            .any(|l| l.contains(r#"(S[imp]/NP)/NP : \r x. bring(x, r)  "bring"  verbs.lex:"#)),
        "{lines:#?}"
    );
    assert!(lines.iter().any(|l| l.ends_with("(pepsi)")), "{lines:#?}");
}

/// The speaker's symbol is used verbatim in ASP: one that is not a symbol is as good
/// as none.
#[test]
fn a_speaker_that_is_not_a_symbol_is_no_speaker() {
    let i = parser().parse("bring me a coke", &Context::new().speaker("Dr. Who"));
    assert_eq!(i.utterance, Utterance::Unsupported(Unsupported::NoSpeaker));
}

#[test]
fn a_command_can_say_who_is_speaking() {
    let i = parser().parse(
        "I am Bob, bring me a coke",
        &Context::new().speaker("alice"),
    );
    let Utterance::Command { speaker, .. } = &i.utterance else {
        panic!("{:?}", i.utterance);
    };
    assert_eq!(speaker.as_deref(), Some("bob"));
    assert_eq!(i.asp[0], "goal(1) :- obtained(O,bob,maxstep), coke(O).");
}

/// Stopping is an utterance of its own, whatever the words, and with or without a
/// question pending: "never mind" while the robot waits for where the coke is must not
/// be read as an answer.
#[test]
fn the_ways_of_saying_stop_are_one_kind() {
    let p = parser();
    let asked = Context::new()
        .speaker("alice")
        .asked(Question::where_is("coke1"));
    for text in [
        "stop",
        "cancel",
        "never mind",
        "forget it",
        "cancel the order",
        "not that one",
        "please stop",
        "stop following me",
        "robot, stop",
    ] {
        for ctx in [&Context::new(), &asked] {
            let i = p.parse(text, ctx);
            assert_eq!(i.kind, UtteranceKind::Stop, "{text}: {i:?}");
            assert_eq!(i.utterance, Utterance::Stop, "{text}");
        }
    }
    assert_eq!(
        p.parse("not that", &Context::new()).kind,
        UtteranceKind::Deny
    );
}
