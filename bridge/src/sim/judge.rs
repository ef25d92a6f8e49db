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

use super::world::{Told, Whereabouts, World};
use steward_core::home::{Home, Property};
use steward_core::world::{Look, OPERATOR, PersonTruth, kinds_of, look_term};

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

    /// The things of a class on a placement at the start (ids and kinds).
    fn things_on(&self, class: &str, on: &str) -> Vec<(String, String)> {
        self.before
            .objects
            .iter()
            .filter(|o| o.on == on && self.in_class(&o.kind, class))
            .map(|o| (o.id.clone(), o.kind.clone()))
            .collect()
    }

    /// Whether a placement is a site or in it.
    fn on_site(&self, placement: &str, site: &str) -> bool {
        placement == site
            || self
                .home
                .location(placement)
                .is_some_and(|l| l.room == site)
    }

    fn find(&self, class: &str, at: Option<&str>) -> Judged {
        let seen = self.before.objects.iter().any(|o| {
            self.in_class(&o.kind, class)
                && at.is_none_or(|s| self.on_site(&o.on, s))
                && (self.visited(&o.on) || self.moved(&o.id))
        });
        Judged::when(seen, || match at {
            Some(s) => format!("the robot never went to where a {class} is at {s}"),
            None => format!("the robot never went to where a {class} is"),
        })
    }

    /// Whether a thing left the placement it started on.
    fn moved(&self, id: &str) -> bool {
        let start = self
            .before
            .objects
            .iter()
            .find(|o| o.id == id)
            .map(|o| o.on.as_str());
        match self.end.object(id).map(|o| &o.location) {
            Some(Whereabouts::On { furniture, .. }) => Some(furniture.as_str()) != start,
            Some(_) => true,
            None => false,
        }
    }

    fn take(&self, class: &str, from: Option<&str>) -> Judged {
        let taken = self.before.objects.iter().any(|o| {
            self.in_class(&o.kind, class)
                && from.is_none_or(|s| self.on_site(&o.on, s))
                && self.moved(&o.id)
        });
        Judged::when(taken, || format!("no {class} was taken"))
    }

    fn place(&self, class: &str, on: &str) -> Judged {
        let placed = self.end.objects.iter().any(|o| {
            self.in_class(&o.kind, class)
                && matches!(&o.location, Whereabouts::On { furniture, .. } if furniture == on)
                && self.moved(&o.id)
        });
        Judged::when(placed, || format!("no {class} was put on {on}"))
    }

    fn deliver(&self, class: &str, to: &Who) -> Judged {
        let whom = self.who(to);
        let right = self
            .end
            .deliveries
            .iter()
            .any(|d| whom.contains(&d.person) && self.in_class(&d.kind, class));
        if right {
            return Judged::yes();
        }
        match self
            .end
            .deliveries
            .iter()
            .find(|d| self.in_class(&d.kind, class))
        {
            Some(d) => Judged::no(format!(
                "the {} went to {}, not {}",
                d.kind,
                d.person,
                Self::shown(to)
            )),
            None => Judged::no(format!("no {class} was delivered to {}", Self::shown(to))),
        }
    }

    fn faced(&self, who: &Who) -> Judged {
        let whom = self.who(who);
        Judged::when(
            self.end.record.faced.iter().any(|f| whom.contains(f)),
            || format!("the robot never went up to {}", Self::shown(who)),
        )
    }

    fn met(&self, who: &Who) -> Judged {
        let whom = self.who(who);
        Judged::when(
            self.end.record.met.iter().any(|m| whom.contains(&m.person)),
            || format!("the robot never met {}", Self::shown(who)),
        )
    }

    /// Whether someone `who` may be was told by `action`, and the telling passes `check`.
    fn told(&self, who: &Who, action: &str, check: impl Fn(&Told) -> Result<(), String>) -> Judged {
        let whom = self.who(who);
        let to_them: Vec<&Told> = self
            .end
            .record
            .told
            .iter()
            .filter(|t| t.action == action && whom.contains(&t.person))
            .collect();
        if to_them.is_empty() {
            let elsewhere = self.end.record.told.iter().find(|t| t.action == action);
            return Judged::no(match elsewhere {
                Some(t) => format!(
                    "{action} was told to {}, not {}",
                    t.person,
                    Self::shown(who)
                ),
                None => format!("nobody was told anything by {action}"),
            });
        }
        let errors: Vec<String> = to_them.iter().filter_map(|t| check(t).err()).collect();
        if errors.len() < to_them.len() {
            return Judged::yes();
        }
        // The telling about the thing asked says more than one about something else.
        let why = errors
            .iter()
            .find(|e| !e.starts_with("told of"))
            .or(errors.first())
            .cloned()
            .unwrap_or_default();
        Judged::no(why)
    }

    /// A telling about `about` (its arguments after the person told, as the laws'
    /// words) whose reported value is one of `right`.
    fn reported(
        &self,
        to: &Who,
        action: &str,
        about: &[&str],
        right: &[String],
        truth: &str,
    ) -> Judged {
        self.told(to, action, |t| {
            let asked: Vec<String> = about.iter().map(|a| look_term(a)).collect();
            let said_of: Vec<String> = t
                .args
                .iter()
                .skip(1)
                .take(about.len())
                .map(|a| look_term(a))
                .collect();
            if asked != said_of {
                return Err(format!(
                    "told of {} instead of {}",
                    said_of.join(" "),
                    asked.join(" ")
                ));
            }
            let said = t.report.as_deref().map(look_term);
            if said
                .as_ref()
                .is_some_and(|s| right.iter().any(|r| look_term(r) == *s))
            {
                Ok(())
            } else {
                Err(format!(
                    "reported {} but the truth is {truth}",
                    t.report.as_deref().unwrap_or("nothing")
                ))
            }
        })
    }

    fn tell_info(&self, info: &str, about: &Who, to: &Who) -> Judged {
        let values: Vec<String> = self
            .who(about)
            .iter()
            .filter_map(|id| self.before.people.iter().find(|p| p.id == *id))
            .flat_map(|p| self.info(info, p))
            .collect();
        if values.is_empty() {
            return Judged::no(format!("{} has no {info} to tell", Self::shown(about)));
        }
        self.reported(to, "tellinfo", &[info], &values, &values.join(" or "))
    }

    /// The true values of a person's name, pose or gesture.
    fn info(&self, info: &str, p: &PersonTruth) -> Vec<String> {
        match info {
            "name" => {
                let mut names: Vec<String> = p.name.iter().cloned().collect();
                if let Some(k) = self.home.person(&p.id) {
                    names.extend(k.names.iter().cloned());
                    names.push(k.id.clone());
                }
                names
            }
            "pose" => p.posture.iter().cloned().collect(),
            _ => p.gesture.iter().cloned().collect(),
        }
    }

    /// The kinds of the things of a class on a placement with the superlative's value.
    fn extreme(&self, superlative: &str, class: &str, on: &str) -> Option<Vec<String>> {
        let (property, most) = match superlative {
            "heaviest" => ("weight", true),
            "lightest" => ("weight", false),
            "biggest" | "largest" => ("size", true),
            "smallest" => ("size", false),
            "thinnest" => ("width", false),
            _ => return None,
        };
        let value = |kind: &str| match self.home.kind(kind)?.properties.get(property)? {
            Property::Number(n) => Some(*n),
            Property::Word(_) => None,
        };
        let found: Vec<(f64, String)> = self
            .things_on(class, on)
            .into_iter()
            .filter_map(|(_, k)| value(&k).map(|v| (v, k)))
            .collect();
        let best = found
            .iter()
            .map(|(v, _)| *v)
            .reduce(|a, b| if (b > a) == most { b } else { a })?;
        let mut kinds: Vec<String> = found
            .into_iter()
            .filter(|(v, _)| *v == best)
            .map(|(_, k)| k)
            .collect();
        kinds.dedup();
        Some(kinds)
    }

    fn answered(&self, who: &Who) -> Judged {
        let whom = self.who(who);
        let asked: Vec<_> = self
            .end
            .record
            .questions
            .iter()
            .filter(|q| whom.contains(&q.person))
            .collect();
        if asked.iter().any(|q| q.right) {
            return Judged::yes();
        }
        Judged::no(match asked.first() {
            Some(q) => format!(
                "{} asked \"{}\" and was answered {}",
                Self::shown(who),
                q.question,
                q.answer
                    .as_deref()
                    .map_or("nothing".into(), |a| format!("\"{a}\""))
            ),
            None => format!("{} asked no question", Self::shown(who)),
        })
    }

    fn walked(&self, who: &Who, guide: bool, to: Option<&str>) -> Judged {
        let whom = self.who(who);
        let verb = if guide { "guided" } else { "followed" };
        let walks: Vec<_> = self
            .end
            .record
            .walks
            .iter()
            .filter(|w| w.guide == guide && whom.contains(&w.person))
            .collect();
        if walks.is_empty() {
            return Judged::no(format!("{} was not {verb}", Self::shown(who)));
        }
        let arrived = walks.iter().any(|w| match to {
            None => w.to.is_none(),
            Some(site) => self
                .end
                .person(&w.person)
                .is_some_and(|p| self.at_pose(&p.pose, site)),
        });
        Judged::when(arrived, || match to {
            Some(site) => format!("{} did not end at {site}", Self::shown(who)),
            None => format!("{} was not {verb} until they stopped", Self::shown(who)),
        })
    }
}
