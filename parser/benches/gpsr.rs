//! The parser's speed on GPSR commands at the Eindhoven 2024 arena: each command's
//! median over repeated parses, then the median, 95th percentile and slowest of those.
//!
//! `cargo bench -p steward-parser --bench gpsr` reads the project's own commands
//! (`tests/corpus/gpsr/eindhoven.tsv`); `GPSR_COMMANDS=FILE.tsv` reads another file in
//! the generator's format instead (the generator's development corpus, say). Criterion
//! then times the longest chain of the file alone.

use criterion::Criterion;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use steward_parser::{Context, Parser, gpsr};

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let arena = root.join("scenarios/arenas/eindhoven2024.json");
    let home = steward_core::Home::load(&arena).expect("the Eindhoven arena");
    let parser = Parser::from_home(&home).expect("its parser");
    let file = std::env::var_os("GPSR_COMMANDS")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("tests/corpus/gpsr/eindhoven.tsv"));
    let text = std::fs::read_to_string(&file).expect("the commands");
    let commands = gpsr::read(&text).expect("the generator's format");
    let ctx = Context::new().speaker("operator");
    let quick = std::env::args().any(|a| a == "--test");
    let runs = if quick { 1 } else { 15 };
    let mut medians: Vec<(Duration, &str)> = commands
        .iter()
        .map(|c| {
            let mut times: Vec<Duration> = (0..runs)
                .map(|_| {
                    let start = Instant::now();
                    black_box(parser.parse(black_box(&c.text), &ctx));
                    start.elapsed()
                })
                .collect();
            times.sort();
            (times[times.len() / 2], c.text.as_str())
        })
        .collect();
    medians.sort();
    let at = |q: usize| medians[(medians.len() * q / 100).min(medians.len() - 1)].0;
    let us = |d: Duration| d.as_secs_f64() * 1e6;
    let (slowest, longest) = medians[medians.len() - 1];
    println!(
        "gpsr: {} commands of {}; per command: median {:.0} us, 95th percentile {:.0} us, slowest {:.0} us ({longest})",
        medians.len(),
        file.display(),
        us(at(50)),
        us(at(95)),
        us(slowest),
    );
    let mut c = Criterion::default().configure_from_args();
    c.bench_function("gpsr/slowest", |b| {
        b.iter(|| black_box(parser.parse(black_box(longest), &ctx)))
    });
    c.final_summary();
}
