//! The executive's loop, step by step: plan an order, start each action, complete it
//! when its result (and, for a question, the answer) is in, progress and compare the
//! state, replan on a difference that matters, finish or give up.

use super::speech::Names;
use super::validate::{Request, Verdict};
use super::{Current, Executive, Note, Order, Running};
use crate::asp::Term;
use crate::domain::{Extra, serve_drink_with};
use crate::focus::{mentioned_in, narrow, needed};
use crate::goal::GoalLit;
use crate::planner::{Outcome, Plan};
use crate::robot::{ActionCall, ActionRequest, Outcome as ActOutcome, RobotEvent, Target};
use crate::state::{State, show};
use std::collections::BTreeSet;
use std::sync::Arc;
use std::time::Instant;

impl Executive {
    /// Starts what can be started: the next order when none is served, the next action
    /// when none runs.
    pub(super) fn advance(&mut self) {
        while self.robot_present {
            if let Some(c) = &self.current {
                if c.running.is_none() {
                    self.start_step();
                    if self.current.as_ref().is_some_and(|c| c.running.is_none()) {
                        continue;
                    }
                }
                return;
            }
            let Some(order) = self.orders.pop_front() else {
                return;
            };
            // Whom the robot asked about what is bookkeeping of one order: a new order
            // may ask again.
            let asked: Vec<Term> = self
                .state
                .values()
                .filter(|(c, v)| c.name() == Some("asked") && v.name() == Some("true"))
                .map(|(c, _)| c.clone())
                .collect();
            for c in asked {
                self.state.set(c, Term::sym("false"));
            }
            if let Some((plan, kept)) = self.plan_for(&order) {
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
    fn plan_for(&mut self, order: &Order) -> Option<(Plan, BTreeSet<Term>)> {
        let kept = needed(&self.description, &order.goal, &self.state);
        let narrowed = narrow(&self.description, &kept, &self.state).state;
        let limits = self.config.limits;
        let result = (|| {
            let f = self.cache.get(&self.description, &kept)?;
            let goal = match f.goals.get(&order.id) {
                Some(g) => *g,
                None => {
                    let part = order.goal.check_part(&f.description, &f.planner.next_tag());
                    let g = f.planner.add_goal_part(&part)?;
                    f.goals.insert(order.id, g);
                    g
                }
            };
            f.planner.plan(goal, &narrowed, &limits)
        })();
        match result {
            Ok(Outcome::Plan(plan)) => {
                self.notes.push(Note::Planned {
                    order: order.id,
                    actions: plan.steps().map(|(_, a)| a.to_string()).collect(),
                    assumed: plan.assumed.iter().map(|(c, v)| show(c, v)).collect(),
                    millis: plan.stats.total.as_secs_f64() * 1000.0,
                });
                Some((plan, kept))
            }
            Ok(outcome) => {
                let sentence = self.why_not(order, &outcome);
                self.give_up(order, sentence);
                None
            }
            Err(e) => {
                self.notes
                    .push(Note::Problem(format!("planning failed: {e}")));
                self.give_up(
                    order,
                    "I could not plan that: something went wrong inside me.".into(),
                );
                None
            }
        }
    }

    /// A sentence for an order that has no plan.
    fn why_not(&self, order: &Order, outcome: &Outcome) -> String {
        let names = Names { home: &self.home };
        match outcome {
            Outcome::NoPlan { max_steps, .. } => {
                let kinds = goal_kinds(&order.goal, &self.description);
                if let Some(kind) = kinds.first() {
                    let things = self.things_of(kind);
                    let mut searched: Vec<String> = self
                        .state
                        .values()
                        .filter(|(c, v)| c.name() == Some("searched") && v.name() == Some("true"))
                        .filter(|(c, _)| {
                            c.args()
                                .first()
                                .is_some_and(|o| things.contains(&o.to_string()))
                        })
                        .filter_map(|(c, _)| c.args().get(1).map(ToString::to_string))
                        .collect();
                    let mut seen = std::collections::BTreeSet::new();
                    searched.retain(|f| seen.insert(f.clone()));
                    let slipped = order
                        .reasons
                        .iter()
                        .any(|r| r.contains("slipped out of my basket"));
                    let sentence = names.not_found(kind, &searched);
                    if slipped {
                        format!(
                            "The {} slipped out of my basket, and {}",
                            names.kind(kind),
                            sentence.replacen(
                                "I could not find the",
                                "I could not find another",
                                1
                            )
                        )
                    } else {
                        sentence
                    }
                } else {
                    format!("I found no way to do that within {max_steps} steps.")
                }
            }
            Outcome::Timeout { budget, .. } => {
                format!(
                    "I could not work out how to do that in {:.0} seconds.",
                    budget.as_secs_f64()
                )
            }
            Outcome::Inconsistent { .. } => {
                "What I know contradicts itself, so I cannot plan that.".into()
            }
            Outcome::Plan(_) => String::new(),
        }
    }

    fn give_up(&mut self, order: &Order, sentence: String) {
        let _ = self.robot.say(&sentence, Some(&order.speaker));
        self.notes.push(Note::Said {
            to: Some(order.speaker.clone()),
            text: sentence.clone(),
        });
        self.notes.push(Note::GaveUp {
            order: order.id,
            sentence,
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
        let id = crate::robot::ActionId(self.next_action);
        self.next_action += 1;
        let names = Names { home: &self.home };
        let arg = |i: usize| call.args.get(i).cloned().unwrap_or_default();
        let say = match call.name.as_str() {
            "askobjloc" => Some(names.ask_where(&arg(0), &arg(1))),
            "askorder" => Some(names.ask_order(&arg(0))),
            _ => None,
        };
        let target = call
            .args
            .first()
            .and_then(|a| self.symbols.thing(a))
            .map(|t| Target {
                kind: t.kind.clone(),
                position: t.position,
            });
        let request = ActionRequest {
            id,
            call: call.clone(),
            say: say.clone(),
            target,
        };
        if let Err(e) = self.robot.start(&request) {
            self.notes
                .push(Note::Problem(format!("could not start {call}: {e}")));
            self.robot_present = false;
            self.notes.push(Note::RobotLost);
            return;
        }
        let from = self
            .state
            .get(&Term::sym("roboloc"))
            .map(ToString::to_string);
        let asked = (call.name == "askobjloc").then(|| (arg(1), arg(0)));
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
            call,
            started: Instant::now(),
            report: None,
            asked,
            answer: None,
            from,
            cancelled_because: None,
        });
    }

    pub(super) fn event(&mut self, e: RobotEvent) {
        match e {
            RobotEvent::Arrived => {
                if !self.robot_present {
                    self.robot_present = true;
                    self.notes.push(Note::RobotBack);
                    if let Some(c) = self.current.as_mut() {
                        c.running = None;
                        self.replan("the robot came back; I plan again from what I know".into());
                    }
                }
            }
            RobotEvent::Lost => {
                if self.robot_present {
                    self.robot_present = false;
                    self.notes.push(Note::RobotLost);
                }
            }
            RobotEvent::Result(report) => {
                let Some(r) = self
                    .current
                    .as_mut()
                    .and_then(|c| c.running.as_mut())
                    .filter(|r| r.id == report.id)
                else {
                    return;
                };
                let waits = r.asked.is_some()
                    && r.answer.is_none()
                    && report.outcome == ActOutcome::Succeeded;
                r.report = Some(report);
                if !waits {
                    self.complete_step();
                }
            }
            RobotEvent::Percept(p) => {
                let running = self
                    .current
                    .as_ref()
                    .and_then(|c| c.running.as_ref())
                    .map(|r| r.call.clone());
                let obs = super::observe::percept(
                    &p,
                    running.as_ref(),
                    &self.state,
                    &self.home,
                    &mut self.symbols,
                    &self.config.ground,
                );
                if !obs.facts.is_empty() {
                    self.learn(&obs.facts, obs.seen);
                }
            }
            RobotEvent::Heard(h) => self.notes.push(Note::Heard {
                speaker: h.speaker,
                text: h.text,
            }),
            RobotEvent::Skipped(why) => self.notes.push(Note::Problem(why)),
        }
    }

    /// Remakes the domain when the robot made symbols for things or planes it saw.
    pub(super) fn remake_domain(&mut self) {
        if self.symbols.made == self.made {
            return;
        }
        let base = super::symbols::Symbols::from_home(&self.home);
        let extra = Extra {
            things: self
                .symbols
                .things
                .iter()
                .filter(|t| base.thing(&t.symbol).is_none())
                .map(|t| (t.symbol.clone(), t.kind.clone()))
                .collect(),
            planes: self
                .symbols
                .planes
                .iter()
                .filter(|p| base.plane_of(&p.symbol).is_none())
                .map(|p| (p.symbol.clone(), p.furniture.clone()))
                .collect(),
        };
        match serve_drink_with(&self.home, self.laws.as_deref(), &extra) {
            Ok(d) => {
                for (c, v) in State::initial(&d).values() {
                    if self.state.get(c).is_none() {
                        self.state.set(c.clone(), v.clone());
                    }
                }
                self.description = d;
                self.cache.clear();
                self.made = self.symbols.made;
            }
            Err(e) => self
                .notes
                .push(Note::Problem(format!("could not add the new symbols: {e}"))),
        }
    }

    /// Applies facts to the state, closed under the static laws; `kept` adds things to
    /// reason about beyond those the facts mention.
    fn apply(
        &mut self,
        facts: &State,
        kept: &BTreeSet<Term>,
        effects_of: Option<Option<&ActionCall>>,
    ) -> Result<(), String> {
        let terms: Vec<&Term> = facts
            .values()
            .flat_map(|(c, v)| [c, v])
            .chain(facts.exclusions().flat_map(|(c, v)| [c, v]))
            .collect();
        let mut keep = mentioned_in(&self.description, &State::new(), &terms);
        keep.extend(kept.iter().cloned());
        let before = narrow(&self.description, &keep, &self.state).state;
        let f = self
            .cache
            .get(&self.description, &keep)
            .map_err(|e| e.to_string())?;
        let mut all = State::new();
        // The action's effects are what it changes in regular fluents; the values it
        // leaves as they were would only fight what was observed with them, and the
        // statically determined ones follow again from the rest.
        if let Some(action) = effects_of
            && let Some(effects) = f
                .progressor
                .after(&before, action)
                .map_err(|e| e.to_string())?
        {
            for (c, v) in effects.values() {
                if before.get(c) != Some(v) && f.closer.is_regular(c) {
                    all.set(c.clone(), v.clone());
                }
            }
        }
        for (c, v) in facts.values() {
            all.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            all.exclude(c.clone(), v.clone());
        }
        let after = match f.closer.update(&before, &all).map_err(|e| e.to_string())? {
            Some(s) => s,
            // The effects and what was seen disagree: what was seen wins.
            None => f
                .closer
                .update(&before, facts)
                .map_err(|e| e.to_string())?
                .ok_or_else(|| format!("what I observed contradicts what I know: {facts}"))?,
        };
        for (c, _) in before.values() {
            if after.get(c).is_none() {
                self.state.forget(c);
            }
        }
        for (c, v) in after.values() {
            self.state.set(c.clone(), v.clone());
        }
        for (c, v) in after.exclusions() {
            self.state.exclude(c.clone(), v.clone());
        }
        Ok(())
    }

    /// What percepts or people told the robot: into the state, and the rest of the plan
    /// checked in the background.
    pub(super) fn learn(&mut self, facts: &State, lines: Vec<String>) {
        self.remake_domain();
        let kept = self
            .current
            .as_ref()
            .map(|c| c.kept.clone())
            .unwrap_or_default();
        if let Err(e) = self.apply(facts, &kept, None) {
            self.notes.push(Note::Problem(e));
            return;
        }
        if !lines.is_empty() {
            self.last_learned = lines.clone();
            self.notes.push(Note::Learned(lines));
        }
        self.validate();
    }

    /// Asks the validator about the rest of the current plan from the current state.
    fn validate(&mut self) {
        let Some(c) = &self.current else { return };
        if self.validator.is_none() || c.step >= c.plan.len() {
            return;
        }
        let kept = c.kept.clone();
        let remaining = c.plan.actions[c.step..].to_vec();
        let order_id = c.order.id;
        let goal = c.order.goal.clone();
        let state = narrow(&self.description, &kept, &self.state).state;
        let Ok(f) = self.cache.get(&self.description, &kept) else {
            return;
        };
        self.generation += 1;
        let request = Request {
            generation: self.generation,
            key: format!("{}#{order_id}#{}", f.key(), self.made),
            description: Arc::clone(&f.description),
            program: Arc::clone(&f.program),
            check: Arc::new(goal.check_part(&f.description, "g0")),
            state,
            remaining,
            limits: self.config.limits,
        };
        if let Some(v) = &self.validator {
            v.check(request);
        }
    }

    pub(super) fn verdicts(&mut self) {
        let Some(v) = &self.validator else { return };
        let mut latest = None;
        while let Some(verdict) = v.verdict() {
            latest = Some(verdict);
        }
        let seen = self.last_learned.join("; ");
        let reason = match latest {
            Some(Verdict::GoalLost { generation })
                if generation == self.generation && !seen.is_empty() =>
            {
                format!("{seen}: my plan cannot work now")
            }
            Some(Verdict::GoalLost { generation }) if generation == self.generation => {
                "what I see means my plan cannot work".to_string()
            }
            Some(Verdict::Shorter { generation, .. }) if generation == self.generation => {
                "I see a shorter way".to_string()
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
    fn interrupt(&mut self, reason: String) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        match c.running.as_mut() {
            Some(r) if r.cancelled_because.is_none() => {
                r.cancelled_because = Some(reason);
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

    pub(super) fn check_timeout(&mut self) {
        let timeout = self.config.action_timeout;
        let late = self
            .current
            .as_ref()
            .and_then(|c| c.running.as_ref())
            .is_some_and(|r| r.report.is_none() && r.started.elapsed() > timeout);
        if late {
            self.interrupt(format!(
                "the robot took longer than {} s",
                timeout.as_secs()
            ));
        }
    }

    /// The current action's result (and answer) are in: ground, progress, compare.
    pub(super) fn complete_step(&mut self) {
        let Some(c) = self.current.as_mut() else {
            return;
        };
        let Some(r) = c.running.take() else { return };
        let Some(report) = r.report.clone() else {
            return;
        };
        let mut obs = super::observe::result(
            &r.call,
            &report,
            &self.state,
            r.from.as_deref(),
            &self.home,
            &mut self.symbols,
            &self.config.ground,
        );
        if let Some(answer) = &r.answer {
            for (k, v) in answer.values() {
                obs.facts.set(k.clone(), v.clone());
            }
            for (k, v) in answer.exclusions() {
                obs.facts.exclude(k.clone(), v.clone());
            }
            obs.told.extend(answer.values().map(|(k, v)| show(k, v)));
        }
        let failure = match &report.outcome {
            ActOutcome::Succeeded => obs.failed.clone(),
            ActOutcome::Failed { reason } => Some(reason.clone()),
            ActOutcome::Cancelled => Some(
                r.cancelled_because
                    .clone()
                    .unwrap_or_else(|| "it was cancelled".into()),
            ),
        };
        let outcome_text = match (&report.outcome, &failure) {
            (ActOutcome::Succeeded, None) => "succeeded".to_string(),
            (ActOutcome::Cancelled, Some(why)) => format!("cancelled: {why}"),
            (_, Some(why)) => format!("failed: {why}"),
            (_, None) => "succeeded".to_string(),
        };
        self.notes.push(Note::Ended {
            id: r.id,
            action: r.call.clone(),
            outcome: outcome_text,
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
        if !obs.seen.is_empty() {
            self.notes.push(Note::Learned(obs.seen.clone()));
        }
        if !obs.told.is_empty() {
            self.notes.push(Note::Told(obs.told.clone()));
        }
        if let Some(why) = failure {
            // The same action failing the same way again: the robot cannot get past it.
            let c = self.current.as_mut().expect("current");
            // (An action at another place, as a search goes on, is not the same failure.)
            let mut key = r.call.clone();
            key.args.push(r.from.clone().unwrap_or_default());
            let again = c
                .order
                .last_failure
                .as_ref()
                .is_some_and(|(a, w)| *a == key && *w == why);
            c.order.last_failure = Some((key, why.clone()));
            if c.order.failures.last() != Some(&why) {
                c.order.failures.push(why.clone());
            }
            if again && r.cancelled_because.is_none() {
                let c = self.current.take().expect("current");
                let names = Names { home: &self.home };
                let what = goal_kinds(&c.order.goal, &self.description)
                    .first()
                    .map(|k| names.kind(k));
                // What went wrong, from the first of the failures that led here.
                let n = c.order.failures.len();
                let story = c.order.failures[n.saturating_sub(2)..].join("; then ");
                let sentence = match what {
                    Some(k) => format!("I could not bring you the {k}: {story}."),
                    None => format!("I could not do that: {story}."),
                };
                self.notes.push(Note::Replanning {
                    order: c.order.id,
                    reason: format!("{why}, again"),
                });
                self.give_up(&c.order, sentence);
                return;
            }
            self.replan(why);
            return;
        }
        let c = self.current.as_mut().expect("current");
        c.step += 1;
        // What was observed against what the plan expected.
        let differs: Vec<String> = obs
            .facts
            .values()
            .filter(|(k, v)| expected.get(k).is_some_and(|e| e != *v))
            .map(|(k, v)| {
                format!(
                    "{} (I expected {})",
                    show(k, v),
                    show(k, expected.get(k).expect("filtered"))
                )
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
        let reason = match &r.asked {
            Some((person, _)) => format!(
                "{}'s answer is not what I assumed ({})",
                Names { home: &self.home }.person(person),
                differs.join(", ")
            ),
            None => format!("not as I assumed: {}", differs.join(", ")),
        };
        self.replan(reason);
    }

    /// Whether the rest of the current plan reaches the goal from the current state.
    fn rest_still_works(&mut self) -> bool {
        let Some(c) = &self.current else { return false };
        let (kept, order_id, rest) = (
            c.kept.clone(),
            c.order.id,
            c.plan.actions[c.step..].to_vec(),
        );
        let goal = c.order.goal.clone();
        let state = narrow(&self.description, &kept, &self.state).state;
        let Ok(f) = self.cache.get(&self.description, &kept) else {
            return false;
        };
        let g = match f.goals.get(&order_id) {
            Some(g) => *g,
            None => {
                let part = goal.check_part(&f.description, &f.planner.next_tag());
                match f.planner.add_goal_part(&part) {
                    Ok(g) => {
                        f.goals.insert(order_id, g);
                        g
                    }
                    Err(_) => return false,
                }
            }
        };
        f.planner
            .project(g, &state, &rest)
            .is_ok_and(|p| p.goal_in_some_world)
    }

    /// Plans the current order again from the current state.
    pub(super) fn replan(&mut self, reason: String) {
        let Some(mut c) = self.current.take() else {
            return;
        };
        c.order.replans += 1;
        c.order.reasons.push(reason.clone());
        self.notes.push(Note::Replanning {
            order: c.order.id,
            reason: reason.clone(),
        });
        if c.order.replans > self.config.max_replans {
            let sentence = format!(
                "I gave up after {} attempts. The last problem: {reason}.",
                c.order.replans
            );
            self.give_up(&c.order, super::speech::sentence(&sentence));
            return;
        }
        if let Some((plan, kept)) = self.plan_for(&c.order) {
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
        let names = Names { home: &self.home };
        let handed = c
            .plan
            .steps()
            .filter(|(_, a)| a.name == "handover")
            .last()
            .map(|(_, a)| a.clone());
        let sentence = match handed {
            Some(a) if a.args.len() == 2 => names.delivered(&a.args[0], &a.args[1]),
            _ if c.plan.is_empty() => "That is done already.".to_string(),
            _ => format!("Done: {}.", c.order.text.trim_end_matches(['.', '!', '?'])),
        };
        let _ = self.robot.say(&sentence, Some(&c.order.speaker));
        self.notes.push(Note::Said {
            to: Some(c.order.speaker.clone()),
            text: sentence.clone(),
        });
        self.notes.push(Note::Finished {
            order: c.order.id,
            sentence,
        });
    }
}

/// The kinds or categories a goal asks for (`pepsi` for `pepsi(O)`).
fn goal_kinds(goal: &crate::goal::Goal, d: &crate::bc::Description) -> Vec<String> {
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
