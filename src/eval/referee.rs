//! What a RoboCup referee makes of a GPSR command: the arena set up so that it can be
//! done (the things it names on their placements, the people it describes where it
//! says, among others who do not match), and what it asks, for the simulator's judge.
//!
//! The referee reads the command with the GPSR checker's clauses (the generator's words
//! and the arena's names, never the parser's lexicon), so a command the parser misreads
//! is judged by what it says, not by what the robot understood.

use steward_bridge::sim::judge::{Task, Who as Judged};
use steward_core::world::{Look as WorldLook, Needs, PersonNeed, ThingNeed};
use steward_parser::goal::Look;
use steward_parser::gpsr::{Clause, Who};

/// A command as the referee reads it: the world it needs and the task it is.
#[derive(Debug, Clone)]
pub struct Refereed {
    pub needs: Needs,
    pub task: Task,
}

fn look(l: &Look) -> WorldLook {
    match l {
        Look::Gesture(g) => WorldLook::Gesture(g.clone()),
        Look::Posture(p) => WorldLook::Posture(p.clone()),
        Look::Dress { colour, garment } => WorldLook::Dress {
            colour: colour.clone(),
            garment: garment.clone(),
        },
    }
}

/// The clauses' context: where the robot last went, the thing and person last named.
struct Chain<'a> {
    home: &'a steward_core::Home,
    needs: Needs,
    tasks: Vec<Task>,
    here: Option<String>,
    it: Option<String>,
    them: Option<Judged>,
}

impl Chain<'_> {
    fn thing(&mut self, class: &str, at: Option<&str>, count: usize) {
        self.needs
            .things
            .push(ThingNeed::new(class, at).times(count));
        self.it = Some(class.to_string());
    }

    fn person(&mut self, who: &Who, at: &str) -> Judged {
        let (need, judged) = match who {
            Who::Named(name) => (PersonNeed::named(name, at), Judged::Named(name.clone())),
            Who::Looks(l) => (
                PersonNeed::looking(look(l), at),
                Judged::Described {
                    look: Some(look(l)),
                    at: at.to_string(),
                },
            ),
        };
        self.needs.people.push(need);
        self.them = Some(judged.clone());
        judged
    }

    fn it(&self) -> Result<String, String> {
        self.it
            .clone()
            .ok_or_else(|| "'it' with no thing before".to_string())
    }

    fn them(&self) -> Result<Judged, String> {
        self.them
            .clone()
            .ok_or_else(|| "'them' with no person before".to_string())
    }

    /// A clause's task, and what it needs of the world: each group of kinds of clause
    /// has a helper of its own.
    fn clause(&mut self, c: &Clause) -> Result<(), String> {
        let here = self.here.take();
        let task = match c {
            Clause::Go { .. }
            | Clause::FindObj { .. }
            | Clause::FindPrs { .. }
            | Clause::Meet { .. }
            | Clause::FindThem { .. } => self.finding(c, here)?,
            Clause::TakeIt
            | Clause::TakeFrom { .. }
            | Clause::Place { .. }
            | Clause::DeliverMe
            | Clause::DeliverTo { .. }
            | Clause::BringMe { .. } => self.handling(c)?,
            Clause::CountObj { .. }
            | Clause::CountPrs { .. }
            | Clause::Extreme { .. }
            | Clause::InfoToMe { .. }
            | Clause::InfoRelay { .. } => self.telling(c)?,
            Clause::TalkTo { .. } | Clause::AnswerOf { .. } => return self.talk_to_described(c),
            Clause::Talk { .. } | Clause::Answer | Clause::Greet { .. } => self.talking(c)?,
            Clause::FollowThem { .. }
            | Clause::FollowName { .. }
            | Clause::FollowPrs { .. }
            | Clause::GuideThem { .. }
            | Clause::Guide { .. } => self.walking(c)?,
        };
        self.tasks.push(task);
        Ok(())
    }

    /// Going somewhere, and finding a thing or a person (where the robot went, `here`,
    /// when the clause says nowhere).
    fn finding(&mut self, c: &Clause, here: Option<String>) -> Result<Task, String> {
        let task = match c {
            Clause::Go { to } => {
                self.here = Some(to.clone());
                Task::GoTo { site: to.clone() }
            }
            Clause::FindObj { class, room } => {
                // After going to a place that holds nothing, the search is its room's.
                let here = here.map(|h| match self.home.location(&h) {
                    Some(l) if l.planes.is_empty() => l.room.clone(),
                    _ => h,
                });
                let at = room.clone().or(here);
                self.thing(class, at.as_deref(), 1);
                Task::Find {
                    class: class.clone(),
                    at,
                }
            }
            Clause::FindPrs { look: l, place } => {
                let at = place.clone().or(here).ok_or("a person found nowhere")?;
                let who = self.person(&Who::Looks(l.clone()), &at);
                Task::FindPerson { who }
            }
            Clause::Meet { name, place } => {
                let at = place.clone().or(here).ok_or("a person met nowhere")?;
                let who = self.person(&Who::Named(name.clone()), &at);
                Task::Meet { who }
            }
            Clause::FindThem { room } => {
                let who = self.them()?;
                // Met somewhere else, they walk to the room once the robot leaves them,
                // as a referee sends them there.
                let home = self.home;
                let in_room =
                    |s: &str| s == room || home.location(s).is_some_and(|l| l.room == *room);
                if let Some(need) = self.needs.people.last_mut()
                    && !in_room(&need.at)
                {
                    need.then = Some(room.clone());
                }
                Task::FindPerson { who }
            }
            _ => return Err(format!("{} is not going or finding", c.kind())),
        };
        Ok(task)
    }

    /// Taking a thing, and placing or bringing it.
    fn handling(&mut self, c: &Clause) -> Result<Task, String> {
        let task = match c {
            Clause::TakeIt => Task::Take {
                class: self.it()?,
                from: None,
            },
            Clause::TakeFrom { class, from } => {
                self.thing(class, Some(from), 1);
                Task::Take {
                    class: class.clone(),
                    from: Some(from.clone()),
                }
            }
            Clause::Place { on } => Task::Place {
                class: self.it()?,
                on: on.clone(),
            },
            Clause::DeliverMe => Task::Deliver {
                class: self.it()?,
                to: Judged::Operator,
            },
            Clause::DeliverTo { who, room } => {
                let class = self.it()?;
                let to = self.person(who, room);
                Task::Deliver { class, to }
            }
            Clause::BringMe { class, from } => {
                self.thing(class, Some(from), 1);
                Task::Deliver {
                    class: class.clone(),
                    to: Judged::Operator,
                }
            }
            _ => return Err(format!("{} is not handling a thing", c.kind())),
        };
        Ok(task)
    }

    /// Counting, and telling what is somewhere or of someone.
    fn telling(&mut self, c: &Clause) -> Result<Task, String> {
        let task = match c {
            Clause::CountObj { class, on } => {
                self.thing(class, Some(on), 2);
                Task::TellCount {
                    class: class.clone(),
                    on: on.clone(),
                    to: Judged::Operator,
                }
            }
            Clause::CountPrs { look: l, room } => {
                self.needs
                    .people
                    .push(PersonNeed::looking(look(l), room).times(2));
                Task::TellPeopleCount {
                    look: look(l),
                    at: room.clone(),
                    to: Judged::Operator,
                }
            }
            Clause::Extreme {
                superlative,
                class,
                on,
            } => {
                self.thing(class, Some(on), 3);
                Task::TellExtreme {
                    superlative: superlative.clone(),
                    class: class.clone(),
                    on: on.clone(),
                    to: Judged::Operator,
                }
            }
            Clause::InfoToMe { info, at } => {
                let about = self.anyone(at);
                Task::TellInfo {
                    info: info.clone(),
                    about,
                    to: Judged::Operator,
                }
            }
            Clause::InfoRelay { info, from, to } => {
                let about = self.anyone(from);
                let to = self.anyone(to);
                Task::TellInfo {
                    info: info.clone(),
                    about,
                    to,
                }
            }
            _ => return Err(format!("{} is not telling", c.kind())),
        };
        Ok(task)
    }

    /// Talking to, answering or greeting the person last named or named now.
    fn talking(&mut self, c: &Clause) -> Result<Task, String> {
        let task = match c {
            Clause::Talk { topic } => Task::Say {
                topic: topic.clone(),
                to: self.them()?,
            },
            Clause::Answer => Task::Answer { who: self.them()? },
            Clause::Greet { who, room } => {
                let who = self.person(who, room);
                Task::Greet { who }
            }
            _ => return Err(format!("{} is not talking to someone", c.kind())),
        };
        Ok(task)
    }

    /// Following or guiding a person.
    fn walking(&mut self, c: &Clause) -> Result<Task, String> {
        let task = match c {
            Clause::FollowThem { to } => Task::Follow {
                who: self.them()?,
                to: to.clone(),
            },
            Clause::FollowName { name, from, to } => {
                let who = self.person(&Who::Named(name.clone()), from);
                Task::Follow {
                    who,
                    to: Some(to.clone()),
                }
            }
            Clause::FollowPrs { look: l, at } => {
                let who = self.person(&Who::Looks(l.clone()), at);
                Task::Follow { who, to: None }
            }
            Clause::GuideThem { to } => Task::Guide {
                who: self.them()?,
                to: to.clone(),
            },
            Clause::Guide { who, from, to } => {
                let who = self.person(who, from);
                Task::Guide {
                    who,
                    to: to.clone(),
                }
            }
            _ => return Err(format!("{} is not walking with someone", c.kind())),
        };
        Ok(task)
    }

    /// Somebody at a site, whoever they are ("the person at the lamp").
    fn anyone(&mut self, at: &str) -> Judged {
        self.needs.people.push(PersonNeed::anyone(at));
        Judged::Described {
            look: None,
            at: at.to_string(),
        }
    }

    /// Talking to, or answering, the person of a look in a room.
    fn talk_to_described(&mut self, c: &Clause) -> Result<(), String> {
        let task = match c {
            Clause::TalkTo {
                topic,
                look: l,
                room,
            } => {
                let to = self.person(&Who::Looks(l.clone()), room);
                Task::Say {
                    topic: topic.clone(),
                    to,
                }
            }
            Clause::AnswerOf { look: l, room } => {
                let who = self.person(&Who::Looks(l.clone()), room);
                Task::Answer { who }
            }
            _ => return Err(format!("{} is not talking to someone", c.kind())),
        };
        self.tasks.push(task);
        Ok(())
    }
}

/// The world and the task of a command's clauses.
pub fn referee(home: &steward_core::Home, clauses: &[Clause]) -> Result<Refereed, String> {
    let mut chain = Chain {
        home,
        needs: Needs::default(),
        tasks: Vec::new(),
        here: None,
        it: None,
        them: None,
    };
    for c in clauses {
        chain.clause(c)?;
    }
    let task = match chain.tasks.len() {
        1 => chain.tasks.remove(0),
        _ => Task::All(chain.tasks),
    };
    Ok(Refereed {
        needs: chain.needs,
        task,
    })
}
