//! Fitting a generated world to a command's needs (`needs.rs`): things moved to (or
//! added at) the placement a need names, the people a need asks for at its site with
//! its looks, bystanders who match nothing asked there, the operator at the robot's
//! start. Every choice is drawn from the same SplitMix64 numbers as the rest of the
//! world, after the things are placed, so a seed and needs make one world.

mod people;

pub(super) use people::people;

use super::generate::{Draw, Placed, before_at};
use super::needs::{NEEDS, kinds_of};
use super::{Needs, ThingNeed};
use crate::data::DataError;
use crate::home::{Home, Location, RobotStart};

/// How far from a location's edge a person made for a need stands: well within the
/// margin the executive counts as "at" it.
const STANDOFF: f64 = 0.5;

/// How far apart people made for needs stand at one location.
const SPACING: f64 = 0.45;

/// How far ahead of the robot's start the operator stands, facing it.
const OPERATOR_AHEAD: f64 = 1.0;

/// Moves things (or adds them) so that every need of things holds; the needs met by
/// earlier needs' things are not undone by later ones.
pub(super) fn things(
    home: &Home,
    draw: &mut Draw,
    placed: &mut Vec<Placed>,
    needs: &[ThingNeed],
) -> Result<(), DataError> {
    let placements: Vec<&Location> = home.placements().collect();
    let mut fixed = vec![false; placed.len()];
    for (i, need) in needs.iter().enumerate() {
        let kinds = kinds_of(home, &need.class);
        if kinds.is_empty() {
            return Err(DataError::invalid(
                NEEDS,
                format!("things[{i}].class"),
                format!("'{}' is no kind or category of {}", need.class, home.name),
            ));
        }
        let spots = spots(home, &placements, need, i)?;
        let spot = spots[draw.below(spots.len())];
        let mine = |p: &Placed| p.at == spot && kinds.contains(&p.kind.as_str());
        while placed.iter().filter(|p| mine(p)).count() < need.count {
            let free = (0..placed.len()).find(|&j| {
                !fixed[j] && placed[j].at != spot && kinds.contains(&placed[j].kind.as_str())
            });
            let plane = draw.below(placements[spot].planes.len().max(1));
            match free {
                Some(j) => {
                    placed[j].at = spot;
                    placed[j].plane = plane;
                }
                None => {
                    let kind = kinds[draw.below(kinds.len())].to_string();
                    let n = placed.iter().filter(|p| p.kind == kind).count() + 1;
                    placed.push(Placed {
                        id: fresh_id(placed, &kind, n),
                        kind,
                        at: spot,
                        plane,
                    });
                    fixed.push(false);
                }
            }
        }
        for j in 0..placed.len() {
            fixed[j] |= mine(&placed[j]);
        }
    }
    Ok(())
}

/// An id `kind_n` not used yet.
fn fresh_id(placed: &[Placed], kind: &str, mut n: usize) -> String {
    loop {
        let id = format!("{kind}_{n}");
        if placed.iter().all(|p| p.id != id) {
            return id;
        }
        n += 1;
    }
}

/// The placements a need of things may be met at (indices into `placements`).
fn spots(
    home: &Home,
    placements: &[&Location],
    need: &ThingNeed,
    i: usize,
) -> Result<Vec<usize>, DataError> {
    let index = |id: &str| placements.iter().position(|p| p.id == id);
    let found: Vec<usize> = match need.at.as_deref() {
        Some(at) if home.furniture(at).is_some() => index(at).into_iter().collect(),
        Some(at) if home.room(at).is_some() => (0..placements.len())
            .filter(|&p| placements[p].room == at)
            .collect(),
        Some(at) => {
            return Err(DataError::invalid(
                NEEDS,
                format!("things[{i}].at"),
                format!("'{at}' is no placement or room of {}", home.name),
            ));
        }
        None => usual(home, &need.class)
            .and_then(index)
            .map_or_else(|| (0..placements.len()).collect(), |p| vec![p]),
    };
    if found.is_empty() {
        return Err(DataError::invalid(
            NEEDS,
            format!("things[{i}].at"),
            "there is no placement there",
        ));
    }
    Ok(found)
}

/// Where things of a class are usually kept: a kind's, or a category's (or the nearest
/// one above it that has one).
fn usual<'a>(home: &'a Home, class: &str) -> Option<&'a str> {
    if home.kind(class).is_some() {
        return home.default_placement(class).map(|l| l.id.as_str());
    }
    home.lineage(class)
        .into_iter()
        .find_map(|c| c.placement.as_deref())
}

/// Where the robot starts: in front of the location the needs name, facing away from
/// it; `None` for the arena's own start.
pub(super) fn start(home: &Home, needs: &Needs) -> Result<Option<RobotStart>, DataError> {
    let Some(at) = needs.start.as_deref() else {
        return Ok(None);
    };
    if at == home.robot.start {
        return Ok(Some(home.robot.clone()));
    }
    let l = home.location(at).ok_or_else(|| {
        DataError::invalid(
            NEEDS,
            "start",
            format!("'{at}' is no location of {}", home.name),
        )
    })?;
    Ok(Some(RobotStart {
        start: at.to_string(),
        pose: before_at(l, 0, STANDOFF, SPACING),
    }))
}
