//! The simulated robot's faults: each effect of the fault schedule, the random fault
//! rates, and determinism under a seed (the same seed, the same run).

mod common;

use common::*;
use std::path::Path;
use steward_bridge::sim::world::Whereabouts;
use steward_bridge::sim::{FaultRates, Output, Schedule, Sim, SimConfig};
use steward_core::World;
use steward_core::home::Home;
use steward_core::robot::{Heard, Outcome};

fn scheduled(rules: &str) -> Sim {
    let text = format!(r#"{{"version": 1, "rules": [{rules}]}}"#);
    let schedule =
        Schedule::parse(&text, "test schedule", &Home::paper(), &World::paper()).unwrap();
    Sim::new(&SimConfig {
        schedule,
        ..SimConfig::default()
    })
    .unwrap()
}

fn with_rates(rates: &str) -> Sim {
    let faults =
        FaultRates::parse(&format!(r#"{{"version": 1, {rates}}}"#), "test faults").unwrap();
    Sim::new(&SimConfig {
        faults,
        ..SimConfig::default()
    })
    .unwrap()
}

fn heard(outputs: &[Output]) -> Vec<Heard> {
    outputs
        .iter()
        .filter_map(|o| match o {
            Output::Heard(h) => Some(h.clone()),
            _ => None,
        })
        .collect()
}

/// The labels of the things seen near the camera (on the furniture the robot stands
/// at, not across the room), sorted.
fn labels(report: &steward_core::robot::ActionReport) -> Vec<String> {
    let near = |o: &&steward_core::robot::SeenObject| o.position.x.hypot(o.position.y) < 1.5;
    let mut l: Vec<String> = report
        .percept
        .iter()
        .flat_map(|p| p.objects.iter().filter(near).map(|o| o.label.clone()))
        .collect();
    l.sort();
    l
}

/// Asks `person` (after driving there) where a `kind` is; what they answered.
fn ask(sim: &mut Sim, kind: &str, person: &str) -> Option<String> {
    if sim.world().robot.place != person {
        succeeded(sim, request("moveto", &[person]));
    }
    let (_, outputs) = succeeded(
        sim,
        about(
            request("askobjloc", &[&format!("{kind}1"), person]),
            kind,
            None,
        ),
    );
    heard(&outputs).first().map(|h| h.text.clone())
}

/// Fetches a `kind` at `furniture` into the basket.
fn pick(sim: &mut Sim, furniture: &str, kind: &str) {
    let report = look(sim, furniture, kind);
    let (at, _) = sighting(report.percept.as_ref().unwrap(), kind)
        .unwrap_or_else(|| panic!("a {kind} is seen"));
    let thing = format!("{kind}1");
    succeeded(sim, about(request("fetch", &[&thing]), kind, Some(at)));
    succeeded(sim, request("liftup", &[]));
    succeeded(sim, request("stepback", &[]));
    succeeded(sim, about(request("putinbasket", &[&thing]), kind, None));
}

fn serve(sim: &mut Sim, furniture: &str, kind: &str, person: &str) {
    pick(sim, furniture, kind);
    succeeded(sim, request("moveto", &[person]));
    succeeded(
        sim,
        about(
            request("handover", &[&format!("{kind}1"), person]),
            kind,
            None,
        ),
    );
}

#[test]
fn misname_makes_vision_take_the_pepsi_for_water_during_one_visit() {
    // Scenario 1 of the paper: on the end table both drinks look like water.
    let mut sim = scheduled(
        r#"{"when": {"action": "moveto", "args": ["endtable1"], "at": "end"},
            "then": [{"misname": {"kind": "pepsi", "as": "water", "on": "endtable1"}}]}"#,
    );
    let report = look(&mut sim, "endtable1", "water");
    assert_eq!(labels(&report), ["water", "water"]);
    succeeded(&mut sim, request("moveto", &["alice"]));
    let report = look(&mut sim, "endtable1", "water");
    assert_eq!(
        labels(&report),
        ["pepsi", "water"],
        "the effect lasts one visit"
    );
}

#[test]
fn a_robot_taken_in_by_a_misname_serves_the_wrong_drink_and_the_world_says_so() {
    let mut sim = scheduled(
        r#"{"when": {"action": "moveto", "args": ["endtable1"], "at": "end"},
            "then": [{"misname": {"kind": "pepsi", "as": "water", "until": "handover"}},
                     {"miss": {"kind": "water", "until": "handover"}}]}"#,
    );
    serve(&mut sim, "endtable1", "water", "alice");
    let world = sim.world();
    let d = world.deliveries_to("alice").next().unwrap();
    assert_eq!(
        (d.kind.as_str(), d.wanted.as_deref()),
        ("pepsi", Some("water"))
    );
    assert!(!d.is_right());
    assert!(world.describe().contains("the wrong drink"));
}

#[test]
fn miss_and_hide_make_a_thing_unseen_and_checkdistance_fail() {
    let mut sim = scheduled(
        r#"{"when": {"action": "checkdistance", "args": ["water"]},
            "then": [{"miss": {"kind": "water", "on": "endtable1"}}]},
           {"when": {"action": "checkdistance", "args": ["applejuice"]},
            "then": [{"hide": {"kind": "applejuice", "range": 0.3}}]}"#,
    );
    let report = look(&mut sim, "endtable1", "water");
    assert_eq!(
        report.outcome,
        Outcome::Failed {
            reason: "no water in view".into()
        }
    );
    assert_eq!(labels(&report), ["pepsi"]);
    let report = look(&mut sim, "diningtable1", "applejuice");
    assert_eq!(
        report.outcome,
        Outcome::Failed {
            reason: "no apple juice in view".into()
        }
    );
}

#[test]
fn a_failed_grasp_is_reported_or_only_felt_by_the_pressure_sensor() {
    let mut sim = scheduled(
        r#"{"when": {"action": "fetch", "nth": 1}, "then": [{"fail_grasp": {}}]},
           {"when": {"action": "fetch", "nth": 2}, "then": [{"fail_grasp": {"report": "succeeded"}}]}"#,
    );
    look(&mut sim, "endtable1", "pepsi");
    let reason = failed(
        &mut sim,
        about(request("fetch", &["pepsi1"]), "pepsi", None),
    );
    assert_eq!(reason, "the gripper closed on nothing");
    let (report, _) = succeeded(
        &mut sim,
        about(request("fetch", &["pepsi1"]), "pepsi", None),
    );
    let hand = report.percept.unwrap().hand.unwrap();
    assert!(hand.closed && hand.pressure == 0.0, "{hand:?}");
    assert!(matches!(
        sim.world().object("pepsi_can").unwrap().location,
        Whereabouts::On { .. }
    ));
    let reason = failed(&mut sim, request("liftup", &[]));
    assert!(reason.contains("nothing in the gripper"), "{reason}");
    // The third try works.
    let (report, _) = succeeded(
        &mut sim,
        about(request("fetch", &["pepsi1"]), "pepsi", None),
    );
    assert!(report.percept.unwrap().hand.unwrap().pressure > 1.0);
}

#[test]
fn hitting_the_can_sticks_the_arm_until_unstuck() {
    // Scenario 7: the gripper hits the can and sticks in its trajectory.
    let mut sim = scheduled(
        r#"{"when": {"action": "fetch", "args": ["pepsi"]}, "then": [{"hit": {"stuck": true}}]},
           {"when": {"action": "moveto", "args": ["alice"]}, "then": [{"unstick": {}}]}"#,
    );
    look(&mut sim, "endtable1", "pepsi");
    let reason = failed(
        &mut sim,
        about(request("fetch", &["pepsi1"]), "pepsi", None),
    );
    assert_eq!(
        reason,
        "the gripper hit the can and stuck in its trajectory"
    );
    assert!(sim.world().robot.arm_stuck);
    assert_eq!(
        failed(
            &mut sim,
            about(request("fetch", &["pepsi1"]), "pepsi", None)
        ),
        "the arm is stuck"
    );
    succeeded(&mut sim, request("moveto", &["alice"]));
    assert!(!sim.world().robot.arm_stuck);
}

#[test]
fn a_thing_slips_from_the_basket_on_the_next_drive_and_the_load_cell_tells() {
    // Scenario 2: the pepsi slips out of the basket.
    let mut sim =
        scheduled(r#"{"when": {"action": "putinbasket", "at": "end"}, "then": [{"slip": {}}]}"#);
    pick(&mut sim, "endtable1", "pepsi");
    assert_eq!(sim.world().robot.basket, ["pepsi_can"]);
    let (_, outputs) = succeeded(&mut sim, request("moveto", &["alice"]));
    let loads: Vec<u32> = outputs
        .iter()
        .filter_map(|o| match o {
            Output::Percept(p) => p.basket,
            _ => None,
        })
        .collect();
    assert_eq!(loads.first(), Some(&1));
    assert_eq!(loads.last(), Some(&0));
    assert!(matches!(
        sim.world().object("pepsi_can").unwrap().location,
        Whereabouts::Floor { .. }
    ));
    let reason = failed(
        &mut sim,
        about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
    );
    assert_eq!(reason, "the basket is empty");
}

#[test]
fn a_person_moves_a_thing_during_an_order_and_after_one() {
    // Scenario 2 again: right after Bob's answer, Alice moves the pepsi away.
    let mut sim = scheduled(
        r#"{"when": {"action": "askobjloc", "args": ["pepsi", "bob"], "at": "end"},
            "then": [{"move": {"kind": "pepsi", "from": "endtable1", "to": "sidetable1"}}]},
           {"when": {"handovers": 1}, "then": [{"move": {"object": "water_bottle", "to": "diningtable1"}}]}"#,
    );
    assert_eq!(
        ask(&mut sim, "pepsi", "bob").as_deref(),
        Some("on the end table")
    );
    let report = look(&mut sim, "endtable1", "pepsi");
    assert_eq!(
        report.outcome,
        Outcome::Failed {
            reason: "no pepsi in view".into()
        }
    );
    serve(&mut sim, "sidetable1", "pepsi", "bob");
    assert!(
        matches!(&sim.world().object("water_bottle").unwrap().location,
        Whereabouts::On { furniture, .. } if furniture == "diningtable1")
    );
}

#[test]
fn answers_are_forced_by_text_or_style_and_can_be_left_to_a_person() {
    let mut sim = scheduled(
        r#"{"when": {"action": "askobjloc", "nth": 1}, "then": [{"answer": {"style": "vague"}}]},
           {"when": {"action": "askobjloc", "nth": 2}, "then": [{"answer": {"person": "alice", "style": "wrong", "furniture": "cabinet1"}}]},
           {"when": {"action": "askobjloc", "nth": 3}, "then": [{"answer": {"style": "unknown"}}]},
           {"when": {"action": "askobjloc", "nth": 4}, "then": [{"answer": {"text": "behind the sofa, I think"}}]}"#,
    );
    assert_eq!(
        ask(&mut sim, "pepsi", "alice").as_deref(),
        Some("in the dining room")
    );
    assert_eq!(
        ask(&mut sim, "coke", "alice").as_deref(),
        Some("on the cabinet")
    );
    assert_eq!(
        ask(&mut sim, "water", "alice").as_deref(),
        Some("I don't know")
    );
    assert_eq!(
        ask(&mut sim, "vitamin", "alice").as_deref(),
        Some("behind the sofa, I think")
    );
    assert_eq!(
        ask(&mut sim, "applejuice", "alice").as_deref(),
        Some("on the dining table")
    );

    let mut quiet = Sim::new(&SimConfig {
        answers: false,
        ..SimConfig::default()
    })
    .unwrap();
    assert_eq!(ask(&mut quiet, "pepsi", "alice"), None);
    assert_eq!(
        quiet.world().said.last().map(|s| s.text.as_str()),
        Some("Alice, where is the pepsi?")
    );
}

#[test]
fn fail_say_and_move_person_script_the_rest_of_a_scenario() {
    let mut sim = scheduled(
        r#"{"when": {"action": "moveto", "args": ["sidetable1"]}, "then": [{"fail": {"reason": "a chair is in the way"}}]},
           {"when": {"action": "askorder", "args": ["alice"]}, "then": [{"say": {"person": "alice", "text": "bring me a coke"}}]},
           {"when": {"action": "askorder", "args": ["alice"], "at": "end"},
            "then": [{"move_person": {"person": "bob", "pose": {"x": 2.0, "y": 5.0, "theta": 0.0}}}]}"#,
    );
    let before = sim.world().robot.pose;
    assert_eq!(
        failed(&mut sim, request("moveto", &["sidetable1"])),
        "a chair is in the way"
    );
    assert_eq!(sim.world().robot.pose, before);
    succeeded(&mut sim, request("moveto", &["alice"]));
    let (_, outputs) = succeeded(&mut sim, request("askorder", &["alice"]));
    assert_eq!(
        heard(&outputs),
        [Heard {
            speaker: Some("alice".into()),
            text: "bring me a coke".into()
        }]
    );
    succeeded(&mut sim, request("moveto", &["bob"]));
    let pose = sim.world().robot.pose;
    assert!(
        (pose.x - 2.8).abs() < 1e-6 && (pose.y - 5.0).abs() < 1e-6,
        "{pose}"
    );
    succeeded(&mut sim, request("askorder", &["bob"]));
}

#[test]
fn a_trigger_counts_matching_runs_only_after_the_handovers_it_waits_for() {
    let mut sim = scheduled(
        r#"{"when": {"action": "askobjloc", "args": ["*", "alice"], "nth": 2, "after_handovers": 1},
            "then": [{"answer": {"text": "ask Bob"}}]}"#,
    );
    assert_eq!(
        ask(&mut sim, "water", "alice").as_deref(),
        Some("on the end table")
    );
    assert_eq!(
        ask(&mut sim, "pepsi", "alice").as_deref(),
        Some("on the end table")
    );
    serve(&mut sim, "endtable1", "water", "alice");
    assert_eq!(
        ask(&mut sim, "coke", "alice").as_deref(),
        Some("on the side table"),
        "first run after the handover"
    );
    assert_eq!(
        ask(&mut sim, "vitamin", "alice").as_deref(),
        Some("ask Bob")
    );
    assert_eq!(
        ask(&mut sim, "applejuice", "alice").as_deref(),
        Some("on the dining table"),
        "it fires once"
    );
}

#[test]
fn random_fault_rates_of_one_always_happen() {
    let mut sim = with_rates(r#""grasp_fail": 1.0"#);
    look(&mut sim, "endtable1", "pepsi");
    assert_eq!(
        failed(
            &mut sim,
            about(request("fetch", &["pepsi1"]), "pepsi", None)
        ),
        "the gripper closed on nothing"
    );

    let mut sim = with_rates(r#""hit": 1.0, "hit_sticks": true"#);
    look(&mut sim, "endtable1", "pepsi");
    assert!(
        failed(
            &mut sim,
            about(request("fetch", &["pepsi1"]), "pepsi", None)
        )
        .contains("hit the can")
    );
    assert!(sim.world().robot.arm_stuck);

    let mut sim = with_rates(r#""slip": 1.0"#);
    pick(&mut sim, "endtable1", "pepsi");
    succeeded(&mut sim, request("moveto", &["alice"]));
    assert!(sim.world().robot.basket.is_empty());

    let mut sim = with_rates(r#""vision": {"misname": 1.0}"#);
    let report = look(&mut sim, "endtable1", "water");
    assert!(!labels(&report).is_empty());
    assert_ne!(labels(&report), ["pepsi", "water"], "some label is wrong");

    let mut sim = with_rates(r#""move_between_orders": 1.0"#);
    let before = sim.world().objects.clone();
    serve(&mut sim, "endtable1", "water", "alice");
    let moved = sim
        .world()
        .objects
        .iter()
        .zip(&before)
        .filter(|(a, b)| a.location != b.location && a.id != "water_bottle")
        .count();
    assert_eq!(moved, 1);

    for (odds, expected) in [
        ("\"vague\": 1.0, \"precise\": 0.0", "in the dining room"),
        ("\"unknown\": 1.0, \"precise\": 0.0", "I don't know"),
    ] {
        let mut sim = with_rates(&format!(r#""answers": {{{odds}}}"#));
        assert_eq!(ask(&mut sim, "pepsi", "alice").as_deref(), Some(expected));
    }
    let mut sim = with_rates(r#""answers": {"wrong": 1.0, "precise": 0.0}"#);
    let wrong = ask(&mut sim, "pepsi", "alice").unwrap();
    assert!(
        wrong.starts_with("on the ") && wrong != "on the end table",
        "{wrong}"
    );
}

/// Everything one order sends, under the paper's fault rates and a seed.
fn one_order(seed: u64) -> Vec<Output> {
    let faults =
        FaultRates::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("data/faults_paper.json"))
            .unwrap();
    let mut sim = Sim::new(&SimConfig {
        seed,
        faults,
        ..SimConfig::default()
    })
    .unwrap();
    let mut all = Vec::new();
    for r in [
        request("moveto", &["alice"]),
        about(request("askobjloc", &["pepsi1", "alice"]), "pepsi", None),
        request("moveto", &["endtable1"]),
        request("detplane", &["endtable1_plane1"]),
        request("setlifterheight", &["endtable1_plane1"]),
        about(request("checkdistance", &["pepsi1"]), "pepsi", None),
        about(request("fetch", &["pepsi1"]), "pepsi", None),
        request("liftup", &[]),
        request("stepback", &[]),
        about(request("putinbasket", &["pepsi1"]), "pepsi", None),
        request("moveto", &["alice"]),
        about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
    ] {
        let (_, outputs) = run(&mut sim, r);
        all.extend(outputs.into_iter().map(|o| match o {
            // Ids come from a counter shared by the tests; only they may differ.
            Output::Result(mut r) => {
                r.id = steward_core::robot::ActionId(0);
                Output::Result(r)
            }
            Output::Progress(_, left) => Output::Progress(steward_core::robot::ActionId(0), left),
            other => other,
        }));
    }
    all
}

#[test]
fn the_same_seed_gives_the_same_percepts_and_outcomes() {
    let a = one_order(7);
    let b = one_order(7);
    assert!(a.len() > 100);
    assert_eq!(a, b);
    assert_ne!(a, one_order(8), "another seed, other noise");
}

#[test]
fn effects_at_the_middle_of_a_drive_happen_on_the_way() {
    let mut sim = scheduled(
        r#"{"when": {"action": "moveto", "args": ["endtable1"], "at": "middle"},
            "then": [{"move": {"kind": "pepsi", "to": "sidetable1"}}]},
           {"when": {"action": "moveto", "args": ["alice"], "at": "middle"}, "then": [{"slip": {}}]}"#,
    );
    let on = |sim: &Sim| match &sim.world().object("pepsi_can").unwrap().location {
        Whereabouts::On { furniture, .. } => furniture.clone(),
        other => format!("{other:?}"),
    };
    sim.start(request("moveto", &["endtable1"]));
    sim.step();
    assert_eq!(on(&sim), "endtable1", "not yet at the start of the drive");
    sim.run_to_end(10_000);
    assert_eq!(on(&sim), "sidetable1");
    let report = look(&mut sim, "endtable1", "pepsi");
    assert_eq!(
        report.outcome,
        Outcome::Failed {
            reason: "no pepsi in view".into()
        }
    );
    pick(&mut sim, "endtable1", "water");
    succeeded(&mut sim, request("moveto", &["alice"]));
    assert!(
        sim.world().robot.basket.is_empty(),
        "the water slipped out on the way"
    );
}
