//! The parser's speed over the corpus (`tests/corpus/*.txt`): the median time to parse
//! one sentence and the sentences parsed per second, each sentence in its corpus
//! context (home, speaker, question).
//!
//! `cargo bench -p steward-parser --bench corpus` prints the median first, then runs
//! criterion: `corpus/all` parses the whole corpus once per iteration (its throughput
//! is sentences per second), `sentence/*` a few sentences alone.

use criterion::{Criterion, Throughput};
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};
use steward_parser::{Context, Parser, Question};

/// One sentence with the parser (home) and context it is read in.
struct Case {
    parser: usize,
    ctx: Context,
    text: String,
}

/// The corpus's sentences and the parsers of its homes.
fn load() -> (Vec<Parser>, Vec<Case>) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/corpus");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("tests/corpus")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    files.sort();
    let mut parsers = vec![Parser::default_home().expect("parser")];
    let mut cases = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(&file).expect("corpus file");
        let mut parser = 0;
        let mut ctx = Context::new();
        for line in text.lines() {
            if let Some(home) = line.strip_prefix("@home ") {
                let home = steward_core::Home::load(&dir.join(home.trim())).expect("home");
                parsers.push(Parser::from_home(&home).expect("home parser"));
                parser = parsers.len() - 1;
            } else if let Some(s) = line.strip_prefix("@speaker ") {
                ctx.speaker = (s != "none").then(|| s.trim().to_string());
            } else if let Some(q) = line.strip_prefix("@asked ") {
                ctx.question = match q.trim() {
                    "none" => None,
                    "order" => Some(Question::Order),
                    "name" => Some(Question::Name),
                    obj => Some(Question::where_is(obj.split(':').next().unwrap_or(obj))),
                };
            } else if let Some(s) = line.strip_prefix("> ") {
                cases.push(Case {
                    parser,
                    ctx: ctx.clone(),
                    text: s.to_string(),
                });
            }
        }
    }
    (parsers, cases)
}

/// Each sentence's median over `runs` parses; then the median of those, and the
/// sentences per second they add up to.
fn report(parsers: &[Parser], cases: &[Case], runs: usize) {
    let mut medians: Vec<Duration> = cases
        .iter()
        .map(|c| {
            let mut times: Vec<Duration> = (0..runs)
                .map(|_| {
                    let start = Instant::now();
                    black_box(parsers[c.parser].parse(black_box(&c.text), &c.ctx));
                    start.elapsed()
                })
                .collect();
            times.sort();
            times[times.len() / 2]
        })
        .collect();
    let total: Duration = medians.iter().sum();
    medians.sort();
    let median = medians[medians.len() / 2];
    let p95 = medians[medians.len() * 95 / 100];
    let slowest = medians[medians.len() - 1];
    println!(
        "corpus: {} sentences; per sentence: median {:.1} us, 95th percentile {:.1} us, slowest {:.1} us; {:.0} sentences/s",
        cases.len(),
        median.as_secs_f64() * 1e6,
        p95.as_secs_f64() * 1e6,
        slowest.as_secs_f64() * 1e6,
        cases.len() as f64 / total.as_secs_f64()
    );
}

fn main() {
    let (parsers, cases) = load();
    let quick = std::env::args().any(|a| a == "--test");
    report(&parsers, &cases, if quick { 1 } else { 25 });

    let mut c = Criterion::default().configure_from_args();
    let mut group = c.benchmark_group("corpus");
    group.throughput(Throughput::Elements(cases.len() as u64));
    group.bench_function("all", |b| {
        b.iter(|| {
            for case in &cases {
                black_box(parsers[case.parser].parse(black_box(&case.text), &case.ctx));
            }
        })
    });
    group.finish();
    let alice = Context::new().speaker("alice");
    for text in [
        "bring me a pepsi",
        "on the dining table",
        "find a coke in the kitchen then grasp it and bring it to Bob",
    ] {
        c.bench_function(&format!("sentence/{text}"), |b| {
            b.iter(|| black_box(parsers[0].parse(black_box(text), &alice)))
        });
    }
    c.final_summary();
}
