//! `steward` processes driven line by line: what they print is read on a thread, so that
//! every wait has a timeout, and a test can act in the middle of a run (kill a robot,
//! kill steward itself) when a line shows the moment has come.

#![allow(dead_code)]

use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::time::{Duration, Instant};

pub fn free_endpoint() -> String {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free loopback port");
    format!("tcp/127.0.0.1:{port}")
}

/// A running `steward`, its stdout and stderr merged line by line into one transcript;
/// the lines of stderr (its log) are also kept apart.
pub struct Steward {
    child: Child,
    stdin: Option<ChildStdin>,
    lines: Receiver<(Stream, String)>,
    pub transcript: Vec<String>,
    pub log: Vec<String>,
}

#[derive(Clone, Copy, PartialEq)]
enum Stream {
    Out,
    Err,
}

impl Steward {
    pub fn start(args: &[&str]) -> Steward {
        Steward::start_with_env(args, &[])
    }

    pub fn start_with_env(args: &[&str], env: &[(&str, &str)]) -> Steward {
        let mut command = Command::new(env!("CARGO_BIN_EXE_steward"));
        command
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        for (k, v) in env {
            command.env(k, v);
        }
        let mut child = command.spawn().expect("steward starts");
        let (tx, lines) = channel();
        let out = child.stdout.take().expect("stdout is piped");
        let err = child.stderr.take().expect("stderr is piped");
        let tx2 = tx.clone();
        std::thread::spawn(move || {
            for line in BufReader::new(out).lines().map_while(Result::ok) {
                if tx.send((Stream::Out, line)).is_err() {
                    break;
                }
            }
        });
        std::thread::spawn(move || {
            for line in BufReader::new(err).lines().map_while(Result::ok) {
                if tx2.send((Stream::Err, line)).is_err() {
                    break;
                }
            }
        });
        let stdin = child.stdin.take();
        Steward {
            child,
            stdin,
            lines,
            transcript: Vec::new(),
            log: Vec::new(),
        }
    }

    fn keep(&mut self, (stream, line): (Stream, String)) -> String {
        if stream == Stream::Err {
            self.log.push(line.clone());
        }
        self.transcript.push(line.clone());
        line
    }

    /// Types a line.
    pub fn send(&mut self, line: &str) {
        let stdin = self.stdin.as_mut().expect("stdin still open");
        writeln!(stdin, "{line}").expect("steward reads its input");
        stdin.flush().expect("steward reads its input");
    }

    /// Types bytes as they are (text that is not UTF-8, a line of megabytes).
    pub fn send_bytes(&mut self, bytes: &[u8]) {
        let stdin = self.stdin.as_mut().expect("stdin still open");
        stdin.write_all(bytes).expect("steward reads its input");
        stdin.flush().expect("steward reads its input");
    }

    /// Ends the input, as Ctrl-D would.
    pub fn close_input(&mut self) {
        drop(self.stdin.take());
    }

    /// Reads lines until one contains `text`; panics with the transcript after `limit`.
    pub fn wait_for(&mut self, text: &str, limit: Duration) -> String {
        self.wait_for_any(&[text], limit).1
    }

    /// Reads lines until one contains one of `texts`: which, and the line; panics with
    /// the transcript after `limit`.
    pub fn wait_for_any(&mut self, texts: &[&str], limit: Duration) -> (usize, String) {
        let text = texts
            .iter()
            .map(|t| format!("{t:?}"))
            .collect::<Vec<_>>()
            .join(" or ");
        let deadline = Instant::now() + limit;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(received) => {
                    let line = self.keep(received);
                    if let Some(i) = texts.iter().position(|t| line.contains(t)) {
                        return (i, line);
                    }
                }
                Err(RecvTimeoutError::Timeout) => panic!(
                    "no line with {text} within {limit:?}:\n{}",
                    self.transcript.join("\n")
                ),
                Err(RecvTimeoutError::Disconnected) => panic!(
                    "steward ended before a line with {text}:\n{}",
                    self.transcript.join("\n")
                ),
            }
        }
    }

    /// Reads what it prints for `span`, or until it ends by itself; whether it ended.
    pub fn read_for(&mut self, span: Duration) -> bool {
        let deadline = Instant::now() + span;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return false;
            }
            match self.lines.recv_timeout(left.min(Duration::from_millis(50))) {
                Ok(received) => {
                    self.keep(received);
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => {
                    let _ = self.child.wait();
                    return true;
                }
            }
            if let Ok(Some(_)) = self.child.try_wait() {
                while let Ok(received) = self.lines.recv_timeout(Duration::from_millis(200)) {
                    self.keep(received);
                }
                return true;
            }
        }
    }

    /// Waits for the process to end by itself and reads what it printed to the end.
    pub fn wait_exit(&mut self, limit: Duration) -> std::process::ExitStatus {
        let deadline = Instant::now() + limit;
        loop {
            if let Some(status) = self.child.try_wait().expect("steward can be waited for") {
                while let Ok(received) = self.lines.recv_timeout(Duration::from_millis(200)) {
                    self.keep(received);
                }
                return status;
            }
            if Instant::now() > deadline {
                let _ = self.child.kill();
                let _ = self.child.wait();
                panic!(
                    "steward did not end within {limit:?}:\n{}",
                    self.transcript.join("\n")
                );
            }
            while let Ok(received) = self.lines.try_recv() {
                self.keep(received);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// SIGKILL: the process ends at once, with no chance to tidy up.
    pub fn kill(&mut self) {
        self.child.kill().expect("steward can be killed");
        let _ = self.child.wait();
        while let Ok(received) = self.lines.recv_timeout(Duration::from_millis(100)) {
            self.keep(received);
        }
    }

    /// The process id, to read what the system says of it (its memory).
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// The transcript as one text.
    pub fn text(&self) -> String {
        self.transcript.join("\n")
    }
}

impl Drop for Steward {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

/// A fault schedule file of `rules` (`docs/protocol.md`), removed when dropped.
pub fn schedule(rules: &str) -> tempfile::NamedTempFile {
    let file = tempfile::Builder::new()
        .suffix(".json")
        .tempfile()
        .expect("a temporary file");
    std::fs::write(
        file.path(),
        format!(r#"{{"version": 1, "rules": [{rules}]}}"#),
    )
    .expect("the schedule is written");
    file
}
