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
mod inspect;
mod lifecycle;
pub mod memory;
mod notes;
mod orders;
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
    /// The last action that failed, why, and how many times in a row it failed so: the
    /// same failure twice (a grasp's, three times) means giving up.
    last_failure: Option<(ActionCall, Replan, u32)>,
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
}
