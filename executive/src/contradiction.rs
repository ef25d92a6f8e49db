//! What does not fit the laws. Laws that no state satisfies, with the home and the
//! robot's starting state, are refused when the executive is made: there is nothing to
//! reason with, and the file is to blame. What a person says that contradicts what the
//! robot knows under the laws is set aside with a sentence to that person, and the
//! conversation goes on.

use super::roles::FluentRole;
use super::speech::Names;
use super::{ExecError, Executive, Note};
use std::collections::BTreeSet;
use std::time::Duration;
use steward_core::home::Home;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::cautious::Closer;
use steward_reasoner::focus::{mentioned_in, narrow};
use steward_reasoner::planner::{Deadline, PlanError};
use steward_reasoner::state::{State, show};
use steward_reasoner::translate::translate;

/// Checks that some state satisfies the laws of `d` given `state`, within `budget`;
/// `laws` names the file for the error (the built-in laws when `None`). A check that
/// runs past the budget gives up: steward starts without it, and the warning returned
/// says so (an order the laws cannot serve then says so itself, and laws too big to
/// check in the budget are too big to plan with in it: each order says that).
///
/// The check grounds the domain narrowed to one thing and one person (and what `state`
/// mentions), as planning does: laws that contradict themselves do so there too, and
/// grounding every thing of a big home would take seconds (three at ten times the
/// paper's home). A law that only some thing breaks shows when an order is about it:
/// its plan search finds no state, and the robot says so.
pub(super) fn check_laws(
    d: &Description,
    home: &Home,
    state: &State,
    laws: &steward_reasoner::domain::Laws,
    budget: Duration,
) -> Result<Option<String>, ExecError> {
    let deadline = Deadline::after(budget);
    let file = laws.name();
    let mut keep = mentioned_in(d, state, &[]);
    keep.extend(home.kinds.first().map(|k| Term::sym(k.instance())));
    keep.extend(home.people.first().map(|p| Term::sym(p.id.clone())));
    let narrowed = narrow(d, &keep, state);
    let closed = Closer::within(
        &narrowed.description,
        &translate(&narrowed.description),
        deadline,
    )
    .and_then(|mut closer| closer.close_within(&narrowed.state, deadline));
    match closed {
        Ok(Some(_)) => Ok(None),
        Ok(None) => Err(ExecError::Inconsistent { file }),
        Err(PlanError::OutOfTime { .. }) => Ok(Some(format!(
            "I could not check within {} that the laws of {file} fit the home and the robot's \
             starting state; I start without that check",
            super::speech::duration(budget)
        ))),
        Err(e) => Err(ExecError::Plan(e)),
    }
}

impl Executive {
    /// Whether `facts` fit what the robot knows, under the static laws, within the
    /// budget; `kept` adds things to reason about beyond those the facts mention.
    pub(super) fn fits(&mut self, facts: &State, kept: &BTreeSet<Term>) -> Result<bool, String> {
        let deadline = self.reasoning_deadline();
        let (keep, before) = self.narrowed_to(facts, kept);
        let f = self
            .cache
            .get(&self.description, &keep, deadline)
            .map_err(|e| e.to_string())?;
        // Past the budget it is an error, which the callers take as fitting: what the
        // robot was told is then taken as it is.
        let after = f
            .closer
            .update_within(&before, facts, deadline)
            .map_err(|e| e.to_string())?;
        Ok(after.is_some())
    }

    /// Tells `person` that what they said cannot be taken: it contradicts what the robot
    /// knows.
    pub(super) fn set_aside(&mut self, person: &str, told: &State) {
        let names = Names {
            home: &self.home,
            roles: &self.roles,
        };
        let what: Vec<String> = told.values().map(|(c, v)| self.in_words(c, v)).collect();
        let sentence = format!(
            "{}, {} contradicts what I know, so I leave it aside.",
            names.person(person),
            if what.is_empty() {
                "that".to_string()
            } else {
                what.join(" and ")
            }
        );
        let _ = self.robot.say(&sentence, Some(person));
        self.notes.push(Note::Said {
            to: Some(person.to_string()),
            text: sentence,
        });
    }

    /// A fact as a person would say it: "the pepsi in the kitchen".
    fn in_words(&self, c: &Term, v: &Term) -> String {
        let names = Names {
            home: &self.home,
            roles: &self.roles,
        };
        let args: Vec<String> = c.args().iter().map(ToString::to_string).collect();
        let is_true = v.name() == Some("true");
        let roles = &self.roles;
        match args.as_slice() {
            [o, l] if is_true && roles.plays(c, FluentRole::BelievedAt) => {
                format!("the {} {}", names.kind(o), names.at(l))
            }
            [o] if is_true && roles.plays(c, FluentRole::NeedsSearch) => {
                format!("nobody knowing where the {} is", names.kind(o))
            }
            _ => show(c, v),
        }
    }
}
