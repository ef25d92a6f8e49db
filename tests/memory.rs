//! What the robot learned survives steward itself: killed (SIGKILL) in the middle of an
//! order and started again on the same memory file, it still knows where the pepsi is
//! (it does not ask again) and still owes the order (it serves it). A memory file that
//! is broken, or of another home, is kept aside with a clear message, never overwritten.

mod process;

use process::Steward;
use std::path::Path;
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(90);

fn steward(memory: &Path) -> Steward {
    let memory = memory.to_str().expect("a UTF-8 temporary path");
    Steward::start(&["--memory", memory, "--speed", "10", "-v"])
}

fn memory_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).expect("the memory file is there");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: the memory is broken:\n{text}"))
}

#[test]
fn killed_mid_order_steward_comes_back_knowing_where_the_pepsi_is_and_serves_it() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("memory.json");
    let mut first = steward(&path);
    first.wait_for("remembering in", WAIT);
    first.send("bring me a pepsi");
    first.wait_for("robot: Alice, where is the pepsi?", WAIT);
    first.send("on the end table");
    first.wait_for("moveto(endtable1): succeeded", WAIT);
    first.kill();
    let before = first.text();
    assert!(!before.contains("Here is your pepsi"), "{before}");

    // What was on the disk at the moment of the kill is a whole memory.
    let m = memory_json(&path);
    let beliefs: Vec<&str> = m["beliefs"]
        .as_array()
        .expect("beliefs")
        .iter()
        .filter_map(|b| b.as_str())
        .collect();
    assert!(
        beliefs.contains(&"believeobjloc(pepsi1,endtable1)."),
        "{m:#}"
    );
    assert_eq!(m["orders"][0]["text"], "bring me a pepsi", "{m:#}");

    let mut second = steward(&path);
    second.send(":beliefs");
    second.close_input();
    second.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    second.wait_exit(WAIT);
    let t = second.text();
    assert!(t.contains("1 open order"), "{t}");
    assert!(
        t.contains("resuming order 1 (alice): bring me a pepsi"),
        "{t}"
    );
    assert!(t.contains("pepsi1 is on the end table"), "{t}");
    assert!(!t.contains("where is the pepsi?"), "it asked again:\n{t}");
    // Done, the order is no longer owed.
    assert_eq!(memory_json(&path)["orders"], serde_json::json!([]), "{t}");
}

#[test]
fn a_broken_memory_is_kept_aside_and_the_robot_starts_afresh() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("memory.json");
    let broken = "{\"steward_memory\": 1, \"home\": \"the paper";
    std::fs::write(&path, broken).expect("written");
    let mut s = steward(&path);
    s.send(":beliefs");
    s.close_input();
    s.wait_exit(WAIT);
    let t = s.text();
    assert!(t.contains("memory.json:1:"), "the error says where: {t}");
    assert!(
        t.contains("memory.json.bad and start with an empty memory"),
        "{t}"
    );
    let aside = dir.path().join("memory.json.bad");
    assert_eq!(std::fs::read_to_string(aside).expect("kept aside"), broken);
    // A fresh memory took its place, of the form this steward writes.
    assert_eq!(
        memory_json(&path)["steward_memory"],
        steward_executive::memory::FORM
    );
}

#[test]
fn a_memory_of_another_home_is_refused_whole_and_kept_aside() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("memory.json");
    let foreign = serde_json::json!({
        "steward_memory": 1,
        "home": "a flat in Austin",
        "beliefs": ["believeobjloc(pepsi1,endtable1)."],
        "things": [],
        "planes": [],
        "orders": [{"id": 1, "speaker": "alice", "text": "bring me a pepsi",
                    "goal": "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1)."}],
        "next_order": 2,
        "next_action": 1
    })
    .to_string();
    std::fs::write(&path, &foreign).expect("written");
    let mut s = steward(&path);
    s.send(":beliefs");
    s.close_input();
    s.wait_exit(WAIT);
    let t = s.text();
    assert!(
        t.contains("it was learned in the home 'a flat in Austin'"),
        "{t}"
    );
    assert!(!t.contains("resuming order"), "{t}");
    assert!(!t.contains("pepsi1 is on the end table"), "{t}");
    let aside = dir.path().join("memory.json.bad");
    assert_eq!(std::fs::read_to_string(aside).expect("kept aside"), foreign);
}

#[test]
fn a_memory_that_names_what_this_home_has_not_is_refused_saying_what() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("memory.json");
    let m = serde_json::json!({
        "steward_memory": 1,
        "home": "the paper's home: kitchen, dining room and living room",
        "beliefs": ["believeobjloc(pepsi1,garage1)."],
        "things": [],
        "planes": [],
        "orders": [],
        "next_order": 1,
        "next_action": 1
    })
    .to_string();
    std::fs::write(&path, &m).expect("written");
    let mut s = steward(&path);
    s.close_input();
    s.wait_exit(WAIT);
    let t = s.text();
    assert!(
        t.contains("belief 1 (\"believeobjloc(pepsi1,garage1).\")"),
        "{t}"
    );
    assert!(dir.path().join("memory.json.bad").exists(), "{t}");
}

/// Issue 14: a word taught is kept in the memory file, and a steward started again on
/// it knows the word (it does not ask what it is).
#[test]
fn a_word_taught_is_known_again_after_a_restart_on_the_same_memory() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let path = dir.path().join("memory.json");
    let mut first = steward(&path);
    first.wait_for("remembering in", WAIT);
    first.send("where is the florp?");
    first.wait_for("robot: What is a florp?", WAIT);
    first.send("it is a pepsi");
    first.wait_for("robot: I do not know where the pepsi is.", WAIT);
    first.close_input();
    first.wait_exit(WAIT);
    let m = memory_json(&path);
    assert_eq!(
        m["steward_memory"],
        steward_executive::memory::FORM,
        "{m:#}"
    );
    assert_eq!(
        m["words"],
        serde_json::json!([{"word": "florp", "symbol": "pepsi"}]),
        "{m:#}"
    );

    let mut second = steward(&path);
    second.wait_for("words I was taught: florp (pepsi)", WAIT);
    second.send("where is the florp?");
    second.wait_for("robot: I do not know where the pepsi is.", WAIT);
    second.close_input();
    second.wait_exit(WAIT);
    let t = second.text();
    assert!(!t.contains("What is a florp?"), "it asked again:\n{t}");
}
