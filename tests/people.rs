//! People as a robot meets them: those who do not answer, and those the arena does not
//! know. `steward serve` drives the simulated robot (`steward sim`, whose people do not
//! answer by themselves: the test speaks for them) over Zenoh on loopback, and hears
//! what people say on the robot's `speech/heard` key, as its speech recogniser would.

mod process;
mod room;

use process::{Steward, free_endpoint};
use room::Room;
use std::time::{Duration, Instant};

const WAIT: Duration = Duration::from_secs(90);

/// The simulated robot, and `steward serve` connected to it with `args` besides;
/// returns them with the room the test speaks and listens in.
fn start(args: &[&str]) -> (Steward, Steward, Room) {
    start_with(&["--no-answers"], args)
}

/// As `start`, with `sim` the simulated robot's arguments besides.
fn start_with(sim: &[&str], args: &[&str]) -> (Steward, Steward, Room) {
    let ep = free_endpoint();
    let mut all = vec!["sim", "--listen", &ep, "--speed", "20"];
    all.extend_from_slice(sim);
    let mut robot = Steward::start(&all);
    robot.wait_for("ready under", WAIT);
    let own = free_endpoint();
    let mut all = vec!["serve", "--connect", &ep, "--listen", &own];
    all.extend_from_slice(args);
    let mut serve = Steward::start(&all);
    serve.close_input();
    serve.wait_for("serving under", WAIT);
    let room = Room::connect(&own);
    (robot, serve, room)
}

/// Waits until steward has said `text` to `to` on the robot's speaker.
fn said_to(room: &Room, to: &str, text: &str) -> bool {
    let deadline = Instant::now() + Duration::from_secs(10);
    while !room.said(to, text) && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    room.said(to, text)
}

/// Alice asks for a pepsi and then says nothing: the robot asks her again after the
/// wait, then says she did not answer and searches the home itself, and brings it.
#[test]
fn an_unanswered_question_is_asked_again_then_searched() {
    let (mut robot, mut serve, room) = start(&["--no-memory", "--answer-wait", "1"]);
    room.hear("alice", "bring me a pepsi");
    serve.wait_for("robot: Alice, where is the pepsi?", WAIT);
    // Silence: the same question again, then the robot gives up on the answer.
    serve.wait_for("robot: Alice, where is the pepsi?", WAIT);
    serve.wait_for(
        "robot: Alice did not answer; I will look for it myself.",
        WAIT,
    );
    serve.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    serve.wait_for("order 1 done", WAIT);
    assert!(
        said_to(
            &room,
            "alice",
            "Alice did not answer; I will look for it myself."
        ),
        "{}",
        serve.text()
    );
    serve.kill();
    robot.kill();
    let t = serve.text();
    // Asked twice, not a third time in the new plan: she was asked, and did not answer.
    assert_eq!(t.matches("where is the pepsi?").count(), 2, "{t}");
}

/// The simulator's own people answer, but its schedule makes Alice silent: asked
/// twice, she says nothing, and the robot searches.
#[test]
fn a_silent_person_of_the_simulator_is_not_waited_for_for_ever() {
    let dir = std::env::temp_dir().join(format!("steward-silent-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let schedule = dir.join("silent.json");
    std::fs::write(
        &schedule,
        r#"{"version": 1, "rules": [{"when": {"action": "askobjloc", "args": ["pepsi", "alice"]},
            "then": [{"answer": {"person": "alice", "style": "silent"}}]}]}"#,
    )
    .expect("the schedule is written");
    let schedule = schedule.to_str().expect("a UTF-8 path");
    let (mut robot, mut serve, room) = start_with(
        &["--schedule", schedule],
        &["--no-memory", "--answer-wait", "1"],
    );
    room.hear("alice", "bring me a pepsi");
    serve.wait_for(
        "robot: Alice did not answer; I will look for it myself.",
        WAIT,
    );
    serve.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    serve.kill();
    robot.kill();
    let t = serve.text();
    assert_eq!(t.matches("where is the pepsi?").count(), 2, "{t}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Carol, whom the arena does not know, speaks to the robot: she is greeted, becomes a
/// person of this run, and her order is planned and served, handed over to her. (The
/// robot asks her where the coke is, unless it catches sight of the coke on its way to
/// her: a busy machine sends fewer percepts a drive, so either may come first.)
#[test]
fn a_stranger_is_served() {
    let (mut robot, mut serve, room) = start(&["--no-memory"]);
    room.hear("carol", "bring me a coke");
    serve.wait_for("robot: Hello, Carol. I have not met you before.", WAIT);
    let here = "robot: Here is your coke, Carol.";
    let (first, _) = serve.wait_for_any(&["robot: Carol, where is the coke?", here], WAIT);
    if first == 0 {
        room.hear("carol", "on the side table");
        serve.wait_for(here, WAIT);
    }
    serve.wait_for("order 1 done", WAIT);
    assert!(
        said_to(&room, "carol", "Here is your coke, Carol."),
        "{}",
        serve.text()
    );
    serve.kill();
    robot.kill();
    let t = serve.text();
    assert!(!t.contains("unknown object carol"), "{t}");
}

/// A stranger met before a restart is still a person of the run after it: the memory
/// keeps them (and what the robot heard them as, so that it finds them again), and
/// their order after the restart needs no new welcome and is served.
#[test]
fn a_stranger_is_remembered_across_restarts() {
    let dir = std::env::temp_dir().join(format!("steward-people-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let memory = dir.join("memory.json");
    let memory = memory.to_str().expect("a UTF-8 path");
    let (mut robot, mut serve, room) = start(&["--memory", memory]);
    room.hear("dave", "hello");
    serve.wait_for("robot: Hello, Dave. I have not met you before.", WAIT);
    serve.wait_for("robot: Hello, Dave.", WAIT);
    serve.kill();
    let kept = std::fs::read_to_string(memory).expect("the memory was saved");
    assert!(kept.contains(r#""symbol": "dave""#), "{kept}");
    drop(room);
    robot.kill();

    let (mut robot, mut serve, room) = start(&["--memory", memory]);
    room.hear("dave", "bring me a coke");
    // A robot that sees the coke on its way to Dave need not ask him (on a busy machine
    // the percept can come before the question: "going to Dave", then "going to the
    // side table"); one that does not asks.
    let (asked, _) = serve.wait_for_any(
        &[
            "robot: Dave, where is the coke?",
            "robot: Here is your coke, Dave.",
        ],
        WAIT,
    );
    if asked == 0 {
        room.hear("dave", "on the side table");
        serve.wait_for("robot: Here is your coke, Dave.", WAIT);
    }
    serve.kill();
    robot.kill();
    let t = serve.text();
    assert!(!t.contains("I have not met you before"), "{t}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Speech with no speaker, and steward told nobody's it is: the robot asks the
/// speaker's name, keeps the order meanwhile, and serves it as theirs once it has the
/// name; what they say later without a speaker is theirs too.
#[test]
fn a_speaker_without_a_name_is_asked_it_then_served() {
    let (mut robot, mut serve, room) = start(&["--no-memory"]);
    room.hear_unnamed("bring me a coke");
    serve.wait_for(
        "robot: Hello. I do not know you yet: what is your name?",
        WAIT,
    );
    room.hear_unnamed("my name is Erin");
    serve.wait_for("robot: Hello, Erin. I have not met you before.", WAIT);
    serve.wait_for("robot: Erin, where is the coke?", WAIT);
    room.hear_unnamed("on the side table");
    serve.wait_for("robot: Here is your coke, Erin.", WAIT);
    serve.kill();
    robot.kill();
    let t = serve.text();
    assert_eq!(t.matches("what is your name?").count(), 1, "{t}");
}

/// At the REPL, `:as carol` (a name the arena does not know) makes Carol a person of
/// this run: her order is served by the simulated robot, handed over to her.
#[test]
fn a_stranger_at_the_keyboard_is_served() {
    let mut chat = Steward::start(&[]);
    for line in [":as carol", "bring me a coke", "on the side table"] {
        chat.send(line);
    }
    chat.close_input();
    chat.wait_for("robot: Hello, Carol. I have not met you before.", WAIT);
    chat.wait_for("robot: Carol, where is the coke?", WAIT);
    chat.wait_for("robot: Here is your coke, Carol.", WAIT);
    assert!(chat.wait_exit(WAIT).success(), "{}", chat.text());
    assert!(
        !chat.text().contains("no person 'carol'"),
        "{}",
        chat.text()
    );
}

/// At the REPL, "my name is Carol" makes Carol a person of this run who speaks now;
/// "I am hungry" is not taken for a name.
#[test]
fn a_stranger_who_gives_their_name_is_served() {
    let mut chat = Steward::start(&[]);
    for line in [
        "I am hungry",
        "my name is Carol",
        "bring me a coke",
        "on the side table",
    ] {
        chat.send(line);
    }
    chat.close_input();
    chat.wait_for("robot: Hello, Carol. I have not met you before.", WAIT);
    chat.wait_for("carol> bring me a coke", WAIT);
    chat.wait_for("robot: Here is your coke, Carol.", WAIT);
    assert!(chat.wait_exit(WAIT).success(), "{}", chat.text());
    assert!(!chat.text().contains("Hungry"), "{}", chat.text());
}
