//! The figures of `docs/performance.md`, "Larger domains": steward's planner against
//! clingo's own incremental mode on the same program, in one run. For each domain, the
//! program `steward compile FILE.bc --query LABEL` prints is written out with
//! `#include <incmode>.` before it and solved by the `clingo` package for Python
//! (`incmode.py` beside this file), timed by clingo's own `Time :` line; steward plans
//! the same query in this process (translation, grounding, solving and the replay of
//! the plan found). Both search every horizon from zero, and their plan lengths must
//! agree. The runs alternate; the medians and their ratio are printed as a table.
//!
//! `cargo bench -p steward-reasoner --bench figures` (needs `python3 -m pip install
//! clingo==5.8.0`; `FIGURES_RUNS=N` runs each domain N times, 5 by default)

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};
use steward_reasoner::bc::{self, Description, Query};
use steward_reasoner::goal::query_part;
use steward_reasoner::planner::{Limits, Outcome, Planner, Stats, program_text};
use steward_reasoner::state::State;
use steward_reasoner::translate::translate;

/// The domains measured: file under `tests/data`, query, and a name for the table.
const DOMAINS: &[(&str, &str)] = &[
    ("hanoi6.bc", "hanoi6"),
    ("hanoi6.bc", "hanoi4"),
    ("ferry.bc", "ferry"),
];

/// One plan by steward: how long it took in all, and the planner's own account.
struct Steward {
    total: Duration,
    cpu: Duration,
    stats: Stats,
    length: usize,
}

/// One run of clingo's incremental mode: its own times, and the horizon it stopped at.
struct Clingo {
    time: Duration,
    cpu: Duration,
    length: usize,
    version: String,
}

fn main() {
    let runs: usize = std::env::var("FIGURES_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .filter(|n| *n > 0)
        .unwrap_or(5);
    let out_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("figures");
    std::fs::create_dir_all(&out_dir).expect("a folder for the programs");
    let (major, minor, patch) = clingo::version();
    let mut rows = Vec::new();
    let mut clingo_version = String::new();
    println!("machine: {}", machine());
    println!("load average at the start: {}", load());
    for &(file, label) in DOMAINS {
        let d = load_domain(file);
        let q = d.query(label).expect("the query").clone();
        let lp = out_dir.join(format!("{label}.lp"));
        let text = program_text(&translate(&d), &query_part(&d, &q, ""));
        std::fs::write(&lp, format!("#include <incmode>.\n{text}")).expect("the program");
        // One of each first, not counted: the files and the libraries are then warm.
        steward(&d, &q);
        clingo_run(&lp);
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        for _ in 0..runs {
            ours.push(steward(&d, &q));
            theirs.push(clingo_run(&lp));
        }
        for (o, t) in ours.iter().zip(&theirs) {
            assert_eq!(
                o.length, t.length,
                "{label}: steward's plan has {} steps, clingo's {}",
                o.length, t.length
            );
        }
        clingo_version = theirs[0].version.clone();
        let row = Row::of(label, &ours, &theirs);
        eprintln!("{label}: {}", row.line());
        rows.push(row);
    }
    println!("load average at the end: {}", load());
    println!(
        "steward: clingo {major}.{minor}.{patch} (bundled by the clingo crate), in process; \
         clingo: {clingo_version} (PyPI), its own incremental mode, by its `Time :` line"
    );
    println!("medians of {runs} runs each, alternating, in milliseconds");
    println!();
    println!(
        "| domain | plan | steward (translate + ground + solve + replay) | clingo | ratio | processor time, steward / clingo |"
    );
    println!("|---|---|---|---|---|---|");
    for r in &rows {
        println!("{}", r.line());
    }
    println!();
    for r in &rows {
        println!(
            "{}: the replay check is {:.1}% of steward's time",
            r.label,
            100.0 * r.replay / r.steward
        );
    }
}

/// Medians of a domain's runs.
struct Row {
    label: String,
    length: usize,
    steward: f64,
    setup: f64,
    ground: f64,
    solve: f64,
    replay: f64,
    clingo: f64,
    steward_cpu: f64,
    clingo_cpu: f64,
}

impl Row {
    fn of(label: &str, ours: &[Steward], theirs: &[Clingo]) -> Row {
        let ms = |d: Duration| d.as_secs_f64() * 1000.0;
        let med = |f: &dyn Fn(&Steward) -> Duration| median(ours.iter().map(|s| ms(f(s))));
        Row {
            label: label.to_string(),
            length: ours[0].length,
            steward: med(&|s| s.total),
            setup: med(&|s| s.total.saturating_sub(s.stats.total)),
            ground: med(&|s| s.stats.ground),
            solve: med(&|s| s.stats.solve),
            replay: med(&|s| s.stats.replay),
            clingo: median(theirs.iter().map(|c| ms(c.time))),
            steward_cpu: med(&|s| s.cpu),
            clingo_cpu: median(theirs.iter().map(|c| ms(c.cpu))),
        }
    }

    fn line(&self) -> String {
        format!(
            "| {} | {} | {:.0} ({:.0} + {:.0} + {:.0} + {:.1}) | {:.0} | **{:.2}** | {:.0} / {:.0} = {:.2} |",
            self.label,
            self.length,
            self.steward,
            self.setup,
            self.ground,
            self.solve,
            self.replay,
            self.clingo,
            self.steward / self.clingo,
            self.steward_cpu,
            self.clingo_cpu,
            self.steward_cpu / self.clingo_cpu
        )
    }
}

fn median(values: impl Iterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

fn load_domain(file: &str) -> Description {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(file);
    bc::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// A plan as `steward plan --query` makes it, timed from the translation to the end of
/// the replay.
fn steward(d: &Description, q: &Query) -> Steward {
    let limits = Limits {
        min_steps: q.min_step,
        max_steps: q.max_step.unwrap_or(100),
        budget: Duration::from_secs(3600),
    };
    let (start, cpu) = (Instant::now(), cpu_time());
    let (mut p, g) = Planner::for_target(d, &translate(d), q.clone()).expect("a planner");
    let outcome = p.plan(g, &State::initial(d), &limits).expect("a search");
    let (total, cpu) = (start.elapsed(), cpu_time().saturating_sub(cpu));
    match outcome {
        Outcome::Plan(plan) => Steward {
            total,
            cpu,
            stats: plan.stats,
            length: plan.len(),
        },
        other => panic!("{}: {}", q.label, other.sentence()),
    }
}

/// clingo's incremental mode on a program file, through the Python package.
fn clingo_run(lp: &Path) -> Clingo {
    let script: PathBuf = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/incmode.py");
    let out = Command::new("python3")
        .arg(&script)
        .arg(lp)
        .arg("--warn=none")
        .output()
        .expect("python3 runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !stdout.contains("SATISFIABLE") || stdout.contains("UNSATISFIABLE") {
        panic!(
            "clingo found no plan for {} (is the clingo package installed? python3 -m pip \
             install clingo==5.8.0):\n{stdout}\n{}",
            lp.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let mut lines = stdout.lines();
    let version = stdout
        .lines()
        .find_map(|l| l.strip_prefix("clingo version "))
        .map(|v| format!("clingo {v}"))
        .unwrap_or_else(|| "clingo (version not printed)".into());
    let mut model = "";
    while let Some(l) = lines.next() {
        if l.starts_with("Answer:") {
            model = lines.next().unwrap_or("");
        }
    }
    let seconds = |key: &str| {
        stdout
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|l| l.trim_start().strip_prefix(':'))
            .and_then(|l| l.split_whitespace().next())
            .and_then(|s| s.strip_suffix('s'))
            .and_then(|s| s.parse::<f64>().ok())
            .map(Duration::from_secs_f64)
            .unwrap_or_else(|| panic!("no `{key} :` line in clingo's output:\n{stdout}"))
    };
    Clingo {
        time: seconds("Time "),
        cpu: seconds("CPU Time"),
        length: horizon(model),
        version,
    }
}

/// The horizon of a model: the last step of its `h(C,V,k)` atoms.
fn horizon(model: &str) -> usize {
    model
        .split_whitespace()
        .filter(|a| a.starts_with("h("))
        .filter_map(|a| a.strip_suffix(')')?.rsplit(',').next()?.parse().ok())
        .max()
        .unwrap_or(0)
}

/// The processor and its count, from `/proc`.
fn machine() -> String {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = cpuinfo
        .lines()
        .find_map(|l| l.strip_prefix("model name"))
        .and_then(|l| l.split(':').nth(1))
        .map(str::trim)
        .unwrap_or("unknown processor")
        .to_string();
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    format!("{model}, {cores} cores")
}

/// The processor time of this process so far, all its threads (clingo's solve among
/// them).
#[allow(unsafe_code)]
fn cpu_time() -> Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec, which `t` is.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "the process's processor time");
    Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

/// The load averages over 1, 5 and 15 minutes: other work on the machine.
fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_default()
}
