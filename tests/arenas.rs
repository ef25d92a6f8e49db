//! The arenas of `scenarios/arenas/` end to end through the binary. In each, a person
//! and a kind read from the arena file itself (so that this test names no word of any
//! arena) make a bring-me command that the parser reads from the arena's own names and
//! `steward plan --home` plans; and a scripted conversation in the boathouse, with its
//! world file, serves one on the simulated robot.

mod parser_support;
mod process;

use process::Steward;
use std::time::Duration;
use steward_core::Home;

const ARENAS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/arenas");
const WAIT: Duration = Duration::from_secs(120);

/// Every arena file (not the world files beside them), as a path from the root.
fn arenas() -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(ARENAS)
        .expect("scenarios/arenas")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".json") && !n.ends_with("_world.json"))
        .map(|n| format!("scenarios/arenas/{n}"))
        .collect();
    out.sort();
    assert!(out.len() >= 2, "{out:?}");
    out
}

fn load(path: &str) -> Home {
    let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    Home::load(&full).unwrap_or_else(|e| panic!("{e}"))
}

fn run(args: &[&str]) -> String {
    let out = parser_support::steward(args, "", WAIT);
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "steward {args:?}: {stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

/// A person of the arena asks for a thing of each of a few of its kinds: the parser
/// makes the goal of the arena's symbols, and the plan ends handing an instance of that
/// kind to that person.
#[test]
fn a_bring_me_command_in_every_arena_is_read_and_planned() {
    for path in arenas() {
        let home = load(&path);
        let person = &home.people[0];
        let name = &person.names[0];
        // The first kind and the last, of different categories in either arena.
        for kind in [&home.kinds[0], &home.kinds[home.kinds.len() - 1]] {
            let text = format!("bring me a {}", kind.names[0]);
            let parsed = run(&["parse", "--json", "--home", &path, "--speaker", name, &text]);
            let v: serde_json::Value = serde_json::from_str(parsed.trim()).expect("JSON");
            let goal = format!("obtained(O,{},maxstep), {}(O).", person.id, kind.id);
            assert_eq!(v["asp"][0], format!("goal(1) :- {goal}"), "{path}: {text}");

            let goal = format!("obtained(O,{}), {}(O)", person.id, kind.id);
            let plan = run(&["plan", "--json", "--home", &path, "--goal", &goal]);
            let v: serde_json::Value = serde_json::from_str(&plan).expect("JSON");
            let actions = v["actions"].as_array().expect("actions");
            let last = actions.last().and_then(|a| a["action"].as_str());
            let handed = kind
                .instances
                .iter()
                .any(|i| last == Some(format!("handover({i},{})", person.id).as_str()));
            assert!(handed, "{path}: {goal}: {plan}");
        }
    }
}

/// A place to go that is no placement is a place of the plan, and of the parser.
#[test]
fn the_robot_goes_to_a_place_that_is_not_a_placement() {
    for path in arenas() {
        let home = load(&path);
        let w = home
            .waypoints()
            .find(|w| w.id != home.robot.start)
            .expect("a place to go");
        let text = format!("go to the {}", w.names[0]);
        let parsed = run(&["parse", "--json", "--home", &path, &text]);
        assert!(
            parsed.contains(&format!("roboloc({},maxstep)", w.id)),
            "{path}: {parsed}"
        );
        let goal = format!("roboloc({})", w.id);
        let plan = run(&["plan", "--json", "--home", &path, "--goal", &goal]);
        assert!(
            plan.contains(&format!("moveto({})", w.id)),
            "{path}: {plan}"
        );
    }
}

/// The boathouse, with its world file: the simulated robot's people answer, and the
/// order is served from where the world says the thing is.
#[test]
fn an_order_is_served_in_the_boathouse_with_its_world() {
    let home = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/arenas/boathouse.json"
    );
    let world = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/arenas/boathouse_world.json"
    );
    let args = [
        "--home",
        home,
        "--world",
        world,
        "--sim-answers",
        "--speaker",
        "Ines",
    ];
    let mut chat = Steward::start(&args);
    chat.send("bring me a lime");
    chat.wait_for("robot: Here is your lime, Ines.", WAIT);
    chat.send(":world");
    chat.close_input();
    let status = chat.wait_exit(WAIT);
    assert!(status.success(), "{status}:\n{}", chat.text());
    let t = chat.text();
    assert!(t.contains("ines got lime_"), "{t}");
}

/// The Eindhoven arena holds the facts it was written from, by their numbers: four
/// rooms; sixteen locations, nine of them placements, and the instruction point; seven
/// categories, each kept on a placement; thirty-nine kinds; eighteen people.
#[test]
fn the_eindhoven_arena_has_the_numbers_of_its_facts() {
    let home = load("scenarios/arenas/eindhoven2024.json");
    assert_eq!(home.rooms.len(), 4);
    assert_eq!(home.locations.len(), 16 + 1);
    assert_eq!(home.placements().count(), 9);
    assert_eq!(home.categories.len(), 7);
    assert!(home.categories.iter().all(|c| c.placement.is_some()));
    assert_eq!(home.kinds.len(), 39);
    assert_eq!(home.people.len(), 18);
    assert!(home.guests);
    assert!(
        home.location(&home.robot.start)
            .is_some_and(|l| !l.placement)
    );
    assert!(
        home.about.iter().any(|a| a.contains("floor plan")),
        "the file says what is invented"
    );
}
