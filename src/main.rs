//! steward: the brain of a domestic service robot.
//!
//! A person says what they want ("bring me a pepsi"); a CCG parser turns it into an ASP
//! goal; a BC domain compiled to ASP is planned over with clingo; the plan runs on a
//! robot over Zenoh (by default a simulated one in this process), and the robot's
//! percepts are watched while it acts so that it replans when the world disagrees.
//!
//! This file is only the command line: each subcommand lives in `cmd/`, and only the
//! binary knows how the crates are wired together.

mod cmd;
mod conversation;
mod eval;
mod soak;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "steward", version, about, long_about = None)]
#[command(
    after_help = "With no subcommand, steward starts a conversation with the \
built-in simulated robot in the paper's home (the options above are those of \
'steward chat'). Type ':help' at the prompt.",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    chat: Box<cmd::chat::Args>,
}

#[derive(Subcommand)]
enum Command {
    /// The ASP translation of a BC domain.
    Compile(cmd::compile::Args),
    /// A plan for a goal from the robot's initial state.
    Plan(cmd::plan::Args),
    /// The interpretation of a sentence, or of each line of stdin.
    Parse(cmd::parse::Args),
    /// The simulated robot as a Zenoh node of its own.
    Sim(Box<cmd::sim::Args>),
    /// The conversation, with the built-in simulated robot or (--connect) a robot over
    /// Zenoh.
    Chat(Box<cmd::chat::Args>),
    /// The brain as a service: hears on the robot's speech/heard, speaks through it,
    /// logs to stderr, never exits on its own (for a launch file or systemd).
    Serve(Box<cmd::serve::Args>),
    /// The paper's evaluation in simulation: its seven scenarios, or its experiment.
    Eval(cmd::eval::Args),
    /// The experiment's trials under a flood of percepts (1000 a second by default):
    /// memory and plan latency, against a baseline without it.
    Soak(cmd::soak::Args),
}

/// A filter's way with a closed pipe (`steward plan ... | head`): end quietly when the
/// reader is gone, as Unix tools do, instead of a panic or "Broken pipe" on stdout's next
/// write. Only for the commands that write a result and exit: the ones that talk to a
/// robot keep Rust's default, so a closed socket is an error to handle, not a signal.
fn end_quietly_on_a_closed_pipe() {
    #[cfg(unix)]
    // SAFETY: restoring a signal's default disposition before any thread is started.
    #[allow(unsafe_code)]
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if matches!(
        cli.command,
        Some(Command::Compile(_) | Command::Plan(_) | Command::Parse(_))
    ) {
        end_quietly_on_a_closed_pipe();
    }
    let result = match cli.command {
        Some(Command::Compile(args)) => cmd::compile::run(args),
        Some(Command::Plan(args)) => cmd::plan::run(args),
        Some(Command::Parse(args)) => cmd::parse::run(args),
        Some(Command::Sim(args)) => cmd::sim::run(*args),
        Some(Command::Chat(args)) => cmd::chat::run(*args),
        Some(Command::Serve(args)) => cmd::serve::run(*args),
        Some(Command::Eval(args)) => cmd::eval::run(args),
        Some(Command::Soak(args)) => cmd::soak::run(args),
        None => cmd::chat::run(*cli.chat),
    };
    let code = match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("steward: {e:#}");
            ExitCode::from(2)
        }
    };
    #[cfg(unix)]
    if steward_reasoner::planner::grounding_abandoned() {
        end_now(code);
    }
    code
}

/// Ends the process at once, without the exit handlers: a grounding given up on at its
/// budget still runs in its thread, and clingo's static tables, destroyed at a normal
/// exit, are still in its use.
#[cfg(unix)]
fn end_now(code: ExitCode) -> ! {
    use std::io::Write;
    let _ = std::io::stdout().flush();
    let _ = std::io::stderr().flush();
    // ExitCode hides its number: found by comparing with each one a process can end with.
    let status = (0..=u8::MAX)
        .find(|&n| ExitCode::from(n) == code)
        .map_or(1, i32::from);
    // SAFETY: _exit ends the process; nothing of this process runs after it.
    #[allow(unsafe_code)]
    unsafe {
        libc::_exit(status)
    }
}
