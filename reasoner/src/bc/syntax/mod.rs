//! The nom grammar of BC files in Cplus2ASP's BC mode: directives (`:- sorts`, ...)
//! and laws, into the syntax tree of [`super::ast`].
//!
//! Every parser takes and returns a [`Cursor`], which knows its file and its offset in
//! it, so every node carries a [`Span`] without threading positions by hand and
//! without state kept on the thread.
//!
//! No term nests deeper than [`MAX_DEPTH`] (arguments, operators, `-`), and no text
//! opens more than [`MAX_DEPTH`] parentheses, argument lists and `~` inside one another:
//! the parser and everything that walks a term recurse once a level, so a line of ten
//! thousand `(` would otherwise exhaust the stack. The serve-drink domain nests 2. The
//! cursor carries how deep the parser has gone.

mod cursor;
mod decl;
mod foreign;
mod formula;
mod law;
mod term;

pub(crate) use cursor::Cursor;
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

/// A failure to parse: where, and what would have fitted there.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntaxError<'a> {
    pub input: Cursor<'a>,
    pub expected: Cow<'static, str>,
}

impl<'a> ParseError<Cursor<'a>> for SyntaxError<'a> {
    fn from_error_kind(input: Cursor<'a>, kind: ErrorKind) -> Self {
        SyntaxError {
            input,
            expected: Cow::Owned(format!("unexpected input ({kind:?})")),
        }
    }

    fn append(_: Cursor<'a>, _: ErrorKind, other: Self) -> Self {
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

pub(crate) type R<'a, T> = IResult<Cursor<'a>, T, SyntaxError<'a>>;

/// The deepest a term may nest (see [`Term::depth`]), and the most parentheses,
/// argument lists and `~` the parser opens inside one another.
pub const MAX_DEPTH: usize = 32;

/// What a text nested too deeply is told.
pub(super) const TOO_DEEP: &str =
    "at most 32 levels of nesting (parentheses, arguments, operators, '-' and '~')";

/// `p` one level deeper: past [`MAX_DEPTH`] levels it fails where it stands instead of
/// recursing on, so that no nesting in a text can exhaust the stack.
/// What `p` leaves is back at the depth of `i`.
pub(super) fn deeper<'a, T>(i: Cursor<'a>, p: impl FnOnce(Cursor<'a>) -> R<'a, T>) -> R<'a, T> {
    let depth = i.depth();
    if depth + 1 > MAX_DEPTH {
        return fail(i, TOO_DEEP);
    }
    let (rest, t) = p(i.at_depth(depth + 1))?;
    Ok((rest.at_depth(depth), t))
}

/// Whether a failure is that of [`deeper`] or [`shallow`], which no caller may turn
/// into another message: the text is refused where it went too deep.
pub(super) fn is_too_deep(e: &nom::Err<SyntaxError<'_>>) -> bool {
    matches!(e, nom::Err::Failure(e) if e.expected == TOO_DEEP)
}

/// A term built at `at`, refused there if it nests deeper than [`MAX_DEPTH`].
pub(super) fn shallow<'a>(at: Cursor<'a>, rest: Cursor<'a>, t: Term) -> R<'a, Term> {
    if t.depth() > MAX_DEPTH {
        return fail(at, TOO_DEEP);
    }
    Ok((rest, t))
}

/// Parses a whole file. `file` is the id spans will carry.
pub fn parse_file(text: &str, file: u32) -> Result<Vec<Item>, (usize, String)> {
    let mut items = Vec::new();
    let mut rest = Cursor::new(text, file);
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
        nom::Err::Error(e) | nom::Err::Failure(e) => (e.input.offset(), e.expected.into_owned()),
        nom::Err::Incomplete(_) => (text.len(), "unexpected end of file".into()),
    }
}

/// The span from one cursor to another, further on in the same file.
pub(crate) fn span(start: Cursor<'_>, end: Cursor<'_>) -> Span {
    Span::new(start.file(), start.offset(), end.offset())
}

pub(super) fn fail<T>(i: Cursor<'_>, expected: impl Into<Cow<'static, str>>) -> R<'_, T> {
    Err(nom::Err::Failure(SyntaxError {
        input: i,
        expected: expected.into(),
    }))
}

pub(super) fn soft<T>(i: Cursor<'_>, expected: impl Into<Cow<'static, str>>) -> R<'_, T> {
    Err(nom::Err::Error(SyntaxError {
        input: i,
        expected: expected.into(),
    }))
}

/// Whitespace, `%` comments to the end of the line, and `/* ... */` comments, as
/// Cplus2ASP reads them.
pub(crate) fn skip(mut i: Cursor<'_>) -> R<'_, ()> {
    loop {
        let trimmed = i.trim_start();
        if let Some(rest) = trimmed.strip_prefix('%') {
            i = rest.advance(rest.find('\n').unwrap_or(rest.len()));
        } else if let Some(rest) = trimmed.strip_prefix("/*") {
            match rest.find("*/") {
                Some(end) => i = rest.advance(end + 2),
                None => return fail(trimmed, "unterminated comment: '/*' without '*/'"),
            }
        } else {
            return Ok((trimmed, ()));
        }
    }
}

/// A token: skips what precedes it.
pub(super) fn tok<'a>(t: &'static str) -> impl FnMut(Cursor<'a>) -> R<'a, Cursor<'a>> {
    move |i| {
        let (i, ()) = skip(i)?;
        tag(t).parse(i)
    }
}

/// A token that must come here: a failure that names it.
pub(super) fn expect<'a>(
    t: &'static str,
    what: &'static str,
) -> impl FnMut(Cursor<'a>) -> R<'a, Cursor<'a>> {
    move |i| {
        let (i, ()) = skip(i)?;
        match tag::<_, _, SyntaxError<'a>>(t).parse(i) {
            Ok(r) => Ok(r),
            Err(_) => fail(i, what),
        }
    }
}

pub(crate) fn ident_raw(i: Cursor<'_>) -> R<'_, &str> {
    recognize(pair(
        take_while1(|c: char| c.is_ascii_lowercase()),
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '_'),
    ))
    .parse(i)
    .map(|(rest, word)| (rest, word.as_str()))
}

/// Decimal digits, as text.
pub(super) fn digits_raw(i: Cursor<'_>) -> R<'_, &str> {
    digit1(i).map(|(rest, digits): (_, Cursor<'_>)| (rest, digits.as_str()))
}

pub(super) fn var_raw(i: Cursor<'_>) -> R<'_, &str> {
    recognize(pair(
        take_while1(|c: char| c.is_ascii_uppercase() || c == '_'),
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '_'),
    ))
    .parse(i)
    .map(|(rest, word)| (rest, word.as_str()))
}

pub(super) fn name(i: Cursor<'_>) -> R<'_, Name> {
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

pub(super) fn var_name(i: Cursor<'_>) -> R<'_, Name> {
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
pub(super) fn keyword<'a>(k: &'static str) -> impl FnMut(Cursor<'a>) -> R<'a, &'a str> {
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

pub(super) fn peek_keyword(i: Cursor<'_>, k: &str) -> bool {
    match skip(i).and_then(|(i, ())| ident_raw(i)) {
        Ok((_, w)) => w == k,
        Err(_) => false,
    }
}

pub(super) const CLAUSE_WORDS: &[&str] = &["if", "ifcons", "after", "causes", "where"];

fn item(i: Cursor<'_>) -> R<'_, Item> {
    if let Ok((rest, _)) = tok(":-")(i) {
        return directive(rest);
    }
    if let Some(message) = foreign::hash_item(i) {
        return fail(i, message);
    }
    let (i, law) = law(i)?;
    Ok((i, Item::Law(Box::new(law))))
}

pub(super) fn end_of_statement<'a>(what: &'static str) -> impl FnMut(Cursor<'a>) -> R<'a, ()> {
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
pub(super) fn list1<'a, T>(
    i: Cursor<'a>,
    mut p: impl FnMut(Cursor<'a>) -> R<'a, T>,
) -> R<'a, Vec<T>> {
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
    i: Cursor<'a>,
    mut p: impl FnMut(Cursor<'a>) -> R<'a, T>,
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

pub(super) fn digit_int(i: Cursor<'_>) -> R<'_, Term> {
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
mod tests;
