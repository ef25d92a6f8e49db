//! Answers that do not come. A robot that asks a person where a thing is and hears
//! nothing must not wait for ever: once the question is asked (the action's result is
//! in) and `ExecConfig::answer_wait` passes in silence, the robot asks again, through
//! its speaker; after a second silence the question is a failed action whose outcome
//! is known: nobody answered. What that teaches goes into the state: this person was
//! asked (so the next plan does not ask them again at once) and the thing must be
//! searched for, unless someone else can be asked. The plan is then made again.

use super::roles::{ActionRole, FluentRole};
use super::speech::Names;
use super::{AfterSilence, Executive, Note, Replan, Running};
use std::time::Instant;
use steward_core::robot::Outcome;
use steward_reasoner::asp::Term;
use steward_reasoner::state::State;

/// How long a question has gone unanswered, and what was done about it.
#[derive(Debug, Clone, Default)]
pub(super) struct Silence {
    /// Since when the answer is awaited: the action's result is in, the question asked.
    since: Option<Instant>,
    /// The question was asked a second time.
    asked_again: bool,
    /// Nobody answered, twice: the step is over, failed.
    pub unanswered: bool,
}

impl Executive {
    /// Asks again, or gives up on, a question nobody answered within the wait.
    pub(super) fn check_unanswered(&mut self) {
        if !self.presence.ready() {
            return;
        }
        let wait = self.config.answer_wait;
        let Some(c) = self.current.as_mut() else {
            return;
        };
        let speaker = c.order.speaker.clone();
        let Some(r) = c.running.as_mut() else {
            return;
        };
        let Some((person, thing)) = r.asked.clone() else {
            return;
        };
        let asked = r
            .report
            .as_ref()
            .is_some_and(|rep| rep.outcome == Outcome::Succeeded);
        if r.answer.is_some() || r.cancelled_because.is_some() || !asked {
            return;
        }
        let since = *r.silence.since.get_or_insert_with(Instant::now);
        if since.elapsed() < wait {
            return;
        }
        if !r.silence.asked_again {
            r.silence.asked_again = true;
            r.silence.since = Some(Instant::now());
            self.ask_again(&person, &thing);
            return;
        }
        r.silence.unanswered = true;
        let order = c.order.id;
        let kind = self
            .symbols
            .thing(&thing)
            .map(|t| t.kind.clone())
            .unwrap_or_default();
        let before = self.notes.len();
        self.complete_step();
        let then = self.after_silence(order);
        let note = Note::Unanswered {
            person,
            thing,
            kind,
            speaker,
            then,
        };
        // Said before the order's end, if it ended: the silence is why.
        let at = self.notes[before..]
            .iter()
            .position(|n| matches!(n, Note::GaveUp { order: o, .. } if *o == order))
            .map_or(self.notes.len(), |i| before + i);
        self.notes.insert(at, note);
    }

    /// What the plan made after a silence does first, of asking someone (else) and
    /// looking; or, with the order no longer served, nothing.
    fn after_silence(&self, order: u64) -> AfterSilence {
        let Some(c) = self.current.as_ref().filter(|c| c.order.id == order) else {
            return AfterSilence::GiveUp;
        };
        let first = c.plan.steps().find(|(_, a)| {
            self.roles.is(&a.name, ActionRole::AskWhere) || self.roles.is(&a.name, ActionRole::Look)
        });
        match first {
            Some((_, a)) if self.roles.is(&a.name, ActionRole::AskWhere) => a
                .args
                .get(1)
                .cloned()
                .map_or(AfterSilence::Search, AfterSilence::Ask),
            _ => AfterSilence::Search,
        }
    }

    /// The question once more, through the robot's speaker, to the person asked.
    fn ask_again(&mut self, person: &str, thing: &str) {
        let names = Names {
            home: &self.home,
            roles: &self.roles,
        };
        let text = names.ask_where(thing, person);
        if let Err(e) = self.robot.say(&text, Some(person)) {
            self.notes
                .push(Note::Problem(format!("could not ask again: {e}")));
        }
        self.notes.push(Note::Said {
            to: Some(person.to_string()),
            text,
        });
    }

    /// For a question nobody answered: the facts its silence teaches (the person was
    /// asked; the thing must be searched for) and why the step failed.
    pub(super) fn silence_of(&self, r: &Running) -> Option<(State, Replan)> {
        if !r.silence.unanswered {
            return None;
        }
        let (person, thing) = r.asked.as_ref()?;
        let mut facts = State::new();
        let truth = Term::sym("true");
        if let Some(c) = self.roles.term(FluentRole::Asked, &[thing, person]) {
            facts.set(c, truth.clone());
        }
        if let Some(c) = self.roles.term(FluentRole::NeedsSearch, &[thing]) {
            facts.set(c, truth);
        }
        Some((
            facts,
            Replan::Unanswered {
                person: person.clone(),
            },
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::Scripted;
    use super::super::{AfterSilence, ExecConfig, Executive, Note};
    use std::time::{Duration, Instant};
    use steward_core::home::Home;
    use steward_core::robot::{ActionId, ActionReport, Outcome, RobotEvent};
    use steward_reasoner::asp::Term;

    /// Polls until a note matches, or five seconds pass; returns every note seen.
    fn until(e: &mut Executive, found: impl Fn(&Note) -> bool) -> Vec<Note> {
        let mut notes = e.notes();
        let start = Instant::now();
        while !notes.iter().any(&found) && start.elapsed() < Duration::from_secs(5) {
            notes.extend(e.poll(Duration::from_millis(5)));
        }
        notes
    }

    /// The question nobody answers: asked again once, then over, with what its silence
    /// teaches in the state, and the order planned again.
    #[test]
    fn a_question_nobody_answers_is_asked_again_then_taken_as_unanswered() {
        let robot = Scripted::default();
        let config = ExecConfig {
            validate: false,
            answer_wait: Duration::from_millis(20),
            ..ExecConfig::default()
        };
        let mut e = Executive::new(
            Home::paper(),
            Default::default(),
            Box::new(robot.clone()),
            config,
        )
        .unwrap();
        let goal = "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).";
        e.order_text(goal, "alice", "bring me a pepsi").unwrap();
        robot.push(RobotEvent::Result(ActionReport {
            id: ActionId(1),
            outcome: Outcome::Succeeded,
            place: None,
            percept: None,
            met: None,
        }));
        let notes = until(&mut e, |n| matches!(n, Note::Unanswered { .. }));
        let again = notes
            .iter()
            .filter(
                |n| matches!(n, Note::Said { text, .. } if text == "Alice, where is the pepsi?"),
            )
            .count();
        assert_eq!(again, 2, "asked, then asked again: {notes:#?}");
        let silence = notes.iter().find_map(|n| match n {
            Note::Unanswered { person, then, .. } => Some((person.clone(), then.clone())),
            _ => None,
        });
        assert_eq!(
            silence,
            Some(("alice".into(), AfterSilence::Search)),
            "{notes:#?}"
        );
        let truth = Term::sym("true");
        let asked = Term::app("asked", vec![Term::sym("pepsi1"), Term::sym("alice")]);
        let search = Term::app("needsearch", vec![Term::sym("pepsi1")]);
        assert_eq!(e.state().get(&asked), Some(&truth));
        assert_eq!(e.state().get(&search), Some(&truth));
        // The new plan does not ask her again.
        let doing = e.doing().expect("the order goes on");
        assert_ne!(doing.action.name, "askobjloc", "{notes:#?}");
    }
}
