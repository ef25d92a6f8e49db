//! Literals and terms: `c`, `~c`, `c = v`, comparisons of terms (`=`, `\=`, `==`,
//! `<`, `=<`, ...), and integer arithmetic (`+ - * / // mod abs`).

use super::foreign::LUA_CALL;
use super::*;
use crate::bc::ast::*;
use nom::Parser;
use nom::branch::alt;
use nom::bytes::complete::tag;
use nom::combinator::peek;

/// What `..` in a formula gets.
const RANGE_IN_FORMULA: &str = "'..' makes a range only in declarations (sorts, objects, variables, maxstep); in a formula compare instead: X >= 1 & X =< 3";

/// The comparisons, longest first so that `=<` is not read as `=`. Cplus2ASP writes
/// `==` for equality of terms, `=<` and `<=` alike, `<>` for `\=`, and `@<` and the
/// rest for the same comparisons of terms.
const COMPARISONS: [(&str, CompareOp); 16] = [
    ("@=<", CompareOp::Le),
    ("@<=", CompareOp::Le),
    ("@>=", CompareOp::Ge),
    ("@<", CompareOp::Lt),
    ("@>", CompareOp::Gt),
    ("\\=", CompareOp::Ne),
    ("!=", CompareOp::Ne),
    ("==", CompareOp::Eq),
    ("=<", CompareOp::Le),
    ("=>", CompareOp::Ge),
    ("<=", CompareOp::Le),
    (">=", CompareOp::Ge),
    ("<>", CompareOp::Ne),
    ("=", CompareOp::Eq),
    ("<", CompareOp::Lt),
    (">", CompareOp::Gt),
];

pub(super) fn literal(i: Cursor<'_>) -> R<'_, Literal> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Some(rest) = i.strip_prefix('~') {
        let (rest, inner) = match deeper(rest, literal) {
            Err(e) if is_too_deep(&e) => return Err(e),
            Ok(x) => x,
            Err(_) => return fail(skip(rest)?.0, "expected a constant after '~'"),
        };
        return tilde(start, rest, inner);
    }
    if let Ok((_, w)) = ident_raw(i)
        && CLAUSE_WORDS.contains(&w)
    {
        return soft(i, "a literal cannot start with a keyword");
    }
    if let Ok((rest, _)) = keyword("true")(i) {
        return Ok((rest, Literal::True(span(start, rest))));
    }
    if let Ok((rest, _)) = keyword("false")(i) {
        return Ok((rest, Literal::False(span(start, rest))));
    }
    let (rest, lhs) = expr(i)?;
    compared(start, rest, lhs)
}

/// `~L`: the other value of a Boolean atom, `c \= v` for `c = v` and back.
pub(super) fn tilde<'a>(start: Cursor<'a>, rest: Cursor<'a>, inner: Literal) -> R<'a, Literal> {
    let s = span(start, rest);
    let flipped = match inner {
        Literal::Atom { term, negated, .. } => Literal::Atom {
            term,
            negated: !negated,
            span: s,
        },
        Literal::Compare {
            op: op @ (CompareOp::Eq | CompareOp::Ne),
            lhs,
            rhs,
            ..
        } => Literal::Compare {
            op: if op == CompareOp::Eq {
                CompareOp::Ne
            } else {
                CompareOp::Eq
            },
            lhs,
            rhs,
            span: s,
        },
        Literal::True(_) => Literal::False(s),
        Literal::False(_) => Literal::True(s),
        Literal::Compare { .. } => {
            return fail(
                start,
                "'~' cannot negate a comparison; use the opposite comparison",
            );
        }
        other => Literal::Not(
            Box::new(Formula {
                span: other.span(),
                literals: vec![other],
            }),
            s,
        ),
    };
    Ok((rest, flipped))
}

/// The literal whose left side `lhs` was read from `start` to `rest`: a comparison if
/// one follows, else an atom.
pub(super) fn compared<'a>(start: Cursor<'a>, rest: Cursor<'a>, lhs: Term) -> R<'a, Literal> {
    let (r2, ()) = skip(rest)?;
    if r2.starts_with("..") {
        return fail(r2, RANGE_IN_FORMULA);
    }
    // Cplus2ASP's words for `=` and `\=`.
    let words = [("eq", CompareOp::Eq), ("neq", CompareOp::Ne)];
    let by_word = words.iter().find_map(|(w, op)| {
        let (after, _) = keyword(w)(r2).ok()?;
        Some((*w, *op, after))
    });
    let by_symbol = COMPARISONS
        .iter()
        .find_map(|(t, op)| r2.strip_prefix(t).map(|after| (*t, *op, after)));
    if let Some((t, op, after)) = by_word.or(by_symbol) {
        // `->>`, `>>`, `<-` and `<->` are not comparisons.
        if (t == ">" && after.starts_with('>')) || (t == "<" && after.starts_with('-')) {
            return Ok((
                rest,
                Literal::Atom {
                    term: lhs,
                    negated: false,
                    span: span(start, rest),
                },
            ));
        }
        let (after, rhs) = match expr(after) {
            Ok(x) => x,
            Err(e) if is_too_deep(&e) => return Err(e),
            Err(_) => {
                return fail(skip(after)?.0, format!("expected a term after '{t}'"));
            }
        };
        if skip(after)?.0.starts_with("..") {
            return fail(skip(after)?.0, RANGE_IN_FORMULA);
        }
        return Ok((
            after,
            Literal::Compare {
                op,
                lhs,
                rhs,
                span: span(start, after),
            },
        ));
    }
    Ok((
        rest,
        Literal::Atom {
            term: lhs,
            negated: false,
            span: span(start, rest),
        },
    ))
}

pub(crate) fn expr(i: Cursor<'_>) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let (rest, first) = factor(i)?;
    expr_from(i, rest, first)
}

/// The rest of a sum whose first factor, read from `start`, was `first`.
pub(super) fn expr_from<'a>(start: Cursor<'a>, rest: Cursor<'a>, first: Term) -> R<'a, Term> {
    let (mut i, mut lhs) = product_from(start, rest, first)?;
    loop {
        let (r, ()) = skip(i)?;
        let op_at = r;
        // `++` is a disjunction, `->` and `->>` implications.
        let op = if r.starts_with('+') && !r.starts_with("++") {
            ArithOp::Add
        } else if r.starts_with('-') && !r.starts_with("->") {
            ArithOp::Sub
        } else {
            return Ok((i, lhs));
        };
        let (r, rhs) = match product(r.advance(1)) {
            Ok(x) => x,
            Err(e) if is_too_deep(&e) => return Err(e),
            Err(_) => return soft(r, "expected a term after the operator"),
        };
        let t = Term {
            kind: TermKind::Binary(op, Box::new(lhs), Box::new(rhs)),
            span: span(start, r),
        };
        (i, lhs) = shallow(op_at, r, t)?;
    }
}

pub(super) fn product(i: Cursor<'_>) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let (rest, first) = factor(i)?;
    product_from(i, rest, first)
}

/// The rest of a product whose first factor, read from `start`, was `first`.
fn product_from<'a>(start: Cursor<'a>, rest: Cursor<'a>, first: Term) -> R<'a, Term> {
    let (mut i, mut lhs) = (rest, first);
    loop {
        let (r, ()) = skip(i)?;
        let op_at = r;
        let (op, len) = if r.starts_with('*') {
            (ArithOp::Mul, 1)
        } else if r.starts_with("//") {
            // Cplus2ASP writes integer division `//`; steward reads `/` too.
            (ArithOp::Div, 2)
        } else if r.starts_with('/') && !r.starts_with("/\\") {
            (ArithOp::Div, 1)
        } else if peek_keyword(r, "mod") {
            (ArithOp::Mod, 3)
        } else {
            return Ok((i, lhs));
        };
        let (r, rhs) = match factor(r.advance(len)) {
            Ok(x) => x,
            Err(e) if is_too_deep(&e) => return Err(e),
            Err(_) => return soft(r, "expected a term after the operator"),
        };
        let t = Term {
            kind: TermKind::Binary(op, Box::new(lhs), Box::new(rhs)),
            span: span(start, r),
        };
        (i, lhs) = shallow(op_at, r, t)?;
    }
}

pub(super) fn factor(i: Cursor<'_>) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok(r) = digit_int(i) {
        return Ok(r);
    }
    if let Some(rest) = i.strip_prefix('-')
        && !rest.starts_with('>')
    {
        let (rest, t) = deeper(rest, factor)?;
        let t = Term {
            kind: TermKind::Minus(Box::new(t)),
            span: span(start, rest),
        };
        return shallow(start, rest, t);
    }
    if let Some(rest) = i.strip_prefix('(') {
        let (rest, t) = deeper(rest, expr)?;
        let (rest, _) = expect(")", "expected ')'")(rest)?;
        return Ok((rest, t));
    }
    if i.starts_with('@') {
        return fail(i, LUA_CALL);
    }
    if let Some(after) = i.strip_prefix('#') {
        let Ok((rest, _)) = alt((digits_raw, ident_raw)).parse(after) else {
            return fail(i, "expected a macro parameter such as #1 after '#'");
        };
        return Ok((
            rest,
            Term {
                kind: TermKind::Param(i.up_to(rest).to_string()),
                span: span(start, rest),
            },
        ));
    }
    if let Ok((rest, v)) = var_raw(i) {
        return Ok((
            rest,
            Term {
                kind: TermKind::Var(v.to_string()),
                span: span(start, rest),
            },
        ));
    }
    let Ok((rest, n)) = ident_raw(i) else {
        return soft(i, "expected a term");
    };
    if n == "abs" {
        return abs(start, rest);
    }
    if let Ok((r, _)) = peek(tag::<_, _, SyntaxError>("(")).parse(rest) {
        let (r, args) = deeper(r.advance(1), |i| {
            comma_list(i, |i| match expr(i) {
                Ok(x) => Ok(x),
                Err(e) if is_too_deep(&e) => Err(e),
                Err(_) => fail(skip(i)?.0, "expected an argument"),
            })
        })?;
        let (r, _) = expect(")", "expected ',' or ')' in the arguments")(r)?;
        let t = Term {
            kind: TermKind::App(n.to_string(), args),
            span: span(start, r),
        };
        return shallow(start, r, t);
    }
    Ok((
        rest,
        Term {
            kind: TermKind::App(n.to_string(), vec![]),
            span: span(start, rest),
        },
    ))
}

/// Cplus2ASP's `abs` is an operator: `abs X`, or `abs(X - 2)`.
fn abs<'a>(start: Cursor<'a>, rest: Cursor<'a>) -> R<'a, Term> {
    let (rest, t) = match deeper(rest, factor) {
        Err(e) if is_too_deep(&e) => return Err(e),
        Ok(x) => x,
        Err(_) => return fail(skip(rest)?.0, "expected a term after 'abs'"),
    };
    let t = Term {
        kind: TermKind::Abs(Box::new(t)),
        span: span(start, rest),
    };
    shallow(start, rest, t)
}
