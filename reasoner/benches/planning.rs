//! Planning benchmarks: the first plan for a serve-drink goal at the paper's home and at
//! homes scaled 10 and 30 times; the incremental planner against solving one-shot at
//! the known horizon and against re-grounding from scratch at every horizon (as BWI's
//! planner searched); a replan on the same grounding against planning afresh; what a
//! budget costs grounding the paper's home.
//!
//! `cargo bench -p steward-reasoner --bench planning`

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::time::Duration;
use steward_core::home::Home;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::cautious::Closer;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::focus::focus;
use steward_reasoner::goal::Goal;
use steward_reasoner::homegen::scaled;
use steward_reasoner::planner::{Deadline, Limits, Outcome, Planner, program_text};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

const GOAL: &str = "obtained(O,alice), pepsi(O)";

fn setup(k: usize) -> (Description, State) {
    let home = scaled(&Home::paper(), k);
    let d = serve_drink(&home, None).unwrap();
    let mut s = State::initial(&d);
    s.set(Term::sym("roboloc"), Term::sym(home.robot.start.clone()));
    (d, s)
}

/// A first plan as the executive makes it: focus, translate, ground, solve.
fn first_plan(d: &Description, s: &State, with_focus: bool) -> usize {
    let goal = Goal::parse(GOAL, d).unwrap();
    let (d, s) = if with_focus {
        let f = focus(d, &goal, s);
        (f.description, f.state)
    } else {
        (d.clone(), s.clone())
    };
    let (mut p, g) = Planner::for_target(&d, &translate(&d), goal.clone()).unwrap();
    match p
        .plan(
            g,
            &s,
            &Limits {
                budget: Duration::from_secs(120),
                ..Limits::default()
            },
        )
        .unwrap()
    {
        Outcome::Plan(plan) => plan.len(),
        other => panic!("{}", other.sentence()),
    }
}

fn bench_first_plan(c: &mut Criterion) {
    let mut group = c.benchmark_group("first_plan");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for k in [1, 10, 30] {
        let (d, s) = setup(k);
        group.bench_with_input(BenchmarkId::new("focused", format!("x{k}")), &k, |b, _| {
            b.iter(|| first_plan(&d, &s, true))
        });
    }
    for k in [1, 3] {
        let (d, s) = setup(k);
        group.bench_with_input(
            BenchmarkId::new("unfocused", format!("x{k}")),
            &k,
            |b, _| b.iter(|| first_plan(&d, &s, false)),
        );
    }
    group.finish();
}

/// The ways of finding the shortest horizon, on the same program and state.
fn bench_horizons(c: &mut Criterion) {
    let (d, s) = setup(1);
    let goal = Goal::parse(GOAL, &d).unwrap();
    let f = focus(&d, &goal, &s);
    let program = translate(&f.description);
    let check = goal.check_part(&f.description, "");
    let text = program_text(&program, &check);
    let n = first_plan(&d, &s, true) as i32;
    let state_lits = |ctl: &mut clingo::Control| assign_state(ctl, &f.state);
    let mut group = c.benchmark_group("horizon_search");
    group.sample_size(10);
    group.bench_function("incremental", |b| {
        b.iter(|| {
            let mut ctl = clingo::control(vec!["--warn=none".into()]).unwrap();
            ctl.add("base", &[], &text).unwrap();
            let mut sat = false;
            for t in 0..=n {
                ctl.ground(&parts(t)).unwrap();
                if t == 0 {
                    state_lits(&mut ctl);
                } else {
                    switch_query(&mut ctl, t - 1, false);
                }
                switch_query(&mut ctl, t, true);
                let (s, c) = solve_once(ctl);
                ctl = c;
                sat = s;
                if sat {
                    break;
                }
            }
            assert!(sat);
        })
    });
    group.bench_function("one_shot_at_known_horizon", |b| {
        b.iter(|| {
            let mut ctl = clingo::control(vec!["--warn=none".into()]).unwrap();
            ctl.add("base", &[], &text).unwrap();
            let all: Vec<clingo::Part> = (0..=n).flat_map(parts).collect();
            ctl.ground(&all).unwrap();
            state_lits(&mut ctl);
            switch_query(&mut ctl, n, true);
            assert!(solve_once(ctl).0);
        })
    });
    group.bench_function("reground_each_horizon", |b| {
        b.iter(|| {
            for t in 0..=n {
                let mut ctl = clingo::control(vec!["--warn=none".into()]).unwrap();
                ctl.add("base", &[], &text).unwrap();
                let all: Vec<clingo::Part> = (0..=t).flat_map(parts).collect();
                ctl.ground(&all).unwrap();
                state_lits(&mut ctl);
                switch_query(&mut ctl, t, true);
                if solve_once(ctl).0 {
                    return;
                }
            }
            panic!("no plan");
        })
    });
    group.finish();
}

/// Sets the `init` externals of the values of `state`.
fn assign_state(ctl: &mut clingo::Control, state: &State) {
    let init = steward_reasoner::planner::externals(ctl, "init").unwrap();
    for (c, v) in state.values() {
        ctl.assign_external(init[&(c.clone(), v.clone())], clingo::TruthValue::True)
            .unwrap();
    }
}

/// Switches the query of step `t` on or off.
fn switch_query(ctl: &mut clingo::Control, t: i32, on: bool) {
    let q = clingo::Symbol::create_function("query", &[clingo::Symbol::create_number(t)], true)
        .unwrap();
    let lit = ctl
        .symbolic_atoms()
        .unwrap()
        .iter()
        .unwrap()
        .find(|a| a.symbol().unwrap() == q)
        .map(|a| a.literal().unwrap())
        .unwrap();
    let value = if on {
        clingo::TruthValue::True
    } else {
        clingo::TruthValue::False
    };
    ctl.assign_external(lit, value).unwrap();
}

/// Whether the program has an answer set, and the control back.
fn solve_once(ctl: clingo::Control) -> (bool, clingo::Control) {
    let mut h = ctl.solve(clingo::SolveMode::YIELD, &[]).unwrap();
    h.resume().unwrap();
    let sat = h.model().unwrap().is_some();
    (sat, h.close().unwrap())
}

/// The program parts to ground for step `t`: the base (at 0) or the step, and the check.
fn parts(t: i32) -> Vec<clingo::Part> {
    let mut p = vec![];
    if t == 0 {
        p.push(clingo::Part::new("base", vec![]).unwrap());
    } else {
        p.push(clingo::Part::new("step", vec![clingo::Symbol::create_number(t)]).unwrap());
    }
    p.push(clingo::Part::new("check", vec![clingo::Symbol::create_number(t)]).unwrap());
    p
}

/// After the answer "on the end table": replanning on the planner that made the first
/// plan, against a planner made afresh.
fn bench_replan(c: &mut Criterion) {
    let (d, s) = setup(1);
    let goal = Goal::parse(GOAL, &d).unwrap();
    let f = focus(&d, &goal, &s);
    let program = translate(&f.description);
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
    let mut closer = steward_reasoner::cautious::Closer::new(&f.description, &program).unwrap();
    let after = closer.update(&f.state, &told).unwrap().unwrap();
    let limits = Limits::default();
    let (mut planner, g) = Planner::for_target(&f.description, &program, goal.clone()).unwrap();
    planner.plan(g, &f.state, &limits).unwrap();
    let mut group = c.benchmark_group("replan");
    group.sample_size(20);
    group.bench_function("same_grounding", |b| {
        b.iter(|| planner.plan(g, &after, &limits).unwrap())
    });
    group.bench_function("from_scratch", |b| {
        b.iter(|| {
            let (mut p, g) = Planner::for_target(&f.description, &program, goal.clone()).unwrap();
            p.plan(g, &after, &limits).unwrap()
        })
    });
    group.finish();
}

/// What the budget costs where nothing runs past it, on the paper's home focused on the
/// goal: grounding to step 12 in the caller's thread (no deadline) against in a thread of
/// its own that the caller waits for (a deadline, as every plan search has); a closer's
/// grounding alone, the same way; and the whole check at start (a closer grounded, the
/// starting state closed) with a plain solve against one the deadline can interrupt.
fn bench_budget_checks(c: &mut Criterion) {
    let (d, s) = setup(1);
    let goal = Goal::parse(GOAL, &d).unwrap();
    let f = focus(&d, &goal, &s);
    let program = translate(&f.description);
    let mut group = c.benchmark_group("budget_checks");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(5));
    // Each pair measured one after the other, so that a change in the machine's load
    // falls on both alike.
    let deadlines = [("none", None), ("10s", Some(Duration::from_secs(10)))];
    let deadline = |budget: Option<Duration>| budget.map_or(Deadline::NEVER, Deadline::after);
    for (name, budget) in deadlines {
        group.bench_function(BenchmarkId::new("ground_to_12", name), |b| {
            b.iter(|| {
                let (mut p, _) =
                    Planner::for_target(&f.description, &program, goal.clone()).unwrap();
                p.ground_within(12, deadline(budget)).unwrap();
                p.horizon()
            })
        });
    }
    for (name, budget) in deadlines {
        group.bench_function(BenchmarkId::new("ground_closer", name), |b| {
            b.iter(|| {
                let closer = Closer::within(&f.description, &program, deadline(budget)).unwrap();
                closer.is_spent()
            })
        });
    }
    for (name, budget) in deadlines {
        group.bench_function(BenchmarkId::new("check_at_start", name), |b| {
            b.iter(|| {
                let deadline = deadline(budget);
                let mut closer = Closer::within(&f.description, &program, deadline).unwrap();
                closer.close_within(&f.state, deadline).unwrap().is_some()
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    bench_first_plan,
    bench_horizons,
    bench_replan,
    bench_budget_checks
);
criterion_main!(benches);
