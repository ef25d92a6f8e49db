//! The messages on the wire: versioned JSON, one serde type per key of [`crate::Keys`].
//!
//! Every message carries its protocol version, `"v": 3` as this build writes it, and
//! every action message the id that ties a result to its request. Version 2 added what
//! the GPSR tasks need: a request's `tracks` and `report`, a result's `met`, a
//! percept's `people`, each optional. Version 3 added one message, [`ProgressMsg`]: a
//! robot still at a long action says how much longer it needs, which moves the
//! action's deadline. Versions 1 and 2 are still read, as version 3 messages without
//! what came later (a robot written for version 1 keeps sending readable percepts,
//! results and speech; a steward of version 1 still drives the simulator); anything
//! else is refused by its version before its shape is looked at.
//!
//! Receivers ignore fields they do not know, so a robot may send more than this page
//! asks; a known field of the wrong type, a missing one, another version or plain
//! garbage is a [`WireError`], which the receiving side reports and skips. [`convert`]
//! translates these types to and from the reasoner's own.

pub mod convert;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The protocol version this build speaks: the `"v"` of every message it writes.
pub const WIRE_VERSION: u32 = 3;

/// The oldest version this build still reads. Versions 2 and 3 only added optional
/// fields and one message, so a version 1 message reads as a version 3 one that leaves
/// them out.
pub const OLDEST_READ: u32 = 1;

/// Out, on `<prefix>/action/request`: do this action.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RequestMsg {
    pub v: u32,
    pub id: u64,
    pub action: CallMsg,
    /// What to say while doing it: the question of `askobjloc`, the line of `askorder`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub say: Option<String>,
    /// The thing the action is about, as the robot can recognise it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<TargetMsg>,
    /// Version 2: for each person among the arguments whom the robot has seen or met,
    /// the robot's own track of them (`{"guest1": "t7"}`).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub tracks: BTreeMap<String, String>,
    /// Version 2: the bare value a telling action reports (`3`, `pepsi`, `waving`, a
    /// name); the sentence to say is in `say`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub report: Option<String>,
}

/// A ground action: `{"name": "moveto", "args": ["diningtable1"]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CallMsg {
    pub name: String,
    #[serde(default)]
    pub args: Vec<String>,
}

/// The kind a recogniser knows (`pepsi`) and the last known map position `[x, y, z]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TargetMsg {
    pub kind: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 3]>,
}

/// Out, on `<prefix>/action/cancel`: stop the action with this id.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CancelMsg {
    pub v: u32,
    pub id: u64,
}

/// Out, on `<prefix>/speech/say`: say this, to this person if known.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SayMsg {
    pub v: u32,
    pub text: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<String>,
}

/// How an action ended, as a lower-case word.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Succeeded,
    Failed,
    Cancelled,
}

/// In, on `<prefix>/action/result`: how the action with this id ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResultMsg {
    pub v: u32,
    pub id: u64,
    pub outcome: Status,
    /// Why it failed, in the robot's words; expected with `"failed"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// The place symbol the robot stands at (room, furniture or person of the home).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<String>,
    /// What the robot sensed when the action ended.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub percept: Option<PerceptBody>,
    /// Version 2, for `meet` and `askname` only: the person who answered.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub met: Option<MetMsg>,
}

/// The person a `meet` or `askname` found: the robot's track of them, and who they said
/// they are (the person asked for, or the name a guest gave).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetMsg {
    pub track: String,
    pub person: String,
}

/// In, on `<prefix>/percept`: one snapshot of the percept stream.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PerceptMsg {
    pub v: u32,
    #[serde(flatten)]
    pub body: PerceptBody,
}

/// What the robot senses at one moment. Positions of objects and planes are in the
/// camera frame (x forward, y left, z up, metres); the poses are in the map frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PerceptBody {
    pub time: f64,
    #[serde(default)]
    pub moving: bool,
    pub base: Pose2Msg,
    pub camera: Pose3Msg,
    pub gripper: Pose3Msg,
    #[serde(default)]
    pub objects: Vec<ObjectMsg>,
    #[serde(default)]
    pub planes: Vec<PlaneMsg>,
    /// Version 2: the people in view.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub people: Vec<PersonMsg>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hand: Option<HandMsg>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub basket: Option<u32>,
    /// The place symbol the robot stands at, when it stands still and knows it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<String>,
}

/// The base's pose on the map: position and heading (radians, counter-clockwise from x).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose2Msg {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

/// A pose in space: position `[x, y, z]` and orientation as a unit quaternion
/// `[qx, qy, qz, qw]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose3Msg {
    pub position: [f64; 3],
    pub orientation: [f64; 4],
}

/// A recognised object: its label, its centre in the camera frame, a confidence 0..1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectMsg {
    pub label: String,
    pub position: [f64; 3],
    pub confidence: f64,
}

/// A person in view: the robot's track of them, their centre in the camera frame, how
/// they look in the laws' words, and how sure the camera is (0..1). A name cannot be
/// seen: it comes with `met`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PersonMsg {
    pub track: String,
    pub position: [f64; 3],
    /// `waving`, `raisingleft`, `raisingright`, `pointingleft` or `pointingright`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gesture: Option<String>,
    /// `sitting`, `standing` or `lying`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub posture: Option<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clothes: Vec<ClothesMsg>,
    pub confidence: f64,
}

/// A garment of a colour: `{"colour": "blue", "garment": "tshirt"}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClothesMsg {
    pub colour: String,
    pub garment: String,
}

/// A horizontal plane: its centre in the camera frame, its height above the floor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlaneMsg {
    pub centre: [f64; 3],
    pub height: f64,
}

/// The gripper: closed or open, its pressure sensor (0 with nothing held), and whether
/// the arm is stuck (optional, false when left out).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HandMsg {
    pub closed: bool,
    pub pressure: f64,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub stuck: bool,
}

/// In, on `<prefix>/action/progress` (version 3): the robot is still at the action
/// with this id and needs about `left_s` seconds more. steward's deadline for the
/// action moves to at least that far from now; a robot that says nothing is given the
/// deadline of the action's kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProgressMsg {
    pub v: u32,
    pub id: u64,
    pub left_s: f64,
    /// What the robot is doing, for a log ("driving, 4.2 m to go").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub doing: Option<String>,
}

/// In, on `<prefix>/speech/heard`: what the speech recogniser heard, and who said it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeardMsg {
    pub v: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speaker: Option<String>,
    pub text: String,
}

/// In, the reply to a query on `<prefix>/robot/state`: the robot's whole account of
/// itself, which a steward that starts again takes in place of its memory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StateMsg {
    pub v: u32,
    /// The robot's clock when it answered (seconds, as a percept's `time`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// The place symbol it stands at, when it knows it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<Pose2Msg>,
    /// The plane the lifter is set to.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lifter: Option<String>,
    #[serde(default)]
    pub lifted: bool,
    #[serde(default)]
    pub stepped_back: bool,
    /// What the gripper holds: `{"thing": "pepsi1"}`, `{}` for a thing steward named
    /// not; absent when the gripper is empty.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holding: Option<HeldMsg>,
    /// The things in the basket.
    #[serde(default)]
    pub basket: Vec<HeldMsg>,
    /// Every handover since the robot started.
    #[serde(default)]
    pub handed: Vec<HandedMsg>,
    /// The id of the action running now.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub running: Option<u64>,
}

/// A thing the robot holds, by the symbol steward gave it, if any.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HeldMsg {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thing: Option<String>,
}

/// A handover: the thing (steward's symbol) and the person it went to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HandedMsg {
    pub thing: String,
    pub person: String,
}

/// Why a message from the wire could not be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WireError {
    /// The payload is not UTF-8 text.
    #[error("the payload is not UTF-8 text")]
    NotText,
    /// Not JSON, or JSON of the wrong shape for this key; serde's message, with the
    /// line and column in the payload.
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        line: usize,
        column: usize,
        message: String,
    },
    /// A JSON object without its `"v"` field.
    #[error("no \"v\" field: every message carries the protocol version")]
    NoVersion,
    /// Another version of the protocol: newer than this build, older than it reads, or
    /// not a version at all.
    #[error(
        "protocol version {found}, but this steward speaks version {WIRE_VERSION} (and reads version {OLDEST_READ})"
    )]
    Version { found: String },
    /// Well-formed, but its values cannot stand (a NaN-free but zero quaternion, a
    /// confidence of 3, an action without a name).
    #[error("{0}")]
    Invalid(String),
}

/// Encodes a message as its JSON text.
pub fn encode<T: Serialize>(message: &T) -> String {
    // The wire types hold only strings, numbers, booleans and sequences of them, so
    // serialising cannot fail; a failure would still not panic here.
    serde_json::to_string(message).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
}

/// Decodes a message: UTF-8, then the version, then the shape, so that a message of
/// another version gets a version error rather than a complaint about some field.
pub fn decode<T: DeserializeOwned>(payload: &[u8]) -> Result<T, WireError> {
    let text = std::str::from_utf8(payload).map_err(|_| WireError::NotText)?;
    check_version(text)?;
    serde_json::from_str(text).map_err(|e| syntax(text, &e))
}

/// The `id` of a message that could not be decoded as a whole, if it has a readable
/// one: the robot then answers a broken request with a failed result.
pub fn salvage_id(payload: &[u8]) -> Option<u64> {
    let value: serde_json::Value = serde_json::from_slice(payload).ok()?;
    value.get("id")?.as_u64()
}

fn check_version(text: &str) -> Result<(), WireError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| syntax(text, &e))?;
    let Some(object) = value.as_object() else {
        // Let the typed parse say what shape was expected.
        return Ok(());
    };
    let readable = u64::from(OLDEST_READ)..=u64::from(WIRE_VERSION);
    match object.get("v") {
        None => Err(WireError::NoVersion),
        Some(v) if v.as_u64().is_some_and(|n| readable.contains(&n)) => Ok(()),
        Some(v) => Err(WireError::Version {
            found: v.to_string(),
        }),
    }
}

fn syntax(text: &str, e: &serde_json::Error) -> WireError {
    let (line, column, message) = steward_core::json::position(text, e);
    WireError::Syntax {
        line,
        column,
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_decodes_from_its_documented_form() {
        let text = r#"{"v":2,"id":7,"action":{"name":"askobjloc","args":["pepsi1","alice"]},
            "say":"Alice, where is the pepsi?","target":{"kind":"pepsi"}}"#;
        let msg: RequestMsg = decode(text.as_bytes()).unwrap();
        assert_eq!(msg.id, 7);
        assert_eq!(msg.action.args, ["pepsi1", "alice"]);
        assert_eq!(msg.target.unwrap().position, None);
    }

    #[test]
    fn garbage_is_a_syntax_error_with_its_position() {
        let err = decode::<CancelMsg>(b"{\"v\":1,\n \"id\": }").unwrap_err();
        assert!(matches!(err, WireError::Syntax { line: 2, .. }), "{err}");
    }

    #[test]
    fn another_version_is_named_as_such() {
        for v in ["4", "0", "99", "2.5", "-1", "\"2\""] {
            let text = format!(r#"{{"v":{v},"id":1}}"#);
            let err = decode::<CancelMsg>(text.as_bytes()).unwrap_err();
            assert_eq!(err, WireError::Version { found: v.into() });
        }
        let err = decode::<CancelMsg>(br#"{"id":1}"#).unwrap_err();
        assert_eq!(err, WireError::NoVersion);
    }

    /// The decisions of versions 2 and 3: a version 1 or 2 message still reads, as one
    /// without the fields later versions added.
    #[test]
    fn older_versions_are_still_read_and_version_three_is_written() {
        let old: RequestMsg =
            decode(br#"{"v":1,"id":4,"action":{"name":"moveto","args":["kitchen1"]}}"#).unwrap();
        assert!(old.tracks.is_empty() && old.report.is_none());
        let new: ResultMsg = decode(
            br#"{"v":2,"id":4,"outcome":"succeeded","met":{"track":"t1","person":"sophie"}}"#,
        )
        .unwrap();
        assert_eq!(new.met.unwrap().person, "sophie");
        let written = encode(&CancelMsg {
            v: WIRE_VERSION,
            id: 4,
        });
        assert_eq!(written, r#"{"v":3,"id":4}"#);
        let progress: ProgressMsg = decode(br#"{"v":3,"id":4,"left_s":12.5}"#).unwrap();
        assert_eq!((progress.id, progress.left_s), (4, 12.5));
    }

    #[test]
    fn a_known_field_of_the_wrong_type_is_refused_and_unknown_fields_are_not() {
        let err = decode::<CancelMsg>(br#"{"v":1,"id":"seven"}"#).unwrap_err();
        assert!(err.to_string().contains("invalid type"), "{err}");
        let ok: CancelMsg = decode(br#"{"v":1,"id":7,"extra":[1,2]}"#).unwrap();
        assert_eq!(ok.id, 7);
    }

    #[test]
    fn bytes_that_are_not_text_are_refused() {
        assert_eq!(
            decode::<CancelMsg>(&[0xff, 0xfe]).unwrap_err(),
            WireError::NotText
        );
    }

    #[test]
    fn a_broken_request_still_gives_its_id() {
        assert_eq!(salvage_id(br#"{"v":1,"id":9,"action":3}"#), Some(9));
        assert_eq!(salvage_id(b"nonsense"), None);
    }
}
