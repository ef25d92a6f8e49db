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
//!
//! Neither a category nor a term may nest deeper than [`MAX_DEPTH`]: parentheses,
//! slashes, arguments and abstractions each count a level. The parser and everything
//! that walks a category or a term recurse once a level, so a line of ten thousand
//! `(` would otherwise exhaust the stack; the deepest entry of the lexicon nests 4.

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
use std::cell::Cell;
use std::sync::Arc;

/// The deepest a category or a term may nest (see [`Category::depth`] and
/// [`Term::depth`]), and the most parentheses and abstractions the parser opens inside
/// one another.
pub const MAX_DEPTH: usize = 32;

/// What a text nested too deeply is told it should have been.
const TOO_DEEP: &str =
    "at most 32 levels of nesting (parentheses, slashes, arguments, abstractions)";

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

thread_local! {
    /// How many [`deeper`] parsers are running on this thread, one inside another.
    static NESTING: Cell<usize> = const { Cell::new(0) };
}

/// `p` one level deeper: past [`MAX_DEPTH`] levels it fails where it stands instead of
/// recursing on, so that no nesting in a text can exhaust the stack.
fn deeper<'a, T>(
    mut p: impl Parser<&'a str, Output = T, Error = Expect<'a>>,
) -> impl FnMut(&'a str) -> Res<'a, T> {
    struct Level;
    impl Drop for Level {
        fn drop(&mut self) {
            NESTING.with(|n| n.set(n.get().saturating_sub(1)));
        }
    }
    move |i| {
        let depth = NESTING.with(|n| {
            n.set(n.get() + 1);
            n.get()
        });
        let _level = Level;
        if depth > MAX_DEPTH {
            return too_deep(i);
        }
        p.parse(i)
    }
}

fn too_deep<T>(at: &str) -> Res<'_, T> {
    Err(nom::Err::Failure(Expect { at, what: TOO_DEEP }))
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
            cut(deeper(category)),
            cut(expect(
                "')' closing the category",
                preceded(space0, char(')')),
            )),
        ),
    ))
    .parse(i)
}

pub(crate) fn category(i: &str) -> Res<'_, Category> {
    let (mut i, mut category) = ws(primary_category).parse(i)?;
    loop {
        let Ok((rest, slash)) = ws(alt((char::<_, Expect>('/'), char('\\')))).parse(i) else {
            return Ok((i, category));
        };
        let (rest, arg) =
            cut(expect("a category after the slash", ws(primary_category))).parse(rest)?;
        category = if slash == '/' {
            Category::forward(category, arg)
        } else {
            Category::backward(category, arg)
        };
        if category.depth() > MAX_DEPTH {
            return too_deep(i);
        }
        i = rest;
    }
}

fn lambda(i: &str) -> Res<'_, Term> {
    let (i, _) = ws(char('\\')).parse(i)?;
    let (i, vars) = cut(expect("a variable after '\\'", many1(ws(name)))).parse(i)?;
    if vars.len() > MAX_DEPTH {
        return too_deep(i);
    }
    let (i, _) = cut(expect("'.' after the variables", ws(char('.')))).parse(i)?;
    let (rest, body) = cut(expect("the body of the abstraction", deeper(term))).parse(i)?;
    if vars.len() + body.depth() > MAX_DEPTH {
        return too_deep(i);
    }
    let t = vars
        .iter()
        .rev()
        .fold(body, |b, v| Term::Lam((*v).into(), Arc::new(b)));
    Ok((rest, t))
}

fn atom_term(i: &str) -> Res<'_, Term> {
    alt((
        map(name, Term::constant),
        map(char('$'), |_| Term::constant("$")),
        delimited(
            char('('),
            cut(deeper(term)),
            cut(expect("')' closing the term", preceded(space0, char(')')))),
        ),
    ))
    .parse(i)
}

fn app_term(i: &str) -> Res<'_, Term> {
    let (i, head) = ws(atom_term).parse(i)?;
    let (rest, arg_lists) = many0(delimited(
        char('('),
        cut(separated_list1(
            char(','),
            cut(expect("an argument", deeper(term))),
        )),
        cut(expect(
            "')' or ',' in the arguments",
            preceded(space0, char(')')),
        )),
    ))
    .parse(i)?;
    // Each argument is a level of application: count them before building the term.
    if arg_lists.iter().map(Vec::len).sum::<usize>() > MAX_DEPTH {
        return too_deep(i);
    }
    let t = arg_lists.into_iter().flatten().fold(head, Term::app);
    if t.depth() > MAX_DEPTH {
        return too_deep(i);
    }
    Ok((rest, t))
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
