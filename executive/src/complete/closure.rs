//! Taking facts into the belief state: closed under the static laws (the cautious
//! closure) with the effects of the action that brought them, or, without the time or
//! the cautious reasoning for that, taken as they are.

use super::people::people_move;
use crate::roles::FluentRole;
use crate::{Executive, Note};
use std::collections::BTreeSet;
use steward_core::robot::ActionCall;
use steward_reasoner::asp::Term;
use steward_reasoner::focus::{mentioned_in, narrow};
use steward_reasoner::planner::PlanError;
use steward_reasoner::state::State;

impl Executive {
    /// Laws or a home too big to reason about in the budget: what was observed is still
    /// taken, as it is, and what the laws would derive from it is left open.
    fn unclosed_in_time(&mut self, e: &PlanError, facts: &State) -> Result<(), String> {
        self.notes.push(Note::Problem(format!(
            "{e}: I take what I observed as it is, without what the laws derive from it"
        )));
        let mut all = State::new();
        for (c, v) in facts.values() {
            all.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            all.exclude(c.clone(), v.clone());
        }
        self.take_unclosed(&all);
        Ok(())
    }

    /// Applies facts to the state, closed under the static laws; `kept` adds things to
    /// reason about beyond those the facts mention.
    pub(crate) fn apply(
        &mut self,
        facts: &State,
        kept: &BTreeSet<Term>,
        effects_of: Option<Option<&ActionCall>>,
    ) -> Result<(), String> {
        let deadline = self.reasoning_deadline();
        let (keep, before) = self.narrowed_to(facts, kept);
        let f = match self.cache.get(&self.description, &keep, deadline) {
            Ok(f) => f,
            // Laws or a home too big to reason about in the budget: what was observed
            // is still taken, as it is, and what the laws would derive is left open.
            Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
            Err(e) => return Err(e.to_string()),
        };
        let mut all = State::new();
        // The action's effects are what it changes in regular fluents; the values it
        // leaves as they were would only fight what was observed with them, and the
        // statically determined ones follow again from the rest.
        let progressed = match effects_of {
            Some(action) => match f.progressor.after_within(&before, action, deadline) {
                Ok(p) => p,
                Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
                Err(e) => return Err(e.to_string()),
            },
            None => None,
        };
        if let Some(effects) = progressed {
            for (c, v) in effects.values() {
                if before.get(c) != Some(v) && f.closer.is_regular(c) {
                    all.set(c.clone(), v.clone());
                }
            }
        }
        for (c, v) in facts.values() {
            all.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            all.exclude(c.clone(), v.clone());
        }
        if !self.config.cautious {
            // Without cautious reasoning what was observed and the action's effects are
            // not closed under the static laws: what they would derive is left open, a
            // possible world the planner chooses.
            self.take_unclosed(&all);
            return Ok(());
        }
        let mut moved = Vec::new();
        let first = match f.closer.update_within(&before, &all, deadline) {
            Ok(s) => s,
            Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
            Err(e) => return Err(e.to_string()),
        };
        let after = match first {
            Some(s) => s,
            // The effects and what was seen disagree: what was seen wins.
            None => match f.closer.update_within(&before, facts, deadline) {
                Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
                Err(e) => return Err(e.to_string()),
                Ok(Some(s)) => s,
                Ok(None) => {
                    // Still no world: a person can be at no site the robot has not
                    // ruled out. People move, and looks miss: what ruled those sites
                    // out is forgotten, and every site may be looked at again.
                    let (reopened, who) = people_move(&before, facts, &self.roles);
                    moved = who;
                    let again = match f.closer.update_within(&reopened, facts, deadline) {
                        Ok(s) => s,
                        Err(e @ PlanError::OutOfTime { .. }) => {
                            return self.unclosed_in_time(&e, facts);
                        }
                        Err(e) => return Err(e.to_string()),
                    };
                    again.filter(|_| !moved.is_empty()).ok_or_else(|| {
                        format!("what I observed contradicts what I know: {facts}")
                    })?
                }
            },
        };
        for who in &moved {
            if let Some(c) = self.roles.term(FluentRole::PersonAt, &[who]) {
                self.state.forget(&c);
            }
        }
        if !moved.is_empty() {
            self.notes.push(Note::Learned(vec![format!(
                "I have ruled out every place for {}: people move, so I look again",
                moved.join(" and ")
            )]));
        }
        for (c, _) in before.values() {
            if after.get(c).is_none() {
                self.state.forget(c);
            }
        }
        for (c, v) in after.values() {
            self.state.set(c.clone(), v.clone());
        }
        for (c, v) in after.exclusions() {
            self.state.exclude(c.clone(), v.clone());
        }
        Ok(())
    }

    /// Takes values into the state as they are, not closed under the static laws: what
    /// those would derive is left open.
    fn take_unclosed(&mut self, all: &State) {
        for (c, v) in all.values() {
            self.state.set(c.clone(), v.clone());
            self.observed.insert(c.clone());
        }
        for (c, v) in all.exclusions() {
            self.state.exclude(c.clone(), v.clone());
            self.observed.insert(c.clone());
        }
        self.open_derivable();
    }

    /// What percepts or people told the robot: into the state, and the rest of the plan
    /// checked in the background.
    pub(crate) fn learn(&mut self, facts: &State, lines: Vec<String>) {
        self.remake_domain();
        let kept = self
            .current
            .as_ref()
            .map(|c| c.kept.clone())
            .unwrap_or_default();
        if let Err(e) = self.apply(facts, &kept, None) {
            self.notes.push(Note::Problem(e));
            return;
        }
        if !lines.is_empty() {
            self.last_learned = lines.clone();
            self.notes.push(Note::Learned(lines));
        }
        self.validate();
    }

    /// The things `facts` mention and `kept`, and the belief state narrowed to them: what
    /// updating or checking with `facts` reasons about.
    pub(crate) fn narrowed_to(
        &self,
        facts: &State,
        kept: &BTreeSet<Term>,
    ) -> (BTreeSet<Term>, State) {
        let terms: Vec<&Term> = facts
            .values()
            .flat_map(|(c, v)| [c, v])
            .chain(facts.exclusions().flat_map(|(c, v)| [c, v]))
            .collect();
        let mut keep = mentioned_in(&self.description, &State::new(), &terms);
        keep.extend(kept.iter().cloned());
        let before = narrow(&self.description, &keep, &self.state).state;
        (keep, before)
    }
}
