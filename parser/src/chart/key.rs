//! The key under which the chart merges analyses of a span: a meaning up to the
//! renaming of bound variables, with chains of conjunctions flattened.

use crate::lf;
use steward_grammar::Term;

/// The key under which analyses of a span merge: the meaning up to renaming of bound
/// variables, with chains of `and` and `then` flattened. "A and b and c" bracketed
/// either way is then one analysis, not a Catalan number of them (the reading of a
/// chain flattens it too, and both conjunctions mean "in this order").
pub fn merge_key(t: &Term) -> String {
    // Written in one walk, with no flattened copy of the term: the chart keys every
    // analysis it makes.
    let mut out = String::with_capacity(64);
    write_key(t, &mut Vec::new(), &mut out);
    out
}

/// `and(l, r)` or `then(l, r)`: the two conjuncts.
fn conjoined(t: &Term) -> Option<(&Term, &Term)> {
    match t {
        Term::App(f, r) => match &**f {
            Term::App(c, l) => match &**c {
                Term::Const(name) if &**name == lf::AND || &**name == lf::THEN => Some((l, r)),
                _ => None,
            },
            _ => None,
        },
        _ => None,
    }
}

/// The key of a term: bound variables by their depth (`#0`), free ones by name (`?x`),
/// a chain of conjunctions as the list of its conjuncts (`&[a|b|c]`).
fn write_key(t: &Term, bound: &mut Vec<steward_grammar::Name>, out: &mut String) {
    fn conjuncts<'t>(t: &'t Term, all: &mut Vec<&'t Term>) {
        match conjoined(t) {
            Some((l, r)) => {
                conjuncts(l, all);
                conjuncts(r, all);
            }
            None => all.push(t),
        }
    }
    if conjoined(t).is_some() {
        let mut all = Vec::new();
        conjuncts(t, &mut all);
        out.push_str("&[");
        for (k, c) in all.into_iter().enumerate() {
            if k > 0 {
                out.push('|');
            }
            write_key(c, bound, out);
        }
        out.push(']');
        return;
    }
    match t {
        Term::Var(v) => match bound.iter().rposition(|b| b == v) {
            Some(i) => {
                out.push('#');
                out.push_str(&i.to_string());
            }
            None => {
                out.push('?');
                out.push_str(v);
            }
        },
        Term::Const(c) => out.push_str(c),
        Term::App(f, a) => {
            out.push('(');
            write_key(f, bound, out);
            out.push(' ');
            write_key(a, bound, out);
            out.push(')');
        }
        Term::Lam(x, body) => {
            out.push('\\');
            bound.push(x.clone());
            write_key(body, bound, out);
            bound.pop();
        }
    }
}
