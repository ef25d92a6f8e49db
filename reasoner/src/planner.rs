//! Shortest plans with clingo's multi-shot solving: one `Control` for a planning
//! problem, `step(t)` grounded one horizon at a time and `query(t)` switched on for the
//! newest only, until the goal holds, so the first plan found is a shortest one.
//!
//! The initial state is given through the externals `init/2` and `initnot/2`, so a
//! planner can plan again from another state (a replan) on the grounding it has.

use crate::asp::Term;
use crate::bc::model::{ConstKind, Description};
use crate::robot::ActionCall;
use crate::state::{State, show};
use crate::translate::{Block, Program, render_part};
use clingo::{Control, Part, ShowType, Signature, SolveMode, SolverLiteral, Symbol, TruthValue};
use std::collections::HashMap;
use std::fmt;
use std::time::{Duration, Instant};

/// How many steps the planner grounds at once when it needs more.
const GROUND_AHEAD: u32 = 6;

/// How far and how long the planner may search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// The shortest horizon to try.
    pub min_steps: u32,
    /// The longest horizon to try.
    pub max_steps: u32,
    /// Wall time for the whole search, grounding included.
    pub budget: Duration,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            min_steps: 0,
            max_steps: 25,
            budget: Duration::from_secs(10),
        }
    }
}

/// A plan: the actions at each step, the complete state before and after each, and the
/// values of the initial state the plan assumed (chosen in some possible world).
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub actions: Vec<Vec<ActionCall>>,
    pub states: Vec<State>,
    pub assumed: Vec<(Term, Term)>,
    pub stats: Stats,
}

impl Plan {
    /// The number of steps.
    pub fn len(&self) -> usize {
        self.actions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }

    /// The actions in order, with the step of each.
    pub fn steps(&self) -> impl Iterator<Item = (usize, &ActionCall)> {
        self.actions
            .iter()
            .enumerate()
            .flat_map(|(i, a)| a.iter().map(move |a| (i, a)))
    }
}

/// Where the time went.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub ground: Duration,
    pub solve: Duration,
    pub total: Duration,
    /// Horizons solved, from the shortest tried.
    pub horizons: u32,
}

/// How a search for a plan ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Plan(Plan),
    /// No plan of at most this many steps exists.
    NoPlan {
        max_steps: u32,
        stats: Stats,
    },
    /// The budget ran out while trying this horizon.
    Timeout {
        budget: Duration,
        horizon: u32,
        stats: Stats,
    },
    /// Not even the initial state is possible: the laws contradict the state.
    Inconsistent {
        stats: Stats,
    },
}

impl Outcome {
    /// The outcome in one sentence, for people.
    pub fn sentence(&self) -> String {
        match self {
            Outcome::Plan(p) => match p.len() {
                0 => "The goal holds already.".to_string(),
                1 => "A plan of 1 step.".to_string(),
                n => format!("A plan of {n} steps."),
            },
            Outcome::NoPlan { max_steps, .. } => {
                format!("There is no plan within {max_steps} steps.")
            }
            Outcome::Timeout {
                budget, horizon, ..
            } => format!(
                "Planning timed out after {:.1} s while trying plans of {horizon} steps.",
                budget.as_secs_f64()
            ),
            Outcome::Inconsistent { .. } => {
                "The domain is inconsistent with what is known: no state satisfies its laws."
                    .to_string()
            }
        }
    }

    pub fn status(&self) -> &'static str {
        match self {
            Outcome::Plan(_) => "plan",
            Outcome::NoPlan { .. } => "no_plan",
            Outcome::Timeout { .. } => "timeout",
            Outcome::Inconsistent { .. } => "inconsistent",
        }
    }

    pub fn stats(&self) -> Stats {
        match self {
            Outcome::Plan(p) => p.stats,
            Outcome::NoPlan { stats, .. }
            | Outcome::Timeout { stats, .. }
            | Outcome::Inconsistent { stats } => *stats,
        }
    }
}

/// A failure of the machinery, not of the search: clingo refused the program, or a
/// state names what the domain does not have.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    #[error("clingo: {0}")]
    Clingo(String),
    #[error("the state says {0}, which the domain does not have")]
    UnknownFluent(String),
}

impl From<clingo::ClingoError> for PlanError {
    fn from(e: clingo::ClingoError) -> Self {
        PlanError::Clingo(e.to_string())
    }
}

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
    Ok(clingo::control(args)?)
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
    ctl: Option<Control>,
    grounded: Option<u32>,
    init: HashMap<(Term, Term), SolverLiteral>,
    initnot: HashMap<(Term, Term), SolverLiteral>,
    goals: Vec<GoalSlot>,
    assigned: Vec<SolverLiteral>,
    kinds: HashMap<(String, usize), ConstKind>,
    fixing: Option<SolverLiteral>,
    planned: HashMap<(Term, u32), SolverLiteral>,
}

/// What temporal projection found: whether a fixed sequence of actions can be done
/// from a state, and whether the goal then holds.
#[derive(Debug, Clone, PartialEq)]
pub struct Projection {
    /// In some possible world, every action can be done in turn.
    pub executable: bool,
    /// In some possible world, the actions can be done and the goal holds after them.
    pub goal_in_some_world: bool,
    /// In every possible world in which the actions can be done, the goal holds after
    /// them.
    pub goal_in_every_world: bool,
    /// The states of one execution, when there is one.
    pub states: Option<Vec<State>>,
}

impl Planner {
    /// A planner for a domain, with nothing grounded yet.
    pub fn new(d: &Description, program: &Program) -> Result<Planner, PlanError> {
        let mut ctl = new_control(&[])?;
        ctl.add("base", &[], &program.text())?;
        Ok(Planner {
            ctl: Some(ctl),
            grounded: None,
            init: HashMap::new(),
            initnot: HashMap::new(),
            goals: Vec::new(),
            assigned: Vec::new(),
            kinds: kinds(d),
            fixing: None,
            planned: HashMap::new(),
        })
    }

    /// A planner for one goal: the domain and the goal's `check` part (made with the
    /// tag "g0").
    pub fn for_goal(
        d: &Description,
        program: &Program,
        check: &[Block],
    ) -> Result<(Planner, GoalId), PlanError> {
        let mut p = Planner::new(d, program)?;
        let g = p.add_goal_part(check)?;
        Ok((p, g))
    }

    /// The tag the next goal's check part must be made with (`Goal::check_part(d, tag)`).
    pub fn next_tag(&self) -> String {
        format!("g{}", self.goals.len())
    }

    /// Adds a goal, given as its check part made with [`Planner::next_tag`].
    pub fn add_goal_part(&mut self, check: &[Block]) -> Result<GoalId, PlanError> {
        let tag = self.next_tag();
        let part = format!("check_{tag}");
        let mut text = String::new();
        render_part(&mut text, &format!("#program {part}(t)."), check);
        self.ctl()?.add(&part, &[], &text)?;
        let id = GoalId(self.goals.len());
        self.goals.push(GoalSlot {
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
                let parts = [Part::new(
                    &part_name,
                    vec![Symbol::create_number(t as i32)],
                )?];
                self.ctl()?.ground(&parts)?;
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
        if self.grounded.is_none() {
            let mut parts = vec![Part::new("base", vec![])?];
            for g in self.goals.iter().filter(|g| !g.retired) {
                parts.push(Part::new(&g.part, vec![Symbol::create_number(0)])?);
            }
            self.ctl()?.ground(&parts)?;
            let (init, initnot) = {
                let ctl = self.ctl()?;
                (externals(ctl, "init")?, externals(ctl, "initnot")?)
            };
            self.init = init;
            self.initnot = initnot;
            self.fixing = atom_literal(self.ctl()?, Symbol::create_id("fixing", true)?)?;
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
                parts.push(Part::new("step", vec![n])?);
                for g in self.goals.iter().filter(|g| !g.retired) {
                    parts.push(Part::new(&g.part, vec![n])?);
                }
            }
            self.ctl()?.ground(&parts)?;
            for k in from..=t {
                self.grounded = Some(k);
                self.collect_queries(k)?;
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

    /// Temporal projection: from `state`, do the actions (one list a step) stay
    /// executable, and does the goal hold after them?
    pub fn project(
        &mut self,
        goal: GoalId,
        state: &State,
        actions: &[Vec<ActionCall>],
    ) -> Result<Projection, PlanError> {
        if self.goals.get(goal.0).is_none_or(|g| g.retired) {
            return Err(PlanError::Clingo("that goal was retired".into()));
        }
        let k = actions.len() as u32;
        self.ground_to(k)?;
        self.set_state(state)?;
        let mut on = Vec::new();
        for (i, step) in actions.iter().enumerate() {
            for a in step {
                let term = action_term(a);
                let lit = self.planned.get(&(term, i as u32)).copied();
                on.push(lit.ok_or_else(|| PlanError::UnknownFluent(format!("the action {a}")))?);
            }
        }
        let fixing = self
            .fixing
            .ok_or_else(|| PlanError::Clingo("fixing was not grounded".into()))?;
        let refute = self.goals[goal.0]
            .refutes
            .get(k as usize)
            .copied()
            .flatten();
        {
            let ctl = self.ctl()?;
            ctl.assign_external(fixing, TruthValue::True)?;
            for l in &on {
                ctl.assign_external(*l, TruthValue::True)?;
            }
        }
        let result = self.project_solves(goal, k, refute);
        let ctl = self.ctl()?;
        ctl.assign_external(fixing, TruthValue::False)?;
        for l in &on {
            ctl.assign_external(*l, TruthValue::False)?;
        }
        if let Some(r) = refute {
            ctl.assign_external(r, TruthValue::False)?;
        }
        let (executable, some, every, atoms) = result?;
        let states = atoms.map(|a| read_plan(&a, k, state, &self.kinds, Stats::default()).states);
        Ok(Projection {
            executable,
            goal_in_some_world: some,
            goal_in_every_world: every,
            states,
        })
    }

    #[allow(clippy::type_complexity)]
    fn project_solves(
        &mut self,
        goal: GoalId,
        k: u32,
        refute: Option<SolverLiteral>,
    ) -> Result<(bool, bool, bool, Option<Vec<Symbol>>), PlanError> {
        let forever = Duration::from_secs(3600);
        self.set_query(None, 0)?;
        let atoms = match self.solve(forever)? {
            Solved::Model(a) => a,
            _ => return Ok((false, false, false, None)),
        };
        self.set_query(Some(goal), k)?;
        let some = matches!(self.solve(forever)?, Solved::Model(_));
        self.set_query(None, 0)?;
        let every = match refute {
            Some(r) => {
                self.ctl()?.assign_external(r, TruthValue::True)?;
                matches!(self.solve(forever)?, Solved::Unsat)
            }
            None => false,
        };
        Ok((true, some, every, Some(atoms)))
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
        let mut stats = Stats::default();
        let g = Instant::now();
        self.ground_to(0)?;
        stats.ground += g.elapsed();
        self.set_state(state)?;
        // With no query on, an unsatisfiable program means no initial state exists.
        self.set_query(None, 0)?;
        let s = Instant::now();
        let first = self.solve(limits.budget.saturating_sub(start.elapsed()))?;
        stats.solve += s.elapsed();
        match first {
            Solved::Timeout => {
                stats.total = start.elapsed();
                return Ok(Outcome::Timeout {
                    budget: limits.budget,
                    horizon: 0,
                    stats,
                });
            }
            Solved::Unsat => {
                stats.total = start.elapsed();
                return Ok(Outcome::Inconsistent { stats });
            }
            Solved::Model(_) => {}
        }
        for t in limits.min_steps..=limits.max_steps {
            if start.elapsed() >= limits.budget {
                stats.total = start.elapsed();
                return Ok(Outcome::Timeout {
                    budget: limits.budget,
                    horizon: t,
                    stats,
                });
            }
            let g = Instant::now();
            if self.grounded.is_none_or(|k| k < t) {
                // A few steps ahead at a time; the horizons are still tried in order.
                self.ground_to((t + GROUND_AHEAD - 1).min(limits.max_steps).max(t))?;
            }
            stats.ground += g.elapsed();
            self.set_query(Some(goal), t)?;
            let s = Instant::now();
            let optimize = self.goals[goal.0].optimize;
            let solved =
                self.solve_best(limits.budget.saturating_sub(start.elapsed()), optimize)?;
            stats.solve += s.elapsed();
            stats.horizons += 1;
            match solved {
                Solved::Model(atoms) => {
                    stats.total = start.elapsed();
                    return Ok(Outcome::Plan(read_plan(
                        &atoms,
                        t,
                        state,
                        &self.kinds,
                        stats,
                    )));
                }
                Solved::Unsat => {}
                Solved::Timeout => {
                    stats.total = start.elapsed();
                    return Ok(Outcome::Timeout {
                        budget: limits.budget,
                        horizon: t,
                        stats,
                    });
                }
            }
        }
        stats.total = start.elapsed();
        Ok(Outcome::NoPlan {
            max_steps: limits.max_steps,
            stats,
        })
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
        let mut handle = ctl.solve(SolveMode::ASYNC | SolveMode::YIELD, &[])?;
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
        let mut handle = ctl.solve(SolveMode::ASYNC | SolveMode::YIELD, &[])?;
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

/// Reads the actions and states of a model of horizon `horizon`.
pub(crate) fn read_plan(
    atoms: &[Symbol],
    horizon: u32,
    initial: &State,
    kinds: &HashMap<(String, usize), ConstKind>,
    stats: Stats,
) -> Plan {
    let n = horizon as usize;
    let mut actions: Vec<Vec<ActionCall>> = vec![Vec::new(); n];
    let mut states = vec![State::new(); n + 1];
    for s in atoms {
        let Some(Term::Fn(pred, args)) = Term::from_symbol(*s) else {
            continue;
        };
        let step = match args.last() {
            Some(Term::Int(k)) if *k >= 0 => *k as usize,
            _ => continue,
        };
        match (pred.as_str(), args.as_slice()) {
            ("h", [c, v, _]) if step <= n => states[step].set(c.clone(), v.clone()),
            ("occ", [a, v, _]) if step < n && v == &Term::sym("true") => {
                let args = a.args().iter().map(ToString::to_string).collect::<Vec<_>>();
                actions[step].push(ActionCall::new(a.name().unwrap_or_default(), args));
            }
            _ => {}
        }
    }
    for a in &mut actions {
        a.sort();
    }
    let assumed = states[0]
        .values()
        .filter(|(c, _)| initial.get(c).is_none())
        .filter(|(c, _)| {
            let key = (c.name().unwrap_or_default().to_string(), c.args().len());
            kinds.get(&key).is_some_and(|k| k.is_regular())
        })
        .map(|(c, v)| (c.clone(), v.clone()))
        .collect();
    Plan {
        actions,
        states,
        assumed,
        stats,
    }
}

/// The literals of the externals `name(C,V)`, by their arguments.
pub fn externals(
    ctl: &Control,
    name: &str,
) -> Result<HashMap<(Term, Term), SolverLiteral>, PlanError> {
    let mut out = HashMap::new();
    let atoms = ctl.symbolic_atoms()?;
    for a in atoms.iter_with_signature(Signature::new(name, 2, true)?)? {
        if let Some(Term::Fn(_, args)) = Term::from_symbol(a.symbol()?)
            && let [c, v] = args.as_slice()
        {
            out.insert((c.clone(), v.clone()), a.literal()?);
        }
    }
    Ok(out)
}

/// The term of a ground action.
pub fn action_term(a: &ActionCall) -> Term {
    Term::app(
        a.name.clone(),
        a.args.iter().map(|s| parse_symbol(s)).collect(),
    )
}

/// A symbol as the reasoner writes it: a number, a name, or a function term.
fn parse_symbol(s: &str) -> Term {
    if let Ok(n) = s.parse::<i64>() {
        return Term::Int(n);
    }
    if s.contains('(')
        && let Ok(sym) = clingo::parse_term(s)
        && let Some(t) = Term::from_symbol(sym)
    {
        return t;
    }
    Term::sym(s)
}

/// The literal of a ground atom, if it was grounded.
pub(crate) fn atom_literal(
    ctl: &Control,
    atom: Symbol,
) -> Result<Option<SolverLiteral>, PlanError> {
    let atoms = ctl.symbolic_atoms()?;
    let sig = Signature::new(atom.name()?, atom.arguments()?.len() as u32, true)?;
    for a in atoms.iter_with_signature(sig)? {
        if a.symbol()? == atom {
            return Ok(Some(a.literal()?));
        }
    }
    Ok(None)
}

/// The literal of `name(t)`, a query external.
pub(crate) fn query_literal(ctl: &Control, name: &str, t: u32) -> Result<SolverLiteral, PlanError> {
    let atoms = ctl.symbolic_atoms()?;
    let want = Symbol::create_function(name, &[Symbol::create_number(t as i32)], true)?;
    for a in atoms.iter_with_signature(Signature::new(name, 1, true)?)? {
        if a.symbol()? == want {
            return Ok(a.literal()?);
        }
    }
    Err(PlanError::Clingo(format!("{name}({t}) was not grounded")))
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, a) in self.steps() {
            writeln!(f, "{i:>3}  {a}")?;
        }
        Ok(())
    }
}
