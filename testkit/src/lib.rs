//! Support for the property tests that feed every reader of steward bad input: the
//! repository's real files as seeds ([`seeds`]), mutations of them that keep most of a
//! file intact so that a case gets deep into its parser ([`mutate`]), mutations of JSON
//! documents that keep them JSON so that a case gets past the syntax ([`json`]), a
//! number of cases that `PROPTEST_CASES` raises ([`config`]), and a time and stack limit
//! on each case ([`within`]).
//!
//! A dev-dependency only: no library crate of steward depends on it.

pub mod json;
pub mod mutate;
pub mod seeds;

use proptest::test_runner::Config;
use std::time::Duration;

pub use json::json_mutated;
pub use mutate::{mutated, token_soup};

/// A property's configuration: `cases` cases, or as many as `PROPTEST_CASES` says, so
/// that CI stays quick and a run by hand can go as long as one likes
/// (`PROPTEST_CASES=100000 cargo test --test robust`).
pub fn config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    Config {
        cases,
        // Shrinking a failure must not take longer than finding it.
        max_shrink_time: 30_000,
        ..Config::default()
    }
}

/// The stack a case runs on: that of a spawned thread, smaller than the main thread's,
/// so that a recursion deep enough to threaten the program fails here first.
pub const STACK: usize = 2 << 20;

/// Runs `f` on a thread of its own with [`STACK`] bytes of stack, and fails (panics)
/// if it takes longer than `limit`: a hang is a failure, not a stuck test. A panic in
/// `f` is passed on, so proptest sees it and shrinks the input.
pub fn within<T: Send + 'static>(
    limit: Duration,
    what: &str,
    f: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    let worker = std::thread::Builder::new()
        .name(format!("case: {what}"))
        .stack_size(STACK)
        .spawn(move || {
            let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
            let _ = tx.send(out);
        })
        .expect("a thread for the case");
    match rx.recv_timeout(limit) {
        Ok(Ok(value)) => {
            let _ = worker.join();
            value
        }
        Ok(Err(panic)) => std::panic::resume_unwind(panic),
        // The worker is left to finish on its own; the test fails now.
        Err(_) => panic!("{what} took longer than {limit:?}"),
    }
}

/// The time limit of one case: generous for a debug build on a busy 2-core machine,
/// far below what a hang or an exponential blow-up takes.
pub const CASE_LIMIT: Duration = Duration::from_secs(10);

/// Asserts that an error's `line` and `column` (both from 1, the column in characters;
/// one past the end of a line is the end) name a place in `text`; `what` is the error,
/// for the failure's message.
pub fn assert_in_text(text: &str, line: usize, column: usize, what: &dyn std::fmt::Display) {
    let lines: Vec<&str> = text.split('\n').collect();
    assert!(line >= 1 && line <= lines.len(), "line {line}: {what}");
    assert!(
        column <= lines[line - 1].chars().count() + 1,
        "{line}:{column}: {what}"
    );
}
