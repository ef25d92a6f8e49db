//! A referee for GPSR commands: whether the simulated robot did what a command asked,
//! decided from the truth, never from what the robot believed.
//!
//! An evaluation makes a world for a command (`steward_core::World::generate_for`
//! with the command's [`steward_core::world::Needs`]), runs the simulator on it
//! ([`super::Sim`], or [`super::spawn_embedded`] behind the executive), takes the
//! simulator's world at the end (its [`World`], whose [`super::world::Record`] says
//! what the robot did with people), and asks [`judge`] about the command's [`Task`]:
//!
//! ```
//! use steward_bridge::sim::judge::{judge, Task};
//! use steward_bridge::sim::{Sim, SimConfig};
//! use steward_core::home::Home;
//! use steward_core::world::{Needs, ThingNeed, World};
//!
//! let home = Home::paper();
//! let needs = Needs { things: vec![ThingNeed::new("pepsi", Some("endtable1"))], operator: false, ..Needs::default() };
//! let before = World::generate_for(&home, 7, &needs).unwrap();
//! let sim = Sim::new(&SimConfig { home: home.clone(), world: before.clone(), ..SimConfig::default() }).unwrap();
//! // ... the robot acts ...
//! let verdict = judge(&home, &before, &sim.world(), &Task::GoTo { site: "kitchen1".into() });
//! assert!(!verdict.done);
//! assert_eq!(verdict.why.as_deref(), Some("the robot never went to kitchen1"));
//! ```
//!
//! A count is right when it is the true count at the start; "the heaviest" is by the
//! arena's properties of kinds (any kind of the extreme value counts); a talk topic's
//! content is not checked beyond its being said to the right person; a delivery must
//! reach the right person; a described person is anyone who looked so at the site at
//! the start.

use super::world::World;
use steward_core::home::Home;
use steward_core::world::{Look, OPERATOR, PersonTruth, kinds_of};

/// A person a command names.
#[derive(Debug, Clone, PartialEq)]
pub enum Who {
    /// The person who gave the command ("me").
    Operator,
    /// A person by name (an arena person's id or name, or the name a guest gives).
    Named(String),
    /// The person at a site (a room or a location) who looks so ("the waving person in
    /// the kitchen"), or with no look, anyone there ("the person at the sink").
    Described { look: Option<Look>, at: String },
}

/// What a GPSR command asks, clause by clause (`/work/shared/gpsr/categories.md`).
#[derive(Debug, Clone, PartialEq)]
pub enum Task {
    /// Go to a room or a location.
    GoTo {
        site: String,
    },
    /// Find a thing of a class (a kind, a category, `object`), at a site if given.
    Find {
        class: String,
        at: Option<String>,
    },
    /// Take a thing of a class (from a placement or room if given).
    Take {
        class: String,
        from: Option<String>,
    },
    /// Put a thing of a class on a placement.
    Place {
        class: String,
        on: String,
    },
    /// Hand a thing of a class to someone.
    Deliver {
        class: String,
        to: Who,
    },
    /// Find a person: the robot goes up to them.
    FindPerson {
        who: Who,
    },
    Greet {
        who: Who,
    },
    /// Meet a person: they answer to their name or give it.
    Meet {
        who: Who,
    },
    /// Tell a talk topic (`time`, `teamname`, ...) to someone.
    Say {
        topic: String,
        to: Who,
    },
    /// Answer someone's question right.
    Answer {
        who: Who,
    },
    /// Tell a person's `name`, `pose` or `gesture` to someone.
    TellInfo {
        info: String,
        about: Who,
        to: Who,
    },
    /// Tell how many things of a class are on a placement.
    TellCount {
        class: String,
        on: String,
        to: Who,
    },
    /// Tell how many people with a look are at a site.
    TellPeopleCount {
        look: Look,
        at: String,
        to: Who,
    },
    /// Tell the heaviest (lightest, biggest, largest, smallest, thinnest) thing of a
    /// class on a placement.
    TellExtreme {
        superlative: String,
        class: String,
        on: String,
        to: Who,
    },
    /// Follow someone to a site, or (`None`) until they stop.
    Follow {
        who: Who,
        to: Option<String>,
    },
    Guide {
        who: Who,
        to: String,
    },
    /// Every task, each done.
    All(Vec<Task>),
}

/// A verdict: whether the task is done, and if not, why.
#[derive(Debug, Clone, PartialEq)]
pub struct Judged {
    pub done: bool,
    pub why: Option<String>,
}

impl Judged {
    fn yes() -> Judged {
        Judged {
            done: true,
            why: None,
        }
    }

    fn no(why: impl Into<String>) -> Judged {
        Judged {
            done: false,
            why: Some(why.into()),
        }
    }

    fn when(done: bool, why: impl FnOnce() -> String) -> Judged {
        if done {
            Judged::yes()
        } else {
            Judged::no(why())
        }
    }
}

/// Whether the simulated robot did `task`: `before` is the world it started in,
/// `record` the simulator's world at the end.
pub fn judge(home: &Home, before: &steward_core::World, record: &World, task: &Task) -> Judged {
    let j = Judge {
        home,
        before,
        end: record,
    };
    j.task(task)
}

mod people;
mod things;

struct Judge<'a> {
    home: &'a Home,
    before: &'a steward_core::World,
    end: &'a World,
}

impl Judge<'_> {
    fn task(&self, task: &Task) -> Judged {
        match task {
            Task::All(tasks) => tasks
                .iter()
                .map(|t| self.task(t))
                .find(|j| !j.done)
                .unwrap_or_else(Judged::yes),
            Task::GoTo { site } => Judged::when(self.visited(site), || {
                format!("the robot never went to {site}")
            }),
            Task::Find { class, at } => self.find(class, at.as_deref()),
            Task::Take { class, from } => self.take(class, from.as_deref()),
            Task::Place { class, on } => self.place(class, on),
            Task::Deliver { class, to } => self.deliver(class, to),
            Task::FindPerson { who } => self.faced(who),
            Task::Greet { who } => self.told(who, "greet", |_| Ok(())),
            Task::Meet { who } => self.met(who),
            Task::Say { topic, to } => self.told(to, "say", |t| {
                if t.args.get(1) == Some(topic) {
                    Ok(())
                } else {
                    Err(format!(
                        "told {} instead of {topic}",
                        t.args.get(1).map_or("nothing", |s| s)
                    ))
                }
            }),
            Task::Answer { who } => self.answered(who),
            Task::TellInfo { info, about, to } => self.tell_info(info, about, to),
            Task::TellCount { class, on, to } => {
                let n = self.things_on(class, on).len();
                let truth = format!("{n} ({class} on {on})");
                self.reported(to, "tellcount", &[class, on], &[n.to_string()], &truth)
            }
            Task::TellPeopleCount { look, at, to } => {
                let n = self
                    .before
                    .people
                    .iter()
                    .filter(|p| self.at(p, at) && look.of(p))
                    .count();
                let truth = format!("{n} ({look} at {at})");
                self.reported(
                    to,
                    "tellpeoplecount",
                    &[&look.to_string(), at],
                    &[n.to_string()],
                    &truth,
                )
            }
            Task::TellExtreme {
                superlative,
                class,
                on,
                to,
            } => match self.extreme(superlative, class, on) {
                Some(kinds) => {
                    let about = [superlative.as_str(), class, on];
                    self.reported(to, "tellextreme", &about, &kinds, &kinds.join(" or "))
                }
                None => Judged::no(format!("nothing on {on} has a {superlative} {class}")),
            },
            Task::Follow { who, to } => self.walked(who, false, to.as_deref()),
            Task::Guide { who, to } => self.walked(who, true, Some(to)),
        }
    }

    /// Whether a pose is at a site (a room, or near a location).
    fn at_pose(&self, pose: &steward_core::home::Pose2, site: &str) -> bool {
        super::crowd::at_site(self.home, pose, site)
    }

    fn at(&self, p: &PersonTruth, site: &str) -> bool {
        self.at_pose(&p.pose, site)
    }

    /// The people of the start a `Who` may be (their ids).
    fn who(&self, who: &Who) -> Vec<String> {
        let people = &self.before.people;
        match who {
            Who::Operator => vec![OPERATOR.to_string()],
            Who::Named(n) => people
                .iter()
                .filter(|p| {
                    p.id.eq_ignore_ascii_case(n)
                        || p.name.as_deref().is_some_and(|m| m.eq_ignore_ascii_case(n))
                        || self
                            .home
                            .person(&p.id)
                            .is_some_and(|k| k.names.iter().any(|m| m.eq_ignore_ascii_case(n)))
                })
                .map(|p| p.id.clone())
                .collect(),
            Who::Described { look, at } => people
                .iter()
                .filter(|p| p.id != OPERATOR && self.at(p, at))
                .filter(|p| look.as_ref().is_none_or(|l| l.of(p)))
                .map(|p| p.id.clone())
                .collect(),
        }
    }

    fn shown(who: &Who) -> String {
        match who {
            Who::Operator => "the operator".into(),
            Who::Named(n) => n.clone(),
            Who::Described { look: Some(l), at } => format!("the {l} person at {at}"),
            Who::Described { look: None, at } => format!("the person at {at}"),
        }
    }

    fn visited(&self, site: &str) -> bool {
        self.end
            .record
            .visits
            .iter()
            .any(|v| v == site || self.home.location(v).is_some_and(|l| l.room == site))
            || self.end.robot.place == site
    }

    fn in_class(&self, kind: &str, class: &str) -> bool {
        kinds_of(self.home, class).contains(&kind)
    }
}
