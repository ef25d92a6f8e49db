//! The clauses about people: find, meet, greet, follow, guide; and who a noun phrase
//! names. A person said to be somewhere is a person to find there: the goal says where
//! the robot believes they are (`believepersonat`), and who they are: how they look
//! (`believelooks`), or, for a name, that the robot asked it (`identified`), since a
//! name cannot be seen. These hold where the person is first acted on; a clause that
//! moves the person (follow, guide) first finds them, in a part of its own.

use super::super::refer::{Head, Np, Pronoun, Sort};
use super::things::is_person;
use super::{Builder, Problem};
use crate::domain;
use crate::goal::{Arg, Condition};
use crate::lf;
use crate::utterance::{Place, PlaceSort, Unsupported};
use steward_grammar::Term;

/// A person, and the conditions that say who they are where they are met.
pub(super) struct Who {
    pub arg: Arg,
    pub conditions: Vec<Condition>,
}

/// Whether a clause moves the person it is about.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Moves {
    Follow,
    Guide,
}

impl Builder<'_, '_> {
    /// Whether a noun phrase, where a person or a place is wanted, names a person:
    /// "them" does when a person was mentioned (GPSR says "them" of people).
    pub(super) fn names_person(&self, h: &Head) -> bool {
        is_person(h) || (*h == Head::Pronoun(Pronoun::Them) && self.last_person.is_some())
    }

    /// The person a noun phrase refers to, with where they are (said, or `here`, where
    /// the robot went to look for them) and who they are.
    pub(super) fn who(&mut self, n: &Np, verb: &str, here: Option<&Place>) -> Result<Who, Problem> {
        let mut places: Vec<Place> = n.restrictions.iter().map(|r| r.place.clone()).collect();
        if places.is_empty() {
            places.extend(here.cloned());
        }
        let at = |person: &Arg| {
            places
                .iter()
                .map(|p| Condition::PersonAt {
                    person: person.clone(),
                    place: Arg::Sym(p.symbol.clone()),
                })
                .collect::<Vec<_>>()
        };
        let mut conditions = Vec::new();
        let arg = match &n.head {
            Head::Speaker => {
                for rs in &n.restrictions {
                    self.r.notes.push(format!(
                        "the goal leaves out where you are ({} {}): the robot finds you itself",
                        rs.preposition, rs.place.symbol
                    ));
                }
                Arg::Sym(self.r.speaker()?)
            }
            Head::Person(p) => {
                let arg = Arg::Sym(p.clone());
                conditions.extend(at(&arg));
                if !places.is_empty() {
                    // To find a person known by name, the robot asks: a name cannot be seen.
                    conditions.push(Condition::Identified {
                        person: arg.clone(),
                    });
                }
                arg
            }
            Head::Pronoun(pronoun @ (Pronoun::Person | Pronoun::Them)) => match &self.last_person {
                Some(a) => {
                    let arg = a.clone();
                    conditions.extend(at(&arg));
                    arg
                }
                None => {
                    return Err(Unsupported::NoReferent {
                        word: pronoun.word().to_string(),
                    }
                    .into());
                }
            },
            Head::Any(Sort::Person) => {
                let arg = self.person_var(n, here);
                conditions.extend(at(&arg));
                conditions.extend(n.looks.iter().map(|l| Condition::Looks {
                    person: arg.clone(),
                    look: l.clone(),
                }));
                arg
            }
            Head::Many(_) => return Err(Problem::argument(verb, "I serve one person at a time")),
            _ => {
                let what = super::super::refer::describe(n, self.r.vocab);
                return Err(Problem::argument(verb, &format!("{what} is not a person")));
            }
        };
        self.last_person = Some(arg.clone());
        Ok(Who { arg, conditions })
    }

    /// The variable of a person described: "someone" is anyone, each time; the same
    /// description said twice is the same person.
    fn person_var(&mut self, n: &Np, here: Option<&Place>) -> Arg {
        if n.looks.is_empty() && n.restrictions.is_empty() && here.is_none() {
            return self.fresh_of(Sort::Person);
        }
        let key = format!("{} at {:?}", n.term.alpha_key(), here.map(|p| &p.symbol));
        if let Some((_, v)) = self.people.iter().find(|(k, _)| *k == key) {
            return Arg::Var(v.clone());
        }
        let arg = self.fresh_of(Sort::Person);
        if let Arg::Var(v) = &arg {
            self.people.push((key, v.clone()));
        }
        arg
    }

    /// The person a noun phrase names, where one must be.
    fn person_np(&self, t: &Term, verb: &str) -> Result<Np, Problem> {
        let n = self.np(t)?;
        if self.names_person(&n.head) || matches!(n.head, Head::Pronoun(_)) {
            return Ok(n);
        }
        let what = super::super::refer::describe(&n, self.r.vocab);
        Err(Problem::argument(verb, &format!("{what} is not a person")))
    }

    /// Finding a person is being with them.
    pub(super) fn find_person(
        &mut self,
        x: &Np,
        here: Option<&Place>,
    ) -> Result<Vec<Condition>, Problem> {
        let who = self.who(x, lf::FIND, here)?;
        let mut out = vec![Condition::RobotAt {
            place: who.arg.clone(),
        }];
        out.extend(who.conditions);
        Ok(out)
    }

    /// Meeting a person is finding them and knowing who they are, even with no place
    /// said.
    pub(super) fn meet(
        &mut self,
        p: &Term,
        here: Option<&Place>,
    ) -> Result<Vec<Condition>, Problem> {
        let n = self.person_np(p, lf::MEET)?;
        let mut out = self.find_person(&n, here)?;
        if let Some(Condition::RobotAt { place }) = out.first() {
            out.push(Condition::Identified {
                person: place.clone(),
            });
        }
        Ok(out)
    }

    /// Greeting and introducing oneself to a person: `greeted`.
    pub(super) fn greet(&mut self, p: &Term) -> Result<Vec<Condition>, Problem> {
        let n = self.person_np(p, lf::GREET)?;
        let who = self.who(&n, lf::GREET, None)?;
        let mut out = vec![Condition::Greeted {
            person: who.arg.clone(),
        }];
        out.extend(who.conditions);
        Ok(out)
    }

    pub(super) fn follow(
        &mut self,
        p: &Term,
        to: Option<&Term>,
    ) -> Result<Vec<Condition>, Problem> {
        let n = self.person_np(p, lf::FOLLOW)?;
        self.moving(&n, to, Moves::Follow)
    }

    pub(super) fn guide(&mut self, p: &Term, to: Option<&Term>) -> Result<Vec<Condition>, Problem> {
        let n = self.person_np(p, lf::GUIDE)?;
        self.guide_np(&n, to)
    }

    pub(super) fn guide_np(
        &mut self,
        n: &Np,
        to: Option<&Term>,
    ) -> Result<Vec<Condition>, Problem> {
        self.moving(n, to, Moves::Guide)
    }

    /// Following or guiding a person: found first where they are said to be (the
    /// belief that they are there does not outlast the walk), then taken along.
    fn moving(
        &mut self,
        n: &Np,
        to: Option<&Term>,
        moves: Moves,
    ) -> Result<Vec<Condition>, Problem> {
        let verb = match moves {
            Moves::Follow => lf::FOLLOW,
            Moves::Guide => lf::GUIDE,
        };
        let who = self.who(n, verb, None)?;
        if !who.conditions.is_empty() {
            let mut pickup = vec![Condition::RobotAt {
                place: who.arg.clone(),
            }];
            pickup.extend(who.conditions);
            super::dedup(&mut pickup);
            self.parts.push(pickup);
        }
        let to = match to {
            Some(t) => self.destination(t, verb)?,
            None if moves == Moves::Follow => Arg::Sym(domain::NONE.to_string()),
            None => {
                return Err(Problem::argument(
                    verb,
                    "tell me where to take them: a room or a place",
                ));
            }
        };
        let person = who.arg;
        Ok(vec![match moves {
            Moves::Follow => Condition::Followed { person, to },
            Moves::Guide => Condition::Guided { person, to },
        }])
    }

    /// Where a person is followed or taken: a room or a location.
    fn destination(&mut self, t: &Term, verb: &str) -> Result<Arg, Problem> {
        let n = self.np(t)?;
        match &n.head {
            Head::Place(p) if p.sort != PlaceSort::Person => self.place(&n, verb),
            Head::Any(Sort::Room | Sort::Furniture) => self.place(&n, verb),
            _ => {
                let what = super::super::refer::describe(&n, self.r.vocab);
                Err(Problem::argument(
                    verb,
                    &format!("I take people to a room or a place, not to {what}"),
                ))
            }
        }
    }
}
