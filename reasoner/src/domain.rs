//! The serve-drink domain with a home: the laws of `domains/serve_drink.bc` and the
//! home's symbols declared in BC beside them, checked as one description.
//!
//! The home's declarations are written as BC text (shown by `steward compile --home`),
//! so that they are checked exactly like the laws and their errors read the same way.

use crate::bc::{self, BcError, Description};
use crate::home::{Category, Home};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The laws of the serve-drink domain, built into the binary.
pub const SERVE_DRINK: &str = include_str!("../domains/serve_drink.bc");

/// The name the built-in laws carry in error messages.
pub const SERVE_DRINK_NAME: &str = "reasoner/domains/serve_drink.bc";

/// The General Purpose Service Robot's laws, which extend the serve-drink domain's:
/// people, talk, following and guiding, counting and comparing.
pub const GPSR: &str = include_str!("../domains/gpsr.bc");

/// The name the built-in GPSR laws carry in error messages.
pub const GPSR_NAME: &str = "reasoner/domains/gpsr.bc";

/// The sort of the arena's kinds and categories as objects (and `object` for any), as
/// commands name them ("how many drinks"): declared with every home.
pub const CLASS: &str = "class";

/// The sort of the locations that are not placements: places to go, not to take
/// things from or put them on. Declared with the home, under `spot` (beside
/// `furniture`), when it has any.
pub const WAYPOINT: &str = "waypoint";

/// The home's symbols as BC: its categories (each under its parent, or `thing`) and
/// kinds as subsorts, its rooms, placements (the domain's furniture), people, planes,
/// its other locations (waypoints) and every instance of each kind as objects, and the
/// rigid facts of which room each furniture stands in and which furniture each plane
/// belongs to.
pub fn home_bc(home: &Home) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "% The home \"{}\".", home.name.replace('\n', " "));
    let mut sorts: Vec<String> = parents_first(home)
        .into_iter()
        .map(|c| format!("{} >> {}", c.parent.as_deref().unwrap_or("thing"), c.id))
        .collect();
    sorts.extend(
        home.kinds
            .iter()
            .map(|k| format!("{} >> {}", k.category, k.id)),
    );
    if home.waypoints().next().is_some() {
        sorts.push(format!("spot >> {WAYPOINT}"));
    }
    if !sorts.is_empty() {
        let _ = writeln!(out, ":- sorts\n  {}.", sorts.join(";\n  "));
    }
    let mut objects = Vec::new();
    let group = |ids: Vec<String>, sort: &str| {
        (!ids.is_empty()).then(|| format!("{} :: {sort}", ids.join(", ")))
    };
    objects.extend(group(
        home.rooms.iter().map(|r| r.id.clone()).collect(),
        "room",
    ));
    objects.extend(group(
        home.placements().map(|f| f.id.clone()).collect(),
        "furniture",
    ));
    objects.extend(group(
        home.people.iter().map(|p| p.id.clone()).collect(),
        "person",
    ));
    objects.extend(group(home.planes().map(|(p, _, _)| p).collect(), "plane"));
    objects.extend(group(
        home.waypoints().map(|w| w.id.clone()).collect(),
        WAYPOINT,
    ));
    for k in &home.kinds {
        objects.extend(group(k.instances.clone(), &k.id));
    }
    if !objects.is_empty() {
        let _ = writeln!(out, ":- objects\n  {}.", objects.join(";\n  "));
    }
    let mut classes = vec!["object".to_string()];
    classes.extend(home.categories.iter().map(|c| c.id.clone()));
    classes.extend(home.kinds.iter().map(|k| k.id.clone()));
    let _ = writeln!(
        out,
        ":- sorts {CLASS}.\n:- objects\n  {} :: {CLASS}.",
        classes.join(", ")
    );
    for f in home.placements().chain(home.waypoints()) {
        let _ = writeln!(out, "roomof({}) = {}.", f.id, f.room);
    }
    for (p, f, _) in home.planes() {
        let _ = writeln!(out, "planeof({p}) = {}.", f.id);
    }
    out
}

/// The categories with each one's parent before it, otherwise in the home's order, so
/// that a sort is declared before its subsorts.
fn parents_first(home: &Home) -> Vec<&Category> {
    let mut out: Vec<&Category> = Vec::with_capacity(home.categories.len());
    let mut left: Vec<&Category> = home.categories.iter().collect();
    while !left.is_empty() {
        let ready = |c: &&Category| {
            c.parent
                .as_deref()
                .is_none_or(|p| out.iter().any(|o| o.id == p))
        };
        let (now, later): (Vec<&Category>, Vec<&Category>) = left.into_iter().partition(ready);
        if now.is_empty() {
            // A circle, which a checked home has not: declare the rest as they come,
            // and let the BC checker say what is wrong.
            out.extend(later);
            break;
        }
        out.extend(now);
        left = later;
    }
    out
}

/// Symbols made beyond the home's, declared after it: things (symbol, kind) and planes
/// (symbol, furniture) the robot perceived.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Extra {
    pub things: Vec<(String, String)>,
    pub planes: Vec<(String, String)>,
    /// People the robot has not met yet (of the laws' sort `guest`), and people it
    /// perceived.
    pub guests: Vec<String>,
    pub people: Vec<String>,
}

impl Extra {
    fn bc(&self) -> String {
        let mut out = String::new();
        if self.things.is_empty()
            && self.planes.is_empty()
            && self.guests.is_empty()
            && self.people.is_empty()
        {
            return out;
        }
        let mut objects: Vec<String> = self
            .things
            .iter()
            .map(|(s, k)| format!("{s} :: {k}"))
            .collect();
        objects.extend(self.planes.iter().map(|(s, _)| format!("{s} :: plane")));
        objects.extend(
            self.guests
                .iter()
                .map(|s| format!("{s} :: {}", crate::focus::GUEST)),
        );
        objects.extend(self.people.iter().map(|s| format!("{s} :: person")));
        let _ = writeln!(
            out,
            "% Symbols the robot made for what it perceived.\n:- objects\n  {}.",
            objects.join(";\n  ")
        );
        for (s, f) in &self.planes {
            let _ = writeln!(out, "planeof({s}) = {f}.");
        }
        out
    }
}

/// Which laws to reason with.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Laws {
    /// The paper's serve-drink domain, built in.
    #[default]
    ServeDrink,
    /// The serve-drink domain with the GPSR laws beside it, built in.
    Gpsr,
    /// The laws of a file (which may include others, found beside it).
    File(PathBuf),
}

impl Laws {
    /// `serve-drink` and `gpsr` name the built-in laws; anything else is a file.
    pub fn from_arg(s: &str) -> Laws {
        match s {
            "serve-drink" => Laws::ServeDrink,
            "gpsr" => Laws::Gpsr,
            path => Laws::File(PathBuf::from(path)),
        }
    }

    /// The laws as a name for messages: the file's path, or the built-in file's.
    pub fn name(&self) -> String {
        match self {
            Laws::ServeDrink => SERVE_DRINK_NAME.to_string(),
            Laws::Gpsr => GPSR_NAME.to_string(),
            Laws::File(p) => p.display().to_string(),
        }
    }

    /// The file of laws of one's own, if these are.
    pub fn file(&self) -> Option<&Path> {
        match self {
            Laws::File(p) => Some(p),
            _ => None,
        }
    }
}

/// The serve-drink laws with a home. `laws` replaces the built-in laws when given
/// (a path to read, for `--domain`).
pub fn serve_drink(home: &Home, laws: Option<&Path>) -> Result<Description, BcError> {
    serve_drink_with(home, laws, &Extra::default())
}

/// The serve-drink laws (or a file's) with a home and the symbols made since.
pub fn serve_drink_with(
    home: &Home,
    laws: Option<&Path>,
    extra: &Extra,
) -> Result<Description, BcError> {
    let laws = laws.map_or(Laws::ServeDrink, |p| Laws::File(p.to_path_buf()));
    described(home, &laws, extra)
}

/// Laws with a home and the symbols made since, checked as one description.
pub fn described(home: &Home, laws: &Laws, extra: &Extra) -> Result<Description, BcError> {
    let home_text = home_bc(home) + &extra.bc();
    let home = ("<home declarations>", home_text.as_str());
    match laws {
        Laws::ServeDrink => bc::parse_sources(&[(SERVE_DRINK_NAME, SERVE_DRINK), home]),
        Laws::Gpsr => {
            bc::parse_sources(&[(SERVE_DRINK_NAME, SERVE_DRINK), (GPSR_NAME, GPSR), home])
        }
        // Read as a file, so that what it includes is found beside it.
        Laws::File(path) => bc::load_with(path, &[home]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_serve_drink_domain_checks_with_the_paper_home() {
        let d = serve_drink(&Home::paper(), None).unwrap_or_else(|e| panic!("{e}"));
        for name in [
            "roboloc",
            "ordertaken",
            "gripperempty",
            "lifted",
            "lifterheight",
            "objloc",
            "at",
            "distance",
            "believeobjloc",
            "believeplat",
            "believedistance",
            "needsearch",
            "obtained",
        ] {
            assert!(
                d.constants.iter().any(|c| c.name == name),
                "{name} is missing"
            );
        }
        for action in [
            "askorder",
            "moveto",
            "fetch",
            "adjustgotopose",
            "adjustpose",
            "setlifterheight",
            "liftup",
            "stepback",
            "putinbasket",
            "handover",
            "askobjloc",
            "detplane",
            "checkdistance",
        ] {
            let c = d
                .constants
                .iter()
                .find(|c| c.name == action)
                .unwrap_or_else(|| panic!("{action} is missing"));
            assert_eq!(c.kind, bc::ConstKind::Action);
        }
        let pepsi = d.sort("pepsi").unwrap();
        assert_eq!(d.objects(pepsi), vec![crate::asp::Term::sym("pepsi1")]);
    }

    /// The paper's home declares what it declared before arenas had places to go,
    /// categories in a tree and instances: the plans of the paper do not change.
    #[test]
    fn the_paper_homes_declarations_are_those_of_before() {
        let text = home_bc(&Home::paper());
        assert!(!text.contains(WAYPOINT), "{text}");
        assert!(
            text.contains(":- sorts\n  thing >> drink;\n  drink >> pepsi;"),
            "{text}"
        );
        assert!(
            text.contains("pepsi1 :: pepsi;\n  coke1 :: coke;"),
            "{text}"
        );
    }

    /// A version 2 arena: its places to go are waypoints, places the robot moves to;
    /// its categories nest; each instance of a kind is an object of the kind.
    #[test]
    fn an_arena_of_version_2_makes_a_domain_that_checks() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../scenarios/arenas/boathouse.json");
        let home = Home::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let d = serve_drink(&home, None).unwrap_or_else(|e| panic!("{e}\n{}", home_bc(&home)));
        let sym = crate::asp::Term::sym;
        let waypoint = d.sort(WAYPOINT).expect("the waypoint sort");
        assert!(d.is_subsort(waypoint, d.sort("place").unwrap()));
        assert!(d.has_object(waypoint, &sym("frontgate1")));
        assert!(!d.has_object(d.sort("furniture").unwrap(), &sym("frontgate1")));
        let (citrus, produce) = (d.sort("citrus").unwrap(), d.sort("produce").unwrap());
        assert!(d.is_subsort(citrus, produce));
        assert_eq!(
            d.objects(d.sort("lime").unwrap()),
            vec![sym("lime1"), sym("lime2"), sym("lime3")]
        );
        assert!(d.has_object(produce, &sym("lime2")));
        assert_eq!(
            d.objects(d.sort("mug").unwrap()),
            vec![sym("mug_tall"), sym("mug_short")]
        );
    }
}
