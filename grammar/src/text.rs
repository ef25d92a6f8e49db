//! The text form of categories and lambda terms, parsed with nom, with errors that say
//! where (line:column) and what was expected.
//!
//! ```text
//! category  := primary (("/" | "\") primary)*        left-associative
//! primary   := ATOM ("[" FEATURE "]")? | "(" category ")"
//! term      := "\" NAME+ "." term | app
//! app       := atom ("(" term ("," term)* ")")*
//! atom      := NAME | "$" | "(" term ")"
//! ```
//!
//! In a term a name is a variable where an enclosing `\` binds it and a constant
//! elsewhere: in `\x. bring(x, me)`, `x` is a variable, `bring` and `me` constants. `$`
//! is the placeholder constant of template entries (see [`lexicon`](crate::lexicon)).

use crate::category::{Category, Feature};
use crate::error::TextError;
use crate::term::Term;
use nom::branch::alt;
use nom::bytes::complete::{tag, take_while, take_while1};
use nom::character::complete::{char, space0};
use nom::combinator::{all_consuming, cut, map, opt, recognize};
use nom::error::{ErrorKind, ParseError};
use nom::multi::{many0, many1, separated_list1};
use nom::sequence::{delimited, pair, preceded, terminated};
use nom::{IResult, Parser};
use std::sync::Arc;

/// A nom error that remembers where it happened and what was expected there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Expect<'a> {
    pub at: &'a str,
    pub what: &'static str,
}

impl<'a> ParseError<&'a str> for Expect<'a> {
    fn from_error_kind(at: &'a str, _: ErrorKind) -> Self {
        Expect { at, what: "" }
    }
    fn append(_: &'a str, _: ErrorKind, other: Self) -> Self {
        other
    }
    /// Of two failed alternatives, report the one that got further.
    fn or(self, other: Self) -> Self {
        if other.at.len() <= self.at.len() {
            other
        } else {
            self
        }
    }
}

pub(crate) type Res<'a, T> = IResult<&'a str, T, Expect<'a>>;

/// Names what `p` parses, for the error message when it fails without a better name.
pub(crate) fn expect<'a, T>(
    what: &'static str,
    mut p: impl Parser<&'a str, Output = T, Error = Expect<'a>>,
) -> impl FnMut(&'a str) -> Res<'a, T> {
    move |i| {
        p.parse(i).map_err(|e| {
            e.map(|mut x| {
                if x.what.is_empty() {
                    x.what = what;
                }
                x
            })
        })
    }
}

/// `p` with blanks around it.
pub(crate) fn ws<'a, T>(
    p: impl Parser<&'a str, Output = T, Error = Expect<'a>>,
) -> impl Parser<&'a str, Output = T, Error = Expect<'a>> {
    delimited(space0, p, space0)
}

fn is_name_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_'
}

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

pub(crate) fn name(i: &str) -> Res<'_, &str> {
    recognize(pair(take_while1(is_name_start), take_while(is_name_char))).parse(i)
}

fn atom_category(i: &str) -> Res<'_, Category> {
    let (i, base) = expect("a category", name)(i)?;
    let (i, feature) = opt(preceded(
        char('['),
        cut(terminated(
            ws(expect("a feature", name)),
            expect("']'", char(']')),
        )),
    ))
    .parse(i)?;
    Ok((
        i,
        Category::Atom {
            base: base.into(),
            feature: feature.map(Feature::named),
        },
    ))
}

fn primary_category(i: &str) -> Res<'_, Category> {
    alt((
        atom_category,
        delimited(
            ws(char('(')),
            cut(category),
            cut(expect(
                "')' closing the category",
                preceded(space0, char(')')),
            )),
        ),
    ))
    .parse(i)
}

pub(crate) fn category(i: &str) -> Res<'_, Category> {
    let (i, first) = ws(primary_category).parse(i)?;
    let (i, rest) = many0(pair(
        ws(alt((char('/'), char('\\')))),
        cut(expect("a category after the slash", ws(primary_category))),
    ))
    .parse(i)?;
    let category = rest.into_iter().fold(first, |acc, (slash, arg)| {
        if slash == '/' {
            Category::forward(acc, arg)
        } else {
            Category::backward(acc, arg)
        }
    });
    Ok((i, category))
}

fn lambda(i: &str) -> Res<'_, Term> {
    let (i, _) = ws(char('\\')).parse(i)?;
    let (i, vars) = cut(expect("a variable after '\\'", many1(ws(name)))).parse(i)?;
    let (i, _) = cut(expect("'.' after the variables", ws(char('.')))).parse(i)?;
    let (i, body) = cut(expect("the body of the abstraction", term)).parse(i)?;
    let t = vars
        .iter()
        .rev()
        .fold(body, |b, v| Term::Lam((*v).into(), Arc::new(b)));
    Ok((i, t))
}

fn atom_term(i: &str) -> Res<'_, Term> {
    alt((
        map(name, Term::constant),
        map(char('$'), |_| Term::constant("$")),
        delimited(
            char('('),
            cut(term),
            cut(expect("')' closing the term", preceded(space0, char(')')))),
        ),
    ))
    .parse(i)
}

fn app_term(i: &str) -> Res<'_, Term> {
    let (i, head) = ws(atom_term).parse(i)?;
    let (i, arg_lists) = many0(delimited(
        char('('),
        cut(separated_list1(char(','), cut(expect("an argument", term)))),
        cut(expect(
            "')' or ',' in the arguments",
            preceded(space0, char(')')),
        )),
    ))
    .parse(i)?;
    let t = arg_lists.into_iter().flatten().fold(head, Term::app);
    Ok((i, t))
}

pub(crate) fn term(i: &str) -> Res<'_, Term> {
    terminated(alt((lambda, app_term)), space0).parse(i)
}

/// Names bound by an enclosing abstraction become variables.
pub(crate) fn bind(t: &Term, scope: &mut Vec<Arc<str>>) -> Term {
    match t {
        Term::Const(c) if scope.contains(c) => Term::Var(c.clone()),
        Term::Const(_) | Term::Var(_) => t.clone(),
        Term::App(f, a) => Term::App(Arc::new(bind(f, scope)), Arc::new(bind(a, scope))),
        Term::Lam(x, body) => {
            scope.push(x.clone());
            let b = bind(body, scope);
            scope.pop();
            Term::Lam(x.clone(), Arc::new(b))
        }
    }
}

/// Line and column (1-based, in characters) of `rest` within `full`.
pub(crate) fn position(full: &str, rest: &str) -> (usize, usize) {
    let offset = full.len().saturating_sub(rest.len());
    let before = full.get(..offset).unwrap_or(full);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().unwrap_or("").chars().count() + 1;
    (line, column)
}

/// Runs `p` over all of `text`, turning a failure into a [`TextError`] at its place.
pub(crate) fn complete<'a, T>(
    text: &'a str,
    what: &'static str,
    p: impl Parser<&'a str, Output = T, Error = Expect<'a>>,
) -> Result<T, TextError> {
    match all_consuming(ws(p)).parse(text) {
        Ok((_, v)) => Ok(v),
        Err(nom::Err::Error(e) | nom::Err::Failure(e)) => {
            let (line, column) = position(text, e.at);
            let expected = if e.what.is_empty() { what } else { e.what };
            Err(TextError::new(line, column, expected, e.at))
        }
        Err(nom::Err::Incomplete(_)) => Err(TextError::new(1, 1, what, "")),
    }
}

/// Parses a category from its text form: `(S[imp]/PP[to])/NP`.
pub fn parse_category(text: &str) -> Result<Category, TextError> {
    complete(text, "a category", category)
}

/// Parses a lambda term from its text form: `\x y. bring(x, y)`.
pub fn parse_term(text: &str) -> Result<Term, TextError> {
    let raw = complete(text, "a term", term)?;
    Ok(bind(&raw, &mut Vec::new()))
}

/// Parses a lambda term in which the names `free` are variables wherever no abstraction
/// binds them (free variables), as when a term is tested on its own.
pub fn parse_open_term(text: &str, free: &[&str]) -> Result<Term, TextError> {
    let raw = complete(text, "a term", term)?;
    let mut scope: Vec<Arc<str>> = free.iter().map(|f| Arc::from(*f)).collect();
    Ok(bind(&raw, &mut scope))
}

/// A literal string token with blanks around it.
pub(crate) fn sym<'a>(
    s: &'static str,
) -> impl Parser<&'a str, Output = &'a str, Error = Expect<'a>> {
    ws(tag(s))
}
