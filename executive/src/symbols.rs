//! The symbols the robot made for what it perceives: things (`pepsi1`, `water2`) and
//! planes (`diningtable1_plane1`), each with where it was last seen, so that a percept
//! of the same thing or plane again is matched to its symbol and no duplicate is made.

use nalgebra::{Isometry2, Point2, Point3, Vector2};
use std::collections::BTreeMap;
use steward_core::home::{Home, Location, counted, plane_symbol};
use steward_reasoner::domain::Extra;

/// A thing the reasoner has a symbol for.
#[derive(Debug, Clone, PartialEq)]
pub struct Thing {
    pub symbol: String,
    pub kind: String,
    /// Where it was last seen, in the map frame; `None` for a thing not seen yet (the
    /// hypothetical first of its kind, which the first sighting binds).
    pub position: Option<Point3<f64>>,
    /// How far off that position may be (metres): what the sighting it came from was
    /// sure of. A less sure sighting matches the thing but does not move it.
    pub spread: f64,
    /// How often it was recognised as its kind, and as each other kind, where it stands:
    /// a recogniser that misnames now and then must not make a thing of every kind.
    pub votes: u32,
    /// For each other kind it was named as: how often, and how often as itself
    /// before the first of those.
    pub misnamed: BTreeMap<String, (u32, u32)>,
}

/// A thing of one kind glimpsed where a thing of another kind stands is that thing,
/// misnamed, until it has been glimpsed so this many times there, and, since it was
/// first, at least half as often as that thing as itself.
pub const MISNAME_VOTES: u32 = 3;

/// How close (metres, in the plane) a sighting of another kind must be to a known thing
/// to be taken for that thing misnamed.
pub const MISNAME_RADIUS: f64 = 0.08;

/// How a sighting was made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Look {
    /// On purpose, as the result of the action that looks for a thing standing still
    /// (`checkdistance`): the robot believes it.
    Deliberate,
    /// In passing: the stream of percepts while an action runs, and what the robot sees
    /// as another action ends. It must agree with what was seen at that spot before, or
    /// say otherwise again and again.
    Passing,
    /// In passing and unsure (while driving, or of low confidence): it may be matched
    /// to a thing known, never make or bind one.
    Glimpse,
}

/// A plane the reasoner has a symbol for.
#[derive(Debug, Clone, PartialEq)]
pub struct Plane {
    pub symbol: String,
    pub furniture: String,
    pub height: f64,
    /// Seen by the robot (rather than known from the map only).
    pub seen: bool,
}

/// Every thing and plane symbol, and the tolerances that decide when a percept is one
/// already known.
#[derive(Debug, Clone)]
pub struct Symbols {
    pub things: Vec<Thing>,
    pub planes: Vec<Plane>,
    /// Two sightings of a kind this close (metres, in the plane) are one thing.
    pub thing_tolerance: f64,
    /// Two planes of one furniture this close in height (metres) are one plane.
    pub plane_tolerance: f64,

    /// How many symbols were made beyond the home's: the domain must be remade.
    pub made: usize,
}

impl Symbols {
    /// The hypothetical things of each kind of the home (its instances), and the planes
    /// of its map.
    pub fn from_home(home: &Home) -> Symbols {
        Symbols {
            things: home
                .instances()
                .map(|(symbol, k)| Thing {
                    symbol: symbol.to_string(),
                    kind: k.id.clone(),
                    position: None,
                    spread: f64::INFINITY,
                    votes: 0,
                    misnamed: BTreeMap::new(),
                })
                .collect(),
            planes: home
                .planes()
                .map(|(symbol, f, height)| Plane {
                    symbol,
                    furniture: f.id.clone(),
                    height,
                    seen: false,
                })
                .collect(),
            thing_tolerance: 0.15,
            plane_tolerance: 0.05,
            made: 0,
        }
    }

    pub fn thing(&self, symbol: &str) -> Option<&Thing> {
        self.things.iter().find(|t| t.symbol == symbol)
    }

    pub fn thing_mut(&mut self, symbol: &str) -> Option<&mut Thing> {
        self.things.iter_mut().find(|t| t.symbol == symbol)
    }

    /// The things of a kind, in the order their symbols were made.
    pub fn of_kind<'a>(&'a self, kind: &'a str) -> impl Iterator<Item = &'a Thing> + 'a {
        self.things.iter().filter(move |t| t.kind == kind)
    }

    /// The symbol for a thing of `kind` seen at `at`, give or take `spread` metres: the
    /// nearest known thing of that kind within the tolerance and both spreads, else the
    /// first of that kind not seen yet, else a new symbol. `held` lists symbols the robot
    /// carries, which a sighting elsewhere cannot be. `None` for a passing sighting where
    /// a thing of another kind stands: the recogniser misnamed it (unless it keeps saying
    /// so, see [`MISNAME_VOTES`]).
    pub fn sighting(
        &mut self,
        kind: &str,
        at: Point3<f64>,
        spread: f64,
        held: &[String],
        look: Look,
    ) -> Option<String> {
        let tolerance = self.thing_tolerance;
        let off = |p: &Point3<f64>| (Vector2::new(p.x - at.x, p.y - at.y)).norm();
        let near = |t: &Thing| {
            !held.contains(&t.symbol)
                && t.position.as_ref().is_some_and(|p| {
                    off(p) <= tolerance + spread + t.spread && (p.z - at.z).abs() <= 0.3
                })
        };
        let distance = |t: &Thing| t.position.as_ref().map_or(f64::INFINITY, off);
        if let Some(t) = self
            .things
            .iter_mut()
            .filter(|t| t.kind == kind && near(t))
            .min_by(|a, b| distance(a).total_cmp(&distance(b)))
        {
            if spread <= t.spread {
                t.position = Some(at);
                t.spread = spread;
            }
            t.votes = t.votes.saturating_add(1);
            return Some(t.symbol.clone());
        }
        // The same spot, for a thing of another kind: closer than two drinks stand side
        // by side (16 cm on the experiment's side table), give or take a few centimetres
        // of what is known of the thing.
        let same_spot = |t: &Thing| {
            !held.contains(&t.symbol)
                && t.position.as_ref().is_some_and(|p| {
                    off(p) <= MISNAME_RADIUS + t.spread.min(0.05) && (p.z - at.z).abs() <= 0.3
                })
        };
        // A thing of another kind there: the recogniser misnamed it, unless it names
        // this kind there about as often as that thing's own (a neighbour, seen in the
        // same pictures, is; a misnaming, now and then, is not).
        if let Some(t) = self
            .things
            .iter_mut()
            .filter(|t| look != Look::Deliberate && t.kind != kind && same_spot(t))
            .min_by(|a, b| distance(a).total_cmp(&distance(b)))
        {
            let own = t.votes;
            let (votes, since) = t.misnamed.entry(kind.to_string()).or_insert((0, own));
            *votes = votes.saturating_add(1);
            // Counted over the same pictures: since this kind was first named there.
            if *votes < MISNAME_VOTES || votes.saturating_mul(2) < own.saturating_sub(*since) {
                return None;
            }
        }
        if look == Look::Glimpse {
            return None;
        }
        Some(self.first_seen(kind, at, spread, held))
    }

    /// A thing of `kind` seen for the first time at `at`: the first of that kind not
    /// seen yet (and not carried), else a new symbol.
    fn first_seen(&mut self, kind: &str, at: Point3<f64>, spread: f64, held: &[String]) -> String {
        if let Some(t) = self
            .things
            .iter_mut()
            .find(|t| t.kind == kind && t.position.is_none() && !held.contains(&t.symbol))
        {
            t.position = Some(at);
            t.spread = spread;
            t.votes = 1;
            return t.symbol.clone();
        }
        let symbol = self.next_symbol(kind);
        self.things.push(Thing {
            symbol: symbol.clone(),
            kind: kind.to_string(),
            position: Some(at),
            spread,
            votes: 1,
            misnamed: BTreeMap::new(),
        });
        self.made += 1;
        symbol
    }

    /// A new thing of `kind` not seen yet: a hypothetical one, for a goal whose kind has
    /// no thing left to plan with.
    pub fn fresh(&mut self, kind: &str) -> String {
        let symbol = self.next_symbol(kind);
        self.things.push(Thing {
            symbol: symbol.clone(),
            kind: kind.to_string(),
            position: None,
            spread: f64::INFINITY,
            votes: 0,
            misnamed: BTreeMap::new(),
        });
        self.made += 1;
        symbol
    }

    /// The symbol a new thing of `kind` gets: `pepsi3` after two pepsis, past any
    /// symbol taken already (an arena may name its instances as it likes).
    fn next_symbol(&self, kind: &str) -> String {
        let mut n = self.of_kind(kind).count() + 1;
        while self.thing(&counted(kind, n)).is_some() {
            n += 1;
        }
        counted(kind, n)
    }

    /// The symbol of a plane of `furniture` at `height`: a known one within tolerance,
    /// else a new one.
    pub fn plane(&mut self, furniture: &str, height: f64) -> String {
        if let Some(p) = self
            .planes
            .iter_mut()
            .filter(|p| p.furniture == furniture)
            .min_by(|a, b| {
                (a.height - height)
                    .abs()
                    .total_cmp(&(b.height - height).abs())
            })
            .filter(|p| (p.height - height).abs() <= self.plane_tolerance)
        {
            p.seen = true;
            return p.symbol.clone();
        }
        let n = self
            .planes
            .iter()
            .filter(|p| p.furniture == furniture)
            .count();
        let symbol = plane_symbol(furniture, n);
        self.planes.push(Plane {
            symbol: symbol.clone(),
            furniture: furniture.to_string(),
            height,
            seen: true,
        });
        self.made += 1;
        symbol
    }

    pub fn plane_of(&self, symbol: &str) -> Option<&Plane> {
        self.planes.iter().find(|p| p.symbol == symbol)
    }

    /// The symbols made beyond the home's own, for the domain to declare.
    pub fn beyond(&self, home: &Home) -> Extra {
        let base = Symbols::from_home(home);
        Extra {
            things: self
                .things
                .iter()
                .filter(|t| base.thing(&t.symbol).is_none())
                .map(|t| (t.symbol.clone(), t.kind.clone()))
                .collect(),
            planes: self
                .planes
                .iter()
                .filter(|p| base.plane_of(&p.symbol).is_none())
                .map(|p| (p.symbol.clone(), p.furniture.clone()))
                .collect(),
            ..Extra::default()
        }
    }
}

/// The furniture whose top a map point lies on: inside its footprint (with a margin)
/// and near one of its planes' heights.
pub fn furniture_at<'h>(home: &'h Home, at: &Point3<f64>, margin: f64) -> Option<&'h Location> {
    home.placements().find(|f| {
        let pose = Isometry2::new(Vector2::new(f.pose.x, f.pose.y), f.pose.theta);
        let local = pose.inverse() * Point2::new(at.x, at.y);
        local.x.abs() <= f.size.x / 2.0 + margin
            && local.y.abs() <= f.size.y / 2.0 + margin
            && f.planes.iter().any(|h| (at.z - h).abs() <= 0.25)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_sighting_nearby_is_the_same_thing_and_one_elsewhere_is_another() {
        let mut s = Symbols::from_home(&Home::paper());
        let a = s.sighting(
            "water",
            Point3::new(8.2, 3.35, 0.6),
            0.02,
            &[],
            Look::Deliberate,
        );
        assert_eq!(a.as_deref(), Some("water1"));
        assert_eq!(
            s.sighting(
                "water",
                Point3::new(8.25, 3.4, 0.6),
                0.02,
                &[],
                Look::Deliberate
            )
            .as_deref(),
            Some("water1")
        );
        assert_eq!(
            s.sighting(
                "water",
                Point3::new(6.0, 2.0, 0.8),
                0.02,
                &[],
                Look::Deliberate
            )
            .as_deref(),
            Some("water2")
        );
        assert_eq!(s.made, 1);
    }

    /// Guards against a thing seen from afar while driving becoming a second thing,
    /// and against such a sighting moving a thing seen well before (the apple juice of
    /// the paper's dining table became four symbols in one order).
    #[test]
    fn an_unsure_sighting_far_off_is_the_thing_seen_well_and_does_not_move_it() {
        let mut s = Symbols::from_home(&Home::paper());
        let well = Point3::new(6.5, 2.5, 0.8);
        assert_eq!(
            s.sighting("applejuice", well, 0.02, &[], Look::Deliberate)
                .as_deref(),
            Some("applejuice1")
        );
        let blurred = Point3::new(6.8, 2.3, 0.8);
        assert_eq!(
            s.sighting("applejuice", blurred, 0.6, &[], Look::Deliberate)
                .as_deref(),
            Some("applejuice1")
        );
        assert_eq!(s.thing("applejuice1").and_then(|t| t.position), Some(well));
        assert_eq!(s.made, 0);
        // Seen well, 0.4 m away, it is another one.
        let other = Point3::new(6.1, 2.5, 0.8);
        assert_eq!(
            s.sighting("applejuice", other, 0.02, &[], Look::Deliberate)
                .as_deref(),
            Some("applejuice2")
        );
    }

    /// Guards against a recogniser that misnames one time in twenty making, over a
    /// stream of percepts, a thing of every kind where one pepsi stands, and against
    /// the guard swallowing a neighbour 16 cm away (the experiment's side table).
    #[test]
    fn a_thing_now_and_then_misnamed_stays_one_thing() {
        let mut s = Symbols::from_home(&Home::paper());
        let at = Point3::new(6.5, 2.5, 0.8);
        for i in 0..200 {
            let kind = if i % 20 == 19 { "coke" } else { "pepsi" };
            let got = s.sighting(kind, at, 0.02, &[], Look::Passing);
            assert_eq!(got.as_deref(), (kind == "pepsi").then_some("pepsi1"));
        }
        assert_eq!(s.made, 0);
        assert_eq!(s.thing("coke1").and_then(|t| t.position), None);
        // Seen again and again as a coke, as often as a pepsi, it is a coke standing
        // there too.
        let mut s = Symbols::from_home(&Home::paper());
        assert_eq!(
            s.sighting("pepsi", at, 0.02, &[], Look::Deliberate)
                .as_deref(),
            Some("pepsi1")
        );
        let cokes: Vec<_> = (0..3)
            .map(|_| s.sighting("coke", at, 0.02, &[], Look::Passing))
            .collect();
        assert_eq!(cokes, vec![None, None, Some("coke1".to_string())]);
        // A water standing 16 cm from a pepsi seen long before, then seen in the same
        // pictures, is a water.
        let mut s = Symbols::from_home(&Home::paper());
        for _ in 0..50 {
            s.sighting("pepsi", at, 0.02, &[], Look::Passing);
        }
        let beside = Point3::new(at.x + 0.158, at.y, at.z);
        let mut waters = Vec::new();
        for _ in 0..20 {
            let pepsi = s.sighting("pepsi", at, 0.02, &[], Look::Passing);
            assert_eq!(pepsi.as_deref(), Some("pepsi1"));
            waters.push(s.sighting("water", beside, 0.02, &[], Look::Passing));
        }
        assert_eq!(waters[2].as_deref(), Some("water1"), "{waters:?}");
        assert_eq!(waters[19].as_deref(), Some("water1"), "{waters:?}");
        assert_eq!(s.made, 0);
        // A deliberate look is believed at once.
        let mut s = Symbols::from_home(&Home::paper());
        let pepsi = s.sighting("pepsi", at, 0.02, &[], Look::Passing);
        assert_eq!(pepsi.as_deref(), Some("pepsi1"));
        let coke = s.sighting("coke", at, 0.02, &[], Look::Deliberate);
        assert_eq!(coke.as_deref(), Some("coke1"));
    }

    /// Guards against phantom things from what the camera glimpses while driving: such a
    /// glimpse names a known thing, or nothing.
    #[test]
    fn an_unsure_glimpse_matches_a_known_thing_and_makes_none() {
        let mut s = Symbols::from_home(&Home::paper());
        let at = Point3::new(6.5, 2.5, 0.8);
        assert_eq!(s.sighting("pepsi", at, 0.3, &[], Look::Glimpse), None);
        assert_eq!(s.thing("pepsi1").and_then(|t| t.position), None);
        assert_eq!(
            s.sighting("pepsi", at, 0.02, &[], Look::Passing).as_deref(),
            Some("pepsi1")
        );
        let near = Point3::new(6.6, 2.5, 0.8);
        assert_eq!(
            s.sighting("pepsi", near, 0.3, &[], Look::Glimpse)
                .as_deref(),
            Some("pepsi1")
        );
        let far = Point3::new(4.0, 6.0, 0.8);
        assert_eq!(s.sighting("pepsi", far, 0.3, &[], Look::Glimpse), None);
        assert_eq!(s.made, 0);
    }

    #[test]
    fn planes_match_by_furniture_and_height() {
        let mut s = Symbols::from_home(&Home::paper());
        assert_eq!(s.plane("cabinet1", 1.12), "cabinet1_plane2");
        assert_eq!(s.plane("cabinet1", 0.44), "cabinet1_plane1");
        assert_eq!(s.plane("cabinet1", 0.8), "cabinet1_plane3");
    }

    /// Every instance an arena declares is a thing to plan with; a new thing gets a
    /// symbol none of them has, whatever the arena named them.
    #[test]
    fn a_new_thing_gets_a_symbol_no_instance_has() {
        let mut home = Home::paper();
        home.kinds[0].instances = vec!["pepsi2".into()];
        let mut s = Symbols::from_home(&home);
        assert_eq!(s.of_kind("pepsi").count(), 1);
        // The second pepsi would be pepsi2, which the arena gave its first.
        assert_eq!(s.fresh("pepsi"), "pepsi3");
        assert_eq!(s.fresh("pepsi"), "pepsi4");
        assert_eq!(s.beyond(&home).things.len(), 2);
    }

    #[test]
    fn a_point_on_the_dining_table_is_on_the_dining_table() {
        let home = Home::paper();
        assert_eq!(
            furniture_at(&home, &Point3::new(6.9, 2.3, 0.8), 0.1).map(|f| f.id.as_str()),
            Some("diningtable1")
        );
        assert_eq!(furniture_at(&home, &Point3::new(4.0, 6.0, 0.8), 0.1), None);
    }
}
