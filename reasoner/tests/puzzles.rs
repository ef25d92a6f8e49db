//! The larger domains measured against clingo's own incremental mode
//! (`reasoner/benches/figures.rs`), at sizes a debug build plans quickly: Towers of
//! Hanoi moving the top three and four of six disks, and the ferry's five cars. Their
//! shortest plans have known lengths; each plan the planner returns has been replayed.

use std::path::Path;
use std::time::Duration;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::planner::{Limits, Outcome, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn load(name: &str) -> Description {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    bc::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The length of the shortest plan for a query, searched from its own first step as
/// `steward plan --query` does.
fn shortest(d: &Description, label: &str) -> usize {
    let q = d.query(label).unwrap();
    let limits = Limits {
        min_steps: q.min_step,
        max_steps: q.max_step.unwrap(),
        budget: Duration::from_secs(60),
    };
    let (mut p, g) = Planner::for_target(d, &translate(d), q.clone()).unwrap();
    match p.plan(g, &State::initial(d), &limits).unwrap() {
        Outcome::Plan(plan) => plan.len(),
        other => panic!("{label}: expected a plan, got: {}", other.sentence()),
    }
}

#[test]
fn hanoi_moves_a_tower_of_n_disks_in_two_to_the_n_minus_one() {
    let d = load("hanoi6.bc");
    assert_eq!(shortest(&d, "hanoi3"), 7);
    assert_eq!(shortest(&d, "hanoi4"), 15);
}

#[test]
fn hanoi6_searches_from_step_zero_up_to_past_its_answer() {
    // The benchmark compares the two systems on the same search: every horizon from
    // zero, as clingo's incremental mode tries them, up to one beyond 63.
    let d = load("hanoi6.bc");
    let q = d.query("hanoi6").unwrap();
    assert_eq!(q.min_step, 0);
    assert!(q.max_step.unwrap() >= 63, "{:?}", q.max_step);
}

#[test]
fn the_ferry_carries_five_cars_in_sixteen_steps() {
    // Each car boards and leaves once (ten steps), and the ferry sails six times: to the
    // east for car5, which it takes north, then south, north, east and south again.
    assert_eq!(shortest(&load("ferry.bc"), "ferry"), 16);
}
