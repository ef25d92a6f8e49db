//! The arena file of version 2 (`docs/home.md`): rooms; locations, each a placement with
//! its planes or a place to go, maybe a beacon; categories in a tree with where each is
//! usually kept; kinds with their instances (counted or named) and properties; people
//! known by name and whether guests may come; the robot's start. No truth: where
//! things and people really are is a world file's, or made from the arena and a seed.

use super::check::{self, Paths};
use super::{
    Category, Home, Kind, Location, Person, Point2, Pose2, Property, RobotStart, Room, counted,
};
use crate::data::{self, DataError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The most things of one kind an arena may count: a kind's instances are objects of
/// the domain, and a count is not a way to make the reasoner ground millions of them.
pub const MAX_INSTANCES: u64 = 100;

/// How far in front of its start's front edge the robot stands when the file gives no
/// pose (metres): clear of it, facing it.
const START_STANDOFF: f64 = 0.6;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    version: u32,
    name: String,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    about: Vec<String>,
    rooms: Vec<Room>,
    locations: Vec<LocationV2>,
    categories: Vec<CategoryV2>,
    kinds: Vec<KindV2>,
    people: PeopleV2,
    robot: RobotV2,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct LocationV2 {
    id: String,
    names: Vec<String>,
    room: String,
    placement: bool,
    pose: Pose2,
    size: Point2,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    planes: Vec<f64>,
    #[serde(default, skip_serializing_if = "is_false")]
    beacon: bool,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct CategoryV2 {
    id: String,
    names: Vec<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    plural: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    parent: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    placement: Option<String>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct KindV2 {
    id: String,
    category: String,
    names: Vec<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    plural: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    instances: Option<Instances>,
    #[serde(
        default,
        skip_serializing_if = "BTreeMap::is_empty",
        deserialize_with = "unique_properties"
    )]
    properties: BTreeMap<String, Property>,
}

/// A kind's instances: how many (`pepsi1`, `pepsi2`, ...), or their symbols.
#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum Instances {
    Count(u64),
    Named(Vec<String>),
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PeopleV2 {
    known: Vec<PersonV2>,
    #[serde(default)]
    guests: bool,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PersonV2 {
    id: String,
    names: Vec<String>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotV2 {
    start: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pose: Option<Pose2>,
}

/// A kind's properties, each given once: serde reads a map whose key comes twice with
/// the last value, which would hide a mistake that every struct of the file refuses
/// ("duplicate field").
fn unique_properties<'de, D>(d: D) -> Result<BTreeMap<String, Property>, D::Error>
where
    D: serde::Deserializer<'de>,
{
    struct Unique;
    impl<'de> serde::de::Visitor<'de> for Unique {
        type Value = BTreeMap<String, Property>;

        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a map of properties")
        }

        fn visit_map<A: serde::de::MapAccess<'de>>(
            self,
            mut map: A,
        ) -> Result<Self::Value, A::Error> {
            let mut out = BTreeMap::new();
            while let Some((key, value)) = map.next_entry::<String, Property>()? {
                if out.contains_key(&key) {
                    return Err(serde::de::Error::custom(format!(
                        "property `{key}` given twice"
                    )));
                }
                out.insert(key, value);
            }
            Ok(out)
        }
    }
    d.deserialize_map(Unique)
}

fn is_false(b: &bool) -> bool {
    !*b
}

const PATHS: Paths = Paths {
    locations: "locations",
    people: "people.known",
    robot_start: "robot.start",
    robot_pose: "robot.pose",
};

/// Reads a version 2 file.
pub(super) fn read(text: &str, file: &str) -> Result<Home, DataError> {
    let f: File = data::parse(text, file)?;
    let kinds = kinds(f.kinds, file)?;
    let locations: Vec<Location> = f
        .locations
        .into_iter()
        .map(|l| Location {
            id: l.id,
            names: l.names,
            room: l.room,
            pose: l.pose,
            size: l.size,
            placement: l.placement,
            planes: l.planes,
            beacon: l.beacon,
        })
        .collect();
    // A pose made from the start's is blamed on the start.
    let paths = Paths {
        robot_pose: if f.robot.pose.is_some() {
            "robot.pose"
        } else {
            "robot.start"
        },
        ..PATHS
    };
    let pose = f
        .robot
        .pose
        .or_else(|| start_pose(&f.robot.start, &locations, &f.rooms));
    // Where a person stands is the world's to say, not the arena's: a robot that starts
    // with one is told its pose.
    if pose.is_none() && f.people.known.iter().any(|p| p.id == f.robot.start) {
        return Err(DataError::invalid(
            file,
            "robot",
            "a robot that starts at a person needs its \"pose\"",
        ));
    }
    let home = Home {
        name: f.name,
        about: f.about,
        robot: RobotStart {
            // A start that is no place gets the origin here and an error from the
            // check, which names it.
            pose: pose.unwrap_or(Pose2 {
                x: 0.0,
                y: 0.0,
                theta: 0.0,
            }),
            start: f.robot.start,
        },
        categories: f
            .categories
            .into_iter()
            .map(|c| Category {
                id: c.id,
                names: c.names,
                plural: c.plural,
                parent: c.parent,
                placement: c.placement,
            })
            .collect(),
        kinds,
        rooms: f.rooms,
        locations,
        people: f
            .people
            .known
            .into_iter()
            .map(|p| Person {
                id: p.id,
                names: p.names,
            })
            .collect(),
        guests: f.people.guests,
    };
    check::home(&home, file, &paths)?;
    Ok(home)
}

/// The kinds, each with its instances counted out or as named.
fn kinds(kinds: Vec<KindV2>, file: &str) -> Result<Vec<Kind>, DataError> {
    let mut out = Vec::with_capacity(kinds.len());
    for (i, k) in kinds.into_iter().enumerate() {
        let at = || format!("kinds[{i}].instances");
        let instances = match k.instances {
            None => vec![counted(&k.id, 1)],
            Some(Instances::Count(n)) if (1..=MAX_INSTANCES).contains(&n) => {
                (1..=n as usize).map(|j| counted(&k.id, j)).collect()
            }
            Some(Instances::Count(n)) => {
                return Err(DataError::invalid(
                    file,
                    at(),
                    format!("{n} instances: a kind counts from 1 to {MAX_INSTANCES}"),
                ));
            }
            Some(Instances::Named(names)) if names.is_empty() => {
                return Err(DataError::invalid(
                    file,
                    at(),
                    "a kind needs at least one instance",
                ));
            }
            Some(Instances::Named(names)) => names,
        };
        out.push(Kind {
            id: k.id,
            category: k.category,
            names: k.names,
            plural: k.plural,
            instances,
            properties: k.properties,
        });
    }
    Ok(out)
}

/// Where the robot stands at a start the file gives no pose for: in front of a
/// location's front edge (its -y side), facing it; in the middle of a room, facing +x.
fn start_pose(start: &str, locations: &[Location], rooms: &[Room]) -> Option<Pose2> {
    if let Some(l) = locations.iter().find(|l| l.id == start) {
        let back = l.size.y.abs() / 2.0 + START_STANDOFF;
        let (s, c) = l.pose.theta.sin_cos();
        return Some(Pose2 {
            x: l.pose.x + back * s,
            y: l.pose.y - back * c,
            theta: l.pose.theta + std::f64::consts::FRAC_PI_2,
        });
    }
    rooms.iter().find(|r| r.id == start).map(|r| Pose2 {
        x: (r.min.x + r.max.x) / 2.0,
        y: (r.min.y + r.max.y) / 2.0,
        theta: 0.0,
    })
}

/// The arena as a version 2 file, instances counted where they are `kind1`, `kind2`, ...
pub(super) fn write(home: &Home) -> String {
    let instances = |k: &Kind| {
        let n = k.instances.len();
        let is_counted = (1..=n).all(|j| k.instances[j - 1] == counted(&k.id, j));
        match (is_counted, n) {
            (true, 1) => None,
            (true, n) => Some(Instances::Count(n as u64)),
            (false, _) => Some(Instances::Named(k.instances.clone())),
        }
    };
    let file = File {
        version: super::HOME_VERSION,
        name: home.name.clone(),
        about: home.about.clone(),
        rooms: home.rooms.clone(),
        locations: home
            .locations
            .iter()
            .map(|l| LocationV2 {
                id: l.id.clone(),
                names: l.names.clone(),
                room: l.room.clone(),
                placement: l.placement,
                pose: l.pose,
                size: l.size,
                planes: l.planes.clone(),
                beacon: l.beacon,
            })
            .collect(),
        categories: home
            .categories
            .iter()
            .map(|c| CategoryV2 {
                id: c.id.clone(),
                names: c.names.clone(),
                plural: c.plural.clone(),
                parent: c.parent.clone(),
                placement: c.placement.clone(),
            })
            .collect(),
        kinds: home
            .kinds
            .iter()
            .map(|k| KindV2 {
                id: k.id.clone(),
                category: k.category.clone(),
                names: k.names.clone(),
                plural: k.plural.clone(),
                instances: instances(k),
                properties: k.properties.clone(),
            })
            .collect(),
        people: PeopleV2 {
            known: home
                .people
                .iter()
                .map(|p| PersonV2 {
                    id: p.id.clone(),
                    names: p.names.clone(),
                })
                .collect(),
            guests: home.guests,
        },
        robot: RobotV2 {
            start: home.robot.start.clone(),
            pose: Some(home.robot.pose),
        },
    };
    // Strings, numbers, booleans and sequences of them: serialising cannot fail.
    serde_json::to_string_pretty(&file).unwrap_or_default()
}
