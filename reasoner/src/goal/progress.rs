//! A goal after part of it is done. A chain's goal says when each part must hold: the
//! end, or a step variable (`roboloc(hayley,T1), believepersonat(hayley,couch1,T1)`:
//! at some step, met at the couch). A plan made from the state the robot is in now
//! counts steps from now, so a part that held at a step already behind the robot could
//! only be met again; and it may not be met again (Hayley has walked on from the couch).
//! Progressing the goal drops each part that holds in the state now, and puts the things
//! and people it found in its place in the rest (the waving person seen is the one to
//! take to the desk).

use super::holds::{Run, solutions};
use super::{Goal, GoalLit, GoalRule, Step};
use crate::asp::{CompareOp, Term};
use crate::bc::model::{Description, Holds};
use crate::state::State;
use std::collections::BTreeSet;

impl Goal {
    /// The goal with every part of a step variable that holds in `now` (with `rigid`'s
    /// rigid values) dropped, its variables bound as it found them; `None` when no part
    /// holds. A part waits for the parts its comparisons put before it (`T1 < T2`).
    pub fn progress(&self, d: &Description, now: &State, rigid: &State) -> Option<Goal> {
        let mut changed = false;
        let mut rules = self.rules.clone();
        for r in rules
            .iter_mut()
            .filter(|r| r.head.is_some() && r.weak.is_none())
        {
            while let Some(next) = progress_rule(r, d, now, rigid) {
                *r = next;
                changed = true;
            }
        }
        changed.then(|| Goal {
            text: self.text.clone(),
            rules,
        })
    }
}

/// The rule with one part that holds now dropped, or `None`.
fn progress_rule(r: &GoalRule, d: &Description, now: &State, rigid: &State) -> Option<GoalRule> {
    for v in step_vars(r) {
        if waits(r, &v) {
            continue;
        }
        let part = part_of(r, &v);
        let probe = GoalRule {
            head: None,
            body: part.iter().map(|&i| r.body[i].clone()).collect(),
            weak: None,
        };
        let run = Run {
            description: d,
            states: std::slice::from_ref(now),
            actions: &[],
            rigid,
        };
        let Ok(found) = solutions(&probe, &run, &BTreeSet::new()) else {
            continue;
        };
        let Some(binding) = found.into_iter().next() else {
            continue;
        };
        let bind = |name: &str| (name != v).then(|| binding.get(name).cloned()).flatten();
        let body = r
            .body
            .iter()
            .enumerate()
            .filter(|(i, l)| !dropped(l, part.contains(i), &v))
            .map(|(_, l)| substitute(l, &bind))
            .collect();
        return Some(GoalRule {
            head: r.head.clone(),
            body,
            weak: None,
        });
    }
    None
}

/// The rule's step variables, in the order they first appear.
fn step_vars(r: &GoalRule) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for l in &r.body {
        if let GoalLit::Fluent {
            step: Step::Var(v), ..
        } = l
            && !out.contains(v)
        {
            out.push(v.clone());
        }
    }
    out
}

/// Whether a comparison puts another step variable of the rule before `v`.
fn waits(r: &GoalRule, v: &str) -> bool {
    let steps = step_vars(r);
    let is_step = |t: &Term| matches!(t, Term::Var(u) if u != v && steps.contains(u));
    let is_v = |t: &Term| matches!(t, Term::Var(u) if u == v);
    r.body.iter().any(|l| match l {
        GoalLit::Compare(CompareOp::Lt | CompareOp::Le, a, b) => is_step(a) && is_v(b),
        GoalLit::Compare(CompareOp::Gt | CompareOp::Ge, a, b) => is_v(a) && is_step(b),
        _ => false,
    })
}

/// The literals of the part at step `v`: its fluents, and the sorts and comparisons of
/// the variables they use (so that the part is checked as the whole rule would be).
fn part_of(r: &GoalRule, v: &str) -> Vec<usize> {
    let mut vars = Vec::new();
    let mut out = Vec::new();
    for (i, l) in r.body.iter().enumerate() {
        if let GoalLit::Fluent {
            step: Step::Var(s), ..
        } = l
            && s == v
        {
            super::lit_vars(l, &mut vars);
            out.push(i);
        }
    }
    for (i, l) in r.body.iter().enumerate() {
        let mut own = Vec::new();
        super::lit_vars(l, &mut own);
        let tied = matches!(l, GoalLit::Sort { .. } | GoalLit::Compare(..))
            && !own.is_empty()
            && own.iter().all(|x| vars.contains(x));
        if tied {
            out.push(i);
        }
    }
    out.sort_unstable();
    out
}

/// Whether a literal goes with the part: its fluents, and every comparison of its step;
/// the sorts stay, ground now, for the rest of the rule.
fn dropped(l: &GoalLit, in_part: bool, v: &str) -> bool {
    match l {
        GoalLit::Fluent { .. } => in_part,
        GoalLit::Compare(_, a, b) => {
            let mut own = Vec::new();
            a.vars(&mut own);
            b.vars(&mut own);
            own.iter().any(|x| x == v)
        }
        _ => false,
    }
}

fn substitute(l: &GoalLit, bind: &dyn Fn(&str) -> Option<Term>) -> GoalLit {
    match l {
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } => GoalLit::Fluent {
            holds: Holds {
                constant: holds.constant,
                args: holds.args.iter().map(|a| a.substitute(bind)).collect(),
                value: holds.value.substitute(bind),
                equal: holds.equal,
            },
            step: step.clone(),
            negated: *negated,
        },
        GoalLit::Sort {
            sort,
            term,
            negated,
        } => GoalLit::Sort {
            sort: *sort,
            term: term.substitute(bind),
            negated: *negated,
        },
        GoalLit::Compare(op, a, b) => GoalLit::Compare(*op, a.substitute(bind), b.substitute(bind)),
        GoalLit::Goal { .. } => l.clone(),
    }
}
