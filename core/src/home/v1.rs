//! The home file of version 1 (the paper's `reasoner/domains/home.json`): furniture,
//! which is every placement and nothing else, one instance per kind, people with the
//! poses they stand at, and the truth of where things are (`objects`). It loads into
//! the arena model as `docs/home.md` says, and its truth into a [`World`].

use super::check::{self, Paths};
use super::{Category, Home, Kind, Location, Person, Point2, Pose2, RobotStart, Room, counted};
use crate::data::{self, DataError};
use crate::world::{ObjectTruth, PersonTruth, World};
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[allow(dead_code)]
    version: u32,
    name: String,
    robot: RobotStart,
    categories: Vec<CategoryV1>,
    kinds: Vec<KindV1>,
    rooms: Vec<Room>,
    furniture: Vec<FurnitureV1>,
    people: Vec<PersonV1>,
    #[serde(default)]
    objects: Vec<ObjectTruth>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CategoryV1 {
    id: String,
    names: Vec<String>,
    #[serde(default)]
    plural: Vec<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct KindV1 {
    id: String,
    category: String,
    names: Vec<String>,
    #[serde(default)]
    plural: Vec<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FurnitureV1 {
    id: String,
    names: Vec<String>,
    room: String,
    pose: Pose2,
    size: Point2,
    planes: Vec<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PersonV1 {
    id: String,
    names: Vec<String>,
    pose: Pose2,
}

/// The paths of version 1's sections, for errors.
const PATHS: Paths = Paths {
    locations: "furniture",
    people: "people",
    robot_start: "robot.start",
    robot_pose: "robot.pose",
};

/// Reads a version 1 file: the arena, and the truth it carries.
pub(super) fn read(text: &str, file: &str) -> Result<(Home, World), DataError> {
    let f: File = data::parse(text, file)?;
    let world = World {
        objects: f.objects,
        people: f
            .people
            .iter()
            .map(|p| PersonTruth {
                id: p.id.clone(),
                name: None,
                pose: p.pose,
                gesture: None,
                posture: None,
                clothes: Vec::new(),
                then: None,
            })
            .collect(),
        robot: None,
    };
    let home = Home {
        name: f.name,
        about: Vec::new(),
        robot: f.robot,
        categories: f
            .categories
            .into_iter()
            .map(|c| Category {
                id: c.id,
                names: c.names,
                plural: c.plural,
                parent: None,
                placement: None,
            })
            .collect(),
        kinds: f
            .kinds
            .into_iter()
            .map(|k| Kind {
                instances: vec![counted(&k.id, 1)],
                id: k.id,
                category: k.category,
                names: k.names,
                plural: k.plural,
                properties: BTreeMap::new(),
            })
            .collect(),
        rooms: f.rooms,
        locations: f
            .furniture
            .into_iter()
            .map(|l| Location {
                id: l.id,
                names: l.names,
                room: l.room,
                pose: l.pose,
                size: l.size,
                placement: true,
                planes: l.planes,
                beacon: false,
            })
            .collect(),
        people: f
            .people
            .into_iter()
            .map(|p| Person {
                id: p.id,
                names: p.names,
            })
            .collect(),
        guests: false,
    };
    check::home(&home, file, &PATHS)?;
    // The people's poses are the world's, but this file gives them: inside the arena.
    for (i, p) in world.people.iter().enumerate() {
        check::inside(&home, file, &format!("people[{i}].pose"), &p.pose)?;
    }
    world.check(&home, file)?;
    Ok((home, world))
}
