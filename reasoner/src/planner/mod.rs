//! Shortest plans with clingo's multi-shot solving: one `Control` for a planning
//! problem, `step(t)` grounded one horizon at a time and `query(t)` switched on for the
//! newest only, until the goal holds, so the first plan found is a shortest one.
//!
//! The initial state is given through the externals `init/2` and `initnot/2`, so a
//! planner can plan again from another state (a replan) on the grounding it has.

use crate::asp::Term;
use crate::bc::model::{ConstKind, Description};
use crate::state::{State, show};
use crate::translate::{BEYOND, Block, Program, render_part};
use clingo::{Control, ShowType, SolveMode, SolverLiteral, Symbol, TruthValue};
use std::collections::HashMap;
use std::time::{Duration, Instant};

mod budget;
mod clingo_io;
mod outcome;
mod project;
mod replay;
mod target;

pub(crate) use budget::ground_within;
pub use budget::{ClingoGuard, Deadline, clingo_lock, grounding_abandoned};
pub use clingo_io::{action_term, externals};
pub(crate) use clingo_io::{atom_literal, query_literal, read_plan};
pub use outcome::{Limits, Outcome, Plan, PlanError, Stats};
pub use project::Projection;
pub use target::Target;
/// How many steps the planner grounds at once when it needs more.
const GROUND_AHEAD: u32 = 6;

/// The whole program text for a problem: the domain and a `check(t)` part.
pub fn program_text(program: &Program, check: &[Block]) -> String {
    let mut text = program.text();
    render_part(&mut text, "#program check(t).", check);
    text
}

/// Makes a clingo control that keeps its warnings to itself.
pub fn new_control(extra: &[&str]) -> Result<Control, PlanError> {
    let mut args = vec!["--warn=none".to_string()];
    args.extend(extra.iter().map(|s| s.to_string()));
    let _lock = clingo_lock();
    Ok(clingo::control(args)?)
}

/// Adds a program part's text to a control, under [`clingo_lock`].
pub(crate) fn add_text(ctl: &mut Control, name: &str, text: &str) -> Result<(), PlanError> {
    let _lock = clingo_lock();
    Ok(ctl.add(name, &[], text)?)
}

/// Starts a solve, under [`clingo_lock`] (only the start: the search runs free).
pub(crate) fn start_solve(ctl: Control, mode: SolveMode) -> Result<clingo::SolveHandle, PlanError> {
    let _lock = clingo_lock();
    Ok(ctl.solve(mode, &[])?)
}

/// The kind of each fluent constant by name and arity, for reading models.
pub(crate) fn kinds(d: &Description) -> HashMap<(String, usize), ConstKind> {
    d.constants
        .iter()
        .map(|c| ((c.name.clone(), c.args.len()), c.kind))
        .collect()
}

/// A goal added to a planner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct GoalId(usize);

struct GoalSlot {
    target: Target,
    part: String,
    query: String,
    refute: String,
    /// The literal of `query(t)` for each grounded step.
    queries: Vec<SolverLiteral>,
    /// The literal of `refute(t)` for each grounded step (goals only, not BC queries).
    refutes: Vec<Option<SolverLiteral>>,
    retired: bool,
    /// The goal has preferences (weak constraints): among the shortest plans, find the
    /// best.
    optimize: bool,
}

/// Planning on one clingo control for a domain: the steps are grounded once and kept,
/// goals are added as `check` parts of their own, and each plan search sets the initial
/// state through externals. A replan from a new state, or a plan for the next goal,
/// reuses the grounding.
pub struct Planner {
    description: Description,
    /// The program as clingo reads it, for the replayer's grounding.
    text: String,
    /// Checks each plan before it is returned; made at the first plan.
    replayer: Option<replay::Replayer>,
    ctl: Option<Control>,
    grounded: Option<u32>,
    init: HashMap<(Term, Term), SolverLiteral>,
    initnot: HashMap<(Term, Term), SolverLiteral>,
    goals: Vec<GoalSlot>,
    assigned: Vec<SolverLiteral>,
    kinds: HashMap<(String, usize), ConstKind>,
    fixing: Option<SolverLiteral>,
    planned: HashMap<(Term, u32), SolverLiteral>,
    /// The literal of `beyond(k)` for each grounded step `k` from 1 (index `k - 1`).
    beyond: Vec<SolverLiteral>,
}
impl Planner {
    /// A planner for a domain, with nothing grounded yet.
    pub fn new(d: &Description, program: &Program) -> Result<Planner, PlanError> {
        let text = program.text();
        let mut ctl = new_control(&[])?;
        add_text(&mut ctl, "base", &text)?;
        Ok(Planner {
            description: d.clone(),
            text,
            replayer: None,
            ctl: Some(ctl),
            grounded: None,
            init: HashMap::new(),
            initnot: HashMap::new(),
            goals: Vec::new(),
            assigned: Vec::new(),
            kinds: kinds(d),
            fixing: None,
            planned: HashMap::new(),
            beyond: Vec::new(),
        })
    }

    /// A planner for one goal or query.
    pub fn for_target(
        d: &Description,
        program: &Program,
        target: impl Into<Target>,
    ) -> Result<(Planner, GoalId), PlanError> {
        let mut p = Planner::new(d, program)?;
        let g = p.add(target)?;
        Ok((p, g))
    }

    /// Adds a goal or a query, in a `check` part of its own: goals added later share
    /// the steps grounded for earlier ones.
    pub fn add(&mut self, target: impl Into<Target>) -> Result<GoalId, PlanError> {
        let target = target.into();
        let tag = format!("g{}", self.goals.len());
        let check = target.check_part(&self.description, &tag);
        let part = format!("check_{tag}");
        let mut text = String::new();
        render_part(&mut text, &format!("#program {part}(t)."), &check);
        add_text(self.ctl()?, &part, &text)?;
        let id = GoalId(self.goals.len());
        self.goals.push(GoalSlot {
            target,
            part,
            query: format!("query_{tag}"),
            refute: format!("refute_{tag}"),
            queries: Vec::new(),
            refutes: Vec::new(),
            retired: false,
            optimize: check
                .iter()
                .flat_map(|b| &b.stmts)
                .any(|s| matches!(s, crate::translate::Stmt::Weak { .. })),
        });
        if let Some(k) = self.grounded {
            let part_name = self.goals[id.0].part.clone();
            for t in 0..=k {
                let parts = [(part_name.as_str(), vec![Symbol::create_number(t as i32)])];
                ground_within(&mut self.ctl, &parts, Deadline::NEVER)?;
                self.collect_goal(id.0, t)?;
            }
        }
        Ok(id)
    }

    /// Gives up a goal: its queries are released so clingo can drop what depends on
    /// them; its check part is grounded no further.
    pub fn retire(&mut self, goal: GoalId) -> Result<(), PlanError> {
        let mut lits = std::mem::take(&mut self.goals[goal.0].queries);
        lits.extend(
            std::mem::take(&mut self.goals[goal.0].refutes)
                .into_iter()
                .flatten(),
        );
        self.goals[goal.0].retired = true;
        let ctl = self.ctl()?;
        for l in lits {
            ctl.release_external(l)?;
        }
        Ok(())
    }

    /// The highest step grounded so far.
    pub fn horizon(&self) -> Option<u32> {
        self.grounded
    }

    fn ctl(&mut self) -> Result<&mut Control, PlanError> {
        self.ctl
            .as_mut()
            .ok_or_else(|| PlanError::Clingo("an earlier solve failed; make a new planner".into()))
    }

    /// Grounds up to step `t`, the base part first, with every live goal.
    pub fn ground_to(&mut self, t: u32) -> Result<(), PlanError> {
        self.ground_within(t, Deadline::NEVER)
    }

    /// Whether the planner has lost its control (a solve failed, or a grounding ran
    /// past its deadline and was abandoned): it cannot plan again, make a new one.
    pub fn is_spent(&self) -> bool {
        self.ctl.is_none()
    }

    /// Grounds up to step `t` within `deadline`; when the time runs out the planner is
    /// spent ([`Planner::is_spent`]), or unchanged if it ran out before grounding began.
    pub fn ground_within(&mut self, t: u32, deadline: Deadline) -> Result<(), PlanError> {
        if self.grounded.is_none() {
            let zero = Symbol::create_number(0);
            let mut parts = vec![("base", vec![])];
            for g in self.goals.iter().filter(|g| !g.retired) {
                parts.push((g.part.as_str(), vec![zero]));
            }
            ground_within(&mut self.ctl, &parts, deadline)?;
            let (init, initnot) = {
                let ctl = self.ctl()?;
                (externals(ctl, "init")?, externals(ctl, "initnot")?)
            };
            self.init = init;
            self.initnot = initnot;
            let fixing = {
                let _lock = clingo_lock();
                Symbol::create_id("fixing", true)?
            };
            self.fixing = atom_literal(self.ctl()?, fixing)?;
            self.grounded = Some(0);
            self.collect_queries(0)?;
        }
        let from = self.grounded.unwrap_or(0) + 1;
        if from <= t {
            // All the new steps in one call: grounding between solves is slow, grounding
            // several steps at once much less so.
            let mut parts = Vec::new();
            for k in from..=t {
                let n = Symbol::create_number(k as i32);
                parts.push(("step", vec![n]));
                for g in self.goals.iter().filter(|g| !g.retired) {
                    parts.push((g.part.as_str(), vec![n]));
                }
            }
            ground_within(&mut self.ctl, &parts, deadline)?;
            for k in from..=t {
                self.grounded = Some(k);
                self.collect_queries(k)?;
                let lit = query_literal(self.ctl()?, BEYOND, k)?;
                self.beyond.push(lit);
            }
            let planned = {
                let ctl = self.ctl()?;
                externals(ctl, "planned")?
            };
            for ((a, step), lit) in planned {
                if let Term::Int(n) = step {
                    self.planned.insert((a, n as u32), lit);
                }
            }
        }
        Ok(())
    }

    fn collect_queries(&mut self, t: u32) -> Result<(), PlanError> {
        for i in 0..self.goals.len() {
            if !self.goals[i].retired {
                self.collect_goal(i, t)?;
            }
        }
        Ok(())
    }

    fn collect_goal(&mut self, i: usize, t: u32) -> Result<(), PlanError> {
        let (query, refute) = (self.goals[i].query.clone(), self.goals[i].refute.clone());
        let q = query_literal(self.ctl()?, &query, t)?;
        let r = query_literal(self.ctl()?, &refute, t).ok();
        self.goals[i].queries.push(q);
        self.goals[i].refutes.push(r);
        Ok(())
    }

    fn set_state(&mut self, state: &State) -> Result<(), PlanError> {
        let mut want = Vec::new();
        for (c, v) in state.values() {
            let lit = self.init.get(&(c.clone(), v.clone())).copied();
            want.push(lit.ok_or_else(|| PlanError::UnknownFluent(show(c, v)))?);
        }
        for (c, v) in state.exclusions() {
            // Excluding a value the fluent cannot have anyway is no news.
            if let Some(lit) = self.initnot.get(&(c.clone(), v.clone())) {
                want.push(*lit);
            } else if !self.init.keys().any(|(f, _)| f == c) {
                return Err(PlanError::UnknownFluent(format!("{c}!={v}")));
            }
        }
        let old = std::mem::take(&mut self.assigned);
        let ctl = self.ctl()?;
        for lit in old {
            ctl.assign_external(lit, TruthValue::False)?;
        }
        for lit in &want {
            ctl.assign_external(*lit, TruthValue::True)?;
        }
        self.assigned = want;
        Ok(())
    }

    /// Makes the steps up to `t` the whole of time: every grounded step past it holds
    /// nothing (see [`crate::translate::BEYOND`]).
    fn set_horizon(&mut self, t: u32) -> Result<(), PlanError> {
        let assignments: Vec<(SolverLiteral, TruthValue)> = self
            .beyond
            .iter()
            .enumerate()
            .map(|(i, lit)| {
                let past = i as u32 + 1 > t;
                (
                    *lit,
                    if past {
                        TruthValue::True
                    } else {
                        TruthValue::False
                    },
                )
            })
            .collect();
        let ctl = self.ctl()?;
        for (lit, v) in assignments {
            ctl.assign_external(lit, v)?;
        }
        Ok(())
    }

    /// Switches on the query of `goal` at step `at` (none for `None`), all others off.
    fn set_query(&mut self, goal: Option<GoalId>, at: u32) -> Result<(), PlanError> {
        let mut assignments = Vec::new();
        for (i, g) in self.goals.iter().enumerate() {
            for (k, q) in g.queries.iter().enumerate() {
                let on = goal == Some(GoalId(i)) && k as u32 == at;
                assignments.push((
                    *q,
                    if on {
                        TruthValue::True
                    } else {
                        TruthValue::False
                    },
                ));
            }
        }
        let ctl = self.ctl()?;
        for (q, v) in assignments {
            ctl.assign_external(q, v)?;
        }
        Ok(())
    }

    /// Searches for a shortest plan for `goal` from `state`.
    pub fn plan(
        &mut self,
        goal: GoalId,
        state: &State,
        limits: &Limits,
    ) -> Result<Outcome, PlanError> {
        if self.goals.get(goal.0).is_none_or(|g| g.retired) {
            return Err(PlanError::Clingo("that goal was retired".into()));
        }
        let start = Instant::now();
        let deadline = Deadline::from(start, limits.budget);
        let mut stats = Stats::default();
        // A grounding given up on may still hold clingo: its wait is part of the budget.
        let waited = deadline.wait_for_clingo();
        let first = waited.and_then(|()| self.initial_state(state, deadline, &mut stats));
        let mut horizon = 0;
        let mut searched = first.map(|ended| ended.ok_or(()));
        for t in limits.min_steps..=limits.max_steps {
            if !matches!(searched, Ok(Err(()))) {
                break;
            }
            horizon = t;
            searched = self
                .plan_of_length(goal, t, state, limits, start, &mut stats)
                .map(|ended| ended.ok_or(()));
        }
        stats.total = start.elapsed();
        match searched {
            Ok(Ok(ended)) => Ok(ended),
            Ok(Err(())) => Ok(Outcome::NoPlan {
                max_steps: limits.max_steps,
                stats,
            }),
            // The budget ran out while grounding, or waiting for clingo.
            Err(PlanError::OutOfTime { .. }) => Ok(Outcome::Timeout {
                budget: limits.budget,
                horizon,
                stats,
            }),
            Err(e) => Err(e),
        }
    }

    /// Solves step 0 with no query on, where an unsatisfiable program means that no
    /// initial state exists: the outcome when planning ends there (no state, or no time
    /// left), `None` when it goes on.
    fn initial_state(
        &mut self,
        state: &State,
        deadline: Deadline,
        stats: &mut Stats,
    ) -> Result<Option<Outcome>, PlanError> {
        let g = Instant::now();
        let grounded = self.ground_within(0, deadline);
        stats.ground += g.elapsed();
        grounded?;
        self.set_state(state)?;
        self.set_query(None, 0)?;
        self.set_horizon(0)?;
        let s = Instant::now();
        let first = self.solve(deadline.left())?;
        stats.solve += s.elapsed();
        Ok(match first {
            Solved::Model(_) => None,
            Solved::Timeout => Some(Outcome::Timeout {
                budget: deadline.budget(),
                horizon: 0,
                stats: *stats,
            }),
            Solved::Unsat => Some(Outcome::Inconsistent { stats: *stats }),
        })
    }

    /// Looks for a plan of `t` steps for `goal`, grounding ahead as needed: the outcome
    /// when planning ends at this horizon (a plan, or no time left), `None` when there
    /// is none of `t` steps.
    fn plan_of_length(
        &mut self,
        goal: GoalId,
        t: u32,
        state: &State,
        limits: &Limits,
        start: Instant,
        stats: &mut Stats,
    ) -> Result<Option<Outcome>, PlanError> {
        let deadline = Deadline::from(start, limits.budget);
        if deadline.passed() {
            return Err(deadline.out_of_time("searching"));
        }
        let g = Instant::now();
        if self.grounded.is_none_or(|k| k < t) {
            // A few steps ahead at a time; the horizons are still tried in order.
            let ahead = (t + GROUND_AHEAD - 1).min(limits.max_steps).max(t);
            let grounded = self.ground_within(ahead, deadline);
            stats.ground += g.elapsed();
            grounded?;
        }
        self.set_query(Some(goal), t)?;
        self.set_horizon(t)?;
        let s = Instant::now();
        let optimize = self.goals[goal.0].optimize;
        let solved = self.solve_best(deadline.left(), optimize)?;
        stats.solve += s.elapsed();
        stats.horizons += 1;
        match solved {
            Solved::Model(atoms) => {
                let mut plan = read_plan(&atoms, t, state, &self.kinds, *stats);
                let r = Instant::now();
                self.replay(goal, state, &plan, deadline)?;
                plan.stats.replay = r.elapsed();
                plan.stats.total = start.elapsed();
                Ok(Some(Outcome::Plan(plan)))
            }
            Solved::Unsat => Ok(None),
            Solved::Timeout => Err(deadline.out_of_time("searching")),
        }
    }

    /// Replays a plan found for `goal` from `state` on a grounding of its own and checks
    /// the goal in the replayed states (`replay`): a plan that fails is the planner's bug.
    fn replay(
        &mut self,
        goal: GoalId,
        state: &State,
        plan: &Plan,
        deadline: Deadline,
    ) -> Result<(), PlanError> {
        if self.replayer.is_none() {
            self.replayer = Some(replay::Replayer::new(&self.text, deadline)?);
        }
        let replayer = self.replayer.as_mut().expect("made above");
        replayer.check(&self.description, &self.goals[goal.0].target, state, plan)
    }

    /// One solve within the time left; with `optimize`, the best model found in that
    /// time (clingo yields better and better ones until it proves the last optimal).
    fn solve_best(&mut self, left: Duration, optimize: bool) -> Result<Solved, PlanError> {
        if !optimize {
            return self.solve(left);
        }
        let start = Instant::now();
        let ctl = self
            .ctl
            .take()
            .ok_or_else(|| PlanError::Clingo("no control".into()))?;
        let mut handle = start_solve(ctl, SolveMode::ASYNC | SolveMode::YIELD)?;
        let mut best = None;
        loop {
            if !handle.wait(left.saturating_sub(start.elapsed())) {
                handle.cancel()?;
                break;
            }
            match handle.model()? {
                Some(m) => {
                    best = Some(m.symbols(ShowType::SHOWN)?);
                    handle.resume()?;
                }
                None => break,
            }
        }
        self.ctl = Some(handle.close()?);
        Ok(match best {
            Some(atoms) => Solved::Model(atoms),
            None if start.elapsed() >= left => Solved::Timeout,
            None => Solved::Unsat,
        })
    }

    /// One solve within the time left.
    fn solve(&mut self, left: Duration) -> Result<Solved, PlanError> {
        let ctl = self
            .ctl
            .take()
            .ok_or_else(|| PlanError::Clingo("no control".into()))?;
        let mut handle = start_solve(ctl, SolveMode::ASYNC | SolveMode::YIELD)?;
        let result = if handle.wait(left) {
            match handle.model()? {
                Some(m) => Solved::Model(m.symbols(ShowType::SHOWN)?),
                None => Solved::Unsat,
            }
        } else {
            handle.cancel()?;
            Solved::Timeout
        };
        self.ctl = Some(handle.close()?);
        Ok(result)
    }
}

enum Solved {
    Model(Vec<Symbol>),
    Unsat,
    Timeout,
}
