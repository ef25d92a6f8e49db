//! `steward serve`: the brain as a service, for a launch file or systemd. No terminal:
//! what people say arrives on the robot's `speech/heard` key with its speaker, every
//! reply goes out through the robot's speaker, and what happens is logged to stderr with
//! levels and timestamps. It never ends on its own: not at the end of stdin, not when
//! the robot is not there yet (it waits, saying so in the log every so often), not when
//! the robot goes away (the order waits); and what it learned and owes is kept in the
//! memory file, so a restart of steward itself loses nothing.

use super::arena::Arena;
use super::chat::{Patience, default_memory, exec_config, first_speaker};
use super::reasoning::Reasoning;
use super::sim::ZenohArgs;
use crate::conversation::Conversation;
use anyhow::Context;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;
use steward_bridge::Link;
use steward_executive::Executive;
use steward_parser::Parser;
use tracing::{info, warn};

/// How often the log says that steward still waits for the robot.
const WAITING_SAID_EVERY: Duration = Duration::from_secs(30);

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub zenoh: ZenohArgs,
    /// The arena (JSON, docs/home.md); the paper's home if not given.
    #[arg(long, value_name = "FILE")]
    pub home: Option<PathBuf>,
    /// Whose words a `heard` message without a speaker is (a person of the home). Without
    /// it, the robot asks such a speaker their name first, and takes later speech with
    /// no speaker for theirs.
    #[arg(long, value_name = "NAME")]
    pub speaker: Option<String>,
    /// Log the planner's reasoning too (plans, assumptions, percepts, in ASP). The log's
    /// filter can also be set with STEWARD_LOG (as RUST_LOG: `debug`, `steward=info`).
    #[arg(long, short)]
    pub verbose: bool,
    /// Replans an order may take before the robot gives up on it (default 12).
    #[arg(long, value_name = "N")]
    pub max_replans: Option<u32>,
    #[command(flatten)]
    pub reasoning: Reasoning,
    /// Do not check the rest of the plan in the background when percepts arrive.
    #[arg(long)]
    pub no_validation: bool,
    #[command(flatten)]
    pub patience: Patience,
    /// Keep what the robot learns and the orders it owes in FILE (default
    /// $XDG_STATE_HOME/steward/PREFIX.json).
    #[arg(long, value_name = "FILE", conflicts_with = "no_memory")]
    pub memory: Option<PathBuf>,
    /// Remember nothing across runs.
    #[arg(long)]
    pub no_memory: bool,
}

/// The log on stderr: levels and timestamps, steward's lines at `info` (the planner's
/// at `debug` with `-v`), the libraries' only from `warn`.
fn start_log(verbose: bool) {
    let default = if verbose {
        "warn,steward=debug"
    } else {
        "warn,steward=info"
    };
    let filter = tracing_subscriber::EnvFilter::try_from_env("STEWARD_LOG")
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_target(false)
        .try_init();
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    start_log(args.verbose);
    let arena = Arena::load(args.home.as_deref())?;
    let home = &arena.home;
    let bridge = args.zenoh.bridge_config()?;
    let link = connect(&bridge);
    let prefix = link.prefix().to_string();
    wait_for_robot(&link);
    let config = exec_config(
        &args.reasoning,
        args.no_validation,
        args.max_replans,
        args.patience,
    )?;
    let parser = Parser::from_home(home)?;
    let robot = link.commander();
    let exec = Executive::new(home.clone(), args.reasoning.laws(), Box::new(link), config)?;
    // Without --speaker, speech heard with no speaker is from someone to ask the name of.
    let speaker = match &args.speaker {
        Some(s) => first_speaker(home, Some(s))?,
        None => String::new(),
    };
    let mut conversation = Conversation::new(exec, parser, robot, &speaker, args.verbose);
    let memory = match (&args.memory, args.no_memory) {
        (Some(path), _) => Some(path.clone()),
        (None, false) => default_memory(&prefix),
        (None, true) => None,
    };
    if let Some(path) = &memory {
        conversation
            .remember_in(path)
            .with_context(|| format!("the memory {}", path.display()))?;
        info!("memory kept in {}", path.display());
    }
    info!("serving under '{prefix}': listening on speech/heard");
    conversation.serve(WAITING_SAID_EVERY);
}

/// The session to the robot's network, tried again until it opens (a client's router
/// may not be up yet).
fn connect(bridge: &steward_bridge::BridgeConfig) -> Link {
    loop {
        match Link::connect(bridge) {
            Ok(link) => return link,
            Err(e) => {
                warn!("cannot open the Zenoh session yet ({e}); trying again in 5 s");
                std::thread::sleep(Duration::from_secs(5));
            }
        }
    }
}

/// Waits for the robot's liveliness token for as long as it takes.
fn wait_for_robot(link: &Link) {
    info!("waiting for the robot under '{}' ...", link.prefix());
    while link.wait_for_robot(WAITING_SAID_EVERY).is_err() {
        info!(
            "still waiting for the robot under '{}' (no liveliness token yet)",
            link.prefix()
        );
    }
    info!("the robot is there");
}
