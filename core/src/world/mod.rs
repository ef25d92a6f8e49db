//! The world: the simulator's truth about an arena, never given to the reasoner. Where
//! each thing stands (on which placement, which plane, where on it) and where each
//! person is, with their gesture, posture and clothes; the guests among them with the
//! name they give when asked.
//!
//! A world is a file of its own (`docs/home.md`, "The world file"), the `objects` and
//! people's poses of a version 1 home file, or made from an arena and a seed by
//! [`World::generate`].

mod fit;
mod generate;
mod needs;

pub use needs::{
    GESTURES, Look, Needs, OPERATOR, POSTURES, PersonNeed, ThingNeed, kinds_of, look_term,
};

use crate::data::{self, DataError};
use crate::home::{Home, Point2, Pose2, RobotStart, is_symbol};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::path::Path;

/// The version of the world file this build reads and writes.
pub const WORLD_VERSION: u32 = 1;

/// Where things and people really are when the simulator starts.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct World {
    #[serde(default)]
    pub objects: Vec<ObjectTruth>,
    #[serde(default)]
    pub people: Vec<PersonTruth>,
    /// Where the robot starts, when not at the arena's start (a world made for a
    /// command starts it at the instruction point).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<RobotStart>,
}

/// Where a thing really is at the start: on a placement, at an offset from its centre
/// in the placement's frame, standing on its plane (the highest unless `plane` names
/// another, counted from 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectTruth {
    pub id: String,
    pub kind: String,
    pub on: String,
    pub offset: Point2,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plane: Option<usize>,
}

/// Where a person really is, and what a robot could see of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonTruth {
    /// A person of the arena, or a guest's symbol of the world's own.
    pub id: String,
    /// The name a guest gives when asked; known people have theirs in the arena.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Where they stand, and the way they face.
    pub pose: Pose2,
    /// What they do with their arms: "waving", "pointing to the left", ...
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gesture: Option<String>,
    /// How they hold their body: "sitting", "standing", "lying".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub posture: Option<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clothes: Vec<Clothing>,
    /// Where they go once the robot has met them and drives away from them (a referee's
    /// "meet them at the couch, then find them in the kitchen").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub then: Option<Pose2>,
}

/// A garment and its colour: a "blue jacket".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Clothing {
    pub colour: String,
    pub garment: String,
}

/// The world file: a version, what it is about, and the world.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    version: u32,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    about: Vec<String>,
    #[serde(default)]
    objects: Vec<ObjectTruth>,
    #[serde(default)]
    people: Vec<PersonTruth>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    robot: Option<RobotStart>,
}

impl World {
    /// The paper's home's truth.
    pub fn paper() -> World {
        crate::home::paper().1.clone()
    }

    /// Reads and checks a world file against the arena it is the truth of.
    pub fn load(path: &Path, home: &Home) -> Result<World, DataError> {
        let (text, file) = data::read(path)?;
        World::parse(&text, &file, home)
    }

    /// Parses a world file's text and checks it against `home`; `file` names it.
    pub fn parse(text: &str, file: &str, home: &Home) -> Result<World, DataError> {
        let version = data::field(text, "version");
        match version.as_ref().map(|v| (v.as_u64(), v)) {
            Some((Some(v), _)) if v == u64::from(WORLD_VERSION) => {}
            None => {}
            Some((_, found)) => {
                return Err(DataError::version(
                    file,
                    format!(
                        "world file version {found}, but this steward reads version {WORLD_VERSION}"
                    ),
                ));
            }
        }
        let f: File = data::parse(text, file)?;
        let world = World {
            objects: f.objects,
            people: f.people,
            robot: f.robot,
        };
        world.check(home, file)?;
        Ok(world)
    }

    /// The world as a world file.
    pub fn to_json(&self) -> String {
        let file = File {
            version: WORLD_VERSION,
            about: Vec::new(),
            objects: self.objects.clone(),
            people: self.people.clone(),
            robot: self.robot.clone(),
        };
        serde_json::to_string_pretty(&file).unwrap_or_default()
    }

    /// Checks that the world is one of `home`: things of its kinds on its placements,
    /// people it knows or guests it allows, each id once. Paths name the world's file
    /// (or the `objects` section of a version 1 home).
    pub fn check(&self, home: &Home, file: &str) -> Result<(), DataError> {
        self.check_objects(home, file)?;
        self.check_people(home, file)?;
        if let Some(r) = &self.robot
            && !home.is_place(&r.start)
        {
            return Err(DataError::invalid(
                file,
                "robot.start",
                format!("unknown place '{}'", r.start),
            ));
        }
        Ok(())
    }

    fn check_objects(&self, home: &Home, file: &str) -> Result<(), DataError> {
        let mut ids = BTreeSet::new();
        for (i, o) in self.objects.iter().enumerate() {
            if !ids.insert(o.id.as_str()) {
                return Err(DataError::invalid(
                    file,
                    format!("objects[{i}].id"),
                    format!("'{}' is used twice", o.id),
                ));
            }
            if home.kind(&o.kind).is_none() {
                return Err(DataError::invalid(
                    file,
                    format!("objects[{i}].kind"),
                    format!("unknown kind '{}'", o.kind),
                ));
            }
            let Some(f) = home.furniture(&o.on) else {
                return Err(DataError::invalid(
                    file,
                    format!("objects[{i}].on"),
                    format!("unknown furniture '{}'", o.on),
                ));
            };
            if let Some(p) = o.plane
                && p >= f.planes.len()
            {
                return Err(DataError::invalid(
                    file,
                    format!("objects[{i}].plane"),
                    format!("{} has {} plane(s), counted from 0", f.id, f.planes.len()),
                ));
            }
        }
        Ok(())
    }

    fn check_people(&self, home: &Home, file: &str) -> Result<(), DataError> {
        let mut ids = BTreeSet::new();
        for (i, p) in self.people.iter().enumerate() {
            let at = |field: &str| format!("people[{i}].{field}");
            if !ids.insert(p.id.as_str()) {
                return Err(DataError::invalid(
                    file,
                    at("id"),
                    format!("'{}' is used twice", p.id),
                ));
            }
            if home.person(&p.id).is_none() {
                // A guest: allowed by the arena, a symbol of its own, with a name.
                let why = if !home.guests {
                    Some(format!(
                        "'{}' is not a person of the arena, which has no guests",
                        p.id
                    ))
                } else if !is_symbol(&p.id)
                    || home.is_place(&p.id)
                    || home.kind_of(&p.id).is_some()
                    || home.category(&p.id).is_some()
                {
                    Some(format!("'{}' cannot be a guest's symbol", p.id))
                } else {
                    None
                };
                if let Some(why) = why {
                    return Err(DataError::invalid(file, at("id"), why));
                }
                if p.name.as_deref().is_none_or(|n| n.trim().is_empty()) {
                    return Err(DataError::invalid(
                        file,
                        format!("people[{i}]"),
                        "a guest needs the name they give when asked",
                    ));
                }
            }
            let words = [("gesture", &p.gesture), ("posture", &p.posture)];
            for (field, word) in words {
                if word.as_deref().is_some_and(|w| w.trim().is_empty()) {
                    return Err(DataError::invalid(file, at(field), "a blank word"));
                }
            }
            for (j, c) in p.clothes.iter().enumerate() {
                if c.colour.trim().is_empty() || c.garment.trim().is_empty() {
                    return Err(DataError::invalid(
                        file,
                        at(&format!("clothes[{j}]")),
                        "a garment and its colour, neither blank",
                    ));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
