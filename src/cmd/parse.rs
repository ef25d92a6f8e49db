//! `steward parse`: the interpretation of a sentence, or of each line of stdin, as the
//! robot would understand it (a command's goal, an answer's facts, ...).

use anyhow::{Context as _, bail};
use std::io::{BufRead, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use steward_parser::{Context, Interpretation, Parser, Question, Utterance, Vocabulary};

#[derive(clap::Args)]
#[command(after_help = "\
Without --speaker, \"me\" and \"I\" have no referent: a command such as \"bring me a pepsi\" \
is reported as unsupported (\"I do not know who you are\"), as the robot would before it \
has identified the person. Give --speaker alice to speak as Alice.

--asked takes what the robot just asked: an object symbol for \"where is it?\" (pepsi1, \
or pepsi1:pepsi to name its kind), 'order' for \"what can I do for you?\", or 'name' for \
\"who are you?\".

--gpsr FILE reads commands in the RoboCup@Home generator's format (a header \
'category<TAB>command', then a command a line) and reports, per category and overall, how \
many come back as a command whose goal is what the category asks (docs/parser.md, \
\"Measuring on GPSR commands\"), with the commands that did not. \"me\" is --speaker, by \
default the symbol 'operator'.

Exit status: 0 when every sentence was understood (including ones understood but not \
supported; with --gpsr, when every command passed), 1 when some sentence was not \
understood (did not pass), 2 on an error.")]
pub struct Args {
    /// The sentence; without it, each non-blank line of stdin is one.
    text: Vec<String>,
    /// One JSON object a line: text, kind, logical_form, asp, unknown_words, and for
    /// a sentence not understood or not supported, why (and question: what to ask).
    #[arg(long)]
    json: bool,
    /// Who is speaking: a person of the home, by name or symbol ("Alice", "alice").
    #[arg(long, value_name = "NAME")]
    speaker: Option<String>,
    /// Another arena (JSON, docs/home.md): its names.
    #[arg(long, value_name = "FILE")]
    home: Option<PathBuf>,
    /// The question being answered: OBJECT[:KIND], 'order' or 'name'.
    #[arg(long, value_name = "QUESTION")]
    asked: Option<String>,
    /// A known thing of a kind, for statements no question is about (coke=coke2).
    #[arg(long = "instance", value_name = "KIND=SYMBOL")]
    instances: Vec<String>,
    /// Also list every whole-sentence analysis, best first, with its derivation.
    #[arg(long)]
    analyses: bool,
    /// Check GPSR commands of a file in the generator's format, per category.
    #[arg(long, value_name = "FILE.tsv")]
    gpsr: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let parser = match &args.home {
        Some(path) => {
            // The one reader of arenas every command uses, `--home paper` included.
            let home = super::arena::Arena::load(Some(path))
                .context("cannot read the home file")?
                .home;
            // In an arena the operator gives the commands, as in `eval --gpsr`: they can
            // be `--speaker operator`.
            let home = crate::eval::gpsr::with_operator(&home);
            Parser::from_home(&home).with_context(|| format!("the names of {}", path.display()))?
        }
        None => Parser::default_home().context("the built-in home and lexicon")?,
    };
    if let Some(file) = &args.gpsr {
        return gpsr(&args, &parser, file);
    }
    let ctx = context(&args, parser.vocabulary())?;
    let mut out = std::io::stdout().lock();
    let mut understood = true;
    let mut one = |text: &str, out: &mut dyn Write| -> anyhow::Result<()> {
        let i = parser.parse(text, &ctx);
        understood &= !matches!(i.utterance, Utterance::Unknown(_));
        if args.json {
            writeln!(out, "{}", json(&i))?;
        } else {
            human(&i, out)?;
            if args.analyses {
                for (a, derivation) in parser.derivations(text) {
                    let (cat, lf, score) = (&a.category, &a.logical_form, a.score);
                    writeln!(out, "  analysis  {cat}  {lf}  score {score}")?;
                    for line in derivation {
                        writeln!(out, "            {line}")?;
                    }
                }
            }
        }
        Ok(())
    };
    if args.text.is_empty() {
        for line in std::io::stdin().lock().lines() {
            let line = line.context("reading stdin")?;
            if !line.trim().is_empty() {
                one(&line, &mut out)?;
            }
        }
    } else {
        one(&args.text.join(" "), &mut out)?;
    }
    Ok(if understood {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// `--gpsr FILE`: every command checked, the report on stdout.
fn gpsr(args: &Args, parser: &Parser, file: &std::path::Path) -> anyhow::Result<ExitCode> {
    let text =
        std::fs::read_to_string(file).with_context(|| format!("cannot read {}", file.display()))?;
    let commands = steward_parser::gpsr::read(&text).with_context(|| file.display().to_string())?;
    let ctx = match &args.speaker {
        Some(_) => context(args, parser.vocabulary())?,
        None => Context::new().speaker("operator"),
    };
    let report = steward_parser::gpsr::run(parser, &ctx, &commands);
    let mut out = std::io::stdout().lock();
    if args.json {
        writeln!(out, "{}", gpsr_json(&report))?;
    } else {
        write!(out, "{report}")?;
    }
    Ok(if report.all.passed == report.all.total {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn gpsr_json(report: &steward_parser::gpsr::Report) -> serde_json::Value {
    use steward_parser::gpsr::{Tally, Verdict};
    let tally = |t: &Tally| {
        serde_json::json!({
            "total": t.total, "passed": t.passed, "wrong": t.wrong,
            "unsupported": t.unsupported, "unknown": t.unknown, "unchecked": t.unchecked,
        })
    };
    let failures: Vec<serde_json::Value> = report
        .failures
        .iter()
        .map(|c| {
            let (verdict, why) = match &c.verdict {
                Verdict::Passed => ("passed", ""),
                Verdict::Wrong(w) => ("wrong", w.as_str()),
                Verdict::Unsupported(w) => ("unsupported", w.as_str()),
                Verdict::Unknown(w) => ("unknown", w.as_str()),
                Verdict::Unchecked(w) => ("unchecked", w.as_str()),
            };
            serde_json::json!({
                "line": c.command.line, "category": c.command.category, "text": c.command.text,
                "verdict": verdict, "why": why, "asp": c.asp,
            })
        })
        .collect();
    serde_json::json!({
        "categories": report.categories.iter().map(|(k, t)| (k.clone(), tally(t))).collect::<serde_json::Map<_, _>>(),
        "all": tally(&report.all),
        "failures": failures,
    })
}

fn context(args: &Args, vocab: &Vocabulary) -> anyhow::Result<Context> {
    let mut ctx = Context::new();
    if let Some(name) = &args.speaker {
        match vocab.person(name) {
            Some(p) => ctx = ctx.speaker(p),
            None => bail!("--speaker {name}: no such person in the home"),
        }
    }
    if let Some(asked) = &args.asked {
        ctx.question = Some(match asked.as_str() {
            "order" => Question::Order,
            "name" => Question::Name,
            other => {
                let (object, kind) = match other.split_once(':') {
                    Some((o, k)) => (o, k.to_string()),
                    None => (
                        other,
                        other
                            .trim_end_matches(|c: char| c.is_ascii_digit())
                            .to_string(),
                    ),
                };
                if vocab.category_of(&kind).is_none() {
                    bail!(
                        "--asked {asked}: '{kind}' is not a kind of the home (write OBJECT:KIND)"
                    );
                }
                Question::WhereIs {
                    object: object.to_string(),
                    kind,
                }
            }
        });
    }
    for i in &args.instances {
        let Some((kind, symbol)) = i.split_once('=') else {
            bail!("--instance {i}: write KIND=SYMBOL");
        };
        ctx = ctx.instance(kind, symbol);
    }
    Ok(ctx)
}

/// One line of `--json`, its fields in this order.
#[derive(serde::Serialize)]
struct JsonLine<'a> {
    text: &'a str,
    kind: &'a str,
    logical_form: Option<&'a str>,
    asp: &'a [String],
    unknown_words: &'a [String],
    /// For a sentence not understood, what the robot would ask ("did you mean pepsi?").
    #[serde(skip_serializing_if = "Option::is_none")]
    question: Option<String>,
    /// For a sentence understood but not supported, and one not understood, why, as the
    /// robot would say it ("I cannot open the door"; "unknown words: 'florp'").
    #[serde(skip_serializing_if = "Option::is_none")]
    why: Option<String>,
}

fn json(i: &Interpretation) -> String {
    let line = JsonLine {
        text: &i.text,
        kind: i.kind.as_str(),
        logical_form: i.logical_form.as_deref(),
        asp: &i.asp,
        unknown_words: &i.unknown_words,
        question: match &i.utterance {
            Utterance::Unknown(nu) => nu.question(),
            _ => None,
        },
        why: match &i.utterance {
            Utterance::Unsupported(u) => Some(u.to_string()),
            Utterance::Unknown(nu) => Some(nu.to_string()),
            _ => None,
        },
    };
    serde_json::to_string(&line).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

fn human(i: &Interpretation, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(out, "{}", i.text.trim())?;
    writeln!(out, "  kind      {}", i.kind)?;
    if let (Some(lf), Some(cat), Some(score)) = (&i.logical_form, &i.category, i.score) {
        let n = i.analyses;
        let analyses = if n == 1 { "analysis" } else { "analyses" };
        writeln!(
            out,
            "  form      {lf}    ({cat}, score {score}, {n} {analyses})"
        )?;
    }
    for (k, line) in i.asp.iter().enumerate() {
        writeln!(
            out,
            "  {}{line}",
            if k == 0 { "asp       " } else { "          " }
        )?;
    }
    match &i.utterance {
        Utterance::Identity { person }
        | Utterance::Command {
            speaker: Some(person),
            ..
        } => writeln!(out, "  person    {person}")?,
        Utterance::Question(q) => writeln!(out, "  question  {q:?}")?,
        Utterance::Unsupported(u) => writeln!(out, "  why       {u}")?,
        Utterance::Unknown(nu) => {
            writeln!(out, "  why       {nu}")?;
            for w in &nu.words {
                let known = if w.known { "not placed" } else { "unknown" };
                writeln!(
                    out,
                    "  word      '{}' (column {}, {known})",
                    w.word, w.column
                )?;
            }
            if let Some(q) = nu.question() {
                writeln!(out, "  ask       {q}")?;
            }
        }
        _ => {}
    }
    for note in &i.notes {
        writeln!(out, "  note      {note}")?;
    }
    Ok(())
}
