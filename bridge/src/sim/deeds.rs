//! What each action of the simulated robot changes at its end, and how its outcome is
//! judged against the percept it ends with.

use super::actions::Deed;
use super::engine::Sim;
use super::geometry;
use super::locate::*;
use super::schedule::Report;
use super::script::thing_kind;
use super::world::{Delivery, Side, Whereabouts};
use nalgebra::Point2 as P2;
use steward_core::home::Point2;
use steward_core::robot::{ActionRequest, Outcome, Percept};

/// Applies a finished action's deed; the outcome, unless something changed meanwhile.
pub(super) fn finish(sim: &mut Sim, request: &ActionRequest, deed: Deed) -> Outcome {
    let robot = &mut sim.world.robot;
    match deed {
        Deed::Arrive {
            place,
            side,
            facing,
        } => arrive(sim, place, side, facing),
        Deed::Plane | Deed::Spoken | Deed::Check => {}
        Deed::Gpsr(deed) => return super::gpsr::finish(sim, request, deed),
        Deed::Lifter { plane } => robot.lifter = Some(plane),
        Deed::Adjust { object, side } => return adjusted(sim, &object, side),
        Deed::Fetch { object, grasp } => return fetched(sim, request, object, grasp),
        Deed::Lift => robot.lifted = true,
        Deed::StepBack => {
            robot.stepped_back = true;
            robot.arm_extended = false;
        }
        Deed::Basket { called } => return into_basket(sim, called),
        Deed::PutDown { called } => return put_down(sim, &called),
        Deed::Handover {
            called,
            person,
            wanted,
        } => return handed_over(sim, called, person, wanted),
    }
    Outcome::Succeeded
}

/// The robot is at the place it drove to, facing whom it drove up to; its arm is in,
/// and it has neither stepped back nor lifted anything since.
fn arrive(sim: &mut Sim, place: String, side: Option<Side>, facing: Option<String>) {
    sim.world.record.visits.push(place.clone());
    if let Some(id) = &facing {
        sim.world.record.faced.push(id.clone());
    }
    let robot = &mut sim.world.robot;
    robot.place = place;
    robot.side = side;
    robot.facing = facing;
    robot.arm_extended = false;
    robot.stepped_back = false;
    robot.lifted = false;
}

/// The robot stands closer on `side`; it fails if the thing is still out of reach.
fn adjusted(sim: &mut Sim, object: &str, side: Side) -> Outcome {
    let robot = &mut sim.world.robot;
    robot.side = Some(side);
    robot.arm_extended = true;
    robot.stepped_back = false;
    let Some(i) = sim.object_index(object) else {
        return Outcome::Failed {
            reason: "the thing is gone".into(),
        };
    };
    let o = sim.world.objects[i].clone();
    let d = sim.object_point(&o).map_or(f64::INFINITY, |p| {
        geometry::planar(&p, &sim.gripper_point())
    });
    if d > sim.body.reach {
        let name = seen_name(sim, &o.kind);
        return Outcome::Failed {
            reason: format!(
                "the {name} is still {d:.2} m from the gripper: reach it from the other side"
            ),
        };
    }
    Outcome::Succeeded
}

/// The gripper closes: on the thing, if it is still there and no grasp was scheduled
/// to go wrong.
fn fetched(
    sim: &mut Sim,
    request: &ActionRequest,
    object: String,
    grasp: Option<(Report, Option<String>)>,
) -> Outcome {
    let Some(i) = sim.object_index(&object) else {
        return Outcome::Failed {
            reason: "the thing is gone".into(),
        };
    };
    let o = sim.world.objects[i].clone();
    let near = sim
        .object_point(&o)
        .map(|p| geometry::planar(&p, &sim.gripper_point()));
    if !matches!(o.location, Whereabouts::On { .. }) || near.is_none_or(|d| d > sim.body.reach) {
        sim.world.robot.gripper_closed = true;
        return Outcome::Failed {
            reason: format!(
                "the {} was no longer there; the gripper closed on nothing",
                seen_name(sim, &o.kind)
            ),
        };
    }
    match grasp {
        Some((Report::Failed, reason)) => {
            sim.world.robot.gripper_closed = false;
            return Outcome::Failed {
                reason: reason.unwrap_or_else(|| "the gripper closed on nothing".into()),
            };
        }
        // The controller believes it grasped; only the pressure says otherwise.
        Some((Report::Succeeded, _)) => sim.world.robot.gripper_closed = true,
        None => {
            let called = request.call.args.first().cloned();
            let o = &mut sim.world.objects[i];
            o.location = Whereabouts::Gripper;
            o.called = called;
            sim.world.robot.holding = Some(object.clone());
            sim.world.robot.gripper_closed = true;
            sim.world.record.grasped.push(object);
        }
    }
    Outcome::Succeeded
}

/// What the gripper holds goes into the basket under the name the brain gave it.
fn into_basket(sim: &mut Sim, called: String) -> Outcome {
    let robot = &mut sim.world.robot;
    let Some(id) = robot.holding.take() else {
        return Outcome::Failed {
            reason: "there is nothing in the gripper".into(),
        };
    };
    robot.basket.push(id.clone());
    robot.gripper_closed = false;
    robot.lifted = false;
    if let Some(i) = sim.object_index(&id) {
        sim.world.objects[i].location = Whereabouts::Basket;
        sim.world.objects[i].called = Some(called);
    }
    Outcome::Succeeded
}

/// A thing carried goes onto the furniture the robot stands at, under the gripper as
/// near as the furniture's edge allows.
fn put_down(sim: &mut Sim, called: &str) -> Outcome {
    let Ok(i) = carried(sim, called) else {
        return Outcome::Failed {
            reason: format!("{called} is no longer in the basket"),
        };
    };
    let Some(f) = sim.at_furniture() else {
        return Outcome::Failed {
            reason: "the robot is not at any furniture".into(),
        };
    };
    let id = sim.world.objects[i].id.clone();
    let_go(sim, &id);
    let g = sim.gripper_point();
    let local = geometry::in_furniture(&f, &P2::new(g.x, g.y));
    let (hx, hy) = (
        (f.size.x / 2.0 - 0.05).max(0.0),
        (f.size.y / 2.0 - 0.05).max(0.0),
    );
    let offset = Point2 {
        x: local.x.clamp(-hx, hx),
        y: local.y.clamp(-hy, hy),
    };
    sim.place_object(i, &f.id, Some(offset), None);
    Outcome::Succeeded
}

/// A thing carried goes to the person, and the world counts a delivery.
fn handed_over(sim: &mut Sim, called: String, person: String, wanted: Option<String>) -> Outcome {
    let Ok(i) = carried(sim, &called) else {
        return Outcome::Failed {
            reason: format!("{called} is no longer in the basket"),
        };
    };
    let id = sim.world.objects[i].id.clone();
    let_go(sim, &id);
    sim.world.objects[i].location = Whereabouts::Person {
        person: person.clone(),
    };
    let kind = sim.world.objects[i].kind.clone();
    sim.world.deliveries.push(Delivery {
        person,
        object: id,
        kind,
        called,
        wanted,
    });
    Outcome::Succeeded
}

/// The robot no longer carries the thing `id`: out of the basket, and out of the
/// gripper if it held it.
fn let_go(sim: &mut Sim, id: &str) {
    sim.world.robot.basket.retain(|b| *b != id);
    if sim.world.robot.holding.as_deref() == Some(id) {
        sim.world.robot.holding = None;
        sim.world.robot.gripper_closed = false;
    }
}

/// The outcome in the light of the final percept: a checkdistance that does not see its
/// thing fails (its percept is the evidence).
pub(super) fn judge(
    sim: &Sim,
    request: &ActionRequest,
    outcome: Outcome,
    percept: &Percept,
) -> Outcome {
    if request.call.name != "checkdistance" || outcome != Outcome::Succeeded {
        return outcome;
    }
    let kind = thing_kind(
        request,
        request.call.args.first().map_or("", |s| s.as_str()),
        &sim.home,
    )
    .unwrap_or_default();
    if percept.objects.iter().any(|o| o.label == kind) {
        outcome
    } else {
        let name = sim
            .home
            .kind(&kind)
            .map_or(kind.clone(), |k| first(&k.names, &k.id));
        Outcome::Failed {
            reason: format!("no {name} in view"),
        }
    }
}
