//! What an utterance means to the robot: a command with its goal, an answer with its
//! belief facts, who the speaker is, yes or no, a question to the robot, something the
//! robot understood but cannot do, or something it did not understand (and which
//! words).

use crate::domain;
use crate::goal::Goal;
use std::fmt;
use steward_asp::{Atom, Fact, Term};

/// The kind of an utterance, as `steward parse --json` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UtteranceKind {
    Command,
    Answer,
    Identity,
    Affirm,
    Deny,
    Stop,
    Question,
    Unsupported,
    Unknown,
}

impl UtteranceKind {
    /// `"command"`, `"answer"`, ...
    pub fn as_str(self) -> &'static str {
        match self {
            UtteranceKind::Command => "command",
            UtteranceKind::Answer => "answer",
            UtteranceKind::Identity => "identity",
            UtteranceKind::Affirm => "affirm",
            UtteranceKind::Deny => "deny",
            UtteranceKind::Stop => "stop",
            UtteranceKind::Question => "question",
            UtteranceKind::Unsupported => "unsupported",
            UtteranceKind::Unknown => "unknown",
        }
    }
}

impl fmt::Display for UtteranceKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What the utterance means.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Utterance {
    /// Do something: the goal, printed by [`Goal::asp`]. `speaker` is the person the
    /// utterance itself says is speaking ("I am Alice, bring me a coke"), whom "me"
    /// then is; `None` when it says nothing of it.
    Command {
        goal: Goal,
        speaker: Option<String>,
    },
    /// An answer to the robot's question (or a statement of where a thing is): what the
    /// robot now believes.
    Answer {
        facts: Vec<Belief>,
    },
    /// The speaker is this person (a person symbol).
    Identity {
        person: String,
    },
    Affirm,
    Deny,
    /// Stop: "stop", "cancel", "never mind", "forget it", "cancel the order", "not that
    /// one". The robot stops what it does for the speaker (an order, or following them).
    Stop,
    /// A question to the robot.
    Question(Query),
    /// Understood, but nothing the robot can do with it (yet).
    Unsupported(Unsupported),
    /// Not understood.
    Unknown(NotUnderstood),
}

impl Utterance {
    pub fn kind(&self) -> UtteranceKind {
        match self {
            Utterance::Command { .. } => UtteranceKind::Command,
            Utterance::Answer { .. } => UtteranceKind::Answer,
            Utterance::Identity { .. } => UtteranceKind::Identity,
            Utterance::Affirm => UtteranceKind::Affirm,
            Utterance::Deny => UtteranceKind::Deny,
            Utterance::Stop => UtteranceKind::Stop,
            Utterance::Question(_) => UtteranceKind::Question,
            Utterance::Unsupported(_) => UtteranceKind::Unsupported,
            Utterance::Unknown(_) => UtteranceKind::Unknown,
        }
    }

    /// The ASP the reasoner takes: a command's goal rules, an answer's facts; nothing
    /// for the others.
    pub fn asp(&self) -> Vec<String> {
        match self {
            Utterance::Command { goal, .. } => goal.asp(),
            Utterance::Answer { facts } => facts.iter().map(|f| f.fact().to_string()).collect(),
            _ => Vec::new(),
        }
    }
}

/// The sort of a place.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlaceSort {
    Room,
    Furniture,
    /// A location that is not a placement: a place to go.
    Waypoint,
    Person,
}

/// A place of the home: a room, a piece of furniture, a waypoint or a person.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Place {
    pub symbol: String,
    pub sort: PlaceSort,
}

/// A belief an answer gives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Belief {
    /// `believeobjloc(object, place)`: precise for furniture or a person, vague for a
    /// room.
    At { object: String, place: Place },
    /// `-believeobjloc(object, place)`: believed not there.
    NotAt { object: String, place: Place },
    /// `needsearch(object)`: nobody knows; the robot searches.
    NeedSearch { object: String },
}

impl Belief {
    /// The fact, printed by its `Display`.
    pub fn fact(&self) -> Fact {
        let c = |s: &str| Term::sym(s);
        match self {
            Belief::At { object, place } => Fact {
                atom: Atom::new(
                    domain::BELIEVEOBJLOC.name,
                    vec![c(object), c(&place.symbol)],
                ),
                negated: false,
            },
            Belief::NotAt { object, place } => Fact {
                atom: Atom::new(
                    domain::BELIEVEOBJLOC.name,
                    vec![c(object), c(&place.symbol)],
                ),
                negated: true,
            },
            Belief::NeedSearch { object } => Fact {
                atom: Atom::new(domain::NEEDSEARCH.name, vec![c(object)]),
                negated: false,
            },
        }
    }

    /// Whether the answer names a piece of furniture or a person (precise) rather than
    /// a room (vague); `None` for "I don't know".
    pub fn precise(&self) -> Option<bool> {
        match self {
            Belief::At { place, .. } | Belief::NotAt { place, .. } => {
                Some(place.sort != PlaceSort::Room)
            }
            Belief::NeedSearch { .. } => None,
        }
    }
}

/// What a question to the robot is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Referent {
    /// A thing of a kind ("the pepsi").
    Kind(String),
    /// A thing of a category ("a drink").
    Category(String),
    /// A known thing, by symbol (a pronoun for the thing the robot asked about).
    Object(String),
    Person(String),
    Place(Place),
    /// The speaker ("me").
    Speaker,
    /// The robot itself ("you").
    Robot,
}

/// A question to the robot, with its content.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Query {
    /// "Where is the pepsi?", "where is Alice?"
    WhereIs { what: Referent },
    /// "Where are you?"
    WhereAreYou,
    /// "What are you doing?"
    WhatDoing,
    /// "What do you know (about the pepsi)?"
    WhatKnow { about: Option<Referent> },
    /// "What can you do?"
    WhatCanDo,
    /// "Who are you?", "what is your name?"
    WhoAreYou,
    /// "Do you have the pepsi?"
    Holding { what: Referent },
    /// "Have you seen the pepsi?"
    Seen { what: Referent },
    /// "Is the pepsi on the dining table?"
    IsAt {
        what: Referent,
        place: Place,
        negated: bool,
    },
    /// "How many drinks are on the end table?"
    HowMany {
        what: Referent,
        place: Option<Place>,
    },
}

/// Something understood that the robot cannot act on.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Unsupported {
    /// A command the robot has no goal for: "open the door", "clean the table" (the
    /// verb), with what it is to be done to, described, when the sentence says.
    Action {
        verb: String,
        what: Option<String>,
    },
    /// A command it has a goal for, but not with this argument ("go to the pepsi").
    Argument {
        verb: String,
        problem: String,
    },
    /// All the things of a kind, however many ("bring me the drinks"); a number of them
    /// ("two drinks") is understood.
    Plural {
        verb: String,
    },
    /// A place that is not one named place ("a coke in a room"): it could be any.
    Place {
        what: String,
    },
    Greeting,
    Thanks,
    Farewell,
    /// "Me" or "I" with no speaker known: the robot should ask who is speaking.
    NoSpeaker,
    /// A pronoun with nothing it could refer to.
    NoReferent {
        word: String,
    },
    /// An answer with no question pending and no thing named.
    NothingAsked,
    /// A statement the robot has no use for ("Alice is in the kitchen").
    Statement,
    /// Something to tell that the robot cannot tell ("a joke").
    Topic {
        topic: String,
    },
}

impl fmt::Display for Unsupported {
    /// What the robot could say back: why it cannot, or for social words, the reply in
    /// kind.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unsupported::Action {
                verb,
                what: Some(what),
            } => write!(f, "I cannot {verb} {what}"),
            Unsupported::Action { verb, what: None } => write!(f, "I cannot {verb} things"),
            Unsupported::Argument { problem, .. } => f.write_str(problem),
            Unsupported::Plural { verb } => write!(
                f,
                "say how many: I can {verb} two or more things (\"two cokes\"), not all there are"
            ),
            Unsupported::Place { what } => write!(f, "name the place: {what} could be any"),
            Unsupported::Greeting => f.write_str("hello"),
            Unsupported::Thanks => f.write_str("you are welcome"),
            Unsupported::Farewell => f.write_str("goodbye"),
            Unsupported::NoSpeaker => f.write_str("I do not know who you are"),
            Unsupported::NoReferent { word } => write!(f, "I do not know what '{word}' is"),
            Unsupported::NothingAsked => f.write_str("I did not ask anything that this answers"),
            Unsupported::Statement => f.write_str("I have no use for that statement"),
            Unsupported::Topic { .. } => f.write_str(
                "I cannot tell that yet; I can tell the time, the date, today's or \
                 tomorrow's day, my team's name, country or affiliation, or something \
                 about myself",
            ),
        }
    }
}

/// A word the parser could not place.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnplacedWord {
    /// The word, lower case.
    pub word: String,
    /// 1-based column in the text.
    pub column: usize,
    /// False for a word no lexicon entry covers here; true for a known word that no
    /// analysis of the sentence could fit in.
    pub known: bool,
    /// For an unknown word, what it may have been meant as, best first: the home's
    /// names that have it as a word, or the lexicon's words or names nearest to it.
    pub suggestions: Vec<Suggestion>,
}

/// What an unknown word may have been meant as: "did you mean pepsi?".
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Suggestion {
    /// The word or name of the lexicon, as the tokenizer writes it ("dining table").
    pub phrase: String,
    /// The home's symbol, when the phrase is a name of one (`pepsi`).
    pub symbol: Option<String>,
}

/// Why an utterance was not understood.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Reason {
    /// No words.
    Empty,
    /// More words than the parser takes at once.
    TooLong { words: usize, limit: usize },
    /// So ambiguous that the chart's work limit was reached before an analysis of the
    /// whole sentence was found.
    TooComplex,
    /// Words not in the lexicon.
    UnknownWords,
    /// Every word is known, but no analysis spans the sentence.
    NoAnalysis,
    /// An analysis whose meaning has no reading: a gap in the lexicon.
    Meaningless { logical_form: String },
}

/// An utterance not understood, with the words to ask about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotUnderstood {
    pub reason: Reason,
    pub words: Vec<UnplacedWord>,
}

impl NotUnderstood {
    /// What the robot can ask about the first unknown word: "did you mean pepsi?" (or
    /// "did you mean dining table or side table?") when the lexicon has something near
    /// it, else "what is a florp?"; `None` when every word was known.
    pub fn question(&self) -> Option<String> {
        let w = self.words.iter().find(|w| !w.known)?;
        Some(match w.suggestions.as_slice() {
            [] => {
                let article = match w.word.chars().next() {
                    Some('a' | 'e' | 'i' | 'o' | 'u') => "an ",
                    Some(c) if c.is_ascii_digit() => "",
                    _ => "a ",
                };
                format!("what is {article}{}?", w.word)
            }
            [one] => format!("did you mean {}?", one.phrase),
            [init @ .., last] => {
                let init: Vec<&str> = init.iter().map(|s| s.phrase.as_str()).collect();
                format!("did you mean {} or {}?", init.join(", "), last.phrase)
            }
        })
    }
}

impl fmt::Display for NotUnderstood {
    /// What the robot can say of it: the words, with no columns (`steward parse`
    /// shows those).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = || {
            self.words
                .iter()
                .map(|w| format!("'{}'", w.word))
                .collect::<Vec<_>>()
                .join(", ")
        };
        match &self.reason {
            Reason::Empty => f.write_str("nothing was said"),
            Reason::TooLong { words, limit } => {
                write!(
                    f,
                    "{words} words are too many: say it in parts of at most {limit}"
                )
            }
            Reason::TooComplex => f.write_str("too complex to take in at once: say it in parts"),
            Reason::UnknownWords => write!(f, "unknown words: {}", list()),
            Reason::NoAnalysis if self.words.is_empty() => {
                f.write_str("no analysis of the whole sentence")
            }
            Reason::NoAnalysis => write!(f, "no analysis fits in {}", list()),
            Reason::Meaningless { logical_form } => {
                write!(f, "the analysis {logical_form} has no reading")
            }
        }
    }
}
