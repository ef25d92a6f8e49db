//! From the syntax tree to a checked [`Description`]: every name resolved, every
//! argument of the right sort, every law brought into one normal form, and every
//! mistake reported with its position and, for a misspelt name, a suggestion.
//!
//! The stages, each in a file of its own, run in the order [`check`] calls them:
//! `sorts` (the hierarchy, ranges, integers), `declare` (objects, constants,
//! variables), `terms` (terms and literals, each name resolved), `laws` (every law in
//! normal form) and `queries`.

mod cases;
mod declare;
mod formulas;
mod laws;
mod queries;
mod sorts;
mod terms;

use super::ast::{self, CompareOp, ConstantKind, Item, LawForm, Literal, SortRef, TermKind};
use super::macros::Macros;
use super::model::*;
use super::source::{BcError, SourceMap, Span};
use crate::asp::Term;
use std::collections::{BTreeMap, BTreeSet};

/// Sort and predicate names the translation uses itself.
const RESERVED: &[&str] = &[
    "h",
    "occ",
    "r",
    "query",
    "goal",
    "init",
    "initnot",
    "planned",
    "step",
    "act",
    "rig",
    "rig_value",
    "fl_bool",
    "fl_multi",
    "fl_value",
    "fl_regular",
    "fl_inertial",
    "fl_some",
    "fixing",
    "refute",
    "goal_fails",
    // Cplus2ASP's keywords of arithmetic.
    "abs",
    "mod",
];

pub fn check(items: Vec<Item>, sources: SourceMap) -> Result<Description, BcError> {
    let mut c = Checker {
        d: Description {
            sorts: vec![Sort {
                name: "boolean".into(),
                pred: "boolean".into(),
                parents: vec![],
                children: vec![],
                objects: vec![],
                builtin: Some(Builtin::Boolean),
                span: None,
            }],
            sort_index: BTreeMap::from([("boolean".to_string(), 0)]),
            constants: vec![],
            const_index: BTreeMap::new(),
            variables: BTreeMap::new(),
            laws: vec![],
            queries: vec![],
            initial: vec![],
            noconcurrency: false,
            focus: vec![],
            roles: vec![],
            show: vec![],
            boolean: 0,
            sources,
        },
        macros: Macros::default(),
        standalone: BTreeMap::new(),
        edges: BTreeMap::new(),
        values: 0,
        declared: BTreeSet::new(),
        pending: BTreeMap::new(),
        unlabelled: 0,
        fresh: std::cell::Cell::new(0),
    };
    let mut macros = Vec::new();
    for item in &items {
        match item {
            Item::Macros(ms) => macros.extend(ms.iter().cloned()),
            Item::Sorts(chains) => c.sorts(chains)?,
            _ => {}
        }
    }
    c.acyclic()?;
    c.macros = Macros::expand(&macros, &c.d.sources)?;
    // An object may be declared over a variable (`blk(I) :: block`), before the
    // variables are checked.
    for item in &items {
        if let Item::Variables(groups) = item {
            for g in groups {
                for v in &g.variables {
                    c.pending
                        .entry(v.text.clone())
                        .or_insert_with(|| g.sort.clone());
                }
            }
        }
    }
    for item in &items {
        if let Item::Objects(groups) = item {
            c.objects(groups)?;
        }
    }
    for item in &items {
        match item {
            Item::Constants(groups) => c.constants(groups)?,
            Item::Variables(groups) => c.variables(groups)?,
            _ => {}
        }
    }
    for item in items {
        c.item(item)?;
    }
    Ok(c.d)
}

impl Checker {
    /// A law, a query or a directive of the last stage, after every declaration.
    fn item(&mut self, item: Item) -> Result<(), BcError> {
        match item {
            Item::Law(law) => self.law(*law)?,
            Item::Query(q) => self.query(q)?,
            Item::Focus(names) => {
                for n in names {
                    let id = self.sort_ref(&SortRef::Named(n))?;
                    self.d.focus.push(id);
                }
            }
            Item::Show { hide, atoms, .. } => self.show(hide, atoms)?,
            Item::Roles(roles) => {
                for (name, role) in roles {
                    self.d.roles.push(crate::bc::model::RoleDecl {
                        name: name.text,
                        role: role.text,
                        span: name.span,
                    });
                }
            }
            Item::Initial(formulas) => {
                for f in formulas {
                    let cond = self.conditions(&f, "the initial state")?;
                    self.d.initial.push(cond);
                }
            }
            _ => {}
        }
        Ok(())
    }
}

struct Checker {
    d: Description,
    /// Every macro, expanded.
    macros: Macros,
    /// Sorts declared on their own (`:- sorts drink.`), with where.
    standalone: BTreeMap<String, Span>,
    /// Each link of the sort hierarchy (parent, child), with where the child was named.
    edges: BTreeMap<(SortId, SortId), Span>,
    /// How many objects and values of integer ranges are declared so far.
    values: usize,
    /// Each object with the sort it was declared in.
    declared: BTreeSet<(SortId, Term)>,
    /// The sort of each variable as declared, for objects declared over variables.
    pending: BTreeMap<String, SortRef>,
    /// How many queries without a label came so far.
    unlabelled: usize,
    /// How many variables of its own the checker has made.
    fresh: std::cell::Cell<usize>,
}

/// The most objects and values of integer ranges a description may declare in all.
/// The translation writes a fact for each and clingo grounds every constant over them,
/// so a range such as `0..9000000000` would never be done; the paper's home declares
/// some forty, a home ten times larger some hundreds.
pub const MAX_VALUES: usize = 100_000;

/// The variables a law uses, with their sorts, and the guards it needs.
#[derive(Default)]
struct Scope {
    vars: BTreeMap<String, SortId>,
    guards: BTreeSet<(Term, SortId)>,
    /// Variables of the checker's own making (`X'1` for a quantified `X`, `V'2` for the
    /// value of a compared constant), with their sorts. A `'` keeps them apart from
    /// the variables a description can write, and clingo reads it.
    locals: BTreeMap<String, SortId>,
    /// The quantified variables in force, innermost last: the name written, the name
    /// made.
    renames: Vec<(String, String)>,
}

impl Scope {
    /// The name a variable written `v` stands for here.
    fn renamed(&self, v: &str) -> String {
        self.renames
            .iter()
            .rev()
            .find(|(from, _)| from == v)
            .map_or_else(|| v.to_string(), |(_, to)| to.clone())
    }
}

impl Checker {
    fn err(&self, span: Span, message: impl Into<String>) -> BcError {
        BcError::Semantic {
            at: self.d.sources.locate(span),
            message: message.into(),
        }
    }

    fn unknown(
        &self,
        span: Span,
        what: &str,
        name: &str,
        candidates: impl IntoIterator<Item = String>,
    ) -> BcError {
        match suggest(name, candidates) {
            Some(s) => self.err(span, format!("unknown {what} {name}; did you mean {s}?")),
            None => self.err(span, format!("unknown {what} {name}")),
        }
    }
}

fn signed(n: i64) -> String {
    if n < 0 {
        format!("m{}", -n)
    } else {
        n.to_string()
    }
}

/// The opposite of a literal.
pub fn negate(l: Lit) -> Lit {
    match l {
        Lit::Holds(mut h) => {
            h.equal = !h.equal;
            Lit::Holds(h)
        }
        Lit::Compare(op, a, b) => {
            let op = match op {
                CompareOp::Eq => CompareOp::Ne,
                CompareOp::Ne => CompareOp::Eq,
                CompareOp::Lt => CompareOp::Ge,
                CompareOp::Le => CompareOp::Gt,
                CompareOp::Gt => CompareOp::Le,
                CompareOp::Ge => CompareOp::Lt,
            };
            Lit::Compare(op, a, b)
        }
    }
}

/// The closest candidate by edit distance, if it is close enough to be a likely typo.
pub fn suggest(name: &str, candidates: impl IntoIterator<Item = String>) -> Option<String> {
    let limit = (name.chars().count() / 3).clamp(1, 3);
    candidates
        .into_iter()
        .filter(|c| c != name)
        .map(|c| (edit_distance(name, &c), c))
        .filter(|(d, _)| *d <= limit)
        .min()
        .map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut cur = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let sub = prev[j - 1] + usize::from(a[i - 1] != b[j - 1]);
            cur[j] = sub.min(prev[j] + 1).min(cur[j - 1] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_find_near_misses_only() {
        let names = || ["believeobjloc", "believeplat", "roboloc"].map(String::from);
        assert_eq!(
            suggest("believeobjlc", names()).as_deref(),
            Some("believeobjloc")
        );
        assert_eq!(suggest("xyz", names()), None);
    }
}
