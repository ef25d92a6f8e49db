//! Focus: planning with only the objects that matter. A domain names sorts under
//! `:- focus` (the serve-drink domain names `thing`); for a goal and a state, the
//! objects of those sorts that the goal is about, or that the state knows something of
//! beyond the domain's initial defaults, are kept, and the others left out of the
//! grounding. In a home with fifty kinds of drink, a plan for a pepsi grounds one.
//!
//! Leaving an object out is safe when nothing about it is known, or only what it is not:
//! it then behaves like every other unknown object, and no plan for the goal needs to
//! touch it.

use crate::asp::Term;
use crate::bc::model::{Description, Lit, SortId};
use crate::goal::{Goal, GoalLit};
use crate::state::State;
use std::collections::BTreeSet;

/// A description narrowed to a goal and a state.
#[derive(Debug, Clone)]
pub struct Focused {
    pub description: Description,
    pub state: State,
    /// The objects of the focus sorts that were kept, in order.
    pub kept: Vec<Term>,
    /// How many objects were left out.
    pub dropped: usize,
}

/// The objects of the focus sorts a plan for `goal` from `state` needs, and the
/// description and state without the others.
pub fn focus(d: &Description, goal: &Goal, state: &State) -> Focused {
    if d.focus.is_empty() {
        return Focused {
            description: d.clone(),
            state: state.clone(),
            kept: vec![],
            dropped: 0,
        };
    }
    let subtree: BTreeSet<SortId> = (0..d.sorts.len())
        .filter(|&s| d.focus.iter().any(|&f| d.is_subsort(s, f)))
        .collect();
    let in_focus: BTreeSet<Term> = d.focus.iter().flat_map(|&f| d.objects(f)).collect();
    let mut keep = BTreeSet::new();
    let alike = Alike::of(d);
    let known = mentioned_in(d, state, &[]);
    // What the goal names: its sorts, and any object it mentions.
    for r in &goal.rules {
        // How many objects of a sort a rule may need at once ("a fruit and a banana").
        let wanted = |sort: SortId| {
            r.body
                .iter()
                .filter(|l| match l {
                    GoalLit::Sort {
                        sort: s,
                        negated: false,
                        ..
                    } => d.is_subsort(*s, sort) || d.is_subsort(sort, *s),
                    _ => false,
                })
                .count()
                .max(1)
        };
        for l in &r.body {
            match l {
                GoalLit::Sort { sort, .. } if subtree.contains(sort) => {
                    keep.extend(alike.representatives(unmet(d, *sort), &known, wanted(*sort)))
                }
                GoalLit::Fluent { holds, .. } => {
                    for t in holds.args.iter().chain(std::iter::once(&holds.value)) {
                        mentioned(t, &in_focus, &mut keep);
                    }
                }
                _ => {}
            }
        }
    }
    // What the state knows beyond the defaults.
    keep.extend(mentioned_in(d, state, &[]));
    narrow(d, &keep, state)
}

/// The objects a goal may mean: those of the sorts it names (as [`unmet`] gives them)
/// and those it mentions, before objects alike are left out for one of them.
pub fn meant(d: &Description, goal: &Goal) -> BTreeSet<Term> {
    let subtree: BTreeSet<SortId> = (0..d.sorts.len())
        .filter(|&s| d.focus.iter().any(|&f| d.is_subsort(s, f)))
        .collect();
    let in_focus: BTreeSet<Term> = d.focus.iter().flat_map(|&f| d.objects(f)).collect();
    let mut out = BTreeSet::new();
    for l in goal.rules.iter().flat_map(|r| &r.body) {
        match l {
            GoalLit::Sort { sort, .. } if subtree.contains(sort) => out.extend(unmet(d, *sort)),
            GoalLit::Fluent { holds, .. } => {
                for t in holds.args.iter().chain(std::iter::once(&holds.value)) {
                    mentioned(t, &in_focus, &mut out);
                }
            }
            _ => {}
        }
    }
    out
}

/// Which objects the laws cannot tell apart: those in the same sorts of the ones the
/// laws speak of (the sort of a constant's argument or value, of a law's variable),
/// and named by no law. Of objects alike that the state knows nothing of, a plan needs
/// only as many as its goal asks for: "a fruit" is any of eight fruits, unseen and
/// untold, and a plan for one of them is a plan for each (the look for it sees every
/// fruit there; one seen is known, and kept). Eight alike make the search prove eight
/// times over that no shorter plan exists.
struct Alike {
    /// The sorts the laws speak of, each with its objects.
    spoken: Vec<BTreeSet<Term>>,
    /// The objects a law names.
    named: BTreeSet<Term>,
}

impl Alike {
    fn of(d: &Description) -> Alike {
        let mut sorts: BTreeSet<SortId> = BTreeSet::new();
        for c in &d.constants {
            sorts.extend(c.args.iter().copied());
            sorts.insert(c.value);
        }
        sorts.extend(d.variables.values().map(|(s, _)| *s));
        let mut named = BTreeSet::new();
        let in_focus: BTreeSet<Term> = d.focus.iter().flat_map(|&f| d.objects(f)).collect();
        let mut name = |t: &Term| mentioned(t, &in_focus, &mut named);
        let mut lit = |l: &Lit| match l {
            Lit::Holds(h) => {
                h.args.iter().for_each(&mut name);
                name(&h.value);
            }
            Lit::Compare(_, a, b) => {
                name(a);
                name(b);
            }
        };
        for law in &d.laws {
            sorts.extend(law.vars.values().copied());
            sorts.extend(law.guards.iter().map(|(_, s)| *s));
            if let Some(h) = &law.head {
                lit(&Lit::Holds(h.clone()));
            }
            law.body
                .iter()
                .chain(&law.ifcons)
                .chain(&law.after)
                .for_each(&mut lit);
        }
        for c in &d.initial {
            sorts.extend(c.vars.values().copied());
            sorts.extend(c.guards.iter().map(|(_, s)| *s));
            c.lits.iter().for_each(&mut lit);
        }
        let spoken = sorts
            .into_iter()
            .map(|s| d.objects(s).into_iter().collect())
            .collect();
        Alike { spoken, named }
    }

    /// Of `objects`: those `known` (which the state keeps anyway) and those a law names
    /// left to the caller; of the rest, the first `wanted` of each set alike.
    fn representatives(
        &self,
        objects: Vec<Term>,
        known: &BTreeSet<Term>,
        wanted: usize,
    ) -> Vec<Term> {
        let mut taken: Vec<(Vec<bool>, usize)> = Vec::new();
        let mut out = Vec::new();
        for o in objects {
            if known.contains(&o) || self.named.contains(&o) {
                out.push(o);
                continue;
            }
            let key: Vec<bool> = self.spoken.iter().map(|s| s.contains(&o)).collect();
            match taken.iter_mut().find(|(k, _)| *k == key) {
                Some((_, n)) if *n >= wanted => {}
                Some((_, n)) => {
                    *n += 1;
                    out.push(o);
                }
                None => {
                    taken.push((key, 1));
                    out.push(o);
                }
            }
        }
        out
    }
}

/// The objects of a sort a goal may mean when it names the sort: all of them, or, for a
/// sort with guests (`person >> guest`: people not yet met, of whom a described person
/// may be one), only those. The others it may mean are kept when the state knows of
/// them.
fn unmet(d: &Description, sort: SortId) -> Vec<Term> {
    let guest = d
        .sorts
        .iter()
        .position(|s| s.name == GUEST)
        .filter(|&g| d.is_subsort(g, sort));
    match guest {
        Some(g) => d.objects(g),
        None => d.objects(sort),
    }
}

/// The sort of the people the robot has not met, which the GPSR laws declare.
pub const GUEST: &str = "guest";

/// The objects of the focus sorts a goal and a state are about: what [`focus`] keeps.
pub fn needed(d: &Description, goal: &Goal, state: &State) -> BTreeSet<Term> {
    focus(d, goal, state).kept.into_iter().collect()
}

/// The objects of the focus sorts that a state knows something of beyond the defaults,
/// or that `terms` mention.
pub fn mentioned_in(d: &Description, state: &State, terms: &[&Term]) -> BTreeSet<Term> {
    let in_focus: BTreeSet<Term> = d.focus.iter().flat_map(|&f| d.objects(f)).collect();
    let mut keep = BTreeSet::new();
    let defaults = State::initial_shared(d);
    // Only what holds of an object keeps it: that it is not so (a person seen is not
    // wearing any of forty other garments) leaves it like every object not kept, which
    // no plan can make so either.
    for (c, v) in state.values_beyond(&defaults) {
        if v.name() == Some("false") {
            continue;
        }
        mentioned(c, &in_focus, &mut keep);
        mentioned(v, &in_focus, &mut keep);
    }
    for (c, v) in state.exclusions() {
        mentioned(c, &in_focus, &mut keep);
        mentioned(v, &in_focus, &mut keep);
    }
    for t in terms {
        mentioned(t, &in_focus, &mut keep);
    }
    keep
}

/// The description keeping only `keep` of the objects of its focus sorts, and the state
/// without what mentions the others.
pub fn narrow(d: &Description, keep: &BTreeSet<Term>, state: &State) -> Focused {
    if d.focus.is_empty() {
        return Focused {
            description: d.clone(),
            state: state.clone(),
            kept: vec![],
            dropped: 0,
        };
    }
    let subtree: BTreeSet<SortId> = (0..d.sorts.len())
        .filter(|&s| d.focus.iter().any(|&f| d.is_subsort(s, f)))
        .collect();
    let in_focus: BTreeSet<Term> = d.focus.iter().flat_map(|&f| d.objects(f)).collect();
    let mut description = d.clone();
    for s in &subtree {
        description.sorts[*s].objects.retain(|o| keep.contains(o));
    }
    let dropped = in_focus.iter().filter(|o| !keep.contains(*o)).count();
    let dropped_objects: std::collections::HashSet<&Term> =
        in_focus.iter().filter(|o| !keep.contains(*o)).collect();
    let drops = |t: &Term| {
        let mut found = false;
        visit(t, &mut |x| found |= dropped_objects.contains(x));
        found
    };
    let narrowed = State::from_parts(
        state
            .values()
            .filter(|(c, v)| !drops(c) && !drops(v))
            .map(|(c, v)| (c.clone(), v.clone())),
        state
            .exclusions()
            .filter(|(c, v)| !drops(c) && !drops(v))
            .cloned(),
    );
    let kept = d
        .focus
        .iter()
        .flat_map(|&f| d.objects(f))
        .filter(|o| keep.contains(o))
        .collect();
    Focused {
        description,
        state: narrowed,
        kept,
        dropped,
    }
}

fn mentioned(t: &Term, in_focus: &BTreeSet<Term>, keep: &mut BTreeSet<Term>) {
    visit(t, &mut |x| {
        if in_focus.contains(x) {
            keep.insert(x.clone());
        }
    });
}

fn visit(t: &Term, f: &mut dyn FnMut(&Term)) {
    f(t);
    for a in t.args() {
        visit(a, f);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::serve_drink;
    use crate::home::Home;

    #[test]
    fn a_pepsi_goal_keeps_the_pepsi_and_what_the_robot_knows() {
        let d = serve_drink(&Home::paper(), None).unwrap();
        let goal = Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
        let mut s = State::initial(&d);
        s.set(Term::sym("roboloc"), Term::sym("alice"));
        let f = focus(&d, &goal, &s);
        // The pepsi, and Alice: Bob is no part of it.
        assert_eq!(f.kept, vec![Term::sym("pepsi1"), Term::sym("alice")]);
        assert_eq!(f.dropped, 5);
        // The robot holds a coke in its gripper: the coke matters now.
        s.set(
            Term::app("objloc", vec![Term::sym("coke1")]),
            Term::sym("gripper"),
        );
        let f = focus(&d, &goal, &s);
        assert_eq!(
            f.kept,
            vec![Term::sym("pepsi1"), Term::sym("coke1"), Term::sym("alice")]
        );
        assert!(
            f.state
                .values()
                .all(|(c, _)| !c.to_string().contains("water1"))
        );
    }

    /// Guards the planning timeouts of "find a fruit": of the drinks the robot knows
    /// nothing of, a plan for "a drink" keeps one (a plan for one is a plan for each),
    /// two for a goal that wants two, and every drink the state knows something of.
    #[test]
    fn of_drinks_alike_and_unknown_a_goal_for_a_drink_keeps_one() {
        let d = serve_drink(&Home::paper(), None).unwrap();
        let drinks = d.objects(d.sort("drink").unwrap());
        assert!(drinks.len() > 2, "{drinks:?}");
        let goal = Goal::parse("obtained(O,alice), drink(O)", &d).unwrap();
        let mut s = State::initial(&d);
        let f = focus(&d, &goal, &s);
        assert_eq!(f.kept, vec![drinks[0].clone(), Term::sym("alice")]);
        assert_eq!(meant(&d, &goal).len(), drinks.len() + 1);
        let two = Goal::parse(
            "obtained(O1,alice), obtained(O2,alice), drink(O1), drink(O2), O1 != O2",
            &d,
        )
        .unwrap();
        assert_eq!(
            focus(&d, &two, &s).kept,
            vec![drinks[0].clone(), drinks[1].clone(), Term::sym("alice")]
        );
        // The robot saw the last drink on a table: it is kept beside one unknown.
        let seen = drinks.last().unwrap().clone();
        s.set(
            Term::app("believeobjloc", vec![seen.clone(), Term::sym("endtable1")]),
            Term::sym("true"),
        );
        let f = focus(&d, &goal, &s);
        assert_eq!(f.kept, vec![drinks[0].clone(), seen, Term::sym("alice")]);
    }
}
