//! The arena a command works in, read once for the whole process: the reasoner, the
//! parser and the simulator each take theirs from this one load, never from the file
//! again. Its truth (the simulator's world) is the world file given, else the one a
//! version 1 home file carries, else one made from the arena and the simulator's seed.

use anyhow::Context;
use std::path::Path;
use steward_core::{Home, World};

/// The `--home` value that names the built-in paper's home.
pub const PAPER: &str = "paper";

/// An arena as read.
pub struct Arena {
    pub home: Home,
    /// The truth the arena's file carried (a version 1 home file does), if any.
    pub world: Option<World>,
}

impl Arena {
    /// The arena of `--home FILE`, or the paper's home (also for `--home paper`).
    pub fn load(path: Option<&Path>) -> anyhow::Result<Arena> {
        let (home, world) = match path {
            Some(p) if p.as_os_str() != PAPER => Home::load_with_world(p)?,
            _ => (Home::paper(), Some(World::paper())),
        };
        Ok(Arena { home, world })
    }

    /// An arena of the binary's own data, named `file` in errors.
    pub fn parse(text: &str, file: &str) -> anyhow::Result<Arena> {
        let (home, world) = Home::read(text, file)?;
        Ok(Arena { home, world })
    }

    /// The simulator's truth: the world file of `--world FILE`, else the arena file's
    /// own, else one made from the arena and `seed` (`docs/home.md`, "A world from a
    /// seed").
    pub fn world(&self, file: Option<&Path>, seed: u64) -> anyhow::Result<World> {
        match (file, &self.world) {
            (Some(path), _) => World::load(path, &self.home)
                .with_context(|| format!("the world of {}", self.home.name)),
            (None, Some(world)) => Ok(world.clone()),
            (None, None) => Ok(World::generate(&self.home, seed)),
        }
    }
}
