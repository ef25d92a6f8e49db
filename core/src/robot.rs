//! What the reasoner asks of the robot and hears back from it, in the reasoner's own
//! terms: ground actions of the domain, their outcomes, what the robot perceived, and
//! [`Robot`], the port the executive reaches a robot through.
//!
//! These types know nothing of the wire. The bridge translates its versioned JSON
//! messages into them at the edge, so the executive never sees a serde type; the
//! bridge's link implements [`Robot`].

use nalgebra::{Isometry2, Isometry3, Point3};
use std::collections::BTreeMap;
use std::fmt;
use std::time::Duration;

/// How the executive reaches the robot. The bridge's link implements it for a robot
/// over Zenoh; a test implements it for a robot of its own.
pub trait Robot {
    fn start(&mut self, request: &ActionRequest) -> Result<(), RobotError>;
    fn cancel(&mut self, id: ActionId) -> Result<(), RobotError>;
    /// Cancels an action an earlier executive started (one that saved a memory and
    /// died); by default, as any other.
    fn cancel_left(&mut self, id: ActionId) -> Result<(), RobotError> {
        self.cancel(id)
    }
    fn say(&mut self, text: &str, to: Option<&str>) -> Result<(), RobotError>;
    /// What the robot says of itself, asked now (the protocol's `robot/state` query):
    /// where it stands, what it holds and carries, what it handed over. `Ok(None)` for
    /// a robot that cannot be asked; the executive then waits for a percept instead.
    fn state(&mut self) -> Result<Option<RobotState>, RobotError> {
        Ok(None)
    }
    /// The next event from the robot, waiting at most `timeout`.
    fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent>;
}

/// Why a request did not reach the robot. The message is the sentence a person reads
/// (the executive puts it in its notes as it is).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// No robot answers: none is there, or it went away.
    #[error("{0}")]
    Unreachable(String),
    /// The robot is there, but the request cannot go to it as it is (an id already
    /// running, an action that cannot be written on the wire).
    #[error("{0}")]
    Refused(String),
    /// A cancel for an action that is not running.
    #[error("action {0} is not running")]
    NotRunning(ActionId),
    /// The transport failed under the request.
    #[error("{0}")]
    Transport(String),
}

/// An id that ties an action's result to its request. Unique within one run of the
/// executive; the bridge carries it on the wire.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ActionId(pub u64);

impl fmt::Display for ActionId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a{}", self.0)
    }
}

/// A ground action of the domain, such as `moveto(diningtable1)`: the action constant's
/// name and its arguments, each a symbol of the domain.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ActionCall {
    pub name: String,
    pub args: Vec<String>,
}

impl ActionCall {
    pub fn new(name: impl Into<String>, args: impl IntoIterator<Item = impl Into<String>>) -> Self {
        ActionCall {
            name: name.into(),
            args: args.into_iter().map(Into::into).collect(),
        }
    }
}

impl fmt::Display for ActionCall {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)?;
        if !self.args.is_empty() {
            write!(f, "({})", self.args.join(","))?;
        }
        Ok(())
    }
}

/// The robot's own account of itself, whole: what an executive that starts again (or
/// finds the robot restarted) takes in place of what its memory says. Things are named
/// by the executive's symbols, which the robot keeps for the things it was asked about
/// (`pepsi1`); a thing it holds under no symbol is `None` in `holding` and left out of
/// `basket`, and counted in `unnamed`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RobotState {
    /// The robot's clock when it answered, as its percepts count time: a percept of an
    /// earlier time, still on its way, says less than this account.
    pub time: Option<f64>,
    /// The place symbol it stands at (a room, a location or a person), when it knows it.
    pub place: Option<String>,
    /// Its base on the map, for finding the room when `place` is not given.
    pub base: Option<Isometry2<f64>>,
    /// The plane its lifter is set to, if any.
    pub lifter: Option<String>,
    /// What the gripper holds is lifted clear of its plane; the robot stepped back.
    pub lifted: bool,
    pub stepped_back: bool,
    /// The thing in the gripper.
    pub holding: Option<String>,
    /// The gripper holds something (named in `holding` or not).
    pub hand_full: bool,
    /// The things in the basket.
    pub basket: Vec<String>,
    /// Things it holds or carries that have no symbol of the executive's.
    pub unnamed: u32,
    /// Every handover it made since it started: (thing, person).
    pub handed: Vec<(String, String)>,
    /// The action it is doing now, if any.
    pub running: Option<ActionId>,
}

/// The thing an action is about, as the robot can find it: the kind its recogniser
/// knows (`pepsi`), and where the reasoner last saw it, in the map frame, if it has.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    pub kind: String,
    pub position: Option<Point3<f64>>,
}

/// A request to the robot: the action, what to say while doing it (for HRI actions such
/// as `askobjloc`), the thing it is about (for `checkdistance`, `fetch`, ...), the
/// robot's own tracks of the people it is about, and what it reports.
#[derive(Debug, Clone, PartialEq)]
pub struct ActionRequest {
    pub id: ActionId,
    pub call: ActionCall,
    pub say: Option<String>,
    pub target: Option<Target>,
    /// For each person among the arguments whom the robot has seen or met: the track
    /// its perception gave them (`guest3` -> `t7`, `sophie` -> `t2`).
    pub tracks: BTreeMap<String, String>,
    /// What a telling action reports, as a word or a number (`3` for a count, the
    /// kind for the heaviest thing, `waving` for a gesture, a name): the sentence said
    /// is in `say`.
    pub report: Option<String>,
}

/// How an action ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Succeeded,
    /// The robot tried and could not; the reason is the robot's own words ("the gripper
    /// hit the can", "no path to the side table").
    Failed {
        reason: String,
    },
    /// Cancelled at the executive's request before it finished.
    Cancelled,
}

/// The result of one action: its outcome, and what the robot observed at its end.
#[derive(Debug, Clone, PartialEq)]
pub struct ActionReport {
    pub id: ActionId,
    pub outcome: Outcome,
    /// The symbolic place the robot stands at when the action ended, if the robot knows
    /// it (a room, a piece of furniture or a person of the home).
    pub place: Option<String>,
    pub percept: Option<Percept>,
    /// For an action that finds a person by asking (`meet`, `askname`): the track of the
    /// person who answered, and who they said they are.
    pub met: Option<Met>,
}

/// A person the robot met: its track of them, and the person they said they are (a
/// person of the arena, or the name a guest gave).
#[derive(Debug, Clone, PartialEq)]
pub struct Met {
    pub track: String,
    pub person: String,
}

/// One snapshot of what the robot senses: its pose, what its camera sees, its gripper.
///
/// Positions of seen objects and planes are in the sensor (camera) frame; the camera's
/// and the gripper's poses are given in the map frame, so grounding can move either
/// into the other with nalgebra.
#[derive(Debug, Clone, PartialEq)]
pub struct Percept {
    /// Simulated or robot time, in seconds since the robot started.
    pub time: f64,
    /// True while the base drives: what is not seen then is not evidence of absence.
    pub moving: bool,
    pub base: Isometry2<f64>,
    pub camera: Isometry3<f64>,
    pub gripper: Isometry3<f64>,
    pub objects: Vec<SeenObject>,
    pub planes: Vec<SeenPlane>,
    /// The people the camera sees, each with the robot's track of them.
    pub people: Vec<SeenPerson>,
    pub hand: Option<GripperState>,
    /// How many things the basket's load cell says are in the basket.
    pub basket: Option<u32>,
    /// The place symbol the robot stands at (a room, furniture or person of the home),
    /// when it stands still and knows it.
    pub place: Option<String>,
}

/// An object the recogniser reports: the label it gave (a kind of the home, such as
/// `pepsi`; possibly wrong), where in the camera frame, and how sure it is (0..1).
#[derive(Debug, Clone, PartialEq)]
pub struct SeenObject {
    pub label: String,
    pub position: Point3<f64>,
    pub confidence: f64,
}

/// A person the camera sees: the robot's track of them (the same while it keeps them in
/// view, and when it sees them again), where in the camera frame, and how they look,
/// in the words of the laws: a gesture (`waving`, `raisingleft`, `raisingright`,
/// `pointingleft`, `pointingright`), a posture (`sitting`, `standing`, `lying`) and
/// clothes (a colour and a garment each, `blue` and `tshirt`). A name cannot be seen.
#[derive(Debug, Clone, PartialEq)]
pub struct SeenPerson {
    pub track: String,
    pub position: Point3<f64>,
    pub gesture: Option<String>,
    pub posture: Option<String>,
    pub clothes: Vec<(String, String)>,
    pub confidence: f64,
}

/// A horizontal plane the camera found: its centre in the camera frame and its height
/// above the floor in the map frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SeenPlane {
    pub centre: Point3<f64>,
    pub height: f64,
}

/// The gripper's state: closed or open, the pressure its sensor reads (0 with nothing
/// between the fingers), and whether the arm is stuck (it hit something and cannot
/// move until a person frees it).
#[derive(Debug, Clone, PartialEq)]
pub struct GripperState {
    pub closed: bool,
    pub pressure: f64,
    pub stuck: bool,
}

/// Something the robot heard a person say, as its speech recogniser gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct Heard {
    /// Who spoke, when the robot knows (a person of the home).
    pub speaker: Option<String>,
    pub text: String,
}

/// Everything that comes back from the robot, in arrival order.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotEvent {
    /// The robot's liveliness token appeared: it is there and ready.
    Arrived,
    /// The robot's liveliness token went away: its session closed or it crashed.
    Lost,
    Result(ActionReport),
    Percept(Percept),
    Heard(Heard),
    /// The robot is still at an action and says how much longer it needs: the
    /// action's deadline moves to at least `left` from now (protocol version 3).
    Progress {
        id: ActionId,
        left: Duration,
    },
    /// A message from the robot that could not be used (garbage, unknown version, a
    /// result for an unknown action); the text says which and why. It was skipped.
    Skipped(String),
}
