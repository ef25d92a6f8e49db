//! The translation of small domains, law by law, as snapshots: each file under
//! `tests/data/translate/` and its ASP. Run with `INSTA_UPDATE=always` to accept a
//! change, then read the diff.

use std::path::Path;
use steward_reasoner::bc;
use steward_reasoner::goal::query_part;
use steward_reasoner::translate::{render_part, translate};

fn translation(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/translate")
        .join(name);
    let d = bc::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut text = translate(&d).text();
    for q in &d.queries {
        render_part(&mut text, "#program check(t).", &query_part(&d, q, ""));
    }
    // Comments carry the absolute path of the file; keep the snapshot independent of it.
    text.replace(&format!("{}:", path.display()), &format!("{name}:"))
}

#[test]
fn static_laws() {
    insta::assert_snapshot!("static", translation("static.bc"));
}

#[test]
fn dynamic_laws() {
    insta::assert_snapshot!("dynamic", translation("dynamic.bc"));
}

#[test]
fn kinds_of_constant() {
    insta::assert_snapshot!("kinds", translation("kinds.bc"));
}

#[test]
fn a_query() {
    insta::assert_snapshot!("query", translation("query.bc"));
}

/// Every translation must be a program clingo accepts and grounds.
#[test]
fn every_translation_grounds_in_clingo() {
    for name in ["static.bc", "dynamic.bc", "kinds.bc", "query.bc"] {
        let text = translation(name);
        // clingo makes symbols one thread at a time (`planner::clingo_lock`).
        let _lock = steward_reasoner::planner::clingo_lock();
        let mut ctl = clingo::control(vec!["--warn=none".into()]).unwrap();
        ctl.add("base", &[], &text)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let one = clingo::Symbol::create_number(1);
        let parts = [
            clingo::Part::new("base", vec![]).unwrap(),
            clingo::Part::new("step", vec![one]).unwrap(),
        ];
        ctl.ground(&parts).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}
