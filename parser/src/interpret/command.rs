//! Commands: the actions of an `S[imp]` logical form, in order, become the parts of one
//! goal. Each verb's goal form is in `docs/parser.md`:
//!
//! - `bring(x, person)` -> `obtained(O,P)`; to furniture as `put`; to a room
//!   -> `holding(O)` and `roboloc=R`;
//! - `take(x)` -> `holding(O)`; `find(x)` -> `found(O)` (a person: `roboloc=P`);
//!   `go(p)` -> `roboloc=p`; `put(x, on(f))` -> `objloc(O)=F` and
//!   `believeobjloc(O,F)`;
//! - a restriction on a thing ("from the side table") at its first mention:
//!   `fetchedfrom(O,F)` for bring, take and put, `believeobjloc(O,F)` for find.
//!
//! Things get variables `O`, `O1`, ... with their kind or category as sort atoms; a
//! pronoun refers to the last things (or person) mentioned; two definite descriptions
//! of the same kind, or two identical indefinite ones, are one thing.

use super::refer::{self, Description, Head, Np, Pronoun, Restriction, Sort};
use super::{Problem, Reader};
use crate::context::Question;
use crate::goal::{Arg, Condition, Goal, SortAtom};
use crate::lf;
use crate::utterance::{PlaceSort, Unsupported, Utterance};
use steward_grammar::Term;

/// The actions of a chain, in order: `and` and `then` both sequence.
fn actions(t: &Term) -> Vec<&Term> {
    match super::shape(&t.as_predicate()) {
        Some((lf::AND | lf::THEN, [l, r])) => {
            let mut all = actions(l);
            all.extend(actions(r));
            all
        }
        _ => vec![t],
    }
}

/// The verbs the reasoner has no goal for.
const UNSUPPORTED: &[&str] = &[
    lf::FOLLOW,
    lf::GUIDE,
    lf::MEET,
    lf::GREET,
    lf::INTRODUCE,
    lf::COUNT,
    lf::TELL,
    lf::ANSWER,
];

pub(super) fn read(r: &mut Reader<'_>, t: &Term) -> Result<Utterance, Problem> {
    let actions = actions(t);
    for a in &actions {
        if let Some((verb, _)) = super::shape(&a.as_predicate())
            && UNSUPPORTED.contains(&verb)
        {
            return Err(Unsupported::Action {
                verb: verb.to_string(),
            }
            .into());
        }
    }
    let mut b = Builder {
        r,
        things: Vec::new(),
        last_things: Vec::new(),
        last_person: None,
        counts: [0; 4],
        sorts: Vec::new(),
        restricted: Vec::new(),
    };
    let mut parts = Vec::new();
    for a in actions {
        parts.push(b.action(a)?);
    }
    // Sort atoms of things first, then of people, rooms and furniture: each group in
    // the order its variables were made.
    let group = |v: &str| "OPRF".find(v.chars().next().unwrap_or('O')).unwrap_or(0);
    b.sorts.sort_by_key(|s| group(&s.var));
    Ok(Utterance::Command {
        speaker: None,
        goal: Goal::chain(1, parts, b.sorts),
    })
}

/// What a verb does with the restrictions of its things.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Sought {
    /// The thing is fetched from there: `fetchedfrom`.
    Fetched,
    /// The thing is seen there: `believeobjloc`.
    Seen,
}

/// Builds the goal's parts, naming variables as it goes.
struct Builder<'r, 'a> {
    r: &'r mut Reader<'a>,
    /// The things with variables: the key that identifies their description, and the
    /// variable.
    things: Vec<(String, String)>,
    last_things: Vec<Arg>,
    last_person: Option<Arg>,
    /// How many variables of each letter (O, P, R, F) so far.
    counts: [usize; 4],
    sorts: Vec<SortAtom>,
    /// Restrictions already in the goal, (thing, place).
    restricted: Vec<(Arg, String)>,
}

impl Builder<'_, '_> {
    fn fresh(&mut self, letter: usize) -> String {
        let names = ["O", "P", "R", "F"];
        let n = self.counts[letter];
        self.counts[letter] += 1;
        if n == 0 {
            names[letter].to_string()
        } else {
            format!("{}{n}", names[letter])
        }
    }

    fn sort(&mut self, sort: &str, var: &str, negated: bool) {
        self.sorts.push(SortAtom {
            sort: sort.to_string(),
            var: var.to_string(),
            negated,
        });
    }

    fn np(&self, t: &Term) -> Result<Np, Problem> {
        refer::np(t, self.r.vocab)
    }

    fn action(&mut self, a: &Term) -> Result<Vec<Condition>, Problem> {
        let Some((verb, args)) = a.as_predicate() else {
            return Err(Problem::Meaningless(a.to_string()));
        };
        match (verb, args.as_slice()) {
            (lf::BRING, [x, to]) => self.bring(x, to),
            (lf::TAKE, [x]) => {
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
            (lf::FIND, [x]) => {
                let x = self.np(x)?;
                if self.names_person(&x.head) || matches!(x.head, Head::Place(_) | Head::Any(_)) {
                    // Finding a person or a place is being there.
                    let place = self.place(&x, lf::FIND)?;
                    return Ok(vec![Condition::RobotAt { place }]);
                }
                let things = self.things(&x, lf::FIND)?;
                let mut out = Vec::new();
                for (thing, restrictions) in things {
                    out.push(Condition::Found {
                        thing: thing.clone(),
                    });
                    out.extend(self.restrict(&thing, &restrictions, Sought::Seen));
                }
                Ok(out)
            }
            (lf::GO, [p]) => {
                let p = self.np(p)?;
                let place = self.place(&p, lf::GO)?;
                Ok(vec![Condition::RobotAt { place }])
            }
            (lf::PUT, [x, l]) => self.put(x, l),
            _ => Err(Problem::Meaningless(a.to_string())),
        }
    }

    fn bring(&mut self, x: &Term, to: &Term) -> Result<Vec<Condition>, Problem> {
        let x = self.np(x)?;
        let to = self.np(to)?;
        if x.head == Head::Speaker && to.head == Head::Speaker {
            // "Bring me": to the speaker, but nothing to bring.
            return Err(Problem::argument(lf::BRING, "what shall I bring you?"));
        }
        if is_person(&x.head) {
            // "Take Bob to the kitchen": people are guided, not carried.
            return Err(Unsupported::Action {
                verb: lf::GUIDE.to_string(),
            }
            .into());
        }
        // Resolve the recipient first: "give it to him" looks back past the thing.
        enum To {
            Person(Arg),
            Furniture(Arg),
            Room(Arg),
        }
        let target = match &to.head {
            h if self.names_person(h) => To::Person(self.person(&to, lf::BRING)?),
            Head::Place(p) if p.sort == PlaceSort::Furniture => {
                To::Furniture(Arg::Sym(p.symbol.clone()))
            }
            Head::Place(p) => To::Room(Arg::Sym(p.symbol.clone())),
            Head::Any(Sort::Furniture) => {
                let v = self.fresh(3);
                self.sort(Sort::Furniture.predicate(), &v, false);
                To::Furniture(Arg::Var(v))
            }
            Head::Any(Sort::Room) => {
                let v = self.fresh(2);
                self.sort(Sort::Room.predicate(), &v, false);
                To::Room(Arg::Var(v))
            }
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
                To::Person(p) => out.push(Condition::Obtained {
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
        out.dedup();
        Ok(out)
    }

    fn put(&mut self, x: &Term, l: &Term) -> Result<Vec<Condition>, Problem> {
        let x = self.np(x)?;
        let l = refer::place_expr(l, self.r.vocab)?;
        if l.negated {
            return Err(Problem::argument(
                lf::PUT,
                "tell me where to put it, not where not to",
            ));
        }
        let furniture = match &l.place.head {
            Head::Place(p) if p.sort == PlaceSort::Furniture => Arg::Sym(p.symbol.clone()),
            Head::Any(Sort::Furniture) => {
                let v = self.fresh(3);
                self.sort(Sort::Furniture.predicate(), &v, false);
                Arg::Var(v)
            }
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
    fn restrict(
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
    fn things(&mut self, n: &Np, verb: &str) -> Result<Vec<(Arg, Vec<Restriction>)>, Problem> {
        let out = match &n.head {
            Head::Things(d) => {
                if d.plural {
                    return Err(Unsupported::Plural {
                        verb: verb.to_string(),
                    }
                    .into());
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
                let mut all = Vec::new();
                for item in items {
                    all.extend(self.things(item, verb)?);
                }
                all
            }
            _ => {
                let what = refer::describe(n, self.r.vocab);
                return Err(Problem::argument(
                    verb,
                    &format!("I can {verb} things, and {what} is not one"),
                ));
            }
        };
        self.last_things = out.iter().map(|(a, _)| a.clone()).collect();
        Ok(out)
    }

    /// The variable of a description: the same as an earlier one it corefers with.
    fn thing_var(&mut self, d: &Description, term: &Term) -> Arg {
        let key = if d.definite {
            format!("the {} except {:?}", d.class, d.except)
        } else {
            description_key(term)
        };
        if let Some((_, v)) = self.things.iter().find(|(k, _)| *k == key) {
            return Arg::Var(v.clone());
        }
        let v = self.fresh(0);
        self.sort(&d.class, &v, false);
        for e in &d.except {
            self.sort(e, &v, true);
        }
        self.things.push((key, v.clone()));
        Arg::Var(v)
    }

    /// Whether a noun phrase, where a person or a place is wanted, names a person:
    /// "them" does when a person was mentioned (GPSR says "them" of people).
    fn names_person(&self, h: &Head) -> bool {
        is_person(h) || (*h == Head::Pronoun(Pronoun::Them) && self.last_person.is_some())
    }

    /// The person a noun phrase refers to.
    fn person(&mut self, n: &Np, verb: &str) -> Result<Arg, Problem> {
        let arg = match &n.head {
            Head::Speaker => Arg::Sym(self.r.speaker()?),
            Head::Person(p) => Arg::Sym(p.clone()),
            Head::Pronoun(Pronoun::Person | Pronoun::Them) => match &self.last_person {
                Some(a) => a.clone(),
                None => {
                    return Err(Unsupported::NoReferent {
                        word: Pronoun::Person.word().to_string(),
                    }
                    .into());
                }
            },
            Head::Any(Sort::Person) => {
                let v = self.fresh(1);
                self.sort(Sort::Person.predicate(), &v, false);
                Arg::Var(v)
            }
            Head::Many(_) => return Err(Problem::argument(verb, "I serve one person at a time")),
            _ => {
                let what = refer::describe(n, self.r.vocab);
                return Err(Problem::argument(verb, &format!("{what} is not a person")));
            }
        };
        for rs in &n.restrictions {
            let who = refer::describe(n, self.r.vocab);
            self.r.notes.push(format!(
                "the goal leaves out where {who} is ({} {}): the robot finds people itself",
                rs.preposition, rs.place.symbol
            ));
        }
        self.last_person = Some(arg.clone());
        Ok(arg)
    }

    /// The place a noun phrase refers to, for going there: a room, furniture, a person.
    fn place(&mut self, n: &Np, verb: &str) -> Result<Arg, Problem> {
        match &n.head {
            h if self.names_person(h) => self.person(n, verb),
            Head::Place(p) => {
                for rs in &n.restrictions {
                    self.r.notes.push(format!(
                        "{} is where it is: the goal leaves out '{} {}'",
                        p.symbol, rs.preposition, rs.place.symbol
                    ));
                }
                Ok(Arg::Sym(p.symbol.clone()))
            }
            Head::Any(sort @ (Sort::Room | Sort::Furniture)) => {
                let v = self.fresh(if *sort == Sort::Room { 2 } else { 3 });
                self.sort(sort.predicate(), &v, false);
                Ok(Arg::Var(v))
            }
            _ => {
                let what = refer::describe(n, self.r.vocab);
                Err(Problem::argument(
                    verb,
                    &format!("I can go to a room, a piece of furniture or a person, not to {what}"),
                ))
            }
        }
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

fn is_person(h: &Head) -> bool {
    matches!(
        h,
        Head::Speaker | Head::Person(_) | Head::Pronoun(Pronoun::Person) | Head::Any(Sort::Person)
    )
}

/// An indefinite's identity: its logical form up to renaming.
fn description_key(t: &Term) -> String {
    t.alpha_key()
}
