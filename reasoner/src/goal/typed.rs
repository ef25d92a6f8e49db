//! Typed goals and facts, as the parser hands them on, in the form the goal reader
//! resolves: each literal of a rule as the BC syntax tree that reading its text would
//! have given, with no place in a text.

use crate::asp::{BodyLit, Term};
use crate::bc::ast::{self, TermKind};
use crate::bc::source::Span;

/// A body literal as (under `not`?, the literal).
pub(super) fn literal(l: &BodyLit) -> Result<(bool, ast::Literal), String> {
    let atom = |a: &crate::asp::Atom| ast::Literal::Atom {
        term: term(&Term::app(a.pred.clone(), a.args.clone())),
        negated: false,
        span: Span::default(),
    };
    Ok(match l {
        BodyLit::Pos(a) => (false, atom(a)),
        BodyLit::Not(a) => (true, atom(a)),
        BodyLit::Cmp(op, a, b) => (
            false,
            ast::Literal::Compare {
                op: *op,
                lhs: term(a),
                rhs: term(b),
                span: Span::default(),
            },
        ),
        BodyLit::NotNot(_) | BodyLit::Count { .. } => {
            return Err(format!("has '{l}', which a goal cannot have"));
        }
    })
}

/// A term as the syntax tree has it.
pub(super) fn term(t: &Term) -> ast::Term {
    let kind = match t {
        Term::Sym(s) => TermKind::App(s.clone(), vec![]),
        Term::Int(n) => TermKind::Int(*n),
        Term::Fn(n, args) => TermKind::App(n.clone(), args.iter().map(term).collect()),
        Term::Var(v) => TermKind::Var(v.clone()),
        Term::Bin(op, a, b) => TermKind::Binary(*op, Box::new(term(a)), Box::new(term(b))),
        Term::Neg(a) => TermKind::Minus(Box::new(term(a))),
        Term::Abs(a) => TermKind::Abs(Box::new(term(a))),
    };
    ast::Term {
        kind,
        span: Span::default(),
    }
}
