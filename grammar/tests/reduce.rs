//! The lambda layer tested on its own, from `data/reduce.txt`: beta normal forms and
//! substitutions, variable capture included, compared up to alpha equivalence.

use steward_grammar::{Term, parse_open_term, parse_term};

fn term(text: &str) -> Term {
    parse_term(text).unwrap_or_else(|e| panic!("{text:?}: {e}"))
}

/// In substitution cases the one-letter names are variables, free where unbound.
fn open(text: &str) -> Term {
    parse_open_term(text, &["w", "x", "y", "z"]).unwrap_or_else(|e| panic!("{text:?}: {e}"))
}

#[test]
fn every_reduction_case_holds() {
    let text = include_str!("data/reduce.txt");
    let mut failures = Vec::new();
    let mut cases = 0;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (input, expected) = line.split_once("=>").expect("=>");
        let got = match input.split_once('[') {
            Some((t, s)) => {
                let (var, value) = s
                    .trim_end()
                    .trim_end_matches(']')
                    .split_once(":=")
                    .expect(":=");
                let got = open(t).substitute(var.trim(), &open(value));
                if got.alpha_key() != open(expected).alpha_key() {
                    failures.push(format!("line {}: {line}\n   got {got}", n + 1));
                }
                cases += 1;
                continue;
            }
            None => {
                let r = term(input).normalize();
                assert!(r.complete, "line {}: not normalised", n + 1);
                r.term
            }
        };
        if got.alpha_key() != term(expected).alpha_key() {
            failures.push(format!("line {}: {line}\n   got {got}", n + 1));
        }
        cases += 1;
    }
    assert!(cases >= 15);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Guards the step budget: a term with no normal form stops, marked incomplete,
/// instead of hanging the parser.
#[test]
fn a_diverging_term_stops_within_its_budget() {
    let omega = term(r"(\x. x(x))(\x. x(x))");
    let r = omega.normalize_with(100);
    assert!(!r.complete);
    let growing = term(r"(\x. x(x, x))(\x. x(x, x))");
    assert!(!growing.normalize().complete);
}

#[test]
fn alpha_equivalent_terms_share_a_key_and_others_do_not() {
    assert_eq!(term(r"\x. f(x)").alpha_key(), term(r"\y. f(y)").alpha_key());
    assert_eq!(
        term(r"\x y. f(x, y)").alpha_key(),
        term(r"\a b. f(a, b)").alpha_key()
    );
    assert_ne!(
        term(r"\x y. f(x, y)").alpha_key(),
        term(r"\x y. f(y, x)").alpha_key()
    );
    assert_ne!(term(r"\x. f(x)").alpha_key(), term(r"\x. f(y)").alpha_key());
}

#[test]
fn free_variables_are_those_no_abstraction_binds() {
    let t = term(r"\x. f(x, y, \y. y)");
    let free: Vec<String> = t.free_vars().iter().map(|v| v.to_string()).collect();
    assert!(
        free.is_empty(),
        "names are constants unless bound: {free:?}"
    );
    let t = term(r"\x. f(x)").substitute("f", &Term::var("y"));
    assert_eq!(
        t.to_string(),
        r"\x. f(x)",
        "f is a constant, not a variable"
    );
}
