//! Commands: the clauses of an `S[imp]` logical form, in order, become the parts of one
//! goal; the table of each clause's goal is in `docs/parser.md`. Things are
//! [`things`]' (bring, take, find, put), people [`people`]'s (find, meet, greet,
//! follow, guide), talk [`talk`]'s (tell, say, answer, count).
//!
//! Things get variables `O`, `O1`, ..., people `P`, ..., with their kind, category or
//! `person` as sort atoms; a pronoun refers to the last things (or person) mentioned;
//! two definite descriptions of the same kind, or two identical indefinite ones, are one
//! thing, except in one list ("a coke and another coke", "two cokes"): the things of a
//! list are distinct things, `O!=O1`. A place belongs to the clause it is said in: "go to the kitchen then find a
//! coke" finds the coke in the kitchen.

mod people;
mod talk;
mod things;

use super::refer::{self, Np, Sort};
use super::{Problem, Reader};
use crate::goal::{Arg, Condition, Goal, SortAtom};
use crate::lf;
use crate::utterance::{Place, Unsupported, Utterance};
use steward_grammar::Term;

/// The clauses of a chain, in order: `and` and `then` both sequence.
fn clauses(t: &Term) -> Vec<&Term> {
    match super::shape(&t.as_predicate()) {
        Some((lf::AND | lf::THEN, [l, r])) => {
            let mut all = clauses(l);
            all.extend(clauses(r));
            all
        }
        _ => vec![t],
    }
}

pub(super) fn read(r: &mut Reader<'_>, t: &Term) -> Result<Utterance, Problem> {
    let mut b = Builder {
        r,
        things: Vec::new(),
        people: Vec::new(),
        last_things: Vec::new(),
        last_person: None,
        counts: [0; 4],
        sorts: Vec::new(),
        restricted: Vec::new(),
        parts: Vec::new(),
        here: None,
        distinct: Vec::new(),
    };
    for clause in clauses(t) {
        b.clause(clause)?;
    }
    // Sort atoms of things first, then of people, rooms and furniture: each group in
    // the order its variables were made.
    let group = |v: &str| "OPRF".find(v.chars().next().unwrap_or('O')).unwrap_or(0);
    b.sorts.sort_by_key(|s| group(&s.var));
    Ok(Utterance::Command {
        speaker: None,
        goal: Goal {
            distinct: b.distinct,
            ..Goal::chain(1, b.parts, b.sorts)
        },
    })
}

/// The letters of variables: things, people, rooms, furniture.
#[derive(Clone, Copy)]
enum Letter {
    Thing = 0,
    Person = 1,
    Room = 2,
    Furniture = 3,
}

/// Builds the goal's parts, naming variables as it goes.
struct Builder<'r, 'a> {
    r: &'r mut Reader<'a>,
    /// The things with variables: the key that identifies their description, and the
    /// variable.
    things: Vec<(String, String)>,
    /// The people described (not named) with variables, the same way.
    people: Vec<(String, String)>,
    last_things: Vec<Arg>,
    last_person: Option<Arg>,
    /// How many variables of each letter so far.
    counts: [usize; 4],
    sorts: Vec<SortAtom>,
    /// Restrictions already in the goal, (thing, place).
    restricted: Vec<(Arg, String)>,
    /// The goal's parts so far, one a clause (a clause that picks a person up first
    /// makes two).
    parts: Vec<Vec<Condition>>,
    /// Where the last clause took the robot ("go to the kitchen"), for a search that
    /// follows it and names no place of its own.
    here: Option<Place>,
    /// Variables of things that are distinct things: "two cokes".
    distinct: Vec<(String, String)>,
}

impl Builder<'_, '_> {
    fn fresh(&mut self, letter: Letter) -> String {
        let names = ["O", "P", "R", "F"];
        let i = letter as usize;
        let n = self.counts[i];
        self.counts[i] += 1;
        if n == 0 {
            names[i].to_string()
        } else {
            format!("{}{n}", names[i])
        }
    }

    /// A fresh variable of a sort, with its sort atom.
    fn fresh_of(&mut self, sort: Sort) -> Arg {
        let letter = match sort {
            Sort::Person => Letter::Person,
            Sort::Room => Letter::Room,
            Sort::Furniture => Letter::Furniture,
        };
        let v = self.fresh(letter);
        self.sort(sort.predicate(), &v, false);
        Arg::Var(v)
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

    /// One clause: its part (or parts), pushed in order.
    fn clause(&mut self, a: &Term) -> Result<(), Problem> {
        let Some((verb, args)) = a.as_predicate() else {
            return Err(Problem::Meaningless(a.to_string()));
        };
        // Where the robot went is for the clause right after it.
        let here = self.here.take();
        let part = match (verb, args.as_slice()) {
            (lf::BRING, [x, to]) => self.bring(x, to)?,
            (lf::TAKE, [x]) => self.take(x)?,
            (lf::FIND, [x]) => self.find(x, here.as_ref())?,
            (lf::GO, [p]) => self.go(p)?,
            (lf::PUT, [x, l]) => self.put(x, l)?,
            (lf::MEET, [p]) => self.meet(p, here.as_ref())?,
            (lf::GREET | lf::INTRODUCE, [p]) => self.greet(p)?,
            (lf::FOLLOW, [p]) => self.follow(p, None)?,
            (lf::FOLLOW, [p, to]) => self.follow(p, Some(to))?,
            (lf::GUIDE, [p]) => self.guide(p, None)?,
            (lf::GUIDE, [p, to]) => self.guide(p, Some(to))?,
            (lf::TELL, [to, x]) => self.tell(Some(to), x)?,
            (lf::SAY, [x]) => self.tell(None, x)?,
            (lf::COUNT, [x]) => self.count_things(x)?,
            (lf::ANSWER, [q]) => self.answer(q)?,
            (lf::CANNOT, [verb, x]) => {
                let what = refer::np(x, self.r.vocab)
                    .ok()
                    .map(|n| refer::describe(&n, self.r.vocab));
                return Err(Unsupported::Action {
                    verb: verb.to_string(),
                    what,
                }
                .into());
            }
            _ => return Err(Problem::Meaningless(a.to_string())),
        };
        let mut part = part;
        dedup(&mut part);
        self.parts.push(part);
        Ok(())
    }

    /// "Go to L": the robot is there, and a search right after looks there.
    fn go(&mut self, p: &Term) -> Result<Vec<Condition>, Problem> {
        let p = self.np(p)?;
        if self.names_person(&p.head) {
            // "Go to the waving person": to them, whoever they are.
            let who = self.who(&p, lf::GO, None)?;
            let mut out = vec![Condition::RobotAt { place: who.arg }];
            out.extend(who.conditions);
            return Ok(out);
        }
        let place = self.place(&p, lf::GO)?;
        self.here = refer::resolve_place(&p).filter(|pl| pl.sort != crate::PlaceSort::Person);
        Ok(vec![Condition::RobotAt { place }])
    }

    /// The place a noun phrase refers to, for going there: a room or furniture.
    fn place(&mut self, n: &Np, verb: &str) -> Result<Arg, Problem> {
        match &n.head {
            refer::Head::Place(p) => {
                for rs in &n.restrictions {
                    self.r.notes.push(format!(
                        "{} is where it is: the goal leaves out '{} {}'",
                        p.symbol, rs.preposition, rs.place.symbol
                    ));
                }
                Ok(Arg::Sym(p.symbol.clone()))
            }
            refer::Head::Any(sort @ (Sort::Room | Sort::Furniture)) => Ok(self.fresh_of(*sort)),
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

/// Each condition once, in the order first said.
fn dedup(part: &mut Vec<Condition>) {
    let mut seen = Vec::new();
    part.retain(|c| {
        if seen.contains(c) {
            false
        } else {
            seen.push(c.clone());
            true
        }
    });
}
