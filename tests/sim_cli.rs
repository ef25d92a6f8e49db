//! `steward sim` as a process: it says when it is ready, a link drives it, it prints
//! its world on request, stops when its input ends, and refuses bad settings clearly.

use std::io::{BufRead, BufReader, Write};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};
use steward_bridge::{BridgeConfig, Link};
use steward_core::robot::{ActionCall, ActionId, ActionRequest, Outcome, RobotEvent};

const WAIT: Duration = Duration::from_secs(10);

fn free_endpoint() -> String {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free loopback port");
    format!("tcp/127.0.0.1:{port}")
}

/// The lines of a child's stdout, read on a thread so that every wait can time out.
fn lines_of(child: &mut Child) -> Receiver<String> {
    let stdout = child.stdout.take().expect("stdout is piped");
    let (tx, rx) = channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    rx
}

fn wait_exit(child: &mut Child) -> Option<std::process::ExitStatus> {
    let deadline = Instant::now() + WAIT;
    while Instant::now() < deadline {
        if let Ok(Some(status)) = child.try_wait() {
            return Some(status);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    None
}

#[test]
fn steward_sim_serves_a_link_prints_its_world_and_stops_at_the_end_of_input() {
    let ep = free_endpoint();
    let mut child = Command::new(env!("CARGO_BIN_EXE_steward"))
        .args([
            "sim", "--listen", &ep, "--speed", "1000", "--seed", "3", "--quiet",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("steward runs");
    let lines = lines_of(&mut child);
    let ready = lines.recv_timeout(WAIT).expect("a ready line");
    assert!(ready.contains("ready") && ready.contains(&ep), "{ready}");

    let link = Link::connect(&BridgeConfig::connect_to(&ep)).unwrap();
    link.wait_for_robot(WAIT).unwrap();
    let request = ActionRequest {
        id: ActionId(1),
        call: ActionCall::new("moveto", ["diningtable1"]),
        say: None,
        target: None,
        tracks: Default::default(),
        report: None,
    };
    link.start(&request).unwrap();
    let deadline = Instant::now() + WAIT;
    let report = loop {
        match link.recv_timeout(deadline.saturating_duration_since(Instant::now())) {
            Some(RobotEvent::Result(r)) => break r,
            Some(_) => {}
            None => panic!("no result from steward sim"),
        }
    };
    assert_eq!(report.outcome, Outcome::Succeeded);
    assert_eq!(report.place.as_deref(), Some("diningtable1"));

    let mut stdin = child.stdin.take().expect("stdin is piped");
    writeln!(stdin, "world").unwrap();
    let first = lines.recv_timeout(WAIT).expect("the world");
    assert!(first.contains("robot at diningtable1"), "{first}");
    drop(stdin);
    let status = wait_exit(&mut child).expect("steward sim stops when its input ends");
    assert!(status.success(), "{status}");
    assert_eq!(link.recv_timeout(WAIT), Some(RobotEvent::Lost));
}

#[test]
fn steward_sim_refuses_bad_settings_with_the_reason() {
    let schedule =
        std::env::temp_dir().join(format!("steward-sim-cli-{}.json", std::process::id()));
    std::fs::write(
        &schedule,
        "{\"version\": 1,\n \"rules\": [{\"when\": {\"action\": \"fly\"}, \"then\": []}]}",
    )
    .unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["--listen".into(), "localhost:7447".into()],
            "bad endpoint 'localhost:7447'",
        ),
        (
            vec!["--connect".into(), "udp/127.0.0.1:7447".into()],
            "tcp only",
        ),
        (vec!["--prefix".into(), "a/*".into()], "bad key prefix"),
        (vec!["--speed".into(), "0".into()], "--speed 0"),
        (
            vec!["--home".into(), "/nonexistent/home.json".into()],
            "/nonexistent/home.json",
        ),
        (
            vec!["--schedule".into(), schedule.display().to_string()],
            "unknown action 'fly'",
        ),
    ];
    for (args, expected) in cases {
        let out = Command::new(env!("CARGO_BIN_EXE_steward"))
            .arg("sim")
            .args(&args)
            .stdin(Stdio::null())
            .output()
            .expect("steward runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
    let _ = std::fs::remove_file(&schedule);
}
