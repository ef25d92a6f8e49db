//! The executive's loop, step by step: plan an order, start each action, complete it
//! when its result (and, for a question, the answer) is in, progress and compare the
//! state, replan on a difference that matters, finish or give up.

use super::roles::{ActionRole, FluentRole};
use super::speech::Names;

use super::focused::plan_kept;
use super::{Abandoned, Current, Executive, Note, Order, Replan, Running, Served};
use std::collections::BTreeSet;
use std::time::Instant;
use steward_core::robot::{ActionCall, ActionRequest, Outcome as ActOutcome, RobotEvent, Target};
use steward_reasoner::asp::Term;
use steward_reasoner::domain::described;
use steward_reasoner::focus::narrow;
use steward_reasoner::goal::GoalLit;
use steward_reasoner::planner::{Limits, Outcome, Plan, PlanError};
use steward_reasoner::state::{State, show};

use super::Deadline;

mod events;
mod forget;

/// How often an order may forget where it did not find people, to look again.
const LOOK_AGAIN: u32 = 3;

impl Executive {
    /// Starts what can be started: the next order when none is served, the next action
    /// when none runs.
    pub(super) fn advance(&mut self) {
        while self.presence.ready() {
            if let Some(c) = &self.current {
                if c.running.is_none()
                    && let Some(by) = c.order.stopped.clone()
                {
                    // Stopped between two actions, or its cancelled action is over.
                    let c = self.current.take().expect("checked above");
                    self.give_up(&c.order, Abandoned::Cancelled { by });
                    continue;
                }
                if c.running.is_none() {
                    self.start_step();
                    if self.current.as_ref().is_some_and(|c| c.running.is_none()) {
                        continue;
                    }
                }
                return;
            }
            let Some(mut order) = self.orders.pop_front() else {
                return;
            };
            // Whom the robot asked about what is bookkeeping of one order: a new order
            // may ask again (an order taken back from a memory is not new).
            let asked: Vec<Term> = self
                .state
                .values()
                .filter(|(c, v)| self.roles.plays(c, FluentRole::Asked) && v.name() == Some("true"))
                .filter(|_| !order.resumed)
                .map(|(c, _)| c.clone())
                .collect();
            for c in asked {
                self.state.set(c, Term::sym("false"));
            }
            // What was handed over while this order waited is no longer there to be
            // brought: the order may need a thing not seen yet.
            self.ensure_instances(&order.goal);
            if let Some((plan, kept)) = self.plan_for(&mut order) {
                self.current = Some(Current {
                    order,
                    plan,
                    step: 0,
                    kept,
                    running: None,
                });
            }
        }
    }

    /// A plan for an order from the current state, or `None` after saying why not.
    fn plan_for(&mut self, order: &mut Order) -> Option<(Plan, BTreeSet<Term>)> {
        let kept = plan_kept(&self.description, &self.roles, &order.goal, &self.state);
        let narrowed = narrow(&self.description, &kept, &self.state).state;
        // One budget for the whole: grounding the focused domain, then the search in
        // what is left of it.
        let start = Instant::now();
        let deadline = self.reasoning_deadline();
        let budget = self.config.limits.budget;
        let result = (|| {
            let f = self.cache.get(&self.description, &kept, deadline)?;
            let goal = match f.goals.get(&order.id) {
                Some(g) => *g,
                None => {
                    let g = f.planner.add(order.goal.clone())?;
                    f.goals.insert(order.id, g);
                    g
                }
            };
            let limits = Limits {
                budget: budget.saturating_sub(start.elapsed()),
                ..self.config.limits
            };
            f.planner.plan(goal, &narrowed, &limits)
        })();
        match result {
            Ok(Outcome::Timeout { .. }) | Err(PlanError::OutOfTime { .. }) => {
                self.give_up(order, Abandoned::Timeout { budget });
                None
            }
            Ok(Outcome::Plan(plan)) => {
                self.notes.push(Note::Planned {
                    order: order.id,
                    actions: plan.steps().map(|(_, a)| a.to_string()).collect(),
                    assumed: plan.assumed.iter().map(|(c, v)| show(c, v)).collect(),
                    millis: plan.stats.total.as_secs_f64() * 1000.0,
                    stats: plan.stats,
                });
                Some((plan, kept))
            }
            Ok(Outcome::NoPlan { .. }) if self.look_again(order) => self.plan_for(order),
            Ok(outcome) => {
                let why = self.why_not(order, &outcome);
                self.give_up(order, why);
                None
            }
            Err(e) => {
                self.notes
                    .push(Note::Problem(format!("planning failed: {e}")));
                let why = match e {
                    // The plan was checked and found wrong before a single action of it.
                    PlanError::Unsound { .. } => Abandoned::Unsound,
                    _ => Abandoned::Internal,
                };
                self.give_up(order, why);
                None
            }
        }
    }

    /// Why an order has no plan.
    fn why_not(&self, order: &Order, outcome: &Outcome) -> Abandoned {
        match outcome {
            Outcome::NoPlan { max_steps, .. } => {
                let kinds = goal_kinds(&order.goal, &self.description);
                let searched = kinds
                    .first()
                    .map(|k| self.searched_for(k))
                    .unwrap_or_default();
                // "I could not find it" only once the robot has asked or looked: an
                // order with no plan from the start ("take the pepsi from Bob") asks for
                // what no action does.
                let tried = order.replans > 0 || !searched.is_empty();
                match kinds.into_iter().next() {
                    Some(kind) if tried => Abandoned::NotFound {
                        kind,
                        searched,
                        slipped: order.slipped,
                    },
                    _ => Abandoned::NoPlan {
                        max_steps: *max_steps,
                    },
                }
            }
            Outcome::Timeout { budget, .. } => Abandoned::Timeout { budget: *budget },
            Outcome::Inconsistent { .. } => Abandoned::Inconsistent,
            Outcome::Plan(_) => Abandoned::Internal,
        }
    }

    /// The furniture searched for things of `kind`, each once.
    fn searched_for(&self, kind: &str) -> Vec<String> {
        let things = self.things_of(kind);
        let mut searched: Vec<String> = self
            .state
            .values()
            .filter(|(c, v)| self.roles.plays(c, FluentRole::Searched) && v.name() == Some("true"))
            .filter(|(c, _)| {
                c.args()
                    .first()
                    .is_some_and(|o| things.contains(&o.to_string()))
            })
            .filter_map(|(c, _)| c.args().get(1).map(ToString::to_string))
            .collect();
        let mut seen = std::collections::BTreeSet::new();
        searched.retain(|f| seen.insert(f.clone()));
        searched
    }

    /// Ends an order unserved. The caller says why to the person (the English is the
    /// conversation's).
    pub(super) fn give_up(&mut self, order: &Order, why: Abandoned) {
        self.between_orders();
        self.notes.push(Note::GaveUp {
            order: order.id,
            speaker: order.speaker.clone(),
            why,
        });
    }

    /// Starts the action of the current step, or finishes the order after the last.
    fn start_step(&mut self) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        while c.step < c.plan.len() && c.plan.actions[c.step].is_empty() {
            c.step += 1;
        }
        if c.step >= c.plan.len() {
            self.finish();
            return;
        }
        let call = c.plan.actions[c.step][0].clone();
        if c.plan.actions[c.step].len() > 1 {
            self.notes.push(Note::Problem(format!(
                "step {} has several actions; the robot does them one at a time",
                c.step
            )));
        }
        let id = steward_core::robot::ActionId(self.next_action);
        self.next_action += 1;
        let arg = |i: usize| call.args.get(i).cloned().unwrap_or_default();
        let role = self.roles.role_of(&call.name);
        let request = self.request(id, &call, role);
        let say = request.say.clone();
        if let Err(e) = self.robot.start(&request) {
            self.notes
                .push(Note::Problem(format!("could not start {call}: {e}")));
            self.presence = super::Presence::Away;
            self.notes.push(Note::RobotLost);
            return;
        }
        let from = self
            .state
            .get(&self.roles.robot_at())
            .map(ToString::to_string);
        let asked = (role == Some(ActionRole::AskWhere)).then(|| (arg(1), arg(0)));
        self.notes.push(Note::Started {
            id,
            action: call.clone(),
        });
        if let Some(text) = say {
            self.notes.push(Note::Said {
                to: call.args.last().cloned(),
                text,
            });
        }
        if let Some((person, thing)) = &asked {
            let kind = self
                .symbols
                .thing(thing)
                .map(|t| t.kind.clone())
                .unwrap_or_default();
            self.notes.push(Note::Asking {
                person: person.clone(),
                thing: thing.clone(),
                kind,
            });
        }
        let c = self.current.as_mut().expect("checked above");
        c.running = Some(Running {
            id,
            deadline: Deadline::new(self.config.deadlines.of(role, &self.home)),
            call,
            report: None,
            asked,
            answer: None,
            silence: Default::default(),
            from,
            cancelled_because: None,
            cancelled_at: None,
            stop_is_done: false,
        });
    }

    /// What the robot is asked to do for a step: the action by its role's verb, what to
    /// say and report, the robot's tracks of the people it is about, and the thing it
    /// is about as the robot saw it.
    fn request(
        &self,
        id: steward_core::robot::ActionId,
        call: &ActionCall,
        role: Option<ActionRole>,
    ) -> ActionRequest {
        let names = Names {
            home: &self.home,
            roles: &self.roles,
        };
        let arg = |i: usize| call.args.get(i).cloned().unwrap_or_default();
        let (say, report) = match role {
            Some(ActionRole::AskWhere) => (Some(names.ask_where(&arg(0), &arg(1))), None),
            Some(ActionRole::AskOrder) => (Some(names.ask_order(&arg(0))), None),
            _ => match self.teller().tell(call) {
                Some((said, value)) => (Some(said), value),
                None => (None, None),
            },
        };
        // The robot's own tracks of the people the action is about.
        let tracks = call
            .args
            .iter()
            .filter_map(|a| self.people.track(a).map(|t| (a.clone(), t.to_string())))
            .collect();
        let target = call
            .args
            .first()
            .and_then(|a| self.symbols.thing(a))
            .map(|t| Target {
                kind: t.kind.clone(),
                position: t.position,
            });
        // The robot knows the action by its role's verb, whatever the laws call it.
        let wire = ActionCall::new(self.roles.verb(&call.name), call.args.clone());
        ActionRequest {
            id,
            call: wire,
            say,
            target,
            tracks,
            report,
        }
    }

    /// Without cautious reasoning: every value a static law could derive and that was
    /// not observed itself is left open, for the planner to choose in a possible world
    /// that fits the laws.
    pub(super) fn open_derivable(&mut self) {
        let d = &self.description;
        let heads: BTreeSet<(String, usize)> = d
            .laws
            .iter()
            .filter(|l| !l.dynamic)
            .filter_map(|l| l.head.as_ref())
            .map(|h| &d.constants[h.constant])
            .filter(|c| c.kind != steward_reasoner::bc::ConstKind::Rigid)
            .map(|c| (c.name.clone(), c.args.len()))
            .collect();
        let open: Vec<Term> = self
            .state
            .values()
            .map(|(c, _)| c)
            .chain(self.state.exclusions().map(|(c, _)| c))
            .filter(|c| {
                heads.contains(&(c.name().unwrap_or_default().to_string(), c.args().len()))
                    && !self.observed.contains(*c)
            })
            .cloned()
            .collect();
        for c in open {
            self.state.forget(&c);
        }
    }

    /// Forgets the values of statically determined fluents: what the laws derive again
    /// from the rest.
    pub(super) fn forget_derived(&mut self) {
        let derived: Vec<Term> = self
            .state
            .values()
            .filter(|(c, _)| {
                let key = (c.name().unwrap_or_default().to_string(), c.args().len());
                self.description.const_index.get(&key).is_some_and(|&i| {
                    self.description.constants[i].kind == steward_reasoner::bc::ConstKind::SdFluent
                })
            })
            .map(|(c, _)| c.clone())
            .collect();
        for c in derived {
            self.state.forget(&c);
        }
    }

    /// Remakes the domain when the robot made symbols for things or planes it saw.
    pub(super) fn remake_domain(&mut self) {
        if self.symbols.made + self.people.made != self.made {
            self.redescribe();
        }
    }

    /// Makes the domain again from the home (with the people of this run), the laws and
    /// the symbols made so far.
    pub(super) fn redescribe(&mut self) {
        let made = self.symbols.made + self.people.made;
        let mut extra = self.symbols.beyond(&self.home);
        extra.guests = self.people.guests.clone();
        match described(&self.home, &self.laws, &extra) {
            Ok(d) => {
                // The shared initial state: focusing the next plan needs it too.
                self.state.fill_from(&State::initial_shared(&d));
                self.cache.redescribed(&d);
                self.description = d;
                self.made = made;
            }
            Err(e) => self
                .notes
                .push(Note::Problem(format!("could not add the new symbols: {e}"))),
        }
    }

    /// No plan is left, and people the robot looked for are ruled out of sites: people
    /// move and looks miss, so it forgets where it did not find them, and may look
    /// everywhere again; at most [`LOOK_AGAIN`] times an order. Whether it did.
    fn look_again(&mut self, order: &mut Order) -> bool {
        if order.looked_again >= LOOK_AGAIN {
            return false;
        }
        let mut ruled_out = State::new();
        for (c, v) in self.state.exclusions() {
            if self.roles.plays(c, FluentRole::PersonAt) && self.state.get(c).is_none() {
                ruled_out.exclude(c.clone(), v.clone());
            }
        }
        let (open, who) = crate::complete::people_move(&self.state, &ruled_out, &self.roles);
        if who.is_empty() {
            return false;
        }
        order.looked_again += 1;
        self.state = open;
        self.notes.push(Note::Learned(vec![format!(
            "I have not found {} where I looked: people move, so I look again",
            who.join(" or ")
        )]));
        true
    }

    /// Plans the current order again from the current state.
    pub(super) fn replan(&mut self, reason: Replan) {
        let Some(mut c) = self.current.take() else {
            return;
        };
        if let Some(by) = c.order.stopped.clone() {
            self.give_up(&c.order, Abandoned::Cancelled { by });
            return;
        }
        c.order.replans += 1;
        c.order.reasons.push(reason.clone());
        // A verdict on the old plan, still on its way, must not stop the new one.
        self.generation += 1;
        self.notes.push(Note::Replanning {
            order: c.order.id,
            reason: reason.clone(),
        });
        if c.order.replans > self.config.max_replans {
            let why = Abandoned::TooManyReplans {
                attempts: c.order.replans,
                last: reason,
            };
            self.give_up(&c.order, why);
            return;
        }
        if let Some((plan, kept)) = self.plan_for(&mut c.order) {
            self.current = Some(Current {
                order: c.order,
                plan,
                step: 0,
                kept,
                running: None,
            });
        }
    }

    /// The order's last action is done.
    fn finish(&mut self) {
        let Some(c) = self.current.take() else { return };
        self.between_orders();
        let handed = c
            .plan
            .steps()
            .filter(|(_, a)| self.roles.is(&a.name, ActionRole::HandOver))
            .last()
            .map(|(_, a)| a.clone());
        let served = match handed {
            Some(a) if a.args.len() == 2 => Served::Delivered {
                thing: a.args[0].clone(),
                person: a.args[1].clone(),
            },
            _ if c.plan.is_empty() => Served::AlreadyDone,
            _ => Served::Done {
                text: c.order.text.clone(),
            },
        };
        self.served(&c.order, served);
    }

    /// Ends an order served. The caller says so to the person.
    pub(super) fn served(&mut self, order: &Order, served: Served) {
        self.notes.push(Note::Finished {
            order: order.id,
            speaker: order.speaker.clone(),
            served,
        });
    }
}

/// The kinds or categories a goal asks for (`pepsi` for `pepsi(O)`).
pub(super) fn goal_kinds(
    goal: &steward_reasoner::goal::Goal,
    d: &steward_reasoner::bc::Description,
) -> Vec<String> {
    let mut out = Vec::new();
    for r in &goal.rules {
        for l in &r.body {
            if let GoalLit::Sort {
                sort,
                negated: false,
                ..
            } = l
            {
                out.push(d.sorts[*sort].name.clone());
            }
        }
    }
    out
}
