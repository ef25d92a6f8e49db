//! The goal and fact readers and the check part, on a small domain.

use super::*;
use crate::state::State;

fn domain() -> Description {
    crate::bc::parse_str(
        ":- sorts place >> room; thing >> drink; drink >> pepsi; person.\n\
         :- objects kitchen1 :: room; pepsi1 :: pepsi; alice :: person.\n\
         :- constants obtained(thing, person) :: inertialFluent; roboloc :: inertialFluent(place).\n",
        "d.bc",
    )
    .unwrap()
}

#[test]
fn the_papers_goal_reads() {
    let d = domain();
    let g = Goal::parse(
        "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).",
        &d,
    )
    .unwrap();
    let text = crate::translate::render_blocks(&g.check_part(&d, ""));
    assert!(
        text.contains("goal(1,t) :- h(obtained(O,alice),true,t), pepsi(O)."),
        "{text}"
    );
    assert!(text.contains(":- query(t), not goal(1,t)."), "{text}");
}

#[test]
fn the_shorthand_reads() {
    let d = domain();
    let g = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
    assert_eq!(g.rules.len(), 2);
    let g = Goal::parse("roboloc = kitchen1", &d).unwrap();
    let text = crate::translate::render_blocks(&g.check_part(&d, ""));
    assert!(text.contains("h(roboloc,kitchen1,t)"), "{text}");
}

#[test]
fn a_misspelt_fluent_gets_a_suggestion() {
    let d = domain();
    let e = Goal::parse("obtaned(O,alice), pepsi(O)", &d).unwrap_err();
    assert_eq!(
        e.message,
        "unknown fluent or sort obtaned; did you mean obtained?"
    );
    assert_eq!((e.line, e.column), (1, 1));
}

#[test]
fn an_unbound_variable_is_refused() {
    let d = domain();
    let e = Goal::parse(
        "goal(1) :- not obtained(O,alice,maxstep).\n:- not goal(1).",
        &d,
    )
    .unwrap_err();
    assert!(e.message.contains("variable O"), "{e}");
}

#[test]
fn a_weak_constraint_reads_as_a_preference() {
    let d = domain();
    let g = Goal::parse(
        "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).\n:~ obtained(O,P,T), P != alice. [1@2]",
        &d,
    )
    .unwrap();
    let text = crate::translate::render_blocks(&g.check_part(&d, ""));
    assert!(
        text.contains(":~ query(t), h(obtained(O,P),true,T), P!=alice, T<=t. [1@2,O,P,T]"),
        "{text}"
    );
}

#[test]
fn facts_read_positive_and_negative() {
    let d = domain();
    let f = parse_facts(
        "obtained(pepsi1,alice). -obtained(pepsi1,alice). roboloc(kitchen1).",
        &d,
    )
    .unwrap();
    assert_eq!(f.len(), 3);
    assert!(f[0].holds && !f[1].holds);
    assert_eq!(f[2].value, Term::sym("kitchen1"));
}

/// A chain's part that holds now is done: dropped, its variables bound in the rest; a
/// part its comparisons put after another waits for it; the end's part stays.
#[test]
fn a_goal_progresses_past_the_parts_that_hold_now() {
    let d = crate::bc::parse_str(
        ":- sorts place >> room; person.\n\
         :- objects kitchen1, office1 :: room; alice, bob :: person.\n\
         :- constants roboloc :: inertialFluent(place); met(person) :: inertialFluent; \
            greeted(person) :: inertialFluent.\n",
        "d.bc",
    )
    .unwrap();
    let g = Goal::parse(
        "goal(1) :- roboloc(kitchen1,T1), met(P,T1), person(P), greeted(P,T2), T1 < T2, \
         roboloc(office1,maxstep).\n:- not goal(1).",
        &d,
    )
    .unwrap();
    let term = |s: &str| crate::asp::Term::sym(s);
    let mut now = State::new();
    now.set(term("roboloc"), term("kitchen1"));
    now.set(
        crate::asp::Term::app("met", vec![term("bob")]),
        term("true"),
    );
    now.set(
        crate::asp::Term::app("met", vec![term("alice")]),
        term("false"),
    );
    let next = g
        .progress(&d, &now, &State::new())
        .expect("the first part holds");
    let body = &next.rules[0].body;
    let fluents: Vec<String> = body
        .iter()
        .filter_map(|l| match l {
            GoalLit::Fluent { holds, step, .. } => Some(format!("{:?}{:?}", holds.args, step)),
            _ => None,
        })
        .collect();
    // roboloc and met at T1 are gone; greeted is of bob now, at T2; the end stays.
    assert_eq!(fluents.len(), 2, "{fluents:?}");
    assert!(
        fluents[0].contains("bob") && fluents[0].contains("T2"),
        "{fluents:?}"
    );
    assert!(
        !body.iter().any(|l| matches!(l, GoalLit::Compare(..))),
        "{body:?}"
    );
    // Nothing else holds: no further progress.
    assert!(next.progress(&d, &now, &State::new()).is_none());
    // A part whose comparison puts it after another waits: greeted(bob) alone is not it.
    let mut greeted = State::new();
    greeted.set(
        crate::asp::Term::app("greeted", vec![term("bob")]),
        term("true"),
    );
    assert!(g.progress(&d, &greeted, &State::new()).is_none());
}
