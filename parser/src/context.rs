//! What the parser knows of the conversation when a sentence arrives: who is speaking,
//! what the robot just asked, and which symbols stand for the things already known.

use std::collections::BTreeMap;

/// The conversation around an utterance.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Context {
    /// The person speaking, a person symbol (`alice`): "me" and "I" are this person.
    /// `None` when the robot does not know; a command that needs "me" then says so.
    pub speaker: Option<String>,
    /// The question the robot asked and is waiting to have answered.
    pub question: Option<Question>,
    /// For answers that name a kind no question is about ("the coke is in the
    /// kitchen"): the symbol that stands for a thing of that kind (`coke` -> `coke2`).
    /// A kind not here gets `{kind}1`.
    pub instances: BTreeMap<String, String>,
}

impl Context {
    /// No speaker, no question, no known things.
    pub fn new() -> Context {
        Context::default()
    }

    /// The same context with a speaker.
    pub fn speaker(mut self, person: &str) -> Context {
        self.speaker = Some(person.to_string());
        self
    }

    /// The same context with a question pending.
    pub fn asked(mut self, question: Question) -> Context {
        self.question = Some(question);
        self
    }

    /// The same context with a known thing of a kind.
    pub fn instance(mut self, kind: &str, symbol: &str) -> Context {
        self.instances.insert(kind.to_string(), symbol.to_string());
        self
    }

    /// The symbol for a thing of `kind` when no question names it.
    pub fn instance_of(&self, kind: &str) -> String {
        self.instances
            .get(kind)
            .cloned()
            .unwrap_or_else(|| format!("{kind}1"))
    }
}

/// A question the robot asked.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Question {
    /// "Where is the pepsi?": the HRI action `askobjloc(object, person)`. Answers are
    /// about `object` (`pepsi1`), a thing of `kind` (`pepsi`).
    WhereIs { object: String, kind: String },
    /// "What can I do for you?": the action `askorder(person)`. A thing on its own
    /// ("a coke, please") is then an order.
    Order,
    /// "Who are you?": a name on its own is the speaker's.
    Name,
}

impl Question {
    /// A where-question about `object`, of the kind its symbol spells without the
    /// trailing digits (`pepsi1` is a `pepsi`).
    pub fn where_is(object: &str) -> Question {
        Question::WhereIs {
            object: object.to_string(),
            kind: object
                .trim_end_matches(|c: char| c.is_ascii_digit())
                .to_string(),
        }
    }
}
