//! The rules that hold at step 0 and at every step whatever the laws: every fluent has
//! exactly one value, regular fluents start free, the initial state's externals,
//! inertia, temporal projection, and actions chosen freely.

use super::{Block, Stmt, When, time};
use crate::asp::{Atom, BodyLit, CompareOp, Head, Rule, Term};
use crate::bc::model::Description;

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
pub(super) fn initial_blocks() -> Vec<Block> {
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
pub(super) fn step_blocks(d: &Description) -> Vec<Block> {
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
