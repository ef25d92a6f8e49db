//! The simulated robot behind real Zenoh, as `steward` runs it in process: a whole
//! order through the link, cancellation, the world over the wire, determinism, broken
//! requests, and shutdown seen as the robot's loss.

mod common;

use common::*;
use std::time::{Duration, Instant};
use steward_bridge::sim::{self, SimConfig, SimHandle};
use steward_bridge::{BridgeConfig, Link};
use steward_core::robot::{ActionReport, ActionRequest, Heard, Outcome, RobotEvent};
use zenoh::Wait;

const WAIT: Duration = Duration::from_secs(10);

fn start(config: SimConfig) -> (SimHandle, Link) {
    let robot = sim::spawn_embedded(config).unwrap();
    let link = Link::connect(&robot.link_config()).unwrap();
    link.wait_for_robot(WAIT).unwrap();
    (robot, link)
}

/// Runs an action over the link: its result, and the speech and percepts on the way.
fn act(link: &Link, r: ActionRequest) -> (ActionReport, Vec<Heard>, usize) {
    link.start(&r).unwrap();
    let deadline = Instant::now() + WAIT;
    let (mut heard, mut percepts) = (Vec::new(), 0);
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match link.recv_timeout(left) {
            Some(RobotEvent::Result(report)) if report.id == r.id => {
                return (report, heard, percepts);
            }
            Some(RobotEvent::Heard(h)) => heard.push(h),
            Some(RobotEvent::Percept(_)) => percepts += 1,
            Some(RobotEvent::Arrived | RobotEvent::Progress { .. }) => {}
            Some(other) => panic!("{}: unexpected {other:?}", r.call),
            None => panic!("{}: no result within {WAIT:?}", r.call),
        }
    }
}

fn ok(link: &Link, r: ActionRequest) -> ActionReport {
    let call = r.call.clone();
    let (report, _, _) = act(link, r);
    assert_eq!(report.outcome, Outcome::Succeeded, "{call}");
    report
}

/// A whole order for a pepsi for Alice; what she said, and the percepts seen.
fn order(link: &Link) -> (Vec<Heard>, usize) {
    let mut all_heard = Vec::new();
    let mut percepts = 0;
    for r in [
        request("moveto", &["alice"]),
        request("askorder", &["alice"]),
    ] {
        ok(link, r);
    }
    let (_, heard, _) = act(
        link,
        about(request("askobjloc", &["pepsi1", "alice"]), "pepsi", None),
    );
    all_heard.extend(heard);
    for r in [
        request("moveto", &["endtable1"]),
        request("detplane", &["endtable1_plane1"]),
        request("setlifterheight", &["endtable1_plane1"]),
    ] {
        let (_, _, n) = act(link, r);
        percepts += n;
    }
    let report = ok(
        link,
        about(request("checkdistance", &["pepsi1"]), "pepsi", None),
    );
    let (at, d) = sighting(report.percept.as_ref().unwrap(), "pepsi").unwrap();
    assert_eq!(class(d), "prefetch");
    for r in [
        about(request("fetch", &["pepsi1"]), "pepsi", Some(at)),
        request("liftup", &[]),
        request("stepback", &[]),
        about(request("putinbasket", &["pepsi1"]), "pepsi", None),
        request("moveto", &["alice"]),
        about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
    ] {
        ok(link, r);
    }
    (all_heard, percepts)
}

#[test]
fn a_whole_order_runs_through_the_link_and_the_world_agrees() {
    let (robot, link) = start(SimConfig::default());
    let began = Instant::now();
    let (heard, percepts) = order(&link);
    let took = began.elapsed();
    assert_eq!(
        heard,
        [Heard {
            speaker: Some("alice".into()),
            text: "on the end table".into()
        }]
    );
    assert!(percepts > 0, "percepts stream while the robot acts");
    // At the default speed an order is a fraction of a second; the bound is loose so a
    // busy machine does not fail it.
    assert!(took < Duration::from_secs(5), "{took:?}");
    link.say("Here is your pepsi, Alice.", Some("alice"))
        .unwrap();
    let deadline = Instant::now() + WAIT;
    let world = loop {
        let world = link.sim_world().unwrap();
        let spoken = world
            .said
            .last()
            .is_some_and(|s| s.text.starts_with("Here is"));
        if spoken || Instant::now() > deadline {
            break world;
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    assert_eq!(
        world.said.last().map(|s| s.text.as_str()),
        Some("Here is your pepsi, Alice.")
    );
    let delivered: Vec<_> = world.deliveries_to("alice").collect();
    assert!(delivered.len() == 1 && delivered[0].kind == "pepsi" && delivered[0].is_right());
    assert_eq!(robot.world().deliveries, world.deliveries);
    robot.shutdown().unwrap();
}

#[test]
fn a_cancelled_action_ends_cancelled_where_the_robot_stopped() {
    let (robot, link) = start(SimConfig {
        speed: 10.0,
        ..SimConfig::default()
    });
    let r = request("moveto", &["sideboard1"]);
    link.start(&r).unwrap();
    let deadline = Instant::now() + WAIT;
    while !matches!(link.recv_timeout(WAIT), Some(RobotEvent::Percept(p)) if p.moving) {
        assert!(Instant::now() < deadline, "no percept while driving");
    }
    link.cancel(r.id).unwrap();
    let report = loop {
        match link.recv_timeout(WAIT) {
            Some(RobotEvent::Result(report)) => break report,
            Some(_) => {}
            None => panic!("no result after the cancel"),
        }
    };
    assert_eq!(report.outcome, Outcome::Cancelled);
    assert_ne!(report.place.as_deref(), Some("sideboard1"));
    assert!(robot.world().running.is_none());
}

#[test]
fn the_same_seed_gives_the_same_run_over_the_wire() {
    let faults = steward_bridge::sim::FaultRates::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/faults_paper.json"),
    )
    .unwrap();
    let run = || {
        let (robot, link) = start(SimConfig {
            seed: 42,
            faults: faults.clone(),
            ..SimConfig::default()
        });
        let mut seen = Vec::new();
        for r in [
            request("moveto", &["diningtable1"]),
            request("detplane", &["diningtable1_plane1"]),
            request("setlifterheight", &["diningtable1_plane1"]),
            about(
                request("checkdistance", &["applejuice1"]),
                "applejuice",
                None,
            ),
            about(request("adjustpose", &["applejuice1"]), "applejuice", None),
            request("moveto", &["bob"]),
            about(request("askobjloc", &["vitamin1", "bob"]), "vitamin", None),
        ] {
            let (mut report, heard, _) = act(&link, r);
            report.id = steward_core::robot::ActionId(0);
            seen.push((report, heard));
        }
        robot.shutdown().unwrap();
        seen
    };
    assert_eq!(run(), run());
}

#[test]
fn a_request_the_robot_cannot_read_gets_a_failed_result() {
    let (robot, _link) = start(SimConfig::default());
    // The link refuses to send a request without a name, so this one goes raw, and its
    // result is watched raw too (the link accepts results only for what it started).
    let session = steward_bridge::session::open(&robot.link_config()).unwrap();
    let keys = steward_bridge::Keys::default();
    let (tx, rx) = std::sync::mpsc::channel();
    let _sub = session
        .declare_subscriber(keys.result())
        .callback(move |s| {
            let _ = tx.send(s.payload().to_bytes().to_vec());
        })
        .wait()
        .unwrap();
    let publisher = session.declare_publisher(keys.request()).wait().unwrap();
    let deadline = Instant::now() + WAIT;
    while !publisher.matching_status().wait().unwrap().matching() {
        assert!(Instant::now() < deadline, "the simulator never subscribed");
        std::thread::sleep(Duration::from_millis(2));
    }
    publisher
        .put(r#"{"v":1,"id":77,"action":{"name":"","args":[]}}"#)
        .wait()
        .unwrap();
    let payload = rx
        .recv_timeout(WAIT)
        .expect("a result for the broken request");
    let msg: steward_bridge::wire::ResultMsg = steward_bridge::wire::decode(&payload).unwrap();
    assert_eq!(msg.id, 77);
    assert_eq!(msg.outcome, steward_bridge::wire::Status::Failed);
    let reason = msg.reason.unwrap_or_default();
    assert!(
        reason.contains("could not read the request") && reason.contains("no name"),
        "{reason}"
    );
}

#[test]
fn shutting_the_simulator_down_is_seen_as_the_robots_loss() {
    let (robot, link) = start(SimConfig::default());
    assert_eq!(link.recv_timeout(WAIT), Some(RobotEvent::Arrived));
    robot.shutdown().unwrap();
    // The percept a robot sends when someone starts to listen may come first.
    let next = std::iter::from_fn(|| link.recv_timeout(Duration::from_secs(1)))
        .find(|e| !matches!(e, RobotEvent::Percept(_)));
    assert_eq!(next, Some(RobotEvent::Lost));
}

/// A reasoner that connects hears at once where the idle robot stands and what it
/// holds, with nothing seen (so a seeded run stays the same).
#[test]
fn a_link_that_connects_gets_the_idle_robots_whereabouts() {
    let (_robot, link) = start(SimConfig::default());
    let status = std::iter::from_fn(|| link.recv_timeout(WAIT))
        .find_map(|e| match e {
            RobotEvent::Percept(p) => Some(p),
            _ => None,
        })
        .expect("a percept while idle");
    assert_eq!(status.place.as_deref(), Some("alice"));
    assert!(!status.moving);
    assert!(status.objects.is_empty() && status.planes.is_empty());
    assert_eq!(status.basket, Some(0));
    assert!(status.hand.is_some_and(|h| h.pressure == 0.0));
}

#[test]
fn a_simulator_under_another_prefix_on_a_chosen_endpoint_is_reached_there() {
    let ep = endpoint();
    let robot = sim::spawn(
        &BridgeConfig::listen_on(&ep).with_prefix("lab/kejia"),
        SimConfig::default(),
    )
    .unwrap();
    assert_eq!(robot.endpoint(), Some(ep.as_str()));
    let link = Link::connect(&BridgeConfig::connect_to(&ep).with_prefix("lab/kejia")).unwrap();
    link.wait_for_robot(WAIT).unwrap();
    let report = ok(&link, request("moveto", &["kitchen1"]));
    assert_eq!(report.place.as_deref(), Some("kitchen1"));
}

#[test]
fn a_link_in_client_mode_reaches_a_listening_simulator() {
    let (robot, _) = start(SimConfig::default());
    let client = BridgeConfig {
        mode: Some(steward_bridge::Mode::Client),
        ..robot.link_config()
    };
    let link = Link::connect(&client).unwrap();
    link.wait_for_robot(WAIT).unwrap();
    let report = ok(&link, request("moveto", &["bob"]));
    assert_eq!(report.place.as_deref(), Some("bob"));
}

/// A long action says how it goes: progress messages (protocol version 3) for its id,
/// each needing less than the one before, then its result.
#[test]
fn a_long_drive_sends_progress_until_its_result() {
    let (robot, link) = start(SimConfig {
        speed: 20.0,
        ..SimConfig::default()
    });
    let r = request("moveto", &["sideboard1"]);
    link.start(&r).unwrap();
    let mut lefts = Vec::new();
    let report = loop {
        match link.recv_timeout(WAIT) {
            Some(RobotEvent::Progress { id, left }) => {
                assert_eq!(id, r.id);
                lefts.push(left);
            }
            Some(RobotEvent::Result(report)) => break report,
            Some(_) => {}
            None => panic!("no result of the drive"),
        }
    };
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert!(!lefts.is_empty(), "no progress on a long drive");
    assert!(lefts.windows(2).all(|w| w[1] < w[0]), "{lefts:?}");
    robot.shutdown().unwrap();
}

/// The schedule's `silent`: the robot stays, sends percepts, and never ends the look;
/// a cancel ends it, cancelled.
#[test]
fn a_silent_action_ends_only_when_cancelled() {
    let home = steward_core::Home::paper();
    let world = steward_core::World::paper();
    let text = r#"{"version": 1, "rules": [{"when": {"action": "checkdistance"},
        "then": [{"silent": {}}]}]}"#;
    let schedule = sim::Schedule::parse(text, "<test>", &home, &world).unwrap();
    let (robot, link) = start(SimConfig {
        speed: 50.0,
        schedule,
        ..SimConfig::default()
    });
    let r = about(request("checkdistance", &["pepsi1"]), "pepsi", None);
    link.start(&r).unwrap();
    let mut percepts = 0;
    let until = Instant::now() + Duration::from_millis(600);
    while Instant::now() < until {
        match link.recv_timeout(Duration::from_millis(50)) {
            Some(RobotEvent::Percept(_)) => percepts += 1,
            Some(RobotEvent::Result(r)) => panic!("a silent look ended: {r:?}"),
            Some(RobotEvent::Progress { .. }) => panic!("a silent look sent progress"),
            _ => {}
        }
    }
    assert!(percepts > 0, "the silent robot sent no percepts");
    link.cancel(r.id).unwrap();
    let report = loop {
        match link.recv_timeout(WAIT) {
            Some(RobotEvent::Result(report)) => break report,
            Some(_) => {}
            None => panic!("no result after the cancel"),
        }
    };
    assert_eq!(report.outcome, Outcome::Cancelled);
    robot.shutdown().unwrap();
}
