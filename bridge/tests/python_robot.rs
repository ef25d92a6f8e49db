//! The proof that `docs/protocol.md` is enough to write a robot: the Python robot of
//! `examples/python_robot.py`, written from that page with the `eclipse-zenoh` package,
//! answers every action of the domain through the bridge.

mod common;

use common::*;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use steward_bridge::{BridgeConfig, Link};
use steward_core::robot::{ActionReport, ActionRequest, Heard, Outcome, RobotEvent};

const WAIT: Duration = Duration::from_secs(20);

fn script() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/python_robot.py")
}

/// Ends the Python robot when the test ends, however it ends.
struct Robot(Child);

impl Drop for Robot {
    fn drop(&mut self) {
        drop(self.0.stdin.take());
        let deadline = Instant::now() + Duration::from_secs(5);
        while Instant::now() < deadline {
            if let Ok(Some(_)) = self.0.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn python_zenoh_is_installed() {
    let probe = Command::new("python3")
        .args(["-c", "import zenoh"])
        .output();
    match probe {
        Ok(out) if out.status.success() => {}
        Ok(out) => panic!(
            "the Python robot needs the zenoh package: pip install eclipse-zenoh==1.10.0\n{}",
            String::from_utf8_lossy(&out.stderr)
        ),
        Err(e) => panic!(
            "python3 is needed to run examples/python_robot.py ({e}); then pip install eclipse-zenoh==1.10.0"
        ),
    }
}

/// Runs an action on the Python robot: its result, and what was heard on the way.
fn act(link: &Link, r: ActionRequest) -> (ActionReport, Vec<Heard>) {
    link.start(&r).unwrap();
    let deadline = Instant::now() + WAIT;
    let mut heard = Vec::new();
    loop {
        match link.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
            Some(RobotEvent::Result(report)) if report.id == r.id => return (report, heard),
            Some(RobotEvent::Heard(h)) => heard.push(h),
            Some(RobotEvent::Percept(_) | RobotEvent::Arrived) => {}
            Some(other) => panic!("{}: unexpected {other:?}", r.call),
            None => panic!(
                "{}: no result from the Python robot within {WAIT:?}",
                r.call
            ),
        }
    }
}

fn ok(link: &Link, r: ActionRequest) -> ActionReport {
    let call = r.call.clone();
    let (report, _) = act(link, r);
    assert_eq!(report.outcome, Outcome::Succeeded, "{call}");
    report
}

#[test]
fn the_python_robot_answers_every_action_through_the_bridge() {
    python_zenoh_is_installed();
    let ep = endpoint();
    let link = Link::connect(&BridgeConfig::listen_on(&ep)).unwrap();
    let mut child = Command::new("python3")
        .arg(script())
        .args(["--connect", &ep])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("python3 runs");
    let stdout = child.stdout.take().expect("stdout is piped");
    let _robot = Robot(child);
    let (tx, ready) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    let line = ready
        .recv_timeout(WAIT)
        .expect("the Python robot says it is ready");
    assert!(line.contains("ready"), "{line}");
    link.wait_for_robot(WAIT).unwrap();

    let report = ok(&link, request("moveto", &["alice"]));
    assert_eq!(report.place.as_deref(), Some("alice"));
    ok(&link, request("askorder", &["alice"]));
    let (report, heard) = act(
        &link,
        about(request("askobjloc", &["pepsi1", "alice"]), "pepsi", None),
    );
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert_eq!(
        heard,
        [Heard {
            speaker: Some("alice".into()),
            text: "on the dining table".into()
        }]
    );
    assert_eq!(
        ok(&link, request("moveto", &["diningtable1"]))
            .place
            .as_deref(),
        Some("diningtable1")
    );
    ok(&link, request("detplane", &["diningtable1_plane1"]));
    let report = ok(&link, request("setlifterheight", &["diningtable1_plane1"]));
    assert!(!report.percept.unwrap().planes.is_empty());
    let report = ok(
        &link,
        about(request("checkdistance", &["pepsi1"]), "pepsi", None),
    );
    let (at, _) = sighting(report.percept.as_ref().unwrap(), "pepsi").expect("the pepsi is seen");
    ok(
        &link,
        about(request("adjustpose", &["pepsi1"]), "pepsi", None),
    );
    ok(
        &link,
        about(request("adjustgotopose", &["pepsi1"]), "pepsi", None),
    );
    let report = ok(
        &link,
        about(request("fetch", &["pepsi1"]), "pepsi", Some(at)),
    );
    let hand = report.percept.unwrap().hand.unwrap();
    assert!(hand.closed && hand.pressure > 0.0);
    ok(&link, request("liftup", &[]));
    ok(&link, request("stepback", &[]));
    let report = ok(
        &link,
        about(request("putinbasket", &["pepsi1"]), "pepsi", None),
    );
    assert_eq!(report.percept.unwrap().basket, Some(1));
    ok(&link, request("moveto", &["alice"]));
    let report = ok(
        &link,
        about(request("handover", &["pepsi1", "alice"]), "pepsi", None),
    );
    assert_eq!(report.percept.unwrap().basket, Some(0));

    ok(&link, request("moveto", &["sidetable1"]));
    ok(&link, about(request("fetch", &["coke1"]), "coke", None));
    ok(&link, request("liftup", &[]));
    ok(&link, request("stepback", &[]));
    ok(
        &link,
        about(request("putinbasket", &["coke1"]), "coke", None),
    );
    ok(&link, about(request("putdown", &["coke1"]), "coke", None));

    let (report, _) = act(&link, request("handover", &["coke1", "bob"]));
    assert!(
        matches!(report.outcome, Outcome::Failed { .. }),
        "{report:?}"
    );
    let (report, _) = act(&link, request("fly", &["kitchen1"]));
    assert!(
        matches!(&report.outcome, Outcome::Failed { reason } if reason.contains("cannot 'fly'"))
    );
    link.say("Here is your pepsi, Alice.", Some("alice"))
        .unwrap();

    drop(_robot);
    assert_eq!(
        link.recv_timeout(Duration::from_secs(5)),
        Some(RobotEvent::Lost)
    );
}
