//! The clauses about things: bring X to a person, furniture or room; take X; find X;
//! put X on furniture. A restriction on a thing ("from the side table") is a condition
//! at the part where the thing is first acted on: `fetchedfrom` for bring, take and
//! put, `believeobjloc` for find.

use super::super::refer::{Description, Head, Np, Pronoun, Restriction, Sort};
use super::{Builder, Letter, Problem};
use crate::context::Question;
use crate::domain;
use crate::goal::{Arg, Condition};
use crate::lf;
use crate::utterance::{Place, PlaceSort, Unsupported};
use crate::vocabulary::Class;
use steward_grammar::Term;

/// What a verb does with the restrictions of its things.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Sought {
    /// The thing is fetched from there: `fetchedfrom`.
    Fetched,
    /// The thing is seen there: `believeobjloc`.
    Seen,
}

/// Where a thing is brought.
enum To {
    Person(Arg, Vec<Condition>),
    Furniture(Arg),
    Room(Arg),
}

impl Builder<'_, '_> {
    pub(super) fn bring(&mut self, x: &Term, to: &Term) -> Result<Vec<Condition>, Problem> {
        let x = self.np(x)?;
        let to_np = self.np(to)?;
        if x.head == Head::Speaker && to_np.head == Head::Speaker {
            // "Bring me": to the speaker, but nothing to bring.
            return Err(Problem::argument(lf::BRING, "what shall I bring you?"));
        }
        if self.names_person(&x.head) {
            // "Take Bob to the kitchen": people are guided, not carried.
            return self.guide_np(&x, Some(to));
        }
        // Resolve the recipient first: "give it to him" looks back past the thing.
        let target = match &to_np.head {
            h if self.names_person(h) => {
                let who = self.who(&to_np, lf::BRING, None)?;
                To::Person(who.arg, who.conditions)
            }
            Head::Place(p) if p.sort == PlaceSort::Furniture => {
                To::Furniture(Arg::Sym(p.symbol.clone()))
            }
            Head::Place(p) => To::Room(Arg::Sym(p.symbol.clone())),
            Head::Any(Sort::Furniture) => To::Furniture(self.fresh_of(Sort::Furniture)),
            Head::Any(Sort::Room) => To::Room(self.fresh_of(Sort::Room)),
            _ => {
                return Err(Problem::argument(
                    lf::BRING,
                    "I bring things to a person, a piece of furniture or a room",
                ));
            }
        };
        let things = self.things(&x, lf::BRING)?;
        let mut out = Vec::new();
        for (thing, restrictions) in things {
            match &target {
                To::Person(p, _) => out.push(Condition::Obtained {
                    thing: thing.clone(),
                    person: p.clone(),
                }),
                To::Furniture(f) => out.extend(placed(&thing, f)),
                To::Room(r) => {
                    out.push(Condition::Holding {
                        thing: thing.clone(),
                    });
                    out.push(Condition::RobotAt { place: r.clone() });
                }
            }
            out.extend(self.restrict(&thing, &restrictions, Sought::Fetched));
        }
        if let To::Person(_, who) = target {
            out.extend(who);
        }
        Ok(out)
    }

    pub(super) fn take(&mut self, x: &Term) -> Result<Vec<Condition>, Problem> {
        let x = self.np(x)?;
        if is_person(&x.head) {
            return Err(Problem::argument(lf::TAKE, "I take things, not people"));
        }
        let things = self.things(&x, lf::TAKE)?;
        let mut out = Vec::new();
        for (thing, restrictions) in things {
            out.push(Condition::Holding {
                thing: thing.clone(),
            });
            out.extend(self.restrict(&thing, &restrictions, Sought::Fetched));
        }
        Ok(out)
    }

    /// Finding a thing is seeing it (where it is sought: said, or where the robot just
    /// went); a person, being with them; a place, being there.
    pub(super) fn find(
        &mut self,
        x: &Term,
        here: Option<&Place>,
    ) -> Result<Vec<Condition>, Problem> {
        let x = self.np(x)?;
        if self.names_person(&x.head) {
            return self.find_person(&x, here);
        }
        if matches!(x.head, Head::Place(_) | Head::Any(_)) {
            let place = self.place(&x, lf::FIND)?;
            return Ok(vec![Condition::RobotAt { place }]);
        }
        let things = self.things(&x, lf::FIND)?;
        let mut out = Vec::new();
        for (thing, mut restrictions) in things {
            out.push(Condition::Found {
                thing: thing.clone(),
            });
            if let (true, Some(place)) = (restrictions.is_empty(), here) {
                restrictions.push(Restriction {
                    preposition: lf::AT.to_string(),
                    place: self.searched_at(place),
                });
            }
            out.extend(self.restrict(&thing, &restrictions, Sought::Seen));
        }
        Ok(out)
    }

    /// Where a thing is sought after going to `place`: there, if things stand on it;
    /// for a place to go that holds nothing (a door, a bin), its room.
    fn searched_at(&self, place: &Place) -> Place {
        match (&place.sort, self.r.vocab.class_of(&place.symbol)) {
            (PlaceSort::Waypoint, Some(Class::Waypoint { room: Some(room) })) => Place {
                symbol: room.clone(),
                sort: PlaceSort::Room,
            },
            _ => place.clone(),
        }
    }

    pub(super) fn put(&mut self, x: &Term, l: &Term) -> Result<Vec<Condition>, Problem> {
        let x = self.np(x)?;
        let l = super::super::refer::place_expr(l, self.r.vocab)?;
        if l.negated {
            return Err(Problem::argument(
                lf::PUT,
                "tell me where to put it, not where not to",
            ));
        }
        let furniture = match &l.place.head {
            Head::Place(p) if p.sort == PlaceSort::Furniture => Arg::Sym(p.symbol.clone()),
            Head::Any(Sort::Furniture) => self.fresh_of(Sort::Furniture),
            Head::Place(_) => {
                return Err(Problem::argument(
                    lf::PUT,
                    "I put things on a piece of furniture, not in a room",
                ));
            }
            _ => {
                return Err(Problem::argument(
                    lf::PUT,
                    "I put things on a piece of furniture",
                ));
            }
        };
        if is_person(&x.head) {
            return Err(Problem::argument(lf::PUT, "I put things, not people"));
        }
        let things = self.things(&x, lf::PUT)?;
        let mut out = Vec::new();
        for (thing, restrictions) in things {
            out.extend(placed(&thing, &furniture));
            out.extend(self.restrict(&thing, &restrictions, Sought::Fetched));
        }
        Ok(out)
    }

    /// The conditions a thing's restrictions add, once per thing and place.
    pub(super) fn restrict(
        &mut self,
        thing: &Arg,
        restrictions: &[Restriction],
        sought: Sought,
    ) -> Vec<Condition> {
        let mut out = Vec::new();
        for rs in restrictions {
            let key = (thing.clone(), rs.place.symbol.clone());
            if self.restricted.contains(&key) {
                continue;
            }
            self.restricted.push(key);
            let place = Arg::Sym(rs.place.symbol.clone());
            out.push(match sought {
                Sought::Fetched => Condition::FetchedFrom {
                    thing: thing.clone(),
                    place,
                },
                Sought::Seen => Condition::BelievedAt {
                    thing: thing.clone(),
                    place,
                },
            });
        }
        out
    }

    /// The things a noun phrase refers to, each with the restrictions said of it.
    pub(super) fn things(
        &mut self,
        n: &Np,
        verb: &str,
    ) -> Result<Vec<(Arg, Vec<Restriction>)>, Problem> {
        let out = match &n.head {
            Head::Things(d) => {
                if d.plural {
                    return Err(Unsupported::Plural {
                        verb: verb.to_string(),
                    }
                    .into());
                }
                if let Some(most) = &d.superlative {
                    return Err(Problem::argument(
                        verb,
                        &format!("I can tell you which is the {most}, but not {verb} it yet"),
                    ));
                }
                vec![(self.thing_var(d, &n.term), n.restrictions.clone())]
            }
            Head::Pronoun(p @ (Pronoun::It | Pronoun::Them)) => {
                let referents = if !self.last_things.is_empty() {
                    self.last_things.clone()
                } else if let Some(Question::WhereIs { object, .. }) = &self.r.ctx.question {
                    vec![Arg::Sym(object.clone())]
                } else {
                    return Err(Unsupported::NoReferent {
                        word: p.word().to_string(),
                    }
                    .into());
                };
                referents
                    .into_iter()
                    .map(|a| (a, n.restrictions.clone()))
                    .collect()
            }
            Head::Many(items) => {
                let mut all: Vec<(Arg, Vec<Restriction>)> = Vec::new();
                let mut classes: Vec<Option<String>> = Vec::new();
                for item in items {
                    let mut got = self.things(item, verb)?;
                    let described = match &item.head {
                        Head::Things(d) => Some(d),
                        _ => None,
                    };
                    for (arg, _) in &mut got {
                        // "A coke and another coke", "two cokes": an indefinite thing
                        // said again in one list is another thing.
                        if let Some(d) = described
                            && !d.definite
                            && all.iter().any(|(a, _)| a == arg)
                        {
                            *arg = self.another_thing(d);
                        }
                        classes.push(described.map(|d| d.class.clone()));
                    }
                    all.extend(got);
                }
                self.as_many(&all, &classes);
                all
            }
            _ => {
                let what = super::super::refer::describe(n, self.r.vocab);
                return Err(Problem::argument(
                    verb,
                    &format!("I can {verb} things, and {what} is not one"),
                ));
            }
        };
        self.last_things = out.iter().map(|(a, _)| a.clone()).collect();
        Ok(out)
    }

    /// The things of one list are as many things: each pair of variables that could
    /// be one thing (all but things of two different kinds) is distinct, `O!=O1`.
    fn as_many(&mut self, all: &[(Arg, Vec<Restriction>)], classes: &[Option<String>]) {
        let vocab = self.r.vocab;
        let kind = |c: Option<&Option<String>>| {
            c.and_then(Option::as_deref)
                .is_some_and(|c| matches!(vocab.class_of(c), Some(Class::Kind { .. })))
        };
        for (i, (a, _)) in all.iter().enumerate() {
            for (j, (b, _)) in all.iter().enumerate().skip(i + 1) {
                let (ca, cb) = (classes.get(i), classes.get(j));
                if kind(ca) && kind(cb) && ca != cb {
                    continue;
                }
                if let (Arg::Var(a), Arg::Var(b)) = (a, b)
                    && a != b
                    && !self.distinct.contains(&(a.clone(), b.clone()))
                {
                    self.distinct.push((a.clone(), b.clone()));
                }
            }
        }
    }

    /// The variable of a description: the same as an earlier one it corefers with.
    fn thing_var(&mut self, d: &Description, term: &Term) -> Arg {
        let key = if d.definite {
            format!("the {} except {:?}", d.class, d.except)
        } else {
            term.alpha_key()
        };
        if let Some((_, v)) = self.things.iter().find(|(k, _)| *k == key) {
            return Arg::Var(v.clone());
        }
        let v = self.another_thing(d);
        if let Arg::Var(name) = &v {
            self.things.push((key, name.clone()));
        }
        v
    }

    /// A new variable for a thing of a description, with its sort atoms, that no later
    /// description corefers with.
    fn another_thing(&mut self, d: &Description) -> Arg {
        let v = self.fresh(Letter::Thing);
        // "An object" is any thing: the domain's root sort.
        let sort = if d.class == lf::OBJECT {
            domain::SORT_THING
        } else {
            &d.class
        };
        let sort = sort.to_string();
        self.sort(&sort, &v, false);
        for e in &d.except {
            self.sort(e, &v, true);
        }
        Arg::Var(v)
    }
}

/// A thing put on furniture: it is there, and the robot believes it is. Where a thing
/// is (`objloc`) is a possible-world fluent, left open: alone, it would let a plan
/// assume the thing is there already and do nothing. The belief holds only once the
/// robot has put it there, or seen it there, or been told so (and then a replan
/// follows if it is not).
fn placed(thing: &Arg, furniture: &Arg) -> [Condition; 2] {
    [
        Condition::ObjectAt {
            thing: thing.clone(),
            furniture: furniture.clone(),
        },
        Condition::BelievedAt {
            thing: thing.clone(),
            place: furniture.clone(),
        },
    ]
}

/// Whether a noun phrase names a person in its own words (not "them").
pub(super) fn is_person(h: &Head) -> bool {
    matches!(
        h,
        Head::Speaker | Head::Person(_) | Head::Pronoun(Pronoun::Person) | Head::Any(Sort::Person)
    )
}
