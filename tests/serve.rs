//! `steward serve` on a robot, as a launch file starts it: stdin closed at once, the
//! simulated robot (`steward sim`) over Zenoh on loopback, and what people say published
//! on the robot's `speech/heard` key with their names, as its speech recogniser would.
//! Two orders: Alice's is stopped midway by her "stop", Bob's is served; every reply
//! goes out on `speech/say`, to the person it is for.

mod process;
mod room;

use process::{Steward, free_endpoint};
use room::Room;
use std::time::{Duration, Instant};

const WAIT: Duration = Duration::from_secs(60);

#[test]
fn serve_takes_two_orders_heard_stops_one_midway_and_serves_the_other() {
    let ep = free_endpoint();
    let mut robot = Steward::start(&["sim", "--listen", &ep, "--no-answers", "--speed", "10"]);
    robot.wait_for("ready under", WAIT);
    // steward also listens, for the test's microphone and speaker to connect to (Zenoh
    // peers connected to the robot alone do not route to each other).
    let own = free_endpoint();
    let mut serve = Steward::start(&["serve", "--connect", &ep, "--listen", &own, "--no-memory"]);
    // As under systemd: nothing on stdin, which ends at once.
    serve.close_input();
    serve.wait_for("serving under", WAIT);
    let room = Room::connect(&own);

    room.hear("alice", "bring me a pepsi");
    serve.wait_for("robot: Alice, where is the pepsi?", WAIT);
    room.hear("alice", "on the end table");
    serve.wait_for("robot: OK, I will look on the end table.", WAIT);
    serve.wait_for("(going to the end table)", WAIT);
    // Midway, she changes her mind.
    room.hear("alice", "stop");
    serve.wait_for("robot: OK, Alice, I stopped that order.", WAIT);
    serve.wait_for("order 1 abandoned", WAIT);

    room.hear("bob", "bring me a coke");
    serve.wait_for("robot: Bob, where is the coke?", WAIT);
    room.hear("bob", "on the side table");
    serve.wait_for("robot: Here is your coke, Bob.", WAIT);
    serve.wait_for("order 2 done", WAIT);
    // Still serving: it did not end at the end of its input.
    room.hear("bob", "hello");
    serve.wait_for("robot: Hello, Bob.", WAIT);
    // What was said reaches the robot's speaker a moment after the log line.
    let deadline = Instant::now() + WAIT;
    while !room.said("bob", "Hello, Bob.") && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    serve.kill();
    robot.kill();

    let t = serve.text();
    // Alice's pepsi was never handed over, and she was asked only once.
    assert!(!t.contains("Here is your pepsi"), "{t}");
    assert_eq!(t.matches("where is the pepsi?").count(), 1, "{t}");
    // The log has levels and timestamps (the first word a date: 2026-01-31T...).
    let logged = serve
        .log
        .iter()
        .find(|l| l.contains("serving under"))
        .expect("logged");
    assert!(logged.contains(" INFO "), "{logged}");
    assert!(
        logged.as_bytes()[..4].iter().all(u8::is_ascii_digit),
        "{logged}"
    );
    // Every reply went out through the robot, to the person it was for.
    for (to, text) in [
        ("alice", "OK, I will look on the end table."),
        ("alice", "OK, Alice, I stopped that order."),
        ("bob", "Here is your coke, Bob."),
        ("bob", "Hello, Bob."),
    ] {
        assert!(room.said(to, text), "not said to {to}: {text}\n{t}");
    }
}
