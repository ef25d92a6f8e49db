//! What an action's result and a percept say about the world, as facts of the
//! serve-drink domain: the controllers' symbol grounding of the paper's section 5, and
//! the continuous observation of its section 4.
//!
//! Seeing a thing is evidence that it is there, moving or not. Not seeing a thing is
//! evidence that it is not there only when the robot stands and looks for it
//! (`checkdistance`); while it drives, or merely glances, it is no evidence at all.

use super::ground::{GroundConfig, Sighting, planes, sightings};
use super::symbols::{Look, Symbols};
use crate::asp::Term;
use crate::home::Home;
use crate::robot::{ActionCall, ActionReport, Outcome, Percept};
use crate::state::State;

fn t(s: &str) -> Term {
    Term::sym(s)
}

fn f(name: &str, args: &[&str]) -> Term {
    Term::app(name, args.iter().map(|a| t(a)).collect())
}

const TRUE: &str = "true";
const FALSE: &str = "false";
const DISTANCES: [&str; 3] = ["prefetch", "distadjust", "distgoto"];

/// Facts observed, and a line for people on what was seen.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Observed {
    pub facts: State,
    pub seen: Vec<String>,
    /// What a person said, as facts for people to read.
    pub told: Vec<String>,
    /// Whether the action failed, in fact if not in its report (a grasp that closed on
    /// nothing), with the reason.
    pub failed: Option<String>,
}

/// The things the robot carries, by what `state` says.
pub fn held(state: &State) -> Vec<String> {
    state
        .values()
        .filter(|(c, v)| {
            c.name() == Some("objloc") && matches!(v.name(), Some("gripper" | "basket"))
        })
        .filter_map(|(c, _)| c.args().first().map(ToString::to_string))
        .collect()
}

/// The things `state` says are in the basket.
pub fn in_basket(state: &State) -> Vec<String> {
    state
        .values()
        .filter(|(c, v)| c.name() == Some("objloc") && v.name() == Some("basket"))
        .filter_map(|(c, _)| c.args().first().map(ToString::to_string))
        .collect()
}

/// Records a sighting; says so only when it is news to `state`.
fn saw(o: &mut Observed, s: &Sighting, names: &super::speech::Names, state: &State) {
    if let Some(fu) = &s.furniture {
        let known = state.is_true(&f("believeobjloc", &[&s.symbol, fu]));
        o.facts.set(f("believeobjloc", &[&s.symbol, fu]), t(TRUE));
        o.facts.set(f("objloc", &[&s.symbol]), t(fu));
        if !known {
            o.seen.push(format!("{} {}", s.symbol, names.at(fu)));
        }
    }
}

/// The facts of an action's result. `at` is where the robot stood before the action.
pub fn result(
    call: &ActionCall,
    report: &ActionReport,
    state: &State,
    at: Option<&str>,
    home: &Home,
    symbols: &mut Symbols,
    cfg: &GroundConfig,
) -> Observed {
    let names = super::speech::Names { home };
    let mut o = Observed::default();
    if let Outcome::Failed { reason } = &report.outcome {
        o.failed = Some(reason.clone());
    }
    if let Some(place) = &report.place
        && home.is_place(place)
    {
        o.facts.set(t("roboloc"), t(place));
    }
    let held = held(state);
    let Some(p) = &report.percept else { return o };
    // Only a look for a thing, standing still, is believed at once; what the robot sees
    // on arriving somewhere is a glance like any percept.
    let look = if call.name == "checkdistance" {
        Look::Deliberate
    } else {
        Look::Passing
    };
    let seen = sightings(p, home, symbols, &held, cfg, look);
    for s in &seen {
        saw(&mut o, s, &names, state);
    }
    if let Some(hand) = &p.hand {
        // What the hand says outweighs what the action claims.
        let holding = hand.closed && hand.pressure > 0.05;
        let in_gripper: Vec<&String> = held
            .iter()
            .filter(|h| state.get(&f("objloc", &[h])) == Some(&t("gripper")))
            .collect();
        if call.name == "fetch" && report.outcome == Outcome::Succeeded && !holding {
            o.failed = Some("the gripper closed on nothing".into());
        }
        if !holding && call.name != "fetch" {
            for h in in_gripper {
                o.facts.set(f("believeobjloc", &[h, "gripper"]), t(FALSE));
                o.facts.exclude(f("objloc", &[h]), t("gripper"));
                o.facts.set(t("gripperempty"), t(TRUE));
            }
        }
    }
    let arg = |i: usize| call.args.get(i).map(String::as_str).unwrap_or_default();
    match call.name.as_str() {
        "fetch" if o.failed.is_some() => {
            // Out of reach, or closed on nothing: what the camera shows now is the
            // distance to plan the next grasp with.
            let thing = arg(0);
            if let Some(s) = seen.iter().find(|s| s.symbol == thing) {
                for d in DISTANCES {
                    o.facts.set(
                        f("believedistance", &[thing, d]),
                        t(if d == s.distance { TRUE } else { FALSE }),
                    );
                }
                o.facts.set(f("distance", &[thing]), t(s.distance));
            }
        }
        "checkdistance" | "adjustpose" | "adjustgotopose" => {
            let thing = arg(0);
            let kind = symbols
                .thing(thing)
                .map(|x| x.kind.clone())
                .unwrap_or_default();
            match seen.iter().find(|s| s.symbol == thing) {
                Some(s) => {
                    o.seen
                        .push(format!("{} is at distance {}", s.symbol, s.distance));
                    for d in DISTANCES {
                        o.facts.set(
                            f("believedistance", &[thing, d]),
                            t(if d == s.distance { TRUE } else { FALSE }),
                        );
                    }
                    o.facts.set(f("distance", &[thing]), t(s.distance));
                }
                None if report.outcome == Outcome::Succeeded || call.name == "checkdistance" => {
                    // Standing and looking for it, and it is not there.
                    if let Some(fu) = at.filter(|a| home.furniture(a).is_some()) {
                        o.facts.set(f("believeobjloc", &[thing, fu]), t(FALSE));
                        o.facts.set(f("searched", &[thing, fu]), t(TRUE));
                        o.facts.exclude(f("objloc", &[thing]), t(fu));
                        o.seen
                            .push(format!("no {} {}", names.kind(&kind), names.at(fu)));
                    }
                    for d in DISTANCES {
                        o.facts.set(f("believedistance", &[thing, d]), t(FALSE));
                    }
                    if o.failed.is_none() {
                        o.failed = Some(format!("I do not see the {} here", names.kind(&kind)));
                    }
                }
                None => {}
            }
        }
        "detplane" => {
            let plane = arg(0);
            let found = planes(p, home, symbols, cfg);
            for (sym, _) in &found {
                o.facts.set(f("believeplat", &[sym]), t(TRUE));
                o.facts.set(f("at", &[sym]), t(TRUE));
            }
            if !found.iter().any(|(s, _)| s == plane) && symbols.plane_of(plane).is_some() {
                o.facts.set(f("believeplat", &[plane]), t(FALSE));
                o.facts.set(f("at", &[plane]), t(FALSE));
                o.failed
                    .get_or_insert_with(|| "I do not see that plane".into());
            }
        }
        "putinbasket" => {
            // The basket counts one more than before the action if the thing went in; if
            // it counts fewer than the robot believes, something fell out before.
            let mut before = in_basket(state);
            before.retain(|h| h != arg(0));
            if let Some(n) = p.basket {
                if report.outcome == Outcome::Succeeded && n == 0 && o.failed.is_none() {
                    o.failed = Some("the basket is still empty".into());
                }
                let kept = (n as usize).saturating_sub(1);
                lost_from_basket(&mut o, &before, kept, &names);
            }
        }
        "handover" => {
            if let Some(n) = p.basket {
                let before = in_basket(state);
                let given = arg(0);
                let rest: Vec<String> = before.into_iter().filter(|h| h != given).collect();
                lost_from_basket(&mut o, &rest, n as usize, &names);
                if report.outcome != Outcome::Succeeded && !rest.iter().any(|h| h == given) {
                    lost_from_basket(&mut o, &[given.to_string()], 0, &names);
                }
            }
        }
        _ => {
            if let Some(n) = p.basket {
                lost_from_basket(&mut o, &in_basket(state), n as usize, &names);
            }
        }
    }
    o
}

/// The facts of a percept that arrives while an action runs: things seen (evidence they
/// are there, never that others are not), a grasp lost, a thing gone from the basket.
pub fn percept(
    p: &Percept,
    running: Option<&ActionCall>,
    state: &State,
    home: &Home,
    symbols: &mut Symbols,
    cfg: &GroundConfig,
) -> Observed {
    let names = super::speech::Names { home };
    let mut o = Observed::default();
    let held = held(state);
    for s in sightings(p, home, symbols, &held, cfg, Look::Passing) {
        // Only news: what the state already says is not worth an update.
        let known = s
            .furniture
            .as_ref()
            .is_some_and(|fu| state.is_true(&f("believeobjloc", &[&s.symbol, fu])));
        if !known {
            saw(&mut o, &s, &names, state);
        }
    }
    let busy_with_hand = running.is_some_and(|a| {
        matches!(
            a.name.as_str(),
            "fetch" | "putinbasket" | "handover" | "putdown"
        )
    });
    if let Some(hand) = &p.hand
        && !busy_with_hand
        && !(hand.closed && hand.pressure > 0.05)
    {
        for h in held
            .iter()
            .filter(|h| state.get(&f("objloc", &[h])) == Some(&t("gripper")))
        {
            o.facts.set(f("believeobjloc", &[h, "gripper"]), t(FALSE));
            o.facts.exclude(f("objloc", &[h]), t("gripper"));
            o.facts.set(t("gripperempty"), t(TRUE));
            o.seen.push(format!(
                "the {} ({h}) dropped from my gripper",
                names.kind(h)
            ));
        }
    }
    if let Some(n) = p.basket
        && !busy_with_hand
    {
        lost_from_basket(&mut o, &in_basket(state), n as usize, &names);
    }
    o
}

/// The basket counts `n` of the things the state says are in it: the others (the last
/// put in) fell out, and where they are now nobody knows.
fn lost_from_basket(o: &mut Observed, basket: &[String], n: usize, names: &super::speech::Names) {
    for h in basket.iter().skip(n) {
        o.facts.set(f("believeobjloc", &[h, "basket"]), t(FALSE));
        o.facts.exclude(f("objloc", &[h]), t("basket"));
        o.seen.push(format!(
            "the {} ({h}) slipped out of my basket",
            names.kind(h)
        ));
    }
}

/// Where a percept says the robot stands: the place it names, else the room its base is
/// in. Distances measured from elsewhere no longer hold when that is news.
pub fn whereabouts(p: &Percept, state: &State, home: &Home) -> Observed {
    let names = super::speech::Names { home };
    let mut o = Observed::default();
    let named = p.place.clone().filter(|pl| home.is_place(pl));
    let (x, y) = (p.base.translation.x, p.base.translation.y);
    let place = named.or_else(|| {
        home.rooms
            .iter()
            .find(|r| (r.min.x..=r.max.x).contains(&x) && (r.min.y..=r.max.y).contains(&y))
            .map(|r| r.id.clone())
    });
    let Some(place) = place else { return o };
    if state.get(&t("roboloc")) == Some(&t(&place)) {
        return o;
    }
    o.facts.set(t("roboloc"), t(&place));
    o.seen.push(format!("I am at {}", names.place(&place)));
    for (c, v) in state.values() {
        if c.name() == Some("believedistance") && v.name() == Some(TRUE) {
            o.facts.set(c.clone(), t(FALSE));
        }
    }
    o
}
