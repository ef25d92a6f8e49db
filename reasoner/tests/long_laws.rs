//! Laws of very many conjuncts are checked and their states closed in time linear in
//! their length. A law of 100,000 conjuncts compiled, but the start-up consistency
//! check (the checker's cases, then clingo's grounding of the closing program) did not
//! end in a minute: the cases of a conjunction were joined by copying every literal
//! read so far at each conjunct, and the grounder orders a rule's body in time
//! quadratic in its length. These tests simply run such laws; the figures are in the
//! commit that made them linear.

use steward_core::home::Home;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::{self, BcError, Description};
use steward_reasoner::cautious::Closer;
use steward_reasoner::domain::{SERVE_DRINK, SERVE_DRINK_NAME, home_bc};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

const CONJUNCTS: usize = 100_000;

/// The serve-drink laws with the paper's home and one law more.
fn read_with(law: &str) -> Result<Description, BcError> {
    let home = home_bc(&Home::paper());
    bc::parse_sources(&[
        (SERVE_DRINK_NAME, SERVE_DRINK),
        ("<home declarations>", &home),
        ("long.bc", law),
    ])
}

fn with_law(law: &str) -> Description {
    read_with(law).unwrap_or_else(|e| panic!("{e}"))
}

/// The state closed under the static laws, as the check at start closes it.
fn closed(d: &Description, state: &State) -> Option<State> {
    Closer::new(d, &translate(d))
        .and_then(|mut c| c.close(state))
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_law_of_100000_conjuncts_passes_the_start_up_check() {
    let conjuncts = vec!["lifted & gripperempty"; CONJUNCTS / 2].join(" & ");
    let d = with_law(&format!("impossible {conjuncts}."));
    let law = d.laws.last().expect("the law was read");
    // One conjunct written many times is the same conjunct.
    assert_eq!(law.body.len(), 2, "{:?}", law.body);
    let start = State::initial(&d);
    assert!(
        closed(&d, &start).is_some(),
        "the paper's start is consistent"
    );
    // The law still means what it says: lifted with an empty gripper is impossible.
    let mut both = start.clone();
    both.set(Term::sym("lifted"), Term::sym("true"));
    both.set(Term::sym("gripperempty"), Term::sym("true"));
    assert_eq!(closed(&d, &both), None);
}

#[test]
fn a_conjunction_of_many_disjunctions_is_refused_where_it_is_written() {
    // A conjunction of disjunctions multiplies cases: it is refused at the formula
    // (past the most cases a formula may have), not expanded.
    let conjuncts = vec!["(lifted ++ gripperempty)"; 1000].join(" & ");
    let e = read_with(&format!("false after {conjuncts}.")).expect_err("too many cases");
    assert!(e.to_string().starts_with("long.bc:1:"), "{e}");
    assert!(e.to_string().contains("cases"), "{e}");
}
