//! What the parser's end-to-end tests share: running the real binary, with a timeout
//! so that a hung process fails the test instead of hanging it.

use std::io::Write;
use std::process::{Command, Output, Stdio};
use std::sync::mpsc;
use std::time::Duration;

/// Runs `steward ARGS` in the project directory with `stdin`, failing the test if it
/// takes longer than `timeout`.
pub fn steward(args: &[&str], stdin: &str, timeout: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("steward runs");
    if let Some(mut input) = child.stdin.take() {
        input.write_all(stdin.as_bytes()).expect("stdin");
    }
    let id = child.id();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(timeout) {
        Ok(out) => out.expect("steward finishes"),
        Err(_) => {
            let _ = Command::new("kill").arg(id.to_string()).status();
            panic!("steward {args:?} took over {timeout:?}");
        }
    }
}
