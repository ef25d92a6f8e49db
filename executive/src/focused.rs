//! The domain narrowed to a set of things, with what reasons over it: a planner whose
//! grounding serves every goal and replan on those things, a closer and a progressor.
//! The executive keeps a few, by the set of things they keep.

use crate::roles::{FluentRole, Roles};
use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;
use steward_reasoner::asp::Term;
use steward_reasoner::bc::{ConstKind, Description};
use steward_reasoner::cautious::{Closer, Progressor};
use steward_reasoner::focus::{meant, narrow, needed};
use steward_reasoner::goal::Goal;
use steward_reasoner::planner::{Deadline, GoalId, PlanError, Planner};
use steward_reasoner::state::State;
use steward_reasoner::translate::{Program, translate};

pub struct Focused {
    pub kept: BTreeSet<Term>,
    pub description: Arc<Description>,
    pub program: Arc<Program>,
    pub planner: Planner,
    pub closer: Closer,
    pub progressor: Progressor,
    /// The goal of each order added to the planner, by order id.
    pub goals: HashMap<u64, GoalId>,
}

impl Focused {
    /// The domain narrowed to `kept`, its closer and progressor grounded by `deadline`
    /// (or [`PlanError::OutOfTime`]).
    pub fn new(
        d: &Description,
        kept: BTreeSet<Term>,
        deadline: Deadline,
    ) -> Result<Focused, PlanError> {
        let narrowed = narrow(d, &kept, &State::new()).description;
        let program = translate(&narrowed);
        Ok(Focused {
            planner: Planner::new(&narrowed, &program)?,
            closer: Closer::within(&narrowed, &program, deadline)?,
            progressor: Progressor::within(&program, deadline)?,
            kept,
            description: Arc::new(narrowed),
            program: Arc::new(program),
            goals: HashMap::new(),
        })
    }

    /// Whether a grounding given up on took a control: the planner, the closer or the
    /// progressor cannot reason again, and the domain is made anew when next asked for.
    pub fn is_spent(&self) -> bool {
        self.planner.is_spent() || self.closer.is_spent() || self.progressor.is_spent()
    }

    /// A key naming the kept things, for the validator.
    pub fn key(&self) -> String {
        self.kept
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// The roles of fluents that say something of one thing alone: where it is or is
/// believed, how far it is, whether it was searched for or found, where it was taken
/// from. A thing the state knows only such things of, and that no carrier of the robot
/// holds, changes no plan about other things.
const OF_ONE_THING: [FluentRole; 9] = [
    FluentRole::Located,
    FluentRole::BelievedAt,
    FluentRole::Distance,
    FluentRole::BelievedDistance,
    FluentRole::Searched,
    FluentRole::NeedsSearch,
    FluentRole::Found,
    FluentRole::Holding,
    FluentRole::FetchedFrom,
];

/// The objects a plan for `goal` from `state` reasons about: what the goal is about (as
/// [`needed`] finds it), and of what the state knows, all but the things seen on the way
/// and nowhere near the robot (on furniture, not in its gripper or basket), so that a
/// replan after a look that saw a few things on a table reuses the grounding it had.
/// Anything else the state mentions is kept, whatever it is.
pub fn plan_kept(d: &Description, roles: &Roles, goal: &Goal, state: &State) -> BTreeSet<Term> {
    let all = needed(d, goal, state);
    // Every object the goal may mean, and not only those alike left in for it: a fruit
    // seen far off is still one the goal may take.
    let for_goal = meant(d, goal);
    let defaults = State::initial_shared(d);
    let robot_at = state.get(&roles.robot_at()).cloned();
    let held = |v: &Term| roles.is_carrier(&v.to_string());
    let mentions = |t: &Term, x: &Term| t == x || t.args().iter().any(|a| a == x);
    // What the state says of one thing alone, far from the robot: where it lies or is
    // believed to, how far it is, that it was searched for.
    let alone = |c: &Term, v: &Term, x: &Term| {
        c.args().first() == Some(x)
            && OF_ONE_THING.iter().any(|r| roles.plays(c, *r))
            && !c.args().iter().skip(1).any(|a| held(a) || mentions(a, x))
            && !held(v)
            && !mentions(v, x)
    };
    // What the laws derive (statically determined fluents) follows from the rest of the
    // state and the defaults: it ties a thing to nothing of its own ("a fruit no one has
    // hinted at may be on any furniture not searched" holds of every fruit).
    let derived = |c: &Term| {
        c.name()
            .and_then(|n| d.constant(n, c.args().len()))
            .is_some_and(|k| k.kind == ConstKind::SdFluent)
    };
    let news: Vec<(&Term, &Term, bool)> = state
        .values_beyond(&defaults)
        .map(|(c, v)| (c, v, false))
        .chain(
            state
                .exclusions_beyond(&defaults)
                .map(|(c, v)| (c, v, true)),
        )
        .filter(|(c, _, _)| !derived(c))
        .collect();
    let tied = |x: &Term| {
        robot_at.as_ref() == Some(x)
            || news.iter().any(|(c, v, excluded)| {
                (mentions(c, x) || mentions(v, x))
                    // "Not in the gripper" ties it to nothing.
                    && !(*excluded && roles.plays(c, FluentRole::Located))
                    && !alone(c, v, x)
            })
    };
    all.into_iter()
        .filter(|x| for_goal.contains(x) || tied(x))
        .collect()
}

/// A few focused domains, the most recently used kept.
pub struct Cache {
    entries: Vec<Focused>,
    capacity: usize,
}

impl Cache {
    pub fn new(capacity: usize) -> Cache {
        Cache {
            entries: Vec::new(),
            capacity: capacity.max(1),
        }
    }

    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// The domain was made again with new objects (things or people the robot saw):
    /// each focused domain whose program is the same in the new domain is kept, its
    /// grounding good as it is (a thing seen on the way that none of them keeps changes
    /// none of them); the others go.
    pub fn redescribed(&mut self, d: &Description) {
        self.entries.retain_mut(|e| {
            let narrowed = narrow(d, &e.kept, &State::new()).description;
            let program = translate(&narrowed);
            let same = program.text() == e.program.text();
            if same {
                e.description = Arc::new(narrowed);
            }
            same
        });
    }

    /// The order's goal has changed: each focused domain adds it again when asked.
    pub fn forget_goal(&mut self, order: u64) {
        for e in &mut self.entries {
            e.goals.remove(&order);
        }
    }

    /// The focused domain keeping exactly `kept`, made if need be, within `deadline`.
    pub fn get(
        &mut self,
        d: &Description,
        kept: &BTreeSet<Term>,
        deadline: Deadline,
    ) -> Result<&mut Focused, PlanError> {
        // One whose grounding was given up on is made again.
        self.entries.retain(|e| !e.is_spent());
        let pos = match self.entries.iter().position(|e| &e.kept == kept) {
            Some(p) => p,
            None => {
                if self.entries.len() >= self.capacity {
                    self.entries.remove(0);
                }
                self.entries.push(Focused::new(d, kept.clone(), deadline)?);
                self.entries.len() - 1
            }
        };
        let e = self.entries.remove(pos);
        self.entries.push(e);
        Ok(self.entries.last_mut().expect("just pushed"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use steward_core::home::Home;
    use steward_reasoner::domain::serve_drink;

    fn fact(state: &mut State, fluent: &str, args: &[&str], value: &str) {
        let args = args.iter().map(|a| Term::sym(*a)).collect();
        state.set(Term::app(fluent, args), Term::sym(value));
    }

    /// Guards the replan after a look that saw things on the way: a coke seen on a
    /// table is no part of a plan for a pepsi (its grounding is the one the plan had),
    /// but a coke in the gripper is (it must be put away first), and so is the pepsi.
    #[test]
    fn a_thing_seen_on_the_way_is_left_out_and_one_held_is_kept() {
        let d = serve_drink(&Home::paper(), None).unwrap();
        let roles = Roles::of(&d).unwrap();
        let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
        let mut s = State::initial(&d);
        fact(&mut s, "roboloc", &[], "alice");
        let plain = plan_kept(&d, &roles, &goal, &s);
        fact(&mut s, "objloc", &["coke1"], "endtable1");
        fact(&mut s, "believeobjloc", &["coke1", "endtable1"], "true");
        fact(&mut s, "believedistance", &["coke1", "distgoto"], "true");
        let seen = plan_kept(&d, &roles, &goal, &s);
        assert_eq!(
            seen, plain,
            "a coke on the end table changed the plan's things"
        );
        assert!(seen.contains(&Term::sym("pepsi1")) && seen.contains(&Term::sym("alice")));
        fact(&mut s, "objloc", &["coke1"], "gripper");
        fact(&mut s, "believeobjloc", &["coke1", "gripper"], "true");
        let held = plan_kept(&d, &roles, &goal, &s);
        assert!(held.contains(&Term::sym("coke1")), "{held:?}");
    }

    /// Guards the planning timeouts of the GPSR searches: after a look that saw no
    /// fruit, every thing not seen is "not on the kitchen counter", and the laws then
    /// derive `candidate(X, F)` of every thing of the home. Those derived values tied
    /// every thing to the plan, which grounded the whole home again at each replan (3
    /// to 8 s a plan where 1 s did).
    #[test]
    fn what_the_laws_derive_of_a_thing_does_not_keep_it() {
        let d = serve_drink(&Home::paper(), None).unwrap();
        let roles = Roles::of(&d).unwrap();
        let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
        let mut s = State::initial(&d);
        fact(&mut s, "roboloc", &[], "endtable1");
        let plain = plan_kept(&d, &roles, &goal, &s);
        s.exclude(
            Term::app("objloc", vec![Term::sym("coke1")]),
            Term::sym("endtable1"),
        );
        fact(&mut s, "searched", &["coke1", "endtable1"], "true");
        fact(&mut s, "exhausted", &["coke1"], "true");
        fact(&mut s, "candidate", &["coke1", "diningtable1"], "true");
        let derived = plan_kept(&d, &roles, &goal, &s);
        assert!(!derived.contains(&Term::sym("coke1")), "{derived:?}");
        assert_eq!(derived, plain);
    }
}
