//! Whether a goal or a BC query holds in a plan's run: the plan's states and actions read
//! as ground facts, and the goal's rules evaluated over them here, in Rust, apart from
//! the clingo program that found the plan. A plan is believed only when this says its
//! goal holds at exactly its length (`planner::replay`).
//!
//! The evaluation follows the ASP that `Goal::check_part` and `query_part` write, atom
//! for atom: a fluent at step `k` is `h(c,v,k)` for `k` up to the plan's length, an
//! action at step `k` is `occ(a,v,k)` for `k` before it, and nothing exists past the end.

use super::{Goal, GoalLit, GoalRule, Step};
use crate::asp::ClingoTerm;
use crate::asp::{CompareOp, Term};
use crate::bc::model::{Conditions, ConstKind, Description, Holds, Lit, Query};
use crate::robot::ActionCall;
use crate::state::{State, eval};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// A plan's run: the state at each step `0..=n` and the actions at each step `0..n`,
/// with the values of the rigid constants.
pub struct Run<'a> {
    pub description: &'a Description,
    pub states: &'a [State],
    pub actions: &'a [Vec<ActionCall>],
    pub rigid: &'a State,
}

/// Why a goal does not hold in a run: which condition, at which step.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unmet(pub String);

impl fmt::Display for Unmet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

type Binding = BTreeMap<String, Term>;

/// How many assignments of a query literal's variables are tried before giving up.
const MAX_ASSIGNMENTS: usize = 1_000_000;

impl Run<'_> {
    fn len(&self) -> i64 {
        self.actions.len() as i64
    }

    /// The ground atoms of a constant at a step, as (constant term, value) pairs.
    fn atoms(&self, constant: usize, step: i64) -> Vec<(Term, Term)> {
        let d = self.description;
        let c = &d.constants[constant];
        let same = |t: &Term| t.name() == Some(c.name.as_str()) && t.args().len() == c.args.len();
        match c.kind {
            ConstKind::Rigid => self
                .rigid
                .values()
                .filter(|(t, _)| same(t))
                .map(|(t, v)| (t.clone(), v.clone()))
                .collect(),
            ConstKind::Action => {
                if step < 0 || step >= self.len() {
                    return Vec::new();
                }
                let done: BTreeSet<Term> = self.actions[step as usize]
                    .iter()
                    .map(crate::planner::action_term)
                    .filter(same)
                    .collect();
                d.instances(constant)
                    .into_iter()
                    .map(|args| {
                        let t = Term::app(c.name.clone(), args);
                        let v = Term::sym(if done.contains(&t) { "true" } else { "false" });
                        (t, v)
                    })
                    .collect()
            }
            _ => match self.states.get(step as usize) {
                Some(s) if step >= 0 => s
                    .values()
                    .filter(|(t, _)| same(t))
                    .map(|(t, v)| (t.clone(), v.clone()))
                    .collect(),
                _ => Vec::new(),
            },
        }
    }

    /// The bindings that extend `b` so that `h` (with `h.equal` read as in the ASP of a
    /// goal: `c \= v` is "c has some value other than v") holds at `step`.
    fn matches(&self, h: &Holds, step: i64, b: &Binding) -> Vec<Binding> {
        let mut out = Vec::new();
        for (t, v) in self.atoms(h.constant, step) {
            let Some(b) = unify_args(&h.args, t.args(), b.clone()) else {
                continue;
            };
            if h.equal {
                if let Some(b) = unify(&h.value, &v, b) {
                    out.push(b);
                }
            } else if let Some(want) = ground(&h.value, &b)
                && want != v
            {
                out.push(b);
            }
        }
        out
    }
}

/// The term with the binding applied and its arithmetic done, if it is then ground.
fn ground(t: &Term, b: &Binding) -> Option<Term> {
    let t = eval(&t.substitute(&|v| b.get(v).cloned()));
    t.is_ground().then_some(t)
}

fn unify_args(pattern: &[Term], ground_args: &[Term], mut b: Binding) -> Option<Binding> {
    if pattern.len() != ground_args.len() {
        return None;
    }
    for (p, g) in pattern.iter().zip(ground_args) {
        b = unify(p, g, b)?;
    }
    Some(b)
}

/// Extends `b` so that the pattern `p` is the ground term `g`.
fn unify(p: &Term, g: &Term, mut b: Binding) -> Option<Binding> {
    match p {
        Term::Var(v) => match b.get(v) {
            Some(bound) => (bound == g).then_some(b),
            None => {
                b.insert(v.clone(), g.clone());
                Some(b)
            }
        },
        Term::Fn(name, args) => match g {
            Term::Fn(gname, gargs) if gname == name => unify_args(args, gargs, b),
            _ => None,
        },
        Term::Sym(_) | Term::Int(_) => (p == g).then_some(b),
        Term::Bin(..) | Term::Neg(_) | Term::Abs(_) => (ground(p, &b)? == *g).then_some(b),
    }
}

/// Compares two ground terms as clingo does: integers by value, everything else in
/// clingo's order of symbols.
pub(crate) fn compare(op: CompareOp, a: &Term, b: &Term) -> bool {
    let order = match (a, b) {
        (Term::Int(x), Term::Int(y)) => x.cmp(y),
        _ => match (a.to_symbol(), b.to_symbol()) {
            (Ok(x), Ok(y)) => x.partial_cmp(&y).unwrap_or(Ordering::Equal),
            _ => a.cmp(b),
        },
    };
    match op {
        CompareOp::Eq => order == Ordering::Equal,
        CompareOp::Ne => order != Ordering::Equal,
        CompareOp::Lt => order == Ordering::Less,
        CompareOp::Le => order != Ordering::Greater,
        CompareOp::Gt => order == Ordering::Greater,
        CompareOp::Ge => order != Ordering::Less,
    }
}

fn lit_vars(l: &GoalLit) -> Vec<String> {
    let mut out = Vec::new();
    super::lit_vars(l, &mut out);
    out
}

/// A literal of a goal as its author wrote it, for messages.
fn describe(d: &Description, l: &GoalLit) -> String {
    let fluent = |h: &Holds| {
        let c = &d.constants[h.constant];
        let name = Term::app(c.name.clone(), h.args.clone());
        let value = match &h.value {
            Term::Sym(s) if s == "true" && h.equal => String::new(),
            Term::Sym(s) if s == "false" && h.equal => return format!("-{name}"),
            v if h.equal => format!(" = {v}"),
            v => format!(" \\= {v}"),
        };
        format!("{name}{value}")
    };
    match l {
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } => {
            let at = match step {
                Step::End => "at the end".to_string(),
                Step::At(k) => format!("at step {k}"),
                Step::Var(v) => format!("at a step {v}"),
            };
            let not = if *negated { "not " } else { "" };
            format!("{not}{} {at}", fluent(holds))
        }
        GoalLit::Sort {
            sort,
            term,
            negated,
        } => {
            let not = if *negated { "not " } else { "" };
            format!("{not}{}({term})", d.sorts[*sort].name)
        }
        GoalLit::Goal { label, negated } => {
            let not = if *negated { "not " } else { "" };
            format!("{not}goal({label})")
        }
        GoalLit::Compare(op, a, b) => format!("{a} {} {b}", op.bc()),
    }
}

fn show_binding(b: &Binding) -> String {
    if b.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = b.iter().map(|(v, t)| format!("{v} = {t}")).collect();
    format!(" (with {})", parts.join(", "))
}

/// Where the search for a rule's bindings stopped.
pub(super) enum Stuck {
    /// No binding satisfies the literal at this index, given those found before it.
    At(usize, Vec<Binding>),
    /// No literal can be evaluated: a variable is never bound.
    Unbound,
}

impl Goal {
    /// Whether the goal holds in the run at its last step: `Ok` when every constraint of
    /// the goal is met, else the condition that fails.
    pub fn holds_in(&self, run: &Run) -> Result<(), Unmet> {
        let labels = self.labels(run);
        for r in self
            .rules
            .iter()
            .filter(|r| r.head.is_none() && r.weak.is_none())
        {
            if let Ok(found) = solutions(r, run, &labels) {
                let b = found.first().cloned().unwrap_or_default();
                return Err(Unmet(self.why(r, &b, run, &labels)));
            }
        }
        Ok(())
    }

    /// The labels `N` of the rules `goal(N) :- ...` whose bodies hold, to a fixpoint.
    fn labels(&self, run: &Run) -> BTreeSet<Term> {
        let mut labels = BTreeSet::new();
        loop {
            let before = labels.len();
            for r in &self.rules {
                if let Some(label) = &r.head
                    && !labels.contains(label)
                    && solutions(r, run, &labels).is_ok()
                {
                    labels.insert(label.clone());
                }
            }
            if labels.len() == before {
                return labels;
            }
        }
    }

    /// Why a constraint of the goal is violated: for `:- not goal(N).`, the first
    /// condition of goal N's rules that nothing in the run satisfies.
    fn why(&self, r: &GoalRule, b: &Binding, run: &Run, labels: &BTreeSet<Term>) -> String {
        let d = run.description;
        let n = run.len();
        let missing: Vec<&Term> = r
            .body
            .iter()
            .filter_map(|l| match l {
                GoalLit::Goal {
                    label,
                    negated: true,
                } if !labels.contains(label) => Some(label),
                _ => None,
            })
            .collect();
        let Some(label) = missing.first() else {
            let body: Vec<String> = r.body.iter().map(|l| describe(d, l)).collect();
            return format!(
                "the constraint ':- {}' is violated after {n} steps{}",
                body.join(", "),
                show_binding(b)
            );
        };
        for rule in self.rules.iter().filter(|g| g.head.as_ref() == Some(label)) {
            match solutions(rule, run, labels) {
                Err(Stuck::At(i, before)) => {
                    let b = before.first().cloned().unwrap_or_default();
                    return format!(
                        "goal {label} does not hold after {n} steps: {} is not met{}",
                        describe(d, &rule.body[i]),
                        show_binding(&b)
                    );
                }
                Err(Stuck::Unbound) => {
                    return format!(
                        "goal {label} could not be checked: a variable of it is never bound"
                    );
                }
                Ok(_) => {}
            }
        }
        format!("goal {label} does not hold after {n} steps: no rule derives it")
    }
}

/// Every binding of a rule's variables under which its body holds in the run; or where
/// the search got stuck.
pub(super) fn solutions(
    r: &GoalRule,
    run: &Run,
    labels: &BTreeSet<Term>,
) -> Result<Vec<Binding>, Stuck> {
    let mut pending: Vec<usize> = (0..r.body.len()).collect();
    let mut found = vec![Binding::new()];
    let mut bound: BTreeSet<String> = BTreeSet::new();
    while !pending.is_empty() {
        // A test whose variables are all bound first (cheap), then the first literal
        // that binds.
        let ready = |i: &usize| lit_vars(&r.body[*i]).iter().all(|v| bound.contains(v));
        let pick = pending
            .iter()
            .position(ready)
            .or_else(|| pending.iter().position(|i| binds(&r.body[*i])));
        let Some(k) = pick else {
            return Err(Stuck::Unbound);
        };
        let i = pending.remove(k);
        let before = found.clone();
        found = found
            .into_iter()
            .flat_map(|b| extend(&r.body[i], run, labels, b))
            .collect();
        if found.is_empty() {
            return Err(Stuck::At(i, before));
        }
        bound.extend(lit_vars(&r.body[i]));
    }
    Ok(found)
}

/// Whether a literal can bind variables: a fluent or a sort, not negated.
fn binds(l: &GoalLit) -> bool {
    matches!(
        l,
        GoalLit::Fluent { negated: false, .. } | GoalLit::Sort { negated: false, .. }
    )
}

/// The bindings that extend `b` so that the literal holds.
fn extend(l: &GoalLit, run: &Run, labels: &BTreeSet<Term>, b: Binding) -> Vec<Binding> {
    let n = run.len();
    match l {
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } => {
            let steps: Vec<(i64, Binding)> = match step {
                Step::End => vec![(n, b.clone())],
                Step::At(k) => vec![(*k, b.clone())],
                Step::Var(v) => match b.get(v) {
                    Some(Term::Int(k)) => vec![(*k, b.clone())],
                    Some(_) => vec![],
                    None => (0..=n)
                        .map(|k| {
                            let mut b = b.clone();
                            b.insert(v.clone(), Term::Int(k));
                            (k, b)
                        })
                        .collect(),
                },
            };
            // A condition is met within the plan or not at all: the ASP's `k <= t`, which
            // a rule gets for the step of each of its fluents, negated or not.
            let steps = steps.into_iter().filter(|(k, _)| *k <= n);
            if *negated {
                let mut steps = steps.peekable();
                if steps.peek().is_none() {
                    return vec![];
                }
                let any = steps.any(|(k, sb)| !run.matches(holds, k, &sb).is_empty());
                if any { vec![] } else { vec![b] }
            } else {
                steps
                    .flat_map(|(k, sb)| run.matches(holds, k, &sb))
                    .collect()
            }
        }
        GoalLit::Sort {
            sort,
            term,
            negated,
        } => {
            let d = run.description;
            match ground(term, &b) {
                Some(t) => {
                    let member = d.has_object(*sort, &t);
                    if member != *negated { vec![b] } else { vec![] }
                }
                None if !*negated => d
                    .objects(*sort)
                    .iter()
                    .filter_map(|o| unify(term, o, b.clone()))
                    .collect(),
                None => vec![],
            }
        }
        GoalLit::Goal { label, negated } => {
            if labels.contains(label) != *negated {
                vec![b]
            } else {
                vec![]
            }
        }
        GoalLit::Compare(op, x, y) => match (ground(x, &b), ground(y, &b)) {
            (Some(x), Some(y)) if compare(*op, &x, &y) => vec![b],
            _ => vec![],
        },
    }
}

/// Whether a BC query holds in the run: every condition at its step, each literal for
/// every value of its variables, and the run long enough to have every step named.
pub fn query_holds_in(q: &Query, run: &Run) -> Result<(), Unmet> {
    let n = run.len();
    if let Some(k) = q.at.iter().map(|(k, _)| i64::from(*k)).find(|k| *k > n) {
        return Err(Unmet(format!(
            "query {}: a condition at step {k} lies past the plan's end at step {n}",
            q.label
        )));
    }
    let at_end = q.at_end.iter().map(|c| (n, c));
    let at = q.at.iter().map(|(k, c)| (i64::from(*k), c));
    for (k, cond) in at.chain(at_end) {
        for l in &cond.lits {
            if let Some(why) = violation(run, cond, l, k) {
                return Err(Unmet(format!("query {}: {why}", q.label)));
            }
        }
    }
    Ok(())
}

/// Every assignment of a condition's variables that its sort guards allow, or `None`
/// when there are too many to check. The ASP guards every variable of the condition in
/// each literal's constraint, so a literal is checked under all of them.
fn assignments(d: &Description, cond: &Conditions) -> Option<Vec<Binding>> {
    let mut out = vec![Binding::new()];
    let mut bound: Vec<String> = Vec::new();
    for (v, sort) in &cond.vars {
        let objs = d.objects(*sort);
        if out.len().saturating_mul(objs.len()) > MAX_ASSIGNMENTS {
            return None;
        }
        bound.push(v.clone());
        out = out
            .into_iter()
            .flat_map(|b| {
                objs.iter().map(move |o| {
                    let mut b = b.clone();
                    b.insert(v.clone(), o.clone());
                    b
                })
            })
            .collect();
        // The guards whose variables are all bound now hold, or the assignment goes.
        out.retain(|b| {
            cond.guards.iter().all(|(term, sort)| {
                let mut vars = Vec::new();
                term.vars(&mut vars);
                if !vars.iter().all(|x| bound.contains(x)) {
                    return true;
                }
                ground(term, b).is_some_and(|t| d.has_object(*sort, &t))
            })
        });
    }
    Some(out)
}

/// An assignment of a condition's variables under which literal `l` fails at step
/// `k`, described; `None` when it holds for all (or there are too many to check: the
/// check then leaves the literal to the solver that planned it).
fn violation(run: &Run, cond: &Conditions, l: &Lit, k: i64) -> Option<String> {
    let d = run.description;
    let all = assignments(d, cond)?;
    for b in all {
        let holds = match l {
            Lit::Holds(h) => {
                let args: Option<Vec<Term>> = h.args.iter().map(|a| ground(a, &b)).collect();
                let value = ground(&h.value, &b);
                let (Some(args), Some(value)) = (args, value) else {
                    return Some(format!(
                        "a condition at step {k} has a variable with no sort"
                    ));
                };
                let c = &d.constants[h.constant];
                let t = Term::app(c.name.clone(), args);
                let has = run.atoms(h.constant, k).contains(&(t, value));
                has == h.equal
            }
            Lit::Compare(op, x, y) => match (ground(x, &b), ground(y, &b)) {
                (Some(x), Some(y)) => compare(*op, &x, &y),
                _ => false,
            },
        };
        if !holds {
            return Some(format!(
                "{} does not hold at step {k}{}",
                show_lit(d, l),
                show_binding(&b)
            ));
        }
    }
    None
}

fn show_lit(d: &Description, l: &Lit) -> String {
    match l {
        Lit::Holds(h) => {
            let c = &d.constants[h.constant];
            let name = Term::app(c.name.clone(), h.args.clone());
            let op = if h.equal { "=" } else { "\\=" };
            format!("{name} {op} {}", h.value)
        }
        Lit::Compare(op, a, b) => format!("{a} {} {b}", op.bc()),
    }
}
