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
//! is split into cases (`cases` does this). A `[/\X | F]` left there is the falsity
//! of a statically determined fluent of the checker's own (`_f1`), true exactly where
//! some X makes F false; a query's formula of connectives is one such fluent too, so
//! that a query stays a conjunction of literals each holding for all values of its
//! variables.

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
}
