//! What comes back from the robot: one subscriber per key, each decoding at the edge
//! and pushing [`RobotEvent`]s into the link's one queue, and the rules that decide
//! which results are passed on.

use super::{MEETING, REMEMBERED, Shared};
use crate::error::BridgeError;
use crate::inbox::Inbox;
use crate::keys::Keys;
use crate::wire::convert::{
    heard_from_wire, percept_from_wire, progress_from_wire, report_from_wire,
};
use crate::wire::{self, HeardMsg, PerceptMsg, ProgressMsg, ResultMsg};
use std::sync::Arc;
use steward_core::robot::{ActionReport, RobotEvent};
use zenoh::pubsub::Subscriber;
use zenoh::sample::SampleKind;
use zenoh::{Session, Wait};

/// Declares the subscribers: each decodes at the edge and sends reasoner events.
pub(super) fn subscribe(
    session: &Session,
    keys: &Keys,
    shared: &Arc<Shared>,
    tx: &Arc<Inbox>,
) -> Result<Vec<Subscriber<()>>, BridgeError> {
    Ok(vec![
        subscribe_results(session, keys, shared, tx)?,
        subscribe_percepts(session, keys, shared, tx)?,
        subscribe_progress(session, keys, shared, tx)?,
        subscribe_heard(session, keys, tx)?,
        subscribe_alive(session, keys, shared, tx)?,
    ])
}

fn declare_error(key: &str, e: zenoh::Error) -> BridgeError {
    BridgeError::zenoh(format!("subscribing to {key}"), e)
}

/// Action results, passed on as [`accept_result`] says.
fn subscribe_results(
    session: &Session,
    keys: &Keys,
    shared: &Arc<Shared>,
    tx: &Arc<Inbox>,
) -> Result<Subscriber<()>, BridgeError> {
    let key = keys.result();
    let (t, s, k) = (tx.clone(), shared.clone(), key.clone());
    session
        .declare_subscriber(key.clone())
        .callback(move |sample| {
            let payload = sample.payload().to_bytes();
            let events = match wire::decode::<ResultMsg>(&payload).and_then(report_from_wire) {
                Err(e) => vec![skipped(&k, &e.to_string())],
                Ok(report) => accept_result(&s, report),
            };
            for event in events {
                t.push(event);
            }
        })
        .wait()
        .map_err(|e| declare_error(&key, e))
}

/// The percept stream, each one counted as it arrives, readable or not.
fn subscribe_percepts(
    session: &Session,
    keys: &Keys,
    shared: &Arc<Shared>,
    tx: &Arc<Inbox>,
) -> Result<Subscriber<()>, BridgeError> {
    let key = keys.percept();
    let (t, s, k) = (tx.clone(), shared.clone(), key.clone());
    session
        .declare_subscriber(key.clone())
        .callback(move |sample| {
            s.percepts
                .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let payload = sample.payload().to_bytes();
            let event = match wire::decode::<PerceptMsg>(&payload)
                .and_then(|m| percept_from_wire(m.body))
            {
                Err(e) => skipped(&k, &e.to_string()),
                Ok(percept) => RobotEvent::Percept(percept),
            };
            t.push(event);
        })
        .wait()
        .map_err(|e| declare_error(&key, e))
}

/// The robot's progress on an action (version 3), passed on for an action running.
fn subscribe_progress(
    session: &Session,
    keys: &Keys,
    shared: &Arc<Shared>,
    tx: &Arc<Inbox>,
) -> Result<Subscriber<()>, BridgeError> {
    let key = keys.progress();
    let (t, s, k) = (tx.clone(), shared.clone(), key.clone());
    session
        .declare_subscriber(key.clone())
        .callback(move |sample| {
            let payload = sample.payload().to_bytes();
            let event = match wire::decode::<ProgressMsg>(&payload).and_then(progress_from_wire) {
                Err(e) => skipped(&k, &e.to_string()),
                Ok((id, _)) if !s.lock().pending.contains_key(&id) => RobotEvent::Skipped(format!(
                    "progress on action {id}, which is not running; skipped"
                )),
                Ok((id, left)) => RobotEvent::Progress { id, left },
            };
            t.push(event);
        })
        .wait()
        .map_err(|e| declare_error(&key, e))
}

/// Recognised speech.
fn subscribe_heard(
    session: &Session,
    keys: &Keys,
    tx: &Arc<Inbox>,
) -> Result<Subscriber<()>, BridgeError> {
    let key = keys.heard();
    let (t, k) = (tx.clone(), key.clone());
    session
        .declare_subscriber(key.clone())
        .callback(move |sample| {
            let payload = sample.payload().to_bytes();
            let event = match wire::decode::<HeardMsg>(&payload).and_then(heard_from_wire) {
                Err(e) => skipped(&k, &e.to_string()),
                Ok(heard) => RobotEvent::Heard(heard),
            };
            t.push(event);
        })
        .wait()
        .map_err(|e| declare_error(&key, e))
}

/// The robot's liveliness token: whether it is there, and an event each time that
/// changes. Those waiting for the robot are woken on every sample.
fn subscribe_alive(
    session: &Session,
    keys: &Keys,
    shared: &Arc<Shared>,
    tx: &Arc<Inbox>,
) -> Result<Subscriber<()>, BridgeError> {
    let key = keys.alive();
    let (t, s) = (tx.clone(), shared.clone());
    session
        .liveliness()
        .declare_subscriber(key.clone())
        .history(true)
        .callback(move |sample| {
            let arrived = sample.kind() == SampleKind::Put;
            let changed = {
                let mut state = s.lock();
                let changed = state.alive != arrived;
                state.alive = arrived;
                changed
            };
            s.changed.notify_all();
            if changed {
                t.push(if arrived {
                    RobotEvent::Arrived
                } else {
                    RobotEvent::Lost
                });
            }
        })
        .wait()
        .map_err(|e| declare_error(&key, e))
}

/// A result is passed on once, for an action that was started; anything else is said
/// and skipped. A `met` in the result of an action that meets nobody is said and
/// skipped alone: the result itself still ends its action.
fn accept_result(shared: &Shared, mut report: ActionReport) -> Vec<RobotEvent> {
    let mut state = shared.lock();
    let id = report.id;
    let Some(name) = state.pending.remove(&id) else {
        let why = if state.finished.contains(&id) {
            format!("a second result for action {id}, which had already ended; skipped")
        } else {
            format!("a result for action {id}, which this steward did not start; skipped")
        };
        return vec![RobotEvent::Skipped(why)];
    };
    state.finished.push_back(id);
    if state.finished.len() > REMEMBERED {
        state.finished.pop_front();
    }
    let mut events = Vec::with_capacity(2);
    if let (Some(name), Some(met)) = (&name, &report.met)
        && !MEETING.contains(&name.as_str())
    {
        events.push(RobotEvent::Skipped(format!(
            "the result of action {id} ({name}) says the robot met {} ({}), but only meet and askname meet people; the met is skipped",
            met.person, met.track
        )));
        report.met = None;
    }
    events.push(RobotEvent::Result(report));
    events
}

fn skipped(key: &str, why: &str) -> RobotEvent {
    RobotEvent::Skipped(format!(
        "a message on {key} could not be read ({why}); skipped"
    ))
}
