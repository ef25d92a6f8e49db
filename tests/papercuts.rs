//! Small things a new user meets first: a command piped into `head`, the laws compiled
//! without the home they are written for, `--home` given the laws' file.

use std::process::{Command, Stdio};

fn steward(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_steward"))
        .args(args)
        .output()
        .expect("steward runs")
}

// Regression: `steward plan ... | head` panicked ("failed printing to stdout: Broken
// pipe", exit 101), and `parse ... | head -1` printed "Broken pipe (os error 32)".
#[test]
fn a_reader_that_goes_away_ends_steward_quietly() {
    for args in [
        &["plan", "--goal", "obtained(O,alice), pepsi(O)", "--states"][..],
        &["parse"][..],
        &["compile", "reasoner/domains/serve_drink.bc", "--home"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_steward"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("steward runs");
        // The reader reads nothing and goes away; parse gets lines it must answer.
        drop(child.stdout.take());
        if let Some(mut stdin) = child.stdin.take() {
            use std::io::Write;
            for _ in 0..200 {
                let _ = writeln!(stdin, "bring me a coke");
            }
        }
        let out = child.wait_with_output().expect("steward ends");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !stderr.contains("panicked") && !stderr.contains("Broken pipe"),
            "{args:?}: {stderr}"
        );
        assert_ne!(out.status.code(), Some(101), "{args:?}: {stderr}");
    }
}

// Regression: `steward compile reasoner/domains/serve_drink.bc` failed with "variable L
// is a place, but the value of objloc is a holder", and `--home FILE.bc` took the laws
// for the home.
#[test]
fn the_laws_without_their_home_say_what_to_add() {
    let out = steward(&["compile", "reasoner/domains/serve_drink.bc"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr.contains("add --home for the paper's home"),
        "{stderr}"
    );
    let out = steward(&["compile", "--home", "reasoner/domains/serve_drink.bc"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(
            "--home takes an arena file, and reasoner/domains/serve_drink.bc looks like laws"
        ),
        "{stderr}"
    );
    let out = steward(&["compile", "reasoner/domains/serve_drink.bc", "--home"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("#program base."));
}
