//! The parser's predicates agree with the reasoner's domain: every fluent the parser
//! emits is declared in `reasoner/domains/serve_drink.bc` with the same parameters and
//! value type, and the sorts it names are the domain's.

use steward_parser::domain::{self, FLUENTS};

const DOMAIN: &str = include_str!("../../reasoner/domains/serve_drink.bc");

/// The body of a `:- section` of the domain, comments removed.
fn section(name: &str) -> String {
    let start = DOMAIN
        .find(&format!(":- {name}"))
        .unwrap_or_else(|| panic!("no ':- {name}' in serve_drink.bc"));
    let body = &DOMAIN[start + name.len() + 3..];
    let end = body.find(":-").unwrap_or(body.len());
    body[..end]
        .lines()
        .map(|l| l.split('%').next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// `name(params) :: kind(value)` declarations of the constants section.
fn declarations() -> Vec<(String, usize, bool)> {
    section("constants")
        .split(';')
        .filter_map(|decl| {
            let (lhs, rhs) = decl.split_once("::")?;
            let lhs = lhs.trim();
            let (name, params) = match lhs.split_once('(') {
                Some((n, p)) => (n.trim(), p.trim_end_matches(')').split(',').count()),
                None => (lhs, 0),
            };
            let rhs = rhs.trim().trim_end_matches('.');
            let fluent = rhs.starts_with("inertialFluent") || rhs.starts_with("sdFluent");
            fluent.then(|| (name.to_string(), params, !rhs.contains('(')))
        })
        .collect()
}

#[test]
fn every_fluent_the_parser_emits_is_declared_alike_in_the_domain() {
    let declared = declarations();
    assert!(declared.len() > 10, "read only {declared:?}");
    for f in FLUENTS {
        let found = declared.iter().find(|(n, _, _)| n == f.name);
        let Some((_, params, boolean)) = found else {
            panic!("{} is not a fluent of serve_drink.bc", f.name);
        };
        assert_eq!(*params, f.params, "{}: parameters", f.name);
        assert_eq!(*boolean, f.boolean, "{}: Boolean or not", f.name);
    }
}

#[test]
fn the_sorts_the_parser_names_are_the_domains() {
    let sorts = section("sorts");
    for s in [
        domain::SORT_ROOM,
        domain::SORT_FURNITURE,
        domain::SORT_PERSON,
        domain::SORT_THING,
    ] {
        assert!(
            sorts.split(|c: char| !c.is_alphanumeric()).any(|w| w == s),
            "{s} is not a sort of serve_drink.bc"
        );
    }
}
