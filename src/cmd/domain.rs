//! Loading the domain the reasoning subcommands work on: the serve-drink laws with a
//! home, or a BC file of one's own.

use std::path::PathBuf;
use steward_core::home::Home;
use steward_reasoner::bc::{self, Description};
use steward_reasoner::domain::{Extra, Laws, described};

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
    // `--domain gpsr` and `--domain serve-drink` name the built-in laws, with a home.
    let laws = args
        .domain
        .as_ref()
        .map(|p| Laws::from_arg(&p.to_string_lossy()));
    let builtin = matches!(laws, None | Some(Laws::ServeDrink | Laws::Gpsr));
    let with_home = args.home.is_some() || (builtin && (args.home_always || laws.is_some()));
    let home = if with_home {
        let home = load_home(&args.home)?;
        // The GPSR laws plan for commands the operator gives, as in `eval --gpsr`.
        Some(if matches!(laws, Some(Laws::Gpsr)) {
            crate::eval::gpsr::with_operator(&home)
        } else {
            home
        })
    } else {
        None
    };
    // The GPSR laws plan for a described person with a guest: someone not met yet (two,
    // for a command about two people described: "tell the pose of the person at the
    // couch to the person at the exit").
    let extra = match (&laws, &home) {
        (Some(Laws::Gpsr), Some(h)) if h.guests => Extra {
            guests: vec!["guest1".into(), "guest2".into()],
            ..Extra::default()
        },
        _ => Extra::default(),
    };
    let description = match (&laws, &home) {
        (Some(Laws::File(path)), None) => bc::load(path)?,
        (laws, Some(h)) => described(h, laws.as_ref().unwrap_or(&Laws::ServeDrink), &extra)?,
        (laws, None) => described(
            &Home::paper(),
            laws.as_ref().unwrap_or(&Laws::ServeDrink),
            &Extra::default(),
        )?,
    };
    Ok(Loaded { description, home })
}
