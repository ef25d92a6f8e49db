//! The home: rooms, furniture, people, the kinds of thing in it and where things really
//! are, read from a JSON data file (`reasoner/domains/home.json` is the paper's home).
//!
//! One file serves three readers: the reasoner takes its symbols (rooms, furniture,
//! planes, people, kinds) as objects of the domain; the parser takes its names; the
//! simulated robot takes its geometry and the `objects` section, the truth of where
//! things are, which the reasoner never reads.

use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::fmt;
use std::path::Path;

/// The paper's home, built into the binary so that steward runs from anywhere.
pub const DEFAULT_HOME: &str = include_str!("../domains/home.json");

/// The version of the home file format this build reads.
pub const HOME_VERSION: u32 = 1;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Home {
    pub version: u32,
    pub name: String,
    pub robot: RobotStart,
    pub categories: Vec<Category>,
    pub kinds: Vec<Kind>,
    pub rooms: Vec<Room>,
    pub furniture: Vec<Furniture>,
    pub people: Vec<Person>,
    #[serde(default)]
    pub objects: Vec<ObjectTruth>,
}

/// Where the robot is when it starts: a place of the home and a pose in the map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotStart {
    pub start: String,
    pub pose: Pose2,
}

/// A category of things ("drink"): a subsort of `thing` in the domain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Category {
    pub id: String,
    pub names: Vec<String>,
    #[serde(default)]
    pub plural: Vec<String>,
}

/// A kind of thing ("pepsi"): a subsort of its category, and a label of the recogniser.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Kind {
    pub id: String,
    pub category: String,
    pub names: Vec<String>,
    #[serde(default)]
    pub plural: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Room {
    pub id: String,
    pub names: Vec<String>,
    /// The room's extent in the map frame, an axis-aligned rectangle.
    pub min: Point2,
    pub max: Point2,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Furniture {
    pub id: String,
    pub names: Vec<String>,
    pub room: String,
    /// The centre of the furniture's top in the map frame, and its heading.
    pub pose: Pose2,
    /// Its footprint: length along its own x axis, depth along y, in metres.
    pub size: Point2,
    /// The heights of its horizontal planes above the floor, in metres, lowest first.
    pub planes: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Person {
    pub id: String,
    pub names: Vec<String>,
    pub pose: Pose2,
}

/// Where a thing really is at the start: on a piece of furniture, at an offset from its
/// centre in the furniture's frame, standing on its plane (the highest unless `plane`
/// names another, counted from 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectTruth {
    pub id: String,
    pub kind: String,
    pub on: String,
    pub offset: Point2,
    #[serde(default)]
    pub plane: Option<usize>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Point2 {
    pub x: f64,
    pub y: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose2 {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

/// What is wrong with a home file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum HomeError {
    /// The file could not be read.
    #[error("{file}: {message}")]
    Io { file: String, message: String },
    /// Not JSON, or JSON of the wrong shape; serde's message names the line and column.
    #[error("{file}:{line}:{column}: {message}")]
    Syntax {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// A version this build does not read.
    #[error("{file}: home file version {found}, but this steward reads version {HOME_VERSION}")]
    Version { file: String, found: u32 },
    /// Well-formed JSON that does not describe a home: a dangling reference, an id used
    /// twice, an id that is not a symbol. `at` says where, as a path into the document.
    #[error("{file}: {at}: {message}")]
    Invalid {
        file: String,
        at: String,
        message: String,
    },
}

impl Home {
    /// The paper's home.
    pub fn paper() -> Home {
        Home::parse(DEFAULT_HOME, "<built-in home.json>").expect("the built-in home is valid")
    }

    /// Reads and checks a home file.
    pub fn load(path: &Path) -> Result<Home, HomeError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| HomeError::Io {
            file: file.clone(),
            message: e.to_string(),
        })?;
        Home::parse(&text, &file)
    }

    /// Parses and checks a home from its JSON text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Home, HomeError> {
        #[derive(Deserialize)]
        struct VersionOnly {
            version: Option<u32>,
        }
        // Read the version first, so an old or new file gets a version error rather
        // than a confusing complaint about some field.
        if let Ok(VersionOnly {
            version: Some(found),
        }) = serde_json::from_str::<VersionOnly>(text)
            && found != HOME_VERSION
        {
            return Err(HomeError::Version {
                file: file.to_string(),
                found,
            });
        }
        let home: Home = serde_json::from_str(text).map_err(|e| {
            let (line, column, message) = crate::json::position(text, &e);
            HomeError::Syntax {
                file: file.to_string(),
                line,
                column,
                message,
            }
        })?;
        home.check(file)?;
        Ok(home)
    }

    fn check(&self, file: &str) -> Result<(), HomeError> {
        let invalid = |at: String, message: String| HomeError::Invalid {
            file: file.to_string(),
            at,
            message,
        };
        let mut ids = BTreeSet::new();
        let mut claim = |at: String, id: &str| -> Result<(), HomeError> {
            if !is_symbol(id) {
                return Err(invalid(
                    at,
                    format!(
                        "'{id}' is not a symbol: use lower-case letters, digits and '_', starting with a letter"
                    ),
                ));
            }
            if RESERVED.contains(&id) {
                return Err(invalid(
                    at,
                    format!("'{id}' is a name the domain uses itself"),
                ));
            }
            if !ids.insert(id.to_string()) {
                return Err(invalid(at, format!("'{id}' is used twice")));
            }
            Ok(())
        };
        for (i, c) in self.categories.iter().enumerate() {
            claim(format!("categories[{i}].id"), &c.id)?;
        }
        for (i, k) in self.kinds.iter().enumerate() {
            claim(format!("kinds[{i}].id"), &k.id)?;
            claim(format!("kinds[{i}].id"), &k.instance())?;
        }
        for (i, r) in self.rooms.iter().enumerate() {
            claim(format!("rooms[{i}].id"), &r.id)?;
        }
        for (i, f) in self.furniture.iter().enumerate() {
            claim(format!("furniture[{i}].id"), &f.id)?;
            for p in 0..f.planes.len() {
                claim(
                    format!("furniture[{i}].planes[{p}]"),
                    &plane_symbol(&f.id, p),
                )?;
            }
        }
        for (i, p) in self.people.iter().enumerate() {
            claim(format!("people[{i}].id"), &p.id)?;
        }
        let named = |at: String, names: &[String]| -> Result<(), HomeError> {
            if names.is_empty() || names.iter().any(|n| n.trim().is_empty()) {
                return Err(invalid(
                    at,
                    "every entry needs at least one non-empty name".into(),
                ));
            }
            Ok(())
        };
        for (i, c) in self.categories.iter().enumerate() {
            named(format!("categories[{i}].names"), &c.names)?;
        }
        for (i, k) in self.kinds.iter().enumerate() {
            named(format!("kinds[{i}].names"), &k.names)?;
            if !self.categories.iter().any(|c| c.id == k.category) {
                return Err(invalid(
                    format!("kinds[{i}].category"),
                    format!("unknown category '{}'", k.category),
                ));
            }
        }
        for (i, r) in self.rooms.iter().enumerate() {
            named(format!("rooms[{i}].names"), &r.names)?;
            if !(r.min.x < r.max.x && r.min.y < r.max.y) {
                return Err(invalid(
                    format!("rooms[{i}]"),
                    "min must lie below and left of max".into(),
                ));
            }
        }
        for (i, f) in self.furniture.iter().enumerate() {
            named(format!("furniture[{i}].names"), &f.names)?;
            if !self.rooms.iter().any(|r| r.id == f.room) {
                return Err(invalid(
                    format!("furniture[{i}].room"),
                    format!("unknown room '{}'", f.room),
                ));
            }
            if f.planes.is_empty() {
                return Err(invalid(
                    format!("furniture[{i}].planes"),
                    "furniture needs at least one plane".into(),
                ));
            }
            if f.planes
                .iter()
                .any(|h| !h.is_finite() || *h <= 0.0 || *h > 3.0)
            {
                return Err(invalid(
                    format!("furniture[{i}].planes"),
                    "plane heights are metres above the floor, between 0 and 3".into(),
                ));
            }
        }
        for (i, p) in self.people.iter().enumerate() {
            named(format!("people[{i}].names"), &p.names)?;
        }
        let places: BTreeSet<&str> = self
            .rooms
            .iter()
            .map(|r| r.id.as_str())
            .chain(self.furniture.iter().map(|f| f.id.as_str()))
            .chain(self.people.iter().map(|p| p.id.as_str()))
            .collect();
        if !places.contains(self.robot.start.as_str()) {
            return Err(invalid(
                "robot.start".into(),
                format!("unknown place '{}'", self.robot.start),
            ));
        }
        let mut object_ids = BTreeSet::new();
        for (i, o) in self.objects.iter().enumerate() {
            if !object_ids.insert(o.id.as_str()) {
                return Err(invalid(
                    format!("objects[{i}].id"),
                    format!("'{}' is used twice", o.id),
                ));
            }
            if !self.kinds.iter().any(|k| k.id == o.kind) {
                return Err(invalid(
                    format!("objects[{i}].kind"),
                    format!("unknown kind '{}'", o.kind),
                ));
            }
            let Some(f) = self.furniture.iter().find(|f| f.id == o.on) else {
                return Err(invalid(
                    format!("objects[{i}].on"),
                    format!("unknown furniture '{}'", o.on),
                ));
            };
            if let Some(p) = o.plane
                && p >= f.planes.len()
            {
                return Err(invalid(
                    format!("objects[{i}].plane"),
                    format!("{} has {} plane(s), counted from 0", f.id, f.planes.len()),
                ));
            }
        }
        Ok(())
    }

    pub fn room(&self, id: &str) -> Option<&Room> {
        self.rooms.iter().find(|r| r.id == id)
    }

    pub fn furniture(&self, id: &str) -> Option<&Furniture> {
        self.furniture.iter().find(|f| f.id == id)
    }

    pub fn person(&self, id: &str) -> Option<&Person> {
        self.people.iter().find(|p| p.id == id)
    }

    pub fn kind(&self, id: &str) -> Option<&Kind> {
        self.kinds.iter().find(|k| k.id == id)
    }

    /// The planes of the home as the domain names them, with their furniture and height.
    pub fn planes(&self) -> impl Iterator<Item = (String, &Furniture, f64)> {
        self.furniture.iter().flat_map(|f| {
            f.planes
                .iter()
                .enumerate()
                .map(move |(i, h)| (plane_symbol(&f.id, i), f, *h))
        })
    }
}

impl Kind {
    /// The symbol of the first thing of this kind the reasoner plans with before it has
    /// seen one: `pepsi1` for `pepsi`.
    pub fn instance(&self) -> String {
        format!("{}1", self.id)
    }
}

/// The symbol of a furniture's plane, counted from 0: `diningtable1_plane1` is the first.
pub fn plane_symbol(furniture: &str, index: usize) -> String {
    format!("{furniture}_plane{}", index + 1)
}

/// Symbols the serve-drink domain declares itself, which a home may not reuse.
const RESERVED: &[&str] = &[
    "gripper",
    "basket",
    "prefetch",
    "distadjust",
    "distgoto",
    "none",
    "true",
    "false",
    "thing",
    "place",
    "location",
    "room",
    "furniture",
    "person",
    "carrier",
    "plane",
    "distclass",
];

/// Whether a string can stand as a symbol (an ASP constant) as it is.
pub fn is_symbol(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

impl fmt::Display for Pose2 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({:.2}, {:.2}, {:.2} rad)", self.x, self.y, self.theta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_home_loads() {
        let home = Home::paper();
        assert_eq!(home.rooms.len(), 3);
        assert_eq!(home.furniture.len(), 5);
        assert_eq!(home.kinds.len(), 5);
        assert_eq!(home.people.len(), 2);
        assert_eq!(home.planes().count(), 6);
    }

    #[test]
    fn a_dangling_room_is_named_with_its_path() {
        let text = DEFAULT_HOME.replace("\"room\": \"kitchen1\"", "\"room\": \"kitchn1\"");
        let err = Home::parse(&text, "h.json").unwrap_err();
        assert_eq!(
            err.to_string(),
            "h.json: furniture[3].room: unknown room 'kitchn1'"
        );
    }

    #[test]
    fn bad_json_names_line_and_column() {
        let err = Home::parse("{\n  \"version\": 1,\n  \"name\": }", "h.json").unwrap_err();
        assert!(matches!(err, HomeError::Syntax { line: 3, .. }), "{err}");
    }

    /// Guards the column of a syntax error: serde_json counts bytes, so an error after
    /// a non-ASCII name was shown columns too far.
    #[test]
    fn a_syntax_error_counts_its_column_in_characters() {
        let text = "{\n  \"name\": \"tablé\u{800}\u{1}\"}";
        let err = Home::parse(text, "h.json").unwrap_err();
        assert!(
            matches!(
                err,
                HomeError::Syntax {
                    line: 2,
                    column: 18,
                    ..
                }
            ),
            "{err}"
        );
        assert!(!err.to_string().contains(" at line "), "{err}");
    }

    #[test]
    fn another_version_is_refused_as_such() {
        let text = DEFAULT_HOME.replacen("\"version\": 1", "\"version\": 7", 1);
        let err = Home::parse(&text, "h.json").unwrap_err();
        assert_eq!(
            err,
            HomeError::Version {
                file: "h.json".into(),
                found: 7
            }
        );
    }

    #[test]
    fn an_id_used_twice_is_refused() {
        let text = DEFAULT_HOME.replace("\"id\": \"bob\"", "\"id\": \"alice\"");
        let err = Home::parse(&text, "h.json").unwrap_err();
        assert!(err.to_string().contains("'alice' is used twice"), "{err}");
    }
}
