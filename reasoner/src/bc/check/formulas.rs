//! Formulas of Cplus2ASP's connectives (`++`, `->>`, `<->`, `-`, `not`, `[\/X | F]`,
//! `[/\X | F]`, and a constant compared by `<`), checked and brought into what the
//! translation writes: cases, each a conjunction of literals that becomes a rule.
//!
//! Where a formula may hold what depends on where it stands. Under BC's stable-model
//! reading, the `if` part of a law with a head supports the head: a disjunction there
//! is the same as one law a disjunct, and `[\/X | F]` is a variable of the rule's body,
//! but an implication, a negation of a formula or `[/\X | F]` has no rule body that
//! means the same, and is refused there with the reason. Everywhere else (constraints,
//! `ifcons`, `after`, `where`, queries) nothing a formula says can support an atom:
//! there it is read classically, negations are pushed to the literals, and the result
//! is split into cases. A `[/\X | F]` left there is a statically determined fluent of
//! the checker's own (`_f1`), true exactly where some X makes F false; a query's
//! formula of connectives is one such fluent too, so that a query stays a conjunction
//! of literals each holding for all values of its variables.

use super::*;
use crate::bc::ast::Quantifier;

/// The most cases one formula, or one law, may split into.
pub const MAX_CASES: usize = 256;

/// A checked formula.
#[derive(Debug, Clone)]
pub(super) enum F {
    Lit(Lit),
    True,
    False,
    And(Vec<F>),
    Or(Vec<F>),
    Not(Box<F>, Span),
    Implies(Box<F>, Box<F>, Span),
    Equiv(Box<F>, Box<F>, Span),
    Exists(String, SortId, Box<F>),
    Forall(String, SortId, Box<F>, Span),
    /// `c < 3`: c has a value V, and V < 3. A constant has exactly one value, so its
    /// negation is that the value is not less: no quantifier is needed either way.
    Valued(String, SortId, Holds, Lit),
}

/// Where a formula stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Place {
    /// The `if` part of a law with a head.
    If,
    /// Any place where nothing can be supported: read classically.
    Settled,
}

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
    /// The checked formula of `f`.
    pub(super) fn tree(&self, f: &ast::Formula, scope: &mut Scope) -> Result<F, BcError> {
        let mut parts = f
            .literals
            .iter()
            .map(|l| self.tree_of(l, scope))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(if parts.len() == 1 {
            parts.remove(0)
        } else {
            F::And(parts)
        })
    }

    pub(super) fn tree_of(&self, l: &Literal, scope: &mut Scope) -> Result<F, BcError> {
        Ok(match l {
            Literal::Or(parts, _) => F::Or(
                parts
                    .iter()
                    .map(|p| self.tree(p, scope))
                    .collect::<Result<_, _>>()?,
            ),
            Literal::Implies(a, b, s) => F::Implies(
                Box::new(self.tree(a, scope)?),
                Box::new(self.tree(b, scope)?),
                *s,
            ),
            Literal::Equiv(a, b, s) => F::Equiv(
                Box::new(self.tree(a, scope)?),
                Box::new(self.tree(b, scope)?),
                *s,
            ),
            Literal::Not(a, s) => F::Not(Box::new(self.tree(a, scope)?), *s),
            Literal::Quantified {
                quantifiers,
                body,
                span,
            } => self.quantified(quantifiers, body, *span, scope)?,
            Literal::Compare { op, lhs, rhs, span }
                if !matches!(op, CompareOp::Eq | CompareOp::Ne)
                    && (self.constant_of(lhs).is_some() || self.constant_of(rhs).is_some()) =>
            {
                self.compared_constant(*op, lhs, rhs, *span, scope)?
            }
            Literal::False(_) => F::False,
            simple => self.literal(simple, scope)?.map_or(F::True, F::Lit),
        })
    }

    /// `[\/X /\Y | F]`, each variable renamed apart from the law's own.
    fn quantified(
        &self,
        quantifiers: &[(Quantifier, ast::Name)],
        body: &ast::Formula,
        span: Span,
        scope: &mut Scope,
    ) -> Result<F, BcError> {
        let mut bound = Vec::new();
        for (q, name) in quantifiers {
            let Some(&(sort, _)) = self.d.variables.get(&name.text) else {
                return Err(self.err(
                    name.span,
                    format!(
                        "variable {} has no sort; declare it under ':- variables'",
                        name.text
                    ),
                ));
            };
            let fresh = self.fresh(&name.text);
            scope.locals.insert(fresh.clone(), sort);
            scope.renames.push((name.text.clone(), fresh.clone()));
            bound.push((*q, fresh, sort));
        }
        let body = self.tree(body, scope);
        scope.renames.truncate(scope.renames.len() - bound.len());
        let mut f = body?;
        for (q, v, sort) in bound.into_iter().rev() {
            f = match q {
                Quantifier::Exists => F::Exists(v, sort, Box::new(f)),
                Quantifier::Forall => F::Forall(v, sort, Box::new(f), span),
            };
        }
        Ok(f)
    }

    /// `c < 3`, as Cplus2ASP reads a constant compared: some value V of c is less.
    fn compared_constant(
        &self,
        op: CompareOp,
        lhs: &ast::Term,
        rhs: &ast::Term,
        span: Span,
        scope: &mut Scope,
    ) -> Result<F, BcError> {
        let (c_term, other, c_left) = match self.constant_of(lhs) {
            Some(_) => (lhs, rhs, true),
            None => (rhs, lhs, false),
        };
        let Some(c) = self.constant_of(c_term) else {
            unreachable!("the caller found a constant")
        };
        if self.constant_of(other).is_some() {
            return Err(self.err(
                span,
                "two constants cannot be compared; bind one to a variable first: c = V & d < V",
            ));
        }
        let sort = self.d.constants[c].value;
        let v = self.fresh("V");
        scope.locals.insert(v.clone(), sort);
        let var = ast::Term {
            kind: TermKind::Var(v.clone()),
            span: c_term.span,
        };
        let holds = self.holds(c_term, c, Some(&var), true, span, scope)?;
        let value = Term::var(v.clone());
        let bound = self.term(other, scope)?;
        let cmp = if c_left {
            Lit::Compare(op, value, bound)
        } else {
            Lit::Compare(op, bound, value)
        };
        Ok(F::Valued(v, sort, holds, cmp))
    }

    /// A variable name of the checker's own: `X'1`.
    fn fresh(&self, base: &str) -> String {
        let n = self.fresh.get() + 1;
        self.fresh.set(n);
        format!("{base}'{n}")
    }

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
                    out = self.product(&out, &next, span)?;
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
                    out = self.product(&out, &next, span)?;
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
    pub(super) fn product(
        &self,
        a: &[Vec<Lit>],
        b: &[Vec<Lit>],
        span: Span,
    ) -> Result<Vec<Vec<Lit>>, BcError> {
        self.bounded(a.len().saturating_mul(b.len()), span)?;
        Ok(a.iter()
            .flat_map(|x| {
                b.iter().map(move |y| {
                    let mut c = x.clone();
                    c.extend(y.iter().cloned());
                    c
                })
            })
            .collect())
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
