//! Each mechanism the ablation switches off (`ExecConfig::observe`, `validate`,
//! `cautious`, `remember`) changes what it says it changes, and nothing is left of it.

use super::testing::{Scripted, Still};
use super::{ExecConfig, Executive};
use nalgebra::{Isometry2, Isometry3, Point3, Translation3, UnitQuaternion};
use std::time::Duration;
use steward_core::home::Home;
use steward_core::robot::{Percept, RobotEvent, SeenObject};
use steward_reasoner::asp::Term;

fn exec(config: ExecConfig, robot: Box<dyn steward_core::robot::Robot>) -> Executive {
    Executive::new(Home::paper(), Default::default(), robot, config).unwrap()
}

fn believed(e: &Executive, thing: &str, at: &str) -> Option<bool> {
    let c = Term::app("believeobjloc", vec![Term::sym(thing), Term::sym(at)]);
    e.state().get(&c).map(|v| v.name() == Some("true"))
}

/// A look at the end table, standing still, that sees a pepsi on it.
fn pepsi_on_the_end_table() -> Percept {
    // The camera west of the end table (8.3, 3.4), 1.2 m up, looking east (+x).
    let camera =
        Isometry3::from_parts(Translation3::new(7.3, 3.4, 1.2), UnitQuaternion::identity());
    let gripper =
        Isometry3::from_parts(Translation3::new(7.6, 3.4, 0.8), UnitQuaternion::identity());
    Percept {
        time: 1.0,
        moving: false,
        base: Isometry2::new(nalgebra::Vector2::new(7.0, 3.4), 0.0),
        camera,
        gripper,
        objects: vec![SeenObject {
            label: "pepsi".into(),
            // 1.0 m ahead and 0.65 m down: (8.3, 3.4, 0.55), on the end table.
            position: Point3::new(1.0, 0.0, -0.65),
            confidence: 0.95,
        }],
        planes: vec![],
        people: vec![],
        hand: None,
        basket: None,
        place: None,
    }
}

fn running(e: &mut Executive) {
    let goal = "goal(1) :- roboloc(kitchen1,maxstep).\n:- not goal(1).";
    e.order_text(goal, "alice", "go to the kitchen").unwrap();
    e.notes();
}

#[test]
fn without_observation_a_percept_during_an_action_changes_nothing() {
    for observe in [true, false] {
        let robot = Scripted::default();
        let config = ExecConfig {
            observe,
            validate: false,
            ..ExecConfig::default()
        };
        let mut e = exec(config, Box::new(robot.clone()));
        running(&mut e);
        robot.push(RobotEvent::Percept(pepsi_on_the_end_table()));
        e.poll(Duration::from_millis(20));
        let seen = believed(&e, "pepsi1", "endtable1") == Some(true);
        assert_eq!(seen, observe, "observe {observe}");
    }
}

#[test]
fn without_cautious_reasoning_what_follows_from_a_fact_is_left_open() {
    for cautious in [true, false] {
        let config = ExecConfig {
            cautious,
            validate: false,
            ..ExecConfig::default()
        };
        let mut e = exec(config, Box::new(Still));
        e.tell_text("believeobjloc(pepsi1,diningtable1).", "alice")
            .unwrap();
        assert_eq!(believed(&e, "pepsi1", "diningtable1"), Some(true));
        // The dining table stands in the dining room: closed, the robot believes the
        // pepsi is there too; not closed, that is open.
        let room = believed(&e, "pepsi1", "diningroom1");
        if cautious {
            assert_eq!(room, Some(true));
        } else {
            assert_eq!(room, None);
        }
    }
}

#[test]
fn without_validation_no_check_runs_in_the_background() {
    for validate in [true, false] {
        let config = ExecConfig {
            validate,
            ..ExecConfig::default()
        };
        let e = exec(config, Box::new(Still));
        assert_eq!(e.validates(), validate);
    }
}

#[test]
fn without_memory_an_order_ends_with_what_was_learned_forgotten() {
    for remember in [true, false] {
        let config = ExecConfig {
            remember,
            validate: false,
            ..ExecConfig::default()
        };
        let mut e = exec(config, Box::new(Still));
        e.tell_text("believeobjloc(pepsi1,diningtable1).", "alice")
            .unwrap();
        // An order that holds already ends at once.
        let here = "goal(1) :- roboloc(alice,maxstep).\n:- not goal(1).";
        e.order_text(here, "alice", "stay with me").unwrap();
        e.poll(Duration::from_millis(10));
        assert!(!e.busy());
        let kept = believed(&e, "pepsi1", "diningtable1") == Some(true);
        assert_eq!(kept, remember, "remember {remember}");
    }
}
