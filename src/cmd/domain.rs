//! Loading the domain the reasoning subcommands work on: the serve-drink laws with a
//! home, or a BC file of one's own.

use std::path::PathBuf;
use steward_core::home::Home;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::domain::serve_drink;

pub struct DomainArgs {
    /// A BC file of laws; `None` for the built-in serve-drink laws.
    pub domain: Option<PathBuf>,
    /// A home file; `Some("paper")` for the built-in home.
    pub home: Option<PathBuf>,
    /// Whether the built-in home is used when none is given.
    pub home_always: bool,
}

pub struct Loaded {
    pub description: Description,
    pub home: Option<Home>,
}

pub fn load_home(path: &Option<PathBuf>) -> anyhow::Result<Home> {
    Ok(super::arena::Arena::load(path.as_deref())?.home)
}

pub fn load_domain(args: &DomainArgs) -> anyhow::Result<Loaded> {
    let with_home = args.home.is_some() || (args.home_always && args.domain.is_none());
    let home = if with_home {
        Some(load_home(&args.home)?)
    } else {
        None
    };
    let description = match (&args.domain, &home) {
        (None, Some(h)) => serve_drink(h, None)?,
        (None, None) => serve_drink(&Home::paper(), None)?,
        (Some(path), Some(h)) => serve_drink(h, Some(path))?,
        (Some(path), None) => bc::load(path)?,
    };
    Ok(Loaded { description, home })
}
