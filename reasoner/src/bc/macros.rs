//! Macros (`:- macros N -> 4; M -> N + 1; max(#1, #2) -> ...`), each expanded in full
//! once, before any is used, so that using one is a plain substitution of a term without
//! macros (for a macro with parameters, of its arguments for its `#1`, `#2`).
//!
//! A macro is known by its name and its number of parameters, as in Cplus2ASP; it
//! stands for a term, and is replaced as a term: `twice(#1) -> 2 * #1` makes
//! `twice(X + 1)` the term `2 * (X + 1)`, not the text `2 * X + 1`.
//!
//! A macro defined in terms of itself (`N -> N + 1`) would expand for ever, and a chain
//! of macros that each use the next twice (`A -> B + B; B -> C + C; ...`) doubles at
//! every link; both are refused at the macro's name, the one as a cycle, the other when
//! its expansion passes [`MAX_EXPANSION`] terms or nests deeper than [`MAX_DEPTH`]. A
//! use of a macro with parameters is held to the same bounds where it stands.

use super::ast::{MacroDef, Name, Term, TermKind};
use super::source::{BcError, SourceMap, Span};
use super::syntax::MAX_DEPTH;
use std::collections::BTreeMap;

/// The most terms (names, numbers, operations) one macro, or one use of one, may
/// expand into.
pub const MAX_EXPANSION: usize = 10_000;

/// A macro's name and its number of parameters.
type Key = (String, usize);

/// Every macro, expanded.
#[derive(Debug, Default)]
pub(crate) struct Macros {
    done: BTreeMap<Key, Expanded>,
}

#[derive(Debug, Clone)]
struct Expanded {
    params: Vec<String>,
    /// The body without macros; its only parameters are the macro's own.
    body: Term,
    /// How many terms the body holds.
    size: usize,
}

/// The macro a term refers to, if it could be one: a variable or a name alone, or a
/// name with arguments.
fn reference(t: &Term) -> Option<(&str, &[Term])> {
    match &t.kind {
        TermKind::Var(v) => Some((v, &[])),
        TermKind::App(v, args) => Some((v, args)),
        _ => None,
    }
}

/// Why an expansion stopped.
enum Stop {
    /// It passed [`MAX_EXPANSION`] terms.
    TooLarge,
    /// A macro it names is wrong.
    Error(BcError),
}

impl Macros {
    /// Every macro expanded; a macro declared twice means its last definition.
    pub(crate) fn expand(defs: &[MacroDef], sources: &SourceMap) -> Result<Macros, BcError> {
        let mut x = Expander {
            raw: defs
                .iter()
                .map(|d| ((d.name.text.clone(), d.params.len()), d))
                .collect(),
            done: BTreeMap::new(),
            sources,
        };
        for d in defs {
            x.expansion(&(d.name.text.clone(), d.params.len()), &mut Vec::new())?;
        }
        Ok(Macros { done: x.done })
    }

    /// `t` with every use of a macro replaced by its expansion, within
    /// [`MAX_EXPANSION`] terms and [`MAX_DEPTH`] levels.
    pub(crate) fn apply(&self, t: &Term, sources: &SourceMap) -> Result<Term, BcError> {
        if self.done.is_empty() {
            return Ok(t.clone());
        }
        let mut budget = MAX_EXPANSION;
        let out = self
            .replace(t, &mut budget)
            .map_err(|_| BcError::Semantic {
                at: sources.locate(t.span),
                message: format!(
                    "this term expands through macros into more than {MAX_EXPANSION} terms"
                ),
            })?;
        if out.depth() > MAX_DEPTH {
            return Err(BcError::Semantic {
                at: sources.locate(t.span),
                message: format!(
                    "this term expands through macros into a term nested more than {MAX_DEPTH} deep"
                ),
            });
        }
        Ok(out)
    }

    fn replace(&self, t: &Term, budget: &mut usize) -> Result<Term, ()> {
        if let Some((name, args)) = reference(t)
            && let Some(m) = self.done.get(&(name.to_string(), args.len()))
        {
            let args = args
                .iter()
                .map(|a| self.replace(a, budget))
                .collect::<Result<Vec<_>, _>>()?;
            *budget = budget.checked_sub(m.size).ok_or(())?;
            return bind(&m.body, &m.params, &args, t.span, budget);
        }
        *budget = budget.checked_sub(1).ok_or(())?;
        map_children(t, &mut |c| self.replace(c, budget))
    }
}

/// `body` with each parameter replaced by its argument; the result carries `at`, where
/// the macro was used.
fn bind(
    body: &Term,
    params: &[String],
    args: &[Term],
    at: Span,
    budget: &mut usize,
) -> Result<Term, ()> {
    if let TermKind::Param(p) = &body.kind
        && let Some(k) = params.iter().position(|q| q == p)
    {
        *budget = budget.checked_sub(size(&args[k])).ok_or(())?;
        return Ok(args[k].clone());
    }
    let mut t = map_children(body, &mut |c| bind(c, params, args, at, budget))?;
    t.span = at;
    Ok(t)
}

/// How many terms a term holds.
fn size(t: &Term) -> usize {
    match &t.kind {
        TermKind::Var(_) | TermKind::Int(_) | TermKind::Param(_) => 1,
        TermKind::App(_, args) => 1 + args.iter().map(size).sum::<usize>(),
        TermKind::Binary(_, a, b) | TermKind::Range(a, b) => 1 + size(a) + size(b),
        TermKind::Minus(a) | TermKind::Abs(a) => 1 + size(a),
    }
}

/// `t` with `f` applied to each of its immediate parts.
fn map_children<E>(t: &Term, f: &mut dyn FnMut(&Term) -> Result<Term, E>) -> Result<Term, E> {
    let mut sub = |x: &Term| f(x).map(Box::new);
    let kind = match &t.kind {
        TermKind::Var(_) | TermKind::Int(_) | TermKind::Param(_) => t.kind.clone(),
        TermKind::App(name, args) => TermKind::App(
            name.clone(),
            args.iter()
                .map(|a| sub(a).map(|a| *a))
                .collect::<Result<_, _>>()?,
        ),
        TermKind::Binary(op, a, b) => TermKind::Binary(*op, sub(a)?, sub(b)?),
        TermKind::Range(a, b) => TermKind::Range(sub(a)?, sub(b)?),
        TermKind::Minus(a) => TermKind::Minus(sub(a)?),
        TermKind::Abs(a) => TermKind::Abs(sub(a)?),
    };
    Ok(Term { kind, span: t.span })
}

struct Expander<'a> {
    raw: BTreeMap<Key, &'a MacroDef>,
    done: BTreeMap<Key, Expanded>,
    sources: &'a SourceMap,
}

impl<'a> Expander<'a> {
    fn error(&self, at: &Name, message: String) -> BcError {
        BcError::Semantic {
            at: self.sources.locate(at.span),
            message,
        }
    }

    /// The expansion of the macro `key`; `path` holds the macros being expanded that
    /// led here, outermost first.
    fn expansion(&mut self, key: &Key, path: &mut Vec<Key>) -> Result<Expanded, BcError> {
        if let Some(done) = self.done.get(key) {
            return Ok(done.clone());
        }
        let def = self.raw[key];
        if let Some(first) = path.iter().position(|p| p == key) {
            let mut cycle: Vec<&str> = path[first..].iter().map(|k| k.0.as_str()).collect();
            cycle.push(&key.0);
            let outer = self.raw[&path[first]];
            return Err(self.error(
                &outer.name,
                format!(
                    "macro {} is defined in terms of itself: {}",
                    path[first].0,
                    cycle.join(" -> ")
                ),
            ));
        }
        if path.len() >= MAX_DEPTH {
            return Err(self.error(
                &def.name,
                format!("macros may name macros at most {MAX_DEPTH} deep"),
            ));
        }
        let params: Vec<String> = def.params.iter().map(|p| p.text.clone()).collect();
        path.push(key.clone());
        let mut budget = MAX_EXPANSION;
        let expanded = self.substitute(&def.body, &params, path, &mut budget);
        path.pop();
        let body = match expanded {
            Ok(e) => e,
            Err(Stop::Error(e)) => return Err(e),
            Err(Stop::TooLarge) => {
                return Err(self.error(
                    &def.name,
                    format!(
                        "macro {} expands into more than {MAX_EXPANSION} terms",
                        key.0
                    ),
                ));
            }
        };
        if body.depth() > MAX_DEPTH {
            return Err(self.error(
                &def.name,
                format!(
                    "macro {} expands into a term nested more than {MAX_DEPTH} deep",
                    key.0
                ),
            ));
        }
        let done = Expanded {
            params,
            size: MAX_EXPANSION - budget,
            body,
        };
        self.done.insert(key.clone(), done.clone());
        Ok(done)
    }

    /// `t` with every macro it names replaced by its expansion, within `budget` terms;
    /// `params` are the parameters of the macro whose body `t` is part of.
    fn substitute(
        &mut self,
        t: &Term,
        params: &[String],
        path: &mut Vec<Key>,
        budget: &mut usize,
    ) -> Result<Term, Stop> {
        if let TermKind::Param(p) = &t.kind
            && !params.contains(p)
        {
            return Err(Stop::Error(BcError::Semantic {
                at: self.sources.locate(t.span),
                message: format!("{p} is not a parameter of this macro"),
            }));
        }
        if let Some((name, args)) = reference(t) {
            let key = (name.to_string(), args.len());
            if self.raw.contains_key(&key) {
                let m = self.expansion(&key, path).map_err(Stop::Error)?;
                let args = args
                    .iter()
                    .map(|a| self.substitute(a, params, path, budget))
                    .collect::<Result<Vec<_>, _>>()?;
                *budget = budget.checked_sub(m.size).ok_or(Stop::TooLarge)?;
                return bind(&m.body, &m.params, &args, t.span, budget)
                    .map_err(|()| Stop::TooLarge);
            }
        }
        *budget = budget.checked_sub(1).ok_or(Stop::TooLarge)?;
        map_children(t, &mut |c| self.substitute(c, params, path, budget))
    }
}
