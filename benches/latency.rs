//! From the end of an utterance to the robot's first action: the sentence parsed, the
//! goal read, the domain focused, a shortest plan found. Cold: a planner made for the
//! order (the first order of its kind); warm: the planner the executive keeps for the
//! things an order is about, its steps already grounded (every later order of the kind).
//!
//! `cargo bench --bench latency`

use criterion::{Criterion, criterion_group, criterion_main};
use std::time::Duration;
use steward_core::home::Home;
use steward_parser::{Context, Parser};
use steward_reasoner::asp::Term;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::focus::focus;
use steward_reasoner::goal::Goal;
use steward_reasoner::planner::{Limits, Outcome, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn bench(c: &mut Criterion) {
    let home = Home::paper();
    let d = serve_drink(&home, None).unwrap();
    let parser = Parser::default_home().unwrap();
    let mut s = State::initial(&d);
    s.set(Term::sym("roboloc"), Term::sym("alice"));
    let ctx = Context::new().speaker("alice");
    let limits = Limits::default();
    let first_action = |p: &mut Planner, g, st: &State| match p.plan(g, st, &limits).unwrap() {
        Outcome::Plan(plan) => plan.actions[0][0].clone(),
        other => panic!("{}", other.sentence()),
    };
    let mut group = c.benchmark_group("utterance_to_first_action");
    group
        .sample_size(50)
        .measurement_time(Duration::from_secs(10));
    group.bench_function("cold", |b| {
        b.iter(|| {
            let i = parser.parse("bring me a pepsi", &ctx);
            let goal = Goal::parse(&i.asp.join("\n"), &d).unwrap();
            let f = focus(&d, &goal, &s);
            let (mut p, g) =
                Planner::for_target(&f.description, &translate(&f.description), goal.clone())
                    .unwrap();
            first_action(&mut p, g, &f.state)
        })
    });
    // The executive's planner for these things, grounded by an earlier order.
    let i = parser.parse("bring me a pepsi", &ctx);
    let goal = Goal::parse(&i.asp.join("\n"), &d).unwrap();
    let f = focus(&d, &goal, &s);
    let mut p = Planner::new(&f.description, &translate(&f.description)).unwrap();
    let g0 = p.add(goal.clone()).unwrap();
    first_action(&mut p, g0, &f.state);
    group.bench_function("warm", |b| {
        b.iter(|| {
            let i = parser.parse("bring me a pepsi", &ctx);
            let goal = Goal::parse(&i.asp.join("\n"), &d).unwrap();
            let f = focus(&d, &goal, &s);
            let g = p.add(goal.clone()).unwrap();
            let a = first_action(&mut p, g, &f.state);
            p.retire(g).unwrap();
            a
        })
    });
    group.finish();

    // The figures the design's bar names: the median and the 95th percentile.
    let mut times: Vec<f64> = (0..200)
        .map(|_| {
            let t = std::time::Instant::now();
            let i = parser.parse("bring me a pepsi", &ctx);
            let goal = Goal::parse(&i.asp.join("\n"), &d).unwrap();
            let f = focus(&d, &goal, &s);
            let (mut p, g) =
                Planner::for_target(&f.description, &translate(&f.description), goal.clone())
                    .unwrap();
            first_action(&mut p, g, &f.state);
            t.elapsed().as_secs_f64() * 1000.0
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!(
        "utterance_to_first_action/cold over {} runs: median {:.1} ms, p95 {:.1} ms, max {:.1} ms",
        times.len(),
        times[times.len() / 2],
        times[times.len() * 95 / 100],
        times[times.len() - 1]
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
