//! What the robot says when it tells someone something: a talk topic (the time, the
//! date, its team), what it found out about a person, a count, the extreme thing on a
//! placement, and the answer to a person's question; each as the sentence said and, for
//! what can be right or wrong, the value reported (`3`, `cola`, `waving`). The values
//! come from the robot's beliefs and the arena's properties of kinds; the talk topics
//! and the answers from a knowledge base a team can extend (`executive/data/knowledge.json`).

use crate::people::People;
use crate::roles::{ActionRole, FluentRole, ObjectRole, Roles};
use crate::speech::Names;
use serde::Deserialize;
use std::time::{SystemTime, UNIX_EPOCH};
use steward_core::home::Home;
use steward_core::robot::ActionCall;
use steward_reasoner::asp::Term;
use steward_reasoner::state::State;

/// The built-in knowledge base.
pub const KNOWLEDGE: &str = include_str!("../data/knowledge.json");

/// What the robot knows to tell: its team, itself, and answers to questions.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Knowledge {
    pub version: u32,
    pub team: Team,
    /// What the robot says about itself.
    pub about_me: String,
    /// Questions people may ask, with their answers.
    pub answers: Vec<Answer>,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Team {
    pub name: String,
    pub country: String,
    pub affiliation: String,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Answer {
    pub question: String,
    pub answer: String,
}

impl Default for Knowledge {
    fn default() -> Knowledge {
        serde_json::from_str(KNOWLEDGE).expect("the built-in knowledge base is read in a test")
    }
}

impl Knowledge {
    /// The answer to a question heard: the one whose question shares the most words
    /// with it, if it shares most of them.
    pub fn answer(&self, heard: &str) -> Option<&str> {
        let words = |s: &str| -> Vec<String> {
            s.split(|c: char| !c.is_alphanumeric())
                .filter(|w| w.len() > 2)
                .map(str::to_lowercase)
                .collect()
        };
        let asked = words(heard);
        let (best, score) = self
            .answers
            .iter()
            .map(|a| {
                let q = words(&a.question);
                let shared = q.iter().filter(|w| asked.contains(w)).count();
                (a, shared as f64 / q.len().max(1) as f64)
            })
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        (score >= 0.6).then_some(best.answer.as_str())
    }

    /// What the robot says on a topic, now.
    pub fn topic(&self, topic: &str, now: SystemTime) -> String {
        let secs = now.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
        let days = (secs / 86_400) as i64;
        let (h, m) = ((secs % 86_400) / 3600, (secs % 3600) / 60);
        let date = |d: i64| {
            let (y, mo, da) = civil(d);
            format!("{} {da}, {y}", MONTHS[(mo - 1) as usize])
        };
        let weekday = |d: i64| WEEKDAYS[((d + 4).rem_euclid(7)) as usize];
        match topic {
            "time" => format!("It is {h:02}:{m:02}."),
            "today" => format!("Today is {}, {}.", weekday(days), date(days)),
            "tomorrow" => format!("Tomorrow is {}, {}.", weekday(days + 1), date(days + 1)),
            "weekday" => format!("Today is {}.", weekday(days)),
            "monthday" => format!("Today is the {} of the month.", ordinal(civil(days).2)),
            "teamname" => format!("My team is {}.", self.team.name),
            "teamcountry" => format!("My team is from {}.", self.team.country),
            "teamaffiliation" => format!("My team is from {}.", self.team.affiliation),
            _ => self.about_me.clone(),
        }
    }
}

const MONTHS: [&str; 12] = [
    "January",
    "February",
    "March",
    "April",
    "May",
    "June",
    "July",
    "August",
    "September",
    "October",
    "November",
    "December",
];
const WEEKDAYS: [&str; 7] = [
    "Sunday",
    "Monday",
    "Tuesday",
    "Wednesday",
    "Thursday",
    "Friday",
    "Saturday",
];

/// The civil date (year, month, day) of a day counted from 1970-01-01 (Howard
/// Hinnant's algorithm for the proleptic Gregorian calendar).
fn civil(days: i64) -> (i64, i64, i64) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

fn ordinal(n: i64) -> String {
    let suffix = match (n % 10, n % 100) {
        (1, r) if r != 11 => "st",
        (2, r) if r != 12 => "nd",
        (3, r) if r != 13 => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

/// What the executive knows when it tells: its beliefs, the names, the people.
pub struct Teller<'a> {
    pub home: &'a Home,
    pub roles: &'a Roles,
    pub state: &'a State,
    pub people: &'a People,
    pub knowledge: &'a Knowledge,
    /// The things the robot knows, with their kinds.
    pub symbols: &'a crate::symbols::Symbols,
}

impl Teller<'_> {
    fn names(&self) -> Names<'_> {
        Names {
            home: self.home,
            roles: self.roles,
        }
    }

    /// What the robot asks of the person it asks for help: to free its arm, to put
    /// back what fell out of its basket, or both.
    fn help(&self, to: &str) -> String {
        let names = self.names();
        let stuck = self
            .roles
            .term(FluentRole::ArmStuck, &[])
            .is_some_and(|c| self.state.is_true(&c));
        let fallen: Vec<String> =
            super::observe::in_holder(self.state, self.roles, ObjectRole::Floor)
                .iter()
                .map(|h| format!("the {}", names.kind(h)))
                .collect();
        let what = super::speech::and_list(&fallen);
        let one = fallen.len() == 1;
        let text = match (stuck, fallen.is_empty()) {
            (_, true) => format!("{to}, my arm is stuck. Could you free it, please?"),
            (false, false) => format!(
                "{to}, {what} slipped out of my basket. Could you put {} back, please?",
                if one { "it" } else { "them" }
            ),
            (true, false) => format!(
                "{to}, my arm is stuck and {what} slipped out of my basket. Could you free my arm and put {} back, please?",
                if one { "it" } else { "them" }
            ),
        };
        super::speech::sentence(&text)
    }

    /// What a telling action says, and the value it reports; `None` for an action that
    /// tells nothing.
    pub fn tell(&self, call: &ActionCall) -> Option<(String, Option<String>)> {
        let role = self.roles.role_of(&call.name)?;
        let arg = |i: usize| call.args.get(i).map(String::as_str).unwrap_or_default();
        let names = self.names();
        let to = names.person(arg(0));
        Some(match role {
            ActionRole::Greet => (format!("Hello, {to}. I am steward."), None),
            ActionRole::Say => (self.knowledge.topic(arg(1), SystemTime::now()), None),
            ActionRole::AnswerQuestion => (format!("{to}, what is your question?"), None),
            ActionRole::AskHelp => (self.help(&to), None),
            ActionRole::TellInfo => self.info(arg(1), arg(2)),
            ActionRole::TellCount => {
                let n = self.things_on(arg(2), arg(1)).len();
                let what = self.class_name(arg(1), n != 1);
                (
                    format!(
                        "There {} {n} {what} on {}.",
                        if n == 1 { "is" } else { "are" },
                        names.place(arg(2))
                    ),
                    Some(n.to_string()),
                )
            }
            ActionRole::TellPeopleCount => {
                let n = self.people_with(arg(1), arg(2));
                (
                    format!(
                        "I saw {n} {} {}.",
                        if n == 1 { "person" } else { "people" },
                        names.at(arg(2))
                    ),
                    Some(n.to_string()),
                )
            }
            ActionRole::TellExtreme => match self.extreme(arg(1), arg(2), arg(3)) {
                Some(kind) => (
                    format!(
                        "The {} thing on {} is the {}.",
                        arg(1),
                        names.place(arg(3)),
                        names.kind(&kind)
                    ),
                    Some(kind),
                ),
                None => (
                    format!("I found nothing of that kind on {}.", names.place(arg(3))),
                    None,
                ),
            },
            _ => return None,
        })
    }

    /// The name, pose or gesture of a person, as the robot found it.
    fn info(&self, what: &str, about: &str) -> (String, Option<String>) {
        if what == "name" {
            let name = self
                .people
                .name(about)
                .map(str::to_string)
                .or_else(|| self.home.person(about).map(|p| p.names[0].clone()));
            return match name {
                Some(n) => (format!("Their name is {n}."), Some(n)),
                None => ("I do not know their name.".into(), None),
            };
        }
        let gestures = [
            "waving",
            "raisingleft",
            "raisingright",
            "pointingleft",
            "pointingright",
        ];
        let postures = ["sitting", "standing", "lying"];
        let wanted: &[&str] = if what == "pose" { &postures } else { &gestures };
        let look = self.state.values().find_map(|(c, v)| {
            (self.roles.plays(c, FluentRole::BelievedLooks) && v.name() == Some("true"))
                .then(|| match c.args() {
                    [p, Term::Sym(l)] if p.to_string() == about && wanted.contains(&l.as_str()) => {
                        Some(l.clone())
                    }
                    _ => None,
                })
                .flatten()
        });
        match look {
            Some(l) => (format!("They are {}.", words_of(&l)), Some(l)),
            None => (format!("I did not see their {what}."), None),
        }
    }

    /// The things the robot believes on a placement, of a class (a kind, a category,
    /// or `object`).
    fn things_on(&self, placement: &str, class: &str) -> Vec<(String, String)> {
        self.state
            .values()
            .filter(|(c, v)| {
                self.roles.plays(c, FluentRole::BelievedAt) && v.name() == Some("true")
            })
            .filter_map(|(c, _)| match c.args() {
                [o, f] if f.to_string() == placement => {
                    let kind = self.symbols.thing(&o.to_string())?.kind.clone();
                    self.in_class(&kind, class).then(|| (o.to_string(), kind))
                }
                _ => None,
            })
            .collect()
    }

    fn in_class(&self, kind: &str, class: &str) -> bool {
        class == "object"
            || kind == class
            || self
                .home
                .kind(kind)
                .is_some_and(|k| self.home.lineage(&k.category).iter().any(|c| c.id == class))
    }

    /// How many people the robot believes at a site with a look.
    fn people_with(&self, look: &str, site: &str) -> usize {
        let believed = |role: FluentRole, who: &str, what: &str| {
            self.roles
                .term(role, &[who, what])
                .is_some_and(|c| self.state.is_true(&c))
        };
        let mut who: Vec<String> = self
            .state
            .values()
            .filter(|(c, v)| {
                self.roles.plays(c, FluentRole::BelievedPersonAt) && v.name() == Some("true")
            })
            .filter_map(|(c, _)| match c.args() {
                [p, s] if s.to_string() == site => Some(p.to_string()),
                _ => None,
            })
            .filter(|p| {
                self.state.values().any(|(c, v)| {
                    self.roles.plays(c, FluentRole::BelievedLooks)
                        && v.name() == Some("true")
                        && c.args().first().is_some_and(|x| x.to_string() == *p)
                        && c.args().get(1).is_some_and(|l| l.to_string() == look)
                }) || believed(FluentRole::BelievedLooks, p, look)
            })
            .collect();
        who.sort();
        who.dedup();
        who.len()
    }

    /// The kind of the thing on a placement (of a class) that is the most of a
    /// superlative, by the arena's properties of kinds.
    fn extreme(&self, superlative: &str, class: &str, placement: &str) -> Option<String> {
        let (property, most) = steward_core::home::superlative(superlative)?;
        let value = |kind: &str| self.home.number(kind, property);
        let mut found: Vec<(f64, String)> = self
            .things_on(placement, class)
            .into_iter()
            .filter_map(|(_, k)| value(&k).map(|v| (v, k)))
            .collect();
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        if most {
            found.pop()
        } else {
            found.into_iter().next()
        }
        .map(|(_, k)| k)
    }

    fn class_name(&self, class: &str, plural: bool) -> String {
        let names = |n: &[String], p: &[String]| {
            if plural {
                p.first().or(n.first()).cloned()
            } else {
                n.first().cloned()
            }
        };
        if let Some(c) = self.home.category(class) {
            return names(&c.names, &c.plural).unwrap_or_else(|| class.to_string());
        }
        if let Some(k) = self.home.kind(class) {
            return names(&k.names, &k.plural).unwrap_or_else(|| class.to_string());
        }
        if plural {
            "things".into()
        } else {
            "thing".into()
        }
    }
}

/// A look's word as people say it.
fn words_of(look: &str) -> &str {
    match look {
        "raisingleft" => "raising their left arm",
        "raisingright" => "raising their right arm",
        "pointingleft" => "pointing to the left",
        "pointingright" => "pointing to the right",
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_knowledge_reads_and_answers() {
        let k = Knowledge::default();
        assert!(!k.answers.is_empty());
        let a = &k.answers[0];
        assert_eq!(
            k.answer(&a.question.to_uppercase()),
            Some(a.answer.as_str())
        );
        assert_eq!(k.answer("florp glorp"), None);
    }

    #[test]
    fn dates_are_the_calendars() {
        assert_eq!(civil(0), (1970, 1, 1));
        assert_eq!(civil(20_802), (2026, 12, 15));
        assert_eq!(ordinal(1), "1st");
        assert_eq!(ordinal(12), "12th");
        assert_eq!(ordinal(23), "23rd");
        let k = Knowledge::default();
        let day = UNIX_EPOCH + std::time::Duration::from_secs(20_802 * 86_400 + 3600 * 14 + 60 * 5);
        assert_eq!(k.topic("time", day), "It is 14:05.");
        assert_eq!(
            k.topic("today", day),
            "Today is Tuesday, December 15, 2026."
        );
        assert_eq!(k.topic("monthday", day), "Today is the 15th of the month.");
    }
}
