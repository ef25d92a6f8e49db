//! Temporal projection and cautious consequences, on cases worked out by hand.

use std::path::Path;
use steward_core::home::Home;
use steward_core::robot::ActionCall;
use steward_reasoner::asp::ClingoTerm;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::cautious::Closer;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::goal::Goal;
use steward_reasoner::planner::{Limits, Outcome, Planner, Projection};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn load(name: &str) -> Description {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    bc::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn t(s: &str) -> Term {
    let _lock = steward_reasoner::planner::clingo_lock();
    let sym = clingo::parse_term(s).unwrap();
    Term::from_symbol(sym).unwrap()
}

fn state(pairs: &[(&str, &str)]) -> State {
    let mut s = State::new();
    for (c, v) in pairs {
        s.set(t(c), t(v));
    }
    s
}

fn actions(list: &[&str]) -> Vec<Vec<ActionCall>> {
    list.iter()
        .map(|a| {
            let term = t(a);
            let args = term
                .args()
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>();
            vec![ActionCall::new(term.name().unwrap(), args)]
        })
        .collect()
}

fn project(d: &Description, goal: &str, s: &State, acts: &[&str]) -> Projection {
    let goal = Goal::parse(goal, d).unwrap();
    let (mut p, g) = Planner::for_target(d, &translate(d), goal.clone()).unwrap();
    p.project(g, s, &actions(acts)).unwrap()
}

fn sussman() -> State {
    state(&[
        ("on(c)", "a"),
        ("on(a)", "table"),
        ("on(b)", "table"),
        ("on(d)", "table"),
    ])
}

#[test]
fn the_sussman_plan_projects_to_its_goal_in_every_world() {
    let d = load("blocks.bc");
    let p = project(
        &d,
        "on(a) = b, on(b) = c",
        &sussman(),
        &["move(c,table)", "move(b,c)", "move(a,b)"],
    );
    assert!(
        p.executable && p.goal_in_some_world && p.goal_in_every_world,
        "{p:?}"
    );
    let states = p.states.unwrap();
    assert_eq!(states.len(), 4);
    assert_eq!(states[3].get(&t("on(a)")), Some(&t("b")));
}

#[test]
fn moving_a_covered_block_is_not_executable() {
    let d = load("blocks.bc");
    let p = project(&d, "on(a) = b", &sussman(), &["move(a,b)"]);
    assert!(
        !p.executable && !p.goal_in_some_world && !p.goal_in_every_world,
        "{p:?}"
    );
    assert_eq!(p.states, None);
}

#[test]
fn an_executable_plan_can_miss_the_goal() {
    let d = load("blocks.bc");
    let p = project(
        &d,
        "on(a) = b, on(b) = c",
        &sussman(),
        &["move(c,table)", "move(a,b)"],
    );
    assert!(p.executable, "{p:?}");
    assert!(!p.goal_in_some_world && !p.goal_in_every_world, "{p:?}");
}

#[test]
fn an_unknown_fluent_makes_the_goal_hold_in_some_worlds_only() {
    let d = load("lamp.bc");
    // Nobody knows whether the power is on: flipping the switch lights the lamp in the
    // worlds where it is, and not in the others.
    let s = state(&[("up(hall)", "false"), ("up(study)", "false")]);
    let p = project(&d, "lit(hall)", &s, &["flip(hall)"]);
    assert!(
        p.executable && p.goal_in_some_world && !p.goal_in_every_world,
        "{p:?}"
    );
    // Fixing the power first can only be done where it was off; in every world where it
    // can be done, the lamp is lit after.
    let p = project(&d, "lit(hall)", &s, &["fixpower", "flip(hall)"]);
    assert!(
        p.executable && p.goal_in_some_world && p.goal_in_every_world,
        "{p:?}"
    );
    // Known to be on, fixing it is never executable.
    let mut on = s.clone();
    on.set(t("powered"), t("true"));
    let p = project(&d, "lit(hall)", &on, &["fixpower", "flip(hall)"]);
    assert!(!p.executable, "{p:?}");
}

#[test]
fn the_planners_serve_plan_projects_to_its_goal() {
    let home = Home::paper();
    let d = serve_drink(&home, None).unwrap();
    let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
    let mut s = State::initial(&d);
    s.set(t("roboloc"), t("alice"));
    let (mut p, g) = Planner::for_target(&d, &translate(&d), goal.clone()).unwrap();
    let Outcome::Plan(plan) = p.plan(g, &s, &Limits::default()).unwrap() else {
        panic!("no plan")
    };
    let pr = p.project(g, &s, &plan.actions).unwrap();
    assert!(pr.executable && pr.goal_in_some_world, "{pr:?}");
    // The rest of the plan after its first action, from the state the plan expects
    // then, still reaches the goal: what the background validator checks.
    let rest = p.project(g, &plan.states[1], &plan.actions[1..]).unwrap();
    assert!(rest.goal_in_some_world, "{rest:?}");
    // Without the question, the robot has no reason to look anywhere.
    let blind = p.project(g, &s, &plan.actions[1..]).unwrap();
    assert!(!blind.executable, "{blind:?}");
}

#[test]
fn a_belief_about_furniture_carries_to_its_room() {
    let home = Home::paper();
    let d = serve_drink(&home, None).unwrap();
    let mut closer = Closer::new(&d, &translate(&d)).unwrap();
    let mut s = State::initial(&d);
    s.set(t("roboloc"), t("alice"));
    let told = state(&[("believeobjloc(pepsi1,diningtable1)", "true")]);
    // Closing the state as it is fails: it says the pepsi is not believed in the dining
    // room, and the laws say it must be.
    let mut naive = s.clone();
    naive.set(t("believeobjloc(pepsi1,diningtable1)"), t("true"));
    assert_eq!(closer.close(&naive).unwrap(), None);
    // Updating reopens what the laws derive, then closes.
    let closed = closer.update(&s, &told).unwrap().expect("consistent");
    assert!(closed.is_true(&t("believeobjloc(pepsi1,diningroom1)")));
    assert!(closed.is_true(&t("candidate(pepsi1,diningtable1)")));
    assert!(!closed.is_true(&t("candidate(pepsi1,endtable1)")));
    assert_eq!(
        closed.get(&t("believeobjloc(pepsi1,kitchen1)")),
        Some(&t("false"))
    );
    // What nobody knows stays open.
    assert_eq!(closed.get(&t("objloc(pepsi1)")), None);
}

#[test]
fn cautious_consequences_hold_in_every_answer_set() {
    let d = load("lamp.bc");
    let mut closer = Closer::new(&d, &translate(&d)).unwrap();
    let up = state(&[("up(hall)", "true")]);
    let closed = closer.close(&up).unwrap().unwrap();
    // The power may be on or off: lit(hall) differs between answer sets.
    assert_eq!(closed.get(&t("lit(hall)")), None);
    let closed = closer
        .close(&state(&[("up(hall)", "true"), ("powered", "true")]))
        .unwrap()
        .unwrap();
    assert_eq!(closed.get(&t("lit(hall)")), Some(&t("true")));
    // With the switch down the lamp is dark whatever the power.
    let closed = closer
        .close(&state(&[("up(hall)", "false")]))
        .unwrap()
        .unwrap();
    assert_eq!(closed.get(&t("lit(hall)")), Some(&t("false")));
}
