//! The repository's real files, read at test time, as the seeds that mutations start
//! from: the lexicon, the BC domains and test descriptions, the homes and arenas and
//! their worlds, the corpus sentences and the goals and facts recorded with them, the
//! simulator's data files, the scenarios and the eval profile.

use std::path::{Path, PathBuf};

/// One seed: where it came from and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Seed {
    pub name: String,
    pub text: String,
}

/// The root of the repository.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

/// Every file under `dir` (relative to the root, searched recursively) whose name ends
/// in `ext`, sorted by path. A missing directory fails the test that asked: the seeds
/// are part of the repository.
pub fn files(dir: &str, ext: &str) -> Vec<Seed> {
    let mut paths = Vec::new();
    walk(&root().join(dir), ext, &mut paths);
    paths.sort();
    assert!(!paths.is_empty(), "no *{ext} under {dir}");
    paths
        .into_iter()
        .map(|p| Seed {
            name: p.strip_prefix(root()).unwrap_or(&p).display().to_string(),
            text: std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())),
        })
        .collect()
}

fn walk(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            walk(&p, ext, out);
        } else if p.to_string_lossy().ends_with(ext) {
            out.push(p);
        }
    }
}

/// One file, by its path from the root.
pub fn file(path: &str) -> Seed {
    let p = root().join(path);
    Seed {
        name: path.to_string(),
        text: std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())),
    }
}

/// The texts of some seeds.
pub fn texts(seeds: &[Seed]) -> Vec<String> {
    seeds.iter().map(|s| s.text.clone()).collect()
}

/// The lexicon files.
pub fn lexicon() -> Vec<Seed> {
    files("lexicon", ".lex")
}

/// Every BC file: the domain and the test descriptions, the bad ones included.
pub fn bc() -> Vec<Seed> {
    let mut out = files("reasoner/domains", ".bc");
    out.extend(files("reasoner/tests/data", ".bc"));
    out
}

/// Every home file: the homes of version 1 and the arenas of version 2.
pub fn homes() -> Vec<Seed> {
    let mut out = vec![
        file("reasoner/domains/home.json"),
        file("scenarios/paper/home.json"),
        file("scenarios/experiment_home.json"),
        file("tests/corpus/arena.json"),
    ];
    out.extend(files("tests/data/homes", ".json"));
    out.extend(
        files("scenarios/arenas", ".json")
            .into_iter()
            .filter(|s| !s.name.ends_with("_world.json")),
    );
    out
}

/// Every world file, each with the arena it is the truth of (the file beside it, named
/// without `_world`).
pub fn worlds() -> Vec<(Seed, Seed)> {
    files("scenarios/arenas", "_world.json")
        .into_iter()
        .map(|w| {
            let arena = file(&w.name.replace("_world.json", ".json"));
            (w, arena)
        })
        .collect()
}

/// The fault schedules: the example, the paper's scenarios and the test scenarios.
pub fn schedules() -> Vec<Seed> {
    let mut out = vec![
        file("bridge/data/schedule_example.json"),
        file("scenarios/paper/schedule.json"),
    ];
    out.extend(files("tests/data/scenarios", ".json"));
    out
}

/// The fault rates files: the simulator's example and the eval profile's.
pub fn faults() -> Vec<Seed> {
    let profile = file("scenarios/profile.json");
    let value: serde_json::Value = serde_json::from_str(&profile.text)
        .unwrap_or_else(|e| panic!("scenarios/profile.json: {e}"));
    let faults = value
        .get("faults")
        .map(|f| serde_json::to_string_pretty(f).unwrap_or_default())
        .unwrap_or_else(|| panic!("scenarios/profile.json has no faults"));
    vec![
        file("bridge/data/faults_paper.json"),
        Seed {
            name: "scenarios/profile.json (faults)".into(),
            text: faults,
        },
    ]
}

/// The eval profiles: the experiment's.
pub fn profiles() -> Vec<Seed> {
    vec![file("scenarios/profile.json")]
}

/// The JSON examples of `docs/protocol.md` (its ```json blocks that hold one value):
/// every message, the bridge configuration, the fault rates and the schedule.
pub fn protocol_examples() -> Vec<String> {
    let page = file("docs/protocol.md").text;
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in page.lines() {
        match (&mut current, line.trim_start()) {
            (None, "```json") => current = Some(String::new()),
            (Some(block), "```") => {
                if serde_json::from_str::<serde_json::Value>(block).is_ok() {
                    blocks.push(block.clone());
                }
                current = None;
            }
            (Some(block), _) => {
                block.push_str(line);
                block.push('\n');
            }
            (None, _) => {}
        }
    }
    assert!(
        blocks.len() >= 8,
        "docs/protocol.md has {} JSON examples",
        blocks.len()
    );
    blocks
}

/// The corpus files, as they are (sentences with their expectations).
fn corpus() -> Vec<Seed> {
    files("tests/corpus", ".txt")
}

/// Every sentence of the corpus (`> sentence` lines).
pub fn sentences() -> Vec<String> {
    corpus()
        .iter()
        .flat_map(|s| {
            s.text
                .lines()
                .filter_map(|l| l.strip_prefix("> "))
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Every goal the corpus records (the rule `goal(1) :- ...` and the line after it),
/// in the paper's home's files only (the arena's name other things).
pub fn goals() -> Vec<String> {
    let mut out = Vec::new();
    for s in corpus().iter().filter(|s| !s.text.contains("@home")) {
        let lines: Vec<&str> = s.text.lines().collect();
        for (k, line) in lines.iter().enumerate() {
            if line.starts_with("goal(") {
                let next = lines.get(k + 1).copied().unwrap_or_default();
                out.push(format!("{line}\n{next}"));
            }
        }
    }
    out
}

/// Every belief fact the corpus records, in the paper's home's files.
pub fn facts() -> Vec<String> {
    corpus()
        .iter()
        .filter(|s| !s.text.contains("@home"))
        .flat_map(|s| {
            s.text
                .lines()
                .filter(|l| {
                    l.starts_with("believeobjloc(")
                        || l.starts_with("-believeobjloc(")
                        || l.starts_with("needsearch(")
                })
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .collect()
}
