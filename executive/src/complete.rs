//! Completing a step: the result (and, for a question, the answer) grounded into facts,
//! the state progressed by what the action changes and closed under the static laws, and
//! compared with what the plan expected; and what percepts teach while an action runs,
//! with the rest of the plan checked in the background.

use super::lifecycle::goal_kinds;
use super::roles::{ActionRole, FluentRole};
use super::validate::{Request, Verdict};
use super::{Abandoned, ActionEnd, Difference, Executive, Note, Replan, Running};
use std::collections::BTreeSet;
use std::sync::Arc;
use std::time::Instant;
use steward_core::robot::{ActionCall, Outcome as ActOutcome};
use steward_reasoner::asp::Term;
use steward_reasoner::focus::{mentioned_in, narrow};
use steward_reasoner::planner::PlanError;
use steward_reasoner::state::{State, show};

/// A state in which the people that `facts` say something of may be anywhere again:
/// what ruled out their sites (where they are, `personat`) forgotten, and every site not
/// yet looked at. The people, by symbol; none when the facts are of nobody.
pub(crate) fn people_move(
    before: &State,
    facts: &State,
    roles: &super::roles::Roles,
) -> (State, Vec<String>) {
    let of_person = |c: &Term| {
        (roles.plays(c, FluentRole::PersonAt) || roles.plays(c, FluentRole::BelievedPersonAt))
            .then(|| c.args().first().map(Term::to_string))
            .flatten()
    };
    let mut who: Vec<String> = facts
        .values()
        .map(|(c, _)| c)
        .chain(facts.exclusions().map(|(c, _)| c))
        .filter_map(of_person)
        .collect();
    who.sort();
    who.dedup();
    let moved = |c: &Term| {
        roles.plays(c, FluentRole::PersonAt)
            && c.args()
                .first()
                .is_some_and(|p| who.contains(&p.to_string()))
    };
    let mut open = State::new();
    for (c, v) in before.values() {
        if moved(c) {
            continue;
        }
        if roles.plays(c, FluentRole::LookedAt) && !who.is_empty() {
            open.set(c.clone(), Term::sym("false"));
        } else {
            open.set(c.clone(), v.clone());
        }
    }
    for (c, v) in before.exclusions().filter(|(c, _)| !moved(c)) {
        open.exclude(c.clone(), v.clone());
    }
    (open, who)
}

impl Executive {
    /// Laws or a home too big to reason about in the budget: what was observed is still
    /// taken, as it is, and what the laws would derive from it is left open.
    fn unclosed_in_time(&mut self, e: &PlanError, facts: &State) -> Result<(), String> {
        self.notes.push(Note::Problem(format!(
            "{e}: I take what I observed as it is, without what the laws derive from it"
        )));
        let mut all = State::new();
        for (c, v) in facts.values() {
            all.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            all.exclude(c.clone(), v.clone());
        }
        self.take_unclosed(&all);
        Ok(())
    }

    /// Applies facts to the state, closed under the static laws; `kept` adds things to
    /// reason about beyond those the facts mention.
    pub(super) fn apply(
        &mut self,
        facts: &State,
        kept: &BTreeSet<Term>,
        effects_of: Option<Option<&ActionCall>>,
    ) -> Result<(), String> {
        let deadline = self.reasoning_deadline();
        let (keep, before) = self.narrowed_to(facts, kept);
        let f = match self.cache.get(&self.description, &keep, deadline) {
            Ok(f) => f,
            // Laws or a home too big to reason about in the budget: what was observed
            // is still taken, as it is, and what the laws would derive is left open.
            Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
            Err(e) => return Err(e.to_string()),
        };
        let mut all = State::new();
        // The action's effects are what it changes in regular fluents; the values it
        // leaves as they were would only fight what was observed with them, and the
        // statically determined ones follow again from the rest.
        let progressed = match effects_of {
            Some(action) => match f.progressor.after_within(&before, action, deadline) {
                Ok(p) => p,
                Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
                Err(e) => return Err(e.to_string()),
            },
            None => None,
        };
        if let Some(effects) = progressed {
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
        if !self.config.cautious {
            // Without cautious reasoning what was observed and the action's effects are
            // not closed under the static laws: what they would derive is left open, a
            // possible world the planner chooses.
            self.take_unclosed(&all);
            return Ok(());
        }
        let mut moved = Vec::new();
        let first = match f.closer.update_within(&before, &all, deadline) {
            Ok(s) => s,
            Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
            Err(e) => return Err(e.to_string()),
        };
        let after = match first {
            Some(s) => s,
            // The effects and what was seen disagree: what was seen wins.
            None => match f.closer.update_within(&before, facts, deadline) {
                Err(e @ PlanError::OutOfTime { .. }) => return self.unclosed_in_time(&e, facts),
                Err(e) => return Err(e.to_string()),
                Ok(Some(s)) => s,
                Ok(None) => {
                    // Still no world: a person can be at no site the robot has not
                    // ruled out. People move, and looks miss: what ruled those sites
                    // out is forgotten, and every site may be looked at again.
                    let (reopened, who) = people_move(&before, facts, &self.roles);
                    moved = who;
                    let again = match f.closer.update_within(&reopened, facts, deadline) {
                        Ok(s) => s,
                        Err(e @ PlanError::OutOfTime { .. }) => {
                            return self.unclosed_in_time(&e, facts);
                        }
                        Err(e) => return Err(e.to_string()),
                    };
                    again.filter(|_| !moved.is_empty()).ok_or_else(|| {
                        format!("what I observed contradicts what I know: {facts}")
                    })?
                }
            },
        };
        for who in &moved {
            if let Some(c) = self.roles.term(FluentRole::PersonAt, &[who]) {
                self.state.forget(&c);
            }
        }
        if !moved.is_empty() {
            self.notes.push(Note::Learned(vec![format!(
                "I have ruled out every place for {}: people move, so I look again",
                moved.join(" and ")
            )]));
        }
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

    /// Takes values into the state as they are, not closed under the static laws: what
    /// those would derive is left open.
    fn take_unclosed(&mut self, all: &State) {
        for (c, v) in all.values() {
            self.state.set(c.clone(), v.clone());
            self.observed.insert(c.clone());
        }
        for (c, v) in all.exclusions() {
            self.state.exclude(c.clone(), v.clone());
            self.observed.insert(c.clone());
        }
        self.open_derivable();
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

    /// The things `facts` mention and `kept`, and the belief state narrowed to them: what
    /// updating or checking with `facts` reasons about.
    pub(super) fn narrowed_to(
        &self,
        facts: &State,
        kept: &BTreeSet<Term>,
    ) -> (BTreeSet<Term>, State) {
        let terms: Vec<&Term> = facts
            .values()
            .flat_map(|(c, v)| [c, v])
            .chain(facts.exclusions().flat_map(|(c, v)| [c, v]))
            .collect();
        let mut keep = mentioned_in(&self.description, &State::new(), &terms);
        keep.extend(kept.iter().cloned());
        let before = narrow(&self.description, &keep, &self.state).state;
        (keep, before)
    }

    /// Asks the validator about the rest of the current plan from the current state.
    pub(super) fn validate(&mut self) {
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

    pub(super) fn verdicts(&mut self) {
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
    pub(super) fn interrupt(&mut self, reason: Replan) {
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

    pub(super) fn check_timeout(&mut self) {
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

    /// What an action's result says of people: whom a look at a site showed, who
    /// answered to a name; and, for a search by name that found nobody, that the person
    /// is not there.
    fn people_in(
        &mut self,
        call: &ActionCall,
        report: &steward_core::robot::ActionReport,
        from: Option<&str>,
        obs: &mut super::observe::Observed,
    ) {
        use super::observe_people::{looked, met, saw_nobody, unsure};
        let role = self.roles.role_of(&call.name);
        let arg = call.args.first().map(String::as_str).unwrap_or_default();
        let facts = match (role, &report.percept, &report.met) {
            (Some(ActionRole::LookForPeople), Some(p), _) => {
                // A look unsure of someone it saw, or that saw nobody at all, is made
                // again, once a site an order: what it read of people may be wrong (a
                // miscount, a wrong pose), and a person may have been missed. Nothing
                // of what it showed of people is taken then: the second look says it.
                let doubt = if unsure(p) {
                    Some("unsure of someone")
                } else if saw_nobody(p) {
                    Some("I saw nobody")
                } else {
                    None
                };
                let again = doubt.is_some()
                    && self
                        .current
                        .as_mut()
                        .is_some_and(|c| c.order.relooked.insert(arg.to_string()));
                let all_looks = self
                    .roles
                    .fluent(FluentRole::BelievedLooks)
                    .and_then(|n| self.description.constant(n, 2))
                    .map(|c| self.description.objects(c.args[1]))
                    .unwrap_or_default();
                let f = looked(
                    p,
                    arg,
                    &self.state,
                    &self.home,
                    &self.roles,
                    &mut self.people,
                    &all_looks,
                    &mut obs.seen,
                );
                match (again, doubt, self.roles.term(FluentRole::LookedAt, &[arg])) {
                    (true, Some(why), Some(c)) => {
                        // Only that it did not see people: no belief of them from it
                        // (where the laws would say it saw someone, it did not), and
                        // nothing ruled out of where they are.
                        let mut f: State = f
                            .values()
                            .filter(|(c, v)| {
                                v.name() == Some("false")
                                    && (self.roles.plays(c, FluentRole::BelievedPersonAt)
                                        || self.roles.plays(c, FluentRole::Observed))
                            })
                            .fold(State::new(), |mut s, (c, v)| {
                                s.set(c.clone(), v.clone());
                                s
                            });
                        f.set(c, Term::sym("false"));
                        obs.seen.push(format!("{why} at {arg}: I look again"));
                        f
                    }
                    _ => f,
                }
            }
            (Some(ActionRole::Meet | ActionRole::AskName), _, Some(m)) => met(
                m,
                arg,
                from,
                report.percept.as_ref(),
                &self.state,
                &self.home,
                &self.roles,
                &mut self.people,
            ),
            (Some(ActionRole::Meet), _, None) if report.outcome != ActOutcome::Succeeded => {
                // Asked around and the person did not answer: not there.
                // (Called in a room, nobody answered from any of its places either.)
                let mut f = State::new();
                let spots = |s: &str| {
                    let within = self.home.locations.iter().filter(|l| l.room == s);
                    std::iter::once(s.to_string())
                        .chain(within.map(|l| l.id.clone()))
                        .collect::<Vec<_>>()
                };
                for s in from.map(spots).unwrap_or_default() {
                    if let Some(c) = self.roles.term(FluentRole::BelievedPersonAt, &[arg, &s]) {
                        f.set(c, Term::sym("false"));
                    }
                    if let Some(c) = self.roles.term(FluentRole::PersonAt, &[arg]) {
                        f.exclude(c, Term::sym(s));
                    }
                }
                f
            }
            (Some(ActionRole::Follow | ActionRole::Guide), _, _)
                if report.outcome != ActOutcome::Succeeded =>
            {
                self.lost(arg)
            }
            _ => return,
        };
        for (c, v) in facts.values() {
            obs.facts.set(c.clone(), v.clone());
        }
        for (c, v) in facts.exclusions() {
            obs.facts.exclude(c.clone(), v.clone());
        }
        self.remake_domain();
    }

    /// A person the robot walked with and lost (it lost sight of them, or they stopped
    /// following): they are not where the robot believed them, and the looks before
    /// are out of date, so that a plan looks for them again, anywhere (`forget_where`
    /// then leaves where they are open).
    fn lost(&self, who: &str) -> State {
        let mut f = State::new();
        for (c, v) in self.state.values() {
            let believed = self.roles.plays(c, FluentRole::BelievedPersonAt)
                && v.name() == Some("true")
                && c.args().first().is_some_and(|p| p.to_string() == who);
            let looked = self.roles.plays(c, FluentRole::LookedAt) && v.name() == Some("true");
            if believed || looked {
                f.set(c.clone(), Term::sym("false"));
            }
        }
        f
    }

    /// After a walk with a person failed: where they are is open again.
    fn forget_where(&mut self, call: &ActionCall) {
        let walked = matches!(
            self.roles.role_of(&call.name),
            Some(ActionRole::Follow | ActionRole::Guide)
        );
        if let (true, Some(who)) = (walked, call.args.first())
            && let Some(c) = self.roles.term(FluentRole::PersonAt, &[who])
        {
            self.state.forget(&c);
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
        let ctx = super::observe::Context {
            home: &self.home,
            roles: &self.roles,
            cfg: &self.config.ground,
        };
        let mut obs = super::observe::result(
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
        if !obs.seen.is_empty() {
            self.notes.push(Note::Learned(obs.seen.clone()));
        }
        if !obs.told.is_empty() {
            self.notes.push(Note::Told(obs.told.clone()));
        }
        match failure {
            Some(why) => self.failed(&r, why),
            None => self.compare(&r, &obs, &expected),
        }
    }

    /// The answer to the action's question, into what was observed, unless it
    /// contradicts what the robot knows: then set aside, and why (the step failed).
    fn take_answer(&mut self, r: &Running, obs: &mut super::observe::Observed) -> Option<Replan> {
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

    /// The step failed: plan again, or, when the same action failed the same way twice,
    /// give up and say why.
    fn failed(&mut self, r: &Running, why: Replan) {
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
    fn compare(&mut self, r: &Running, obs: &super::observe::Observed, expected: &State) {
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

    /// Whether the rest of the current plan reaches the goal from the current state.
    pub(super) fn rest_still_works(&mut self) -> bool {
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

#[cfg(test)]
mod tests {
    use super::super::testing::Still;
    use super::super::{ExecConfig, Executive, Note};
    use std::time::{Duration, Instant};
    use steward_core::home::Home;

    /// Guards against an order held for ever by a robot that takes a cancel and never
    /// answers it (a robot that hangs, or drops the message).
    #[test]
    fn a_cancel_the_robot_never_answers_does_not_hold_the_order() {
        let config = ExecConfig {
            validate: false,
            deadlines: super::super::Deadlines::all(Duration::from_millis(30)),
            cancel_grace: Duration::from_millis(30),
            ..ExecConfig::default()
        };
        let mut e =
            Executive::new(Home::paper(), Default::default(), Box::new(Still), config).unwrap();
        let goal = "goal(1) :- roboloc(kitchen1,maxstep).\n:- not goal(1).";
        e.order_text(goal, "alice", "go to the kitchen").unwrap();
        let mut notes = e.notes();
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(5)
            && notes
                .iter()
                .filter(|n| matches!(n, Note::Started { .. }))
                .count()
                < 2
        {
            notes.extend(e.poll(Duration::from_millis(10)));
        }
        let started: Vec<_> = notes
            .iter()
            .filter_map(|n| match n {
                Note::Started { id, .. } => Some(*id),
                _ => None,
            })
            .collect();
        assert_eq!(started.len(), 2, "{notes:#?}");
        assert_ne!(started[0], started[1]);
        assert!(
            notes.iter().any(|n| matches!(n, Note::Problem(p)
                if p.contains("did not answer the cancel of a1"))),
            "{notes:#?}"
        );
        assert!(e.busy());
    }

    /// The executive's state machine, as a caller sees it: idle, then acting on the
    /// order's first action and waiting for the person asked.
    #[test]
    fn the_phase_says_what_the_executive_does_and_waits_for() {
        use super::super::{Awaiting, Phase};
        let config = ExecConfig {
            validate: false,
            ..ExecConfig::default()
        };
        let mut e =
            Executive::new(Home::paper(), Default::default(), Box::new(Still), config).unwrap();
        assert_eq!(e.phase(), Phase::Idle);
        let goal = "goal(1) :- obtained(O,alice,maxstep), pepsi(O).\n:- not goal(1).";
        e.order_text(goal, "alice", "bring me a pepsi").unwrap();
        match e.phase() {
            Phase::Acting {
                order: 1,
                action,
                awaiting: Awaiting::Answer { person, thing },
            } => {
                assert_eq!(action.name, "askobjloc");
                assert_eq!((person.as_str(), thing.as_str()), ("alice", "pepsi1"));
            }
            other => panic!("{other:?}"),
        }
    }
}
