//! The parser and the GPSR laws agree: a command of every GPSR category, as the project's
//! corpus writes them over two arenas (`tests/corpus/gpsr/*.tsv`), parses to a goal
//! that plans with the real clingo under `reasoner/domains/gpsr.bc`, from the start a
//! command is given in (the robot and the operator at the arena's start, nothing else
//! known), and every plan found passed its replay (`Planner::plan` returns
//! `PlanError::Unsound` for one that does not reach its goal, which fails the test).
//!
//! The first command of each category is planned: the whole corpus is the
//! evaluation's (`steward eval --gpsr`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;
use steward_core::home::Home;
use steward_parser::{Context, Parser, Utterance};
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::domain::{Extra, Laws, described};
use steward_reasoner::focus::focus;
use steward_reasoner::goal::Goal;
use steward_reasoner::planner::{Limits, Outcome, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The first `n` commands of each category of a GPSR file.
fn sample(file: &Path, n: usize) -> BTreeMap<String, Vec<String>> {
    let text = std::fs::read_to_string(file).expect("a corpus file");
    let mut out: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for c in steward_parser::gpsr::read(&text).expect("the generator's format") {
        let of = out.entry(c.category).or_default();
        if of.len() < n {
            of.push(c.text);
        }
    }
    out
}

/// Plans one command at an arena: the actions of its plan, or why there is none.
fn plan(home: &Home, d: &Description, parser: &Parser, text: &str) -> Result<Vec<String>, String> {
    let ctx = Context::new().speaker("operator");
    let i = parser.parse(text, &ctx);
    let Utterance::Command { .. } = i.utterance else {
        return Err(format!("not a command: {:?}", i.utterance));
    };
    let goal =
        Goal::parse(&i.asp.join("\n"), d).map_err(|e| format!("{}: {e}", i.asp.join(" ")))?;
    let mut start = State::initial(d);
    let here = home.robot.start.clone();
    start.set(Term::sym("roboloc"), Term::sym(here.clone()));
    let room = home.location(&here).map(|l| l.room.clone());
    for site in std::iter::once(here).chain(room) {
        start.set(
            Term::app(
                "believepersonat",
                vec![Term::sym("operator"), Term::sym(site)],
            ),
            Term::sym("true"),
        );
    }
    let f = focus(d, &goal, &start);
    let (mut p, id) = Planner::for_target(&f.description, &translate(&f.description), goal)
        .map_err(|e| e.to_string())?;
    let limits = Limits {
        budget: Duration::from_secs(60),
        ..Limits::default()
    };
    match p.plan(id, &f.state, &limits) {
        Ok(Outcome::Plan(plan)) if std::env::var_os("GPSR_PLANS_VERBOSE").is_some() => {
            eprintln!(
                "{text}\n  {} ({:?})",
                plan.actions
                    .iter()
                    .flatten()
                    .map(|a| a.to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
                plan.stats.total
            );
            Ok(plan
                .actions
                .iter()
                .flatten()
                .map(|a| a.to_string())
                .collect())
        }
        Ok(Outcome::Plan(plan)) => Ok(plan
            .actions
            .iter()
            .flatten()
            .map(|a| a.to_string())
            .collect()),
        Ok(other) => Err(format!("{other:?}")),
        Err(e) => panic!("{text}: {}: {e}", i.asp.join(" ")),
    }
}

/// An arena, its parser, and the GPSR laws over it with two people not met yet (a
/// command may describe two) and the operator.
fn gpsr_at(arena: &str) -> (Home, Parser, Description) {
    let home = Home::load(&root().join(arena)).expect("the arena");
    let parser = Parser::from_home(&home).expect("a parser over the arena");
    let extra = Extra {
        guests: vec!["guest1".into(), "guest2".into()],
        people: vec!["operator".into()],
        ..Extra::default()
    };
    let d = described(&home, &Laws::Gpsr, &extra).expect("the GPSR laws over the arena");
    (home, parser, d)
}

fn plans_every_category(arena: &str, corpus: &str) {
    let (home, parser, d) = gpsr_at(arena);
    let mut failed = Vec::new();
    let mut planned = 0;
    let sampled = sample(&root().join(corpus), 1);
    for (category, commands) in &sampled {
        for text in commands {
            match plan(&home, &d, &parser, text) {
                Ok(actions) => {
                    assert!(!actions.is_empty(), "{category}: {text}: an empty plan");
                    planned += 1;
                }
                Err(why) => failed.push(format!("{category}: {text}: {why}")),
            }
        }
    }
    assert!(failed.is_empty(), "{}", failed.join("\n"));
    assert!(sampled.len() >= 20, "only {} categories", sampled.len());
    assert_eq!(planned, sampled.len(), "a command of every category plans");
}

#[test]
fn a_command_of_every_gpsr_category_plans_in_the_eindhoven_arena() {
    plans_every_category(
        "scenarios/arenas/eindhoven2024.json",
        "tests/corpus/gpsr/eindhoven.tsv",
    );
}

#[test]
fn a_command_of_every_gpsr_category_plans_in_the_boathouse() {
    plans_every_category(
        "scenarios/arenas/boathouse.json",
        "tests/corpus/gpsr/boathouse.tsv",
    );
}

/// A person the goal asks to be found in a room is found there, not brought there: when
/// every site of the living room was looked at and showed no guest, "find a waving
/// person in the living room" has no plan that guides (or follows) a guest in from
/// elsewhere and looks again (a plan that would "reach" its goal without doing what
/// the command asks).
#[test]
fn a_person_to_be_found_in_a_room_is_not_brought_there() {
    let (home, parser, d) = gpsr_at("scenarios/arenas/eindhoven2024.json");
    let room = "livingroom1";
    let sites: Vec<String> = std::iter::once(room.to_string())
        .chain(
            home.locations
                .iter()
                .filter(|l| l.room == room)
                .map(|l| l.id.clone()),
        )
        .collect();
    assert!(sites.len() > 2, "the living room has places: {sites:?}");
    let mut start = State::initial(&d);
    start.set(Term::sym("roboloc"), Term::sym(home.robot.start.clone()));
    for guest in ["guest1", "guest2"] {
        for site in &sites {
            start.exclude(
                Term::app("personat", vec![Term::sym(guest)]),
                Term::sym(site.clone()),
            );
        }
    }
    // The looks were made again once already: every site may be looked at once more.
    let i = parser.parse(
        "find a waving person in the living room and follow them",
        &Context::new().speaker("operator"),
    );
    let goal = Goal::parse(&i.asp.join("\n"), &d).expect("the goal");
    let f = focus(&d, &goal, &start);
    let (mut p, id) =
        Planner::for_target(&f.description, &translate(&f.description), goal).expect("a planner");
    // The plan that brought a guest in took 7 actions; up to 9 finds it if it exists.
    let limits = Limits {
        max_steps: 9,
        budget: Duration::from_secs(120),
        ..Limits::default()
    };
    match p.plan(id, &f.state, &limits).expect("planning runs") {
        Outcome::NoPlan { max_steps, .. } => assert_eq!(max_steps, 9),
        Outcome::Plan(plan) => {
            let actions: Vec<String> = plan
                .actions
                .iter()
                .flatten()
                .map(|a| a.to_string())
                .collect();
            panic!(
                "a plan where none finds them in the room: {}",
                actions.join(" ")
            );
        }
        other => panic!("neither a plan nor none: {other:?}"),
    }
}
