//! The soak: the experiment's trials served back to back while a fast camera floods the
//! executive with percepts, to see whether a percept stream at a high rate grows memory
//! or delays plans and replans. A first phase without the flood is the baseline.
//!
//! The parts are the real ones: the embedded simulator behind Zenoh on loopback, the
//! executive with its link, and a second Zenoh session that publishes on the robot's
//! percept key what the simulated camera sees at that moment (`FastCamera`), as a
//! robot whose perception runs faster than its simulator would.

use crate::eval::driver::OrderRecord;
use crate::eval::{Bench, Profile, Reasoner, trial_orders, trial_setup};
use anyhow::Context;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};
use steward_bridge::Link;
use steward_core::Robot;
use steward_core::robot::{ActionId, ActionRequest, RobotError, RobotEvent};
use steward_core::{Home, World};

/// One phase of the soak: how long, how many percepts a second the camera adds, and what
/// the robot is asked.
#[derive(Debug, Clone, Copy)]
pub struct PhaseSpec {
    pub seconds: f64,
    /// 0 for none.
    pub rate: f64,
    /// Errands (go to each furniture and person in turn) for one robot and one executive
    /// the whole phase, rather than the experiment's trials, each a robot and executive
    /// of its own: what a long run does to one executive's memory.
    pub errands: bool,
}

/// The soak's settings.
#[derive(Debug, Clone)]
pub struct SoakSpec {
    pub phases: Vec<PhaseSpec>,
    pub speed: f64,
    pub seed: u64,
    pub profile: Profile,
    pub reasoner: Reasoner,
}

/// What one phase measured.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct PhaseFigures {
    pub rate: f64,
    pub errands: bool,
    pub seconds: f64,
    pub trials: usize,
    pub orders: usize,
    pub served: usize,
    /// Percepts the fast camera published, and every percept the executive handled.
    pub percepts_published: u64,
    pub percepts_handled: u64,
    /// The most percepts that had arrived and waited for the executive at one moment.
    pub backlog_max: u64,
    /// Milliseconds of each first plan of an order, and of each replan.
    pub plan_ms: Latency,
    pub replan_ms: Latency,
    /// Simulated seconds an order took, median: the robot idles while the executive lags.
    pub order_sim_seconds_median: f64,
    /// Thing symbols in the executive at the end of a trial, at most.
    pub things_max: usize,
    /// Resident memory (MiB): at the start and end of the phase, and its most.
    pub rss_start_mib: f64,
    pub rss_end_mib: f64,
    pub rss_max_mib: f64,
    /// Resident memory over the phase: (seconds into it, MiB).
    #[serde(skip)]
    pub rss: Vec<(f64, f64)>,
    /// Resident memory after each trial, once its robot, link and executive are gone and
    /// the allocator has returned what is free (MiB): what stays from trial to trial.
    pub rss_after_trials_mib: Vec<f64>,
}

/// A latency's distribution.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Latency {
    pub count: usize,
    pub median: f64,
    pub p95: f64,
    pub max: f64,
}

impl Latency {
    fn of(mut v: Vec<f64>) -> Latency {
        if v.is_empty() {
            return Latency::default();
        }
        v.sort_by(f64::total_cmp);
        let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
        Latency {
            count: v.len(),
            median: at(0.5),
            p95: at(0.95),
            max: v[v.len() - 1],
        }
    }

    fn text(&self) -> String {
        if self.count == 0 {
            return "none".into();
        }
        format!(
            "median {:.1}, p95 {:.1}, max {:.1} ({} plans)",
            self.median, self.p95, self.max, self.count
        )
    }
}

/// Counts shared between the executive's thread, the camera and the reporter.
#[derive(Default)]
struct Counters {
    published: AtomicU64,
    handled: AtomicU64,
    backlog_max: AtomicU64,
    orders: AtomicU64,
    served: AtomicU64,
}

/// The executive's robot: the link, counting the percepts the executive takes and how
/// many wait behind them.
struct Counting {
    link: Link,
    counters: Arc<Counters>,
}

impl Robot for Counting {
    fn start(&mut self, request: &ActionRequest) -> Result<(), RobotError> {
        Robot::start(&mut self.link, request)
    }
    fn cancel(&mut self, id: ActionId) -> Result<(), RobotError> {
        Robot::cancel(&mut self.link, id)
    }
    fn cancel_left(&mut self, id: ActionId) -> Result<(), RobotError> {
        Robot::cancel_left(&mut self.link, id)
    }
    fn say(&mut self, text: &str, to: Option<&str>) -> Result<(), RobotError> {
        Robot::say(&mut self.link, text, to)
    }
    fn next_event(&mut self, timeout: Duration) -> Option<RobotEvent> {
        let e = self.link.next_event(timeout);
        if let Some(RobotEvent::Percept(_)) = &e {
            let handled = self.counters.handled.fetch_add(1, Ordering::Relaxed) + 1;
            // Dropped unread (more waited than the bridge keeps) is not waiting.
            let waiting = self
                .link
                .percepts_received()
                .saturating_sub(handled + self.link.percepts_dropped());
            self.counters
                .backlog_max
                .fetch_max(waiting, Ordering::Relaxed);
        }
        e
    }
}

/// Threads of this process (Linux; 0 elsewhere): a part that leaks its thread shows here.
pub fn threads() -> usize {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("Threads:"))
                .and_then(|n| n.trim().parse().ok())
        })
        .unwrap_or(0)
}

/// Gives the memory the allocator holds free back to the system, where it can (glibc).
fn trim() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only walks the allocator's own free lists.
    #[allow(unsafe_code)]
    unsafe {
        libc::malloc_trim(0);
    }
}

/// Resident memory of this process, in MiB (Linux; 0 elsewhere).
pub fn rss_mib() -> f64 {
    let pages = std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| s.split_whitespace().nth(1)?.parse::<f64>().ok())
        .unwrap_or(0.0);
    pages * 4096.0 / (1024.0 * 1024.0)
}

/// Runs the soak's phases one after the other, telling `progress` how each goes every few
/// seconds.
pub fn run(
    spec: &SoakSpec,
    home: &Home,
    world: &World,
    progress: &mut dyn FnMut(&str),
) -> anyhow::Result<Vec<PhaseFigures>> {
    let mut out = Vec::new();
    for phase in &spec.phases {
        // Every phase serves the same trials, from the first: the camera is the only
        // difference between the baseline and the loaded phase.
        let mut trial_index = 0;
        out.push(run_phase(
            spec,
            *phase,
            home,
            world,
            &mut trial_index,
            progress,
        )?);
    }
    Ok(out)
}

fn run_phase(
    spec: &SoakSpec,
    phase: PhaseSpec,
    home: &Home,
    world: &World,
    trial_index: &mut u64,
    progress: &mut dyn FnMut(&str),
) -> anyhow::Result<PhaseFigures> {
    let counters = Arc::new(Counters::default());
    let start = Instant::now();
    let deadline = start + Duration::from_secs_f64(phase.seconds);
    let mut figures = PhaseFigures {
        rate: phase.rate,
        errands: phase.errands,
        seconds: phase.seconds,
        rss_start_mib: rss_mib(),
        ..PhaseFigures::default()
    };
    let mut records: Vec<OrderRecord> = Vec::new();
    let mut last_report = Instant::now();
    let label = phase_label(&phase);
    while Instant::now() < deadline {
        let (mut sim, mut rng) = trial_setup(home, world, &spec.profile, spec.seed, *trial_index);
        *trial_index += 1;
        sim.speed = spec.speed;
        let c = Arc::clone(&counters);
        let mut bench = Bench::start_with(sim, &spec.reasoner, move |link| {
            Box::new(Counting { link, counters: c })
        })?;
        let flood = if phase.rate > 0.0 {
            Some(
                bench
                    .sim
                    .stream_percepts(phase.rate)
                    .context("starting the fast camera")?,
            )
        } else {
            None
        };
        let mut more = |rec: &OrderRecord| {
            counters.orders.fetch_add(1, Ordering::Relaxed);
            if rec.served {
                counters.served.fetch_add(1, Ordering::Relaxed);
            }
            let now = Instant::now();
            let rss = rss_mib();
            figures
                .rss
                .push((now.duration_since(start).as_secs_f64(), rss));
            if now.duration_since(last_report) >= Duration::from_secs(5) {
                last_report = now;
                let live = flood.as_ref().map_or(0, |f| f.published());
                progress(&status(&label, start, &counters, live, rss));
            }
            now < deadline
        };
        let trial = if phase.errands {
            errands(&mut bench, &mut more)
        } else {
            trial_orders(&mut bench, &spec.profile, &mut rng, &mut more)
        };
        figures.things_max = figures.things_max.max(bench.exec.memory().things.len());

        if let Some(f) = flood {
            let n = f.stop().context("the fast camera")?;
            counters.published.fetch_add(n, Ordering::Relaxed);
        }
        tear_down(bench);
        figures.rss_after_trials_mib.push(rss_mib());
        figures.trials += 1;
        records.extend(trial);
    }
    progress(&status(&label, start, &counters, 0, rss_mib()));
    figures.seconds = start.elapsed().as_secs_f64();
    summarise(&mut figures, &records, &counters);
    Ok(figures)
}

/// How a phase is named in its progress lines.
fn phase_label(phase: &PhaseSpec) -> String {
    match (phase.rate > 0.0, phase.errands) {
        (true, false) => format!("{:.0} percepts/s", phase.rate),
        (true, true) => format!("{:.0} percepts/s, errands", phase.rate),
        (false, _) => "baseline".to_string(),
    }
}

/// Ends a trial's robot: the executive first, then the link, then the simulator, and
/// gives the memory they held back.
fn tear_down(bench: Bench) {
    let crate::eval::Bench {
        sim, robot, exec, ..
    } = bench;
    drop(exec);
    drop(robot);
    let _ = sim.shutdown();
    trim();
}

/// A phase's figures from its orders' records and the counters of its percepts, and
/// the most memory it took.
fn summarise(figures: &mut PhaseFigures, records: &[OrderRecord], counters: &Counters) {
    figures.orders = records.len();
    figures.served = records.iter().filter(|r| r.served).count();
    figures.percepts_published = counters.published.load(Ordering::Relaxed);
    figures.percepts_handled = counters.handled.load(Ordering::Relaxed);
    figures.backlog_max = counters.backlog_max.load(Ordering::Relaxed);
    figures.plan_ms = Latency::of(records.iter().flat_map(|r| r.plan_ms.clone()).collect());
    figures.replan_ms = Latency::of(records.iter().flat_map(|r| r.replan_ms.clone()).collect());
    figures.order_sim_seconds_median =
        Latency::of(records.iter().map(|r| r.sim_seconds).collect()).median;
    figures.rss_end_mib = rss_mib();
    figures.rss_max_mib = figures
        .rss
        .iter()
        .map(|(_, m)| *m)
        .fold(figures.rss_end_mib.max(figures.rss_start_mib), f64::max);
}

/// Errands for one robot until `more` says to stop: to each furniture and each person of
/// the home in turn. An errand is served when the robot did not give up on it.
fn errands(bench: &mut Bench, more: &mut dyn FnMut(&OrderRecord) -> bool) -> Vec<OrderRecord> {
    let home = bench.exec.home().clone();
    let speaker = home
        .people
        .first()
        .map(|p| p.id.clone())
        .unwrap_or_default();
    let places: Vec<String> = home
        .locations
        .iter()
        .filter_map(|f| f.names.first().map(|n| format!("the {n}")))
        .chain(home.people.iter().filter_map(|p| p.names.first().cloned()))
        .collect();
    let mut out = Vec::new();
    for place in places.iter().cycle() {
        let mut rec = bench.serve(&speaker, &format!("go to {place}"), "");
        rec.served = rec.gave_up.is_none();
        let go_on = more(&rec);
        out.push(rec);
        if !go_on {
            break;
        }
    }
    out
}

/// A progress line; `live` counts the percepts of the trial under way.
fn status(label: &str, start: Instant, c: &Counters, live: u64, rss: f64) -> String {
    format!(
        "soak [{label}] {:>4.0} s: {} percepts published, {} handled (at most {} waiting), {} orders ({} served), {rss:.1} MiB resident, {} threads",
        start.elapsed().as_secs_f64(),
        c.published.load(Ordering::Relaxed) + live,
        c.handled.load(Ordering::Relaxed),
        c.backlog_max.load(Ordering::Relaxed),
        c.orders.load(Ordering::Relaxed),
        c.served.load(Ordering::Relaxed),
        threads(),
    )
}

impl PhaseFigures {
    /// The phase's figures as lines of text.
    pub fn text(&self) -> String {
        let name = match (self.rate > 0.0, self.errands) {
            (true, false) => format!("trials with {:.0} percepts a second", self.rate),
            (true, true) => format!(
                "errands for one executive with {:.0} percepts a second",
                self.rate
            ),
            (false, _) => "baseline: trials, with the simulator's own percepts only".to_string(),
        };
        let achieved = if self.seconds > 0.0 {
            self.percepts_published as f64 / self.seconds
        } else {
            0.0
        };
        let slope = slope_mib_per_minute(&self.rss);
        let after = &self.rss_after_trials_mib;
        let kept = match (after.first(), after.last()) {
            (Some(a), Some(b)) => format!(
                "\n  after each trial, freed memory returned: {a:.1} MiB after the first, {b:.1} after the last, {:.1} at most; {:+.2} MiB a trial",
                after.iter().copied().fold(0.0, f64::max),
                slope_per_trial(after)
            ),
            _ => String::new(),
        };
        format!(
            "{name}: {:.0} s, {} trials\n  orders: {} ({} served), median {:.1} simulated s an order\n  percepts: {} published ({achieved:.0} a second), {} handled; at most {} waiting\n  first plans (ms): {}\n  replans (ms): {}\n  thing symbols at the end of a trial: at most {}\n  resident memory: {:.1} MiB at the start, {:.1} at the end, {:.1} at most; trend {slope:+.2} MiB a minute{kept}",
            self.seconds,
            self.trials,
            self.orders,
            self.served,
            self.order_sim_seconds_median,
            self.percepts_published,
            self.percepts_handled,
            self.backlog_max,
            self.plan_ms.text(),
            self.replan_ms.text(),
            self.things_max,
            self.rss_start_mib,
            self.rss_end_mib,
            self.rss_max_mib,
        )
    }
}

/// The least-squares slope of resident memory after each trial, over the second half of
/// the trials, in MiB a trial.
fn slope_per_trial(after: &[f64]) -> f64 {
    let points: Vec<(f64, f64)> = after
        .iter()
        .enumerate()
        .map(|(i, m)| (i as f64, *m))
        .collect();
    slope(&points[points.len() / 2..])
}

/// The least-squares slope of resident memory over the second half of a phase, in MiB a
/// minute: the first half holds the warm-up (allocator arenas, clingo's first grounding).
pub fn slope_mib_per_minute(samples: &[(f64, f64)]) -> f64 {
    slope(&samples[samples.len() / 2..]) * 60.0
}

/// The least-squares slope of `y` over `x`; 0 for fewer than two points.
fn slope(half: &[(f64, f64)]) -> f64 {
    if half.len() < 2 {
        return 0.0;
    }
    let n = half.len() as f64;
    let (sx, sy) = half
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let (num, den) = half.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    if den == 0.0 { 0.0 } else { num / den }
}
