//! One budget bounds all reasoning (issue 17's "budgets that do not bound"): a home of
//! 299 planes a placement took 9.8 s to ground under a budget of 3 s, because clingo
//! does not interrupt a grounding. A grounding with a budget now runs in a thread of its
//! own and is given up on at the budget: the plan search ends with `Outcome::Timeout`,
//! the closing of a state with `PlanError::OutOfTime`, and reasoning goes on after it.
//! The tests assert the outcome, never the time it took.

use std::time::Duration;
use steward_core::home::Home;
use steward_reasoner::asp::Term;
use steward_reasoner::cautious::{Closer, Progressor};
use steward_reasoner::domain::serve_drink;
use steward_reasoner::focus::focus;
use steward_reasoner::goal::Goal;
use steward_reasoner::homegen::with_planes;
use steward_reasoner::planner::{Deadline, Limits, Outcome, PlanError, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

/// Far less than the seconds the home of many planes takes to ground.
const BUDGET: Duration = Duration::from_millis(300);

/// The paper's goal, planned from the paper's start in `home` within `budget`: the
/// outcome, and whether the planner lost its control to a grounding given up on.
fn plan_in(home: &Home, budget: Duration) -> (Outcome, bool) {
    let d = serve_drink(home, None).unwrap_or_else(|e| panic!("{e}"));
    let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap_or_else(|e| panic!("{e}"));
    let mut state = State::initial(&d);
    state.set(Term::sym("roboloc"), Term::sym(home.robot.start.clone()));
    // Focused on the goal's things, as `steward plan` and the executive plan.
    let f = focus(&d, &goal, &state);
    let program = translate(&f.description);
    let (mut p, g) =
        Planner::for_target(&f.description, &program, goal).unwrap_or_else(|e| panic!("{e}"));
    let limits = Limits {
        budget,
        ..Limits::default()
    };
    let outcome = p
        .plan(g, &f.state, &limits)
        .unwrap_or_else(|e| panic!("{e}"));
    (outcome, p.is_spent())
}

#[test]
fn one_budget_bounds_all_reasoning_grounding_included() {
    let many = with_planes(&Home::paper(), 299);
    let (outcome, spent) = plan_in(&many, BUDGET);
    assert!(
        matches!(outcome, Outcome::Timeout { budget, .. } if budget == BUDGET),
        "{outcome:?}"
    );
    assert!(spent, "the grounding was given up on, with its control");

    // Closing a state (the start-up check) is bounded the same way: its own grounding,
    // once the one given up on above has ended and let go of clingo.
    Deadline::NEVER
        .wait_for_clingo()
        .unwrap_or_else(|e| panic!("{e}"));
    let d = serve_drink(&many, None).unwrap_or_else(|e| panic!("{e}"));
    let closer = Closer::within(&d, &translate(&d), Deadline::after(BUDGET));
    assert!(
        matches!(closer, Err(PlanError::OutOfTime { budget, doing: "grounding" }) if budget == BUDGET),
        "{:?}",
        closer.err()
    );

    // Reasoning goes on: the paper's home plans, its budget covering the wait for the
    // groundings given up on (they end by themselves; the budget is generous so that
    // the wait never decides this test).
    let (outcome, spent) = plan_in(&Home::paper(), Duration::from_secs(600));
    assert!(matches!(outcome, Outcome::Plan(_)), "{outcome:?}");
    assert!(!spent);
}

#[test]
fn a_budget_that_runs_out_waiting_for_clingo_leaves_the_planner_as_it_was() {
    // Whatever holds clingo (here: this test), a plan search that cannot start within
    // its budget ends with a timeout and keeps its control: the next search plans.
    let d = serve_drink(&Home::paper(), None).unwrap_or_else(|e| panic!("{e}"));
    let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap_or_else(|e| panic!("{e}"));
    let mut state = State::initial(&d);
    state.set(Term::sym("roboloc"), Term::sym("alice"));
    let f = focus(&d, &goal, &state);
    let program = translate(&f.description);
    let (mut p, g) =
        Planner::for_target(&f.description, &program, goal).unwrap_or_else(|e| panic!("{e}"));
    let short = Limits {
        budget: Duration::from_millis(50),
        ..Limits::default()
    };
    let held = steward_reasoner::planner::clingo_lock();
    let outcome = p
        .plan(g, &f.state, &short)
        .unwrap_or_else(|e| panic!("{e}"));
    drop(held);
    assert!(
        matches!(outcome, Outcome::Timeout { horizon: 0, .. }),
        "{outcome:?}"
    );
    assert!(!p.is_spent());
    // Generous: the other test's groundings given up on may hold clingo a while.
    let long = Limits {
        budget: Duration::from_secs(600),
        ..Limits::default()
    };
    let outcome = p.plan(g, &f.state, &long).unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(outcome, Outcome::Plan(_)), "{outcome:?}");
}

#[test]
fn a_state_closed_within_a_deadline_is_the_state_closed_without_one() {
    // The check at start closes the starting state with a solve the deadline can
    // interrupt; where it is not interrupted it finds what the plain solve finds.
    let d = serve_drink(&Home::paper(), None).unwrap_or_else(|e| panic!("{e}"));
    let program = translate(&d);
    let mut state = State::initial(&d);
    state.set(Term::sym("roboloc"), Term::sym("alice"));
    let plain = Closer::new(&d, &program)
        .and_then(|mut c| c.close(&state))
        .unwrap_or_else(|e| panic!("{e}"))
        .expect("the paper's start satisfies its laws");
    let deadline = Deadline::after(Duration::from_secs(600));
    let bounded = Closer::within(&d, &program, deadline)
        .and_then(|mut c| c.close_within(&state, deadline))
        .unwrap_or_else(|e| panic!("{e}"))
        .expect("the paper's start satisfies its laws");
    assert_eq!(plain, bounded);
    assert!(plain.values().count() > state.values().count(), "{plain:?}");
}

/// Guards the belief updates under the budget: a closer's update and a progressor's
/// step within a deadline find what they find without one, and one whose time is up
/// says so (or, done first, finds the same) and leaves its closer or progressor usable.
#[test]
fn updates_and_steps_within_a_deadline_find_the_same_and_stay_usable_when_it_passes() {
    let d = serve_drink(&Home::paper(), None).unwrap_or_else(|e| panic!("{e}"));
    let program = translate(&d);
    let mut state = State::initial(&d);
    state.set(Term::sym("roboloc"), Term::sym("alice"));
    let mut told = State::new();
    told.set(
        Term::app(
            "believeobjloc",
            vec![Term::sym("pepsi1"), Term::sym("endtable1")],
        ),
        Term::sym("true"),
    );
    let mut closer = Closer::new(&d, &program).unwrap_or_else(|e| panic!("{e}"));
    let plain = closer
        .update(&state, &told)
        .unwrap_or_else(|e| panic!("{e}"));
    let long = Deadline::after(Duration::from_secs(600));
    assert_eq!(closer.update_within(&state, &told, long).unwrap(), plain);
    match closer.update_within(&state, &told, Deadline::after(Duration::ZERO)) {
        Ok(s) => assert_eq!(s, plain),
        Err(e) => assert!(matches!(e, PlanError::OutOfTime { .. }), "{e}"),
    }
    assert!(!closer.is_spent());
    assert_eq!(closer.update(&state, &told).unwrap(), plain);

    let mut progressor = Progressor::new(&program).unwrap_or_else(|e| panic!("{e}"));
    let plain = progressor
        .after(&state, None)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(plain.is_some());
    assert_eq!(progressor.after_within(&state, None, long).unwrap(), plain);
    match progressor.after_within(&state, None, Deadline::after(Duration::ZERO)) {
        Ok(s) => assert_eq!(s, plain),
        Err(e) => assert!(matches!(e, PlanError::OutOfTime { .. }), "{e}"),
    }
    assert!(!progressor.is_spent());
    assert_eq!(progressor.after(&state, None).unwrap(), plain);
}
