//! What a look at people and an answer to a name say, as facts of the laws' fluents by
//! their roles: who the camera sees where, how they look, who answered to a name. As
//! for things, seeing a person is evidence that they are there; not seeing someone is
//! evidence that they are not only when the robot stands and looks for people
//! (`lookforpeople`).

use crate::people::People;
use crate::roles::{FluentRole, Roles};
use nalgebra::Point3;
use steward_core::home::Home;
use steward_core::robot::{Met, Percept, SeenPerson};
use steward_core::world::{GESTURES, POSTURES};
use steward_reasoner::asp::Term;
use steward_reasoner::state::State;

use steward_core::home::AT_MARGIN;

/// The least confidence of the camera in a person for them to count as seen.
const MIN_CONFIDENCE: f64 = 0.5;

/// The least confidence of the camera in a person for what it saw of them to be sure:
/// a look less sure of someone is made again (once a site, an order).
const SURE: f64 = 0.8;

/// Whether a deliberate look was unsure of someone it saw: what it read of their
/// gesture or posture may be wrong, so a count or a description from it may be too.
pub fn unsure(p: &Percept) -> bool {
    p.people
        .iter()
        .any(|s| (MIN_CONFIDENCE..SURE).contains(&s.confidence))
}

/// Whether a deliberate look saw nobody at all: in a home where people are, a person
/// may have been missed (turned away, hidden), so the look is worth making again.
pub fn saw_nobody(p: &Percept) -> bool {
    !p.people.iter().any(|s| s.confidence >= MIN_CONFIDENCE)
}

/// The site a map point is at (`Home::site_at`, within the executive's margin).
pub fn site_at(home: &Home, at: &Point3<f64>) -> Option<String> {
    home.site_at(at.x, at.y, AT_MARGIN).map(str::to_string)
}

/// A person of the arena the robot believes at `site` and has no track of (the operator
/// who gave the command where the robot stood), when the one track seen there that is
/// nobody's yet is theirs: it is bound to them, not made a new guest.
fn known_there(
    person: &SeenPerson,
    site: &str,
    seen: &[(&SeenPerson, String)],
    state: &State,
    home: &Home,
    roles: &Roles,
    people: &mut People,
) -> Option<String> {
    if people.of_track(&person.track).is_some() {
        return None;
    }
    let strangers_there = seen
        .iter()
        .filter(|(s, w)| w == site && people.of_track(&s.track).is_none())
        .count();
    let believed: Vec<String> = state
        .values()
        .filter(|(c, v)| roles.plays(c, FluentRole::BelievedPersonAt) && v.name() == Some("true"))
        .filter_map(|(c, _)| match c.args() {
            [who, s] if s.to_string() == site => Some(who.to_string()),
            _ => None,
        })
        .filter(|who| home.person(who).is_some() && people.track(who).is_none())
        .collect();
    match (strangers_there, believed.as_slice()) {
        (1, [who]) => {
            people.bind(&person.track, who);
            Some(who.clone())
        }
        _ => None,
    }
}

/// The looks of a person seen, as the laws' terms: their gesture, posture and garments.
pub fn looks(p: &SeenPerson) -> Vec<Term> {
    let mut out = Vec::new();
    out.extend(p.gesture.iter().map(Term::sym));
    out.extend(p.posture.iter().map(Term::sym));
    out.extend(
        p.clothes
            .iter()
            .map(|(c, g)| Term::app("dress", vec![Term::sym(c.clone()), Term::sym(g.clone())])),
    );
    out
}

/// What a deliberate look at the people of `site` shows: each person seen, where and
/// how they look; and, of the people the state believes there (or supposed there), that
/// those not seen are not. What a person wears the camera sees whole: of `looks` (every
/// look the laws know), the garments not seen on someone seen are not worn. Lines for
/// people to read go to `seen`.
#[allow(clippy::too_many_arguments)]
pub fn looked(
    p: &Percept,
    site: &str,
    state: &State,
    home: &Home,
    roles: &Roles,
    people: &mut People,
    all_looks: &[Term],
    seen: &mut Vec<String>,
) -> State {
    let mut facts = State::new();
    let mut here: Vec<String> = Vec::new();
    let sightings = sightings(p, site, home);
    for (person, where_) in &sightings {
        let where_ = where_.clone();
        let symbol = known_there(person, &where_, &sightings, state, home, roles, people)
            .unwrap_or_else(|| people.sighting(&person.track));
        set_truth(
            &mut facts,
            roles,
            FluentRole::BelievedPersonAt,
            &[&symbol, &where_],
            true,
        );
        set_truth(&mut facts, roles, FluentRole::Observed, &[&symbol], true);
        if let Some(c) = roles.term(FluentRole::PersonAt, &[&symbol]) {
            facts.set(c, Term::sym(where_.clone()));
        }
        believe_looks(&mut facts, person, &symbol, state, roles, all_looks);
        seen.push(format!("{symbol} at {where_}"));
        here.push(symbol);
    }
    not_seen_here(&mut facts, site, &here, state, home, roles, seen);
    unseen_not_here(&mut facts, site, home, roles, people);
    facts
}

/// Sets the fluent of `role` of `args` to `v` in `facts`, when the laws have one.
fn set_truth(facts: &mut State, roles: &Roles, role: FluentRole, args: &[&str], v: bool) {
    if let Some(c) = roles.term(role, args) {
        facts.set(c, Term::sym(if v { "true" } else { "false" }));
    }
}

/// The people a look sees surely enough, at a position that is one, each with the site
/// they are at (the site looked at, when their position is at none).
fn sightings<'p>(p: &'p Percept, site: &str, home: &Home) -> Vec<(&'p SeenPerson, String)> {
    p.people
        .iter()
        .filter(|s| s.confidence >= MIN_CONFIDENCE)
        .filter(|s| s.position.coords.iter().all(|c| c.is_finite()))
        .map(|s| {
            let at = p.camera * s.position;
            (s, site_at(home, &at).unwrap_or_else(|| site.to_string()))
        })
        .collect()
}

/// How the person seen as `symbol` looks, as beliefs: the gesture, posture and garments
/// seen, and of the rest, what no longer holds.
fn believe_looks(
    facts: &mut State,
    person: &SeenPerson,
    symbol: &str,
    state: &State,
    roles: &Roles,
    all_looks: &[Term],
) {
    let Some(name) = roles.fluent(FluentRole::BelievedLooks) else {
        return;
    };
    let believe = |facts: &mut State, l: Term, v: bool| {
        facts.set(
            Term::app(name.to_string(), vec![Term::sym(symbol), l]),
            Term::sym(if v { "true" } else { "false" }),
        );
    };
    // A gesture or posture seen now is the only one of its kind: what an
    // earlier look read otherwise is no longer believed.
    let seen_kinds = [
        (GESTURES, person.gesture.as_deref()),
        (POSTURES, person.posture.as_deref()),
    ];
    let before: Vec<String> = state
        .values()
        .filter(|(c, v)| c.name() == Some(name) && v.name() == Some("true"))
        .filter_map(|(c, _)| match c.args() {
            [p, l] if p.to_string() == symbol => Some(l.to_string()),
            _ => None,
        })
        .collect();
    for (words, seen) in seen_kinds {
        let Some(seen) = seen else { continue };
        for w in before
            .iter()
            .filter(|w| words.contains(&w.as_str()) && *w != seen)
        {
            believe(facts, Term::sym(w.clone()), false);
        }
    }
    let worn = looks(person);
    for l in &worn {
        believe(facts, l.clone(), true);
    }
    // Garments: every look that is neither a gesture nor a posture. Without
    // this, a plan could suppose a person seen in a blue shirt wears the orange
    // t-shirt asked for as well, and a second look "show" it.
    let garments = all_looks.iter().filter(|l| {
        !l.name()
            .is_some_and(|n| GESTURES.contains(&n) || POSTURES.contains(&n))
            && !worn.contains(l)
    });
    for l in garments {
        believe(facts, l.clone(), false);
        if let Some(looks) = roles.fluent(FluentRole::Looks) {
            facts.set(
                Term::app(looks.to_string(), vec![Term::sym(symbol), l.clone()]),
                Term::sym("false"),
            );
        }
    }
}

/// The people believed or supposed at `site` (or a location in it), and not seen
/// among those `here`: not there.
fn not_seen_here(
    facts: &mut State,
    site: &str,
    here: &[String],
    state: &State,
    home: &Home,
    roles: &Roles,
    seen: &mut Vec<String>,
) {
    let in_site = |s: &str| s == site || home.location(s).is_some_and(|l| l.room == site);
    let believed_here: Vec<(String, String)> = state
        .values()
        .filter(|(c, v)| roles.plays(c, FluentRole::BelievedPersonAt) && v.name() == Some("true"))
        .filter_map(|(c, _)| match c.args() {
            [who, s] => Some((who.to_string(), s.to_string())),
            _ => None,
        })
        .filter(|(who, s)| in_site(s) && !here.contains(who))
        .collect();
    for (who, s) in believed_here {
        set_truth(
            facts,
            roles,
            FluentRole::BelievedPersonAt,
            &[&who, &s],
            false,
        );
        if let Some(c) = roles.term(FluentRole::PersonAt, &[&who]) {
            facts.exclude(c, Term::sym(s.clone()));
        }
        seen.push(format!("{who} is not at {s}"));
    }
}

/// The guests not seen yet (a plan supposes one of them here, as the person it looks
/// for): not here, and nothing of them seen, whatever the plan supposed the look
/// would show of them; the people seen have symbols of their own.
fn unseen_not_here(facts: &mut State, site: &str, home: &Home, roles: &Roles, people: &People) {
    for g in people.unseen().cloned().collect::<Vec<_>>() {
        set_truth(facts, roles, FluentRole::Observed, &[&g], false);
        let sites = std::iter::once(site.to_string()).chain(
            home.locations
                .iter()
                .filter(|l| l.room == site)
                .map(|l| l.id.clone()),
        );
        for s in sites {
            set_truth(facts, roles, FluentRole::BelievedPersonAt, &[&g, &s], false);
            if let Some(c) = roles.term(FluentRole::PersonAt, &[&g]) {
                facts.exclude(c, Term::sym(s));
            }
        }
    }
}

/// Where within `site` the camera sees the person of `track`: the location of the site
/// (or the site itself) that their position is at; the site when they are not seen, or
/// seen somewhere else.
fn spot_of_track(percept: Option<&Percept>, track: &str, site: &str, home: &Home) -> String {
    let seen = percept
        .into_iter()
        .flat_map(|p| p.people.iter().map(move |s| (p, s)))
        .find(|(_, s)| s.track == track && s.position.coords.iter().all(|c| c.is_finite()));
    let within = |s: &str| s == site || home.location(s).is_some_and(|l| l.room == site);
    seen.and_then(|(p, s)| site_at(home, &(p.camera * s.position)))
        .filter(|s| within(s))
        .unwrap_or_else(|| site.to_string())
}

/// What a person answering to a name says: the track is `person` (a person of the arena
/// the robot asked for, or the name a guest gave), at the site the robot asked at (the
/// spot of that site where the camera then sees them, when it does: asked for in a room,
/// they stand at one of its locations); what the robot saw of the track before is now
/// known of the person.
#[allow(clippy::too_many_arguments)]
pub fn met(
    m: &Met,
    asked_for: &str,
    site: Option<&str>,
    percept: Option<&Percept>,
    state: &State,
    home: &Home,
    roles: &Roles,
    people: &mut People,
) -> State {
    let mut facts = State::new();
    let truth = |v: bool| Term::sym(if v { "true" } else { "false" });
    // Whom the answer names: the person asked for when it is them (or a guest asked
    // their name), else another person of the arena.
    let who = if home.person(asked_for).is_some() {
        asked_for.to_string()
    } else {
        people.named(asked_for, &m.person);
        asked_for.to_string()
    };
    let before = people.bind(&m.track, &who);
    if let Some(c) = roles.term(FluentRole::Identified, &[&who]) {
        facts.set(c, truth(true));
    }
    // (Asked in front of a person, their name says nothing new of where they are.)
    let spot = site
        .filter(|s| home.room(s).is_some() || home.location(s).is_some())
        .map(|s| spot_of_track(percept, &m.track, s, home));
    if let Some(s) = spot.as_deref()
        && let Some(c) = roles.term(FluentRole::BelievedPersonAt, &[&who, s])
    {
        facts.set(c, truth(true));
        if let Some(pa) = roles.term(FluentRole::PersonAt, &[&who]) {
            facts.set(pa, Term::sym(s));
        }
    }
    // What was seen of the track under another symbol holds of this person.
    if let Some(old) = before
        && let Some(looks) = roles.fluent(FluentRole::BelievedLooks)
    {
        for (c, v) in state.values() {
            if c.name() == Some(looks)
                && let [p, l] = c.args()
                && p.to_string() == old
            {
                facts.set(
                    Term::app(looks.to_string(), vec![Term::sym(who.clone()), l.clone()]),
                    v.clone(),
                );
            }
        }
        if let Some(c) = roles.term(FluentRole::Observed, &[&who]) {
            facts.set(c, truth(true));
        }
    }
    facts.set(roles.robot_at(), Term::sym(who));
    facts
}

#[cfg(test)]
mod tests {
    use super::site_at;
    use nalgebra::Point3;
    use steward_core::home::Home;

    /// In the Eindhoven arena the coffee table and the TV table face each other, a
    /// metre and a bit apart: a person standing before either is within both's margin,
    /// and is at the one they stand nearer to.
    #[test]
    fn a_person_between_two_tables_is_at_the_nearer() {
        let file = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/arenas/eindhoven2024.json"
        );
        let home = Home::load(std::path::Path::new(file)).expect("the arena");
        let (coffee, tv) = (
            home.location("coffeetable1").expect("a coffee table"),
            home.location("tvtable1").expect("a TV table"),
        );
        // Half a metre before each front edge, on the line between the two.
        let coffee_front = coffee.pose.y - coffee.size.y / 2.0 - 0.5;
        let tv_front = tv.pose.y + tv.size.y / 2.0 + 0.5;
        assert!(
            (coffee_front - tv_front).abs() < 0.3,
            "the arena's tables face each other: {coffee_front} {tv_front}"
        );
        let at = |y: f64| site_at(&home, &Point3::new(coffee.pose.x, y, 1.0));
        assert_eq!(at(coffee_front).as_deref(), Some("coffeetable1"));
        assert_eq!(at(tv_front).as_deref(), Some("tvtable1"));
        // Far from every location, a point is in its room.
        let room = home.room("livingroom1").expect("the living room");
        assert_eq!(at(coffee.pose.y).as_deref(), Some("coffeetable1"));
        assert_eq!(
            site_at(
                &home,
                &Point3::new(room.min.x + 0.05, room.min.y + 0.05, 1.0)
            )
            .as_deref(),
            Some("livingroom1")
        );
    }
}
