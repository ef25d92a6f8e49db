//! A scripted conversation: `steward` with lines on stdin, run to its end.

#![allow(dead_code)]

use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Runs `steward ARGS` with `script` on stdin, in the repository's root, and returns
/// what it printed on stdout; panics (with both streams) if it fails or runs for more
/// than four minutes.
pub fn converse(args: &[&str], script: &str) -> String {
    let mut child = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("steward starts");
    let mut stdin = child.stdin.take().expect("piped");
    stdin.write_all(script.as_bytes()).expect("steward reads");
    drop(stdin);
    let mut stdout = child.stdout.take().expect("piped");
    let mut stderr = child.stderr.take().expect("piped");
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stdout.read_to_string(&mut s);
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stderr.read_to_string(&mut s);
        s
    });
    let deadline = Instant::now() + Duration::from_secs(240);
    while child.try_wait().expect("waitable").is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("the conversation did not end within four minutes");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let (out, err) = (out.join().expect("read"), err.join().expect("read"));
    assert!(
        child.wait().expect("waitable").success(),
        "steward failed:\n{out}\n{err}"
    );
    out
}
