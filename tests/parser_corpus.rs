//! The parser corpus: every sentence in `tests/corpus/*.txt` with the interpretation it
//! must get (kind, logical form, ASP, and what else the robot is told), and in
//! `rejected.txt` the sentences that must not be understood.
//!
//! A file is a series of blocks. `> sentence` starts one; the lines after it, up to a
//! blank line, are its expected interpretation as [`render`] writes it. Directives set
//! the context of the sentences after them:
//!
//! ```text
//! @home arena.json        the home (a file here), for the whole file; default: the paper's
//! @speaker alice          the speaker (a person symbol), or "none"
//! @asked pepsi1           the pending question: OBJECT[:KIND], "order", "name" or "none"
//! @instance coke=coke2    a known thing of a kind ("none" clears them)
//! ```
//!
//! `UPDATE_CORPUS=1 cargo test --test parser_corpus` rewrites the expectations from
//! what the parser says: review the diff before committing it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use steward_parser::{Context, Interpretation, Parser, Question, Utterance, UtteranceKind};

/// What a sentence's interpretation looks like in a corpus file.
fn render(i: &Interpretation) -> Vec<String> {
    let mut out = vec![match &i.logical_form {
        Some(lf) => format!("{} {lf}", i.kind),
        None => i.kind.to_string(),
    }];
    out.extend(i.asp.iter().cloned());
    match &i.utterance {
        Utterance::Identity { person }
        | Utterance::Command {
            speaker: Some(person),
            ..
        } => out.push(format!("person {person}")),
        Utterance::Question(q) => out.push(format!("query {q:?}")),
        Utterance::Unsupported(u) => out.push(format!("why {u}")),
        Utterance::Unknown(nu) => {
            if !i.unknown_words.is_empty() {
                out.push(format!("words {}", i.unknown_words.join(" ")));
            }
            out.push(format!("why {nu}"));
            if let Some(q) = nu.question() {
                out.push(format!("ask {q}"));
            }
        }
        _ => {}
    }
    out.extend(i.notes.iter().map(|n| format!("note {n}")));
    out
}

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus")
}

/// One file's sentences, run; with the file rewritten when asked.
struct FileRun {
    sentences: usize,
    failures: Vec<String>,
    kinds: Vec<UtteranceKind>,
}

fn run_file(path: &Path, update: bool) -> FileRun {
    let text = std::fs::read_to_string(path).expect("corpus file reads");
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let mut parser = Parser::default_home().expect("the built-in parser builds");
    let mut ctx = Context::new();
    let mut instances = BTreeMap::new();
    let mut run = FileRun {
        sentences: 0,
        failures: Vec::new(),
        kinds: Vec::new(),
    };
    let mut rewritten = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut n = 0;
    while n < lines.len() {
        let line = lines[n];
        if let Some(directive) = line.strip_prefix('@') {
            let (key, value) = directive.split_once(' ').unwrap_or((directive, ""));
            let value = value.trim();
            match key {
                "home" => {
                    let home = steward_core::Home::load(&corpus_dir().join(value))
                        .unwrap_or_else(|e| panic!("{e}"));
                    parser = Parser::from_home(&home).expect("the home's parser builds");
                }
                "speaker" => ctx.speaker = (value != "none").then(|| value.to_string()),
                "asked" => {
                    ctx.question = match value {
                        "none" => None,
                        "order" => Some(Question::Order),
                        "name" => Some(Question::Name),
                        obj => Some(match obj.split_once(':') {
                            Some((o, k)) => Question::WhereIs {
                                object: o.into(),
                                kind: k.into(),
                            },
                            None => Question::where_is(obj),
                        }),
                    }
                }
                "instance" if value == "none" => instances.clear(),
                "instance" => {
                    let (k, s) = value.split_once('=').expect("@instance KIND=SYMBOL");
                    instances.insert(k.to_string(), s.to_string());
                }
                other => panic!("{name}:{}: unknown directive @{other}", n + 1),
            }
            ctx.instances = instances.clone();
            rewritten.push(line.to_string());
            n += 1;
            continue;
        }
        let Some(sentence) = line.strip_prefix("> ") else {
            rewritten.push(line.to_string());
            n += 1;
            continue;
        };
        let at = n + 1;
        n += 1;
        let mut expected = Vec::new();
        // The expectation: the lines up to a blank line, the next sentence, a
        // directive or a comment.
        while n < lines.len()
            && !lines[n].trim().is_empty()
            && !lines[n].starts_with(['>', '@', '#'])
        {
            expected.push(lines[n].to_string());
            n += 1;
        }
        let i = parser.parse(sentence, &ctx);
        let got = render(&i);
        run.sentences += 1;
        run.kinds.push(i.kind);
        if got != expected {
            run.failures.push(format!(
                "{name}:{at}: {sentence}\n  expected:\n    {}\n  got:\n    {}",
                expected.join("\n    "),
                got.join("\n    ")
            ));
        }
        rewritten.push(line.to_string());
        rewritten.extend(got);
    }
    if update && !run.failures.is_empty() {
        let mut body = rewritten.join("\n");
        body.push('\n');
        std::fs::write(path, body).expect("corpus file writes");
    }
    run
}

fn corpus_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(corpus_dir())
        .expect("tests/corpus")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "txt"))
        .collect();
    files.sort();
    files
}

#[test]
fn every_corpus_sentence_gets_its_interpretation() {
    let update = std::env::var_os("UPDATE_CORPUS").is_some();
    let mut total = 0;
    let mut failures = Vec::new();
    for file in corpus_files() {
        let run = run_file(&file, update);
        total += run.sentences;
        failures.extend(run.failures);
    }
    assert!(
        total >= 300,
        "the corpus has {total} sentences, fewer than 300"
    );
    if update {
        eprintln!("UPDATE_CORPUS: rewrote {} expectations", failures.len());
        return;
    }
    assert!(
        failures.is_empty(),
        "{} of {total} sentences differ (UPDATE_CORPUS=1 rewrites them):\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// The rejected sentences (OpenCCG's testbed marks them with 0): none may be
/// understood, and each says which words to ask about.
#[test]
fn every_rejected_sentence_is_not_understood() {
    let run = run_file(&corpus_dir().join("rejected.txt"), false);
    assert!(
        run.sentences >= 25,
        "only {} rejected sentences",
        run.sentences
    );
    for (k, kind) in run.kinds.iter().enumerate() {
        assert_eq!(
            *kind,
            UtteranceKind::Unknown,
            "rejected sentence {} was understood",
            k + 1
        );
    }
}
