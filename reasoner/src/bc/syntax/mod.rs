//! The nom grammar of BC files in Cplus2ASP's BC mode: directives (`:- sorts`, ...)
//! and laws, into the syntax tree of [`super::ast`].
//!
//! Offsets are taken from pointer differences against the start of the file being
//! parsed, so every node carries a [`Span`] without threading positions by hand.
//!
//! No term nests deeper than [`MAX_DEPTH`] (arguments, operators, `-`), and no text
//! opens more than [`MAX_DEPTH`] parentheses, argument lists and `~` inside one another:
//! the parser and everything that walks a term recurse once a level, so a line of ten
//! thousand `(` would otherwise exhaust the stack. The serve-drink domain nests 2.

mod decl;
mod foreign;
mod formula;
mod law;
mod term;

use decl::directive;
pub(crate) use formula::literal_pub;
use law::law;
pub(crate) use term::expr;

use super::ast::*;
use super::source::Span;
use nom::bytes::complete::{tag, take_while, take_while1};
use nom::character::complete::digit1;
use nom::combinator::recognize;
use nom::error::{ErrorKind, ParseError};
use nom::sequence::pair;
use nom::{IResult, Parser};
use std::borrow::Cow;
use std::cell::Cell;

/// A failure to parse: where, and what would have fitted there.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntaxError<'a> {
    pub input: &'a str,
    pub expected: Cow<'static, str>,
}

impl<'a> ParseError<&'a str> for SyntaxError<'a> {
    fn from_error_kind(input: &'a str, kind: ErrorKind) -> Self {
        SyntaxError {
            input,
            expected: Cow::Owned(format!("unexpected input ({kind:?})")),
        }
    }

    fn append(_: &'a str, _: ErrorKind, other: Self) -> Self {
        other
    }

    fn or(self, other: Self) -> Self {
        // The alternative that got further explains the failure better.
        if other.input.len() <= self.input.len() {
            other
        } else {
            self
        }
    }
}

pub(crate) type R<'a, T> = IResult<&'a str, T, SyntaxError<'a>>;

thread_local! {
    static BASE: Cell<(usize, u32)> = const { Cell::new((0, 0)) };
    /// How many [`deeper`] parsers are running on this thread, one inside another.
    static NESTING: Cell<usize> = const { Cell::new(0) };
}

/// The deepest a term may nest (see [`Term::depth`]), and the most parentheses,
/// argument lists and `~` the parser opens inside one another.
pub const MAX_DEPTH: usize = 32;

/// What a text nested too deeply is told.
pub(super) const TOO_DEEP: &str =
    "at most 32 levels of nesting (parentheses, arguments, operators, '-' and '~')";

/// `p` one level deeper: past [`MAX_DEPTH`] levels it fails where it stands instead of
/// recursing on, so that no nesting in a text can exhaust the stack.
pub(super) fn deeper<'a, T>(i: &'a str, p: impl FnOnce(&'a str) -> R<'a, T>) -> R<'a, T> {
    struct Level;
    impl Drop for Level {
        fn drop(&mut self) {
            NESTING.with(|n| n.set(n.get().saturating_sub(1)));
        }
    }
    let depth = NESTING.with(|n| {
        n.set(n.get() + 1);
        n.get()
    });
    let _level = Level;
    if depth > MAX_DEPTH {
        return fail(i, TOO_DEEP);
    }
    p(i)
}

/// Whether a failure is that of [`deeper`] or [`shallow`], which no caller may turn
/// into another message: the text is refused where it went too deep.
pub(super) fn is_too_deep(e: &nom::Err<SyntaxError<'_>>) -> bool {
    matches!(e, nom::Err::Failure(e) if e.expected == TOO_DEEP)
}

/// A term built at `at`, refused there if it nests deeper than [`MAX_DEPTH`].
pub(super) fn shallow<'a>(at: &'a str, rest: &'a str, t: Term) -> R<'a, Term> {
    if t.depth() > MAX_DEPTH {
        return fail(at, TOO_DEEP);
    }
    Ok((rest, t))
}

/// Makes spans of later parses count from the start of `text`, in file `file`.
pub(crate) fn set_base(text: &str, file: u32) {
    BASE.with(|b| b.set((text.as_ptr() as usize, file)));
}

/// Parses a whole file. `file` is the id spans will carry.
pub fn parse_file(text: &str, file: u32) -> Result<Vec<Item>, (usize, String)> {
    BASE.with(|b| b.set((text.as_ptr() as usize, file)));
    let mut items = Vec::new();
    let mut rest = text;
    loop {
        rest = match skip(rest) {
            Ok((r, ())) => r,
            Err(e) => return Err(failure(text, e)),
        };
        if rest.is_empty() {
            return Ok(items);
        }
        match item(rest) {
            Ok((r, it)) => {
                items.push(it);
                rest = r;
            }
            Err(e) => return Err(failure(text, e)),
        }
    }
}

pub(super) fn failure(text: &str, e: nom::Err<SyntaxError<'_>>) -> (usize, String) {
    match e {
        nom::Err::Error(e) | nom::Err::Failure(e) => {
            (offset_in(text, e.input), e.expected.into_owned())
        }
        nom::Err::Incomplete(_) => (text.len(), "unexpected end of file".into()),
    }
}

pub(super) fn offset_in(text: &str, at: &str) -> usize {
    (at.as_ptr() as usize).saturating_sub(text.as_ptr() as usize)
}

pub(crate) fn offset(i: &str) -> usize {
    BASE.with(|b| (i.as_ptr() as usize).saturating_sub(b.get().0))
}

pub(crate) fn span(start: &str, end: &str) -> Span {
    let file = BASE.with(|b| b.get().1);
    Span::new(file, offset(start), offset(end))
}

pub(super) fn fail<T>(i: &str, expected: impl Into<Cow<'static, str>>) -> R<'_, T> {
    Err(nom::Err::Failure(SyntaxError {
        input: i,
        expected: expected.into(),
    }))
}

pub(super) fn soft<T>(i: &str, expected: impl Into<Cow<'static, str>>) -> R<'_, T> {
    Err(nom::Err::Error(SyntaxError {
        input: i,
        expected: expected.into(),
    }))
}

/// Whitespace, `%` comments to the end of the line, and `/* ... */` comments, as
/// Cplus2ASP reads them.
pub(crate) fn skip(mut i: &str) -> R<'_, ()> {
    loop {
        let trimmed = i.trim_start();
        if let Some(rest) = trimmed.strip_prefix('%') {
            i = rest.find('\n').map_or("", |n| &rest[n..]);
        } else if let Some(rest) = trimmed.strip_prefix("/*") {
            match rest.find("*/") {
                Some(end) => i = &rest[end + 2..],
                None => return fail(trimmed, "unterminated comment: '/*' without '*/'"),
            }
        } else {
            return Ok((trimmed, ()));
        }
    }
}

/// A token: skips what precedes it.
pub(super) fn tok<'a>(t: &'static str) -> impl FnMut(&'a str) -> R<'a, &'a str> {
    move |i| {
        let (i, ()) = skip(i)?;
        tag(t).parse(i)
    }
}

/// A token that must come here: a failure that names it.
pub(super) fn expect<'a>(
    t: &'static str,
    what: &'static str,
) -> impl FnMut(&'a str) -> R<'a, &'a str> {
    move |i| {
        let (i, ()) = skip(i)?;
        match tag::<_, _, SyntaxError<'a>>(t).parse(i) {
            Ok(r) => Ok(r),
            Err(_) => fail(i, what),
        }
    }
}

pub(crate) fn ident_raw(i: &str) -> R<'_, &str> {
    recognize(pair(
        take_while1(|c: char| c.is_ascii_lowercase()),
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '_'),
    ))
    .parse(i)
}

pub(super) fn var_raw(i: &str) -> R<'_, &str> {
    recognize(pair(
        take_while1(|c: char| c.is_ascii_uppercase() || c == '_'),
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '_'),
    ))
    .parse(i)
}

pub(super) fn name(i: &str) -> R<'_, Name> {
    let (i, ()) = skip(i)?;
    let (rest, text) = ident_raw(i)?;
    Ok((
        rest,
        Name {
            text: text.to_string(),
            span: span(i, rest),
        },
    ))
}

pub(super) fn var_name(i: &str) -> R<'_, Name> {
    let (i, ()) = skip(i)?;
    let (rest, text) = var_raw(i)?;
    Ok((
        rest,
        Name {
            text: text.to_string(),
            span: span(i, rest),
        },
    ))
}

/// A specific keyword, not the prefix of a longer name.
pub(super) fn keyword<'a>(k: &'static str) -> impl FnMut(&'a str) -> R<'a, &'a str> {
    move |i| {
        let (i, ()) = skip(i)?;
        let (rest, word) = ident_raw(i)?;
        if word == k {
            Ok((rest, word))
        } else {
            soft(i, format!("expected '{k}'"))
        }
    }
}

pub(super) fn peek_keyword(i: &str, k: &str) -> bool {
    match skip(i).and_then(|(i, ())| ident_raw(i)) {
        Ok((_, w)) => w == k,
        Err(_) => false,
    }
}

pub(super) const CLAUSE_WORDS: &[&str] = &["if", "ifcons", "after", "causes", "where"];

fn item(i: &str) -> R<'_, Item> {
    if let Ok((rest, _)) = tok(":-")(i) {
        return directive(rest);
    }
    if let Some(message) = foreign::hash_item(i) {
        return fail(i, message);
    }
    let (i, law) = law(i)?;
    Ok((i, Item::Law(Box::new(law))))
}

pub(super) fn end_of_statement<'a>(what: &'static str) -> impl FnMut(&'a str) -> R<'a, ()> {
    move |before| {
        let (i, ()) = skip(before)?;
        if let Some(rest) = i.strip_prefix('.')
            && !rest.starts_with('.')
        {
            return Ok((rest, ()));
        }
        // Point just past the last token, where the period belongs.
        fail(before, what)
    }
}

/// One or more `p` separated by `;`.
pub(super) fn list1<'a, T>(i: &'a str, mut p: impl FnMut(&'a str) -> R<'a, T>) -> R<'a, Vec<T>> {
    let (mut i, first) = p(i)?;
    let mut out = vec![first];
    while let Ok((rest, _)) = tok(";")(i) {
        let (rest, next) = p(rest)?;
        out.push(next);
        i = rest;
    }
    Ok((i, out))
}

pub(super) fn comma_list<'a, T>(
    i: &'a str,
    mut p: impl FnMut(&'a str) -> R<'a, T>,
) -> R<'a, Vec<T>> {
    let (mut i, first) = p(i)?;
    let mut out = vec![first];
    while let Ok((rest, _)) = tok(",")(i) {
        let (rest, next) = p(rest)?;
        out.push(next);
        i = rest;
    }
    Ok((i, out))
}

pub(super) fn digit_int(i: &str) -> R<'_, Term> {
    let (rest, digits) = digit1(i)?;
    match digits.parse::<i64>() {
        Ok(n) => Ok((
            rest,
            Term {
                kind: TermKind::Int(n),
                span: span(i, rest),
            },
        )),
        Err(_) => fail(i, "integer too large"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn items(text: &str) -> Vec<Item> {
        parse_file(text, 0).unwrap_or_else(|(o, m)| panic!("at {o}: {m}"))
    }

    fn error(text: &str) -> (usize, String) {
        parse_file(text, 0).expect_err("should not parse")
    }

    #[test]
    fn declarations_parse() {
        let it = items(
            ":- sorts loc >> block; gripper.\n:- objects blk(1..4) :: block; table :: loc.\n\
             :- constants loc(block) :: inertialFluent(loc); pos(loc) :: sdFluent(table*);\n\
               size(loc) :: 0..3; move(block, loc) :: action.\n:- variables B, B1 :: block; I :: 1..N.",
        );
        assert_eq!(it.len(), 4);
        let Item::Sorts(chains) = &it[0] else {
            panic!()
        };
        assert_eq!(
            chains[0]
                .iter()
                .map(|n| n.text.as_str())
                .collect::<Vec<_>>(),
            ["loc", "block"]
        );
        let Item::Constants(groups) = &it[2] else {
            panic!()
        };
        assert_eq!(groups.len(), 4);
        assert!(matches!(
            &groups[1].kind,
            ConstantKind::Kind {
                value: Some(SortRef::WithNone(..)),
                ..
            }
        ));
        assert!(matches!(
            &groups[2].kind,
            ConstantKind::Sort(SortRef::Range { .. })
        ));
    }

    #[test]
    fn laws_of_every_form_parse() {
        let it = items(
            "loc(B) = L if loc(B1) = L ifcons ~f after move(B, L).\n\
             move(B, L) causes loc(B) = L if f.\n\
             nonexecutable move(B, L) if loc(B1) = B.\n\
             impossible loc(B1) = B, loc(B2) = B where B1 \\= B2.\n\
             default ~in_tower(B).\n constraint f after g.\n inertial f, g.\n exogenous e.\n\
             noconcurrency.\n false after a & b.\n f if g after h.",
        );
        assert_eq!(it.len(), 11);
        let law = |i: usize| match &it[i] {
            Item::Law(l) => l.as_ref().clone(),
            other => panic!("not a law: {other:?}"),
        };
        let LawForm::Basic {
            if_, ifcons, after, ..
        } = law(0).form
        else {
            panic!()
        };
        assert!(if_.is_some() && ifcons.is_some() && after.is_some());
        let w = law(3).where_.expect("a where clause");
        assert!(matches!(
            w.literals[0],
            Literal::Compare {
                op: CompareOp::Ne,
                ..
            }
        ));
    }

    #[test]
    fn a_missing_period_is_named() {
        let (at, msg) = error("f if g\n g if h.");
        assert_eq!(msg, "expected '.' after law");
        assert_eq!(at, 6);
    }

    #[test]
    fn queries_parse() {
        let it = items(
            ":- query label :: stack; maxstep :: 2..7; 0: loc(B) = table; maxstep: loc(b2) = b1.",
        );
        let Item::Query(q) = &it[0] else { panic!() };
        assert_eq!(q.items.len(), 4);
    }

    /// The one literal of the body of the one law of `text`.
    fn body(text: &str) -> Literal {
        let it = items(text);
        let Item::Law(law) = &it[0] else {
            panic!("not a law")
        };
        let LawForm::Impossible { body, .. } = &law.form else {
            panic!("not impossible")
        };
        assert_eq!(body.literals.len(), 1, "{body:?}");
        body.literals[0].clone()
    }

    #[test]
    fn connectives_bind_as_in_cplus2asp() {
        // `<->` loosest, then `->>`, then `++`, then `&`.
        let Literal::Equiv(a, _, _) = body("impossible p ++ q & r ->> s <-> t.") else {
            panic!()
        };
        let [Literal::Implies(a, _, _)] = a.literals.as_slice() else {
            panic!("{a:?}")
        };
        let [Literal::Or(parts, _)] = a.literals.as_slice() else {
            panic!("{a:?}")
        };
        assert_eq!(parts[1].literals.len(), 2, "q & r");
        // Implication associates to the left.
        let Literal::Implies(a, _, _) = body("impossible p ->> q ->> r.") else {
            panic!()
        };
        assert!(matches!(a.literals[0], Literal::Implies(..)));
    }

    #[test]
    fn a_parenthesised_term_reads_on_as_a_term() {
        let Literal::Compare { op, lhs, .. } = body("impossible (X + 1) * 2 < 3.") else {
            panic!()
        };
        assert_eq!(op, CompareOp::Lt);
        assert!(matches!(lhs.kind, TermKind::Binary(ArithOp::Mul, ..)));
        let Literal::Compare { lhs, .. } = body("impossible -(X + 1) < 3.") else {
            panic!()
        };
        assert!(matches!(lhs.kind, TermKind::Minus(_)));
        // A negated formula, and a negated literal.
        assert!(matches!(body("impossible -(p & q)."), Literal::Not(..)));
        assert!(matches!(
            body("impossible -(c = v)."),
            Literal::Compare {
                op: CompareOp::Ne,
                ..
            }
        ));
        assert!(matches!(body("impossible not p."), Literal::Not(..)));
    }

    #[test]
    fn cplus2asp_comparisons_read() {
        for (text, want) in [
            ("impossible c == 3.", CompareOp::Eq),
            ("impossible c =< 3.", CompareOp::Le),
            ("impossible X <> Y.", CompareOp::Ne),
            ("impossible X @< Y.", CompareOp::Lt),
            ("impossible X @>= Y.", CompareOp::Ge),
            ("impossible X eq Y.", CompareOp::Eq),
            ("impossible X neq Y.", CompareOp::Ne),
        ] {
            let Literal::Compare { op, .. } = body(text) else {
                panic!("{text}")
            };
            assert_eq!(op, want, "{text}");
        }
        let (_, msg) = error("impossible X = 1..3.");
        assert!(
            msg.starts_with("'..' makes a range only in declarations"),
            "{msg}"
        );
    }

    #[test]
    fn quantifiers_read() {
        let Literal::Quantified {
            quantifiers,
            body: b,
            ..
        } = body("impossible [\\/X /\\Y | p(X) & ~q(Y)].")
        else {
            panic!()
        };
        assert_eq!(quantifiers.len(), 2);
        assert_eq!(quantifiers[0].0, Quantifier::Exists);
        assert_eq!(quantifiers[1].1.text, "Y");
        assert_eq!(b.literals.len(), 2);
    }

    #[test]
    fn comments_are_skipped() {
        let it = items("% a comment\nf if g. % trailing\n% last");
        assert_eq!(it.len(), 1);
        let it = items("/* a comment\nof lines */ f if /* here too */ g.");
        assert_eq!(it.len(), 1);
    }
}
