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
        self.subst(x, value, &free).unwrap_or_else(|| self.clone())
    }

    /// Whether `x` occurs free in the term: a walk that allocates nothing, since
    /// substitution asks it of every abstraction it meets.
    pub fn occurs_free(&self, x: &str) -> bool {
        match self {
            Term::Var(v) => &**v == x,
            Term::Const(_) => false,
            Term::App(f, a) => f.occurs_free(x) || a.occurs_free(x),
            Term::Lam(y, body) => &**y != x && body.occurs_free(x),
        }
    }

    /// The substitution, or `None` where it changes nothing: the parts it does not
    /// touch are shared, not copied, since a parse substitutes into every meaning it
    /// builds.
    fn subst(&self, x: &str, value: &Term, value_free: &BTreeSet<Name>) -> Option<Term> {
        match self {
            Term::Var(v) if &**v == x => Some(value.clone()),
            Term::Var(_) | Term::Const(_) => None,
            Term::App(f, a) => {
                let (f2, a2) = (f.subst(x, value, value_free), a.subst(x, value, value_free));
                if f2.is_none() && a2.is_none() {
                    return None;
                }
                Some(Term::App(
                    f2.map_or_else(|| f.clone(), Arc::new),
                    a2.map_or_else(|| a.clone(), Arc::new),
                ))
            }
            Term::Lam(y, _) if &**y == x => None,
            Term::Lam(y, body) => {
                if !body.occurs_free(x) {
                    // Nothing to replace below: keep the term as it is.
                    return None;
                }
                if value_free.contains(y) {
                    let mut avoid = body.names();
                    avoid.extend(value_free.iter().cloned());
                    avoid.insert(x.into());
                    let fresh = fresh_name(y, &avoid);
                    let renamed = body
                        .subst(y, &Term::Var(fresh.clone()), &BTreeSet::new())
                        .unwrap_or_else(|| (**body).clone());
                    let done = renamed.subst(x, value, value_free).unwrap_or(renamed);
                    Some(Term::Lam(fresh, Arc::new(done)))
                } else {
                    let done = body.subst(x, value, value_free)?;
                    Some(Term::Lam(y.clone(), Arc::new(done)))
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

/// A variant of `base` (`z1`, `z2`, ...) that none of the terms mentions: the same
/// name [`fresh_name`] picks from all their names, found without collecting them.
pub fn fresh_apart(base: &str, terms: &[&Term]) -> Name {
    let stem = base.trim_end_matches(|c: char| c.is_ascii_digit());
    let stem = if stem.is_empty() { "v" } else { stem };
    (1..)
        .map(|i| -> Name { format!("{stem}{i}").into() })
        .find(|n| !terms.iter().any(|t| t.mentions(n)))
        .unwrap_or_else(|| "v".into())
}

/// Normal order: reduce the term to weak head normal form, then normalise the
/// arguments of its head (or the body of the abstraction it became). Arguments are
/// substituted unreduced. Each beta step costs one unit of fuel; with no fuel left the
/// term is returned as it stands. The recursion follows the depth of the term, not the
/// number of steps.
fn nf(t: &Term, fuel: &mut usize) -> Term {
    nf_changed(t, fuel).unwrap_or_else(|| t.clone())
}

/// The normal form, or `None` when the term is normal already: normal parts are
/// shared, not rebuilt, since every combination of the chart normalises a meaning
/// made mostly of normal ones.
fn nf_changed(t: &Term, fuel: &mut usize) -> Option<Term> {
    match t {
        Term::Var(_) | Term::Const(_) => None,
        Term::Lam(x, body) => {
            let body = nf_changed(body, fuel)?;
            Some(Term::Lam(x.clone(), Arc::new(body)))
        }
        Term::App(f, a) => {
            if head_is_abstraction(t) {
                // A redex at the head: contract it, then normalise what it became.
                let reduced = whnf(t, fuel);
                if head_is_abstraction(&reduced) {
                    // Out of fuel with a redex left: keep it as it is.
                    return Some(reduced);
                }
                return Some(nf(&reduced, fuel));
            }
            // The head is a variable or a constant: the term is normal when its parts
            // are, and `f` has the same head.
            let (f2, a2) = (nf_changed(f, fuel), nf_changed(a, fuel));
            if f2.is_none() && a2.is_none() {
                return None;
            }
            Some(Term::App(
                f2.map_or_else(|| f.clone(), Arc::new),
                a2.map_or_else(|| a.clone(), Arc::new),
            ))
        }
    }
}

/// Whether the head of an application's spine is an abstraction: `(\x. b)(a)(c)`.
fn head_is_abstraction(t: &Term) -> bool {
    let mut head = t;
    while let Term::App(f, _) = head {
        head = f;
    }
    matches!(head, Term::Lam(..)) && matches!(t, Term::App(..))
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
