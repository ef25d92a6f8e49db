//! Every command reads a home with the same strict reader, and blames the home for what
//! is wrong with it. `steward parse --home` once accepted homes that `plan`, `compile`
//! and `chat` refused (an unknown field, a field given twice); a home without rooms
//! was blamed on the laws ("serve_drink.bc: the laws contradict themselves"); a pose at
//! 1.797e308 was accepted, and invalid UTF-8 had no place.

mod parser_support;

use std::time::Duration;
use steward_core::home::DEFAULT_HOME;

const WAIT: Duration = Duration::from_secs(120);

/// The paper's home with `from` replaced once by `to`, as bytes.
fn paper_with(from: &str, to: &str) -> Vec<u8> {
    assert!(DEFAULT_HOME.contains(from), "{from}");
    DEFAULT_HOME.replacen(from, to, 1).into_bytes()
}

/// Broken homes, each with what every command must say of it.
fn broken() -> Vec<(&'static str, Vec<u8>, &'static str)> {
    let mut not_text = paper_with("\"names\": [\"kitchen\"]", "\"names\": [\"kit\u{1}chen\"]");
    let marked = not_text.iter().position(|b| *b == 1).expect("marked");
    not_text[marked] = 0xff;
    let mut doc: serde_json::Value = serde_json::from_str(DEFAULT_HOME).expect("JSON");
    // No rooms, so no furniture in them, nor things on it.
    for section in ["rooms", "furniture", "objects"] {
        doc[section] = serde_json::json!([]);
    }
    let without_rooms = doc.to_string();
    vec![
        (
            "unknown_field.json",
            paper_with("\"version\": 1,", "\"version\": 1, \"colour\": \"blue\","),
            "unknown field `colour`",
        ),
        (
            "field_twice.json",
            paper_with("\"version\": 1,", "\"version\": 1, \"name\": \"x\","),
            "duplicate field `name`",
        ),
        (
            "far_pose.json",
            paper_with("\"x\": 6.5, \"y\": 2.0", "\"x\": 1.797e308, \"y\": 2.0"),
            "furniture[0].pose.x: 1.797e308 is outside the arena",
        ),
        (
            "no_rooms.json",
            without_rooms.into_bytes(),
            "rooms: the home has no rooms",
        ),
        ("not_text.json", not_text, "not UTF-8 text: byte"),
    ]
}

#[test]
fn every_command_refuses_a_broken_home_with_the_same_error_naming_the_home() {
    let dir = tempfile::tempdir().expect("a directory");
    for (name, bytes, said) in broken() {
        let path = dir.path().join(name);
        std::fs::write(&path, &bytes).expect("written");
        let home = path.display().to_string();
        let commands: [&[&str]; 4] = [
            &["parse", "--home", &home, "bring me a pepsi"],
            &[
                "plan",
                "--home",
                &home,
                "--goal",
                "obtained(O,alice), pepsi(O)",
            ],
            &[
                "compile",
                "reasoner/domains/serve_drink.bc",
                "--home",
                &home,
            ],
            &["chat", "--home", &home],
        ];
        for args in commands {
            let out = parser_support::steward(args, "", WAIT);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
            assert!(err.contains(said), "{args:?}: {err}");
            assert!(
                err.contains(&home),
                "{args:?} does not name the home: {err}"
            );
            assert!(
                !err.contains("contradict"),
                "{args:?} blames the laws: {err}"
            );
        }
    }
}

#[test]
fn parse_reads_the_built_in_home_by_the_name_every_command_gives_it() {
    let out = parser_support::steward(
        &[
            "parse",
            "--home",
            "paper",
            "--speaker",
            "alice",
            "bring me a pepsi",
        ],
        "",
        WAIT,
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("bring(a(pepsi), me)"), "{stdout}");
}
