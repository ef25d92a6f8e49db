//! The link over real Zenoh sessions on loopback, against a bare robot made of raw
//! Zenoh calls: every message type crosses and comes back unchanged, with every field of
//! version 2 (tracks, report, met, people), what cannot be read is reported and skipped,
//! results are accepted once, a `met` only from an action that meets people, and the
//! robot's arrival and loss are seen.

mod common;

use common::*;
use nalgebra::{Isometry2, Isometry3, Point3, Translation3, UnitQuaternion, Vector2};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;
use steward_bridge::wire::convert::{
    heard_to_wire, percept_to_wire, report_to_wire, request_from_wire,
};
use steward_bridge::wire::{self, CancelMsg, PerceptMsg, RequestMsg, SayMsg, WIRE_VERSION};
use steward_bridge::{BridgeConfig, BridgeError, Keys, Link};
use steward_core::robot::{
    ActionReport, GripperState, Heard, Met, Outcome, Percept, RobotEvent, SeenObject, SeenPerson,
    SeenPlane,
};
use zenoh::pubsub::Publisher;
use zenoh::{Session, Wait};

const WAIT: Duration = Duration::from_secs(5);

/// A robot of bare Zenoh calls: what the link sends arrives on `heard_by`.
struct BareRobot {
    session: Session,
    keys: Keys,
    heard_by: Receiver<(String, Vec<u8>)>,
    _token: zenoh::liveliness::LivelinessToken,
    _subs: Vec<zenoh::pubsub::Subscriber<()>>,
}

impl BareRobot {
    fn listening(endpoint: &str) -> BareRobot {
        let session = steward_bridge::session::open(&BridgeConfig::listen_on(endpoint)).unwrap();
        let keys = Keys::default();
        let (tx, heard_by) = channel();
        let mut subs = Vec::new();
        for key in [keys.request(), keys.cancel(), keys.say()] {
            let t = tx.clone();
            let k = key.clone();
            subs.push(
                session
                    .declare_subscriber(key)
                    .callback(move |s| {
                        let _ = t.send((k.clone(), s.payload().to_bytes().to_vec()));
                    })
                    .wait()
                    .unwrap(),
            );
        }
        let token = session
            .liveliness()
            .declare_token(keys.alive())
            .wait()
            .unwrap();
        BareRobot {
            session,
            keys,
            heard_by,
            _token: token,
            _subs: subs,
        }
    }

    /// Puts a payload once the link's subscriber is known (a put before is lost).
    fn put(&self, key: &str, payload: impl Into<zenoh::bytes::ZBytes>) {
        let publisher: Publisher = self
            .session
            .declare_publisher(key.to_string())
            .wait()
            .unwrap();
        let deadline = std::time::Instant::now() + WAIT;
        while !publisher.matching_status().wait().unwrap().matching() {
            assert!(
                std::time::Instant::now() < deadline,
                "the link never subscribed to {key}"
            );
            std::thread::sleep(Duration::from_millis(2));
        }
        publisher.put(payload).wait().unwrap();
    }

    fn received(&self) -> (String, Vec<u8>) {
        self.heard_by
            .recv_timeout(WAIT)
            .expect("the robot received a message")
    }
}

fn connected(endpoint: &str) -> Link {
    let link = Link::connect(&BridgeConfig::connect_to(endpoint)).unwrap();
    link.wait_for_robot(WAIT).unwrap();
    link
}

/// The next event that is not the robot's arrival.
fn next(link: &Link) -> RobotEvent {
    loop {
        match link.recv_timeout(WAIT) {
            Some(RobotEvent::Arrived) => continue,
            Some(event) => return event,
            None => panic!("no event within {WAIT:?}"),
        }
    }
}

fn percept() -> Percept {
    Percept {
        time: 12.3,
        moving: true,
        base: Isometry2::new(Vector2::new(6.5, 2.9), -1.2),
        camera: Isometry3::from_parts(
            Translation3::new(6.5, 2.8, 1.2),
            UnitQuaternion::from_euler_angles(0.0, 0.5, -1.2),
        ),
        gripper: Isometry3::from_parts(
            Translation3::new(6.5, 2.5, 0.81),
            UnitQuaternion::from_euler_angles(0.0, 0.0, -1.2),
        ),
        objects: vec![SeenObject {
            label: "pepsi".into(),
            position: Point3::new(0.71, -0.02, -0.31),
            confidence: 0.93,
        }],
        planes: vec![SeenPlane {
            centre: Point3::new(0.8, 0.0, -0.4),
            height: 0.751,
        }],
        people: vec![
            SeenPerson {
                track: "t4".into(),
                position: Point3::new(2.1, 0.4, -0.3),
                gesture: Some("waving".into()),
                posture: Some("sitting".into()),
                clothes: vec![
                    ("blue".into(), "tshirt".into()),
                    ("black".into(), "coat".into()),
                ],
                confidence: 0.9,
            },
            SeenPerson {
                track: "t5".into(),
                position: Point3::new(3.0, -1.0, 0.0),
                gesture: None,
                posture: None,
                clothes: vec![],
                confidence: 0.55,
            },
        ],
        hand: Some(GripperState {
            closed: true,
            pressure: 2.47,
            stuck: false,
        }),
        basket: Some(1),
        place: Some("diningtable1".into()),
    }
}

/// Equal, up to the last bit of a planar rotation's angle.
fn assert_same_percept(a: &Percept, b: &Percept) {
    assert!((a.base.translation.vector - b.base.translation.vector).norm() < 1e-12);
    assert!((a.base.rotation.angle() - b.base.rotation.angle()).abs() < 1e-12);
    let mut b2 = b.clone();
    b2.base = a.base;
    assert_eq!(a, &b2);
}

#[test]
fn every_message_type_crosses_the_sessions_and_comes_back_unchanged() {
    let ep = endpoint();
    let robot = BareRobot::listening(&ep);
    let link = connected(&ep);

    let sent = about(
        request("askobjloc", &["pepsi1", "alice"]),
        "pepsi",
        Some(Point3::new(8.35, 3.5, 0.61)),
    );
    let sent = steward_core::robot::ActionRequest {
        say: Some("Alice, where is the pepsi?".into()),
        tracks: [("alice".to_string(), "t1".to_string())].into(),
        report: Some("3".into()),
        ..sent
    };
    link.start(&sent).unwrap();
    let (key, payload) = robot.received();
    assert_eq!(key, robot.keys.request());
    let got = request_from_wire(wire::decode::<RequestMsg>(&payload).unwrap()).unwrap();
    assert_eq!(got, sent);

    link.say("Here is your pepsi, Alice.", Some("alice"))
        .unwrap();
    let (key, payload) = robot.received();
    assert_eq!(key, robot.keys.say());
    let say: SayMsg = wire::decode(&payload).unwrap();
    assert_eq!(
        (say.text.as_str(), say.to.as_deref()),
        ("Here is your pepsi, Alice.", Some("alice"))
    );

    link.cancel(sent.id).unwrap();
    let (key, payload) = robot.received();
    assert_eq!(key, robot.keys.cancel());
    assert_eq!(wire::decode::<CancelMsg>(&payload).unwrap().id, sent.id.0);

    let heard = Heard {
        speaker: Some("alice".into()),
        text: "on the end table".into(),
    };
    robot.put(&robot.keys.heard(), wire::encode(&heard_to_wire(&heard)));
    assert_eq!(next(&link), RobotEvent::Heard(heard));

    let p = percept();
    robot.put(
        &robot.keys.percept(),
        wire::encode(&PerceptMsg {
            v: WIRE_VERSION,
            body: percept_to_wire(&p),
        }),
    );
    match next(&link) {
        RobotEvent::Percept(got) => assert_same_percept(&p, &got),
        other => panic!("{other:?}"),
    }

    let report = ActionReport {
        id: sent.id,
        outcome: Outcome::Failed {
            reason: "Alice walked away".into(),
        },
        place: Some("alice".into()),
        percept: Some(p.clone()),
        met: None,
    };
    robot.put(&robot.keys.result(), wire::encode(&report_to_wire(&report)));
    match next(&link) {
        RobotEvent::Result(got) => {
            assert_eq!(
                (got.id, &got.outcome, &got.place),
                (report.id, &report.outcome, &report.place)
            );
            assert_same_percept(&p, got.percept.as_ref().unwrap());
        }
        other => panic!("{other:?}"),
    }
    assert!(link.pending().is_empty());
}

#[test]
fn what_cannot_be_read_is_reported_and_skipped_and_the_link_goes_on() {
    let ep = endpoint();
    let robot = BareRobot::listening(&ep);
    let link = connected(&ep);
    let bad: Vec<(String, Vec<u8>, &str)> = vec![
        (
            robot.keys.result(),
            b"not json at all".to_vec(),
            "line 1, column 2",
        ),
        (
            robot.keys.percept(),
            br#"{"v":4,"time":0}"#.to_vec(),
            "protocol version 4",
        ),
        (
            robot.keys.heard(),
            br#"{"text":"hello"}"#.to_vec(),
            "no \"v\" field",
        ),
        (
            robot.keys.heard(),
            br#"{"v":1,"text":42}"#.to_vec(),
            "invalid type",
        ),
        (robot.keys.heard(), vec![0xff, 0x00, 0xfe], "not UTF-8"),
        (
            robot.keys.result(),
            br#"{"v":1,"id":3,"outcome":"exploded"}"#.to_vec(),
            "unknown variant",
        ),
        (robot.keys.percept(), br#"[1,2,3]"#.to_vec(), "invalid type"),
    ];
    for (key, payload, why) in bad {
        robot.put(&key, payload);
        match next(&link) {
            RobotEvent::Skipped(text) => {
                assert!(text.contains(&key) && text.contains(why), "{text}");
            }
            other => panic!("{other:?}"),
        }
    }
    robot.put(
        &robot.keys.heard(),
        r#"{"v":1,"text":"still here","extra":true}"#,
    );
    assert_eq!(
        next(&link),
        RobotEvent::Heard(Heard {
            speaker: None,
            text: "still here".into()
        })
    );
}

#[test]
fn a_result_is_accepted_once_and_only_for_a_started_action() {
    let ep = endpoint();
    let robot = BareRobot::listening(&ep);
    let link = connected(&ep);
    let result =
        |id: u64| format!(r#"{{"v":1,"id":{id},"outcome":"succeeded","place":"kitchen1"}}"#);
    robot.put(&robot.keys.result(), result(999_999));
    assert!(matches!(next(&link), RobotEvent::Skipped(t) if t.contains("did not start")));

    let r = request("moveto", &["kitchen1"]);
    link.start(&r).unwrap();
    assert_eq!(link.pending(), [r.id]);
    assert!(matches!(link.start(&r), Err(BridgeError::DuplicateAction(id)) if id == r.id));
    robot.received();
    robot.put(&robot.keys.result(), result(r.id.0));
    assert!(
        matches!(next(&link), RobotEvent::Result(rep) if rep.id == r.id && rep.place.as_deref() == Some("kitchen1"))
    );
    robot.put(&robot.keys.result(), result(r.id.0));
    assert!(matches!(next(&link), RobotEvent::Skipped(t) if t.contains("second result")));
    assert!(matches!(link.cancel(r.id), Err(BridgeError::NotRunning(_))));
}

/// Progress (version 3) moves only an action that runs: progress for another id, or
/// with a time that is no number of seconds, is said and skipped.
#[test]
fn progress_is_passed_on_only_for_an_action_running() {
    let ep = endpoint();
    let robot = BareRobot::listening(&ep);
    let link = connected(&ep);
    let progress = |id: u64, left: &str| format!(r#"{{"v":3,"id":{id},"left_s":{left}}}"#);
    robot.put(&robot.keys.progress(), progress(999_999, "5"));
    assert!(matches!(next(&link), RobotEvent::Skipped(t) if t.contains("not running")));
    let r = request("moveto", &["kitchen1"]);
    link.start(&r).unwrap();
    robot.received();
    robot.put(&robot.keys.progress(), progress(r.id.0, "-1"));
    assert!(matches!(next(&link), RobotEvent::Skipped(t) if t.contains("left_s is -1")));
    robot.put(&robot.keys.progress(), progress(r.id.0, "12.5"));
    assert_eq!(
        next(&link),
        RobotEvent::Progress {
            id: r.id,
            left: Duration::from_secs_f64(12.5)
        }
    );
}

#[test]
fn the_robots_loss_is_seen_within_a_second() {
    let ep = endpoint();
    let robot = BareRobot::listening(&ep);
    let link = Link::connect(&BridgeConfig::connect_to(&ep)).unwrap();
    assert_eq!(link.recv_timeout(WAIT), Some(RobotEvent::Arrived));
    assert!(link.robot_present());
    robot.session.close().wait().unwrap();
    assert_eq!(
        link.recv_timeout(Duration::from_secs(1)),
        Some(RobotEvent::Lost)
    );
    assert!(!link.robot_present());
}

#[test]
fn sending_with_no_robot_fails_after_the_robot_timeout() {
    let config = BridgeConfig {
        robot_timeout_ms: 200,
        ..BridgeConfig::connect_to(&endpoint())
    };
    let link = Link::connect(&config).unwrap();
    let err = link.start(&request("moveto", &["kitchen1"])).unwrap_err();
    assert!(matches!(err, BridgeError::NoRobot { .. }), "{err}");
    assert!(err.to_string().contains("steward/robot1"), "{err}");
    assert!(link.pending().is_empty());
    assert!(matches!(
        link.wait_for_robot(Duration::from_millis(100)),
        Err(BridgeError::NoRobot { .. })
    ));
    assert!(matches!(link.sim_world(), Err(BridgeError::Query { .. })));
    link.close().unwrap();
}

#[test]
fn robots_under_other_prefixes_are_not_heard() {
    let ep = endpoint();
    let _robot = BareRobot::listening(&ep);
    let config = BridgeConfig {
        robot_timeout_ms: 300,
        ..BridgeConfig::connect_to(&ep).with_prefix("steward/robot2")
    };
    let link = Link::connect(&config).unwrap();
    assert!(link.wait_for_robot(Duration::from_millis(300)).is_err());
    assert!(matches!(
        link.start(&request("liftup", &[])),
        Err(BridgeError::NoRobot { .. })
    ));
}

#[test]
fn bad_settings_fail_at_connect_with_the_reason() {
    let err = Link::connect(&BridgeConfig::listen_on("tcp/127.0.0.1"))
        .err()
        .unwrap();
    assert!(matches!(err, BridgeError::Endpoint { .. }), "{err}");
    let err = Link::connect(&BridgeConfig::default().with_prefix("a//b"))
        .err()
        .unwrap();
    assert!(matches!(err, BridgeError::Prefix { .. }), "{err}");
    let client = BridgeConfig {
        mode: Some(steward_bridge::Mode::Client),
        ..BridgeConfig::connect_to(&endpoint())
    };
    let err = Link::connect(&client).err().unwrap();
    assert!(err.to_string().contains("opening the session"), "{err}");
    let missing = BridgeConfig {
        zenoh_config: Some("/nonexistent/zenoh.json5".into()),
        ..BridgeConfig::default()
    };
    let err = Link::connect(&missing).err().unwrap();
    assert!(
        err.to_string().starts_with("/nonexistent/zenoh.json5"),
        "{err}"
    );
}

#[test]
fn a_zenoh_config_file_named_in_a_bridge_file_is_read_relative_to_it() {
    let dir = std::env::temp_dir().join(format!("steward-bridge-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ep = endpoint();
    // The Zenoh file says where to listen; the bridge file names it and the prefix.
    std::fs::write(
        dir.join("zenoh.json5"),
        format!("{{ mode: \"peer\", listen: {{ endpoints: [\"{ep}\"] }}, scouting: {{ multicast: {{ enabled: false }} }} }}"),
    )
    .unwrap();
    std::fs::write(
        dir.join("robot.json"),
        r#"{"zenoh_config": "zenoh.json5", "prefix": "lab/kejia"}"#,
    )
    .unwrap();
    let config = BridgeConfig::load(&dir.join("robot.json")).unwrap();
    assert_eq!(
        config.zenoh_config.as_deref(),
        Some(dir.join("zenoh.json5").as_path())
    );
    let robot =
        steward_bridge::sim::spawn(&config, steward_bridge::sim::SimConfig::default()).unwrap();
    let link = Link::connect(&BridgeConfig::connect_to(&ep).with_prefix("lab/kejia")).unwrap();
    link.wait_for_robot(WAIT).unwrap();
    robot.shutdown().unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

/// A `meet` result's `met` reaches the executive; the same in the result of an action
/// that meets nobody is said and skipped, and the result still ends its action.
#[test]
fn a_met_is_taken_only_from_an_action_that_meets_people() {
    let ep = endpoint();
    let robot = BareRobot::listening(&ep);
    let link = connected(&ep);
    let met = Some(Met {
        track: "t2".into(),
        person: "sophie".into(),
    });
    for (name, kept) in [("meet", true), ("askname", true), ("moveto", false)] {
        let r = request(name, &["sophie"]);
        link.start(&r).unwrap();
        robot.received();
        let report = ActionReport {
            id: r.id,
            outcome: Outcome::Succeeded,
            place: Some("sophie".into()),
            percept: None,
            met: met.clone(),
        };
        robot.put(&robot.keys.result(), wire::encode(&report_to_wire(&report)));
        if !kept {
            match next(&link) {
                RobotEvent::Skipped(why) => {
                    assert!(why.contains("only meet and askname meet people"), "{why}")
                }
                other => panic!("{other:?}"),
            }
        }
        match next(&link) {
            RobotEvent::Result(got) => {
                assert_eq!(got.id, r.id);
                assert_eq!(got.met, if kept { met.clone() } else { None }, "{name}");
            }
            other => panic!("{other:?}"),
        }
    }
    assert!(link.pending().is_empty());
}
