//! The reasoner: action language BC compiled to incremental ASP, planning with clingo,
//! temporal projection and cautious consequences, the serve-drink domain joined with a
//! home, and the belief state. The executive that runs plans on a robot is the crate
//! above it (`steward-executive`).
//!
//! It knows no parser, no Zenoh and no robot: goals and facts arrive as ASP text. The
//! arena model is `steward_core::home` and the robot's types `steward_core::robot`;
//! both are re-exported inside this crate only, as `crate::home` and `crate::robot`.

pub mod asp;
pub mod bc;
pub mod cautious;
pub mod domain;
pub mod focus;
pub mod goal;
pub mod homegen;
pub mod planner;
pub mod state;
pub mod translate;

pub(crate) use steward_core::{home, robot};
