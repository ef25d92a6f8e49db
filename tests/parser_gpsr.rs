//! GPSR commands of every kind, in the generator's format, written over the words of
//! two arenas of the project's (`tests/corpus/gpsr/*.tsv`: Eindhoven 2024's names and
//! the boathouse's, which no code knows): each comes back as a command whose goal is
//! what its category asks, by the checker of `steward_parser::gpsr`; and `steward
//! parse --gpsr` reports the same.

mod parser_support;

use std::path::Path;
use std::time::Duration;
use steward_parser::{Context, Parser, gpsr};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The arenas and their commands.
const ARENAS: &[(&str, &str)] = &[
    (
        "scenarios/arenas/eindhoven2024.json",
        "tests/corpus/gpsr/eindhoven.tsv",
    ),
    (
        "scenarios/arenas/boathouse.json",
        "tests/corpus/gpsr/boathouse.tsv",
    ),
];

#[test]
fn every_command_of_every_kind_passes_the_checker_in_both_arenas() {
    for (arena, file) in ARENAS {
        let home = steward_core::Home::load(&root().join(arena)).expect("the arena");
        let parser = Parser::from_home(&home).expect("its parser");
        let text = std::fs::read_to_string(root().join(file)).expect("the commands");
        let commands = gpsr::read(&text).expect("the generator's format");
        let report = gpsr::run(&parser, &Context::new().speaker("operator"), &commands);
        assert_eq!(
            report.categories.len(),
            23,
            "{file}: every category of the generator's, not {:?}",
            report.categories.keys()
        );
        assert!(
            report.all.total >= 200,
            "{file}: {} commands",
            report.all.total
        );
        assert_eq!(report.all.passed, report.all.total, "{file}:\n{report}");
    }
}

#[test]
fn steward_parse_gpsr_reports_per_category() {
    let (arena, file) = ARENAS[1];
    let out = parser_support::steward(
        &["parse", "--gpsr", file, "--home", arena, "--json"],
        "",
        Duration::from_secs(120),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON document");
    assert_eq!(report["all"]["unknown"], 0, "{report}");
    assert_eq!(report["all"]["passed"], report["all"]["total"], "{report}");
    assert_eq!(report["categories"]["goToLoc"]["total"], 10, "{report}");
    // A file that is not in the generator's format is an error, not a report.
    let bad = parser_support::steward(
        &[
            "parse",
            "--gpsr",
            "tests/corpus/arena.json",
            "--home",
            arena,
        ],
        "",
        Duration::from_secs(120),
    );
    assert_eq!(
        bad.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&bad.stdout)
    );
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("expected the header"),
        "{}",
        String::from_utf8_lossy(&bad.stderr)
    );
}
