//! A step completed: its result and answer grounded into facts, the state progressed
//! by them, the goal by what now holds, and the step compared with what the plan
//! expected, or failed.

use crate::lifecycle::goal_kinds;
use crate::{Abandoned, ActionEnd, ActionRole, Difference, Executive, Note, Replan, Running};
use steward_core::robot::Outcome as ActOutcome;
use steward_reasoner::state::{State, show};

/// How many times in a row a grasp may fail the same way before the robot gives up.
const GRASP_TRIES: u32 = 3;

impl Executive {
    /// The current action's result (and answer) are in: ground, progress, compare.
    pub(crate) fn complete_step(&mut self) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        let Some(r) = c.running.take() else { return };
        let Some(report) = r.report.clone() else {
            return;
        };
        let ctx = crate::observe::Context {
            home: &self.home,
            roles: &self.roles,
            cfg: &self.config.ground,
        };
        let mut obs = crate::observe::result(
            &r.call,
            &report,
            &self.state,
            r.from.as_deref(),
            &ctx,
            &mut self.symbols,
        );
        if !obs.slipped.is_empty()
            && let Some(c) = self.current.as_mut()
        {
            c.order.slipped = true;
        }
        self.people_in(&r.call, &report, r.from.as_deref(), &mut obs);
        let rejected = match self.silence_of(&r) {
            Some((facts, why)) => {
                for (c, v) in facts.values() {
                    obs.facts.set(c.clone(), v.clone());
                }
                Some(why)
            }
            None => self.take_answer(&r, &mut obs),
        };
        let failure = failure_of(&r, &report.outcome, obs.failed.clone(), rejected);
        let outcome = match (&report.outcome, &failure) {
            (_, None) => ActionEnd::Succeeded,
            (ActOutcome::Cancelled, Some(why)) => ActionEnd::Cancelled(why.clone()),
            (_, Some(why)) => ActionEnd::Failed(why.clone()),
        };
        self.notes.push(Note::Ended {
            id: r.id,
            action: r.call.clone(),
            outcome,
        });
        self.remake_domain();
        let (kept, expected) = {
            let c = self.current.as_ref().expect("current");
            (
                c.kept.clone(),
                c.plan.states.get(c.step + 1).cloned().unwrap_or_default(),
            )
        };
        let effects = if failure.is_some() {
            None
        } else {
            Some(&r.call)
        };
        if let Err(e) = self.apply(&obs.facts, &kept, Some(effects)) {
            self.notes.push(Note::Problem(e));
        }
        if failure.is_some() {
            self.forget_where(&r.call);
        }
        self.progress_goal();
        self.learned(&r, &obs, failure.is_none());
        match failure {
            Some(why) => self.failed(&r, why),
            None => self.compare(&r, &obs, &expected),
        }
    }

    /// What the step showed and was told, as notes; and after a person helped, the
    /// failure before is forgotten: the grasp that stuck the arm may stick it again, and
    /// that is no longer the same failure twice (the robot can ask again).
    fn learned(&mut self, r: &Running, obs: &crate::observe::Observed, succeeded: bool) {
        if !obs.seen.is_empty() {
            self.notes.push(Note::Learned(obs.seen.clone()));
        }
        if !obs.told.is_empty() {
            self.notes.push(Note::Told(obs.told.clone()));
        }
        if succeeded
            && self.roles.is(&r.call.name, ActionRole::AskHelp)
            && let Some(c) = self.current.as_mut()
        {
            c.order.last_failure = None;
        }
    }

    /// The answer to the action's question, into what was observed, unless it
    /// contradicts what the robot knows: then set aside, and why (the step failed).
    fn take_answer(&mut self, r: &Running, obs: &mut crate::observe::Observed) -> Option<Replan> {
        let answer = r.answer.as_ref()?;
        let kept = self
            .current
            .as_ref()
            .map(|c| c.kept.clone())
            .unwrap_or_default();
        let mut with = obs.facts.clone();
        for (k, v) in answer.values() {
            with.set(k.clone(), v.clone());
        }
        for (k, v) in answer.exclusions() {
            with.exclude(k.clone(), v.clone());
        }
        // An answer that contradicts what the robot knows is set aside (unless what
        // the robot saw does too: then the answer is not to blame).
        let blame = !self.fits(&with, &kept).unwrap_or(true)
            && self.fits(&obs.facts, &kept).unwrap_or(false);
        match (&r.asked, blame) {
            (Some((person, _)), true) => {
                self.set_aside(person, answer);
                Some(Replan::AnswerContradicts {
                    person: person.clone(),
                })
            }
            _ => {
                obs.facts = with;
                obs.told.extend(answer.values().map(|(k, v)| show(k, v)));
                None
            }
        }
    }

    /// The step failed: plan again, or, when the same action failed the same way twice
    /// in a row (a grasp, three times), give up and say why.
    pub(super) fn failed(&mut self, r: &Running, why: Replan) {
        // A grasp that closed on nothing is bad luck as often as not, and teams try a
        // grasp a third time; anything else failing the same way again (a grasp the
        // robot gives no answer to included) is something the robot cannot get past.
        let tries = if self.roles.is(&r.call.name, ActionRole::Grasp)
            && matches!(why, Replan::Failed { .. })
        {
            GRASP_TRIES
        } else {
            2
        };
        let c = self.current.as_mut().expect("current");
        // (An action at another place, as a search goes on, is not the same failure.)
        let mut key = r.call.clone();
        key.args.push(r.from.clone().unwrap_or_default());
        let times = match &c.order.last_failure {
            Some((a, w, n)) if *a == key && *w == why => n + 1,
            _ => 1,
        };
        let again = times >= tries;
        c.order.last_failure = Some((key, why.clone(), times));
        if c.order.failures.last() != Some(&why) {
            c.order.failures.push(why.clone());
        }
        // An action the executive cancelled to plan better is no failure; one that
        // went unanswered is, and twice unanswered the robot cannot get past it.
        let counts = r
            .cancelled_because
            .as_ref()
            .is_none_or(|w| matches!(w, Replan::NoAnswer { .. }));
        if !again || !counts {
            self.replan(why);
            return;
        }
        let c = self.current.take().expect("current");
        let kind = goal_kinds(&c.order.goal, &self.description)
            .into_iter()
            .next();
        // What went wrong, from the first of the failures that led here.
        let n = c.order.failures.len();
        let reasons = c.order.failures[n.saturating_sub(2)..].to_vec();
        self.notes.push(Note::Replanning {
            order: c.order.id,
            reason: Replan::FailedAgain(Box::new(why)),
        });
        self.give_up(&c.order, Abandoned::Failed { kind, reasons });
    }

    /// The step succeeded: on to the next, unless what was observed differs from what
    /// the plan expected in a way that breaks the rest of it.
    fn compare(&mut self, r: &Running, obs: &crate::observe::Observed, expected: &State) {
        let c = self.current.as_mut().expect("current");
        c.step += 1;
        let differs: Vec<Difference> = obs
            .facts
            .values()
            .filter_map(|(k, v)| {
                let e = expected.get(k).filter(|e| *e != v)?;
                Some(Difference {
                    fluent: k.clone(),
                    found: v.clone(),
                    expected: e.clone(),
                })
            })
            .collect();
        if differs.is_empty() {
            return;
        }
        // A difference matters only if the rest of the plan no longer reaches the goal.
        if self.rest_still_works() {
            self.notes.push(Note::Harmless(differs));
            return;
        }
        self.replan(Replan::Discrepancy {
            answer_of: r.asked.as_ref().map(|(person, _)| person.clone()),
            differs,
        });
    }

    /// The parts of the current order's goal that hold now are done: dropped from it, so
    /// that a replan does not go back for them ("meet Hayley at the couch, then find
    /// them in the kitchen": once met, she may leave the couch).
    fn progress_goal(&mut self) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        let Some(next) = c
            .order
            .goal
            .progress(&self.description, &self.state, &State::new())
        else {
            return;
        };
        c.order.goal = next;
        self.cache.forget_goal(c.order.id);
    }
}

/// Why a step failed, if it did: the robot's reason, what its report showed wrong, an
/// answer that could not be taken, or why the executive cancelled it. A person's stop of
/// an action that ends when told to is its success.
fn failure_of(
    r: &Running,
    outcome: &ActOutcome,
    seen_wrong: Option<String>,
    rejected: Option<Replan>,
) -> Option<Replan> {
    let failed = |reason: String| Replan::Failed {
        action: r.call.clone(),
        reason,
    };
    match outcome {
        ActOutcome::Succeeded => seen_wrong.map(failed).or(rejected),
        ActOutcome::Failed { reason } => Some(failed(reason.clone())),
        ActOutcome::Cancelled if r.stop_is_done => None,
        ActOutcome::Cancelled => Some(
            r.cancelled_because
                .clone()
                .unwrap_or_else(|| failed("it was cancelled".into())),
        ),
    }
}
