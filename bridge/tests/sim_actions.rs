//! The simulated robot's actions on its core (no Zenoh): each succeeds when its
//! physical preconditions hold, fails with the robot's reason when they do not, and the
//! geometry of the home gives all three of the reasoner's distance classes.

mod common;

use common::*;
use nalgebra::Point3;
use steward_bridge::sim::schedule::Schedule;
use steward_bridge::sim::world::{Side, Whereabouts};
use steward_bridge::sim::{Output, Sim, SimConfig};
use steward_core::World;
use steward_core::home::{Home, Point2};
use steward_core::robot::{Outcome, Percept};
use steward_core::world::ObjectTruth;

fn last_percept(outputs: &[Output]) -> Option<Percept> {
    outputs.iter().rev().find_map(|o| match o {
        Output::Percept(p) => Some(p.clone()),
        Output::Result(r) => r.percept.clone(),
        _ => None,
    })
}

/// Fetches the `kind` at the furniture the robot stands at, from a checkdistance
/// report, and carries it to the basket.
fn grasp(sim: &mut Sim, kind: &str, seen_at: Point3<f64>) {
    let thing = format!("{kind}1");
    succeeded(sim, about(request("fetch", &[&thing]), kind, Some(seen_at)));
    succeeded(sim, request("liftup", &[]));
    succeeded(sim, request("stepback", &[]));
    succeeded(sim, about(request("putinbasket", &[&thing]), kind, None));
}

#[test]
fn a_whole_order_puts_the_right_drink_in_the_right_hand() {
    let mut sim = sim();
    succeeded(&mut sim, request("moveto", &["alice"]));
    succeeded(&mut sim, request("askorder", &["alice"]));
    let (_, outputs) = succeeded(
        &mut sim,
        about(request("askobjloc", &["pepsi1", "alice"]), "pepsi", None),
    );
    let heard: Vec<_> = outputs
        .iter()
        .filter_map(|o| match o {
            Output::Heard(h) => Some(h.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(heard.len(), 1);
    assert_eq!(heard[0].speaker.as_deref(), Some("alice"));
    assert_eq!(heard[0].text, "on the end table");

    let report = look(&mut sim, "endtable1", "pepsi");
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert_eq!(report.place.as_deref(), Some("endtable1"));
    let (at, d) = sighting(report.percept.as_ref().unwrap(), "pepsi").expect("the pepsi is seen");
    assert_eq!(class(d), "prefetch", "{d}");
    grasp(&mut sim, "pepsi", at);
    let (report, _) = succeeded(&mut sim, request("moveto", &["alice"]));
    assert_eq!(report.percept.as_ref().and_then(|p| p.basket), Some(1));
    succeeded(
        &mut sim,
        about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
    );

    let world = sim.world();
    let got: Vec<_> = world.deliveries_to("alice").collect();
    assert_eq!(got.len(), 1);
    assert_eq!(got[0].object, "pepsi_can");
    assert!(got[0].is_right(), "{}", world.describe());
    assert_eq!(
        world.object("pepsi_can").unwrap().location,
        Whereabouts::Person {
            person: "alice".into()
        }
    );
    assert!(world.robot.basket.is_empty());
    // An order of a dozen actions takes a minute or two of simulated time.
    assert!(world.time > 30.0 && world.time < 200.0, "{}", world.time);
}

/// The paper's home with three drinks on the dining table, seen from its front side:
/// near the edge, in the middle, and at the far side.
fn dining_table_world() -> World {
    let mut world = World::paper();
    world.objects = vec![
        ObjectTruth {
            id: "near".into(),
            kind: "coke".into(),
            on: "diningtable1".into(),
            offset: Point2 { x: 0.1, y: -0.3 },
            plane: None,
        },
        ObjectTruth {
            id: "middle".into(),
            kind: "water".into(),
            on: "diningtable1".into(),
            offset: Point2 { x: -0.5, y: 0.1 },
            plane: None,
        },
        ObjectTruth {
            id: "far".into(),
            kind: "vitamin".into(),
            on: "diningtable1".into(),
            offset: Point2 { x: 0.6, y: 0.42 },
            plane: None,
        },
    ];
    world
}

fn front_of_the_table() -> Sim {
    let schedule = Schedule::parse(
        r#"{"version": 1, "rules": [{"when": {"action": "moveto", "args": ["diningtable1"], "repeat": true},
            "then": [{"stand": {"at": "diningtable1", "side": "front"}}]}]}"#,
        "s.json",
        &Home::paper(),
        &dining_table_world(),
    )
    .unwrap();
    Sim::new(&SimConfig {
        world: dining_table_world(),
        schedule,
        ..SimConfig::default()
    })
    .unwrap()
}

#[test]
fn things_near_in_the_middle_and_at_the_far_side_give_the_three_distance_classes() {
    let mut sim = front_of_the_table();
    let report = look(&mut sim, "diningtable1", "coke");
    assert_eq!(sim.world().robot.side, Some(Side::Front));
    let p = report.percept.unwrap();
    let classes: Vec<&str> = ["coke", "water", "vitamin"]
        .iter()
        .map(|k| class(sighting(&p, k).unwrap_or_else(|| panic!("{k} is seen")).1))
        .collect();
    assert_eq!(classes, ["prefetch", "distadjust", "distgoto"]);
}

#[test]
fn adjustpose_brings_a_thing_in_the_middle_within_reach() {
    let mut sim = front_of_the_table();
    look(&mut sim, "diningtable1", "water");
    let (report, _) = succeeded(
        &mut sim,
        about(request("adjustpose", &["water1"]), "water", None),
    );
    let (at, d) = sighting(report.percept.as_ref().unwrap(), "water").unwrap();
    assert_eq!(class(d), "prefetch", "{d}");
    assert!(sim.world().robot.arm_extended);
    grasp(&mut sim, "water", at);
    assert_eq!(sim.world().robot.basket, ["middle"]);
}

#[test]
fn adjustgotopose_goes_round_to_the_far_side() {
    let mut sim = front_of_the_table();
    look(&mut sim, "diningtable1", "vitamin");
    let from = sim.world().robot.pose;
    let (report, outputs) = succeeded(
        &mut sim,
        about(request("adjustgotopose", &["vitamin1"]), "vitamin", None),
    );
    assert_eq!(sim.world().robot.side, Some(Side::Back));
    assert!(
        sim.world().robot.pose.y > from.y + 1.0,
        "it went round the table"
    );
    assert!(
        outputs
            .iter()
            .any(|o| matches!(o, Output::Percept(p) if p.moving))
    );
    let (at, d) = sighting(report.percept.as_ref().unwrap(), "vitamin").unwrap();
    assert_eq!(class(d), "prefetch", "{d}");
    grasp(&mut sim, "vitamin", at);
}

#[test]
fn fetching_out_of_reach_fails_and_says_how_far() {
    let mut sim = front_of_the_table();
    look(&mut sim, "diningtable1", "vitamin");
    let reason = failed(
        &mut sim,
        about(request("fetch", &["vitamin1"]), "vitamin", None),
    );
    assert!(reason.contains("out of reach"), "{reason}");
    // adjustpose cannot bring the far side within reach either: it must go round.
    let reason = failed(
        &mut sim,
        about(request("adjustpose", &["vitamin1"]), "vitamin", None),
    );
    assert!(reason.contains("other side"), "{reason}");
}

#[test]
fn each_action_refuses_what_it_cannot_do_and_says_why() {
    let mut sim = sim();
    // Away from everyone and everything first, wherever the home starts the robot.
    succeeded(&mut sim, request("moveto", &["kitchen1"]));
    let cases: Vec<(steward_core::robot::ActionRequest, &str)> = vec![
        (request("fly", &["kitchen1"]), "cannot 'fly'"),
        (request("moveto", &[]), "takes 1 argument"),
        (request("moveto", &["garage1"]), "no place 'garage1'"),
        (request("askorder", &["alice"]), "Alice is not here"),
        (
            about(request("askobjloc", &["pepsi1", "bob"]), "pepsi", None),
            "Bob is not here",
        ),
        (request("askorder", &["carol"]), "not a person"),
        (
            request("detplane", &["endtable1_plane1"]),
            "not at the end table",
        ),
        (
            request("detplane", &["moon_plane1"]),
            "no plane 'moon_plane1'",
        ),
        (
            about(request("checkdistance", &["pepsi1"]), "pepsi", None),
            "not at any furniture",
        ),
        (
            about(request("fetch", &["pepsi1"]), "pepsi", None),
            "not at any furniture",
        ),
        (request("liftup", &[]), "nothing in the gripper"),
        (
            about(request("putinbasket", &["pepsi1"]), "pepsi", None),
            "nothing in the gripper",
        ),
        (
            about(request("putdown", &["pepsi1"]), "pepsi", None),
            "not at any furniture",
        ),
        (
            about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
            "Alice is not here",
        ),
    ];
    for (r, expected) in cases {
        let call = r.call.to_string();
        let reason = failed(&mut sim, r);
        assert!(reason.contains(expected), "{call}: {reason}");
    }
    succeeded(&mut sim, request("moveto", &["endtable1"]));
    let reason = failed(
        &mut sim,
        about(request("fetch", &["pepsi1"]), "pepsi", None),
    );
    assert!(reason.contains("lifter is not set"), "{reason}");
    succeeded(&mut sim, request("setlifterheight", &["endtable1_plane1"]));
    let reason = failed(&mut sim, about(request("fetch", &["coke1"]), "coke", None));
    assert!(reason.contains("no coke on the end table"), "{reason}");
    let reason = failed(
        &mut sim,
        about(
            request("fetch", &["pepsi1"]),
            "pepsi",
            Some(Point3::new(8.0, 3.0, 0.6)),
        ),
    );
    assert!(reason.contains("nothing to grasp at"), "{reason}");
    succeeded(
        &mut sim,
        about(request("fetch", &["pepsi1"]), "pepsi", None),
    );
    let reason = failed(&mut sim, request("stepback", &[]));
    assert!(reason.contains("lift it first"), "{reason}");
    let reason = failed(&mut sim, request("moveto", &["alice"]));
    assert!(reason.contains("put it in the basket"), "{reason}");
    succeeded(&mut sim, request("liftup", &[]));
    succeeded(&mut sim, request("stepback", &[]));
    succeeded(
        &mut sim,
        about(request("putinbasket", &["pepsi1"]), "pepsi", None),
    );
    succeeded(&mut sim, request("moveto", &["bob"]));
    let reason = failed(
        &mut sim,
        about(request("handover", &["water1", "bob"]), "water", None),
    );
    assert!(reason.contains("water1 is not in the basket"), "{reason}");
}

#[test]
fn a_request_while_busy_is_refused_at_once_and_the_running_one_goes_on() {
    let mut sim = sim();
    let first = request("moveto", &["kitchen1"]);
    let id = first.id;
    assert!(sim.start(first).is_empty());
    let refused = sim.start(request("moveto", &["alice"]));
    assert!(
        matches!(&refused[..], [Output::Result(r)] if matches!(&r.outcome, Outcome::Failed { reason } if reason.contains("busy")))
    );
    let rest = sim.run_to_end(10_000);
    assert!(
        rest.iter().any(
            |o| matches!(o, Output::Result(r) if r.id == id && r.outcome == Outcome::Succeeded)
        )
    );
}

#[test]
fn a_cancelled_drive_stops_in_the_room_it_reached() {
    let mut sim = sim();
    let r = request("moveto", &["sideboard1"]);
    let id = r.id;
    sim.start(r);
    for _ in 0..40 {
        sim.step();
    }
    sim.cancel(id);
    let outputs = sim.step();
    let report = outputs
        .iter()
        .find_map(|o| match o {
            Output::Result(r) => Some(r.clone()),
            _ => None,
        })
        .unwrap();
    assert_eq!(report.outcome, Outcome::Cancelled);
    assert_eq!(report.place.as_deref(), Some("livingroom1"));
    assert!(!sim.busy());
}

#[test]
fn putdown_leaves_the_thing_on_the_furniture_in_front_of_the_gripper() {
    let mut sim = sim();
    let report = look(&mut sim, "endtable1", "water");
    let (at, _) = sighting(report.percept.as_ref().unwrap(), "water").unwrap();
    grasp(&mut sim, "water", at);
    succeeded(&mut sim, request("moveto", &["sidetable1"]));
    succeeded(
        &mut sim,
        about(request("putdown", &["water1"]), "water", None),
    );
    let world = sim.world();
    assert!(
        matches!(&world.object("water_bottle").unwrap().location, Whereabouts::On { furniture, .. } if furniture == "sidetable1")
    );
    assert!(world.robot.basket.is_empty());
}

#[test]
fn percepts_while_driving_say_so_and_standing_still_sees_near_things_surely() {
    let mut sim = sim();
    let (_, outputs) = succeeded(&mut sim, request("moveto", &["endtable1"]));
    let percepts: Vec<&Percept> = outputs
        .iter()
        .filter_map(|o| match o {
            Output::Percept(p) => Some(p),
            _ => None,
        })
        .collect();
    assert!(percepts.len() > 10);
    assert!(percepts.iter().any(|p| p.moving));
    assert!(percepts.windows(2).all(|w| w[0].time < w[1].time));
    let still = last_percept(&outputs).unwrap();
    assert!(!still.moving);
    let labels: Vec<&str> = still.objects.iter().map(|o| o.label.as_str()).collect();
    assert!(
        labels.contains(&"pepsi") && labels.contains(&"water"),
        "{labels:?}"
    );
    assert!(still.objects.iter().all(|o| o.confidence > 0.85));
    assert_eq!(still.hand.as_ref().map(|h| h.pressure), Some(0.0));
}

/// A person the world did not hold, named by the brain with a track that is none of
/// the simulator's (a stranger who spoke to the robot, as the robot heard them), stands
/// in front of the robot: the robot goes up to them and asks them. A symbol the world
/// does not hold with no such track is a place the robot does not know.
#[test]
fn a_stranger_the_brain_names_stands_in_front_of_the_robot() {
    let mut sim = sim();
    let heard = |mut r: steward_core::robot::ActionRequest| {
        r.tracks.insert("carol".into(), "Carol".into());
        r
    };
    assert!(sim.world().person("carol").is_none());
    succeeded(&mut sim, heard(request("moveto", &["carol"])));
    let world = sim.world();
    assert_eq!(
        world.person("carol").unwrap().name.as_deref(),
        Some("Carol")
    );
    assert_eq!(world.robot.place, "carol");
    succeeded(
        &mut sim,
        heard(about(
            request("askobjloc", &["coke1", "carol"]),
            "coke",
            None,
        )),
    );
    failed(&mut sim, request("moveto", &["dave"]));
    assert!(sim.world().person("dave").is_none());
}

/// On a shelf, the thing straight above the one the robot saw is another thing: a grasp
/// aimed at the coke on the cabinet's upper shelf takes the coke, not the pepsi on the
/// shelf under it. (The aim was taken on the floor plan: a fork on the shelf under a
/// knife was grasped, and handed over, as the knife.)
#[test]
fn a_grasp_takes_the_thing_at_the_height_it_was_seen() {
    let mut world = World::paper();
    let on_shelf = |id: &str, kind: &str, plane: usize| ObjectTruth {
        id: id.into(),
        kind: kind.into(),
        on: "cabinet1".into(),
        offset: Point2 { x: 0.0, y: 0.0 },
        plane: Some(plane),
    };
    world.objects = vec![on_shelf("lower", "pepsi", 0), on_shelf("upper", "coke", 1)];
    let mut sim = Sim::new(&SimConfig {
        world,
        ..SimConfig::default()
    })
    .unwrap();
    let upper = sim
        .world()
        .objects
        .iter()
        .find(|o| o.id == "upper")
        .and_then(|o| sim.object_point(o))
        .expect("the coke's place");
    succeeded(&mut sim, request("moveto", &["cabinet1"]));
    succeeded(&mut sim, request("setlifterheight", &["cabinet1_plane2"]));
    succeeded(
        &mut sim,
        about(request("adjustpose", &["coke1"]), "coke", Some(upper)),
    );
    succeeded(
        &mut sim,
        about(request("fetch", &["coke1"]), "coke", Some(upper)),
    );
    assert_eq!(sim.world().robot.holding.as_deref(), Some("upper"));
}
