//! `steward plan`: a shortest plan for a goal from the robot's initial state.

use super::domain::{DomainArgs, load_domain};
use super::reasoning::{DEFAULT_BUDGET_MS, budget_ms};
use anyhow::Context;
use serde_json::json;
use std::process::ExitCode;
use std::time::Duration;
use steward_core::robot::ActionCall;
use steward_executive::Roles;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::Description;
use steward_reasoner::cautious::Closer;
use steward_reasoner::focus::focus;
use steward_reasoner::goal::{Goal, parse_facts};
use steward_reasoner::planner::{Limits, Outcome, Plan, Planner, Target};
use steward_reasoner::state::{State, show};
use steward_reasoner::translate::translate;

#[derive(clap::Args)]
pub struct Args {
    /// The goal, in the paper's form ("goal(1) :- obtained(O,alice,maxstep), pepsi(O).
    /// :- not goal(1).") or as a conjunction at the end ("obtained(O,alice), pepsi(O)").
    #[arg(long, value_name = "GOAL", required_unless_present = "query")]
    goal: Option<String>,
    /// A home file; the built-in paper home by default.
    #[arg(long, value_name = "FILE")]
    home: Option<std::path::PathBuf>,
    /// Plan in the home scaled K times: K copies of its rooms, furniture, kinds of drink
    /// and people (for measuring how planning grows).
    #[arg(long, value_name = "K")]
    scale: Option<usize>,
    /// A BC file of laws instead of the built-in serve-drink domain; `gpsr` for the
    /// built-in GPSR laws (with `--home`, an arena).
    #[arg(long, value_name = "FILE.bc")]
    domain: Option<std::path::PathBuf>,
    /// Solve this query of the domain file instead of a goal.
    #[arg(long, value_name = "LABEL", conflicts_with = "goal")]
    query: Option<String>,
    /// A fact the robot knows at the start, such as "believeobjloc(pepsi1,endtable1)."
    /// (repeatable).
    #[arg(long, value_name = "FACT")]
    fact: Vec<String>,
    /// The longest plan to look for.
    #[arg(long, value_name = "N", default_value_t = 25)]
    max_steps: u32,
    /// The time budget of the plan search, grounding and solving, in milliseconds (1 to
    /// 3600000).
    #[arg(long, value_name = "MS", default_value_t = DEFAULT_BUDGET_MS, value_parser = budget_ms)]
    budget_ms: u64,
    /// Ground every object, not only those the goal and the state are about.
    #[arg(long)]
    no_focus: bool,
    /// Print what each action changes.
    #[arg(long)]
    states: bool,
    /// Print the result as one JSON object.
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut loaded = load_domain(&DomainArgs {
        domain: args.domain.clone(),
        home: args.home.clone(),
        home_always: true,
    })?;
    if let (Some(k), Some(home)) = (args.scale, &loaded.home) {
        let big = steward_reasoner::homegen::scaled(home, k);
        loaded.description = steward_reasoner::domain::serve_drink(&big, args.domain.as_deref())?;
        loaded.home = Some(big);
    }
    let d = &loaded.description;
    let mut limits = Limits {
        max_steps: args.max_steps,
        budget: Duration::from_millis(args.budget_ms),
        ..Limits::default()
    };
    let (target, goal_text, goal) = target_of(&args, d, &mut limits)?;
    let mut state = State::initial(d);
    // Laws with a fluent of where the robot is start it where the home says.
    if let Some(home) = &loaded.home
        && let Ok(roles) = Roles::of(d)
    {
        state.set(roles.robot_at(), Term::sym(home.robot.start.clone()));
    }
    let told = told_facts(&args.fact, d)?;
    // The focus keeps what the goal and the facts are about; the facts are then closed
    // under the laws of the focused domain, as the executive does (closing them in a
    // whole arena's domain took minutes).
    let (d, program, state) = match &goal {
        Some(g) if !args.no_focus => {
            let mut seeded = state.clone();
            for (c, v) in told.values() {
                seeded.set(c.clone(), v.clone());
            }
            let f = focus(d, g, &seeded);
            let program = translate(&f.description);
            (f.description, program, f.state)
        }
        _ => (d.clone(), translate(d), state),
    };
    let state = if told.values().next().is_some() {
        let mut closer = Closer::new(&d, &program)?;
        closer
            .update(&state, &told)?
            .context("the facts given with --fact contradict the domain's laws")?
    } else {
        state
    };
    let (mut planner, goal_id) = Planner::for_target(&d, &program, target)?;
    let outcome = planner.plan(goal_id, &state, &limits)?;
    if args.json {
        println!("{}", serde_json::to_string(&outcome_json(&outcome, &d))?);
    } else {
        print_outcome(&outcome, &goal_text, args.states, &d);
    }
    Ok(if matches!(outcome, Outcome::Plan(_)) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// What to plan for: the goal given (with its text, and the goal itself for the
/// focus), or the domain's query of that label (which may set the steps' range).
fn target_of(
    args: &Args,
    d: &Description,
    limits: &mut Limits,
) -> anyhow::Result<(Target, String, Option<Goal>)> {
    match (&args.goal, &args.query) {
        (Some(g), _) => {
            let parsed = Goal::parse(g, d).map_err(|e| anyhow::anyhow!("--goal {e}"))?;
            let text = parsed.text.clone();
            Ok((parsed.clone().into(), text, Some(parsed)))
        }
        (None, Some(label)) => {
            let q = d.query(label).with_context(|| {
                let labels: Vec<&str> = d.queries.iter().map(|q| q.label.as_str()).collect();
                format!(
                    "the domain has no query '{label}' (it has: {})",
                    labels.join(", ")
                )
            })?;
            limits.min_steps = q.min_step;
            if let Some(m) = q.max_step {
                limits.max_steps = m;
            }
            Ok((q.clone().into(), format!("query {label}"), None))
        }
        (None, None) => unreachable!("clap requires one"),
    }
}

/// The facts given with `--fact`, each read against the domain.
fn told_facts(facts: &[String], d: &Description) -> anyhow::Result<State> {
    let mut told = State::new();
    for f in facts {
        let facts = parse_facts(f, d).map_err(|e| anyhow::anyhow!("--fact {e}"))?;
        for fact in &facts {
            told.apply(d, fact);
        }
    }
    Ok(told)
}

/// The values of a state that the domain's `:- show` and `:- hide` let a plan show.
fn state_list(s: &State, d: &Description) -> Vec<String> {
    s.values()
        .filter(|(c, v)| d.shows(c, v))
        .map(|(c, v)| show(c, v))
        .collect()
}

/// Whether the domain's `:- show` and `:- hide` let a plan show an action.
fn shows_action(d: &Description, a: &ActionCall) -> bool {
    // The robot's action carries its arguments as text; each is an object of the
    // domain, or an integer.
    let arg = |s: &String| {
        s.parse::<i64>().map(Term::Int).unwrap_or_else(|_| {
            d.sorts
                .iter()
                .flat_map(|sort| &sort.objects)
                .find(|o| o.to_string() == *s)
                .cloned()
                .unwrap_or_else(|| Term::sym(s.clone()))
        })
    };
    let term = Term::app(a.name.clone(), a.args.iter().map(arg).collect());
    d.shows(&term, &Term::sym("true"))
}

pub fn outcome_json(outcome: &Outcome, d: &Description) -> serde_json::Value {
    let stats = outcome.stats();
    let mut v = json!({
        "status": outcome.status(),
        "sentence": outcome.sentence(),
        "time_ms": stats.total.as_secs_f64() * 1000.0,
        "ground_ms": stats.ground.as_secs_f64() * 1000.0,
        "solve_ms": stats.solve.as_secs_f64() * 1000.0,
    });
    if let Outcome::Plan(p) = outcome {
        v["length"] = json!(p.len());
        v["actions"] = p
            .steps()
            .filter(|(_, a)| shows_action(d, a))
            .map(|(i, a)| json!({"step": i, "action": a.to_string()}))
            .collect();
        v["states"] = p.states.iter().map(|s| json!(state_list(s, d))).collect();
        v["assumed"] = p
            .assumed
            .iter()
            .filter(|(c, val)| d.shows(c, val))
            .map(|(c, val)| json!(show(c, val)))
            .collect();
    }
    v
}

fn print_outcome(outcome: &Outcome, goal: &str, states: bool, d: &Description) {
    let stats = outcome.stats();
    println!("Goal: {goal}");
    println!(
        "{} ({:.0} ms: grounding {:.0} ms, solving {:.0} ms)",
        outcome.sentence(),
        stats.total.as_secs_f64() * 1000.0,
        stats.ground.as_secs_f64() * 1000.0,
        stats.solve.as_secs_f64() * 1000.0
    );
    if let Outcome::Plan(p) = outcome {
        print_plan(p, states, d);
    }
}

/// The plan's steps, and what each changes, as far as the domain's `:- show` and
/// `:- hide` let it be shown.
fn print_plan(p: &Plan, states: bool, d: &Description) {
    for (i, step) in p.actions.iter().enumerate() {
        for a in step.iter().filter(|a| shows_action(d, a)) {
            println!("{:>4}  {a}", i);
        }
        if states {
            let (before, after) = (&p.states[i], &p.states[i + 1]);
            let changes: Vec<String> = after
                .values()
                .filter(|(c, v)| before.get(c) != Some(*v) && d.shows(c, v))
                .map(|(c, v)| show(c, v))
                .collect();
            if !changes.is_empty() {
                println!("        -> {}", changes.join(" "));
            }
        }
    }
    if !p.assumed.is_empty() {
        let assumed: Vec<String> = p
            .assumed
            .iter()
            .filter(|(c, v)| d.shows(c, v))
            .map(|(c, v)| show(c, v))
            .collect();
        println!("Assumed: {}", assumed.join(" "));
    }
}
