//! The conversation: what people type (or what the robot hears) is parsed, orders go to
//! the executive, answers become its facts, questions to the robot are answered from its
//! beliefs; what the robot does and says is printed as it happens.

mod commands;
mod english;
pub mod format;
mod input;
mod keep;
mod names;
mod reply;
mod teach;
mod utterance;

pub use english::English;
pub use format::context;

use commands::is_quit;
use input::{Line, Printer};
use keep::Keeper;
use std::path::Path;

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use steward_bridge::Commander;
use steward_core::robot::ActionCall;
use steward_core::text::shown;
use steward_executive::{ActionEnd, ActionRole, Executive, Note, Replan};
use steward_parser::Parser;

/// How the conversation runs.
pub struct Options {
    /// Read from a terminal with a prompt (else lines from stdin, as a script).
    pub interactive: bool,
    /// How long a script may wait for the robot at its end before giving up.
    pub drain: Duration,
}

pub struct Conversation {
    exec: Executive,
    parser: Parser,
    /// A handle on the robot's link (the executive owns the link), for `:world`.
    robot: Commander,
    speaker: Arc<Mutex<String>>,
    printer: Printer,
    verbose: bool,
    /// Set by `:quit`.
    quit: bool,
    /// Where what the robot learned is kept, if anywhere.
    memory: Option<Keeper>,
    /// What to say before the conversation starts.
    preface: Vec<String>,
    /// The last replan, for `:why`: the order and the reason.
    last_replan: Option<(u64, Replan)>,
    /// A look that found nothing, (the thing, where): said as progress when the robot
    /// moves on to look elsewhere.
    not_found: Option<(String, String)>,
    /// Run as a service (`steward serve`): the console's lines go to the log.
    service: bool,
    /// What a speaker the robot could not name said, kept until they give their name
    /// (`names.rs`); whether the robot asked it; the stranger it welcomed last.
    nameless: Option<String>,
    asked_name: bool,
    welcomed: Option<String>,
    /// The echo of what was just said (a script's line, speech heard), printed once
    /// the memory holds what it brought: an order, an answer.
    echo: Option<String>,
    /// The question asked about a word not known, with the sentence held (`teach.rs`).
    unknown: Option<teach::Pending>,
}

impl Conversation {
    pub fn new(
        exec: Executive,
        parser: Parser,
        robot: Commander,
        speaker: &str,
        verbose: bool,
    ) -> Conversation {
        Conversation {
            exec,
            parser,
            robot,
            speaker: Arc::new(Mutex::new(speaker.to_string())),
            printer: Arc::new(Mutex::new(None)),
            verbose,
            quit: false,
            memory: None,
            preface: Vec::new(),
            last_replan: None,
            not_found: None,
            service: false,
            nameless: None,
            asked_name: false,
            welcomed: None,
            echo: None,
            unknown: None,
        }
    }

    /// Keeps what the robot learns in `path`: restores what is there now, and saves
    /// after every change.
    pub fn remember_in(&mut self, path: &Path) -> anyhow::Result<()> {
        let (keeper, told) = Keeper::open(path, &mut self.exec, &mut self.parser)?;
        self.memory = Some(keeper);
        self.preface.extend(told);
        Ok(())
    }

    /// Saves the memory if it changed.
    fn keep(&mut self) {
        let (exec, parser) = (&self.exec, &self.parser);
        if let Some(line) = self.memory.as_mut().and_then(|k| k.keep(exec, parser)) {
            self.say(&line);
        }
    }

    /// Prints the echo of what was said, after saving what it brought: an order or an
    /// answer shown is one a steward killed at once still has.
    fn flush_echo(&mut self) {
        if let Some(echo) = self.echo.take() {
            self.keep();
            self.say(&echo);
        }
    }

    /// Prints a line of the console (not spoken); a service logs it.
    fn say(&mut self, text: &str) {
        self.flush_echo();
        if self.service {
            tracing::info!("{}", input::safe(text.trim_start()));
        } else {
            input::print(&self.printer, text);
        }
    }

    /// Writes a line to the log.
    fn log(&self, text: &str) {
        if self.service {
            tracing::warn!("{}", input::safe(text.trim_start_matches("steward: ")));
        } else {
            input::log(&self.printer, text);
        }
    }

    /// Serves for ever, as `steward serve`: what people say comes from the robot's
    /// microphone (`Note::Heard`), every reply goes out through its speaker, and the
    /// console's lines go to the log. While the robot is away the log says so every
    /// `every`.
    pub fn serve(mut self, every: Duration) -> ! {
        self.service = true;
        for line in std::mem::take(&mut self.preface) {
            self.say(&line);
        }
        let mut said_away = Instant::now();
        loop {
            self.pump(Duration::from_millis(50));
            if self.exec.phase() == steward_executive::Phase::RobotAway
                && said_away.elapsed() >= every
            {
                tracing::info!("still waiting for the robot to come back");
                said_away = Instant::now();
            }
        }
    }

    /// Says `text` through the robot to `to` (a person of the home, or whoever is
    /// there), and prints it.
    fn speak(&mut self, to: Option<&str>, text: &str) {
        self.say(&format!("robot: {text}"));
        if let Err(e) = self.exec.say(text, to) {
            input::log(
                &self.printer,
                &format!("steward: could not say '{text}': {e}"),
            );
        }
    }

    fn speaker(&self) -> String {
        self.speaker
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    /// Runs the conversation until `:quit` or the end of input (and, for a script,
    /// until the robot has finished what it was asked).
    pub fn run(mut self, options: &Options) -> anyhow::Result<()> {
        if options.interactive {
            let (lines, printer, taken) = input::terminal(
                Arc::clone(&self.speaker),
                self.words(),
                input::history_file(),
            )?;
            self.printer = printer;
            for line in std::mem::take(&mut self.preface) {
                self.say(&line);
            }
            self.say("steward: the robot is ready. Say what you want (':help' for commands).");
            let mut ended = false;
            while !self.quit {
                self.pump(Duration::from_millis(30));
                match lines.try_recv() {
                    Ok(Line::Text(l)) => {
                        self.line(&l);
                        let _ = taken.send(());
                    }
                    Ok(Line::Unreadable(why)) => {
                        self.log(&format!("steward: {why}"));
                        let _ = taken.send(());
                    }
                    Ok(Line::End) | Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                        ended = true;
                        break;
                    }
                    Err(std::sync::mpsc::TryRecvError::Empty) => {}
                }
            }
            if ended && self.exec.busy() {
                self.say("steward: stopping with an order unfinished.");
            }
            return Ok(());
        }
        for line in std::mem::take(&mut self.preface) {
            self.say(&line);
        }
        self.script(options.drain);
        Ok(())
    }

    /// Runs a script: the first line at once, and each after it once the robot is ready
    /// after the line before (it serves no order, or waits for an answer, or `drain`
    /// has passed), except `:quit`, which is answered at once, even while the robot
    /// works or floods.
    fn script(&mut self, drain: Duration) {
        use std::sync::mpsc::TryRecvError;
        let lines = input::script();
        let mut next: Option<Line> = None;
        // Since when the robot works on the last line taken, until it is ready again.
        let mut working: Option<Instant> = None;
        loop {
            self.pump(Duration::from_millis(20));
            if next.is_none() {
                next = match lines.try_recv() {
                    Ok(l) => Some(l),
                    Err(TryRecvError::Disconnected) => Some(Line::End),
                    Err(TryRecvError::Empty) => None,
                };
            }
            if working.is_some_and(|since| {
                !self.exec.busy() || self.exec.question().is_some() || since.elapsed() >= drain
            }) {
                working = None;
            }
            let ready = working.is_none();
            match next.take() {
                Some(Line::Text(l)) if is_quit(&l) => {
                    self.line(&l);
                    if self.exec.busy() {
                        self.say("steward: stopping with an order unfinished.");
                    }
                    return;
                }
                Some(Line::End) => break,
                Some(l) if !ready => next = Some(l),
                Some(Line::Text(l)) => {
                    self.line(&l);
                    working = Some(Instant::now());
                }
                Some(Line::Unreadable(why)) => self.log(&format!("steward: {why}")),
                None => {}
            }
        }
        self.wait_until_idle(drain);
    }

    fn wait_until_idle(&mut self, limit: Duration) {
        let start = Instant::now();
        while self.exec.busy() && start.elapsed() < limit {
            if self.exec.question().is_some() {
                let (person, _) = self.exec.question().unwrap_or_default();
                self.say(&format!(
                    "steward: the script ended while the robot waits for {person}'s answer."
                ));
                return;
            }
            self.pump(Duration::from_millis(20));
        }
        if self.exec.busy() {
            self.say("steward: the script ended before the robot finished.");
        }
    }

    /// Lets the executive handle what the robot sent, and prints what happened.
    fn pump(&mut self, wait: Duration) {
        let notes = self.exec.poll(wait);
        // What the notes show (an action started, a question asked) is saved first.
        self.keep();
        for note in notes {
            self.note(note);
        }
        self.keep();
    }

    fn note(&mut self, note: Note) {
        if let Note::Heard { speaker, text } = &note {
            // A speaker whose name cannot be a person's is taken as one not named.
            let named = speaker.as_deref().and_then(|s| match self.known_as(s) {
                Ok(p) => Some(p),
                Err(e) => {
                    self.log(&format!("steward: a speaker called '{}': {e}", shown(s)));
                    None
                }
            });
            let who = match named {
                Some(p) => p,
                None if self.speaker().is_empty() => return self.unnamed(text),
                None => self.speaker(),
            };
            self.echo = Some(format!("{} (heard): {}", shown(&who), shown(text)));
            self.utterance(&who, text);
            self.flush_echo();
            return;
        }
        self.progress(&note);
        if let Some(line) = format::log_line(&note, self.verbose) {
            self.log(&line);
        }
        let (lines, speech) = {
            let en = English::of(&self.exec);
            (
                format::note(&note, &en, self.verbose, &self.speaker()),
                format::spoken(&note, &en),
            )
        };
        if let Some(s) = speech {
            self.speak(s.to.as_deref(), &s.text);
        }
        for line in lines {
            self.say(&line);
        }
    }

    /// Keeps what `:why` and the robot's progress need: the last replan, and a look
    /// that found nothing, said when the robot moves on to look elsewhere.
    fn progress(&mut self, note: &Note) {
        let role = |a: &ActionCall| self.exec.roles().role_of(&a.name);
        match note {
            Note::Replanning { order, reason } => self.last_replan = Some((*order, reason.clone())),
            Note::Ended {
                action,
                outcome: ActionEnd::Failed(Replan::Failed { .. }),
                ..
            } if role(action) == Some(ActionRole::Look) => {
                let here = self.exec.state().get(&self.exec.roles().robot_at());
                if let (Some(thing), Some(here)) = (action.args.first(), here) {
                    self.not_found = Some((thing.clone(), here.to_string()));
                }
            }
            Note::Started { action, .. } if role(action) == Some(ActionRole::MoveTo) => {
                if let (Some((thing, at)), Some(next)) =
                    (self.not_found.take(), action.args.first())
                {
                    let line = English::of(&self.exec).trying_elsewhere(&thing, &at, next);
                    let to = self.exec.doing().map(|d| d.speaker);
                    self.speak(to.as_deref(), &line);
                }
            }
            Note::Finished { .. } | Note::GaveUp { .. } => self.not_found = None,
            _ => {}
        }
    }

    fn line(&mut self, line: &str) {
        // A line pasted at the terminal is cut as a script's is on reading.
        let line = steward_core::text::cut(line);
        let line = line.trim();
        if line.is_empty() {
            return;
        }
        if !std::io::IsTerminal::is_terminal(&std::io::stdin()) {
            // Echo a script's lines, so that a transcript reads as a conversation.
            self.echo = Some(format!("{}> {line}", self.speaker()));
        }
        if let Some(command) = line.strip_prefix(':') {
            self.flush_echo();
            self.command(command.trim());
            return;
        }
        let speaker = self.speaker();
        self.utterance(&speaker, line);
        self.flush_echo();
        self.keep();
    }

    /// The person a speaker's name is: of the home, of this run, or a stranger, who
    /// is greeted and becomes a person of this run; an error for a name that cannot be
    /// a person's.
    fn known_as(&mut self, name: &str) -> Result<String, steward_executive::ExecError> {
        match self.exec.person_called(name)? {
            (p, false) => Ok(p),
            (p, true) => {
                self.say(&format!(
                    "steward: {p} is new to me: a person of this run from now on"
                ));
                let line = format!(
                    "Hello, {}. I have not met you before.",
                    English::of(&self.exec).names.person(&p)
                );
                self.speak(Some(&p), &line);
                self.welcomed = Some(p.clone());
                self.keep();
                Ok(p)
            }
        }
    }
}
