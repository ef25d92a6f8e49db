//! The simulator's world at its start, made from the arena and the world it is given.

use super::geometry;
use super::world::{ObjectState, PersonState, RobotTruth, Whereabouts, World};
use steward_core::home::Home;

/// The simulator's world at its start: the robot at the world's start (else the
/// arena's), the things and people where the arena's world (steward-core's) says,
/// nothing delivered yet.
pub(super) fn first_world(home: &Home, truth: &steward_core::World) -> World {
    let begin = truth.robot.as_ref().unwrap_or(&home.robot);
    let start = geometry::iso(&begin.pose);
    World {
        time: 0.0,
        robot: RobotTruth {
            pose: geometry::pose(&start),
            place: begin.start.clone(),
            side: None,
            lifter: None,
            holding: None,
            gripper_closed: false,
            lifted: false,
            stepped_back: false,
            arm_extended: false,
            arm_stuck: false,
            basket: Vec::new(),
            fallen: Vec::new(),
            facing: None,
        },
        objects: truth
            .objects
            .iter()
            .map(|o| ObjectState {
                id: o.id.clone(),
                kind: o.kind.clone(),
                location: Whereabouts::On {
                    furniture: o.on.clone(),
                    plane: o.plane.unwrap_or_else(|| {
                        home.furniture(&o.on)
                            .map_or(0, |f| f.planes.len().saturating_sub(1))
                    }),
                    offset: o.offset,
                },
                called: None,
            })
            .collect(),
        people: truth.people.iter().map(|p| person_state(home, p)).collect(),
        deliveries: Vec::new(),
        actions: 0,
        said: Vec::new(),
        running: None,
        record: Default::default(),
    }
}

/// A person of the world as the simulator keeps them: the name they give (a person of
/// the arena gives their first), their looks in the laws' words.
fn person_state(home: &Home, p: &steward_core::world::PersonTruth) -> PersonState {
    use steward_core::world::look_term;
    let name = p
        .name
        .clone()
        .or_else(|| home.person(&p.id).and_then(|k| k.names.first().cloned()));
    PersonState {
        id: p.id.clone(),
        pose: p.pose,
        name,
        gesture: p.gesture.as_deref().map(look_term),
        posture: p.posture.as_deref().map(look_term),
        clothes: p
            .clothes
            .iter()
            .map(|c| (look_term(&c.colour), look_term(&c.garment)))
            .collect(),
        then: p.then,
    }
}
