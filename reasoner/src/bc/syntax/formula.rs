//! Formulas, literals and terms: conjunctions of `c`, `~c`, `c = v`, comparisons, and
//! integer arithmetic.

use super::*;
use crate::bc::ast::*;
use nom::Parser;
use nom::branch::alt;
use nom::bytes::complete::tag;
use nom::character::complete::digit1;
use nom::combinator::peek;

/// What a Lua call gets: it is Cplus2ASP's, not BC's.
pub(super) const LUA_CALL: &str = "'@f(...)' calls a Lua function: that is Cplus2ASP's scripting, not BC; steward runs no embedded code, so compute the value with BC's arithmetic (+ - * / mod abs) or declare it as an object";
/// A conjunction of literals; `what` is the message if not even one literal is there.
pub(crate) fn formula<'a>(i: &'a str, what: &'static str) -> R<'a, Formula> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, first) = match literal(i) {
        Ok(x) => x,
        Err(nom::Err::Error(_)) => return fail(i, what),
        Err(e) => return Err(e),
    };
    let mut literals = vec![first];
    loop {
        let Ok((rest, _)) = alt((tok("&"), tok(","))).parse(i) else {
            break;
        };
        let (rest, l) = match literal(rest) {
            Ok(x) => x,
            Err(nom::Err::Error(_)) => {
                return fail(skip(rest)?.0, "expected a literal after '&' or ','");
            }
            Err(e) => return Err(e),
        };
        literals.push(l);
        i = rest;
    }
    Ok((
        i,
        Formula {
            literals,
            span: span(start, i),
        },
    ))
}

/// A literal, for readers of ASP-like text (goals) that share BC's atoms.
pub(crate) fn literal_pub(i: &str) -> R<'_, Literal> {
    literal(i)
}

pub(super) fn literal(i: &str) -> R<'_, Literal> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Some(rest) = i.strip_prefix('~') {
        let (rest, inner) = match deeper(rest, literal) {
            Err(e) if is_too_deep(&e) => return Err(e),
            Ok(x) => x,
            Err(_) => return fail(skip(rest)?.0, "expected a constant after '~'"),
        };
        let s = span(start, rest);
        return match inner {
            Literal::Atom { term, negated, .. } => Ok((
                rest,
                Literal::Atom {
                    term,
                    negated: !negated,
                    span: s,
                },
            )),
            Literal::Compare {
                op: CompareOp::Eq,
                lhs,
                rhs,
                ..
            } => Ok((
                rest,
                Literal::Compare {
                    op: CompareOp::Ne,
                    lhs,
                    rhs,
                    span: s,
                },
            )),
            Literal::Compare {
                op: CompareOp::Ne,
                lhs,
                rhs,
                ..
            } => Ok((
                rest,
                Literal::Compare {
                    op: CompareOp::Eq,
                    lhs,
                    rhs,
                    span: s,
                },
            )),
            Literal::True(_) => Ok((rest, Literal::False(s))),
            Literal::False(_) => Ok((rest, Literal::True(s))),
            Literal::Compare { .. } => fail(
                start,
                "'~' cannot negate a comparison; use the opposite comparison",
            ),
        };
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
    let ops: [(&str, CompareOp); 7] = [
        ("\\=", CompareOp::Ne),
        ("!=", CompareOp::Ne),
        ("<=", CompareOp::Le),
        (">=", CompareOp::Ge),
        ("=", CompareOp::Eq),
        ("<", CompareOp::Lt),
        (">", CompareOp::Gt),
    ];
    let (r2, ()) = skip(rest)?;
    for (t, op) in ops {
        if let Some(after) = r2.strip_prefix(t) {
            // `->>` and `>>` are not comparisons.
            if t == ">" && after.starts_with('>') {
                break;
            }
            let (after, rhs) = match expr(after) {
                Ok(x) => x,
                Err(e) if is_too_deep(&e) => return Err(e),
                Err(_) => {
                    return fail(
                        skip(after)?.0,
                        format!("expected a term after '{}'", op.bc()),
                    );
                }
            };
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

pub(crate) fn expr(i: &str) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, mut lhs) = product(i)?;
    loop {
        let (r, ()) = skip(i)?;
        let op_at = r;
        let op = if r.starts_with('+') {
            ArithOp::Add
        } else if r.starts_with('-') && !r.starts_with("->") {
            ArithOp::Sub
        } else {
            return Ok((i, lhs));
        };
        let (r, rhs) = match product(&r[1..]) {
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

pub(super) fn product(i: &str) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, mut lhs) = factor(i)?;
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
        let (r, rhs) = match factor(&r[len..]) {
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

pub(super) fn factor(i: &str) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok(r) = digit_int(i) {
        return Ok(r);
    }
    if let Some(rest) = i.strip_prefix('-') {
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
        let Ok((rest, _)) = alt((digit1, ident_raw)).parse(after) else {
            return fail(i, "expected a macro parameter such as #1 after '#'");
        };
        return Ok((
            rest,
            Term {
                kind: TermKind::Param(i[..i.len() - rest.len()].to_string()),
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
        // Cplus2ASP's `abs` is an operator: `abs X`, or `abs(X - 2)`.
        let (rest, t) = match deeper(rest, factor) {
            Err(e) if is_too_deep(&e) => return Err(e),
            Ok(x) => x,
            Err(_) => return fail(skip(rest)?.0, "expected a term after 'abs'"),
        };
        let t = Term {
            kind: TermKind::Abs(Box::new(t)),
            span: span(start, rest),
        };
        return shallow(start, rest, t);
    }
    if let Ok((r, _)) = peek(tag::<_, _, SyntaxError>("(")).parse(rest) {
        let (r, args) = deeper(&r[1..], |i| {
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
