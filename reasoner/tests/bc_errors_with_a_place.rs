//! Errors of reading BC files say where: bytes that are not UTF-8 at their line, column
//! and byte offset (they were "stream did not contain valid UTF-8" at a fake `:0:0:`),
//! in the file that has them even when another includes it; a file that cannot be read
//! at all is named alone, with no made-up place in it.

use std::path::Path;
use steward_reasoner::bc::{self, BcError, Location};

/// A directory of BC files, each written as bytes.
fn files(named: &[(&str, &[u8])]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a directory");
    for (name, bytes) in named {
        std::fs::write(dir.path().join(name), bytes).expect("written");
    }
    dir
}

fn at(path: &Path, line: usize, column: usize) -> Location {
    Location {
        file: path.display().to_string(),
        line,
        column,
    }
}

/// The second line has 'é' (two bytes) before the bad byte: the column counts
/// characters, the byte offset bytes.
const NOT_TEXT: &[u8] = b":- sorts thing.\n:- objects caf\xc3\xa9, b\xffr :: thing.\n";

#[test]
fn invalid_utf8_in_a_bc_file_is_refused_at_its_line_column_and_byte() {
    let dir = files(&[("laws.bc", NOT_TEXT)]);
    let path = dir.path().join("laws.bc");
    let e = bc::load(&path).unwrap_err();
    let expected = BcError::Encoding {
        at: at(&path, 2, 19),
        byte: 35,
        value: 0xff,
    };
    assert_eq!(e, expected);
    assert_eq!(
        e.to_string(),
        format!(
            "{}:2:19: not UTF-8 text: byte 35 of the file (0xff) starts no character",
            path.display()
        )
    );
}

#[test]
fn invalid_utf8_in_an_included_file_is_refused_in_that_file() {
    let dir = files(&[
        ("main.bc", b":- include 'part.bc'.\n"),
        ("part.bc", NOT_TEXT),
    ]);
    let e = bc::load(&dir.path().join("main.bc")).unwrap_err();
    let BcError::Encoding {
        at: place, byte, ..
    } = &e
    else {
        panic!("{e}");
    };
    assert_eq!(place, &at(&dir.path().join("part.bc"), 2, 19), "{e}");
    assert_eq!(*byte, 35);
}

#[test]
fn a_file_that_cannot_be_read_is_named_without_a_made_up_place() {
    let dir = files(&[]);
    let path = dir.path().join("missing.bc");
    let e = bc::load(&path).unwrap_err();
    let BcError::Io { at, .. } = &e else {
        panic!("{e}");
    };
    assert!(at.is_whole_file(), "{e}");
    let text = e.to_string();
    assert!(!text.contains(":0:0:"), "{text}");
    assert!(
        text.starts_with(&format!("{}: cannot read", path.display())),
        "{text}"
    );
    // An include that cannot be read is at the include.
    let dir = files(&[("main.bc", b":- sorts thing.\n:- include 'gone.bc'.\n")]);
    let e = bc::load(&dir.path().join("main.bc")).unwrap_err();
    assert_eq!(e.location().line, 2, "{e}");
}
