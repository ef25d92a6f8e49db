//! The executive: the paper's plan-execute-monitor-replan loop (its Figure 1, sections
//! 3.2, 4 and 5).
//!
//! It holds the belief state S, takes goals (orders, in the parser's ASP) and facts
//! (answers), plans with the planner, sends each action to the robot, grounds the
//! result into fluents, progresses S by the action's effects that hold in every world
//! and what was observed, closes it under the static laws, and compares it with the
//! state the plan expected: equal, it goes on; different, it replans; out of plans or
//! of patience, it gives up and says why. Percepts that arrive while an action runs
//! update S too, and each update has the rest of the plan checked in the background.
//!
//! It knows no parser and no Zenoh. The caller feeds it what people say, already parsed
//! into ASP, and the robot is reached through `steward_core::Robot`; what happens comes
//! back as [`Note`]s for the caller to print or say.

mod complete;
mod contradiction;
pub mod deadline;
mod focused;
pub mod ground;
mod lifecycle;
pub mod memory;
mod notes;
pub use notes::{Abandoned, ActionEnd, AfterSilence, Difference, Note, Replan, Served};
pub mod observe;
pub mod observe_people;
pub mod people;
mod presence;
mod remember;
pub mod report;
mod resume;
mod unanswered;
pub use remember::Restored;
pub mod roles;
pub use roles::{ActionRole, FluentRole, ObjectRole, RoleError, Roles};
#[cfg(test)]
mod ablation_tests;
pub mod speech;
pub mod strangers;
pub mod symbols;
#[cfg(test)]
mod testing;
pub mod validate;

use deadline::{Deadline, Deadlines};
use ground::GroundConfig;
use std::collections::{BTreeSet, VecDeque};
use std::time::{Duration, Instant};
use steward_core::home::Home;
use steward_core::robot::{ActionCall, ActionId, ActionReport, Robot, RobotError};
use steward_reasoner::asp;
use steward_reasoner::bc::{BcError, Description};
use steward_reasoner::domain::{Extra, Laws, described};
use steward_reasoner::goal::{Goal, GoalError, facts_from, parse_facts_named};
use steward_reasoner::planner::{Limits, Plan, PlanError};
use steward_reasoner::state::{State, show};
use symbols::Symbols;

/// The longest [`Executive::poll`] works through the robot's events in one call.
pub const POLL_WORK: Duration = Duration::from_millis(50);

/// The executive's settings.
#[derive(Debug, Clone)]
pub struct ExecConfig {
    pub limits: Limits,
    /// Replans an order may take before the robot gives up on it.
    pub max_replans: u32,
    pub ground: GroundConfig,
    /// Check the rest of the plan in the background when percepts change the state.
    pub validate: bool,
    /// Take what the robot perceives while an action runs (the paper's continuous
    /// observation); off, only each action's own result is looked at.
    pub observe: bool,
    /// Close what is observed under the static laws and progress the state by the
    /// effects that hold in every world (cautious reasoning); off, the state is just
    /// what was observed.
    pub cautious: bool,
    /// Carry what was learned from one order to the next; off, each order starts from
    /// the initial beliefs, with only the robot's own state kept.
    pub remember: bool,
    /// How long each kind of action may run without a word from the robot before it is
    /// cancelled as unanswered.
    pub deadlines: Deadlines,
    /// How long the robot may take to answer a cancel before the executive stops
    /// waiting for it and plans on without the action's result.
    pub cancel_grace: Duration,
    /// How long a person asked a question may take to answer, from the moment the robot
    /// has asked it: past it the robot asks again, and after a second silence takes
    /// that nobody answered (`unanswered.rs`).
    pub answer_wait: Duration,
}

impl Default for ExecConfig {
    fn default() -> ExecConfig {
        ExecConfig {
            limits: Limits::default(),
            max_replans: 12,
            ground: GroundConfig::default(),
            validate: true,
            observe: true,
            cautious: true,
            remember: true,
            deadlines: Deadlines::default(),
            cancel_grace: Duration::from_secs(10),
            answer_wait: Duration::from_secs(20),
        }
    }
}

/// What can go wrong with what the executive is given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ExecError {
    #[error("the goal does not fit the domain: {0}")]
    Goal(GoalError),
    #[error("the facts do not fit the domain: {0}")]
    Facts(GoalError),
    #[error("{0}")]
    Domain(BcError),
    /// The laws lack a role the executive needs, or declare one wrongly.
    #[error("{0}")]
    Roles(RoleError),
    /// No state satisfies the laws with the home and the robot's starting state.
    #[error(
        "{file}: the laws contradict themselves: no state satisfies them with the home and the robot's starting state"
    )]
    Inconsistent { file: String },
    #[error("{0}")]
    Plan(PlanError),
    /// A memory that does not fit this home or these laws.
    #[error("the memory does not fit: {0}")]
    Memory(String),
    /// A name a person gave that cannot be a person's symbol (no letter to start it, or
    /// the name of something else of the home).
    #[error("'{0}' cannot be the name of a new person here")]
    Name(String),
    /// The run has met as many people the arena does not know as it may.
    #[error("I have met {0} new people already, and can keep no more in mind")]
    TooManyPeople(usize),
}

/// Why an order cannot be stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CancelError {
    #[error("there is no order to stop")]
    NothingToCancel,
    #[error("there is no order {0} being served or waiting")]
    NoSuchOrder(u64),
}

impl From<PlanError> for ExecError {
    fn from(e: PlanError) -> Self {
        ExecError::Plan(e)
    }
}

/// An order: who asked, what they said, and the goal it became.
#[derive(Debug, Clone)]
pub struct Order {
    pub id: u64,
    pub speaker: String,
    pub text: String,
    /// The goal as the parser gave it.
    pub asked_for: String,
    /// The goal with what the executive adds to every order.
    pub goal_text: String,
    goal: Goal,
    replans: u32,
    reasons: Vec<Replan>,
    /// Who stopped this order, if someone did: it ends when the action in flight does.
    stopped: Option<String>,
    /// Something this order carried slipped out of the basket.
    slipped: bool,
    /// The sites whose look at people was unsure of someone, and so made again.
    relooked: BTreeSet<String>,
    /// How often no plan was left and the robot forgot where it had not found people,
    /// to look for them again (people move, looks miss).
    looked_again: u32,
    /// The last action that failed, and why: the same failure twice means giving up.
    last_failure: Option<(ActionCall, Replan)>,
    /// Why actions failed, in order, for the sentence that gives up.
    failures: Vec<Replan>,
    /// Taken back from a memory as the order being served: whom it asked about what
    /// still holds (it is no new order that may ask again).
    resumed: bool,
}

/// What the robot is doing: an order, and the action of its plan now.
#[derive(Debug, Clone, PartialEq)]
pub struct Doing {
    pub order: u64,
    pub speaker: String,
    pub text: String,
    pub step: usize,
    pub action: ActionCall,
}

/// Whether the robot is there for the executive.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Presence {
    Here,
    /// Its liveliness token went away: orders wait.
    Away,
    /// It came back (or the executive started from a memory): until a percept says
    /// where it stands, or until the deadline, nothing is planned.
    Resyncing {
        until: Instant,
    },
}

impl Presence {
    /// Whether plans can be made and actions started.
    fn ready(self) -> bool {
        self == Presence::Here
    }

    fn resyncing(self) -> bool {
        matches!(self, Presence::Resyncing { .. })
    }
}

/// What the executive is doing, as a caller may ask: nothing; an action of an order,
/// and what it waits for; cancelling one, since when and why; waiting for the robot to
/// come back, or to say where it is.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Phase {
    Idle,
    /// Orders wait and no plan runs (between two actions, the next about to start).
    Planning {
        order: u64,
    },
    Acting {
        order: u64,
        action: ActionCall,
        awaiting: Awaiting,
    },
    Cancelling {
        order: u64,
        action: ActionCall,
        since: Instant,
        why: Replan,
    },
    RobotAway,
    Resyncing {
        until: Instant,
    },
}

/// What an action in flight waits for.
#[derive(Debug, Clone, PartialEq)]
pub enum Awaiting {
    /// The robot's result.
    Result,
    /// A person's answer (and the result, if it has not come).
    Answer { person: String, thing: String },
}

/// An action the robot is doing.
#[derive(Debug, Clone)]
struct Running {
    id: ActionId,
    call: ActionCall,
    /// When its silence becomes no answer.
    deadline: Deadline,
    report: Option<ActionReport>,
    /// For `askobjloc`: the person asked, the answer once given.
    asked: Option<(String, String)>,
    answer: Option<State>,
    /// While the answer is awaited: since when, and whether the question was asked
    /// again; `unanswered` once nobody answered it twice.
    silence: unanswered::Silence,
    /// Where the robot stood when it began.
    from: Option<String>,
    /// Why the executive cancelled it, and when, if it did.
    cancelled_because: Option<Replan>,
    /// A person stopped it, and stopping it is its end (following until told to stop):
    /// its cancellation counts as success.
    stop_is_done: bool,
    cancelled_at: Option<Instant>,
}

/// The order being served, its plan, and where in the plan the robot is.
struct Current {
    order: Order,
    plan: Plan,
    step: usize,
    kept: std::collections::BTreeSet<steward_reasoner::asp::Term>,
    running: Option<Running>,
}

pub struct Executive {
    /// The arena, with the people of this run it did not know (`strangers`) added.
    home: Home,
    /// People met in this run whom the arena does not know (`strangers.rs`).
    strangers: Vec<steward_core::home::Person>,
    laws: Laws,
    config: ExecConfig,
    robot: Box<dyn Robot>,
    symbols: Symbols,
    /// The guests the robot supposes, the people it tracks and who they are.
    people: people::People,
    /// What the robot knows to tell: its team, itself, answers to questions.
    knowledge: report::Knowledge,
    made: usize,
    description: Description,
    /// Which of the laws' names play the roles the executive knows.
    roles: Roles,
    state: State,
    cache: focused::Cache,
    orders: VecDeque<Order>,
    current: Option<Current>,
    next_action: u64,
    next_order: u64,
    validator: Option<validate::Validator>,
    generation: u64,
    /// What the last percepts taught, for the reason of an interruption.
    last_learned: Vec<String>,
    /// Whether the robot is there, and ready to be planned for.
    presence: Presence,
    /// Without cautious reasoning: the fluents whose values were observed (the others a
    /// static law could derive are left open).
    observed: BTreeSet<steward_reasoner::asp::Term>,
    /// The robot's time of the percept in the last result: a percept taken before it
    /// (a camera thread's, published late) says nothing of the world after that action.
    last_result_time: Option<f64>,
    notes: Vec<Note>,
    /// The robot's clock when it last gave its account of itself: a percept of an
    /// earlier time, still on its way then, is stale.
    robots_word_at: Option<f64>,
}

/// The sort of each variable the goal's sort atoms name, once a variable: `coke(O),
/// coke(O1)` is coke twice.
fn sort_per_variable(goal: &Goal) -> Vec<usize> {
    use steward_reasoner::goal::GoalLit;
    let mut seen: Vec<(usize, &steward_reasoner::asp::Term)> = Vec::new();
    for r in &goal.rules {
        for l in &r.body {
            if let GoalLit::Sort {
                sort,
                term,
                negated: false,
            } = l
                && !seen.contains(&(*sort, term))
            {
                seen.push((*sort, term));
            }
        }
    }
    seen.into_iter().map(|(s, _)| s).collect()
}

/// An order for a drink wants a new one: what the person obtained before does not count.
/// Every `obtained(O,P)` the goal asks for at the end must not have held at the start.
fn new_deliveries(goal: &mut Goal, d: &Description, roles: &Roles) {
    let Some(obtained) = roles.fluent(FluentRole::Obtained) else {
        return;
    };
    use steward_reasoner::goal::{GoalLit, Step};
    for rule in goal.rules.iter_mut().filter(|r| r.head.is_some()) {
        let extra: Vec<GoalLit> = rule
            .body
            .iter()
            .filter_map(|l| match l {
                GoalLit::Fluent {
                    holds,
                    step: Step::End,
                    negated: false,
                } if d.constants[holds.constant].name == obtained && holds.equal => {
                    Some(GoalLit::Fluent {
                        holds: holds.clone(),
                        step: Step::At(0),
                        negated: true,
                    })
                }
                _ => None,
            })
            .collect();
        rule.body.extend(extra);
    }
}

impl Executive {
    /// When reasoning begun now must end: one budget for grounding and solving.
    pub(crate) fn reasoning_deadline(&self) -> steward_reasoner::planner::Deadline {
        steward_reasoner::planner::Deadline::after(self.config.limits.budget)
    }

    /// An executive for the serve-drink domain in `home` (with the laws of `laws`, or
    /// the built-in ones), driving `robot`.
    pub fn new(
        home: Home,
        laws: Laws,
        robot: Box<dyn Robot>,
        config: ExecConfig,
    ) -> Result<Executive, ExecError> {
        let symbols = Symbols::from_home(&home);
        let description = described(&home, &laws, &Extra::default()).map_err(ExecError::Domain)?;
        let roles = Roles::of(&description).map_err(ExecError::Roles)?;
        let mut state = State::initial(&description);
        state.set(
            roles.robot_at(),
            steward_reasoner::asp::Term::sym(home.robot.start.clone()),
        );
        let checked =
            contradiction::check_laws(&description, &home, &state, &laws, config.limits.budget)?;
        let mut notes = Vec::new();
        if let Some(warning) = checked {
            notes.push(Note::Problem(warning));
        }
        let validator = config.validate.then(validate::Validator::start);
        Ok(Executive {
            home,
            strangers: Vec::new(),
            laws,
            config,
            robot,
            symbols,
            people: people::People::default(),
            knowledge: report::Knowledge::default(),
            made: 0,
            description,
            roles,
            state,
            cache: focused::Cache::new(6),
            orders: VecDeque::new(),
            current: None,
            next_action: 1,
            next_order: 1,
            validator,
            generation: 0,
            last_learned: Vec::new(),
            presence: Presence::Here,
            observed: BTreeSet::new(),
            last_result_time: None,
            notes,
            robots_word_at: None,
        })
    }

    /// Takes an order: the goal as the parser gives it (typed rules in the roles' own
    /// words), who gave it, and what they said. It is served now, or after the orders
    /// before it.
    pub fn order(
        &mut self,
        goal: &[asp::Rule],
        speaker: &str,
        text: &str,
    ) -> Result<u64, ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let parsed = Goal::from_rules(goal, &self.description, &rename).map_err(ExecError::Goal)?;
        self.take_order(parsed, speaker, text)
    }

    /// Takes an order whose goal is ASP text: one written by hand, or read back from the
    /// memory file.
    pub fn order_text(
        &mut self,
        goal_asp: &str,
        speaker: &str,
        text: &str,
    ) -> Result<u64, ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let parsed =
            Goal::parse_named(goal_asp, &self.description, &rename).map_err(ExecError::Goal)?;
        self.take_order(parsed, speaker, text)
    }

    fn take_order(&mut self, goal: Goal, speaker: &str, text: &str) -> Result<u64, ExecError> {
        self.locate_speaker(speaker);
        let id = self.next_order;
        let order = self.make_order(id, goal, speaker, text)?;
        self.next_order += 1;
        let ahead = self.orders.len() + usize::from(self.current.is_some());
        self.orders.push_back(order);
        if ahead > 0 {
            self.notes.push(Note::Queued {
                order: id,
                speaker: speaker.to_string(),
                ahead,
            });
        }
        self.advance();
        Ok(id)
    }

    /// The person giving an order is where the robot hears them, if the robot knows of
    /// nowhere else they are: so it can come back to them ("bring it to me").
    fn locate_speaker(&mut self, speaker: &str) {
        let Some(believed) = self.roles.fluent(FluentRole::BelievedPersonAt) else {
            return;
        };
        if self.home.person(speaker).is_none() {
            return;
        }
        let known = self.state.values().any(|(c, v)| {
            c.name() == Some(believed)
                && v.name() == Some("true")
                && c.args().first().is_some_and(|p| p.to_string() == speaker)
        });
        let here = self
            .state
            .get(&self.roles.robot_at())
            .map(ToString::to_string)
            .filter(|p| self.home.room(p).is_some() || self.home.location(p).is_some())
            .unwrap_or_else(|| self.home.robot.start.clone());
        if known {
            return;
        }
        let mut facts = State::new();
        if let Some(c) = self
            .roles
            .term(FluentRole::BelievedPersonAt, &[speaker, &here])
        {
            facts.set(c, asp::Term::sym("true"));
        }
        let line = format!("{speaker} is at {here}");
        self.learn(&facts, vec![line]);
    }

    /// The order `id` for a goal, with what the executive adds to every order, and the
    /// things it needs.
    fn make_order(
        &mut self,
        id: u64,
        asked: Goal,
        speaker: &str,
        text: &str,
    ) -> Result<Order, ExecError> {
        let asked_for = asked.text.clone();
        let mut goal = asked;
        // As in the paper, the robot asks the person it serves where things are; when
        // they do not know, it searches.
        if let Some(ask) = self.roles.action(ActionRole::AskWhere)
            && self.home.person(speaker).is_some()
        {
            let (o, p, t) = (
                asp::Term::var("O"),
                asp::Term::var("P"),
                asp::Term::var("T"),
            );
            let only_the_speaker = asp::Rule {
                head: asp::Head::None,
                body: vec![
                    asp::BodyLit::Pos(asp::Atom::new(ask, vec![o, p.clone(), t])),
                    asp::BodyLit::Cmp(asp::CompareOp::Ne, p, asp::Term::sym(speaker)),
                ],
            };
            let rename = |n: &str| self.roles.rename(n);
            let rule = Goal::rule_from(&only_the_speaker, &self.description, &rename)
                .map_err(ExecError::Goal)?;
            goal.rules.push(rule);
            goal.text = format!("{}\n{only_the_speaker}", goal.text);
        }
        new_deliveries(&mut goal, &self.description, &self.roles);
        self.ensure_instances(&goal);
        Ok(Order {
            id,
            speaker: speaker.to_string(),
            text: text.to_string(),
            asked_for,
            goal_text: goal.text.clone(),
            goal,
            replans: 0,
            reasons: Vec::new(),
            stopped: None,
            slipped: false,
            relooked: BTreeSet::new(),
            looked_again: 0,
            last_failure: None,
            failures: Vec::new(),
            resumed: false,
        })
    }

    /// Makes sure every kind the goal asks for has a thing that was not handed over
    /// already: if each was, a new one, not seen yet, which the robot can ask about or
    /// search for.
    fn ensure_instances(&mut self, goal: &Goal) {
        let mut kinds = Vec::new();
        // A person described, not named: some guest not seen yet may be them.
        let guest = self.description.sort(steward_reasoner::focus::GUEST);
        // One guest for each person the goal describes ("tell the pose of the person at
        // the couch to the person at the exit" describes two).
        let guests_wanted = guest.map_or(0, |g| described_people(goal, &self.description, g));
        for s in sort_per_variable(goal) {
            if guest.is_some_and(|g| self.description.is_subsort(g, s)) {
                continue;
            }
            let name = self.description.sorts[s].name.clone();
            if self.home.kind(&name).is_some() {
                kinds.push(name);
            } else {
                kinds.extend(
                    self.home
                        .kinds
                        .iter()
                        .filter(|k| k.category == name)
                        .map(|k| k.id.clone()),
                );
            }
        }
        let mut made = false;
        while self.people.unseen().count() < guests_wanted {
            self.people.fresh();
            made = true;
        }
        // As many things of a kind as the goal has variables of it: "two cokes" plans
        // with two, the second a hypothetical one if the robot knows of one only.
        let mut wanted: Vec<(String, usize)> = Vec::new();
        for kind in kinds {
            match wanted.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, n)) => *n += 1,
                None => wanted.push((kind, 1)),
            }
        }
        for (kind, n) in wanted {
            let given = |t: &str| {
                self.state.values().any(|(c, v)| {
                    self.roles.plays(c, FluentRole::Located)
                        && c.args().first().is_some_and(|a| a.to_string() == t)
                        && self.home.person(&v.to_string()).is_some()
                })
            };
            let mut left = self
                .symbols
                .of_kind(&kind)
                .filter(|t| !given(&t.symbol))
                .count();
            while left < n {
                self.symbols.fresh(&kind);
                left += 1;
                made = true;
            }
        }
        if made {
            self.remake_domain();
        }
    }

    /// Takes what a person told the robot, as the parser gives it (typed facts in the
    /// roles' own words). When the robot waits for this person's answer, this is the
    /// answer; otherwise it is news.
    pub fn tell(&mut self, facts: &[asp::Fact], speaker: &str) -> Result<(), ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let facts = facts_from(facts, &self.description, &rename).map_err(ExecError::Facts)?;
        self.take_facts(&facts, speaker)
    }

    /// Takes facts written as ASP text (by hand, or in a test).
    pub fn tell_text(&mut self, facts_asp: &str, speaker: &str) -> Result<(), ExecError> {
        let rename = |n: &str| self.roles.rename(n);
        let facts =
            parse_facts_named(facts_asp, &self.description, &rename).map_err(ExecError::Facts)?;
        self.take_facts(&facts, speaker)
    }

    fn take_facts(
        &mut self,
        facts: &[steward_reasoner::goal::Fact],
        speaker: &str,
    ) -> Result<(), ExecError> {
        let mut told = State::new();
        for f in facts {
            told.apply(&self.description, f);
        }
        let waiting = self
            .current
            .as_mut()
            .and_then(|c| c.running.as_mut())
            .filter(|r| r.answer.is_none() && r.asked.as_ref().is_some_and(|(p, _)| p == speaker));
        match waiting {
            Some(r) => {
                r.answer = Some(told);
                if r.report.is_some() {
                    self.complete_step();
                }
            }
            None => match self.fits(&told, &BTreeSet::new()) {
                Ok(false) => self.set_aside(speaker, &told),
                _ => {
                    let learned = told.values().map(|(c, v)| show(c, v)).collect();
                    self.learn(&told, learned);
                }
            },
        }
        self.advance();
        Ok(())
    }

    /// Says `text` through the robot, to a person if `to` names one. What the robot
    /// says of its own accord (a question as part of an action, an answer during one)
    /// it says itself; the caller says the rest, made from the notes.
    pub fn say(&mut self, text: &str, to: Option<&str>) -> Result<(), RobotError> {
        self.robot.say(text, to)
    }

    /// Stops an order because `by` said so: `which` names it (the current one or a
    /// queued one); `None` is the order being served, else the last one queued. The
    /// current order's action in flight is cancelled on the robot and the order ends
    /// when the robot answers; a queued order leaves the queue at once. Stopping an
    /// action that runs until it is told to stop (following someone to no site) ends
    /// it as done, and the order goes on. Returns the order stopped.
    pub fn cancel(&mut self, which: Option<u64>, by: &str) -> Result<u64, CancelError> {
        let current = self.current.as_ref().map(|c| c.order.id);
        let id = match which {
            Some(n) => n,
            None => current
                .or_else(|| self.orders.back().map(|o| o.id))
                .ok_or(CancelError::NothingToCancel)?,
        };
        if current == Some(id) {
            self.stop_current(by);
        } else {
            let at = self
                .orders
                .iter()
                .position(|o| o.id == id)
                .ok_or(CancelError::NoSuchOrder(id))?;
            let order = self.orders.remove(at).expect("found above");
            self.give_up(&order, Abandoned::Cancelled { by: by.to_string() });
        }
        self.advance();
        Ok(id)
    }

    /// Stops the order being served: its action in flight is cancelled on the robot.
    fn stop_current(&mut self, by: &str) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        let Some(r) = c.running.as_mut() else {
            c.order.stopped = Some(by.to_string());
            return;
        };
        if self.roles.is(&r.call.name, ActionRole::Follow) && r.stop_is_done {
            return;
        }
        // Following until told to stop: the stop is its end, not the order's.
        let open_ended = self.roles.is(&r.call.name, ActionRole::Follow)
            && r.call
                .args
                .get(1)
                .is_some_and(|s| self.home.location(s).is_none() && self.home.room(s).is_none());
        if open_ended {
            r.stop_is_done = true;
        } else {
            c.order.stopped = Some(by.to_string());
        }
        if r.cancelled_because.is_none() && r.report.is_none() {
            r.cancelled_because = Some(Replan::Stopped { by: by.to_string() });
            r.cancelled_at = Some(Instant::now());
            let id = r.id;
            if let Err(e) = self.robot.cancel(id) {
                self.notes
                    .push(Note::Problem(format!("could not cancel {id}: {e}")));
            }
        } else if r.report.is_some() {
            // Only the answer is awaited: nothing runs on the robot to cancel.
            self.complete_step();
        }
    }

    /// Handles what the robot sent, waiting up to `wait` for the first event, and
    /// returns what happened since the last call. It returns within [`POLL_WORK`] of
    /// the first event even while the robot floods, so that the caller still hears its
    /// own person (`:quit`); what is left waits for the next call.
    pub fn poll(&mut self, wait: Duration) -> Vec<Note> {
        let mut first = true;
        let mut until = None;
        loop {
            let timeout = if first { wait } else { Duration::ZERO };
            first = false;
            match self.robot.next_event(timeout) {
                Some(e) => self.event(e),
                None => break,
            }
            let until = *until.get_or_insert_with(|| Instant::now() + POLL_WORK);
            if Instant::now() >= until {
                break;
            }
        }
        self.verdicts();
        self.check_unanswered();
        self.check_timeout();
        self.check_resync();
        self.advance();
        std::mem::take(&mut self.notes)
    }

    /// What happened since the last call, without waiting for the robot.
    pub fn notes(&mut self) -> Vec<Note> {
        std::mem::take(&mut self.notes)
    }

    /// Who the robot waits for, and about what: (person, thing).
    pub fn question(&self) -> Option<(String, String)> {
        let r = self.current.as_ref()?.running.as_ref()?;
        if r.answer.is_some() {
            return None;
        }
        r.asked.clone()
    }

    /// Whether an order is being served or waits.
    pub fn busy(&self) -> bool {
        self.current.is_some() || !self.orders.is_empty()
    }

    /// The belief state.
    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn description(&self) -> &Description {
        &self.description
    }

    pub fn home(&self) -> &Home {
        &self.home
    }

    /// The thing symbols of a kind the robot has made or may make first.
    pub fn things_of(&self, kind: &str) -> Vec<String> {
        self.symbols
            .of_kind(kind)
            .map(|t| t.symbol.clone())
            .collect()
    }

    /// Which of the laws' names play the executive's roles.
    pub fn roles(&self) -> &Roles {
        &self.roles
    }

    /// What the robot tells people from, now.
    fn teller(&self) -> report::Teller<'_> {
        report::Teller {
            home: &self.home,
            roles: &self.roles,
            state: &self.state,
            people: &self.people,
            knowledge: &self.knowledge,
            symbols: &self.symbols,
        }
    }

    /// What the robot believes, one line a fact: where things are, which planes are
    /// where, what it still has to search.
    pub fn beliefs(&self) -> Vec<String> {
        let names = speech::Names {
            home: &self.home,
            roles: &self.roles,
        };
        let mut out = Vec::new();
        let role = |c: &steward_reasoner::asp::Term| {
            FluentRole::ALL
                .into_iter()
                .find(|r| self.roles.plays(c, *r))
        };
        for (c, v) in self.state.values() {
            let args: Vec<String> = c.args().iter().map(ToString::to_string).collect();
            let is_true = v.name() == Some("true");
            match (role(c), args.as_slice()) {
                (Some(FluentRole::BelievedAt), [o, l])
                    if is_true && self.home.room(l).is_none() =>
                {
                    out.push(format!("{o} is {}", names.at(l)))
                }
                (Some(FluentRole::BelievedAt), [o, l]) if is_true => {
                    out.push(format!("{o} is {} (not sure where)", names.at(l)))
                }
                (Some(FluentRole::PlaneBelieved), [p]) if is_true => {
                    let on = self
                        .symbols
                        .plane_of(p)
                        .map(|x| names.place(&x.furniture))
                        .unwrap_or_default();
                    out.push(format!("{p} is a plane of {on}"))
                }
                (Some(FluentRole::BelievedDistance), [o, d]) if is_true => {
                    out.push(format!("{o} is at distance {d}"))
                }
                (Some(FluentRole::NeedsSearch), [o]) if is_true => {
                    out.push(format!("{o} must be searched for"))
                }
                (Some(FluentRole::Searched), [o, f]) if is_true => {
                    out.push(format!("{o} is not {}", names.at(f)))
                }
                (Some(FluentRole::RobotAt), []) => {
                    out.push(format!("I am at {}", names.place(&v.to_string())))
                }
                _ => {}
            }
        }
        out
    }

    /// Whether the rest of a plan is checked in the background.
    pub fn validates(&self) -> bool {
        self.validator.is_some()
    }

    /// What the executive is doing now.
    pub fn phase(&self) -> Phase {
        match self.presence {
            Presence::Away => return Phase::RobotAway,
            Presence::Resyncing { until } => return Phase::Resyncing { until },
            Presence::Here => {}
        }
        let Some(c) = &self.current else {
            return match self.orders.front() {
                Some(o) => Phase::Planning { order: o.id },
                None => Phase::Idle,
            };
        };
        let Some(r) = &c.running else {
            return Phase::Planning { order: c.order.id };
        };
        if let (Some(why), Some(since)) = (&r.cancelled_because, r.cancelled_at) {
            return Phase::Cancelling {
                order: c.order.id,
                action: r.call.clone(),
                since,
                why: why.clone(),
            };
        }
        let awaiting = match &r.asked {
            Some((person, thing)) if r.answer.is_none() => Awaiting::Answer {
                person: person.clone(),
                thing: thing.clone(),
            },
            _ => Awaiting::Result,
        };
        Phase::Acting {
            order: c.order.id,
            action: r.call.clone(),
            awaiting,
        }
    }

    /// The order being served and the step of its plan the robot is at, if any.
    pub fn doing(&self) -> Option<Doing> {
        let c = self.current.as_ref()?;
        let (step, action) = c.plan.steps().find(|(i, _)| *i >= c.step)?;
        Some(Doing {
            order: c.order.id,
            speaker: c.order.speaker.clone(),
            text: c.order.text.clone(),
            step,
            action: action.clone(),
        })
    }

    /// The plan being carried out, one action a line, the current one marked.
    pub fn plan_lines(&self) -> Vec<String> {
        let Some(c) = &self.current else {
            return vec![];
        };
        let mut out = vec![format!(
            "order {} ({}): {}",
            c.order.id, c.order.speaker, c.order.text
        )];
        for (i, a) in c.plan.steps() {
            let mark = if i == c.step {
                "->"
            } else if i < c.step {
                "ok"
            } else {
                "  "
            };
            out.push(format!("{mark} {i:>2}  {a}"));
        }
        for o in &self.orders {
            out.push(format!("then order {} ({}): {}", o.id, o.speaker, o.text));
        }
        out
    }
}

/// How many people a goal describes without naming them: its variables of a sort that
/// holds the guests (`person(P), person(P1)`: two).
fn described_people(goal: &Goal, d: &steward_reasoner::bc::Description, guest: usize) -> usize {
    let mut vars = std::collections::BTreeSet::new();
    for r in &goal.rules {
        for l in &r.body {
            if let steward_reasoner::goal::GoalLit::Sort {
                sort,
                term,
                negated: false,
            } = l
                && d.is_subsort(guest, *sort)
            {
                vars.insert(term.to_string());
            }
        }
    }
    vars.len()
}
