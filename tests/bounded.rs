//! Bounded reasoning, end to end through the binary with the real clingo: a goal no plan
//! reaches, laws that contradict themselves or what a person says, and planning that
//! runs past its budget each end with a sentence to the person, and the conversation
//! goes on to serve the next order. The budget is the same flag on every command that
//! plans.

mod process;

use process::Steward;
use std::process::Command;
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(120);
const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

fn laws(name: &str) -> String {
    format!("{DATA}/laws/{name}.bc")
}

/// A scripted conversation with the built-in simulated robot: its transcript, after it
/// ended by itself with success.
fn converse(args: &[&str], lines: &[&str]) -> Steward {
    // With -v: these tests read what the robot was told.
    let mut chat = Steward::start(&[args, &["-v"]].concat());
    for line in lines {
        chat.send(line);
    }
    chat.close_input();
    let status = chat.wait_exit(WAIT);
    assert!(status.success(), "{status}:\n{}", chat.text());
    chat
}

/// The part of a transcript after the first line that contains `marker`.
fn after<'a>(t: &'a str, marker: &str) -> &'a str {
    let at = t
        .find(marker)
        .unwrap_or_else(|| panic!("no {marker:?} in:\n{t}"));
    &t[at + marker.len()..]
}

#[test]
fn a_goal_no_plan_reaches_is_said_and_the_next_order_is_served() {
    // The parser makes a goal of it, but no action fetches from a person.
    let chat = converse(
        &[],
        &[
            "take the pepsi from Bob",
            "bring me a pepsi",
            "on the end table",
            ":world",
        ],
    );
    let t = chat.text();
    let first = after(&t, "alice> take the pepsi from Bob");
    let (first, second) = first
        .split_once("alice> bring me a pepsi")
        .unwrap_or_else(|| panic!("{t}"));
    assert!(
        first.contains("robot: I know no way to do that: no plan of up to 25 actions does it."),
        "{t}"
    );
    assert!(first.contains("order 1 abandoned"), "{t}");
    // Not "I could not find the pepsi": the robot neither asked nor looked.
    assert!(!first.contains("could not find"), "{t}");
    assert!(second.contains("robot: Alice, where is the pepsi?"), "{t}");
    assert!(second.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(second.contains("alice got pepsi_can (pepsi)"), "{t}");
}

#[test]
fn laws_that_contradict_themselves_are_refused_at_start_naming_the_file() {
    let file = laws("contradictory");
    for args in [
        vec!["chat", "--laws", &file],
        vec!["--laws", &file],
        vec!["eval", "--scenario", "1", "--laws", &file],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_steward"))
            .args(&args)
            .stdin(std::process::Stdio::null())
            .output()
            .expect("steward runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(&format!(
                "{file}: the laws contradict themselves: no state satisfies them"
            )),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn an_answer_that_contradicts_the_laws_is_set_aside_and_the_conversation_goes_on() {
    // These laws hold that no pepsi is ever in the kitchen.
    let chat = converse(
        &["--laws", &laws("no_pepsi_in_the_kitchen")],
        &[
            "the pepsi is in the kitchen",
            "the coke is in the kitchen",
            "bring me a pepsi",
            "in the kitchen",
            ":beliefs",
            "on the end table",
            ":world",
        ],
    );
    let t = chat.text();
    // News, when the robot asked nothing: set aside too, and what fits is taken.
    let news = after(&t, "alice> the pepsi is in the kitchen");
    let (pepsi, coke) = news
        .split_once("alice> the coke is in the kitchen")
        .unwrap_or_else(|| panic!("{t}"));
    assert!(
        pepsi.contains(
            "robot: Alice, the pepsi in the kitchen contradicts what I know, so I leave it aside."
        ),
        "{t}"
    );
    let coke = coke
        .split("alice> bring me a pepsi")
        .next()
        .unwrap_or_default();
    assert!(!coke.contains("contradicts"), "{t}");
    let answered = after(&t, "alice> in the kitchen");
    let (rejected, rest) = answered
        .split_once("alice> :beliefs")
        .unwrap_or_else(|| panic!("{t}"));
    assert!(
        rejected.contains(
            "robot: Alice, the pepsi in the kitchen contradicts what I know, so I leave it aside."
        ),
        "{t}"
    );
    // It asks again, and believes nothing of the kitchen.
    assert!(
        rejected.contains("robot: Alice, where is the pepsi?"),
        "{t}"
    );
    let (beliefs, rest) = rest
        .split_once("alice> on the end table")
        .unwrap_or_else(|| panic!("{t}"));
    assert!(beliefs.contains("I am at Alice"), "{t}");
    assert!(beliefs.contains("coke1 is in the kitchen"), "{t}");
    assert!(!beliefs.contains("pepsi1 is in the kitchen"), "{t}");
    assert!(
        rest.contains("told: believeobjloc(pepsi1,endtable1)"),
        "{t}"
    );
    assert!(rest.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(rest.contains("alice got pepsi_can (pepsi)"), "{t}");
}

#[test]
fn planning_past_its_budget_is_said_and_the_conversation_goes_on() {
    // No plan of the eleven actions a pepsi takes is found in a millisecond.
    let chat = converse(
        &["--budget-ms", "1"],
        &[
            "bring me a pepsi",
            ":beliefs",
            "where is the pepsi?",
            "bring me a pepsi",
        ],
    );
    let t = chat.text();
    let timed_out = "robot: I could not work out how to do that in 1 millisecond.";
    assert_eq!(t.matches(timed_out).count(), 2, "{t}");
    assert_eq!(t.matches("abandoned").count(), 2, "{t}");
    let rest = after(&t, timed_out);
    assert!(rest.contains("I am at Alice"), "{t}");
    assert!(
        rest.contains("robot: I do not know where the pepsi is."),
        "{t}"
    );
    // With the default budget, the same order is served.
    let chat = converse(&[], &["bring me a pepsi", "on the end table", ":world"]);
    let t = chat.text();
    assert!(!t.contains("could not work out"), "{t}");
    assert!(t.contains("alice got pepsi_can (pepsi)"), "{t}");
}

#[test]
fn plan_and_eval_take_the_same_budget() {
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_steward"))
            .args(args)
            .stdin(std::process::Stdio::null())
            .output()
            .expect("steward runs");
        let text = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        (out.status.code(), text)
    };
    let (code, text) = run(&[
        "plan",
        "--goal",
        "obtained(O,alice), pepsi(O)",
        "--budget-ms",
        "1",
    ]);
    assert_eq!(code, Some(1), "{text}");
    assert!(text.contains("Planning timed out after 1 ms"), "{text}");
    let (code, text) = run(&["eval", "--scenario", "1", "--budget-ms", "1"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(
        text.contains("not served: I could not work out how to do that in 1 millisecond."),
        "{text}"
    );
    for command in [
        &["chat"][..],
        &["plan", "--goal", "obtained(O,alice)"],
        &["eval"],
    ] {
        for (budget, why) in [
            ("0", "a budget of 0 ms leaves no time to plan"),
            ("3600001", "3600001 ms is more than an hour"),
            ("soon", "'soon' is not a whole number of milliseconds"),
        ] {
            let mut args = command.to_vec();
            args.extend(["--budget-ms", budget]);
            let (code, text) = run(&args);
            assert_eq!(code, Some(2), "{args:?}: {text}");
            assert!(text.contains(why), "{args:?}: {text}");
        }
    }
}

/// The paper's home with 299 planes on each placement, written to `dir`: it took 9.8 s
/// to ground under a budget of 3 s before grounding was bounded (issue 17).
fn home_of_many_planes(dir: &std::path::Path) -> String {
    let home = steward_reasoner::homegen::with_planes(&steward_core::home::Home::paper(), 299);
    let path = dir.join("planes.json");
    std::fs::write(&path, home.to_json()).expect("the home is written");
    path.display().to_string()
}

/// Guards "`--budget-ms 3000` on a home with 299 planes per furniture: `steward plan`
/// takes 17.4 s (grounding 9.8 s)": the budget bounds the grounding too, and the
/// search ends with the timeout, not a plan found late.
#[test]
fn one_budget_bounds_all_reasoning_steward_plan_on_a_home_of_many_planes() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let home = home_of_many_planes(dir.path());
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args([
            "plan",
            "--home",
            &home,
            "--goal",
            "obtained(O,alice), pepsi(O)",
        ])
        .args(["--budget-ms", "500"])
        .stdin(std::process::Stdio::null())
        .output()
        .expect("steward runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("Planning timed out after 500 ms"), "{text}");
}

/// The same home in a conversation: the start-up check gives up with a warning, what
/// Alice tells the robot is taken as she said it (there is no time to close it under
/// the laws), the order that cannot be worked out in the budget is said so, and the
/// conversation goes on knowing what she said.
#[test]
fn one_budget_bounds_all_reasoning_and_the_conversation_goes_on() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let home = home_of_many_planes(dir.path());
    let chat = converse(
        &["--home", &home, "--budget-ms", "500"],
        &[
            "the pepsi is on the end table",
            "bring me a pepsi",
            "where is the pepsi?",
        ],
    );
    let t = chat.text();
    assert!(
        t.contains("warning: I could not check within 500 milliseconds that the laws"),
        "{t}"
    );
    assert!(
        t.contains("I take what I observed as it is, without what the laws derive from it"),
        "{t}"
    );
    let timed_out = "robot: I could not work out how to do that in 500 milliseconds.";
    assert_eq!(t.matches(timed_out).count(), 1, "{t}");
    let rest = after(&t, timed_out);
    assert!(
        rest.contains("robot: I believe the pepsi is on the end table."),
        "{t}"
    );
}
