//! What a planner plans for: a goal in the paper's form or a BC file's query, kept
//! typed so that the planner can write its own `check` part and check each plan it
//! finds against it.

use crate::bc::model::{Description, Query};
use crate::goal::holds::{Run, Unmet, query_holds_in};
use crate::goal::{Goal, query_part};
use crate::translate::Block;

/// A goal or a query.
#[derive(Debug, Clone)]
pub enum Target {
    Goal(Goal),
    Query(Query),
}

impl Target {
    /// The `check(t)` part, its atoms named with `tag`.
    pub(crate) fn check_part(&self, d: &Description, tag: &str) -> Vec<Block> {
        match self {
            Target::Goal(g) => g.check_part(d, tag),
            Target::Query(q) => query_part(d, q, tag),
        }
    }

    /// Whether the target holds in a plan's run.
    pub(crate) fn holds_in(&self, run: &Run) -> Result<(), Unmet> {
        match self {
            Target::Goal(g) => g.holds_in(run),
            Target::Query(q) => query_holds_in(q, run),
        }
    }

    /// What the target is, in a few words, for messages.
    pub fn name(&self) -> String {
        match self {
            Target::Goal(g) => format!("the goal {}", g.text.replace('\n', " ")),
            Target::Query(q) => format!("query {}", q.label),
        }
    }
}

impl From<Goal> for Target {
    fn from(g: Goal) -> Target {
        Target::Goal(g)
    }
}

impl From<Query> for Target {
    fn from(q: Query) -> Target {
        Target::Query(q)
    }
}
