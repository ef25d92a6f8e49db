//! A state of the world as the robot knows it: the value of some fluents, and values
//! some fluents are known not to have. What it does not say is open, so a planner
//! chooses it in some possible world.

use crate::asp::{ArithOp, CompareOp, Term};
use crate::bc::model::{Conditions, Description, Lit};
use crate::goal::Fact;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// A partial assignment of ground fluents (`believeobjloc(pepsi1,diningtable1)`) to
/// values (`true`).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct State {
    values: BTreeMap<Term, Term>,
    excluded: BTreeSet<(Term, Term)>,
}

impl State {
    pub fn new() -> State {
        State::default()
    }

    /// The state of these values and exclusions, taken as they are: the parts of a
    /// state, which agree with each other (no value is also excluded).
    pub(crate) fn from_parts(
        values: impl Iterator<Item = (Term, Term)>,
        excluded: impl Iterator<Item = (Term, Term)>,
    ) -> State {
        State {
            values: values.collect(),
            excluded: excluded.collect(),
        }
    }

    /// The fluent has this value (and no exclusion of it stands any more).
    pub fn set(&mut self, fluent: Term, value: Term) {
        self.excluded.retain(|(c, _)| c != &fluent);
        self.values.insert(fluent, value);
    }

    /// The fluent is known not to have this value.
    pub fn exclude(&mut self, fluent: Term, value: Term) {
        if self.values.get(&fluent) == Some(&value) {
            self.values.remove(&fluent);
        }
        self.excluded.insert((fluent, value));
    }

    /// The fluent is no longer known not to have this value.
    pub fn include(&mut self, fluent: &Term, value: &Term) {
        self.excluded.remove(&(fluent.clone(), value.clone()));
    }

    /// Forgets all that is known of a fluent: it is open again.
    pub fn forget(&mut self, fluent: &Term) {
        self.values.remove(fluent);
        self.excluded.retain(|(c, _)| c != fluent);
    }

    pub fn get(&self, fluent: &Term) -> Option<&Term> {
        self.values.get(fluent)
    }

    /// Whether a Boolean fluent is known true.
    pub fn is_true(&self, fluent: &Term) -> bool {
        self.values.get(fluent) == Some(&Term::sym("true"))
    }

    pub fn values(&self) -> impl Iterator<Item = (&Term, &Term)> {
        self.values.iter()
    }

    pub fn exclusions(&self) -> impl Iterator<Item = &(Term, Term)> {
        self.excluded.iter()
    }

    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty() && self.excluded.is_empty()
    }

    /// Applies a fact: a positive fact sets the value; a negated one sets a Boolean
    /// fluent false, or excludes the value of another.
    pub fn apply(&mut self, d: &Description, fact: &Fact) {
        let c = &d.constants[fact.constant];
        let fluent = Term::app(c.name.clone(), fact.args.clone());
        if fact.holds {
            self.set(fluent, fact.value.clone());
        } else if c.is_boolean(d) {
            let flipped = if fact.value == Term::sym("true") {
                "false"
            } else {
                "true"
            };
            self.set(fluent, Term::sym(flipped));
        } else {
            self.exclude(fluent, fact.value.clone());
        }
    }

    /// Adds every ground instance of the literals of `conds` (for all values of their
    /// variables, where their comparisons hold). Each literal is expanded over its own
    /// variables only: a universal conjunction is the conjunction of universals, and the
    /// product over all of a formula's variables can be huge.
    pub fn extend_with(&mut self, d: &Description, conds: &Conditions) {
        for l in &conds.lits {
            let Lit::Holds(h) = l else { continue };
            let mut vars = Vec::new();
            h.args.iter().for_each(|a| a.vars(&mut vars));
            h.value.vars(&mut vars);
            let compares: Vec<&Lit> = conds
                .lits
                .iter()
                .filter(|c| {
                    let Lit::Compare(_, a, b) = c else {
                        return false;
                    };
                    let mut cv = Vec::new();
                    a.vars(&mut cv);
                    b.vars(&mut cv);
                    cv.iter().all(|v| vars.contains(v))
                })
                .collect();
            let c = &d.constants[h.constant];
            for binding in bindings(d, conds, &vars) {
                let subst = |v: &str| binding.get(v).cloned();
                let holds = compares.iter().all(|l| match l {
                    Lit::Compare(op, a, b) => compare(
                        *op,
                        &eval(&a.substitute(&subst)),
                        &eval(&b.substitute(&subst)),
                    ),
                    Lit::Holds(_) => true,
                });
                // A guard on a term (`block(blk(I))`) holds of some bindings only.
                let guarded = conds.guards.iter().all(|(g, sort)| {
                    let mut gv = Vec::new();
                    g.vars(&mut gv);
                    matches!(g, Term::Var(_))
                        || !gv.iter().all(|v| vars.contains(v))
                        || d.has_object(*sort, &eval(&g.substitute(&subst)))
                });
                if !holds || !guarded {
                    continue;
                }
                let args: Vec<Term> = h.args.iter().map(|a| eval(&a.substitute(&subst))).collect();
                let fluent = Term::app(c.name.clone(), args);
                let value = eval(&h.value.substitute(&subst));
                if h.equal {
                    self.set(fluent, value);
                } else {
                    self.exclude(fluent, value);
                }
            }
        }
    }

    /// The domain's `:- initial` state.
    pub fn initial(d: &Description) -> State {
        let mut s = State::new();
        for c in &d.initial {
            s.extend_with(d, c);
        }
        s
    }

    /// The values of this state that `defaults` has not (or has otherwise), in order:
    /// one walk over both.
    pub fn values_beyond<'a>(
        &'a self,
        defaults: &'a State,
    ) -> impl Iterator<Item = (&'a Term, &'a Term)> + 'a {
        let mut default = defaults.values.iter().peekable();
        self.values.iter().filter(move |(c, v)| {
            while default.next_if(|(dc, _)| dc < c).is_some() {}
            default.peek().filter(|(dc, _)| dc == c).map(|(_, dv)| *dv) != Some(*v)
        })
    }

    /// Takes from `defaults` the value of every fluent this state has none of (the
    /// fluents of objects new to a domain), in one walk over both.
    pub fn fill_from(&mut self, defaults: &State) {
        let mut own = self.values.keys().peekable();
        let missing: Vec<(Term, Term)> = defaults
            .values
            .iter()
            .filter(|(c, _)| {
                while own.next_if(|o| *o < *c).is_some() {}
                own.peek() != Some(c)
            })
            .map(|(c, v)| (c.clone(), v.clone()))
            .collect();
        for (c, v) in missing {
            self.set(c, v);
        }
    }

    /// The exclusions of this state that `defaults` has not.
    pub fn exclusions_beyond<'a>(
        &'a self,
        defaults: &'a State,
    ) -> impl Iterator<Item = &'a (Term, Term)> + 'a {
        self.excluded
            .iter()
            .filter(|e| !defaults.excluded.contains(*e))
    }

    /// The domain's `:- initial` state, shared: made once for a domain and kept (for a
    /// few domains at a time), since a GPSR arena's has about 95,000 values and takes
    /// a third of a second to make. A domain is known again by what the initial state
    /// depends on: its sorts with their objects, its variables, its constants' names
    /// and the `:- initial` literals.
    pub fn initial_shared(d: &Description) -> std::sync::Arc<State> {
        use std::hash::{Hash, Hasher};
        use std::sync::{Arc, Mutex, PoisonError};
        static KEPT: Mutex<Vec<(u64, Arc<State>)>> = Mutex::new(Vec::new());
        const KEEP: usize = 4;
        let mut h = std::collections::hash_map::DefaultHasher::new();
        format!("{:?}", d.sorts).hash(&mut h);
        format!("{:?}", d.variables).hash(&mut h);
        format!("{:?}", d.initial).hash(&mut h);
        for c in &d.constants {
            c.name.hash(&mut h);
        }
        let key = h.finish();
        let mut kept = KEPT.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(pos) = kept.iter().position(|(k, _)| *k == key) {
            let hit = kept.remove(pos);
            let state = hit.1.clone();
            kept.push(hit);
            return state;
        }
        drop(kept);
        let state = Arc::new(State::initial(d));
        let mut kept = KEPT.lock().unwrap_or_else(PoisonError::into_inner);
        if kept.len() >= KEEP {
            kept.remove(0);
        }
        kept.push((key, state.clone()));
        state
    }

    /// What of this state `known` does not say already: the values it lacks or has
    /// otherwise, and the exclusions it lacks.
    pub fn news(&self, known: &State) -> State {
        State {
            values: self
                .values
                .iter()
                .filter(|(c, v)| known.values.get(*c) != Some(*v))
                .map(|(c, v)| (c.clone(), v.clone()))
                .collect(),
            excluded: self
                .excluded
                .iter()
                .filter(|(c, v)| !known.excluded.contains(&(c.clone(), v.clone())))
                .filter(|(c, v)| known.values.get(c).is_none_or(|k| k == v))
                .cloned()
                .collect(),
        }
    }

    /// Whether every fluent this state assigns has the same value in `other`.
    pub fn agrees_with(&self, other: &State) -> bool {
        self.values
            .iter()
            .all(|(c, v)| other.values.get(c) == Some(v))
    }

    /// The fluents whose values differ between this (expected) state and what was
    /// observed, for those the observation assigns: (fluent, expected, observed).
    pub fn differences(&self, observed: &State) -> Vec<(Term, Option<Term>, Term)> {
        observed
            .values
            .iter()
            .filter(|(c, v)| self.values.get(*c) != Some(*v))
            .map(|(c, v)| (c.clone(), self.values.get(c).cloned(), v.clone()))
            .collect()
    }
}

/// Every assignment of objects to `vars`, of their sorts in `conds`, respecting guards.
fn bindings(d: &Description, conds: &Conditions, vars: &[String]) -> Vec<BTreeMap<String, Term>> {
    let mut out = vec![BTreeMap::new()];
    for (v, sort) in conds.vars.iter().filter(|(v, _)| vars.contains(v)) {
        let objs: Vec<Term> = d
            .objects(*sort)
            .into_iter()
            .filter(|o| {
                conds
                    .guards
                    .iter()
                    .filter(|(g, _)| matches!(g, Term::Var(x) if x == v))
                    .all(|(_, s)| d.has_object(*s, o))
            })
            .collect();
        out = out
            .into_iter()
            .flat_map(|b| {
                objs.iter().map(move |o| {
                    let mut b = b.clone();
                    b.insert(v.clone(), o.clone());
                    b
                })
            })
            .collect();
    }
    out
}

/// Evaluates integer arithmetic in a ground term.
pub fn eval(t: &Term) -> Term {
    match t {
        Term::Bin(op, a, b) => match (eval(a), eval(b)) {
            (Term::Int(x), Term::Int(y)) => {
                let r = match op {
                    ArithOp::Add => x.checked_add(y),
                    ArithOp::Sub => x.checked_sub(y),
                    ArithOp::Mul => x.checked_mul(y),
                    ArithOp::Div => x.checked_div(y),
                    ArithOp::Mod => x.checked_rem(y),
                };
                r.map_or_else(|| t.clone(), Term::Int)
            }
            _ => t.clone(),
        },
        Term::Neg(a) => match eval(a) {
            Term::Int(x) => x.checked_neg().map_or_else(|| t.clone(), Term::Int),
            _ => t.clone(),
        },
        Term::Abs(a) => match eval(a) {
            Term::Int(x) => x.checked_abs().map_or_else(|| t.clone(), Term::Int),
            _ => t.clone(),
        },
        Term::Fn(n, args) => Term::Fn(n.clone(), args.iter().map(eval).collect()),
        _ => t.clone(),
    }
}

fn compare(op: CompareOp, a: &Term, b: &Term) -> bool {
    match op {
        CompareOp::Eq => a == b,
        CompareOp::Ne => a != b,
        CompareOp::Lt => a < b,
        CompareOp::Le => a <= b,
        CompareOp::Gt => a > b,
        CompareOp::Ge => a >= b,
    }
}

/// A fluent and its value as people read them: `gripperempty`, `-lifted`,
/// `roboloc=kitchen1`.
pub fn show(fluent: &Term, value: &Term) -> String {
    match value {
        Term::Sym(s) if s == "true" => fluent.to_string(),
        Term::Sym(s) if s == "false" => format!("-{fluent}"),
        v => format!("{fluent}={v}"),
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for (c, v) in &self.values {
            if !first {
                f.write_str(" ")?;
            }
            first = false;
            f.write_str(&show(c, v))?;
        }
        for (c, v) in &self.excluded {
            if !first {
                f.write_str(" ")?;
            }
            first = false;
            write!(f, "{c}!={v}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::State;
    use crate::asp::Term;

    fn f(name: &str) -> Term {
        Term::app("held", vec![Term::sym(name)])
    }

    #[test]
    fn filling_from_defaults_takes_only_what_the_state_lacks() {
        let (t, no) = (Term::sym("true"), Term::sym("false"));
        let mut defaults = State::new();
        for name in ["a", "b", "c", "d"] {
            defaults.set(f(name), no.clone());
        }
        let mut s = State::new();
        s.set(f("b"), t.clone());
        s.set(f("e"), t.clone());
        s.exclude(Term::sym("where"), Term::sym("kitchen"));
        s.fill_from(&defaults);
        let got: Vec<(String, String)> = s
            .values()
            .map(|(c, v)| (c.to_string(), v.to_string()))
            .collect();
        let want: Vec<(String, String)> = [
            ("a", "false"),
            ("b", "true"),
            ("c", "false"),
            ("d", "false"),
            ("e", "true"),
        ]
        .iter()
        .map(|(n, v)| (format!("held({n})"), v.to_string()))
        .collect();
        assert_eq!(got, want);
        assert_eq!(s.exclusions().count(), 1, "what was excluded stays so");
    }
}
