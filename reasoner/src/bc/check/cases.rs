//! Checked formulas brought into cases, each a conjunction of literals that becomes one
//! rule: in the `if` part of a law with a head as they stand, elsewhere read
//! classically in negation normal form, with a `[/\X | F]` made a statically
//! determined fluent of the checker's own (see `formulas`).

use super::formulas::{F, MAX_CASES, Place};
use super::*;

/// A formula without implications, equivalences and negations of formulas.
#[derive(Debug, Clone)]
enum N {
    Lit(Lit),
    True,
    False,
    And(Vec<N>),
    Or(Vec<N>),
    Exists(String, SortId, Box<N>),
    Forall(String, SortId, Box<N>, Span),
}

impl Checker {
    /// The cases of a formula at a place, each a conjunction of literals; `span` is
    /// the formula's, and `scope` holds the sorts of its variables.
    pub(super) fn cases(
        &mut self,
        f: &F,
        place: Place,
        span: Span,
        scope: &Scope,
    ) -> Result<Vec<Vec<Lit>>, BcError> {
        match place {
            Place::If => self.positive(f, span),
            Place::Settled => self.split(&nnf(f, false), span, scope),
        }
    }

    /// The cases of a formula in negation normal form; a `[/\X | F]` becomes a fluent
    /// of the checker's own.
    fn split(&mut self, n: &N, span: Span, scope: &Scope) -> Result<Vec<Vec<Lit>>, BcError> {
        Ok(match n {
            N::Lit(l) => vec![vec![l.clone()]],
            N::True => vec![vec![]],
            N::False => vec![],
            N::And(parts) => {
                let mut out = vec![vec![]];
                for p in parts {
                    let next = self.split(p, span, scope)?;
                    out = self.product(out, next, span)?;
                }
                out
            }
            N::Or(parts) => {
                let mut out = Vec::new();
                for p in parts {
                    out.extend(self.split(p, span, scope)?);
                    self.bounded(out.len(), span)?;
                }
                out
            }
            N::Exists(_, _, body) => self.split(body, span, scope)?,
            N::Forall(v, sort, body, at) => {
                // For every X, F: no X makes F false.
                let at = if *at == Span::default() { span } else { *at };
                let counter = nnf_negate(body);
                let aux = self.define(&counter, &[(v.clone(), *sort)], at, scope)?;
                vec![vec![aux_lit(aux, false)]]
            }
        })
    }

    /// The cases of a formula in the `if` part of a law with a head, where only
    /// conjunctions, disjunctions and `[\/X | F]` keep their meaning.
    fn positive(&self, f: &F, span: Span) -> Result<Vec<Vec<Lit>>, BcError> {
        Ok(match f {
            F::Lit(l) => vec![vec![l.clone()]],
            F::True => vec![vec![]],
            F::False => vec![],
            F::And(parts) => {
                let mut out = vec![vec![]];
                for p in parts {
                    let next = self.positive(p, span)?;
                    out = self.product(out, next, span)?;
                }
                out
            }
            F::Or(parts) => {
                let mut out = Vec::new();
                for p in parts {
                    out.extend(self.positive(p, span)?);
                    self.bounded(out.len(), span)?;
                }
                out
            }
            F::Exists(_, _, body) => self.positive(body, span)?,
            F::Valued(_, _, h, cmp) => vec![vec![Lit::Holds(h.clone()), cmp.clone()]],
            F::Not(_, s) | F::Implies(_, _, s) | F::Equiv(_, _, s) | F::Forall(_, _, _, s) => {
                return Err(self.err(*s, refusal(f)));
            }
        })
    }

    /// Refuses more than [`MAX_CASES`] cases, at the formula.
    fn bounded(&self, n: usize, span: Span) -> Result<(), BcError> {
        if n > MAX_CASES {
            return Err(self.err(
                span,
                format!(
                    "this formula splits into more than {MAX_CASES} cases; write it as several laws"
                ),
            ));
        }
        Ok(())
    }

    /// Every case of `a` joined with every case of `b`.
    ///
    /// The cases are taken, not borrowed, so that a case of `a` is extended in place by
    /// the last case of `b` (by the only one, for a conjunction of literals) and cloned
    /// only for the others: a conjunction of n literals costs n, not n² (a law of
    /// 100,000 conjuncts once took minutes to check).
    pub(super) fn product(
        &self,
        a: Vec<Vec<Lit>>,
        b: Vec<Vec<Lit>>,
        span: Span,
    ) -> Result<Vec<Vec<Lit>>, BcError> {
        self.bounded(a.len().saturating_mul(b.len()), span)?;
        let mut out = Vec::with_capacity(a.len() * b.len());
        for x in a {
            if let Some((last, others)) = b.split_last() {
                for y in others {
                    let mut c = x.clone();
                    c.extend(y.iter().cloned());
                    out.push(c);
                }
                let mut x = x;
                x.extend(last.iter().cloned());
                out.push(x);
            }
        }
        Ok(out)
    }

    /// The fluent of the checker's own that holds exactly where `f` does, read
    /// classically, for a query.
    pub(super) fn formula_fluent(
        &mut self,
        f: &F,
        span: Span,
        scope: &Scope,
    ) -> Result<Holds, BcError> {
        self.define(&nnf(f, false), &[], span, scope)
    }

    /// A statically determined fluent of the checker's own, true exactly where some
    /// values of the `bound` variables make `n` true: `default ~_f(X)` and one law
    /// `_f(X) if case` for each case of `n`. Its arguments are the other variables of
    /// `n`. Only fluents can define it, as in any static law.
    fn define(
        &mut self,
        n: &N,
        bound: &[(String, SortId)],
        span: Span,
        scope: &Scope,
    ) -> Result<Holds, BcError> {
        let mut inner = BTreeSet::new();
        free_vars(n, &mut inner);
        let free: Vec<String> = inner
            .into_iter()
            .filter(|v| !bound.iter().any(|(b, _)| b == v))
            .collect();
        let cases = self.split(n, span, scope)?;
        if let Some(Lit::Holds(h)) = cases.iter().flatten().find(|l| self.is_action(l)) {
            return Err(self.err(
                span,
                format!(
                    "{} is an action: under '[/\\X | F]', or in a query's formula of connectives, steward writes the formula as a statically determined fluent, and no action can define one; write the actions as literals of their own",
                    self.d.constants[h.constant].name
                ),
            ));
        }
        let name = format!("_f{}", self.d.constants.len());
        let id = self.d.constants.len();
        self.d.const_index.insert((name.clone(), free.len()), id);
        self.d.constants.push(Constant {
            name,
            args: free.iter().map(|v| scope.vars[v]).collect(),
            kind: ConstKind::SdFluent,
            value: self.d.boolean,
            span,
        });
        let head = Holds {
            constant: id,
            args: free.iter().map(|v| Term::var(v.clone())).collect(),
            value: Term::sym("true"),
            equal: true,
        };
        let law = |head: Holds, body: Vec<Lit>, choice: bool| Law {
            head: Some(head),
            body,
            ifcons: vec![],
            after: vec![],
            dynamic: false,
            choice,
            vars: scope.vars.clone(),
            guards: scope.guards.clone(),
            span,
        };
        self.finish(law(aux_holds(&head, false), vec![], true), &[])?;
        for case in cases {
            self.finish(law(head.clone(), case, false), &[])?;
        }
        Ok(head)
    }
}

/// The variables of a formula that no quantifier of its own binds.
fn free_vars(n: &N, out: &mut BTreeSet<String>) {
    let mut terms = |ts: &[&Term]| {
        let mut vs = Vec::new();
        ts.iter().for_each(|t| t.vars(&mut vs));
        out.extend(vs);
    };
    match n {
        N::Lit(Lit::Holds(h)) => {
            let mut ts: Vec<&Term> = h.args.iter().collect();
            ts.push(&h.value);
            terms(&ts);
        }
        N::Lit(Lit::Compare(_, a, b)) => terms(&[a, b]),
        N::True | N::False => {}
        N::And(ps) | N::Or(ps) => ps.iter().for_each(|p| free_vars(p, out)),
        N::Exists(v, _, b) | N::Forall(v, _, b, _) => {
            let mut inner = BTreeSet::new();
            free_vars(b, &mut inner);
            inner.remove(v);
            out.extend(inner);
        }
    }
}

fn aux_holds(h: &Holds, value: bool) -> Holds {
    Holds {
        value: Term::sym(if value { "true" } else { "false" }),
        ..h.clone()
    }
}

fn aux_lit(h: Holds, value: bool) -> Lit {
    Lit::Holds(aux_holds(&h, value))
}

/// `f` (negated when `neg`) in negation normal form, read classically.
fn nnf(f: &F, neg: bool) -> N {
    match (f, neg) {
        (F::Lit(l), false) => N::Lit(l.clone()),
        (F::Lit(l), true) => N::Lit(opposite(l.clone())),
        (F::True, false) | (F::False, true) => N::True,
        (F::True, true) | (F::False, false) => N::False,
        (F::And(ps), false) | (F::Or(ps), true) => N::And(ps.iter().map(|p| nnf(p, neg)).collect()),
        (F::Or(ps), false) | (F::And(ps), true) => N::Or(ps.iter().map(|p| nnf(p, neg)).collect()),
        (F::Not(a, _), _) => nnf(a, !neg),
        // A ->> B is -A ++ B; its negation A & -B.
        (F::Implies(a, b, _), false) => N::Or(vec![nnf(a, true), nnf(b, false)]),
        (F::Implies(a, b, _), true) => N::And(vec![nnf(a, false), nnf(b, true)]),
        (F::Equiv(a, b, _), false) => N::Or(vec![
            N::And(vec![nnf(a, false), nnf(b, false)]),
            N::And(vec![nnf(a, true), nnf(b, true)]),
        ]),
        (F::Equiv(a, b, _), true) => N::Or(vec![
            N::And(vec![nnf(a, false), nnf(b, true)]),
            N::And(vec![nnf(a, true), nnf(b, false)]),
        ]),
        (F::Exists(v, s, b), false) => N::Exists(v.clone(), *s, Box::new(nnf(b, false))),
        (F::Exists(v, s, b), true) => {
            N::Forall(v.clone(), *s, Box::new(nnf(b, true)), Span::default())
        }
        (F::Forall(v, s, b, sp), false) => N::Forall(v.clone(), *s, Box::new(nnf(b, false)), *sp),
        (F::Forall(v, s, b, _), true) => N::Exists(v.clone(), *s, Box::new(nnf(b, true))),
        (F::Valued(v, s, h, cmp), neg) => {
            let cmp = if neg {
                negate(cmp.clone())
            } else {
                cmp.clone()
            };
            let body = N::And(vec![N::Lit(Lit::Holds(h.clone())), N::Lit(cmp)]);
            N::Exists(v.clone(), *s, Box::new(body))
        }
    }
}

/// The opposite of a literal: for a Boolean, its other value (`p = false` for
/// `p = true`), which reads better than `p \= true` and means the same.
fn opposite(l: Lit) -> Lit {
    match l {
        Lit::Holds(h)
            if h.equal && matches!(&h.value, Term::Sym(v) if v == "true" || v == "false") =>
        {
            let flipped = if h.value == Term::sym("true") {
                "false"
            } else {
                "true"
            };
            Lit::Holds(Holds {
                value: Term::sym(flipped),
                ..h
            })
        }
        other => negate(other),
    }
}

/// The negation of a formula in negation normal form, in negation normal form.
fn nnf_negate(n: &N) -> N {
    match n {
        N::Lit(l) => N::Lit(opposite(l.clone())),
        N::True => N::False,
        N::False => N::True,
        N::And(ps) => N::Or(ps.iter().map(nnf_negate).collect()),
        N::Or(ps) => N::And(ps.iter().map(nnf_negate).collect()),
        N::Exists(v, s, b) => N::Forall(v.clone(), *s, Box::new(nnf_negate(b)), Span::default()),
        N::Forall(v, s, b, _) => N::Exists(v.clone(), *s, Box::new(nnf_negate(b))),
    }
}

/// Why a connective cannot stand in the `if` part of a law with a head.
fn refusal(f: &F) -> &'static str {
    match f {
        F::Implies(..) => {
            "'->>' cannot be translated soundly in the 'if' part of a law with a head: there the formula supports the head, and under BC's stable-model reading an implication has no rule body that means the same; write it after 'ifcons' or 'after', in a constraint or a query, or write the law once for each case"
        }
        F::Equiv(..) => {
            "'<->' cannot be translated soundly in the 'if' part of a law with a head: there the formula supports the head, and an equivalence (two implications) has no rule body that means the same; write it after 'ifcons' or 'after', in a constraint or a query, or write the law once for each case"
        }
        F::Forall(..) => {
            "'[/\\X | F]' cannot be translated soundly in the 'if' part of a law with a head: there the formula supports the head, and 'for every X' is written through a negation, which supports nothing; write it after 'ifcons' or 'after', in a constraint or a query, or name the cases"
        }
        _ => {
            "the negation of a formula cannot be translated soundly in the 'if' part of a law with a head: there the formula supports the head, and a negation supports nothing; negate the literals themselves ('~c', 'c \\= v'), or write it after 'ifcons' or 'after'"
        }
    }
}
