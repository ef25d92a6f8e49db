//! The checks every arena passes, whatever its version, so that an arena that reads
//! makes a domain that checks: every id a symbol, none the domain's own, none twice;
//! every entry named; every reference to something there; every number in its range.
//! Each error says where, as a path into the file of that version.

use super::{ARENA_MARGIN, Home, MAX_COORDINATE, Point2, Pose2, Property, is_symbol, plane_symbol};
use crate::data::DataError;
use std::collections::BTreeSet;

/// Where the sections of a version's file are, for the paths of errors.
pub(super) struct Paths {
    /// The section of locations (`furniture` in version 1).
    pub locations: &'static str,
    /// The list of people known by name.
    pub people: &'static str,
    pub robot_start: &'static str,
    /// The robot's pose: the field, or where the pose is made from when the file
    /// gives none.
    pub robot_pose: &'static str,
}

/// The largest heading a pose may give, in radians (two turns either way): a heading
/// is an angle, and a huge one loses all precision in its sine.
const MAX_HEADING: f64 = 4.0 * std::f64::consts::PI;

/// Symbols the serve-drink domain declares itself, which an arena may not reuse.
pub const RESERVED: &[&str] = &[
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
    "waypoint",
    "person",
    "carrier",
    "holder",
    "plane",
    "distclass",
    "spot",
    // The sorts of the GPSR laws (reasoner/domains/gpsr.bc).
    "site",
    "look",
    "colour",
    "garment",
    "topic",
    "infokind",
    "superlative",
    "class",
    "object",
    "ground",
    "floor",
];

/// Checks a home as read from a file of the version `paths` describes.
pub(super) fn home(h: &Home, file: &str, paths: &Paths) -> Result<(), DataError> {
    symbols(h, file, paths)?;
    names(h, file, paths)?;
    categories(h, file)?;
    kinds(h, file)?;
    rooms(h, file)?;
    locations(h, file, paths)?;
    robot(h, file, paths)
}

/// Every symbol the arena makes, each once: categories, kinds and their instances,
/// rooms, locations and their planes, people.
fn symbols(h: &Home, file: &str, paths: &Paths) -> Result<(), DataError> {
    let mut ids = BTreeSet::new();
    let mut claim = |at: String, id: &str| -> Result<(), DataError> {
        if !is_symbol(id) {
            return Err(DataError::invalid(
                file,
                at,
                format!(
                    "'{id}' is not a symbol: use lower-case letters, digits and '_', starting with a letter"
                ),
            ));
        }
        if RESERVED.contains(&id) {
            return Err(DataError::invalid(
                file,
                at,
                format!("'{id}' is a name the domain uses itself"),
            ));
        }
        if !ids.insert(id.to_string()) {
            return Err(DataError::invalid(
                file,
                at,
                format!("'{id}' is used twice"),
            ));
        }
        Ok(())
    };
    for (i, c) in h.categories.iter().enumerate() {
        claim(format!("categories[{i}].id"), &c.id)?;
    }
    for (i, k) in h.kinds.iter().enumerate() {
        claim(format!("kinds[{i}].id"), &k.id)?;
        // A single counted instance may come from no field at all: the kind says it.
        let at = if k.instances.len() == 1 && k.instances[0] == super::counted(&k.id, 1) {
            format!("kinds[{i}].id")
        } else {
            format!("kinds[{i}].instances")
        };
        for instance in &k.instances {
            claim(at.clone(), instance)?;
        }
    }
    for (i, r) in h.rooms.iter().enumerate() {
        claim(format!("rooms[{i}].id"), &r.id)?;
    }
    let section = paths.locations;
    for (i, l) in h.locations.iter().enumerate() {
        claim(format!("{section}[{i}].id"), &l.id)?;
        if l.placement {
            for p in 0..l.planes.len() {
                claim(
                    format!("{section}[{i}].planes[{p}]"),
                    &plane_symbol(&l.id, p),
                )?;
            }
        }
    }
    for (i, p) in h.people.iter().enumerate() {
        claim(format!("{}[{i}].id", paths.people), &p.id)?;
    }
    Ok(())
}

/// Every entry has a name, and no name or plural is blank.
fn names(h: &Home, file: &str, paths: &Paths) -> Result<(), DataError> {
    let blank = |names: &[String]| names.iter().any(|n| n.trim().is_empty());
    let named = |at: String, names: &[String], plural: &[String]| -> Result<(), DataError> {
        if names.is_empty() || blank(names) {
            return Err(DataError::invalid(
                file,
                format!("{at}.names"),
                "every entry needs at least one name, and no name is blank",
            ));
        }
        if blank(plural) {
            return Err(DataError::invalid(
                file,
                format!("{at}.plural"),
                "no plural is blank",
            ));
        }
        Ok(())
    };
    for (i, c) in h.categories.iter().enumerate() {
        named(format!("categories[{i}]"), &c.names, &c.plural)?;
    }
    for (i, k) in h.kinds.iter().enumerate() {
        named(format!("kinds[{i}]"), &k.names, &k.plural)?;
    }
    for (i, r) in h.rooms.iter().enumerate() {
        named(format!("rooms[{i}]"), &r.names, &[])?;
    }
    for (i, l) in h.locations.iter().enumerate() {
        named(format!("{}[{i}]", paths.locations), &l.names, &[])?;
    }
    for (i, p) in h.people.iter().enumerate() {
        named(format!("{}[{i}]", paths.people), &p.names, &[])?;
    }
    Ok(())
}

/// A category's parent is a category, no category is its own ancestor, and where it is
/// kept is a placement.
fn categories(h: &Home, file: &str) -> Result<(), DataError> {
    for (i, c) in h.categories.iter().enumerate() {
        if let Some(p) = &c.parent {
            if h.category(p).is_none() {
                return Err(DataError::invalid(
                    file,
                    format!("categories[{i}].parent"),
                    format!("unknown category '{p}'"),
                ));
            }
            // The walk up stops where it would come round again: at a category whose
            // parent is there, it went in a circle.
            let lineage = h.lineage(&c.id);
            let top = lineage.last().and_then(|t| t.parent.as_deref());
            if top.is_some_and(|t| h.category(t).is_some()) {
                return Err(DataError::invalid(
                    file,
                    format!("categories[{i}].parent"),
                    format!("'{}' is among its own parents", c.id),
                ));
            }
        }
        if let Some(p) = &c.placement
            && h.furniture(p).is_none()
        {
            return Err(DataError::invalid(
                file,
                format!("categories[{i}].placement"),
                format!("'{p}' is not a placement of the arena"),
            ));
        }
    }
    Ok(())
}

/// A kind's category is there, and its properties are symbols with finite numbers or
/// words.
fn kinds(h: &Home, file: &str) -> Result<(), DataError> {
    for (i, k) in h.kinds.iter().enumerate() {
        if h.category(&k.category).is_none() {
            return Err(DataError::invalid(
                file,
                format!("kinds[{i}].category"),
                format!("unknown category '{}'", k.category),
            ));
        }
        for (name, value) in &k.properties {
            if !is_symbol(name) {
                return Err(DataError::invalid(
                    file,
                    format!("kinds[{i}].properties"),
                    format!("'{name}' is not a symbol, so not a property"),
                ));
            }
            let fine = match value {
                Property::Number(x) => x.is_finite(),
                Property::Word(w) => !w.trim().is_empty(),
            };
            if !fine {
                return Err(DataError::invalid(
                    file,
                    format!("kinds[{i}].properties.{name}"),
                    "a property is a number or a word",
                ));
            }
        }
    }
    Ok(())
}

/// There are rooms, each a rectangle of the map near its origin.
fn rooms(h: &Home, file: &str) -> Result<(), DataError> {
    if h.rooms.is_empty() {
        return Err(DataError::invalid(
            file,
            "rooms",
            "the home has no rooms: every location is in a room, and the arena is where its rooms are",
        ));
    }
    for (i, r) in h.rooms.iter().enumerate() {
        for (corner, p) in [("min", r.min), ("max", r.max)] {
            for (axis, v) in [("x", p.x), ("y", p.y)] {
                if !(-MAX_COORDINATE..=MAX_COORDINATE).contains(&v) {
                    return Err(DataError::invalid(
                        file,
                        format!("rooms[{i}].{corner}.{axis}"),
                        format!(
                            "{} is more than {MAX_COORDINATE} m from the map's origin: a room's corners are metres in the map",
                            number(v)
                        ),
                    ));
                }
            }
        }
        if !(r.min.x < r.max.x && r.min.y < r.max.y) {
            return Err(DataError::invalid(
                file,
                format!("rooms[{i}]"),
                "min must lie below and left of max",
            ));
        }
    }
    Ok(())
}

/// A location is in a room; a placement has planes at heights a robot reaches, a place
/// to go has none.
fn locations(h: &Home, file: &str, paths: &Paths) -> Result<(), DataError> {
    let section = paths.locations;
    for (i, l) in h.locations.iter().enumerate() {
        if h.room(&l.room).is_none() {
            return Err(DataError::invalid(
                file,
                format!("{section}[{i}].room"),
                format!("unknown room '{}'", l.room),
            ));
        }
        match (l.placement, l.planes.is_empty()) {
            (true, true) => {
                return Err(DataError::invalid(
                    file,
                    format!("{section}[{i}]"),
                    "a placement needs at least one plane",
                ));
            }
            (false, false) => {
                return Err(DataError::invalid(
                    file,
                    format!("{section}[{i}].planes"),
                    "only a placement has planes: things are not put here",
                ));
            }
            _ => {}
        }
        let at = format!("{section}[{i}]");
        inside(h, file, &format!("{at}.pose"), &l.pose)?;
        footprint(h, file, &format!("{at}.size"), &l.size)?;
        if l.planes
            .iter()
            .any(|h| !h.is_finite() || *h <= 0.0 || *h > 3.0)
        {
            return Err(DataError::invalid(
                file,
                format!("{section}[{i}].planes"),
                "plane heights are metres above the floor, between 0 and 3",
            ));
        }
    }
    Ok(())
}

/// The robot starts at a place of the arena, at a pose inside it.
fn robot(h: &Home, file: &str, paths: &Paths) -> Result<(), DataError> {
    let start = h.robot.start.as_str();
    if !h.is_place(start) {
        return Err(DataError::invalid(
            file,
            paths.robot_start,
            format!("unknown place '{start}'"),
        ));
    }
    inside(h, file, paths.robot_pose, &h.robot.pose)
}

/// A pose at `at` lies inside the arena's [`Bounds`], its heading an angle.
pub(super) fn inside(h: &Home, file: &str, at: &str, pose: &Pose2) -> Result<(), DataError> {
    let Some(b) = h.bounds() else {
        return Ok(());
    };
    let axes = [
        ("x", pose.x, b.min.x, b.max.x),
        ("y", pose.y, b.min.y, b.max.y),
    ];
    for (axis, v, low, high) in axes {
        if !(low..=high).contains(&v) {
            return Err(DataError::invalid(
                file,
                format!("{at}.{axis}"),
                format!(
                    "{} is outside the arena, whose {axis} runs from {} to {} m (its rooms, and {ARENA_MARGIN} m about them)",
                    number(v),
                    number(low),
                    number(high)
                ),
            ));
        }
    }
    if !(-MAX_HEADING..=MAX_HEADING).contains(&pose.theta) {
        return Err(DataError::invalid(
            file,
            format!("{at}.theta"),
            format!(
                "{} is no heading: a heading is in radians, between -4π and 4π",
                number(pose.theta)
            ),
        ));
    }
    Ok(())
}

/// A footprint at `at` is at most as big as the arena.
fn footprint(h: &Home, file: &str, at: &str, size: &Point2) -> Result<(), DataError> {
    let Some(b) = h.bounds() else {
        return Ok(());
    };
    for (axis, v) in [("x", size.x), ("y", size.y)] {
        if !(0.0..=b.span()).contains(&v) {
            return Err(DataError::invalid(
                file,
                format!("{at}.{axis}"),
                format!(
                    "{} is no footprint here: a size is in metres, from 0 to the arena's {} m across",
                    number(v),
                    number(b.span())
                ),
            ));
        }
    }
    Ok(())
}

/// A number as an error shows it: as written for the ones of a map, with an exponent
/// for the huge and the tiny (1.797e308 rather than 309 digits).
fn number(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}
