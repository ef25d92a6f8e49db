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

use crate::asp::{Atom, BodyLit, CompareOp, Head, Rule, Term};
use crate::bc::model::{Builtin, ConstKind, Description, Holds, Law, Lit};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::{self, Write};

/// One statement of the program.
#[derive(Debug, Clone, PartialEq)]
pub enum Stmt {
    Rule(Rule),
    /// `#external atom : cond.`
    External {
        atom: Atom,
        cond: Vec<BodyLit>,
    },
    /// `#show pred/arity.`
    Show {
        pred: &'static str,
        arity: usize,
    },
    /// `:~ body. [weight@priority, terms]`: a preference among answer sets.
    Weak {
        body: Vec<BodyLit>,
        weight: i64,
        priority: i64,
        terms: Vec<Term>,
    },
}

impl fmt::Display for Stmt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stmt::Rule(r) => write!(f, "{r}"),
            Stmt::External { atom, cond } if cond.is_empty() => write!(f, "#external {atom}."),
            Stmt::External { atom, cond } => {
                let cond: Vec<String> = cond.iter().map(ToString::to_string).collect();
                write!(f, "#external {atom} : {}.", cond.join(", "))
            }
            Stmt::Show { pred, arity } => write!(f, "#show {pred}/{arity}."),
            Stmt::Weak {
                body,
                weight,
                priority,
                terms,
            } => {
                let body: Vec<String> = body.iter().map(ToString::to_string).collect();
                let terms: String = terms.iter().map(|t| format!(",{t}")).collect();
                write!(f, ":~ {}. [{weight}@{priority}{terms}]", body.join(", "))
            }
        }
    }
}

/// Statements with a comment saying where they come from.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    pub comment: String,
    pub stmts: Vec<Stmt>,
}

/// The translated domain: the `base` and `step(t)` parts.
#[derive(Debug, Clone, PartialEq)]
pub struct Program {
    pub base: Vec<Block>,
    pub step: Vec<Block>,
}

impl Program {
    /// The program as clingo reads it, with its `#program` directives.
    pub fn text(&self) -> String {
        let mut out = String::new();
        render_part(&mut out, "#program base.", &self.base);
        render_part(&mut out, "#program step(t).", &self.step);
        out
    }
}

/// Blocks as text, without a `#program` header.
pub fn render_blocks(blocks: &[Block]) -> String {
    let mut out = String::new();
    render_part(&mut out, "", blocks);
    out.trim_start().to_string()
}

pub fn render_part(out: &mut String, header: &str, blocks: &[Block]) {
    if !header.is_empty() {
        let _ = writeln!(out, "{header}");
    }
    for b in blocks {
        if b.stmts.is_empty() {
            continue;
        }
        if !b.comment.is_empty() {
            for line in b.comment.lines() {
                let _ = writeln!(out, "% {line}");
            }
        }
        for s in &b.stmts {
            let _ = writeln!(out, "{s}");
        }
    }
    out.push('\n');
}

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

/// What a plan shows: the fluents' values and the actions.
fn shows() -> Block {
    Block {
        comment: "What a plan shows.".into(),
        stmts: vec![
            Stmt::Show {
                pred: "h",
                arity: 3,
            },
            Stmt::Show {
                pred: "occ",
                arity: 3,
            },
        ],
    }
}

/// A constant's declaration: `act`, `rig` and `rig_value`, or `fl_bool`/`fl_multi`,
/// `fl_value`, `fl_regular` and `fl_inertial` facts over its instances.
fn declaration(d: &Description, c: &crate::bc::model::Constant) -> Block {
    let vars: BTreeMap<String, usize> = c
        .args
        .iter()
        .enumerate()
        .map(|(i, s)| (format!("X{}", i + 1), *s))
        .collect();
    let args: Vec<Term> = (1..=c.args.len())
        .map(|i| Term::var(format!("X{i}")))
        .collect();
    let g = guards(d, &vars, &BTreeSet::new());
    let ct = Term::app(c.name.clone(), args);
    let mut with_value = g.clone();
    with_value.push(BodyLit::Pos(Atom::new(
        d.sorts[c.value].pred.clone(),
        vec![Term::var("V")],
    )));
    let fact = |pred: &str, body: &[BodyLit]| {
        Stmt::Rule(Rule {
            head: Head::Atom(Atom::new(pred, vec![ct.clone()])),
            body: body.to_vec(),
        })
    };
    let valued = |pred: &str| {
        Stmt::Rule(Rule {
            head: Head::Atom(Atom::new(pred, vec![ct.clone(), Term::var("V")])),
            body: with_value.clone(),
        })
    };
    let mut stmts = Vec::new();
    match c.kind {
        ConstKind::Action => stmts.push(fact("act", &g)),
        ConstKind::Rigid => {
            stmts.push(fact("rig", &g));
            stmts.push(valued("rig_value"));
        }
        kind => {
            stmts.push(fact(
                if c.is_boolean(d) {
                    "fl_bool"
                } else {
                    "fl_multi"
                },
                &g,
            ));
            stmts.push(valued("fl_value"));
            if kind.is_regular() {
                stmts.push(fact("fl_regular", &g));
            }
            if kind == ConstKind::InertialFluent {
                stmts.push(fact("fl_inertial", &g));
            }
        }
    }
    Block {
        comment: format!("{}/{} :: {}", c.name, c.args.len(), c.kind.word()),
        stmts,
    }
}

fn pos(pred: &str, args: Vec<Term>) -> BodyLit {
    BodyLit::Pos(Atom::new(pred, args))
}

fn not(pred: &str, args: Vec<Term>) -> BodyLit {
    BodyLit::Not(Atom::new(pred, args))
}

fn constraint(body: Vec<BodyLit>) -> Stmt {
    Stmt::Rule(Rule {
        head: Head::None,
        body,
    })
}

/// `h(C,value,at)`.
fn h(value: Term, at: Term) -> Vec<Term> {
    vec![Term::var("C"), value, at]
}

/// Exactly one value for every fluent at a step, written as pairs rather than with
/// #count: clingo grounds these several times faster.
fn exactly_one(at: Term) -> Vec<Stmt> {
    let (c, v) = (Term::var("C"), Term::var("V"));
    vec![
        constraint(vec![
            pos("fl_bool", vec![c.clone()]),
            pos("h", h(Term::sym("true"), at.clone())),
            pos("h", h(Term::sym("false"), at.clone())),
        ]),
        constraint(vec![
            pos("fl_bool", vec![c.clone()]),
            not("h", h(Term::sym("true"), at.clone())),
            not("h", h(Term::sym("false"), at.clone())),
        ]),
        constraint(vec![
            pos("fl_multi", vec![c.clone()]),
            pos("h", h(Term::var("V1"), at.clone())),
            pos("h", h(Term::var("V2"), at.clone())),
            BodyLit::Cmp(CompareOp::Lt, Term::var("V1"), Term::var("V2")),
        ]),
        Stmt::Rule(Rule {
            head: Head::Atom(Atom::new("fl_some", vec![c.clone(), at.clone()])),
            body: vec![pos("fl_multi", vec![c.clone()]), pos("h", h(v, at.clone()))],
        }),
        constraint(vec![
            pos("fl_multi", vec![c.clone()]),
            not("fl_some", vec![c, at]),
        ]),
    ]
}

/// Step 0, and the externals the initial state and projection are set through.
fn initial_blocks() -> Vec<Block> {
    let (c, v) = (Term::var("C"), Term::var("V"));
    let mut zero = vec![Stmt::Rule(Rule {
        head: Head::Bounded {
            low: 1,
            high: 1,
            atom: Atom::new("h", h(v.clone(), Term::Int(0))),
            cond: vec![pos("fl_value", vec![c.clone(), v.clone()])],
        },
        body: vec![pos("fl_regular", vec![c.clone()])],
    })];
    zero.extend(exactly_one(Term::Int(0)));
    zero.push(constraint(vec![
        pos("rig", vec![c.clone()]),
        BodyLit::Count {
            elem: vec![v.clone()],
            cond: vec![pos("r", vec![c.clone(), v.clone()])],
            op: CompareOp::Ne,
            bound: Term::Int(1),
        },
    ]));
    let externals = ["init", "initnot"]
        .into_iter()
        .map(|e| Stmt::External {
            atom: Atom::new(e, vec![c.clone(), v.clone()]),
            cond: vec![pos("fl_value", vec![c.clone(), v.clone()])],
        })
        .chain([
            constraint(vec![
                pos("init", vec![c.clone(), v.clone()]),
                not("h", h(v.clone(), Term::Int(0))),
            ]),
            constraint(vec![
                pos("initnot", vec![c.clone(), v.clone()]),
                pos("h", h(v.clone(), Term::Int(0))),
            ]),
        ])
        .collect();
    vec![
        Block {
            comment: "Step 0: regular fluents take a free initial value; every fluent and rigid constant has exactly one.".into(),
            stmts: zero,
        },
        Block {
            comment: "The initial state arrives through these externals: what is known, and what is known not to be.".into(),
            stmts: externals,
        },
        Block {
            comment: "On for temporal projection (see step).".into(),
            stmts: vec![Stmt::External {
                atom: Atom::new("fixing", vec![]),
                cond: vec![],
            }],
        },
    ]
}

/// What every step holds: exactly one value a fluent, inertia, the projection's
/// planned actions, actions chosen freely, and one at a time if the laws say so.
fn step_blocks(d: &Description) -> Vec<Block> {
    let v = Term::var("V");
    let mut at_t = exactly_one(time(When::Now));
    at_t.push(Stmt::Rule(Rule {
        head: Head::Choice(Atom::new("h", h(v.clone(), time(When::Now)))),
        body: vec![
            pos("fl_inertial", vec![Term::var("C")]),
            pos("h", h(v, time(When::Before))),
        ],
    }));
    let occ = |val: &str| {
        Atom::new(
            "occ",
            vec![Term::var("A"), Term::sym(val), time(When::Before)],
        )
    };
    let planned = Atom::new("planned", vec![Term::var("A"), time(When::Before)]);
    let mut out = vec![
        Block {
            comment: "Every fluent has exactly one value; inertial fluents keep theirs unless caused otherwise.".into(),
            stmts: at_t,
        },
        Block {
            comment: "Temporal projection: with `fixing` on, exactly the planned actions occur.".into(),
            stmts: vec![
                Stmt::External {
                    atom: planned.clone(),
                    cond: vec![pos("act", vec![Term::var("A")])],
                },
                constraint(vec![
                    pos("fixing", vec![]),
                    BodyLit::Pos(occ("true")),
                    BodyLit::Not(planned.clone()),
                ]),
                constraint(vec![
                    pos("fixing", vec![]),
                    BodyLit::Pos(planned),
                    BodyLit::Not(occ("true")),
                ]),
            ],
        },
        Block {
            comment: "Every action is chosen freely at each step: it occurs or it does not.".into(),
            stmts: vec![
                Stmt::Rule(Rule {
                    head: Head::Choice(occ("true")),
                    body: vec![pos("act", vec![Term::var("A")])],
                }),
                Stmt::Rule(Rule {
                    head: Head::Atom(occ("false")),
                    body: vec![pos("act", vec![Term::var("A")]), BodyLit::Not(occ("true"))],
                }),
            ],
        },
    ];
    if d.noconcurrency {
        out.push(Block {
            comment: "noconcurrency: at most one action at a time.".into(),
            stmts: vec![Stmt::Rule(Rule {
                head: Head::None,
                body: vec![BodyLit::Count {
                    elem: vec![Term::var("A")],
                    cond: vec![BodyLit::Pos(occ("true"))],
                    op: CompareOp::Gt,
                    bound: Term::Int(1),
                }],
            })],
        });
    }
    out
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

fn sorts(d: &Description) -> Block {
    let mut stmts = Vec::new();
    for s in &d.sorts {
        let pred = &s.pred;
        match &s.builtin {
            Some(Builtin::Boolean) => {
                for v in ["true", "false"] {
                    stmts.push(Stmt::Rule(Rule::fact(Atom::new(
                        pred.clone(),
                        vec![Term::sym(v)],
                    ))));
                }
            }
            Some(Builtin::Range(lo, hi)) => {
                for n in *lo..=*hi {
                    stmts.push(Stmt::Rule(Rule::fact(Atom::new(
                        pred.clone(),
                        vec![Term::Int(n)],
                    ))));
                }
            }
            Some(Builtin::WithNone(base)) => {
                stmts.push(Stmt::Rule(Rule {
                    head: Head::Atom(Atom::new(pred.clone(), vec![Term::var("X")])),
                    body: vec![BodyLit::Pos(Atom::new(
                        d.sorts[*base].pred.clone(),
                        vec![Term::var("X")],
                    ))],
                }));
                stmts.push(Stmt::Rule(Rule::fact(Atom::new(
                    pred.clone(),
                    vec![Term::sym("none")],
                ))));
            }
            None => {}
        }
        for o in &s.objects {
            stmts.push(Stmt::Rule(Rule::fact(Atom::new(
                pred.clone(),
                vec![o.clone()],
            ))));
        }
        for &c in &s.children {
            stmts.push(Stmt::Rule(Rule {
                head: Head::Atom(Atom::new(pred.clone(), vec![Term::var("X")])),
                body: vec![BodyLit::Pos(Atom::new(
                    d.sorts[c].pred.clone(),
                    vec![Term::var("X")],
                ))],
            }));
        }
    }
    Block {
        comment: "Sorts and their objects.".into(),
        stmts,
    }
}
