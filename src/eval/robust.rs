//! No profile breaks `steward eval`: the experiment's profile mutated as text and as a
//! document is read, or refused with an error that names the file and, for a syntax
//! error, a line and column of the text.

use super::Profile;
use proptest::prelude::*;
use steward_testkit::{CASE_LIMIT, config, json_mutated, mutated, seeds, within};

const PIECES: &[&str] = &[
    "{", "}", "[", "]", ",", ":", "\"", "null", "1e999", "-", "0", "\n",
];
const STRINGS: &[&str] = &["", "version", "max_orders", "faults", "why", "é"];

fn check(text: String) {
    let t = text.clone();
    let result = within(CASE_LIMIT, "profile", move || {
        Profile::parse(&t, "p.json").map_err(|e| format!("{e:#}"))
    });
    match result {
        Ok(p) => {
            assert!(p.max_orders >= 1);
            assert_eq!(p.faults.check("p.json"), Ok(()));
        }
        Err(e) => {
            assert!(e.starts_with("p.json"), "{e}");
            // A syntax error of the profile's own says where: p.json:LINE:COLUMN.
            let mut parts = e.splitn(4, ':');
            let (_, line, column) = (parts.next(), parts.next(), parts.next());
            if let (Some(Ok(line)), Some(Ok(column))) = (
                line.map(|l| l.trim().parse::<usize>()),
                column.map(|c| c.trim().parse::<usize>()),
            ) {
                steward_testkit::assert_in_text(&text, line, column, &e);
            }
        }
    }
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn mutated_profiles_read_or_say_where(text in mutated(seeds::texts(&seeds::profiles()), PIECES)) {
        check(text);
    }

    #[test]
    fn mutated_profile_documents_read_or_say_where(text in json_mutated(seeds::texts(&seeds::profiles()), STRINGS)) {
        check(text);
    }
}

#[test]
fn the_experiments_profile_reads() {
    for seed in seeds::profiles() {
        Profile::parse(&seed.text, &seed.name).unwrap_or_else(|e| panic!("{}: {e}", seed.name));
    }
}
