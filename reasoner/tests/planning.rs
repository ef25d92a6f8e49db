//! Planning end to end on a real clingo: known shortest lengths, the outcomes that are
//! not plans, replanning on the same grounding, and the serve-drink plan's shape.

use std::path::Path;
use std::time::Duration;
use steward_core::home::Home;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::cautious::Closer;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::goal::Goal;
use steward_reasoner::planner::{Limits, Outcome, Plan, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn load(name: &str) -> Description {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    bc::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn solve_query(d: &Description, label: &str) -> Outcome {
    let q = d.query(label).unwrap();
    let limits = Limits {
        min_steps: q.min_step,
        max_steps: q.max_step.unwrap_or(20),
        ..Limits::default()
    };
    let (mut p, g) = Planner::for_target(d, &translate(d), q.clone()).unwrap();
    p.plan(g, &State::initial(d), &limits).unwrap()
}

fn plan(outcome: Outcome) -> Plan {
    match outcome {
        Outcome::Plan(p) => p,
        other => panic!("expected a plan, got: {}", other.sentence()),
    }
}

fn names(p: &Plan) -> Vec<String> {
    p.steps().map(|(_, a)| a.to_string()).collect()
}

#[test]
fn the_sussman_anomaly_takes_three_moves() {
    let p = plan(solve_query(&load("blocks.bc"), "sussman"));
    assert_eq!(names(&p), ["move(c,table)", "move(b,c)", "move(a,b)"]);
    // The states before and after each action are complete and follow the moves.
    assert_eq!(p.states.len(), 4);
    assert_eq!(
        p.states[1].get(&Term::app("on", vec![Term::sym("c")])),
        Some(&Term::sym("table"))
    );
    assert_eq!(
        p.states[3].get(&Term::app("on", vec![Term::sym("a")])),
        Some(&Term::sym("b"))
    );
}

#[test]
fn reversing_a_tower_of_four_takes_four_moves() {
    let p = plan(solve_query(&load("blocks.bc"), "reverse"));
    assert_eq!(p.len(), 4);
    assert_eq!(names(&p)[0], "move(d,table)");
}

#[test]
fn defaults_and_statically_determined_fluents() {
    let d = load("lamp.bc");
    // The lamp lights once the switch is up and the power is on; nobody said whether
    // it was, so the shortest plan assumes the world in which it is.
    let p = plan(solve_query(&d, "light"));
    assert_eq!(names(&p), ["flip(hall)"]);
    assert!(
        p.assumed
            .contains(&(Term::sym("powered"), Term::sym("true"))),
        "{:?}",
        p.assumed
    );
    // `lit` is false by default: turning the switch down is enough to make it dark.
    let p = plan(solve_query(&d, "dark"));
    assert_eq!(names(&p), ["flip(hall)"]);
    assert_eq!(
        p.states[1].get(&Term::app("lit", vec![Term::sym("hall")])),
        Some(&Term::sym("false"))
    );
}

#[test]
fn no_plan_within_the_horizon_is_its_own_outcome() {
    let d = load("blocks.bc");
    let q = d.query("reverse").unwrap();
    let (mut p, g) = Planner::for_target(&d, &translate(&d), q.clone()).unwrap();
    let out = p
        .plan(
            g,
            &State::initial(&d),
            &Limits {
                max_steps: 3,
                ..Limits::default()
            },
        )
        .unwrap();
    assert!(
        matches!(out, Outcome::NoPlan { max_steps: 3, .. }),
        "{}",
        out.sentence()
    );
    assert_eq!(out.sentence(), "There is no plan within 3 steps.");
}

#[test]
fn a_state_the_laws_forbid_is_inconsistent() {
    let d = load("blocks.bc");
    let q = d.query("sussman").unwrap();
    let (mut p, g) = Planner::for_target(&d, &translate(&d), q.clone()).unwrap();
    let mut s = State::new();
    // Two blocks on one: the static laws rule it out at step 0.
    s.set(Term::app("on", vec![Term::sym("a")]), Term::sym("c"));
    s.set(Term::app("on", vec![Term::sym("b")]), Term::sym("c"));
    let out = p.plan(g, &s, &Limits::default()).unwrap();
    assert!(
        matches!(out, Outcome::Inconsistent { .. }),
        "{}",
        out.sentence()
    );
}

#[test]
fn an_exhausted_budget_is_a_timeout() {
    let d = load("blocks.bc");
    let q = d.query("reverse").unwrap();
    let (mut p, g) = Planner::for_target(&d, &translate(&d), q.clone()).unwrap();
    let out = p
        .plan(
            g,
            &State::initial(&d),
            &Limits {
                budget: Duration::ZERO,
                ..Limits::default()
            },
        )
        .unwrap();
    assert!(matches!(out, Outcome::Timeout { .. }), "{}", out.sentence());
    assert!(
        out.sentence().starts_with("Planning timed out"),
        "{}",
        out.sentence()
    );
}

#[test]
fn a_state_naming_an_unknown_fluent_is_an_error() {
    let d = load("blocks.bc");
    let q = d.query("sussman").unwrap();
    let (mut p, g) = Planner::for_target(&d, &translate(&d), q.clone()).unwrap();
    let mut s = State::new();
    s.set(Term::app("colour", vec![Term::sym("a")]), Term::sym("red"));
    let e = p.plan(g, &s, &Limits::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the state says colour(a)=red, which the domain does not have"
    );
}

fn serve(home: &Home) -> (Description, Planner) {
    let d = serve_drink(home, None).unwrap();
    let p = Planner::new(&d, &translate(&d)).unwrap();
    (d, p)
}

fn initial(d: &Description, home: &Home) -> State {
    let mut s = State::initial(d);
    s.set(Term::sym("roboloc"), Term::sym(home.robot.start.clone()));
    s
}

#[test]
fn serving_a_pepsi_asks_first_and_hands_over_last() {
    let home = Home::paper();
    let (d, mut p) = serve(&home);
    let goal = Goal::parse(
        "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).",
        &d,
    )
    .unwrap();
    let g = p.add(goal.clone()).unwrap();
    let plan = plan(p.plan(g, &initial(&d, &home), &Limits::default()).unwrap());
    let steps = names(&plan);
    assert!(
        (9..=12).contains(&plan.len()),
        "the paper serves a person in 9 to 12 actions: {steps:?}"
    );
    assert_eq!(steps[0], "askobjloc(pepsi1,alice)");
    assert_eq!(steps.last().unwrap(), "handover(pepsi1,alice)");
    // In between: go where the answer says, detect the plane, check the distance,
    // fetch, into the basket, back to Alice.
    let order = [
        "moveto",
        "detplane",
        "setlifterheight",
        "checkdistance",
        "fetch",
        "putinbasket",
        "moveto",
    ];
    let mut at = 1;
    for want in order {
        let found = steps[at..]
            .iter()
            .position(|s| s.starts_with(want))
            .unwrap_or_else(|| panic!("{want} missing in {steps:?}"));
        at += found + 1;
    }
    // The plan assumed where the pepsi is, and the answer will test it.
    let where_ = plan
        .assumed
        .iter()
        .find(|(c, _)| c == &Term::app("objloc", vec![Term::sym("pepsi1")]));
    assert!(where_.is_some(), "{:?}", plan.assumed);
}

#[test]
fn a_replan_from_a_new_state_reuses_the_planner() {
    let home = Home::paper();
    let (d, mut p) = serve(&home);
    let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
    let g = p.add(goal.clone()).unwrap();
    let first = plan(p.plan(g, &initial(&d, &home), &Limits::default()).unwrap());
    let grounded = p.horizon();
    // After the question, Alice says the pepsi is on the end table.
    let mut told = State::new();
    told.set(
        Term::app("asked", vec![Term::sym("pepsi1"), Term::sym("alice")]),
        Term::sym("true"),
    );
    told.set(
        Term::app(
            "believeobjloc",
            vec![Term::sym("pepsi1"), Term::sym("endtable1")],
        ),
        Term::sym("true"),
    );
    let mut closer = Closer::new(&d, &translate(&d)).unwrap();
    let s = closer
        .update(&initial(&d, &home), &told)
        .unwrap()
        .expect("consistent");
    let second = plan(p.plan(g, &s, &Limits::default()).unwrap());
    assert_eq!(names(&second)[0], "moveto(endtable1)");
    assert_eq!(second.len(), first.len() - 1);
    assert_eq!(p.horizon(), grounded, "the replan needed no new grounding");
}

#[test]
fn goals_share_one_planner() {
    let home = Home::paper();
    let (d, mut p) = serve(&home);
    let s = initial(&d, &home);
    let g1 = Goal::parse("roboloc = kitchen1", &d).unwrap();
    let g1 = p.add(g1.clone()).unwrap();
    assert_eq!(
        names(&plan(p.plan(g1, &s, &Limits::default()).unwrap())),
        ["moveto(kitchen1)"]
    );
    p.retire(g1).unwrap();
    let g2 = Goal::parse(
        "goal(1) :- found(O,maxstep), water(O).\n:- not goal(1).",
        &d,
    )
    .unwrap();
    let g2 = p.add(g2.clone()).unwrap();
    let found = plan(p.plan(g2, &s, &Limits::default()).unwrap());
    assert_eq!(names(&found).last().unwrap(), "checkdistance(water1)");
}

#[test]
fn another_home_plans_with_the_same_laws() {
    let text = steward_core::home::DEFAULT_HOME
        .replace("\"alice\"", "\"carol\"")
        .replace("\"Alice\"", "\"Carol\"");
    let home = Home::parse(&text, "carol.json").unwrap();
    let (d, mut p) = serve(&home);
    let goal = Goal::parse("obtained(O,carol), coke(O)", &d).unwrap();
    let g = p.add(goal.clone()).unwrap();
    let plan = plan(p.plan(g, &initial(&d, &home), &Limits::default()).unwrap());
    assert_eq!(names(&plan).last().unwrap(), "handover(coke1,carol)");
}
