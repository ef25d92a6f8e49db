//! From the syntax tree to a checked [`Description`]: every name resolved, every
//! argument of the right sort, every law brought into one normal form, and every
//! mistake reported with its position and, for a misspelt name, a suggestion.

use super::ast::{self, CompareOp, ConstantKind, Item, LawForm, Literal, SortRef, TermKind};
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
            boolean: 0,
            sources,
        },
        macros: BTreeMap::new(),
        standalone: BTreeMap::new(),
        edges: BTreeMap::new(),
        values: 0,
        declared: BTreeSet::new(),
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
    c.macros = super::macros::expand(&macros, &c.d.sources)?;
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
        match item {
            Item::Law(law) => c.law(*law)?,
            Item::Query(q) => c.query(q)?,
            Item::Focus(names) => {
                for n in names {
                    let id = c.sort_ref(&SortRef::Named(n))?;
                    c.d.focus.push(id);
                }
            }
            Item::Initial(formulas) => {
                for f in formulas {
                    let cond = c.conditions(&f, "the initial state")?;
                    c.d.initial.push(cond);
                }
            }
            _ => {}
        }
    }
    Ok(c.d)
}

struct Checker {
    d: Description,
    /// Every macro, expanded.
    macros: BTreeMap<String, ast::Term>,
    /// Sorts declared on their own (`:- sorts drink.`), with where.
    standalone: BTreeMap<String, Span>,
    /// Each link of the sort hierarchy (parent, child), with where the child was named.
    edges: BTreeMap<(SortId, SortId), Span>,
    /// How many objects and values of integer ranges are declared so far.
    values: usize,
    /// Each object with the sort it was declared in.
    declared: BTreeSet<(SortId, Term)>,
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
    guards: BTreeSet<(String, SortId)>,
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

    // ---- sorts ----

    fn sorts(&mut self, chains: &[Vec<ast::Name>]) -> Result<(), BcError> {
        for chain in chains {
            if chain.len() == 1 {
                let n = &chain[0];
                if let Some(first) = self.standalone.get(&n.text) {
                    let at = self.d.sources.locate(*first);
                    return Err(self.err(
                        n.span,
                        format!("sort '{}' declared twice (first at {at})", n.text),
                    ));
                }
                self.standalone.insert(n.text.clone(), n.span);
            }
            let mut prev: Option<SortId> = None;
            for n in chain {
                let id = self.declare_sort(n)?;
                if let Some(p) = prev {
                    if self.edges.insert((p, id), n.span).is_some() {
                        return Err(self.err(
                            n.span,
                            format!(
                                "sort '{}' declared twice under '{}'",
                                n.text, self.d.sorts[p].name
                            ),
                        ));
                    }
                    self.d.sorts[p].children.push(id);
                    self.d.sorts[id].parents.push(p);
                }
                prev = Some(id);
            }
        }
        Ok(())
    }

    /// Refuses a sort below itself (`a >> b; b >> a`), at the link that closes the
    /// cycle (the last of its links in the files). One walk of the hierarchy after all
    /// sorts are declared, without recursion: checking each link as it comes would walk
    /// the hierarchy once a link, and a chain of thousands of sorts for ever.
    fn acyclic(&self) -> Result<(), BcError> {
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            Open,
            Done,
        }
        let mut mark = vec![Mark::New; self.d.sorts.len()];
        for root in 0..self.d.sorts.len() {
            if mark[root] != Mark::New {
                continue;
            }
            // The path walked from the root, each sort with its next child to visit.
            mark[root] = Mark::Open;
            let mut path: Vec<(SortId, usize)> = vec![(root, 0)];
            while let Some(&(s, next)) = path.last() {
                let Some(&c) = self.d.sorts[s].children.get(next) else {
                    mark[s] = Mark::Done;
                    path.pop();
                    continue;
                };
                if let Some(top) = path.last_mut() {
                    top.1 += 1;
                }
                match mark[c] {
                    Mark::New => {
                        mark[c] = Mark::Open;
                        path.push((c, 0));
                    }
                    Mark::Open => {
                        let from = path.iter().position(|&(x, _)| x == c).unwrap_or(0);
                        let mut links: Vec<(SortId, SortId)> =
                            path[from..].windows(2).map(|w| (w[0].0, w[1].0)).collect();
                        links.push((s, c));
                        let (link, span) = links
                            .iter()
                            .filter_map(|l| self.edges.get(l).map(|span| (*l, *span)))
                            .max_by_key(|(_, span)| (span.file, span.start))
                            .unwrap_or(((s, c), Span::default()));
                        return Err(self.err(
                            span,
                            format!(
                                "sort '{}' would be a subsort of itself",
                                self.d.sorts[link.1].name
                            ),
                        ));
                    }
                    Mark::Done => {}
                }
            }
        }
        Ok(())
    }

    fn declare_sort(&mut self, n: &ast::Name) -> Result<SortId, BcError> {
        if let Some(&id) = self.d.sort_index.get(&n.text) {
            return Ok(id);
        }
        if RESERVED.contains(&n.text.as_str()) || n.text == "none" {
            return Err(self.err(
                n.span,
                format!(
                    "'{}' is a name the translation uses itself; choose another sort name",
                    n.text
                ),
            ));
        }
        Ok(self.new_sort(n.text.clone(), n.text.clone(), None, Some(n.span)))
    }

    fn new_sort(
        &mut self,
        name: String,
        pred: String,
        builtin: Option<Builtin>,
        span: Option<Span>,
    ) -> SortId {
        let id = self.d.sorts.len();
        self.d.sort_index.insert(name.clone(), id);
        self.d.sorts.push(Sort {
            name,
            pred,
            parents: vec![],
            children: vec![],
            objects: vec![],
            builtin,
            span,
        });
        id
    }

    fn sort_ref(&mut self, s: &SortRef) -> Result<SortId, BcError> {
        match s {
            SortRef::Named(n) => match self.d.sort_index.get(&n.text) {
                Some(&id) => Ok(id),
                None => {
                    let names: Vec<String> = self.d.sort_index.keys().cloned().collect();
                    Err(self.unknown(n.span, "sort", &n.text, names))
                }
            },
            SortRef::Range { low, high, span } => {
                let lo = self.int(low)?;
                let hi = self.int(high)?;
                if lo > hi {
                    return Err(self.err(*span, format!("empty range {lo}..{hi}")));
                }
                let name = format!("{lo}..{hi}");
                if let Some(&id) = self.d.sort_index.get(&name) {
                    return Ok(id);
                }
                self.count_values(*span, i128::from(hi) - i128::from(lo) + 1)?;
                let pred = format!("range_{}_{}", signed(lo), signed(hi));
                Ok(self.new_sort(name, pred, Some(Builtin::Range(lo, hi)), Some(*span)))
            }
            SortRef::WithNone(base, span) => {
                let b = self.sort_ref(base)?;
                let name = format!("{}+none", self.d.sorts[b].name);
                if let Some(&id) = self.d.sort_index.get(&name) {
                    return Ok(id);
                }
                let pred = format!("{}_or_none", self.d.sorts[b].pred);
                Ok(self.new_sort(name, pred, Some(Builtin::WithNone(b)), Some(*span)))
            }
        }
    }

    /// An integer, possibly through macros and arithmetic.
    fn int(&self, t: &ast::Term) -> Result<i64, BcError> {
        let v = match &t.kind {
            TermKind::Int(n) => Some(*n),
            TermKind::Var(v) | TermKind::App(v, _) if self.macros.contains_key(v) => {
                return self.int(&self.macros[v]);
            }
            TermKind::Minus(a) => self.int(a)?.checked_neg(),
            TermKind::Binary(op, a, b) => {
                let (a, b) = (self.int(a)?, self.int(b)?);
                match op {
                    ast::ArithOp::Add => a.checked_add(b),
                    ast::ArithOp::Sub => a.checked_sub(b),
                    ast::ArithOp::Mul => a.checked_mul(b),
                    ast::ArithOp::Div => a.checked_div(b),
                    ast::ArithOp::Mod => a.checked_rem(b),
                }
            }
            _ => return Err(self.err(t.span, "expected an integer")),
        };
        v.ok_or_else(|| self.err(t.span, "integer overflow or division by zero"))
    }

    // ---- objects, constants, variables ----

    fn objects(&mut self, groups: &[ast::ObjectGroup]) -> Result<(), BcError> {
        for g in groups {
            let sort = self.sort_ref(&g.sort)?;
            if self.d.sorts[sort].builtin.is_some() {
                return Err(self.err(g.sort.span(), "objects cannot be added to a built-in sort"));
            }
            for o in &g.objects {
                for obj in self.expand_object(o)? {
                    if !self.declared.insert((sort, obj.clone())) {
                        return Err(self.err(
                            o.span,
                            format!(
                                "object '{obj}' declared twice in sort '{}'",
                                self.d.sorts[sort].name
                            ),
                        ));
                    }
                    if let Some(name) = obj.name()
                        && (RESERVED.contains(&name) || ["true", "false", "none"].contains(&name))
                    {
                        return Err(self.err(
                            o.span,
                            format!("'{name}' cannot be an object: the translation uses it"),
                        ));
                    }
                    self.d.sorts[sort].objects.push(obj);
                }
            }
        }
        Ok(())
    }

    /// Counts `n` more objects or values of ranges, refusing them at `span` past
    /// [`MAX_VALUES`] in all.
    fn count_values(&mut self, span: Span, n: i128) -> Result<(), BcError> {
        let total = i128::try_from(self.values)
            .unwrap_or(i128::MAX)
            .saturating_add(n);
        match usize::try_from(total) {
            Ok(total) if total <= MAX_VALUES => {
                self.values = total;
                Ok(())
            }
            _ => Err(self.err(
                span,
                format!(
                    "this makes {total} objects and values of integer ranges in all; a description may declare at most {MAX_VALUES}"
                ),
            )),
        }
    }

    /// `blk(1..3)` is three objects.
    fn expand_object(&mut self, t: &ast::Term) -> Result<Vec<Term>, BcError> {
        // Count first, so that `blk(1..9000000000)` is refused before it is made.
        let n = self.object_count(t)?;
        self.count_values(t.span, n)?;
        self.expand_counted(t)
    }

    /// How many objects a declaration makes: the product of its ranges' lengths.
    fn object_count(&self, t: &ast::Term) -> Result<i128, BcError> {
        let TermKind::App(_, args) = &t.kind else {
            return Ok(1);
        };
        let mut n: i128 = 1;
        for a in args {
            let k = match &a.kind {
                TermKind::Range(lo, hi) => {
                    (i128::from(self.int(hi)?) - i128::from(self.int(lo)?) + 1).max(0)
                }
                TermKind::App(..) => self.object_count(a)?,
                _ => 1,
            };
            n = n.saturating_mul(k);
        }
        Ok(n)
    }

    fn expand_counted(&self, t: &ast::Term) -> Result<Vec<Term>, BcError> {
        match &t.kind {
            TermKind::Int(n) => Ok(vec![Term::Int(*n)]),
            TermKind::App(name, args) => {
                let mut out: Vec<Vec<Term>> = vec![vec![]];
                for a in args {
                    let values: Vec<Term> = match &a.kind {
                        TermKind::Range(lo, hi) => {
                            (self.int(lo)?..=self.int(hi)?).map(Term::Int).collect()
                        }
                        TermKind::App(..) => self.expand_counted(a)?,
                        _ => vec![Term::Int(self.int(a)?)],
                    };
                    out = out
                        .into_iter()
                        .flat_map(|p| {
                            values.iter().map(move |v| {
                                let mut p = p.clone();
                                p.push(v.clone());
                                p
                            })
                        })
                        .collect();
                }
                Ok(out
                    .into_iter()
                    .map(|args| Term::app(name.clone(), args))
                    .collect())
            }
            _ => Err(self.err(t.span, "expected an object name")),
        }
    }

    fn constants(&mut self, groups: &[ast::ConstantGroup]) -> Result<(), BcError> {
        for g in groups {
            let (kind, value) = match &g.kind {
                ConstantKind::Sort(s) => (ConstKind::Rigid, self.sort_ref(s)?),
                ConstantKind::Kind { kind, value } => {
                    let k = match kind.text.as_str() {
                        "inertialFluent" => ConstKind::InertialFluent,
                        "simpleFluent" => ConstKind::SimpleFluent,
                        "sdFluent" => ConstKind::SdFluent,
                        "rigid" => ConstKind::Rigid,
                        "action" | "exogenousAction" => ConstKind::Action,
                        _ => unreachable!("the grammar admits only known kinds"),
                    };
                    let v = match value {
                        Some(v) => self.sort_ref(v)?,
                        None => self.d.boolean,
                    };
                    if k == ConstKind::Action && v != self.d.boolean {
                        return Err(
                            self.err(kind.span, "actions are Boolean in BC; drop the value sort")
                        );
                    }
                    (k, v)
                }
            };
            for sig in &g.constants {
                let args = sig
                    .args
                    .iter()
                    .map(|a| self.sort_ref(a))
                    .collect::<Result<Vec<_>, _>>()?;
                let key = (sig.name.text.clone(), args.len());
                if let Some(&prev) = self.d.const_index.get(&key) {
                    let at = self.d.sources.locate(self.d.constants[prev].span);
                    return Err(self.err(
                        sig.name.span,
                        format!(
                            "constant '{}/{}' declared twice (first at {at})",
                            key.0, key.1
                        ),
                    ));
                }
                if RESERVED.contains(&key.0.as_str()) {
                    return Err(self.err(
                        sig.name.span,
                        format!("'{}' is a name the translation uses itself", key.0),
                    ));
                }
                self.d.const_index.insert(key, self.d.constants.len());
                self.d.constants.push(Constant {
                    name: sig.name.text.clone(),
                    args,
                    kind,
                    value,
                    span: sig.name.span,
                });
            }
        }
        Ok(())
    }

    fn variables(&mut self, groups: &[ast::VariableGroup]) -> Result<(), BcError> {
        for g in groups {
            let sort = self.sort_ref(&g.sort)?;
            for v in &g.variables {
                if let Some((_, first)) = self.d.variables.get(&v.text) {
                    let at = self.d.sources.locate(*first);
                    return Err(self.err(
                        v.span,
                        format!("variable {} declared twice (first at {at})", v.text),
                    ));
                }
                self.d.variables.insert(v.text.clone(), (sort, v.span));
            }
        }
        Ok(())
    }

    // ---- terms and literals ----

    fn term(&self, t: &ast::Term, scope: &mut Scope) -> Result<Term, BcError> {
        match &t.kind {
            TermKind::Var(v) => {
                if let Some(m) = self.macros.get(v) {
                    return self.term(m, scope);
                }
                let Some((sort, _)) = self.d.variables.get(v) else {
                    return Err(match suggest(v, self.d.variables.keys().cloned()) {
                        Some(s) => self.err(t.span, format!("variable {v} has no sort; did you mean {s}, or to declare it under ':- variables'?")),
                        None => self.err(t.span, format!("variable {v} has no sort; declare it under ':- variables'")),
                    });
                };
                scope.vars.insert(v.clone(), *sort);
                Ok(Term::Var(v.clone()))
            }
            TermKind::Int(n) => Ok(Term::Int(*n)),
            TermKind::App(name, args) => {
                if args.is_empty()
                    && let Some(m) = self.macros.get(name)
                {
                    return self.term(m, scope);
                }
                if self.d.const_index.contains_key(&(name.clone(), args.len())) {
                    return Err(self.err(
                        t.span,
                        format!("the constant {name} stands where a value is expected; compare it instead: {name} = V"),
                    ));
                }
                let args = args
                    .iter()
                    .map(|a| self.term(a, scope))
                    .collect::<Result<Vec<_>, _>>()?;
                let term = Term::app(name.clone(), args);
                if term.is_ground() && !self.is_object(&term) {
                    let mut candidates: Vec<String> =
                        self.all_objects().iter().map(ToString::to_string).collect();
                    candidates.extend(self.d.constants.iter().map(|c| c.name.clone()));
                    return Err(self.unknown(
                        t.span,
                        "object or constant",
                        &term.to_string(),
                        candidates,
                    ));
                }
                Ok(term)
            }
            TermKind::Binary(op, a, b) => Ok(Term::Bin(
                *op,
                Box::new(self.term(a, scope)?),
                Box::new(self.term(b, scope)?),
            )),
            TermKind::Minus(a) => Ok(Term::Neg(Box::new(self.term(a, scope)?))),
            TermKind::Range(..) => {
                Err(self.err(t.span, "a range is allowed only in object declarations"))
            }
        }
    }

    fn all_objects(&self) -> Vec<Term> {
        self.d
            .sorts
            .iter()
            .flat_map(|s| s.objects.iter().cloned())
            .collect()
    }

    fn is_object(&self, t: &Term) -> bool {
        match t {
            Term::Sym(s) if s == "none" || s == "true" || s == "false" => true,
            _ => self.d.sorts.iter().any(|s| s.objects.contains(t)),
        }
    }

    /// The constant a term names, if it does.
    fn constant_of(&self, t: &ast::Term) -> Option<ConstId> {
        match &t.kind {
            TermKind::App(name, args) => {
                self.d.const_index.get(&(name.clone(), args.len())).copied()
            }
            _ => None,
        }
    }

    /// Checks that `term` can fill a place of sort `sort`; records a guard if the
    /// variable's own sort is wider.
    fn fits(
        &self,
        term: &Term,
        sort: SortId,
        span: Span,
        place: &dyn Fn() -> String,
        scope: &mut Scope,
    ) -> Result<(), BcError> {
        let sort_name = &self.d.sorts[sort].name;
        match term {
            Term::Var(v) => {
                let vs = scope.vars[v];
                if self.d.is_subsort(vs, sort) {
                    Ok(())
                } else if self.d.is_subsort(sort, vs) || self.overlaps(vs, sort) {
                    scope.guards.insert((v.clone(), sort));
                    Ok(())
                } else {
                    Err(self.err(
                        span,
                        format!(
                            "variable {v} is a {}, but {} is a {sort_name}",
                            self.d.sorts[vs].name,
                            place()
                        ),
                    ))
                }
            }
            Term::Bin(..) | Term::Neg(_) => Ok(()),
            ground => {
                if self.d.has_object(sort, ground) {
                    Ok(())
                } else {
                    Err(self.err(
                        span,
                        format!("{ground} is not a {sort_name}, as {} must be", place()),
                    ))
                }
            }
        }
    }

    fn overlaps(&self, a: SortId, b: SortId) -> bool {
        let objs: BTreeSet<Term> = self.d.objects(b).into_iter().collect();
        self.d.objects(a).iter().any(|o| objs.contains(o))
    }

    fn holds(
        &self,
        term: &ast::Term,
        c: ConstId,
        value: Option<&ast::Term>,
        equal: bool,
        span: Span,
        scope: &mut Scope,
    ) -> Result<Holds, BcError> {
        let TermKind::App(_, args) = &term.kind else {
            unreachable!("constant_of checked it")
        };
        let constant = &self.d.constants[c];
        let mut targs = Vec::new();
        for (i, a) in args.iter().enumerate() {
            let t = self.term(a, scope)?;
            let name = constant.name.clone();
            self.fits(
                &t,
                constant.args[i],
                a.span,
                &|| format!("argument {} of {name}", i + 1),
                scope,
            )?;
            targs.push(t);
        }
        let value = match value {
            Some(v) => {
                if self.constant_of(v).is_some() {
                    return Err(self.err(
                        v.span,
                        "a constant cannot be the value of another; bind it to a variable",
                    ));
                }
                let t = self.term(v, scope)?;
                let name = constant.name.clone();
                self.fits(
                    &t,
                    constant.value,
                    v.span,
                    &|| format!("the value of {name}"),
                    scope,
                )?;
                t
            }
            None => {
                if !constant.is_boolean(&self.d) {
                    return Err(self.err(
                        span,
                        format!(
                            "{} is not Boolean: its values are {}; write {} = V",
                            constant.name, self.d.sorts[constant.value].name, constant.name
                        ),
                    ));
                }
                Term::sym("true")
            }
        };
        Ok(Holds {
            constant: c,
            args: targs,
            value,
            equal,
        })
    }

    fn literal(&self, l: &Literal, scope: &mut Scope) -> Result<Option<Lit>, BcError> {
        match l {
            Literal::True(_) => Ok(None),
            Literal::False(s) => Err(self.err(*s, "'false' can only be the head of a law")),
            Literal::Atom {
                term,
                negated,
                span,
            } => {
                let Some(c) = self.constant_of(term) else {
                    return Err(match &term.kind {
                        TermKind::App(name, _) => self.unknown(
                            term.span,
                            "constant",
                            name,
                            self.d.constants.iter().map(|c| c.name.clone()),
                        ),
                        _ => self.err(term.span, "expected a constant"),
                    });
                };
                let mut h = self.holds(term, c, None, true, *span, scope)?;
                if *negated {
                    h.value = Term::sym("false");
                }
                Ok(Some(Lit::Holds(h)))
            }
            Literal::Compare { op, lhs, rhs, span } => {
                let (lc, rc) = (self.constant_of(lhs), self.constant_of(rhs));
                match (op, lc, rc) {
                    (CompareOp::Eq | CompareOp::Ne, Some(c), _) => {
                        Ok(Some(Lit::Holds(self.holds(lhs, c, Some(rhs), *op == CompareOp::Eq, *span, scope)?)))
                    }
                    (CompareOp::Eq | CompareOp::Ne, None, Some(c)) => {
                        Ok(Some(Lit::Holds(self.holds(rhs, c, Some(lhs), *op == CompareOp::Eq, *span, scope)?)))
                    }
                    (_, None, None) => Ok(Some(Lit::Compare(*op, self.term(lhs, scope)?, self.term(rhs, scope)?))),
                    _ => Err(self.err(*span, "a constant cannot be compared with '<' or '>'; bind it to a variable first: c = V & V < 3")),
                }
            }
        }
    }

    fn formula(&self, f: Option<&ast::Formula>, scope: &mut Scope) -> Result<Vec<Lit>, BcError> {
        let mut out = Vec::new();
        if let Some(f) = f {
            for l in &f.literals {
                if let Some(l) = self.literal(l, scope)? {
                    out.push(l);
                }
            }
        }
        Ok(out)
    }

    fn head(&self, l: &Literal, scope: &mut Scope) -> Result<Holds, BcError> {
        match self.literal(l, scope)? {
            Some(Lit::Holds(h)) if h.equal => Ok(h),
            Some(Lit::Holds(_)) => Err(self.err(
                l.span(),
                "the head of a law cannot be 'c \\= v'; give the value it takes",
            )),
            _ => Err(self.err(
                l.span(),
                "the head of a law must be a fluent or rigid constant",
            )),
        }
    }

    // ---- laws ----

    fn law(&mut self, law: ast::Law) -> Result<(), BcError> {
        let mut scope = Scope::default();
        let where_ = self.formula(law.where_.as_ref(), &mut scope)?;
        if where_.iter().any(|l| matches!(l, Lit::Holds(_))) {
            return Err(self.err(
                law.where_.as_ref().map_or(law.span, |w| w.span),
                "'where' takes comparisons of variables, not fluents",
            ));
        }
        let span = law.span;
        let mut laws = Vec::new();
        let new = |head, body, ifcons, after, dynamic, choice| Law {
            head,
            body,
            ifcons,
            after,
            dynamic,
            choice,
            vars: BTreeMap::new(),
            guards: BTreeSet::new(),
            span,
        };
        match &law.form {
            LawForm::Basic {
                head,
                if_,
                ifcons,
                after,
            } => {
                let h = match head {
                    ast::Head::Literal(l) => Some(self.head(l, &mut scope)?),
                    ast::Head::False(_) => None,
                };
                let body = self.formula(if_.as_ref(), &mut scope)?;
                let cons = self.formula(ifcons.as_ref(), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                laws.push(new(h, body, cons, aft, after.is_some(), false));
            }
            LawForm::Causes {
                action,
                heads,
                if_,
                ifcons,
            } => {
                let mut after = self.formula(Some(action), &mut scope)?;
                if !after.iter().any(|l| self.is_action(l)) {
                    return Err(self.err(action.span, "expected an action before 'causes'"));
                }
                after.extend(self.formula(if_.as_ref(), &mut scope)?);
                let cons = self.formula(ifcons.as_ref(), &mut scope)?;
                for l in &heads.literals {
                    let h = self.head(l, &mut scope)?;
                    laws.push(new(
                        Some(h),
                        vec![],
                        cons.clone(),
                        after.clone(),
                        true,
                        false,
                    ));
                }
            }
            LawForm::Default { head, if_, after } => {
                let h = self.head(head, &mut scope)?;
                let body = self.formula(if_.as_ref(), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                laws.push(new(Some(h), body, vec![], aft, after.is_some(), true));
            }
            LawForm::Nonexecutable { action, if_ } => {
                let mut after = self.formula(Some(action), &mut scope)?;
                if !after.iter().any(|l| self.is_action(l)) {
                    return Err(self.err(action.span, "expected an action after 'nonexecutable'"));
                }
                after.extend(self.formula(if_.as_ref(), &mut scope)?);
                laws.push(new(None, vec![], vec![], after, true, false));
            }
            LawForm::Impossible { body, after } => {
                let b = self.formula(Some(body), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                laws.push(new(None, b, vec![], aft, after.is_some(), false));
            }
            LawForm::Constraint { body, after } => {
                // `constraint F` is `false if ~F`; for a conjunction, one law a conjunct.
                let b = self.formula(Some(body), &mut scope)?;
                let aft = self.formula(after.as_ref(), &mut scope)?;
                for l in b {
                    laws.push(new(
                        None,
                        vec![negate(l)],
                        vec![],
                        aft.clone(),
                        after.is_some(),
                        false,
                    ));
                }
            }
            LawForm::Inertial(terms) | LawForm::Exogenous(terms) => {
                let inertial = matches!(law.form, LawForm::Inertial(_));
                for t in terms {
                    let Some(c) = self.constant_of(t) else {
                        return Err(self.err(t.span, "expected a constant"));
                    };
                    let kind = self.d.constants[c].kind;
                    if kind == ConstKind::Action {
                        if inertial {
                            return Err(self.err(t.span, "actions cannot be inertial"));
                        }
                        continue; // actions are exogenous in BC already
                    }
                    if inertial && !kind.is_fluent() {
                        return Err(self.err(t.span, "only fluents can be inertial"));
                    }
                    let mut s = Scope {
                        vars: scope.vars.clone(),
                        guards: BTreeSet::new(),
                    };
                    let value_var = "V_value";
                    let h = self.holds_args(t, c, &mut s)?;
                    s.vars.insert(value_var.into(), self.d.constants[c].value);
                    let mut l = if inertial {
                        new(
                            Some(h.clone()),
                            vec![],
                            vec![],
                            vec![Lit::Holds(h)],
                            true,
                            true,
                        )
                    } else {
                        new(Some(h), vec![], vec![], vec![], false, true)
                    };
                    l.vars = s.vars;
                    l.guards = s.guards;
                    self.finish(l, &where_)?;
                }
                return Ok(());
            }
            LawForm::NoConcurrency => {
                self.d.noconcurrency = true;
                return Ok(());
            }
        }
        for mut l in laws {
            l.vars = scope.vars.clone();
            l.guards = scope.guards.clone();
            self.finish(l, &where_)?;
        }
        Ok(())
    }

    fn holds_args(
        &self,
        term: &ast::Term,
        c: ConstId,
        scope: &mut Scope,
    ) -> Result<Holds, BcError> {
        let TermKind::App(_, args) = &term.kind else {
            unreachable!()
        };
        let constant = &self.d.constants[c];
        let mut targs = Vec::new();
        for (i, a) in args.iter().enumerate() {
            let t = self.term(a, scope)?;
            let name = constant.name.clone();
            self.fits(
                &t,
                constant.args[i],
                a.span,
                &|| format!("argument {} of {name}", i + 1),
                scope,
            )?;
            targs.push(t);
        }
        Ok(Holds {
            constant: c,
            args: targs,
            value: Term::var("V_value"),
            equal: true,
        })
    }

    fn is_action(&self, l: &Lit) -> bool {
        matches!(l, Lit::Holds(h) if self.d.constants[h.constant].kind == ConstKind::Action)
    }

    /// The checks every law must pass, then the law joins the description.
    fn finish(&mut self, mut law: Law, where_: &[Lit]) -> Result<(), BcError> {
        let span = law.span;
        if let Some(h) = &law.head {
            let c = &self.d.constants[h.constant];
            if c.kind == ConstKind::Action {
                return Err(self.err(
                    span,
                    format!(
                        "the head of a law must be a fluent; {} is an action",
                        c.name
                    ),
                ));
            }
            if law.dynamic && c.kind == ConstKind::Rigid {
                return Err(self.err(
                    span,
                    format!(
                        "{} is rigid: it cannot change, so it cannot head a dynamic law",
                        c.name
                    ),
                ));
            }
            if law.dynamic && c.kind == ConstKind::SdFluent {
                return Err(self.err(
                    span,
                    format!(
                        "{} is statically determined: only static laws can determine it",
                        c.name
                    ),
                ));
            }
        }
        if law
            .body
            .iter()
            .chain(&law.ifcons)
            .any(|l| self.is_action(l))
        {
            let msg = if law.dynamic {
                "an action belongs after 'after' (or before 'causes'), not in 'if' or 'ifcons'"
            } else {
                "an action in a static law: use 'after' or 'causes'"
            };
            return Err(self.err(span, msg));
        }
        law.body.extend(where_.iter().cloned());
        self.d.laws.push(law);
        Ok(())
    }

    // ---- queries ----

    fn conditions(&self, f: &ast::Formula, what: &str) -> Result<Conditions, BcError> {
        let mut scope = Scope::default();
        let lits = self.formula(Some(f), &mut scope)?;
        if let Some(Lit::Holds(h)) = lits.iter().find(|l| self.is_action(l))
            && what == "the initial state"
        {
            return Err(self.err(
                f.span,
                format!(
                    "{} is an action; {what} holds fluents only",
                    self.d.constants[h.constant].name
                ),
            ));
        }
        Ok(Conditions {
            lits,
            vars: scope.vars,
            guards: scope.guards,
        })
    }

    fn query(&mut self, q: ast::Query) -> Result<(), BcError> {
        let mut query = Query {
            label: (self.d.queries.len() + 1).to_string(),
            min_step: 0,
            max_step: None,
            at: vec![],
            at_end: vec![],
            span: q.span,
        };
        for item in &q.items {
            match item {
                ast::QueryItem::Label(n) => query.label = n.text.clone(),
                ast::QueryItem::MaxStep { low, high, span } => {
                    let lo = self.int(low)?;
                    let hi = match high {
                        Some(h) => self.int(h)?,
                        None => lo,
                    };
                    let (Ok(min), Ok(max)) = (u32::try_from(lo), u32::try_from(hi)) else {
                        return Err(self.err(
                            *span,
                            format!(
                                "maxstep must be a range of steps from 0 up to {}, not {lo}..{hi}",
                                u32::MAX
                            ),
                        ));
                    };
                    if max < min {
                        return Err(self.err(
                            *span,
                            format!("maxstep must be a range of steps from 0 up, not {lo}..{hi}"),
                        ));
                    }
                    query.min_step = min;
                    query.max_step = Some(max);
                }
                ast::QueryItem::Condition { step, formula } => {
                    let cond = self.conditions(formula, "a query condition")?;
                    match step {
                        ast::QueryStep::MaxStep => query.at_end.push(cond),
                        ast::QueryStep::At(t) => {
                            let n = self.int(t)?;
                            let Ok(n) = u32::try_from(n) else {
                                return Err(self.err(
                                    t.span,
                                    format!("steps count from 0 up to {}, not {n}", u32::MAX),
                                ));
                            };
                            query.at.push((n, cond));
                        }
                    }
                }
            }
        }
        if self.d.queries.iter().any(|x| x.label == query.label) {
            return Err(self.err(q.span, format!("query '{}' declared twice", query.label)));
        }
        self.d.queries.push(query);
        Ok(())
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
