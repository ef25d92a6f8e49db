//! How what the robot does reads at the terminal: one line or a few for each note of
//! the executive, and the log's lines; and the context in which what a person says is parsed.

use steward_executive::{Executive, Note};
use steward_parser::{Context, Question};

/// The lines a note prints as, for a conversation whose speaker is `speaker`. Heard
/// speech is not printed here: the caller parses it.
pub fn note(note: &Note, verbose: bool, speaker: &str) -> Vec<String> {
    match note {
        Note::Said { text, .. } => vec![format!("robot: {text}")],
        Note::Asking { person, .. } if person != speaker => {
            vec![format!(
                "  (the robot waits for {person}'s answer: ':as {person}' to answer for them)"
            )]
        }
        Note::Asking { .. } => vec![],
        Note::Planned {
            order,
            actions,
            assumed,
            millis,
        } => {
            if verbose {
                let mut out = vec![format!(
                    "  plan for order {order} ({} actions, {millis:.0} ms): {}",
                    actions.len(),
                    actions.join(", ")
                )];
                if !assumed.is_empty() {
                    out.push(format!("  assuming: {}", assumed.join(" ")));
                }
                out
            } else {
                vec![format!(
                    "  plan ({} actions, {millis:.0} ms): {}",
                    actions.len(),
                    actions.join(" ")
                )]
            }
        }
        Note::Started { id, action } if verbose => vec![format!("  [{id}] {action} ...")],
        Note::Started { .. } => vec![],
        Note::Ended {
            id,
            action,
            outcome,
        } => vec![format!("  [{id}] {action}: {outcome}")],
        Note::Learned(lines) => lines.iter().map(|l| format!("  seen: {l}")).collect(),
        Note::Told(facts) => vec![format!("  told: {}", facts.join(" "))],
        Note::Harmless(diffs) if verbose => vec![format!(
            "  not as expected, but harmless: {}",
            diffs.join(", ")
        )],
        Note::Harmless(_) => vec![],
        Note::Replanning { reason, .. } => vec![format!("  replanning: {reason}")],
        Note::Queued { order, ahead } => vec![format!("  order {order} queued, {ahead} before it")],
        Note::Finished { order, .. } => vec![format!("  order {order} done")],
        Note::GaveUp { order, .. } => vec![format!("  order {order} abandoned")],
        Note::Heard { .. } => vec![],
        Note::RobotLost => vec!["  the robot is gone: the order waits until it is back".into()],
        Note::RobotBack => vec!["  the robot is back".into()],
        Note::Problem(p) => vec![format!("  warning: {p}")],
        // The log's, not the conversation's: see `log_line`.
        Note::Skipped(_) => vec![],
    }
}

/// The line a note writes to the log (stderr), if it is one for the log: a message from
/// the robot that was not used. A misbehaving robot can send many, and they are for
/// whoever integrates it, not for the person the robot serves.
pub fn log_line(note: &Note) -> Option<String> {
    match note {
        Note::Skipped(why) => Some(format!("steward: {why}")),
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
