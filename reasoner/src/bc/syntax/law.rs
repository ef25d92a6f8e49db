//! Laws: every form BC has, with their `if`, `ifcons`, `after` and `where` clauses.

use super::formula::formula;
use super::term::{expr, literal};
use super::*;
use crate::bc::ast::*;
use crate::bc::source::Span;
pub(super) fn law(i: Cursor<'_>) -> R<'_, Law> {
    let (i, ()) = skip(i)?;
    let start = i;
    foreign::refuse_law_start(i)?;
    let (rest, form) = law_form(i)?;
    foreign::refuse_clause_word(rest)?;
    let (rest, where_) = if let Ok((r, _)) = keyword("where")(rest) {
        let (r, f) = formula(r, "expected comparisons after 'where'")?;
        (r, Some(f))
    } else {
        (rest, None)
    };
    let (rest, ()) = end_of_statement("expected '.' after law")(rest)?;
    Ok((
        rest,
        Law {
            form,
            where_,
            span: span(start, rest),
        },
    ))
}

/// The clauses `if`, `ifcons` and `after` that may follow a head, in any order.
#[derive(Default)]
pub(super) struct Clauses {
    if_: Option<Formula>,
    ifcons: Option<Formula>,
    after: Option<Formula>,
}

pub(super) fn clauses<'a>(mut i: Cursor<'a>, allowed: &[&'static str]) -> R<'a, Clauses> {
    let mut c = Clauses::default();
    loop {
        let (r, ()) = skip(i)?;
        let Ok((rest, word)) = ident_raw(r) else {
            return Ok((i, c));
        };
        let slot = match word {
            "if" => &mut c.if_,
            "ifcons" => &mut c.ifcons,
            "after" => &mut c.after,
            _ => {
                foreign::refuse_clause_word(r)?;
                return Ok((i, c));
            }
        };
        if !allowed.contains(&word) {
            return fail(r, format!("'{word}' is not allowed in this kind of law"));
        }
        if slot.is_some() {
            return fail(r, format!("'{word}' given twice in one law"));
        }
        let (rest, f) = formula(
            rest,
            match word {
                "if" => "expected a formula after 'if'",
                "ifcons" => "expected a formula after 'ifcons'",
                _ => "expected a formula after 'after'",
            },
        )?;
        *slot = Some(f);
        i = rest;
    }
}

pub(super) fn law_form(i: Cursor<'_>) -> R<'_, LawForm> {
    let (i, ()) = skip(i)?;
    if let Ok((rest, word)) = ident_raw(i)
        && let Some(form) = law_by_word(i, word, rest)
    {
        return form;
    }
    let (rest, first) = formula(i, "expected a law or a directive (':- ...')")?;
    foreign::refuse_clause_word(rest)?;
    if let Ok((rest, _)) = keyword("causes")(rest) {
        let (rest, heads) = formula(rest, "expected what the action causes")?;
        let (rest, c) = clauses(rest, &["if", "ifcons"])?;
        return Ok((
            rest,
            LawForm::Causes {
                action: first,
                heads,
                if_: c.if_,
                ifcons: c.ifcons,
            },
        ));
    }
    head_and_clauses(i, rest, first)
}

/// The law that the word `word`, read from `start` to `rest`, begins (`default`,
/// `inertial`, `nonexecutable`, `impossible`, ...); `None` when the word begins none and
/// the law is read as a formula.
fn law_by_word<'a>(start: Cursor<'a>, word: &str, rest: Cursor<'a>) -> Option<R<'a, LawForm>> {
    Some(match word {
        "default" => default_law(rest),
        "inertial" | "exogenous" => choice(rest, word == "inertial"),
        "noconcurrency" => Ok((rest, LawForm::NoConcurrency)),
        "nonexecutable" => nonexecutable(rest),
        "rigid" if name(rest).is_ok_and(|(_, n)| !CLAUSE_WORDS.contains(&n.text.as_str())) => fail(
            start,
            "the law 'rigid c' is not read by steward; declare the constant rigid instead: c :: rigid(sort)",
        ),
        // Cplus2ASP's BC writes `caused F if G` for `F if G`.
        "caused" => basic(rest),
        // `never F` is Cplus2ASP's `impossible F`.
        "impossible" | "never" => impossible(rest, false),
        "constraint" => impossible(rest, true),
        "false" if !peek_is_operator(rest) => false_head(start, rest),
        _ => return None,
    })
}

/// `default L [if G] [after H]`, after the word.
fn default_law(rest: Cursor<'_>) -> R<'_, LawForm> {
    let (rest, head) = match literal(rest) {
        Ok(x) => x,
        Err(e) if is_too_deep(&e) => return Err(e),
        Err(_) => return fail(skip(rest)?.0, "expected a literal after 'default'"),
    };
    let (rest, c) = clauses(rest, &["if", "after"])?;
    Ok((
        rest,
        LawForm::Default {
            head,
            if_: c.if_,
            after: c.after,
        },
    ))
}

/// `nonexecutable A [if G]`, after the word.
fn nonexecutable(rest: Cursor<'_>) -> R<'_, LawForm> {
    let (rest, action) = formula(rest, "expected an action after 'nonexecutable'")?;
    let (rest, c) = clauses(rest, &["if"])?;
    Ok((rest, LawForm::Nonexecutable { action, if_: c.if_ }))
}

/// `impossible F [after H]` (or `never`), or `constraint F [after H]`, after the word.
fn impossible(rest: Cursor<'_>, constraint: bool) -> R<'_, LawForm> {
    let (rest, body) = formula(rest, "expected a formula")?;
    let (rest, c) = clauses(rest, &["after"])?;
    let form = if constraint {
        LawForm::Constraint {
            body,
            after: c.after,
        }
    } else {
        LawForm::Impossible {
            body,
            after: c.after,
        }
    };
    Ok((rest, form))
}

/// `false [if G] [ifcons H] [after D]`, the word `false` read from `start` to `rest`.
fn false_head<'a>(start: Cursor<'a>, rest: Cursor<'a>) -> R<'a, LawForm> {
    let head = Head::False(span(start, rest));
    let (rest, c) = clauses(rest, &["if", "ifcons", "after"])?;
    Ok((
        rest,
        LawForm::Basic {
            head,
            if_: c.if_,
            ifcons: c.ifcons,
            after: c.after,
        },
    ))
}

/// `inertial c, d [if G] [after H]` or the same of `exogenous`, after the word.
fn choice(rest: Cursor<'_>, inertial: bool) -> R<'_, LawForm> {
    let (rest, terms) = comma_list(rest, |i| match expr(i) {
        Ok(x) => Ok(x),
        Err(e) if is_too_deep(&e) => Err(e),
        Err(_) => fail(skip(i)?.0, "expected a constant"),
    })?;
    let (rest, c) = clauses(rest, &["if", "after"])?;
    let choice = Choice {
        constants: terms,
        if_: c.if_,
        after: c.after,
    };
    let form = if inertial {
        LawForm::Inertial(choice)
    } else {
        LawForm::Exogenous(choice)
    };
    Ok((rest, form))
}

/// `[caused] F if G ifcons H after D`, after `caused`.
fn basic(i: Cursor<'_>) -> R<'_, LawForm> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok((rest, _)) = keyword("false")(i)
        && !peek_is_operator(rest)
    {
        return false_head(start, rest);
    }
    let (rest, first) = formula(i, "expected the head of a law after 'caused'")?;
    foreign::refuse_clause_word(rest)?;
    head_and_clauses(i, rest, first)
}

/// A basic law whose head `first` was read from `i` to `rest`.
fn head_and_clauses<'a>(i: Cursor<'a>, rest: Cursor<'a>, first: Formula) -> R<'a, LawForm> {
    if first.literals.len() > 1 {
        return fail(
            first.literals[1].span().start_str(i),
            "the head of a law is one literal; expected 'if', 'after' or '.'",
        );
    }
    let head = match first.literals.into_iter().next() {
        Some(Literal::False(s)) => Head::False(s),
        Some(l) => Head::Literal(l),
        None => return fail(i, "expected a law"),
    };
    let (rest, c) = clauses(rest, &["if", "ifcons", "after"])?;
    Ok((
        rest,
        LawForm::Basic {
            head,
            if_: c.if_,
            ifcons: c.ifcons,
            after: c.after,
        },
    ))
}

pub(super) fn peek_is_operator(i: Cursor<'_>) -> bool {
    let i = i.trim_start();
    i.starts_with('=') || i.starts_with("\\=")
}

pub(super) trait SpanStart {
    fn start_str<'a>(&self, within: Cursor<'a>) -> Cursor<'a>;
}

impl SpanStart for Span {
    /// The input at this span's start, for error positions, given a slice of the same file
    /// that begins at or before it.
    fn start_str<'a>(&self, within: Cursor<'a>) -> Cursor<'a> {
        let skip = (self.start as usize)
            .saturating_sub(within.offset())
            .min(within.len());
        within.advance(skip)
    }
}
