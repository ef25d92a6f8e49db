//! How what the robot does reads at the terminal and what it says aloud: the lines each
//! note of the executive prints as, which notes are spoken (one function, [`spoken`]),
//! the log's lines; and the context in which what a person says is parsed.

use super::english::English;
use steward_executive::{Executive, Note, Replan};
use steward_parser::{Context, Question};
use steward_reasoner::state::show;

/// A sentence the robot says through its speaker, and the person it is for.
#[derive(Debug, Clone, PartialEq)]
pub struct Speech {
    pub to: Option<String>,
    pub text: String,
}

/// Which of the executive's notes the robot says aloud (through `Robot::say`), and
/// what: an order served ("Here is your coke, Alice."), an order given up and why, an
/// order queued behind others, a question nobody answered and what the robot does
/// instead ("Alice did not answer; I will look for it myself."), each to the person
/// whose order it is. The executive
/// speaks for itself only where speaking is part of an action (a question, the answer
/// to a question asked during one, a report): those come as `Note::Said`, already
/// spoken. The conversation speaks, besides, every reply to what a person says
/// (greetings, answers to questions, "I did not understand that", acknowledgements of an
/// answer or a stop) and the robot's progress when a search moves on ("I could not find
/// the coke on the side board; I will try the cabinet."). Nothing else is spoken: plans,
/// percepts, warnings and the log are for the console.
pub fn spoken(note: &Note, en: &English) -> Option<Speech> {
    let (to, text) = match note {
        Note::Finished {
            speaker, served, ..
        } => (speaker, en.served(served)),
        Note::GaveUp { speaker, why, .. } => (speaker, en.abandoned(why)),
        Note::Unanswered {
            person,
            speaker,
            then,
            ..
        } => (speaker, en.unanswered(person, then)),
        Note::Queued { speaker, ahead, .. } => {
            let before = match ahead {
                1 => "the order before it".to_string(),
                n => format!("the {n} orders before it"),
            };
            (speaker, format!("OK, I will do that after {before}."))
        }
        _ => return None,
    };
    Some(Speech {
        to: Some(to.clone()),
        text,
    })
}

/// The lines a note prints as besides its speech, for a conversation whose speaker is
/// `speaker`. By default: what the robot does, one plain line an action, and the order's
/// end; the planner's reasoning (plans, assumptions, what it saw and was told, in ASP)
/// only when `verbose`. Heard speech is not printed here: the caller parses it.
pub fn note(note: &Note, en: &English, verbose: bool, speaker: &str) -> Vec<String> {
    if verbose && let Some(lines) = reasoning(note, en) {
        return lines;
    }
    match note {
        Note::Said { text, .. } => vec![format!("robot: {text}")],
        Note::Asking { person, .. } if person != speaker => {
            vec![format!(
                "  (the robot waits for {person}'s answer: ':as {person}' to answer for them)"
            )]
        }
        Note::Started { action, .. } if !verbose => vec![format!("  ({})", en.doing(action))],
        Note::Replanning {
            reason: Replan::Failed { reason, .. },
            ..
        } if !verbose => vec![format!("  (that did not work: {reason})")],
        Note::Queued { order, ahead, .. } => {
            vec![format!("  order {order} queued, {ahead} before it")]
        }
        Note::Finished { order, .. } => vec![format!("  order {order} done")],
        Note::GaveUp { order, .. } => vec![format!("  order {order} abandoned")],
        Note::RobotLost => vec!["  the robot is gone: the order waits until it is back".into()],
        Note::RobotBack => vec!["  the robot is back".into()],
        Note::RobotsWord(said) => vec![format!(
            "  the robot's own account differs from what I remembered, and I take its word: {}",
            said.join("; ")
        )],
        _ => vec![],
    }
}

/// The planner's reasoning, for `-v`: plans with what they assume, each action's start
/// and end, what was seen and told, why a replan happened, in the planner's own terms.
fn reasoning(note: &Note, en: &English) -> Option<Vec<String>> {
    let lines = match note {
        Note::Planned {
            order,
            actions,
            assumed,
            millis,
            stats,
        } => {
            let ms = |d: std::time::Duration| d.as_secs_f64() * 1000.0;
            let mut out = vec![format!(
                "  plan for order {order} ({} actions, {millis:.0} ms: grounding {:.0}, \
                 solving {:.0}, checking {:.0}, {} horizons): {}",
                actions.len(),
                ms(stats.ground),
                ms(stats.solve),
                ms(stats.replay),
                stats.horizons,
                actions.join(", ")
            )];
            if !assumed.is_empty() {
                out.push(format!("  assuming: {}", assumed.join(" ")));
            }
            out
        }
        Note::Started { id, action } => vec![
            format!("  ({})", en.doing(action)),
            format!("  [{id}] {action} ..."),
        ],
        Note::Ended {
            id,
            action,
            outcome,
        } => vec![format!("  [{id}] {action}: {}", en.ended(outcome))],
        Note::Learned(lines) => lines.iter().map(|l| format!("  seen: {l}")).collect(),
        Note::Told(facts) => vec![format!("  told: {}", facts.join(" "))],
        Note::Harmless(diffs) => {
            let d: Vec<String> = diffs
                .iter()
                .map(|d| {
                    format!(
                        "{} (I expected {})",
                        show(&d.fluent, &d.found),
                        show(&d.fluent, &d.expected)
                    )
                })
                .collect();
            vec![format!("  not as expected, but harmless: {}", d.join(", "))]
        }
        Note::Replanning { reason, .. } => {
            vec![format!("  replanning: {}", asp_reason(reason, en))]
        }
        Note::Problem(p) => vec![format!("  warning: {p}")],
        _ => return None,
    };
    Some(lines)
}

/// A replan's reason with its discrepancies in ASP, as the planner sees them.
fn asp_reason(why: &Replan, en: &English) -> String {
    match why {
        Replan::Discrepancy { differs, .. } => {
            let d: Vec<String> = differs
                .iter()
                .map(|d| {
                    format!(
                        "{} (I expected {})",
                        show(&d.fluent, &d.found),
                        show(&d.fluent, &d.expected)
                    )
                })
                .collect();
            format!("not as I assumed: {}", d.join(", "))
        }
        Replan::Failed { reason, .. } => reason.clone(),
        other => en.replan(other),
    }
}

/// The line a note writes to the log (stderr), if it is one for the log: a message from
/// the robot that was not used, and a warning. A misbehaving robot can send many, and
/// they are for whoever integrates it, not for the person the robot serves.
pub fn log_line(note: &Note, verbose: bool) -> Option<String> {
    match note {
        Note::Skipped(why) => Some(format!("steward: {why}")),
        Note::Problem(p) if !verbose => Some(format!("steward: warning: {p}")),
        _ => None,
    }
}

/// What the parser needs to know to read what `speaker` says: who speaks, the question
/// the robot waits for them to answer, and the thing symbols of each kind.
pub fn context(exec: &Executive, speaker: &str) -> Context {
    let mut ctx = Context::new().speaker(speaker);
    if let Some((person, thing)) = exec.question()
        && person == speaker
    {
        ctx = ctx.asked(Question::where_is(&thing));
    }
    for k in &exec.home().kinds {
        if let Some(t) = exec.things_of(&k.id).first() {
            ctx = ctx.instance(&k.id, t);
        }
    }
    ctx
}
