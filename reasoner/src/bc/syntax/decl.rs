//! The directives of a BC file: `:- sorts`, `:- objects`, `:- constants`, `:- variables`,
//! `:- query`, `:- include`, `:- macros`, and steward's `:- initial`, `:- focus` and
//! `:- roles`.

use super::foreign;
use super::formula::formula;
use super::term::expr;
use super::*;
use crate::bc::ast::*;
use nom::Parser;
use nom::branch::alt;
use nom::bytes::complete::tag;
use nom::sequence::pair;

pub(super) fn directive(i: Cursor<'_>) -> R<'_, Item> {
    let (i, ()) = skip(i)?;
    let Ok((rest, word)) = ident_raw(i) else {
        return fail(
            i,
            "expected a directive after ':-' (sorts, objects, constants, variables, query, include, macros, show, hide, initial, focus or roles)",
        );
    };
    if let Some(message) = foreign::directive(word, rest) {
        return fail(i, message);
    }
    let (rest, item) = match word {
        "show" | "hide" => show(i, rest, word == "hide")?,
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
        "roles" => {
            let (r, roles) = list1(rest, role_decl)?;
            (r, Item::Roles(roles))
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
                    "unknown directive ':- {other}'; expected sorts, objects, constants, variables, query, include, macros, show, hide, initial, focus or roles"
                ),
            );
        }
    };
    let (rest, ()) = end_of_statement("expected ';' or '.' to end the declaration")(rest)?;
    Ok((rest, item))
}

/// `goto :: moveto`: a constant or object of the laws, and the role it plays.
fn role_decl(i: Cursor<'_>) -> R<'_, (Name, Name)> {
    let Ok((i, what)) = name(i) else {
        return fail(
            skip(i)?.0,
            "expected the name of an action, fluent or object",
        );
    };
    let Ok((i, _)) = tok("::")(i) else {
        return fail(skip(i)?.0, "expected '::' and the role it plays");
    };
    let Ok((i, role)) = name(i) else {
        return fail(skip(i)?.0, "expected a role, such as moveto or roboloc");
    };
    Ok((i, (what, role)))
}

pub(super) fn sort_chain(i: Cursor<'_>) -> R<'_, Vec<Name>> {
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

pub(super) fn object_group(i: Cursor<'_>) -> R<'_, ObjectGroup> {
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

/// An object of a declaration: `b1`, `blk(1..N)`, `pos(block)` (one a block),
/// `blk(I)` (one a value of I), an integer, or a range of integers `0..N`.
pub(super) fn object_term(i: Cursor<'_>) -> R<'_, Term> {
    let (i, ()) = skip(i)?;
    if let Ok((rest, n)) = name(i)
        && !rest.starts_with('(')
        && tok("..")(rest).is_err()
    {
        return Ok((
            rest,
            Term {
                kind: TermKind::App(n.text, vec![]),
                span: n.span,
            },
        ));
    }
    if let Ok((rest, n)) = name(i)
        && let Some(r) = rest.strip_prefix('(')
    {
        let (r, args) = comma_list(r, range_or_term)?;
        let (r, _) = expect(")", "expected ')' to close the object's arguments")(r)?;
        return Ok((
            r,
            Term {
                kind: TermKind::App(n.text, args),
                span: span(i, r),
            },
        ));
    }
    match range_or_term(i) {
        Ok(x) => Ok(x),
        Err(e) if is_too_deep(&e) => Err(e),
        Err(_) => fail(
            i,
            "expected an object: a name (lower case), an integer or a range such as 0..5",
        ),
    }
}

/// `low..high`, or a term alone.
fn range_or_term(i: Cursor<'_>) -> R<'_, Term> {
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
}

pub(super) fn constant_group(i: Cursor<'_>) -> R<'_, ConstantGroup> {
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

pub(super) fn signature(i: Cursor<'_>) -> R<'_, Signature> {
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

pub(super) const KINDS: &[&str] = &[
    "inertialFluent",
    "sdFluent",
    "simpleFluent",
    "rigid",
    "exogenousAction",
    "action",
];

pub(super) fn constant_kind(i: Cursor<'_>) -> R<'_, ConstantKind> {
    let (i, ()) = skip(i)?;
    if let Ok((_, word)) = ident_raw(i)
        && let Some(message) = foreign::constant_kind(word)
    {
        return fail(i, message);
    }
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

pub(super) fn sort_ref(i: Cursor<'_>) -> R<'_, SortRef> {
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
    let with_none = tag::<_, _, SyntaxError>("*")
        .parse(rest)
        .or_else(|_| pair(tok("+"), keyword("none")).map(|(p, _)| p).parse(rest));
    if let Ok((r, _)) = with_none {
        sort = SortRef::WithNone(Box::new(sort), span(start, r));
        rest = r;
        // `none` is added once: `plane**` would only name the same sort again.
        let (at, ()) = skip(rest)?;
        if at.starts_with('*') || pair(tok("+"), keyword("none")).parse(at).is_ok() {
            return fail(at, "'none' is already added to this sort");
        }
    }
    Ok((rest, sort))
}

pub(super) fn variable_group(i: Cursor<'_>) -> R<'_, VariableGroup> {
    let var = |i| match var_name(i) {
        Ok(r) => Ok(r),
        Err(_) => fail(skip(i)?.0, "expected a variable name (upper case)"),
    };
    let (i, variables) = comma_list(i, var)?;
    let (i, _) = expect("::", "expected '::' and the sort of these variables")(i)?;
    let (i, sort) = sort_ref(i)?;
    Ok((i, VariableGroup { variables, sort }))
}

pub(super) fn query_item(i: Cursor<'_>) -> R<'_, QueryItem> {
    let (i, ()) = skip(i)?;
    let start = i;
    if let Ok((rest, _)) = keyword("label")(i) {
        let (rest, _) = expect("::", "expected '::' after 'label'")(rest)?;
        let (rest, ()) = skip(rest)?;
        let (r, text) = match alt((ident_raw, digits_raw)).parse(rest) {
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
            let (rest, high) = match tok("..")(rest) {
                Ok((r, _)) => match keyword("infinity")(r) {
                    Ok((r, _)) => (r, StepBound::Infinity),
                    Err(_) => {
                        let (r, high) = expr(r)?;
                        (r, StepBound::To(high))
                    }
                },
                Err(_) => (rest, StepBound::Exactly),
            };
            return Ok((
                rest,
                QueryItem::MaxStep {
                    low,
                    high,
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

pub(super) fn quoted(i: Cursor<'_>) -> R<'_, Name> {
    let (i, ()) = skip(i)?;
    for q in ['\'', '"'] {
        if let Some(rest) = i.strip_prefix(q) {
            let Some(end) = rest.find(q) else {
                return fail(i, "unterminated file name");
            };
            let r = rest.advance(end + 1);
            return Ok((
                r,
                Name {
                    text: rest[..end].to_string(),
                    span: span(i, r),
                },
            ));
        }
    }
    // A bare file name, up to whitespace, ';' or the final '.', read by characters:
    // read by bytes, the last byte of 'Ѕ' (0x85) passed for a line break and the name
    // was cut inside the character.
    let mut end = i.len();
    let mut chars = i.char_indices().peekable();
    while let Some((k, c)) = chars.next() {
        let last_period = c == '.' && chars.peek().is_none_or(|(_, next)| next.is_whitespace());
        if c.is_whitespace() || c == ';' || c == ',' || last_period {
            end = k;
            break;
        }
    }
    if end == 0 {
        return fail(i, "expected a file name to include");
    }
    let r = i.advance(end);
    Ok((
        r,
        Name {
            text: i[..end].to_string(),
            span: span(i, r),
        },
    ))
}

pub(super) fn macro_def(i: Cursor<'_>) -> R<'_, MacroDef> {
    let (i, ()) = skip(i)?;
    let (rest, name) = match alt((var_name, name)).parse(i) {
        Ok(x) => x,
        Err(_) => return fail(i, "expected a macro name"),
    };
    let mut params = Vec::new();
    let mut rest = rest;
    if let Some(r) = rest.strip_prefix('(') {
        let (r, list) = comma_list(r, macro_param)?;
        let (r, _) = expect(")", "expected ',' or ')' after the macro's parameters")(r)?;
        params = list;
        rest = r;
    }
    let (rest, _) = expect("->", "expected '->' after the macro name")(rest)?;
    let (rest, body) = expr(rest)?;
    Ok((rest, MacroDef { name, params, body }))
}

/// `#1` or `#name`, with its `#`.
fn macro_param(i: Cursor<'_>) -> R<'_, Name> {
    let (i, ()) = skip(i)?;
    let Some(after) = i.strip_prefix('#') else {
        return fail(i, "expected a macro parameter such as #1");
    };
    let (rest, _) = match alt((digits_raw, ident_raw)).parse(after) {
        Ok(x) => x,
        Err(_) => return fail(i, "expected a macro parameter such as #1"),
    };
    Ok((
        rest,
        Name {
            text: i.up_to(rest).to_string(),
            span: span(i, rest),
        },
    ))
}

/// `:- show c, d(X); e = v.` or `:- hide all.`, after the word.
fn show<'a>(start: Cursor<'a>, i: Cursor<'a>, hide: bool) -> R<'a, Item> {
    if let Ok((r, _)) = keyword("all")(i) {
        let item = Item::Show {
            hide,
            atoms: None,
            span: span(start, r),
        };
        return Ok((r, item));
    }
    let mut atoms = Vec::new();
    let mut rest = i;
    loop {
        let (r, l) = match super::term::literal(rest) {
            Ok(x) => x,
            Err(e) if is_too_deep(&e) => return Err(e),
            Err(_) => {
                return fail(
                    skip(rest)?.0,
                    "expected what to show or hide: all, or constants such as c, d(X), ~e, f = v",
                );
            }
        };
        atoms.push(l);
        match alt((tok(","), tok(";"))).parse(r) {
            Ok((r, _)) => rest = r,
            Err(_) => {
                let item = Item::Show {
                    hide,
                    atoms: Some(atoms),
                    span: span(start, r),
                };
                return Ok((r, item));
            }
        }
    }
}
