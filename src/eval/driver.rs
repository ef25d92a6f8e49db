//! Serving one order to the end, as a person would have it served: the order is parsed
//! and given to the executive, what the robot's people answer (heard over the bridge) is
//! parsed and told, and what happened is recorded, with the simulator's truth to say
//! whether the right drink reached the right hand.

use crate::conversation::{English, context, format};
use std::time::{Duration, Instant};
use steward_bridge::Commander;
use steward_executive::{ActionEnd, Executive, Note, Replan};
use steward_parser::{Parser, Utterance};

/// What became of one order.
#[derive(Debug, Clone, serde::Serialize)]
pub struct OrderRecord {
    pub speaker: String,
    pub text: String,
    /// The kind of drink asked for.
    pub wants: String,
    /// The right kind reached the person who asked.
    pub served: bool,
    /// What was handed over, to whom, of what true kind.
    pub delivered: Option<(String, String)>,
    pub questions: usize,
    pub replans: usize,
    /// Why the robot gave up, in its words.
    pub gave_up: Option<String>,
    /// The actions that failed on the way, each `action: the robot's reason`.
    pub setbacks: Vec<String>,
    /// Simulated seconds the order took.
    pub sim_seconds: f64,
    pub wall_ms: f64,
    /// How long each first plan of the order took (ms), and each plan made again.
    #[serde(skip)]
    pub plan_ms: Vec<f64>,
    #[serde(skip)]
    pub replan_ms: Vec<f64>,
    #[serde(skip)]
    pub transcript: Vec<String>,
}

/// Serves one order and waits until the robot is idle again (or `limit` passes).
pub fn serve(
    exec: &mut Executive,
    parser: &Parser,
    robot: &Commander,
    speaker: &str,
    text: &str,
    wants: &str,
    limit: Duration,
) -> OrderRecord {
    let start = Instant::now();
    let world_before = robot.sim_world().ok();
    let mut rec = OrderRecord {
        speaker: speaker.to_string(),
        text: text.to_string(),
        wants: wants.to_string(),
        served: false,
        delivered: None,
        questions: 0,
        replans: 0,
        gave_up: None,
        setbacks: Vec::new(),
        sim_seconds: 0.0,
        wall_ms: 0.0,
        plan_ms: Vec::new(),
        replan_ms: Vec::new(),
        transcript: vec![format!("{speaker}> {text}")],
    };
    let interp = parser.parse(text, &context(exec, speaker));
    let accepted = match &interp.utterance {
        Utterance::Command { goal, .. } => exec.order(&goal.rules(), speaker, text).is_ok(),
        _ => false,
    };
    if !accepted {
        rec.gave_up = Some(format!("the order was not understood: {:?}", interp.kind));
        return rec;
    }
    let mut first = true;
    let mut replanning = false;
    while (first || exec.busy()) && start.elapsed() < limit {
        let notes = if first {
            exec.notes()
        } else {
            exec.poll(Duration::from_millis(20))
        };
        first = false;
        for note in notes {
            take_note(&mut rec, &note, exec, parser, speaker, &mut replanning);
        }
    }
    if exec.busy() {
        rec.gave_up
            .get_or_insert_with(|| format!("the order was not done within {} s", limit.as_secs()));
    }
    if let (Some(before), Ok(after)) = (world_before, robot.sim_world()) {
        rec.sim_seconds = after.time - before.time;
        if let Some(d) = after
            .deliveries
            .get(before.deliveries.len()..)
            .and_then(|new| new.last())
        {
            rec.delivered = Some((d.person.clone(), d.kind.clone()));
            rec.served = d.person == speaker && d.kind == wants;
        }
    }
    rec.wall_ms = start.elapsed().as_secs_f64() * 1000.0;
    rec
}

/// What a note of the order tells its record: a question, a replan and how long its
/// plan took, a setback, giving up; an answer heard, told to the executive. Every
/// note goes into the transcript, the planner's reasoning too (it is for finding out
/// what went wrong).
fn take_note(
    rec: &mut OrderRecord,
    note: &Note,
    exec: &mut Executive,
    parser: &Parser,
    speaker: &str,
    replanning: &mut bool,
) {
    match note {
        Note::Asking { .. } => rec.questions += 1,
        Note::Replanning { .. } => {
            rec.replans += 1;
            *replanning = true;
        }
        Note::Planned { millis, .. } => {
            if std::mem::take(replanning) {
                rec.replan_ms.push(*millis);
            } else {
                rec.plan_ms.push(*millis);
            }
        }
        Note::Ended {
            action,
            outcome: ActionEnd::Failed(Replan::Failed { reason, .. }),
            ..
        } => rec.setbacks.push(format!("{action}: {reason}")),
        Note::GaveUp { why, .. } => {
            rec.gave_up = Some(English::of(exec).abandoned(why));
        }
        Note::Heard { speaker: who, text } => {
            let who = who.clone().unwrap_or_else(|| speaker.to_string());
            rec.transcript.push(format!("{who} (heard): {text}"));
            let answer = parser.parse(text, &context(exec, &who));
            if let Utterance::Answer { facts } = &answer.utterance
                && exec.tell(&beliefs(facts), &who).is_err()
            {
                rec.transcript
                    .push("  warning: the answer did not fit".into());
            }
        }
        _ => {}
    }
    let en = English::of(exec);
    rec.transcript.extend(format::log_line(note, true));
    let spoken = format::spoken(note, &en);
    rec.transcript
        .extend(spoken.map(|s| format!("robot: {}", s.text)));
    rec.transcript
        .extend(format::note(note, &en, true, speaker));
}

/// The facts of an answer, as the executive takes them.
fn beliefs(facts: &[steward_parser::Belief]) -> Vec<steward_parser::asp::Fact> {
    facts.iter().map(steward_parser::Belief::fact).collect()
}
