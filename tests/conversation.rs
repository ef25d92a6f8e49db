//! Scripted conversations end to end: the `steward` binary, its executive, the Zenoh
//! bridge and the simulated robot in the same process, driven by lines on stdin as a
//! person would type them. Each test asserts the actions taken and the outcome, from the
//! transcript and from the simulator's truth (`:world`).

use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

/// Runs a conversation and returns its transcript. Every line is an utterance or a
/// `:` command; `:world` at the end shows what really happened. With `-v`: these tests
/// read the planner's reasoning (each action's end, what was seen and told).
fn converse(args: &[&str], script: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(args)
        .arg("-v")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("steward starts");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(script.as_bytes())
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stdout.read_to_string(&mut s);
        s
    });
    let deadline = Instant::now() + Duration::from_secs(240);
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("the conversation did not end within four minutes");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let out = reader.join().unwrap();
    assert!(
        child.wait().unwrap().success(),
        "steward failed:\n{out}\n{err}"
    );
    out
}

/// The actions that ended as they should, in order: `moveto(endtable1)`, ...
fn done(transcript: &str) -> Vec<String> {
    transcript
        .lines()
        .filter_map(|l| l.trim().strip_prefix('['))
        .filter_map(|l| l.split_once("] "))
        .filter_map(|(_, rest)| rest.strip_suffix(": succeeded"))
        .map(str::to_string)
        .collect()
}

fn failed(transcript: &str) -> Vec<String> {
    transcript
        .lines()
        .filter_map(|l| l.trim().strip_prefix('['))
        .filter_map(|l| l.split_once("] "))
        .filter(|(_, rest)| rest.contains(": failed"))
        .map(|(_, rest)| rest.to_string())
        .collect()
}

fn home(name: &str) -> String {
    format!("{DATA}/homes/{name}.json")
}

fn schedule(name: &str) -> String {
    format!("{DATA}/scenarios/{name}.json")
}

#[test]
fn scenario_1_a_vague_answer_searches_the_rooms_furniture() {
    let t = converse(&[], "bring me a water\nin the dining room\n:world\n");
    assert!(t.contains("robot: Alice, where is the water?"), "{t}");
    assert!(t.contains("told: believeobjloc(water1,diningroom1)"), "{t}");
    let actions = done(&t);
    let fetch = actions
        .iter()
        .position(|a| a.starts_with("fetch("))
        .unwrap_or_else(|| panic!("no fetch:\n{t}"));
    // Between the answer and the grasp the robot only visits the dining room's furniture.
    for a in &actions[1..fetch] {
        if let Some(place) = a.strip_prefix("moveto(") {
            assert!(
                place.starts_with("diningtable1") || place.starts_with("endtable1"),
                "went to {a}:\n{t}"
            );
        }
    }
    assert!(t.contains("robot: Here is your water, Alice."), "{t}");
    assert!(t.contains("alice got water_bottle (water)"), "{t}");
}

#[test]
fn scenario_2_an_answer_made_wrong_is_abandoned_and_the_pepsi_found_elsewhere() {
    let t = converse(
        &["--schedule", &schedule("moved_pepsi")],
        ":as bob\nbring me a pepsi\non the end table\n:world\n",
    );
    assert!(t.contains("robot: Bob, where is the pepsi?"), "{t}");
    assert!(
        t.contains("no pepsi on the end table"),
        "the robot looked and did not find it:\n{t}"
    );
    assert!(
        failed(&t)
            .iter()
            .any(|a| a.starts_with("checkdistance(pepsi")),
        "{t}"
    );
    assert!(t.contains("replanning"), "{t}");
    // Abandoning Bob's answer, it searched and found the pepsi on the side table.
    let actions = done(&t);
    let fetch = actions
        .iter()
        .position(|a| a.starts_with("fetch(pepsi"))
        .expect("a fetch");
    assert_eq!(
        actions[..fetch]
            .iter()
            .rfind(|a| a.starts_with("moveto("))
            .map(String::as_str),
        Some("moveto(sidetable1)"),
        "{t}"
    );
    assert!(t.contains("bob got pepsi_can (pepsi)"), "{t}");
}

#[test]
fn scenario_4_a_belief_from_a_vision_error_is_corrected_and_an_alternative_found() {
    let t = converse(
        &[
            "--home",
            &home("scenario4"),
            "--schedule",
            &schedule("misnamed_pepsi"),
        ],
        "bring me the apple juice\non the end table\n:as bob\nbring me a water\n:beliefs\n:world\n",
    );
    // The first order: at the end table vision took the pepsi for water.
    assert!(t.contains("alice got applejuice_box (applejuice)"), "{t}");
    let second = t
        .split("bob> bring me a water")
        .nth(1)
        .unwrap_or_else(|| panic!("no second order:\n{t}"));
    // The second order goes straight to where the water was wrongly seen, asking nothing.
    assert!(!second.contains("where is the water?"), "{second}");
    let actions = done(second);
    assert!(actions.iter().any(|a| a == "moveto(endtable1)"), "{second}");
    assert!(
        second.contains("no water on the end table"),
        "vision now sees there is no water:\n{second}"
    );
    // The belief is dropped, and an alternative found: the water on the dining table.
    let fetch = actions
        .iter()
        .position(|a| a.starts_with("fetch(water"))
        .unwrap_or_else(|| panic!("no fetch:\n{second}"));
    assert_eq!(
        actions[..fetch]
            .iter()
            .rfind(|a| a.starts_with("moveto("))
            .map(String::as_str),
        Some("moveto(diningtable1)"),
        "{second}"
    );
    assert!(second.contains("bob got water_bottle (water)"), "{second}");
}

#[test]
fn scenario_6_the_other_side_a_failed_grasp_caught_at_once_and_a_new_plan() {
    let t = converse(
        &[
            "--home",
            &home("deep_dining_table"),
            "--schedule",
            &schedule("far_vitamin"),
        ],
        "bring me the vitamin drink\non the dining table\n:world\n",
    );
    assert!(t.contains("vitamin1 is at distance distgoto"), "{t}");
    let actions = done(&t);
    assert!(
        actions.iter().any(|a| a == "adjustgotopose(vitamin1)"),
        "{t}"
    );
    // The grasp reported success; the pressure sensor said otherwise, at once.
    assert!(
        failed(&t)
            .iter()
            .any(|a| a.starts_with("fetch(vitamin1): failed: the gripper closed on nothing")),
        "{t}"
    );
    assert!(
        t.contains("replanning: the gripper closed on nothing"),
        "{t}"
    );
    assert_eq!(
        actions.iter().filter(|a| a.starts_with("fetch(")).count(),
        1,
        "the second grasp succeeded:\n{t}"
    );
    assert!(t.contains("alice got vitamin_bottle (vitamin)"), "{t}");
}

#[test]
fn i_dont_know_makes_the_robot_search_every_furniture() {
    let t = converse(
        &["--home", &home("coke_in_kitchen")],
        "bring me a coke\nI don't know\n:world\n",
    );
    assert!(t.contains("told: needsearch(coke1)"), "{t}");
    assert_eq!(
        t.matches("where is the coke?").count(),
        1,
        "asked once, then searched:\n{t}"
    );
    let looked = done(&t)
        .iter()
        .filter(|a| a.starts_with("checkdistance("))
        .count()
        + failed(&t)
            .iter()
            .filter(|a| a.starts_with("checkdistance("))
            .count();
    assert!(looked >= 1, "{t}");
    assert!(t.contains("alice got coke_can (coke)"), "{t}");
}

#[test]
fn two_orders_in_a_row_the_second_asks_nothing() {
    let t = converse(
        &[],
        "bring me a pepsi\non the end table\nbring me a water\n:world\n",
    );
    let (first, second) = t
        .split_once("alice> bring me a water")
        .unwrap_or_else(|| panic!("{t}"));
    assert!(first.contains("where is the pepsi?"), "{first}");
    assert!(
        first.contains("robot: Here is your pepsi, Alice."),
        "{first}"
    );
    // The robot saw the water on the end table while it fetched the pepsi.
    assert!(!second.contains("where is"), "{second}");
    assert!(
        done(second).iter().any(|a| a == "moveto(endtable1)"),
        "{second}"
    );
    assert!(
        second.contains("robot: Here is your water, Alice."),
        "{second}"
    );
    assert!(
        second.contains("alice got water_bottle (water)"),
        "{second}"
    );
}

#[test]
fn an_order_given_while_another_runs_is_served_next() {
    let t = converse(
        &[],
        "bring me a pepsi\non the end table\n:as bob\nbring me a water\n:as alice\n:plan\n:world\n",
    );
    assert!(t.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(t.contains("robot: Here is your water, Bob."), "{t}");
    let pepsi = t.find("Here is your pepsi").unwrap();
    let water = t.find("Here is your water").unwrap();
    assert!(pepsi < water, "served in order:\n{t}");
}

#[test]
fn the_repl_commands_answer() {
    let t = converse(
        &[],
        ":help\n:as kitchen1\n:as Bob\n:beliefs\n:plan\n:nonsense\nwhere is the pepsi?\nwhat are you doing?\n:quit\nbring me a pepsi\n",
    );
    assert!(t.contains(":beliefs"), "help lists the commands:\n{t}");
    // (A name the home does not know is a new person: `tests/people.rs`.)
    assert!(
        t.contains("':as kitchen1': 'kitchen1' cannot be the name of a new person here"),
        "{t}"
    );
    assert!(
        t.contains("bob> :beliefs"),
        "the prompt shows who speaks:\n{t}"
    );
    assert!(t.contains("I am at Alice"), "{t}");
    assert!(t.contains("(no plan: the robot is idle)"), "{t}");
    assert!(t.contains("unknown command ':nonsense'"), "{t}");
    assert!(
        t.contains("robot: I do not know where the pepsi is."),
        "{t}"
    );
    assert!(t.contains("robot: Nothing. What can I do for you?"), "{t}");
    assert!(
        !t.contains("bob> bring me a pepsi"),
        "nothing is read after :quit:\n{t}"
    );
}

#[test]
fn what_is_not_understood_is_said_and_the_conversation_goes_on() {
    let t = converse(
        &[],
        "blorp the flibber\ntell me a joke\nbring me a pepsi\non the frobnicator\non the end table\n:world\n",
    );
    assert!(t.contains("robot: What is a blorp?"), "{t}");
    assert!(t.contains("robot: I did not understand that"), "{t}");
    assert!(t.contains("robot: I cannot tell that yet;"), "{t}");
    // A bad answer: the robot says so and asks again.
    assert!(t.matches("Alice, where is the pepsi?").count() >= 2, "{t}");
    assert!(t.contains("alice got pepsi_can (pepsi)"), "{t}");
}

/// Issue 14: a word the robot does not know is asked about ("What is a florp?"), the
/// answer teaches it, and the order it held is served with it; what the robot says
/// has no column in it.
#[test]
fn a_word_taught_in_answer_to_what_is_it_serves_the_order_held() {
    let t = converse(
        &[],
        "bring me a florp\na florp is a pepsi\non the end table\n:world\n",
    );
    assert!(t.contains("robot: What is a florp?"), "{t}");
    assert!(t.contains("robot: OK, a florp is a pepsi."), "{t}");
    assert!(t.contains("robot: Alice, where is the pepsi?"), "{t}");
    assert!(t.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(t.contains("alice got pepsi_can (pepsi)"), "{t}");
    assert!(!t.contains("column"), "{t}");
}

/// Issue 14, done when: a word taught in one exchange is a word of the next order.
/// "Where is the florp?" is asked about and answered; "bring me a florp" after it is
/// understood at once (no second question about the word) and served with the pepsi.
#[test]
fn a_word_taught_is_used_in_the_next_order() {
    let t = converse(
        &[],
        "where is the florp?\nit is a pepsi\nbring me a florp\non the end table\n:world\n",
    );
    assert!(t.contains("robot: OK, a florp is a pepsi."), "{t}");
    assert!(
        t.contains("robot: I do not know where the pepsi is."),
        "{t}"
    );
    assert_eq!(
        t.matches("What is a florp?").count(),
        1,
        "asked twice:\n{t}"
    );
    let order = t
        .find("alice> bring me a florp")
        .unwrap_or_else(|| panic!("{t}"));
    let after = &t[order..];
    assert!(after.contains("robot: Alice, where is the pepsi?"), "{t}");
    assert!(after.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(after.contains("alice got pepsi_can (pepsi)"), "{t}");
}

/// A name the parser will not take for a word is refused in plain words, and the
/// question and the sentence stay: the next answer teaches it, and the order goes on.
#[test]
fn a_word_refused_keeps_the_question_and_the_next_answer_teaches_it() {
    let t = converse(
        &[],
        "bring me a florp\na florp is the kitchen\nit is a coke\non the side table\n:world\n",
    );
    assert!(
        t.contains("robot: I learn words only for things, and kitchen is one of the rooms. What is a florp?"),
        "{t}"
    );
    assert!(t.contains("robot: OK, a florp is a coke."), "{t}");
    assert!(t.contains("robot: Alice, where is the coke?"), "{t}");
    assert!(t.contains("alice got coke_can (coke)"), "{t}");
}

/// "Did you mean pepsi?" and "yes": the sentence with the word suggested is ordered
/// and served; "no" lets the sentence go and orders nothing.
#[test]
fn yes_to_did_you_mean_orders_the_sentence_with_the_suggestion() {
    let t = converse(&[], "bring me a peppsi\nyes\non the end table\n:world\n");
    assert!(t.contains("robot: Did you mean pepsi?"), "{t}");
    assert!(t.contains("robot: OK: bring me a pepsi."), "{t}");
    assert!(t.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(t.contains("alice got pepsi_can (pepsi)"), "{t}");
    let t = converse(&[], "bring me a peppsi\nno\n:plan\n");
    assert!(t.contains("robot: Did you mean pepsi?"), "{t}");
    assert!(
        t.contains("robot: All right. Please say it again in other words."),
        "{t}"
    );
    assert!(t.contains("(no plan: the robot is idle)"), "{t}");
}

/// A command understood but not supported is told so, with what the robot can do
/// instead; "what can you do?" gets the same list. So is a GPSR command the paper's
/// laws have no task for ("follow bob"), in plain words: no goal, no column.
#[test]
fn a_command_it_cannot_do_is_told_with_what_it_can() {
    let t = converse(
        &[],
        "clean the dining table\nwhat can you do?\nfollow bob\n",
    );
    let said: Vec<&str> = t
        .lines()
        .filter_map(|l| l.strip_prefix("robot: "))
        .collect();
    let cannot = said
        .iter()
        .find(|l| l.starts_with("I cannot clean the dining table. I can bring things"))
        .unwrap_or_else(|| panic!("{t}"));
    let can = cannot.trim_start_matches("I cannot clean the dining table. ");
    assert!(said.contains(&can), "what it can do, asked:\n{t}");
    let no_task = format!("I understood that, but my laws have no way to do it. {can}");
    assert!(said.contains(&no_task.as_str()), "{t}");
    assert!(
        said.iter()
            .all(|l| !l.contains("goal(") && !l.contains("column")),
        "{t}"
    );
}

/// `steward sim --listen EP` in one process and `steward chat --connect EP` in another
/// hold the same conversation as `steward` alone.
#[test]
fn chat_drives_a_simulator_in_another_process() {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .unwrap();
    let ep = format!("tcp/127.0.0.1:{port}");
    let mut sim = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(["sim", "--listen", &ep, "--quiet", "--no-answers"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("steward sim starts");
    let mut first = String::new();
    let mut out = std::io::BufReader::new(sim.stdout.take().unwrap());
    std::io::BufRead::read_line(&mut out, &mut first).unwrap();
    assert!(first.contains("ready"), "{first}");
    let t = converse(
        &["chat", "--connect", &ep, "--no-memory"],
        "bring me a pepsi\non the end table\n:world\n",
    );
    drop(sim.stdin.take());
    let _ = sim.wait();
    assert!(t.contains("robot: Alice, where is the pepsi?"), "{t}");
    assert!(t.contains("robot: Here is your pepsi, Alice."), "{t}");
    assert!(t.contains("alice got pepsi_can (pepsi)"), "{t}");
}

/// A connection flag is not mixed with the built-in simulator's settings.
#[test]
fn chat_refuses_simulator_settings_for_a_remote_robot() {
    let out = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(["chat", "--connect", "tcp/127.0.0.1:9", "--seed", "3"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("are for the built-in simulated robot"),
        "{err}"
    );
}

/// Guards "'bring me a coke and another coke' becomes a goal for one coke" (issue 17):
/// the quantity is kept in the goal, so the robot fetches and hands over two cokes, in
/// a world that has two (both on the side table, which Alice says of each).
#[test]
fn quantities_a_coke_and_another_coke_are_two_cokes_handed_over() {
    let world = format!("{DATA}/worlds/two_cokes.json");
    let t = converse(
        &["--world", &world],
        "bring me a coke and another coke\non the side table\non the side table\n:world\n",
    );
    let handed: Vec<String> = done(&t)
        .into_iter()
        .filter(|a| a.starts_with("handover("))
        .collect();
    assert_eq!(handed.len(), 2, "{t}");
    assert_ne!(handed[0], handed[1], "{t}");
    assert!(t.contains("alice got coke_left (coke)"), "{t}");
    assert!(t.contains("alice got coke_right (coke)"), "{t}");
    assert!(t.contains("order 1 done"), "{t}");
}
