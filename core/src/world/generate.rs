//! A world made from an arena and a seed, for an arena with no world file: the same
//! arena and seed make the same world on every machine, and the method is part of the
//! format (`docs/home.md`, "A world from a seed"), so a test may rely on it.
//!
//! The random numbers are SplitMix64's from the seed, drawn in this order:
//! 1. for each kind in the arena's order, for each of its instances: the placement (the
//!    kind's usual one, from its category or the nearest above it that has one, drawing
//!    nothing; else one of all placements, drawn) and then one of its planes, drawn;
//! 2. for each thing in that order: its sideways offset on its placement, drawn; along
//!    the placement the things of one plane stand in a row, evenly spaced, in order;
//! 3. for each person known by name, then for each guest (two, when the arena allows
//!    guests): the beacon they stand at (of the beacons, else of all locations), the
//!    gesture, the posture, the colour and the garment, and for a guest first a name.

use super::{Clothing, Needs, ObjectTruth, PersonTruth, World};
use crate::data::DataError;
use crate::home::{Home, Location, Point2, Pose2};
use nalgebra::{Isometry2, Point2 as P2, Vector2};

/// What a generated person may do with their arms, how they may hold themselves, and
/// what they may wear: the words of service-robot tasks, not of one arena.
pub(super) const GESTURES: &[&str] = &[
    "waving",
    "raising the left arm",
    "raising the right arm",
    "pointing to the left",
    "pointing to the right",
];
pub(super) const POSTURES: &[&str] = &["standing", "sitting", "lying"];
pub(super) const COLOURS: &[&str] = &["blue", "yellow", "black", "white", "red", "orange", "gray"];
pub(super) const GARMENTS: &[&str] = &["t shirt", "shirt", "blouse", "sweater", "coat", "jacket"];

/// Names guests may give, when the arena knows nobody by that name.
pub(super) const GUEST_NAMES: &[&str] = &[
    "Alex", "Charlie", "Dana", "Jordan", "Morgan", "Riley", "Sam", "Taylor",
];

/// How many guests a generated world has, when the arena allows any.
pub const GUESTS: usize = 2;

/// How far from a beacon's front edge a person stands (metres), and how far apart two
/// people at one beacon stand.
const PERSON_STANDOFF: f64 = 0.8;
const PERSON_SPACING: f64 = 0.7;

/// SplitMix64: a few lines, no dependency, the same numbers everywhere.
pub(super) struct Draw(pub u64);

impl Draw {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// One of `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    /// A number in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn pick<'a>(&mut self, words: &[&'a str]) -> &'a str {
        words[self.below(words.len())]
    }
}

impl World {
    /// A world of `home` made for a command from `seed`: the world [`World::generate`]
    /// makes (its things, drawn the same way), with things moved or added where the
    /// needs want them, only the people they ask for and the bystanders, the operator
    /// at the robot's start, and the robot at the start they name. The same arena,
    /// seed and needs make the same world; needs that name what the arena has not are
    /// an error that says which need.
    pub fn generate_for(home: &Home, seed: u64, needs: &Needs) -> Result<World, DataError> {
        let mut draw = Draw(seed);
        let mut placed = placed(home, &mut draw);
        super::fit::things(home, &mut draw, &mut placed, &needs.things)?;
        let objects = lay_out(home, &placed, &mut draw);
        let robot = super::fit::start(home, needs)?;
        let start = robot.clone().unwrap_or_else(|| home.robot.clone());
        let people = super::fit::people(home, &mut draw, needs, &start)?;
        Ok(World {
            objects,
            people,
            robot,
        })
    }

    /// A world of `home` made from `seed` by the method of this module's page.
    pub fn generate(home: &Home, seed: u64) -> World {
        let mut draw = Draw(seed);
        let objects = things(home, &mut draw);
        let people = people(home, &mut draw);
        World {
            objects,
            people,
            robot: None,
        }
    }
}

/// A thing before it is laid out: its id, kind, placement (an index into the
/// placements) and plane.
#[derive(Debug, Clone)]
pub(super) struct Placed {
    pub id: String,
    pub kind: String,
    pub at: usize,
    pub plane: usize,
}

/// Steps 1 and 2: every instance of every kind on a placement.
fn things(home: &Home, draw: &mut Draw) -> Vec<ObjectTruth> {
    let placed = placed(home, draw);
    lay_out(home, &placed, draw)
}

/// Step 1: the placement and plane of every instance of every kind.
pub(super) fn placed(home: &Home, draw: &mut Draw) -> Vec<Placed> {
    let placements: Vec<&Location> = home.placements().collect();
    if placements.is_empty() {
        return Vec::new();
    }
    let mut placed = Vec::new();
    for k in &home.kinds {
        for j in 0..k.instances.len() {
            let usual = home
                .default_placement(&k.id)
                .and_then(|p| placements.iter().position(|q| q.id == p.id));
            let at = usual.unwrap_or_else(|| draw.below(placements.len()));
            let plane = draw.below(placements[at].planes.len());
            placed.push(Placed {
                id: format!("{}_{}", k.id, j + 1),
                kind: k.id.clone(),
                at,
                plane,
            });
        }
    }
    placed
}

/// Step 2: the things of one plane in a row along it, evenly spaced, in order, each at
/// a sideways offset drawn.
pub(super) fn lay_out(home: &Home, placed: &[Placed], draw: &mut Draw) -> Vec<ObjectTruth> {
    let placements: Vec<&Location> = home.placements().collect();
    let mut out = Vec::with_capacity(placed.len());
    for (i, p) in placed.iter().enumerate() {
        let row: Vec<usize> = (0..placed.len())
            .filter(|&o| placed[o].at == p.at && placed[o].plane == p.plane)
            .collect();
        let place = row.iter().position(|&o| o == i).unwrap_or(0);
        let f = placements[p.at];
        // Within the middle 80% of its length and 30% of its depth.
        let along = (place as f64 + 0.5) / row.len() as f64 - 0.5;
        out.push(ObjectTruth {
            id: p.id.clone(),
            kind: p.kind.clone(),
            on: f.id.clone(),
            offset: Point2 {
                x: 0.8 * f.size.x.abs() * along,
                y: 0.3 * f.size.y.abs() * (draw.unit() - 0.5),
            },
            plane: Some(p.plane),
        });
    }
    out
}

/// Step 3: the people known by name, then the guests.
fn people(home: &Home, draw: &mut Draw) -> Vec<PersonTruth> {
    let beacons: Vec<&Location> = home.locations.iter().filter(|l| l.beacon).collect();
    let spots: Vec<&Location> = if beacons.is_empty() {
        home.locations.iter().collect()
    } else {
        beacons
    };
    let mut there = vec![0usize; spots.len()];
    let mut out = Vec::new();
    let mut stand = |draw: &mut Draw, id: String, name: Option<String>| {
        let pose = if spots.is_empty() {
            room_middle(home)
        } else {
            let s = draw.below(spots.len());
            there[s] += 1;
            before(spots[s], there[s] - 1)
        };
        PersonTruth {
            id,
            name,
            pose,
            gesture: Some(draw.pick(GESTURES).to_string()),
            posture: Some(draw.pick(POSTURES).to_string()),
            clothes: vec![Clothing {
                colour: draw.pick(COLOURS).to_string(),
                garment: draw.pick(GARMENTS).to_string(),
            }],
            then: None,
        }
    };
    for p in &home.people {
        out.push(stand(draw, p.id.clone(), None));
    }
    if home.guests {
        let known = |n: &&str| {
            home.people
                .iter()
                .any(|p| p.names.iter().any(|m| m.eq_ignore_ascii_case(n)))
        };
        let names: Vec<&str> = GUEST_NAMES.iter().copied().filter(|n| !known(n)).collect();
        let mut n = 0;
        for _ in 0..GUESTS {
            let name = if names.is_empty() {
                "Guest".to_string()
            } else {
                names[draw.below(names.len())].to_string()
            };
            let id = loop {
                n += 1;
                let id = format!("guest{n}");
                if !home.is_place(&id)
                    && home.kind_of(&id).is_none()
                    && home.category(&id).is_none()
                {
                    break id;
                }
            };
            out.push(stand(draw, id, Some(name)));
        }
    }
    out
}

/// The pose of the `k`th person at a location: in front of its front edge, facing
/// away from it, the first in the middle and the others alternately to either side.
pub(super) fn before(l: &Location, k: usize) -> Pose2 {
    before_at(l, k, PERSON_STANDOFF, PERSON_SPACING)
}

/// The pose of the `k`th person at `standoff` from a location's front edge, `spacing`
/// apart.
pub(super) fn before_at(l: &Location, k: usize, standoff: f64, spacing: f64) -> Pose2 {
    let step = k.div_ceil(2) as f64 * spacing;
    let lateral = if k % 2 == 1 { step } else { -step };
    let local = P2::new(lateral, -(l.size.y.abs() / 2.0 + standoff));
    let frame = Isometry2::new(Vector2::new(l.pose.x, l.pose.y), l.pose.theta);
    let p = frame * local;
    Pose2 {
        x: p.x,
        y: p.y,
        theta: l.pose.theta - std::f64::consts::FRAC_PI_2,
    }
}

/// The middle of the first room, for an arena without locations.
pub(super) fn room_middle(home: &Home) -> Pose2 {
    home.rooms.first().map_or(
        Pose2 {
            x: 0.0,
            y: 0.0,
            theta: 0.0,
        },
        |r| Pose2 {
            x: (r.min.x + r.max.x) / 2.0,
            y: (r.min.y + r.max.y) / 2.0,
            theta: 0.0,
        },
    )
}
