//! The clauses that tell: a topic (`told`), what can be seen or asked of a person
//! (`toldinfo`), how many things or people there are (`toldcount`,
//! `toldpeoplecount`), which thing is the most so (`toldextreme`), and answering a
//! person's question (`answered`). Said to someone named, to "me", or, with no one
//! named ("and tell the time"), to the person the command is about, else the speaker.

use super::super::refer::{self, Head, Np, PlaceExpr, Sort};
use super::people::Who;
use super::{Builder, Problem};
use crate::goal::{Arg, Condition, Look};
use crate::lf;
use crate::utterance::{PlaceSort, Unsupported};
use steward_grammar::Term;

/// What a count counts, read from `count(howmany(N), ...)`.
struct Counted {
    head: Head,
    looks: Vec<Look>,
    places: Vec<PlaceExpr>,
}

impl Builder<'_, '_> {
    pub(super) fn tell(&mut self, to: Option<&Term>, x: &Term) -> Result<Vec<Condition>, Problem> {
        if let Some((lf::COUNT, args)) = x.as_predicate() {
            let counted = self.counted(x, &args)?;
            let to = self.recipient(to)?;
            return self.told_count(to, counted);
        }
        let n = self.np(x)?;
        match &n.head {
            Head::Topic(topic) => {
                let to = self.recipient(to)?;
                let mut out = vec![Condition::Told {
                    person: to.arg,
                    topic: topic.clone(),
                }];
                out.extend(to.conditions);
                Ok(out)
            }
            Head::Info { what, about } => {
                // The person told about first: the sentence names them first.
                let about = self.who(about, lf::TELL, None)?;
                let to = self.recipient(to)?;
                let mut out = vec![Condition::ToldInfo {
                    to: to.arg,
                    what: what.clone(),
                    about: about.arg,
                }];
                out.extend(about.conditions);
                out.extend(to.conditions);
                Ok(out)
            }
            Head::Things(d) if d.superlative.is_some() => {
                let to = self.recipient(to)?;
                self.told_extreme(to, &n)
            }
            Head::Talk(topic) => Err(Unsupported::Topic {
                topic: topic.clone(),
            }
            .into()),
            _ => {
                let what = refer::describe(&n, self.r.vocab);
                Err(Problem::argument(
                    lf::TELL,
                    &format!("I do not know how to tell {what}"),
                ))
            }
        }
    }

    /// "Count the drinks on the end table": the count, told to the speaker.
    pub(super) fn count_things(&mut self, x: &Term) -> Result<Vec<Condition>, Problem> {
        let n = self.np(x)?;
        let counted = Counted {
            head: n.head,
            looks: n.looks,
            places: n
                .restrictions
                .iter()
                .map(|r| PlaceExpr {
                    preposition: r.preposition.clone(),
                    place: place_np(&r.place),
                    negated: false,
                })
                .collect(),
        };
        let to = self.recipient(None)?;
        self.told_count(to, counted)
    }

    /// Answering a question: the question of someone said, or a question asked by
    /// the person the command is about.
    pub(super) fn answer(&mut self, q: &Term) -> Result<Vec<Condition>, Problem> {
        let n = self.np(q)?;
        let who = match &n.head {
            Head::QuestionOf(person) => self.who(person, lf::ANSWER, None)?,
            Head::Talk(t) if t == "question" => self.recipient(None)?,
            _ => {
                let what = refer::describe(&n, self.r.vocab);
                return Err(Problem::argument(
                    lf::ANSWER,
                    &format!("I answer questions, and {what} is not one"),
                ));
            }
        };
        let mut out = vec![Condition::Answered { person: who.arg }];
        out.extend(who.conditions);
        Ok(out)
    }

    /// Whom a clause tells: the person named, or with none, the person the command is
    /// about, else the speaker.
    fn recipient(&mut self, to: Option<&Term>) -> Result<Who, Problem> {
        match to {
            Some(t) => {
                let n = self.np(t)?;
                if !self.names_person(&n.head) && !matches!(n.head, Head::Pronoun(_)) {
                    let what = refer::describe(&n, self.r.vocab);
                    return Err(Problem::argument(
                        lf::TELL,
                        &format!("{what} is not a person"),
                    ));
                }
                self.who(&n, lf::TELL, None)
            }
            None => {
                let arg = match &self.last_person {
                    Some(p) => p.clone(),
                    None => Arg::Sym(self.r.speaker()?),
                };
                Ok(Who {
                    arg,
                    conditions: Vec::new(),
                })
            }
        }
    }

    /// `count(howmany(N))`, `count(howmany(N), PP)`, `count(Q, desc(person, L))`, with
    /// places said on the counted noun phrase (`loc(howmany(N), in(R))`).
    fn counted(&self, t: &Term, args: &[&Term]) -> Result<Counted, Problem> {
        let mut places = Vec::new();
        let mut looks = Vec::new();
        let (mut q, rest) = match args {
            [q, rest @ ..] => (*q, rest),
            [] => return Err(Problem::Meaningless(t.to_string())),
        };
        for extra in rest {
            match extra.as_predicate() {
                Some((lf::DESC, _)) => {
                    let (_, l) = refer::noun(extra, lf::ALL, self.r.vocab)?;
                    looks.extend(l);
                }
                _ => places.push(refer::place_expr(extra, self.r.vocab)?),
            }
        }
        loop {
            match super::super::shape(&q.as_predicate()) {
                Some((lf::LOC, [inner, pp])) => {
                    places.push(refer::place_expr(pp, self.r.vocab)?);
                    q = inner;
                }
                Some((lf::HOWMANY, [noun])) => {
                    let (head, mut own) = refer::noun(noun, lf::ALL, self.r.vocab)?;
                    own.extend(looks);
                    return Ok(Counted {
                        head,
                        looks: own,
                        places,
                    });
                }
                _ => return Err(Problem::Meaningless(t.to_string())),
            }
        }
    }

    fn told_count(&mut self, to: Who, c: Counted) -> Result<Vec<Condition>, Problem> {
        let place = self.one_place(&c.places, lf::COUNT)?;
        let mut out = match c.head {
            Head::Any(Sort::Person) => {
                let look = match c.looks.as_slice() {
                    [] => None,
                    [l] => Some(l.clone()),
                    _ => {
                        return Err(Problem::argument(
                            lf::COUNT,
                            "I count people by one gesture, posture or garment at a time",
                        ));
                    }
                };
                vec![Condition::ToldPeopleCount {
                    to: to.arg,
                    look,
                    place,
                }]
            }
            Head::Things(d) if d.except.is_empty() && d.superlative.is_none() => {
                vec![Condition::ToldCount {
                    to: to.arg,
                    class: d.class,
                    place,
                }]
            }
            _ => {
                return Err(Problem::argument(
                    lf::COUNT,
                    "I count things of a kind or a category, or people",
                ));
            }
        };
        out.extend(to.conditions);
        Ok(out)
    }

    fn told_extreme(&mut self, to: Who, n: &Np) -> Result<Vec<Condition>, Problem> {
        let Head::Things(d) = &n.head else {
            return Err(Problem::Meaningless(n.term.to_string()));
        };
        let places: Vec<PlaceExpr> = n
            .restrictions
            .iter()
            .map(|r| PlaceExpr {
                preposition: r.preposition.clone(),
                place: place_np(&r.place),
                negated: false,
            })
            .collect();
        let place = self.one_place(&places, lf::TELL)?;
        let mut out = vec![Condition::ToldExtreme {
            to: to.arg,
            superlative: d.superlative.clone().unwrap_or_default(),
            class: d.class.clone(),
            place,
        }];
        out.extend(to.conditions);
        Ok(out)
    }

    /// The one place a count or a comparison is about.
    fn one_place(&self, places: &[PlaceExpr], verb: &str) -> Result<Arg, Problem> {
        match places {
            [p] if !p.negated => match refer::resolve_place(&p.place) {
                Some(pl) if pl.sort != PlaceSort::Person => Ok(Arg::Sym(pl.symbol)),
                _ => Err(Problem::place(&p.place, self.r.vocab)),
            },
            [] => Err(Problem::argument(
                verb,
                "tell me where: in which room or on which placement",
            )),
            _ => Err(Problem::argument(verb, "tell me one place at a time")),
        }
    }
}

/// A place as the noun phrase that names it.
fn place_np(p: &crate::utterance::Place) -> Np {
    Np {
        head: Head::Place(p.clone()),
        restrictions: Vec::new(),
        looks: Vec::new(),
        term: Term::constant(&p.symbol),
    }
}
