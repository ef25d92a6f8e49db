//! A robot that goes quiet, and one that floods: a real `steward chat --connect` driving
//! a real `steward sim` in another process over Zenoh on loopback (multicast scouting
//! off). A look the robot never answers is no answer, not evidence that the pepsi is
//! not there; a flood of percepts loses no result; `:quit` is answered at once while
//! the robot floods and works.

mod process;

use process::{Steward, free_endpoint, schedule};
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(90);

fn sim(ep: &str, extra: &[&str]) -> Steward {
    let mut args = vec!["sim", "--listen", ep];
    args.extend_from_slice(extra);
    let mut s = Steward::start(&args);
    s.wait_for("ready under", WAIT);
    s
}

/// Guards the silence taken as evidence: a robot alive but silent at `checkdistance`
/// once printed, after 300 s, "seen: no pepsi on the end table". Now the look's
/// deadline (a look's, scaled down here) passes, the look is cancelled as unanswered,
/// nothing is concluded from it, and the order is served by looking again.
#[test]
fn a_robot_that_never_answers_is_no_evidence() {
    let ep = free_endpoint();
    let silent = schedule(r#"{"when": {"action": "checkdistance"}, "then": [{"silent": {}}]}"#);
    let _robot = sim(
        &ep,
        &[
            "--speed",
            "50",
            "--no-answers",
            "--schedule",
            silent.path().to_str().unwrap(),
        ],
    );
    let mut chat = Steward::start(&[
        "chat",
        "--connect",
        &ep,
        "--no-memory",
        "-v",
        "--deadline-scale",
        "0.1",
    ]);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.wait_exit(WAIT);
    let t = chat.text();
    assert!(t.contains("gave no answer to"), "{t}");
    assert!(!t.contains("no pepsi on the end table"), "{t}");
    assert!(!t.contains("could not"), "{t}");
}

/// Guards the lost result under a flood: with the robot's camera publishing thousands
/// of pictures a second besides its actions' percepts, every result still arrives (the
/// percepts waiting are bounded, the oldest dropped; results never are) and the order
/// is served.
#[test]
fn a_result_is_not_lost_in_a_flood() {
    let ep = free_endpoint();
    let flood = [
        "--speed",
        "100",
        "--flood",
        "5000",
        "--quiet",
        "--no-answers",
    ];
    let _robot = sim(&ep, &flood);
    let mut chat = Steward::start(&["chat", "--connect", &ep, "--no-memory"]);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.wait_exit(WAIT);
}

/// Guards `:quit` that did nothing for 30 s: while the robot floods and drives (slowly:
/// the drive alone would take minutes), `:quit` ends the conversation, saying that an
/// order is left unfinished.
#[test]
fn quit_is_at_once_during_a_flood() {
    let ep = free_endpoint();
    let _robot = sim(
        &ep,
        &[
            "--speed",
            "0.05",
            "--flood",
            "5000",
            "--quiet",
            "--no-answers",
        ],
    );
    let mut chat = Steward::start(&["chat", "--connect", &ep, "--no-memory", "-v"]);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.wait_for("moveto(endtable1) ...", WAIT);
    chat.send(":quit");
    // Far sooner than the drive could end: the conversation did not wait for it.
    let status = chat.wait_exit(Duration::from_secs(20));
    assert!(status.success(), "{}", chat.text());
    let t = chat.text();
    assert!(t.contains("stopping with an order unfinished"), "{t}");
    assert!(!t.contains("Here is your pepsi"), "{t}");
}

/// A robot that never answers a grasp, however often asked, does not hold the order for
/// ever, nor is it asked without end: the grasp unanswered twice, the order ends with a
/// sentence that says so.
#[test]
fn a_grasp_never_answered_ends_the_order_with_a_sentence() {
    let ep = free_endpoint();
    let silent =
        schedule(r#"{"when": {"action": "fetch", "repeat": true}, "then": [{"silent": {}}]}"#);
    let _robot = sim(
        &ep,
        &[
            "--speed",
            "50",
            "--no-answers",
            "--schedule",
            silent.path().to_str().unwrap(),
        ],
    );
    let mut chat = Steward::start(&[
        "chat",
        "--connect",
        &ep,
        "--no-memory",
        "--deadline-scale",
        "0.1",
    ]);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for(
        "robot: I could not bring you the pepsi: the robot gave no answer to picking up the pepsi in 6 seconds.",
        WAIT,
    );
    chat.wait_exit(WAIT);
    let t = chat.text();
    assert_eq!(t.matches("(picking up the pepsi)").count(), 2, "{t}");
}
