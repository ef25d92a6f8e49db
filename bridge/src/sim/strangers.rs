//! People the simulated world did not hold. The brain may meet a person the arena does
//! not know (a stranger who spoke to the robot: `heard` from "carol"); on a real robot
//! that person stands in front of it. The simulator has no microphone of its own, so it
//! learns of them from the first request that names them (`moveto(carol)`) with a track
//! that is none of its own (steward's track of a stranger is what the robot heard them
//! as, "Carol"): they are then a person of its world, of that name, standing a metre in
//! front of the robot and facing it.

use super::engine::Sim;
use super::world::PersonState;
use steward_core::home::{Person, Pose2};
use steward_core::robot::ActionRequest;

/// How far in front of the robot a stranger stands.
const IN_FRONT: f64 = 1.0;

/// Whether `symbol` names nothing of the simulator's home or world.
fn unknown(sim: &Sim, symbol: &str) -> bool {
    let h = &sim.home;
    h.person(symbol).is_none()
        && h.location(symbol).is_none()
        && h.room(symbol).is_none()
        && h.kind_of(symbol).is_none()
        && h.kind(symbol).is_none()
        && !h.planes().any(|(p, _, _)| p == symbol)
        && sim.world.person(symbol).is_none()
        && !sim
            .world
            .objects
            .iter()
            .any(|o| o.called.as_deref() == Some(symbol))
}

/// Makes the strangers a request names people of the world, in front of the robot: a
/// symbol the world does not hold, with a track that is none of the simulator's own
/// (what the robot heard the person as).
pub(super) fn welcome(sim: &mut Sim, request: &ActionRequest) {
    for (symbol, track) in &request.tracks {
        let ours = sim.tracks.values().any(|t| t == track);
        if !ours && request.call.args.contains(symbol) && unknown(sim, symbol) {
            arrive(sim, symbol, track);
        }
    }
}

/// `id` stands in front of the robot, facing it.
fn arrive(sim: &mut Sim, id: &str, track: &str) {
    let base = sim.base();
    let at = base * nalgebra::Point2::new(IN_FRONT, 0.0);
    let heading = base.rotation.angle() + std::f64::consts::PI;
    let name = track.to_string();
    sim.tracks.insert(id.to_string(), track.to_string());
    sim.home.people.push(Person {
        id: id.to_string(),
        names: vec![name.clone()],
    });
    sim.world.people.push(PersonState {
        id: id.to_string(),
        pose: Pose2 {
            x: at.x,
            y: at.y,
            theta: heading,
        },
        name: Some(name),
        gesture: None,
        posture: None,
        clothes: Vec::new(),
        then: None,
    });
}
