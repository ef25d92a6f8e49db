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

Exit status: 0 when every sentence was understood (including ones understood but not \
supported), 1 when some sentence was not understood, 2 on an error.")]
pub struct Args {
    /// The sentence; without it, each non-blank line of stdin is one.
    text: Vec<String>,
    /// One JSON object a line: text, kind, logical_form, asp, unknown_words.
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
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let parser = match &args.home {
        Some(path) => {
            let home = steward_core::Home::load(path).context("cannot read the home file")?;
            Parser::from_home(&home).with_context(|| format!("the names of {}", path.display()))?
        }
        None => Parser::default_home().context("the built-in home and lexicon")?,
    };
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
}

fn json(i: &Interpretation) -> String {
    let line = JsonLine {
        text: &i.text,
        kind: i.kind.as_str(),
        logical_form: i.logical_form.as_deref(),
        asp: &i.asp,
        unknown_words: &i.unknown_words,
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
        Utterance::Unknown(nu) => writeln!(out, "  why       {nu}")?,
        _ => {}
    }
    for note in &i.notes {
        writeln!(out, "  note      {note}")?;
    }
    Ok(())
}
