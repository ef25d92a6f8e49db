//! What a person says: parsed, and acted on or answered, every reply spoken to them.

use super::{Conversation, English, context, names, reply};
use steward_executive::{ExecError, Note, Replan};
use steward_parser::{Belief, Goal, NotUnderstood, Unsupported, Utterance, UtteranceKind};

impl Conversation {
    /// What a person said: parsed, and acted on or answered, every reply spoken to them.
    pub(super) fn utterance(&mut self, speaker: &str, text: &str) {
        if self.answer_word(speaker, text) {
            return;
        }
        let ctx = context(&self.exec, speaker);
        let interp = self.parser.parse(text, &ctx);
        match (interp.kind, interp.utterance) {
            (
                UtteranceKind::Command,
                Utterance::Command {
                    goal,
                    speaker: said,
                },
            ) => self.ordered(speaker, said, &goal, text),
            (_, Utterance::Answer { facts }) => self.answer(speaker, &facts),
            (_, Utterance::Stop) => self.stop(speaker),
            (_, Utterance::Identity { person }) => {
                *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = person.clone();
                let line = format!("Hello, {}.", English::of(&self.exec).names.person(&person));
                self.speak(Some(&person), &line);
            }
            (_, Utterance::Question(q)) => {
                let answer = reply::answer(&q, &self.exec, speaker);
                self.speak(Some(speaker), &answer);
            }
            (_, Utterance::Affirm | Utterance::Deny) => self.speak(Some(speaker), "OK."),
            (_, Utterance::Unsupported(u)) => self.unsupported(speaker, u),
            (_, Utterance::Unknown(why)) => self.not_understood(speaker, text, why),
            (kind, _) => self.speak(
                Some(speaker),
                &format!("I do not know what to do with that ({kind})."),
            ),
        }
    }

    /// An order: to the executive, as the speaker's, or as the person's the sentence
    /// says speaks (`said`).
    fn ordered(&mut self, speaker: &str, said: Option<String>, goal: &Goal, text: &str) {
        // "I am Bob, bring me a coke": the order is Bob's, and Bob speaks now.
        let speaker = match said {
            Some(s) => {
                *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = s.clone();
                s
            }
            None => speaker.to_string(),
        };
        match self.exec.order(&goal.rules(), &speaker, text) {
            Ok(_) => {}
            // "Follow Bob" with laws that have no following: said in plain
            // words, with what the robot can do; the goal and why in the log.
            Err(e @ ExecError::Goal(_)) => {
                self.log(&format!("steward: order not taken: {e}"));
                let can = English::of(&self.exec).can_do();
                let line = format!("I understood that, but my laws have no way to do it. {can}");
                self.speak(Some(&speaker), &line);
            }
            Err(e) => {
                let line = format!("I understood that, but I cannot plan it: {e}");
                self.speak(Some(&speaker), &line);
            }
        }
    }

    /// Something understood that the robot cannot do anything with: a greeting
    /// answered, anything else said so.
    fn unsupported(&mut self, speaker: &str, u: Unsupported) {
        match u {
            Unsupported::Greeting => {
                let line = format!("Hello, {}.", English::of(&self.exec).names.person(speaker));
                self.speak(Some(speaker), &line);
            }
            // "Open the door": what it cannot, and what it can instead.
            u @ Unsupported::Action { .. } => {
                let s = steward_executive::speech::sentence(&u.to_string());
                let can = English::of(&self.exec).can_do();
                self.speak(Some(speaker), &format!("{s}. {can}"));
            }
            u => {
                let s = steward_executive::speech::sentence(&u.to_string());
                self.speak(Some(speaker), &format!("{s}."));
            }
        }
    }

    /// Something not understood: a name given, a word not known asked about, or else
    /// said so (and the robot's question asked again of whom it waits for).
    fn not_understood(&mut self, speaker: &str, text: &str, why: NotUnderstood) {
        // "My name is Carol", a name the home does not know: a person of this run.
        if let Some(name) = names::name_in(text, false) {
            if let Ok(p) = self.known_as(&name) {
                *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = p.clone();
                if self.welcomed.as_deref() != Some(p.as_str()) {
                    let line = format!("Hello, {}.", English::of(&self.exec).names.person(&p));
                    self.speak(Some(&p), &line);
                }
            }
            return;
        }
        // A word not known, in an order or a question (not in an answer to where a
        // thing is: places learn no names): asked about, the sentence held.
        if self.exec.question().is_none_or(|(p, _)| p != speaker)
            && self.ask_about(speaker, text, &why)
        {
            return;
        }
        self.speak(Some(speaker), &format!("I did not understand that: {why}."));
        if let Some((person, thing)) = self.exec.question()
            && person == speaker
        {
            let again = English::of(&self.exec).names.ask_where(&thing, &person);
            self.speak(Some(speaker), &again);
        }
    }

    /// An answer (or news of where a thing is): told to the executive, and acknowledged
    /// ("OK, I will look on the end table.").
    fn answer(&mut self, speaker: &str, facts: &[Belief]) {
        let asp: Vec<_> = facts.iter().map(Belief::fact).collect();
        if let Err(e) = self.exec.tell(&asp, speaker) {
            let line = format!("I understood that, but it does not fit what I know: {e}");
            self.speak(Some(speaker), &line);
            return;
        }
        // What the executive made of it first: an answer set aside (it said why, to
        // them) is not acknowledged.
        let notes = self.exec.notes();
        let set_aside = notes.iter().any(|n| match n {
            Note::Said { to, .. } => to.as_deref() == Some(speaker),
            Note::Replanning { reason, .. } => {
                matches!(reason, Replan::AnswerContradicts { .. })
            }
            _ => false,
        });
        for n in notes {
            self.note(n);
        }
        if set_aside {
            return;
        }
        let ack = {
            let names = &English::of(&self.exec).names;
            match facts.first() {
                Some(Belief::At { place, .. }) => {
                    format!("OK, I will look {}.", names.at(&place.symbol))
                }
                Some(Belief::NeedSearch { .. }) => "OK, I will search for it.".to_string(),
                _ => "OK.".to_string(),
            }
        };
        self.speak(Some(speaker), &ack);
    }

    /// "stop", "never mind": the speaker's order stops (the action in flight is
    /// cancelled on the robot); the executive says when it has.
    fn stop(&mut self, speaker: &str) {
        if self.exec.cancel(None, speaker).is_err() {
            self.speak(Some(speaker), "There is nothing to stop.");
        }
    }
}
