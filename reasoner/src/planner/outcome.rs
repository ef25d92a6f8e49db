//! What a plan search gives: its limits, a plan, where the time went, how it ended.

use crate::asp::Term;
use crate::robot::ActionCall;
use crate::state::State;
use std::fmt;
use std::time::Duration;

/// How far and how long the planner may search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// The shortest horizon to try.
    pub min_steps: u32,
    /// The longest horizon to try.
    pub max_steps: u32,
    /// Wall time for the whole search, grounding included.
    pub budget: Duration,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            min_steps: 0,
            max_steps: 25,
            budget: Duration::from_secs(10),
        }
    }
}

/// A plan: the actions at each step, the complete state before and after each, and the
/// values of the initial state the plan assumed (chosen in some possible world).
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub actions: Vec<Vec<ActionCall>>,
    pub states: Vec<State>,
    pub assumed: Vec<(Term, Term)>,
    pub stats: Stats,
}

impl Plan {
    /// The number of steps.
    pub fn len(&self) -> usize {
        self.actions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }

    /// The actions in order, with the step of each.
    pub fn steps(&self) -> impl Iterator<Item = (usize, &ActionCall)> {
        self.actions
            .iter()
            .enumerate()
            .flat_map(|(i, a)| a.iter().map(move |a| (i, a)))
    }
}

/// Where the time went.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub ground: Duration,
    pub solve: Duration,
    /// Replaying the plan found, to check it (`planner::replay`).
    pub replay: Duration,
    pub total: Duration,
    /// Horizons solved, from the shortest tried.
    pub horizons: u32,
}

/// How a search for a plan ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Plan(Plan),
    /// No plan of at most this many steps exists.
    NoPlan {
        max_steps: u32,
        stats: Stats,
    },
    /// The budget ran out while trying this horizon.
    Timeout {
        budget: Duration,
        horizon: u32,
        stats: Stats,
    },
    /// Not even the initial state is possible: the laws contradict the state.
    Inconsistent {
        stats: Stats,
    },
}

impl Outcome {
    /// The outcome in one sentence, for people.
    pub fn sentence(&self) -> String {
        match self {
            Outcome::Plan(p) => match p.len() {
                0 => "The goal holds already.".to_string(),
                1 => "A plan of 1 step.".to_string(),
                n => format!("A plan of {n} steps."),
            },
            Outcome::NoPlan { max_steps, .. } => {
                format!("There is no plan within {max_steps} steps.")
            }
            Outcome::Timeout {
                budget, horizon, ..
            } => format!(
                "Planning timed out after {} while trying plans of {horizon} steps.",
                short(*budget)
            ),
            Outcome::Inconsistent { .. } => {
                "The domain is inconsistent with what is known: no state satisfies its laws."
                    .to_string()
            }
        }
    }

    pub fn status(&self) -> &'static str {
        match self {
            Outcome::Plan(_) => "plan",
            Outcome::NoPlan { .. } => "no_plan",
            Outcome::Timeout { .. } => "timeout",
            Outcome::Inconsistent { .. } => "inconsistent",
        }
    }

    pub fn stats(&self) -> Stats {
        match self {
            Outcome::Plan(p) => p.stats,
            Outcome::NoPlan { stats, .. }
            | Outcome::Timeout { stats, .. }
            | Outcome::Inconsistent { stats } => *stats,
        }
    }
}

/// A span of time in a unit that shows it: "5 ms" under a second, else "2.5 s".
fn short(d: Duration) -> String {
    if d < Duration::from_secs(1) {
        format!("{} ms", d.as_millis())
    } else {
        format!("{:.1} s", d.as_secs_f64())
    }
}

/// A failure of the machinery, not of the search: clingo refused the program, or a
/// state names what the domain does not have.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    #[error("clingo: {0}")]
    Clingo(String),
    #[error("the state says {0}, which the domain does not have")]
    UnknownFluent(String),
    /// The search returned a plan that does not reach its target when replayed: a bug of
    /// the planner, never executed.
    #[error("a bug in the planner: the plan found for {target} fails its replay: {why}")]
    Unsound { target: String, why: String },
    /// The budget ran out before the reasoning was done (while grounding, or waiting
    /// for a grounding given up on to end).
    #[error("the reasoning ran past its budget of {} ms while {doing}", budget.as_millis())]
    OutOfTime {
        budget: std::time::Duration,
        doing: &'static str,
    },
}

impl From<clingo::ClingoError> for PlanError {
    fn from(e: clingo::ClingoError) -> Self {
        PlanError::Clingo(e.to_string())
    }
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, a) in self.steps() {
            writeln!(f, "{i:>3}  {a}")?;
        }
        Ok(())
    }
}
