//! Two goals mean the same when their goal rules have the same literals up to a
//! renaming of variables, in any order: the checker's expected goal against the
//! parser's.

use crate::goal::Goal;
use std::collections::BTreeMap;
use steward_asp::{BodyLit, Term};

/// A literal as a term, so that one matcher serves atoms, negations and comparisons.
fn literal(l: &BodyLit) -> Term {
    match l {
        BodyLit::Pos(a) => Term::Fn(a.pred.clone(), a.args.clone()),
        BodyLit::Not(a) => Term::Fn("not".into(), vec![Term::Fn(a.pred.clone(), a.args.clone())]),
        BodyLit::Cmp(op, x, y) => Term::Fn(op.asp().into(), vec![x.clone(), y.clone()]),
        other => Term::Sym(other.to_string()),
    }
}

fn body(g: &Goal) -> Vec<Term> {
    g.rules()
        .first()
        .map(|r| r.body.iter().map(literal).collect())
        .unwrap_or_default()
}

/// A renaming of the expected goal's variables to the parser's, one to one.
#[derive(Clone, Default)]
struct Renaming {
    to: BTreeMap<String, String>,
    from: BTreeMap<String, String>,
}

impl Renaming {
    /// Extends the renaming so that `e` is `a`, if it can be.
    fn unify(&mut self, e: &Term, a: &Term) -> bool {
        match (e, a) {
            (Term::Var(x), Term::Var(y)) => match (self.to.get(x), self.from.get(y)) {
                (Some(y2), _) => y2 == y,
                (None, Some(_)) => false,
                (None, None) => {
                    self.to.insert(x.clone(), y.clone());
                    self.from.insert(y.clone(), x.clone());
                    true
                }
            },
            (Term::Fn(f, xs), Term::Fn(g, ys)) => {
                f == g && xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| self.unify(x, y))
            }
            _ => e == a,
        }
    }
}

/// Matches the expected literals from `k` on against the unused actual ones.
fn matches(expected: &[Term], actual: &[Term], used: &mut [bool], k: usize, r: &Renaming) -> bool {
    let Some(e) = expected.get(k) else {
        return true;
    };
    for (j, a) in actual.iter().enumerate() {
        if used[j] {
            continue;
        }
        let mut r2 = r.clone();
        if r2.unify(e, a) {
            used[j] = true;
            if matches(expected, actual, used, k + 1, &r2) {
                return true;
            }
            used[j] = false;
        }
    }
    false
}

/// `Ok` when the goals mean the same; else what the parser's lacks and has too many.
pub(crate) fn same(expected: &Goal, actual: &Goal) -> Result<(), String> {
    let e = body(expected);
    let a = body(actual);
    let mut used = vec![false; a.len()];
    if e.len() == a.len() && matches(&e, &a, &mut used, 0, &Renaming::default()) {
        return Ok(());
    }
    Err(format!(
        "expected goal(1) :- {}.",
        e.iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    ))
}
