//! The subcommands, one module each.

pub mod arena;
pub mod chat;
pub mod compile;
pub mod domain;
pub mod eval;
pub mod parse;
pub mod plan;
pub mod reasoning;
pub mod serve;
pub mod sim;
pub mod soak;
