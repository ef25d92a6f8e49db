//! Reading clingo: the externals and atoms a program grounded, the terms of actions, and
//! the plan in a model.

use super::{Plan, PlanError, Stats};
use crate::asp::ClingoTerm;
use crate::asp::Term;
use crate::bc::model::ConstKind;
use crate::robot::ActionCall;
use crate::state::State;
use clingo::{Control, Signature, SolverLiteral, Symbol};
use std::collections::HashMap;

/// Reads the actions and states of a model of horizon `horizon`.
pub(crate) fn read_plan(
    atoms: &[Symbol],
    horizon: u32,
    initial: &State,
    kinds: &HashMap<(String, usize), ConstKind>,
    stats: Stats,
) -> Plan {
    let n = horizon as usize;
    let mut actions: Vec<Vec<ActionCall>> = vec![Vec::new(); n];
    let mut states = vec![State::new(); n + 1];
    for s in atoms {
        let Some(Term::Fn(pred, args)) = Term::from_symbol(*s) else {
            continue;
        };
        let step = match args.last() {
            Some(Term::Int(k)) if *k >= 0 => *k as usize,
            _ => continue,
        };
        match (pred.as_str(), args.as_slice()) {
            ("h", [c, v, _]) if step <= n => states[step].set(c.clone(), v.clone()),
            ("occ", [a, v, _]) if step < n && v == &Term::sym("true") => {
                let args = a.args().iter().map(ToString::to_string).collect::<Vec<_>>();
                actions[step].push(ActionCall::new(a.name().unwrap_or_default(), args));
            }
            _ => {}
        }
    }
    for a in &mut actions {
        a.sort();
    }
    let assumed = states[0]
        .values()
        .filter(|(c, _)| initial.get(c).is_none())
        .filter(|(c, _)| {
            let key = (c.name().unwrap_or_default().to_string(), c.args().len());
            kinds.get(&key).is_some_and(|k| k.is_regular())
        })
        .map(|(c, v)| (c.clone(), v.clone()))
        .collect();
    Plan {
        actions,
        states,
        assumed,
        stats,
    }
}

/// The literals of the externals `name(C,V)`, by their arguments.
pub fn externals(
    ctl: &Control,
    name: &str,
) -> Result<HashMap<(Term, Term), SolverLiteral>, PlanError> {
    let mut out = HashMap::new();
    let atoms = ctl.symbolic_atoms()?;
    let sig = {
        let _lock = super::clingo_lock();
        Signature::new(name, 2, true)?
    };
    for a in atoms.iter_with_signature(sig)? {
        if let Some(Term::Fn(_, args)) = Term::from_symbol(a.symbol()?)
            && let [c, v] = args.as_slice()
        {
            out.insert((c.clone(), v.clone()), a.literal()?);
        }
    }
    Ok(out)
}

/// The term of a ground action.
pub fn action_term(a: &ActionCall) -> Term {
    Term::app(
        a.name.clone(),
        a.args.iter().map(|s| parse_symbol(s)).collect(),
    )
}

/// A symbol as the reasoner writes it: a number, a name, or a function term.
fn parse_symbol(s: &str) -> Term {
    if let Ok(n) = s.parse::<i64>() {
        return Term::Int(n);
    }
    if s.contains('(')
        && let Ok(sym) = {
            let _lock = super::clingo_lock();
            clingo::parse_term(s)
        }
        && let Some(t) = Term::from_symbol(sym)
    {
        return t;
    }
    Term::sym(s)
}

/// The literal of a ground atom, if it was grounded.
pub(crate) fn atom_literal(
    ctl: &Control,
    atom: Symbol,
) -> Result<Option<SolverLiteral>, PlanError> {
    let atoms = ctl.symbolic_atoms()?;
    let sig = {
        let _lock = super::clingo_lock();
        Signature::new(atom.name()?, atom.arguments()?.len() as u32, true)?
    };
    for a in atoms.iter_with_signature(sig)? {
        if a.symbol()? == atom {
            return Ok(Some(a.literal()?));
        }
    }
    Ok(None)
}

/// The literal of `name(t)`, a query external.
pub(crate) fn query_literal(ctl: &Control, name: &str, t: u32) -> Result<SolverLiteral, PlanError> {
    let atoms = ctl.symbolic_atoms()?;
    let (want, sig) = {
        let _lock = super::clingo_lock();
        (
            Symbol::create_function(name, &[Symbol::create_number(t as i32)], true)?,
            Signature::new(name, 1, true)?,
        )
    };
    for a in atoms.iter_with_signature(sig)? {
        if a.symbol()? == want {
            return Ok(a.literal()?);
        }
    }
    Err(PlanError::Clingo(format!("{name}({t}) was not grounded")))
}
