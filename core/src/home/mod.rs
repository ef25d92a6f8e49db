//! The arena model: what a team is told about an arena before a competition, as one
//! in-memory [`Home`] that both file versions load into (`docs/home.md`).
//!
//! - rooms, with their extent on the map;
//! - locations, each a placement (things stand on it, on its planes: a table, a shelf)
//!   or not (a door, a bin, a chair: a place to go, not to put things on), some of them
//!   beacons where people are met, each in a room;
//! - object kinds in a category tree (kind -> category -> ... -> the root, "object"),
//!   with the instances the reasoner plans with, the properties commands compare, and
//!   where a category is usually kept;
//! - people known by name, whether others may be met, and the robot's start.
//!
//! Version 2 is the arena file (`v2.rs`); version 1, the home file of the paper
//! (`reasoner/domains/home.json`), is still read (`v1.rs`), and its `objects` and the
//! people's poses, which are the simulator's truth, come out as a [`World`] beside it.
//! Three readers share one load: the reasoner takes its objects, the parser its nouns,
//! the simulator its geometry.

mod check;
mod v1;
mod v2;

use crate::data::{self, DataError};
use crate::world::World;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;
use std::sync::OnceLock;

/// The paper's home (a version 1 file), built into the binary so that steward runs
/// from anywhere.
pub const DEFAULT_HOME: &str = include_str!("../../../reasoner/domains/home.json");

/// The newest version of the arena file, the one [`Home::to_json`] writes.
pub const HOME_VERSION: u32 = 2;

/// The versions of the arena file this build reads.
pub const HOME_VERSIONS: &[u32] = &[1, 2];

/// The arena: everything the robot may be told before it starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Home {
    pub name: String,
    /// What the file says of itself (where its facts come from, what is invented).
    pub about: Vec<String>,
    pub robot: RobotStart,
    /// Categories, each under its parent (or the root), in the file's order.
    pub categories: Vec<Category>,
    pub kinds: Vec<Kind>,
    pub rooms: Vec<Room>,
    /// Placements and the other locations, in the file's order.
    pub locations: Vec<Location>,
    /// People known by name in advance.
    pub people: Vec<Person>,
    /// Whether other people (guests, whose name the robot must ask) may be met.
    pub guests: bool,
}

/// Where the robot is when it starts: a place of the home and a pose in the map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotStart {
    pub start: String,
    pub pose: Pose2,
}

/// A category of things ("drink"): a subsort of its parent, or of the root `thing`.
#[derive(Debug, Clone, PartialEq)]
pub struct Category {
    pub id: String,
    pub names: Vec<String>,
    pub plural: Vec<String>,
    /// The category it belongs to; `None` for one right under the root.
    pub parent: Option<String>,
    /// The placement where things of this category are usually kept.
    pub placement: Option<String>,
}

/// A kind of thing ("pepsi"): a subsort of its category, and a label of the recogniser.
#[derive(Debug, Clone, PartialEq)]
pub struct Kind {
    pub id: String,
    pub category: String,
    pub names: Vec<String>,
    pub plural: Vec<String>,
    /// The symbols of the things of this kind the reasoner plans with before it has
    /// seen one (`pepsi1`, ...): at least one.
    pub instances: Vec<String>,
    /// What commands compare ("the heaviest", "the red one"): `weight` in kg, `size`
    /// and `width` in metres, `colour` and `shape` as words, or others of one's own.
    pub properties: BTreeMap<String, Property>,
}

/// The value of a property: a number, or a word.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Property {
    Number(f64),
    Word(String),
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

/// A location: a placement, or a place to go.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    pub id: String,
    pub names: Vec<String>,
    pub room: String,
    /// The centre of its footprint in the map frame, and its heading.
    pub pose: Pose2,
    /// Its footprint: length along its own x axis, depth along y, in metres.
    pub size: Point2,
    /// Whether things stand on it (a table, a shelf); if not, it is a place to go.
    pub placement: bool,
    /// The heights of its horizontal planes above the floor, in metres, lowest first:
    /// at least one for a placement, none for the others.
    pub planes: Vec<f64>,
    /// Whether people are met here.
    pub beacon: bool,
}

/// A person known by name.
#[derive(Debug, Clone, PartialEq)]
pub struct Person {
    pub id: String,
    pub names: Vec<String>,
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

/// How far past the extent of its rooms an arena reaches, in metres: a door, a beacon
/// or the robot's start may stand a little outside the rooms drawn, but a pose further
/// out is a mistake (a pose at 1.797e308 once made `moveto` drive for ever).
pub const ARENA_MARGIN: f64 = 3.0;

/// The farthest from the map's origin a room's corner may lie, in metres: an arena is
/// a flat or a hall, and a room at 1e300 would make every pose "inside" it.
pub const MAX_COORDINATE: f64 = 1000.0;

/// How far outside a location's footprint a person may stand and still be at it: the
/// robot's reading of where it sees someone, and the simulator's of where they are.
pub const AT_MARGIN: f64 = 0.8;

/// The rectangle of the map that every pose of an arena lies in: the extent of its
/// rooms, and [`ARENA_MARGIN`] about it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub min: Point2,
    pub max: Point2,
}

impl Bounds {
    /// Whether the point `(x, y)` lies inside (a NaN lies nowhere).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        (self.min.x..=self.max.x).contains(&x) && (self.min.y..=self.max.y).contains(&y)
    }

    /// The larger of its width and its depth, in metres: no footprint is bigger.
    pub fn span(&self) -> f64 {
        (self.max.x - self.min.x).max(self.max.y - self.min.y)
    }
}

impl Home {
    /// The paper's home.
    pub fn paper() -> Home {
        paper().0.clone()
    }

    /// Reads and checks an arena file; the truth a version 1 file carries is dropped.
    pub fn load(path: &Path) -> Result<Home, DataError> {
        Home::load_with_world(path).map(|(home, _)| home)
    }

    /// Reads and checks an arena file, with the truth a version 1 file carries.
    pub fn load_with_world(path: &Path) -> Result<(Home, Option<World>), DataError> {
        let (text, file) = data::read(path)?;
        Home::read(&text, &file)
    }

    /// Parses and checks an arena from its JSON text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Home, DataError> {
        Home::read(text, file).map(|(home, _)| home)
    }

    /// Parses and checks an arena from its JSON text, with the truth a version 1 file
    /// carries (its `objects` and its people's poses).
    pub fn read(text: &str, file: &str) -> Result<(Home, Option<World>), DataError> {
        // The version first, so that an old or new file gets a version error rather
        // than a confusing complaint about some field.
        let version = data::field(text, "version");
        match version.as_ref().map(|v| (v.as_u64(), v)) {
            Some((Some(2), _)) => v2::read(text, file).map(|home| (home, None)),
            // Without a version, the version 1 reader says what is missing.
            Some((Some(1), _)) | None => {
                v1::read(text, file).map(|(home, world)| (home, Some(world)))
            }
            Some((_, found)) => Err(DataError::version(
                file,
                format!("arena file version {found}, but this steward reads versions 1 and 2"),
            )),
        }
    }

    /// The arena as a version 2 file.
    pub fn to_json(&self) -> String {
        v2::write(self)
    }

    pub fn room(&self, id: &str) -> Option<&Room> {
        self.rooms.iter().find(|r| r.id == id)
    }

    /// How far a map point `(x, y)` lies outside a location's footprint, in metres
    /// along the footprint's own axes (0 inside it).
    pub fn outside(l: &Location, x: f64, y: f64) -> f64 {
        let (dx, dy) = (x - l.pose.x, y - l.pose.y);
        let (c, s) = (l.pose.theta.cos(), l.pose.theta.sin());
        let (lx, ly) = (c * dx + s * dy, -s * dx + c * dy);
        let ox = (lx.abs() - l.size.x.abs() / 2.0).max(0.0);
        let oy = (ly.abs() - l.size.y.abs() / 2.0).max(0.0);
        ox.max(oy)
    }

    /// The site a map point is at: of the locations within `margin` of it, the one
    /// whose footprint it is nearest (two tables that face each other have people
    /// between them: each is at the one they stand before), else the room it is in.
    pub fn site_at(&self, x: f64, y: f64, margin: f64) -> Option<&str> {
        let spot = self
            .locations
            .iter()
            .map(|l| (l, Home::outside(l, x, y)))
            .filter(|(_, d)| *d <= margin)
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((l, _)) = spot {
            return Some(&l.id);
        }
        self.rooms
            .iter()
            .find(|r| (r.min.x..=r.max.x).contains(&x) && (r.min.y..=r.max.y).contains(&y))
            .map(|r| r.id.as_str())
    }

    /// A location, placement or not.
    pub fn location(&self, id: &str) -> Option<&Location> {
        self.locations.iter().find(|l| l.id == id)
    }

    /// A placement: what the domain calls a piece of furniture.
    pub fn furniture(&self, id: &str) -> Option<&Location> {
        self.location(id).filter(|l| l.placement)
    }

    pub fn person(&self, id: &str) -> Option<&Person> {
        self.people.iter().find(|p| p.id == id)
    }

    pub fn kind(&self, id: &str) -> Option<&Kind> {
        self.kinds.iter().find(|k| k.id == id)
    }

    pub fn category(&self, id: &str) -> Option<&Category> {
        self.categories.iter().find(|c| c.id == id)
    }

    /// The kind of a kind symbol or of one of its instances' symbols.
    pub fn kind_of(&self, symbol: &str) -> Option<&Kind> {
        self.kind(symbol).or_else(|| {
            self.kinds
                .iter()
                .find(|k| k.instances.iter().any(|i| i == symbol))
        })
    }

    /// Whether the robot can be at `id`: a room, a location or a person.
    pub fn is_place(&self, id: &str) -> bool {
        self.room(id).is_some() || self.location(id).is_some() || self.person(id).is_some()
    }

    /// The rectangle every pose of the arena lies in (see [`Bounds`]); `None` for a home
    /// without rooms, which no checked home is.
    pub fn bounds(&self) -> Option<Bounds> {
        let first = self.rooms.first()?;
        let (mut min, mut max) = (first.min, first.max);
        for r in &self.rooms[1..] {
            min.x = min.x.min(r.min.x);
            min.y = min.y.min(r.min.y);
            max.x = max.x.max(r.max.x);
            max.y = max.y.max(r.max.y);
        }
        Some(Bounds {
            min: Point2 {
                x: min.x - ARENA_MARGIN,
                y: min.y - ARENA_MARGIN,
            },
            max: Point2 {
                x: max.x + ARENA_MARGIN,
                y: max.y + ARENA_MARGIN,
            },
        })
    }

    /// The placements, in the file's order.
    pub fn placements(&self) -> impl Iterator<Item = &Location> {
        self.locations.iter().filter(|l| l.placement)
    }

    /// The locations that are not placements: places to go.
    pub fn waypoints(&self) -> impl Iterator<Item = &Location> {
        self.locations.iter().filter(|l| !l.placement)
    }

    /// The planes of the home as the domain names them, with their placement and height.
    pub fn planes(&self) -> impl Iterator<Item = (String, &Location, f64)> {
        self.placements().flat_map(|f| {
            f.planes
                .iter()
                .enumerate()
                .map(move |(i, h)| (plane_symbol(&f.id, i), f, *h))
        })
    }

    /// Every instance symbol with its kind, kind by kind.
    pub fn instances(&self) -> impl Iterator<Item = (&str, &Kind)> {
        self.kinds
            .iter()
            .flat_map(|k| k.instances.iter().map(move |i| (i.as_str(), k)))
    }

    /// A category and the categories above it, nearest first. A cycle (which a checked
    /// home has not) ends the walk.
    pub fn lineage<'a>(&'a self, category: &str) -> Vec<&'a Category> {
        let mut out: Vec<&Category> = Vec::new();
        let mut next = self.category(category);
        while let Some(c) = next {
            if out.iter().any(|o| o.id == c.id) {
                break;
            }
            out.push(c);
            next = c.parent.as_deref().and_then(|p| self.category(p));
        }
        out
    }

    /// A kind's property as a number ("weight" of `milk`: 1.05), if the arena gives one.
    pub fn number(&self, kind: &str, property: &str) -> Option<f64> {
        match self.kind(kind)?.properties.get(property)? {
            Property::Number(n) => Some(*n),
            Property::Word(_) => None,
        }
    }

    /// Where things of `kind` are usually kept: its category's placement, or the
    /// nearest one above it that has one.
    pub fn default_placement(&self, kind: &str) -> Option<&Location> {
        let k = self.kind(kind)?;
        self.lineage(&k.category)
            .into_iter()
            .find_map(|c| c.placement.as_deref())
            .and_then(|p| self.furniture(p))
    }
}

impl Kind {
    /// The symbol of the first thing of this kind the reasoner plans with before it has
    /// seen one: `pepsi1` for `pepsi`, unless the arena names its instances.
    pub fn instance(&self) -> String {
        self.instances
            .first()
            .cloned()
            .unwrap_or_else(|| counted(&self.id, 1))
    }
}

/// The paper's home and its truth, read once per process however many parts ask.
pub(crate) fn paper() -> &'static (Home, World) {
    static PAPER: OnceLock<(Home, World)> = OnceLock::new();
    PAPER.get_or_init(|| {
        let (home, world) =
            Home::read(DEFAULT_HOME, "<built-in home.json>").expect("the built-in home is valid");
        (home, world.unwrap_or_default())
    })
}

/// What a superlative of a command compares: the kinds' property, and whether the most
/// of it is the answer ("heaviest": weight, the most; "thinnest": width, the least).
pub fn superlative(word: &str) -> Option<(&'static str, bool)> {
    Some(match word {
        "heaviest" => ("weight", true),
        "lightest" => ("weight", false),
        "biggest" | "largest" => ("size", true),
        "smallest" => ("size", false),
        "thinnest" => ("width", false),
        _ => return None,
    })
}

/// The symbol of the `n`th counted instance of a kind, from 1: `pepsi2`.
pub fn counted(kind: &str, n: usize) -> String {
    format!("{kind}{n}")
}

/// The symbol of a placement's plane, counted from 0: `diningtable1_plane1` is the first.
pub fn plane_symbol(furniture: &str, index: usize) -> String {
    format!("{furniture}_plane{}", index + 1)
}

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

impl fmt::Display for Property {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Property::Number(x) => write!(f, "{x}"),
            Property::Word(w) => f.write_str(w),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests;
