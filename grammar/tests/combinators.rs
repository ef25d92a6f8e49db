//! The combinators tested on their own, from `data/combinators.txt`: each line gives a
//! rule, the signs it combines and the sign it must build (or "none").

use steward_grammar::{
    BackwardApplication, BackwardComposition, Binary, Coordination, ForwardApplication,
    ForwardComposition, Sign, Term, TypeChange, TypeRaising, parse_category, parse_term,
};

fn sign(text: &str) -> Sign<Term> {
    let (cat, sem) = text.split_once(':').unwrap_or((text, "unit"));
    let category = parse_category(cat).unwrap_or_else(|e| panic!("category {cat:?}: {e}"));
    let semantics = parse_term(sem).unwrap_or_else(|e| panic!("term {sem:?}: {e}"));
    Sign::new(category, semantics)
}

/// Signs compare by category and by meaning up to renaming of bound variables.
fn same(a: &Sign<Term>, b: &Sign<Term>) -> bool {
    a.category == b.category && a.semantics.alpha_key() == b.semantics.alpha_key()
}

#[test]
fn every_combinator_case_holds() {
    let text = include_str!("data/combinators.txt");
    let mut cases = 0;
    let mut failures = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (rule, rest) = line.split_once(char::is_whitespace).expect("rule name");
        let (inputs, expected) = rest.split_once("=>").expect("=>");
        let signs: Vec<Sign<Term>> = inputs.split('|').map(sign).collect();
        let got = match (rule, signs.as_slice()) {
            (">", [l, r]) => ForwardApplication.combine(l, r),
            ("<", [l, r]) => BackwardApplication.combine(l, r),
            (">B", [l, r]) => ForwardComposition.combine(l, r),
            ("<B", [l, r]) => BackwardComposition.combine(l, r),
            ("<&>", [l, c, r]) => Coordination.combine(l, c, r),
            (raise, [s]) if raise.starts_with(">T:") || raise.starts_with("<T:") => {
                let mut parts = raise.splitn(3, ':');
                let dir = parts.next().unwrap_or_default();
                let from = parse_category(parts.next().unwrap_or_default()).expect("from");
                let target = parse_category(parts.next().unwrap_or_default()).expect("target");
                let r = if dir == ">T" {
                    TypeRaising::forward(from, target)
                } else {
                    TypeRaising::backward(from, target)
                };
                r.raise(s)
            }
            (change, [s]) if change.starts_with("*:") => {
                let mut parts = change.splitn(4, ':').skip(1);
                let mut next = || parts.next().unwrap_or_default();
                let from = parse_category(next()).expect("from");
                let to = parse_category(next()).expect("to");
                let meaning = parse_term(next()).expect("meaning");
                TypeChange { from, to, meaning }.change(s)
            }
            _ => panic!(
                "line {}: unknown rule or wrong number of signs: {line}",
                n + 1
            ),
        };
        let expected = expected.trim();
        let ok = match (&got, expected) {
            (None, "none") => true,
            (Some(g), e) if e != "none" => same(g, &sign(e)),
            _ => false,
        };
        if !ok {
            let got = got.map_or("none".to_string(), |g| g.to_string());
            failures.push(format!("line {}: {line}\n   got {got}", n + 1));
        }
        cases += 1;
    }
    assert!(cases >= 30, "only {cases} cases");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn unit_semantics_recognises_without_meanings() {
    let l = Sign::new(parse_category("(S/NP)/NP").unwrap(), ());
    let r = Sign::new(parse_category("NP").unwrap(), ());
    let s = ForwardApplication.combine(&l, &r).expect("applies");
    assert_eq!(s.category.to_string(), "S/NP");
}
