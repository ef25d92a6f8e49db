//! What each GPSR category asks, as the checker expects it: the order of its clauses
//! (`categories.md`), and the goal of the chain, clause by clause, as the table of
//! `docs/parser.md` gives it. The parser's goal must be this one, up to the names of
//! its variables and the order of its conditions.

use super::clause::{Clause, Who};
use crate::domain;
use crate::goal::{Arg, Condition, Goal, SortAtom};

/// The clauses that may follow once the robot holds a thing.
const OBJ_FOLLOW: &[&str] = &[
    "placeObjOnPlcmt",
    "deliverObjToMe",
    "deliverObjToPrsInRoom",
    "deliverObjToNameAtBeac",
];

/// The clauses that may follow once the robot is with a person.
const PRS_FOLLOW: &[&str] = &[
    "talkInfo",
    "answerQuestion",
    "followPrs",
    "followPrsToRoom",
    "guidePrsToBeacon",
];

/// The shapes of a category's chains: each clause one of a set of kinds.
fn shapes(category: &str) -> Option<Vec<Vec<&'static [&'static str]>>> {
    let one = |k: &'static [&'static str]| Some(vec![vec![k]]);
    Some(match category {
        "goToLoc" => vec![
            vec![&["goTo"], &["findObj"], &["takeObj"], OBJ_FOLLOW],
            vec![&["goTo"], &["findPrs"], PRS_FOLLOW],
            vec![&["goTo"], &["meetName"], PRS_FOLLOW],
        ],
        "takeObjFromPlcmt" => vec![vec![&["takeObjFromPlcmt"], OBJ_FOLLOW]],
        "findObjInRoom" => vec![vec![&["findObj"], &["takeObj"], OBJ_FOLLOW]],
        "findPrsInRoom" => vec![vec![&["findPrs"], PRS_FOLLOW]],
        "meetPrsAtBeac" => vec![vec![&["meetName"], PRS_FOLLOW]],
        "greetClothDscInRm" => vec![vec![&["greetClothDscInRm"], PRS_FOLLOW]],
        "greetNameInRm" => vec![vec![&["greetNameInRm"], PRS_FOLLOW]],
        "meetNameAtLocThenFindInRm" => vec![vec![&["meetName"], &["findThem"]]],
        "bringMeObjFromPlcmt" => return one(&["bringMeObjFromPlcmt"]),
        "countObjOnPlcmt" => return one(&["countObjOnPlcmt"]),
        "countPrsInRoom" => return one(&["countPrsInRoom"]),
        "countClothPrsInRoom" => return one(&["countClothPrsInRoom"]),
        "tellObjPropOnPlcmt" => return one(&["tellObjPropOnPlcmt"]),
        "tellCatPropOnPlcmt" => return one(&["tellCatPropOnPlcmt"]),
        "tellPrsInfoInLoc" => return one(&["tellPrsInfoInLoc"]),
        "talkInfoToGestPrsInRoom" => return one(&["talkInfoToGestPrsInRoom"]),
        "answerToGestPrsInRoom" => return one(&["answerToGestPrsInRoom"]),
        "followNameFromBeacToRoom" => return one(&["followNameFromBeacToRoom"]),
        "guideNameFromBeacToBeac" => return one(&["guideNameFromBeacToBeac"]),
        "guidePrsFromBeacToBeac" => return one(&["guidePrsFromBeacToBeac"]),
        "guideClothPrsFromBeacToBeac" => return one(&["guideClothPrsFromBeacToBeac"]),
        "tellPrsInfoAtLocToPrsAtLoc" => return one(&["tellPrsInfoAtLocToPrsAtLoc"]),
        "followPrsAtLoc" => return one(&["followPrsAtLoc"]),
        _ => return None,
    })
}

/// Whether the clauses are in an order the category makes.
pub(crate) fn shape(category: &str, clauses: &[Clause]) -> Result<(), String> {
    let Some(shapes) = shapes(category) else {
        return Err(format!("'{category}' is no category of the generator's"));
    };
    let kinds: Vec<&str> = clauses.iter().map(Clause::kind).collect();
    let fits = |s: &Vec<&[&str]>| {
        s.len() == kinds.len() && s.iter().zip(&kinds).all(|(set, k)| set.contains(k))
    };
    if shapes.iter().any(fits) {
        Ok(())
    } else {
        Err(format!(
            "the clauses {} are not a chain of {category}",
            kinds.join(" > ")
        ))
    }
}

/// The expected goal, built clause by clause.
struct Expect<'a> {
    speaker: &'a str,
    /// The room of each place to go that holds nothing.
    waypoint_rooms: &'a std::collections::BTreeMap<String, String>,
    parts: Vec<Vec<Condition>>,
    sorts: Vec<SortAtom>,
    people: usize,
    thing: Option<Arg>,
    person: Option<Arg>,
    /// Where the last clause went, for a search right after it.
    here: Option<String>,
}

fn sym(s: &str) -> Arg {
    Arg::Sym(s.to_string())
}

/// The goal a chain of clauses means.
pub(crate) fn goal(
    clauses: &[Clause],
    speaker: &str,
    waypoint_rooms: &std::collections::BTreeMap<String, String>,
) -> Result<Goal, String> {
    let mut e = Expect {
        speaker,
        waypoint_rooms,
        parts: Vec::new(),
        sorts: Vec::new(),
        people: 0,
        thing: None,
        person: None,
        here: None,
    };
    for c in clauses {
        let here = e.here.take();
        let part = e.clause(c, here)?;
        e.parts.push(part);
    }
    Ok(Goal::chain(1, e.parts, e.sorts))
}

impl Expect<'_> {
    fn sort(&mut self, sort: &str, var: &Arg) {
        if let Arg::Var(v) = var {
            self.sorts.push(SortAtom {
                sort: sort.to_string(),
                var: v.clone(),
                negated: false,
            });
        }
    }

    fn new_thing(&mut self, class: &str) -> Arg {
        let o = Arg::Var("O".into());
        self.sort(class, &o);
        self.thing = Some(o.clone());
        o
    }

    fn new_person(&mut self) -> Arg {
        self.people += 1;
        let p = Arg::Var(format!("P{}", self.people));
        self.sort(domain::SORT_PERSON, &p);
        p
    }

    fn thing(&self) -> Result<Arg, String> {
        self.thing
            .clone()
            .ok_or_else(|| "'it' with no thing before".to_string())
    }

    fn them(&self) -> Result<Arg, String> {
        self.person
            .clone()
            .ok_or_else(|| "'them' with no person before".to_string())
    }

    /// A person said to be at `place`: the person, and who they are there.
    fn who(&mut self, who: &Who, place: Option<&str>) -> (Arg, Vec<Condition>) {
        let (p, mut out) = match who {
            Who::Named(n) => (sym(n), Vec::new()),
            Who::Looks(_) => (self.new_person(), Vec::new()),
        };
        if let Some(l) = place {
            out.push(Condition::PersonAt {
                person: p.clone(),
                place: sym(l),
            });
        }
        match who {
            Who::Named(_) if place.is_some() => {
                out.push(Condition::Identified { person: p.clone() })
            }
            Who::Named(_) => {}
            Who::Looks(look) => out.push(Condition::Looks {
                person: p.clone(),
                look: look.clone(),
            }),
        }
        self.person = Some(p.clone());
        (p, out)
    }

    /// A person found: the robot is with them.
    fn found(&mut self, who: &Who, place: Option<&str>) -> Vec<Condition> {
        let (p, conditions) = self.who(who, place);
        let mut out = vec![Condition::RobotAt { place: p }];
        out.extend(conditions);
        out
    }

    /// The conditions a clause makes, `here` where the robot went last: the clauses that
    /// go and find here, the others in the functions they fall through to.
    fn clause(&mut self, c: &Clause, here: Option<String>) -> Result<Vec<Condition>, String> {
        Ok(match c {
            Clause::Go { to } => {
                self.here = Some(to.clone());
                vec![Condition::RobotAt { place: sym(to) }]
            }
            Clause::FindObj { class, room } => {
                let o = self.new_thing(class);
                let mut out = vec![Condition::Found { thing: o.clone() }];
                // After going to a place that holds nothing, the search is its room's.
                let here = here.map(|h| self.waypoint_rooms.get(&h).cloned().unwrap_or(h));
                if let Some(l) = room.as_ref().or(here.as_ref()) {
                    out.push(Condition::BelievedAt {
                        thing: o,
                        place: sym(l),
                    });
                }
                out
            }
            Clause::FindPrs { look, place } => {
                let place = place.clone().or(here);
                self.found(&Who::Looks(look.clone()), place.as_deref())
            }
            Clause::Meet { name, place } => {
                let place = place.clone().or(here);
                let mut out = self.found(&Who::Named(name.clone()), place.as_deref());
                if place.is_none() {
                    out.push(Condition::Identified { person: sym(name) });
                }
                out
            }
            Clause::FindThem { room } => {
                let p = self.them()?;
                vec![
                    Condition::RobotAt { place: p.clone() },
                    Condition::PersonAt {
                        person: p,
                        place: sym(room),
                    },
                ]
            }
            _ => return self.object_clause(c),
        })
    }

    /// The clauses that take, place and deliver things.
    fn object_clause(&mut self, c: &Clause) -> Result<Vec<Condition>, String> {
        let me = sym(self.speaker);
        Ok(match c {
            Clause::TakeIt => vec![Condition::Holding {
                thing: self.thing()?,
            }],
            Clause::TakeFrom { class, from } => {
                let o = self.new_thing(class);
                vec![
                    Condition::Holding { thing: o.clone() },
                    Condition::FetchedFrom {
                        thing: o,
                        place: sym(from),
                    },
                ]
            }
            Clause::Place { on } => {
                let o = self.thing()?;
                vec![
                    Condition::ObjectAt {
                        thing: o.clone(),
                        furniture: sym(on),
                    },
                    Condition::BelievedAt {
                        thing: o,
                        place: sym(on),
                    },
                ]
            }
            Clause::DeliverMe => vec![Condition::Obtained {
                thing: self.thing()?,
                person: me,
            }],
            Clause::DeliverTo { who, room } => {
                let o = self.thing()?;
                let (p, conditions) = self.who(who, Some(room));
                let mut out = vec![Condition::Obtained {
                    thing: o,
                    person: p,
                }];
                out.extend(conditions);
                out
            }
            Clause::BringMe { class, from } => {
                let o = self.new_thing(class);
                vec![
                    Condition::Obtained {
                        thing: o.clone(),
                        person: me,
                    },
                    Condition::FetchedFrom {
                        thing: o,
                        place: sym(from),
                    },
                ]
            }
            _ => return self.talk_clause(c),
        })
    }

    /// The clauses that count and tell what was seen or heard.
    fn talk_clause(&mut self, c: &Clause) -> Result<Vec<Condition>, String> {
        let me = sym(self.speaker);
        Ok(match c {
            Clause::CountObj { class, on } => vec![Condition::ToldCount {
                to: me,
                class: class.clone(),
                place: sym(on),
            }],
            Clause::CountPrs { look, room } => vec![Condition::ToldPeopleCount {
                to: me,
                look: Some(look.clone()),
                place: sym(room),
            }],
            Clause::Extreme {
                superlative,
                class,
                on,
            } => vec![Condition::ToldExtreme {
                to: me,
                superlative: superlative.clone(),
                class: class.clone(),
                place: sym(on),
            }],
            Clause::InfoToMe { info, at } => {
                let p = self.new_person();
                vec![
                    Condition::ToldInfo {
                        to: me,
                        what: info.clone(),
                        about: p.clone(),
                    },
                    Condition::PersonAt {
                        person: p,
                        place: sym(at),
                    },
                ]
            }
            Clause::InfoRelay { info, from, to } => {
                let about = self.new_person();
                let told = self.new_person();
                vec![
                    Condition::ToldInfo {
                        to: told.clone(),
                        what: info.clone(),
                        about: about.clone(),
                    },
                    Condition::PersonAt {
                        person: about,
                        place: sym(from),
                    },
                    Condition::PersonAt {
                        person: told,
                        place: sym(to),
                    },
                ]
            }
            _ => return self.conversation_clause(c),
        })
    }

    /// The clauses that talk with a person and answer their questions.
    fn conversation_clause(&mut self, c: &Clause) -> Result<Vec<Condition>, String> {
        Ok(match c {
            Clause::TalkTo { topic, look, room } => {
                let (p, conditions) = self.who(&Who::Looks(look.clone()), Some(room));
                let mut out = vec![Condition::Told {
                    person: p,
                    topic: topic.clone(),
                }];
                out.extend(conditions);
                out
            }
            Clause::Talk { topic } => vec![Condition::Told {
                person: self.them()?,
                topic: topic.clone(),
            }],
            Clause::AnswerOf { look, room } => {
                let (p, conditions) = self.who(&Who::Looks(look.clone()), Some(room));
                let mut out = vec![Condition::Answered { person: p }];
                out.extend(conditions);
                out
            }
            Clause::Answer => vec![Condition::Answered {
                person: self.them()?,
            }],
            _ => return self.person_clause(c),
        })
    }

    /// The clauses about people: greeting, following, guiding.
    fn person_clause(&mut self, c: &Clause) -> Result<Vec<Condition>, String> {
        Ok(match c {
            Clause::Greet { who, room } => {
                let (p, conditions) = self.who(who, Some(room));
                let mut out = vec![Condition::Greeted { person: p }];
                out.extend(conditions);
                out
            }
            Clause::FollowThem { to } => vec![Condition::Followed {
                person: self.them()?,
                to: sym(to.as_deref().unwrap_or(domain::NONE)),
            }],
            Clause::GuideThem { to } => vec![Condition::Guided {
                person: self.them()?,
                to: sym(to),
            }],
            Clause::FollowName { name, from, to } => {
                let pickup = self.found(&Who::Named(name.clone()), Some(from));
                self.parts.push(pickup);
                vec![Condition::Followed {
                    person: sym(name),
                    to: sym(to),
                }]
            }
            Clause::FollowPrs { look, at } => {
                let pickup = self.found(&Who::Looks(look.clone()), Some(at));
                self.parts.push(pickup);
                vec![Condition::Followed {
                    person: self.them()?,
                    to: sym(domain::NONE),
                }]
            }
            Clause::Guide { who, from, to } => {
                let pickup = self.found(who, Some(from));
                self.parts.push(pickup);
                vec![Condition::Guided {
                    person: self.them()?,
                    to: sym(to),
                }]
            }
            _ => return Err(format!("no goal for the clause {}", c.kind())),
        })
    }
}
