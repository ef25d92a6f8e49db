//! The errors of the bridge: its configuration, its Zenoh transport, and sending to a
//! robot that is not there.

use std::time::Duration;
use steward_core::DataError;
use steward_core::robot::{ActionId, RobotError};

/// What went wrong at the bridge. Decoding a message from the robot is not an error of
/// the caller's: such a message becomes a [`RobotEvent::Skipped`] instead
/// (see [`crate::wire::WireError`]).
///
/// [`RobotEvent::Skipped`]: steward_core::robot::RobotEvent::Skipped
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BridgeError {
    /// A configuration file (the bridge's, or Zenoh's) that cannot be read or used:
    /// out of reach, not JSON or of the wrong shape (at a line and column), or a setting
    /// that cannot stand (`at` names it).
    #[error(transparent)]
    Config(#[from] DataError),
    /// An endpoint that is not of the form `tcp/<host>:<port>`.
    #[error("bad endpoint '{endpoint}': {message}")]
    Endpoint { endpoint: String, message: String },
    /// A key prefix that is not a Zenoh key expression of plain chunks.
    #[error("bad key prefix '{prefix}': {message}")]
    Prefix { prefix: String, message: String },
    /// Zenoh refused: opening the session, declaring a publisher or subscriber, a put.
    #[error("zenoh: {what}: {message}")]
    Zenoh { what: String, message: String },
    /// No robot listens under the prefix: nothing matched the request's key in time.
    #[error("no robot answers under '{prefix}' (waited {} ms); is it running and connected?", waited.as_millis())]
    NoRobot { prefix: String, waited: Duration },
    /// An action id that is already running; ids must be unique within a run.
    #[error("action {0} is already running")]
    DuplicateAction(ActionId),
    /// A cancellation for an action that is not running.
    #[error("action {0} is not running")]
    NotRunning(ActionId),
    /// A request that cannot go on the wire as it is (an empty action name, ...).
    #[error("cannot send {what}: {message}")]
    Invalid { what: String, message: String },
    /// A query (such as the simulator's world) got no usable answer in time.
    #[error("query '{key}': {message}")]
    Query { key: String, message: String },
}

/// What the executive hears of a bridge error: the same sentence, sorted by whether the
/// robot is out of reach or the request could not go.
impl From<BridgeError> for RobotError {
    fn from(e: BridgeError) -> RobotError {
        match e {
            BridgeError::NoRobot { .. } => RobotError::Unreachable(e.to_string()),
            BridgeError::NotRunning(id) => RobotError::NotRunning(id),
            BridgeError::DuplicateAction(_) | BridgeError::Invalid { .. } => {
                RobotError::Refused(e.to_string())
            }
            other => RobotError::Transport(other.to_string()),
        }
    }
}

impl BridgeError {
    pub(crate) fn zenoh(what: impl Into<String>, e: impl std::fmt::Display) -> BridgeError {
        BridgeError::Zenoh {
            what: what.into(),
            message: first_line(&e.to_string()),
        }
    }
}

/// Zenoh's messages end with the source position of the Rust code that raised them
/// (" at /root/.cargo/registry/...rs:447."); a person wants only the sentence.
pub(crate) fn first_line(message: &str) -> String {
    let text = message.lines().next().unwrap_or("").trim();
    match text.find(" at /") {
        Some(i) => text[..i].trim_end_matches('.').trim().to_string(),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zenoh_source_positions_are_cut_from_messages() {
        let raw = "Unable to connect to any of [Single(tcp/127.0.0.1:17999)]!  at /root/.cargo/registry/src/x/zenoh-1.10.2/src/net/runtime/orchestrator.rs:447.";
        assert_eq!(
            first_line(raw),
            "Unable to connect to any of [Single(tcp/127.0.0.1:17999)]!"
        );
    }
}
