//! Every file under `tests/data/bad/` is a BC description with one mistake; its first
//! line says the error it must get, as `% expect: LINE:COLUMN: MESSAGE`.

use std::path::Path;
use steward_reasoner::bc;

#[test]
fn each_bad_description_gets_its_error_at_its_position() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(
        files.len() >= 10,
        "at least ten kinds of bad input, found {}",
        files.len()
    );
    let mut failures = Vec::new();
    for path in &files {
        let text = std::fs::read_to_string(path).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("% expect: "))
            .unwrap_or_else(|| panic!("{} does not start with '% expect: '", path.display()));
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let got = match bc::load(path) {
            Ok(_) => "no error".to_string(),
            Err(e) => {
                let at = e.location();
                let message = e.to_string();
                let message = message
                    .split_once(": ")
                    .map(|x| x.1)
                    .unwrap_or_default()
                    .to_string();
                let shown = format!("{}:{}: {}", at.line, at.column, message);
                shown
                    .replace(&format!("{}/", dir.display()), "")
                    .replace(&format!("{}:", path.display()), &format!("{name}:"))
            }
        };
        // The error must name the file it is in.
        if got != expect {
            failures.push(format!("{name}\n  expected: {expect}\n  got:      {got}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn errors_name_the_file() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad/missing_period.bc");
    let e = bc::load(&path).unwrap_err();
    assert!(
        e.to_string().starts_with(&format!("{}:4:", path.display())),
        "{e}"
    );
}
