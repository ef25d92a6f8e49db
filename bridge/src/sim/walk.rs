//! Walking with people: going up to a person, `follow(P, site)` (robot and person go
//! there together at the person's pace), `follow(P, none)` (the person walks to a site
//! of their choosing and says "stop" there), and `guide(P, site)` (the person walks
//! behind the robot). The faults: the follower loses the person, the person stops
//! following (the robot waits for them at the site a while, in vain); either ends the
//! action failed with the person and the robot where they got to.

use super::engine::{Finish, Mid, Running, Sim};
use super::faults::PeopleFault;
use super::geometry;
use super::gpsr::Deed;
use super::world::Walk;
use nalgebra::{Isometry2, Vector2};
use rand::Rng;
use steward_core::home::Pose2;
use steward_core::robot::{Heard, Outcome};

/// How fast a person walks (m/s).
const PACE: f64 = 0.8;
/// How far behind the robot a person who is guided walks, and how far from a location's
/// edge a person stops.
const BEHIND: f64 = 1.0;
const STOP_OFF: f64 = 0.5;
/// How far along the way a person is lost, or stops following.
const LOST_AT: f64 = 0.6;
const STOPPED_AT: f64 = 0.4;
/// How long the robot waits at the site for a guided person who stopped following,
/// before it says they did (simulated seconds; they do not come).
const WAIT_FOR: f64 = 10.0;

/// How a walk went, for the deed at its end.
pub(super) struct Walking {
    person: usize,
    called: String,
    guide: bool,
    to: Option<String>,
    /// Where the person ends, and the site that is.
    person_end: Pose2,
    ended: String,
    /// Why it failed, when it did.
    fault: Option<String>,
}

/// Drives up to person `i`, facing them, after `from` seconds of the action.
pub(super) fn go_to_person(sim: &mut Sim, r: &mut Running, i: usize, from: f64) {
    let body = sim.body;
    let goal = geometry::facing_person(&sim.world.people[i].pose, body.person_distance);
    r.path = vec![sim.base(), goal];
    r.drive_from = from;
    r.drive_time = geometry::drive_time(&body, &r.path);
    r.duration = from + r.drive_time + 0.5;
}

/// Where a person stops at a site: before a location, or in the middle of a room.
fn spot(sim: &Sim, site: &str) -> Option<Pose2> {
    if let Some(l) = sim.home.location(site) {
        let frame = Isometry2::new(Vector2::new(l.pose.x, l.pose.y), l.pose.theta);
        let p = frame * nalgebra::Point2::new(0.0, -(l.size.y.abs() / 2.0 + STOP_OFF));
        return Some(Pose2 {
            x: p.x,
            y: p.y,
            theta: l.pose.theta - std::f64::consts::FRAC_PI_2,
        });
    }
    sim.home.room(site).map(|r| Pose2 {
        x: (r.min.x + r.max.x) / 2.0,
        y: (r.min.y + r.max.y) / 2.0,
        theta: 0.0,
    })
}

/// The point a fraction of the way between two poses, heading from `a` to `b`.
fn between(a: &Pose2, b: &Pose2, t: f64) -> Pose2 {
    let heading = (b.y - a.y).atan2(b.x - a.x);
    Pose2 {
        x: a.x + (b.x - a.x) * t,
        y: a.y + (b.y - a.y) * t,
        theta: heading,
    }
}

/// `follow(P, site)` or `follow(P, none)`.
pub(super) fn follow(sim: &mut Sim, r: &mut Running, called: &str, to: &str) -> Result<(), String> {
    let i = sim.in_front(&r.request, called)?;
    let from = sim.world.people[i].pose;
    let (site, asked) = if to == "none" {
        (chosen_site(sim, &from), None)
    } else {
        (to.to_string(), Some(to.to_string()))
    };
    let end = spot(sim, &site).ok_or_else(|| format!("there is no site '{site}' in this home"))?;
    let lost = sim.people_fault(PeopleFault::Lose);
    // The robot keeps a person's distance behind them, heading where they go.
    let behind = |p: &Pose2| {
        let h = (p.y - from.y).atan2(p.x - from.x);
        let d = sim.body.person_distance;
        Isometry2::new(Vector2::new(p.x - d * h.cos(), p.y - d * h.sin()), h)
    };
    let robot_end = if lost {
        behind(&between(&from, &end, LOST_AT))
    } else {
        behind(&end)
    };
    walk_path(sim, r, robot_end, &from, &end);
    if asked.is_none() && !lost {
        r.events.push((
            r.duration - 0.2,
            Mid::Heard(Heard {
                speaker: Some(called.to_string()),
                text: "stop".into(),
            }),
        ));
    }
    let fault = lost.then(|| format!("I lost sight of {called}"));
    r.finish = walking(i, called, false, asked, end, &site, fault);
    Ok(())
}

/// `guide(P, site)`: the robot drives to the site, the person behind it.
pub(super) fn guide(sim: &mut Sim, r: &mut Running, called: &str, to: &str) -> Result<(), String> {
    let i = sim.in_front(&r.request, called)?;
    let from = sim.world.people[i].pose;
    let goal = spot(sim, to).ok_or_else(|| format!("there is no site '{to}' in this home"))?;
    let start = geometry::pose(&sim.base());
    let heading = (goal.y - start.y).atan2(goal.x - start.x);
    // At the site the robot steps aside, so that the person behind it comes up to
    // where it was leading them (the person's stop before the location).
    let aside = Vector2::new(-heading.sin(), heading.cos()) * BEHIND;
    let robot_end = Isometry2::new(Vector2::new(goal.x, goal.y) + aside, heading);
    let stopped = sim.people_fault(PeopleFault::StopFollowing);
    let person_end = if stopped {
        between(&from, &goal, STOPPED_AT)
    } else {
        Pose2 {
            theta: heading,
            ..goal
        }
    };
    walk_path(sim, r, robot_end, &from, &goal);
    if stopped {
        r.duration += WAIT_FOR;
    }
    let ended = if stopped {
        let p = nalgebra::Point2::new(person_end.x, person_end.y);
        geometry::room_at(&sim.home, &p).unwrap_or(to).to_string()
    } else {
        to.to_string()
    };
    let fault = stopped.then(|| format!("{called} stopped following me"));
    r.finish = walking(
        i,
        called,
        true,
        Some(to.to_string()),
        person_end,
        &ended,
        fault,
    );
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn walking(
    person: usize,
    called: &str,
    guide: bool,
    to: Option<String>,
    person_end: Pose2,
    ended: &str,
    fault: Option<String>,
) -> Finish {
    Finish::Done(super::actions::Deed::Gpsr(Deed::Walk(Walking {
        person,
        called: called.to_string(),
        guide,
        to,
        person_end,
        ended: ended.to_string(),
        fault,
    })))
}

/// The robot's path to `robot_end`, at the person's pace when that is slower.
fn walk_path(sim: &Sim, r: &mut Running, robot_end: Isometry2<f64>, from: &Pose2, to: &Pose2) {
    r.path = vec![sim.base(), robot_end];
    r.drive_from = 1.0;
    let walked = (to.x - from.x).hypot(to.y - from.y) / PACE;
    r.drive_time = geometry::drive_time(&sim.body, &r.path).max(walked);
    r.duration = r.drive_from + r.drive_time + 0.5;
}

/// Where a person followed with no end point goes: a location in another room, drawn.
fn chosen_site(sim: &mut Sim, from: &Pose2) -> String {
    let here = geometry::room_at(&sim.home, &nalgebra::Point2::new(from.x, from.y))
        .unwrap_or_default()
        .to_string();
    let elsewhere: Vec<String> = sim
        .home
        .locations
        .iter()
        .filter(|l| l.room != here)
        .map(|l| l.id.clone())
        .collect();
    let pool = if elsewhere.is_empty() {
        sim.home.locations.iter().map(|l| l.id.clone()).collect()
    } else {
        elsewhere
    };
    if pool.is_empty() {
        return here;
    }
    pool[sim.rng_people.random_range(0..pool.len())].clone()
}

/// The end of a walk: the person where they got to, the robot with them (or, after a
/// fault, in the room it stopped in), and in the record when it went well.
pub(super) fn walked(sim: &mut Sim, w: Walking) -> Outcome {
    let id = sim.world.people[w.person].id.clone();
    sim.world.people[w.person].pose = w.person_end;
    let robot = &mut sim.world.robot;
    robot.side = None;
    robot.arm_extended = false;
    if let Some(reason) = w.fault {
        robot.facing = None;
        let p = nalgebra::Point2::new(robot.pose.x, robot.pose.y);
        let place = match (w.guide, &w.to) {
            (true, Some(to)) => to.clone(),
            _ => geometry::room_at(&sim.home, &p)
                .unwrap_or_default()
                .to_string(),
        };
        sim.world.robot.place = place;
        return Outcome::Failed { reason };
    }
    robot.place = w.called;
    robot.facing = Some(id.clone());
    sim.world.record.walks.push(Walk {
        guide: w.guide,
        person: id,
        to: w.to,
        ended: w.ended,
    });
    Outcome::Succeeded
}
