//! Cautious consequences: the fluent values true in every answer set of the static laws
//! over a partial state (clasp's `--enum-mode=cautious`), which close a state after new
//! facts arrive: told that the pepsi is on the dining table, the robot also believes it
//! is in the dining room.

use crate::asp::ClingoTerm;
use crate::asp::Term;
use crate::bc::model::{ConstKind, Description};
use crate::planner::{
    Deadline, PlanError, action_term, add_text, clingo_lock, externals, ground_within, new_control,
    start_solve,
};
use crate::robot::ActionCall;
use crate::state::State;
use crate::translate::Program;
use clingo::{Control, ShowType, SolveMode, SolverLiteral, TruthValue};
use std::collections::HashMap;

/// The base part of a domain grounded once, for closing one state after another.
pub struct Closer {
    derivable: std::collections::BTreeSet<(String, usize)>,
    regular: std::collections::BTreeSet<(String, usize)>,
    ctl: Option<Control>,
    init: HashMap<(Term, Term), SolverLiteral>,
    initnot: HashMap<(Term, Term), SolverLiteral>,
    assigned: Vec<SolverLiteral>,
}

impl Closer {
    pub fn new(d: &Description, program: &Program) -> Result<Closer, PlanError> {
        Closer::within(d, program, Deadline::NEVER)
    }

    /// A closer whose grounding ends by `deadline`, or [`PlanError::OutOfTime`].
    pub fn within(
        d: &Description,
        program: &Program,
        deadline: Deadline,
    ) -> Result<Closer, PlanError> {
        let ctl = grounded(program, &[("base", vec![])], deadline)?;
        let init = externals(&ctl, "init")?;
        let initnot = externals(&ctl, "initnot")?;
        // The fluents a static law can derive: their values follow from others.
        let derivable = d
            .laws
            .iter()
            .filter(|l| !l.dynamic)
            .filter_map(|l| l.head.as_ref())
            .map(|h| &d.constants[h.constant])
            .filter(|c| c.kind != ConstKind::Rigid)
            .map(|c| (c.name.clone(), c.args.len()))
            .collect();
        // Of those, the regular ones keep their value when nothing decides it; the
        // statically determined ones always follow from the rest.
        let regular = d
            .constants
            .iter()
            .filter(|c| c.kind.is_regular())
            .map(|c| (c.name.clone(), c.args.len()))
            .collect();
        Ok(Closer {
            derivable,
            regular,
            ctl: Some(ctl),
            init,
            initnot,
            assigned: Vec::new(),
        })
    }

    /// Whether the closer has lost its control (a failed solve): make a new one.
    pub fn is_spent(&self) -> bool {
        self.ctl.is_none()
    }

    /// Whether a fluent is regular (inertial or simple): one that keeps or takes a
    /// value by itself, not one that static laws determine.
    pub fn is_regular(&self, fluent: &Term) -> bool {
        self.regular.contains(&(
            fluent.name().unwrap_or_default().to_string(),
            fluent.args().len(),
        ))
    }

    /// `state` with `facts` applied and closed under the static laws. Values a static
    /// law could derive are reopened first, so that a new fact may change them (told
    /// the pepsi is on the dining table, the robot stops believing it is not in the
    /// dining room); those that nothing then decides keep their old value. `None` when
    /// the facts contradict the laws.
    pub fn update(&mut self, state: &State, facts: &State) -> Result<Option<State>, PlanError> {
        self.update_within(state, facts, Deadline::NEVER)
    }

    /// As [`Closer::update`], its searches ending by `deadline`, or
    /// [`PlanError::OutOfTime`] (the closer stays usable).
    pub fn update_within(
        &mut self,
        state: &State,
        facts: &State,
        deadline: Deadline,
    ) -> Result<Option<State>, PlanError> {
        let mut open = state.clone();
        let mut reopened = Vec::new();
        for (c, v) in state.values() {
            let key = (c.name().unwrap_or_default().to_string(), c.args().len());
            if self.derivable.contains(&key) && facts.get(c).is_none() {
                reopened.push((c.clone(), v.clone()));
                open.forget(c);
            }
        }
        for (c, v) in facts.values() {
            open.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            open.exclude(c.clone(), v.clone());
        }
        let Some(closed) = self.close_within(&open, deadline)? else {
            return Ok(None);
        };
        let mut restored = closed.clone();
        for (c, v) in &reopened {
            let key = (c.name().unwrap_or_default().to_string(), c.args().len());
            if closed.get(c).is_none() && self.regular.contains(&key) {
                restored.set(c.clone(), v.clone());
            }
        }
        if restored == closed {
            return Ok(Some(closed));
        }
        Ok(Some(
            self.close_within(&restored, deadline)?.unwrap_or(closed),
        ))
    }

    /// The state closed under the static laws: every fluent value that holds in all
    /// answer sets at step 0, given what `state` says. `None` when no answer set exists:
    /// the state contradicts the laws.
    pub fn close(&mut self, state: &State) -> Result<Option<State>, PlanError> {
        self.close_within(state, Deadline::NEVER)
    }

    /// As [`Closer::close`], the search ending by `deadline` or [`PlanError::OutOfTime`]
    /// (the closer stays usable).
    pub fn close_within(
        &mut self,
        state: &State,
        deadline: Deadline,
    ) -> Result<Option<State>, PlanError> {
        // A state the laws do not know (a fluent value of no constant) is refused before
        // the control is taken out, so that it is there for the next state.
        assign_state(
            self.ctl.as_mut().ok_or_else(earlier_failed)?,
            &self.init,
            &self.initnot,
            state,
            &mut self.assigned,
        )?;
        let ctl = self.ctl.take().ok_or_else(earlier_failed)?;
        let (atoms, ctl) = cautious(ctl, deadline)?;
        self.ctl = Some(ctl);
        let atoms = atoms?;
        Ok(atoms.map(|atoms| {
            let mut s = state.clone();
            for (c, v) in values_at(&atoms, 0) {
                s.set(c, v);
            }
            s
        }))
    }
}

/// A cautious control for `program` with `parts` grounded within `deadline`.
fn grounded(
    program: &Program,
    parts: &[(&str, Vec<clingo::Symbol>)],
    deadline: Deadline,
) -> Result<Control, PlanError> {
    let mut ctl = new_control(&["--enum-mode=cautious", "0"])?;
    add_text(&mut ctl, "base", &program.text())?;
    let mut ctl = Some(ctl);
    ground_within(&mut ctl, parts, deadline)?;
    ctl.ok_or_else(earlier_failed)
}

/// Sets the `init`/`initnot` externals to a state, switching off those set before.
fn assign_state(
    ctl: &mut Control,
    init: &HashMap<(Term, Term), SolverLiteral>,
    initnot: &HashMap<(Term, Term), SolverLiteral>,
    state: &State,
    assigned: &mut Vec<SolverLiteral>,
) -> Result<(), PlanError> {
    let mut want = Vec::new();
    for (c, v) in state.values() {
        let lit = init.get(&(c.clone(), v.clone())).copied();
        want.push(lit.ok_or_else(|| PlanError::UnknownFluent(crate::state::show(c, v)))?);
    }
    for (c, v) in state.exclusions() {
        if let Some(l) = initnot.get(&(c.clone(), v.clone())) {
            want.push(*l);
        }
    }
    for l in std::mem::take(assigned) {
        ctl.assign_external(l, TruthValue::False)?;
    }
    for l in &want {
        ctl.assign_external(*l, TruthValue::True)?;
    }
    *assigned = want;
    Ok(())
}

/// What a control that a failed solve consumed says when it is asked for again.
fn earlier_failed() -> PlanError {
    PlanError::Clingo("an earlier solve failed".into())
}

/// Enumerates cautiously; the last model is the intersection of all answer sets. The
/// control comes back whatever the result; the search stops at `deadline`, with
/// [`PlanError::OutOfTime`] as the result.
#[allow(clippy::type_complexity)]
fn cautious(
    ctl: Control,
    deadline: Deadline,
) -> Result<(Result<Option<Vec<clingo::Symbol>>, PlanError>, Control), PlanError> {
    if deadline.is_never() {
        let mut handle = start_solve(ctl, SolveMode::YIELD)?;
        let mut last = None;
        loop {
            handle.resume()?;
            match handle.model()? {
                Some(m) => last = Some(m.symbols(ShowType::SHOWN)?),
                None => break,
            }
        }
        return Ok((Ok(last), handle.close()?));
    }
    let mut handle = start_solve(ctl, SolveMode::ASYNC | SolveMode::YIELD)?;
    let mut last = None;
    let result = loop {
        if !handle.wait(deadline.left()) {
            handle.cancel()?;
            break Err(deadline.out_of_time("closing the state under the laws"));
        }
        match handle.model()? {
            Some(m) => {
                last = Some(m.symbols(ShowType::SHOWN)?);
                handle.resume()?;
            }
            None => break Ok(last),
        }
    };
    Ok((result, handle.close()?))
}

/// The `h(C,V,step)` atoms of a model, as fluent and value.
fn values_at(atoms: &[clingo::Symbol], step: i64) -> Vec<(Term, Term)> {
    atoms
        .iter()
        .filter_map(|a| match Term::from_symbol(*a) {
            Some(Term::Fn(p, args)) if p == "h" => match args.as_slice() {
                [c, v, Term::Int(k)] if *k == step => Some((c.clone(), v.clone())),
                _ => None,
            },
            _ => None,
        })
        .collect()
}

/// One step of the domain grounded once, for progressing a state through an action:
/// the values after it that hold in every possible world where it can be done.
pub struct Progressor {
    ctl: Option<Control>,
    init: HashMap<(Term, Term), SolverLiteral>,
    initnot: HashMap<(Term, Term), SolverLiteral>,
    planned: HashMap<Term, SolverLiteral>,
    fixing: SolverLiteral,
    assigned: Vec<SolverLiteral>,
}

impl Progressor {
    pub fn new(program: &Program) -> Result<Progressor, PlanError> {
        Progressor::within(program, Deadline::NEVER)
    }

    /// A progressor whose grounding ends by `deadline`, or [`PlanError::OutOfTime`].
    pub fn within(program: &Program, deadline: Deadline) -> Result<Progressor, PlanError> {
        let one = clingo::Symbol::create_number(1);
        let mut ctl = grounded(program, &[("base", vec![]), ("step", vec![one])], deadline)?;
        let init = externals(&ctl, "init")?;
        let initnot = externals(&ctl, "initnot")?;
        let planned = externals(&ctl, "planned")?
            .into_iter()
            .map(|((a, _), l)| (a, l))
            .collect();
        let fixing = crate::planner::atom_literal(&ctl, {
            let _lock = clingo_lock();
            clingo::Symbol::create_id("fixing", true)?
        })?
        .ok_or_else(|| PlanError::Clingo("fixing was not grounded".into()))?;
        ctl.assign_external(fixing, TruthValue::True)?;
        Ok(Progressor {
            ctl: Some(ctl),
            init,
            initnot,
            planned,
            fixing,
            assigned: Vec::new(),
        })
    }

    /// Whether the progressor has lost its control (a failed solve): make a new one.
    pub fn is_spent(&self) -> bool {
        self.ctl.is_none()
    }

    /// The fluent values after `action` (or after doing nothing, for `None`) from
    /// `state` that hold in every possible world; `None` when the action cannot be done
    /// in any.
    pub fn after(
        &mut self,
        state: &State,
        action: Option<&ActionCall>,
    ) -> Result<Option<State>, PlanError> {
        self.after_within(state, action, Deadline::NEVER)
    }

    /// As [`Progressor::after`], the search ending by `deadline`, or
    /// [`PlanError::OutOfTime`] (the progressor stays usable).
    pub fn after_within(
        &mut self,
        state: &State,
        action: Option<&ActionCall>,
        deadline: Deadline,
    ) -> Result<Option<State>, PlanError> {
        let mut lits = Vec::new();
        if let Some(a) = action {
            let lit = self.planned.get(&action_term(a)).copied();
            lits.push(lit.ok_or_else(|| PlanError::UnknownFluent(format!("the action {a}")))?);
        }
        // As in `close`: a state the laws do not know leaves the control in place.
        assign_state(
            self.ctl.as_mut().ok_or_else(earlier_failed)?,
            &self.init,
            &self.initnot,
            state,
            &mut self.assigned,
        )?;
        let mut ctl = self.ctl.take().ok_or_else(earlier_failed)?;
        ctl.assign_external(self.fixing, TruthValue::True)?;
        for l in &lits {
            ctl.assign_external(*l, TruthValue::True)?;
        }
        let (atoms, mut ctl) = cautious(ctl, deadline)?;
        for l in &lits {
            ctl.assign_external(*l, TruthValue::False)?;
        }
        self.ctl = Some(ctl);
        let atoms = atoms?;
        Ok(atoms.map(|atoms| {
            let mut s = State::new();
            for (c, v) in values_at(&atoms, 1) {
                s.set(c, v);
            }
            s
        }))
    }
}
