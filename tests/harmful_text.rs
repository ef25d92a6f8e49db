//! Text that harms, from the wire and from the keyboard: a real `steward chat --connect`
//! driving a real `steward sim` over Zenoh on loopback (multicast scouting off), while
//! a third session (this test) speaks on the robot's `speech/heard` as a robot's
//! recogniser would. Escape sequences are shown, not obeyed; ten megabytes are cut on
//! receipt; a speaker is matched as `:as` matches them; a line that is not UTF-8 is an
//! error for that line alone.

mod process;
mod room;

use process::{Steward, free_endpoint, schedule};
use room::Room;
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(90);

fn sim(ep: &str, extra: &[&str]) -> Steward {
    let mut args = vec!["sim", "--listen", ep, "--no-answers", "--speed", "50"];
    args.extend_from_slice(extra);
    let mut s = Steward::start(&args);
    s.wait_for("ready under", WAIT);
    s
}

/// `steward chat` driving the robot at `robot`, and listening at `own` for the test's
/// recogniser.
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

/// The most memory the process ever held, in kB (Linux's VmHWM).
fn peak_kb(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// Guards raw escapes on the terminal: heard text, a robot's failure reason and an
/// `:as` name that carry terminal escape sequences (a title change, a screen clear)
/// are printed with the escapes written out, never as the bytes themselves.
#[test]
fn escape_sequences_are_shown_not_obeyed() {
    let (ep, own) = (free_endpoint(), free_endpoint());
    let fail = schedule(
        r#"{"when": {"action": "moveto", "args": ["endtable1"]},
            "then": [{"fail": {"reason": "\u001b[2Jno path\u001b]0;owned\u0007"}}]}"#,
    );
    let _robot = sim(&ep, &["--schedule", fail.path().to_str().unwrap()]);
    let mut chat = chat(&ep, &own);
    let ear = Room::connect(&own);
    chat.send(":as \u{1b}[2Jbob");
    chat.wait_for("cannot be the name of a new person", WAIT);
    ear.hear("alice", "\u{1b}]0;owned\u{7}hello\u{1b}[2J");
    chat.wait_for("(heard)", WAIT);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.wait_exit(WAIT);
    let t = chat.text();
    assert!(!t.contains('\u{1b}') && !t.contains('\u{7}'), "{t:?}");
    assert!(
        t.contains("alice (heard): \\x1b]0;owned\\x07hello\\x1b[2J"),
        "{t}"
    );
    assert!(t.contains("':as \\x1b[2Jbob'"), "{t}");
    assert!(t.contains("\\x1b[2Jno path\\x1b]0;owned\\x07"), "{t}");
}

/// Guards the ten-megabyte line: heard text of 10 MB, a failure reason of 10 MB and a
/// typed line of 10 MB are each cut (on receipt, on reading) to a few kilobytes with a
/// note of how much was cut, and steward's memory stays small (it grew by 390 MB).
#[test]
fn a_ten_megabyte_utterance_is_cut() {
    let (ep, own) = (free_endpoint(), free_endpoint());
    let huge = "a".repeat(10 << 20);
    let fail = schedule(&format!(
        r#"{{"when": {{"action": "moveto", "args": ["endtable1"]}},
                "then": [{{"fail": {{"reason": "{huge}"}}}}]}}"#
    ));
    let _robot = sim(
        &ep,
        &["--schedule", fail.path().to_str().unwrap(), "--quiet"],
    );
    let mut chat = chat(&ep, &own);
    let ear = Room::connect(&own);
    ear.hear("alice", &format!("bring me {huge}"));
    chat.wait_for("(heard)", WAIT);
    chat.send_bytes(format!("go to {huge}\n").as_bytes());
    chat.wait_for("go to", WAIT);
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    let peak = peak_kb(chat.pid());
    chat.close_input();
    chat.wait_exit(WAIT);
    let t = chat.text();
    let longest = t.lines().map(str::len).max().unwrap_or(0);
    assert!(longest < 8 * 1024, "a line of {longest} bytes");
    assert!(
        t.matches("more bytes cut]").count() >= 3,
        "{}",
        &t[..t.len().min(20_000)]
    );
    eprintln!("steward's peak resident memory: {peak} kB");
    assert!(peak < 200 * 1024, "steward held {peak} kB at its peak");
}

/// Guards "I do not know who you are" for "ALICE": a speaker on the wire is matched as
/// `:as` matches names, whatever its case, and her order and her answer are hers.
#[test]
fn speaker_names_ignore_case() {
    let (ep, own) = (free_endpoint(), free_endpoint());
    let _robot = sim(&ep, &[]);
    let mut chat = chat(&ep, &own);
    let ear = Room::connect(&own);
    ear.hear("ALICE", "bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    ear.hear("Alice", "on the end table");
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.close_input();
    chat.wait_exit(WAIT);
    let t = chat.text();
    assert!(t.contains("alice (heard): bring me a pepsi"), "{t}");
    assert!(!t.contains("who you are"), "{t}");
}

/// Guards the script that ended silently at a line that is not UTF-8: that line is an
/// error in the log, with where, and the order on the next line is served.
#[test]
fn a_line_that_is_not_utf8_is_an_error_and_the_script_goes_on() {
    let (ep, own) = (free_endpoint(), free_endpoint());
    let _robot = sim(&ep, &[]);
    let mut chat = chat(&ep, &own);
    chat.send_bytes(b"bring me \xff\xfe pepsi\n");
    chat.send("bring me a pepsi");
    chat.wait_for("robot: Alice, where is the pepsi?", WAIT);
    chat.send("on the end table");
    chat.close_input();
    chat.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    chat.wait_exit(WAIT);
    let t = chat.text();
    assert!(
        t.contains("line 1 of the input is not UTF-8 (at byte 10); it is skipped"),
        "{t}"
    );
}
