//! Finding what an action is about: the thing at the furniture the robot stands at,
//! the person it faces, what it carries; and the names the robot says them by.

use super::engine::Sim;
use super::geometry::{self, Body};
use super::script::thing_kind;
use super::world::{Side, Whereabouts};
use nalgebra::{Isometry2, Point2 as P2, Vector2};
use steward_core::home::{Location, Point2};
use steward_core::robot::ActionRequest;

/// The first name of an entry of the home, or its id if it has none.
pub(super) fn first(names: &[String], id: &str) -> String {
    names.first().cloned().unwrap_or_else(|| id.to_string())
}

/// The thing an action at furniture `f` is about: the one nearest the target's position
/// if the request gives one, else the nearest one that looks like the target's kind.
pub(super) fn find_target(
    sim: &Sim,
    request: &ActionRequest,
    f: &Location,
) -> Result<usize, String> {
    let arg = request.call.args.first().map_or("", |s| s.as_str());
    let kind = thing_kind(request, arg, &sim.home)
        .ok_or_else(|| format!("which thing is '{arg}'? the request names no kind"))?;
    let on_here: Vec<usize> = (0..sim.world.objects.len())
        .filter(|&i| matches!(&sim.world.objects[i].location, Whereabouts::On { furniture, .. } if *furniture == f.id))
        .collect();
    let gripper = sim.gripper_point();
    // In space, not on the floor plan: on a shelf, the thing straight above or below the
    // one the robot saw is another thing (a fork on the shelf under a knife was grasped
    // as the knife).
    let dist = |i: usize, to: &nalgebra::Point3<f64>| {
        sim.object_point(&sim.world.objects[i])
            .map_or(f64::INFINITY, |p| (p - to).norm())
    };
    let nearest = |candidates: Vec<usize>, to: &nalgebra::Point3<f64>| {
        candidates
            .into_iter()
            .min_by(|a, b| dist(*a, to).total_cmp(&dist(*b, to)))
    };
    if let Some(p) = request.target.as_ref().and_then(|t| t.position) {
        return nearest(on_here, &p)
            .filter(|&i| dist(i, &p) <= 0.2)
            .ok_or_else(|| {
                format!(
                    "there is nothing to grasp at ({:.2}, {:.2}) on the {}",
                    p.x,
                    p.y,
                    first(&f.names, &f.id)
                )
            });
    }
    let looks: Vec<usize> = on_here
        .into_iter()
        .filter(|&i| looks_like(sim, i, &kind, &f.id))
        .collect();
    nearest(looks, &gripper).ok_or_else(|| {
        format!(
            "there is no {} on the {}",
            seen_name(sim, &kind),
            first(&f.names, &f.id)
        )
    })
}

/// Whether thing `i` looks like `kind` to the robot, schedule misnames counted.
pub(super) fn looks_like(sim: &Sim, i: usize, kind: &str, furniture: &str) -> bool {
    let o = &sim.world.objects[i];
    let label = sim
        .seeing_for(&o.kind, Some(furniture))
        .into_iter()
        .find_map(|s| match s {
            super::engine::SeeingWhat::Misname(k) => Some(k),
            _ => None,
        })
        .unwrap_or_else(|| o.kind.clone());
    label == kind
}

pub(super) fn at_furniture(sim: &Sim) -> Result<Location, String> {
    sim.at_furniture().ok_or_else(|| {
        format!(
            "the robot is not at any furniture (it is at {})",
            sim.world.robot.place
        )
    })
}

pub(super) fn lifter_on(sim: &Sim, f: &Location) -> Result<(), String> {
    let plane = sim.world.robot.lifter.as_deref().unwrap_or("");
    if sim
        .home
        .planes()
        .any(|(p, pf, _)| p == plane && pf.id == f.id)
    {
        Ok(())
    } else {
        Err(format!(
            "the lifter is not set to a plane of the {}: set its height first",
            first(&f.names, &f.id)
        ))
    }
}

pub(super) fn arm_free(sim: &Sim) -> Result<(), String> {
    if sim.world.robot.arm_stuck {
        Err("the arm is stuck".into())
    } else {
        Ok(())
    }
}

/// The person `id` if the robot stands at them; their name for speech.
pub(super) fn person_here(sim: &Sim, id: &str) -> Result<String, String> {
    let p = sim
        .home
        .person(id)
        .ok_or_else(|| format!("'{id}' is not a person of this home"))?;
    let name = first(&p.names, &p.id);
    let near = sim.world.person(id).map(|p| p.pose).is_some_and(|pose| {
        (Vector2::new(pose.x, pose.y) - sim.base().translation.vector).norm() <= 1.5
    });
    if sim.world.robot.place == id && near {
        Ok(name)
    } else {
        Err(format!("{name} is not here"))
    }
}

/// The thing the reasoner calls `called`, in the basket or the gripper.
pub(super) fn carried(sim: &Sim, called: &str) -> Result<usize, String> {
    let robot = &sim.world.robot;
    let found = sim.world.objects.iter().position(|o| {
        o.called.as_deref() == Some(called)
            && (robot.basket.contains(&o.id) || robot.holding.as_ref() == Some(&o.id))
    });
    match found {
        Some(i) => Ok(i),
        None if robot.basket.is_empty() && robot.holding.is_none() => {
            Err("the basket is empty".into())
        }
        None => Err(format!("{called} is not in the basket")),
    }
}

pub(super) fn kind_of(sim: &Sim, id: &str) -> String {
    sim.world
        .objects
        .iter()
        .find(|o| o.id == id)
        .map_or("thing".into(), |o| seen_name(sim, &o.kind))
}

pub(super) fn seen_name(sim: &Sim, kind: &str) -> String {
    sim.home
        .kind(kind)
        .map_or(kind.to_string(), |k| first(&k.names, &k.id))
}

pub(super) fn point2(i: &Isometry2<f64>) -> P2<f64> {
    P2::new(i.translation.x, i.translation.y)
}

/// The way round a piece of furniture to its other side, past the end nearer the thing.
pub(super) fn around(
    f: &Location,
    from: &Isometry2<f64>,
    here: Side,
    goal: &Isometry2<f64>,
    offset: &Point2,
    body: &Body,
) -> Vec<Isometry2<f64>> {
    let end = if offset.x >= 0.0 { 1.0 } else { -1.0 } * (f.size.x / 2.0 + body.standoff);
    let y = |side: Side| match side {
        Side::Front => -(f.size.y / 2.0 + body.standoff),
        Side::Back => f.size.y / 2.0 + body.standoff,
    };
    let frame = geometry::iso(&f.pose);
    let corner =
        |side: Side, heading: f64| frame * Isometry2::new(Vector2::new(end, y(side)), heading);
    let a = corner(here, from.rotation.angle() - frame.rotation.angle());
    let b = corner(here.other(), goal.rotation.angle() - frame.rotation.angle());
    vec![*from, a, b, *goal]
}

impl Sim {
    /// What a person answers when asked where a thing of `kind` is; `None` with
    /// simulated answers off (a person at the keyboard answers instead), or when the
    /// schedule makes the person silent.
    pub(super) fn answer(&mut self, kind: &str, person: &str) -> Option<String> {
        if !self.answers {
            return None;
        }
        let forced = self
            .armed
            .answers
            .iter()
            .position(|(p, _)| p.as_deref().is_none_or(|p| p == person))
            .map(|i| self.armed.answers.remove(i).1);
        super::people::answer(self, kind, forced)
    }
}
