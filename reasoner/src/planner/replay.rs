//! A plan is checked before it is believed: replayed from the initial state at exactly
//! its length, one action at a time on a grounding of one step of its own, and its goal
//! evaluated over the replayed states (`goal::holds`). Neither check shares anything
//! with the search that found the plan but the laws, so a plan that a fault of the
//! search (a step grounded ahead and not switched off, a condition met past the end)
//! makes wrong is caught here and reported as the bug it is, never executed.

use super::{Deadline, Plan, PlanError, Target, action_term, atom_literal, externals, new_control};
use crate::asp::ClingoTerm;
use crate::asp::Term;
use crate::bc::model::Description;
use crate::goal::holds::Run;
use crate::robot::ActionCall;
use crate::state::{State, show};
use crate::translate::BEYOND;
use clingo::{Control, ShowType, SolveMode, SolverLiteral, Symbol, TruthValue};
use std::collections::HashMap;

/// The part that pins the state after the step: `next(C,V)` on means `C` has value `V`
/// at step 1. It shows the rigid constants, which a plan's states do not hold.
const REPLAY_PART: &str = "#program replay.\n\
    #external next(C,V) : fl_value(C,V).\n\
    :- next(C,V), not h(C,V,1).\n\
    #show r/2.\n";

/// One step of the domain grounded once, on which each step of a plan is replayed.
pub(crate) struct Replayer {
    ctl: Option<Control>,
    init: HashMap<(Term, Term), SolverLiteral>,
    next: HashMap<(Term, Term), SolverLiteral>,
    planned: HashMap<Term, SolverLiteral>,
    assigned: Vec<SolverLiteral>,
    /// `beyond(1)`: on to solve the base part alone.
    beyond: SolverLiteral,
    rigid: Option<State>,
}

/// What one step of a plan does in the laws.
enum Stepped {
    /// The action leads from the state before to the state after.
    Valid,
    /// It leads elsewhere: one state the laws allow after it, and the rigid values.
    Elsewhere(State),
    /// It cannot be done at all in the state before.
    Impossible,
}

impl Replayer {
    /// A replayer for the program text of a translated domain, grounded within
    /// `deadline`.
    pub(crate) fn new(program: &str, deadline: Deadline) -> Result<Replayer, PlanError> {
        let mut ctl = new_control(&[])?;
        super::add_text(&mut ctl, "base", program)?;
        super::add_text(&mut ctl, "replay", REPLAY_PART)?;
        let one = Symbol::create_number(1);
        let parts = [("base", vec![]), ("step", vec![one]), ("replay", vec![])];
        let mut ctl = Some(ctl);
        super::ground_within(&mut ctl, &parts, deadline)?;
        let mut ctl =
            ctl.ok_or_else(|| PlanError::Clingo("the replay's control was lost".into()))?;
        let init = externals(&ctl, "init")?;
        let next = externals(&ctl, "next")?;
        let planned = externals(&ctl, "planned")?
            .into_iter()
            .map(|((a, _), l)| (a, l))
            .collect();
        let fixing = {
            let _lock = super::clingo_lock();
            Symbol::create_id("fixing", true)?
        };
        let fixing = atom_literal(&ctl, fixing)?
            .ok_or_else(|| PlanError::Clingo("fixing was not grounded".into()))?;
        ctl.assign_external(fixing, TruthValue::True)?;
        let beyond = super::query_literal(&ctl, BEYOND, 1)?;
        Ok(Replayer {
            ctl: Some(ctl),
            init,
            next,
            planned,
            assigned: Vec::new(),
            beyond,
            rigid: None,
        })
    }

    /// Checks a plan for `target` found from `initial`: its first state is the initial
    /// one in some world, each action leads from its state to the next, and the target
    /// holds at its end. The error says which condition failed at which step.
    pub(crate) fn check(
        &mut self,
        d: &Description,
        target: &Target,
        initial: &State,
        plan: &Plan,
    ) -> Result<(), PlanError> {
        let unsound = |why: String| PlanError::Unsound {
            target: target.name(),
            why,
        };
        let Some(first) = plan.states.first() else {
            return Err(unsound("the plan has no states".into()));
        };
        if plan.states.len() != plan.actions.len() + 1 {
            return Err(unsound(format!(
                "the plan has {} states for {} steps",
                plan.states.len(),
                plan.actions.len()
            )));
        }
        if let Some(why) = departure(initial, first) {
            return Err(unsound(why));
        }
        for (k, actions) in plan.actions.iter().enumerate() {
            let (before, after) = (&plan.states[k], &plan.states[k + 1]);
            match self.step(before, actions, Some(after))? {
                Stepped::Valid => {}
                Stepped::Elsewhere(laws) => {
                    return Err(unsound(format!(
                        "step {k} ({}) does not lead to the plan's state {}: {}",
                        names(actions),
                        k + 1,
                        differences(after, &laws)
                    )));
                }
                Stepped::Impossible => {
                    return Err(unsound(format!(
                        "step {k} ({}) cannot be done in the plan's state {k}",
                        names(actions)
                    )));
                }
            }
        }
        let rigid = match self.rigid.clone() {
            Some(r) => r,
            None => {
                let r = self.rigid(first)?;
                self.rigid = Some(r.clone());
                r
            }
        };
        let run = Run {
            description: d,
            states: &plan.states,
            actions: &plan.actions,
            rigid: &rigid,
        };
        target.holds_in(&run).map_err(|u| unsound(u.0))
    }

    /// Replays one step: from `before`, do `actions`; with `after`, require it.
    fn step(
        &mut self,
        before: &State,
        actions: &[ActionCall],
        after: Option<&State>,
    ) -> Result<Stepped, PlanError> {
        let mut want = Vec::new();
        for (c, v) in before.values() {
            let lit = self.init.get(&(c.clone(), v.clone())).copied();
            want.push(lit.ok_or_else(|| PlanError::UnknownFluent(show(c, v)))?);
        }
        for a in actions {
            let lit = self.planned.get(&action_term(a)).copied();
            want.push(lit.ok_or_else(|| PlanError::UnknownFluent(format!("the action {a}")))?);
        }
        let pinned = want.len();
        if let Some(after) = after {
            for (c, v) in after.values() {
                let lit = self.next.get(&(c.clone(), v.clone())).copied();
                want.push(lit.ok_or_else(|| PlanError::UnknownFluent(show(c, v)))?);
            }
        }
        if self.solve_with(&want, true)?.is_some() {
            return Ok(Stepped::Valid);
        }
        // Why not: the step without the state after it pinned.
        Ok(match self.solve_with(&want[..pinned], true)? {
            Some(atoms) => Stepped::Elsewhere(values_at(&atoms, 1)),
            None => Stepped::Impossible,
        })
    }

    /// The values of the rigid constants, which the base part decides: solved with the
    /// step switched off, so that a state that admits no step still has them.
    fn rigid(&mut self, state: &State) -> Result<State, PlanError> {
        let mut want = Vec::new();
        for (c, v) in state.values() {
            want.extend(self.init.get(&(c.clone(), v.clone())).copied());
        }
        Ok(self
            .solve_with(&want, false)?
            .map(|a| rigid_values(&a))
            .unwrap_or_default())
    }

    /// Solves with exactly the externals `want` on, and step 1 on or off (`beyond(1)`);
    /// the shown atoms of a model, if any.
    fn solve_with(
        &mut self,
        want: &[SolverLiteral],
        step_on: bool,
    ) -> Result<Option<Vec<Symbol>>, PlanError> {
        let mut ctl = self
            .ctl
            .take()
            .ok_or_else(|| PlanError::Clingo("an earlier replay failed".into()))?;
        let off = if step_on {
            TruthValue::False
        } else {
            TruthValue::True
        };
        ctl.assign_external(self.beyond, off)?;
        for l in std::mem::take(&mut self.assigned) {
            ctl.assign_external(l, TruthValue::False)?;
        }
        for l in want {
            ctl.assign_external(*l, TruthValue::True)?;
        }
        self.assigned = want.to_vec();
        let mut handle = super::start_solve(ctl, SolveMode::YIELD)?;
        let atoms = match handle.model()? {
            Some(m) => Some(m.symbols(ShowType::SHOWN)?),
            None => None,
        };
        self.ctl = Some(handle.close()?);
        Ok(atoms)
    }
}

/// Where the plan's first state departs from the initial state it was asked from.
fn departure(initial: &State, first: &State) -> Option<String> {
    for (c, v) in initial.values() {
        if first.get(c) != Some(v) {
            let had = first.get(c).map_or("no value".to_string(), |w| show(c, w));
            return Some(format!(
                "the plan starts from {had}, where the initial state has {}",
                show(c, v)
            ));
        }
    }
    for (c, v) in initial.exclusions() {
        if first.get(c) == Some(v) {
            return Some(format!(
                "the plan starts from {}, which the initial state excludes",
                show(c, v)
            ));
        }
    }
    None
}

/// The first few values in which the plan's state and the laws' one differ.
fn differences(plan: &State, laws: &State) -> String {
    let mut out = Vec::new();
    for (c, v) in plan.values() {
        match laws.get(c) {
            Some(w) if w == v => {}
            Some(w) => out.push(format!(
                "the plan has {}, the laws {}",
                show(c, v),
                show(c, w)
            )),
            None => out.push(format!("the plan has {}, the laws no value", show(c, v))),
        }
    }
    let n = out.len();
    out.truncate(3);
    if n > 3 {
        out.push(format!("and {} more", n - 3));
    }
    out.join("; ")
}

fn names(actions: &[ActionCall]) -> String {
    if actions.is_empty() {
        return "no action".into();
    }
    let names: Vec<String> = actions.iter().map(ToString::to_string).collect();
    names.join(", ")
}

/// The `h(C,V,step)` atoms of a model as a state.
fn values_at(atoms: &[Symbol], step: i64) -> State {
    let mut s = State::new();
    for a in atoms {
        if let Some(Term::Fn(p, args)) = Term::from_symbol(*a)
            && p == "h"
            && let [c, v, Term::Int(k)] = args.as_slice()
            && *k == step
        {
            s.set(c.clone(), v.clone());
        }
    }
    s
}

/// The `r(C,V)` atoms of a model as a state of the rigid constants.
fn rigid_values(atoms: &[Symbol]) -> State {
    let mut s = State::new();
    for a in atoms {
        if let Some(Term::Fn(p, args)) = Term::from_symbol(*a)
            && p == "r"
            && let [c, v] = args.as_slice()
        {
            s.set(c.clone(), v.clone());
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{Limits, Outcome, Planner};
    use crate::translate::translate;
    use std::path::Path;

    fn blocks() -> Description {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/blocks.bc");
        crate::bc::load(&path).unwrap()
    }

    /// The Sussman plan, the query it is for, and a replayer of the domain.
    fn sussman() -> (Description, Target, Plan, Replayer) {
        let d = blocks();
        let q = d.query("sussman").unwrap().clone();
        let program = translate(&d);
        let (mut p, g) = Planner::for_target(&d, &program, q.clone()).unwrap();
        let Outcome::Plan(plan) = p.plan(g, &State::new(), &Limits::default()).unwrap() else {
            panic!("no plan")
        };
        let replayer = Replayer::new(&program.text(), Deadline::NEVER).unwrap();
        (d, Target::Query(q), plan, replayer)
    }

    fn why(e: PlanError) -> String {
        match e {
            PlanError::Unsound { why, .. } => why,
            other => panic!("expected an unsound plan, got {other}"),
        }
    }

    #[test]
    fn a_plan_the_planner_found_replays() {
        let (d, target, plan, mut r) = sussman();
        r.check(&d, &target, &State::new(), &plan).unwrap();
    }

    #[test]
    fn a_plan_cut_short_reaches_its_states_but_not_its_goal() {
        let (d, target, mut plan, mut r) = sussman();
        plan.actions.truncate(2);
        plan.states.truncate(3);
        let why = why(r.check(&d, &target, &State::new(), &plan).unwrap_err());
        assert!(why.contains("does not hold at step 2"), "{why}");
    }

    #[test]
    fn an_action_taken_out_breaks_the_step_it_was_in() {
        let (d, target, mut plan, mut r) = sussman();
        plan.actions[0].clear();
        let why = why(r.check(&d, &target, &State::new(), &plan).unwrap_err());
        assert!(why.starts_with("step 0 (no action) does not lead"), "{why}");
        assert!(why.contains("on(c)"), "{why}");
    }

    #[test]
    fn an_action_that_cannot_be_done_is_named() {
        let (d, target, mut plan, mut r) = sussman();
        // a is under c at the start: it cannot be moved.
        plan.actions[0] = vec![ActionCall::new("move", ["a", "b"])];
        let why = why(r.check(&d, &target, &State::new(), &plan).unwrap_err());
        assert_eq!(
            why,
            "step 0 (move(a,b)) cannot be done in the plan's state 0"
        );
    }

    #[test]
    fn a_plan_from_another_state_than_asked_is_refused() {
        let (d, target, plan, mut r) = sussman();
        let mut asked = State::new();
        asked.set(Term::app("on", vec![Term::sym("d")]), Term::sym("a"));
        let why = why(r.check(&d, &target, &asked, &plan).unwrap_err());
        assert!(why.contains("where the initial state has on(d)=a"), "{why}");
    }

    #[test]
    fn a_goal_that_the_plan_does_not_reach_names_its_condition() {
        let home = crate::home::Home::paper();
        let d = crate::domain::serve_drink(&home, None).unwrap();
        let goal = crate::goal::Goal::parse("obtained(O,alice), pepsi(O)", &d).unwrap();
        let program = translate(&d);
        let (mut p, g) = Planner::for_target(&d, &program, goal.clone()).unwrap();
        let mut start = State::initial(&d);
        start.set(Term::sym("roboloc"), Term::sym(home.robot.start.clone()));
        let Outcome::Plan(mut plan) = p.plan(g, &start, &Limits::default()).unwrap() else {
            panic!("no plan")
        };
        plan.actions.pop();
        plan.states.pop();
        let mut r = Replayer::new(&program.text(), Deadline::NEVER).unwrap();
        let why = why(r.check(&d, &Target::Goal(goal), &start, &plan).unwrap_err());
        assert!(
            why.starts_with(
                "goal 1 does not hold after 10 steps: obtained(O,alice) at the end is not met"
            ),
            "{why}"
        );
    }
}
