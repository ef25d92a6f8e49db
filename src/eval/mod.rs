//! The paper's evaluation in simulation: its seven consecutive scenarios (section 6),
//! each a fault schedule, and its experiment of trials of consecutive orders until an
//! unrecoverable fault (Figure 4), with the statistics and the histogram.

pub mod driver;
pub mod gpsr;
pub mod plot;
pub mod referee;
#[cfg(test)]
mod robust;
pub mod stats;

use crate::cmd::arena::Arena;
use anyhow::Context;
pub use driver::OrderRecord;
use driver::serve;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Duration;
use steward_bridge::sim::{FaultRates, Schedule, SimConfig, SimHandle, spawn_embedded};
use steward_bridge::{Commander, Link};
use steward_core::Robot;
use steward_core::{DataError, Home, World};
use steward_executive::{ExecConfig, Executive};
use steward_parser::Parser;

/// The paper's home as its scenarios find it, their faults, and their orders.
pub const PAPER_HOME: &str = include_str!("../../scenarios/paper/home.json");
pub const PAPER_SCHEDULE: &str = include_str!("../../scenarios/paper/schedule.json");
pub const PAPER_ORDERS: &str = include_str!("../../scenarios/paper/orders.json");
/// The home of the experiment: the paper's, stocked with three of each drink.
pub const EXPERIMENT_HOME: &str = include_str!("../../scenarios/experiment_home.json");
/// The default profile of the experiment: fault rates and answer odds.
pub const PAPER_PROFILE: &str = include_str!("../../scenarios/profile.json");

/// How long one order may take before it counts as not served.
const ORDER_LIMIT: Duration = Duration::from_secs(120);

/// How the executive reasons: its settings, and the laws.
#[derive(Debug, Clone, Default)]
pub struct Reasoner {
    pub config: ExecConfig,
    pub laws: steward_reasoner::domain::Laws,
}

/// A robot, its executive, and a parser for its home.
pub struct Bench {
    pub sim: SimHandle,
    /// A handle on the executive's link to the robot, to read the simulator's truth.
    pub robot: Commander,
    pub exec: Executive,
    pub parser: Parser,
}

impl Bench {
    /// A simulated robot of `sim` (its arena and world), and an executive and a parser
    /// for the same arena, read once.
    pub fn start(sim: SimConfig, reasoner: &Reasoner) -> anyhow::Result<Bench> {
        Bench::start_with(sim, reasoner, |link| Box::new(link))
    }

    /// A bench whose executive reaches the robot through what `wrap` makes of the link.
    pub fn start_with(
        sim: SimConfig,
        reasoner: &Reasoner,
        wrap: impl FnOnce(Link) -> Box<dyn Robot>,
    ) -> anyhow::Result<Bench> {
        let home = sim.home.clone();
        let parser = Parser::from_home(&home)?;
        let handle = spawn_embedded(sim).context("starting the simulated robot")?;
        let link = Link::connect(&handle.link_config())?;
        link.wait_for_robot(Duration::from_secs(10))
            .context("the simulated robot did not appear")?;
        let robot = link.commander();
        let exec = Executive::new(
            home,
            reasoner.laws.clone(),
            wrap(link),
            reasoner.config.clone(),
        )?;
        Ok(Bench {
            sim: handle,
            robot,
            exec,
            parser,
        })
    }

    pub fn serve(&mut self, speaker: &str, text: &str, wants: &str) -> OrderRecord {
        serve(
            &mut self.exec,
            &self.parser,
            &self.robot,
            speaker,
            text,
            wants,
            ORDER_LIMIT,
        )
    }
}

#[derive(serde::Deserialize)]
struct Orders {
    orders: Vec<ScriptedOrder>,
}

/// One order of the paper's demonstration, in its words.
#[derive(serde::Deserialize, Clone)]
pub struct ScriptedOrder {
    pub scenario: u32,
    pub speaker: String,
    pub text: String,
    pub wants: String,
    pub story: String,
}

pub fn paper_orders() -> anyhow::Result<Vec<ScriptedOrder>> {
    let o: Orders = serde_json::from_str(PAPER_ORDERS).context("scenarios/paper/orders.json")?;
    Ok(o.orders)
}

/// Runs the paper's scenarios 1 to `upto` in one trial, as the paper did: what the robot
/// learns in one serves the next. `each` sees every order as it ends.
pub fn scenarios(
    upto: u32,
    seed: u64,
    reasoner: &Reasoner,
    each: &mut dyn FnMut(&ScriptedOrder, &OrderRecord),
) -> anyhow::Result<Vec<OrderRecord>> {
    let arena = Arena::parse(PAPER_HOME, "scenarios/paper/home.json")?;
    let world = arena.world(None, seed)?;
    let schedule = Schedule::parse(
        PAPER_SCHEDULE,
        "scenarios/paper/schedule.json",
        &arena.home,
        &world,
    )?;
    let sim = SimConfig {
        home: arena.home,
        world,
        seed,
        schedule,
        speed: 2000.0,
        answers: true,
        ..SimConfig::default()
    };
    let mut bench = Bench::start(sim, reasoner)?;
    let mut out = Vec::new();
    for o in paper_orders()?.into_iter().filter(|o| o.scenario <= upto) {
        let rec = bench.serve(&o.speaker, &o.text, &o.wants);
        each(&o, &rec);
        out.push(rec);
    }
    let _ = bench.sim.shutdown();
    Ok(out)
}

/// The experiment's settings.
#[derive(Debug, Clone)]
pub struct Profile {
    pub faults: FaultRates,
    /// A trial ends after this many orders even without a fault.
    pub max_orders: usize,
}

impl Profile {
    /// Reads a profile: `{"version": 1, "max_orders": N, "faults": {fault rates},
    /// "why": {...}}`, the fault rates in the simulator's format (docs/protocol.md).
    pub fn parse(text: &str, file: &str) -> anyhow::Result<Profile> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            version: u32,
            max_orders: usize,
            faults: FaultRates,
            #[serde(default)]
            #[allow(dead_code)]
            why: serde_json::Value,
        }
        let raw: Raw = steward_core::data::parse(text, file)?;
        if raw.version != 1 {
            return Err(DataError::version(
                file,
                format!(
                    "profile version {}, but this steward reads version 1",
                    raw.version
                ),
            )
            .into());
        }
        if raw.max_orders < 1 {
            return Err(DataError::invalid(file, "max_orders", "must be at least 1").into());
        }
        // Read in place, so that serde's line and column are the file's; the simulator's
        // own reader then checks the values.
        let faults = FaultRates::parse(
            &serde_json::to_string(&raw.faults)?,
            &format!("{file}: faults"),
        )?;
        Ok(Profile {
            faults,
            max_orders: raw.max_orders,
        })
    }
}

/// The orders of one trial: served until one is not, or the cap.
pub fn trial(
    home: &Home,
    world: &World,
    profile: &Profile,
    seed: u64,
    index: u64,
    reasoner: &Reasoner,
) -> anyhow::Result<Vec<OrderRecord>> {
    // Each order is a person asking for a kind of drink, both drawn from the home.
    anyhow::ensure!(
        !home.people.is_empty() && !home.kinds.is_empty(),
        "the home \"{}\" has {} people and {} kinds of thing; a trial's orders need at least one of each",
        home.name,
        home.people.len(),
        home.kinds.len()
    );
    let (sim, mut rng) = trial_setup(home, world, profile, seed, index);
    let mut bench = Bench::start(sim, reasoner)?;
    let out = trial_orders(&mut bench, profile, &mut rng, &mut |_| true);
    let _ = bench.sim.shutdown();
    Ok(out)
}

/// The simulated robot of trial `index` of the experiment with `seed`, and the random
/// numbers that choose its orders.
pub fn trial_setup(
    home: &Home,
    world: &World,
    profile: &Profile,
    seed: u64,
    index: u64,
) -> (SimConfig, ChaCha8Rng) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(1_000_003).wrapping_add(index));
    let sim = SimConfig {
        home: home.clone(),
        world: world.clone(),
        seed: rng.random(),
        faults: profile.faults.clone(),
        speed: 2000.0,
        answers: true,
        ..SimConfig::default()
    };
    (sim, rng)
}

/// Serves a trial's orders on `bench`, each a random person asking for a random drink,
/// until one is not served, the profile's cap, or `more` (seeing each order as it ends)
/// says to stop.
pub fn trial_orders(
    bench: &mut Bench,
    profile: &Profile,
    rng: &mut ChaCha8Rng,
    more: &mut dyn FnMut(&OrderRecord) -> bool,
) -> Vec<OrderRecord> {
    let home = bench.exec.home().clone();
    let mut out = Vec::new();
    for _ in 0..profile.max_orders {
        let person = &home.people[rng.random_range(0..home.people.len())];
        let kind = &home.kinds[rng.random_range(0..home.kinds.len())];
        let text = format!("bring me the {}", kind.names[0]);
        let rec = bench.serve(&person.id, &text, &kind.id);
        let more = more(&rec);
        let served = rec.served;
        out.push(rec);
        if !served || !more {
            break;
        }
    }
    out
}
