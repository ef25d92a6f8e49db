//! Background validation of the rest of a plan (the paper's section 4): each time what
//! the robot perceives changes its state, the remaining actions are projected from the
//! new state on a thread of their own, with a clingo control of their own. If the goal
//! no longer follows, or a shorter plan now exists, the executive is told, cancels the
//! current action and replans.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};
use std::thread::JoinHandle;
use steward_core::robot::ActionCall;
use steward_reasoner::bc::Description;
use steward_reasoner::planner::{GoalId, Limits, Outcome, Planner, Target};
use steward_reasoner::state::State;
use steward_reasoner::translate::Program;

/// What to check: the remaining actions from a state, for a goal, in a focused domain.
pub struct Request {
    pub generation: u64,
    /// Identifies the domain and goal; a new key makes the validator ground afresh.
    pub key: String,
    pub description: Arc<Description>,
    pub program: Arc<Program>,
    pub target: Arc<Target>,
    pub state: State,
    pub remaining: Vec<Vec<ActionCall>>,
    pub limits: Limits,
}

/// The validator's answer for one generation.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// The rest of the plan still reaches the goal, and nothing shorter does.
    Holds { generation: u64 },
    /// From what is now known, the rest of the plan no longer reaches the goal.
    GoalLost { generation: u64 },
    /// A plan shorter than the rest of the current one exists.
    Shorter { generation: u64, length: usize },
    /// The check itself failed; the plan goes on.
    Error { generation: u64, message: String },
}

/// The handle of the validator thread.
pub struct Validator {
    requests: Option<Sender<Request>>,
    verdicts: Receiver<Verdict>,
    thread: Option<JoinHandle<()>>,
}

impl Validator {
    pub fn start() -> Validator {
        let (tx, rx) = channel::<Request>();
        let (vtx, vrx) = channel();
        let thread = std::thread::Builder::new()
            .name("steward-validator".into())
            .spawn(move || run(rx, vtx))
            .expect("the validator thread starts");
        Validator {
            requests: Some(tx),
            verdicts: vrx,
            thread: Some(thread),
        }
    }

    /// Asks for a check; an older request still waiting is superseded.
    pub fn check(&self, r: Request) {
        if let Some(tx) = &self.requests {
            let _ = tx.send(r);
        }
    }

    /// A verdict, if one is ready.
    pub fn verdict(&self) -> Option<Verdict> {
        self.verdicts.try_recv().ok()
    }
}

impl Drop for Validator {
    fn drop(&mut self) {
        drop(self.requests.take());
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn run(requests: Receiver<Request>, verdicts: Sender<Verdict>) {
    let mut current: Option<(String, Planner, GoalId)> = None;
    while let Ok(mut r) = requests.recv() {
        // Only the newest state matters.
        while let Ok(newer) = requests.try_recv() {
            r = newer;
        }
        let generation = r.generation;
        let verdict = (|| -> Result<Verdict, String> {
            if current.as_ref().is_none_or(|(k, _, _)| *k != r.key) {
                let target = Target::clone(&r.target);
                let (p, g) = Planner::for_target(&r.description, &r.program, target)
                    .map_err(|e| e.to_string())?;
                current = Some((r.key.clone(), p, g));
            }
            let (_, planner, goal) = current.as_mut().expect("made above");
            let projection = planner
                .project(*goal, &r.state, &r.remaining)
                .map_err(|e| e.to_string())?;
            if !projection.goal_in_some_world {
                return Ok(Verdict::GoalLost { generation });
            }
            let rest = r.remaining.len();
            if rest >= 2 {
                let limits = Limits {
                    max_steps: rest as u32 - 1,
                    ..r.limits
                };
                if let Outcome::Plan(p) = planner
                    .plan(*goal, &r.state, &limits)
                    .map_err(|e| e.to_string())?
                {
                    return Ok(Verdict::Shorter {
                        generation,
                        length: p.len(),
                    });
                }
            }
            Ok(Verdict::Holds { generation })
        })()
        .unwrap_or_else(|message| {
            current = None;
            Verdict::Error {
                generation,
                message,
            }
        });
        if verdicts.send(verdict).is_err() {
            return;
        }
    }
}
