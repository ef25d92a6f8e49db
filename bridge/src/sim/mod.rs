//! The simulated robot: an arena and its world (read by `steward_core`), the
//! serve-drink and GPSR domains' actions in simulated time, perception of things and
//! people with noise, seeded faults and a fault schedule, behind the same Zenoh
//! protocol as a real robot; and a record of what it did, which [`judge`] reads to say
//! whether a GPSR command was done.
//!
//! [`Sim`] is the deterministic core; [`spawn`] runs it as a Zenoh node (what
//! `steward sim` does) and [`spawn_embedded`] runs that node in this process on
//! loopback, for `steward` with no arguments and for tests. Its truth is a [`World`],
//! from [`SimHandle::world`] in process or [`crate::Link::sim_world`] over the wire.

mod actions;
mod camera;
mod crowd;
mod deeds;
pub mod engine;
pub mod faults;
mod first;
pub mod geometry;
mod gpsr;
pub mod judge;
pub mod load;
mod locate;
mod look;
mod node;
mod people;
mod perception;
mod positions;
pub mod schedule;
mod script;
mod strangers;
pub mod talk;
mod walk;
pub mod world;

pub use camera::{FastCamera, Stream};
pub use engine::{Output, Sim};
pub use faults::FaultRates;
pub use gpsr::ACTIONS as GPSR_ACTIONS;

pub use node::{SimHandle, spawn, spawn_embedded};
pub use schedule::Schedule;
pub use world::World;

use crate::wire::{WIRE_VERSION, WireError};
use serde::{Deserialize, Serialize};
use steward_core::home::Home;

/// How the simulated robot behaves.
#[derive(Debug, Clone)]
pub struct SimConfig {
    /// The arena: rooms, locations, people, kinds of thing.
    pub home: Home,
    /// The truth: where things and people really are (`steward_core`'s world, which
    /// becomes the [`World`] the simulator keeps as it runs).
    pub world: steward_core::World,
    /// The seed of every random choice: the same seed, the same run.
    pub seed: u64,
    /// Simulated seconds per wall second. At the default (200) an order of a dozen
    /// actions takes about a third of a second.
    pub speed: f64,
    pub faults: FaultRates,
    pub schedule: Schedule,
    /// Whether simulated people answer questions; off, a person at the keyboard does.
    pub answers: bool,
    /// Simulated seconds per step of the simulation.
    pub tick: f64,
    /// The most percepts a wall second the node publishes (it thins the stream at high
    /// speed; results always carry their own).
    pub max_percept_rate: f64,
    /// Whether the node writes what it does to stderr.
    pub log: bool,
}

impl Default for SimConfig {
    fn default() -> SimConfig {
        SimConfig {
            home: Home::paper(),
            world: steward_core::World::paper(),
            seed: 1,
            speed: 200.0,
            faults: FaultRates::default(),
            schedule: Schedule::default(),
            answers: true,
            tick: 0.1,
            max_percept_rate: 50.0,
            log: false,
        }
    }
}

/// The world as the simulator sends it in answer to `<prefix>/sim/world`.
#[derive(Serialize, Deserialize)]
struct WorldMsg {
    v: u32,
    #[serde(flatten)]
    world: World,
}

pub(crate) fn world_to_wire(world: &World) -> String {
    crate::wire::encode(&WorldMsg {
        v: WIRE_VERSION,
        world: world.clone(),
    })
}

pub(crate) fn world_from_wire(payload: &[u8]) -> Result<World, WireError> {
    crate::wire::decode::<WorldMsg>(payload).map(|m| m.world)
}
