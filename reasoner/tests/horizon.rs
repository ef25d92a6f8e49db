//! Every plan reaches its goal: nothing happens past the horizon being tried, so the
//! shortest plan's length never depends on how many steps are grounded ahead or on
//! `maxstep`'s upper bound; and a property test that compares the planner, which reuses
//! one grounding across horizons, with a one-shot solve grounded from scratch at every
//! horizon from 0 up (the slow, obviously right search).

use proptest::prelude::*;
use std::time::Duration;
use steward_core::home::Home;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::domain::serve_drink;
use steward_reasoner::goal::{Goal, query_part};
use steward_reasoner::planner::{
    Limits, Outcome, Plan, PlanError, Planner, clingo_lock, new_control,
};
use steward_reasoner::state::State;
use steward_reasoner::translate::{render_part, translate};

fn parse(text: &str) -> Description {
    bc::parse_str(text, "test.bc").unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn solve_query(d: &Description, label: &str) -> Result<Outcome, PlanError> {
    let q = d.query(label).unwrap();
    let limits = Limits {
        min_steps: q.min_step,
        max_steps: q.max_step.unwrap_or(25),
        ..Limits::default()
    };
    let (mut p, g) = Planner::for_target(d, &translate(d), q.clone())?;
    p.plan(g, &State::initial(d), &limits)
}

fn length(o: &Outcome) -> Option<usize> {
    match o {
        Outcome::Plan(p) => Some(p.len()),
        _ => None,
    }
}

fn names(p: &Plan) -> Vec<String> {
    p.steps().map(|(_, a)| a.to_string()).collect()
}

/// A battery that drains one unit a step, whatever the robot does: a simple fluent
/// needs a cause at every step, so a state with the battery empty has no next state.
const BATTERY: &str = "
:- sorts place.
:- objects dock, hall :: place.
:- constants
  charge :: simpleFluent(0..3);
  loc :: inertialFluent(place);
  walk(place) :: action.
:- variables C :: 0..3; P :: place.
charge = C after charge = C + 1.
walk(P) causes loc = P.
noconcurrency.
";

fn battery(upper: u32) -> Description {
    parse(&format!(
        "{BATTERY}:- query label :: q; maxstep :: 0..{upper}; \
         0: charge = 3 & loc = hall; maxstep: loc = dock."
    ))
}

// The regression: with `0..4` steward said "There is no plan within 4 steps", since
// the steps grounded past the horizon ran the battery below empty; with `0..10` it
// stopped with "clingo: query_g0(7) was not grounded".
#[test]
fn a_battery_that_drains_every_step_plans_whatever_maxsteps_bound() {
    for upper in [1, 3, 4, 5, 6, 7, 10, 20] {
        let o = solve_query(&battery(upper), "q").unwrap();
        let Outcome::Plan(p) = &o else {
            panic!("0..{upper}: {}", o.sentence())
        };
        assert_eq!(names(p), ["walk(dock)"], "0..{upper}");
    }
}

/// A state with no next state, by a law that closes an odd loop: once `a` holds, the
/// next step would need `x` exactly when `y` is not `hi`, and `y` is `hi` exactly when
/// `x` holds. The rule with `not` at its own step is one the gate must keep switching
/// off past the horizon, or the steps grounded ahead rule out every plan that reaches
/// `a`.
const DEAD_END: &str = "
:- sorts level.
:- objects lo, hi :: level.
:- constants
  a :: inertialFluent;
  x :: simpleFluent;
  y :: sdFluent(level);
  set :: action.
default ~x.
default y = lo.
x after a ifcons y \\= hi.
y = hi if x.
set causes a.
";

// Guards the gate's choice of rules (translate::needs_gate): rules with `not` over
// their own step stay switched off past the horizon.
#[test]
fn a_state_without_a_next_one_ends_a_plan_whatever_maxsteps_bound() {
    for upper in [1, 2, 6, 7, 20] {
        let d = parse(&format!(
            "{DEAD_END}:- query label :: q; maxstep :: 0..{upper}; 0: ~a; maxstep: a."
        ));
        let o = solve_query(&d, "q").unwrap();
        let Outcome::Plan(p) = &o else {
            panic!("0..{upper}: {}", o.sentence())
        };
        assert_eq!(
            (p.len(), names(p)),
            (1, vec!["set".to_string()]),
            "0..{upper}"
        );
    }
}

// The regression: answered "A plan of 1 step: a", which does not make p true at step 3.
#[test]
fn a_condition_at_step_three_needs_a_plan_of_three_steps() {
    let d = parse(
        ":- constants p :: inertialFluent; q :: inertialFluent; a :: action; b :: action.
         a causes q.
         b causes p.
         noconcurrency.
         :- query label :: q; maxstep :: 0..5; 0: ~p & ~q; 3: p; maxstep: q.",
    );
    let o = solve_query(&d, "q").unwrap();
    assert_eq!(length(&o), Some(3), "{}", o.sentence());
}

// A query whose named step lies past maxstep's bound has no plan within it.
#[test]
fn a_condition_past_the_last_horizon_has_no_plan() {
    let d = parse(
        ":- constants p :: inertialFluent; b :: action.
         b causes p.
         :- query label :: q; maxstep :: 0..2; 0: ~p; 3: p.",
    );
    let o = solve_query(&d, "q").unwrap();
    assert_eq!(o.status(), "no_plan", "{}", o.sentence());
}

fn paper() -> (Home, Description) {
    let home = Home::paper();
    let d = serve_drink(&home, None).unwrap();
    (home, d)
}

fn initial(d: &Description, home: &Home) -> State {
    let mut s = State::initial(d);
    s.set(
        steward_reasoner::asp::Term::sym("roboloc"),
        steward_reasoner::asp::Term::sym(home.robot.start.clone()),
    );
    s
}

fn plan_goal(text: &str) -> Plan {
    let (home, d) = paper();
    let goal = Goal::parse(text, &d).unwrap();
    let (mut p, g) = Planner::for_target(&d, &translate(&d), goal).unwrap();
    match p.plan(g, &initial(&d, &home), &Limits::default()).unwrap() {
        Outcome::Plan(plan) => plan,
        other => panic!("{text}: {}", other.sentence()),
    }
}

// The regression: conditions at step variables, as the parser writes chained commands,
// were met by actions after the plan's end, so the plan only asked where the coke is.
#[test]
fn a_chained_goal_at_step_variables_is_met_within_the_plan() {
    let plan = plan_goal(
        "goal(1) :- holding(O,T1), objloc(O,diningtable1,maxstep), \
         believeobjloc(O,diningtable1,maxstep), coke(O). :- not goal(1).",
    );
    let steps = names(&plan);
    assert!(steps.iter().any(|a| a.starts_with("fetch(")), "{steps:?}");
    assert!(steps.last().unwrap().starts_with("putdown("), "{steps:?}");
}

// "go to the kitchen then find a coke and grasp it and put it on the dining table", as
// the parser writes it: it got 7 useless actions, which the REPL then carried out.
#[test]
fn go_to_the_kitchen_then_find_a_coke_and_put_it_on_the_dining_table() {
    let plan = plan_goal(
        "goal(1) :- roboloc(kitchen1,T1), found(O,T2), holding(O,T3), \
         objloc(O,diningtable1,maxstep), believeobjloc(O,diningtable1,maxstep), \
         T1 < T2, T2 < T3, coke(O). :- not goal(1).",
    );
    let steps = names(&plan);
    let kitchen = steps.iter().position(|a| a == "moveto(kitchen1)");
    let fetch = steps.iter().position(|a| a.starts_with("fetch("));
    assert!(kitchen.is_some() && fetch > kitchen, "{steps:?}");
    assert!(steps.last().unwrap().starts_with("putdown("), "{steps:?}");
}

// The regression: `roboloc \= kitchen1` was written to clingo as `roboloc = kitchen1`,
// so the robot drove to the kitchen to be away from it.
#[test]
fn a_goal_that_a_fluent_has_another_value_means_just_that() {
    let plan = plan_goal("roboloc \\= kitchen1");
    assert!(plan.is_empty(), "{:?}", names(&plan));
    let plan = plan_goal("roboloc \\= livingroom1, roboloc \\= diningroom1");
    assert!(!names(&plan).contains(&"moveto(livingroom1)".to_string()));
}

// --- The property: the planner against a one-shot solve at every horizon. ---

/// The first horizon at which the query has an answer set, each horizon grounded from
/// scratch in a control of its own.
fn one_shot_first_horizon(d: &Description, label: &str, max: u32) -> Option<u32> {
    let q = d.query(label).unwrap();
    let mut text = translate(d).text();
    render_part(&mut text, "#program check(t).", &query_part(d, q, ""));
    for h in q.min_step..=max {
        let mut ctl = new_control(&[]).unwrap();
        // clingo makes symbols one thread at a time (`planner::clingo_lock`), until the
        // search has started.
        let lock = clingo_lock();
        ctl.add("base", &[], &text).unwrap();
        let mut parts = vec![clingo::Part::new("base", vec![]).unwrap()];
        for k in 1..=h {
            let n = clingo::Symbol::create_number(k as i32);
            parts.push(clingo::Part::new("step", vec![n]).unwrap());
        }
        let n = clingo::Symbol::create_number(h as i32);
        parts.push(clingo::Part::new("check", vec![n]).unwrap());
        ctl.ground(&parts).unwrap();
        let query = clingo::Symbol::create_function("query", &[n], true).unwrap();
        let lit = ctl
            .symbolic_atoms()
            .unwrap()
            .iter()
            .unwrap()
            .find(|a| a.symbol().unwrap() == query)
            .map(|a| a.literal().unwrap());
        let lit = lit.expect("query(h) is grounded");
        ctl.assign_external(lit, clingo::TruthValue::True).unwrap();
        let mut handle = ctl.solve(clingo::SolveMode::YIELD, &[]).unwrap();
        drop(lock);
        let found = handle.model().unwrap().is_some();
        handle.close().unwrap();
        if found {
            return Some(h);
        }
    }
    None
}

/// An effect: action, fluent, value, and the condition it has, if any.
type Effect = (usize, usize, bool, Option<(usize, bool)>);

/// A small random domain of the BC kind: Boolean fluents, inertial or simple, one
/// fluent with a few values, actions with conditional effects and preconditions, static
/// laws and defaults, at times a battery or a dead end, and a query with conditions at 0,
/// at a step, and at the end.
#[derive(Debug, Clone)]
struct Spec {
    simple: Vec<bool>,
    /// `a<A> causes <F> if <condition>`: action, fluent, value, and a fluent and value.
    effects: Vec<Effect>,
    preconditions: Vec<(usize, usize, bool)>,
    statics: Vec<(usize, usize, bool)>,
    counter: bool,
    /// A battery: a simple fluent that must drop by one at every step, from this charge.
    drain: Option<u32>,
    /// A dead end, as in `DEAD_END`: a state in which this literal holds has no next state.
    dead_end: Option<(usize, bool)>,
    noconcurrency: bool,
    start: Vec<(usize, bool)>,
    middle: Option<(u32, usize, bool)>,
    end: Vec<(usize, bool)>,
    upper: u32,
}

const FLUENTS: usize = 4;
const ACTIONS: usize = 3;

fn lit(f: usize, positive: bool) -> String {
    if positive {
        format!("p{f}")
    } else {
        format!("~p{f}")
    }
}

impl Spec {
    fn text(&self, upper: u32) -> String {
        let mut t = String::from(":- constants\n");
        for (i, simple) in self.simple.iter().enumerate() {
            let kind = if *simple {
                "simpleFluent"
            } else {
                "inertialFluent"
            };
            t.push_str(&format!("  p{i} :: {kind};\n"));
        }
        t.push_str("  d :: sdFluent;\n  n :: inertialFluent(0..3);\n  e :: simpleFluent(0..9);\n");
        if self.dead_end.is_some() {
            t.push_str("  o :: simpleFluent;\n  w :: sdFluent(0..1);\n");
        }
        for a in 0..ACTIONS {
            t.push_str(&format!("  a{a} :: action;\n"));
        }
        t.push_str("  up :: action.\n:- variables K :: 0..3; E :: 0..9.\n");
        match self.drain {
            Some(_) => t.push_str("e = E after e = E + 1.\n"),
            None => t.push_str("default e = E after e = E.\n"),
        }
        if let Some((f, v)) = self.dead_end {
            t.push_str(&format!(
                "default ~o.\ndefault w = 0.\no after {} ifcons w \\= 1.\nw = 1 if o.\n",
                lit(f, v)
            ));
        }
        for (i, simple) in self.simple.iter().enumerate() {
            if *simple {
                // A simple fluent keeps its value only by default, so it may change.
                t.push_str(&format!(
                    "default p{i} after p{i}.\ndefault ~p{i} after ~p{i}.\n"
                ));
            }
        }
        for (a, f, v, cond) in &self.effects {
            let c = cond.map_or(String::new(), |(g, w)| format!(" if {}", lit(g, w)));
            t.push_str(&format!("a{a} causes {}{c}.\n", lit(*f, *v)));
        }
        for (a, f, v) in &self.preconditions {
            t.push_str(&format!("nonexecutable a{a} if {}.\n", lit(*f, *v)));
        }
        t.push_str("default ~d.\n");
        for (f, g, v) in &self.statics {
            t.push_str(&format!("d if {} & {}.\n", lit(*f, *v), lit(*g, true)));
        }
        if self.counter {
            t.push_str("n = K + 1 after up & n = K where K < 3.\nnonexecutable up if n = 3.\n");
        }
        if self.noconcurrency {
            t.push_str("noconcurrency.\n");
        }
        let mut q = format!(":- query label :: q; maxstep :: 0..{upper}");
        let start: Vec<String> = self.start.iter().map(|(f, v)| lit(*f, *v)).collect();
        let mut start = start;
        start.push("n = 0".into());
        if let Some(c) = self.drain {
            start.push(format!("e = {c}"));
        }
        q.push_str(&format!("; 0: {}", start.join(" & ")));
        if let Some((k, f, v)) = self.middle {
            q.push_str(&format!("; {k}: {}", lit(f, v)));
        }
        let mut end: Vec<String> = self.end.iter().map(|(f, v)| lit(*f, *v)).collect();
        if self.counter {
            end.push("n = 2".into());
        }
        if !end.is_empty() {
            q.push_str(&format!("; maxstep: {}", end.join(" & ")));
        }
        q.push_str(".\n");
        t.push_str(&q);
        t
    }
}

fn spec() -> impl Strategy<Value = Spec> {
    let f = 0..FLUENTS;
    let a = 0..ACTIONS;
    (
        proptest::collection::vec(any::<bool>(), FLUENTS),
        proptest::collection::vec(
            (
                a.clone(),
                f.clone(),
                any::<bool>(),
                proptest::option::of((f.clone(), any::<bool>())),
            ),
            1..6,
        ),
        proptest::collection::vec((a, f.clone(), any::<bool>()), 0..3),
        proptest::collection::vec((f.clone(), f.clone(), any::<bool>()), 0..2),
        any::<bool>(),
        proptest::option::of(0u32..5),
        proptest::option::of((f.clone(), any::<bool>())),
        any::<bool>(),
        proptest::collection::vec((f.clone(), any::<bool>()), 0..4),
        proptest::option::of((1u32..4, f.clone(), any::<bool>())),
        proptest::collection::vec((f, any::<bool>()), 1..3),
        1u32..8,
    )
        .prop_map(
            |(
                simple,
                effects,
                preconditions,
                statics,
                counter,
                drain,
                dead_end,
                noconcurrency,
                start,
                middle,
                end,
                upper,
            )| Spec {
                simple,
                effects,
                preconditions,
                statics,
                counter,
                drain,
                dead_end,
                noconcurrency,
                start,
                middle,
                end,
                upper,
            },
        )
}

proptest! {
    #![proptest_config(steward_testkit::config(48))]

    /// The planner's first horizon is the one-shot search's, with maxstep's bound as the
    /// query gives it and with a larger one; every plan it returns passed its replay
    /// (a plan that fails it comes back as `PlanError::Unsound`, which fails the test).
    #[test]
    fn the_planner_finds_what_a_search_from_scratch_finds(s in spec()) {
        let case = s.clone();
        steward_testkit::within(Duration::from_secs(60), "a random domain", move || {
            let s = case;
            let d = parse(&s.text(s.upper));
            let expected = one_shot_first_horizon(&d, "q", s.upper);
            let got = solve_query(&d, "q").unwrap_or_else(|e| panic!("{e}\n{}", s.text(s.upper)));
            assert_eq!(
                length(&got).map(|n| n as u32), expected,
                "{}\n{}", got.sentence(), s.text(s.upper)
            );
            // A bound far past the shortest plan changes nothing.
            let wide = parse(&s.text(s.upper + 9));
            let got_wide = solve_query(&wide, "q").unwrap();
            if let Some(n) = expected {
                assert_eq!(length(&got_wide), Some(n as usize), "{}", s.text(s.upper + 9));
            }
        });
    }
}
