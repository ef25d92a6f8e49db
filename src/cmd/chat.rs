//! `steward` and `steward chat`: the conversation. With no connection flags the robot is
//! the simulated one, started in this process behind the same Zenoh protocol; with
//! `--connect` (or `--listen`, or `--config`) it is whatever robot answers there.

use super::arena::Arena;
use super::reasoning::Reasoning;
use super::sim::{SimOptions, ZenohArgs};
use crate::conversation::{Conversation, Options};
use anyhow::Context;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;
use steward_bridge::Link;
use steward_bridge::sim::{SimConfig, spawn_embedded};
use steward_executive::{ExecConfig, Executive};
use steward_parser::Parser;

#[derive(clap::Args, Default)]
pub struct Args {
    #[command(flatten)]
    pub zenoh: ZenohArgs,
    /// The arena (JSON, docs/home.md): its rooms, locations, people and kinds of thing;
    /// the paper's home if not given. Read once: the parser, the reasoner and the
    /// simulated robot share it.
    #[arg(long, value_name = "FILE")]
    pub home: Option<PathBuf>,
    /// Who speaks first (a person of the home; ':as NAME' changes it).
    #[arg(long, value_name = "NAME")]
    pub speaker: Option<String>,
    /// Print every action as it starts, and the world each plan assumes.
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
    /// The built-in simulated robot's settings.
    #[command(flatten)]
    pub sim: SimOptions,
    /// Simulated robot: its people answer the robot's questions themselves (by default
    /// the person at the keyboard answers).
    #[arg(long)]
    pub sim_answers: bool,
    /// Keep what the robot learns (where things are, the planes and symbols it made, the
    /// words it was taught, the orders it still owes) in FILE, saved after every change
    /// and restored at start.
    /// By default a real robot (--connect, --listen, --config) remembers in
    /// $XDG_STATE_HOME/steward/PREFIX.json; the built-in simulated robot, which starts
    /// afresh each time, remembers nothing.
    #[arg(long, value_name = "FILE", conflicts_with = "no_memory")]
    pub memory: Option<PathBuf>,
    /// Remember nothing across runs, even with a real robot.
    #[arg(long)]
    pub no_memory: bool,
}

/// Where a real robot's memory is kept by default: one file for each key prefix.
pub(super) fn default_memory(prefix: &str) -> Option<PathBuf> {
    let base = std::env::var_os("XDG_STATE_HOME")
        .filter(|p| !p.is_empty())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/state")))?;
    let name: String = prefix
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    Some(base.join("steward").join(format!("{name}.json")))
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let arena = Arena::load(args.home.as_deref())?;
    let home = &arena.home;
    let remote = !args.zenoh.connect.is_empty()
        || !args.zenoh.listen.is_empty()
        || args.zenoh.config.is_some();
    // The embedded robot lives as long as the conversation.
    let mut _sim = None;
    let bridge = if remote {
        anyhow::ensure!(
            !args.sim.any() && !args.sim_answers,
            "--seed, --speed, --faults, --schedule and --sim-answers are for the built-in simulated robot; with --connect, configure the robot itself"
        );
        args.zenoh.bridge_config()?
    } else {
        let mut config = SimConfig {
            answers: args.sim_answers,
            ..SimConfig::default()
        };
        args.sim.apply(&mut config, &arena)?;
        let sim = spawn_embedded(config).context("starting the simulated robot")?;
        let mut link = sim.link_config();
        if let Some(prefix) = &args.zenoh.prefix {
            link = link.with_prefix(prefix);
        }
        _sim = Some(sim);
        link
    };
    let link = Link::connect(&bridge).context("connecting to the robot")?;
    if remote {
        eprintln!(
            "steward: waiting for the robot under '{}' ...",
            link.prefix()
        );
    }
    link.wait_for_robot(if remote {
        bridge.robot_timeout()
    } else {
        Duration::from_secs(10)
    })
    .context("the robot did not appear")?;
    let config = exec_config(
        &args.reasoning,
        args.no_validation,
        args.max_replans,
        args.patience,
    )?;
    let parser = Parser::from_home(home)?;
    // The executive owns the link; the conversation keeps a handle for `:world`.
    let (robot, prefix) = (link.commander(), link.prefix().to_string());
    let exec = Executive::new(home.clone(), args.reasoning.laws(), Box::new(link), config)?;
    let speaker = first_speaker(home, args.speaker.as_deref())?;
    let memory = match (&args.memory, args.no_memory, remote) {
        (Some(path), _, _) => Some(path.clone()),
        (None, false, true) => default_memory(&prefix),
        _ => None,
    };
    let mut conversation = Conversation::new(exec, parser, robot, &speaker, args.verbose);
    if let Some(path) = &memory {
        conversation.remember_in(path)?;
    }
    conversation.run(&Options {
        interactive: std::io::stdin().is_terminal(),
        drain: Duration::from_secs(120),
    })?;
    Ok(ExitCode::SUCCESS)
}

/// How long the robot waits for people.
#[derive(clap::Args, Default, Clone, Copy)]
pub struct Patience {
    /// How long a person asked a question may take to answer, in seconds (default
    /// 20): then the robot asks again, and after as long again in silence it says so
    /// and searches (or asks someone else the laws allow).
    #[arg(long, value_name = "SECONDS")]
    pub answer_wait: Option<f64>,
}

/// The executive's settings from the command line's.
pub(super) fn exec_config(
    reasoning: &Reasoning,
    no_validation: bool,
    max_replans: Option<u32>,
    patience: Patience,
) -> anyhow::Result<ExecConfig> {
    let mut config = ExecConfig {
        validate: !no_validation,
        ..ExecConfig::default()
    };
    if let Some(s) = patience.answer_wait {
        anyhow::ensure!(
            s.is_finite() && s > 0.0 && s < 1e6,
            "--answer-wait {s}: give a number of seconds above 0"
        );
        config.answer_wait = Duration::from_secs_f64(s);
    }
    if let Some(n) = max_replans {
        config.max_replans = n;
    }
    for m in &reasoning.without {
        m.switch_off(&mut config);
    }
    config.limits.budget = reasoning.budget();
    config.deadlines.scale = reasoning.deadline_scale;
    Ok(config)
}

/// Who speaks when nobody said: `--speaker`, else the home's first person.
pub(super) fn first_speaker(
    home: &steward_core::home::Home,
    speaker: Option<&str>,
) -> anyhow::Result<String> {
    Ok(match speaker {
        Some(s) => home
            .people
            .iter()
            .find(|p| p.id == s || p.names.iter().any(|n| n.eq_ignore_ascii_case(s)))
            .map(|p| p.id.clone())
            .with_context(|| format!("--speaker {s}: no such person in the home"))?,
        None => home
            .people
            .first()
            .map(|p| p.id.clone())
            .unwrap_or_else(|| "someone".into()),
    })
}
