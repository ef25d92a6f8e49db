//! What a description declares, as facts of `#program base.`: its sorts and their
//! objects, what a plan shows, and each constant's kind and values.

use super::{Block, Stmt, guards};
use crate::asp::{Atom, BodyLit, Head, Rule, Term};
use crate::bc::model::{Builtin, ConstKind, Description};
use std::collections::{BTreeMap, BTreeSet};

/// The sorts as facts: each sort's objects and its builtin values (`true` and `false`,
/// a range, `none`), and as its own the objects of its children (and, for a sort with
/// `none`, of the sort it extends).
pub(super) fn sorts(d: &Description) -> Block {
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

/// What a plan shows: the fluents' values and the actions.
pub(super) fn shows() -> Block {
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
pub(super) fn declaration(d: &Description, c: &crate::bc::model::Constant) -> Block {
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
