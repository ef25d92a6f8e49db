//! A checked BC description: sorts with their objects, constants with their kinds and
//! value sorts, and laws in one normal form that the translation reads.

use super::source::{SourceMap, Span};
use crate::asp::{CompareOp, Term};
use std::collections::{BTreeMap, BTreeSet};

pub type SortId = usize;
pub type ConstId = usize;

#[derive(Debug, Clone)]
pub struct Sort {
    pub name: String,
    /// The predicate that holds of this sort's objects in the ASP translation.
    pub pred: String,
    pub parents: Vec<SortId>,
    pub children: Vec<SortId>,
    /// Objects declared directly in this sort (not in its subsorts).
    pub objects: Vec<Term>,
    pub builtin: Option<Builtin>,
    pub span: Option<Span>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Builtin {
    Boolean,
    Range(i64, i64),
    /// A sort with the object `none` added (`plane+none`).
    WithNone(SortId),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ConstKind {
    InertialFluent,
    SimpleFluent,
    SdFluent,
    Rigid,
    Action,
}

impl ConstKind {
    pub fn is_fluent(self) -> bool {
        matches!(
            self,
            ConstKind::InertialFluent | ConstKind::SimpleFluent | ConstKind::SdFluent
        )
    }

    /// Regular fluents get a free initial value; statically determined ones do not.
    pub fn is_regular(self) -> bool {
        matches!(self, ConstKind::InertialFluent | ConstKind::SimpleFluent)
    }

    pub fn word(self) -> &'static str {
        match self {
            ConstKind::InertialFluent => "inertialFluent",
            ConstKind::SimpleFluent => "simpleFluent",
            ConstKind::SdFluent => "sdFluent",
            ConstKind::Rigid => "rigid",
            ConstKind::Action => "action",
        }
    }
}

#[derive(Debug, Clone)]
pub struct Constant {
    pub name: String,
    pub args: Vec<SortId>,
    pub kind: ConstKind,
    pub value: SortId,
    pub span: Span,
}

impl Constant {
    pub fn is_boolean(&self, d: &Description) -> bool {
        self.value == d.boolean
    }
}

/// `c(args) = value` when `equal`, else `c(args) \= value`.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Holds {
    pub constant: ConstId,
    pub args: Vec<Term>,
    pub value: Term,
    pub equal: bool,
}

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Lit {
    Holds(Holds),
    Compare(CompareOp, Term, Term),
}

/// Every law in one normal form, as in Lee, Lifschitz and Yang:
/// `head if body ifcons cons after after`. Static when `after` is empty and the law is not
/// `dynamic`; `choice` makes it a default (`{head} :- ...`); a head of `None` is `false`.
#[derive(Debug, Clone)]
pub struct Law {
    pub head: Option<Holds>,
    pub body: Vec<Lit>,
    pub ifcons: Vec<Lit>,
    pub after: Vec<Lit>,
    pub dynamic: bool,
    pub choice: bool,
    /// The sort of every variable of the law, declared or implied.
    pub vars: BTreeMap<String, SortId>,
    /// Extra sort guards: a variable where it fills a narrower argument sort, an object
    /// term with variables (`blk(I)`), arithmetic in a head's value or arguments.
    pub guards: BTreeSet<(Term, SortId)>,
    pub span: Span,
}

/// A query: a label, the horizon range, and conditions at given steps.
#[derive(Debug, Clone)]
pub struct Query {
    pub label: String,
    pub min_step: u32,
    pub max_step: Option<u32>,
    /// Conditions at a fixed step (`0: F`); each literal must hold for all values of its
    /// variables.
    pub at: Vec<(u32, Conditions)>,
    pub at_end: Vec<Conditions>,
    pub span: Span,
}

/// Literals that hold for every value of their variables.
#[derive(Debug, Clone)]
pub struct Conditions {
    pub lits: Vec<Lit>,
    pub vars: BTreeMap<String, SortId>,
    pub guards: BTreeSet<(Term, SortId)>,
}

/// A `:- show` or `:- hide` of what a plan shows.
#[derive(Debug, Clone)]
pub struct ShowRule {
    pub show: bool,
    /// `None` for `all`.
    pub pattern: Option<ShowPattern>,
}

/// The atoms a show rule names: a constant, its arguments (variables match any object
/// of their sort), and its value when the rule gives one.
#[derive(Debug, Clone)]
pub struct ShowPattern {
    pub constant: String,
    pub args: Vec<Term>,
    pub value: Option<Term>,
    pub vars: BTreeMap<String, SortId>,
}

/// `name :: role` in `:- roles`, as written; the executive checks it.
#[derive(Debug, Clone, PartialEq)]
pub struct RoleDecl {
    pub name: String,
    pub role: String,
    pub span: Span,
}

#[derive(Debug, Clone)]
pub struct Description {
    pub sorts: Vec<Sort>,
    pub sort_index: BTreeMap<String, SortId>,
    pub constants: Vec<Constant>,
    pub const_index: BTreeMap<(String, usize), ConstId>,
    pub variables: BTreeMap<String, (SortId, Span)>,
    pub laws: Vec<Law>,
    pub queries: Vec<Query>,
    /// The literals of `:- initial` (a steward extension), each for all values.
    pub initial: Vec<Conditions>,
    pub noconcurrency: bool,
    /// The sorts of `:- focus`.
    pub focus: Vec<SortId>,
    /// `:- roles`: which name plays which of the executive's roles, in order.
    pub roles: Vec<RoleDecl>,
    /// `:- show` and `:- hide`, in order.
    pub show: Vec<ShowRule>,
    pub boolean: SortId,
    pub sources: SourceMap,
}

impl Description {
    pub fn sort(&self, name: &str) -> Option<SortId> {
        self.sort_index.get(name).copied()
    }

    pub fn constant(&self, name: &str, arity: usize) -> Option<&Constant> {
        self.const_index
            .get(&(name.to_string(), arity))
            .map(|&c| &self.constants[c])
    }

    /// Every object of a sort, its subsorts' included, each once, in declaration order.
    pub fn objects(&self, sort: SortId) -> Vec<Term> {
        // Depth first without recursion, each sort once: a hierarchy of many levels, or
        // of many paths to one sort, is walked in linear time on any stack.
        enum Next {
            Sort(SortId),
            Object(Term),
        }
        let mut out = Vec::new();
        let mut seen = BTreeSet::new();
        let mut visited = BTreeSet::new();
        let mut stack = vec![Next::Sort(sort)];
        while let Some(next) = stack.pop() {
            let id = match next {
                Next::Object(o) => {
                    if seen.insert(o.clone()) {
                        out.push(o);
                    }
                    continue;
                }
                Next::Sort(id) => id,
            };
            if !visited.insert(id) {
                continue;
            }
            // What comes first is pushed last: the built-in values, the sort's own
            // objects, then its subsorts'.
            let s = &self.sorts[id];
            stack.extend(s.children.iter().rev().map(|&c| Next::Sort(c)));
            stack.extend(s.objects.iter().rev().cloned().map(Next::Object));
            match &s.builtin {
                Some(Builtin::Boolean) => {
                    stack.extend(["false", "true"].map(|v| Next::Object(Term::sym(v))));
                }
                Some(Builtin::Range(lo, hi)) => {
                    stack.extend((*lo..=*hi).rev().map(|n| Next::Object(Term::Int(n))));
                }
                Some(Builtin::WithNone(base)) => {
                    stack.push(Next::Object(Term::sym("none")));
                    stack.push(Next::Sort(*base));
                }
                None => {}
            }
        }
        out
    }

    /// Whether `sub` is `sup` or lies below it.
    pub fn is_subsort(&self, sub: SortId, sup: SortId) -> bool {
        // A sort with `none` added holds all that its base holds.
        let mut targets = vec![sup];
        if let Some(Builtin::WithNone(base)) = self.sorts[sup].builtin {
            targets.push(base);
        }
        // Upwards from `sub`, each sort once.
        let mut stack = vec![sub];
        let mut visited = BTreeSet::new();
        while let Some(s) = stack.pop() {
            if targets.contains(&s) {
                return true;
            }
            if visited.insert(s) {
                stack.extend(&self.sorts[s].parents);
            }
        }
        false
    }

    /// Whether a ground object belongs to a sort.
    pub fn has_object(&self, sort: SortId, object: &Term) -> bool {
        self.objects(sort).contains(object)
    }

    /// The sorts an object was declared in directly.
    pub fn sorts_of(&self, object: &Term) -> Vec<SortId> {
        (0..self.sorts.len())
            .filter(|&s| self.sorts[s].objects.contains(object))
            .collect()
    }

    /// Every ground instance of a constant: its argument tuples.
    pub fn instances(&self, c: ConstId) -> Vec<Vec<Term>> {
        let mut out = vec![vec![]];
        for &s in &self.constants[c].args {
            let objs = self.objects(s);
            out = out
                .into_iter()
                .flat_map(|prefix| {
                    objs.iter().map(move |o| {
                        let mut p = prefix.clone();
                        p.push(o.clone());
                        p
                    })
                })
                .collect();
        }
        out
    }

    pub fn query(&self, label: &str) -> Option<&Query> {
        self.queries.iter().find(|q| q.label == label)
    }

    /// Whether a plan shows that `constant` (ground, `loc(b1)`) has `value` (`true`
    /// for an action that occurs), as Cplus2ASP's `:- show` and `:- hide` say: the
    /// last rule that names it decides; a constant no rule names is shown unless some
    /// `:- show` names constants, which then are all that is shown. The fluents of the
    /// checker's own (`_f1`) are never shown.
    pub fn shows(&self, constant: &Term, value: &Term) -> bool {
        if constant.name().is_some_and(|n| n.starts_with('_')) {
            return false;
        }
        let selective = self.show.iter().any(|r| r.show && r.pattern.is_some());
        self.show
            .iter()
            .rev()
            .find(|r| {
                r.pattern
                    .as_ref()
                    .is_none_or(|p| self.matches(p, constant, value))
            })
            .map_or(!selective, |r| r.show)
    }

    fn matches(&self, p: &ShowPattern, constant: &Term, value: &Term) -> bool {
        if constant.name() != Some(p.constant.as_str()) || constant.args().len() != p.args.len() {
            return false;
        }
        let mut bound: BTreeMap<String, Term> = BTreeMap::new();
        let mut fits = |pat: &Term, t: &Term| match pat {
            Term::Var(v) => {
                let sort_ok = p.vars.get(v).is_none_or(|&s| self.has_object(s, t));
                sort_ok && bound.entry(v.clone()).or_insert_with(|| t.clone()) == t
            }
            other => other == t,
        };
        p.args.iter().zip(constant.args()).all(|(a, t)| fits(a, t))
            && p.value.as_ref().is_none_or(|v| fits(v, value))
    }
}
