//! The nom grammar of BC files in Cplus2ASP's BC mode: directives (`:- sorts`, ...)
//! and laws, into the syntax tree of [`super::ast`].
//!
//! Offsets are taken from pointer differences against the start of the file being
//! parsed, so every node carries a [`Span`] without threading positions by hand.

use super::ast::*;
use super::source::Span;
use nom::branch::alt;
use nom::bytes::complete::{tag, take_while, take_while1};
use nom::character::complete::digit1;
use nom::combinator::{peek, recognize};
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

fn failure(text: &str, e: nom::Err<SyntaxError<'_>>) -> (usize, String) {
    match e {
        nom::Err::Error(e) | nom::Err::Failure(e) => {
            (offset_in(text, e.input), e.expected.into_owned())
        }
        nom::Err::Incomplete(_) => (text.len(), "unexpected end of file".into()),
    }
}

fn offset_in(text: &str, at: &str) -> usize {
    (at.as_ptr() as usize).saturating_sub(text.as_ptr() as usize)
}

pub(crate) fn offset(i: &str) -> usize {
    BASE.with(|b| (i.as_ptr() as usize).saturating_sub(b.get().0))
}

pub(crate) fn span(start: &str, end: &str) -> Span {
    let file = BASE.with(|b| b.get().1);
    Span::new(file, offset(start), offset(end))
}

fn fail<T>(i: &str, expected: impl Into<Cow<'static, str>>) -> R<'_, T> {
    Err(nom::Err::Failure(SyntaxError {
        input: i,
        expected: expected.into(),
    }))
}

fn soft<T>(i: &str, expected: impl Into<Cow<'static, str>>) -> R<'_, T> {
    Err(nom::Err::Error(SyntaxError {
        input: i,
        expected: expected.into(),
    }))
}

/// Whitespace and `%` comments.
pub(crate) fn skip(mut i: &str) -> R<'_, ()> {
    loop {
        let trimmed = i.trim_start();
        if let Some(rest) = trimmed.strip_prefix('%') {
            i = rest.find('\n').map_or("", |n| &rest[n..]);
        } else {
            return Ok((trimmed, ()));
        }
    }
}

/// A token: skips what precedes it.
fn tok<'a>(t: &'static str) -> impl FnMut(&'a str) -> R<'a, &'a str> {
    move |i| {
        let (i, ()) = skip(i)?;
        tag(t).parse(i)
    }
}

/// A token that must come here: a failure that names it.
fn expect<'a>(t: &'static str, what: &'static str) -> impl FnMut(&'a str) -> R<'a, &'a str> {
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

fn var_raw(i: &str) -> R<'_, &str> {
    recognize(pair(
        take_while1(|c: char| c.is_ascii_uppercase() || c == '_'),
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '_'),
    ))
    .parse(i)
}

fn name(i: &str) -> R<'_, Name> {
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

fn var_name(i: &str) -> R<'_, Name> {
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
fn keyword<'a>(k: &'static str) -> impl FnMut(&'a str) -> R<'a, &'a str> {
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

fn peek_keyword(i: &str, k: &str) -> bool {
    match skip(i).and_then(|(i, ())| ident_raw(i)) {
        Ok((_, w)) => w == k,
        Err(_) => false,
    }
}

const CLAUSE_WORDS: &[&str] = &["if", "ifcons", "after", "causes", "where"];

fn item(i: &str) -> R<'_, Item> {
    if let Ok((rest, _)) = tok(":-")(i) {
        return directive(rest);
    }
    let (i, law) = law(i)?;
    Ok((i, Item::Law(Box::new(law))))
}

fn end_of_statement<'a>(what: &'static str) -> impl FnMut(&'a str) -> R<'a, ()> {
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

fn directive(i: &str) -> R<'_, Item> {
    let (i, ()) = skip(i)?;
    let Ok((rest, word)) = ident_raw(i) else {
        return fail(
            i,
            "expected a directive after ':-' (sorts, objects, constants, variables, query, include, macros, initial or focus)",
        );
    };
    let (rest, item) = match word {
        "sorts" => {
            let (r, chains) = list1(rest, sort_chain)?;
            (r, Item::Sorts(chains))
        }
        "objects" => {
            let (r, groups) = list1(rest, object_group)?;
            (r, Item::Objects(groups))
        }
        "constants" => {
            let (r, groups) = list1(rest, constant_group)?;
            (r, Item::Constants(groups))
        }
        "variables" => {
            let (r, groups) = list1(rest, variable_group)?;
            (r, Item::Variables(groups))
        }
        "query" => {
            let (r, items) = list1(rest, query_item)?;
            (
                r,
                Item::Query(Query {
                    items,
                    span: span(i, r),
                }),
            )
        }
        "include" => {
            let (r, files) = list1(rest, quoted)?;
            (r, Item::Include(files))
        }
        "macros" => {
            let (r, macros) = list1(rest, macro_def)?;
            (r, Item::Macros(macros))
        }
        "focus" => {
            let (r, sorts) = list1(rest, |i| match name(i) {
                Ok(x) => Ok(x),
                Err(_) => fail(skip(i)?.0, "expected a sort name"),
            })?;
            (r, Item::Focus(sorts))
        }
        "initial" => {
            let (r, formulas) = list1(rest, |i| {
                formula(i, "expected a literal of the initial state")
            })?;
            (r, Item::Initial(formulas))
        }
        other => {
            return fail(
                i,
                format!(
                    "unknown directive ':- {other}'; expected sorts, objects, constants, variables, query, include, macros, initial or focus"
                ),
            );
        }
    };
    let (rest, ()) = end_of_statement("expected ';' or '.' to end the declaration")(rest)?;
    Ok((rest, item))
}

/// One or more `p` separated by `;`.
fn list1<'a, T>(i: &'a str, mut p: impl FnMut(&'a str) -> R<'a, T>) -> R<'a, Vec<T>> {
    let (mut i, first) = p(i)?;
    let mut out = vec![first];
    while let Ok((rest, _)) = tok(";")(i) {
        let (rest, next) = p(rest)?;
        out.push(next);
        i = rest;
    }
    Ok((i, out))
}

fn sort_chain(i: &str) -> R<'_, Vec<Name>> {
    let Ok((mut i, first)) = name(i) else {
        return fail(skip(i)?.0, "expected a sort name (lower case)");
    };
    let mut chain = vec![first];
    while let Ok((rest, _)) = tok(">>")(i) {
        let Ok((rest, next)) = name(rest) else {
            return fail(skip(rest)?.0, "expected a sort name after '>>'");
        };
        chain.push(next);
        i = rest;
    }
    Ok((i, chain))
}

fn object_group(i: &str) -> R<'_, ObjectGroup> {
    let (mut i, first) = object_term(i)?;
    let mut objects = vec![first];
    while let Ok((rest, _)) = tok(",")(i) {
        let (rest, next) = object_term(rest)?;
        objects.push(next);
        i = rest;
    }
    let (i, _) = expect("::", "expected '::' and the sort of these objects")(i)?;
    let (i, sort) = sort_ref(i)?;
    Ok((i, ObjectGroup { objects, sort }))
}

fn object_term(i: &str) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    if let Ok((rest, n)) = digit_int(i) {
        return Ok((rest, n));
    }
    let Ok((rest, n)) = name(i) else {
        return fail(i, "expected an object name (lower case)");
    };
    let mut args = Vec::new();
    let mut rest = rest;
    if let Ok((r, _)) = tag::<_, _, SyntaxError>("(").parse(rest) {
        let (r, list) = comma_list(r, |i| {
            let (i, low) = expr(i)?;
            if let Ok((r, _)) = tok("..")(i) {
                let (r, high) = expr(r)?;
                let s = low.span.to(high.span);
                return Ok((
                    r,
                    Term {
                        kind: TermKind::Range(Box::new(low), Box::new(high)),
                        span: s,
                    },
                ));
            }
            Ok((i, low))
        })?;
        let (r, _) = expect(")", "expected ')' to close the object's arguments")(r)?;
        args = list;
        rest = r;
    }
    Ok((
        rest,
        Term {
            kind: TermKind::App(n.text, args),
            span: span(i, rest),
        },
    ))
}

fn comma_list<'a, T>(i: &'a str, mut p: impl FnMut(&'a str) -> R<'a, T>) -> R<'a, Vec<T>> {
    let (mut i, first) = p(i)?;
    let mut out = vec![first];
    while let Ok((rest, _)) = tok(",")(i) {
        let (rest, next) = p(rest)?;
        out.push(next);
        i = rest;
    }
    Ok((i, out))
}

fn constant_group(i: &str) -> R<'_, ConstantGroup> {
    let (mut i, first) = signature(i)?;
    let mut constants = vec![first];
    while let Ok((rest, _)) = tok(",")(i) {
        let (rest, next) = signature(rest)?;
        constants.push(next);
        i = rest;
    }
    let (i, _) = expect(
        "::",
        "expected '::' and the kind of these constants (inertialFluent, sdFluent, action, ...)",
    )(i)?;
    let (i, kind) = constant_kind(i)?;
    Ok((i, ConstantGroup { constants, kind }))
}

fn signature(i: &str) -> R<'_, Signature> {
    let Ok((rest, n)) = name(i) else {
        return fail(skip(i)?.0, "expected a constant name (lower case)");
    };
    if let Ok((r, _)) = tag::<_, _, SyntaxError>("(").parse(rest) {
        let (r, args) = comma_list(r, sort_ref)?;
        let (r, _) = expect(")", "expected ')' to close the constant's argument sorts")(r)?;
        return Ok((r, Signature { name: n, args }));
    }
    Ok((
        rest,
        Signature {
            name: n,
            args: vec![],
        },
    ))
}

const KINDS: &[&str] = &[
    "inertialFluent",
    "sdFluent",
    "simpleFluent",
    "rigid",
    "exogenousAction",
    "action",
];

fn constant_kind(i: &str) -> R<'_, ConstantKind> {
    let (i, ()) = skip(i)?;
    if let Ok((rest, n)) = name(i)
        && KINDS.contains(&n.text.as_str())
    {
        if let Ok((r, _)) = tag::<_, _, SyntaxError>("(").parse(rest) {
            let (r, value) = sort_ref(r)?;
            let (r, _) = expect(")", "expected ')' after the value sort")(r)?;
            return Ok((
                r,
                ConstantKind::Kind {
                    kind: n,
                    value: Some(value),
                },
            ));
        }
        return Ok((
            rest,
            ConstantKind::Kind {
                kind: n,
                value: None,
            },
        ));
    }
    let (rest, sort) = sort_ref(i)?;
    Ok((rest, ConstantKind::Sort(sort)))
}

fn sort_ref(i: &str) -> R<'_, SortRef> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut rest, mut sort) = if let Ok((r, n)) = name(i) {
        (r, SortRef::Named(n))
    } else if let Ok((r, low)) = expr(i) {
        let (r, _) = expect("..", "expected '..' in an integer range such as 0..5")(r)?;
        let (r, high) = expr(r)?;
        (
            r,
            SortRef::Range {
                low,
                high,
                span: span(start, r),
            },
        )
    } else {
        return fail(
            i,
            "expected a sort: a name, or an integer range such as 0..5",
        );
    };
    loop {
        if let Ok((r, _)) = tag::<_, _, SyntaxError>("*").parse(rest) {
            sort = SortRef::WithNone(Box::new(sort), span(start, r));
            rest = r;
        } else if let Ok((r, _)) = pair(tok("+"), keyword("none")).parse(rest) {
            sort = SortRef::WithNone(Box::new(sort), span(start, r));
            rest = r;
        } else {
            return Ok((rest, sort));
        }
    }
}

fn variable_group(i: &str) -> R<'_, VariableGroup> {
    let var = |i| match var_name(i) {
        Ok(r) => Ok(r),
        Err(_) => fail(skip(i)?.0, "expected a variable name (upper case)"),
    };
    let (i, variables) = comma_list(i, var)?;
    let (i, _) = expect("::", "expected '::' and the sort of these variables")(i)?;
    let (i, sort) = sort_ref(i)?;
    Ok((i, VariableGroup { variables, sort }))
}

fn query_item(i: &str) -> R<'_, QueryItem> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok((rest, _)) = keyword("label")(i) {
        let (rest, _) = expect("::", "expected '::' after 'label'")(rest)?;
        let (rest, ()) = skip(rest)?;
        let (r, text) = match alt((ident_raw, digit1)).parse(rest) {
            Ok(x) => x,
            Err(_) => return fail(rest, "expected the query's label"),
        };
        return Ok((
            r,
            QueryItem::Label(Name {
                text: text.to_string(),
                span: span(rest, r),
            }),
        ));
    }
    if let Ok((rest, _)) = keyword("maxstep")(i) {
        if let Ok((rest, _)) = tok("::")(rest) {
            let (rest, low) = expr(rest)?;
            if let Ok((r, _)) = tok("..")(rest) {
                let (r, high) = expr(r)?;
                return Ok((
                    r,
                    QueryItem::MaxStep {
                        low,
                        high: Some(high),
                        span: span(start, r),
                    },
                ));
            }
            return Ok((
                rest,
                QueryItem::MaxStep {
                    low,
                    high: None,
                    span: span(start, rest),
                },
            ));
        }
        let (rest, _) = expect(":", "expected ':' or '::' after 'maxstep'")(rest)?;
        let (rest, f) = formula(rest, "expected a formula after 'maxstep:'")?;
        return Ok((
            rest,
            QueryItem::Condition {
                step: QueryStep::MaxStep,
                formula: f,
            },
        ));
    }
    if let Ok((rest, n)) = expr(i)
        && let Ok((rest, _)) = tok(":")(rest)
    {
        let (rest, f) = formula(rest, "expected a formula after the step")?;
        return Ok((
            rest,
            QueryItem::Condition {
                step: QueryStep::At(n),
                formula: f,
            },
        ));
    }
    fail(
        i,
        "expected 'label :: L', 'maxstep :: N' or 'STEP: formula' in the query",
    )
}

fn quoted(i: &str) -> R<'_, Name> {
    let (i, ()) = skip(i)?;
    for q in ['\'', '"'] {
        if let Some(rest) = i.strip_prefix(q) {
            let Some(end) = rest.find(q) else {
                return fail(i, "unterminated file name");
            };
            let r = &rest[end + 1..];
            return Ok((
                r,
                Name {
                    text: rest[..end].to_string(),
                    span: span(i, r),
                },
            ));
        }
    }
    // A bare file name, up to whitespace, ';' or the final '.'.
    let mut end = 0;
    let b = i.as_bytes();
    while end < b.len() {
        let c = b[end] as char;
        if c.is_whitespace() || c == ';' || c == ',' {
            break;
        }
        if c == '.' && (end + 1 >= b.len() || (b[end + 1] as char).is_whitespace()) {
            break;
        }
        end += 1;
    }
    if end == 0 {
        return fail(i, "expected a file name to include");
    }
    let r = &i[end..];
    Ok((
        r,
        Name {
            text: i[..end].to_string(),
            span: span(i, r),
        },
    ))
}

fn macro_def(i: &str) -> R<'_, (Name, Term)> {
    let (i, ()) = skip(i)?;
    let (rest, n) = match alt((var_name, name)).parse(i) {
        Ok(x) => x,
        Err(_) => return fail(i, "expected a macro name"),
    };
    let (rest, _) = expect("->", "expected '->' after the macro name")(rest)?;
    let (rest, t) = expr(rest)?;
    Ok((rest, (n, t)))
}

// ---- formulas and terms ----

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

fn literal(i: &str) -> R<'_, Literal> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Some(rest) = i.strip_prefix('~') {
        let (rest, inner) = match literal(rest) {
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
        let op = if r.starts_with('+') {
            ArithOp::Add
        } else if r.starts_with('-') && !r.starts_with("->") {
            ArithOp::Sub
        } else {
            return Ok((i, lhs));
        };
        let (r, rhs) = match product(&r[1..]) {
            Ok(x) => x,
            Err(_) => return soft(r, "expected a term after the operator"),
        };
        lhs = Term {
            kind: TermKind::Binary(op, Box::new(lhs), Box::new(rhs)),
            span: span(start, r),
        };
        i = r;
    }
}

fn product(i: &str) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (mut i, mut lhs) = factor(i)?;
    loop {
        let (r, ()) = skip(i)?;
        let (op, len) = if r.starts_with('*') {
            (ArithOp::Mul, 1)
        } else if r.starts_with('/') {
            (ArithOp::Div, 1)
        } else if peek_keyword(r, "mod") {
            (ArithOp::Mod, 3)
        } else {
            return Ok((i, lhs));
        };
        let (r, rhs) = match factor(&r[len..]) {
            Ok(x) => x,
            Err(_) => return soft(r, "expected a term after the operator"),
        };
        lhs = Term {
            kind: TermKind::Binary(op, Box::new(lhs), Box::new(rhs)),
            span: span(start, r),
        };
        i = r;
    }
}

fn digit_int(i: &str) -> R<'_, Term> {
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

fn factor(i: &str) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok(r) = digit_int(i) {
        return Ok(r);
    }
    if let Some(rest) = i.strip_prefix('-') {
        let (rest, t) = factor(rest)?;
        return Ok((
            rest,
            Term {
                kind: TermKind::Minus(Box::new(t)),
                span: span(start, rest),
            },
        ));
    }
    if let Some(rest) = i.strip_prefix('(') {
        let (rest, t) = expr(rest)?;
        let (rest, _) = expect(")", "expected ')'")(rest)?;
        return Ok((rest, t));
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
    if let Ok((r, _)) = peek(tag::<_, _, SyntaxError>("(")).parse(rest) {
        let (r, args) = comma_list(&r[1..], |i| match expr(i) {
            Ok(x) => Ok(x),
            Err(_) => fail(skip(i)?.0, "expected an argument"),
        })?;
        let (r, _) = expect(")", "expected ',' or ')' in the arguments")(r)?;
        return Ok((
            r,
            Term {
                kind: TermKind::App(n.to_string(), args),
                span: span(start, r),
            },
        ));
    }
    Ok((
        rest,
        Term {
            kind: TermKind::App(n.to_string(), vec![]),
            span: span(start, rest),
        },
    ))
}

// ---- laws ----

fn law(i: &str) -> R<'_, Law> {
    let (i, ()) = skip(i)?;
    let start = i;
    let (rest, form) = law_form(i)?;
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
struct Clauses {
    if_: Option<Formula>,
    ifcons: Option<Formula>,
    after: Option<Formula>,
}

fn clauses<'a>(mut i: &'a str, allowed: &[&'static str]) -> R<'a, Clauses> {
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
            _ => return Ok((i, c)),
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

fn law_form(i: &str) -> R<'_, LawForm> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok((rest, word)) = ident_raw(i) {
        match word {
            "default" => {
                let (rest, head) = match literal(rest) {
                    Ok(x) => x,
                    Err(_) => return fail(skip(rest)?.0, "expected a literal after 'default'"),
                };
                let (rest, c) = clauses(rest, &["if", "after"])?;
                return Ok((
                    rest,
                    LawForm::Default {
                        head,
                        if_: c.if_,
                        after: c.after,
                    },
                ));
            }
            "inertial" | "exogenous" => {
                let (rest, terms) = comma_list(rest, |i| match expr(i) {
                    Ok(x) => Ok(x),
                    Err(_) => fail(skip(i)?.0, "expected a constant"),
                })?;
                let form = if word == "inertial" {
                    LawForm::Inertial(terms)
                } else {
                    LawForm::Exogenous(terms)
                };
                return Ok((rest, form));
            }
            "noconcurrency" => return Ok((rest, LawForm::NoConcurrency)),
            "nonexecutable" => {
                let (rest, action) = formula(rest, "expected an action after 'nonexecutable'")?;
                let (rest, c) = clauses(rest, &["if"])?;
                return Ok((rest, LawForm::Nonexecutable { action, if_: c.if_ }));
            }
            "impossible" | "constraint" => {
                let (rest, body) = formula(rest, "expected a formula")?;
                let (rest, c) = clauses(rest, &["after"])?;
                let form = if word == "impossible" {
                    LawForm::Impossible {
                        body,
                        after: c.after,
                    }
                } else {
                    LawForm::Constraint {
                        body,
                        after: c.after,
                    }
                };
                return Ok((rest, form));
            }
            "false" if !peek_is_operator(rest) => {
                let head = Head::False(span(start, rest));
                let (rest, c) = clauses(rest, &["if", "ifcons", "after"])?;
                return Ok((
                    rest,
                    LawForm::Basic {
                        head,
                        if_: c.if_,
                        ifcons: c.ifcons,
                        after: c.after,
                    },
                ));
            }
            _ => {}
        }
    }
    let (rest, first) = formula(i, "expected a law or a directive (':- ...')")?;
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

fn peek_is_operator(i: &str) -> bool {
    let i = i.trim_start();
    i.starts_with('=') || i.starts_with("\\=")
}

trait SpanStart {
    fn start_str<'a>(&self, within: &'a str) -> &'a str;
}

impl SpanStart for Span {
    /// The input at this span's start, for error positions, given a slice of the same file
    /// that begins at or before it.
    fn start_str<'a>(&self, within: &'a str) -> &'a str {
        let here = offset(within);
        let skip = (self.start as usize).saturating_sub(here).min(within.len());
        &within[skip..]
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

    #[test]
    fn comments_are_skipped() {
        let it = items("% a comment\nf if g. % trailing\n% last");
        assert_eq!(it.len(), 1);
    }
}
