//! A command's goal, typed: the parts of a chain in order, each part's conditions on
//! fluents at its step, and the sorts of the variables; printed as the reasoner's goal
//! rules, the paper's rule (2):
//!
//! ```text
//! goal(1) :- obtained(O,alice,maxstep), pepsi(O).
//! :- not goal(1).
//! ```
//!
//! One part holds at `maxstep`; a chain of n parts puts parts 1..n-1 at step variables
//! `T1`..`T(n-1)`, ordered `T1 < T2 < ...`, and the last part at `maxstep`.

use crate::domain::{self, Fluent};
use steward_asp::{Atom, BodyLit, CompareOp, Head, Rule, Term};

/// An argument of a condition: a variable of the goal or a symbol of the home.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Arg {
    /// `O`, `P1`.
    Var(String),
    /// `alice`, `pepsi1`.
    Sym(String),
}

/// A symbol of the home as a term: a number for digits alone, else a name.
fn symbol(s: &str) -> Term {
    s.parse::<i64>().map_or_else(|_| Term::sym(s), Term::Int)
}

impl Arg {
    fn term(&self) -> Term {
        match self {
            Arg::Var(v) => Term::Var(v.clone()),
            Arg::Sym(s) => symbol(s),
        }
    }
}

/// How a person looks, as the GPSR laws name it: a gesture (`waving`,
/// `pointingleft`, ...), a posture (`sitting`, ...), or clothes of a colour,
/// `dress(red,tshirt)`. The words are the lexicon's (`lexicon/people.lex`), not code's.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Look {
    Gesture(String),
    Posture(String),
    Dress { colour: String, garment: String },
}

impl Look {
    /// The term: the gesture's or posture's symbol, or `dress(Colour,Garment)`.
    pub fn term(&self) -> Term {
        match self {
            Look::Gesture(s) | Look::Posture(s) => symbol(s),
            Look::Dress { colour, garment } => {
                Term::app(domain::DRESS, vec![symbol(colour), symbol(garment)])
            }
        }
    }
}

/// A condition on the domain's fluents, at the step of its part.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Condition {
    /// `obtained(Thing,Person)`: the person got the thing from the robot.
    Obtained { thing: Arg, person: Arg },
    /// `holding(Thing)`: the robot carries the thing.
    Holding { thing: Arg },
    /// `found(Thing)`: the robot saw the thing and measured it.
    Found { thing: Arg },
    /// `roboloc = Place`: the robot is at a room, a piece of furniture or a person.
    RobotAt { place: Arg },
    /// `objloc(Thing) = Furniture`: the thing is on the furniture.
    ObjectAt { thing: Arg, furniture: Arg },
    /// `believeobjloc(Thing,Location)`: the robot believes the thing is there.
    BelievedAt { thing: Arg, place: Arg },
    /// `fetchedfrom(Thing,Place)`: the robot fetched the thing from there.
    FetchedFrom { thing: Arg, place: Arg },
    /// `believepersonat(Person,Place)`: the robot believes the person is at a room or
    /// location.
    PersonAt { person: Arg, place: Arg },
    /// `believelooks(Person,Look)`: the robot believes the person looks so.
    Looks { person: Arg, look: Look },
    /// `identified(Person)`: the robot knows who the person is (it asked the name).
    Identified { person: Arg },
    /// `greeted(Person)`.
    Greeted { person: Arg },
    /// `told(Person,Topic)`: the robot told the person the time, the team's name, ...
    Told { person: Arg, topic: String },
    /// `toldinfo(To,What,About)`: `to` was told the name, pose or gesture of `about`.
    ToldInfo { to: Arg, what: String, about: Arg },
    /// `answered(Person)`: the person asked a question or a quiz and got an answer.
    Answered { person: Arg },
    /// `followed(Person,Place)`: `to` is `none` for "follow them" with no end point.
    Followed { person: Arg, to: Arg },
    /// `guided(Person,Place)`: the robot led the person there.
    Guided { person: Arg, to: Arg },
    /// `toldcount(To,Class,Place)`: how many things of a kind or category (or
    /// `object`) are there.
    ToldCount { to: Arg, class: String, place: Arg },
    /// `toldpeoplecount(To,Look,Room)`: how many people who look so are there (`none`:
    /// any).
    ToldPeopleCount {
        to: Arg,
        look: Option<Look>,
        place: Arg,
    },
    /// `toldextreme(To,Superlative,Class,Place)`: which thing of the class there is
    /// the heaviest, the biggest, ...
    ToldExtreme {
        to: Arg,
        superlative: String,
        class: String,
        place: Arg,
    },
}

impl Condition {
    /// The fluent, its parameters and its value (for a non-Boolean fluent).
    fn parts(&self) -> (Fluent, Vec<Term>, Option<Term>) {
        use Condition as C;
        let t = Arg::term;
        match self {
            C::Obtained { thing, person } => (domain::OBTAINED, vec![t(thing), t(person)], None),
            C::Holding { thing } => (domain::HOLDING, vec![t(thing)], None),
            C::Found { thing } => (domain::FOUND, vec![t(thing)], None),
            C::RobotAt { place } => (domain::ROBOLOC, vec![], Some(t(place))),
            C::ObjectAt { thing, furniture } => {
                (domain::OBJLOC, vec![t(thing)], Some(t(furniture)))
            }
            C::BelievedAt { thing, place } => {
                (domain::BELIEVEOBJLOC, vec![t(thing), t(place)], None)
            }
            C::FetchedFrom { thing, place } => {
                (domain::FETCHEDFROM, vec![t(thing), t(place)], None)
            }
            C::PersonAt { person, place } => {
                (domain::BELIEVEPERSONAT, vec![t(person), t(place)], None)
            }
            C::Looks { person, look } => (domain::BELIEVELOOKS, vec![t(person), look.term()], None),
            C::Identified { person } => (domain::IDENTIFIED, vec![t(person)], None),
            C::Greeted { person } => (domain::GREETED, vec![t(person)], None),
            C::Told { person, topic } => (domain::TOLD, vec![t(person), symbol(topic)], None),
            C::ToldInfo { to, what, about } => {
                (domain::TOLDINFO, vec![t(to), symbol(what), t(about)], None)
            }
            C::Answered { person } => (domain::ANSWERED, vec![t(person)], None),
            C::Followed { person, to } => (domain::FOLLOWED, vec![t(person), t(to)], None),
            C::Guided { person, to } => (domain::GUIDED, vec![t(person), t(to)], None),
            C::ToldCount { to, class, place } => (
                domain::TOLDCOUNT,
                vec![t(to), symbol(class), t(place)],
                None,
            ),
            C::ToldPeopleCount { to, look, place } => {
                let look = look
                    .as_ref()
                    .map_or_else(|| symbol(domain::NONE), Look::term);
                (domain::TOLDPEOPLECOUNT, vec![t(to), look, t(place)], None)
            }
            C::ToldExtreme {
                to,
                superlative,
                class,
                place,
            } => (
                domain::TOLDEXTREME,
                vec![t(to), symbol(superlative), symbol(class), t(place)],
                None,
            ),
        }
    }

    /// The body atom: the fluent's arguments, its value if it is not Boolean, the step.
    pub fn atom(&self, step: &Step) -> Atom {
        let (fluent, mut args, value) = self.parts();
        args.extend(value);
        args.push(step.term());
        Atom::new(fluent.name, args)
    }

    /// The fluent this condition is on.
    pub fn fluent(&self) -> Fluent {
        self.parts().0
    }
}

/// The step a part holds at.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Step {
    /// The step variable `T{n}`, n from 1.
    Var(usize),
    /// The end of the plan.
    Max,
}

impl Step {
    fn term(&self) -> Term {
        match self {
            Step::Var(n) => Term::Var(format!("T{n}")),
            Step::Max => Term::sym(domain::MAXSTEP),
        }
    }
}

/// One part of a chain: what holds at its step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Part {
    pub step: Step,
    pub conditions: Vec<Condition>,
}

/// A sort atom naming the sort of a variable, `pepsi(O)`, or excluding one,
/// `not coke(O)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SortAtom {
    /// A kind, a category, or one of the sorts `room`, `furniture`, `person`.
    pub sort: String,
    pub var: String,
    pub negated: bool,
}

/// The goal of a command.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Goal {
    /// The goal's number, `goal(1)`.
    pub id: u32,
    /// In order; the last at `maxstep`.
    pub parts: Vec<Part>,
    pub sorts: Vec<SortAtom>,
    /// Pairs of variables that are distinct things: "two cokes" is `O!=O1`.
    pub distinct: Vec<(String, String)>,
}

impl Goal {
    /// A goal of parts in chain order: each part but the last gets the next step
    /// variable, the last `maxstep`.
    pub fn chain(id: u32, parts: Vec<Vec<Condition>>, sorts: Vec<SortAtom>) -> Goal {
        let n = parts.len();
        let parts = parts
            .into_iter()
            .enumerate()
            .map(|(i, conditions)| Part {
                step: if i + 1 == n {
                    Step::Max
                } else {
                    Step::Var(i + 1)
                },
                conditions,
            })
            .collect();
        Goal {
            id,
            parts,
            sorts,
            distinct: Vec::new(),
        }
    }

    /// `goal(N) :- conditions, order, sorts.` and `:- not goal(N).`
    pub fn rules(&self) -> Vec<Rule> {
        let head = Atom::new(domain::GOAL, vec![Term::Int(i64::from(self.id))]);
        let mut body: Vec<BodyLit> = Vec::new();
        for part in &self.parts {
            body.extend(
                part.conditions
                    .iter()
                    .map(|c| BodyLit::Pos(c.atom(&part.step))),
            );
        }
        let vars: Vec<&Step> = self
            .parts
            .iter()
            .map(|p| &p.step)
            .filter(|s| matches!(s, Step::Var(_)))
            .collect();
        for pair in vars.windows(2) {
            if let [a, b] = pair {
                body.push(BodyLit::Cmp(CompareOp::Lt, a.term(), b.term()));
            }
        }
        for (a, b) in &self.distinct {
            body.push(BodyLit::Cmp(
                CompareOp::Ne,
                Term::Var(a.clone()),
                Term::Var(b.clone()),
            ));
        }
        for s in &self.sorts {
            let atom = Atom::new(&s.sort, vec![Term::Var(s.var.clone())]);
            body.push(if s.negated {
                BodyLit::Not(atom)
            } else {
                BodyLit::Pos(atom)
            });
        }
        vec![
            Rule {
                head: Head::Atom(head.clone()),
                body,
            },
            Rule {
                head: Head::None,
                body: vec![BodyLit::Not(head)],
            },
        ]
    }

    /// The rules as text, one a line.
    pub fn asp(&self) -> Vec<String> {
        self.rules().iter().map(ToString::to_string).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(s: &str) -> Arg {
        Arg::Var(s.into())
    }
    fn sym(s: &str) -> Arg {
        Arg::Sym(s.into())
    }
    fn sort(sort: &str, var: &str) -> SortAtom {
        SortAtom {
            sort: sort.into(),
            var: var.into(),
            negated: false,
        }
    }

    #[test]
    fn the_papers_goal_prints_as_rule_2() {
        let g = Goal::chain(
            1,
            vec![vec![Condition::Obtained {
                thing: var("O"),
                person: sym("alice"),
            }]],
            vec![sort("pepsi", "O")],
        );
        assert_eq!(
            g.asp(),
            [
                "goal(1) :- obtained(O,alice,maxstep), pepsi(O).",
                ":- not goal(1)."
            ]
        );
    }

    #[test]
    fn a_chain_orders_its_parts_by_step_variables() {
        let o = var("O");
        let g = Goal::chain(
            1,
            vec![
                vec![
                    Condition::Found { thing: o.clone() },
                    Condition::BelievedAt {
                        thing: o.clone(),
                        place: sym("kitchen1"),
                    },
                ],
                vec![Condition::Holding { thing: o.clone() }],
                vec![Condition::Obtained {
                    thing: o,
                    person: sym("bob"),
                }],
            ],
            vec![sort("coke", "O")],
        );
        assert_eq!(
            g.asp()[0],
            "goal(1) :- found(O,T1), believeobjloc(O,kitchen1,T1), holding(O,T2), \
             obtained(O,bob,maxstep), T1<T2, coke(O)."
        );
    }

    #[test]
    fn non_boolean_fluents_take_their_value_before_the_step() {
        let g = Goal::chain(
            1,
            vec![
                vec![Condition::RobotAt {
                    place: sym("kitchen1"),
                }],
                vec![Condition::ObjectAt {
                    thing: var("O"),
                    furniture: sym("diningtable1"),
                }],
            ],
            vec![],
        );
        assert_eq!(
            g.asp()[0],
            "goal(1) :- roboloc(kitchen1,T1), objloc(O,diningtable1,maxstep)."
        );
    }

    /// The GPSR laws' names, printed as they agree with the laws: a look as a
    /// symbol or `dress(Colour,Garment)`, no end point as `none`.
    #[test]
    fn gpsr_conditions_print_in_the_laws_names() {
        let p = var("P");
        let g = Goal::chain(
            1,
            vec![
                vec![
                    Condition::PersonAt {
                        person: p.clone(),
                        place: sym("kitchen1"),
                    },
                    Condition::Looks {
                        person: p.clone(),
                        look: Look::Dress {
                            colour: "red".into(),
                            garment: "tshirt".into(),
                        },
                    },
                ],
                vec![
                    Condition::Followed {
                        person: p.clone(),
                        to: sym("none"),
                    },
                    Condition::ToldPeopleCount {
                        to: sym("alice"),
                        look: Some(Look::Gesture("waving".into())),
                        place: sym("office1"),
                    },
                    Condition::ToldExtreme {
                        to: p,
                        superlative: "heaviest".into(),
                        class: "object".into(),
                        place: sym("desk1"),
                    },
                ],
            ],
            vec![sort("person", "P")],
        );
        assert_eq!(
            g.asp()[0],
            "goal(1) :- believepersonat(P,kitchen1,T1), believelooks(P,dress(red,tshirt),T1), \
             followed(P,none,maxstep), toldpeoplecount(alice,waving,office1,maxstep), \
             toldextreme(P,heaviest,object,desk1,maxstep), person(P)."
        );
    }
}
