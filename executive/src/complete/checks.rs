//! The rest of the plan checked in the background, and the running action stopped
//! when a check says to plan again or the robot is late with its result.

use crate::validate::{Request, Verdict};
use crate::{Executive, Note, Replan};
use std::sync::Arc;
use std::time::Instant;
use steward_reasoner::focus::narrow;

impl Executive {
    /// Asks the validator about the rest of the current plan from the current state.
    pub(crate) fn validate(&mut self) {
        let Some(c) = &self.current else { return };
        if self.validator.is_none() || self.presence.resyncing() || c.step >= c.plan.len() {
            return;
        }
        let kept = c.kept.clone();
        let remaining = c.plan.actions[c.step..].to_vec();
        let order_id = c.order.id;
        let goal = c.order.goal.clone();
        let state = narrow(&self.description, &kept, &self.state).state;
        let Ok(f) = self
            .cache
            .get(&self.description, &kept, self.reasoning_deadline())
        else {
            return;
        };
        self.generation += 1;
        let request = Request {
            generation: self.generation,
            key: format!("{}#{order_id}#{}", f.key(), self.made),
            description: Arc::clone(&f.description),
            program: Arc::clone(&f.program),
            target: Arc::new(goal.into()),
            state,
            remaining,
            limits: self.config.limits,
        };
        if let Some(v) = &self.validator {
            v.check(request);
        }
    }

    pub(crate) fn verdicts(&mut self) {
        let Some(v) = &self.validator else { return };
        let mut latest = None;
        while let Some(verdict) = v.verdict() {
            latest = Some(verdict);
        }
        let reason = match latest {
            Some(Verdict::GoalLost { generation }) if generation == self.generation => {
                Replan::PlanBroken {
                    seen: self.last_learned.clone(),
                }
            }
            Some(Verdict::Shorter { generation, .. }) if generation == self.generation => {
                Replan::Shorter
            }
            Some(Verdict::Error { message, .. }) => {
                self.notes.push(Note::Problem(format!(
                    "checking the plan failed: {message}"
                )));
                return;
            }
            _ => return,
        };
        self.interrupt(reason);
    }

    /// Stops the current action to replan.
    pub(crate) fn interrupt(&mut self, reason: Replan) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        match c.running.as_mut() {
            Some(r) if r.cancelled_because.is_none() => {
                r.cancelled_because = Some(reason);
                r.cancelled_at = Some(Instant::now());
                let id = r.id;
                if let Err(e) = self.robot.cancel(id) {
                    self.notes
                        .push(Note::Problem(format!("could not cancel {id}: {e}")));
                }
            }
            Some(_) => {}
            None => self.replan(reason),
        }
    }

    pub(crate) fn check_timeout(&mut self) {
        if !self.presence.ready() {
            return;
        }
        let grace = self.config.cancel_grace;
        let running = self.current.as_ref().and_then(|c| c.running.as_ref());
        let late = running.and_then(|r| {
            (r.report.is_none() && r.deadline.passed()).then(|| Replan::NoAnswer {
                action: r.call.clone(),
                waited: r.deadline.given,
            })
        });
        let unanswered = running.is_some_and(|r| {
            r.report.is_none() && r.cancelled_at.is_some_and(|t| t.elapsed() > grace)
        });
        if unanswered {
            // A robot that does not answer a cancel must not hold the order for ever: its
            // result, if it comes, is skipped as one no longer waited for.
            let Some(r) = self.current.as_mut().and_then(|c| c.running.take()) else {
                return;
            };
            self.notes.push(Note::Problem(format!(
                "the robot did not answer the cancel of {} ({}) within {} s; I go on without its result",
                r.id,
                r.call,
                grace.as_secs_f64()
            )));
            let reason = r.cancelled_because.clone().unwrap_or(Replan::NoAnswer {
                action: r.call.clone(),
                waited: r.deadline.given,
            });
            self.failed(&r, reason);
            return;
        }
        if let Some(why) = late {
            self.interrupt(why);
        }
    }

    /// Whether the rest of the current plan reaches the goal from the current state.
    pub(crate) fn rest_still_works(&mut self) -> bool {
        let Some(c) = &self.current else { return false };
        let (kept, order_id, rest) = (
            c.kept.clone(),
            c.order.id,
            c.plan.actions[c.step..].to_vec(),
        );
        let goal = c.order.goal.clone();
        let state = narrow(&self.description, &kept, &self.state).state;
        let Ok(f) = self
            .cache
            .get(&self.description, &kept, self.reasoning_deadline())
        else {
            return false;
        };
        let g = match f.goals.get(&order_id) {
            Some(g) => *g,
            None => match f.planner.add(goal.clone()) {
                Ok(g) => {
                    f.goals.insert(order_id, g);
                    g
                }
                Err(_) => return false,
            },
        };
        f.planner
            .project(g, &state, &rest)
            .is_ok_and(|p| p.goal_in_some_world)
    }
}
