//! The measure of the parser on RoboCup@Home GPSR commands: a file in the command
//! generator's format (a header `category<TAB>command`, then one command a line), each
//! command parsed and its goal checked against what its category asks.
//!
//! The checker reads a command on its own, with the generator's words
//! (`generator.txt`) and the arena's names, never the parser's lexicon: it splits it
//! into clauses at "and" and "then", reads each clause's slots (the object, the
//! places, the person and how they look, the topic), checks that the clauses are in
//! an order the category makes (`categories.md`), and builds the goal the chain means
//! by the table of `docs/parser.md`. The parser passes when its goal is that goal, up
//! to the names of variables and the order of conditions.

mod clause;
mod compare;
pub use clause::{Clause, Who};
mod expect;
mod words;

use crate::context::Context;
use crate::parser::Parser;
use crate::utterance::Utterance;
use std::collections::BTreeMap;
use std::fmt;

/// One command of a GPSR file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Command {
    /// Its line in the file, from 1.
    pub line: usize,
    /// The generator's top-level rule: `goToLoc`, `countPrsInRoom`, ...
    pub category: String,
    pub text: String,
}

/// A GPSR file that cannot be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum GpsrError {
    /// The first line is not `category<TAB>command`.
    #[error("line 1: expected the header 'category<TAB>command', found '{found}'")]
    Header { found: String },
    /// A line that is not a category, a tab and a command.
    #[error("line {line}: expected 'category<TAB>command', found '{text}'")]
    Line { line: usize, text: String },
}

/// Reads a file in the generator's format; blank lines are skipped.
pub fn read(text: &str) -> Result<Vec<Command>, GpsrError> {
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, h)) if h.trim_end() == "category\tcommand" => {}
        other => {
            return Err(GpsrError::Header {
                found: other.map(|(_, h)| h.to_string()).unwrap_or_default(),
            });
        }
    }
    let mut out = Vec::new();
    for (k, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        match line.split_once('\t') {
            Some((category, text)) if !category.trim().is_empty() && !text.trim().is_empty() => {
                out.push(Command {
                    line: k + 1,
                    category: category.trim().to_string(),
                    text: text.trim().to_string(),
                });
            }
            _ => {
                return Err(GpsrError::Line {
                    line: k + 1,
                    text: line.to_string(),
                });
            }
        }
    }
    Ok(out)
}

/// What came of one command.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// A command whose goal is what its category asks.
    Passed,
    /// A command with another goal (what the checker expected), or no command.
    Wrong(String),
    /// Understood, not done: why.
    Unsupported(String),
    /// Not understood: why.
    Unknown(String),
    /// The checker could not read the command itself (a sentence of no category's).
    Unchecked(String),
}

/// One command, what the parser made of it, and the verdict.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Checked {
    pub command: Command,
    pub asp: Vec<String>,
    pub verdict: Verdict,
}

/// Reads commands as the generator means them, over one arena's names.
pub struct Checker {
    words: words::Words,
}

impl Checker {
    pub fn new(parser: &Parser) -> Checker {
        Checker {
            words: words::Words::new(parser.vocabulary()),
        }
    }

    /// A command read as a referee reads it, clause by clause, with the generator's
    /// words and the arena's names (never the parser's): what an evaluation sets the
    /// arena up for and judges the robot by.
    pub fn referee(&self, text: &str) -> Result<Vec<Clause>, String> {
        clause::clauses(&self.words, &words::command_words(text))
    }

    /// Parses a command in its context (the speaker is "me") and checks its goal.
    pub fn check(&self, parser: &Parser, ctx: &Context, c: &Command) -> Checked {
        let i = parser.parse(&c.text, ctx);
        let verdict = match &i.utterance {
            Utterance::Command { goal, .. } => self.verdict(c, goal, ctx),
            Utterance::Unsupported(u) => Verdict::Unsupported(u.to_string()),
            Utterance::Unknown(nu) => Verdict::Unknown(nu.to_string()),
            other => Verdict::Wrong(format!("{}, not a command", other.kind())),
        };
        Checked {
            command: c.clone(),
            asp: i.asp,
            verdict,
        }
    }

    fn verdict(&self, c: &Command, goal: &crate::Goal, ctx: &Context) -> Verdict {
        let speaker = ctx.speaker.as_deref().unwrap_or_default();
        let words = words::command_words(&c.text);
        let expected = clause::clauses(&self.words, &words).and_then(|clauses| {
            expect::shape(&c.category, &clauses)?;
            expect::goal(&clauses, speaker, &self.words.waypoint_rooms)
        });
        match expected {
            Err(why) => Verdict::Unchecked(why),
            Ok(e) => match compare::same(&e, goal) {
                Ok(()) => Verdict::Passed,
                Err(why) => Verdict::Wrong(why),
            },
        }
    }
}

/// The verdicts of one category, or of all.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    pub total: usize,
    pub passed: usize,
    pub wrong: usize,
    pub unsupported: usize,
    pub unknown: usize,
    pub unchecked: usize,
}

impl Tally {
    fn add(&mut self, v: &Verdict) {
        self.total += 1;
        match v {
            Verdict::Passed => self.passed += 1,
            Verdict::Wrong(_) => self.wrong += 1,
            Verdict::Unsupported(_) => self.unsupported += 1,
            Verdict::Unknown(_) => self.unknown += 1,
            Verdict::Unchecked(_) => self.unchecked += 1,
        }
    }
}

/// The verdicts of a file: per category, overall, and every command that did not pass.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    pub categories: BTreeMap<String, Tally>,
    pub all: Tally,
    pub failures: Vec<Checked>,
}

/// Checks every command.
pub fn run(parser: &Parser, ctx: &Context, commands: &[Command]) -> Report {
    let checker = Checker::new(parser);
    let mut report = Report::default();
    for c in commands {
        let checked = checker.check(parser, ctx, c);
        report.all.add(&checked.verdict);
        report
            .categories
            .entry(c.category.clone())
            .or_default()
            .add(&checked.verdict);
        if checked.verdict != Verdict::Passed {
            report.failures.push(checked);
        }
    }
    report
}

impl fmt::Display for Report {
    /// A table of the categories and the total, then up to three failures a category.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<30} {:>5} {:>6} {:>5} {:>11} {:>7} {:>9}",
            "category", "n", "passed", "wrong", "unsupported", "unknown", "unchecked"
        )?;
        let row = |f: &mut fmt::Formatter<'_>, name: &str, t: &Tally| {
            writeln!(
                f,
                "{name:<30} {:>5} {:>6} {:>5} {:>11} {:>7} {:>9}",
                t.total, t.passed, t.wrong, t.unsupported, t.unknown, t.unchecked
            )
        };
        for (name, t) in &self.categories {
            row(f, name, t)?;
        }
        row(f, "all", &self.all)?;
        let mut shown: BTreeMap<&str, usize> = BTreeMap::new();
        for c in &self.failures {
            let n = shown.entry(&c.command.category).or_default();
            *n += 1;
            if *n > 3 {
                continue;
            }
            writeln!(
                f,
                "\nline {}: {}: {}",
                c.command.line, c.command.category, c.command.text
            )?;
            writeln!(f, "  {:?}", c.verdict)?;
            for a in c.asp.iter().take(1) {
                writeln!(f, "  got {a}")?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eindhoven() -> Parser {
        let text = include_str!("../../../scenarios/arenas/eindhoven2024.json");
        let home = steward_core::Home::parse(text, "eindhoven2024.json").expect("the arena reads");
        Parser::from_home(&home).expect("its parser builds")
    }

    #[test]
    fn a_file_needs_the_generators_header_and_a_tab_on_every_line() {
        assert!(matches!(read("cat\tcmd\n"), Err(GpsrError::Header { .. })));
        assert_eq!(
            read("category\tcommand\ngoToLoc\tgo to the exit\n\nno tab here\n"),
            Err(GpsrError::Line {
                line: 4,
                text: "no tab here".into()
            })
        );
        let ok = read("category\tcommand\ngoToLoc\tGo to the exit\n").expect("reads");
        assert_eq!(ok[0].line, 2);
        assert_eq!(ok[0].category, "goToLoc");
    }

    /// The checker's own goal for a chain, from the table of docs/parser.md, and the
    /// parser's compared with it up to variable names.
    #[test]
    fn the_checker_expects_the_goal_of_the_table() {
        let parser = eindhoven();
        let words = words::Words::new(parser.vocabulary());
        let text = "Navigate to the kitchen then find the waving person and follow them";
        let clauses = clause::clauses(&words, &words::command_words(text)).expect("reads");
        assert!(expect::shape("goToLoc", &clauses).is_ok());
        assert!(expect::shape("findPrsInRoom", &clauses).is_err());
        let goal = expect::goal(&clauses, "operator", &words.waypoint_rooms).expect("a goal");
        assert_eq!(
            goal.asp()[0],
            "goal(1) :- roboloc(kitchen1,T1), roboloc(P1,T2), believepersonat(P1,kitchen1,T2), \
             believelooks(P1,waving,T2), followed(P1,none,maxstep), T1<T2, person(P1)."
        );
    }

    /// Guards the checker itself: a goal that differs in a place, a person, a look or
    /// the order of its parts does not pass.
    #[test]
    fn a_goal_that_differs_anywhere_is_wrong() {
        let parser = eindhoven();
        let ctx = Context::new().speaker("operator");
        let checker = Checker::new(&parser);
        let command = |category: &str, text: &str| Command {
            line: 2,
            category: category.into(),
            text: text.into(),
        };
        let good = command(
            "findPrsInRoom",
            "Find a waving person in the living room and follow them",
        );
        assert_eq!(checker.check(&parser, &ctx, &good).verdict, Verdict::Passed);
        let i = parser.parse(&good.text, &ctx);
        let Utterance::Command { goal, .. } = i.utterance else {
            panic!("not a command");
        };
        for wrong in [
            "Find a waving person in the office and follow them",
            "Find a sitting person in the living room and follow them",
            "Find a waving person in the living room and follow them to the exit",
        ] {
            let v = checker.verdict(&command("findPrsInRoom", wrong), &goal, &ctx);
            assert!(matches!(v, Verdict::Wrong(_)), "{wrong}: {v:?}");
        }
        // The same conditions, in the other order of steps.
        let mut swapped = goal.clone();
        let first = swapped.parts[0].conditions.clone();
        swapped.parts[0].conditions = swapped.parts[1].conditions.clone();
        swapped.parts[1].conditions = first;
        assert!(matches!(
            checker.verdict(&good, &swapped, &ctx),
            Verdict::Wrong(_)
        ));
    }
}
