//! The domain narrowed to a set of things, with what reasons over it: a planner whose
//! grounding serves every goal and replan on those things, a closer and a progressor.
//! The executive keeps a few, by the set of things they keep.

use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::cautious::{Closer, Progressor};
use steward_reasoner::focus::narrow;
use steward_reasoner::planner::{Deadline, GoalId, PlanError, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::{Program, translate};

pub struct Focused {
    pub kept: BTreeSet<Term>,
    pub description: Arc<Description>,
    pub program: Arc<Program>,
    pub planner: Planner,
    pub closer: Closer,
    pub progressor: Progressor,
    /// The goal of each order added to the planner, by order id.
    pub goals: HashMap<u64, GoalId>,
}

impl Focused {
    /// The domain narrowed to `kept`, its closer and progressor grounded by `deadline`
    /// (or [`PlanError::OutOfTime`]).
    pub fn new(
        d: &Description,
        kept: BTreeSet<Term>,
        deadline: Deadline,
    ) -> Result<Focused, PlanError> {
        let narrowed = narrow(d, &kept, &State::new()).description;
        let program = translate(&narrowed);
        Ok(Focused {
            planner: Planner::new(&narrowed, &program)?,
            closer: Closer::within(&narrowed, &program, deadline)?,
            progressor: Progressor::within(&program, deadline)?,
            kept,
            description: Arc::new(narrowed),
            program: Arc::new(program),
            goals: HashMap::new(),
        })
    }

    /// Whether a grounding given up on took a control: the planner, the closer or the
    /// progressor cannot reason again, and the domain is made anew when next asked for.
    pub fn is_spent(&self) -> bool {
        self.planner.is_spent() || self.closer.is_spent() || self.progressor.is_spent()
    }

    /// A key naming the kept things, for the validator.
    pub fn key(&self) -> String {
        self.kept
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// A few focused domains, the most recently used kept.
pub struct Cache {
    entries: Vec<Focused>,
    capacity: usize,
}

impl Cache {
    pub fn new(capacity: usize) -> Cache {
        Cache {
            entries: Vec::new(),
            capacity: capacity.max(1),
        }
    }

    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// The order's goal has changed: each focused domain adds it again when asked.
    pub fn forget_goal(&mut self, order: u64) {
        for e in &mut self.entries {
            e.goals.remove(&order);
        }
    }

    /// The focused domain keeping exactly `kept`, made if need be, within `deadline`.
    pub fn get(
        &mut self,
        d: &Description,
        kept: &BTreeSet<Term>,
        deadline: Deadline,
    ) -> Result<&mut Focused, PlanError> {
        // One whose grounding was given up on is made again.
        self.entries.retain(|e| !e.is_spent());
        let pos = match self.entries.iter().position(|e| &e.kept == kept) {
            Some(p) => p,
            None => {
                if self.entries.len() >= self.capacity {
                    self.entries.remove(0);
                }
                self.entries.push(Focused::new(d, kept.clone(), deadline)?);
                self.entries.len() - 1
            }
        };
        let e = self.entries.remove(pos);
        self.entries.push(e);
        Ok(self.entries.last_mut().expect("just pushed"))
    }
}
