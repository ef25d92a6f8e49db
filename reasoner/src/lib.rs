//! The reasoner: action language BC compiled to incremental ASP, planning with clingo,
//! temporal projection and cautious consequences, the home, the belief state, the
//! executive loop, and the memory it keeps on disk.
//!
//! It knows no parser and no Zenoh: goals and facts arrive as ASP text, and the robot is
//! reached through the types and the port of `steward_core::robot`. The arena model is
//! `steward_core::home`; both are re-exported inside this crate only, as `crate::home`
//! and `crate::robot`, so that the modules that name them kept their paths.

pub mod asp;
pub mod bc;
pub mod cautious;
pub mod domain;
pub mod executive;
pub mod focus;
pub mod goal;
pub mod homegen;
pub mod memory;
pub mod planner;
pub mod state;
pub mod translate;

pub(crate) use steward_core::{home, robot};
