//! What one command requires of the arena before it is given, as RoboCup referees set
//! the arena up: things of a kind or category on a placement, in a room or where they
//! are usually kept; people with a name or a look at a site, among others who match
//! nothing asked; the operator at the robot's start. [`World::generate_for`] makes a
//! world that has them, from a seed.
//!
//! Looks are compared in the laws' words (`waving`, `raisingleft`, `sitting`,
//! `dress(blue, tshirt)`): [`look_term`] turns the words a world file uses ("raising
//! the left arm", "t shirt") into them.
//!
//! [`World::generate_for`]: super::World::generate_for

use super::PersonTruth;
use crate::data::DataError;
use crate::home::Home;

/// The symbol of the operator, the person who gives the command and stands at the
/// robot's start: the parser's speaker for "me".
pub const OPERATOR: &str = "operator";

/// What a command requires of the arena.
#[derive(Debug, Clone, PartialEq)]
pub struct Needs {
    pub things: Vec<ThingNeed>,
    pub people: Vec<PersonNeed>,
    /// A location the robot starts in front of (the instruction point); `None` for the
    /// arena's start.
    pub start: Option<String>,
    /// Whether the operator waits at the robot's start (a delivery "to me" needs them).
    pub operator: bool,
    /// How many people who match no need stand at each site a person is needed at.
    pub bystanders: usize,
}

impl Default for Needs {
    fn default() -> Needs {
        Needs {
            things: Vec::new(),
            people: Vec::new(),
            start: None,
            operator: true,
            bystanders: 1,
        }
    }
}

/// At least `count` things of `class` (a kind, a category, or `object`) at `at`: a
/// placement, or a room (one of its placements); `None` puts them where the class is
/// usually kept.
#[derive(Debug, Clone, PartialEq)]
pub struct ThingNeed {
    pub class: String,
    pub at: Option<String>,
    pub count: usize,
}

/// `count` people at `at` (a room or a location), each with `name` (a person of the
/// arena, or the name a guest gives) when given, and every look of `looks`; and, when
/// `then` says, a site they go to once the robot has met them and left.
#[derive(Debug, Clone, PartialEq)]
pub struct PersonNeed {
    pub name: Option<String>,
    pub looks: Vec<Look>,
    pub at: String,
    pub count: usize,
    pub then: Option<String>,
}

/// How a person can be seen to look, in the laws' words.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub enum Look {
    /// `waving`, `raisingleft`, `raisingright`, `pointingleft`, `pointingright`.
    Gesture(String),
    /// `sitting`, `standing`, `lying`.
    Posture(String),
    /// A colour and a garment: `blue` and `tshirt`.
    Dress { colour: String, garment: String },
}

impl ThingNeed {
    pub fn new(class: &str, at: Option<&str>) -> ThingNeed {
        ThingNeed {
            class: class.to_string(),
            at: at.map(str::to_string),
            count: 1,
        }
    }

    pub fn times(mut self, count: usize) -> ThingNeed {
        self.count = count;
        self
    }
}

impl PersonNeed {
    /// A person of the arena (or a guest who gives this name) at a site.
    pub fn named(name: &str, at: &str) -> PersonNeed {
        PersonNeed {
            name: Some(name.to_string()),
            ..PersonNeed::anyone(at)
        }
    }

    /// Someone who looks so at a site.
    pub fn looking(look: Look, at: &str) -> PersonNeed {
        PersonNeed {
            looks: vec![look],
            ..PersonNeed::anyone(at)
        }
    }

    /// Anyone at a site.
    pub fn anyone(at: &str) -> PersonNeed {
        PersonNeed {
            name: None,
            looks: Vec::new(),
            at: at.to_string(),
            count: 1,
            then: None,
        }
    }

    /// Once met and left, they go to `site`.
    pub fn then(mut self, site: &str) -> PersonNeed {
        self.then = Some(site.to_string());
        self
    }

    pub fn with(mut self, look: Look) -> PersonNeed {
        self.looks.push(look);
        self
    }

    pub fn times(mut self, count: usize) -> PersonNeed {
        self.count = count;
        self
    }
}

impl Look {
    /// A look from one of the laws' terms: `waving`, `sitting`, `dress(blue,tshirt)`.
    pub fn parse(term: &str) -> Option<Look> {
        let t: String = term.chars().filter(|c| !c.is_whitespace()).collect();
        if let Some(inner) = t.strip_prefix("dress(").and_then(|r| r.strip_suffix(')')) {
            let (colour, garment) = inner.split_once(',')?;
            return Some(Look::Dress {
                colour: look_term(colour),
                garment: look_term(garment),
            });
        }
        let t = look_term(term);
        if POSTURES.contains(&t.as_str()) {
            Some(Look::Posture(t))
        } else if GESTURES.contains(&t.as_str()) {
            Some(Look::Gesture(t))
        } else {
            None
        }
    }

    /// Whether a person of the world looks so.
    pub fn of(&self, p: &PersonTruth) -> bool {
        let same = |w: &Option<String>, t: &str| w.as_deref().is_some_and(|w| look_term(w) == t);
        match self {
            Look::Gesture(g) => same(&p.gesture, &look_term(g)),
            Look::Posture(s) => same(&p.posture, &look_term(s)),
            Look::Dress { colour, garment } => p.clothes.iter().any(|c| {
                look_term(&c.colour) == look_term(colour)
                    && look_term(&c.garment) == look_term(garment)
            }),
        }
    }
}

impl std::fmt::Display for Look {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Look::Gesture(w) | Look::Posture(w) => f.write_str(w),
            Look::Dress { colour, garment } => write!(f, "dress({colour},{garment})"),
        }
    }
}

/// The laws' gestures and postures.
pub const GESTURES: &[&str] = &[
    "waving",
    "raisingleft",
    "raisingright",
    "pointingleft",
    "pointingright",
];
pub const POSTURES: &[&str] = &["sitting", "standing", "lying"];

/// A look's words as a symbol of the laws: "raising the left arm" is `raisingleft`,
/// "pointing to the right" `pointingright`, "t shirt" `tshirt`, "Blue" `blue`.
pub fn look_term(words: &str) -> String {
    const FILLER: &[&str] = &["the", "to", "their", "his", "her", "arm", "a"];
    words
        .split(|c: char| !c.is_alphanumeric())
        .map(str::to_lowercase)
        .filter(|w| !w.is_empty() && !FILLER.contains(&w.as_str()))
        .collect()
}

/// The kinds of a class: the kind itself, the kinds of a category and those below it,
/// or every kind for `object`.
pub fn kinds_of<'a>(home: &'a Home, class: &str) -> Vec<&'a str> {
    home.kinds
        .iter()
        .filter(|k| {
            class == "object"
                || k.id == class
                || home.lineage(&k.category).iter().any(|c| c.id == class)
        })
        .map(|k| k.id.as_str())
        .collect()
}

/// Whether a site of the home (a room, or a location) is one a need may name.
pub(super) fn check_site(home: &Home, at: &str, field: &str) -> Result<(), DataError> {
    if home.room(at).is_some() || home.location(at).is_some() {
        Ok(())
    } else {
        Err(DataError::invalid(
            NEEDS,
            field,
            format!("'{at}' is no room or location of {}", home.name),
        ))
    }
}

/// How a need's errors name their source.
pub(super) const NEEDS: &str = "<needs>";
