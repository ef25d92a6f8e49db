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
#[derive(Debug, Clone, PartialEq)]
pub struct Holds {
    pub constant: ConstId,
    pub args: Vec<Term>,
    pub value: Term,
    pub equal: bool,
}

#[derive(Debug, Clone, PartialEq)]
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
    /// Extra sort guards a variable needs where it fills a narrower argument sort.
    pub guards: BTreeSet<(String, SortId)>,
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
    pub guards: BTreeSet<(String, SortId)>,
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
        let mut out = Vec::new();
        let mut seen = BTreeSet::new();
        self.collect_objects(sort, &mut out, &mut seen);
        out
    }

    fn collect_objects(&self, sort: SortId, out: &mut Vec<Term>, seen: &mut BTreeSet<Term>) {
        let s = &self.sorts[sort];
        match &s.builtin {
            Some(Builtin::Boolean) => {
                for v in ["true", "false"] {
                    if seen.insert(Term::sym(v)) {
                        out.push(Term::sym(v));
                    }
                }
            }
            Some(Builtin::Range(lo, hi)) => {
                for n in *lo..=*hi {
                    if seen.insert(Term::Int(n)) {
                        out.push(Term::Int(n));
                    }
                }
            }
            Some(Builtin::WithNone(base)) => {
                self.collect_objects(*base, out, seen);
                if seen.insert(Term::sym("none")) {
                    out.push(Term::sym("none"));
                }
            }
            None => {}
        }
        for o in &s.objects {
            if seen.insert(o.clone()) {
                out.push(o.clone());
            }
        }
        for &c in &s.children {
            self.collect_objects(c, out, seen);
        }
    }

    /// Whether `sub` is `sup` or lies below it.
    pub fn is_subsort(&self, sub: SortId, sup: SortId) -> bool {
        if sub == sup {
            return true;
        }
        if let Some(Builtin::WithNone(base)) = self.sorts[sup].builtin
            && self.is_subsort(sub, base)
        {
            return true;
        }
        self.sorts[sub]
            .parents
            .iter()
            .any(|&p| self.is_subsort(p, sup))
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
}
