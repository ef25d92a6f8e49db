//! steward-bridge: the wire protocol to the robot, its Zenoh transport, and the simulated
//! robot that answers on the far side of that same protocol.
//!
//! This is the only crate that knows Zenoh and the wire types. The executive talks to a
//! robot through a [`Link`], which is its [`Robot`](steward_core::Robot), in the terms of
//! [`steward_core::robot`]: it starts [`ActionRequest`](steward_core::robot::ActionRequest)s,
//! cancels them, says things, and receives [`RobotEvent`](steward_core::robot::RobotEvent)s.
//! The versioned JSON messages of [`wire`] are translated at this edge and go no further.
//! It depends on `steward-core`, not on the reasoner, so it builds no clingo.
//!
//! The robot is a real one, any program that speaks `docs/protocol.md`, or the simulator
//! of [`sim`]: `steward sim` runs it as a Zenoh node of its own, and
//! [`sim::spawn_embedded`] runs the same node inside this process on loopback.
//!
//! ```no_run
//! use std::time::Duration;
//! use steward_bridge::{Link, sim};
//! use steward_core::robot::{ActionCall, ActionId, ActionRequest, RobotEvent};
//!
//! let robot = sim::spawn_embedded(sim::SimConfig::default())?;
//! let link = Link::connect(&robot.link_config())?;
//! link.wait_for_robot(Duration::from_secs(5))?;
//! link.start(&ActionRequest {
//!     id: ActionId(1),
//!     call: ActionCall::new("moveto", ["diningtable1"]),
//!     say: None,
//!     target: None,
//!     tracks: Default::default(),
//!     report: None,
//! })?;
//! while let Some(event) = link.recv_timeout(Duration::from_secs(5)) {
//!     if let RobotEvent::Result(report) = event {
//!         println!("{:?} at {:?}", report.outcome, report.place);
//!         break;
//!     }
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod config;
pub mod error;
pub mod inbox;
pub mod keys;
pub mod link;
pub mod session;
pub mod sim;
pub mod wire;

pub use config::{BridgeConfig, Mode};
pub use error::BridgeError;
pub use keys::Keys;
pub use link::{Commander, Link};
