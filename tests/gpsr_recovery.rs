//! Wrong or missing information about people, recovered from: each test carries one GPSR
//! command out end to end (`steward eval --gpsr`, a world the referee sets up over the
//! Eindhoven arena, the simulated robot across the real bridge on loopback) with a
//! robot whose people fail it exactly once, at a chosen occasion (`people.first` of the
//! faults file, `tests/data/profiles/first_*.json`), and asserts that the fault happened
//! and that the simulator's judge still finds the task done (a stuck arm and a thing
//! slipped out of the basket are the faults of things here: `first_hits`,
//! `first_slips`, `first_grasps_fail`). A fault that cannot be
//! recovered from by nature (a person who never answers) is a failure whose reason the
//! record says.

use serde_json::Value;
use std::process::Command;

/// The record of the one command of `corpus` (under `tests/corpus/gpsr/recovery/`) run
/// with `profile` (under `tests/data/profiles/`).
fn run(corpus: &str, profile: &str) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args([
            "eval",
            "--gpsr",
            &format!("tests/corpus/gpsr/recovery/{corpus}.tsv"),
            "--home",
            "scenarios/arenas/eindhoven2024.json",
            "--profile",
            &format!("tests/data/profiles/{profile}.json"),
            "--seed",
            "1",
            "--json",
            "--verbose",
        ])
        .output()
        .expect("steward runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stdout}\n{stderr}");
    let v: Value = serde_json::from_str(&stdout).expect("one JSON document");
    let commands = v["commands"].as_array().expect("the commands");
    assert_eq!(commands.len(), 1, "{v}");
    let mut c = commands[0].clone();
    // The transcript (on stderr with --verbose), for a failure's message.
    c["transcript"] = Value::String(stderr.into_owned());
    c
}

/// Asserts the command was judged done, with what happened if not.
fn assert_done(c: &Value) {
    assert!(
        c["done"] == true,
        "not done: {}\n{}",
        c["failure"],
        c["transcript"].as_str().unwrap_or_default()
    );
}

/// Asserts that an action failed on the way with a reason containing `reason`.
fn assert_setback(c: &Value, reason: &str) {
    let setbacks: Vec<&str> = c["setbacks"]
        .as_array()
        .map(|s| s.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    assert!(
        setbacks.iter().any(|s| s.contains(reason)),
        "no setback '{reason}' in {setbacks:?}\n{}",
        c["transcript"].as_str().unwrap_or_default()
    );
}

/// A person not where the robot first looks: the first look at the living room misses
/// everyone, so the waving person the command names is not seen there; the robot looks
/// again and takes them to the desk.
#[test]
fn a_person_the_first_look_misses_is_looked_for_again() {
    let c = run("person_not_where_said", "first_look_misses");
    assert_done(&c);
    assert!(c["replans"].as_u64().unwrap_or(0) >= 1, "{c}");
}

/// A person the first four looks miss: the room the command names is ruled out, and no
/// plan is left (a person found in the living room is one the robot did not bring
/// there, so it looks for them in no other room); people move and looks miss, so it
/// forgets where it did not find them and looks again, and finds them (it does not loop
/// on a world it cannot reconcile, nor move to a person it never saw).
#[test]
fn a_person_missed_everywhere_is_looked_for_again_where_the_robot_looked() {
    let c = run("person_not_where_said", "first_looks_miss_everywhere");
    assert_done(&c);
    let t = c["transcript"].as_str().unwrap_or_default();
    assert!(t.contains("people move, so I look again"), "{t}");
    let room = [
        "livingroom1",
        "coffeetable1",
        "tvtable1",
        "couch1",
        "loungechair1",
        "lamp1",
    ];
    // Five looks: the four that missed and the one that saw them.
    let looks = t.matches("lookforpeople(").count();
    assert!(looks >= 5, "{looks} looks: {t}");
    for look in t.split("lookforpeople(").skip(1) {
        let site = look.split(')').next().unwrap_or_default();
        assert!(
            room.contains(&site),
            "a look outside the living room, at {site}: {t}"
        );
    }
}

/// A name refused: the person at the entrance will not say their name the first time
/// they are asked; the robot asks again and tells the operator.
#[test]
fn a_name_refused_is_asked_again() {
    let c = run("name_refused", "first_name_refused");
    assert_setback(&c, "would not tell me their name");
    assert_done(&c);
}

/// A follower who wanders off: the robot loses John on the way to the hallway; it looks
/// for him, finds him, and follows him there.
#[test]
fn a_person_lost_while_followed_is_looked_for_and_followed_again() {
    let c = run("follower_lost", "first_follow_lost");
    assert_setback(&c, "I lost sight of");
    assert_done(&c);
}

/// A person who stops following: Harrie stops on the way to the couch; the robot waits
/// for her there, then goes looking for her, finds her, and guides her to the couch.
#[test]
fn a_guided_person_who_stops_following_is_waited_for_looked_for_and_guided_again() {
    let c = run("guided_stops", "first_guide_stopped");
    assert_setback(&c, "stopped following me");
    assert_done(&c);
}

/// A miscount caught by a second look: the first look at the living room misreads
/// everyone's gesture (less sure of each), so the robot looks again before it tells
/// how many people raise their right arm, and the count it tells is the true one.
#[test]
fn a_miscount_from_a_misread_look_is_caught_by_a_second_look() {
    let c = run("miscount", "first_look_misreads");
    assert_done(&c);
    assert!(c["replans"].as_u64().unwrap_or(0) >= 1, "{c}");
}

/// The paper's unrecoverable fault, recovered from: the first grasp hits the can and
/// the arm stays stuck; the robot's hand says so, the laws forbid every use of the arm
/// until a person frees it, so the robot goes to the operator, asks for help (the
/// rules' human assistance, which costs half the task's points), and grasps again.
#[test]
fn a_stuck_arm_is_freed_by_a_person_the_robot_asks() {
    let c = run("arm_stuck", "first_grasp_sticks");
    assert_setback(&c, "stuck in its trajectory");
    assert_done(&c);
    assert_eq!(c["assists"], 1, "{c}");
    let t = c["transcript"].as_str().unwrap_or_default();
    assert!(
        t.contains("my arm is stuck. Could you free it, please?"),
        "{t}"
    );
    assert_eq!(c["score"], 50 + 100 + 125, "{c}");
}

/// The paper's dropped drink, recovered from: the cola slips out of the basket on the
/// way to the operator. The basket's count says so, the laws know the thing lies on
/// the floor where no grasp reaches it, so the robot asks the person it reaches to put
/// it back (human assistance again), and hands it over.
#[test]
fn a_thing_that_slipped_out_of_the_basket_is_put_back_by_a_person_the_robot_asks() {
    let c = run("slipped", "first_laden_drive_slips");
    assert_done(&c);
    assert_eq!(c["assists"], 1, "{c}");
    let t = c["transcript"].as_str().unwrap_or_default();
    assert!(t.contains("slipped out of my basket"), "{t}");
    assert!(
        t.contains("the cola slipped out of my basket. Could you put it back, please?"),
        "{t}"
    );
    assert_eq!(c["score"], 50 + 100 + 125, "{c}");
}

/// A stuck arm freed, then stuck again by the next grasp: that is not the same failure
/// twice (the robot gave the thing up), so it asks for help again and is done.
#[test]
fn an_arm_stuck_twice_is_freed_twice() {
    let c = run("arm_stuck", "first_grasps_stick_twice");
    assert_done(&c);
    assert_eq!(c["assists"], 2, "{c}");
}

/// Two grasps in a row that close on nothing are bad luck, not a thing the robot cannot
/// get past: it tries a third time and is done (a fetch from the kitchen counter of the
/// generator's corpus gave up after the second).
#[test]
fn a_grasp_that_closed_on_nothing_twice_is_tried_a_third_time() {
    let c = run("grasp_fails_twice", "first_grasps_close_on_nothing_twice");
    assert_done(&c);
    let closed = c["setbacks"]
        .as_array()
        .map(|s| {
            s.iter()
                .filter_map(Value::as_str)
                .filter(|r| r.contains("closed on nothing"))
                .count()
        })
        .unwrap_or_default();
    assert_eq!(closed, 2, "{c}");
}

/// A person who never answers to their name cannot be met, by nature: the command is
/// not done, and the record says why.
#[test]
fn a_person_who_never_answers_is_a_failure_that_says_so() {
    let c = run("nobody_answers", "nobody_answers");
    assert!(c["done"] == false, "{c}");
    let failure = c["failure"].as_str().unwrap_or_default();
    assert!(failure.contains("nobody answered to"), "{failure}");
}
