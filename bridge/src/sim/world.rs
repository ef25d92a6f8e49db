//! The simulator's truth: where the robot, the things and the people really are, what
//! the robot holds, and who got what. It is what a `:world` command shows, and what a
//! test checks "the right drink in the right hand" against; the reasoner never reads it.

use serde::{Deserialize, Serialize};
use std::fmt::Write;
use steward_core::home::{Point2, Pose2};

/// A snapshot of the simulated world.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct World {
    /// Simulated seconds since the simulator started (the clock runs while it acts).
    pub time: f64,
    pub robot: RobotTruth,
    pub objects: Vec<ObjectState>,
    pub people: Vec<PersonState>,
    /// Every handover, in order.
    pub deliveries: Vec<Delivery>,
    /// How many actions ran, whatever their outcome.
    pub actions: u64,
    /// What the robot was asked to say on `speech/say`, the latest last (at most 50).
    pub said: Vec<Said>,
    /// The action running now, as `a3 moveto(diningtable1)`.
    pub running: Option<String>,
    /// The record of what the robot did with people, for a judge (`super::judge`).
    #[serde(default)]
    pub record: Record,
}

/// What the robot did with people and where it went, in order: what a judge of a
/// command reads besides where things and people ended up.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Record {
    /// The places the robot arrived at (rooms, locations, people's symbols).
    pub visits: Vec<String>,
    /// The people the robot stood in front of (the simulator's ids), in order.
    pub faced: Vec<String>,
    /// The people who answered to a name or gave theirs.
    pub met: Vec<Meeting>,
    /// Every telling action that ended well: who was told what.
    pub told: Vec<Told>,
    /// Every question asked, and the robot's answer.
    pub questions: Vec<Question>,
    /// Every follow and guide that ended well.
    pub walks: Vec<Walk>,
    /// The sites the robot looked at people at, and the placements it surveyed.
    pub looked: Vec<String>,
    /// The people who freed the robot's stuck arm or put back what fell out of its
    /// basket when it asked (the simulator's ids), once each time: the rules' human
    /// assistance.
    pub assists: Vec<String>,
    /// The things the robot grasped (the simulator's ids), in order: a thing taken and
    /// put back where it stood was taken all the same.
    pub grasped: Vec<String>,
}

/// A person met: who they are, the symbol the robot asked for, and the name they gave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Meeting {
    pub person: String,
    pub called: String,
    pub name: String,
}

/// One telling action: to whom (the simulator's id, and the robot's symbol), the
/// action and its arguments, the sentence said and the value reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Told {
    pub person: String,
    pub called: String,
    pub action: String,
    pub args: Vec<String>,
    pub sentence: String,
    pub report: Option<String>,
}

/// A question a person asked, the answer the robot gave (if any), and whether the
/// answer was right.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Question {
    pub person: String,
    pub question: String,
    pub answer: Option<String>,
    pub right: bool,
}

/// A walk with a person: following them or guiding them, to the site asked (`None`
/// for a follow with no end, which the person ended at `ended`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Walk {
    pub guide: bool,
    pub person: String,
    pub to: Option<String>,
    pub ended: String,
}

/// The robot's body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotTruth {
    pub pose: Pose2,
    /// The room, furniture or person the robot is at.
    pub place: String,
    /// The side of the furniture it stands at, when at furniture.
    pub side: Option<Side>,
    /// The plane the lifter is set to.
    pub lifter: Option<String>,
    /// The object in the gripper (the simulator's id, such as `pepsi_can`).
    pub holding: Option<String>,
    pub gripper_closed: bool,
    pub lifted: bool,
    pub stepped_back: bool,
    /// The base moved up to the edge with the arm reaching over the furniture.
    pub arm_extended: bool,
    /// The arm is stuck after hitting something; manipulation fails until unstuck.
    pub arm_stuck: bool,
    pub basket: Vec<String>,
    /// What slipped out of the basket and lies on the floor, until a person puts it
    /// back (`askhelp`).
    #[serde(default)]
    pub fallen: Vec<String>,
    /// The person the robot stands in front of (the simulator's id).
    #[serde(default)]
    pub facing: Option<String>,
}

/// The two long sides of a piece of furniture, in its own frame: `front` faces its -y
/// axis, `back` its +y axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    Front,
    Back,
}

impl Side {
    pub fn other(self) -> Side {
        match self {
            Side::Front => Side::Back,
            Side::Back => Side::Front,
        }
    }
}

/// A thing of the home and where it really is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectState {
    pub id: String,
    pub kind: String,
    pub location: Whereabouts,
    /// The reasoner's symbol for it, once the robot grasped it as that (`pepsi1`).
    pub called: Option<String>,
}

/// Where a thing is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "at", rename_all = "lowercase")]
pub enum Whereabouts {
    /// On a plane of a piece of furniture (counted from 0), at an offset from its centre
    /// in the furniture's frame.
    On {
        furniture: String,
        plane: usize,
        offset: Point2,
    },
    Gripper,
    Basket,
    /// Handed to a person.
    Person {
        person: String,
    },
    /// Fallen on the floor, at a map position.
    Floor {
        x: f64,
        y: f64,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PersonState {
    pub id: String,
    pub pose: Pose2,
    /// The name they give when asked (a person of the arena gives their first name).
    #[serde(default)]
    pub name: Option<String>,
    /// How they look, in the laws' words: `waving`, `sitting`, (`blue`, `tshirt`).
    #[serde(default)]
    pub gesture: Option<String>,
    #[serde(default)]
    pub posture: Option<String>,
    #[serde(default)]
    pub clothes: Vec<(String, String)>,
    /// Where they go once the robot has met them and drives away.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub then: Option<Pose2>,
}

/// One handover: who got which thing, of what kind, and what the robot meant to give.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Delivery {
    pub person: String,
    pub object: String,
    /// The true kind of what was handed over.
    pub kind: String,
    /// The reasoner's symbol in the handover (`pepsi1`).
    pub called: String,
    /// The kind the request named as its target, when it named one.
    pub wanted: Option<String>,
}

impl Delivery {
    /// Whether the person got a thing of the kind the robot meant to give.
    pub fn is_right(&self) -> bool {
        self.wanted.as_deref().is_none_or(|w| w == self.kind)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Said {
    pub to: Option<String>,
    pub text: String,
}

impl World {
    pub fn person(&self, id: &str) -> Option<&PersonState> {
        self.people.iter().find(|p| p.id == id)
    }

    pub fn object(&self, id: &str) -> Option<&ObjectState> {
        self.objects.iter().find(|o| o.id == id)
    }

    /// The things of `kind`, with where they are.
    pub fn of_kind<'a>(&'a self, kind: &'a str) -> impl Iterator<Item = &'a ObjectState> + 'a {
        self.objects.iter().filter(move |o| o.kind == kind)
    }

    /// What `person` was handed, in order.
    pub fn deliveries_to<'a>(&'a self, person: &'a str) -> impl Iterator<Item = &'a Delivery> + 'a {
        self.deliveries.iter().filter(move |d| d.person == person)
    }

    /// The world in a few lines, for a person at a terminal.
    pub fn describe(&self) -> String {
        let mut s = String::new();
        let r = &self.robot;
        let _ = writeln!(
            s,
            "time {:.1} s; robot at {} {}{}",
            self.time,
            r.place,
            r.pose,
            r.side
                .map(|s| format!(", {s:?} side").to_lowercase())
                .unwrap_or_default()
        );
        let _ = writeln!(
            s,
            "  lifter {}; gripper {}{}; basket [{}]{}",
            r.lifter.as_deref().unwrap_or("down"),
            if r.gripper_closed { "closed" } else { "open" },
            r.holding
                .as_ref()
                .map(|h| format!(" on {h}"))
                .unwrap_or_default(),
            r.basket.join(", "),
            if r.arm_stuck {
                "; the arm is stuck"
            } else {
                ""
            }
        );
        for o in &self.objects {
            let at = match &o.location {
                Whereabouts::On {
                    furniture, offset, ..
                } => format!("on {furniture} at ({:.2}, {:.2})", offset.x, offset.y),
                Whereabouts::Gripper => "in the gripper".into(),
                Whereabouts::Basket => "in the basket".into(),
                Whereabouts::Person { person } => format!("with {person}"),
                Whereabouts::Floor { x, y } => format!("on the floor at ({x:.2}, {y:.2})"),
            };
            let called = o
                .called
                .as_ref()
                .map(|c| format!(" (the robot's {c})"))
                .unwrap_or_default();
            let _ = writeln!(s, "  {} ({}) {at}{called}", o.id, o.kind);
        }
        for d in &self.deliveries {
            let _ = writeln!(
                s,
                "  {} got {} ({}) as {}{}",
                d.person,
                d.object,
                d.kind,
                d.called,
                if d.is_right() {
                    ""
                } else {
                    ": the wrong drink"
                }
            );
        }
        s
    }
}
