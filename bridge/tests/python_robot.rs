//! The proof that `docs/protocol.md` is enough to write a robot, twice over, each a
//! Python program with the `eclipse-zenoh` package driven through a real [`Link`] on
//! loopback: the toy robot of `examples/python_robot.py` answers every action of the
//! serve-drink laws and of the GPSR laws, connecting to steward or listening for it; and
//! the page's own snippet, run exactly as the page prints it, is a robot that steward
//! drives through an order and the GPSR actions.

mod common;

use common::*;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use steward_bridge::{BridgeConfig, Link};
use steward_core::robot::{ActionReport, ActionRequest, Heard, Met, Outcome, RobotEvent};

const WAIT: Duration = Duration::from_secs(20);

fn script() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/python_robot.py")
}

/// Ends a Python robot when the test ends, however it ends.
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

/// Starts `python3 SCRIPT ARGS`; with `ready`, waits until it prints a line holding it.
fn spawn(script: &Path, args: &[&str], ready: Option<&str>) -> Robot {
    python_zenoh_is_installed();
    let mut child = Command::new("python3")
        .arg(script)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("python3 runs");
    let stdout = child.stdout.take().expect("stdout is piped");
    let robot = Robot(child);
    let (tx, lines) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    if let Some(word) = ready {
        let line = lines
            .recv_timeout(WAIT)
            .expect("the Python robot says it is ready");
        assert!(line.contains(word), "{line}");
    }
    robot
}

/// Runs an action on a Python robot: its result, and what was heard on the way.
fn act(link: &Link, r: ActionRequest) -> (ActionReport, Vec<Heard>) {
    link.start(&r).unwrap();
    let deadline = Instant::now() + WAIT;
    let mut heard = Vec::new();
    loop {
        match link.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
            Some(RobotEvent::Result(report)) if report.id == r.id => return (report, heard),
            Some(RobotEvent::Heard(h)) => heard.push(h),
            Some(RobotEvent::Percept(_) | RobotEvent::Arrived | RobotEvent::Progress { .. }) => {}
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

fn failed(link: &Link, r: ActionRequest) -> String {
    let call = r.call.clone();
    match act(link, r).0.outcome {
        Outcome::Failed { reason } => reason,
        other => panic!("{call} should fail, but: {other:?}"),
    }
}

/// The request saying `text` and reporting `value`, as steward's telling actions do.
fn saying(mut r: ActionRequest, text: &str, value: Option<&str>) -> ActionRequest {
    r.say = Some(text.to_string());
    r.report = value.map(str::to_string);
    r
}

/// The request with the robot's track of `person`.
fn tracked(mut r: ActionRequest, person: &str, track: &str) -> ActionRequest {
    r.tracks.insert(person.to_string(), track.to_string());
    r
}

fn met(track: &str, person: &str) -> Option<Met> {
    Some(Met {
        track: track.into(),
        person: person.into(),
    })
}

#[test]
fn the_python_robot_answers_every_serve_drink_action_through_the_bridge() {
    let ep = endpoint();
    let link = Link::connect(&BridgeConfig::listen_on(&ep)).unwrap();
    let robot = spawn(&script(), &["--connect", &ep], Some("ready"));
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
    // Its account of itself, as a steward that starts again asks for it.
    let state = link
        .commander()
        .robot_state()
        .unwrap()
        .expect("the Python robot answers robot/state");
    assert_eq!(state.place.as_deref(), Some("alice"));
    assert_eq!(state.handed, vec![("pepsi1".into(), "alice".into())]);
    assert!(state.basket.is_empty() && state.holding.is_none() && !state.hand_full);
    assert_eq!(state.lifter.as_deref(), Some("diningtable1_plane1"));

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
    assert!(failed(&link, request("fly", &["kitchen1"])).contains("cannot 'fly'"));
    link.say("Here is your pepsi, Alice.", Some("alice"))
        .unwrap();

    drop(robot);
    assert_eq!(
        link.recv_timeout(Duration::from_secs(5)),
        Some(RobotEvent::Lost)
    );
}

/// Every action of `reasoner/domains/gpsr.bc`, with the robot listening and steward
/// connecting to it, as `steward chat --connect` does: people seen with their looks and
/// tracks, people met by name and asked theirs, every telling action, a question asked
/// and answered, following until "stop", to a site, and guiding; and the failures of
/// each kind, in the robot's words.
#[test]
fn the_python_robot_answers_every_gpsr_action_through_the_bridge() {
    let ep = endpoint();
    let robot = spawn(&script(), &["--listen", &ep], Some("ready"));
    let link = Link::connect(&BridgeConfig::connect_to(&ep)).unwrap();
    link.wait_for_robot(WAIT).unwrap();

    looking_and_surveying(&link);
    meeting_and_asking_names(&link);
    telling(&link);
    a_question_asked_and_answered(&link);
    following_and_guiding(&link);

    drop(robot);
    assert_eq!(
        link.recv_timeout(Duration::from_secs(5)),
        Some(RobotEvent::Lost)
    );
}

fn looking_and_surveying(link: &Link) {
    let report = ok(link, request("lookforpeople", &["livingroom1"]));
    let people = report.percept.expect("a look ends with a percept").people;
    let tracks: Vec<&str> = people.iter().map(|p| p.track.as_str()).collect();
    assert_eq!(tracks, ["t1", "t3"]);
    assert_eq!(people[0].gesture.as_deref(), Some("waving"));
    assert_eq!(people[0].posture.as_deref(), Some("sitting"));
    assert_eq!(people[0].clothes, [("blue".into(), "tshirt".into())]);
    assert!(people.iter().all(|p| p.confidence > 0.5));
    assert!(failed(link, request("lookforpeople", &["kitchen1"])).contains("not at kitchen1"));

    assert!(failed(link, request("survey", &["diningtable1"])).contains("not at diningtable1"));
    ok(link, request("moveto", &["diningtable1"]));
    ok(link, request("setlifterheight", &["diningtable1_plane1"]));
    let report = ok(link, request("survey", &["diningtable1"]));
    let mut kinds: Vec<String> = report
        .percept
        .unwrap()
        .objects
        .into_iter()
        .map(|o| o.label)
        .collect();
    kinds.sort();
    assert_eq!(kinds, ["coke", "coke", "pepsi"]);
}

fn meeting_and_asking_names(link: &Link) {
    ok(link, request("moveto", &["livingroom1"]));
    let report = ok(link, request("meet", &["alice"]));
    assert_eq!(report.met, met("t1", "alice"));
    assert_eq!(report.place.as_deref(), Some("alice"));
    ok(link, request("moveto", &["kitchen1"]));
    assert_eq!(
        failed(link, request("meet", &["sophie"])),
        "nobody answered to sophie here"
    );
    // A guest the robot saw as t3: found by its track, and asked their name.
    let report = ok(
        link,
        tracked(request("moveto", &["guest1"]), "guest1", "t3"),
    );
    assert_eq!(report.place.as_deref(), Some("guest1"));
    let report = ok(
        link,
        tracked(request("askname", &["guest1"]), "guest1", "t3"),
    );
    assert_eq!(report.met, met("t3", "Robin"));
    assert_eq!(
        failed(
            link,
            tracked(request("moveto", &["guest2"]), "guest2", "t9")
        ),
        "I have no track t9 (of guest2)"
    );
}

fn telling(link: &Link) {
    ok(link, request("moveto", &["alice"]));
    let tell = |name: &str, args: &[&str], text: &str, value: Option<&str>| {
        let r = tracked(saying(request(name, args), text, value), "guest1", "t3");
        ok(link, r);
    };
    tell("greet", &["alice"], "Hello, Alice. I am steward.", None);
    tell("say", &["alice", "teamname"], "My team is steward.", None);
    tell(
        "tellinfo",
        &["alice", "name", "guest1"],
        "Their name is Robin.",
        Some("Robin"),
    );
    tell(
        "tellcount",
        &["alice", "coke", "diningtable1"],
        "There are 2 cokes on the dining table.",
        Some("2"),
    );
    tell(
        "tellpeoplecount",
        &["alice", "dress(blue,tshirt)", "livingroom1"],
        "I saw 1 person in the living room.",
        Some("1"),
    );
    tell(
        "tellextreme",
        &["alice", "heaviest", "drink", "diningtable1"],
        "The heaviest thing on the dining table is the coke.",
        Some("coke"),
    );
    tell(
        "askhelp",
        &["alice"],
        "Alice, my arm is stuck. Could you free it, please?",
        None,
    );
    assert_eq!(failed(link, request("greet", &["bob"])), "bob is not here");
    assert_eq!(
        failed(link, request("greet", &["alice"])),
        "steward gave me nothing to say"
    );
}

/// `answerquestion`: the robot invites the question, the person's question comes on
/// `speech/heard` with them as the speaker, and steward's answer, said to them, ends it.
fn a_question_asked_and_answered(link: &Link) {
    let r = saying(
        request("answerquestion", &["alice"]),
        "Alice, what is your question?",
        None,
    );
    let id = r.id;
    link.start(&r).unwrap();
    let deadline = Instant::now() + WAIT;
    loop {
        match link.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
            Some(RobotEvent::Heard(h)) => {
                assert_eq!(h.speaker.as_deref(), Some("alice"));
                assert!(h.text.contains("capital"), "{h:?}");
                link.say(
                    "Amsterdam is the capital of the Netherlands.",
                    Some("alice"),
                )
                .unwrap();
            }
            Some(RobotEvent::Result(report)) if report.id == id => {
                assert_eq!(report.outcome, Outcome::Succeeded);
                return;
            }
            Some(RobotEvent::Percept(_) | RobotEvent::Progress { .. }) => {}
            other => panic!("answerquestion: {other:?}"),
        }
    }
}

fn following_and_guiding(link: &Link) {
    // Following with no end: the person says "stop" where they like, and that ends it.
    let (report, heard) = act(link, request("follow", &["alice", "none"]));
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert_eq!(report.place.as_deref(), Some("alice"));
    assert_eq!(
        heard,
        [Heard {
            speaker: Some("alice".into()),
            text: "stop".into()
        }]
    );
    ok(link, request("follow", &["alice", "livingroom1"]));
    ok(link, request("guide", &["alice", "diningroom1"]));
    // Alice is in the dining room now: a look at the living room no longer shows her.
    ok(link, request("moveto", &["livingroom1"]));
    let report = ok(link, request("lookforpeople", &["livingroom1"]));
    let tracks: Vec<String> = report
        .percept
        .unwrap()
        .people
        .into_iter()
        .map(|p| p.track)
        .collect();
    assert_eq!(tracks, ["t3"]);
    assert_eq!(
        failed(link, request("guide", &["alice", "kitchen1"])),
        "alice is not here"
    );
}

/// The one ```python block of `docs/protocol.md`, as the page prints it.
fn page_robot() -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/protocol.md");
    let page = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let blocks: Vec<&str> = page
        .split("```python\n")
        .skip(1)
        .filter_map(|b| b.split("\n```").next())
        .collect();
    assert_eq!(
        blocks.len(),
        1,
        "docs/protocol.md should show one Python robot"
    );
    blocks[0].to_string()
}

/// The issue's check of the page: a robot written from it alone, its snippet run as
/// printed, connects to a steward that listens (as `steward chat --listen` does) and is
/// driven through an order and the GPSR actions that need something back from it: the
/// answer to a question, a person met, a question of their own.
#[test]
fn the_robot_printed_on_the_protocol_page_is_driven_as_it_stands() {
    let dir = std::env::temp_dir().join(format!("steward-page-robot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("page_robot.py");
    std::fs::write(&file, page_robot()).unwrap();
    let ep = endpoint();
    let link = Link::connect(&BridgeConfig::listen_on(&ep)).unwrap();
    let robot = spawn(&file, &[&ep], Some("ready"));
    link.wait_for_robot(WAIT).unwrap();

    let report = ok(&link, request("moveto", &["alice"]));
    assert_eq!(report.place.as_deref(), Some("alice"));
    let percept = report.percept.expect("the page's robot sends a percept");
    assert_eq!(percept.place.as_deref(), Some("alice"));
    ok(
        &link,
        saying(
            request("askorder", &["alice"]),
            "What can I do for you, Alice?",
            None,
        ),
    );
    let (report, heard) = act(
        &link,
        about(request("askobjloc", &["pepsi1", "alice"]), "pepsi", None),
    );
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert_eq!(heard.len(), 1);
    assert_eq!(heard[0].speaker.as_deref(), Some("alice"));
    for (name, args) in [
        ("moveto", &["diningtable1"][..]),
        ("detplane", &["diningtable1_plane1"]),
        ("setlifterheight", &["diningtable1_plane1"]),
        ("checkdistance", &["pepsi1"]),
        ("fetch", &["pepsi1"]),
        ("liftup", &[]),
        ("stepback", &[]),
        ("putinbasket", &["pepsi1"]),
        ("moveto", &["alice"]),
        ("handover", &["pepsi1", "alice"]),
        ("moveto", &["livingroom1"]),
        ("lookforpeople", &["livingroom1"]),
    ] {
        ok(&link, about(request(name, args), "pepsi", None));
    }
    let report = ok(&link, request("meet", &["sophie"]));
    assert_eq!(report.met, met("t1", "sophie"));
    ok(
        &link,
        saying(request("greet", &["sophie"]), "Hello, Sophie.", None),
    );
    let (report, heard) = act(&link, request("answerquestion", &["sophie"]));
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert_eq!(heard[0].speaker.as_deref(), Some("sophie"));
    link.say("It is noon.", Some("sophie")).unwrap();
    ok(&link, request("follow", &["sophie", "none"]));

    drop(robot);
    assert_eq!(
        link.recv_timeout(Duration::from_secs(5)),
        Some(RobotEvent::Lost)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
