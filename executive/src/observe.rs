//! What an action's result and a percept say about the world, as facts of the laws'
//! fluents by the roles they play: the controllers' symbol grounding of the paper's
//! section 5, and the continuous observation of its section 4.
//!
//! Seeing a thing is evidence that it is there, moving or not. Not seeing a thing is
//! evidence that it is not there only when the robot stands and looks for it
//! (`checkdistance`); while it drives, or merely glances, it is no evidence at all.

use super::ground::{GroundConfig, Reach, Sighting, planes, sightings};
use super::roles::{ActionRole, FluentRole, ObjectRole, Roles};
use super::symbols::{Look, Symbols};
use steward_core::home::Home;
use steward_core::robot::{ActionCall, ActionReport, Outcome, Percept};
use steward_reasoner::asp::Term;
use steward_reasoner::state::State;

fn t(s: &str) -> Term {
    Term::sym(s)
}

const TRUE: &str = "true";
const FALSE: &str = "false";

/// What an observation can say, in the laws' names.
struct Facts<'a> {
    roles: &'a Roles,
    facts: &'a mut State,
}

impl Facts<'_> {
    /// Sets a fluent of a role, if the laws have one.
    fn set(&mut self, role: FluentRole, args: &[&str], value: Term) {
        if let Some(c) = self.roles.term(role, args) {
            self.facts.set(c, value);
        }
    }

    fn exclude(&mut self, role: FluentRole, args: &[&str], value: Term) {
        if let Some(c) = self.roles.term(role, args) {
            self.facts.exclude(c, value);
        }
    }

    /// The thing's distance is `reach`: the one class believed, the others not.
    fn distance(&mut self, thing: &str, reach: Reach) {
        for r in Reach::ALL {
            if let Some(d) = self.roles.object(r.role()) {
                let v = if r == reach { TRUE } else { FALSE };
                self.set(FluentRole::BelievedDistance, &[thing, d], t(v));
            }
        }
        if let Some(d) = self.roles.object(reach.role()) {
            self.set(FluentRole::Distance, &[thing], t(d));
        }
    }

    /// No distance of the thing is believed.
    fn no_distance(&mut self, thing: &str) {
        for r in Reach::ALL {
            if let Some(d) = self.roles.object(r.role()) {
                self.set(FluentRole::BelievedDistance, &[thing, d], t(FALSE));
            }
        }
    }

    /// A thing is no longer in one of the robot's holders.
    fn gone_from(&mut self, thing: &str, holder: ObjectRole) {
        if let Some(h) = self.roles.object(holder) {
            self.set(FluentRole::BelievedAt, &[thing, h], t(FALSE));
            self.exclude(FluentRole::Located, &[thing], t(h));
        }
    }
}

fn is_true(state: &State, roles: &Roles, role: FluentRole, args: &[&str]) -> bool {
    roles.term(role, args).is_some_and(|c| state.is_true(&c))
}

/// The name of a thing's distance class, for people.
fn reach_name(roles: &Roles, reach: Reach) -> String {
    roles
        .object(reach.role())
        .map_or_else(|| format!("{reach:?}").to_lowercase(), str::to_string)
}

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
    /// The things that slipped out of the basket.
    pub slipped: Vec<String>,
}

/// The things the robot carries, by what `state` says.
pub fn held(state: &State, roles: &Roles) -> Vec<String> {
    state
        .values()
        .filter(|(c, v)| {
            roles.plays(c, FluentRole::Located) && v.name().is_some_and(|h| roles.is_carrier(h))
        })
        .filter_map(|(c, _)| c.args().first().map(ToString::to_string))
        .collect()
}

/// The things `state` says are in one of the robot's holders.
pub(super) fn in_holder(state: &State, roles: &Roles, holder: ObjectRole) -> Vec<String> {
    let Some(h) = roles.object(holder) else {
        return Vec::new();
    };
    state
        .values()
        .filter(|(c, v)| roles.plays(c, FluentRole::Located) && v.name() == Some(h))
        .filter_map(|(c, _)| c.args().first().map(ToString::to_string))
        .collect()
}

/// The things `state` says are in the basket.
pub fn in_basket(state: &State, roles: &Roles) -> Vec<String> {
    in_holder(state, roles, ObjectRole::Basket)
}

/// Records a sighting; says so only when it is news to `state`.
fn saw(o: &mut Observed, s: &Sighting, ctx: &Context, state: &State) {
    if let Some(fu) = &s.furniture {
        let known = is_true(state, ctx.roles, FluentRole::BelievedAt, &[&s.symbol, fu]);
        let mut f = Facts {
            roles: ctx.roles,
            facts: &mut o.facts,
        };
        f.set(FluentRole::BelievedAt, &[&s.symbol, fu], t(TRUE));
        f.set(FluentRole::Located, &[&s.symbol], t(fu));
        for other in believed_elsewhere(state, ctx, &s.symbol, fu) {
            f.set(FluentRole::BelievedAt, &[&s.symbol, &other], t(FALSE));
        }
        if !known {
            o.seen.push(format!("{} {}", s.symbol, ctx.names().at(fu)));
        }
    }
}

/// Where else than on `fu` a thing seen there may be believed to be: the furniture and
/// rooms the state believes it in, and the place the robot stands at (a look there,
/// planned as finding it there, would otherwise leave that belief behind beside the
/// sighting, and no plan starts from a thing believed in two places). Not `fu`'s room,
/// nor the robot's holders.
fn believed_elsewhere(state: &State, ctx: &Context, thing: &str, fu: &str) -> Vec<String> {
    let roles = ctx.roles;
    let room = ctx.home.location(fu).map(|l| l.room.as_str());
    let here = state.get(&roles.robot_at()).and_then(Term::name);
    let believed = state
        .values()
        .filter(|(c, v)| roles.plays(c, FluentRole::BelievedAt) && v.name() == Some(TRUE))
        .filter(|(c, _)| c.args().first().is_some_and(|a| a.to_string() == thing))
        .filter_map(|(c, _)| c.args().get(1).map(ToString::to_string));
    let mut out: Vec<String> = believed
        .chain(here.map(str::to_string))
        .filter(|p| p != fu && Some(p.as_str()) != room && !roles.is_carrier(p))
        .filter(|p| {
            ctx.home.location(p).is_some()
                || ctx.home.room(p).is_some()
                || roles.object_role(p) == Some(ObjectRole::Floor)
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

/// What observing needs to know: the home's names, the laws' roles, the grounding's
/// settings.
pub struct Context<'a> {
    pub home: &'a Home,
    pub roles: &'a Roles,
    pub cfg: &'a GroundConfig,
}

impl Context<'_> {
    fn names(&self) -> super::speech::Names<'_> {
        super::speech::Names {
            home: self.home,
            roles: self.roles,
        }
    }
}

/// The facts of an action's result. `at` is where the robot stood before the action.
pub fn result(
    call: &ActionCall,
    report: &ActionReport,
    state: &State,
    at: Option<&str>,
    ctx: &Context,
    symbols: &mut Symbols,
) -> Observed {
    let (home, roles) = (ctx.home, ctx.roles);
    let role = roles.role_of(&call.name);
    let mut o = Observed::default();
    if let Outcome::Failed { reason } = &report.outcome {
        o.failed = Some(reason.clone());
    }
    if let Some(place) = &report.place
        && home.is_place(place)
    {
        o.facts.set(roles.robot_at(), t(place));
    }
    // What a grasp just took is in the hand, whatever the state said before it: a
    // thing of its kind seen where it stood is another one.
    let mut held = held(state, roles);
    if role == Some(ActionRole::Grasp)
        && report.outcome == Outcome::Succeeded
        && let Some(thing) = call.args.first()
    {
        held.push(thing.clone());
    }
    let Some(p) = &report.percept else { return o };
    // Only a look for a thing, standing still, is believed at once; what the robot sees
    // on arriving somewhere is a glance like any percept.
    let look = if role == Some(ActionRole::Look) {
        Look::Deliberate
    } else {
        Look::Passing
    };
    let seen = sightings(p, home, symbols, &held, ctx.cfg, look);
    for s in &seen {
        saw(&mut o, s, ctx, state);
    }
    if let Some(hand) = &p.hand {
        hand_after(&mut o, hand, role, report, state, roles);
        arm(&mut o, hand, state, roles);
    }
    let arg = |i: usize| call.args.get(i).map(String::as_str).unwrap_or_default();
    match role {
        Some(ActionRole::Grasp) if o.failed.is_some() => {
            // Out of reach, or closed on nothing: what the camera shows now is the
            // distance to plan the next grasp with.
            let thing = arg(0);
            if let Some(s) = seen.iter().find(|s| s.symbol == thing) {
                Facts {
                    roles,
                    facts: &mut o.facts,
                }
                .distance(thing, s.distance);
            }
        }
        Some(ActionRole::Look | ActionRole::ApproachNear | ActionRole::ApproachFar) => {
            looked(&mut o, arg(0), &seen, role, report, at, ctx, symbols);
            if role == Some(ActionRole::Look) && report.outcome != Outcome::Cancelled {
                swept(&mut o, arg(0), &seen, &held, at, state, ctx, symbols);
            }
        }
        Some(ActionRole::FindPlanes) => planes_found(&mut o, p, arg(0), ctx, symbols),
        // The person asked found nothing fallen to put back: what the robot believed on
        // the floor is not there (it may never have been in the basket at all).
        Some(ActionRole::AskHelp) if o.failed.is_some() => {
            let mut f = Facts {
                roles,
                facts: &mut o.facts,
            };
            for h in in_holder(state, roles, ObjectRole::Floor) {
                f.gone_from(&h, ObjectRole::Floor);
            }
        }
        _ => {
            if let Some(n) = p.basket {
                basket_after(&mut o, n as usize, role, arg(0), report, state, ctx);
            }
        }
    }
    o
}

/// What finding the planes in front showed: the planes seen are there; the one looked
/// for, if not among them, is not.
fn planes_found(o: &mut Observed, p: &Percept, plane: &str, ctx: &Context, symbols: &mut Symbols) {
    let found = planes(p, ctx.home, symbols, ctx.cfg);
    let mut f = Facts {
        roles: ctx.roles,
        facts: &mut o.facts,
    };
    for (sym, _) in &found {
        f.set(FluentRole::PlaneBelieved, &[sym], t(TRUE));
        f.set(FluentRole::PlaneThere, &[sym], t(TRUE));
    }
    if !found.iter().any(|(s, _)| s == plane) && symbols.plane_of(plane).is_some() {
        f.set(FluentRole::PlaneBelieved, &[plane], t(FALSE));
        f.set(FluentRole::PlaneThere, &[plane], t(FALSE));
        o.failed
            .get_or_insert_with(|| "I do not see that plane".into());
    }
}

/// What the basket's count of `n` after an action says: a thing put in that is not
/// there, things that fell out before, a thing handed over that had gone.
fn basket_after(
    o: &mut Observed,
    n: usize,
    role: Option<ActionRole>,
    thing: &str,
    report: &ActionReport,
    state: &State,
    ctx: &Context,
) {
    let before = in_basket(state, ctx.roles);
    match role {
        Some(ActionRole::Stow) => {
            // The basket counts one more than before the action if the thing went in; if
            // it counts fewer than the robot believes, something fell out before.
            let before: Vec<String> = before.into_iter().filter(|h| h != thing).collect();
            if report.outcome == Outcome::Succeeded && n == 0 && o.failed.is_none() {
                o.failed = Some("the basket is still empty".into());
            }
            lost_from_basket(o, &before, n.saturating_sub(1), ctx);
        }
        Some(ActionRole::HandOver) => {
            let rest: Vec<String> = before.into_iter().filter(|h| h != thing).collect();
            lost_from_basket(o, &rest, n, ctx);
            if report.outcome != Outcome::Succeeded && !rest.iter().any(|h| h == thing) {
                lost_from_basket(o, &[thing.to_string()], 0, ctx);
            }
        }
        _ => lost_from_basket(o, &before, n, ctx),
    }
}

/// What the hand reports after an action: it outweighs what the action claims.
fn hand_after(
    o: &mut Observed,
    hand: &steward_core::robot::GripperState,
    role: Option<ActionRole>,
    report: &ActionReport,
    state: &State,
    roles: &Roles,
) {
    let holding = hand.closed && hand.pressure > 0.05;
    let grasp = role == Some(ActionRole::Grasp);
    if grasp && report.outcome == Outcome::Succeeded && !holding {
        o.failed = Some("the gripper closed on nothing".into());
    }
    if !holding && !grasp {
        let mut f = Facts {
            roles,
            facts: &mut o.facts,
        };
        for h in in_holder(state, roles, ObjectRole::Gripper) {
            f.gone_from(&h, ObjectRole::Gripper);
            f.set(FluentRole::HandEmpty, &[], t(TRUE));
        }
    }
}

/// What the hand says of the arm, when it is news: stuck (nothing can be grasped, put
/// down or handed over until a person frees it), or free again.
fn arm(o: &mut Observed, hand: &steward_core::robot::GripperState, state: &State, roles: &Roles) {
    if roles.term(FluentRole::ArmStuck, &[]).is_none()
        || is_true(state, roles, FluentRole::ArmStuck, &[]) == hand.stuck
    {
        return;
    }
    Facts {
        roles,
        facts: &mut o.facts,
    }
    .set(
        FluentRole::ArmStuck,
        &[],
        t(if hand.stuck { TRUE } else { FALSE }),
    );
    o.seen.push(if hand.stuck {
        "my arm is stuck".into()
    } else {
        "my arm is free again".into()
    });
}

/// What a look for a thing (or a move towards it) showed: its distance, or, standing
/// and looking, that it is not there.
#[allow(clippy::too_many_arguments)]
fn looked(
    o: &mut Observed,
    thing: &str,
    seen: &[Sighting],
    role: Option<ActionRole>,
    report: &ActionReport,
    at: Option<&str>,
    ctx: &Context,
    symbols: &Symbols,
) {
    let (home, roles) = (ctx.home, ctx.roles);
    let names = ctx.names();
    let kind = symbols
        .thing(thing)
        .map(|x| x.kind.clone())
        .unwrap_or_default();
    let mut f = Facts {
        roles,
        facts: &mut o.facts,
    };
    match seen.iter().find(|s| s.symbol == thing) {
        Some(s) => {
            o.seen.push(format!(
                "{} is at distance {}",
                s.symbol,
                reach_name(roles, s.distance)
            ));
            f.distance(thing, s.distance);
        }
        // A look cancelled (unanswered, or cut short to plan again) is no evidence: the
        // robot may not have looked at all.
        None if report.outcome == Outcome::Succeeded
            || (role == Some(ActionRole::Look) && report.outcome != Outcome::Cancelled) =>
        {
            // Standing and looking for it, and it is not there.
            if let Some(fu) = at.filter(|a| home.furniture(a).is_some()) {
                f.set(FluentRole::BelievedAt, &[thing, fu], t(FALSE));
                f.set(FluentRole::Searched, &[thing, fu], t(TRUE));
                f.exclude(FluentRole::Located, &[thing], t(fu));
                o.seen
                    .push(format!("no {} {}", names.kind(&kind), names.at(fu)));
            }
            f.no_distance(thing);
            if o.failed.is_none() {
                o.failed = Some(format!("I do not see the {} here", names.kind(&kind)));
            }
        }
        None => {}
    }
}

/// What a look standing at furniture showed of the things it was not for: the sweep
/// covers the furniture, so a thing not in it is not there (one look for an apple that
/// saw no fruit tells as much of every fruit). Only news: a thing the state
/// believes there, one the robot carries, and the one looked for (see [`looked`]) are
/// left as they are.
#[allow(clippy::too_many_arguments)]
fn swept(
    o: &mut Observed,
    looked_for: &str,
    seen: &[Sighting],
    held: &[String],
    at: Option<&str>,
    state: &State,
    ctx: &Context,
    symbols: &Symbols,
) {
    let Some(fu) = at.filter(|a| ctx.home.furniture(a).is_some()) else {
        return;
    };
    let mut f = Facts {
        roles: ctx.roles,
        facts: &mut o.facts,
    };
    let unseen = symbols
        .things
        .iter()
        .map(|x| x.symbol.as_str())
        .filter(|x| {
            *x != looked_for
                && !seen.iter().any(|s| s.symbol == *x)
                && !held.iter().any(|h| h == x)
                && !is_true(state, ctx.roles, FluentRole::BelievedAt, &[x, fu])
        });
    // Not there, but not searched for either: a search for it has not begun (the
    // serve-drink laws ask a person first).
    for thing in unseen {
        f.exclude(FluentRole::Located, &[thing], t(fu));
    }
}

/// The facts of a percept that arrives while an action runs: things seen (evidence they
/// are there, never that others are not), a grasp lost, a thing gone from the basket.
pub fn percept(
    p: &Percept,
    running: Option<&ActionCall>,
    state: &State,
    ctx: &Context,
    symbols: &mut Symbols,
) -> Observed {
    let roles = ctx.roles;
    let names = ctx.names();
    let mut o = Observed::default();
    let held = held(state, roles);
    for s in sightings(p, ctx.home, symbols, &held, ctx.cfg, Look::Passing) {
        // Only news: what the state already says is not worth an update.
        let known = s
            .furniture
            .as_ref()
            .is_some_and(|fu| is_true(state, roles, FluentRole::BelievedAt, &[&s.symbol, fu]));
        if !known {
            saw(&mut o, &s, ctx, state);
        }
    }
    let busy_with_hand = running
        .and_then(|a| roles.role_of(&a.name))
        .is_some_and(ActionRole::uses_hands);
    if let Some(hand) = &p.hand
        && !busy_with_hand
        && !(hand.closed && hand.pressure > 0.05)
    {
        for h in in_holder(state, roles, ObjectRole::Gripper) {
            let mut f = Facts {
                roles,
                facts: &mut o.facts,
            };
            f.gone_from(&h, ObjectRole::Gripper);
            f.set(FluentRole::HandEmpty, &[], t(TRUE));
            o.seen.push(format!(
                "the {} ({h}) dropped from my gripper",
                names.kind(&h)
            ));
        }
    }
    if let Some(n) = p.basket
        && !busy_with_hand
    {
        lost_from_basket(&mut o, &in_basket(state, roles), n as usize, ctx);
    }
    o
}

/// The basket counts `n` of the things the state says are in it: the others (the last
/// put in) fell out. On the floor, where the laws have one (a person can put them
/// back); else where they are now nobody knows.
fn lost_from_basket(o: &mut Observed, basket: &[String], n: usize, ctx: &Context) {
    let names = ctx.names();
    for h in basket.iter().skip(n) {
        let mut f = Facts {
            roles: ctx.roles,
            facts: &mut o.facts,
        };
        f.gone_from(h, ObjectRole::Basket);
        if let Some(floor) = ctx.roles.object(ObjectRole::Floor) {
            f.set(FluentRole::Located, &[h], t(floor));
            f.set(FluentRole::BelievedAt, &[h, floor], t(TRUE));
        }
        o.slipped.push(h.clone());
        o.seen.push(format!(
            "the {} ({h}) slipped out of my basket",
            names.kind(h)
        ));
    }
}

/// Where a percept says the robot stands: the place it names, else the room its base is
/// in. Distances measured from elsewhere no longer hold when that is news.
pub fn whereabouts(p: &Percept, state: &State, home: &Home, roles: &Roles) -> Observed {
    let base = (p.base.translation.x, p.base.translation.y);
    whereabouts_at(p.place.as_deref(), Some(base), state, home, roles)
}

/// Where the robot stands, from the place it names, else the room its base `(x, y)` is
/// in; nothing when neither says.
pub fn whereabouts_at(
    place: Option<&str>,
    base: Option<(f64, f64)>,
    state: &State,
    home: &Home,
    roles: &Roles,
) -> Observed {
    let names = super::speech::Names { home, roles };
    let mut o = Observed::default();
    let named = place.map(str::to_string).filter(|pl| home.is_place(pl));
    let place = named.or_else(|| {
        let (x, y) = base?;
        home.rooms
            .iter()
            .find(|r| (r.min.x..=r.max.x).contains(&x) && (r.min.y..=r.max.y).contains(&y))
            .map(|r| r.id.clone())
    });
    let Some(place) = place else { return o };
    if state.get(&roles.robot_at()) == Some(&t(&place)) {
        return o;
    }
    o.facts.set(roles.robot_at(), t(&place));
    o.seen.push(format!("I am at {}", names.place(&place)));
    for (c, v) in state.values() {
        if roles.plays(c, FluentRole::BelievedDistance) && v.name() == Some(TRUE) {
            o.facts.set(c.clone(), t(FALSE));
        }
    }
    o
}

#[cfg(test)]
mod tests;
