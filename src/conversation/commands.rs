//! The console's commands (`:as`, `:plan`, `:why`, ...), and the words its tab
//! completion offers.

use super::{Conversation, English};
use steward_core::text::shown;

impl Conversation {
    pub(super) fn command(&mut self, command: &str) {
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

    /// The words tab completion offers: commands, the lexicon's and the home's.
    pub(super) fn words(&self) -> Vec<String> {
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
pub(super) fn is_quit(line: &str) -> bool {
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
