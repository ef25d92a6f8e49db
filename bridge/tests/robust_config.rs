//! No configuration breaks the bridge or the simulator: the bridge configuration, the
//! fault rates and the fault schedules of the repository and of `docs/protocol.md`,
//! mutated as text and as documents, are read or refused with an error at a line and
//! column or at a path; and a simulator made of a mutated home, fault rates and
//! schedule that were read runs any requests, answering each at most once, within a
//! time limit.

mod common;

use proptest::prelude::*;
use proptest::sample::Index;
use steward_bridge::sim::{FaultRates, Output, Schedule, Sim, SimConfig};
use steward_bridge::{BridgeConfig, BridgeError};
use steward_core::DataError;
use steward_core::World;
use steward_core::home::Home;
use steward_testkit::{CASE_LIMIT, config, json_mutated, mutated, seeds, within};

/// Pieces of JSON to insert into the text.
const PIECES: &[&str] = &[
    "{", "}", "[", "]", ",", ":", "\"", "null", "1e999", "-", "0", " ", "\n",
];

/// Strings to put into a document: endpoints and prefixes of every wrong form, names
/// of the home and not of it, what a path or a pattern treats specially.
const STRINGS: &[&str] = &[
    "",
    " ",
    "tcp/127.0.0.1:7447",
    "tcp/[::1]:7447",
    "tcp/localhost:0",
    "tcp/127.0.0.1:99999",
    "udp/127.0.0.1:7447",
    "tcp/127.0.0.1",
    "tcp/:7447",
    "tcp/127.0.0.1:7447?a=b#c=d",
    "tcp/",
    "/",
    "a/*",
    "a/**",
    "a//b",
    "$*",
    "#",
    "?",
    "é",
    "steward/robot1",
    "peer",
    "client",
    "router",
    "*",
    "pepsi",
    "pepsi1",
    "alice",
    "endtable1",
    "kitchen1",
    "cabinet1_plane2",
    "unicorn",
    "fetch",
    "moveto",
    "handover",
    "start",
    "middle",
    "end",
    "never",
    "precise",
    "unknown",
    "failed",
    "succeeded",
];

/// Where a syntax error says it is must be in the text.
fn assert_in_text(line: usize, column: usize, text: &str, e: &dyn std::fmt::Display) {
    let lines: Vec<&str> = text.split('\n').collect();
    assert!(
        line >= 1 && line <= lines.len(),
        "line {line} of {}: {e}",
        lines.len()
    );
    let width = lines[line - 1].chars().count();
    assert!(
        column >= 1 && column <= width + 1,
        "column {column} of a line of {width}: {e}"
    );
}

fn check_load_error(e: &DataError, text: &str) {
    match e {
        DataError::Syntax { line, column, .. } => assert_in_text(*line, *column, text, e),
        DataError::Invalid { at, message, .. } => {
            assert!(!at.is_empty() && !message.trim().is_empty(), "{e}");
        }
        DataError::Version { .. } => assert!(e.to_string().contains("version"), "{e}"),
        other => panic!("a text in memory is not read from a file: {other}"),
    }
}

fn bridge_seeds() -> Vec<String> {
    let mut out: Vec<String> = seeds::protocol_examples()
        .into_iter()
        .filter(|e| e.contains("\"prefix\""))
        .collect();
    out.push(serde_json::to_string_pretty(&BridgeConfig::default()).expect("JSON"));
    out
}

fn check_bridge_config(text: String) {
    let t = text.clone();
    match within(CASE_LIMIT, "bridge configuration", move || {
        BridgeConfig::parse(&t, "c.json")
    }) {
        Ok(c) => {
            assert_eq!(c.check(), Ok(()));
            assert!(c.keys().is_ok());
        }
        Err(e @ BridgeError::Config(DataError::Syntax { line, column, .. })) => {
            assert_in_text(line, column, &text, &e);
        }
        Err(BridgeError::Config(DataError::Invalid { at, message, .. })) => {
            assert!(at == "endpoints" || at == "prefix", "{at}: {message}");
        }
        Err(other) => panic!("not an error of a configuration's text: {other}"),
    }
}

fn fault_seeds() -> Vec<String> {
    let mut out = seeds::texts(&seeds::faults());
    out.extend(
        seeds::protocol_examples()
            .into_iter()
            .filter(|e| e.contains("\"vision\"")),
    );
    out
}

fn check_faults(text: String) -> Option<FaultRates> {
    let t = text.clone();
    match within(CASE_LIMIT, "fault rates", move || {
        FaultRates::parse(&t, "f.json")
    }) {
        Ok(rates) => {
            assert_eq!(rates.check("f.json"), Ok(()));
            Some(rates)
        }
        Err(e) => {
            check_load_error(&e, &text);
            None
        }
    }
}

fn schedule_seeds() -> Vec<String> {
    let mut out = seeds::texts(&seeds::schedules());
    out.extend(
        seeds::protocol_examples()
            .into_iter()
            .filter(|e| e.contains("\"rules\"")),
    );
    out
}

fn check_schedule(text: String, home: &Home, world: &World) -> Option<Schedule> {
    let (t, h, w) = (text.clone(), home.clone(), world.clone());
    match within(CASE_LIMIT, "schedule", move || {
        Schedule::parse(&t, "s.json", &h, &w)
    }) {
        Ok(s) => {
            assert_eq!(s.check("s.json", home, world), Ok(()));
            Some(s)
        }
        Err(e) => {
            check_load_error(&e, &text);
            None
        }
    }
}

/// The actions of the serve-drink domain, and some that are not.
const ACTIONS: &[&str] = &[
    "askorder",
    "askobjloc",
    "moveto",
    "detplane",
    "setlifterheight",
    "checkdistance",
    "adjustpose",
    "adjustgotopose",
    "fetch",
    "liftup",
    "stepback",
    "putinbasket",
    "putdown",
    "handover",
    "fly",
    "",
];

/// Requests made of a home's own symbols, so that they get past the simulator's checks.
fn requests(
    home: &Home,
    world: &World,
    picks: &[(Index, Index, Index, bool)],
) -> Vec<(String, Vec<String>, Option<String>)> {
    let mut symbols: Vec<String> = home.rooms.iter().map(|r| r.id.clone()).collect();
    symbols.extend(home.locations.iter().map(|f| f.id.clone()));
    symbols.extend(home.people.iter().map(|p| p.id.clone()));
    symbols.extend(home.planes().map(|(p, _, _)| p));
    symbols.extend(home.instances().map(|(i, _)| i.to_string()));
    symbols.extend(world.objects.iter().map(|o| o.id.clone()));
    symbols.push("nothing".into());
    let kinds: Vec<String> = home.kinds.iter().map(|k| k.id.clone()).collect();
    picks
        .iter()
        .map(|(a, x, y, about)| {
            let action = ACTIONS[a.index(ACTIONS.len())].to_string();
            let args = vec![
                symbols[x.index(symbols.len())].clone(),
                symbols[y.index(symbols.len())].clone(),
            ];
            let kind = (*about && !kinds.is_empty()).then(|| kinds[x.index(kinds.len())].clone());
            (action, args, kind)
        })
        .collect()
}

/// A simulator of what was read runs the requests: each gets at most one result, and
/// every step ends.
fn run_sim(
    home: Home,
    world: World,
    faults: FaultRates,
    schedule: Schedule,
    picks: Vec<(Index, Index, Index, bool)>,
) {
    let config = SimConfig {
        home: home.clone(),
        world: world.clone(),
        faults,
        schedule,
        ..SimConfig::default()
    };
    let Ok(mut sim) = Sim::new(&config) else {
        return;
    };
    let requests = requests(&home, &world, &picks);
    within(CASE_LIMIT, "the simulator", move || {
        for (action, args, kind) in requests {
            let args: Vec<&str> = args
                .iter()
                .map(String::as_str)
                .take(if action == "askobjloc" { 2 } else { 1 })
                .collect();
            let mut r = common::request(&action, &args);
            if let Some(kind) = &kind {
                r = common::about(r, kind, None);
            }
            let id = r.id;
            let mut outputs = sim.start(r);
            outputs.extend(sim.run_to_end(20_000));
            let results = outputs
                .iter()
                .filter(|o| matches!(o, Output::Result(r) if r.id == id))
                .count();
            assert!(results <= 1, "{results} results for {action}");
            if sim.busy() {
                // An action the simulated robot takes too long over is cancelled, as
                // the executive would; then it is answered.
                sim.cancel(id);
                sim.run_to_end(20_000);
            }
        }
    });
}

fn home_seeds() -> Vec<String> {
    seeds::texts(&seeds::homes())
}

/// An arena as read, and its world: the one its file carries, or one made from it.
fn read_home(text: &str) -> Option<(Home, World)> {
    let (home, world) = Home::read(text, "h.json").ok()?;
    let world = world.unwrap_or_else(|| World::generate(&home, 1));
    Some((home, world))
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn mutated_bridge_configurations_read_or_say_where(text in mutated(bridge_seeds(), PIECES)) {
        check_bridge_config(text);
    }

    #[test]
    fn mutated_bridge_configuration_documents_read_or_say_where(text in json_mutated(bridge_seeds(), STRINGS)) {
        check_bridge_config(text);
    }

    #[test]
    fn mutated_fault_rates_read_or_say_where(text in mutated(fault_seeds(), PIECES)) {
        check_faults(text);
    }

    #[test]
    fn mutated_fault_rate_documents_read_or_say_where(text in json_mutated(fault_seeds(), STRINGS)) {
        check_faults(text);
    }

    #[test]
    fn mutated_schedules_read_or_say_where(text in mutated(schedule_seeds(), PIECES)) {
        check_schedule(text, &Home::paper(), &World::paper());
    }

    #[test]
    fn mutated_schedule_documents_read_or_say_where(text in json_mutated(schedule_seeds(), STRINGS)) {
        check_schedule(text, &Home::paper(), &World::paper());
    }
}

proptest! {
    #![proptest_config(config(24))]

    /// A mutated home, fault rates and schedule, each as read: the simulator they make
    /// runs any requests of the home's symbols.
    #[test]
    fn a_simulator_of_mutated_files_runs_any_requests(
        home in json_mutated(home_seeds(), STRINGS),
        faults in json_mutated(fault_seeds(), STRINGS),
        schedule in json_mutated(schedule_seeds(), STRINGS),
        picks in prop::collection::vec((any::<Index>(), any::<Index>(), any::<Index>(), any::<bool>()), 1..24),
    ) {
        let (home, world) = read_home(&home).unwrap_or_else(|| (Home::paper(), World::paper()));
        let faults = check_faults(faults).unwrap_or_default();
        let schedule = check_schedule(schedule, &home, &world).unwrap_or_default();
        run_sim(home, world, faults, schedule, picks);
    }
}

/// The seeds themselves read.
#[test]
fn every_configuration_of_the_repository_reads() {
    for text in bridge_seeds() {
        BridgeConfig::parse(&text, "c.json").unwrap_or_else(|e| panic!("{e}\n{text}"));
    }
    for text in fault_seeds() {
        assert!(check_faults(text.clone()).is_some(), "{text}");
    }
    let homes: Vec<(Home, World)> = home_seeds()
        .iter()
        .map(|t| read_home(t).expect("a home of the repository"))
        .collect();
    for seed in seeds::schedules() {
        assert!(
            homes
                .iter()
                .any(|(h, w)| Schedule::parse(&seed.text, "s.json", h, w).is_ok()),
            "{} reads with none of the homes",
            seed.name
        );
    }
}
