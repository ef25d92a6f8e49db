//! `steward compile`: the ASP translation of a BC domain.

use super::domain::{DomainArgs, load_domain};
use anyhow::Context;
use std::io::Write;
use std::process::ExitCode;
use steward_reasoner::goal::{Goal, query_part};
use steward_reasoner::translate::{render_part, translate};

#[derive(clap::Args)]
pub struct Args {
    /// The BC file to translate.
    file: Option<std::path::PathBuf>,
    /// Add a home's declarations (rooms, furniture, people, kinds); without a FILE, the
    /// built-in paper home (also "--home paper").
    #[arg(long, value_name = "FILE", num_args = 0..=1, default_missing_value = "paper")]
    home: Option<std::path::PathBuf>,
    /// Also translate this query of the file as the check(t) part.
    #[arg(long, value_name = "LABEL")]
    query: Option<String>,
    /// Also translate this goal as the check(t) part.
    #[arg(long, value_name = "GOAL", conflicts_with = "query")]
    goal: Option<String>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let file = match (&args.file, &args.home) {
        (Some(f), _) => f.clone(),
        // `--home laws.bc` took the laws for the home's file.
        (None, Some(h)) if h.extension().is_some_and(|e| e == "bc") => anyhow::bail!(
            "--home takes an arena file, and {} looks like laws: write 'steward compile {} --home' (the paper's home) or '--home ARENA.json'",
            h.display(),
            h.display()
        ),
        (None, _) => {
            anyhow::bail!("which BC file? 'steward compile FILE.bc [--home [ARENA.json]]'")
        }
    };
    let args = Args {
        file: Some(file.clone()),
        ..args
    };
    let loaded = match load_domain(&DomainArgs {
        domain: Some(file.clone()),
        home: args.home.clone(),
        home_always: false,
    }) {
        Ok(l) => l,
        // Laws written for a home (the serve-drink domain's) read without one: say so.
        Err(e) if args.home.is_none() && with_paper_home(&file) => {
            return Err(e.context(format!(
                "{} is written for a home's declarations (rooms, furniture, people, kinds): add --home for the paper's home, or --home ARENA.json",
                file.display()
            )));
        }
        Err(e) => return Err(e),
    };
    let d = &loaded.description;
    let mut text = translate(d).text();
    if let Some(g) = &args.goal {
        let goal = Goal::parse(g, d).map_err(|e| anyhow::anyhow!("--goal {e}"))?;
        render_part(&mut text, "#program check(t).", &goal.check_part(d, ""));
    } else {
        let query = match &args.query {
            Some(label) => Some(d.query(label).with_context(|| {
                let labels: Vec<&str> = d.queries.iter().map(|q| q.label.as_str()).collect();
                format!(
                    "{} has no query '{label}' (it has: {})",
                    file.display(),
                    labels.join(", ")
                )
            })?),
            None if d.queries.len() == 1 => d.queries.first(),
            None => None,
        };
        if let Some(q) = query {
            render_part(&mut text, "#program check(t).", &query_part(d, q, ""));
        } else if !d.queries.is_empty() {
            let labels: Vec<&str> = d.queries.iter().map(|q| q.label.as_str()).collect();
            text.push_str(&format!(
                "% Queries: {}; choose one with --query.\n",
                labels.join(", ")
            ));
        }
    }
    std::io::stdout().write_all(text.as_bytes())?;
    Ok(ExitCode::SUCCESS)
}

/// Whether the laws read with the paper's home.
fn with_paper_home(file: &std::path::Path) -> bool {
    load_domain(&DomainArgs {
        domain: Some(file.to_path_buf()),
        home: Some("paper".into()),
        home_always: false,
    })
    .is_ok()
}
