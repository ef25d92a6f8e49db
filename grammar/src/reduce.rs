//! Beta reduction of lambda terms: capture-avoiding substitution and normal-order
//! reduction to beta normal form, with a step budget so that no term (even an ill-typed
//! one from a broken lexicon entry, such as `(\x. x(x))(\x. x(x))`) can hang the parser.

use crate::term::{Name, Term};
use std::collections::BTreeSet;
use std::sync::Arc;

/// How many beta steps [`Term::normalize`] takes before it gives up. A parse of a
/// sentence takes a few per combination.
pub const DEFAULT_FUEL: usize = 10_000;

/// A term that grows past this many nodes stops being reduced: no sentence meaning
/// comes near it, only a runaway reduction does.
pub const MAX_SIZE: usize = 50_000;

/// The outcome of a bounded reduction.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Reduced {
    pub term: Term,
    /// False when the budget ran out before the normal form was reached.
    pub complete: bool,
}

impl Term {
    /// `self[x := value]`, renaming bound variables of `self` that would capture a free
    /// variable of `value`.
    pub fn substitute(&self, x: &str, value: &Term) -> Term {
        let free = value.free_vars();
        self.subst(x, value, &free)
    }

    fn subst(&self, x: &str, value: &Term, value_free: &BTreeSet<Name>) -> Term {
        match self {
            Term::Var(v) if &**v == x => value.clone(),
            Term::Var(_) | Term::Const(_) => self.clone(),
            Term::App(f, a) => Term::App(
                Arc::new(f.subst(x, value, value_free)),
                Arc::new(a.subst(x, value, value_free)),
            ),
            Term::Lam(y, _) if &**y == x => self.clone(),
            Term::Lam(y, body) => {
                if !body.free_vars().contains(x) {
                    // Nothing to replace below: keep the term as it is.
                    return self.clone();
                }
                if value_free.contains(y) {
                    let mut avoid = body.names();
                    avoid.extend(value_free.iter().cloned());
                    avoid.insert(x.into());
                    let fresh = fresh_name(y, &avoid);
                    let renamed = body.subst(y, &Term::Var(fresh.clone()), &BTreeSet::new());
                    Term::Lam(fresh, Arc::new(renamed.subst(x, value, value_free)))
                } else {
                    Term::Lam(y.clone(), Arc::new(body.subst(x, value, value_free)))
                }
            }
        }
    }

    /// The beta normal form, or the term as far as [`DEFAULT_FUEL`] steps took it.
    pub fn normalize(&self) -> Reduced {
        self.normalize_with(DEFAULT_FUEL)
    }

    /// The beta normal form within `fuel` beta steps.
    pub fn normalize_with(&self, fuel: usize) -> Reduced {
        let mut fuel = fuel;
        let term = nf(self, &mut fuel);
        Reduced {
            complete: !term.has_redex(),
            term,
        }
    }

    /// Whether some subterm is a beta redex `(\x. b)(a)`.
    pub fn has_redex(&self) -> bool {
        match self {
            Term::Var(_) | Term::Const(_) => false,
            Term::App(f, a) => matches!(**f, Term::Lam(..)) || f.has_redex() || a.has_redex(),
            Term::Lam(_, body) => body.has_redex(),
        }
    }
}

/// A variant of `base` (`x1`, `x2`, ...) not in `avoid`.
pub fn fresh_name(base: &str, avoid: &BTreeSet<Name>) -> Name {
    let stem = base.trim_end_matches(|c: char| c.is_ascii_digit());
    let stem = if stem.is_empty() { "v" } else { stem };
    (1..)
        .map(|i| -> Name { format!("{stem}{i}").into() })
        .find(|n| !avoid.contains(n))
        .unwrap_or_else(|| "v".into())
}

/// Normal order: reduce the term to weak head normal form, then normalise the
/// arguments of its head (or the body of the abstraction it became). Arguments are
/// substituted unreduced. Each beta step costs one unit of fuel; with no fuel left the
/// term is returned as it stands. The recursion follows the depth of the term, not the
/// number of steps.
fn nf(t: &Term, fuel: &mut usize) -> Term {
    match whnf(t, fuel) {
        Term::Lam(x, body) => Term::Lam(x, Arc::new(nf(&body, fuel))),
        whnf @ Term::App(..) => {
            let (head, args) = whnf.spine();
            let head = match head {
                // Out of fuel with a redex left: keep it as it is.
                Term::Lam(..) => head.clone(),
                _ => nf(head, fuel),
            };
            let args: Vec<Term> = args.into_iter().map(|a| nf(a, fuel)).collect();
            Term::apply_all(head, args)
        }
        other => other,
    }
}

/// Weak head normal form: contract the head redex while there is one, iteratively.
fn whnf(t: &Term, fuel: &mut usize) -> Term {
    let mut head = t.clone();
    // The pending arguments, the next one last.
    let mut args: Vec<Arc<Term>> = Vec::new();
    loop {
        match head {
            Term::App(f, a) => {
                args.push(a);
                head = (*f).clone();
            }
            Term::Lam(ref x, ref body) if !args.is_empty() && *fuel > 0 => {
                if body.size() > MAX_SIZE {
                    *fuel = 0;
                    continue;
                }
                *fuel -= 1;
                let a = args.pop().unwrap_or_else(|| Arc::new(Term::Var(x.clone())));
                head = body.substitute(x, &a);
            }
            _ => break,
        }
    }
    while let Some(a) = args.pop() {
        head = Term::App(Arc::new(head), a);
    }
    head
}
