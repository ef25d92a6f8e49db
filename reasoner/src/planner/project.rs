//! Temporal projection on a planner's grounding: whether a fixed sequence of actions
//! can be done from a state, and whether the goal holds after it.

use super::{GoalId, PlanError, Planner, Solved, Stats, action_term, read_plan};
use crate::robot::ActionCall;
use crate::state::State;
use clingo::{SolverLiteral, Symbol, TruthValue};
use std::time::Duration;

/// What temporal projection found: whether a fixed sequence of actions can be done
/// from a state, and whether the goal then holds.
#[derive(Debug, Clone, PartialEq)]
pub struct Projection {
    /// In some possible world, every action can be done in turn.
    pub executable: bool,
    /// In some possible world, the actions can be done and the goal holds after them.
    pub goal_in_some_world: bool,
    /// In every possible world in which the actions can be done, the goal holds after
    /// them.
    pub goal_in_every_world: bool,
    /// The states of one execution, when there is one.
    pub states: Option<Vec<State>>,
}

impl Planner {
    /// Temporal projection: from `state`, do the actions (one list a step) stay
    /// executable, and does the goal hold after them?
    pub fn project(
        &mut self,
        goal: GoalId,
        state: &State,
        actions: &[Vec<ActionCall>],
    ) -> Result<Projection, PlanError> {
        if self.goals.get(goal.0).is_none_or(|g| g.retired) {
            return Err(PlanError::Clingo("that goal was retired".into()));
        }
        let k = actions.len() as u32;
        self.ground_to(k)?;
        self.set_state(state)?;
        self.set_horizon(k)?;
        let mut on = Vec::new();
        for (i, step) in actions.iter().enumerate() {
            for a in step {
                let term = action_term(a);
                let lit = self.planned.get(&(term, i as u32)).copied();
                on.push(lit.ok_or_else(|| PlanError::UnknownFluent(format!("the action {a}")))?);
            }
        }
        let fixing = self
            .fixing
            .ok_or_else(|| PlanError::Clingo("fixing was not grounded".into()))?;
        let refute = self.goals[goal.0]
            .refutes
            .get(k as usize)
            .copied()
            .flatten();
        {
            let ctl = self.ctl()?;
            ctl.assign_external(fixing, TruthValue::True)?;
            for l in &on {
                ctl.assign_external(*l, TruthValue::True)?;
            }
        }
        let result = self.project_solves(goal, k, refute);
        let ctl = self.ctl()?;
        ctl.assign_external(fixing, TruthValue::False)?;
        for l in &on {
            ctl.assign_external(*l, TruthValue::False)?;
        }
        if let Some(r) = refute {
            ctl.assign_external(r, TruthValue::False)?;
        }
        let (executable, some, every, atoms) = result?;
        let states = atoms.map(|a| read_plan(&a, k, state, &self.kinds, Stats::default()).states);
        Ok(Projection {
            executable,
            goal_in_some_world: some,
            goal_in_every_world: every,
            states,
        })
    }

    #[allow(clippy::type_complexity)]
    fn project_solves(
        &mut self,
        goal: GoalId,
        k: u32,
        refute: Option<SolverLiteral>,
    ) -> Result<(bool, bool, bool, Option<Vec<Symbol>>), PlanError> {
        let forever = Duration::from_secs(3600);
        self.set_query(None, 0)?;
        let atoms = match self.solve(forever)? {
            Solved::Model(a) => a,
            _ => return Ok((false, false, false, None)),
        };
        self.set_query(Some(goal), k)?;
        let some = matches!(self.solve(forever)?, Solved::Model(_));
        self.set_query(None, 0)?;
        let every = match refute {
            Some(r) => {
                self.ctl()?.assign_external(r, TruthValue::True)?;
                matches!(self.solve(forever)?, Solved::Unsat)
            }
            None => false,
        };
        Ok((true, some, every, Some(atoms)))
    }
}
