//! GPSR end to end: each command of a file in the generator's format, in a world the
//! referee sets up for it (`referee`), spoken by the operator at the robot's start,
//! parsed, planned and carried out against the simulated robot across the real bridge,
//! and judged by the simulator from its truth.

use super::driver::serve;
use super::referee::referee;
use super::{Bench, Reasoner};
use std::collections::BTreeMap;
use std::time::Duration;
use steward_bridge::sim::judge::judge;
use steward_bridge::sim::{FaultRates, SimConfig};
use steward_core::home::Person;
use steward_core::world::OPERATOR;
use steward_core::{Home, World};
use steward_parser::gpsr::{Checker, Command};

/// How one command ended.
#[derive(Debug, Clone, serde::Serialize)]
pub struct CommandRecord {
    pub line: usize,
    pub category: String,
    pub text: String,
    pub understood: bool,
    pub done: bool,
    /// Where it failed: `not refereed`, `not understood`, `no plan`, `not done` (the
    /// judge's reason), `timed out`.
    pub failure: Option<String>,
    pub actions: usize,
    pub questions: usize,
    pub replans: usize,
    /// The actions that failed on the way (`action: the robot's reason`): the faults
    /// a command done recovered from.
    pub setbacks: Vec<String>,
    pub sim_seconds: f64,
    /// From the command to the first plan, ms.
    pub first_plan_ms: Option<f64>,
    /// How many times a person helped the robot (freed its stuck arm): the rules' human
    /// assistance.
    pub assists: usize,
    /// The points of the rules' score sheet ([`score`]).
    pub score: u32,
    #[serde(skip)]
    pub transcript: Vec<String>,
}

impl CommandRecord {
    /// The record of a command before it is run: nothing done yet.
    fn of(c: &Command) -> CommandRecord {
        CommandRecord {
            line: c.line,
            category: c.category.clone(),
            text: c.text.clone(),
            understood: false,
            done: false,
            failure: None,
            actions: 0,
            questions: 0,
            replans: 0,
            setbacks: Vec::new(),
            sim_seconds: 0.0,
            first_plan_ms: None,
            assists: 0,
            score: 0,
            transcript: Vec::new(),
        }
    }
}

/// Per category and overall.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Tally {
    pub total: usize,
    pub understood: usize,
    pub done: usize,
    /// Done with a person's help.
    pub assisted: usize,
    /// The points of all its commands, of `MAX_SCORE` each.
    pub score: u32,
}

/// The arena with the operator as one of its people: the person who gives the commands.
pub fn with_operator(home: &Home) -> Home {
    let mut h = home.clone();
    if h.person(OPERATOR).is_none() {
        h.people.push(Person {
            id: OPERATOR.to_string(),
            names: vec!["operator".to_string()],
        });
    }
    h
}

/// How long a command may take: simulated seconds (the rules' limit), and the wall
/// time after which a run that hangs is stopped.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub simulated: f64,
    pub wall: Duration,
}

/// Runs one command in a world of its own, made from `seed`.
pub fn command(
    home: &Home,
    checker: &Checker,
    faults: &FaultRates,
    reasoner: &Reasoner,
    c: &Command,
    seed: u64,
    limit: Limits,
) -> anyhow::Result<CommandRecord> {
    let mut rec = CommandRecord::of(c);
    let refereed = match checker.referee(&c.text).and_then(|cl| referee(home, &cl)) {
        Ok(r) => r,
        Err(why) => {
            rec.failure = Some(format!("not refereed: {why}"));
            return Ok(rec);
        }
    };
    let world = match World::generate_for(home, seed, &refereed.needs) {
        Ok(w) => w,
        Err(e) => {
            rec.failure = Some(format!("not refereed: {e}"));
            return Ok(rec);
        }
    };
    let sim = SimConfig {
        home: home.clone(),
        world: world.clone(),
        seed,
        faults: faults.clone(),
        speed: 2000.0,
        answers: true,
        ..SimConfig::default()
    };
    let mut bench = Bench::start(sim, reasoner)?;
    let order = serve(
        &mut bench.exec,
        &bench.parser,
        &bench.robot,
        OPERATOR,
        &c.text,
        "",
        limit.wall,
    );
    let after = bench.robot.sim_world();
    let _ = bench.sim.shutdown();
    rec.understood = !order
        .gave_up
        .as_deref()
        .is_some_and(|g| g.starts_with("the order was not understood"));
    rec.questions = order.questions;
    rec.replans = order.replans;
    rec.setbacks = order.setbacks.clone();
    rec.sim_seconds = order.sim_seconds;
    rec.first_plan_ms = order.plan_ms.first().copied();
    rec.actions = order
        .transcript
        .iter()
        .filter(|l| l.contains("] ") && l.ends_with("..."))
        .count();
    rec.transcript = order.transcript;
    match after {
        Ok(after) => {
            rec.assists = after.record.assists.len();
            let j = judge(home, &world, &after, &refereed.task);
            judged(&mut rec, j.done, j.why, order.gave_up.as_deref(), limit);
        }
        Err(e) => rec.failure = Some(format!("the simulator's truth was not read: {e}")),
    }
    rec.score = score(&rec);
    Ok(rec)
}

/// The judge's verdict on a command, and the time limit's: done, or where it failed.
fn judged(
    rec: &mut CommandRecord,
    done: bool,
    why: Option<String>,
    gave_up: Option<&str>,
    limit: Limits,
) {
    let late = rec.sim_seconds > limit.simulated;
    rec.done = done && !late;
    if late {
        rec.failure = Some(format!(
            "over the time limit: {:.0} of {:.0} simulated seconds",
            rec.sim_seconds, limit.simulated
        ));
    } else if !done {
        rec.failure = Some(match (gave_up, why) {
            (Some(g), _) if !rec.understood => format!("not understood: {g}"),
            (Some(g), _) => format!("gave up: {g}"),
            (None, why) => format!("not done: {}", why.unwrap_or_default()),
        });
    }
}

/// The most a command can score.
pub const MAX_SCORE: u32 = 400;

/// A command's points as the rules' GPSR score sheet gives them (RoboCup@Home 2024/25):
/// 50 for understanding it, 100 for a plan made for it, 250 for the task done (within
/// the time limit). Human assistance costs "a percentage penalty according to similar
/// penalties in other tests", which the sheet leaves to the referee: here half the
/// task's points each time a person freed the arm, at most all of them.
pub fn score(r: &CommandRecord) -> u32 {
    let task = if r.done {
        250u32.saturating_sub(125 * r.assists.min(2) as u32)
    } else {
        0
    };
    50 * u32::from(r.understood) + 100 * u32::from(r.first_plan_ms.is_some()) + task
}

/// The tallies per category, and of all.
pub fn tally(records: &[CommandRecord]) -> (BTreeMap<String, Tally>, Tally) {
    let mut per: BTreeMap<String, Tally> = BTreeMap::new();
    let mut all = Tally::default();
    for r in records {
        for t in [per.entry(r.category.clone()).or_default(), &mut all] {
            t.total += 1;
            t.understood += usize::from(r.understood);
            t.done += usize::from(r.done);
            t.assisted += usize::from(r.done && r.assists > 0);
            t.score += r.score;
        }
    }
    (per, all)
}

/// The table of a run, a line per category.
pub fn table(records: &[CommandRecord]) -> String {
    let (per, all) = tally(records);
    let mut out = format!(
        "{:<30} {:>6} {:>11} {:>6} {:>7} {:>7} {:>7}\n",
        "category", "total", "understood", "done", "done %", "helped", "score"
    );
    let line = |name: &str, t: &Tally| {
        format!(
            "{:<30} {:>6} {:>11} {:>6} {:>6.1}% {:>7} {:>6.1}%\n",
            name,
            t.total,
            t.understood,
            t.done,
            100.0 * t.done as f64 / t.total.max(1) as f64,
            t.assisted,
            100.0 * t.score as f64 / (MAX_SCORE as usize * t.total).max(1) as f64
        )
    };
    for (c, t) in &per {
        out.push_str(&line(c, t));
    }
    out.push_str(&line("all", &all));
    out
}

/// The ablation's table over GPSR commands: per variant, what was done and what it took.
pub fn ablation_table(rows: &[(String, Vec<CommandRecord>)]) -> String {
    let mut out = String::from(
        "| variant | done | score | replans a command | questions a command | simulated s a command |\n|---|---:|---:|---:|---:|---:|\n",
    );
    for (name, records) in rows {
        let (_, all) = tally(records);
        let n = records.len().max(1) as f64;
        let mean = |f: fn(&CommandRecord) -> f64| records.iter().map(f).sum::<f64>() / n;
        out.push_str(&format!(
            "| {name} | {} / {} ({:.1}%) | {:.1}% | {:.2} | {:.2} | {:.0} |\n",
            all.done,
            all.total,
            100.0 * all.done as f64 / n,
            100.0 * all.score as f64 / (MAX_SCORE as f64 * n),
            mean(|r| r.replans as f64),
            mean(|r| r.questions as f64),
            mean(|r| r.sim_seconds),
        ));
    }
    out
}
