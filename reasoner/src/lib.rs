//! The reasoner: action language BC compiled to incremental ASP, planning with clingo,
//! temporal projection and cautious consequences, the home, the belief state, the
//! executive loop, and the memory it keeps on disk.
//!
//! It knows no parser and no Zenoh: goals and facts arrive as ASP text, and the robot is
//! reached through the types of [`robot`].

pub mod asp;
pub mod bc;
pub mod cautious;
pub mod domain;
pub mod executive;
pub mod focus;
pub mod goal;
pub mod home;
pub mod homegen;
pub mod json;
pub mod memory;
pub mod planner;
pub mod robot;
pub mod state;
pub mod translate;
