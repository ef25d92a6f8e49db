//! steward-core: what every crate of steward reads, below the reasoner and the bridge.
//!
//! - [`home`]: the arena model, what a team is told about an arena before a competition
//!   (rooms, locations, object kinds in a category tree, people, the robot's start),
//!   read from an arena file of version 2 or a home file of version 1 (`docs/home.md`);
//! - [`world`]: the simulator's truth (where each thing and person really is), a file
//!   of its own or made from an arena and a seed, never given to the reasoner;
//! - [`robot`]: the types the reasoner exchanges with a robot, and [`Robot`], the port
//!   it reaches one through;
//! - [`data`]: the one error of every data file steward reads, and [`json`] where in a
//!   JSON text an error is;
//! - [`text`]: text from outside cut to a sane length and shown without its control
//!   characters being obeyed.
//!
//! It knows no clingo, no Zenoh and no parser, so that the bridge and the simulator
//! build without the solver.

pub mod data;
pub mod home;
pub mod json;
pub mod robot;
pub mod text;
pub mod world;

pub use data::DataError;
pub use home::Home;
pub use robot::{Robot, RobotError};
pub use world::World;
