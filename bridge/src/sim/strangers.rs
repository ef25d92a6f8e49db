//! People the simulated world did not hold. The brain may meet a person the arena does
//! not know (a stranger who spoke to the robot: `heard` from "carol"); on a real robot
//! that person stands in front of it. The simulator has no microphone of its own, so it
//! learns of them from the first action that names them in a person's or a place's
//! slot (`moveto(carol)`, `askobjloc(coke1,carol)`, `handover(coke1,carol)`) with a
//! symbol nothing of its home is: they are then a person of its world, standing a
//! metre in front of the robot and facing it, who gives their name when asked.

use super::engine::Sim;
use super::schedule::{Sort, signature};
use super::world::PersonState;
use steward_core::home::{Person, Pose2};
use steward_core::robot::ActionCall;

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

/// A symbol a person could be called by: lower-case letters and digits, a letter first.
fn person_like(symbol: &str) -> bool {
    symbol
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_lowercase())
        && symbol
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
}

/// Makes the strangers an action names people of the world, in front of the robot.
pub(super) fn welcome(sim: &mut Sim, call: &ActionCall) {
    let Some(sorts) = signature(&call.name) else {
        return;
    };
    for (arg, sort) in call.args.iter().zip(sorts) {
        let slot = matches!(sort, Sort::Person | Sort::Place);
        if slot && person_like(arg) && unknown(sim, arg) {
            arrive(sim, arg);
        }
    }
}

/// `id` stands in front of the robot, facing it.
fn arrive(sim: &mut Sim, id: &str) {
    let base = sim.base();
    let at = base * nalgebra::Point2::new(IN_FRONT, 0.0);
    let heading = base.rotation.angle() + std::f64::consts::PI;
    let name = capitalised(id);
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
    });
}

fn capitalised(id: &str) -> String {
    let mut c = id.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}
