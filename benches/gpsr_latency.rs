//! From a GPSR command's goal to its first action, per category, at the Eindhoven 2024
//! arena: the goal read, the domain focused on what it is about, a planner made, a
//! shortest plan found and replayed (a cold first plan, as for the first order of its
//! kind); then a replan from the same state on that planner's grounding. The commands are
//! the first `GPSR_BENCH_COMMANDS` (default 5) of each category of the project's corpus
//! `tests/corpus/gpsr/eindhoven.tsv`, each planned `GPSR_BENCH_RUNS` times (default 3).
//!
//! `cargo bench --bench gpsr_latency` prints, per category, the median and 95th
//! percentile of the first plan and of the replan, and where the time went (grounding,
//! solving, replay) with the plan's length; then the same over every command. With
//! `GPSR_BENCH_ARENA=boathouse` it runs at the second arena.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};
use steward_core::home::Home;
use steward_parser::{Context, Parser};
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::domain::{Extra, Laws, described};
use steward_reasoner::focus::focus;
use steward_reasoner::goal::Goal;
use steward_reasoner::planner::{Limits, Outcome, Planner, Stats};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn env_number(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The state a command is given in: the robot and the operator at the arena's start.
fn start(home: &Home, d: &Description) -> State {
    let mut s = State::initial(d);
    let here = home.robot.start.clone();
    s.set(Term::sym("roboloc"), Term::sym(here.clone()));
    let room = home.location(&here).map(|l| l.room.clone());
    for site in std::iter::once(here).chain(room) {
        s.set(
            Term::app(
                "believepersonat",
                vec![Term::sym("operator"), Term::sym(site)],
            ),
            Term::sym("true"),
        );
    }
    s
}

/// One command's figures: the first plan (focus, planner, plan) and the replan.
struct Run {
    first: Duration,
    /// Of the first plan: focusing the domain, translating it, making the planner.
    focus: Duration,
    translate: Duration,
    planner: Duration,
    replan: Duration,
    stats: Stats,
    steps: usize,
}

fn plan_once(d: &Description, goal: &Goal, s: &State, limits: &Limits) -> Result<Run, String> {
    let t = Instant::now();
    let f = focus(d, goal, s);
    let focused = t.elapsed();
    let program = translate(&f.description);
    let translated = t.elapsed();
    let (mut p, g) =
        Planner::for_target(&f.description, &program, goal.clone()).map_err(|e| e.to_string())?;
    let made = t.elapsed();
    let plan = match p.plan(g, &f.state, limits).map_err(|e| e.to_string())? {
        Outcome::Plan(plan) => plan,
        other => return Err(other.sentence()),
    };
    let first = t.elapsed();
    let r = Instant::now();
    match p.plan(g, &f.state, limits).map_err(|e| e.to_string())? {
        Outcome::Plan(again) if again.actions.len() == plan.actions.len() => {}
        other => return Err(format!("the replan differs: {other:?}")),
    }
    Ok(Run {
        first,
        focus: focused,
        translate: translated - focused,
        planner: made - translated,
        replan: r.elapsed(),
        stats: plan.stats,
        steps: plan.actions.len(),
    })
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1000.0
}

/// Median and 95th percentile, in milliseconds.
fn spread(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((v.len() as f64 * q).ceil() as usize).clamp(1, v.len()) - 1];
    (at(0.5), at(0.95))
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let arena = std::env::var("GPSR_BENCH_ARENA").unwrap_or_else(|_| "eindhoven2024".into());
    let corpus = if arena == "boathouse" {
        "boathouse"
    } else {
        "eindhoven"
    };
    let home = Home::load(&root.join(format!("scenarios/arenas/{arena}.json"))).expect("the arena");
    let parser = Parser::from_home(&home).expect("a parser over the arena");
    let extra = Extra {
        guests: vec!["guest1".into(), "guest2".into()],
        people: vec!["operator".into()],
        ..Extra::default()
    };
    let d = described(&home, &Laws::Gpsr, &extra).expect("the GPSR laws over the arena");
    let s = start(&home, &d);
    let per = env_number("GPSR_BENCH_COMMANDS", 5);
    let runs = env_number("GPSR_BENCH_RUNS", 3).max(1);
    let limits = Limits {
        budget: Duration::from_secs(60),
        ..Limits::default()
    };
    let text = std::fs::read_to_string(root.join(format!("tests/corpus/gpsr/{corpus}.tsv")))
        .expect("the corpus");
    let mut by_category: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for c in steward_parser::gpsr::read(&text).expect("the generator's format") {
        let of = by_category.entry(c.category).or_default();
        if of.len() < per {
            of.push(c.text);
        }
    }
    let ctx = Context::new().speaker("operator");
    let (mut all_first, mut all_replan) = (Vec::new(), Vec::new());
    println!(
        "{arena}: {per} commands a category, {runs} runs each; milliseconds\n{:<28} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>5}",
        "category",
        "first",
        "p95",
        "replan",
        "p95",
        "focus",
        "transl",
        "planr",
        "ground",
        "solve",
        "replay",
        "steps"
    );
    for (category, commands) in &by_category {
        let (mut first, mut replan) = (Vec::new(), Vec::new());
        let (mut ground, mut solve, mut replay, mut steps) = (0.0, 0.0, 0.0, 0);
        let (mut focusing, mut translating, mut making) = (0.0, 0.0, 0.0);
        for command in commands {
            let i = parser.parse(command, &ctx);
            let goal = match Goal::parse(&i.asp.join("\n"), &d) {
                Ok(g) => g,
                Err(e) => {
                    println!("  {category}: {command}: no goal: {e}");
                    continue;
                }
            };
            for _ in 0..runs {
                match plan_once(&d, &goal, &s, &limits) {
                    Ok(r) => {
                        first.push(ms(r.first));
                        replan.push(ms(r.replan));
                        focusing += ms(r.focus);
                        translating += ms(r.translate);
                        making += ms(r.planner);
                        ground += ms(r.stats.ground);
                        solve += ms(r.stats.solve);
                        replay += ms(r.stats.replay);
                        steps = steps.max(r.steps);
                    }
                    Err(e) => println!("  {category}: {command}: {e}"),
                }
            }
        }
        if first.is_empty() {
            continue;
        }
        let n = first.len() as f64;
        all_first.extend(first.iter().copied());
        all_replan.extend(replan.iter().copied());
        let ((f50, f95), (r50, r95)) = (spread(first), spread(replan));
        println!(
            "{category:<28} {f50:>8.1} {f95:>8.1} {r50:>8.1} {r95:>8.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {steps:>5}",
            focusing / n,
            translating / n,
            making / n,
            ground / n,
            solve / n,
            replay / n
        );
    }
    if all_first.is_empty() {
        return;
    }
    let n = all_first.len();
    let ((f50, f95), (r50, r95)) = (spread(all_first), spread(all_replan));
    println!(
        "all {n} plans: first plan median {f50:.1} ms, p95 {f95:.1} ms; replan median {r50:.1} ms, p95 {r95:.1} ms"
    );
}
