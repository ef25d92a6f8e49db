//! What the executive tells its caller, as data: what happened, never how to say it.
//!
//! A replan carries its reason as a [`Replan`], an order's end as a [`Served`] or an
//! [`Abandoned`]; the caller (the conversation) makes the English from them in one
//! place, and no control flow anywhere reads a note's text.

use std::time::Duration;
use steward_core::robot::{ActionCall, ActionId};
use steward_reasoner::asp::Term;

/// What happened, for the person the robot serves and the log.
#[derive(Debug, Clone, PartialEq)]
pub enum Note {
    /// The robot said this (to this person): a question it asks as part of an action,
    /// an answer to a question it was asked during one, a report. Already spoken.
    Said {
        to: Option<String>,
        text: String,
    },
    /// The robot asked a person where a thing is, and waits for the answer.
    Asking {
        person: String,
        thing: String,
        kind: String,
    },
    /// Nobody answered the robot's question (asked twice): `person` was asked where
    /// `thing` (of `kind`) is, for the order of `speaker`; what the robot does `then`.
    Unanswered {
        person: String,
        thing: String,
        kind: String,
        speaker: String,
        then: AfterSilence,
    },
    /// A plan was made for an order.
    Planned {
        order: u64,
        actions: Vec<String>,
        assumed: Vec<String>,
        millis: f64,
        /// Where the planner's time went (grounding, solving, the replay's check).
        stats: steward_reasoner::planner::Stats,
    },
    Started {
        id: ActionId,
        action: ActionCall,
    },
    /// An action ended.
    Ended {
        id: ActionId,
        action: ActionCall,
        outcome: ActionEnd,
    },
    /// What a percept or result taught the robot.
    Learned(Vec<String>),
    /// What a person's answer told it.
    Told(Vec<String>),
    /// Observations other than the plan expected, which do not stop it.
    Harmless(Vec<Difference>),
    Replanning {
        order: u64,
        reason: Replan,
    },
    Queued {
        order: u64,
        speaker: String,
        ahead: usize,
    },
    /// An order was served.
    Finished {
        order: u64,
        speaker: String,
        served: Served,
    },
    /// An order ended unserved.
    GaveUp {
        order: u64,
        speaker: String,
        why: Abandoned,
    },
    /// Something a person said that the robot's microphone heard: the caller parses it.
    Heard {
        speaker: Option<String>,
        text: String,
    },
    RobotLost,
    RobotBack,
    /// What the robot said of itself (asked at start, or on its return) where it
    /// differs from what the executive knew: taken over the memory, each a phrase in
    /// the first person ("the pepsi (pepsi1) is in my gripper").
    RobotsWord(Vec<String>),
    /// A fault worth a warning: planning that failed inside, a cancel that could not be
    /// sent.
    Problem(String),
    /// A message from the robot that was not used, and why: one the bridge could not
    /// read, or a result for an action the executive no longer waits for. For the log,
    /// not for the person.
    Skipped(String),
}

/// What the robot does after a question nobody answered: asks this other person, searches
/// (whatever the new plan does first that is not asking), or gives the order up.
#[derive(Debug, Clone, PartialEq)]
pub enum AfterSilence {
    Ask(String),
    Search,
    GiveUp,
}

/// How an action ended.
#[derive(Debug, Clone, PartialEq)]
pub enum ActionEnd {
    Succeeded,
    /// The robot says it failed (`Replan::Failed`, with the robot's reason); or it
    /// succeeded but what it reported cannot be used (an answer that contradicts what
    /// the robot knows).
    Failed(Replan),
    /// The executive cancelled it, for this reason.
    Cancelled(Replan),
}

/// A fluent whose observed value is not the one the plan expected.
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    pub fluent: Term,
    pub found: Term,
    pub expected: Term,
}

/// Why the executive plans an order again (or cancels the action in flight to).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Replan {
    /// After an action, the state differs from what the plan expected in a way that
    /// breaks the rest of it; `answer_of` is the person whose answer it was, if the
    /// action asked one.
    Discrepancy {
        answer_of: Option<String>,
        differs: Vec<Difference>,
    },
    /// The action failed, with the robot's reason.
    Failed { action: ActionCall, reason: String },
    /// The same action failed the same way twice (this way): the robot cannot get past
    /// it.
    FailedAgain(Box<Replan>),
    /// The background check found the rest of the plan broken by what was seen (what
    /// the last percepts taught, in the log's words).
    PlanBroken { seen: Vec<String> },
    /// The background check found a shorter plan.
    Shorter,
    /// The robot gave no answer to the action within its deadline (`waited`, the
    /// deadline of its kind, or later if the robot said it was still at it): what it
    /// did is unknown, and nothing it did not see meanwhile is evidence.
    NoAnswer {
        action: ActionCall,
        waited: Duration,
    },
    /// A person's answer contradicts what the robot knows.
    AnswerContradicts { person: String },
    /// The person asked did not answer, asked twice.
    Unanswered { person: String },
    /// A person stopped the order.
    Stopped { by: String },
    /// The robot came back after it was gone (`percept`: it said where it stands).
    RobotBack { percept: bool },
}

/// How an order was served.
#[derive(Debug, Clone, PartialEq)]
pub enum Served {
    /// A thing was handed over to a person.
    Delivered { thing: String, person: String },
    /// The goal held before any action.
    AlreadyDone,
    /// The plan's last action is done (following someone ends when they say stop);
    /// what was asked, in the person's words.
    Done { text: String },
}

/// Why an order ended unserved.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Abandoned {
    /// No plan reaches the goal after asking and looking: the thing was not found
    /// where it was searched (a kind or category symbol, the furniture searched), and
    /// whether it slipped out of the basket first.
    NotFound {
        kind: String,
        searched: Vec<String>,
        slipped: bool,
    },
    /// No plan of up to `max_steps` actions does it, from the start.
    NoPlan { max_steps: u32 },
    /// The planner ran out of time.
    Timeout { budget: Duration },
    /// What the robot knows contradicts its laws.
    Inconsistent,
    /// The plan found failed its check: a fault of the planner's.
    Unsound,
    /// Planning failed inside.
    Internal,
    /// More replans than allowed; the last reason.
    TooManyReplans { attempts: u32, last: Replan },
    /// The same action failed twice: the last (one or two) different failures, first
    /// to last, and the kind asked for, if any.
    Failed {
        kind: Option<String>,
        reasons: Vec<Replan>,
    },
    /// A person cancelled it.
    Cancelled { by: String },
}
