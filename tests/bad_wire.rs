//! A bad wire: a real `steward chat --connect` serving Alice's pepsi from a real `steward
//! sim` in another process, while a third Zenoh session (this test, on loopback, without
//! multicast scouting) puts what no robot should send on the robot's keys: another
//! protocol version, garbage, truncated JSON, fields of the wrong type, version 2's
//! people in a percept that cannot be believed (a position out of range, a confidence
//! of 2, a person without a track), a result for an action never started, a second
//! result for one that ended, and a result for an action cut off when the robot was
//! lost. (Version 1 messages are still read: the intruder's are of both versions.) Each is written to steward's log (stderr) with what
//! was skipped and why, none reaches the conversation or the robot's voice, and the
//! order is served.

mod process;

use process::{Steward, free_endpoint};
use std::time::{Duration, Instant};
use steward_bridge::{BridgeConfig, Keys};
use zenoh::{Session, Wait};

const WAIT: Duration = Duration::from_secs(60);

fn sim(ep: &str) -> Steward {
    let mut s = Steward::start(&["sim", "--listen", ep, "--no-answers", "--speed", "10"]);
    s.wait_for("ready under", WAIT);
    s
}

/// `steward chat` driving the robot at `robot`, and listening at `own` for the
/// intruder.
fn chat(robot: &str, own: &str) -> Steward {
    Steward::start(&[
        "chat",
        "--connect",
        robot,
        "--listen",
        own,
        "--no-memory",
        "-v",
    ])
}

/// A Zenoh session of its own that puts raw bytes on the robot's keys.
struct Intruder {
    session: Session,
    keys: Keys,
}

impl Intruder {
    fn connect(endpoint: &str) -> Intruder {
        let session = steward_bridge::session::open(&BridgeConfig::connect_to(endpoint))
            .expect("a session on loopback");
        Intruder {
            session,
            keys: Keys::default(),
        }
    }

    /// Puts `payload` on `key` once steward's subscriber is known (a put before is lost).
    fn put(&self, key: &str, payload: &[u8]) {
        let publisher = self
            .session
            .declare_publisher(key.to_string())
            .wait()
            .expect("a publisher");
        let deadline = Instant::now() + WAIT;
        while !publisher
            .matching_status()
            .wait()
            .expect("a matching status")
            .matching()
        {
            assert!(
                Instant::now() < deadline,
                "steward never subscribed to {key}"
            );
            std::thread::sleep(Duration::from_millis(5));
        }
        publisher.put(payload.to_vec()).wait().expect("the put");
    }
}

/// The number N of a line `  [aN] action: ...`.
fn action_id(line: &str) -> u64 {
    line.trim()
        .strip_prefix("[a")
        .and_then(|l| l.split_once(']'))
        .and_then(|(n, _)| n.parse().ok())
        .unwrap_or_else(|| panic!("no action id in {line:?}"))
}

/// A skipped message is in the log and nowhere in the conversation.
fn logged_not_said(chat: &Steward, what: &str) {
    assert!(
        chat.log.iter().any(|l| l.contains(what)),
        "{what:?} is not in the log:\n{}",
        chat.log.join("\n")
    );
    let conversation: Vec<&String> = chat
        .transcript
        .iter()
        .filter(|l| !chat.log.contains(l))
        .collect();
    assert!(
        conversation.iter().all(|l| !l.contains(what)),
        "{what:?} reached the conversation:\n{}",
        chat.text()
    );
}

#[test]
fn bad_messages_mid_order_are_logged_and_skipped_and_the_pepsi_is_served() {
    let robot_ep = free_endpoint();
    let own_ep = free_endpoint();
    let mut robot = sim(&robot_ep);
    let mut chat = chat(&robot_ep, &own_ep);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);

    // Mid-order, the robot waiting for Alice's answer.
    let wire = Intruder::connect(&own_ep);
    let k = &wire.keys;
    let person = |p: &str| {
        format!(
            r#"{{"v":2,"time":1,"base":{{"x":0,"y":0,"theta":0}},"camera":{{"position":[0,0,1],"orientation":[0,0,0,1]}},"gripper":{{"position":[0,0,1],"orientation":[0,0,0,1]}},"people":[{p}]}}"#
        )
    };
    let out_of_range = person(r#"{"track":"t1","position":[1e999,0,0],"confidence":0.9}"#);
    let too_sure = person(r#"{"track":"t1","position":[1,0,0],"confidence":2}"#);
    let no_track = person(r#"{"track":"","position":[1,0,0],"gesture":"waving","confidence":0.9}"#);
    let cases: [(String, &[u8], &str); 14] = [
        (
            k.result(),
            br#"{"v":99,"id":1,"outcome":"succeeded"}"#,
            "protocol version 99, but this steward speaks version 3 (and reads version 1)",
        ),
        (
            k.result(),
            br#"{"id":1,"outcome":"succeeded"}"#,
            "no \"v\" field",
        ),
        (
            k.result(),
            br#"{"v":1,"id":4242,"outcome":"succeeded"}"#,
            "a result for action a4242, which this steward did not start; skipped",
        ),
        (
            k.result(),
            b"<html>502 Bad Gateway</html>",
            "action/result could not be read (line 1, column 1: expected value)",
        ),
        (
            k.result(),
            br#"{"v":1,"id":1,"outc"#,
            "action/result could not be read (line 1, column 19: EOF while parsing a string)",
        ),
        (
            k.result(),
            br#"{"v":1,"id":"one","outcome":"succeeded"}"#,
            "action/result could not be read (line 1, column 17: invalid type: string \"one\", expected u64)",
        ),
        (
            k.result(),
            b"",
            "action/result could not be read (line 1, column 1: EOF while parsing a value)",
        ),
        (
            k.result(),
            &[0xff, 0xfe, 0x00, 0x01],
            "action/result could not be read (the payload is not UTF-8 text)",
        ),
        (
            k.percept(),
            br#"{"v":1,"time":"noon","base":[]}"#,
            "percept could not be read (line 1, column 31: invalid type: string \"noon\", expected f64)",
        ),
        (
            k.heard(),
            br#"{"v":1,"speaker":7,"text":"bring me a coke"}"#,
            "speech/heard could not be read (line 1, column 18: invalid type: integer `7`, expected a string)",
        ),
        (
            k.heard(),
            br#"{"v":4,"speaker":"alice","text":"bring me a coke"}"#,
            "speech/heard could not be read (protocol version 4",
        ),
        (k.percept(), out_of_range.as_bytes(), "number out of range)"),
        (
            k.percept(),
            too_sure.as_bytes(),
            "percept could not be read (people[0].confidence is 2, outside 0..1)",
        ),
        (
            k.percept(),
            no_track.as_bytes(),
            "percept could not be read (people[0].track is empty)",
        ),
    ];
    for (key, payload, why) in &cases {
        wire.put(key, payload);
        chat.wait_for(why, WAIT);
    }
    // Still waiting for Alice, who answers.
    chat.send(":plan");
    chat.wait_for("-> ", WAIT);
    chat.send("on the end table");
    let ended = chat.wait_for("moveto(endtable1): succeeded", WAIT);
    let id = action_id(&ended);
    // A stale copy of that result, saying otherwise.
    wire.put(
        &k.result(),
        format!(r#"{{"v":1,"id":{id},"outcome":"failed","reason":"a stale copy"}}"#).as_bytes(),
    );
    chat.wait_for(
        &format!("a second result for action a{id}, which had already ended; skipped"),
        WAIT,
    );
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.send(":world");
    chat.close_input();
    assert!(chat.wait_exit(WAIT).success(), "{}", chat.text());
    robot.kill();

    for (_, _, why) in &cases {
        logged_not_said(&chat, why);
    }
    logged_not_said(&chat, &format!("a second result for action a{id}"));
    let t = chat.text();
    assert!(t.contains("alice got pepsi_can (pepsi)"), "{t}");
    // Nothing skipped was taken for what it claimed: no order for a coke, no failure.
    assert!(
        !t.contains("coke (heard)") && !t.contains("bring me a coke\n"),
        "{t}"
    );
    assert!(!t.contains(": failed"), "{t}");
    assert!(!t.contains("a stale copy"), "{t}");
    assert_eq!(t.matches("where is the pepsi?").count(), 1, "{t}");
    // And the robot said none of it aloud.
    let said: Vec<&String> = robot
        .transcript
        .iter()
        .filter(|l| l.contains("says"))
        .collect();
    assert!(!said.is_empty(), "{}", robot.text());
    assert!(
        said.iter()
            .all(|l| !l.contains("skipped") && !l.contains("could not be read")),
        "{}",
        robot.text()
    );
}

#[test]
fn a_result_for_an_action_cut_off_by_the_robots_loss_is_logged_and_skipped() {
    let robot_ep = free_endpoint();
    let own_ep = free_endpoint();
    let mut robot = sim(&robot_ep);
    let mut chat = chat(&robot_ep, &own_ep);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for("moveto(endtable1): succeeded", WAIT);
    // At the end table, working at the pepsi: the robot dies, and comes back with no
    // memory of what it was doing. steward cancels that action and plans again.
    robot.kill();
    chat.wait_for("the robot is gone", WAIT);
    let _robot = sim(&robot_ep);
    chat.wait_for("the robot is back", WAIT);
    // The action that was running: started, and never ended.
    let started: Vec<u64> = chat
        .transcript
        .iter()
        .filter(|l| l.trim().starts_with("[a") && l.ends_with(" ..."))
        .map(|l| action_id(l))
        .collect();
    let cut = *started
        .iter()
        .rfind(|&&n| {
            !chat
                .transcript
                .iter()
                .any(|l| l.trim().starts_with(&format!("[a{n}] ")) && !l.ends_with(" ..."))
        })
        .unwrap_or_else(|| panic!("no action was running:\n{}", chat.text()));
    // Its result after all, late: from the old robot, had the network come back.
    let wire = Intruder::connect(&own_ep);
    wire.put(
        &wire.keys.result(),
        format!(r#"{{"v":1,"id":{cut},"outcome":"succeeded"}}"#).as_bytes(),
    );
    chat.wait_for(
        &format!("a result for action a{cut}, which I no longer wait for"),
        WAIT,
    );
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    assert!(chat.wait_exit(WAIT).success(), "{}", chat.text());
    logged_not_said(&chat, &format!("a result for action a{cut}"));
    // The late result did not count as the end of that action.
    let t = chat.text();
    assert!(
        !t.lines()
            .any(|l| l.trim().starts_with(&format!("[a{cut}] ")) && l.contains(": succeeded")),
        "{t}"
    );
}
