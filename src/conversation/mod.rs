//! The conversation: what people type (or what the robot hears) is parsed, orders go to
//! the executive, answers become its facts, questions to the robot are answered from its
//! beliefs; what the robot does and says is printed as it happens.

mod english;
pub mod format;
mod input;
mod keep;
mod names;
mod reply;
mod teach;

pub use english::English;
pub use format::context;

use input::{Line, Printer};
use keep::Keeper;
use std::path::Path;

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use steward_bridge::Commander;
use steward_core::robot::ActionCall;
use steward_core::text::shown;
use steward_executive::{ActionEnd, ActionRole, ExecError, Executive, Note, Replan};
use steward_parser::{Belief, Parser, Unsupported, Utterance, UtteranceKind};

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

    fn command(&mut self, command: &str) {
        let (name, arg) = command
            .split_once(char::is_whitespace)
            .map_or((command, ""), |(a, b)| (a, b.trim()));
        match name {
            "as" if arg.is_empty() => self.say("steward: ':as NAME': say who speaks"),
            "as" => match self.known_as(arg) {
                Ok(p) => *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = p,
                Err(e) => self.say(&format!("steward: ':as {}': {e}", shown(arg))),
            },
            "beliefs" => {
                let b = self.exec.beliefs();
                if b.is_empty() {
                    self.say("  (no beliefs yet)");
                }
                for l in b {
                    self.say(&format!("  {l}"));
                }
            }
            "plan" => {
                let p = self.exec.plan_lines();
                if p.is_empty() {
                    self.say("  (no plan: the robot is idle)");
                }
                for l in p {
                    self.say(&format!("  {l}"));
                }
            }
            "cancel" | "stop" => self.cancel_command(arg),
            "why" => self.why(),
            "world" => match self.robot.sim_world() {
                Ok(w) => self.say(&w.describe()),
                Err(e) => self.say(&format!("steward: no world to show: {e}")),
            },
            "help" => self.say(HELP),
            "quit" | "exit" | "q" => self.quit = true,
            other => self.say(&format!(
                "steward: unknown command ':{}'; ':help' lists them",
                shown(other)
            )),
        }
    }

    /// `:cancel` (the current order, else the last queued) or `:cancel N`.
    fn cancel_command(&mut self, arg: &str) {
        let which = if arg.is_empty() {
            None
        } else {
            match arg.trim_start_matches('#').parse::<u64>() {
                Ok(n) => Some(n),
                Err(_) => {
                    self.say(&format!(
                        "steward: ':cancel {}': not an order number",
                        shown(arg)
                    ));
                    return;
                }
            }
        };
        let speaker = self.speaker();
        if let Err(e) = self.exec.cancel(which, &speaker) {
            self.say(&format!("steward: {e}"));
        }
    }

    /// `:why`: the last replan, in plain words.
    fn why(&mut self) {
        let line = match &self.last_replan {
            Some((order, why)) => format!(
                "I planned order {order} again because {}.",
                English::of(&self.exec).replan(why)
            ),
            None => "I have not had to plan anything again.".into(),
        };
        self.say(&format!("  {line}"));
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

    /// What a person said: parsed, and acted on or answered, every reply spoken to them.
    fn utterance(&mut self, speaker: &str, text: &str) {
        if self.answer_word(speaker, text) {
            return;
        }
        let ctx = context(&self.exec, speaker);
        let interp = self.parser.parse(text, &ctx);
        match (interp.kind, interp.utterance) {
            (
                UtteranceKind::Command,
                Utterance::Command {
                    goal,
                    speaker: said,
                },
            ) => {
                // "I am Bob, bring me a coke": the order is Bob's, and Bob speaks now.
                let speaker = match said {
                    Some(s) => {
                        *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = s.clone();
                        s
                    }
                    None => speaker.to_string(),
                };
                match self.exec.order(&goal.rules(), &speaker, text) {
                    Ok(_) => {}
                    // "Follow Bob" with laws that have no following: said in plain
                    // words, with what the robot can do; the goal and why in the log.
                    Err(e @ ExecError::Goal(_)) => {
                        self.log(&format!("steward: order not taken: {e}"));
                        let can = English::of(&self.exec).can_do();
                        let line =
                            format!("I understood that, but my laws have no way to do it. {can}");
                        self.speak(Some(&speaker), &line);
                    }
                    Err(e) => {
                        let line = format!("I understood that, but I cannot plan it: {e}");
                        self.speak(Some(&speaker), &line);
                    }
                }
            }
            (_, Utterance::Answer { facts }) => self.answer(speaker, &facts),
            (_, Utterance::Stop) => self.stop(speaker),
            (_, Utterance::Identity { person }) => {
                *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = person.clone();
                let line = format!("Hello, {}.", English::of(&self.exec).names.person(&person));
                self.speak(Some(&person), &line);
            }
            (_, Utterance::Question(q)) => {
                let answer = reply::answer(&q, &self.exec, speaker);
                self.speak(Some(speaker), &answer);
            }
            (_, Utterance::Affirm | Utterance::Deny) => self.speak(Some(speaker), "OK."),
            (_, Utterance::Unsupported(Unsupported::Greeting)) => {
                let line = format!("Hello, {}.", English::of(&self.exec).names.person(speaker));
                self.speak(Some(speaker), &line);
            }
            // "Open the door": what it cannot, and what it can instead.
            (_, Utterance::Unsupported(u @ Unsupported::Action { .. })) => {
                let s = steward_executive::speech::sentence(&u.to_string());
                let can = English::of(&self.exec).can_do();
                self.speak(Some(speaker), &format!("{s}. {can}"));
            }
            (_, Utterance::Unsupported(u)) => {
                let s = steward_executive::speech::sentence(&u.to_string());
                self.speak(Some(speaker), &format!("{s}."));
            }
            // "My name is Carol", a name the home does not know: a person of this run.
            (_, Utterance::Unknown(_)) if names::name_in(text, false).is_some() => {
                let name = names::name_in(text, false).unwrap_or_default();
                if let Ok(p) = self.known_as(&name) {
                    *self.speaker.lock().unwrap_or_else(|e| e.into_inner()) = p.clone();
                    if self.welcomed.as_deref() != Some(p.as_str()) {
                        let line = format!("Hello, {}.", English::of(&self.exec).names.person(&p));
                        self.speak(Some(&p), &line);
                    }
                }
            }
            // A word not known, in an order or a question (not in an answer to where a
            // thing is: places learn no names): asked about, the sentence held.
            (_, Utterance::Unknown(nu))
                if self.exec.question().is_none_or(|(p, _)| p != speaker)
                    && self.ask_about(speaker, text, &nu) => {}
            (_, Utterance::Unknown(why)) => {
                self.speak(Some(speaker), &format!("I did not understand that: {why}."));
                if let Some((person, thing)) = self.exec.question()
                    && person == speaker
                {
                    let again = English::of(&self.exec).names.ask_where(&thing, &person);
                    self.speak(Some(speaker), &again);
                }
            }
            (kind, _) => self.speak(
                Some(speaker),
                &format!("I do not know what to do with that ({kind})."),
            ),
        }
    }

    /// An answer (or news of where a thing is): told to the executive, and acknowledged
    /// ("OK, I will look on the end table.").
    fn answer(&mut self, speaker: &str, facts: &[Belief]) {
        let asp: Vec<_> = facts.iter().map(Belief::fact).collect();
        if let Err(e) = self.exec.tell(&asp, speaker) {
            let line = format!("I understood that, but it does not fit what I know: {e}");
            self.speak(Some(speaker), &line);
            return;
        }
        // What the executive made of it first: an answer set aside (it said why, to
        // them) is not acknowledged.
        let notes = self.exec.notes();
        let set_aside = notes.iter().any(|n| match n {
            Note::Said { to, .. } => to.as_deref() == Some(speaker),
            Note::Replanning { reason, .. } => {
                matches!(reason, Replan::AnswerContradicts { .. })
            }
            _ => false,
        });
        for n in notes {
            self.note(n);
        }
        if set_aside {
            return;
        }
        let ack = {
            let names = &English::of(&self.exec).names;
            match facts.first() {
                Some(Belief::At { place, .. }) => {
                    format!("OK, I will look {}.", names.at(&place.symbol))
                }
                Some(Belief::NeedSearch { .. }) => "OK, I will search for it.".to_string(),
                _ => "OK.".to_string(),
            }
        };
        self.speak(Some(speaker), &ack);
    }

    /// "stop", "never mind": the speaker's order stops (the action in flight is
    /// cancelled on the robot); the executive says when it has.
    fn stop(&mut self, speaker: &str) {
        if self.exec.cancel(None, speaker).is_err() {
            self.speak(Some(speaker), "There is nothing to stop.");
        }
    }

    /// The words tab completion offers: commands, the lexicon's and the home's.
    fn words(&self) -> Vec<String> {
        let mut w: Vec<String> = [
            ":as", ":beliefs", ":plan", ":cancel", ":why", ":world", ":help", ":quit",
        ]
        .map(String::from)
        .to_vec();
        w.extend(
            self.parser
                .lexicon()
                .entries()
                .iter()
                .flat_map(|e| e.words.iter().cloned()),
        );
        // The home's names, word by word ("dining", "table"): rooms, locations, kinds,
        // categories and people.
        let home = self.exec.home();
        let names = home
            .rooms
            .iter()
            .flat_map(|r| &r.names)
            .chain(home.locations.iter().flat_map(|l| &l.names))
            .chain(
                home.kinds
                    .iter()
                    .flat_map(|k| k.names.iter().chain(&k.plural)),
            )
            .chain(
                home.categories
                    .iter()
                    .flat_map(|c| c.names.iter().chain(&c.plural)),
            )
            .chain(home.people.iter().flat_map(|p| &p.names));
        w.extend(names.flat_map(|n| {
            n.split_whitespace()
                .map(str::to_lowercase)
                .collect::<Vec<_>>()
        }));
        w.sort();
        w.dedup();
        w
    }
}

/// Whether a line is `:quit` (or `:exit`, `:q`).
fn is_quit(line: &str) -> bool {
    line.trim()
        .strip_prefix(':')
        .is_some_and(|c| matches!(c.trim(), "quit" | "exit" | "q"))
}

const HELP: &str = "\
Say what you want, as you would to a robot: \"bring me a pepsi\", \"go to the kitchen\",
\"find the water in the dining room\". When the robot asks where something is, answer:
\"on the side table\", \"in the kitchen\", \"I don't know\". Commands:
  :as NAME    speak as another person (the prompt shows who speaks); a name the
              home does not know is a new person of this run
  :beliefs    what the robot believes: where things are, what it searched
  :plan       the plan being carried out, and the orders waiting
  :cancel [N] stop the order being served (or order N, served or waiting); saying
              \"stop\", \"never mind\" or \"cancel the order\" does it too
  :why        why the robot last planned again, in plain words
  :world      the simulated world as it really is
  :help       this text
  :quit       leave (Ctrl-D too)";
