//! `docs/protocol.md` is data too: every JSON example on the page reads as the message
//! or file it shows, in the version this build writes, and its tables of actions name
//! every action of the laws steward ships with the laws' number of arguments, so the
//! page cannot drift from the code. (The page's Python robot is run, as printed, by
//! `python_robot.rs`.)

use steward_bridge::BridgeConfig;
use steward_bridge::sim::{FaultRates, Schedule, World};
use steward_bridge::wire::convert::{
    heard_from_wire, percept_from_wire, progress_from_wire, report_from_wire, request_from_wire,
    state_from_wire,
};
use steward_bridge::wire::{
    self, CancelMsg, HeardMsg, PerceptMsg, ProgressMsg, RequestMsg, ResultMsg, SayMsg, StateMsg,
};

use steward_core::home::Home;

fn page() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/protocol.md");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The ```json blocks of the page that hold one JSON value each.
fn examples(page: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in page.lines() {
        match (&mut current, line.trim_start()) {
            (None, "```json") => current = Some(String::new()),
            (Some(block), "```") => {
                if serde_json::from_str::<serde_json::Value>(block).is_ok() {
                    blocks.push(block.clone());
                }
                current = None;
            }
            (Some(block), _) => {
                block.push_str(line);
                block.push('\n');
            }
            (None, _) => {}
        }
    }
    blocks
}

/// What an example reads as, if anything.
fn reads_as(text: &str) -> Option<&'static str> {
    let b = text.as_bytes();
    let home = Home::paper();
    let value: serde_json::Value = serde_json::from_str(text).ok()?;
    if let Some(v) = value.get("v") {
        // The page shows the version this build writes, not one it merely reads.
        if v.as_u64() != Some(u64::from(wire::WIRE_VERSION)) {
            return None;
        }
        if value.get("action").is_some() {
            return wire::decode::<RequestMsg>(b)
                .ok()
                .and_then(|m| request_from_wire(m).ok())
                .map(|_| "request");
        }
        if value.get("outcome").is_some() {
            return wire::decode::<ResultMsg>(b)
                .ok()
                .and_then(|m| report_from_wire(m).ok())
                .map(|_| "result");
        }
        if value.get("robot").is_some() {
            #[derive(serde::Deserialize)]
            struct WorldMsg {
                #[serde(flatten)]
                _world: World,
            }
            return serde_json::from_str::<WorldMsg>(text).ok().map(|_| "world");
        }
        if value.get("left_s").is_some() {
            return wire::decode::<ProgressMsg>(b)
                .ok()
                .and_then(|m| progress_from_wire(m).ok())
                .map(|_| "progress");
        }
        if value.get("handed").is_some() {
            return wire::decode::<StateMsg>(b)
                .ok()
                .and_then(|m| state_from_wire(m).ok())
                .map(|_| "state");
        }
        if value.get("camera").is_some() {
            return wire::decode::<PerceptMsg>(b)
                .ok()
                .and_then(|m| percept_from_wire(m.body).ok())
                .map(|_| "percept");
        }
        if value.get("speaker").is_some() {
            return wire::decode::<HeardMsg>(b)
                .ok()
                .and_then(|m| heard_from_wire(m).ok())
                .map(|_| "heard");
        }
        if value.get("text").is_some() {
            return wire::decode::<SayMsg>(b).ok().map(|_| "say");
        }
        return wire::decode::<CancelMsg>(b).ok().map(|_| "cancel");
    }
    if value.get("rules").is_some() {
        return Schedule::parse(text, "protocol.md", &home, &steward_core::World::paper())
            .ok()
            .map(|_| "schedule");
    }
    if value.get("version").is_some() {
        return FaultRates::parse(text, "protocol.md")
            .ok()
            .map(|_| "faults");
    }
    if value.get("prefix").is_some() {
        return BridgeConfig::parse(text, "protocol.md")
            .ok()
            .map(|_| "bridge configuration");
    }
    None
}

#[test]
fn every_json_example_of_the_protocol_page_reads_as_what_it_shows() {
    let page = page();
    let mut kinds = std::collections::BTreeSet::new();
    for example in examples(&page) {
        match reads_as(&example) {
            Some(kind) => {
                kinds.insert(kind);
            }
            None => panic!("an example of docs/protocol.md does not read:\n{example}"),
        }
    }
    for kind in [
        "request",
        "cancel",
        "say",
        "result",
        "progress",
        "percept",
        "heard",
        "state",
        "world",
        "faults",
        "schedule",
        "bridge configuration",
    ] {
        assert!(kinds.contains(kind), "docs/protocol.md shows no {kind}");
    }
}

#[test]
fn every_effect_in_the_effects_table_reads_as_a_schedule_effect() {
    let page = page();
    let table = page
        .split("**Effects.**")
        .nth(1)
        .expect("the page has an Effects paragraph");
    let mut seen = 0;
    for line in table.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.split(" | ").collect();
        let Some(example) = cells.get(1).map(|c| c.trim().trim_matches('`')) else {
            continue;
        };
        if !example.starts_with('{') {
            continue;
        }
        let text = format!(
            r#"{{"version": 1, "rules": [{{"when": {{"handovers": 1}}, "then": [{example}]}}]}}"#
        );
        if let Err(e) = Schedule::parse(
            &text,
            "protocol.md",
            &Home::paper(),
            &steward_core::World::paper(),
        ) {
            panic!("the effect example {example} does not read: {e}");
        }
        seen += 1;
    }
    assert!(seen >= 13, "only {seen} effect examples found");
}

/// The actions a BC file declares, with their number of arguments.
fn declared_actions(file: &str) -> Vec<(String, usize)> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../reasoner/domains")
        .join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .filter_map(|line| {
            let (head, kind) = line.split_once("::")?;
            if !kind
                .trim()
                .trim_end_matches([';', '.'])
                .trim()
                .ends_with("action")
            {
                return None;
            }
            let head = head.trim();
            Some(match head.split_once('(') {
                Some((name, args)) => (name.to_string(), args.split(',').count()),
                None => (head.to_string(), 0),
            })
        })
        .collect()
}

/// How many arguments a table's cell lists: its parts separated by commas outside
/// parentheses ("person, look (a gesture, posture or `dress(c,g)`), site" is three).
fn argument_count(cell: &str) -> usize {
    if cell.trim().is_empty() {
        return 0;
    }
    let mut depth = 0;
    let mut count = 1;
    for c in cell.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => count += 1,
            _ => {}
        }
    }
    count
}

#[test]
fn the_action_tables_name_every_action_of_the_laws_with_its_arguments() {
    let page = page();
    let section = page
        .split("## The actions")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .expect("the page has a section on the actions");
    let mut documented: Vec<(String, usize)> = Vec::new();
    for line in section.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let name = cells[1].trim_matches('`').to_string();
        documented.push((name, argument_count(cells.get(2).copied().unwrap_or(""))));
    }
    let laws: Vec<(String, usize)> = ["serve_drink.bc", "gpsr.bc"]
        .iter()
        .flat_map(|f| declared_actions(f))
        .collect();
    assert!(laws.len() >= 27, "only {} actions declared", laws.len());
    for (name, arity) in &laws {
        assert!(
            documented.contains(&(name.clone(), *arity)),
            "docs/protocol.md has no row for {name} with {arity} argument(s); it has {documented:?}"
        );
    }
}
