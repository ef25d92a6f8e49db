//! `steward sim`: the simulated robot as a Zenoh node of its own, for `steward chat
//! --connect` (or any other executive speaking `docs/protocol.md`) to drive.
//!
//! It runs until Ctrl-C, or until its standard input ends when that is a terminal or a
//! pipe; a line `world` prints the simulator's truth, `quit` stops it.

use super::arena::Arena;
use anyhow::Context;
use std::io::{BufRead, IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;
use steward_bridge::sim::{FaultRates, Schedule, SimConfig};
use steward_bridge::{BridgeConfig, Mode};

/// Where the node listens when told nothing else: loopback only.
pub const DEFAULT_LISTEN: &str = "tcp/127.0.0.1:7447";

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub zenoh: ZenohArgs,
    /// The arena (JSON, docs/home.md): rooms, locations, people, kinds of thing; the
    /// paper's home if not given.
    #[arg(long, value_name = "FILE")]
    pub home: Option<PathBuf>,
    #[command(flatten)]
    pub sim: SimOptions,
    /// Simulated people do not answer questions; a person at the keyboard does.
    #[arg(long)]
    pub no_answers: bool,
    /// Do not log each action to stderr.
    #[arg(long)]
    pub quiet: bool,
    /// Also publish the camera's picture RATE times a second, besides the percepts of
    /// the actions: a robot whose perception floods (for testing a brain under load).
    #[arg(long, value_name = "RATE")]
    pub flood: Option<f64>,
}

/// How the simulated robot behaves: the flags `steward sim` and the built-in robot of
/// `steward` share.
#[derive(clap::Args, Default)]
pub struct SimOptions {
    /// The seed of every random choice: the same seed, the same run.
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Simulated seconds per wall second (default 200; 1 is real time).
    #[arg(long, value_name = "X")]
    pub speed: Option<f64>,
    /// Fault rates (JSON), e.g. bridge/data/faults_paper.json; no faults if not given.
    #[arg(long, value_name = "FILE")]
    pub faults: Option<PathBuf>,
    /// A fault schedule (JSON) that scripts a scenario; see docs/protocol.md.
    #[arg(long, value_name = "FILE")]
    pub schedule: Option<PathBuf>,
    /// Where things and people really are (a world file, docs/home.md); by default the
    /// truth of a version 1 home file, else a world made from the arena and the seed.
    #[arg(long, value_name = "FILE")]
    pub world: Option<PathBuf>,
}

impl SimOptions {
    /// Whether any of these flags was given.
    pub fn any(&self) -> bool {
        self.seed.is_some()
            || self.speed.is_some()
            || self.faults.is_some()
            || self.schedule.is_some()
            || self.world.is_some()
    }

    /// Sets the arena and what the flags say in a simulator's configuration.
    pub fn apply(&self, config: &mut SimConfig, arena: &Arena) -> anyhow::Result<()> {
        if let Some(seed) = self.seed {
            config.seed = seed;
        }
        config.home = arena.home.clone();
        config.world = arena.world(self.world.as_deref(), config.seed)?;
        if let Some(speed) = self.speed {
            anyhow::ensure!(
                speed.is_finite() && speed > 0.0,
                "--speed {speed}: give a number above 0"
            );
            config.speed = speed;
        }
        if let Some(path) = &self.faults {
            config.faults = FaultRates::load(path)?;
        }
        if let Some(path) = &self.schedule {
            config.schedule = Schedule::load(path, &config.home, &config.world)?;
        }
        Ok(())
    }
}

/// How to reach the Zenoh network: the flags every Zenoh subcommand shares. A flag
/// given wins over the same setting in `--config`.
#[derive(clap::Args, Default)]
pub struct ZenohArgs {
    /// Listen on this Zenoh endpoint, such as tcp/127.0.0.1:7447 (may be repeated).
    #[arg(long, value_name = "EP")]
    pub listen: Vec<String>,
    /// Connect to this Zenoh endpoint (may be repeated).
    #[arg(long, value_name = "EP")]
    pub connect: Vec<String>,
    /// The Zenoh mode: peer or client.
    #[arg(long, value_name = "peer|client")]
    pub mode: Option<Mode>,
    /// The robot's key prefix (default steward/robot1).
    #[arg(long, value_name = "P")]
    pub prefix: Option<String>,
    /// A bridge configuration file (JSON); see docs/protocol.md.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
}

impl ZenohArgs {
    /// The bridge settings: the file's, then the flags'.
    pub fn bridge_config(&self) -> anyhow::Result<BridgeConfig> {
        let mut config = match &self.config {
            Some(path) => BridgeConfig::load(path)?,
            None => BridgeConfig::default(),
        };
        if !self.listen.is_empty() {
            config.listen = Some(self.listen.clone());
        }
        if !self.connect.is_empty() {
            config.connect = Some(self.connect.clone());
        }
        if let Some(mode) = self.mode {
            config.mode = Some(mode);
        }
        if let Some(prefix) = &self.prefix {
            config.prefix = prefix.clone();
        }
        config.check()?;
        Ok(config)
    }
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut bridge = args.zenoh.bridge_config()?;
    if bridge.listen.is_none() && bridge.connect.is_none() && bridge.zenoh_config.is_none() {
        bridge.listen = Some(vec![DEFAULT_LISTEN.to_string()]);
    }
    let arena = Arena::load(args.home.as_deref())?;
    let mut config = SimConfig {
        answers: !args.no_answers,
        log: !args.quiet,
        ..SimConfig::default()
    };
    args.sim.apply(&mut config, &arena)?;
    let (seed, speed) = (config.seed, config.speed);
    let robot =
        steward_bridge::sim::spawn(&bridge, config).context("starting the simulated robot")?;
    let listen = bridge.listen.clone().unwrap_or_default();
    let connect = bridge.connect.clone().unwrap_or_default();
    let mut line = format!("steward sim: ready under '{}'", robot.prefix());
    if !listen.is_empty() {
        line += &format!(", listening on {}", listen.join(", "));
    }
    if !connect.is_empty() {
        line += &format!(", connecting to {}", connect.join(", "));
    }
    let flood = match args.flood {
        Some(rate) => Some(robot.stream_percepts(rate).context("--flood")?),
        None => None,
    };
    println!("{line} (seed {seed}, speed {speed}x); Ctrl-C to stop");
    std::io::stdout().flush().ok();

    if reads_stdin() {
        for line in std::io::stdin().lock().lines() {
            let Ok(line) = line else { break };
            match line.trim() {
                "quit" | "exit" => break,
                "world" => print!("{}", robot.world().describe()),
                "" => {}
                other => println!("steward sim: '{other}'? type 'world' or 'quit'"),
            }
            std::io::stdout().flush().ok();
        }
    } else {
        while robot.is_running() {
            std::thread::sleep(Duration::from_millis(200));
        }
    }
    if let Some(stream) = flood {
        stream.stop()?;
    }
    robot.shutdown()?;
    Ok(ExitCode::SUCCESS)
}

/// Whether standard input is worth reading: a terminal or a pipe, whose end means
/// "stop". `/dev/null` (a background job) ends at once and means nothing.
fn reads_stdin() -> bool {
    let stdin = std::io::stdin();
    if stdin.is_terminal() {
        return true;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        match std::fs::metadata("/dev/stdin") {
            Ok(m) => !m.file_type().is_char_device(),
            Err(_) => false,
        }
    }
    #[cfg(not(unix))]
    {
        true
    }
}
