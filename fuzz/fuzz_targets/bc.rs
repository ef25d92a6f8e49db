//! A BC text: read, checked and translated with its queries, or refused at a
//! file:line:column in it. The first byte chooses what the rest is: a BC file, or a
//! goal or facts in the parser's form against the serve-drink domain.

#![no_main]

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;
use steward_core::home::Home;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::domain::serve_drink;
use steward_reasoner::goal::{Goal, parse_facts, query_part};
use steward_reasoner::translate::{render_part, translate};

fn domain() -> &'static Description {
    static D: OnceLock<Description> = OnceLock::new();
    D.get_or_init(|| serve_drink(&Home::paper(), None).expect("the serve-drink domain"))
}

/// A line and column must be in the text.
fn assert_in(text: &str, line: usize, column: usize) {
    let lines: Vec<&str> = text.split('\n').collect();
    assert!(line >= 1 && line <= lines.len(), "line {line}");
    assert!(
        column >= 1 && column <= lines[line - 1].chars().count() + 1,
        "column {column}"
    );
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, text)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(text) else {
        return;
    };
    match which % 3 {
        0 => match bc::parse_str(text, "fuzz.bc") {
            Ok(d) => {
                let mut program = translate(&d).text();
                for q in &d.queries {
                    render_part(&mut program, "#program check(t).", &query_part(&d, q, "q"));
                }
            }
            Err(e) => {
                let at = e.location();
                if at.file == "fuzz.bc" {
                    assert_in(text, at.line, at.column);
                }
            }
        },
        1 => match Goal::parse(text, domain()) {
            Ok(g) => drop(g.check_part(domain(), "g")),
            Err(e) => assert_in(text, e.line, e.column),
        },
        _ => {
            if let Err(e) = parse_facts(text, domain()) {
                assert_in(text, e.line, e.column);
            }
        }
    }
});
