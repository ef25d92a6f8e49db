//! The simulated robot doing GPSR tasks on its core (no Zenoh), in worlds made for a
//! command in the Eindhoven arena: each action of `reasoner/domains/gpsr.bc` with core
//! types, each of its faults, and the judge's verdicts on right and wrong outcomes of
//! finding, meeting, answering, following and guiding people (those of reporting and
//! delivering are in `gpsr_judge.rs`).

mod common;

use common::gpsr::*;
use common::*;
use nalgebra::Point3;
use std::path::Path;
use steward_bridge::sim::judge::{Task, Who, judge};
use steward_bridge::sim::{FaultRates, Output, Sim, SimConfig};
use steward_core::World;
use steward_core::robot::{ActionReport, Outcome, Percept, SeenPerson};
use steward_core::world::{Look, Needs, PersonNeed, ThingNeed};

fn faults(json: &str) -> FaultRates {
    FaultRates::parse(
        &format!(r#"{{"version": 1, "people": {json}}}"#),
        "test faults",
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

/// Where a person seen is on the map, as the executive grounds it.
fn on_map(p: &Percept, s: &SeenPerson) -> Point3<f64> {
    p.camera * s.position
}

#[test]
fn a_look_at_a_room_shows_its_people_their_looks_and_tracks_that_stay() {
    let needs = Needs {
        people: vec![
            PersonNeed::looking(waving(), "kitchen1").times(2),
            PersonNeed::looking(Look::Posture("sitting".into()), "dinnertable1"),
        ],
        operator: false,
        ..Needs::default()
    };
    let (home, _, mut sim) = made(&needs, FaultRates::none());
    let reason = failed(&mut sim, request("lookforpeople", &["office1"]));
    assert!(reason.contains("not at the office"), "{reason}");
    let report = look_around(&mut sim, "kitchen1");
    let seen = people(&report);
    // Two waving, one sitting, a bystander for each site.
    assert_eq!(seen.len(), 5, "{seen:?}");
    assert_eq!(
        seen.iter()
            .filter(|s| s.gesture.as_deref() == Some("waving"))
            .count(),
        2
    );
    assert_eq!(
        seen.iter()
            .filter(|s| s.posture.as_deref() == Some("sitting"))
            .count(),
        1
    );
    let kitchen = home.room("kitchen1").unwrap();
    let p = report.percept.as_ref().unwrap();
    for s in &seen {
        let at = on_map(p, s);
        assert!(at.x >= kitchen.min.x && at.x <= kitchen.max.x, "{at}");
        assert!(at.y >= kitchen.min.y && at.y <= kitchen.max.y, "{at}");
        assert!(
            s.clothes
                .iter()
                .all(|(c, g)| !c.contains(' ') && !g.contains(' '))
        );
    }
    let mut tracks: Vec<String> = seen.iter().map(|s| s.track.clone()).collect();
    tracks.sort();
    tracks.dedup();
    assert_eq!(tracks.len(), 5);
    let again = succeeded(&mut sim, request("lookforpeople", &["kitchen1"])).0;
    let mut second: Vec<String> = people(&again).iter().map(|s| s.track.clone()).collect();
    second.sort();
    assert_eq!(second, tracks, "a person keeps their track");
}

#[test]
fn a_second_look_can_catch_whom_the_first_missed() {
    let needs = Needs {
        people: vec![PersonNeed::looking(waving(), "kitchen1").times(2)],
        bystanders: 0,
        operator: false,
        ..Needs::default()
    };
    let (_, _, mut sim) = made(&needs, faults(r#"{"miss": 0.5}"#));
    succeeded(&mut sim, request("moveto", &["kitchen1"]));
    let counts: Vec<usize> = (0..12)
        .map(|_| people(&succeeded(&mut sim, request("lookforpeople", &["kitchen1"])).0).len())
        .collect();
    assert!(counts.iter().any(|&n| n < 2), "{counts:?}");
    assert!(counts.contains(&2), "{counts:?}");
}

#[test]
fn a_misread_gesture_is_the_profiles_fault() {
    let needs = Needs {
        people: vec![PersonNeed::looking(waving(), "kitchen1").times(2)],
        bystanders: 0,
        operator: false,
        ..Needs::default()
    };
    let (_, _, mut sim) = made(&needs, faults(r#"{"misread": 1.0}"#));
    let seen = people(&look_around(&mut sim, "kitchen1"));
    assert_eq!(seen.len(), 2);
    assert!(
        seen.iter().all(|s| s.gesture.as_deref() != Some("waving")),
        "{seen:?}"
    );
}

#[test]
fn a_survey_sees_every_thing_on_every_plane() {
    let needs = Needs {
        things: vec![ThingNeed::new("drink", Some("kitchencabinet1")).times(3)],
        operator: false,
        ..Needs::default()
    };
    let (_, world, mut sim) = made(&needs, FaultRates::none());
    succeeded(&mut sim, request("moveto", &["kitchencabinet1"]));
    let reason = failed(&mut sim, request("survey", &["kitchencabinet1"]));
    assert!(reason.contains("set its height first"), "{reason}");
    succeeded(&mut sim, request("detplane", &["kitchencabinet1_plane1"]));
    succeeded(
        &mut sim,
        request("setlifterheight", &["kitchencabinet1_plane1"]),
    );
    let (report, _) = succeeded(&mut sim, request("survey", &["kitchencabinet1"]));
    let mut seen: Vec<String> = report
        .percept
        .unwrap()
        .objects
        .iter()
        .map(|o| o.label.clone())
        .collect();
    let mut truth: Vec<String> = world
        .objects
        .iter()
        .filter(|o| o.on == "kitchencabinet1")
        .map(|o| o.kind.clone())
        .collect();
    seen.sort();
    truth.sort();
    assert!(truth.len() >= 3);
    assert_eq!(seen, truth);

    // A recogniser that misses everything misses it in a survey too.
    let blind = FaultRates::parse(r#"{"version": 1, "vision": {"miss": 1.0}}"#, "f").unwrap();
    let (_, _, mut sim) = made(&needs, blind);
    succeeded(&mut sim, request("moveto", &["kitchencabinet1"]));
    succeeded(
        &mut sim,
        request("setlifterheight", &["kitchencabinet1_plane1"]),
    );
    let (report, _) = succeeded(&mut sim, request("survey", &["kitchencabinet1"]));
    assert!(report.percept.unwrap().objects.is_empty());
}

#[test]
fn meet_finds_the_person_of_that_name_at_the_site_or_nobody_answers() {
    let needs = Needs {
        people: vec![PersonNeed::named("sophie", "livingroom1")],
        operator: false,
        ..Needs::default()
    };
    let (home, before, mut sim) = made(&needs, FaultRates::none());
    succeeded(&mut sim, request("moveto", &["livingroom1"]));
    let reason = failed(&mut sim, request("meet", &["julia"]));
    assert_eq!(reason, "nobody answered to julia here");
    let (report, _) = succeeded(&mut sim, request("meet", &["sophie"]));
    assert_eq!(report.place.as_deref(), Some("sophie"));
    let met = report.met.expect("met");
    assert_eq!(met.person, "sophie");
    assert!(met.track.starts_with('t'), "{}", met.track);
    let mut greet = request("greet", &["sophie"]);
    greet.say = Some("Hello, Sophie. I am steward.".into());
    succeeded(&mut sim, greet);
    let record = sim.world();
    let sophie = Who::Named("Sophie".into());
    for task in [
        Task::Meet {
            who: sophie.clone(),
        },
        Task::Greet {
            who: sophie.clone(),
        },
    ] {
        let j = judge(&home, &before, &record, &task);
        assert!(j.done, "{task:?}: {:?}", j.why);
    }
    let j = judge(
        &home,
        &before,
        &record,
        &Task::Greet {
            who: Who::Named("julia".into()),
        },
    );
    assert!(!j.done);

    let (_, _, mut shy) = made(&needs, faults(r#"{"no_answer": 1.0}"#));
    succeeded(&mut shy, request("moveto", &["livingroom1"]));
    assert_eq!(
        failed(&mut shy, request("meet", &["sophie"])),
        "nobody answered to sophie here"
    );
}

#[test]
fn askname_gives_the_name_refuses_or_is_misheard() {
    let (_, _, mut sim) = made(&alex_at_the_couch(), FaultRates::none());
    let track = up_to_the_guest(&mut sim);
    let ask = || tracked(request("askname", &["guest1"]), &[("guest1", &track)]);
    let (report, _) = succeeded(&mut sim, ask());
    let met = report.met.expect("met");
    assert_eq!(
        (met.track.as_str(), met.person.as_str()),
        (track.as_str(), "Alex")
    );

    let (_, _, mut refuses) = made(&alex_at_the_couch(), faults(r#"{"refuse_name": 1.0}"#));
    let track = up_to_the_guest(&mut refuses);
    let r = tracked(request("askname", &["guest1"]), &[("guest1", &track)]);
    assert_eq!(failed(&mut refuses, r), "they would not tell me their name");

    let (_, _, mut mishears) = made(&alex_at_the_couch(), faults(r#"{"wrong_name": 1.0}"#));
    let track = up_to_the_guest(&mut mishears);
    let r = tracked(request("askname", &["guest1"]), &[("guest1", &track)]);
    let met = succeeded(&mut mishears, r).0.met.expect("met");
    assert_ne!(met.person, "Alex");
}

/// Starts `answerquestion(guest1)` in front of Alex: the question heard.
fn asked(sim: &mut Sim, track: &str) -> String {
    let mut out = sim.start(tracked(
        request("answerquestion", &["guest1"]),
        &[("guest1", track)],
    ));
    for _ in 0..100 {
        if let Some(h) = out.iter().find_map(|o| match o {
            Output::Heard(h) => Some(h.clone()),
            _ => None,
        }) {
            assert_eq!(h.speaker.as_deref(), Some("guest1"));
            return h.text;
        }
        out = sim.step();
    }
    panic!("no question was asked");
}

fn result(outputs: &[Output]) -> ActionReport {
    outputs
        .iter()
        .find_map(|o| match o {
            Output::Result(r) => Some(r.clone()),
            _ => None,
        })
        .expect("a result")
}

#[test]
fn a_question_is_asked_answered_and_judged_by_its_keyword() {
    let questions = steward_bridge::sim::talk::questions();
    let (home, before, mut sim) = made(&alex_at_the_couch(), FaultRates::none());
    let track = up_to_the_guest(&mut sim);
    let question = asked(&mut sim, &track);
    let keyword = &questions
        .iter()
        .find(|q| q.question == question)
        .expect("one of the sim's")
        .keyword;
    sim.say(format!("That is {keyword}."), Some("guest1".into()));
    let report = result(&sim.run_to_end(1000));
    assert_eq!(report.outcome, Outcome::Succeeded);
    let alex = Who::Named("Alex".into());
    let j = judge(
        &home,
        &before,
        &sim.world(),
        &Task::Answer { who: alex.clone() },
    );
    assert!(j.done, "{:?}", j.why);

    // A wrong answer ends the wait too, but the judge sees it wrong.
    let (_, _, mut wrong) = made(&alex_at_the_couch(), FaultRates::none());
    let track = up_to_the_guest(&mut wrong);
    asked(&mut wrong, &track);
    wrong.say("I like turtles.".into(), Some("guest1".into()));
    assert_eq!(result(&wrong.run_to_end(1000)).outcome, Outcome::Succeeded);
    let j = judge(&home, &before, &wrong.world(), &Task::Answer { who: alex });
    assert!(!j.done);
    assert!(j.why.unwrap().contains("\"I like turtles.\""));

    // Nobody answers: the person gives up.
    let (_, _, mut silent) = made(&alex_at_the_couch(), FaultRates::none());
    let track = up_to_the_guest(&mut silent);
    asked(&mut silent, &track);
    let report = result(&silent.run_to_end(1000));
    assert_eq!(
        report.outcome,
        Outcome::Failed {
            reason: "guest1 got no answer".into()
        }
    );
}

#[test]
fn the_sims_questions_are_answered_by_the_executives_knowledge() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../executive/data/knowledge.json");
    let text = std::fs::read_to_string(path).unwrap();
    let knowledge: serde_json::Value = serde_json::from_str(&text).unwrap();
    let answers = knowledge["answers"].as_array().unwrap();
    let questions = steward_bridge::sim::talk::questions();
    assert!(questions.len() >= 10);
    for q in questions {
        let a = answers
            .iter()
            .find(|a| a["question"] == q.question.as_str())
            .unwrap_or_else(|| panic!("{} is not in knowledge.json", q.question));
        let answer = a["answer"].as_str().unwrap().to_lowercase();
        assert!(
            answer.contains(&q.keyword.to_lowercase()),
            "{}: {answer}",
            q.question
        );
    }
}

#[test]
fn following_goes_to_the_site_or_until_they_say_stop() {
    let (home, before, mut sim) = made(&alex_at_the_couch(), FaultRates::none());
    let track = up_to_the_guest(&mut sim);
    let t = [("guest1", track.as_str())];
    let (report, _) = succeeded(
        &mut sim,
        tracked(request("follow", &["guest1", "kitchen1"]), &t),
    );
    assert_eq!(report.place.as_deref(), Some("guest1"));
    let alex = Who::Named("Alex".into());
    let j = judge(
        &home,
        &before,
        &sim.world(),
        &Task::Follow {
            who: alex.clone(),
            to: Some("kitchen1".into()),
        },
    );
    assert!(j.done, "{:?}", j.why);
    let (_, outputs) = succeeded(
        &mut sim,
        tracked(request("follow", &["guest1", "none"]), &t),
    );
    let stop = outputs.iter().find_map(|o| match o {
        Output::Heard(h) => Some(h.clone()),
        _ => None,
    });
    assert_eq!(
        stop.map(|h| (h.speaker, h.text)),
        Some((Some("guest1".into()), "stop".into()))
    );
    let j = judge(
        &home,
        &before,
        &sim.world(),
        &Task::Follow {
            who: alex,
            to: None,
        },
    );
    assert!(j.done, "{:?}", j.why);
    // The robot goes to where they are now, by their track.
    succeeded(&mut sim, request("moveto", &["kitchen1"]));
    succeeded(&mut sim, tracked(request("moveto", &["guest1"]), &t));
    succeeded(&mut sim, tracked(request("greet", &["guest1"]), &t));
}

#[test]
fn guiding_brings_them_along_unless_they_stop_following() {
    let (home, before, mut sim) = made(&alex_at_the_couch(), FaultRates::none());
    let track = up_to_the_guest(&mut sim);
    succeeded(
        &mut sim,
        tracked(
            request("guide", &["guest1", "office1"]),
            &[("guest1", &track)],
        ),
    );
    let guide = Task::Guide {
        who: Who::Described {
            look: Some(waving()),
            at: "couch1".into(),
        },
        to: "office1".into(),
    };
    let j = judge(&home, &before, &sim.world(), &guide);
    assert!(j.done, "{:?}", j.why);

    let (_, _, mut stops) = made(&alex_at_the_couch(), faults(r#"{"stop_following": 1.0}"#));
    let track = up_to_the_guest(&mut stops);
    let r = tracked(
        request("guide", &["guest1", "office1"]),
        &[("guest1", &track)],
    );
    assert_eq!(failed(&mut stops, r), "guest1 stopped following me");
    let j = judge(&home, &before, &stops.world(), &guide);
    assert!(!j.done);

    let (_, _, mut loses) = made(&alex_at_the_couch(), faults(r#"{"lose": 1.0}"#));
    let track = up_to_the_guest(&mut loses);
    let r = tracked(
        request("follow", &["guest1", "kitchen1"]),
        &[("guest1", &track)],
    );
    let (report, _) = run(&mut loses, r);
    assert_eq!(
        report.outcome,
        Outcome::Failed {
            reason: "I lost sight of guest1".into()
        }
    );
    let place = report.place.unwrap();
    assert!(
        home.room(&place).is_some(),
        "the robot is in a room: {place}"
    );
}

/// Looks at the kitchen, meets and walks with a guest, with the GPSR fault profile:
/// everything the robot sent.
fn a_gpsr_run(seed: u64) -> Vec<Output> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/faults_gpsr.json");
    let faults = FaultRates::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let home = arena();
    let world = World::generate_for(&home, 2, &alex_at_the_couch()).unwrap();
    let mut sim = Sim::new(&SimConfig {
        home,
        world,
        faults,
        seed,
        ..SimConfig::default()
    })
    .unwrap();
    let mut all = Vec::new();
    for r in [
        request("moveto", &["couch1"]),
        request("lookforpeople", &["couch1"]),
    ] {
        all.extend(run(&mut sim, r).1);
    }
    let t = [("guest1", "t1")];
    for r in [
        tracked(request("moveto", &["guest1"]), &t),
        tracked(request("askname", &["guest1"]), &t),
        tracked(request("follow", &["guest1", "none"]), &t),
    ] {
        all.extend(run(&mut sim, r).1);
    }
    // Request ids differ from run to run of the tests, not of the simulator.
    for o in &mut all {
        match o {
            Output::Result(r) => r.id = steward_core::robot::ActionId(0),
            Output::Progress(id, _) => *id = steward_core::robot::ActionId(0),
            _ => {}
        }
    }
    all
}

#[test]
fn a_gpsr_run_with_faults_is_the_same_for_the_same_seed() {
    let a = a_gpsr_run(9);
    assert!(!a.is_empty());
    assert_eq!(a, a_gpsr_run(9));
    assert!(
        (10..16).any(|s| a_gpsr_run(s) != a),
        "the seed changes the run"
    );
}
