//! The judge's verdicts on GPSR tasks that report or deliver, right and wrong: a count
//! of people, a telling to the wrong person, the heaviest thing and a count of things,
//! a delivery, what is told of a person, a thing taken and put back where it stood; on
//! the simulator's core (no Zenoh).

mod common;

use common::gpsr::*;
use common::*;
use steward_bridge::sim::judge::{Task, Who, judge};
use steward_bridge::sim::{FaultRates, Sim};
use steward_core::World;
use steward_core::home::Home;
use steward_core::world::{Look, Needs, PersonNeed};

/// The operator told `report` by `action(operator, args...)`: the simulator's record.
fn tell_operator(sim: &mut Sim, action: &str, args: &[&str], report: &str) {
    succeeded(sim, request("moveto", &["operator"]));
    let mut all = vec!["operator"];
    all.extend_from_slice(args);
    let mut r = request(action, &all);
    r.say = Some(format!("The answer is {report}."));
    r.report = Some(report.into());
    succeeded(sim, r);
}

/// The paper's pepsi on the end table looked at, grasped, lifted and put in the basket.
fn pepsi_in_the_basket(sim: &mut Sim) {
    let report = look(sim, "endtable1", "pepsi");
    let (at, _) = sighting(report.percept.as_ref().unwrap(), "pepsi").expect("the pepsi is seen");
    succeeded(sim, about(request("fetch", &["pepsi1"]), "pepsi", Some(at)));
    succeeded(sim, request("liftup", &[]));
    succeeded(sim, request("stepback", &[]));
    succeeded(
        sim,
        about(request("putinbasket", &["pepsi1"]), "pepsi", None),
    );
}

#[test]
fn a_count_of_people_is_right_only_when_it_is_the_true_count() {
    let needs = Needs {
        people: vec![PersonNeed::looking(Look::Posture("sitting".into()), "office1").times(2)],
        ..Needs::default()
    };
    let task = Task::TellPeopleCount {
        look: Look::Posture("sitting".into()),
        at: "office1".into(),
        to: Who::Operator,
    };
    let (home, before, mut right) = made(&needs, FaultRates::none());
    look_around(&mut right, "office1");
    tell_operator(&mut right, "tellpeoplecount", &["sitting", "office1"], "2");
    let j = judge(&home, &before, &right.world(), &task);
    assert!(j.done, "{:?}", j.why);

    let (_, _, mut wrong) = made(&needs, FaultRates::none());
    look_around(&mut wrong, "office1");
    tell_operator(&mut wrong, "tellpeoplecount", &["sitting", "office1"], "3");
    let j = judge(&home, &before, &wrong.world(), &task);
    assert!(!j.done);
    assert_eq!(
        j.why.as_deref(),
        Some("reported 3 but the truth is 2 (sitting at office1)")
    );
}

#[test]
fn a_telling_to_the_wrong_person_is_not_done() {
    let needs = Needs {
        people: vec![PersonNeed::named("sophie", "hallway1")],
        ..Needs::default()
    };
    let (home, before, mut sim) = made(&needs, FaultRates::none());
    let mut r = request("say", &["operator", "teamname"]);
    succeeded(&mut sim, request("moveto", &["operator"]));
    r.say = Some("My team is steward.".into());
    succeeded(&mut sim, r);
    let to_sophie = Task::Say {
        topic: "teamname".into(),
        to: Who::Named("sophie".into()),
    };
    let j = judge(&home, &before, &sim.world(), &to_sophie);
    assert_eq!(
        j.why.as_deref(),
        Some("say was told to operator, not sophie")
    );
    let j = judge(
        &home,
        &before,
        &sim.world(),
        &Task::Say {
            topic: "teamname".into(),
            to: Who::Operator,
        },
    );
    assert!(j.done, "{:?}", j.why);
}

#[test]
fn the_heaviest_and_the_count_of_things_are_the_arenas_truth() {
    let needs = Needs::default();
    let (home, before, mut sim) = made(&needs, FaultRates::none());
    let drinks = before
        .objects
        .iter()
        .filter(|o| {
            o.on == "kitchencabinet1" && home.kind(&o.kind).is_some_and(|k| k.category == "drink")
        })
        .count();
    tell_operator(
        &mut sim,
        "tellextreme",
        &["heaviest", "drink", "kitchencabinet1"],
        "bigcoke",
    );
    tell_operator(
        &mut sim,
        "tellcount",
        &["drink", "kitchencabinet1"],
        &drinks.to_string(),
    );
    // The heaviest said for the lightest.
    tell_operator(
        &mut sim,
        "tellextreme",
        &["lightest", "drink", "kitchencabinet1"],
        "bigcoke",
    );
    let record = sim.world();
    let heaviest = |s: &str| Task::TellExtreme {
        superlative: s.into(),
        class: "drink".into(),
        on: "kitchencabinet1".into(),
        to: Who::Operator,
    };
    let count = Task::TellCount {
        class: "drink".into(),
        on: "kitchencabinet1".into(),
        to: Who::Operator,
    };
    let both = Task::All(vec![heaviest("heaviest"), count]);
    let j = judge(&home, &before, &record, &both);
    assert!(j.done, "{:?}", j.why);
    let j = judge(&home, &before, &record, &heaviest("lightest"));
    assert!(!j.done);
    let why = j.why.unwrap();
    assert!(
        why.starts_with("reported bigcoke but the truth is"),
        "{why}"
    );
}

#[test]
fn a_delivery_counts_only_in_the_right_hands() {
    // The paper's home and its world: a pepsi for Alice, as its order goes.
    let home = Home::paper();
    let before = World::paper();
    let mut sim = sim();
    let deliver = |to: &str| Task::Deliver {
        class: "pepsi".into(),
        to: Who::Named(to.into()),
    };
    let j = judge(&home, &before, &sim.world(), &deliver("alice"));
    assert_eq!(j.why.as_deref(), Some("no pepsi was delivered to alice"));
    pepsi_in_the_basket(&mut sim);
    succeeded(&mut sim, request("moveto", &["alice"]));
    succeeded(
        &mut sim,
        about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
    );
    let record = sim.world();
    let j = judge(&home, &before, &record, &deliver("alice"));
    assert!(j.done, "{:?}", j.why);
    let j = judge(&home, &before, &record, &deliver("bob"));
    assert_eq!(j.why.as_deref(), Some("the pepsi went to alice, not bob"));
    let took = Task::All(vec![
        Task::GoTo {
            site: "endtable1".into(),
        },
        Task::Take {
            class: "pepsi".into(),
            from: Some("endtable1".into()),
        },
    ]);
    let j = judge(&home, &before, &record, &took);
    assert!(j.done, "{:?}", j.why);
}

#[test]
fn what_is_told_of_a_person_is_judged_against_how_they_really_look() {
    let mut needs = alex_at_the_couch();
    needs.operator = true;
    let (home, before, mut sim) = made(&needs, FaultRates::none());
    let track = up_to_the_guest(&mut sim);
    let alex = Who::Described {
        look: None,
        at: "couch1".into(),
    };
    let info = |what: &str| Task::TellInfo {
        info: what.into(),
        about: alex.clone(),
        to: Who::Operator,
    };
    let t = [("guest1", track.as_str())];
    let name = succeeded(&mut sim, tracked(request("askname", &["guest1"]), &t))
        .0
        .met
        .unwrap()
        .person;
    tell_operator(&mut sim, "tellinfo", &["name", "guest1"], &name);
    tell_operator(&mut sim, "tellinfo", &["gesture", "guest1"], "pointingleft");
    let record = sim.world();
    let j = judge(&home, &before, &record, &info("name"));
    assert!(j.done, "{:?}", j.why);
    // Alex waves: "pointing to the left" is wrong, whatever the robot saw.
    let j = judge(&home, &before, &record, &info("gesture"));
    assert!(!j.done);
    assert!(
        j.why
            .as_deref()
            .is_some_and(|w| w.contains("truth is waving")),
        "{:?}",
        j.why
    );
}

/// "Get it and place it on the end table", for a pepsi that stood on the end table: the
/// robot took it (its grasp is in the record) and put it back where it stood, and that
/// is taken and placed; before the grasp it was neither.
#[test]
fn a_thing_taken_and_put_back_where_it_stood_was_taken_and_placed() {
    let home = Home::paper();
    let before = World::paper();
    let mut sim = sim();
    let take = Task::Take {
        class: "pepsi".into(),
        from: Some("endtable1".into()),
    };
    let place = Task::Place {
        class: "pepsi".into(),
        on: "endtable1".into(),
    };
    let j = judge(&home, &before, &sim.world(), &take);
    assert_eq!(j.why.as_deref(), Some("no pepsi was taken"));
    pepsi_in_the_basket(&mut sim);
    succeeded(
        &mut sim,
        about(request("putdown", &["pepsi1"]), "pepsi", None),
    );
    let record = sim.world();
    let j = judge(&home, &before, &record, &Task::All(vec![take, place]));
    assert!(j.done, "{:?}", j.why);
}
