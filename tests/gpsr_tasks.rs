//! Every kind of GPSR command carried out end to end: one command of each of the 23
//! categories (the project's own corpus, `tests/corpus/gpsr/one_per_category.tsv`),
//! each in a world the referee sets up for it over the Eindhoven arena, spoken by the
//! operator, parsed, planned, acted out against the simulated robot across the real
//! bridge on loopback, and judged done by the simulator from its truth. The robot and
//! its people have no faults here (`tests/data/profiles/no_faults.json`): what could
//! fail is steward's own reasoning. With faults, the evaluation's figures say how often
//! each kind is done (`docs/evaluation.md`).
//!
//! Among them, the commands that once went wrong: a person called by name in a room
//! is where the camera then sees them, at one of its places ("follow John from the
//! coathanger"); the guests a plan supposed at a place and did not see there are not
//! there ("tell me the name of the person at the entrance"); a person met and left may
//! walk on, and what was done before a replan is not done again ("meet Hayley at the
//! couch then locate them in the kitchen").

use std::process::Command;

#[test]
fn a_command_of_every_gpsr_category_is_done_end_to_end() {
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args([
            "eval",
            "--gpsr",
            "tests/corpus/gpsr/one_per_category.tsv",
            "--home",
            "scenarios/arenas/eindhoven2024.json",
            "--profile",
            "tests/data/profiles/no_faults.json",
            "--seed",
            "1",
            "--json",
        ])
        .output()
        .expect("steward runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_str(&stdout).expect("one JSON document");
    let commands = v["commands"].as_array().expect("the commands");
    assert_eq!(commands.len(), 23, "{v}");
    let categories: std::collections::BTreeSet<&str> = commands
        .iter()
        .filter_map(|c| c["category"].as_str())
        .collect();
    assert_eq!(categories.len(), 23, "one command of each category");
    let failed: Vec<String> = commands
        .iter()
        .filter(|c| c["done"] != true)
        .map(|c| format!("{}: {}: {}", c["category"], c["text"], c["failure"]))
        .collect();
    assert!(failed.is_empty(), "not done:\n{}", failed.join("\n"));
    for c in commands {
        assert!(c["actions"].as_u64().unwrap_or(0) >= 1, "{c}");
    }
}
