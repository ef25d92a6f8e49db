//! Taking facts into the belief state: closed under the static laws (the cautious
//! closure) with the effects of the action that brought them, or, without the time or
//! the cautious reasoning for that, taken as they are.

use super::people::people_move;
use crate::focused::Focused;
use crate::roles::{FluentRole, Roles};
use crate::{Executive, Note};
use std::collections::BTreeSet;
use steward_core::robot::ActionCall;
use steward_reasoner::asp::Term;
use steward_reasoner::focus::{mentioned_in, narrow};
use steward_reasoner::planner::{Deadline, PlanError};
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
        match self.apply_closed(facts, kept, effects_of) {
            Ok(()) => Ok(()),
            // Laws or a home too big to reason about in the budget: what was observed
            // is still taken, as it is, and what the laws would derive is left open.
            Err(Stopped::OutOfTime(e)) => self.unclosed_in_time(&e, facts),
            Err(Stopped::Failed(e)) => Err(e),
        }
    }

    /// [`Executive::apply`] but for running out of time, which its caller handles: the
    /// state is changed only once every search has ended.
    fn apply_closed(
        &mut self,
        facts: &State,
        kept: &BTreeSet<Term>,
        effects_of: Option<Option<&ActionCall>>,
    ) -> Result<(), Stopped> {
        let deadline = self.reasoning_deadline();
        let (keep, before) = self.narrowed_to(facts, kept);
        let f = self.cache.get(&self.description, &keep, deadline)?;
        let all = with_effects(f, &before, facts, effects_of, deadline)?;
        if !self.config.cautious {
            // Without cautious reasoning what was observed and the action's effects are
            // not closed under the static laws: what they would derive is left open, a
            // possible world the planner chooses.
            self.take_unclosed(&all);
            return Ok(());
        }
        let (after, moved) = closed(f, &before, &all, facts, &self.roles, deadline)?;
        self.take_closed(&before, &after, &moved);
        Ok(())
    }

    /// Takes the closed state `after` for the narrowed `before`: what it no longer
    /// holds forgotten, and where the people who `moved` are left open.
    fn take_closed(&mut self, before: &State, after: &State, moved: &[String]) {
        for who in moved {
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

/// Why facts could not be applied closed: the reasoning ran out of time (the facts are
/// then taken as they are), or it failed, or the facts contradict what the robot knows.
enum Stopped {
    OutOfTime(PlanError),
    Failed(String),
}

impl From<PlanError> for Stopped {
    fn from(e: PlanError) -> Stopped {
        match e {
            e @ PlanError::OutOfTime { .. } => Stopped::OutOfTime(e),
            e => Stopped::Failed(e.to_string()),
        }
    }
}

/// What was observed, with the effects of the action that brought it (`effects_of`,
/// when it was an action's), from the narrowed state `before`.
fn with_effects(
    f: &mut Focused,
    before: &State,
    facts: &State,
    effects_of: Option<Option<&ActionCall>>,
    deadline: Deadline,
) -> Result<State, Stopped> {
    let mut all = State::new();
    // The action's effects are what it changes in regular fluents; the values it
    // leaves as they were would only fight what was observed with them, and the
    // statically determined ones follow again from the rest.
    let progressed = match effects_of {
        Some(action) => f.progressor.after_within(before, action, deadline)?,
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
    Ok(all)
}

/// The state `before` updated with `all` (what was observed and the action's effects)
/// and closed under the static laws; and the people, if any, whose ruled-out sites had
/// to be forgotten for a world to remain.
fn closed(
    f: &mut Focused,
    before: &State,
    all: &State,
    facts: &State,
    roles: &Roles,
    deadline: Deadline,
) -> Result<(State, Vec<String>), Stopped> {
    if let Some(s) = f.closer.update_within(before, all, deadline)? {
        return Ok((s, Vec::new()));
    }
    // The effects and what was seen disagree: what was seen wins.
    if let Some(s) = f.closer.update_within(before, facts, deadline)? {
        return Ok((s, Vec::new()));
    }
    // Still no world: a person can be at no site the robot has not ruled out. People
    // move, and looks miss: what ruled those sites out is forgotten, and every site may
    // be looked at again.
    let (reopened, moved) = people_move(before, facts, roles);
    let again = f.closer.update_within(&reopened, facts, deadline)?;
    let after = again.filter(|_| !moved.is_empty()).ok_or_else(|| {
        Stopped::Failed(format!("what I observed contradicts what I know: {facts}"))
    })?;
    Ok((after, moved))
}
