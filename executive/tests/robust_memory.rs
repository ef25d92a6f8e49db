//! No memory file breaks steward at start: a real memory (saved by a steward killed in the
//! middle of an order, `tests/data/memory/mid_order.json`) mutated as text and as a
//! document is read and restored, or refused as unreadable (at a line and column of the
//! text), foreign, or unfit for the home; and a memory refused leaves the executive as it
//! was.

use proptest::prelude::*;
use std::path::Path;
use std::time::Duration;
use steward_core::DataError;
use steward_core::home::Home;
use steward_core::robot::{ActionId, ActionRequest, Robot, RobotError, RobotEvent};
use steward_executive::memory::Memory;
use steward_executive::{ExecConfig, Executive};
use steward_testkit::{CASE_LIMIT, config, json_mutated, mutated, seeds, within};

/// Takes every request and answers nothing: restoring is what is under test.
struct Still;

impl Robot for Still {
    fn start(&mut self, _: &ActionRequest) -> Result<(), RobotError> {
        Ok(())
    }
    fn cancel(&mut self, _: ActionId) -> Result<(), RobotError> {
        Ok(())
    }
    fn say(&mut self, _: &str, _: Option<&str>) -> Result<(), RobotError> {
        Ok(())
    }
    fn next_event(&mut self, _: Duration) -> Option<RobotEvent> {
        None
    }
}

const SEED: &str = "executive/tests/data/memory/mid_order.json";

const PIECES: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "\"",
    "null",
    "1e999",
    "-",
    "0",
    "\\",
    " ",
    "\n",
    ".",
    "(",
    ")",
    "-believeobjloc(pepsi1,gripper).",
];

/// What a memory may say instead: names the home has not, what is not a symbol, facts
/// that do not parse or contradict.
const STRINGS: &[&str] = &[
    "",
    "pepsi9",
    "Pepsi 1",
    "garage1",
    "believeobjloc(pepsi1,garage1).",
    "roboloc(alice",
    "gripperempty",
    "-roboloc.",
    "roboloc(X).",
    "goal(1) :- obtained(O,carol,maxstep), pepsi(O).\n:- not goal(1).",
    "goal(1) :- found(O,maxstep), coke(O).\n:- not goal(1).",
    "carol",
    "diningtable1",
    "the paper's home: kitchen, dining room and living room",
];

fn seed_texts() -> Vec<String> {
    vec![seeds::file(SEED).text]
}

fn executive() -> Executive {
    let config = ExecConfig {
        validate: false,
        ..ExecConfig::default()
    };
    Executive::new(Home::paper(), Default::default(), Box::new(Still), config)
        .expect("the paper's domain")
}

/// Reads and restores a memory; every refusal says where or what, and changes nothing.
fn check_memory(text: String) -> bool {
    let t = text.clone();
    let outcome = within(CASE_LIMIT, "memory", move || {
        match Memory::read(t.as_bytes(), Path::new("memory.json")) {
            Err(e) => Err(e),
            Ok(m) => {
                let mut e = executive();
                let before = e.memory();
                let restored = e.restore(&m).map(|r| r.orders.len());
                if restored.is_err() {
                    assert_eq!(e.memory(), before, "a refused memory changed the executive");
                }
                Ok(restored.map_err(|e| e.to_string()))
            }
        }
    });
    match outcome {
        Ok(Ok(_)) => true,
        Ok(Err(why)) => {
            assert!(why.contains("does not fit"), "{why}");
            false
        }
        Err(DataError::Syntax { line, column, .. }) => {
            steward_testkit::assert_in_text(&text, line, column, &"the memory's syntax error");
            false
        }
        Err(e @ DataError::Version { .. }) => {
            assert!(e.to_string().contains("memory"), "{e}");
            false
        }
        Err(e) => panic!("a memory in memory is not read from a file: {e}"),
    }
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn mutated_memory_texts_restore_or_say_why(text in mutated(seed_texts(), PIECES)) {
        check_memory(text);
    }

    #[test]
    fn mutated_memory_documents_restore_or_say_why(text in json_mutated(seed_texts(), STRINGS)) {
        check_memory(text);
    }
}

/// The seed is a memory this steward restores, with the order it owed.
#[test]
fn the_memory_of_a_steward_killed_mid_order_restores() {
    let text = seeds::file(SEED).text;
    let m = Memory::read(text.as_bytes(), Path::new(SEED)).expect("a memory");
    let mut e = executive();
    let r = e.restore(&m).expect("it fits the paper's home");
    assert_eq!(r.orders.len(), 1);
    assert!(e.busy());
}
