//! `steward eval`: the paper's evaluation in simulation. `--scenario K` replays its
//! demonstration trial up to scenario K (the scenarios build on each other: what the
//! robot learns in one serves the next); `--trials N` runs its experiment.

use super::arena::Arena;
use super::reasoning::{Mechanism, Reasoning};
use crate::eval::{self, Profile, Reasoner, stats};
use anyhow::Context;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// Replay the paper's seven scenarios up to this one (1 to 7), printing every
    /// utterance, action, percept-driven update and replan.
    #[arg(long, value_name = "K", conflicts_with = "trials", value_parser = clap::value_parser!(u32).range(1..=7))]
    scenario: Option<u32>,
    /// Run the experiment: this many trials of consecutive orders, each until an order
    /// is not served or the profile's cap.
    #[arg(long, value_name = "N")]
    trials: Option<usize>,
    /// The seed of the experiment: the same seed, the same trials.
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,
    /// The experiment's profile (JSON): fault rates, answer odds, the cap on orders a
    /// trial; scenarios/profile.json by default, which says how each rate was chosen.
    #[arg(long, value_name = "FILE")]
    profile: Option<PathBuf>,
    /// The arena of the experiment; by default the paper's home, stocked with three of
    /// each drink (scenarios/experiment_home.json), so that a trial's orders can be
    /// served.
    #[arg(long, value_name = "FILE")]
    home: Option<PathBuf>,
    /// Where things and people really are (a world file); by default the arena file's
    /// own truth, else a world made from the arena and the seed.
    #[arg(long, value_name = "FILE")]
    world: Option<PathBuf>,
    /// Print the figures as JSON (and the orders of every trial).
    #[arg(long)]
    json: bool,
    /// Where to write the histogram of orders served per trial (SVG).
    #[arg(
        long,
        value_name = "FILE",
        default_value = "steward-eval-histogram.svg"
    )]
    histogram: PathBuf,
    /// Print every trial's conversation.
    #[arg(long, short)]
    verbose: bool,
    /// Run the experiment (or, with --gpsr, the commands) once with every mechanism of
    /// the paper's framework and once without each (see --without), on the same seeds,
    /// and print one table of what each is worth.
    #[arg(long, conflicts_with = "scenario")]
    ablation: bool,
    /// Run the RoboCup@Home GPSR commands of FILE (the generator's format: a header
    /// 'category<TAB>command', then a command a line), each in a world set up for it from
    /// --home (an arena file, required) and the seed, judged by the simulator.
    #[arg(long, value_name = "FILE.tsv", conflicts_with_all = ["scenario", "trials"], requires = "home")]
    gpsr: Option<PathBuf>,
    /// With --gpsr: only the first N commands.
    #[arg(long, value_name = "N", requires = "gpsr")]
    commands: Option<usize>,
    /// With --gpsr: only the first N commands of each category (before --commands), a
    /// sample of every kind of command.
    #[arg(long, value_name = "N", requires = "gpsr")]
    per_category: Option<usize>,
    /// With --gpsr: the simulated seconds a command may take. The rules give the test 7
    /// minutes for three commands (140 s each, the timer stopped between them); the
    /// default is more lenient, so that a slow command is seen as slow, not lost.
    #[arg(long, value_name = "S", default_value_t = 300, requires = "gpsr")]
    time_limit: u64,
    /// With --gpsr: also draw the done rate of each category as bars into this SVG file.
    #[arg(long, value_name = "FILE.svg", requires = "gpsr")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    reasoning: Reasoning,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut reasoner = args.reasoning.reasoner();
    if let Some(file) = &args.gpsr {
        reasoner.laws = steward_reasoner::domain::Laws::Gpsr;
        return gpsr(&args, file, &reasoner);
    }
    if let Some(k) = args.scenario {
        return scenarios(k, args.seed, &reasoner, args.json);
    }
    let n = args.trials.unwrap_or(45);
    anyhow::ensure!(n >= 1, "--trials must be at least 1");
    let profile = profile(args.profile.as_deref())?;
    let arena = match &args.home {
        Some(p) => Arena::load(Some(p))?,
        None => Arena::parse(eval::EXPERIMENT_HOME, "scenarios/experiment_home.json")?,
    };
    let world = arena.world(args.world.as_deref(), args.seed)?;
    let home = &arena.home;
    let run = |reasoner: &Reasoner, label: &str| -> anyhow::Result<_> {
        let start = Instant::now();
        let mut trials = Vec::new();
        for i in 0..n {
            let t = eval::trial(home, &world, &profile, args.seed, i as u64, reasoner)?;
            let served = t.iter().filter(|o| o.served).count();
            progress(
                &format!("{label}trial {:>3}/{n}: {served} served", i + 1),
                i + 1,
                n,
            );
            if args.verbose && std::io::stderr().is_terminal() {
                eprintln!();
                for o in &t {
                    for l in &o.transcript {
                        eprintln!("    {l}");
                    }
                }
            }
            std::io::stderr().flush().ok();
            trials.push(t);
        }
        if std::io::stderr().is_terminal() {
            eprintln!();
        }
        let summary = stats::summarise(&trials, start.elapsed().as_secs_f64());
        Ok((trials, summary))
    };
    if args.ablation {
        return ablation(&run, &reasoner, args.json);
    }
    let (trials, summary) = run(&reasoner, "")?;
    let title = format!("orders served per trial ({n} trials, seed {})", args.seed);
    let plotted = crate::eval::plot::histogram(&summary.histogram, &title, &args.histogram);
    if args.json {
        let v = serde_json::json!({ "seed": args.seed, "summary": summary, "trials": trials });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print!("{}", summary.text());
    }
    match plotted {
        Ok(()) => eprintln!("histogram written to {}", args.histogram.display()),
        Err(e) => eprintln!("steward: could not write the histogram: {e}"),
    }
    Ok(ExitCode::SUCCESS)
}

/// The trials of one run of the experiment, and their figures.
type Run = (Vec<Vec<eval::OrderRecord>>, stats::Summary);

/// The experiment with every mechanism, then without each one, and the table.
fn ablation(
    run: &dyn Fn(&Reasoner, &str) -> anyhow::Result<Run>,
    reasoner: &Reasoner,
    json: bool,
) -> anyhow::Result<ExitCode> {
    let mut rows = vec![("all".to_string(), run(reasoner, "all mechanisms: ")?.1)];
    for m in Mechanism::ALL {
        let mut r = reasoner.clone();
        m.switch_off(&mut r.config);
        let label = format!("without {}: ", m.name());
        rows.push((format!("without {}", m.name()), run(&r, &label)?.1));
    }
    if json {
        let v: Vec<_> = rows
            .iter()
            .map(|(name, s)| serde_json::json!({ "variant": name, "summary": s }))
            .collect();
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print!("{}", stats::ablation_table(&rows));
    }
    Ok(ExitCode::SUCCESS)
}

fn scenarios(upto: u32, seed: u64, reasoner: &Reasoner, json: bool) -> anyhow::Result<ExitCode> {
    let mut printed = Vec::new();
    let records = eval::scenarios(upto, seed, reasoner, &mut |o, rec| {
        if !json {
            println!("== scenario {}: {}", o.scenario, o.story);
            for l in &rec.transcript {
                println!("{l}");
            }
            let outcome = if rec.served {
                format!("served: {} got the {}", o.speaker, o.wants)
            } else {
                format!(
                    "not served: {}",
                    rec.gave_up
                        .clone()
                        .unwrap_or_else(|| "the wrong drink".into())
                )
            };
            println!(
                "-> {outcome} ({} question(s), {} replan(s))\n",
                rec.questions, rec.replans
            );
        }
        printed.push(o.scenario);
    })?;
    let served = records.iter().filter(|r| r.served).count();
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({ "scenarios": records, "served": served })
            )?
        );
    } else {
        println!("{served} of {} orders served.", records.len());
    }
    Ok(ExitCode::SUCCESS)
}

/// `--gpsr FILE`: every command in a world of its own, on the machine's cores.
fn gpsr(args: &Args, file: &std::path::Path, reasoner: &Reasoner) -> anyhow::Result<ExitCode> {
    use crate::eval::gpsr as g;
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let commands = gpsr_commands(args, file)?;
    let arena = Arena::load(args.home.as_deref())?;
    let home = g::with_operator(&arena.home);
    let profile = profile(args.profile.as_deref())?;
    let parser = steward_parser::Parser::from_home(&home)?;
    let checker = steward_parser::gpsr::Checker::new(&parser);
    // The time limit is the simulated one: the simulator's clock stands while steward
    // reasons, so a loaded machine does not change what is done. The wall clock only
    // stops a run that hangs (the simulator runs at 2000 simulated seconds a wall second).
    let limit = g::Limits {
        simulated: args.time_limit as f64,
        wall: std::time::Duration::from_secs_f64(args.time_limit as f64 / 2000.0 + 900.0),
    };
    // Every command of the file, on the machine's cores, with one reasoner.
    let run = |reasoner: &Reasoner, label: &str| -> anyhow::Result<Vec<g::CommandRecord>> {
        let next = AtomicUsize::new(0);
        let out = Mutex::new(Vec::new());
        let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
        let start = Instant::now();
        std::thread::scope(|s| {
            for _ in 0..threads {
                s.spawn(|| {
                    loop {
                        let i = next.fetch_add(1, Ordering::SeqCst);
                        let Some(c) = commands.get(i) else { break };
                        let seed = args
                            .seed
                            .wrapping_mul(1_000_003)
                            .wrapping_add(c.line as u64);
                        let rec =
                            g::command(&home, &checker, &profile.faults, reasoner, c, seed, limit);
                        let mut out = out.lock().unwrap_or_else(|e| e.into_inner());
                        out.push(rec);
                        progress(
                            &format!("{label}GPSR command {:>4}/{}", out.len(), commands.len()),
                            out.len(),
                            commands.len(),
                        );
                    }
                });
            }
        });
        let took = start.elapsed().as_secs_f64();
        if std::io::stderr().is_terminal() {
            eprintln!(" ({took:.0} s)");
        } else {
            eprintln!("{label}GPSR commands: {} in {took:.0} s", commands.len());
        }
        let mut records = Vec::new();
        for r in out.into_inner().unwrap_or_else(|e| e.into_inner()) {
            records.push(r?);
        }
        records.sort_by_key(|r| r.line);
        Ok(records)
    };
    if args.ablation {
        return gpsr_ablation(&run, reasoner, args.json);
    }
    let records = run(reasoner, "")?;
    gpsr_report(args, file, &records)?;
    Ok(ExitCode::SUCCESS)
}

/// The commands of `--gpsr FILE` that `--per-category` and `--commands` take.
fn gpsr_commands(
    args: &Args,
    file: &std::path::Path,
) -> anyhow::Result<Vec<steward_parser::gpsr::Command>> {
    let text =
        std::fs::read_to_string(file).with_context(|| format!("cannot read {}", file.display()))?;
    let mut commands =
        steward_parser::gpsr::read(&text).with_context(|| file.display().to_string())?;
    if let Some(n) = args.per_category {
        let mut seen: std::collections::HashMap<String, usize> = Default::default();
        commands.retain(|c| {
            let k = seen.entry(c.category.clone()).or_default();
            *k += 1;
            *k <= n
        });
    }
    if let Some(n) = args.commands {
        commands.truncate(n);
    }
    Ok(commands)
}

/// What a GPSR run shows: the transcripts (`--verbose`), the plot, and the table or
/// the JSON document.
fn gpsr_report(
    args: &Args,
    file: &std::path::Path,
    records: &[crate::eval::gpsr::CommandRecord],
) -> anyhow::Result<()> {
    use crate::eval::gpsr as g;
    if args.verbose {
        for r in records {
            eprintln!("== line {} ({}): {}", r.line, r.category, r.text);
            for l in &r.transcript {
                eprintln!("    {l}");
            }
            eprintln!("    => {}", r.failure.as_deref().unwrap_or("done"));
        }
    }
    if let Some(path) = &args.plot {
        let (per, all) = g::tally(records);
        let mut rows: Vec<(String, usize, usize)> = per
            .iter()
            .map(|(c, t)| (c.clone(), t.done, t.total))
            .collect();
        rows.push(("all".to_string(), all.done, all.total));
        let title = format!(
            "GPSR: {} of {} commands done ({})",
            all.done,
            all.total,
            file.file_name()
                .map_or_else(String::new, |f| f.to_string_lossy().into_owned())
        );
        crate::eval::plot::done_rates(&rows, &title, path)
            .with_context(|| format!("drawing {}", path.display()))?;
        eprintln!("the done rate of each category: {}", path.display());
    }
    if args.json {
        let (per, all) = g::tally(records);
        let v = serde_json::json!({ "seed": args.seed, "categories": per, "all": all, "commands": records });
        println!("{}", serde_json::to_string(&v)?);
    } else {
        print!("{}", g::table(records));
        for r in records.iter().filter(|r| !r.done) {
            println!(
                "  line {} ({}): {}",
                r.line,
                r.category,
                r.failure.as_deref().unwrap_or("")
            );
        }
    }
    Ok(())
}

/// The GPSR commands with every mechanism, then without each one, and the table.
fn gpsr_ablation(
    run: &dyn Fn(&Reasoner, &str) -> anyhow::Result<Vec<crate::eval::gpsr::CommandRecord>>,
    reasoner: &Reasoner,
    json: bool,
) -> anyhow::Result<ExitCode> {
    use crate::eval::gpsr as g;
    let mut rows = vec![("all".to_string(), run(reasoner, "all mechanisms: ")?)];
    for m in Mechanism::ALL {
        let mut r = reasoner.clone();
        m.switch_off(&mut r.config);
        let label = format!("without {}: ", m.name());
        rows.push((format!("without {}", m.name()), run(&r, &label)?));
    }
    if json {
        let v: Vec<_> = rows
            .iter()
            .map(|(name, records)| {
                let (per, all) = g::tally(records);
                serde_json::json!({ "variant": name, "categories": per, "all": all, "commands": records })
            })
            .collect();
        println!("{}", serde_json::to_string(&v)?);
    } else {
        print!("{}", g::ablation_table(&rows));
    }
    Ok(ExitCode::SUCCESS)
}

/// The fault profile of `--profile`, or the experiment's.
fn profile(path: Option<&std::path::Path>) -> anyhow::Result<Profile> {
    match path {
        Some(p) => {
            let text =
                std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
            Profile::parse(&text, &p.display().to_string())
        }
        None => Profile::parse(eval::PAPER_PROFILE, "scenarios/profile.json"),
    }
}

/// Shows how far a long run is: on a terminal one line rewritten in place; otherwise (a
/// log, a pipe) a line of its own every tenth of the run and at its end, so that the
/// lines do not run together.
fn progress(line: &str, done: usize, total: usize) {
    if std::io::stderr().is_terminal() {
        eprint!("\r{line}{:20}", "");
        std::io::stderr().flush().ok();
    } else if done == total || done.is_multiple_of(total.div_ceil(10).max(1)) {
        eprintln!("{line}");
    }
}
