//! Formulas: literals joined as Cplus2ASP joins them, from the loosest to the tightest
//! binding: `<->`, then `->>` (or `->`), then `++`, then `&` (or `&&`, `,`), then
//! `-`, `~` and `not` before a parenthesised formula, and quantifiers `[\/X | F]`.
//! Whether a formula can be translated where it stands is the checker's question.

use super::term::{compared, expr_from, literal, tilde};
use super::*;
use crate::bc::ast::*;

/// A formula; `what` is the message if not even one literal is there.
pub(crate) fn formula<'a>(i: Cursor<'a>, what: &'static str) -> R<'a, Formula> {
    let (i, ()) = skip(i)?;
    match equivalence(i) {
        Ok(x) => Ok(x),
        Err(nom::Err::Error(_)) => fail(i, what),
        Err(e) => Err(e),
    }
}

/// A literal, for readers of ASP-like text (goals) that share BC's atoms.
pub(crate) fn literal_pub(i: Cursor<'_>) -> R<'_, Literal> {
    literal(i)
}

/// One formula made of another literal: `F <-> G`, say.
fn single(start: Cursor<'_>, rest: Cursor<'_>, l: Literal) -> Formula {
    Formula {
        literals: vec![l],
        span: span(start, rest),
    }
}

/// After a connective, the formula it joins: its absence is an error there.
fn operand<'a>(
    i: Cursor<'a>,
    p: fn(Cursor<'a>) -> R<'a, Formula>,
    what: &'static str,
) -> R<'a, Formula> {
    match p(i) {
        Ok(x) => Ok(x),
        Err(nom::Err::Error(_)) => fail(skip(i)?.0, what),
        Err(e) => Err(e),
    }
}

fn equivalence(i: Cursor<'_>) -> R<'_, Formula> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, mut lhs) = implication(i)?;
    while let Ok((r, _)) = tok("<->")(i) {
        // The connective is where an error about it points.
        let s = span(skip(i)?.0, r);
        let (r, rhs) = operand(r, implication, "expected a formula after '<->'")?;
        lhs = single(start, r, Literal::Equiv(Box::new(lhs), Box::new(rhs), s));
        i = r;
    }
    Ok((i, lhs))
}

fn implication(i: Cursor<'_>) -> R<'_, Formula> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, mut lhs) = disjunction(i)?;
    loop {
        let Ok((r, _)) = tok("->>")(i).or_else(|_| tok("->")(i)) else {
            return Ok((i, lhs));
        };
        let s = span(skip(i)?.0, r);
        let (r, rhs) = operand(r, disjunction, "expected a formula after '->>'")?;
        lhs = single(start, r, Literal::Implies(Box::new(lhs), Box::new(rhs), s));
        i = r;
    }
}

fn disjunction(i: Cursor<'_>) -> R<'_, Formula> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, first) = conjunction(i)?;
    let mut parts = vec![first];
    loop {
        let (r, ()) = skip(i)?;
        if r.starts_with("\\/") || r.starts_with("/\\") {
            return fail(
                r,
                "'\\/' and '/\\' are Cplus2ASP's quantifiers, written [\\/X | F] (for some X) and [/\\X | F] (for every X); 'or' is '++'",
            );
        }
        let Some(r) = r.strip_prefix("++") else {
            break;
        };
        let (r, next) = operand(r, conjunction, "expected a formula after '++'")?;
        parts.push(next);
        i = r;
    }
    if parts.len() == 1 {
        return Ok((i, parts.remove(0)));
    }
    let s = span(start, i);
    Ok((i, single(start, i, Literal::Or(parts, s))))
}

fn conjunction(i: Cursor<'_>) -> R<'_, Formula> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, first) = unary(i)?;
    let mut literals = first.literals;
    loop {
        let (r, ()) = skip(i)?;
        let r = match r.strip_prefix("&&").or_else(|| r.strip_prefix('&')) {
            Some(r) => r,
            None => match r.strip_prefix(',') {
                Some(r) => r,
                None => break,
            },
        };
        let (r, next) = operand(r, unary, "expected a literal after '&' or ','")?;
        literals.extend(next.literals);
        i = r;
    }
    Ok((
        i,
        Formula {
            literals,
            span: span(start, i),
        },
    ))
}

/// A literal, a parenthesised formula, a quantified one, or the negation of either.
fn unary(i: Cursor<'_>) -> R<'_, Formula> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok((rest, _)) = keyword("not")(i) {
        let (rest, f) = match deeper(rest, unary) {
            Err(nom::Err::Error(_)) => {
                return fail(skip(rest)?.0, "expected a formula after 'not'");
            }
            other => other?,
        };
        let s = span(start, rest);
        return Ok((rest, single(start, rest, Literal::Not(Box::new(f), s))));
    }
    for sign in ['-', '~'] {
        if let Some(after) = i.strip_prefix(sign) {
            let (after, ()) = skip(after)?;
            if after.starts_with('(') || after.starts_with('[') {
                return negated(start, sign, after);
            }
        }
    }
    if i.starts_with('(') {
        return group(start, i);
    }
    if i.starts_with('[') {
        let (rest, l) = quantified(i)?;
        return Ok((rest, single(start, rest, l)));
    }
    if i.starts_with('{') {
        return fail(
            i,
            "choice formulas '{F}' belong to BC+, not BC; in BC write 'default F'",
        );
    }
    let (rest, l) = literal(i)?;
    Ok((rest, single(start, rest, l)))
}

/// `(F)`, without what follows.
fn paren(i: Cursor<'_>) -> R<'_, Formula> {
    deeper(i.advance(1), |r| {
        let (r, f) = formula(r, "expected a formula after '('")?;
        let (r, _) = expect(")", "expected ')' to close the formula")(r)?;
        Ok((r, f))
    })
}

/// `(F)`. A term in parentheses that a comparison or arithmetic follows,
/// `(X + 1) * 2 < 3`, is read on as a term.
fn group<'a>(start: Cursor<'a>, i: Cursor<'a>) -> R<'a, Formula> {
    let (rest, f) = paren(i)?;
    match bare_term(f) {
        Ok(t) => {
            let (rest, t) = expr_from(start, rest, t)?;
            let (rest, l) = compared(start, rest, t)?;
            Ok((rest, single(start, rest, l)))
        }
        Err(mut f) => {
            f.span = span(start, rest);
            Ok((rest, f))
        }
    }
}

/// `-(F)`, `~(F)`, `-[...]`: the negation of a formula; of a parenthesised term, the
/// negative of a number (`-(X + 1) < 3`) or the other value of an atom (`-(p)`).
fn negated<'a>(start: Cursor<'a>, sign: char, after: Cursor<'a>) -> R<'a, Formula> {
    let (rest, inner) = if after.starts_with('(') {
        paren(after)?
    } else {
        let (rest, l) = quantified(after)?;
        (rest, single(after, rest, l))
    };
    let s = span(start, rest);
    let inner = match bare_term(inner) {
        Ok(t) if sign == '-' => {
            let t = Term {
                kind: TermKind::Minus(Box::new(t)),
                span: s,
            };
            let (rest, t) = expr_from(start, rest, t)?;
            let (rest, l) = compared(start, rest, t)?;
            return Ok((rest, single(start, rest, l)));
        }
        Ok(t) => Formula {
            literals: vec![Literal::Atom {
                term: t,
                negated: false,
                span: s,
            }],
            span: s,
        },
        Err(f) => f,
    };
    if let [l] = inner.literals.as_slice()
        && (matches!(
            l,
            Literal::Atom { .. } | Literal::True(_) | Literal::False(_)
        ) || matches!(
            l,
            Literal::Compare {
                op: CompareOp::Eq | CompareOp::Ne,
                ..
            }
        ))
    {
        // `-(c = v)` is `c \= v`, as `~` makes it.
        let (rest, l) = tilde(start, rest, l.clone())?;
        return Ok((rest, single(start, rest, l)));
    }
    Ok((rest, single(start, rest, Literal::Not(Box::new(inner), s))))
}

/// The term a formula is, when it is a term alone (`(X + 1)` or `(p)`).
fn bare_term(f: Formula) -> Result<Term, Formula> {
    match f.literals.as_slice() {
        [
            Literal::Atom {
                negated: false,
                term,
                ..
            },
        ] => Ok(term.clone()),
        _ => Err(f),
    }
}

/// `[\/X /\Y | F]`.
fn quantified(i: Cursor<'_>) -> R<'_, Literal> {
    let start = i;
    deeper(i.advance(1), |mut r| {
        let mut quantifiers = Vec::new();
        loop {
            let (at, ()) = skip(r)?;
            let q = if let Some(a) = at.strip_prefix("\\/") {
                (Quantifier::Exists, a)
            } else if let Some(a) = at.strip_prefix("/\\") {
                (Quantifier::Forall, a)
            } else {
                break;
            };
            let Ok((a, v)) = var_name(q.1) else {
                return fail(skip(q.1)?.0, "expected a variable after the quantifier");
            };
            quantifiers.push((q.0, v));
            r = a;
        }
        if quantifiers.is_empty() {
            return fail(skip(r)?.0, "expected '\\/X' or '/\\X' after '['");
        }
        let (r, _) = expect("|", "expected '|' after the quantified variables")(r)?;
        let (r, body) = formula(r, "expected a formula after '|'")?;
        let (r, _) = expect("]", "expected ']' to close the quantified formula")(r)?;
        Ok((
            r,
            Literal::Quantified {
                quantifiers,
                body: Box::new(body),
                span: span(start, r),
            },
        ))
    })
}
