//! `steward soak`: the experiment's trials back to back, first as they are (the
//! baseline), then with a fast camera publishing percepts at `--rate` a second for
//! `--seconds`, and last errands for one robot and one executive under the same camera
//! for `--errands`; the figures say whether the stream grew memory or delayed plans.

use super::arena::Arena;
use super::reasoning::Reasoning;
use crate::eval::{self, Profile};
use crate::soak::{self, PhaseSpec, SoakSpec};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Percepts a second the fast camera publishes in the loaded phase.
    #[arg(long, value_name = "HZ", default_value_t = 1000.0)]
    rate: f64,
    /// How long the loaded phase runs, in seconds.
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    seconds: f64,
    /// How long the baseline phase, without the camera, runs first (0 for none); as long
    /// as the loaded phase, it serves the same mix of trials.
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    baseline: f64,
    /// How long the last phase runs: errands for one robot and one executive, with the
    /// camera (0 for none).
    #[arg(long, value_name = "S", default_value_t = 60.0)]
    errands: f64,
    /// Simulated seconds per wall second: at 100, an order takes about a second.
    #[arg(long, value_name = "X", default_value_t = 100.0)]
    speed: f64,
    /// The seed of the trials (the same seed, the same orders and faults).
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// Print the figures as JSON.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    reasoning: Reasoning,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    anyhow::ensure!(
        args.rate.is_finite() && args.rate > 0.0 && args.rate <= 100_000.0,
        "--rate must be above 0 and at most 100000 percepts a second (it is {})",
        args.rate
    );
    for (flag, s) in [
        ("--seconds", args.seconds),
        ("--baseline", args.baseline),
        ("--errands", args.errands),
    ] {
        anyhow::ensure!(
            s.is_finite() && (0.0..=86_400.0).contains(&s),
            "{flag} must be between 0 and 86400 seconds (it is {s})"
        );
    }
    anyhow::ensure!(args.seconds > 0.0, "--seconds must be above 0");
    anyhow::ensure!(
        args.speed.is_finite() && args.speed > 0.0,
        "--speed must be above 0 (it is {})",
        args.speed
    );
    let arena = Arena::parse(eval::EXPERIMENT_HOME, "scenarios/experiment_home.json")?;
    let world = arena.world(None, args.seed)?;
    let mut phases = Vec::new();
    if args.baseline > 0.0 {
        phases.push(PhaseSpec {
            seconds: args.baseline,
            rate: 0.0,
            errands: false,
        });
    }
    phases.push(PhaseSpec {
        seconds: args.seconds,
        rate: args.rate,
        errands: false,
    });
    if args.errands > 0.0 {
        phases.push(PhaseSpec {
            seconds: args.errands,
            rate: args.rate,
            errands: true,
        });
    }
    let spec = SoakSpec {
        phases,
        speed: args.speed,
        seed: args.seed,
        profile: Profile::parse(eval::PAPER_PROFILE, "scenarios/profile.json")?,
        reasoner: args.reasoning.reasoner(),
    };
    let figures = soak::run(&spec, &arena.home, &world, &mut |line| eprintln!("{line}"))?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&figures)?);
    } else {
        for f in &figures {
            println!("{}", f.text());
        }
    }
    Ok(ExitCode::SUCCESS)
}
