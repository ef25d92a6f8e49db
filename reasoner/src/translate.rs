//! The translation of a BC description into one incremental ASP program, law by law as
//! in Lee, Lifschitz and Yang (IJCAI 2013), for clingo's multi-shot solving:
//!
//! - `#program base.`: sorts and objects, step 0: every fluent has exactly one value,
//!   regular fluents choose theirs freely, static laws hold; the initial state arrives
//!   through the externals `init(C,V)` and `initnot(C,V)`.
//! - `#program step(t).`: actions at `t-1` chosen freely (exactly one value each),
//!   every fluent has exactly one value at `t`, inertia, static laws at `t`, dynamic
//!   laws from `t-1` to `t`.
//! - `#program check(t).` (added per goal or query by [`crate::goal`]):
//!   `#external query(t).` and the goal's constraints under it.
//!
//! Fluent `c` having value `v` at step `i` is `h(c,v,i)`; action `a` is `occ(a,v,i)`;
//! rigid `c` is `r(c,v)`.
//!
//! Here are the laws and the gate that switches a step off past the horizon; what a
//! description declares (sorts, constants) is in `declare`, what holds at step 0 and
//! at every step whatever the laws in `steps`, and the statements and their printing
//! in `program`.

mod declare;
mod program;
mod steps;

pub use program::{Block, Program, Stmt, render_blocks, render_part};

use crate::asp::{Atom, BodyLit, CompareOp, Head, Rule, Term};
use crate::bc::model::{ConstKind, Description, Holds, Law, Lit};
use declare::{declaration, shows, sorts};
use std::collections::{BTreeMap, BTreeSet};
use steps::{initial_blocks, step_blocks};

/// When a literal is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum When {
    Zero,
    Now,
    Before,
    /// A step given as a term (a goal's step variable, or a fixed step).
    At,
}

pub fn time(w: When) -> Term {
    match w {
        When::Zero => Term::Int(0),
        When::Now | When::At => Term::sym("t"),
        When::Before => Term::Bin(
            crate::asp::ArithOp::Sub,
            Box::new(Term::sym("t")),
            Box::new(Term::Int(1)),
        ),
    }
}

/// The atom for `c(args) = value` at a time.
pub fn holds_atom(d: &Description, h: &Holds, value: Term, at: Term) -> Atom {
    let c = &d.constants[h.constant];
    let ct = Term::app(c.name.clone(), h.args.clone());
    match c.kind {
        ConstKind::Rigid => Atom::new("r", vec![ct, value]),
        ConstKind::Action => Atom::new("occ", vec![ct, value, at]),
        _ => Atom::new("h", vec![ct, value, at]),
    }
}

/// How a literal of a law's body is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// `c = v` is `h(c,v,i)`; `c \= v` is `h(c,W,i), W != v`: c has some other value,
    /// as BC reads it, positively.
    Positive,
    /// Under `ifcons`: `c = v` is `not not h(c,v,i)`; `c \= v` is `not h(c,v,i)`.
    Consistent,
    /// Where no loop can pass through the literal (in constraints, and at the step
    /// before): `c \= v` is `not h(c,v,i)`, which grounds to far fewer rules and means the
    /// same once every fluent has exactly one value.
    Settled,
}

/// Body literals for a literal at a time. `fresh` numbers the helper variables of
/// `c \= v`.
pub fn body_lits(
    d: &Description,
    l: &Lit,
    at: &Term,
    mode: Mode,
    fresh: &mut usize,
    out: &mut Vec<BodyLit>,
) {
    match l {
        Lit::Compare(op, a, b) => out.push(BodyLit::Cmp(*op, a.clone(), b.clone())),
        Lit::Holds(h) if h.equal => {
            let a = holds_atom(d, h, h.value.clone(), at.clone());
            out.push(if mode == Mode::Consistent {
                BodyLit::NotNot(a)
            } else {
                BodyLit::Pos(a)
            });
        }
        Lit::Holds(h) => match mode {
            Mode::Consistent | Mode::Settled => {
                out.push(BodyLit::Not(holds_atom(d, h, h.value.clone(), at.clone())))
            }
            Mode::Positive => {
                *fresh += 1;
                let w = Term::var(format!("W_{fresh}"));
                out.push(BodyLit::Pos(holds_atom(d, h, w.clone(), at.clone())));
                out.push(BodyLit::Cmp(CompareOp::Ne, w, h.value.clone()));
            }
        },
    }
}

/// Sort guards for the variables of a law (or query), in a stable order, then the extra
/// guards of terms (`block(B)`, `block(blk(I))`, `level((C+1))`).
pub fn guards(
    d: &Description,
    vars: &BTreeMap<String, usize>,
    extra: &BTreeSet<(Term, usize)>,
) -> Vec<BodyLit> {
    let mut out: Vec<BodyLit> = vars
        .iter()
        .map(|(v, s)| {
            BodyLit::Pos(Atom::new(
                d.sorts[*s].pred.clone(),
                vec![Term::var(v.clone())],
            ))
        })
        .collect();
    for (t, s) in extra {
        out.push(BodyLit::Pos(Atom::new(
            d.sorts[*s].pred.clone(),
            vec![t.clone()],
        )));
    }
    out
}

pub fn translate(d: &Description) -> Program {
    let mut base = vec![sorts(d), shows()];
    base.extend(d.constants.iter().map(|c| declaration(d, c)));
    base.extend(initial_blocks());
    let mut step = step_blocks(d);
    for law in &d.laws {
        let (at_zero, at_t) = law_blocks(d, law);
        base.extend(at_zero);
        step.extend(at_t);
    }
    gate(&mut step);
    Program { base, step }
}

/// A law's rules: at step 0 (in `base`) and at every step `t` (in `step`). A dynamic law
/// holds from a step to the next; a law only of rigid constants holds once; any other
/// static law holds at every step.
fn law_blocks(d: &Description, law: &Law) -> (Vec<Block>, Vec<Block>) {
    let comment = law_comment(d, law);
    let rigid = |h: &crate::bc::model::Holds| d.constants[h.constant].kind == ConstKind::Rigid;
    let rigid_only = law.head.as_ref().is_none_or(rigid)
        && law.body.iter().chain(&law.ifcons).all(|l| match l {
            Lit::Holds(h) => rigid(h),
            Lit::Compare(..) => true,
        });
    let head_rigid = law.head.as_ref().is_some_and(rigid);
    let block = |when: When| Block {
        comment: comment.clone(),
        stmts: vec![Stmt::Rule(law_rule(d, law, when))],
    };
    if law.dynamic {
        (vec![], vec![block(When::Now)])
    } else if rigid_only || head_rigid {
        (vec![block(When::Zero)], vec![])
    } else {
        (vec![block(When::Zero)], vec![block(When::Now)])
    }
}

/// The external that switches a step off: `beyond(t)` is true for every step past the
/// horizon being tried.
pub const BEYOND: &str = "beyond";

/// Switches `step(t)` off while step `t` is past the horizon: the rules that could rule a
/// step out or make an action occur get `not beyond(t)` (see [`needs_gate`]). The
/// planner grounds steps ahead of the horizon it tries and keeps them for later searches;
/// with their `beyond` on, such a step has no action and no constraint (what values its
/// fluents take, nothing reads), so no goal condition is met past the end of the plan
/// and no law that needs a cause at every step makes a short plan impossible. Left off, as clingo leaves an external it is not told
/// about, the step is an ordinary one, so the program still reads as a plain incremental
/// program (`#include <incmode>`).
fn gate(step: &mut Vec<Block>) {
    let off = Atom::new(BEYOND, vec![time(When::Now)]);
    for block in step.iter_mut() {
        for stmt in &mut block.stmts {
            match stmt {
                Stmt::Rule(r) if needs_gate(r) => r.body.push(BodyLit::Not(off.clone())),
                Stmt::Weak { body, .. } => body.push(BodyLit::Not(off.clone())),
                Stmt::Rule(_) | Stmt::External { .. } | Stmt::Show { .. } => {}
            }
        }
    }
    step.insert(
        0,
        Block {
            comment: "On for each step past the horizon being tried: such a step holds no action and no constraint."
                .into(),
            stmts: vec![Stmt::External {
                atom: off,
                cond: vec![],
            }],
        },
    );
}

/// Whether a rule of `step(t)` must be switched off past the horizon: a constraint, a
/// rule for an action (an action at the plan's last step or after it is no part of the
/// plan), a bounded choice or an aggregate, and a rule with `not` over an atom of step
/// `t` (which can close an odd loop, `p :- not q. q :- p.`).
///
/// The other rules are choices and rules whose body is positive apart from `not not`,
/// and `not` over step `t-1` or over a rigid constant. Such rules always leave a step some answer set, whatever
/// the state before it, so left on past the horizon they rule no plan out; and what they
/// derive there, fluent values after the plan's end, neither the plan nor a goal reads
/// (a goal's steps are bounded by `T <= t`). Leaving them on matters: clingo passes an
/// external's value to the solver as an assumption, so a rule that carries `not
/// beyond(t)` cannot be simplified as a rule without it can. Gating every rule made
/// planning the 6-disk Hanoi take 1.4 times as long (`docs/performance.md`, "Larger
/// domains").
fn needs_gate(r: &Rule) -> bool {
    let now = time(When::Now);
    let at_now = |a: &Atom| a.args.last() == Some(&now);
    let action_head = match &r.head {
        Head::None | Head::Bounded { .. } => return true,
        Head::Atom(a) | Head::Choice(a) => a.pred == "occ",
    };
    action_head
        || r.body.iter().any(|l| match l {
            BodyLit::Not(a) => at_now(a),
            BodyLit::Count { .. } => true,
            BodyLit::Pos(_) | BodyLit::NotNot(_) | BodyLit::Cmp(..) => false,
        })
}

fn law_comment(d: &Description, law: &Law) -> String {
    let at = d.sources.locate(law.span);
    let text: String = d
        .sources
        .snippet(law.span)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    format!("{}:{}: {text}", at.file, at.line)
}

/// The rule of a law whose head is evaluated at `now` (`0` in base, `t` in step).
pub fn law_rule(d: &Description, law: &Law, now: When) -> Rule {
    let now_t = time(now);
    let before_t = time(When::Before);
    let mut fresh = 0;
    let mut body = guards(d, &law.vars, &law.guards);
    let now_mode = if law.head.is_none() {
        Mode::Settled
    } else {
        Mode::Positive
    };
    for l in &law.body {
        body_lits(d, l, &now_t, now_mode, &mut fresh, &mut body);
    }
    for l in &law.ifcons {
        body_lits(d, l, &now_t, Mode::Consistent, &mut fresh, &mut body);
    }
    for l in &law.after {
        body_lits(d, l, &before_t, Mode::Settled, &mut fresh, &mut body);
    }
    let head = match &law.head {
        None => Head::None,
        Some(h) => {
            let atom = holds_atom(d, h, h.value.clone(), now_t);
            if law.choice {
                Head::Choice(atom)
            } else {
                Head::Atom(atom)
            }
        }
    };
    Rule { head, body }
}
