//! Resume is exact: steward killed (SIGKILL) at any moment of a conversation against
//! `steward sim` (the binary, over the real bridge on loopback) and started again on the
//! same memory loses no order, asks no question twice, and serves every order. The robot
//! works on while steward is down; the new steward asks it for its whole state (base,
//! hand, basket, lifter, what it handed over) and takes its word over the memory.
//!
//! `killed_at_random_moments_...` kills five times in the normal `cargo test`; the full
//! hundred of the issue run with `STEWARD_KILLS=100 cargo test --test resume killed_at`
//! (and `STEWARD_KILL_SEED=N` draws other moments). The other tests are each a failure
//! seen before this was done, killed at that moment on purpose.

mod process;

use process::{Steward, free_endpoint};
use std::path::Path;
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(120);

/// The three orders of the conversation, and the drink each is for.
const ORDERS: [(&str, &str); 3] = [
    ("bring me a pepsi", "pepsi"),
    ("bring me a coke", "coke"),
    ("bring me a water", "water"),
];

fn sim(ep: &str) -> Steward {
    let mut s = Steward::start(&["sim", "--listen", ep, "--seed", "7", "--speed", "10"]);
    s.wait_for("ready under", WAIT);
    s
}

fn chat(ep: &str, memory: &Path) -> Steward {
    let memory = memory.to_str().expect("a UTF-8 temporary path");
    Steward::start(&["chat", "--connect", ep, "--memory", memory, "-v"])
}

fn memory_orders(path: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Vec::new();
    };
    let m: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: a broken memory:\n{text}"));
    m["orders"]
        .as_array()
        .expect("orders")
        .iter()
        .filter_map(|o| o["text"].as_str().map(str::to_string))
        .collect()
}

/// What the lives of steward said, in order, checked as a whole.
#[derive(Default)]
struct Conversation {
    lives: Vec<String>,
}

impl Conversation {
    /// Whether the order was given: echoed in some life, or in the memory.
    fn given(&self, text: &str, memory: &Path) -> bool {
        let echo = format!("alice> {text}");
        self.lives.iter().any(|l| l.contains(&echo))
            || memory_orders(memory).iter().any(|o| o == text)
    }

    fn served(&self, kind: &str) -> bool {
        let line = format!("robot: Here is your {kind}, Alice.");
        self.lives.iter().any(|l| l.contains(&line))
    }

    /// No order echoed is lost: after a kill it is in the memory, or it was served.
    fn check_nothing_lost(&self, memory: &Path) {
        let open = memory_orders(memory);
        for (text, kind) in ORDERS {
            let echoed = self
                .lives
                .iter()
                .any(|l| l.contains(&format!("alice> {text}")));
            assert!(
                !echoed || open.iter().any(|o| o == text) || self.served(kind),
                "order {text:?} was shown and is lost (memory holds {open:?}):\n{}",
                self.text()
            );
        }
    }

    /// A question whose answer was shown is never asked again.
    fn check_no_question_twice(&self) {
        let mut answered: Vec<String> = Vec::new();
        for life in &self.lives {
            let mut asked: Option<String> = None;
            for line in life.lines() {
                if let Some(rest) = line.split("where is the ").nth(1) {
                    let kind = rest.trim_end_matches('?').to_string();
                    assert!(
                        !answered.contains(&kind),
                        "the question of the {kind} came again:\n{}",
                        self.text()
                    );
                    asked = Some(kind);
                } else if line.starts_with("alice (heard): ")
                    && let Some(kind) = asked.take()
                {
                    answered.push(kind);
                }
            }
        }
    }

    fn text(&self) -> String {
        self.lives
            .iter()
            .enumerate()
            .map(|(i, l)| format!("---- life {}\n{l}", i + 1))
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// One life: steward started on the memory and given the orders not given yet; killed
/// after `kill_after` (if it has not finished by then). Whether it ended by itself.
fn live(ep: &str, memory: &Path, talk: &mut Conversation, kill_after: Option<Duration>) -> bool {
    let mut s = chat(ep, memory);
    for (text, _) in ORDERS {
        if !talk.given(text, memory) {
            s.send(text);
        }
    }
    // The input stays open: a script that ends while the robot waits for an answer
    // would end the conversation.
    let ended = match kill_after {
        Some(d) => {
            let ended = s.read_for(d);
            if !ended {
                s.kill();
            }
            ended
        }
        None => {
            for (_, kind) in ORDERS {
                if !talk.served(kind) {
                    s.wait_for(&format!("robot: Here is your {kind}, Alice."), WAIT);
                }
            }
            s.close_input();
            s.wait_exit(WAIT);
            true
        }
    };
    talk.lives.push(s.text());
    ended
}

/// A small generator of kill moments, so that a run can be drawn again from its seed.
fn moments(seed: u64) -> impl Iterator<Item = Duration> {
    let mut x = seed.max(1);
    std::iter::from_fn(move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        // Between 0.1 s (steward still starting) and 12 s (well into an order).
        Some(Duration::from_millis(100 + x % 11_900))
    })
}

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn killed_at_random_moments_of_three_orders_steward_serves_them_all_and_asks_nothing_twice() {
    let kills = env_number("STEWARD_KILLS", 5);
    let seed = env_number("STEWARD_KILL_SEED", 17);
    let dir = tempfile::tempdir().expect("a temporary directory");
    let memory = dir.path().join("memory.json");
    let ep = free_endpoint();
    let mut robot = sim(&ep);
    let mut talk = Conversation::default();
    let mut killed = 0;
    for moment in moments(seed) {
        if killed == kills {
            break;
        }
        if live(&ep, &memory, &mut talk, Some(moment)) {
            // It finished everything before the moment came: nothing left to kill.
            if ORDERS.iter().all(|(_, k)| talk.served(k)) {
                break;
            }
        } else {
            killed += 1;
        }
        talk.check_nothing_lost(&memory);
        talk.check_no_question_twice();
    }
    live(&ep, &memory, &mut talk, None);
    talk.check_no_question_twice();
    for (text, kind) in ORDERS {
        assert!(
            talk.served(kind),
            "{text:?} was not served:\n{}",
            talk.text()
        );
    }
    assert_eq!(
        memory_orders(&memory),
        Vec::<String>::new(),
        "{}",
        talk.text()
    );
    // The simulator's truth: Alice got each drink.
    robot.send("world");
    for (_, kind) in ORDERS {
        robot.wait_for(&format!("({kind}) as"), WAIT);
    }
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .expect("the directory")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
    eprintln!("{killed} kills, {} lives", talk.lives.len());
}

/// Kills steward when a line with `moment` appears (at once), starts it again on the
/// same memory, and checks that the pepsi is served and nothing asked twice. Returns
/// what the second life said.
fn killed_when(moment: &str) -> String {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let memory = dir.path().join("memory.json");
    let ep = free_endpoint();
    let _robot = sim(&ep);
    let mut talk = Conversation::default();
    let mut first = chat(&ep, &memory);
    first.send(ORDERS[0].0);
    first.wait_for(moment, WAIT);
    first.kill();
    talk.lives.push(first.text());
    talk.check_nothing_lost(&memory);
    assert!(
        !talk.served("pepsi"),
        "served before the kill:\n{}",
        talk.text()
    );
    let mut second = chat(&ep, &memory);
    second.wait_for("robot: Here is your pepsi, Alice.", WAIT);
    second.close_input();
    second.wait_exit(WAIT);
    talk.lives.push(second.text());
    talk.check_no_question_twice();
    assert_eq!(
        memory_orders(&memory),
        Vec::<String>::new(),
        "{}",
        talk.text()
    );
    let t = second.text();
    assert!(!t.contains("abandoned"), "{}", talk.text());
    assert!(!t.contains("contradicts"), "{}", talk.text());
    t
}

/// Guards "killed during fetch: it plans fetch again and gives up, the gripper already
/// holds something": the robot's word puts the pepsi in the gripper.
#[test]
fn killed_during_fetch_steward_takes_the_pepsi_in_the_gripper_and_goes_on() {
    // The robot may have finished the grasp (the pepsi is in its gripper) or been
    // stopped in it (the gripper is empty, and the pepsi is grasped again): either way
    // the new plan starts from what the robot says.
    let t = killed_when("fetch(pepsi1) ...");
    assert!(!t.contains("already holds"), "{t}");
}

/// Guards "killed during putinbasket: the pepsi dropped from my gripper, nothing to
/// grasp on the end table, order abandoned with the pepsi in the basket".
#[test]
fn killed_during_putinbasket_steward_finds_the_pepsi_in_the_basket() {
    let t = killed_when("putinbasket(pepsi1) ...");
    assert!(!t.contains("dropped from my gripper"), "{t}");
    assert!(!t.contains("nothing to grasp"), "{t}");
}

/// Guards "killed during handover: the pepsi was delivered, but what I know
/// contradicts the laws, and the order is abandoned".
#[test]
fn killed_during_handover_steward_knows_the_pepsi_was_delivered() {
    killed_when("handover(pepsi1,alice) ...");
}

/// Guards "killed 72 ms after the order was echoed, before the first plan: the order
/// was never saved and is gone": an order is saved before it is shown.
#[test]
fn killed_right_after_the_order_is_echoed_steward_still_owes_it() {
    killed_when("alice> bring me a pepsi");
}

/// Guards "an answer already shown was saved only with the question's result, so the
/// question came again after the restart": an answer is saved when it is heard.
#[test]
fn killed_right_after_the_answer_is_heard_steward_does_not_ask_again() {
    let t = killed_when("alice (heard): ");
    assert!(!t.contains("where is the pepsi?"), "{t}");
}
