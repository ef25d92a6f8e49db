//! From the logical form of the best analysis to an [`Utterance`]: which reading the
//! analysis's category calls for (a command, a statement, a question, an interjection,
//! or a fragment: a place or a noun phrase on its own), and the reading itself.

mod command;
mod question;
pub(crate) mod refer;
mod statement;

use crate::context::Context;
use crate::lf;
use crate::utterance::{NotUnderstood, Reason, Unsupported, Utterance};
use crate::vocabulary::Vocabulary;
use refer::Np;
use steward_grammar::{Category, Term};

/// The categories a whole utterance may have, and what each is read as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Top {
    /// `S[imp]`: a command.
    Command,
    /// `S[dcl]`: a statement (an answer, who the speaker is).
    Statement,
    /// `S[wh]`, `S[q]`: a question to the robot.
    Question,
    /// `S[intj]`: yes, no, hello, thanks, goodbye, stop.
    Interjection,
    /// `PP[loc]`: a place on its own, "on the dining table".
    Place,
    /// `NP`: a noun phrase on its own, "the dining table", "Alice", "a coke please".
    NounPhrase,
}

impl Top {
    /// The reading a category calls for, if it is a whole utterance.
    pub fn of(c: &Category) -> Option<Top> {
        match (c.base()?, c.feature_value()) {
            ("S", Some("imp")) => Some(Top::Command),
            ("S", Some("dcl")) => Some(Top::Statement),
            ("S", Some("wh" | "q")) => Some(Top::Question),
            ("S", Some("intj")) => Some(Top::Interjection),
            ("PP", Some("loc")) => Some(Top::Place),
            ("NP", _) => Some(Top::NounPhrase),
            _ => None,
        }
    }
}

/// A predicate's name and arguments as a slice, for matching:
/// `match shape(&t.as_predicate()) { Some((lf::AND, [l, r])) => ... }`.
pub(crate) fn shape<'a, 'b>(
    p: &'b Option<(&'a str, Vec<&'a Term>)>,
) -> Option<(&'a str, &'b [&'a Term])> {
    p.as_ref().map(|(n, a)| (*n, a.as_slice()))
}

/// Why a logical form gives no supported reading.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Problem {
    /// Understood, not actionable.
    Unsupported(Unsupported),
    /// A logical form with no reading (the printed term): a gap in the lexicon.
    Meaningless(String),
}

impl Problem {
    pub(crate) fn place(n: &Np, vocab: &Vocabulary) -> Problem {
        Problem::Unsupported(Unsupported::Place {
            what: refer::describe(n, vocab),
        })
    }

    pub(crate) fn argument(verb: &str, problem: &str) -> Problem {
        Problem::Unsupported(Unsupported::Argument {
            verb: verb.to_string(),
            problem: problem.to_string(),
        })
    }
}

impl From<Unsupported> for Problem {
    fn from(u: Unsupported) -> Problem {
        Problem::Unsupported(u)
    }
}

/// A reading and the remarks made while reading it (what of the sentence the goal
/// leaves out, and why).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Reading {
    pub utterance: Utterance,
    pub notes: Vec<String>,
}

/// What readers share: the conversation, the home, and the notes made so far.
pub(crate) struct Reader<'a> {
    pub ctx: &'a Context,
    pub vocab: &'a Vocabulary,
    pub notes: Vec<String>,
}

impl Reader<'_> {
    /// The speaker's symbol, when it is one ASP can use.
    pub(crate) fn speaker(&self) -> Result<String, Problem> {
        match &self.ctx.speaker {
            Some(s) if steward_asp::is_constant(s) => Ok(s.clone()),
            _ => Err(Unsupported::NoSpeaker.into()),
        }
    }
}

/// A command read with the person it names as the speaker.
fn as_speaker(who: &Term, command: &Term, ctx: &Context, vocab: &Vocabulary) -> Reading {
    let person = match refer::np(who, vocab).map(|n| n.head) {
        Ok(refer::Head::Person(p)) => p,
        _ => {
            return Reading {
                utterance: Utterance::Unsupported(Unsupported::Statement),
                notes: Vec::new(),
            };
        }
    };
    let ctx = Context {
        speaker: Some(person.clone()),
        ..ctx.clone()
    };
    let mut reading = interpret(Top::Command, command, &ctx, vocab);
    if let Utterance::Command { speaker, .. } = &mut reading.utterance {
        *speaker = Some(person);
    }
    reading
}

/// Reads a logical form as the utterance its category calls for.
pub(crate) fn interpret(top: Top, t: &Term, ctx: &Context, vocab: &Vocabulary) -> Reading {
    let mut reader = Reader {
        ctx,
        vocab,
        notes: Vec::new(),
    };
    // "I am Alice, bring me a coke": the command, with Alice as the speaker.
    if top == Top::Command
        && let Some((lf::AS, [who, command])) = shape(&t.as_predicate())
    {
        return as_speaker(who, command, ctx, vocab);
    }
    let result = match top {
        Top::Command => command::read(&mut reader, t),
        Top::Statement => statement::read(&mut reader, t),
        Top::Question => question::read(&reader, t),
        Top::Interjection => statement::interjection(t),
        Top::Place => statement::place_fragment(&mut reader, t),
        Top::NounPhrase => statement::np_fragment(&mut reader, t),
    };
    let utterance = match result {
        Ok(u) => u,
        Err(Problem::Unsupported(u)) => Utterance::Unsupported(u),
        Err(Problem::Meaningless(logical_form)) => Utterance::Unknown(NotUnderstood {
            reason: Reason::Meaningless { logical_form },
            words: Vec::new(),
        }),
    };
    Reading {
        utterance,
        notes: reader.notes,
    }
}
