//! The parser and the reasoner agree: every goal and every fact the corpus records
//! (`tests/corpus/*.txt`, which `parser_corpus` checks the parser still produces) is
//! read by the reasoner's goal and fact readers over the same home; and commands
//! parsed from English plan, end to end, with the real clingo. The goals in the GPSR
//! laws' names (`steward_parser::domain::GPSR_FLUENTS`: people, talk, counting) are
//! for those laws, not the serve-drink ones, and are left to their own tests.

mod parser_support;

use std::path::{Path, PathBuf};
use std::time::Duration;
use steward_core::home::Home;
use steward_parser::{Context, Parser, Utterance};
use steward_reasoner::asp::Term;
use steward_reasoner::domain::serve_drink;
use steward_reasoner::focus::focus;
use steward_reasoner::goal::{Goal, parse_facts};
use steward_reasoner::planner::{Limits, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus")
}

/// Whether a goal rule uses a fluent of the GPSR laws, which `serve_drink.bc` lacks.
fn in_gpsr_names(goal: &str) -> bool {
    goal.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .any(|word| {
            steward_parser::domain::GPSR_FLUENTS
                .iter()
                .any(|f| f.name == word)
        })
}

/// The recorded ASP of a corpus file: its home and its goals (two rules each) and
/// facts, the goals in the serve-drink laws' names only. Facts about an `@instance` symbol are left out: those symbols stand for the
/// executive's own instances (`coke2`), which a bare home does not have.
fn recorded(path: &Path) -> (Option<String>, Vec<String>, Vec<String>) {
    let text = std::fs::read_to_string(path).expect("corpus file");
    let home = text
        .lines()
        .find_map(|l| l.strip_prefix("@home ").map(|h| h.trim().to_string()));
    let mut goals = Vec::new();
    let mut facts = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut instances: Vec<String> = Vec::new();
    for (k, line) in lines.iter().enumerate() {
        if let Some(i) = line.strip_prefix("@instance ") {
            match i.trim().split_once('=') {
                Some((_, symbol)) => instances.push(format!("({symbol},")),
                None => instances.clear(),
            }
        } else if line.starts_with("goal(") && !in_gpsr_names(line) {
            let next = lines.get(k + 1).copied().unwrap_or_default();
            goals.push(format!("{line}\n{next}"));
        } else if (line.starts_with("believeobjloc(")
            || line.starts_with("-believeobjloc(")
            || line.starts_with("needsearch("))
            && !instances.iter().any(|i| line.contains(i.as_str()))
        {
            facts.push(line.to_string());
        }
    }
    (home, goals, facts)
}

#[test]
fn the_reasoner_reads_every_goal_and_fact_of_the_corpus() {
    let mut goals_read = 0;
    let mut facts_read = 0;
    let mut files: Vec<PathBuf> = std::fs::read_dir(corpus_dir())
        .expect("tests/corpus")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    files.sort();
    for file in files {
        let (home, goals, facts) = recorded(&file);
        let home = match home {
            Some(h) => Home::load(&corpus_dir().join(h)).expect("the corpus home is a home"),
            None => Home::paper(),
        };
        let d = serve_drink(&home, None).expect("the domain over the home");
        for g in goals {
            Goal::parse(&g, &d)
                .unwrap_or_else(|e| panic!("{}: the reasoner refuses\n{g}\n{e}", file.display()));
            goals_read += 1;
        }
        for f in facts {
            parse_facts(&f, &d)
                .unwrap_or_else(|e| panic!("{}: the reasoner refuses {f}: {e}", file.display()));
            facts_read += 1;
        }
    }
    assert!(goals_read >= 150, "only {goals_read} goals");
    assert!(facts_read >= 80, "only {facts_read} facts");
}

/// Every goal the parser writes for the corpus plans to an outcome, and every plan found
/// passed its replay: `Planner::plan` checks each plan it finds and returns a
/// `PlanError::Unsound` for one that does not reach its goal, which fails this test.
#[test]
fn every_goal_of_the_corpus_plans_and_every_plan_replays() {
    let mut planned = 0;
    let mut files: Vec<PathBuf> = std::fs::read_dir(corpus_dir())
        .expect("tests/corpus")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    files.sort();
    for file in files {
        let (home, goals, _) = recorded(&file);
        let home = match home {
            Some(h) => Home::load(&corpus_dir().join(h)).expect("the corpus home is a home"),
            None => Home::paper(),
        };
        let d = serve_drink(&home, None).expect("the domain over the home");
        let mut start = State::initial(&d);
        start.set(Term::sym("roboloc"), Term::sym(home.robot.start.clone()));
        for g in goals {
            let goal = Goal::parse(&g, &d).expect("read by the test above");
            let f = focus(&d, &goal, &start);
            let (mut p, id) = Planner::for_target(&f.description, &translate(&f.description), goal)
                .unwrap_or_else(|e| panic!("{}: {g}: {e}", file.display()));
            let limits = Limits {
                budget: Duration::from_secs(60),
                ..Limits::default()
            };
            p.plan(id, &f.state, &limits)
                .unwrap_or_else(|e| panic!("{}: {g}: {e}", file.display()));
            planned += 1;
        }
    }
    assert!(planned >= 150, "only {planned} goals planned");
}

/// `steward plan --json --goal G --fact F...`, failing the test past 120 s.
fn plan(goal: &str, facts: &[&str]) -> serde_json::Value {
    let mut args = vec!["plan", "--json", "--goal", goal];
    for f in facts {
        args.extend(["--fact", f]);
    }
    let out = parser_support::steward(&args, "", Duration::from_secs(120));
    let stdout = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(&stdout).unwrap_or_else(|e| {
        panic!(
            "{goal}: {e}\n{stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

/// Commands as people say them, what the robot knows, the plan's last action, and an
/// action the plan must take.
#[test]
fn commands_parsed_from_english_plan_with_clingo() {
    let parser = Parser::default_home().expect("parser");
    let alice = Context::new().speaker("alice");
    for (text, facts, last, some) in [
        (
            "Please bring me Pepsi.",
            &[][..],
            "handover(pepsi1,alice)",
            "fetch(pepsi1)",
        ),
        (
            "Bring me a coke from the side table",
            &[],
            "handover(coke1,alice)",
            "moveto(sidetable1)",
        ),
        (
            "find a coke in the kitchen then grasp it and bring it to Bob",
            &[],
            "handover(coke1,bob)",
            "checkdistance(coke1)",
        ),
        // Where the water is is a possible world: the plan assumes it is on the table
        // already and asks to be sure; an answer that says otherwise makes a replan.
        (
            "put the water on the dining table",
            &[],
            "askobjloc(water1,alice)",
            "askobjloc(water1,alice)",
        ),
        (
            "go to the kitchen",
            &[],
            "moveto(kitchen1)",
            "moveto(kitchen1)",
        ),
    ] {
        let i = parser.parse(text, &alice);
        let Utterance::Command { .. } = i.utterance else {
            panic!("{text}: {:?}", i.utterance);
        };
        let p = plan(&i.asp.join("\n"), facts);
        let actions: Vec<String> = p["actions"]
            .as_array()
            .unwrap_or_else(|| panic!("{text}: no plan: {p}"))
            .iter()
            .filter_map(|a| a["action"].as_str().map(str::to_string))
            .collect();
        assert_eq!(
            actions.last().map(String::as_str),
            Some(last),
            "{text}: {actions:?}"
        );
        assert!(actions.iter().any(|a| a == some), "{text}: {actions:?}");
    }
}
