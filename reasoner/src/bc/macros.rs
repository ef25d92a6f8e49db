//! Macros (`:- macros N -> 4; M -> N + 1.`), each expanded in full once, before any
//! is used, so that using one is a plain substitution of a term without macros.
//!
//! A macro defined in terms of itself (`N -> N + 1`) would expand for ever, and a chain
//! of macros that each use the next twice (`A -> B + B; B -> C + C; ...`) doubles at
//! every link; both are refused at the macro's name, the one as a cycle, the other when
//! its expansion passes [`MAX_EXPANSION`] terms or nests deeper than [`MAX_DEPTH`].

use super::ast::{Name, Term, TermKind};
use super::source::{BcError, SourceMap};
use super::syntax::MAX_DEPTH;
use std::collections::BTreeMap;

/// The most terms (names, numbers, operations) one macro may expand into.
pub const MAX_EXPANSION: usize = 10_000;

/// Every macro expanded, by name; a macro declared twice means its last definition.
pub(crate) fn expand(
    defs: &[(Name, Term)],
    sources: &SourceMap,
) -> Result<BTreeMap<String, Term>, BcError> {
    let mut x = Expander {
        raw: defs
            .iter()
            .map(|(n, t)| (n.text.as_str(), (n, t)))
            .collect(),
        done: BTreeMap::new(),
        sources,
    };
    for (name, _) in defs {
        x.expansion(&name.text, &mut Vec::new())?;
    }
    Ok(x.done.into_iter().map(|(n, (t, _))| (n, t)).collect())
}

/// The name a term refers to a macro by, if it is one: a variable or a name alone.
pub(crate) fn reference(t: &Term) -> Option<&str> {
    match &t.kind {
        TermKind::Var(v) => Some(v),
        TermKind::App(v, args) if args.is_empty() => Some(v),
        _ => None,
    }
}

struct Expander<'a> {
    raw: BTreeMap<&'a str, (&'a Name, &'a Term)>,
    /// Expansions made so far, with how many terms each holds.
    done: BTreeMap<String, (Term, usize)>,
    sources: &'a SourceMap,
}

impl<'a> Expander<'a> {
    fn error(&self, at: &Name, message: String) -> BcError {
        BcError::Semantic {
            at: self.sources.locate(at.span),
            message,
        }
    }

    /// The expansion of the macro `name`; `path` holds the macros being expanded that
    /// led here, outermost first.
    fn expansion(
        &mut self,
        name: &'a str,
        path: &mut Vec<&'a str>,
    ) -> Result<(Term, usize), BcError> {
        if let Some(done) = self.done.get(name) {
            return Ok(done.clone());
        }
        let (n, t) = self.raw[name];
        if let Some(first) = path.iter().position(|p| *p == name) {
            let mut cycle = path[first..].to_vec();
            cycle.push(name);
            let (outer, _) = self.raw[path[first]];
            return Err(self.error(
                outer,
                format!(
                    "macro {} is defined in terms of itself: {}",
                    path[first],
                    cycle.join(" -> ")
                ),
            ));
        }
        if path.len() >= MAX_DEPTH {
            return Err(self.error(
                n,
                format!("macros may name macros at most {MAX_DEPTH} deep"),
            ));
        }
        path.push(name);
        let mut budget = MAX_EXPANSION;
        let expanded = self.substitute(t, path, &mut budget);
        path.pop();
        let expanded = match expanded {
            Ok(e) => e,
            Err(Stop::Error(e)) => return Err(e),
            Err(Stop::TooLarge) => {
                return Err(self.error(
                    n,
                    format!("macro {name} expands into more than {MAX_EXPANSION} terms"),
                ));
            }
        };
        if expanded.depth() > MAX_DEPTH {
            return Err(self.error(
                n,
                format!("macro {name} expands into a term nested more than {MAX_DEPTH} deep"),
            ));
        }
        let size = MAX_EXPANSION - budget;
        self.done.insert(name.to_string(), (expanded.clone(), size));
        Ok((expanded, size))
    }

    /// `t` with every macro it names replaced by its expansion, within `budget` terms.
    fn substitute(
        &mut self,
        t: &'a Term,
        path: &mut Vec<&'a str>,
        budget: &mut usize,
    ) -> Result<Term, Stop> {
        if let Some(name) = reference(t).filter(|n| self.raw.contains_key(n)) {
            let (expanded, size) = self.expansion(name, path).map_err(Stop::Error)?;
            *budget = budget.checked_sub(size).ok_or(Stop::TooLarge)?;
            return Ok(expanded);
        }
        *budget = budget.checked_sub(1).ok_or(Stop::TooLarge)?;
        let mut sub = |x: &'a Term| self.substitute(x, path, budget).map(Box::new);
        let kind = match &t.kind {
            TermKind::Var(_) | TermKind::Int(_) => t.kind.clone(),
            TermKind::App(f, args) => TermKind::App(
                f.clone(),
                args.iter()
                    .map(|a| sub(a).map(|a| *a))
                    .collect::<Result<_, _>>()?,
            ),
            TermKind::Binary(op, a, b) => TermKind::Binary(*op, sub(a)?, sub(b)?),
            TermKind::Range(a, b) => TermKind::Range(sub(a)?, sub(b)?),
            TermKind::Minus(a) => TermKind::Minus(sub(a)?),
        };
        Ok(Term { kind, span: t.span })
    }
}

/// Why an expansion stopped.
enum Stop {
    /// It passed [`MAX_EXPANSION`] terms.
    TooLarge,
    /// A macro it names is wrong.
    Error(BcError),
}
