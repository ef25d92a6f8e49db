//! A goal or a BC query as the `#program check(t).` part of the incremental program:
//! the goal's rules under `query(t)`, bounded by the horizon, and what projection
//! refutes.

use super::{Goal, GoalLit, Step};
use crate::asp::{Atom, BodyLit, CompareOp, Head, Rule, Term};
use crate::bc::check::negate;
use crate::bc::model::{Conditions, Description, Lit, Query};
use crate::translate::{Block, Stmt, guards, holds_atom};

impl Goal {
    /// The goal as the `check(t)` part: `goal(N,t)` rules and constraints under
    /// `query(t)`. A non-empty `tag` renames both (`query_g2`, `goal_g2`), so that
    /// several goals can share one control.
    pub fn check_part(&self, d: &Description, tag: &str) -> Vec<Block> {
        let names = Names::new(tag);
        let query = BodyLit::Pos(Atom::new(names.query.clone(), vec![Term::sym("t")]));
        let mut stmts = vec![Stmt::External {
            atom: Atom::new(names.query.clone(), vec![Term::sym("t")]),
            cond: vec![],
        }];
        for r in &self.rules {
            let mut body = Vec::new();
            for (i, l) in r.body.iter().enumerate() {
                body.extend(goal_lit(d, l, &names, i));
            }
            body.extend(within_horizon(&r.body));
            if let Some((weight, priority)) = r.weak {
                let mut vars = Vec::new();
                for l in &r.body {
                    lit_vars(l, &mut vars);
                }
                // Only while this goal is the one planned for.
                let mut guarded = vec![query.clone()];
                guarded.extend(body);
                stmts.push(Stmt::Weak {
                    body: guarded,
                    weight,
                    priority,
                    terms: vars.into_iter().map(Term::var).collect(),
                });
                continue;
            }
            match &r.head {
                Some(label) => stmts.push(Stmt::Rule(Rule {
                    head: Head::Atom(Atom::new(
                        names.goal.clone(),
                        vec![label.clone(), Term::sym("t")],
                    )),
                    body,
                })),
                None => {
                    body.insert(0, query.clone());
                    stmts.push(Stmt::Rule(Rule {
                        head: Head::None,
                        body,
                    }));
                }
            }
        }
        // For temporal projection: with `refute(t)` on, only executions in which some
        // required goal fails remain.
        let t = Term::sym("t");
        let fails = Atom::new(names.fails.clone(), vec![t.clone()]);
        for label in self.required() {
            stmts.push(Stmt::Rule(Rule {
                head: Head::Atom(fails.clone()),
                body: vec![BodyLit::Not(Atom::new(
                    names.goal.clone(),
                    vec![label, t.clone()],
                ))],
            }));
        }
        let refute = Atom::new(names.refute.clone(), vec![t]);
        stmts.push(Stmt::External {
            atom: refute.clone(),
            cond: vec![],
        });
        stmts.push(Stmt::Rule(Rule {
            head: Head::None,
            body: vec![BodyLit::Pos(refute), BodyLit::Not(fails)],
        }));
        vec![Block {
            comment: format!("The goal: {}", self.text.replace('\n', " ")),
            stmts,
        }]
    }
}

/// `T <= t` for each step variable and fixed step of a rule's literals: a condition is
/// met within the plan being tried or not at all. (The steps past the horizon hold
/// nothing anyway; this keeps clingo from grounding conditions there.)
fn within_horizon(body: &[GoalLit]) -> Vec<BodyLit> {
    let mut steps: Vec<Term> = Vec::new();
    for l in body {
        if let GoalLit::Fluent { step, .. } = l {
            let term = match step {
                Step::End => continue,
                Step::At(n) => Term::Int(*n),
                Step::Var(v) => Term::var(v.clone()),
            };
            if !steps.contains(&term) {
                steps.push(term);
            }
        }
    }
    steps
        .into_iter()
        .map(|s| BodyLit::Cmp(CompareOp::Le, s, Term::sym("t")))
        .collect()
}

fn step_term(s: &Step) -> Term {
    match s {
        Step::End => Term::sym("t"),
        Step::At(n) => Term::Int(*n),
        Step::Var(v) => Term::var(v.clone()),
    }
}

pub(super) fn lit_vars(l: &GoalLit, out: &mut Vec<String>) {
    match l {
        GoalLit::Fluent { holds, step, .. } => {
            holds.args.iter().for_each(|a| a.vars(out));
            holds.value.vars(out);
            if let Step::Var(v) = step
                && !out.contains(v)
            {
                out.push(v.clone());
            }
        }
        GoalLit::Sort { term, .. } => term.vars(out),
        GoalLit::Compare(_, a, b) => {
            a.vars(out);
            b.vars(out);
        }
        GoalLit::Goal { .. } => {}
    }
}

/// The names of a check part's atoms.
pub struct Names {
    pub query: String,
    pub goal: String,
    pub refute: String,
    pub fails: String,
}

impl Names {
    pub fn new(tag: &str) -> Names {
        if tag.is_empty() {
            Names {
                query: "query".into(),
                goal: "goal".into(),
                refute: "refute".into(),
                fails: "goal_fails".into(),
            }
        } else {
            Names {
                query: format!("query_{tag}"),
                goal: format!("goal_{tag}"),
                refute: format!("refute_{tag}"),
                fails: format!("goal_fails_{tag}"),
            }
        }
    }
}

/// The body literals of a goal literal; `index` names the helper variable of `c \= v`.
fn goal_lit(d: &Description, l: &GoalLit, names: &Names, index: usize) -> Vec<BodyLit> {
    let sign = |a: Atom, negated: bool| {
        if negated {
            BodyLit::Not(a)
        } else {
            BodyLit::Pos(a)
        }
    };
    match l {
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } if !holds.equal => {
            // `c \= v`: c has some other value. Not so (`not c \= v`), c has the value v,
            // since every fluent has exactly one at every step of a plan.
            if *negated {
                return vec![BodyLit::Pos(holds_atom(
                    d,
                    holds,
                    holds.value.clone(),
                    step_term(step),
                ))];
            }
            let w = Term::var(format!("W_goal{index}"));
            vec![
                BodyLit::Pos(holds_atom(d, holds, w.clone(), step_term(step))),
                BodyLit::Cmp(CompareOp::Ne, w, holds.value.clone()),
            ]
        }
        GoalLit::Fluent {
            holds,
            step,
            negated,
        } => vec![sign(
            holds_atom(d, holds, holds.value.clone(), step_term(step)),
            *negated,
        )],
        GoalLit::Sort {
            sort,
            term,
            negated,
        } => vec![sign(
            Atom::new(d.sorts[*sort].pred.clone(), vec![term.clone()]),
            *negated,
        )],
        GoalLit::Goal { label, negated } => vec![sign(
            Atom::new(names.goal.clone(), vec![label.clone(), Term::sym("t")]),
            *negated,
        )],
        GoalLit::Compare(op, a, b) => vec![BodyLit::Cmp(*op, a.clone(), b.clone())],
    }
}

/// A BC query as the `check(t)` part: each condition holds for all values of its
/// variables, at its step (`maxstep` being `t`).
pub fn query_part(d: &Description, q: &Query, tag: &str) -> Vec<Block> {
    let names = Names::new(tag);
    let query = BodyLit::Pos(Atom::new(names.query.clone(), vec![Term::sym("t")]));
    let mut stmts = vec![Stmt::External {
        atom: Atom::new(names.query.clone(), vec![Term::sym("t")]),
        cond: vec![],
    }];
    let mut add = |cond: &Conditions, at: Term| {
        for l in &cond.lits {
            let mut body = vec![query.clone()];
            body.extend(guards(d, &cond.vars, &cond.guards));
            // The condition is violated when the literal does not hold.
            body.push(match l {
                Lit::Holds(h) if h.equal => {
                    BodyLit::Not(holds_atom(d, h, h.value.clone(), at.clone()))
                }
                Lit::Holds(h) => BodyLit::Pos(holds_atom(d, h, h.value.clone(), at.clone())),
                Lit::Compare(..) => match negate(l.clone()) {
                    Lit::Compare(op, a, b) => BodyLit::Cmp(op, a, b),
                    Lit::Holds(_) => unreachable!("the negation of a comparison is one"),
                },
            });
            stmts.push(Stmt::Rule(Rule {
                head: Head::None,
                body,
            }));
        }
    };
    for (n, cond) in &q.at {
        add(cond, Term::Int(*n as i64));
    }
    for cond in &q.at_end {
        add(cond, Term::sym("t"));
    }
    // A condition at step n asks for a plan of at least n steps: a shorter one has no
    // step n at which it could hold.
    if let Some(last) = q.at.iter().map(|(n, _)| *n).max().filter(|n| *n > 0) {
        stmts.push(Stmt::Rule(Rule {
            head: Head::None,
            body: vec![
                query.clone(),
                BodyLit::Cmp(CompareOp::Lt, Term::sym("t"), Term::Int(last as i64)),
            ],
        }));
    }
    vec![Block {
        comment: format!("Query {}.", q.label),
        stmts,
    }]
}
